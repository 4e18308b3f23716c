//! The designer end to end — design, certificate, code generation and the
//! atomic write of `orderN.rs` and `lib.rs` (`Config::emit`, what
//! `designer --order N --out-dir DIR` does after parsing its flags) — for the
//! orders 6, 20, 50, 100, 200, and the exponent `p` of `time ∝ nᵖ` fitted by
//! least squares on `ln t` against `ln n`.
//!
//! `cargo bench --manifest-path generated/bench/Cargo.toml --bench designer`
//! writes the table to `target/criterion/designer.md`.
//!
//! Symbolica runs one design at a time per user (see `designer::engine`): a
//! design started by another process meanwhile makes these wait, and the
//! designer says so on stderr; run the benchmark on an otherwise idle machine.

use std::fmt::Write;
use std::hint::black_box;
use std::time::{Duration, SystemTime};

use criterion::{BenchmarkId, Criterion, SamplingMode};

mod summary;

/// The orders, in the order they are benchmarked.
const ORDERS: &[usize] = &[6, 20, 50, 100, 200];

fn benches(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut group = c.benchmark_group("designer");
    // One design per sample: a design of order 200 takes about a second.
    group.sampling_mode(SamplingMode::Flat).sample_size(10).warm_up_time(Duration::from_millis(500));
    for &n in ORDERS {
        group.measurement_time(Duration::from_secs(if n >= 100 { 12 } else { 3 }));
        group.bench_with_input(BenchmarkId::new("emit", n), &n, |b, &n| {
            b.iter(|| {
                let emission = designer::Config::new(black_box(n)).out_dir(dir.path()).emit().expect("emit");
                assert!(emission.controller.holds(), "order {n}: the certificate holds");
                emission
            })
        });
    }
    group.finish();
}

/// The least-squares slope of `ln t` against `ln n`.
fn exponent(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 2 {
        return None;
    }
    let logs: Vec<(f64, f64)> = points.iter().map(|&(n, t)| (n.ln(), t.ln())).collect();
    let k = logs.len() as f64;
    let (mx, my) = (logs.iter().map(|p| p.0).sum::<f64>() / k, logs.iter().map(|p| p.1).sum::<f64>() / k);
    let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = logs.iter().map(|p| (p.0 - mx).powi(2)).sum();
    Some(sxy / sxx)
}

fn table(since: SystemTime) -> String {
    let measured: Vec<(usize, Option<f64>)> =
        ORDERS.iter().map(|&n| (n, summary::nanoseconds(&format!("designer/emit/{n}"), since))).collect();
    let mut out = String::new();
    let _ = writeln!(out, "| order | design + certificate + emit (ms) |");
    let _ = writeln!(out, "|---:|---:|");
    for &(n, t) in &measured {
        let _ = writeln!(out, "| {n} | {} |", summary::cell(t.map(|t| t / 1e6), 1));
    }
    let points = |from: usize| -> Vec<(f64, f64)> {
        measured.iter().filter(|(n, _)| *n >= from).filter_map(|&(n, t)| t.map(|t| (n as f64, t))).collect()
    };
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "fitted exponent p of time ∝ nᵖ: {} over orders 6..200, {} over orders 50..200",
        summary::cell(exponent(&points(0)), 2),
        summary::cell(exponent(&points(50)), 2)
    );
    out
}

fn main() {
    let since = SystemTime::now();
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c);
    c.final_summary();
    summary::write("designer.md", &table(since));
}
