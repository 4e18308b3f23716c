//! The generated `control()` against (a) the same law written by hand for
//! speed and (b) the general formula `u = (SᵀS)⁻¹Sᵀ(J − R)∇H` evaluated at run
//! time with nalgebra (fixed-size `SMatrix` and dynamic `DMatrix`), for the
//! orders 3, 6 (checked in, crate `generated`) and 12, 24, 48, 96 (emitted by
//! this crate's build script), all in one run.
//!
//! `cargo bench --manifest-path generated/bench/Cargo.toml --bench controllers`
//! prints criterion's report and writes the table of ns per call and ratios
//! to `target/criterion/controllers.md` (next to criterion's own files).

use std::fmt::Write;
use std::hint::black_box;
use std::time::{Duration, SystemTime};

use criterion::Criterion;

mod hand;
mod runtime;
mod summary;

/// The controllers emitted by the build script (`emitted::order12`, …).
mod emitted {
    include!(concat!(env!("OUT_DIR"), "/orders.rs"));
}

/// The parameters of every benchmark (E1 of the paper: `γ = 5`, `β = 0.5`).
const GAMMA: f64 = 5.0;
const BETA: f64 = 0.5;

/// The orders, in the order they are benchmarked.
const ORDERS: &[usize] = &[3, 6, 12, 24, 48, 96];

/// The four implementations, as criterion function ids.
const FORMS: [&str; 4] = ["generated", "hand", "nalgebra_smatrix", "nalgebra_dmatrix"];

/// A deterministic state with entries spread over `[−1, 1)`.
fn state<const N: usize>() -> [f64; N] {
    std::array::from_fn(|i| ((i * 37 + 11) % 19) as f64 / 9.5 - 1.0)
}

/// Benchmarks the four forms of `control` for order `$n` (module `$m`), after
/// checking that they agree.
macro_rules! order {
    ($c:expr, $n:literal, $m:path) => {{
        use $m as m;
        let x: [f64; $n] = state();
        let p = m::Params { gamma: GAMMA, beta: BETA };
        let reference = designer_sim::reference::Chained::new($n).expect("an admissible order");
        let forms = [
            m::control(&x, &p),
            hand::control(&x, GAMMA, BETA),
            runtime::control(&x, GAMMA, BETA),
            reference.control(&x, GAMMA, BETA),
        ];
        for (form, u) in FORMS.iter().zip(&forms) {
            for k in 0..2 {
                let scale = forms[0][k].abs().max(1.0);
                assert!((u[k] - forms[0][k]).abs() <= 1e-12 * scale, "order {}: {form} u{} disagrees", $n, k + 1);
            }
        }
        let mut group = $c.benchmark_group(format!("control_n{}", $n));
        group.bench_function(FORMS[0], |b| b.iter(|| m::control(black_box(&x), black_box(&p))));
        group.bench_function(FORMS[1], |b| b.iter(|| hand::control(black_box(&x), black_box(GAMMA), black_box(BETA))));
        group.bench_function(FORMS[2], |b| {
            b.iter(|| runtime::control(black_box(&x), black_box(GAMMA), black_box(BETA)))
        });
        group.bench_function(FORMS[3], |b| {
            b.iter(|| reference.control(black_box(&x[..]), black_box(GAMMA), black_box(BETA)))
        });
        group.finish();
    }};
}

fn benches(c: &mut Criterion) {
    order!(c, 3, generated::order3);
    order!(c, 6, generated::order6);
    order!(c, 12, emitted::order12);
    order!(c, 24, emitted::order24);
    order!(c, 48, emitted::order48);
    order!(c, 96, emitted::order96);
}

/// The table of one run: ns per call of each form, and the ratios the
/// targets are stated in.
fn table(since: SystemTime) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "| order | generated (ns) | hand-written (ns) | nalgebra SMatrix (ns) | nalgebra DMatrix (ns) \
         | generated / hand | SMatrix / generated | DMatrix / generated |"
    );
    let _ = writeln!(out, "|---:|---:|---:|---:|---:|---:|---:|---:|");
    for &n in ORDERS {
        let t: Vec<Option<f64>> =
            FORMS.iter().map(|form| summary::nanoseconds(&format!("control_n{n}/{form}"), since)).collect();
        let ratio = |a: Option<f64>, b: Option<f64>| a.zip(b).map(|(a, b)| a / b);
        let _ = writeln!(
            out,
            "| {n} | {} | {} | {} | {} | {} | {} | {} |",
            summary::cell(t[0], 2),
            summary::cell(t[1], 2),
            summary::cell(t[2], 1),
            summary::cell(t[3], 1),
            summary::cell(ratio(t[0], t[1]), 2),
            summary::cell(ratio(t[2], t[0]), 0),
            summary::cell(ratio(t[3], t[0]), 0),
        );
    }
    out
}

fn main() {
    let since = SystemTime::now();
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args();
    benches(&mut c);
    c.final_summary();
    summary::write("controllers.md", &table(since));
}
