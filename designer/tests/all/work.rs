//! The regression guard of the designer's speed that cannot be noisy: the deterministic
//! work counters of one design ([`designer::internal::work_counters`]) grow at most
//! quadratically with the order. Each doubling of the order, 10 → 20 → 40 →
//! 80, may multiply every counter (and their total) by at most 4.5; a step
//! of the designer that is `O(n³)` in these units (a Horner scheme, a
//! division modulo Hs or an elimination done once per entry of an `n × n`
//! matrix, say) multiplies it by about 8 and fails.
//!
//! No timing is asserted anywhere (the speed targets are shown by the
//! benchmarks in `generated/bench`). One test, no `designer` process: the
//! designs run in this process through the library, one after another.

use designer::internal::pipeline::{work_of_chained, work_of_spec};
use designer::internal::work_counters::Work;

/// The growth allowed per doubling of the order.
const MAX_RATIO: f64 = 4.5;

fn counters(w: &Work) -> [(&'static str, u64); 6] {
    [
        ("algebra terms", w.algebra_terms),
        ("reduced terms", w.reduced_terms),
        ("Horner terms", w.horner_terms),
        ("graph nodes", w.graph_nodes),
        ("cross-check entries", w.crosscheck_entries),
        ("total", w.total()),
    ]
}

#[test]
fn work_grows_at_most_quadratically_with_the_order() {
    let orders = [10usize, 20, 40, 80];
    let works: Vec<Work> = orders.iter().map(|&n| work_of_chained(n).expect("design")).collect();
    for (n, w) in orders.iter().zip(&works) {
        eprintln!("order {n}: {w:?}, total {}", w.total());
        for (name, count) in counters(w) {
            assert!(count > 0, "order {n}: no {name} counted, so the counter measures nothing");
        }
    }
    let mut too_fast = Vec::new();
    for k in 1..orders.len() {
        for ((name, before), (_, after)) in counters(&works[k - 1]).into_iter().zip(counters(&works[k])) {
            let ratio = after as f64 / before as f64;
            eprintln!("{name}: order {} → {}: ×{ratio:.2}", orders[k - 1], orders[k]);
            if ratio > MAX_RATIO {
                too_fast.push(format!("{name} ×{ratio:.2} from order {} to {}", orders[k - 1], orders[k]));
            }
        }
    }
    assert!(
        too_fast.is_empty(),
        "work grows faster than n² (at most ×{MAX_RATIO} per doubling): {}",
        too_fast.join("; ")
    );
}

#[test]
fn the_counts_are_deterministic_and_orders_outside_the_range_are_refused() {
    assert_eq!(work_of_chained(12).unwrap(), work_of_chained(12).unwrap(), "the same design counts the same work");
    assert!(matches!(work_of_chained(2), Err(designer::Error::Order { order: 2 })));
    assert!(matches!(work_of_chained(*designer::ORDERS.end() + 1), Err(designer::Error::Order { .. })));
}

/// The Brockett design of the issue's row 4, with `z^k` in `J_ℓ` and `R_0`.
fn brockett_with_power(variable: &str, k: u32) -> designer::internal::spec::Spec {
    let text = format!(
        r#"
name = "power"
state = ["z1", "z2", "z3"]
[[parameter]]
name = "gamma"
sign = "> 0"
[[parameter]]
name = "beta"
sign = ">= 0"
[plant]
S = [["1", "0"], ["0", "1"], ["-z2", "z1"]]
[partition]
ell = ["z1", "z2"]
zero = ["z3"]
[design]
H_ell = "(z1^2 + z2^2)/2"
H_zero = "z3^2/2"
target = "beta"
J_ell = [["0", "z3*{variable}^{k}"], ["-z3*{variable}^{k}", "0"]]
R_ell = [["gamma*Hs", "0"], ["0", "gamma*Hs"]]
J_zero = [["0"]]
R_zero = [["{variable}^{k}*(z1^2 + z2^2)"]]
"#
    );
    designer::internal::spec::parse(std::path::Path::new("power.toml"), text).expect("the spec parses")
}

/// A high power of the first coordinate of `Hs` cost seconds and gigabytes
/// (`z1^100`: 5.8 s, `z1^1000` in `R_0`: killed at 24 GB), of the second
/// almost nothing: the remainder modulo `hs − Hs(x)` of `z1^k` has about
/// `(k/2)²` terms, each costed by a Horner scheme a level per power. Now a
/// design with `z1^k` costs at most a few times the one with `z2^k`, and
/// `k = 100 → 400` grows the work at most linearly in `k`.
#[test]
fn a_high_power_of_one_coordinate_costs_about_what_another_does() {
    let work = |v: &str, k: u32| work_of_spec(brockett_with_power(v, k)).expect("design").total();
    let (first, second) = (work("z1", 100), work("z2", 100));
    eprintln!("z1^100: {first}, z2^100: {second}");
    assert!(first <= 4 * second, "z1^100 costs {first}, z2^100 {second}");
    let (k100, k400) = (first, work("z1", 400));
    eprintln!("z1^400: {k400}");
    assert!(k400 <= 6 * k100, "z1^100 → z1^400 multiplies the work by {:.1}", k400 as f64 / k100 as f64);
}
