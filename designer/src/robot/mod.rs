//! Wheeled robots in their own coordinates (issue 14): the kinematics of the
//! unicycle and of the kinematic car as vector fields, their change of
//! coordinates to the chained form and the map of their inputs — every
//! quantity an exact rational function of the configuration, with each angle
//! `θ` carried by two ring variables `c = cos θ`, `s = sin θ` modulo
//! `c² + s² − 1` (and `tan θ = s/c`, `sec θ = 1/c` on a domain where
//! `c ≠ 0`). The certificate ([`crate::certificate::transformation`]) proves
//! the transformed kinematics are exactly the chained form.
//!
//! - **Unicycle**, `ẋ = v·cos θ, ẏ = v·sin θ, θ̇ = ω`:
//!   `z = (θ, x·cos θ + y·sin θ, x·sin θ − y·cos θ)`, `w1 = ω`,
//!   `w2 = v − z3·ω` (so `v = w2 + z3·w1`); everywhere.
//! - **Kinematic car** with wheelbase `L > 0`, `ẋ = v·cos θ, ẏ = v·sin θ,
//!   θ̇ = v·tan φ / L, φ̇ = ψ`: `z = (x, tan φ/(L·cos³θ), tan θ, y)`,
//!   `w1 = v·cos θ`, `w2 = ż2`; on `|θ|, |φ| < π/2`.

use crate::algebra::{Assumption, Parameter, Poly, Ring, add, mul, neg, sub};

/// A rational function `num / den` over the robot's ring.
#[derive(Clone, Debug)]
pub struct Frac {
    /// The numerator.
    pub num: Poly,
    /// The denominator (nonzero on the domain).
    pub den: Poly,
}

impl Frac {
    /// `p / 1`.
    pub fn poly(p: Poly) -> Frac {
        let den = p.one();
        Frac { num: p, den }
    }

    /// `a / b`.
    pub fn ratio(a: Poly, b: Poly) -> Frac {
        Frac { num: a, den: b }
    }

    /// `self + other`.
    pub fn add(&self, o: &Frac) -> Frac {
        Frac { num: add(&mul(&self.num, &o.den), &mul(&o.num, &self.den)), den: mul(&self.den, &o.den) }
    }

    /// `self − other`.
    pub fn sub(&self, o: &Frac) -> Frac {
        Frac { num: sub(&mul(&self.num, &o.den), &mul(&o.num, &self.den)), den: mul(&self.den, &o.den) }
    }

    /// `self · other`.
    pub fn mul(&self, o: &Frac) -> Frac {
        Frac { num: mul(&self.num, &o.num), den: mul(&self.den, &o.den) }
    }
}

/// An angle of the configuration: the ring variables of `θ`, `cos θ`, `sin θ`.
#[derive(Clone, Copy, Debug)]
pub struct Angle {
    /// `θ` itself (it may appear in `z`, as the unicycle's `z1 = θ`).
    pub theta: usize,
    /// `cos θ`.
    pub cos: usize,
    /// `sin θ`.
    pub sin: usize,
}

/// A robot model: the kinematics `q̇ = Σ_j g_j(q)·u_j`, its chained
/// coordinates `z(q)` and the input map `w = M(q)·u` with its inverse.
#[derive(Clone, Debug)]
pub struct Robot {
    /// `unicycle`, `car`.
    pub name: &'static str,
    /// What it is, for reports.
    pub title: String,
    /// The ring: the configuration, the trigonometric values, the physical
    /// inputs and the chained inputs, then the parameters.
    pub ring: Ring,
    /// The configuration coordinates (ring variables), in order.
    pub configuration: Vec<usize>,
    /// The angles among them.
    pub angles: Vec<Angle>,
    /// The physical inputs (`v`, `ω` or `v`, `ψ`).
    pub inputs: Vec<usize>,
    /// The chained inputs `w1`, `w2`.
    pub chained_inputs: Vec<usize>,
    /// `g_j`, one entry per configuration coordinate, for each physical input `j`.
    pub fields: Vec<Vec<Frac>>,
    /// `z(q)`.
    pub z: Vec<Frac>,
    /// `M(q)`, `w = M(q)·u`, row by row.
    pub input_map: Vec<Vec<Frac>>,
    /// `u = M(q)⁻¹·w`, one entry per physical input, in the chained inputs.
    pub inverse_inputs: Vec<Frac>,
    /// The domain of validity, in words.
    pub domain: String,
    /// The trigonometric values that must not vanish on the domain.
    pub nonzero: Vec<usize>,
}

impl Robot {
    /// The models by name.
    pub fn by_name(name: &str) -> Option<Robot> {
        match name {
            "unicycle" => Some(Robot::unicycle()),
            "car" => Some(Robot::car()),
            _ => None,
        }
    }

    /// `c² + s² − 1` for every angle.
    pub fn relations(&self) -> Vec<Poly> {
        let r = &self.ring;
        self.angles
            .iter()
            .map(|a| {
                sub(&add(&mul(&r.var(a.cos), &r.var(a.cos)), &mul(&r.var(a.sin), &r.var(a.sin))), &r.constant(1.into()))
            })
            .collect()
    }

    /// `p` reduced modulo the relations: zero exactly when `p` vanishes for
    /// every configuration (the relations, in disjoint variables with coprime
    /// leading terms `s²` — each sine is ordered before its cosine — are a
    /// Gröbner basis), and powers of cosines stay monomials.
    pub fn reduce(&self, p: &Poly) -> Poly {
        self.relations().iter().fold(p.clone(), |acc, rel| acc.quot_rem(rel, false).1)
    }

    /// The Lie derivative of the polynomial `p` along `g_j`: `∂p/∂q·g_j`, with
    /// `d cos θ = −sin θ·dθ`, `d sin θ = cos θ·dθ`.
    fn lie_poly(&self, j: usize, p: &Poly) -> Frac {
        let g = &self.fields[j];
        let mut total = Frac::poly(p.zero());
        for (k, &q) in self.configuration.iter().enumerate() {
            let mut d = p.derivative(q);
            if let Some(a) = self.angles.iter().find(|a| a.theta == q) {
                let r = &self.ring;
                d = add(&d, &sub(&mul(&p.derivative(a.sin), &r.var(a.cos)), &mul(&p.derivative(a.cos), &r.var(a.sin))));
            }
            total = total.add(&Frac::poly(d).mul(&g[k]));
        }
        total
    }

    /// The Lie derivative of `f` along `g_j`.
    pub fn lie(&self, j: usize, f: &Frac) -> Frac {
        let (dn, dd) = (self.lie_poly(j, &f.num), self.lie_poly(j, &f.den));
        // (n/d)' = (n'·d − n·d')/d²
        let num = dn.mul(&Frac::poly(f.den.clone())).sub(&dd.mul(&Frac::poly(f.num.clone())));
        Frac { num: num.num, den: mul(&num.den, &mul(&f.den, &f.den)) }
    }

    /// `ż_k = Σ_j L_{g_j} z_k · u_j`.
    pub fn zdot(&self, k: usize) -> Frac {
        let r = &self.ring;
        (0..self.fields.len())
            .map(|j| self.lie(j, &self.z[k]).mul(&Frac::poly(r.var(self.inputs[j]))))
            .fold(Frac::poly(r.zero()), |a, b| a.add(&b))
    }

    /// The chained form's `ż_k` in `z` and `w = M(q)·u`: `w1`, `w2`, `z_{k−1}·w1`.
    pub fn chained(&self, k: usize) -> Frac {
        let w: Vec<Frac> = self
            .input_map
            .iter()
            .map(|row| {
                row.iter()
                    .zip(&self.inputs)
                    .map(|(m, &u)| m.mul(&Frac::poly(self.ring.var(u))))
                    .fold(Frac::poly(self.ring.zero()), |a, b| a.add(&b))
            })
            .collect();
        match k {
            0 => w[0].clone(),
            1 => w[1].clone(),
            k => self.z[k - 1].mul(&w[0]),
        }
    }

    fn ring_of(states: &[&str], parameters: Vec<Parameter>) -> Ring {
        Ring::new(states.iter().map(|s| s.to_string()).collect(), parameters)
    }

    /// The unicycle (differential drive).
    pub fn unicycle() -> Robot {
        // sin before cos: the normal form modulo s² + c² − 1 then removes s²
        // and keeps powers of cos as monomials.
        let ring = Robot::ring_of(&["x", "y", "theta", "s", "c", "v", "omega", "w1", "w2"], vec![]);
        let v = |i| ring.var(i);
        let (x, y, s, c) = (v(0), v(1), v(3), v(4));
        let one = || Frac::poly(ring.constant(1.into()));
        let zero = || Frac::poly(ring.zero());
        let z3 = sub(&mul(&x, &s), &mul(&y, &c));
        Robot {
            name: "unicycle",
            title: "the unicycle ẋ = v·cos θ, ẏ = v·sin θ, θ̇ = ω".into(),
            configuration: vec![0, 1, 2],
            angles: vec![Angle { theta: 2, cos: 4, sin: 3 }],
            inputs: vec![5, 6],
            chained_inputs: vec![7, 8],
            fields: vec![vec![Frac::poly(c.clone()), Frac::poly(s.clone()), zero()], vec![zero(), zero(), one()]],
            z: vec![Frac::poly(v(2)), Frac::poly(add(&mul(&x, &c), &mul(&y, &s))), Frac::poly(z3.clone())],
            // w1 = ω, w2 = v − z3·ω
            input_map: vec![vec![zero(), one()], vec![one(), Frac::poly(neg(&z3))]],
            // v = w2 + z3·w1, ω = w1
            inverse_inputs: vec![Frac::poly(add(&v(8), &mul(&z3, &v(7)))), Frac::poly(v(7))],
            domain: "every configuration".into(),
            nonzero: vec![],
            ring: ring.clone(),
        }
    }

    /// The kinematic car with wheelbase `L > 0`.
    pub fn car() -> Robot {
        let wheelbase = Parameter::new("L", Assumption::Positive, "`L > 0`: the wheelbase.");
        let ring = Robot::ring_of(
            &["x", "y", "theta", "s", "c", "phi", "sphi", "cphi", "v", "psi", "w1", "w2"],
            vec![wheelbase],
        );
        let v = |i| ring.var(i);
        let l = v(12);
        let (s, c, sp, cp) = (v(3), v(4), v(6), v(7));
        let zero = || Frac::poly(ring.zero());
        let one = || Frac::poly(ring.constant(1.into()));
        let c3 = mul(&mul(&c, &c), &c);
        // θ̇ = v·tan φ / L = v·sφ/(L·cφ)
        let g_v = vec![Frac::poly(c.clone()), Frac::poly(s.clone()), Frac::ratio(sp.clone(), mul(&l, &cp)), zero()];
        let g_psi = vec![zero(), zero(), zero(), one()];
        let z2 = Frac::ratio(sp.clone(), mul(&mul(&l, &c3), &cp));
        let mut robot = Robot {
            name: "car",
            title: "the kinematic car ẋ = v·cos θ, ẏ = v·sin θ, θ̇ = v·tan φ/L, φ̇ = ψ".into(),
            configuration: vec![0, 1, 2, 5],
            angles: vec![Angle { theta: 2, cos: 4, sin: 3 }, Angle { theta: 5, cos: 7, sin: 6 }],
            inputs: vec![8, 9],
            chained_inputs: vec![10, 11],
            fields: vec![g_v, g_psi],
            z: vec![Frac::poly(v(0)), z2, Frac::ratio(s.clone(), c.clone()), Frac::poly(v(1))],
            input_map: vec![],
            inverse_inputs: vec![],
            domain: "|θ| < π/2 and |φ| < π/2 (cos θ ≠ 0, cos φ ≠ 0)".into(),
            nonzero: vec![4, 7],
            ring: ring.clone(),
        };
        // w1 = v·cos θ, w2 = ż2 = L_{g_v} z2 · v + L_{g_ψ} z2 · ψ.
        let (a, b) = (robot.lie(0, &robot.z[1]), robot.lie(1, &robot.z[1]));
        robot.input_map = vec![vec![Frac::poly(c.clone()), zero()], vec![a.clone(), b.clone()]];
        // v = w1/cos θ, ψ = (w2 − a·v)/b.
        let (w1, w2) = (Frac::poly(robot.ring.var(10)), Frac::poly(robot.ring.var(11)));
        let v_of_w = Frac::ratio(w1.num.clone(), c.clone());
        let psi = Frac::ratio(mul(&w2.sub(&a.mul(&v_of_w)).num, &b.den), mul(&w2.sub(&a.mul(&v_of_w)).den, &b.num));
        robot.inverse_inputs = vec![v_of_w, psi];
        robot
    }
}
