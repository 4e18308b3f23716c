//! Two unicycle pose controllers a robotics user would pick instead of EPD,
//! implemented from their papers. Both park the unicycle `ẋ = v cos θ,
//! ẏ = v sin θ, θ̇ = ω` at the origin with heading 0, and both work in polar
//! coordinates of the robot relative to the goal, which are undefined at the
//! goal itself: each says below what it does there.

use std::f64::consts::PI;

use super::model::wrap;

/// Park & Kuipers' smooth control law for graceful motion, as implemented by
/// ROS 2's `nav2_graceful_controller` (`SmoothControlLaw`).
///
/// J. J. Park and B. Kuipers, "A smooth control law for graceful motion of
/// differential wheeled mobile robots in 2D environment", IEEE ICRA 2011,
/// pp. 4896–4902. Egocentric polar coordinates of the goal: `r` the distance,
/// `φ` the goal's orientation and `δ` the robot's heading, both relative to
/// the line of sight from the robot to the goal (for the goal at the origin
/// with heading 0 and the robot at `(x, y, θ)`: with the bearing
/// `ψ = atan2(−y, −x)`, `φ = wrap(−ψ)`, `δ = wrap(θ − ψ)`). The law is a path
/// curvature
///
/// `κ = −(1/r)·[k_δ·(δ − arctan(−k_φ φ)) + (1 + k_φ/(1 + (k_φ φ)²))·sin δ]`,
///
/// the speed `v = v_max / (1 + β|κ|^λ)` and `ω = κ·v`. As in the ROS 2
/// implementation, within the slowdown radius the speed is also limited to
/// `v_max·r/r_slow` (this is what makes `ω = κ v` stay bounded as `r → 0`),
/// and when `|ω|` would exceed `ω_max` the speed is reduced to
/// `ω_max/|κ|`, so the commanded curvature is kept. Not taken from ROS 2:
/// the minimum speed `v_linear_min` (with it the robot never stops; ROS 2
/// relies on its goal checker) and the initial rotation.
///
/// At the goal the law is singular (`κ ~ 1/r`, the angles undefined). Here,
/// as ROS 2's final rotation does, once `r < goal_radius` (1 mm) the robot
/// stops translating and turns in place: `v = 0`,
/// `ω = −clamp(k_rot·wrap(θ), ±ω_max)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParkKuipers {
    /// `k_φ` (ROS 2's `k_phi`).
    pub k_phi: f64,
    /// `k_δ` (ROS 2's `k_delta`).
    pub k_delta: f64,
    /// `β` of the speed rule.
    pub beta: f64,
    /// `λ` of the speed rule.
    pub lambda: f64,
    /// Maximum speed (m/s).
    pub v_max: f64,
    /// Maximum turn rate (rad/s).
    pub omega_max: f64,
    /// Radius within which the speed drops linearly to 0 (m).
    pub slowdown_radius: f64,
    /// Below this distance, rotate in place (m).
    pub goal_radius: f64,
    /// Gain of the final rotation (1/s).
    pub k_rot: f64,
}

impl Default for ParkKuipers {
    /// `k_φ = 2`, `k_δ = 1`, `β = 0.4`, `λ = 2`; `v_max = 0.5 m/s`,
    /// `ω_max = 1 rad/s`, slowdown radius 1.5 m (ROS 2's defaults); goal
    /// radius 1 mm, `k_rot = 1/s`.
    fn default() -> Self {
        ParkKuipers {
            k_phi: 2.0,
            k_delta: 1.0,
            beta: 0.4,
            lambda: 2.0,
            v_max: 0.5,
            omega_max: 1.0,
            slowdown_radius: 1.5,
            goal_radius: 1e-3,
            k_rot: 1.0,
        }
    }
}

impl ParkKuipers {
    /// The law and its gains in words.
    pub fn describe(&self) -> String {
        format!(
            "Park-Kuipers (k_phi = {}, k_delta = {}, beta = {}, lambda = {}, v_max = {} m/s)",
            self.k_phi, self.k_delta, self.beta, self.lambda, self.v_max
        )
    }

    /// The curvature `κ(r, φ, δ)`.
    pub fn curvature(&self, r: f64, phi: f64, delta: f64) -> f64 {
        let k = self.k_phi;
        let proportional = self.k_delta * (delta - (-k * phi).atan());
        let feedback = (1.0 + k / (1.0 + (k * phi) * (k * phi))) * delta.sin();
        -(proportional + feedback) / r
    }

    /// `(v, ω)` at the pose `(x, y, θ)`.
    pub fn control(&self, q: [f64; 3]) -> [f64; 2] {
        let [x, y, theta] = q;
        let r = x.hypot(y);
        if r < self.goal_radius {
            return [0.0, -(self.k_rot * wrap(theta)).clamp(-self.omega_max, self.omega_max)];
        }
        let bearing = (-y).atan2(-x);
        let (phi, delta) = (wrap(-bearing), wrap(theta - bearing));
        let kappa = self.curvature(r, phi, delta);
        let mut v = self.v_max / (1.0 + self.beta * kappa.abs().powf(self.lambda));
        v = v.min(self.v_max * r / self.slowdown_radius);
        if (kappa * v).abs() > self.omega_max {
            v = self.omega_max / kappa.abs();
        }
        [v, kappa * v]
    }
}

/// Aicardi, Casalino, Bicchi and Balestrino's Lyapunov-based polar law.
///
/// M. Aicardi, G. Casalino, A. Bicchi and A. Balestrino, "Closed loop
/// steering of unicycle-like vehicles via Lyapunov techniques", IEEE Robotics
/// & Automation Magazine 2(1):27–35, 1995 (the polar-coordinate idea after
/// Astolfi). With `e` the distance to the goal, `θ_e` the angle of the
/// vector from the robot to the goal measured from the goal's x axis
/// (`θ_e = atan2(−y, −x)`) and `α = wrap(θ_e − θ)` the angle between the
/// robot's heading and that vector, the kinematics are `ė = −v cos α`,
/// `α̇ = −ω + v sin α / e`, `θ̇_e = v sin α / e`, and the law
///
/// `v = γ·cos α·e`, `ω = k·α + γ·(cos α sin α / α)·(α + h·θ_e)`
///
/// makes `V = ½(e² + α² + h θ_e²)` decrease, `V̇ = −γ cos²α e² − k α²`, with
/// exponential convergence. The angles live in `(−π, π]`, so the law jumps
/// where `θ_e` or `α` wraps (the robot crossing the goal's positive x axis,
/// or the goal passing behind it); `v` changes sign when `|α|` crosses π/2
/// (it backs up). Gains here: `γ = 1/s`, `k = 3/s`, `h = 2` (stable for any
/// positive values; the paper's own simulation gains were not available to
/// us, these give speeds comparable with Park–Kuipers' from 1–2 m). At
/// `e = 0` the angles are undefined: there (`e < 1e-12` m) `v = 0` and
/// `ω = −k·wrap(θ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aicardi {
    /// `γ > 0` (1/s).
    pub gamma: f64,
    /// `k > 0` (1/s).
    pub k: f64,
    /// `h > 0`.
    pub h: f64,
}

impl Default for Aicardi {
    /// `γ = 1`, `k = 3`, `h = 2`.
    fn default() -> Self {
        Aicardi { gamma: 1.0, k: 3.0, h: 2.0 }
    }
}

impl Aicardi {
    /// The law and its gains in words.
    pub fn describe(&self) -> String {
        format!("Aicardi et al. (gamma = {}, k = {}, h = {})", self.gamma, self.k, self.h)
    }

    /// `(e, α, θ_e)` of the pose `(x, y, θ)`.
    pub fn polar(q: [f64; 3]) -> (f64, f64, f64) {
        let [x, y, theta] = q;
        let theta_e = (-y).atan2(-x);
        (x.hypot(y), wrap(theta_e - theta), theta_e)
    }

    /// `(v, ω)` at the pose `(x, y, θ)`.
    pub fn control(&self, q: [f64; 3]) -> [f64; 2] {
        let (e, alpha, theta_e) = Self::polar(q);
        if e < 1e-12 {
            return [0.0, -self.k * wrap(q[2])];
        }
        // sin α / α, continuous at 0.
        let sinc = if alpha.abs() < 1e-8 { 1.0 - alpha * alpha / 6.0 } else { alpha.sin() / alpha };
        let c = alpha.cos();
        let v = self.gamma * c * e;
        let omega = self.k * alpha + self.gamma * c * sinc * (alpha + self.h * theta_e);
        debug_assert!(alpha.abs() <= PI);
        [v, omega]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn park_kuipers_drives_straight_at_a_goal_ahead_and_turns_towards_it() {
        let p = ParkKuipers::default();
        let [v, w] = p.control([-3.0, 0.0, 0.0]);
        assert_eq!((v, w), (0.5, 0.0));
        // Heading a little left of the goal: turn right (clockwise).
        let [v, w] = p.control([-3.0, 0.0, 0.2]);
        assert!(v > 0.0 && w < 0.0, "{v} {w}");
        // Within the goal radius: rotate in place towards heading 0.
        assert_eq!(p.control([1e-4, 0.0, 0.5]), [0.0, -0.5]);
        assert_eq!(p.control([1e-4, 0.0, -3.0]), [0.0, 1.0]);
    }

    #[test]
    fn aicardi_decreases_its_lyapunov_function() {
        let a = Aicardi::default();
        // V̇ = −γ cos²α e² − k α² at a few poses (angles away from the wrap).
        for q in [[-1.0, 0.5, 0.3], [0.5, 1.0, -2.0], [-2.0, -1.0, 1.0]] {
            let (e, alpha, theta_e) = Aicardi::polar(q);
            let [v, w] = a.control(q);
            let (de, dalpha, dtheta_e) = (-v * alpha.cos(), -w + v * alpha.sin() / e, v * alpha.sin() / e);
            let dv = e * de + alpha * dalpha + a.h * theta_e * dtheta_e;
            let expected = -a.gamma * alpha.cos().powi(2) * e * e - a.k * alpha * alpha;
            assert!((dv - expected).abs() < 1e-12, "{q:?}: {dv} vs {expected}");
        }
        assert_eq!(a.control([-1.0, 0.0, 0.0]), [1.0, 0.0]);
    }
}
