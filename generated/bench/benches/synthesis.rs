//! `designer synthesize` for the chained form of orders 3..8 at degree 2
//! (`designer/specs/synth/chained-N.toml`): setting up the ansatz, the exact
//! linear system and its echelon form, the exact linear program, writing the
//! complete spec and certifying it — everything but the file writes — with
//! the size of the system beside the time (the target: order 8 at degree 2
//! in under 10 s). The scale cases (`synthesis/scale`): order 8 at degrees
//! 3, 4 and 5 and order 10 at degree 2 (`generated/bench/specs/chained-10.toml`,
//! kept here: it has no shipped output), against the targets of ≤ 1 s (order 8,
//! degree 3), ≤ 0.5 s (order 10, degree 2) and "finishes" (order 8, degree 5).
//!
//! `cargo bench --manifest-path generated/bench/Cargo.toml --bench synthesis`
//! writes the table to `target/criterion/synthesis.md`.

use std::fmt::Write;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, SystemTime};

use criterion::{BenchmarkId, Criterion, SamplingMode};
use designer::internal::synthesis::{Block, synthesize};

mod summary;

const ORDERS: &[usize] = &[3, 4, 5, 6, 8];
const DEGREE: u32 = 2;

fn spec(n: usize) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../designer/specs/synth").join(format!("chained-{n}.toml"))
}

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("synthesis");
    group.sampling_mode(SamplingMode::Flat).sample_size(10).warm_up_time(Duration::from_millis(500));
    for &n in ORDERS {
        group.measurement_time(Duration::from_secs(if n >= 8 { 20 } else { 4 }));
        group.bench_with_input(BenchmarkId::new("chained", n), &n, |b, &n| {
            b.iter(|| {
                let s = synthesize(black_box(&spec(n)), DEGREE).expect("synthesize");
                assert!(s.certified(), "order {n}: the chosen member certifies");
            });
        });
    }
    group.finish();
    let mut scale = c.benchmark_group("synthesis-scale");
    scale.sampling_mode(SamplingMode::Flat).sample_size(10).warm_up_time(Duration::from_millis(500));
    for &(name, degree) in SCALE {
        scale.measurement_time(Duration::from_secs(if degree >= 5 { 60 } else { 10 }));
        scale.bench_with_input(BenchmarkId::new(name, degree), &degree, |b, &degree| {
            b.iter(|| {
                let s = synthesize(black_box(&scale_spec(name)), degree).expect("synthesize");
                assert!(s.certified(), "{name} at degree {degree}: the chosen member certifies");
            });
        });
    }
    scale.finish();
}

/// The scale cases: (spec, degree).
const SCALE: &[(&str, u32)] = &[("chained-8", 3), ("chained-8", 4), ("chained-8", 5), ("chained-10", 2)];

fn scale_spec(name: &str) -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    if name == "chained-10" { here.join("specs/chained-10.toml") } else { here.join("../../designer/specs/synth").join(format!("{name}.toml")) }
}

fn table(since: SystemTime) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "| order | unknowns (J_ℓ, R̃, R_0) | equations | rank | family dimension | synthesize + certify (ms) |");
    let _ = writeln!(out, "|---:|---|---:|---:|---:|---:|");
    for &n in ORDERS {
        let s = synthesize(&spec(n), DEGREE).expect("synthesize");
        let f = &s.family;
        let count = |b: Block| f.unknowns.iter().filter(|u| u.block == b).count();
        let t = summary::nanoseconds(&format!("synthesis/chained/{n}"), since);
        let _ = writeln!(
            out,
            "| {n} | {} ({}, {}, {}) | {} | {} | {} | {} |",
            f.unknowns.len(),
            count(Block::JEll),
            count(Block::RTilde),
            count(Block::RZero),
            f.equations.len(),
            f.echelon.rank(),
            f.dimension(),
            summary::cell(t.map(|t| t / 1e6), 1)
        );
    }
    let _ = writeln!(out, "\n| spec | degree | unknowns | equations | rank | synthesize + certify (ms) |");
    let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|");
    for &(name, degree) in SCALE {
        let s = synthesize(&scale_spec(name), degree).expect("synthesize");
        let f = &s.family;
        let t = summary::nanoseconds(&format!("synthesis-scale/{name}/{degree}"), since);
        let _ = writeln!(
            out,
            "| {name} | {degree} | {} | {} | {} | {} |",
            f.unknowns.len(),
            f.equations.len(),
            f.echelon.rank(),
            summary::cell(t.map(|t| t / 1e6), 1)
        );
    }
    out
}

fn main() {
    let since = SystemTime::now();
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c);
    c.final_summary();
    summary::write("synthesis.md", &table(since));
}
