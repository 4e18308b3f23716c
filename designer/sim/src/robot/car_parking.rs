//! The car's (and the car-with-trailer's) parking comparison: from the same
//! start poses, `epd-park` ([`park::run`] with [`Park::defaults`]) against
//! the homogeneous time-varying baseline ([`HomogeneousCar`], the car only),
//! both beside the Reeds–Shepp length of the start pose (the shortest path
//! of a car with the turning radius `ρ = L / tan φ_max`,
//! [`reeds_shepp::shortest`]; with a trailer, of the tractor to its goal
//! `(d, 0, 0)`: a lower bound, the trailer only adds constraints).
//!
//! Both controllers run at 100 Hz with `|v| ≤ 1 m/s` and `|ψ| ≤ 1 rad/s`
//! and stop in the same set, `epd-park`'s stop box for 5 cm and 2°
//! ([`park::stop_box`]); the *time* is when they stop there. `epd-park`
//! keeps `|φ| ≤ φ_max`, so its path is at least the Reeds–Shepp length to
//! where it stops; the baseline does not plan for `φ_max`, so the table
//! gives its peak `|φ|` (its own turning radius is `L / tan(peak |φ|)`).

use rayon::prelude::*;

use super::homogeneous::{self, HomogeneousCar};
use super::integrate::RobotRun;
use super::model::Vehicle;
use super::park::{self, Park};
use super::reeds_shepp;
use super::summary::{NotStarted, Unstarted, cusps, summarize};
use crate::simulate::summary::median;

/// Seed of the random start poses.
pub const SEED: u64 = 22;

/// The start poses: `(−2, 0, 0, 0)` (behind the goal, aligned),
/// `(0, 1, 0, 0)` (beside it, parallel), then `count` seeded poses on a ring
/// of radius 1–2 m around the goal (uniform radius and bearing), heading
/// uniform in `(−1.2, 1.2)`, wheels straight.
pub fn poses(count: usize, seed: u64) -> Vec<[f64; 4]> {
    robot_poses(Vehicle::Car { wheelbase: 1.0 }, count, seed).into_iter().map(|q| [q[0], q[1], q[2], q[3]]).collect()
}

/// [`poses`] for `robot` (a car or a car with trailer): with a trailer, the
/// ring is around the tractor's goal `(d, 0)`, the trailer's heading uniform
/// in `(−1, 1)` and the hitch angle in `(−0.5, 0.5)`; the aligned starts are
/// `(d − 2, 0, 0, 0, 0)` and `(d, 1, 0, 0, 0)`.
pub fn robot_poses(robot: Vehicle, count: usize, seed: u64) -> Vec<Vec<f64>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let d = match robot {
        Vehicle::CarTrailer { hitch, .. } => hitch,
        _ => 0.0,
    };
    let trailer = matches!(robot, Vehicle::CarTrailer { .. });
    let aligned = |x: f64, y: f64| if trailer { vec![d + x, y, 0.0, 0.0, 0.0] } else { vec![x, y, 0.0, 0.0] };
    let mut out = vec![aligned(-2.0, 0.0), aligned(0.0, 1.0)];
    out.extend((0..count).map(|_| {
        let r: f64 = rng.random_range(1.0..2.0);
        let bearing: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let (x, y) = (d + r * bearing.cos(), r * bearing.sin());
        if trailer {
            let theta1: f64 = rng.random_range(-1.0..1.0);
            vec![x, y, theta1 + rng.random_range(-0.5..0.5), 0.0, theta1]
        } else {
            vec![x, y, rng.random_range(-1.2..1.2), 0.0]
        }
    }));
    out
}

/// What one controller did from one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// Length of the path of `(x, y)` (m).
    pub path_length: f64,
    /// When it stopped in the stop box (s); `None`: not by the horizon.
    pub time: Option<f64>,
    /// `max |φ|` over the run (rad).
    pub peak_steer: f64,
    /// Sign changes of `v`.
    pub cusps: usize,
    /// The last pose.
    pub final_pose: Vec<f64>,
    /// When and why the run ended early (outside the domain).
    pub stop: Option<(f64, String)>,
}

impl Drive {
    fn of(run: &RobotRun, stopped: bool) -> Result<Drive, NotStarted> {
        let s = summarize(run)?;
        Ok(Drive {
            path_length: s.path_length,
            time: stopped.then_some(s.t_final),
            peak_steer: run.rows.iter().map(|r| r.q[3].abs()).fold(0.0, f64::max),
            cusps: cusps(run),
            final_pose: s.final_pose,
            stop: s.stop,
        })
    }
}

/// One start pose of the comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The start pose (`(x, y, θ, φ)`, with a trailer `(x, y, θ0, φ, θ1)`).
    pub pose: Vec<f64>,
    /// The Reeds–Shepp length from `(x, y, θ)` to the goal (m).
    pub reeds_shepp: f64,
    /// `epd-park`.
    pub park: Drive,
    /// The homogeneous baseline (the car only).
    pub baseline: Option<Drive>,
}

/// The comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// The robot (a car or a car with trailer).
    pub robot: Vehicle,
    /// The car's wheelbase `L` (m).
    pub wheelbase: f64,
    /// `ρ = L / tan φ_max` (m).
    pub radius: f64,
    /// The horizon of every run (s).
    pub t_end: f64,
    /// The baseline (its gains).
    pub baseline: HomogeneousCar,
    /// Pose by pose.
    pub entries: Vec<Entry>,
}

/// Runs `epd-park` and the baseline from every pose (in parallel), to at
/// most `t_end`; [`Unstarted`] when a law refuses a start pose.
pub fn compare(wheelbase: f64, poses: &[[f64; 4]], t_end: f64) -> Result<Comparison, Unstarted> {
    let poses: Vec<Vec<f64>> = poses.iter().map(|p| p.to_vec()).collect();
    compare_robot(Vehicle::Car { wheelbase }, &poses, t_end)
}

/// [`compare`] for a car or a car with trailer (no baseline with a trailer).
pub fn compare_robot(robot: Vehicle, poses: &[Vec<f64>], t_end: f64) -> Result<Comparison, Unstarted> {
    let (wheelbase, goal) = match robot {
        Vehicle::Car { wheelbase } => (wheelbase, [0.0; 3]),
        Vehicle::CarTrailer { wheelbase, hitch } => (wheelbase, [hitch, 0.0, 0.0]),
        Vehicle::Unicycle => panic!("the unicycle has its own comparison (parking.rs)"),
    };
    let defaults = Park::defaults(robot);
    let radius = wheelbase / defaults.limits.steer.tan();
    let baseline = HomogeneousCar::new(wheelbase);
    let car = matches!(robot, Vehicle::Car { .. });
    let entries = poses
        .par_iter()
        .enumerate()
        .map(|(index, pose)| {
            let (parked, modes) = park::run(robot, defaults, pose, t_end);
            let stopped = parked.stop.is_none() && modes.last() == Some(&"hold");
            let park = Drive::of(&parked, stopped).map_err(|e| ("epd-park".to_string(), index, e))?;
            let baseline = match car {
                false => None,
                true => {
                    let driven = homogeneous::run(&baseline, pose, t_end, Some(defaults.tolerance));
                    let stopped = driven.stop.is_none() && driven.rows.last().is_some_and(|r| r.u == [0.0, 0.0]);
                    Some(Drive::of(&driven, stopped).map_err(|e| ("the homogeneous law".to_string(), index, e))?)
                }
            };
            let reeds_shepp = reeds_shepp::shortest([pose[0], pose[1], pose[2]], goal, radius).length;
            Ok(Entry { pose: pose.clone(), reeds_shepp, park, baseline })
        })
        .collect();
    let entries = Unstarted::collect(entries)?;
    Ok(Comparison { robot, wheelbase, radius, t_end, baseline, entries })
}

fn time(t: Option<f64>) -> String {
    t.map_or_else(|| "not parked".into(), |t| format!("{t:.2}"))
}

impl Comparison {
    /// The table, with its definitions and the medians of the ratios.
    pub fn markdown(&self) -> String {
        let trailer = matches!(self.robot, Vehicle::CarTrailer { .. });
        let (what, goal) = if trailer {
            ("Car with trailer parking: epd-park, beside Reeds–Shepp", "the tractor's goal (d, 0, 0)")
        } else {
            ("Car parking: epd-park against the homogeneous time-varying law, beside Reeds–Shepp", "the goal")
        };
        let baseline =
            if trailer { "none (the homogeneous law is for the car)".to_string() } else { self.baseline.describe() };
        let pose = if trailer { "(x, y, θ0, φ, θ1)" } else { "(x, y, θ, φ)" };
        let mut out = format!(
            "# {what}\n\nWheelbase L = {} m, |v| ≤ 1 m/s, |ψ| ≤ 1 rad/s, 100 Hz; both stop in epd-park's stop box for 5 cm \
             and 2° (the time is when), horizon {} s. Reeds–Shepp: the shortest path from (x, y, θ) to {goal} for \
             the turning radius ρ = L / tan 0.6 = {:.4} m. Baseline: {baseline}. A ratio path / RS below 1: the run \
             stopped up to 5 cm short of the goal.\n\n| start {pose} | Reeds–Shepp (m) | epd-park path (m) | / RS | \
             time (s) | cusps | baseline path (m) | / RS | time (s) | cusps | baseline peak \\|φ\\| (rad) |\n\
             |---|---|---|---|---|---|---|---|---|---|---|\n",
            self.wheelbase, self.t_end, self.radius,
        );
        for e in &self.entries {
            let start: Vec<String> = e.pose.iter().map(|v| format!("{v:.2}")).collect();
            let base = match &e.baseline {
                Some(b) => format!(
                    "{:.3} | {:.2} | {} | {} | {:.3}",
                    b.path_length,
                    b.path_length / e.reeds_shepp,
                    time(b.time),
                    b.cusps,
                    b.peak_steer
                ),
                None => "— | — | — | — | —".into(),
            };
            out.push_str(&format!(
                "| ({}) | {:.3} | {:.3} | {:.2} | {} | {} | {base} |\n",
                start.join(", "),
                e.reeds_shepp,
                e.park.path_length,
                e.park.path_length / e.reeds_shepp,
                time(e.park.time),
                e.park.cusps,
            ));
        }
        let ratio = |f: &dyn Fn(&Entry) -> Option<f64>| median(&self.entries.iter().filter_map(f).collect::<Vec<_>>());
        let show = |m: Option<f64>| m.map_or_else(|| "—".into(), |m| format!("{m:.2}"));
        let parked = self.entries.iter().filter(|e| e.park.time.is_some()).count();
        let times: Vec<f64> = self.entries.iter().filter_map(|e| e.park.time).collect();
        out.push_str(&format!(
            "\nepd-park parked {parked} of {} (median time {} s, longest {} s). Median path / Reeds–Shepp: epd-park {}, \
             baseline {}.\n",
            self.entries.len(),
            show(median(&times)),
            show(times.iter().copied().reduce(f64::max)),
            show(ratio(&|e| Some(e.park.path_length / e.reeds_shepp))),
            show(ratio(&|e| e.baseline.as_ref().map(|b| b.path_length / e.reeds_shepp))),
        ));
        out
    }

    /// One row per pose (the baseline's columns empty with a trailer).
    pub fn csv(&self) -> String {
        let trailer = matches!(self.robot, Vehicle::CarTrailer { .. });
        let start = if trailer { "x0,y0,theta0,phi0,theta1" } else { "x0,y0,theta0,phi0" };
        let mut out = format!(
            "{start},reeds_shepp,park_path,park_time,park_peak_phi,park_cusps,baseline_path,baseline_time,\
             baseline_peak_phi,baseline_cusps\n"
        );
        let t = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
        for e in &self.entries {
            let p: Vec<String> = e.pose.iter().map(f64::to_string).collect();
            let b = e.baseline.as_ref().map_or_else(
                || ",,,".to_string(),
                |b| format!("{},{},{},{}", b.path_length, t(b.time), b.peak_steer, b.cusps),
            );
            out.push_str(&format!(
                "{},{},{},{},{},{},{b}\n",
                p.join(","),
                e.reeds_shepp,
                e.park.path_length,
                t(e.park.time),
                e.park.peak_steer,
                e.park.cusps,
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Reeds–Shepp length from the start to where the run ended, for
    /// the radius `L / tan(peak |φ|)` (a lower bound of the path driven).
    fn bound(pose: &[f64], drive: &Drive, wheelbase: f64) -> f64 {
        let q = &drive.final_pose;
        reeds_shepp::shortest([pose[0], pose[1], pose[2]], [q[0], q[1], q[2]], wheelbase / drive.peak_steer.tan())
            .length
    }

    #[test]
    fn three_poses_both_park_and_no_path_beats_reeds_shepp() {
        let all = poses(1, SEED);
        let cmp = compare(0.5, &all, 120.0).expect("every run starts");
        assert_eq!(cmp.entries.len(), 3);
        assert!((cmp.radius - 0.5 / 0.6f64.tan()).abs() < 1e-15);
        // (−2, 0, 0): straight back to the goal.
        assert!((cmp.entries[0].reeds_shepp - 2.0).abs() < 1e-12);
        for e in &cmp.entries {
            let baseline = e.baseline.as_ref().expect("the car has a baseline");
            assert!(e.park.time.is_some() && baseline.time.is_some(), "{e:?}");
            assert!(e.park.peak_steer <= 0.6, "{e:?}");
            for drive in [&e.park, baseline] {
                // (A car that hardly steers can hardly turn: the bound's radius
                // L / tan(peak) would magnify the integration error.)
                if drive.peak_steer > 1e-3 {
                    let b = bound(&e.pose, drive, cmp.wheelbase);
                    assert!(drive.path_length >= b * (1.0 - 1e-4), "{e:?}: {} < {b}", drive.path_length);
                }
            }
            assert!(e.park.path_length >= e.reeds_shepp - 0.1, "within 5 cm of the goal, from farther than RS");
        }
        let csv = cmp.csv();
        assert_eq!(csv.lines().count(), 4);
        assert!(csv.starts_with("x0,y0,theta0,phi0,reeds_shepp,park_path,park_time,"));
        let md = cmp.markdown();
        assert_eq!(md.lines().filter(|l| l.starts_with("| (")).count(), 3, "{md}");
        assert!(md.contains("Median path / Reeds–Shepp"), "{md}");
    }

    #[test]
    fn a_trailer_parks_from_its_aligned_starts_beside_the_tractor_s_reeds_shepp() {
        let trailer = Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 };
        let all = robot_poses(trailer, 0, SEED);
        assert_eq!(all, vec![vec![-1.2, 0.0, 0.0, 0.0, 0.0], vec![0.8, 1.0, 0.0, 0.0, 0.0]]);
        let cmp = compare_robot(trailer, &all, 120.0).expect("every run starts");
        // straight behind: the tractor drives 2 m, the shortest path
        assert!((cmp.entries[0].reeds_shepp - 2.0).abs() < 1e-12);
        for e in &cmp.entries {
            assert!(e.park.time.is_some() && e.baseline.is_none(), "{e:?}");
            assert!(e.park.path_length >= e.reeds_shepp - 0.1);
        }
        assert!(cmp.csv().starts_with("x0,y0,theta0,phi0,theta1,reeds_shepp,"));
        assert!(cmp.markdown().contains("| — | — |"));
    }

    #[test]
    #[ignore = "a measurement (run with --release --ignored --nocapture)"]
    fn the_twelve_poses() {
        let cmp = compare(0.5, &poses(10, SEED), 120.0).expect("every run starts");
        println!("{}", cmp.markdown());
        println!("{}", cmp.csv());
    }
}
