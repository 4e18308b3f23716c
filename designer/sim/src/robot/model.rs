//! The three wheeled robots in their own coordinates: pose, inputs, physical
//! kinematics, the domain on which their chained form holds, and the goal
//! pose (the pose whose chained coordinates are 0).
//!
//! Poses are slices in a fixed order (also the order of `--pose` and of the
//! columns of `trajectory.csv`):
//!
//! | robot | pose | inputs `u` |
//! |---|---|---|
//! | unicycle | `(x, y, θ)` | `(v, ω)` |
//! | car | `(x, y, θ, φ)` | `(v, ψ)`, `ψ = φ̇` the steering rate |
//! | car-trailer | `(x, y, θ0, φ, θ1)` | `(v, ψ)` |
//!
//! `(x, y)` is the rear axle of the unicycle, car or tractor, `θ`/`θ0` its
//! heading, `φ` the steering angle and `θ1` the trailer's heading.

use std::f64::consts::FRAC_PI_2;

use designer_common::RobotKind;

/// A wheeled robot and its geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Vehicle {
    /// `ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω`.
    Unicycle,
    /// Kinematic car with wheelbase `L > 0`: `ẋ = v cos θ, ẏ = v sin θ,
    /// θ̇ = v tan φ / L, φ̇ = ψ`.
    Car {
        /// Wheelbase `L > 0`.
        wheelbase: f64,
    },
    /// Car with one trailer hitched on its rear axle (Murray–Sastry):
    /// `ẋ = v cos θ0, ẏ = v sin θ0, θ̇0 = v tan φ / L, φ̇ = ψ,
    /// θ̇1 = v sin(θ0 − θ1) / d`.
    CarTrailer {
        /// Wheelbase `L > 0`.
        wheelbase: f64,
        /// Hitch length `d > 0` (tractor rear axle to trailer axle).
        hitch: f64,
    },
}

/// Why a pose cannot be transformed to chained form.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum Domain {
    /// A pose with another number of entries than the robot has.
    #[error("the {robot} pose has {expected} entries, got {entries}")]
    Length {
        /// The robot's name.
        robot: &'static str,
        /// Entries it has.
        expected: usize,
        /// Entries given.
        entries: usize,
    },
    /// A pose entry that is NaN or infinite.
    #[error("{entry} must be a finite number, got {}", crate::simulate::limits::value(*value))]
    NotFinite {
        /// The pose entry (`x`, `theta`, …).
        entry: &'static str,
        /// Its value.
        value: f64,
    },
    /// The generated controller refused the pose (`generated::<robot>::Refusal`).
    #[error("the generated {robot} controller refused the pose: {refusal}")]
    Refused {
        /// The robot's name.
        robot: &'static str,
        /// What it refused.
        refusal: &'static str,
    },
    /// An angle outside `(−π/2, π/2)`, where a cosine of the transformation vanishes.
    #[error(
        "|{angle}| must be < pi/2 (the {robot} chained form divides by cos({angle})), got {}",
        crate::simulate::limits::value(*value)
    )]
    Outside {
        /// The robot's name.
        robot: &'static str,
        /// The angle (`theta`, `phi`, `theta1`, `theta - theta1`).
        angle: &'static str,
        /// Its value.
        value: f64,
    },
}

impl Vehicle {
    /// Which robot, without its geometry.
    pub fn kind(&self) -> RobotKind {
        match self {
            Vehicle::Unicycle => RobotKind::Unicycle,
            Vehicle::Car { .. } => RobotKind::Car,
            Vehicle::CarTrailer { .. } => RobotKind::CarTrailer,
        }
    }

    /// The name used on the command line ([`RobotKind::name`]).
    pub fn name(&self) -> &'static str {
        self.kind().name()
    }

    /// Entries of the pose (= order of the chained form, [`RobotKind::order`]).
    pub fn dim(&self) -> usize {
        self.kind().order()
    }

    /// The names of the pose entries, as CSV columns ([`RobotKind::pose_names`]).
    pub fn pose_names(&self) -> &'static [&'static str] {
        self.kind().pose_names()
    }

    /// The pose the controllers regulate to: the one with `z(q) = 0`. For the
    /// unicycle and the car the origin with heading 0; with a trailer it is
    /// the *trailer axle* that goes to the origin, so the tractor ends at
    /// `(d, 0)`, all angles 0.
    pub fn goal(&self) -> Vec<f64> {
        match *self {
            Vehicle::Unicycle => vec![0.0; 3],
            Vehicle::Car { .. } => vec![0.0; 4],
            Vehicle::CarTrailer { hitch, .. } => vec![hitch, 0.0, 0.0, 0.0, 0.0],
        }
    }

    /// `q̇ = f(q)·u`, written into `dq` (`dq.len() == self.dim()`).
    pub fn kinematics(&self, q: &[f64], u: [f64; 2], dq: &mut [f64]) {
        let [v, turn] = u;
        let theta = q[2];
        let (s, c) = theta.sin_cos();
        dq[0] = v * c;
        dq[1] = v * s;
        match *self {
            Vehicle::Unicycle => dq[2] = turn,
            Vehicle::Car { wheelbase } => {
                dq[2] = v * q[3].tan() / wheelbase;
                dq[3] = turn;
            }
            Vehicle::CarTrailer { wheelbase, hitch } => {
                dq[2] = v * q[3].tan() / wheelbase;
                dq[3] = turn;
                dq[4] = v * (theta - q[4]).sin() / hitch;
            }
        }
    }

    /// Checks that `q` has [`Vehicle::dim`] finite entries.
    pub fn check_finite(&self, q: &[f64]) -> Result<(), Domain> {
        if q.len() != self.dim() {
            return Err(Domain::Length { robot: self.name(), expected: self.dim(), entries: q.len() });
        }
        for (entry, value) in self.pose_names().iter().zip(q) {
            if !value.is_finite() {
                return Err(Domain::NotFinite { entry, value: *value });
            }
        }
        Ok(())
    }

    /// Checks that `q` is a finite pose inside the domain of the chained form:
    /// everywhere for the unicycle; `|θ|, |φ| < π/2` for the car;
    /// `|θ1|, |θ0 − θ1|, |φ| < π/2` with a trailer.
    pub fn check(&self, q: &[f64]) -> Result<(), Domain> {
        self.check_finite(q)?;
        let robot = self.name();
        let angles: Vec<(&'static str, f64)> = match self {
            Vehicle::Unicycle => vec![],
            Vehicle::Car { .. } => vec![("theta", q[2]), ("phi", q[3])],
            Vehicle::CarTrailer { .. } => vec![("theta1", q[4]), ("theta - theta1", q[2] - q[4]), ("phi", q[3])],
        };
        for (angle, value) in angles {
            // Finite by the check above, so `>=` is the negation of `<`.
            if value.abs() >= FRAC_PI_2 {
                return Err(Domain::Outside { robot, angle, value });
            }
        }
        Ok(())
    }
}

/// `a` wrapped into `(−π, π]`.
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = a.rem_euclid(TAU);
    if r > PI { r - TAU } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domains_and_goals() {
        let car = Vehicle::Car { wheelbase: 1.0 };
        assert!(car.check(&[1.0, 2.0, 1.5, -1.5]).is_ok());
        assert!(matches!(car.check(&[1.0, 2.0, 1.6, 0.0]), Err(Domain::Outside { angle: "theta", .. })));
        assert!(matches!(car.check(&[1.0, 2.0, 0.0, -1.6]), Err(Domain::Outside { angle: "phi", .. })));
        assert!(matches!(car.check(&[1.0, f64::NAN, 0.0, 0.0]), Err(Domain::NotFinite { entry: "y", .. })));
        assert!(matches!(car.check(&[1.0, 0.0, 0.0]), Err(Domain::Length { expected: 4, entries: 3, .. })));
        let truck = Vehicle::CarTrailer { wheelbase: 1.0, hitch: 2.0 };
        assert!(matches!(
            truck.check(&[0.0, 0.0, 1.0, 0.0, -1.0]),
            Err(Domain::Outside { angle: "theta - theta1", .. })
        ));
        assert_eq!(truck.goal(), vec![2.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(Vehicle::Unicycle.check(&[0.0, 0.0, 40.0]).is_ok(), "the unicycle's chained form holds everywhere");
    }

    #[test]
    fn wrapping() {
        use std::f64::consts::PI;
        assert_eq!(wrap(PI), PI);
        assert!((wrap(-PI) - PI).abs() < 1e-15);
        assert!((wrap(3.0 * PI + 0.5) - (-PI + 0.5)).abs() < 1e-12);
        assert_eq!(wrap(0.25), 0.25);
    }
}
