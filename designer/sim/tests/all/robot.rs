//! Wheeled robots in the plane: `designer-sim simulate --robot …` and
//! `parking`, and the closed loops through the library: the certified
//! Lyapunov function never increases along a parking run, the baselines park.

use std::path::Path;
use std::process::{Command, Output};

use designer_common::RobotKind;
use designer_sim::robot::integrate::run;
use designer_sim::robot::reference::{Gains, lyapunov};
use designer_sim::robot::summary::{PARKED, summarize, time_within};
use designer_sim::robot::{UnicycleLaw, Vehicle, epd};

fn sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_designer-sim")).args(args).output().expect("run designer-sim")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

fn rows(dir: &Path) -> (String, Vec<Vec<f64>>) {
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap().to_string();
    (header, lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect())
}

#[test]
fn unicycle_run_writes_csv_pictures_and_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = sim(&[
        "simulate", "--robot", "unicycle", "--gamma", "1", "--beta", "0", "--pose", "1,1,0.5", "--t-end", "200",
        "--out", out,
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(files(dir.path()), ["trajectory.csv", "trajectory.png", "trajectory.svg"]);
    let (header, rows) = rows(dir.path());
    assert_eq!(header, "t,x,y,theta,v,omega");
    assert_eq!(&rows[0][..4], &[0.0, 1.0, 1.0, 0.5]);
    let last = rows.last().unwrap();
    assert_eq!(last[0], 200.0);
    let ratio = last[1].hypot(last[2]) / 2f64.sqrt();
    // `docs/robots.md` states this factor (0.0506).
    assert!(ratio > 0.03 && ratio < 0.07, "final / initial distance {ratio}");
    let stdout = text(&o.stdout);
    for needle in
        ["final pose error", "distance ratio", "= 0.0506", "path length", "peak |v|", "within 1 cm, 1 deg  not reached"]
    {
        assert!(stdout.contains(needle), "summary shows {needle}: {stdout}");
    }
    let png = std::fs::read(dir.path().join("trajectory.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let svg = std::fs::read_to_string(dir.path().join("trajectory.svg")).unwrap();
    assert!(svg.contains("in the plane") && svg.contains("polygon"), "outlines are drawn");
}

#[test]
fn car_and_trailer_headers_and_poses() {
    for (args, header, pose) in [
        (
            vec!["--robot", "car", "--wheelbase", "0.5", "--pose", "1,-0.5,0.3,-0.2"],
            "t,x,y,theta,phi,v,omega",
            vec![1.0, -0.5, 0.3, -0.2],
        ),
        (
            vec!["--robot", "car-trailer", "--wheelbase", "0.5", "--hitch", "0.8", "--pose", "1,1,0.3,0.1,0.2"],
            "t,x,y,theta,phi,theta1,v,omega",
            vec![1.0, 1.0, 0.3, 0.1, 0.2],
        ),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let mut a = vec!["simulate", "--t-end", "3", "--out", dir.path().to_str().unwrap()];
        a.extend(args);
        let o = sim(&a);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let (h, rows) = rows(dir.path());
        assert_eq!(h, header);
        assert_eq!(rows[0][1..=pose.len()], pose[..]);
        assert_eq!(rows.len(), 301);
        assert!(rows.iter().all(|r| r.len() == pose.len() + 3 && r.iter().all(|v| v.is_finite())));
    }
}

#[test]
fn baselines_park_from_the_command_line() {
    for law in ["park-kuipers", "aicardi"] {
        let dir = tempfile::tempdir().unwrap();
        let o = sim(&[
            "simulate",
            "--robot",
            "unicycle",
            "--law",
            law,
            "--pose",
            "-1,0.5,0.3",
            "--t-end",
            "60",
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
        let (_, rows) = rows(dir.path());
        let last = rows.last().unwrap();
        assert!(last[1].hypot(last[2]) < 0.01 && last[3].abs() < 1f64.to_radians(), "{law}: {last:?}");
        assert!(!text(&o.stdout).contains("within 1 cm, 1 deg  not reached"), "{law}");
    }
}

/// Bad input: one line naming the flag, exit 2, nothing written.
#[test]
fn bad_robot_input_is_one_line_exit_2_and_nothing_written() {
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--robot", "unicycle", "--pose", "1,1"], "--pose has 2 entries but --robot unicycle takes 3 (x,y,theta)"),
        (vec!["--robot", "unicycle", "--pose", "1,1,0.5,2"], "--pose has 4 entries"),
        (vec!["--robot", "unicycle", "--pose", "1,NaN,0.5"], "--pose entry y must be a finite number, got NaN"),
        (vec!["--robot", "unicycle", "--pose", "1,1,inf"], "--pose entry theta must be a finite number, got inf"),
        (vec!["--robot", "unicycle", "--pose", "1,x,0.5"], "`x` is not a number"),
        (vec!["--robot", "car", "--wheelbase", "1", "--pose", "0,0,2,0"], "|theta| must be < pi/2"),
        (vec!["--robot", "car", "--wheelbase", "1", "--pose", "0,0,0,-1.6"], "|phi| must be < pi/2"),
        (
            vec!["--robot", "car-trailer", "--wheelbase", "1", "--hitch", "1", "--pose", "0,0,1,0,-1"],
            "|theta - theta1| must be < pi/2",
        ),
        (
            vec!["--robot", "car", "--wheelbase", "0", "--pose", "0,0,0,0"],
            "--wheelbase must be a finite number > 0, got 0",
        ),
        (
            vec!["--robot", "car", "--wheelbase", "-1", "--pose", "0,0,0,0"],
            "--wheelbase must be a finite number > 0, got -1",
        ),
        (vec!["--robot", "car", "--wheelbase", "NaN", "--pose", "0,0,0,0"], "--wheelbase must be a finite number > 0"),
        (vec!["--robot", "car", "--pose", "0,0,0,0"], "--robot car needs --wheelbase"),
        (
            vec!["--robot", "car-trailer", "--wheelbase", "1", "--hitch", "0", "--pose", "0,0,0,0,0"],
            "--hitch must be a finite number > 0, got 0",
        ),
        (
            vec!["--robot", "car-trailer", "--wheelbase", "1", "--pose", "0,0,0,0,0"],
            "--robot car-trailer needs --hitch",
        ),
        (vec!["--robot", "truck", "--pose", "0,0,0"], "invalid value 'truck' for '--robot <MODEL>'"),
        (
            vec!["--robot", "unicycle", "--pose", "0,0,0", "--wheelbase", "1"],
            "--wheelbase does not apply to --robot unicycle",
        ),
        (vec!["--robot", "car", "--wheelbase", "1", "--pose", "0,0,0,0", "--law", "aicardi"], "--law does not apply"),
        (vec!["--robot", "unicycle", "--pose", "1,1,0", "--gamma", "0"], "--gamma must be > 0, got 0"),
        (vec!["--robot", "unicycle", "--pose", "1,1,0", "--beta", "-1"], "--beta must be >= 0"),
        (vec!["--robot", "unicycle"], "--pose"),
        (vec!["--pose", "1,1,0"], "--robot"),
        (vec!["--robot", "unicycle", "--pose", "1,1,0", "--order", "3"], "cannot be used with"),
        (vec!["--robot", "unicycle", "--pose", "1,1,0", "--controller", "pomet"], "cannot be used with"),
        (vec![], "required"),
    ];
    for (args, needle) in cases {
        let dir = tempfile::tempdir().unwrap();
        let mut a = vec!["simulate", "--t-end", "1", "--out", dir.path().to_str().unwrap()];
        a.extend(&args);
        let o = sim(&a);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
        assert!(err.starts_with("error: ") && err.contains(needle), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
        assert!(files(dir.path()).is_empty(), "{args:?}: nothing written");
    }
}

/// A run the law refuses at its first sample (an overflow) is exit 1 with
/// one line saying why, nothing written; a comparison says it once for all
/// its runs (these crashed with an index out of bounds, exit 3).
#[test]
fn a_run_refused_at_its_first_sample_is_one_line_exit_1() {
    fn simulate(args: &[&'static str]) -> Vec<&'static str> {
        [&["simulate", "--t-end", "1"][..], args].concat()
    }
    fn parking(args: &[&'static str]) -> Vec<&'static str> {
        [&["parking", "--count", "4", "--t-end", "1"][..], args].concat()
    }
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (simulate(&["--robot", "unicycle", "--pose", "0,0,1e300"]), "error: the run stopped before its first sample: "),
        (
            simulate(&["--robot", "unicycle", "--pose", "1e300,1e300,0"]),
            "error: the run stopped before its first sample: ",
        ),
        (
            simulate(&["--robot", "car-trailer", "--pose", "1,1,0,0,0", "--wheelbase", "1", "--hitch", "5e-324"]),
            "error: the run stopped before its first sample: ",
        ),
        (
            parking(&["--gamma", "1e308"]),
            "error: 6 of 28 runs stopped before their first sample (the first: epd from start 1: ",
        ),
        (
            parking(&["--robot", "car", "--wheelbase", "5e-324"]),
            "error: 1 of 6 runs stopped before their first sample (the first: epd-park from start 5: ",
        ),
    ];
    for (args, start) in cases {
        let dir = tempfile::tempdir().unwrap();
        let mut a = args.clone();
        a.extend(["--out", dir.path().to_str().unwrap()]);
        let o = sim(&a);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
        assert!(err.starts_with(start) && err.trim_end().ends_with("nothing written"), "{args:?}: {err}");
        assert!(files(dir.path()).is_empty(), "{args:?}: nothing written");
    }
}

#[test]
fn the_chained_form_still_needs_order_with_x0() {
    let dir = tempfile::tempdir().unwrap();
    for (args, needle) in [
        (vec!["--order", "3"], "--x0"),
        (vec!["--x0", "1,2,3"], "--order"),
        (vec!["--order", "3", "--x0", "1,2"], "--x0 has 2 entries but --order is 3"),
    ] {
        let mut a = vec!["simulate", "--t-end", "1", "--out", dir.path().to_str().unwrap()];
        a.extend(&args);
        let o = sim(&a);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains(needle), "{args:?}: {}", text(&o.stderr));
    }
    let o = sim(&["sweep", "--x0", "1,1,1", "--vary", "x1", "--from", "0", "--to", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("--order"), "sweep still requires --order: {}", text(&o.stderr));
    assert!(files(dir.path()).is_empty());
}

/// Along every parking run of each robot, the certified `V(z(q(t)))` never
/// increases (up to integration error), and ends below where it started.
#[test]
fn the_certified_lyapunov_function_never_increases_along_parking_runs() {
    let gains = Gains { gamma: 1.0, beta: 0.0 };
    for kind in RobotKind::ALL {
        let (robot, poses): (Vehicle, Vec<Vec<f64>>) = match kind {
            RobotKind::Unicycle => (
                Vehicle::Unicycle,
                vec![vec![1.0, 1.0, 0.5], vec![-1.5, 0.3, 3.0], vec![0.2, -1.8, -2.5], vec![2.0, 0.0, 0.0]],
            ),
            RobotKind::Car => {
                (Vehicle::Car { wheelbase: 0.5 }, vec![vec![1.0, -0.5, 0.3, -0.2], vec![-0.5, 0.5, -1.0, 0.8]])
            }
            RobotKind::CarTrailer => (
                Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 },
                vec![vec![1.0, 1.0, 0.3, 0.1, 0.2], vec![0.0, -0.5, -0.4, 0.5, 0.3]],
            ),
        };
        assert_eq!(robot.kind(), kind);
        let law = epd(robot, gains);
        for q0 in poses {
            let r = run(robot, &law, &q0, 30.0, 0.01, Default::default());
            assert!(r.stop.is_none(), "{} from {q0:?}: {:?}", robot.name(), r.stop);
            let v: Vec<f64> = r.rows.iter().map(|row| lyapunov(robot, &row.q, gains).unwrap()).collect();
            for (k, w) in v.windows(2).enumerate() {
                assert!(
                    w[1] <= w[0] * (1.0 + 1e-9) + 1e-15,
                    "{} from {q0:?}: V rose from {} to {} at t = {}",
                    robot.name(),
                    w[0],
                    w[1],
                    r.rows[k + 1].t
                );
            }
            assert!(v.last().unwrap() < &v[0], "{} from {q0:?}", robot.name());
        }
    }
}

#[test]
fn the_baselines_park_and_epd_approaches() {
    let gains = Gains { gamma: 1.0, beta: 0.0 };
    for law in [UnicycleLaw::ParkKuipers, UnicycleLaw::Aicardi] {
        for q0 in [[-1.0, 0.0, 0.0], [1.0, 1.0, 0.5], [0.0, -1.5, 2.5]] {
            let r = run(
                Vehicle::Unicycle,
                &law.law(gains).expect("a law of the pose"),
                &q0,
                60.0,
                0.01,
                Default::default(),
            );
            assert!(time_within(&r, PARKED).is_some(), "{} from {q0:?}: {:?}", law.name(), r.rows.last());
        }
    }
    let r = run(
        Vehicle::Unicycle,
        &UnicycleLaw::Epd.law(gains).expect("a law of the pose"),
        &[1.0, 1.0, 0.5],
        60.0,
        0.01,
        Default::default(),
    );
    let s = summarize(&r).expect("rows");
    assert!(s.final_distance < 0.2 * s.initial_distance && s.parked.is_none(), "{s:?}");
}

#[test]
fn parking_writes_the_table_and_refuses_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let o = sim(&["parking", "--out", out, "--t-end", "60", "--count", "2"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(files(dir.path()), ["parking.csv", "parking.md", "parking.png", "parking.svg"]);
    let csv = std::fs::read_to_string(dir.path().join("parking.csv")).unwrap();
    assert_eq!(csv.lines().count(), 21, "a header and 4 laws x (3 aligned + 2 seeded poses)");
    let md = std::fs::read_to_string(dir.path().join("parking.md")).unwrap();
    assert!(md.contains("| park-kuipers | 5/5 |") && md.contains("| aicardi | 5/5 |"), "{md}");
    assert!(md.contains("| epd-park | 5/5 |"), "epd-park parks from the aligned starts too: {md}");
    for (args, needle) in
        [(vec!["--count", "0"], "--count must be in 1..=1000, got 0"), (vec!["--t-end", "-1"], "--t-end must be > 0")]
    {
        let empty = tempfile::tempdir().unwrap();
        let mut a = vec!["parking", "--out", empty.path().to_str().unwrap()];
        a.extend(args);
        let o = sim(&a);
        assert_eq!(o.status.code(), Some(2));
        assert!(text(&o.stderr).contains(needle), "{}", text(&o.stderr));
        assert!(files(empty.path()).is_empty());
    }
}
