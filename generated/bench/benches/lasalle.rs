//! The LaSalle step alone (`designer::internal::lasalle`): the largest
//! invariant set in `{Q = 0}` of the chained form of orders 3, 4, 6, 50, 100,
//! 200 and 400 — the real generators, the components, the closure under the
//! closed loop's Lie derivative with Gröbner bases and the classification —
//! on a design and certificate computed once per order, outside the timing.
//!
//! `cargo bench --manifest-path generated/bench/Cargo.toml --bench lasalle`
//! writes the table to `target/criterion/lasalle.md`.

use std::fmt::Write;
use std::hint::black_box;
use std::time::{Duration, SystemTime};

use criterion::{BenchmarkId, Criterion, SamplingMode};
use designer::internal::certificate::Certificate;
use designer::internal::control_law::ControlLaw;
use designer::internal::design::Design;
use designer::internal::lasalle::{Inputs, Invariance, largest_invariant_set};
use designer::internal::plant::Plant;

mod summary;

const ORDERS: &[usize] = &[3, 4, 6, 50, 100, 200, 400];

fn benches(c: &mut Criterion) {
    let mut group = c.benchmark_group("lasalle");
    group.sampling_mode(SamplingMode::Flat).sample_size(10).warm_up_time(Duration::from_millis(300));
    for &n in ORDERS {
        let plant = Plant::chained(n);
        let design = Design::proposition4(&plant);
        let law = ControlLaw::derive(&plant, &design);
        let certificate = Certificate::certify(&plant, &design, &law);
        assert!(certificate.holds(), "order {n} certifies");
        let derived = certificate.derived.expect("a polynomial law");
        let inputs =
            Inputs { plant: &plant, design: &design, xdot: &derived.xdot, dissipation: &derived.dissipation, semidefinite: true };
        group.measurement_time(Duration::from_secs(if n >= 200 { 10 } else { 3 }));
        group.bench_with_input(BenchmarkId::new("chained", n), &n, |b, _| {
            b.iter(|| {
                let Invariance::Found { sets, .. } = largest_invariant_set(black_box(&inputs)) else {
                    panic!("order {n}: not found")
                };
                assert_eq!(sets.len(), 3, "order {n}: the target, Proposition {}'s set(s)", if n == 3 { 2 } else { 4 });
            });
        });
    }
    group.finish();
}

fn table(since: SystemTime) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "| order | invariant sets (ms) |");
    let _ = writeln!(out, "|---:|---:|");
    for &n in ORDERS {
        let t = summary::nanoseconds(&format!("lasalle/chained/{n}"), since);
        let _ = writeln!(out, "| {n} | {} |", summary::cell(t.map(|t| t / 1e6), 2));
    }
    out
}

fn main() {
    let since = SystemTime::now();
    // Symbolica runs on the designer's symbolic thread, one design at a time.
    designer::internal::symbolic_thread::run(move || {
        let mut c = Criterion::default().configure_from_args();
        benches(&mut c);
        c.final_summary();
        summary::write("lasalle.md", &table(since));
    });
}
