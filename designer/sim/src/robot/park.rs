//! `epd-park` for the robots: the [`hybrid`](crate::hybrid) supervisor in the
//! robot's chained coordinates, scaled to a length unit, with the robot's
//! limits, driven as a digital controller (a sample period, inputs held in
//! between).
//!
//! - **Length scale.** The chained form is invariant under the dilation
//!   `z̃_k = z_k·ℓ^(−e_k)`, `w̃_k = w_k·ℓ^(−e_k)` where `e_k` is the power of
//!   metres in `z_k` ([`length_powers`]: unicycle `(0, 1, 1)`, car
//!   `(1, −1, 0, 1)`, trailer `(1, −2, −1, 0, 1)`), so the certified law applies
//!   to `z̃` unchanged, and a robot described in metres or in centimetres
//!   (with `ℓ` in the same unit) takes the same path.
//! - **Limits.** `|v| ≤ speed`, `|ω|` or `|ψ| ≤ turn` by time scaling
//!   ([`Scaling`]); the steering angle `|φ| ≤ steer` and the domain of the
//!   chained form (`|θ| ≤ 1.4`, `|θ0 − θ1| ≤ 1.2`) are states the law must
//!   keep: [`within`] computes them exactly from `z`.
//! - **Stop.** A box in `z̃` inside the pose tolerance ([`stop_box`]); there the
//!   robot stops (cruise) or holds the EPD law (saturate).

use super::integrate::{RobotRun, RobotSample};
use super::law::{car_pose, refused, trailer_pose, unicycle_pose};
use super::model::{Domain, Vehicle};
use super::reference::{chained, from_chained_inputs};
use super::summary::Tolerance;
use crate::hybrid::{self, Config, Mode, Scaling, Stop, Supervisor};

/// The robot's limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// `|v| ≤ speed` (m/s).
    pub speed: f64,
    /// `|ω| ≤ turn` (unicycle) or `|ψ| = |φ̇| ≤ turn` (rad/s).
    pub turn: f64,
    /// `|φ| ≤ steer` (rad; car and trailer).
    pub steer: f64,
}

/// Largest `|θ|` of a car (and `|θ1|` of a trailer) the law plans for: the
/// chained form divides by `cos θ`.
pub const HEADING_MAX: f64 = 1.5;
/// Largest hitch angle `|θ0 − θ1|` the law plans for.
pub const HITCH_MAX: f64 = 1.2;
/// Smallest bound on `|z̃2|, |z̃3|` along a unicycle's kick and approach (in
/// units of `ℓ`); the bound is `max(EXCURSION, 1.5·max(|z̃2|, |z̃3|))` at the
/// escape, so a far start is planned too.
pub const EXCURSION: f64 = 3.0;

/// The unicycle's excursion bound for an escape from the scaled state `z`.
pub fn excursion(z: &[f64]) -> f64 {
    EXCURSION.max(1.5 * z[1..].iter().fold(0.0, |m: f64, v| m.max(v.abs())))
}

/// `epd-park` for one robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Park {
    /// The limits.
    pub limits: Limits,
    /// `ℓ > 0` (m).
    pub length_scale: f64,
    /// `γ` of the EPD law (`β = 0`: the goal is a point).
    pub gamma: f64,
    /// Saturate or cruise.
    pub scaling: Scaling,
    /// Where the robot counts as parked.
    pub tolerance: Tolerance,
    /// Progress window (s).
    pub window: f64,
    /// Progress ratio per window.
    pub progress: f64,
    /// Sample period of the controller (s).
    pub sample: f64,
}

impl Park {
    /// The defaults for `robot`: the limits of the parking benchmark (`docs/reach.md`)
    /// (unicycle 0.5 m/s, 1 rad/s; car and trailer 1 m/s, 1 rad/s steering
    /// rate, |φ| ≤ 0.6), `ℓ = 1 m`, `γ = 1`, cruise, tolerance 1 cm and 1°
    /// (unicycle) or 5 cm and 2°, windows of 0.3 s with ratio 0.5, 100 Hz.
    pub fn defaults(robot: Vehicle) -> Park {
        let deg = std::f64::consts::PI / 180.0;
        let (limits, tolerance) = match robot {
            Vehicle::Unicycle => {
                (Limits { speed: 0.5, turn: 1.0, steer: 0.0 }, Tolerance { distance: 0.01, heading: deg })
            }
            _ => (Limits { speed: 1.0, turn: 1.0, steer: 0.6 }, Tolerance { distance: 0.05, heading: 2.0 * deg }),
        };
        Park {
            limits,
            length_scale: 1.0,
            gamma: 1.0,
            scaling: Scaling::Cruise,
            tolerance,
            window: 0.3,
            progress: 0.5,
            sample: 0.01,
        }
    }
}

/// `park` in words (figure titles): the law, its limits and scaling.
pub fn describe(park: &Park) -> String {
    let scaling = match park.scaling {
        Scaling::Cruise => "cruise",
        Scaling::Saturate => "saturate",
    };
    let steer = if park.limits.steer > 0.0 { format!(", |phi| <= {}", park.limits.steer) } else { String::new() };
    format!(
        "epd-park (gamma = {}, |v| <= {}, turn <= {}{steer}, {scaling})",
        park.gamma, park.limits.speed, park.limits.turn
    )
}

/// The power `e_k` of metres in each chained coordinate.
pub fn length_powers(robot: Vehicle) -> &'static [i32] {
    match robot {
        Vehicle::Unicycle => &[0, 1, 1],
        Vehicle::Car { .. } => &[1, -1, 0, 1],
        Vehicle::CarTrailer { .. } => &[1, -2, -1, 0, 1],
    }
}

/// `z̃ = z·ℓ^(−e)`.
pub fn scale(robot: Vehicle, z: &[f64], ell: f64) -> Vec<f64> {
    z.iter().zip(length_powers(robot)).map(|(v, e)| v * ell.powi(-e)).collect()
}

/// `z = z̃·ℓ^e`.
pub fn unscale(robot: Vehicle, z: &[f64], ell: f64) -> Vec<f64> {
    z.iter().zip(length_powers(robot)).map(|(v, e)| v * ell.powi(*e)).collect()
}

/// Whether the chained state `z` (unscaled) respects the limits shrunk by
/// `margin`: the steering angle (exactly, from `z`), the domain margins, and
/// for the unicycle the excursion `excursion` (in units of `ℓ`). The emitted
/// controllers compute the same quantities (their square root is a Newton
/// iteration).
pub fn within(robot: Vehicle, z: &[f64], ell: f64, limits: &Limits, margin: f64, excursion: f64) -> bool {
    let sq = |v: f64| v * v;
    match robot {
        Vehicle::Unicycle => z[1..].iter().all(|v| v.abs() <= margin * excursion * ell),
        Vehicle::Car { wheelbase } => {
            // tan φ = z2·L·cos³θ, cos²θ = 1/(1 + z3²)
            let tan_phi2 = sq(z[1] * wheelbase) / (1.0 + sq(z[2])).powi(3);
            tan_phi2 <= sq(margin * limits.steer.tan()) && sq(z[2]) <= sq(margin * HEADING_MAX.tan())
        }
        Vehicle::CarTrailer { wheelbase, hitch } => {
            // c1 = cos θ1 = 1/√(1 + z4²), tan Δ = z3·d·c1³, cΔ = 1/√(1 + tan²Δ); z2 solved for tan φ
            let (l, d) = (wheelbase, hitch);
            let c1 = 1.0 / (1.0 + sq(z[3])).sqrt();
            let t_delta = z[2] * d * c1.powi(3);
            let c_delta = 1.0 / (1.0 + sq(t_delta)).sqrt();
            let s_delta = t_delta * c_delta;
            let tan_phi = (z[1] * c1.powi(4) * c_delta.powi(3) * l * d * d + s_delta * l
                - 3.0 * z[3] * c_delta * s_delta * s_delta * l)
                / d;
            tan_phi.abs() <= margin * limits.steer.tan()
                && t_delta.abs() <= margin * HITCH_MAX.tan()
                && z[3].abs() <= margin * HEADING_MAX.tan()
        }
    }
}

/// The stop box in `z̃` (β = 0): inside it the pose is within `tol`
/// (unicycle: `|θ| ≤ tol`, the position by the rotation `(z2, z3)`; car:
/// `|x|, |y| ≤ d/√2`, `|tan θ| ≤ tan tol`; trailer: `|θ1|, |θ0 − θ1| ≤ tol/2`
/// and the tractor's position by the trailer axle's plus `2d·sin(θ1/2)`).
pub fn stop_box(robot: Vehicle, tol: Tolerance, ell: f64) -> Vec<f64> {
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let z = match robot {
        Vehicle::Unicycle => vec![tol.heading, tol.distance * half, tol.distance * half],
        Vehicle::Car { .. } => vec![tol.distance * half, f64::INFINITY, tol.heading.tan(), tol.distance * half],
        Vehicle::CarTrailer { hitch, .. } => {
            let r = (tol.distance - 2.0 * hitch * (tol.heading / 4.0).sin()) * half;
            let t = (tol.heading / 2.0).tan();
            vec![r, f64::INFINITY, t / hitch, t, r]
        }
    };
    scale(robot, &z, ell)
}

/// The supervisor tuning of `park` for `robot`.
pub fn config(robot: Vehicle, park: &Park) -> Config {
    let n = robot.dim();
    Config {
        gamma: park.gamma,
        beta: 0.0,
        window: park.window,
        progress: park.progress,
        approach_poles: crate::hybrid::approach_poles(n),
        kick_rate: 2.0,
        kick_reach: 8.0,
        stop: Stop::Box(stop_box(robot, park.tolerance, park.length_scale)),
    }
}

/// The robot's `epd-park` controller.
pub struct Parker {
    robot: Vehicle,
    park: Park,
    supervisor: Supervisor,
    /// The unicycle's excursion bound ([`excursion`]), set while in Epd (shared with `within`).
    excursion: std::sync::Arc<std::sync::atomic::AtomicU64>,
}

impl Parker {
    /// In mode Epd.
    pub fn new(robot: Vehicle, park: Park) -> Parker {
        let (ell, gamma, limits) = (park.length_scale, park.gamma, park.limits);
        let excursion = std::sync::Arc::new(std::sync::atomic::AtomicU64::new(EXCURSION.to_bits()));
        let shared = excursion.clone();
        let supervisor = Supervisor::new(
            robot.dim(),
            config(robot, &park),
            Box::new(move |z| hybrid::epd(z, gamma, 0.0)),
            Box::new(|z| hybrid::lyapunov(z, 0.0)),
            Box::new(move |z, margin| {
                let e = f64::from_bits(shared.load(std::sync::atomic::Ordering::Relaxed));
                within(robot, &unscale(robot, z, ell), ell, &limits, margin, e)
            }),
        );
        Parker { robot, park, supervisor, excursion }
    }

    /// The supervisor's mode.
    pub fn mode(&self) -> &Mode {
        self.supervisor.mode()
    }

    /// The supervisor (its switches).
    pub fn supervisor(&self) -> &Supervisor {
        &self.supervisor
    }

    /// `z̃(q)`.
    pub fn scaled(&self, q: &[f64]) -> Result<Vec<f64>, Domain> {
        Ok(scale(self.robot, &chained(self.robot, q)?, self.park.length_scale))
    }

    /// The inputs `(v, ω)` or `(v, ψ)` at `q`, time-scaled into the limits
    /// (zero once parked, under cruise).
    pub fn control(&self, q: &[f64]) -> Result<[f64; 2], Domain> {
        if *self.mode() == Mode::Hold && self.park.scaling == Scaling::Cruise {
            return Ok([0.0, 0.0]);
        }
        let w_scaled = self.supervisor.control(&self.scaled(q)?);
        let e = length_powers(self.robot);
        let ell = self.park.length_scale;
        let w = [w_scaled[0] * ell.powi(e[0]), w_scaled[1] * ell.powi(e[1])];
        let u = from_chained_inputs(self.robot, q, w)?;
        Ok(self.park.scaling.apply(u, &[self.park.limits.speed, self.park.limits.turn]))
    }

    /// Advances the supervisor after a sample of `dt` that ended at `q`.
    pub fn update(&mut self, q: &[f64], dt: f64) -> Result<(), Domain> {
        let z = self.scaled(q)?;
        if *self.mode() == Mode::Epd {
            self.excursion.store(excursion(&z).to_bits(), std::sync::atomic::Ordering::Relaxed);
        }
        self.supervisor.update(&z, dt);
        Ok(())
    }
}

/// A parking controller driven as a digital controller: inputs at a pose
/// (the mode unchanged), then the mode advanced after a sample.
pub trait Parking {
    /// The inputs at `q`, inside the limits.
    fn control(&self, q: &[f64]) -> Result<[f64; 2], Domain>;
    /// Advances the mode after a sample of `dt` that ended at `q`.
    fn update(&mut self, q: &[f64], dt: f64) -> Result<(), Domain>;
    /// The mode's name (`epd`, `kick`, `approach`, `hold`).
    fn mode(&self) -> &'static str;
}

impl Parking for Parker {
    fn control(&self, q: &[f64]) -> Result<[f64; 2], Domain> {
        Parker::control(self, q)
    }
    fn update(&mut self, q: &[f64], dt: f64) -> Result<(), Domain> {
        Parker::update(self, q, dt)
    }
    fn mode(&self) -> &'static str {
        Parker::mode(self).name()
    }
}

/// The generated, certified robot modules' `park::Parker` (what a robot runs),
/// fed the pose's cosines and sines from `std`.
pub enum Generated {
    /// `generated::unicycle::park::Parker`.
    Unicycle(generated::unicycle::park::Parker, generated::unicycle::Params),
    /// `generated::car::park::Parker`.
    Car(generated::car::park::Parker, generated::car::Params),
    /// `generated::car_trailer::park::Parker`.
    CarTrailer(generated::car_trailer::park::Parker, generated::car_trailer::Params),
}

impl Generated {
    /// The generated controller of `robot` tuned as `park` says (goal at the origin).
    pub fn new(robot: Vehicle, park: Park) -> Generated {
        let stop_box = stop_box(robot, park.tolerance, park.length_scale);
        macro_rules! config {
            ($m:ident, $params:expr, $goal:expr) => {{
                let mut c = generated::$m::park::Config::defaults(&$params);
                c.limits = generated::$m::park::Limits {
                    speed: park.limits.speed,
                    turn: park.limits.turn,
                    tan_steer: park.limits.steer.tan(),
                };
                c.length_scale = park.length_scale;
                c.cruise = park.scaling == Scaling::Cruise;
                c.stop_box = stop_box.clone().try_into().expect("the robot's order");
                c.window = park.window;
                c.progress = park.progress;
                c.goal = $goal;
                generated::$m::park::Parker::new(c)
            }};
        }
        let gamma = park.gamma;
        match robot {
            Vehicle::Unicycle => {
                let p = generated::unicycle::Params { gamma, beta: 0.0 };
                let goal =
                    generated::unicycle::park::Goal { x: 0.0, y: 0.0, theta: 0.0, cos_theta: 1.0, sin_theta: 0.0 };
                Generated::Unicycle(config!(unicycle, p, goal), p)
            }
            Vehicle::Car { wheelbase } => {
                let p = generated::car::Params { gamma, beta: 0.0, wheelbase };
                let goal = generated::car::park::Goal { x: 0.0, y: 0.0, cos_theta: 1.0, sin_theta: 0.0 };
                Generated::Car(config!(car, p, goal), p)
            }
            Vehicle::CarTrailer { wheelbase, hitch } => {
                let p = generated::car_trailer::Params { gamma, beta: 0.0, wheelbase, hitch };
                // the goal pose of the tractor: at (d, 0), so the trailer's axle is at the origin
                let goal = generated::car_trailer::park::Goal { x: hitch, y: 0.0, cos_theta: 1.0, sin_theta: 0.0 };
                Generated::CarTrailer(config!(car_trailer, p, goal), p)
            }
        }
    }
}

impl Parking for Generated {
    fn control(&self, q: &[f64]) -> Result<[f64; 2], Domain> {
        match self {
            Generated::Unicycle(c, p) => c.control(&unicycle_pose(q), p).map_err(|r| refused("unicycle", r as u8)),
            Generated::Car(c, p) => c.control(&car_pose(q), p).map_err(|r| refused("car", r as u8)),
            Generated::CarTrailer(c, p) => c.control(&trailer_pose(q), p).map_err(|r| refused("car-trailer", r as u8)),
        }
    }
    fn update(&mut self, q: &[f64], dt: f64) -> Result<(), Domain> {
        match self {
            Generated::Unicycle(c, p) => c.update(&unicycle_pose(q), p, dt).map_err(|r| refused("unicycle", r as u8)),
            Generated::Car(c, p) => c.update(&car_pose(q), p, dt).map_err(|r| refused("car", r as u8)),
            Generated::CarTrailer(c, p) => {
                c.update(&trailer_pose(q), p, dt).map_err(|r| refused("car-trailer", r as u8))
            }
        }
    }
    fn mode(&self) -> &'static str {
        use generated::unicycle::park::Mode as U;
        let code = match self {
            Generated::Unicycle(c, _) => c.mode() as u8,
            Generated::Car(c, _) => c.mode() as u8,
            Generated::CarTrailer(c, _) => c.mode() as u8,
        };
        match code {
            c if c == U::Epd as u8 => "epd",
            c if c == U::Kick as u8 => "kick",
            c if c == U::Approach as u8 => "approach",
            _ => "hold",
        }
    }
}

/// Which implementation of `epd-park` a run uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Implementation {
    /// The generated, certified robot module (what a robot runs).
    Generated,
    /// This crate's reference ([`Parker`]).
    Reference,
}

/// One run of `epd-park` (the generated module) as a digital controller: every
/// `park.sample` the inputs are computed and held (RK4 of the kinematics, 4
/// steps per sample), then the supervisor is updated; a row per sample with
/// the inputs applied from then on, and the mode. Ends at `t_end` or when
/// parked (the last row is the parked pose, its inputs zero under cruise).
pub fn run(robot: Vehicle, park: Park, q0: &[f64], t_end: f64) -> (RobotRun, Vec<&'static str>) {
    run_with(robot, park, q0, t_end, Implementation::Generated)
}

/// [`run`] with the implementation chosen.
pub fn run_with(
    robot: Vehicle,
    park: Park,
    q0: &[f64],
    t_end: f64,
    implementation: Implementation,
) -> (RobotRun, Vec<&'static str>) {
    let mut parker: Box<dyn Parking> = match implementation {
        Implementation::Generated => Box::new(Generated::new(robot, park)),
        Implementation::Reference => Box::new(Parker::new(robot, park)),
    };
    let mut rows = Vec::new();
    let mut modes = Vec::new();
    let mut q = q0.to_vec();
    let steps = (t_end / park.sample).round() as usize;
    if let Err(e) = parker.update(&q, 0.0) {
        return (RobotRun { robot, rows, stop: Some((0.0, format!("the law refused the pose: {e}"))) }, modes);
    }
    for k in 0..=steps {
        let t = k as f64 * park.sample;
        let u = match parker.control(&q) {
            Ok(u) => u,
            Err(e) => {
                return (RobotRun { robot, rows, stop: Some((t, format!("the law refused the pose: {e}"))) }, modes);
            }
        };
        rows.push(RobotSample { t, q: q.clone(), u });
        modes.push(parker.mode());
        if parker.mode() == "hold" || k == steps {
            break;
        }
        q = hold(robot, &q, u, park.sample);
        if let Err(e) = parker.update(&q, park.sample) {
            return (RobotRun { robot, rows, stop: Some((t, format!("the law refused the pose: {e}"))) }, modes);
        }
    }
    (RobotRun { robot, rows, stop: None }, modes)
}

/// The pose after `h` with the inputs `u` held: RK4 of the kinematics, 4 steps.
pub fn hold(robot: Vehicle, q: &[f64], u: [f64; 2], h: f64) -> Vec<f64> {
    let f = |q: &[f64]| {
        let mut d = vec![0.0; q.len()];
        robot.kinematics(q, u, &mut d);
        d
    };
    let mut q = q.to_vec();
    for _ in 0..4 {
        q = crate::hybrid::sigma::rk4(&q, h / 4.0, f);
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::summary::{distance, heading_error, summarize};

    fn parked(robot: Vehicle, run: &RobotRun, tol: Tolerance) -> bool {
        let q = &run.rows.last().expect("rows").q;
        distance(robot, q) <= tol.distance && heading_error(robot, q) <= tol.heading
    }

    #[test]
    fn the_aligned_and_offset_cars_park() {
        let car = Vehicle::Car { wheelbase: 0.5 };
        let park = Park::defaults(car);
        for q0 in [[-2.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [1.0, -0.5, 0.3, -0.2]] {
            let (run, modes) = run(car, park, &q0, 120.0);
            assert!(run.stop.is_none(), "{q0:?}: {:?}", run.stop);
            assert!(parked(car, &run, park.tolerance), "{q0:?}: ends at {:?}", run.rows.last().unwrap().q);
            assert_eq!(modes.last(), Some(&"hold"));
            for r in &run.rows {
                assert!(
                    r.u[0].abs() <= park.limits.speed * (1.0 + 1e-12)
                        && r.u[1].abs() <= park.limits.turn * (1.0 + 1e-12)
                );
                assert!(r.q[3].abs() <= park.limits.steer, "{q0:?}: steering {} at t = {}", r.q[3], r.t);
            }
            let s = summarize(&run).expect("rows");
            assert!(s.path_length < 12.0, "{q0:?}: {s:?}");
        }
    }

    #[test]
    fn the_unicycle_pointing_at_its_goal_parks_with_its_heading() {
        let park = Park::defaults(Vehicle::Unicycle);
        let (run, _) = run(Vehicle::Unicycle, park, &[-1.7552, -0.9589, 0.5], 60.0);
        assert!(parked(Vehicle::Unicycle, &run, park.tolerance), "{:?}", run.rows.last().unwrap());
    }

    #[test]
    fn the_generated_controllers_drive_as_the_reference() {
        let robots = [
            (Vehicle::Unicycle, vec![vec![-1.7552, -0.9589, 0.5], vec![0.0, 1.0, 0.0], vec![1.2, 0.4, 2.5]]),
            (
                Vehicle::Car { wheelbase: 0.5 },
                vec![vec![-2.0, 0.0, 0.0, 0.0], vec![0.0, 1.0, 0.0, 0.0], vec![1.0, -0.5, 0.3, -0.2]],
            ),
            (
                Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 },
                vec![vec![-1.2, 0.0, 0.0, 0.0, 0.0], vec![0.8, 1.0, 0.0, 0.0, 0.0], vec![2.1, -0.98, 0.28, 0.0, 0.55]],
            ),
        ];
        // the same robots in centimetres (ℓ = 100): the length scale is applied alike
        let in_cm = |robot: Vehicle, q0: &[f64]| {
            let robot = match robot {
                Vehicle::Unicycle => Vehicle::Unicycle,
                Vehicle::Car { wheelbase } => Vehicle::Car { wheelbase: 100.0 * wheelbase },
                Vehicle::CarTrailer { wheelbase, hitch } => {
                    Vehicle::CarTrailer { wheelbase: 100.0 * wheelbase, hitch: 100.0 * hitch }
                }
            };
            let mut q = q0.to_vec();
            q[0] *= 100.0;
            q[1] *= 100.0;
            (robot, q)
        };
        let mut cases = Vec::new();
        for (robot, starts) in robots {
            for q0 in starts {
                cases.push((robot, Park::defaults(robot), q0.clone()));
                let (r, q) = in_cm(robot, &q0);
                let mut park = Park::defaults(r);
                park.length_scale = 100.0;
                park.limits.speed *= 100.0;
                park.tolerance.distance *= 100.0;
                cases.push((r, park, q));
            }
        }
        for (robot, park, q0) in cases {
            {
                let (a, ma) = run_with(robot, park, &q0, 60.0, Implementation::Generated);
                let (b, mb) = run_with(robot, park, &q0, 60.0, Implementation::Reference);
                // The same modes in the same order, each switch within three samples
                // (rounding differs at a threshold: the two compute the same
                // quantities in another order).
                let (sa, sb) = (switches(&ma), switches(&mb));
                assert_eq!(sa.iter().map(|s| s.1).collect::<Vec<_>>(), sb.iter().map(|s| s.1).collect::<Vec<_>>());
                for (x, y) in sa.iter().zip(&sb) {
                    assert!(x.0.abs_diff(y.0) <= 3, "{}: {q0:?}: switches {sa:?} vs {sb:?}", robot.name());
                }
                if sa == sb {
                    for (r, s) in a.rows.iter().zip(&b.rows) {
                        for (x, y) in r.q.iter().zip(&s.q) {
                            let scale = 1.0 + x.abs();
                            assert!(
                                (x - y).abs() < 1e-9 * scale,
                                "{}: {q0:?} at t = {}: {:?} vs {:?}",
                                robot.name(),
                                r.t,
                                r.q,
                                s.q
                            );
                        }
                    }
                } else {
                    // a switch one sample apart: the paths part by a sample's travel; both park
                    use crate::robot::summary::{distance, heading_error};
                    for run in [&a, &b] {
                        let q = &run.rows.last().expect("rows").q;
                        assert!(
                            distance(robot, q) <= park.tolerance.distance
                                && heading_error(robot, q) <= park.tolerance.heading
                        );
                    }
                }
            }
        }
    }

    /// `(row, mode)` where the mode changes.
    pub(super) fn switches(modes: &[&'static str]) -> Vec<(usize, &'static str)> {
        modes.iter().enumerate().filter(|(i, m)| *i == 0 || modes[i - 1] != **m).map(|(i, m)| (i, *m)).collect()
    }

    #[test]
    fn the_same_car_in_centimetres_takes_the_same_path() {
        let m = Vehicle::Car { wheelbase: 0.5 };
        let cm = Vehicle::Car { wheelbase: 50.0 };
        let park_m = Park::defaults(m);
        let mut park_cm = park_m;
        park_cm.length_scale = 100.0;
        park_cm.limits.speed = 100.0;
        park_cm.tolerance.distance = 5.0;
        let (a, _) = run(m, park_m, &[1.0, -0.5, 0.3, -0.2], 60.0);
        let (b, _) = run(cm, park_cm, &[100.0, -50.0, 0.3, -0.2], 60.0);
        assert_eq!(a.rows.len(), b.rows.len());
        for (r, s) in a.rows.iter().zip(&b.rows) {
            assert!((r.q[0] * 100.0 - s.q[0]).abs() < 1e-6 && (r.q[1] * 100.0 - s.q[1]).abs() < 1e-6);
            assert!((r.q[2] - s.q[2]).abs() < 1e-8);
        }
    }
}

#[cfg(test)]
mod measure {
    use super::*;
    use crate::robot::summary::{distance, heading_error, summarize};
    use rand::{Rng, SeedableRng};

    #[allow(clippy::approx_constant)] // the headings' range as first drawn: the seeded poses stay the same
    fn poses(robot: Vehicle, count: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        (0..count)
            .map(|_| {
                let r: f64 = rng.random_range(1.0..2.0);
                let b: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                let goal = robot.goal();
                match robot {
                    Vehicle::Unicycle => vec![r * b.cos(), r * b.sin(), rng.random_range(-3.14159..3.14159)],
                    Vehicle::Car { .. } => vec![r * b.cos(), r * b.sin(), rng.random_range(-1.2..1.2), 0.0],
                    Vehicle::CarTrailer { .. } => {
                        let t1: f64 = rng.random_range(-1.0..1.0);
                        vec![goal[0] + r * b.cos(), r * b.sin(), t1 + rng.random_range(-0.5..0.5), 0.0, t1]
                    }
                }
            })
            .collect()
    }

    fn stats(robot: Vehicle, extra: &[Vec<f64>]) {
        let park = Park::defaults(robot);
        let mut all: Vec<Vec<f64>> = extra.to_vec();
        all.extend(poses(robot, 100, 22));
        let (mut ok, mut times, mut paths) = (0, Vec::new(), Vec::new());
        for q0 in &all {
            let (run, modes) = run(robot, park, q0, 120.0);
            let q = &run.rows.last().unwrap().q;
            let good = run.stop.is_none()
                && distance(robot, q) <= park.tolerance.distance
                && heading_error(robot, q) <= park.tolerance.heading;
            let s = summarize(&run).expect("rows");
            if good {
                ok += 1;
                times.push(run.rows.last().unwrap().t);
                paths.push(s.path_length);
            } else {
                println!("FAIL {q0:?}: {:?} at {:?}; modes {:?}", run.stop, q, modes.last());
            }
        }
        times.sort_by(f64::total_cmp);
        paths.sort_by(f64::total_cmp);
        println!(
            "{}: {ok}/{} parked; time median {:.1} max {:.1}; path median {:.2} max {:.2}",
            robot.name(),
            all.len(),
            times[times.len() / 2],
            times.last().unwrap(),
            paths[paths.len() / 2],
            paths.last().unwrap()
        );
    }

    #[test]
    #[ignore = "a measurement (run with --release --ignored --nocapture)"]
    fn parking_statistics() {
        stats(Vehicle::Unicycle, &[vec![-1.7552, -0.9589, 0.5], vec![-2.0, 0.0, 0.0], vec![0.0, 1.0, 0.0]]);
        stats(Vehicle::Car { wheelbase: 0.5 }, &[vec![-2.0, 0.0, 0.0, 0.0], vec![0.0, 1.0, 0.0, 0.0]]);
        let trailer = Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 };
        stats(trailer, &[vec![-1.2, 0.0, 0.0, 0.0, 0.0], vec![0.8, 1.0, 0.0, 0.0, 0.0]]);
    }
}
#[cfg(test)]
mod far_starts {
    use super::*;

    /// Starts far away (the unicycle beyond the fixed excursion box) and at
    /// the heading limit (the car at |θ| up to 1.49 with the wheels straight):
    /// both implementations park, alike.
    #[test]
    fn far_and_edge_starts_park_alike_in_both_implementations() {
        let car = Vehicle::Car { wheelbase: 0.5 };
        let trailer = Vehicle::CarTrailer { wheelbase: 0.5, hitch: 0.8 };
        for (robot, q) in [
            (car, vec![1.0, 1.0, 1.45, 0.0]),
            (car, vec![-1.0, -1.0, 1.49, 0.0]),
            (car, vec![0.5, -1.0, -1.48, 0.0]),
            (car, vec![-8.0, 3.0, 0.5, 0.0]),
            (Vehicle::Unicycle, vec![-9.0, 6.0, 3.0]),
            (Vehicle::Unicycle, vec![20.0, -15.0, -2.0]),
            (trailer, vec![1.0, 1.0, 1.3, 0.0, 0.1]),
            (trailer, vec![-9.0, 5.0, 0.8, 0.0, 0.5]),
        ] {
            let park = Park::defaults(robot);
            let (a, ma) = run_with(robot, park, &q, 120.0, Implementation::Reference);
            let (b, mb) = run_with(robot, park, &q, 120.0, Implementation::Generated);
            assert_eq!(super::tests::switches(&ma), super::tests::switches(&mb), "{}: {q:?}", robot.name());
            for (run, modes) in [(&a, &ma), (&b, &mb)] {
                assert_eq!(modes.last(), Some(&"hold"), "{}: {q:?} does not park", robot.name());
                let end = &run.rows.last().expect("rows").q;
                assert!(crate::robot::summary::distance(robot, end) <= park.tolerance.distance, "{q:?}: {end:?}");
            }
        }
    }
}
