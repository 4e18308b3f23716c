//! Spec → [`Plant`] and [`Design`]: every expression becomes an exact
//! polynomial in the state and the parameters (on the symbolic thread).

use std::collections::HashSet;
use std::sync::Arc;

use symbolica::atom::{AtomCore, Symbol};
use symbolica::domains::rational::Q;
use symbolica::poly::PolyVariable;
use symbolica::{symbol, try_parse};

use super::file::{Expr, Matrix};
use super::{Spec, SpecError};
use crate::algebra::{Assumption, Parameter, Poly, PolyMatrix, Ring, greek, sub};
use crate::design::{Claims, Design};
use crate::plant::{Coordinates, Partition, Plant};

/// Turns expressions into polynomials over the spec's ring, with `Hs`
/// available once `H_ℓ` and `β_ℓ` are known.
struct Reader<'a> {
    spec: &'a Spec,
    ring: &'a Ring,
    hs_symbol: Symbol,
    map: Arc<Vec<PolyVariable>>,
    hs: Option<Poly>,
}

impl Reader<'_> {
    fn error(&self, e: &Expr, field: &str, message: impl Into<String>) -> SpecError {
        self.spec.error(Some(e.span()), field, message)
    }

    /// `e` as a polynomial over the ring (with `Hs` substituted where allowed).
    fn poly(&self, e: &Expr, field: &str) -> Result<Poly, SpecError> {
        let text = e.get_ref();
        if text.trim().is_empty() {
            return Err(self.error(e, field, "is empty"));
        }
        let bytes = text.as_bytes();
        if bytes.windows(2).any(|w| w[0].is_ascii_digit() && w[1] == b'.') || text.contains("e-") {
            return Err(self.error(e, field, format!("`{text}`: write exact rationals such as 3/2, not decimals")));
        }
        let atom = try_parse!(text).map_err(|m| self.error(e, field, format!("`{text}` does not parse: {m}")))?;
        let known: HashSet<Symbol> = (0..self.ring.nvars()).map(|i| symbol!(self.ring.name(i))).collect();
        let mut unknown: Vec<String> = atom
            .get_all_symbols(true)
            .into_iter()
            .filter(|s| !known.contains(s) && (self.hs.is_none() || *s != self.hs_symbol))
            .map(|s| s.get_stripped_name().to_string())
            .collect();
        unknown.sort();
        if let Some(u) = unknown.first() {
            let mut names: Vec<&str> = self.ring.names().iter().map(String::as_str).collect();
            if self.hs.is_some() {
                names.push("Hs");
            }
            return Err(self.error(
                e,
                field,
                format!("unknown symbol or function `{u}` (known: {})", names.join(", ")),
            ));
        }
        let not_polynomial = || {
            self.error(e, field, format!("`{text}` is not a polynomial (no division by the state or parameters, negative or fractional powers, or functions)"))
        };
        let p: Poly = atom.try_to_polynomial(&Q, Some(self.map.clone())).map_err(|_| not_polynomial())?;
        // The conversion must be exact: no extra variables, and the polynomial
        // expands back to the expression as written.
        if p.variables().as_slice() != self.map.as_slice() || !(&p.to_expression() - &atom).expand().is_zero() {
            return Err(not_polynomial());
        }
        let hs_index = self.ring.nvars();
        let p = match (&self.hs, p.contains(hs_index)) {
            (Some(hs), true) => p.replace_with_poly(hs_index, &extend(hs, &self.map)),
            _ => p,
        };
        Ok(project(&p, self.ring))
    }

    fn matrix(&self, m: &Matrix, field: &str) -> Result<PolyMatrix, SpecError> {
        let rows = m.get_ref();
        let cols = rows.first().map_or(0, Vec::len);
        let mut out = Vec::with_capacity(rows.len());
        for (i, row) in rows.iter().enumerate() {
            let mut r = Vec::with_capacity(cols);
            for (j, e) in row.iter().enumerate() {
                r.push(self.poly(e, &format!("{field}[{}][{}]", i + 1, j + 1))?);
            }
            out.push(r);
        }
        Ok(PolyMatrix::from_rows(out, cols))
    }

    fn list(&self, list: &toml::Spanned<Vec<Expr>>, field: &str) -> Result<Vec<Poly>, SpecError> {
        list.get_ref().iter().enumerate().map(|(i, e)| self.poly(e, &format!("{field}[{}]", i + 1))).collect()
    }

    /// `J = −Jᵀ`, checked exactly; the error points at the first offending entry.
    fn skew(&self, j: &PolyMatrix, m: &Matrix, field: &str) -> Result<(), SpecError> {
        let sum = j.add(&j.transpose());
        match sum.nonzero_entries().find(|(a, b, _)| a <= b) {
            None => Ok(()),
            Some((a, b, residual)) => Err(self.error(
                &m.get_ref()[a][b],
                &format!("{field}[{}][{}]", a + 1, b + 1),
                format!("{field} is not skew: entry [{0}][{1}] + entry [{1}][{0}] = {residual}, not 0", a + 1, b + 1),
            )),
        }
    }
}

/// `p` over a larger variable map that starts with `p`'s variables.
fn extend(p: &Poly, map: &Arc<Vec<PolyVariable>>) -> Poly {
    let mut out = Poly::new(&Q, Some(p.nterms()), map.clone());
    let pad = map.len() - p.nvars();
    for t in p.into_iter() {
        let mut e = t.exponents.to_vec();
        e.extend(std::iter::repeat_n(0, pad));
        out.append_monomial(t.coefficient.clone(), &e);
    }
    out
}

/// `p` (which no longer contains the trailing `Hs` variable) over the ring.
fn project(p: &Poly, ring: &Ring) -> Poly {
    let mut out = ring.zero();
    for t in p.into_iter() {
        out.append_monomial(t.coefficient.clone(), &t.exponents[..ring.nvars()]);
    }
    out
}

impl Spec {
    /// The plant and design the spec describes. Must run on the symbolic thread.
    pub fn build(&self) -> Result<(Plant, Design), SpecError> {
        let f = &self.file;
        let states: Vec<String> = f.state.get_ref().iter().map(|s| s.get_ref().clone()).collect();
        let parameters: Vec<Parameter> = f
            .parameters
            .iter()
            .map(|p| {
                let name = p.name.get_ref();
                let positive = p.sign.get_ref().split_whitespace().collect::<String>() == ">0";
                let assumption = if positive { Assumption::Positive } else { Assumption::Nonnegative };
                let math = greek(name).unwrap_or(name);
                let doc =
                    p.doc.clone().unwrap_or_else(|| format!("`{math} {}`.", if positive { "> 0" } else { "≥ 0" }));
                Parameter { name: name.clone(), math: math.to_string(), assumption, doc }
            })
            .collect();
        let ring = Ring::new(states.clone(), parameters.clone());
        let hs_symbol = symbol!("Hs");
        let map = |ring: &Ring| {
            let mut vars: Vec<PolyVariable> = ring.variables().iter().cloned().collect();
            vars.push(PolyVariable::Symbol(hs_symbol));
            Arc::new(vars)
        };
        let mut reader = Reader { spec: self, ring: &ring, hs_symbol, map: map(&ring), hs: None };

        let (s, coordinates) = match &f.coordinates {
            None => (reader.matrix(&f.plant.s, "plant.S")?, None),
            Some(c) => {
                let names: Vec<String> = c.original.get_ref().iter().map(|s| s.get_ref().clone()).collect();
                let original = Ring::new(names, parameters);
                let z = Reader { spec: self, ring: &original, hs_symbol, map: map(&original), hs: None };
                let s_original = z.matrix(&f.plant.s, "plant.S")?;
                let n = ring.nstate();
                let params = |r: &Ring| (n..r.nvars()).map(|v| r.var(v)).collect::<Vec<_>>();
                let mut to_design = z.list(&c.to_design, "coordinates.to_design")?;
                to_design.extend(params(&original));
                let mut to_original = reader.list(&c.to_original, "coordinates.to_original")?;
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
        let a = match &f.plant.a {
            Some(a) => reader.matrix(a, "plant.A")?,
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
        let h_ell = reader.poly(&d.h_ell, "design.H_ell")?;
        let h_zero = reader.poly(&d.h_zero, "design.H_zero")?;
        let beta = match &d.target {
            Some(t) => reader.poly(t, "design.target")?,
            None => match ring.parameter_index("beta") {
                Some(i) => ring.var(i),
                None => ring.zero(),
            },
        };
        reader.hs = Some(sub(&h_ell, &beta));
        let j_ell = reader.matrix(&d.j_ell, "design.J_ell")?;
        reader.skew(&j_ell, &d.j_ell, "design.J_ell")?;
        let r_ell = reader.matrix(&d.r_ell, "design.R_ell")?;
        let j_zero = reader.matrix(&d.j_zero, "design.J_zero")?;
        reader.skew(&j_zero, &d.j_zero, "design.J_zero")?;
        let r_zero = reader.matrix(&d.r_zero, "design.R_zero")?;

        let c = &f.claims;
        let claims = Claims {
            energy_shaping: c.energy_shaping.as_ref().map(|l| reader.list(l, "claims.energy_shaping")).transpose()?,
            pumping_damping: c
                .pumping_damping
                .as_ref()
                .map(|l| reader.list(l, "claims.pumping_damping"))
                .transpose()?,
            shifted_energy_rate: c
                .shifted_energy_rate
                .as_ref()
                .map(|e| reader.poly(e, "claims.shifted_energy_rate"))
                .transpose()?,
            zero_dynamics: c.zero_dynamics.as_ref().map(|l| reader.list(l, "claims.zero_dynamics")).transpose()?,
            dissipation: c.dissipation.as_ref().map(|e| reader.poly(e, "claims.dissipation")).transpose()?,
        };
        let title = f.title.clone().unwrap_or_else(|| format!("the system `{}`", self.name()));
        let plant = Plant { title, ring: ring.clone(), s, a, partition, coordinates };
        let design = Design {
            source: f.source.clone().unwrap_or_else(|| "Proposition 1".into()),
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
