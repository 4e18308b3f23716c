//! The `designer-sim` binary: `simulate`, `sweep`, `experiments`. They never
//! touch Symbolica (so never print its licence box) and may run in parallel;
//! bad input is one line on stderr, exit code 2, and nothing written.

use std::path::Path;
use std::process::{Command, Output};

fn sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_designer-sim")).args(args).output().expect("run designer-sim")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

fn no_licence_box(o: &Output) {
    for text in [stdout(o), stderr(o)] {
        assert!(
            !text.contains("restricted Symbolica") && !text.contains("Symbolica"),
            "numeric path touched Symbolica: {text}"
        );
    }
}

#[test]
fn simulate_writes_the_trajectory_and_figures_and_never_touches_symbolica() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = sim(&[
        "simulate", "--order", "3", "--gamma", "5", "--beta", "0.5", "--x0", "3,2,2", "--t-end", "60", "--out", out,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    no_licence_box(&o);
    assert_eq!(files(dir.path()), vec!["trajectory.csv", "trajectory.png", "trajectory.svg"]);
    let csv = std::fs::read_to_string(dir.path().join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,x1,x2,x3,u1,u2,H_l,V"));
    let last: Vec<f64> = csv.lines().last().unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last.len(), 8);
    assert_eq!(last[0], 60.0, "last row at t = T");
    assert!((last[6] - 0.5).abs() < 1e-6 && last[3].abs() < 1e-6, "H_l → β, x3 → 0: {last:?}");
    let first: Vec<f64> = csv.lines().nth(1).unwrap().split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(&first[..4], &[0.0, 3.0, 2.0, 2.0]);
    let text = stdout(&o);
    for needle in ["final state", "|H_l - beta|", "|x3|", "peak |u|", "int |u|^2 dt", "zero crossings", "settling time"]
    {
        assert!(text.contains(needle), "summary shows {needle}: {text}");
    }
    let png = std::fs::read(dir.path().join("trajectory.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let svg = std::fs::read_to_string(dir.path().join("trajectory.svg")).unwrap();
    assert!(svg.contains("control inputs") && svg.contains("state space"), "the four panels are drawn");
}

#[test]
fn simulate_higher_orders_and_baselines() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    // An order that is not compiled into `generated` runs on the nalgebra reference.
    let o = sim(&[
        "simulate",
        "--order",
        "9",
        "--gamma",
        "2",
        "--beta",
        "0.5",
        "--x0",
        "0.5,1,0.1,0.2,0.1,0,0,0,0.1",
        "--t-end",
        "1",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("nalgebra reference"), "{}", stdout(&o));
    let header =
        std::fs::read_to_string(dir.path().join("trajectory.csv")).unwrap().lines().next().unwrap().to_string();
    assert_eq!(header, "t,x1,x2,x3,x4,x5,x6,x7,x8,x9,u1,u2,H_l,V");
    let o = sim(&["simulate", "--order", "3", "--controller", "pomet", "--x0", "3,2,2", "--t-end", "2", "--out", out]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("Pomet"));
    no_licence_box(&o);
}

#[test]
fn astolfi_singularity_stops_the_run_with_time_and_state() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o =
        sim(&["simulate", "--order", "3", "--controller", "astolfi", "--x0", "0,1,1", "--t-end", "5", "--out", out]);
    assert_eq!(o.status.code(), Some(1), "a run that stops early exits 1: {}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("stopped") && text.contains("last state"), "{text}");
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("stopped at t ="), "{err}");
    assert!(!err.contains("panicked"));
    // What was integrated is still written, ending at the stop.
    assert_eq!(files(dir.path()).len(), 3);
}

#[test]
fn bad_input_is_one_line_exit_2_and_nothing_written() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let missing = dir.path().join("missing");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "").unwrap();
    let base = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> = [
            "simulate", "--order", "3", "--gamma", "5", "--beta", "0.5", "--x0", "3,2,2", "--t-end", "1", "--out", out,
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        for pair in extra.chunks(2) {
            match v.iter().position(|a| a == pair[0]) {
                Some(i) => v[i + 1] = pair[1].to_string(),
                None => v.extend(pair.iter().map(|s| s.to_string())),
            }
        }
        v
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (base(&["--x0", "3,2"]), "--x0 has 2 entries but --order is 3"),
        (base(&["--x0", "3,2,2,1"]), "--x0 has 4 entries"),
        (base(&["--x0", "3,two,2"]), "`two` is not a number"),
        (base(&["--x0", "3,NaN,2"]), "--x0 entry x2 must be a finite number"),
        (base(&["--x0", ""]), "--x0"),
        (base(&["--x0", "1,,2"]), "`` is not a number"),
        (base(&["--x0", "3,1e999,2"]), "--x0 entry x2 must be a finite number"),
        (base(&["--x0", "3,2,2,"]), "`` is not a number"),
        (base(&["--order", "0", "--x0", "1"]), "outside 3..=400"),
        (base(&["--order", "1", "--x0", "1"]), "outside 3..=400"),
        (base(&["--order", "401", "--x0", "1"]), "outside 3..=400"),
        (base(&["--order", "-3", "--x0", "1"]), "outside 3..=400"),
        (base(&["--order", "six"]), "not an integer"),
        (base(&["--order", "6.5"]), "not an integer"),
        (base(&["--gamma", "inf"]), "--gamma must be a finite number"),
        (base(&["--gamma", "-inf"]), "--gamma"),
        (base(&["--gamma", "1e999"]), "--gamma must be a finite number"),
        (base(&["--t-end", "inf"]), "--t-end must be a finite number"),
        (base(&["--gamma", "0"]), "--gamma must be > 0"),
        (base(&["--gamma", "-1"]), "--gamma must be > 0"),
        (base(&["--gamma", "NaN"]), "--gamma must be a finite number"),
        (base(&["--beta", "-0.5"]), "--beta must be >= 0"),
        (base(&["--beta", "inf"]), "--beta must be a finite number"),
        (base(&["--t-end", "0"]), "--t-end must be > 0"),
        (base(&["--t-end", "-3"]), "--t-end must be > 0"),
        (base(&["--t-end", "NaN"]), "--t-end must be a finite number"),
        (
            base(&["--order", "4", "--x0", "1,1,1,1", "--controller", "pomet"]),
            "--controller pomet is defined for --order 3 only",
        ),
        (
            base(&["--order", "5", "--x0", "1,1,1,1,1", "--controller", "astolfi"]),
            "--controller astolfi is defined for --order 3 only",
        ),
        (base(&["--controller", "bogus"]), "--controller"),
        (base(&["--order", "2", "--x0", "1,1"]), "outside 3..=400"),
        (base(&["--noise", "-0.1"]), "--noise must be > 0"),
        (base(&["--noise", "0.1", "--noise-dt", "0"]), "--noise-dt must be > 0"),
        (base(&["--rtol", "0"]), "--rtol must be > 0"),
        (
            base(&["--order", "9", "--x0", "1,1,1,1,1,1,1,1,1", "--implementation", "generated"]),
            "not compiled into the generated crate",
        ),
        (base(&["--out", missing.to_str().unwrap()]), "does not exist"),
        (base(&["--out", file.to_str().unwrap()]), "not a directory"),
        (base(&["--out", "/proc"]), "not writable"),
        (vec!["simulate".into(), "--order".into(), "3".into()], "required"),
        (vec![], "requires a subcommand"),
        (vec!["bogus".into()], "unrecognized subcommand 'bogus'"),
        (
            vec!["sweep", "--order", "4", "--x0", "0.5,1,0.1,0.5", "--vary", "x5", "--from", "0.5", "--to", "2"]
                .into_iter()
                .map(String::from)
                .collect(),
            "--vary: `x5` is not a sweep axis",
        ),
        (
            vec!["sweep", "--order", "4", "--x0", "0.5,1,0.1", "--vary", "x4", "--from", "0.5", "--to", "2"]
                .into_iter()
                .map(String::from)
                .collect(),
            "--x0 has 3 entries",
        ),
        (
            vec![
                "sweep",
                "--order",
                "4",
                "--gamma",
                "-1",
                "--x0",
                "0.5,1,0.1,0.5",
                "--vary",
                "x4",
                "--from",
                "0.5",
                "--to",
                "2",
            ]
            .into_iter()
            .map(String::from)
            .collect(),
            "--gamma must be > 0",
        ),
        (
            vec!["sweep", "--order", "4", "--x0", "0.5,1,0.1,0.5", "--vary", "x4", "--from", "0.5", "--to", "NaN"]
                .into_iter()
                .map(String::from)
                .collect(),
            "--to must be a finite number",
        ),
        (
            vec![
                "sweep",
                "--order",
                "4",
                "--x0",
                "0.5,1,0.1,0.5",
                "--vary",
                "x4",
                "--from",
                "0.5",
                "--to",
                "2",
                "--grid",
                "gamma",
                "--grid-from",
                "0.5",
                "--grid-to",
                "5",
            ]
            .into_iter()
            .map(String::from)
            .collect(),
            "--out DIR is required with --grid",
        ),
        (vec!["experiments".into(), "--out".into(), missing.to_str().unwrap().into()], "does not exist"),
    ];
    for (args, needle) in &cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = sim(&a);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{a:?}: one line, got {err:?}");
        assert!(err.starts_with("error: ") && err.contains(needle), "{a:?}: expected {needle:?} in {err}");
        assert!(!err.contains("panicked") && !err.contains("backtrace"), "{err}");
        no_licence_box(&o);
    }
    assert_eq!(files(dir.path()), vec!["a-file".to_string()], "nothing was written");
}

#[test]
fn the_line_sweep_call_that_other_tools_rely_on() {
    let o = sim(&[
        "sweep",
        "--order",
        "4",
        "--gamma",
        "0.5",
        "--beta",
        "0.5",
        "--x0",
        "0.5,1,0.1,0.5",
        "--vary",
        "x4",
        "--from",
        "0.5",
        "--to",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    no_licence_box(&o);
    let text = stdout(&o);
    let bracket = |prefix: &str| -> (f64, f64) {
        let line = text.lines().find_map(|l| l.strip_prefix(prefix)).unwrap_or_else(|| panic!("{prefix}: {text}"));
        let inside = &line[line.find('[').unwrap() + 1..line.find(']').unwrap()];
        let (a, b) = inside.split_once(", ").unwrap();
        (a.parse().unwrap(), b.parse().unwrap())
    };
    let (a, b) = bracket("bracket: x4(0) in ");
    assert!(a > 0.9 && b < 1.0 && b - a <= 1e-4, "the practical boundary for the budget 400: [{a}, {b}]");
    let (c, d) = bracket("tolerance bracket: x4(0) in ");
    assert!(c > b && d - c <= 1e-4, "the tolerance boundary lies beyond the practical one: [{c}, {d}]");
    assert!(!text.contains("critical"), "no midpoint line: {text}");
    assert!(text.contains("x4(0) = 0.5: target") && text.contains("x4(0) = 2: undesired"), "{text}");
}

#[test]
fn the_grid_sweep_writes_csv_and_a_heat_map() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = sim(&[
        "sweep",
        "--order",
        "4",
        "--gamma",
        "0.5",
        "--beta",
        "0.5",
        "--x0",
        "0.5,1,0.1,0.5",
        "--vary",
        "x4",
        "--from",
        "0.5",
        "--to",
        "2",
        "--steps",
        "3",
        "--grid",
        "gamma",
        "--grid-from",
        "0.5",
        "--grid-to",
        "5",
        "--grid-steps",
        "2",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    no_licence_box(&o);
    assert_eq!(files(dir.path()), vec!["sweep.csv", "sweep.png", "sweep.svg"]);
    let csv = std::fs::read_to_string(dir.path().join("sweep.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows[0], "x4,gamma,class,t,Hs,x3,x2,w,evidence,Hs_floor");
    assert_eq!(rows.len(), 1 + 3 * 2);
    assert!(rows.iter().any(|r| r.starts_with("0.5,0.5,target,")), "{csv}");
    assert!(rows.iter().any(|r| r.starts_with("2,0.5,undesired,")), "{csv}");
}

/// A seeded noisy simulation is bit-identical across processes
/// (the CSV prints shortest round-trip digits, so equal text is equal bits).
#[test]
fn seeded_simulation_is_bit_identical_across_runs() {
    let run = |seed: &str| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().to_str().unwrap();
        let o = sim(&[
            "simulate",
            "--order",
            "3",
            "--gamma",
            "1",
            "--beta",
            "0",
            "--x0",
            "3,2,2",
            "--t-end",
            "3",
            "--noise",
            "0.1",
            "--noise-dt",
            "0.01",
            "--seed",
            seed,
            "--out",
            out,
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        std::fs::read(dir.path().join("trajectory.csv")).unwrap()
    };
    let (a, b, c) = (run("7"), run("7"), run("8"));
    assert_eq!(a, b, "the same seed gives the same bytes");
    assert_ne!(a, c, "another seed gives another trajectory: the noise is in the run");
}

/// A count derived from the flags (rows, RK4 steps, scan
/// points, bisection steps, grid cells, class checks) beyond its limit is
/// refused in one line naming the flag and the limit, exit 2, before any
/// integration — never an abort, a panic or a run without end.
#[test]
fn extreme_numbers_are_refused_with_the_limit_named() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let simulate = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> =
            ["simulate", "--order", "3", "--x0", "3,2,2", "--out", out].iter().map(|s| s.to_string()).collect();
        if !extra.contains(&"--t-end") {
            v.extend(["--t-end".to_string(), "1".to_string()]);
        }
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let sweep = |extra: &[&str]| -> Vec<String> {
        let mut v: Vec<String> =
            ["sweep", "--order", "4", "--x0", "0.5,1,0.1,0.5", "--vary", "x4"].iter().map(|s| s.to_string()).collect();
        for flag in ["--from", "--to"] {
            if !extra.contains(&flag) {
                v.extend([flag.to_string(), if flag == "--from" { "0.5" } else { "2" }.to_string()]);
            }
        }
        v.extend(extra.iter().map(|s| s.to_string()));
        v
    };
    let x0_200 = vec!["0.1"; 200].join(",");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            simulate(&["--t-end", "1e9"]),
            "--t-end 1000000000 with --dt-out 0.01 gives 100000000001 rows of trajectory.csv; at most 10000000",
        ),
        (simulate(&["--dt-out", "1e-9"]), "--dt-out 1e-9 gives 1000000001 rows of trajectory.csv; at most 10000000"),
        (simulate(&["--t-end", "1e300"]), "--t-end 1e300 with --dt-out 0.01 gives 1.00e302 rows of trajectory.csv"),
        (
            vec!["simulate", "--order", "200", "--x0", &x0_200, "--t-end", "1e4", "--out", out]
                .into_iter()
                .map(String::from)
                .collect(),
            "gives 1000001 rows of 205 numbers in trajectory.csv; at most 100000000 numbers",
        ),
        (simulate(&["--noise", "0.1", "--step", "1e-300"]), "RK4 steps per hold interval; at most 100000"),
        (simulate(&["--noise", "0.1", "--t-end", "1e9"]), "--t-end 1000000000 with --step 0.001 is"),
        (simulate(&["--noise", "0.1", "--t-end", "1e9"]), "RK4 steps; at most 100000000"),
        (simulate(&["--noise", "1e308"]), "--noise must be at most"),
        (sweep(&["--scan", "100000000000"]), "--scan must be in 2..=100000, got 100000000000"),
        (sweep(&["--scan", "1"]), "--scan must be in 2..=100000, got 1"),
        (
            // Ran without end before: the bracket stops shrinking at one unit in the last place.
            sweep(&["--gamma", "0.5", "--beta", "0.5", "--resolution", "1e-20", "--t-end", "5"]),
            "--resolution must be at least 1.7763568394002505e-15 on [0.5, 2]",
        ),
        (
            sweep(&["--budget", "1e9", "--t-end", "1e9"]),
            "--budget 1000000000 with --check-every 0.5 is 2000000000 class checks per run",
        ),
        (sweep(&["--budget", "500", "--t-end", "400"]), "--budget 500 is beyond --t-end 400"),
        // extreme magnitudes in messages: short, not 300 digits
        (sweep(&["--budget", "1e308", "--t-end", "10"]), "error: --budget 1e308 is beyond --t-end 10: "),
        (
            simulate(&["--noise", "0.1", "--noise-dt", "1e-300"]),
            "--step must be in (0, --noise-dt = 1e-300], got 0.001",
        ),
        (simulate(&["--t-end", "-5e-324"]), "--t-end must be > 0, got -5e-324"),
        // a flag that would be ignored is refused: without --noise the run is adaptive
        (simulate(&["--step", "0"]), "required arguments were not provided: --noise"),
        (simulate(&["--noise-dt", "0.5"]), "required arguments were not provided: --noise"),
        (sweep(&["--budget", "-1"]), "--budget must be > 0, got -1"),
        (sweep(&["--check-every", "1e-9"]), "class checks per run; at most 10000000"),
        (sweep(&["--from", "-1e308", "--to", "1e308"]), "the interval must be finite"),
        (
            sweep(&[
                "--grid",
                "gamma",
                "--grid-from",
                "1",
                "--grid-to",
                "2",
                "--steps",
                "4294967296",
                "--grid-steps",
                "4294967296",
                "--out",
                out,
            ]),
            "at most 1000000 cells, got 4294967296 x 4294967296",
        ),
        (
            sweep(&["--grid", "gamma", "--grid-from", "1", "--grid-to", "2", "--budget", "1e9", "--out", out]),
            "--budget 1000000000 with --check-every 0.5 is 2000000000 class checks per run",
        ),
    ];
    for (args, needle) in &cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = sim(&a);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{a:?}: one line, got {err:?}");
        assert!(err.starts_with("error: ") && err.contains(needle), "{a:?}: expected {needle:?} in {err}");
        assert!(stdout(&o).is_empty(), "{a:?}: refused before running: {}", stdout(&o));
    }
    assert!(files(dir.path()).is_empty(), "nothing was written");
}

fn mode(path: &Path) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    std::fs::metadata(path).unwrap().permissions().mode() & 0o7777
}

/// For the numeric subcommands: an output that exists and
/// is not a regular file (a directory, a FIFO) is refused before the run and
/// nothing is written (a FIFO stays a FIFO); a new file follows the umask.
#[test]
fn numeric_outputs_are_all_or_nothing_and_follow_the_umask() {
    use std::os::unix::fs::FileTypeExt;
    let simulate = |out: &str| -> Vec<String> {
        ["simulate", "--order", "3", "--gamma", "5", "--beta", "0.5", "--x0", "3,2,2", "--t-end", "1", "--out", out]
            .iter()
            .map(|s| s.to_string())
            .collect()
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    std::fs::create_dir(dir.path().join("trajectory.svg")).unwrap();
    let fifo = dir.path().join("trajectory.png");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let grid = [
        "sweep",
        "--order",
        "4",
        "--x0",
        "0.5,1,0.1,0.5",
        "--vary",
        "x4",
        "--from",
        "0.5",
        "--to",
        "2",
        "--grid",
        "gamma",
        "--grid-from",
        "1",
        "--grid-to",
        "2",
        "--out",
        out,
    ];
    std::fs::create_dir(dir.path().join("sweep.png")).unwrap();
    let report = dir.path().join("report.md");
    assert!(Command::new("mkfifo").arg(&report).status().unwrap().success());
    let cases: Vec<(Vec<String>, &str)> = vec![
        (simulate(out), "trajectory.svg: is a directory"),
        (grid.iter().map(|s| s.to_string()).collect(), "sweep.png: is a directory"),
        (vec!["experiments".into(), "--out".into(), out.into()], "report.md: is not a regular file (a FIFO)"),
    ];
    for (args, needle) in &cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = sim(&a);
        let err = stderr(&o);
        let before = ["report.md", "sweep.png", "trajectory.png", "trajectory.svg"];
        assert_eq!(files(dir.path()), before, "{a:?}: nothing written: {err}");
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{a:?}: {err:?}");
        assert!(err.contains(needle), "{a:?}: expected {needle:?} in {err}");
        assert!(stdout(&o).is_empty(), "{a:?}: refused before running");
    }
    std::fs::remove_dir(dir.path().join("trajectory.svg")).unwrap();
    let o = sim(&simulate(out).iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(o.status.code(), Some(2), "the FIFO is refused too: {}", stderr(&o));
    assert!(stderr(&o).contains("trajectory.png: is not a regular file (a FIFO)"), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo(), "still a FIFO");
    assert!(std::fs::symlink_metadata(&report).unwrap().file_type().is_fifo(), "still a FIFO");
    assert_eq!(files(dir.path()), ["report.md", "sweep.png", "trajectory.png"], "nothing written");

    let fresh = tempfile::tempdir().unwrap();
    let o = Command::new("sh")
        .arg("-c")
        .arg("umask 027; exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_designer-sim"))
        .args(simulate(fresh.path().to_str().unwrap()))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    for name in ["trajectory.csv", "trajectory.svg", "trajectory.png"] {
        assert_eq!(mode(&fresh.path().join(name)), 0o640, "{name}: 0666 & !umask");
    }
}
