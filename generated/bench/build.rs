//! Designs, certifies and emits the controllers of orders 12, 24, 48 and 96
//! into `OUT_DIR` with `designer` (the same `Config::emit` as
//! `designer --order N`), so the benchmarks compile them without their being
//! checked in. Orders 3 and 6 are the checked-in ones of the `generated` crate.

use std::fmt::Write;
use std::path::PathBuf;

/// The orders emitted here.
const ORDERS: &[usize] = &[12, 24, 48, 96];

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    let dir = out.join("controllers");
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut modules = String::new();
    for &n in ORDERS {
        let emission = designer::Config::new(n).out_dir(&dir).emit().unwrap_or_else(|e| panic!("order {n}: {e}"));
        let failing: Vec<&str> = emission.controller.failures().map(|c| c.id).collect();
        assert!(failing.is_empty(), "order {n}: conditions do not hold: {failing:?}");
        let path = dir.join(format!("order{n}.rs"));
        let _ = writeln!(modules, "#[path = {:?}]\n#[rustfmt::skip]\n#[allow(dead_code)]\npub mod order{n};", path.display().to_string());
    }
    let index = out.join("orders.rs");
    std::fs::write(&index, modules).unwrap_or_else(|e| panic!("{}: {e}", index.display()));
}
