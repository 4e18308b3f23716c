//! Spec → [`Plant`] and [`Design`]: every parsed [`Formula`] becomes an exact
//! polynomial over the spec's ring (on the symbolic thread), through the
//! designer's own polynomial helpers; then the checks that need algebra: `J`
//! skew, and `target` proven `≥ 0`.

use super::Spec;
use super::SpecError;
use super::convert::Polynomials;
use super::file::Matrix;
use crate::algebra::sign::{Sign, nonnegative};
use crate::algebra::{Assumption, Parameter, Poly, PolyMatrix, Ring, greek, sub};
use crate::design::{Claims, Design};
use crate::formula::Formula;
use crate::plant::{Coordinates, Partition, Plant};

/// Turns formulas into polynomials over one ring, with `Hs` (the variable
/// after the ring's) once `H_ℓ` and `β_ℓ` are known.
struct Reader<'a> {
    ring: &'a Ring,
    hs: Option<Poly>,
}

impl Reader<'_> {
    fn poly(&self, f: &Formula) -> Poly {
        f.evaluate(&Polynomials::new(self.ring, self.hs.as_ref()))
    }

    fn matrix(&self, m: &[Vec<Formula>]) -> PolyMatrix {
        let cols = m.first().map_or(0, Vec::len);
        PolyMatrix::from_rows(m.iter().map(|row| self.list(row)).collect(), cols)
    }

    fn list(&self, list: &[Formula]) -> Vec<Poly> {
        list.iter().map(|f| self.poly(f)).collect()
    }
}

impl Spec {
    /// `J = −Jᵀ`, checked exactly; the error points at the first offending entry.
    fn skew(&self, j: &PolyMatrix, m: &Matrix, field: &str) -> Result<(), SpecError> {
        let sum = j.add(&j.transpose());
        match sum.nonzero_entries().find(|(a, b, _)| a <= b) {
            None => Ok(()),
            Some((a, b, residual)) => Err(self.error(
                Some(m.get_ref()[a][b].span()),
                &format!("{field}[{}][{}]", a + 1, b + 1),
                format!("{field} is not skew: entry [{0}][{1}] + entry [{1}][{0}] = {residual}, not 0", a + 1, b + 1),
            )),
        }
    }

    /// The target level must be proven `≥ 0` for every admissible parameter
    /// value: the sign certificates (C2, `Q ≥ 0`) rely on it.
    fn target_nonnegative(&self, beta: &Poly, ring: &Ring) -> Result<(), SpecError> {
        let Some(t) = &self.file.design.target else { return Ok(()) };
        let problem = match nonnegative(beta, ring, &[]) {
            Sign::Nonnegative(_) => return Ok(()),
            Sign::Negative(w) => format!("but it is {w}"),
            Sign::Unknown(why) => format!("which is not proven ({why})"),
        };
        Err(self.error(
            Some(t.span()),
            "design.target",
            format!(
                "the target level `{}` must be ≥ 0 for every admissible parameter value (the sign certificates rely on it), {problem}",
                crate::formula::quote(t.get_ref())
            ),
        ))
    }

    /// The plant and design the spec describes. Must run on the symbolic thread.
    pub fn build(&self) -> Result<(Plant, Design), SpecError> {
        let f = &self.file;
        let formulas = self.formulas();
        let states: Vec<String> = f.state.get_ref().iter().map(|s| s.get_ref().clone()).collect();
        let parameters: Vec<Parameter> = f
            .parameters
            .iter()
            .map(|p| {
                let name = p.name.get_ref();
                let positive = p.sign.get_ref().split_whitespace().collect::<String>() == ">0";
                let assumption = if positive { Assumption::Positive } else { Assumption::Nonnegative };
                let math = greek(name).unwrap_or(name);
                let doc = p
                    .doc
                    .as_ref()
                    .map(|d| d.get_ref().clone())
                    .unwrap_or_else(|| format!("`{math} {}`.", if positive { "> 0" } else { "≥ 0" }));
                Parameter { name: name.clone(), math: math.to_string(), assumption, doc }
            })
            .collect();
        let ring = Ring::new(states.clone(), parameters.clone());
        let mut reader = Reader { ring: &ring, hs: None };

        let (s, coordinates) = match &formulas.coordinates {
            None => (reader.matrix(&formulas.s), None),
            Some(c) => {
                let names: Vec<String> = c.variables[..ring.nstate()].to_vec();
                let original = Ring::new(names, parameters);
                let z = Reader { ring: &original, hs: None };
                let s_original = z.matrix(&formulas.s);
                let n = ring.nstate();
                let params = |r: &Ring| (n..r.nvars()).map(|v| r.var(v)).collect::<Vec<_>>();
                let mut to_design = z.list(&c.to_design);
                to_design.extend(params(&original));
                let mut to_original = reader.list(&c.to_original);
                to_original.extend(params(&ring));
                let coordinates = Coordinates { original, s_original, to_design, to_original };
                // ẋ = Dφ(z)·S_z(z)·u with z = φ⁻¹(x).
                let jacobian = PolyMatrix::from_rows(
                    (0..n).map(|i| (0..n).map(|j| coordinates.to_design[i].derivative(j)).collect()).collect(),
                    n,
                );
                let s_x = jacobian.mul(&coordinates.s_original).map(|p| coordinates.push_forward(p));
                (s_x, Some(coordinates))
            }
        };
        let a = match &formulas.a {
            Some(a) => reader.matrix(a),
            None => super::annihilator::annihilator(&ring, &s).ok_or_else(|| {
                self.error(
                    Some(f.plant.s.span()),
                    "plant.A",
                    "no m × m block of S has a constant nonzero determinant, so A(x) cannot be computed; give A in [plant]",
                )
            })?,
        };
        let index = |name: &toml::Spanned<String>| states.iter().position(|s| s == name.get_ref()).expect("checked");
        let partition = Partition {
            ell: f.partition.ell.get_ref().iter().map(index).collect(),
            zero: f.partition.zero.get_ref().iter().map(index).collect(),
        };

        let d = &f.design;
        let h_ell = reader.poly(&formulas.h_ell);
        let h_zero = reader.poly(&formulas.h_zero);
        let beta = reader.poly(&formulas.target_level());
        self.target_nonnegative(&beta, &ring)?;
        reader.hs = Some(sub(&h_ell, &beta));
        let j_ell = reader.matrix(&formulas.j_ell);
        self.skew(&j_ell, &d.j_ell, "design.J_ell")?;
        let r_ell = reader.matrix(&formulas.r_ell);
        let j_zero = reader.matrix(&formulas.j_zero);
        self.skew(&j_zero, &d.j_zero, "design.J_zero")?;
        let r_zero = reader.matrix(&formulas.r_zero);

        let c = &formulas.claims;
        let list = |l: &Option<Vec<Formula>>| l.as_deref().map(|l| reader.list(l));
        let one = |e: &Option<Formula>| e.as_ref().map(|e| reader.poly(e));
        let claims = Claims {
            energy_shaping: list(&c.energy_shaping),
            pumping_damping: list(&c.pumping_damping),
            shifted_energy_rate: one(&c.shifted_energy_rate),
            zero_dynamics: list(&c.zero_dynamics),
            dissipation: one(&c.dissipation),
        };
        let title =
            f.title.as_ref().map(|t| t.get_ref().clone()).unwrap_or_else(|| format!("the system `{}`", self.name()));
        let plant = Plant { title, ring: ring.clone(), s, a, partition, coordinates };
        let design = Design {
            source: f.source.as_ref().map(|t| t.get_ref().clone()).unwrap_or_else(|| "Proposition 1".into()),
            h_ell,
            h_zero,
            beta,
            j_ell,
            r_ell,
            j_zero,
            r_zero,
            claims,
            rational_law_allowed: d.law.as_ref().is_some_and(|l| l.get_ref() == "rational"),
        };
        Ok((plant, design))
    }
}
