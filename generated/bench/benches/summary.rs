//! Reading criterion's estimates back after a run, for the summary tables
//! (ratios need several benchmarks of the same run side by side).

use std::path::PathBuf;
use std::time::SystemTime;

/// Where criterion writes: `$CRITERION_HOME`, else `$CARGO_TARGET_DIR/criterion`,
/// else this workspace's `target/criterion` (criterion's own order).
pub fn criterion_dir() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return home.into();
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"));
    target.join("criterion")
}

/// The typical time of one iteration of benchmark `id` (`group/function[/input]`)
/// in nanoseconds — criterion's slope estimate, else its mean — if it was
/// measured after `since` (so a filtered run never mixes in older results).
pub fn nanoseconds(id: &str, since: SystemTime) -> Option<f64> {
    let path = criterion_dir().join(id).join("new").join("estimates.json");
    let modified = std::fs::metadata(&path).and_then(|m| m.modified()).ok()?;
    if modified < since {
        return None;
    }
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).ok()?).ok()?;
    let estimate = v.get("slope").filter(|s| !s.is_null()).or_else(|| v.get("mean"))?;
    estimate.get("point_estimate")?.as_f64()
}

/// Writes `text` to `name` in the criterion directory and says where on stderr.
pub fn write(name: &str, text: &str) {
    let path = criterion_dir().join(name);
    match std::fs::write(&path, text) {
        Ok(()) => eprintln!("{text}\nwritten to {}", path.display()),
        Err(e) => eprintln!("{text}\ncould not write {}: {e}", path.display()),
    }
}

/// A cell of a table: the value with `digits` decimals, or `—` when missing.
pub fn cell(value: Option<f64>, digits: usize) -> String {
    value.map_or_else(|| "—".to_string(), |v| format!("{v:.digits$}"))
}
