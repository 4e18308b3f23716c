//! `designer --order N --out-dir DIR` as a process, hyperfine-style: the
//! release binary of the main workspace (`target/release/designer`, or
//! `$DESIGNER_BIN`) run once to warm up, then `$DESIGNER_RUNS` times (default
//! 5; 3 for order 400), each into a fresh temporary directory; the median
//! and the minimum wall time per order, the load average before and after,
//! and the exponent `p` of `time ∝ nᵖ` fitted on the medians.
//!
//! ```sh
//! cargo build --release -p designer
//! cargo bench --manifest-path generated/bench/Cargo.toml --bench designer_process
//! ```
//!
//! writes the table to `target/criterion/designer_process.md`. Only wall
//! time is measured (no child rusage without libc); `/usr/bin/time` gives
//! user and system time of one run.

use std::fmt::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod summary;

/// The orders, in the order they are run.
const ORDERS: &[usize] = &[6, 50, 100, 200, 400];

fn binary() -> PathBuf {
    if let Some(bin) = std::env::var_os("DESIGNER_BIN") {
        return bin.into();
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join("..").join("target").join("release").join("designer")
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// One run into a fresh directory; panics unless it exits 0.
fn run(bin: &std::path::Path, n: usize) -> Duration {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let start = Instant::now();
    let status = Command::new(bin)
        .args(["--order", &n.to_string(), "--out-dir"])
        .arg(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::inherit())
        .status()
        .unwrap_or_else(|e| panic!("{}: {e} (build it with `cargo build --release -p designer`)", bin.display()));
    let elapsed = start.elapsed();
    assert!(status.success(), "designer --order {n} failed: {status}");
    elapsed
}

fn main() {
    // `cargo bench` passes `--bench`; a filter (any other argument) selects orders.
    let filters: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    let bin = binary();
    let runs: usize = std::env::var("DESIGNER_RUNS").ok().and_then(|r| r.parse().ok()).unwrap_or(5).max(1);
    let before = load_average();
    let mut rows = Vec::new();
    for &n in ORDERS.iter().filter(|n| filters.is_empty() || filters.iter().any(|f| *f == n.to_string())) {
        run(&bin, n);
        let count = if n >= 400 { runs.min(3) } else { runs };
        let mut times: Vec<Duration> = (0..count).map(|_| run(&bin, n)).collect();
        times.sort();
        let (median, min) = (times[times.len() / 2], times[0]);
        eprintln!("designer --order {n}: median {median:.3?}, min {min:.3?} over {count} runs");
        rows.push((n, median.as_secs_f64(), min.as_secs_f64(), count));
    }
    let mut out = String::new();
    let _ = writeln!(out, "`{} --order N --out-dir DIR`, load average before {before}, after {}", bin.display(), load_average());
    let _ = writeln!(out);
    let _ = writeln!(out, "| order | median (s) | min (s) | runs |");
    let _ = writeln!(out, "|---:|---:|---:|---:|");
    for &(n, median, min, count) in &rows {
        let _ = writeln!(out, "| {n} | {median:.3} | {min:.3} | {count} |");
    }
    let fit = |from: usize| -> Option<f64> {
        let logs: Vec<(f64, f64)> =
            rows.iter().filter(|r| r.0 >= from).map(|r| ((r.0 as f64).ln(), r.1.ln())).collect();
        if logs.len() < 2 {
            return None;
        }
        let k = logs.len() as f64;
        let (mx, my) = (logs.iter().map(|p| p.0).sum::<f64>() / k, logs.iter().map(|p| p.1).sum::<f64>() / k);
        let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = logs.iter().map(|p| (p.0 - mx).powi(2)).sum();
        Some(sxy / sxx)
    };
    let _ = writeln!(out);
    let _ = writeln!(out, "fitted exponent p of the median ∝ nᵖ over orders 50..400: {}", summary::cell(fit(50), 2));
    std::fs::create_dir_all(summary::criterion_dir()).ok();
    summary::write("designer_process.md", &out);
}
