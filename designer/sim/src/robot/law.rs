//! A feedback law in the robot's own coordinates, `u = k(q)`, as one value:
//! the simulation, the summary and the comparison only ever call
//! [`Law::control`].
//!
//! [`epd`] is the one place where the EPD law of a robot is chosen. Today it
//! composes the hand-written transformation with the certified chained
//! controller ([`super::reference::epd_control`]); the generated robot
//! modules (`generated::unicycle::control`, …, same meaning: pose in, `(v, ω)`
//! or `(v, ψ)` out, an error outside the domain) can replace that body, and
//! the reference stays as the independent check in the tests.

use super::baselines::{Aicardi, ParkKuipers};
use super::model::{Domain, Robot};
use super::reference::{self, Gains};

/// The signature of a law: pose in, inputs `(v, ω)` or `(v, ψ)` out, or why
/// the pose cannot be used (never a NaN from a finite pose in the domain).
pub type Control = dyn Fn(&[f64]) -> Result<[f64; 2], Domain> + Send + Sync;

/// A named feedback law `u = k(q)`.
pub struct Law {
    name: String,
    control: Box<Control>,
}

impl std::fmt::Debug for Law {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Law").field("name", &self.name).finish_non_exhaustive()
    }
}

impl Law {
    /// A law from a function.
    pub fn new(
        name: impl Into<String>,
        control: impl Fn(&[f64]) -> Result<[f64; 2], Domain> + Send + Sync + 'static,
    ) -> Law {
        Law { name: name.into(), control: Box::new(control) }
    }

    /// `u = k(q)`.
    pub fn control(&self, q: &[f64]) -> Result<[f64; 2], Domain> {
        (self.control)(q)
    }

    /// The law in words (figure titles, tables).
    pub fn name(&self) -> &str {
        &self.name
    }
}

/// The EPD IDA-PBC law of `robot` in its own coordinates — the one place it
/// is chosen (see the module documentation).
pub fn epd(robot: Robot, gains: Gains) -> Law {
    Law::new(format!("EPD IDA-PBC (gamma = {}, beta = {})", gains.gamma, gains.beta), move |q| {
        reference::epd_control(robot, q, gains)
    })
}

/// The laws of the unicycle parking task (`--law`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnicycleLaw {
    /// EPD IDA-PBC through the chained form of order 3.
    Epd,
    /// Park & Kuipers' smooth polar law, as in ROS 2's graceful controller.
    ParkKuipers,
    /// Aicardi et al.'s discontinuous polar law.
    Aicardi,
}

impl UnicycleLaw {
    /// All three, in table order.
    pub const ALL: [UnicycleLaw; 3] = [UnicycleLaw::Epd, UnicycleLaw::ParkKuipers, UnicycleLaw::Aicardi];

    /// The name on the command line and in the tables.
    pub fn name(&self) -> &'static str {
        match self {
            UnicycleLaw::Epd => "epd",
            UnicycleLaw::ParkKuipers => "park-kuipers",
            UnicycleLaw::Aicardi => "aicardi",
        }
    }

    /// The law (the EPD gains are used by [`UnicycleLaw::Epd`] only; the
    /// baselines use their documented default gains).
    pub fn law(&self, gains: Gains) -> Law {
        match self {
            UnicycleLaw::Epd => epd(Robot::Unicycle, gains),
            UnicycleLaw::ParkKuipers => {
                let p = ParkKuipers::default();
                Law::new(p.describe(), move |q| {
                    Robot::Unicycle.check_finite(q)?;
                    Ok(p.control([q[0], q[1], q[2]]))
                })
            }
            UnicycleLaw::Aicardi => {
                let a = Aicardi::default();
                Law::new(a.describe(), move |q| {
                    Robot::Unicycle.check_finite(q)?;
                    Ok(a.control([q[0], q[1], q[2]]))
                })
            }
        }
    }
}
