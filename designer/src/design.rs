//! The design: energies `H_ℓ`, `H_0`, interconnection matrices `J_ℓ`, `J_0` and
//! damping matrices `R_ℓ`, `R_0` of the target port-Hamiltonian closed loop
//! (paper eq. (cloloo)), and the closed forms a proposition claims for it.

use crate::algebra::matrix::gradient;
use crate::algebra::{Poly, PolyMatrix, Ring, add, mul, neg, scale, sub};
use crate::plant::Plant;
use symbolica::domains::rational::Rational;

/// `H_ℓ`, `H_0`, `β_ℓ`, `J_ℓ`, `R_ℓ`, `J_0`, `R_0` of Proposition 1.
#[derive(Clone, Debug)]
pub struct Design {
    /// Which proposition of the paper this design instantiates.
    pub source: String,
    /// `H_ℓ(x_ℓ)`.
    pub h_ell: Poly,
    /// `H_0(x_0)`.
    pub h_zero: Poly,
    /// The target energy level `β_ℓ ≥ 0`.
    pub beta: Poly,
    /// `J_ℓ(x)`, `n_ℓ × n_ℓ`, indexed in the order of `x_ℓ`.
    pub j_ell: PolyMatrix,
    /// `R_ℓ(x)`, `n_ℓ × n_ℓ`.
    pub r_ell: PolyMatrix,
    /// `J_0(x)`, `n_0 × n_0`.
    pub j_zero: PolyMatrix,
    /// `R_0(x)`, `n_0 × n_0`.
    pub r_zero: PolyMatrix,
    /// What the proposition states the design yields, to be checked.
    pub claims: Claims,
    /// Whether a rational law (with a denominator proven never to vanish) is
    /// acceptable; the chained-form propositions promise a polynomial one.
    pub rational_law_allowed: bool,
}

/// Closed forms a proposition states for its design (e.g. Proposition 4, S2–S3
/// and its proof). Each is verified as an exact identity, never assumed.
#[derive(Clone, Debug, Default)]
pub struct Claims {
    /// `u_ES(x)`.
    pub energy_shaping: Option<Vec<Poly>>,
    /// `u_EPD(x)`.
    pub pumping_damping: Option<Vec<Poly>>,
    /// `Ḣs` along the closed loop.
    pub shifted_energy_rate: Option<Poly>,
    /// `ẋ_0` along the closed loop.
    pub zero_dynamics: Option<Vec<Poly>>,
    /// `Q(x)` with `V̇ = −Q`.
    pub dissipation: Option<Poly>,
}

impl Design {
    /// The design of Proposition 4 for the chained form of order `n`
    /// (Proposition 2 when `n = 3`), as restated in `docs/paper.md#prop4`:
    ///
    /// - `H_ℓ = |x_ℓ|²/2`, `H_0 = x3²/2`, `Hs = H_ℓ − β`;
    /// - `J_0 = 0`, `R_0 = x2²`;
    /// - `J_ℓ[x1,x2] = −x3`, `J_ℓ[x2,x1] = x3`, and for `k = 4..n`
    ///   `J_ℓ[x2,xk] = x3·x(k−1)`, `J_ℓ[xk,x2] = −x3·x(k−1)`;
    /// - `R_ℓ = γ·Hs·e_{x2} e_{x2}ᵀ`.
    pub fn proposition4(plant: &Plant) -> Design {
        let ring = &plant.ring;
        let n = plant.n();
        let ell = &plant.partition.ell;
        let half = Rational::from((1, 2));
        let sum_squares =
            |idx: &[usize]| idx.iter().fold(ring.zero(), |acc, &i| add(&acc, &mul(&ring.var(i), &ring.var(i))));
        let h_ell = scale(&sum_squares(ell), &half);
        let h_zero = scale(&sum_squares(&plant.partition.zero), &half);
        let beta = ring.param("beta");
        let gamma = ring.param("gamma");
        let hs = sub(&h_ell, &beta);
        let pos = |k: usize| ell.iter().position(|&i| i == k - 1).expect("x_k in x_ℓ");
        let (x2, x3) = (ring.x(2), ring.x(3));

        let nl = ell.len();
        let mut j_ell = PolyMatrix::zeros(ring, nl, nl);
        j_ell.set(pos(1), pos(2), neg(&x3));
        j_ell.set(pos(2), pos(1), x3.clone());
        for k in 4..=n {
            let entry = mul(&x3, &ring.x(k - 1));
            j_ell.set(pos(2), pos(k), entry.clone());
            j_ell.set(pos(k), pos(2), neg(&entry));
        }
        let mut r_ell = PolyMatrix::zeros(ring, nl, nl);
        r_ell.set(pos(2), pos(2), mul(&gamma, &hs));
        let j_zero = PolyMatrix::zeros(ring, 1, 1);
        let r_zero = PolyMatrix::from_rows(vec![vec![mul(&x2, &x2)]], 1);

        let claims = Self::proposition4_claims(ring, n, &hs);
        let source = if n == 3 { "Proposition 2" } else { "Proposition 4" };
        Design {
            source: source.into(),
            h_ell,
            h_zero,
            beta,
            j_ell,
            r_ell,
            j_zero,
            r_zero,
            claims,
            rational_law_allowed: false,
        }
    }

    /// The closed forms stated by Proposition 4 (S2, S3 with the sign
    /// corrected: `docs/paper.md#slip-1`) and its proof (`Ḣs`, `ẋ3`).
    fn proposition4_claims(ring: &Ring, n: usize, hs: &Poly) -> Claims {
        let (x2, x3) = (ring.x(2), ring.x(3));
        let gamma = ring.param("gamma");
        let x2sq = mul(&x2, &x2);
        let chain = Self::proposition4_chain(ring, n);
        let energy_shaping = vec![neg(&mul(&x2, &x3)), mul(&x3, &chain)];
        let pumping_damping = vec![ring.zero(), neg(&mul(&mul(&gamma, hs), &x2))];
        let shifted_energy_rate = neg(&mul(&mul(&gamma, &x2sq), hs));
        let zero_dynamics = vec![neg(&mul(&x2sq, &x3))];
        let dissipation = mul(&x2sq, &add(&mul(&x3, &x3), &mul(&gamma, &mul(hs, hs))));
        Claims {
            energy_shaping: Some(energy_shaping),
            pumping_damping: Some(pumping_damping),
            shifted_energy_rate: Some(shifted_energy_rate),
            zero_dynamics: Some(zero_dynamics),
            dissipation: Some(dissipation),
        }
    }

    /// `x1 + x3x4 + … + x(n−1)xn`, the factor of `u2` in Proposition 4 whose
    /// zero set with `x2 = 0` is its undesired set S4.
    pub fn proposition4_chain(ring: &Ring, n: usize) -> Poly {
        (4..=n).fold(ring.x(1), |acc, k| add(&acc, &mul(&ring.x(k - 1), &ring.x(k))))
    }

    /// The shifted energy `Hs = H_ℓ − β_ℓ` (eq. (tilhl)).
    pub fn shifted_energy(&self) -> Poly {
        sub(&self.h_ell, &self.beta)
    }

    /// The total energy `H = H_ℓ + H_0`.
    pub fn total_energy(&self) -> Poly {
        add(&self.h_ell, &self.h_zero)
    }

    /// `∇H_ℓ`, the gradient with respect to `x_ℓ`.
    pub fn grad_ell(&self, plant: &Plant) -> Vec<Poly> {
        gradient(&self.h_ell, &plant.partition.ell)
    }

    /// `∇H_0`, the gradient with respect to `x_0`.
    pub fn grad_zero(&self, plant: &Plant) -> Vec<Poly> {
        gradient(&self.h_zero, &plant.partition.zero)
    }

    /// The Lyapunov function `V = Hs²/2 + H_0` (eq. (v)).
    pub fn lyapunov(&self) -> Poly {
        let hs = self.shifted_energy();
        add(&scale(&mul(&hs, &hs), &Rational::from((1, 2))), &self.h_zero)
    }

    /// `Q(x) = ‖∇H_0‖²_{R_0} + ½ Hs ‖∇H_ℓ‖²_{R_ℓ + R_ℓᵀ}` (eq. (q)).
    pub fn dissipation_definition(&self, plant: &Plant) -> Poly {
        let g0 = self.grad_zero(plant);
        let gl = self.grad_ell(plant);
        let zero_part = crate::algebra::matrix::dot(&g0, &self.r_zero.mul_vec(&g0));
        let sym = self.r_ell.add(&self.r_ell.transpose());
        let ell_part = crate::algebra::matrix::dot(&gl, &sym.mul_vec(&gl));
        let half_hs = scale(&self.shifted_energy(), &Rational::from((1, 2)));
        add(&zero_part, &mul(&half_hs, &ell_part))
    }

    /// The target closed-loop vector field `(J − R)∇H` of eq. (cloloo), in the
    /// plant's coordinates, split into the part that does not involve `R_ℓ`
    /// (energy shaping) and the part `−R_ℓ ∇H_ℓ` (energy pumping-and-damping).
    pub fn target_field(&self, plant: &Plant) -> TargetField {
        let n = plant.n();
        let gl = self.grad_ell(plant);
        let g0 = self.grad_zero(plant);
        let shaping_ell = self.j_ell.mul_vec(&gl);
        let epd_ell = self.r_ell.neg().mul_vec(&gl);
        let shaping_zero = self.j_zero.sub(&self.r_zero).mul_vec(&g0);
        let mut shaping = vec![plant.ring.zero(); n];
        let mut epd = vec![plant.ring.zero(); n];
        for (slot, &i) in plant.partition.ell.iter().enumerate() {
            shaping[i] = shaping_ell[slot].clone();
            epd[i] = epd_ell[slot].clone();
        }
        for (slot, &i) in plant.partition.zero.iter().enumerate() {
            shaping[i] = shaping_zero[slot].clone();
        }
        TargetField { shaping, epd }
    }
}

/// The target vector field `(J − R)∇H = shaping + epd`, in plant coordinates.
#[derive(Clone, Debug)]
pub struct TargetField {
    /// `[J_ℓ ∇H_ℓ ; (J_0 − R_0) ∇H_0]`.
    pub shaping: Vec<Poly>,
    /// `[−R_ℓ ∇H_ℓ ; 0]`.
    pub epd: Vec<Poly>,
}

impl TargetField {
    /// The whole field `(J − R)∇H`.
    pub fn total(&self) -> Vec<Poly> {
        self.shaping.iter().zip(&self.epd).map(|(a, b)| add(a, b)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn proposition2_matrices() {
        crate::symbolic_thread::run(|| {
            let plant = Plant::chained(3);
            let d = Design::proposition4(&plant);
            assert_eq!(d.source, "Proposition 2");
            assert_eq!(d.j_ell.get(0, 1), &neg(&plant.ring.x(3)));
            assert_eq!(d.j_ell.get(1, 0), &plant.ring.x(3));
            let field = d.target_field(&plant).total();
            // ẋ1 target = −x3 ∂H/∂x2 = −x2 x3
            assert_eq!(field[0], neg(&mul(&plant.ring.x(2), &plant.ring.x(3))));
        });
    }

    #[test]
    fn proposition4_interconnection_is_sparse() {
        crate::symbolic_thread::run(|| {
            let plant = Plant::chained(6);
            let d = Design::proposition4(&plant);
            assert_eq!(d.j_ell.rows(), 5);
            assert_eq!(d.j_ell.nonzero_entries().count(), 2 + 2 * 3);
        });
    }
}
