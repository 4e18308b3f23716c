//! Wheeled robots in their own coordinates (issue 14): the kinematics of the
//! unicycle, of the kinematic car and of the car with a trailer as vector fields, their change of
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
//! - **Car with one trailer** (hitch length `d > 0`, [`Robot::car_trailer`]):
//!   order 5 from the trailer's axle `(x − d·cos θ1, y − d·sin θ1)`; on
//!   `|θ1|, |θ0 − θ1|, |φ| < π/2`.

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
    /// How the emitted code names and computes what it reads.
    pub code: Code,
}

/// The robot as the emitted controller sees it (`crate::codegen::robot`):
/// the fields of its `Pose`, where each ring variable comes from, and the
/// names of its inputs.
#[derive(Clone, Debug)]
pub struct Code {
    /// The `Pose` fields, in order, with their docs.
    pub pose: Vec<(&'static str, &'static str)>,
    /// The physical parameters (the ring's parameters, in order): field name and doc.
    pub params: Vec<(&'static str, &'static str)>,
    /// Each ring variable the formulas read, as an expression over the pose
    /// fields, the parameters and `w1`, `w2` (e.g. `c` ← `cos_theta`).
    pub bindings: Vec<(usize, &'static str)>,
    /// The physical inputs, as the result is documented (`v`, `omega`).
    pub inputs: [&'static str; 2],
    /// `(cos, sin)` pose fields of one angle: checked `cos² + sin² ≈ 1`.
    pub unit: Vec<(&'static str, &'static str)>,
    /// Ring variables that must be `> 0` on the domain, with the condition in words.
    pub positive: Vec<(usize, &'static str)>,
}

impl Robot {
    /// The models by name.
    pub fn by_name(name: &str) -> Option<Robot> {
        match name {
            "unicycle" => Some(Robot::unicycle()),
            "car" => Some(Robot::car()),
            "car-trailer" => Some(Robot::car_trailer()),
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

    /// `f` with numerator and denominator reduced modulo the relations and
    /// their greatest common divisor cancelled: the same function on the
    /// configuration space (where the relations hold), fewer terms.
    pub fn simplify(&self, f: &Frac) -> Frac {
        let (num, den) = (self.reduce(&f.num), self.reduce(&f.den));
        let g = num.gcd(&den);
        if g.is_one() || num.is_zero() {
            return Frac { num, den };
        }
        let div = |p: &Poly| p.try_div(&g).expect("the gcd divides");
        Frac { num: div(&num), den: div(&den) }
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
            code: Code {
                pose: vec![
                    ("x", "`x`: position."),
                    ("y", "`y`: position."),
                    (
                        "theta",
                        "`θ`: heading, as a continuous angle (the law drives `z1 = θ` to 0, so `θ` and `θ + 2π` are different states).",
                    ),
                    ("cos_theta", "`cos θ`."),
                    ("sin_theta", "`sin θ`."),
                ],
                params: vec![],
                bindings: vec![
                    (0, "x"),
                    (1, "y"),
                    (2, "theta"),
                    (3, "sin_theta"),
                    (4, "cos_theta"),
                    (7, "w1"),
                    (8, "w2"),
                ],
                inputs: ["v", "omega"],
                unit: vec![("cos_theta", "sin_theta")],
                positive: vec![],
            },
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
            code: Code {
                pose: vec![
                    ("x", "`x`: position of the rear axle."),
                    ("y", "`y`: position of the rear axle."),
                    ("cos_theta", "`cos θ`, of the heading `θ`."),
                    ("sin_theta", "`sin θ`."),
                    ("cos_phi", "`cos φ`, of the steering angle `φ`."),
                    ("sin_phi", "`sin φ`."),
                ],
                params: vec![("wheelbase", "`L > 0`: the wheelbase.")],
                bindings: vec![
                    (0, "x"),
                    (1, "y"),
                    (3, "sin_theta"),
                    (4, "cos_theta"),
                    (6, "sin_phi"),
                    (7, "cos_phi"),
                    (10, "w1"),
                    (11, "w2"),
                    (12, "wheelbase"),
                ],
                inputs: ["v", "phi_dot"],
                unit: vec![("cos_theta", "sin_theta"), ("cos_phi", "sin_phi")],
                positive: vec![(4, "|θ| < π/2"), (7, "|φ| < π/2")],
            },
            ring: ring.clone(),
        };
        robot.complete_inputs();
        robot
    }

    /// The input map of a car-like robot whose first input `v` drives `z1`
    /// and whose second `ψ` steers only `z2`: `w1 = ż1 = (L_v z1)·v`,
    /// `w2 = ż2 = a·v + b·ψ` with `a = L_v z2`, `b = L_ψ z2`, and its inverse
    /// `v = w1/(L_v z1)`, `ψ = (w2 − a·v)/b`.
    fn complete_inputs(&mut self) {
        let lv_z1 = self.simplify(&self.lie(0, &self.z[0]));
        let (a, b) = (self.simplify(&self.lie(0, &self.z[1])), self.simplify(&self.lie(1, &self.z[1])));
        let zero = Frac::poly(self.ring.zero());
        self.input_map = vec![vec![lv_z1.clone(), zero], vec![a.clone(), b.clone()]];
        let (w1, w2) =
            (Frac::poly(self.ring.var(self.chained_inputs[0])), Frac::poly(self.ring.var(self.chained_inputs[1])));
        let v_of_w = self.simplify(&w1.mul(&Frac::ratio(lv_z1.den.clone(), lv_z1.num.clone())));
        let psi = w2.sub(&a.mul(&v_of_w)).mul(&Frac::ratio(b.den.clone(), b.num.clone()));
        self.inverse_inputs = vec![v_of_w, self.simplify(&psi)];
    }

    /// The kinematic car with wheelbase `L > 0` pulling one trailer hitched
    /// at its rear axle, hitch length `d > 0` (Murray & Sastry 1993; Sørdalen
    /// 1993): `ẋ = v·cos θ0, ẏ = v·sin θ0, θ̇0 = v·tan φ/L,
    /// θ̇1 = v·sin(θ0 − θ1)/d, φ̇ = ψ`, with `(x, y)` the car's rear axle,
    /// `θ0` its heading, `θ1` the trailer's. The configuration is carried as
    /// `(x, y, θ1, Δ = θ0 − θ1, φ)`, so `cos θ0 = cos Δ·cos θ1 − sin Δ·sin θ1`,
    /// `sin θ0 = sin Δ·cos θ1 + cos Δ·sin θ1`.
    ///
    /// Chained coordinates of order 5 from the trailer's axle `(x1, y1) =
    /// (x − d·cos θ1, y − d·sin θ1)`, a flat output: `z1 = x1`, `z5 = y1`,
    /// `z4 = tan θ1`, `z3 = tan Δ/(d·cos³θ1)`, `z2 = (L_v z3)/(L_v z1)`;
    /// `w1 = ż1 = v·cos Δ·cos θ1`. On `|θ1|, |Δ|, |φ| < π/2`.
    pub fn car_trailer() -> Robot {
        let wheelbase = Parameter::new("L", Assumption::Positive, "`L > 0`: the wheelbase.");
        let hitch = Parameter::new("d", Assumption::Positive, "`d > 0`: the hitch length.");
        let ring = Robot::ring_of(
            &[
                "x", "y", "theta1", "s1", "c1", "delta", "sdelta", "cdelta", "phi", "sphi", "cphi", "v", "psi", "w1",
                "w2",
            ],
            vec![wheelbase, hitch],
        );
        let v = |i| ring.var(i);
        let (l, d) = (v(15), v(16));
        let (s1, c1, sd, cd, sp, cp) = (v(3), v(4), v(6), v(7), v(9), v(10));
        let zero = || Frac::poly(ring.zero());
        let one = || Frac::poly(ring.constant(1.into()));
        let cos0 = sub(&mul(&cd, &c1), &mul(&sd, &s1));
        let sin0 = add(&mul(&sd, &c1), &mul(&cd, &s1));
        let theta1_dot = Frac::ratio(sd.clone(), d.clone());
        let g_v = vec![
            Frac::poly(cos0),
            Frac::poly(sin0),
            theta1_dot.clone(),
            Frac::ratio(sp.clone(), mul(&l, &cp)).sub(&theta1_dot),
            zero(),
        ];
        let g_psi = vec![zero(), zero(), zero(), zero(), one()];
        let c1_3 = mul(&mul(&c1, &c1), &c1);
        let z3 = Frac::ratio(sd.clone(), mul(&mul(&d, &cd), &c1_3));
        let mut robot = Robot {
            name: "car-trailer",
            title: "the kinematic car with one trailer ẋ = v·cos θ0, ẏ = v·sin θ0, θ̇0 = v·tan φ/L, \
                    θ̇1 = v·sin(θ0 − θ1)/d, φ̇ = ψ"
                .into(),
            configuration: vec![0, 1, 2, 5, 8],
            angles: vec![
                Angle { theta: 2, cos: 4, sin: 3 },
                Angle { theta: 5, cos: 7, sin: 6 },
                Angle { theta: 8, cos: 10, sin: 9 },
            ],
            inputs: vec![11, 12],
            chained_inputs: vec![13, 14],
            fields: vec![g_v, g_psi],
            z: vec![
                Frac::poly(sub(&v(0), &mul(&d, &c1))),
                zero(),
                z3,
                Frac::ratio(s1.clone(), c1.clone()),
                Frac::poly(sub(&v(1), &mul(&d, &s1))),
            ],
            input_map: vec![],
            inverse_inputs: vec![],
            domain: "|θ1| < π/2, |θ0 − θ1| < π/2 and |φ| < π/2 (cos θ1, cos(θ0 − θ1), cos φ ≠ 0)".into(),
            nonzero: vec![4, 7, 10],
            code: Code {
                pose: vec![
                    ("x", "`x`: position of the car's rear axle."),
                    ("y", "`y`: position of the car's rear axle."),
                    ("cos_theta", "`cos θ0`, of the car's heading `θ0`."),
                    ("sin_theta", "`sin θ0`."),
                    ("cos_phi", "`cos φ`, of the steering angle `φ`."),
                    ("sin_phi", "`sin φ`."),
                    ("cos_theta1", "`cos θ1`, of the trailer's heading `θ1`."),
                    ("sin_theta1", "`sin θ1`."),
                ],
                params: vec![("wheelbase", "`L > 0`: the wheelbase."), ("hitch", "`d > 0`: the hitch length.")],
                bindings: vec![
                    (0, "x"),
                    (1, "y"),
                    (3, "sin_theta1"),
                    (4, "cos_theta1"),
                    // sin(θ0 − θ1), cos(θ0 − θ1)
                    (6, "sin_theta * cos_theta1 - cos_theta * sin_theta1"),
                    (7, "cos_theta * cos_theta1 + sin_theta * sin_theta1"),
                    (9, "sin_phi"),
                    (10, "cos_phi"),
                    (13, "w1"),
                    (14, "w2"),
                    (15, "wheelbase"),
                    (16, "hitch"),
                ],
                inputs: ["v", "phi_dot"],
                unit: vec![("cos_theta", "sin_theta"), ("cos_phi", "sin_phi"), ("cos_theta1", "sin_theta1")],
                positive: vec![(4, "|θ1| < π/2"), (7, "|θ0 − θ1| < π/2"), (10, "|φ| < π/2")],
            },
            ring: ring.clone(),
        };
        let (lv_z3, lv_z1) = (robot.lie(0, &robot.z[2]), robot.lie(0, &robot.z[0]));
        robot.z[1] = robot.simplify(&lv_z3.mul(&Frac::ratio(lv_z1.den.clone(), lv_z1.num.clone())));
        robot.complete_inputs();
        robot
    }
}
