//! The unicycle parking comparison: EPD IDA-PBC against Park–Kuipers and
//! Aicardi et al. ([`super::baselines`]) from the same seeded start poses —
//! on a ring of radius 1–2 m around the goal (uniform radius and bearing),
//! headings uniform in `(−π, π]` — each run to the same horizon and measured
//! the same way ([`super::summary`]). Written as `parking.csv` (one row per
//! law and pose), `parking.md` (a table per law, then per pose) and a
//! picture of the paths.

use rand::{Rng, SeedableRng};
use rayon::prelude::*;

use super::integrate::run;
use super::law::UnicycleLaw;
use super::model::Vehicle;
use super::reference::Gains;
use super::summary::{RobotSummary, Unstarted, reached, summarize};
use crate::Figure;
use crate::error::Error;
use crate::simulate::limits::value;
use crate::simulate::plot::{Curve, Panel, render};
use crate::simulate::summary::median;

/// At most this many start poses.
pub const MAX_POSES: usize = 1000;

/// The files of the comparison.
pub const FILES: [&str; 4] = ["parking.csv", "parking.md", "parking.svg", "parking.png"];

/// What to compare.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// Duration of every run (s).
    pub t_end: f64,
    /// Number of start poses.
    pub count: usize,
    /// Seed of the start poses.
    pub seed: u64,
    /// EPD gains (`β = 0`: park).
    pub gains: Gains,
    /// Output interval, the resolution of the measured times (s).
    pub dt_out: f64,
}

impl Default for Config {
    /// 12 poses, seed 14, horizon 2000 s, `γ = 1`, rows every 0.01 s.
    fn default() -> Self {
        Config { t_end: 2000.0, count: 12, seed: 14, gains: Gains { gamma: 1.0, beta: 0.0 }, dt_out: 0.01 }
    }
}

/// The aligned starts every comparison begins with: straight behind the
/// goal `(−2, 0, 0)`, beside it and parallel `(0, 1, 0)`, and pointing at it
/// with a heading error of 0.5 rad, `(−1.7552, −0.9589, 0.5)` — where the
/// EPD law's `z3 = x sin θ − y cos θ` is 0 or nearly.
pub const ALIGNED: [[f64; 3]; 3] = [[-2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.7552, -0.9589, 0.5]];

/// The start poses of `config`: the [`ALIGNED`] starts, then `count` seeded ones.
pub fn poses(config: &Config) -> Vec<[f64; 3]> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(config.seed);
    ALIGNED
        .into_iter()
        .chain((0..config.count).map(|_| {
            let r: f64 = rng.random_range(1.0..2.0);
            let bearing: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let heading = super::model::wrap(rng.random_range(-std::f64::consts::PI..std::f64::consts::PI));
            [r * bearing.cos(), r * bearing.sin(), heading]
        }))
        .collect()
}

/// One run of the comparison.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The law.
    pub law: UnicycleLaw,
    /// Index of the start pose.
    pub index: usize,
    /// The start pose.
    pub pose: [f64; 3],
    /// What it measured.
    pub summary: RobotSummary,
    /// The path `(x, y)`, thinned for the picture.
    pub path: Vec<(f64, f64)>,
}

/// The comparison.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// What was run.
    pub config: Config,
    /// Law by law, pose by pose.
    pub entries: Vec<Entry>,
    /// The laws in words.
    pub laws: Vec<(UnicycleLaw, String)>,
}

/// Runs every law from every pose (in parallel); [`Unstarted`] when a law
/// refuses a start pose.
pub fn compare(config: &Config) -> Result<Comparison, Unstarted> {
    let starts = poses(config);
    let jobs: Vec<(UnicycleLaw, usize)> =
        UnicycleLaw::ALL.iter().flat_map(|law| (0..starts.len()).map(move |i| (*law, i))).collect();
    let entries = jobs
        .par_iter()
        .map(|&(law, index)| {
            let pose = starts[index];
            let r = match law.law(config.gains) {
                Some(l) => run(Vehicle::Unicycle, &l, &pose, config.t_end, config.dt_out, Default::default()),
                None => super::park::run(Vehicle::Unicycle, park(config), &pose, config.t_end).0,
            };
            let path = thin_path(&r.rows, 2e-3);
            match summarize(&r) {
                Ok(summary) => Ok(Entry { law, index, pose, summary, path }),
                Err(e) => Err((law.name().to_string(), index, e)),
            }
        })
        .collect();
    let entries = Unstarted::collect(entries)?;
    let name = |l: &UnicycleLaw| match l.law(config.gains) {
        Some(law) => law.name().to_string(),
        None => super::park::describe(&park(config)),
    };
    let laws = UnicycleLaw::ALL.iter().map(|l| (*l, name(l))).collect();
    Ok(Comparison { config: *config, entries, laws })
}

/// `epd-park`'s tuning in the comparison: the unicycle's defaults (`|v| ≤
/// 0.5 m/s`, `|ω| ≤ 1 rad/s`, 100 Hz, cruise) with the comparison's `γ`.
fn park(config: &Config) -> super::park::Park {
    super::park::Park { gamma: config.gains.gamma, ..super::park::Park::defaults(Vehicle::Unicycle) }
}

/// The path `(x, y)` of `rows`, a point each time the robot has moved at
/// least `step` from the last point kept (and the last one), so the picture
/// follows the motion, not the clock.
pub fn thin_path(rows: &[super::integrate::RobotSample], step: f64) -> Vec<(f64, f64)> {
    let mut path: Vec<(f64, f64)> = Vec::new();
    for r in rows {
        let p = (r.q[0], r.q[1]);
        if path.last().is_none_or(|l| (p.0 - l.0).hypot(p.1 - l.1) >= step) {
            path.push(p);
        }
    }
    if let Some(r) = rows.last()
        && path.last() != Some(&(r.q[0], r.q[1]))
    {
        path.push((r.q[0], r.q[1]));
    }
    path
}

fn max(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(f64::NEG_INFINITY, f64::max)
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "—".into(), |v| format!("{v:.digits$}"))
}

impl Comparison {
    /// The entries of `law`, by pose.
    pub fn of(&self, law: UnicycleLaw) -> impl Iterator<Item = &Entry> {
        self.entries.iter().filter(move |e| e.law == law)
    }

    /// `parking.csv`.
    pub fn csv(&self) -> String {
        let mut out = String::from(
            "law,pose,x0,y0,theta0,parked,time_to_1cm_1deg,time_to_10cm_5deg,path_length,peak_speed,cusps,\
             final_distance,final_heading_deg,stopped\n",
        );
        for e in &self.entries {
            let s = &e.summary;
            let t = |v: Option<f64>| v.map_or_else(String::new, value);
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                e.law.name(),
                e.index + 1,
                value(e.pose[0]),
                value(e.pose[1]),
                value(e.pose[2]),
                s.parked.is_some(),
                t(s.parked),
                t(s.close),
                value(s.path_length),
                value(s.peak_speed),
                s.cusps,
                value(s.final_distance),
                value(s.final_heading.to_degrees()),
                s.stop.as_ref().map_or_else(String::new, |(t, why)| format!("\"at t = {}: {why}\"", value(*t))),
            ));
        }
        out
    }

    /// `parking.md`: a table per law, one per pose, and the definitions.
    pub fn markdown(&self) -> String {
        let c = &self.config;
        let n = c.count + ALIGNED.len();
        let mut out = format!(
            "# Unicycle parking: EPD and epd-park against Park–Kuipers and Aicardi\n\n{} aligned starts (poses 1–{}: \
             straight behind the goal, beside it, pointing at it with a heading error) and {} start poses on a ring \
             of radius 1–2 m around the goal (0, 0, heading 0), headings uniform in (−π, π], seed {}; every run {} s, \
             rows every {} s. epd-park runs within |v| ≤ 0.5 m/s, |ω| ≤ 1 rad/s at 100 Hz and stops when parked; \
             the other laws have no limits.\n\n",
            ALIGNED.len(),
            ALIGNED.len(),
            c.count,
            c.seed,
            c.t_end,
            c.dt_out
        );
        for (law, name) in &self.laws {
            out.push_str(&format!("- `{}`: {name}\n", law.name()));
        }
        out.push_str(
            "\n| law | parked (1 cm, 1°) | time to 1 cm, 1°: median of those parked / max (s) | within 10 cm, 5° | time to 10 cm, 5°: \
             median of those within / max (s) | path length: median / max (m) | peak speed: max (m/s) | cusps: total / max per run | \
             final distance: median / max (m) |\n|---|---|---|---|---|---|---|---|---|\n",
        );
        for (law, _) in &self.laws {
            let es: Vec<&Entry> = self.of(*law).collect();
            let parked: Vec<f64> = es.iter().filter_map(|e| e.summary.parked).collect();
            let close: Vec<f64> = es.iter().filter_map(|e| e.summary.close).collect();
            let all_parked = parked.len() == es.len();
            let all_close = close.len() == es.len();
            let lengths: Vec<f64> = es.iter().map(|e| e.summary.path_length).collect();
            let finals: Vec<f64> = es.iter().map(|e| e.summary.final_distance).collect();
            out.push_str(&format!(
                "| {} | {}/{n} | {} / {} | {}/{n} | {} / {} | {} / {:.2} | {:.2} | {} / {} | {} / {:.2e} |\n",
                law.name(),
                parked.len(),
                opt(median(&parked), 2),
                if all_parked { opt(Some(max(parked.into_iter())), 2) } else { "not reached".into() },
                close.len(),
                opt(median(&close), 2),
                if all_close { opt(Some(max(close.into_iter())), 2) } else { "not reached".into() },
                opt(median(&lengths), 2),
                max(lengths.into_iter()),
                max(es.iter().map(|e| e.summary.peak_speed)),
                es.iter().map(|e| e.summary.cusps).sum::<usize>(),
                es.iter().map(|e| e.summary.cusps).max().unwrap_or(0),
                median(&finals).map_or_else(|| "—".into(), |v| format!("{v:.2e}")),
                max(finals.into_iter()),
            ));
        }
        out.push_str(
            "\nPer start pose: time to 1 cm, 1° (s), or the final distance when not reached.\n\n| pose (x, y, θ) |",
        );
        for (law, _) in &self.laws {
            out.push_str(&format!(" {} |", law.name()));
        }
        out.push_str(&format!("\n|---|{}\n", "---|".repeat(self.laws.len())));
        for (i, pose) in poses(c).iter().enumerate() {
            out.push_str(&format!("| {}: ({:.2}, {:.2}, {:.2}) |", i + 1, pose[0], pose[1], pose[2]));
            for (law, _) in &self.laws {
                let e = self.of(*law).find(|e| e.index == i).expect("every law ran every pose");
                let s = &e.summary;
                let cell = match (s.parked, &s.stop) {
                    (_, Some((t, _))) => format!("stopped at {t:.2}"),
                    (Some(t), None) => format!("{t:.2}"),
                    (None, None) => format!("{} ({:.1e} m)", reached(None), s.final_distance),
                };
                out.push_str(&format!(" {cell} |"));
            }
            out.push('\n');
        }
        let epd_parked = self.of(UnicycleLaw::Epd).filter(|e| e.summary.parked.is_some()).count();
        let park_parked = self.of(UnicycleLaw::EpdPark).filter(|e| e.summary.parked.is_some()).count();
        out.push_str(&format!(
            "\nDefinitions: distance of (x, y) from the goal; heading error |wrap(θ)|; *time to 1 cm, 1°* is the \
             first row time from which both stay within the tolerance to the end of the run; path length of (x, y); \
             a cusp is a sign change of v.\n\nEPD's approach to the goal is algebraic, not exponential (the \
             dissipation z2²(z3² + γ Hs²) vanishes with z2, so V(t) decays like a power of t); within {} s it parked \
             to 1 cm, 1° from {epd_parked} of the {n} poses. The polar laws converge exponentially. EPD's law is \
             smooth (polynomial in z = (θ, x cos θ + y sin θ, x sin θ − y cos θ)), defined at the goal, and uses θ \
             itself, so it has no angle wrap-around (it unwinds whole turns instead); Park–Kuipers is singular at \
             the goal (here: a final rotation in place below 1 mm), and Aicardi's angles jump where they wrap. \
             epd-park keeps the EPD law while its V shrinks and otherwise kicks and approaches (docs/reach.md): it \
             parked from {park_parked} of the {n}, within its limits.\n",
            c.t_end
        ));
        out
    }

    /// The paths of every run, one panel per law.
    pub fn figure(&self) -> Result<Figure, Error> {
        let panels: Vec<Panel> = self
            .laws
            .iter()
            .map(|(law, name)| Panel::Lines {
                title: name.split(" (").next().unwrap_or(name).to_string(),
                x_label: "x (m)".into(),
                y_label: "y (m)".into(),
                curves: self
                    .of(*law)
                    .map(|e| Curve {
                        label: format!("pose {}", e.index + 1),
                        points: e.path.clone(),
                        color: e.index,
                        dashed: false,
                    })
                    .collect(),
            })
            .collect();
        let n = self.config.count + ALIGNED.len();
        render(&format!("Unicycle parking from {n} poses, {} s", self.config.t_end), &panels)
    }

    /// Writes the four files into `dir`, all or none.
    pub fn write(&self, dir: &std::path::Path) -> Result<Vec<std::path::PathBuf>, Error> {
        let figure = self.figure()?;
        let [csv, md, svg, png] = FILES;
        crate::simulate::write_all(
            dir,
            &[
                (csv, self.csv().as_bytes()),
                (md, self.markdown().as_bytes()),
                (svg, figure.svg.as_bytes()),
                (png, &figure.png),
            ],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_are_seeded_on_the_ring() {
        let c = Config::default();
        let p = poses(&c);
        assert_eq!(p, poses(&c));
        assert_eq!(p.len(), 15);
        assert_eq!(p[..3], ALIGNED);
        assert!(p[3..].iter().all(|q| (1.0..2.0).contains(&q[0].hypot(q[1])) && q[2].abs() <= std::f64::consts::PI));
        assert_ne!(p, poses(&Config { seed: 15, ..c }));
    }

    #[test]
    fn a_short_comparison_measures_every_law_and_pose() {
        let c = Config { t_end: 40.0, count: 2, dt_out: 0.05, ..Config::default() };
        let cmp = compare(&c).expect("every run starts");
        assert_eq!(cmp.entries.len(), 4 * 5);
        for law in [UnicycleLaw::ParkKuipers, UnicycleLaw::Aicardi, UnicycleLaw::EpdPark] {
            assert!(cmp.of(law).all(|e| e.summary.parked.is_some()), "{} parks within 40 s", law.name());
        }
        // the aligned start (0, 1, 0) never moves under the EPD law (z2 = z1 = 0)
        let stuck = cmp.of(UnicycleLaw::Epd).find(|e| e.index == 1).expect("pose 2");
        assert_eq!(stuck.summary.path_length, 0.0);
        assert!(cmp.of(UnicycleLaw::EpdPark).all(|e| e.summary.peak_speed <= 0.5 * (1.0 + 1e-12)));
        let csv = cmp.csv();
        assert_eq!(csv.lines().count(), 21);
        assert!(csv.starts_with("law,pose,x0,y0,theta0,parked,"));
        let md = cmp.markdown();
        assert!(md.contains("| epd |") && md.contains("| park-kuipers |") && md.contains("| aicardi |"), "{md}");
        assert!(md.contains("| epd-park |"), "{md}");
    }
}
