//! The robot half of `simulate` (`--robot`, `--pose`, `--wheelbase`,
//! `--hitch`, `--law`) and the `parking` comparison: flags, checks that name
//! the flag (one line, exit 2, nothing written), and the runs.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, ValueEnum};
use designer_common::RobotKind;

use super::law::{UnicycleLaw, epd};
use super::model::{Domain, Vehicle};
use super::reference::Gains;
use crate::error::{Error as LibError, Quantity, Reason, positive};
use crate::simulate::limits::value;
use crate::{Tolerances, limits};

/// `--robot`: a [`RobotKind`] by its name, each value's help its kinematics
/// and `--pose`.
fn robot_values() -> impl TypedValueParser<Value = RobotKind> {
    let value = |kind: RobotKind| PossibleValue::new(kind.name()).help(robot_help(kind));
    PossibleValuesParser::new(RobotKind::ALL.map(value)).try_map(|name| name.parse::<RobotKind>())
}

/// The help of a `--robot` value.
fn robot_help(kind: RobotKind) -> &'static str {
    match kind {
        RobotKind::Unicycle => "ẋ = v cosθ, ẏ = v sinθ, θ̇ = ω; --pose x,y,theta",
        RobotKind::Car => "Kinematic car (needs --wheelbase); --pose x,y,theta,phi with |theta|, |phi| < π/2",
        RobotKind::CarTrailer => {
            "Car with one on-axle trailer (needs --wheelbase, --hitch); --pose x,y,theta0,phi,theta1"
        }
    }
}

/// `--law`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LawArg {
    /// EPD IDA-PBC through the chained form (the certified controller).
    Epd,
    /// Park & Kuipers' smooth polar law (ROS 2 graceful controller).
    ParkKuipers,
    /// Aicardi et al.'s discontinuous polar law.
    Aicardi,
    /// The certified law as the main mode of epd-park (docs/reach.md), within --v-max and the turn limits:
    /// every robot.
    EpdPark,
}

/// The law of a robot run, checked: a unicycle law, the EPD law of a car, or epd-park.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Choice {
    /// A stateless law (EPD, or a unicycle baseline).
    Law(UnicycleLaw),
    /// `epd-park`, tuned.
    Park(super::park::Park),
}

/// A pose given on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Pose(pub Vec<f64>);

fn parse_pose(s: &str) -> Result<Pose, designer_common::cli::ParseError> {
    designer_common::cli::parse_vector(s).map(Pose)
}

/// The robot flags of `simulate` (with `--robot`, `--order`/`--x0` and the
/// chained-form-only flags are refused).
#[derive(Debug, Args)]
pub struct RobotArgs {
    /// Simulate a wheeled robot in its own coordinates instead of the chained form.
    #[arg(
        long,
        value_parser = robot_values(),
        value_name = "MODEL",
        requires = "pose",
        conflicts_with_all = ["order", "x0", "controller", "noise", "implementation"]
    )]
    pub robot: Option<RobotKind>,
    /// Initial pose: x,y,theta (unicycle), x,y,theta,phi (car), x,y,theta0,phi,theta1 (car-trailer); metres and radians.
    #[arg(long, value_name = "X,Y,THETA,...", value_parser = parse_pose, allow_hyphen_values = true, requires = "robot")]
    pub pose: Option<Pose>,
    /// Wheelbase L > 0 of car and car-trailer (m).
    #[arg(long, value_name = "L", allow_hyphen_values = true, requires = "robot")]
    pub wheelbase: Option<f64>,
    /// Hitch length d > 0 of car-trailer: tractor rear axle to trailer axle (m).
    #[arg(long, value_name = "D", allow_hyphen_values = true, requires = "robot")]
    pub hitch: Option<f64>,
    /// The feedback law [default: epd]; park-kuipers and aicardi are unicycle laws.
    #[arg(long, value_enum, requires = "robot")]
    pub law: Option<LawArg>,
    /// epd-park: |v| ≤ this (m/s) [default: 0.5 for the unicycle, 1 for the cars].
    #[arg(long, value_name = "V", allow_hyphen_values = true, requires = "robot")]
    pub v_max: Option<f64>,
    /// epd-park, unicycle: |ω| ≤ this (rad/s) [default: 1].
    #[arg(long, value_name = "W", allow_hyphen_values = true, requires = "robot")]
    pub omega_max: Option<f64>,
    /// epd-park, car and car-trailer: |φ| ≤ this (rad, < π/2) [default: 0.6].
    #[arg(long, value_name = "PHI", allow_hyphen_values = true, requires = "robot")]
    pub steer_max: Option<f64>,
    /// epd-park, car and car-trailer: |φ̇| ≤ this (rad/s) [default: 1].
    #[arg(long, value_name = "PSI", allow_hyphen_values = true, requires = "robot")]
    pub steer_rate_max: Option<f64>,
    /// epd-park: the length unit of the chained coordinates, in the pose's unit [default: 1].
    #[arg(long, value_name = "L", allow_hyphen_values = true, requires = "robot")]
    pub length_scale: Option<f64>,
    /// epd-park: saturate (the law itself inside the limits) or cruise (some input at its limit; stop when
    /// parked) [default: cruise].
    #[arg(long, value_enum, requires = "robot")]
    pub scaling: Option<ScalingArg>,
}

/// `--scaling`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ScalingArg {
    /// σ = min(1, 1/r): the law itself inside the limits.
    Saturate,
    /// σ = 1/r: some input always at its limit; the robot stops when parked.
    Cruise,
}

/// A robot command line refused, or a robot run that cannot be written: the
/// one line naming the flag.
#[derive(Debug, thiserror::Error)]
pub enum Refusal {
    /// A geometry flag missing.
    #[error("--robot {robot} needs {flag}")]
    Missing {
        /// The robot.
        robot: &'static str,
        /// `--wheelbase` or `--hitch`.
        flag: &'static str,
    },
    /// A flag that does not apply to this robot.
    #[error("{flag} does not apply to --robot {robot} ({why})")]
    NotFor {
        /// The flag.
        flag: &'static str,
        /// The robot.
        robot: &'static str,
        /// Which robots it is for.
        why: &'static str,
    },
    /// A geometry value not a positive finite number.
    #[error("{flag} must be a finite number > 0, got {}", crate::simulate::limits::value(*value))]
    NotPositive {
        /// The flag.
        flag: &'static str,
        /// Its value.
        value: f64,
    },
    /// `parking --count` outside `1..=MAX_POSES`.
    #[error("--count must be in 1..={max}, got {value}")]
    Count {
        /// The value.
        value: usize,
        /// [`super::parking::MAX_POSES`].
        max: usize,
    },
    /// A pose that cannot be used.
    #[error("--pose {0}")]
    Pose(String),
    /// `--steer-max` at or beyond π/2.
    #[error("--steer-max must be < pi/2 (the car's chained form divides by cos(phi)), got {}", crate::simulate::limits::value(*value))]
    SteerRange {
        /// The value.
        value: f64,
    },
    /// What the numeric library refused (its message names the flag).
    #[error(transparent)]
    Refused(#[from] LibError),
}

fn pose_refusal(robot: Vehicle, e: Domain) -> Refusal {
    Refusal::Pose(match e {
        Domain::Length { expected, entries, .. } => format!(
            "has {entries} entries but --robot {} takes {expected} ({})",
            robot.name(),
            robot.pose_names().join(",")
        ),
        Domain::NotFinite { entry, value: v } => format!("entry {entry} must be a finite number, got {}", value(v)),
        Domain::Outside { angle, value: v, .. } => format!(
            "is outside the domain of --robot {}: |{angle}| must be < pi/2 (the chained form divides by its cosine), got {}",
            robot.name(),
            value(v)
        ),
        Domain::Refused { refusal, .. } => {
            format!("is refused by the generated {} controller: {refusal}", robot.name())
        }
    })
}

fn geometry(flag: &'static str, value: Option<f64>, robot: &'static str) -> Result<f64, Refusal> {
    let value = value.ok_or(Refusal::Missing { robot, flag })?;
    if !(value.is_finite() && value > 0.0) {
        return Err(Refusal::NotPositive { flag, value });
    }
    Ok(value)
}

impl RobotArgs {
    /// The robot and its law, checked.
    pub fn resolve(&self) -> Result<Option<(Vehicle, Choice, Vec<f64>)>, Refusal> {
        let Some(kind) = self.robot else { return Ok(None) };
        let name = kind.name();
        let robot = match kind {
            RobotKind::Unicycle => Vehicle::Unicycle,
            RobotKind::Car => Vehicle::Car { wheelbase: geometry("--wheelbase", self.wheelbase, name)? },
            RobotKind::CarTrailer => Vehicle::CarTrailer {
                wheelbase: geometry("--wheelbase", self.wheelbase, name)?,
                hitch: geometry("--hitch", self.hitch, name)?,
            },
        };
        if kind == RobotKind::Unicycle && self.wheelbase.is_some() {
            return Err(Refusal::NotFor { flag: "--wheelbase", robot: name, why: "it is for car and car-trailer" });
        }
        if kind != RobotKind::CarTrailer && self.hitch.is_some() {
            return Err(Refusal::NotFor { flag: "--hitch", robot: name, why: "it is for car-trailer" });
        }
        if kind != RobotKind::Unicycle && matches!(self.law, Some(LawArg::ParkKuipers | LawArg::Aicardi)) {
            return Err(Refusal::NotFor {
                flag: "--law",
                robot: name,
                why: "park-kuipers and aicardi are unicycle laws; the cars run epd or epd-park",
            });
        }
        let choice = match self.law {
            Some(LawArg::EpdPark) => Choice::Park(self.park(robot)?),
            law => {
                self.no_park_flags(name)?;
                Choice::Law(match law {
                    Some(LawArg::ParkKuipers) => UnicycleLaw::ParkKuipers,
                    Some(LawArg::Aicardi) => UnicycleLaw::Aicardi,
                    _ => UnicycleLaw::Epd,
                })
            }
        };
        let pose = self.pose.as_ref().map(|p| p.0.clone()).unwrap_or_default();
        robot.check(&pose).map_err(|e| pose_refusal(robot, e))?;
        Ok(Some((robot, choice, pose)))
    }

    /// The flags that tune epd-park, by name.
    fn park_flags(&self) -> [(&'static str, Option<f64>); 5] {
        [
            ("--v-max", self.v_max),
            ("--omega-max", self.omega_max),
            ("--steer-max", self.steer_max),
            ("--steer-rate-max", self.steer_rate_max),
            ("--length-scale", self.length_scale),
        ]
    }

    fn no_park_flags(&self, robot: &'static str) -> Result<(), Refusal> {
        let set = self.park_flags().into_iter().find(|(_, v)| v.is_some()).map(|(f, _)| f);
        let set = set.or(self.scaling.map(|_| "--scaling"));
        match set {
            Some(flag) => Err(Refusal::NotFor { flag, robot, why: "it tunes --law epd-park" }),
            None => Ok(()),
        }
    }

    /// epd-park's tuning for `robot`: the defaults, with the limit flags given.
    fn park(&self, robot: Vehicle) -> Result<super::park::Park, Refusal> {
        let name = robot.name();
        let unicycle = robot == Vehicle::Unicycle;
        for (flag, applies, why) in [
            ("--omega-max", unicycle, "it is the unicycle's turn limit; the cars have --steer-rate-max"),
            ("--steer-max", !unicycle, "it is for car and car-trailer"),
            ("--steer-rate-max", !unicycle, "it is for car and car-trailer"),
        ] {
            let given = self.park_flags().into_iter().find(|(f, _)| *f == flag).and_then(|(_, v)| v);
            if given.is_some() && !applies {
                return Err(Refusal::NotFor { flag, robot: name, why });
            }
        }
        let mut park = super::park::Park::defaults(robot);
        let positive = |flag: &'static str, v: Option<f64>, default: f64| match v {
            None => Ok(default),
            Some(v) if v.is_finite() && v > 0.0 => Ok(v),
            Some(value) => Err(Refusal::NotPositive { flag, value }),
        };
        park.limits.speed = positive("--v-max", self.v_max, park.limits.speed)?;
        park.limits.turn = positive(
            if unicycle { "--omega-max" } else { "--steer-rate-max" },
            if unicycle { self.omega_max } else { self.steer_rate_max },
            park.limits.turn,
        )?;
        park.limits.steer = positive("--steer-max", self.steer_max, park.limits.steer)?;
        // (positive() has refused NaN already)
        if park.limits.steer >= std::f64::consts::FRAC_PI_2 {
            return Err(Refusal::SteerRange { value: park.limits.steer });
        }
        park.length_scale = positive("--length-scale", self.length_scale, park.length_scale)?;
        // the pose tolerance is in metres: in another unit it scales with ℓ
        park.tolerance.distance *= park.length_scale;
        if self.scaling == Some(ScalingArg::Saturate) {
            park.scaling = crate::hybrid::Scaling::Saturate;
        }
        Ok(park)
    }
}

/// What `simulate --robot` needs besides the robot flags.
#[derive(Clone, Debug)]
pub struct RunSettings<'a> {
    /// EPD gains.
    pub gains: Gains,
    /// `--t-end`.
    pub t_end: f64,
    /// `--dt-out`.
    pub dt_out: f64,
    /// `--rtol`, `--atol`.
    pub tolerances: Tolerances,
    /// `--out`.
    pub out: &'a Path,
}

/// The files `simulate --robot` writes.
pub const FILES: [&str; 3] = ["trajectory.csv", "trajectory.svg", "trajectory.png"];

/// Checks the gains and the horizon as the chained simulation does (same errors, same flags).
fn check_settings(h: &RunSettings, epd_law: bool) -> Result<(), LibError> {
    if epd_law {
        crate::error::finite(Quantity::Gamma, h.gains.gamma)?;
        if h.gains.gamma <= 0.0 {
            return Err(LibError::input(Quantity::Gamma, h.gains.gamma, Reason::NotPositive));
        }
        crate::error::finite(Quantity::Beta, h.gains.beta)?;
        if h.gains.beta < 0.0 {
            return Err(LibError::input(Quantity::Beta, h.gains.beta, Reason::Negative));
        }
    }
    positive(Quantity::TEnd, h.t_end)?;
    positive(Quantity::DtOut, h.dt_out)?;
    positive(Quantity::Rtol, h.tolerances.rtol)?;
    positive(Quantity::Atol, h.tolerances.atol)?;
    let rows = limits::intervals(h.t_end, h.dt_out) + 1.0;
    if rows > limits::MAX_ROWS {
        return Err(LibError::TooManyRows { t_end: h.t_end, dt_out: h.dt_out, rows, limit: limits::MAX_ROWS });
    }
    Ok(())
}

/// `simulate --robot …`: checks everything (one line naming the flag, before
/// anything runs or is written), integrates, writes `trajectory.csv`,
/// `trajectory.svg` and `trajectory.png` (all or none), prints the summary.
/// Exit code 1 when the run stopped before `--t-end`.
pub fn simulate(args: &RobotArgs, h: RunSettings) -> Result<ExitCode, Refusal> {
    let (robot, choice, pose) = args.resolve()?.expect("called with --robot");
    check_settings(&h, matches!(choice, Choice::Law(UnicycleLaw::Epd) | Choice::Park(_)))?;
    designer_common::output::writable_files("--out", h.out, FILES).map_err(LibError::from)?;
    let (run, modes, name) = match choice {
        Choice::Law(choice) => {
            let law = match choice.law(h.gains) {
                Some(law) if robot == Vehicle::Unicycle => law,
                _ => epd(robot, h.gains),
            };
            let run = super::integrate::run(robot, &law, &pose, h.t_end, h.dt_out, h.tolerances);
            (run, None, law.name().to_string())
        }
        Choice::Park(mut park) => {
            if h.gains.beta != 0.0 {
                return Err(Refusal::NotFor {
                    flag: "--beta",
                    robot: robot.name(),
                    why: "epd-park parks at a point: beta = 0",
                });
            }
            park.gamma = h.gains.gamma;
            let (run, modes) = super::park::run(robot, park, &pose, h.t_end);
            (run, Some(modes), super::park::describe(&park))
        }
    };
    let summary = match super::summary::summarize(&run) {
        Ok(summary) => summary,
        Err(e) => {
            eprintln!("error: {e}; nothing written");
            return Ok(ExitCode::from(1));
        }
    };
    let pose_text: Vec<String> = pose.iter().map(f64::to_string).collect();
    let title = format!("{} — {} — pose(0) = ({})", robot.name(), name, pose_text.join(", "));
    let figure = super::plot::render(&run, &title)?;
    let [csv, svg, png] = FILES;
    let mut batch = designer_common::output::Batch::new();
    batch.add_stream("--out", h.out.join(csv), |w| match &modes {
        None => super::summary::write_csv(&run, w),
        Some(modes) => super::summary::write_csv_with_modes(&run, modes.as_slice(), w),
    });
    batch.add("--out", h.out.join(svg), figure.svg);
    batch.add("--out", h.out.join(png), figure.png);
    let written = batch.commit().map_err(LibError::from)?;
    println!("{title}");
    print!("{}", summary.text(robot));
    for path in written {
        println!("wrote {}", path.display());
    }
    if let Some((t, why)) = &summary.stop {
        eprintln!("error: the run stopped at t = {} before --t-end {}: {why}", value(*t), value(h.t_end));
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

/// Park the unicycle from seeded start poses under EPD, Park–Kuipers and
/// Aicardi, and write parking.csv and the table parking.md.
#[derive(Debug, Args)]
pub struct ParkingArgs {
    /// Directory for parking.csv, parking.md, parking.svg and parking.png (must exist).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Duration of every run (s).
    #[arg(long, value_name = "T", default_value_t = super::parking::Config::default().t_end, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Number of start poses (on a ring of radius 1–2 m around the goal, random headings).
    #[arg(long, value_name = "N", default_value_t = super::parking::Config::default().count)]
    pub count: usize,
    /// Seed of the start poses.
    #[arg(long, value_name = "S", default_value_t = super::parking::Config::default().seed)]
    pub seed: u64,
    /// γ > 0 of the EPD law.
    #[arg(long, value_name = "G", default_value_t = 1.0, allow_hyphen_values = true)]
    pub gamma: f64,
    /// The robot: unicycle (EPD, epd-park, Park–Kuipers, Aicardi), car (epd-park, the homogeneous time-varying law,
    /// Reeds–Shepp) or car-trailer (epd-park, the tractor's Reeds–Shepp).
    #[arg(long, value_parser = robot_values(), value_name = "MODEL", default_value = "unicycle")]
    pub robot: RobotKind,
    /// Wheelbase L > 0 of car and car-trailer (m).
    #[arg(long, value_name = "L", default_value_t = 0.5, allow_hyphen_values = true)]
    pub wheelbase: f64,
    /// Hitch length d > 0 of car-trailer (m).
    #[arg(long, value_name = "D", default_value_t = 0.8, allow_hyphen_values = true)]
    pub hitch: f64,
}

/// The files `parking --robot car|car-trailer` writes.
pub const CAR_FILES: [&str; 2] = ["parking.csv", "parking.md"];

/// `parking …`.
pub fn parking(args: ParkingArgs) -> Result<ExitCode, Refusal> {
    let config = super::parking::Config {
        t_end: args.t_end,
        count: args.count,
        seed: args.seed,
        gains: Gains { gamma: args.gamma, beta: 0.0 },
        dt_out: super::parking::Config::default().dt_out,
    };
    check_settings(
        &RunSettings {
            gains: config.gains,
            t_end: config.t_end,
            dt_out: config.dt_out,
            tolerances: Tolerances::default(),
            out: &args.out,
        },
        true,
    )?;
    if !(1..=super::parking::MAX_POSES).contains(&config.count) {
        return Err(Refusal::Count { value: config.count, max: super::parking::MAX_POSES });
    }
    if args.robot != RobotKind::Unicycle {
        return car_parking(&args, config);
    }
    designer_common::output::writable_files("--out", &args.out, super::parking::FILES).map_err(LibError::from)?;
    let comparison = match super::parking::compare(&config) {
        Ok(comparison) => comparison,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(1));
        }
    };
    let written = comparison.write(&args.out)?;
    print!("{}", comparison.markdown());
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// `parking --robot car|car-trailer`: epd-park (and for the car the
/// homogeneous baseline) from the aligned starts and `--count` seeded poses,
/// beside Reeds–Shepp; parking.csv and parking.md.
fn car_parking(args: &ParkingArgs, config: super::parking::Config) -> Result<ExitCode, Refusal> {
    let name = args.robot.name();
    let wheelbase = geometry("--wheelbase", Some(args.wheelbase), name)?;
    let robot = match args.robot {
        RobotKind::CarTrailer => Vehicle::CarTrailer { wheelbase, hitch: geometry("--hitch", Some(args.hitch), name)? },
        _ => Vehicle::Car { wheelbase },
    };
    designer_common::output::writable_files("--out", &args.out, CAR_FILES).map_err(LibError::from)?;
    let poses = super::car_parking::robot_poses(robot, config.count, config.seed);
    let comparison = match super::car_parking::compare_robot(robot, &poses, config.t_end) {
        Ok(comparison) => comparison,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(1));
        }
    };
    let [csv, md] = CAR_FILES;
    let written = crate::simulate::write_all(
        &args.out,
        &[(csv, comparison.csv().as_bytes()), (md, comparison.markdown().as_bytes())],
    )?;
    print!("{}", comparison.markdown());
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
