//! Every expression of a spec, parsed at load time with the strict
//! [`formula`](crate::formula) parser — no Symbolica — so that every parse or
//! size error is a [`SpecError`] at its field (and, when the TOML string has
//! no escapes, at the offending character inside it).
//!
//! # Variable layout
//!
//! With `n` state coordinates and `p` parameters:
//!
//! | index | variable |
//! |---|---|
//! | `0 .. n` | the state coordinates, in the order of `state` (design coordinates) |
//! | `n .. n + p` | the parameters, in declaration order |
//! | `n + p` | `Hs = H_ell − target` (only in `J_ell`, `R_ell`, `J_zero`, `R_zero` and the claims) |
//!
//! With `[coordinates]`, `plant.S` and `coordinates.to_design` are in the
//! *original* coordinates instead: index `i < n` is the `i`-th name of
//! `coordinates.original` (parameters as above, no `Hs`). Everything else is
//! in the design coordinates `state`.

#![warn(missing_docs)]

use std::path::Path;

use toml::Spanned;

use super::SpecError;
use super::file::{Expr, Matrix, SpecFile};
use crate::formula::{ErrorKind, Formula, FormulaError, Parser, quote};

/// The parsed expressions of a spec (layout in the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Formulas {
    /// The variable names of the design coordinates by index: the state, the
    /// parameters, then `Hs`.
    pub variables: Vec<String>,
    /// The number of state coordinates `n`.
    pub nstate: usize,
    /// `S`, `n × m`: in the original coordinates when `coordinates` is given.
    pub s: Vec<Vec<Formula>>,
    /// `A`, `n × (n − m)`, when given.
    pub a: Option<Vec<Vec<Formula>>>,
    /// `H_ℓ`.
    pub h_ell: Formula,
    /// `H_0`.
    pub h_zero: Formula,
    /// `target` as written (parameters only), when given; see
    /// [`Formulas::target_level`] for the level used.
    pub target: Option<Formula>,
    /// `J_ℓ`.
    pub j_ell: Vec<Vec<Formula>>,
    /// `R_ℓ`.
    pub r_ell: Vec<Vec<Formula>>,
    /// `J_0`.
    pub j_zero: Vec<Vec<Formula>>,
    /// `R_0`.
    pub r_zero: Vec<Vec<Formula>>,
    /// The `[claims]`.
    pub claims: ClaimFormulas,
    /// `[coordinates]`, when given.
    pub coordinates: Option<CoordinateFormulas>,
}

/// The `[claims]` of a spec, each when given (design coordinates, `Hs` allowed).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ClaimFormulas {
    /// `u_ES`, one per input.
    pub energy_shaping: Option<Vec<Formula>>,
    /// `u_EPD`, one per input.
    pub pumping_damping: Option<Vec<Formula>>,
    /// `Ḣs`.
    pub shifted_energy_rate: Option<Formula>,
    /// `ẋ_0`, one per coordinate of `x_0`.
    pub zero_dynamics: Option<Vec<Formula>>,
    /// `Q`.
    pub dissipation: Option<Formula>,
}

/// `[coordinates]`: `x = φ(z)` and `z = φ⁻¹(x)`.
#[derive(Clone, Debug, PartialEq)]
pub struct CoordinateFormulas {
    /// The variable names of the original coordinates by index: `original`,
    /// then the parameters.
    pub variables: Vec<String>,
    /// `φ`: one formula in the original coordinates per design coordinate.
    pub to_design: Vec<Formula>,
    /// `φ⁻¹`: one formula in the design coordinates per original coordinate.
    pub to_original: Vec<Formula>,
}

impl Formulas {
    /// The index of `Hs` (`n + p`).
    pub fn hs_index(&self) -> usize {
        self.variables.len() - 1
    }

    /// The target level `β_ℓ`: `target` if given, else the parameter `beta`
    /// if there is one, else 0.
    pub fn target_level(&self) -> Formula {
        target_level(self.target.as_ref(), &self.variables[self.nstate..self.hs_index()], self.nstate)
    }

    /// `Hs = H_ℓ − β_ℓ`, the formula variable [`Formulas::hs_index`] stands for.
    pub fn shifted_energy(&self) -> Formula {
        self.h_ell.sub(&self.target_level())
    }

    /// Every formula with its field, named as in errors (`design.J_ell[1][2]`),
    /// in file order.
    pub fn fields(&self) -> Vec<(String, &Formula)> {
        fn matrix<'f>(field: &str, m: &'f [Vec<Formula>], out: &mut Vec<(String, &'f Formula)>) {
            for (i, row) in m.iter().enumerate() {
                list(&format!("{field}[{}]", i + 1), row, out);
            }
        }
        fn list<'f>(field: &str, l: &'f [Formula], out: &mut Vec<(String, &'f Formula)>) {
            out.extend(l.iter().enumerate().map(|(i, f)| (format!("{field}[{}]", i + 1), f)));
        }
        let mut out = Vec::new();
        matrix("plant.S", &self.s, &mut out);
        if let Some(a) = &self.a {
            matrix("plant.A", a, &mut out);
        }
        if let Some(c) = &self.coordinates {
            list("coordinates.to_design", &c.to_design, &mut out);
            list("coordinates.to_original", &c.to_original, &mut out);
        }
        out.push(("design.H_ell".into(), &self.h_ell));
        out.push(("design.H_zero".into(), &self.h_zero));
        if let Some(t) = &self.target {
            out.push(("design.target".into(), t));
        }
        matrix("design.J_ell", &self.j_ell, &mut out);
        matrix("design.R_ell", &self.r_ell, &mut out);
        matrix("design.J_zero", &self.j_zero, &mut out);
        matrix("design.R_zero", &self.r_zero, &mut out);
        let c = &self.claims;
        for (field, l) in [
            ("claims.energy_shaping", &c.energy_shaping),
            ("claims.pumping_damping", &c.pumping_damping),
            ("claims.zero_dynamics", &c.zero_dynamics),
        ] {
            if let Some(l) = l {
                list(field, l, &mut out);
            }
        }
        for (field, f) in
            [("claims.shifted_energy_rate", &c.shifted_energy_rate), ("claims.dissipation", &c.dissipation)]
        {
            if let Some(f) = f {
                out.push((field.into(), f));
            }
        }
        out
    }
}

/// Where a spec's text is, for errors.
#[derive(Clone, Copy)]
pub(super) struct Source<'a> {
    /// The spec file.
    pub(super) path: &'a Path,
    /// Its text.
    pub(super) text: &'a str,
}

impl Source<'_> {
    /// An error at `span` of field `field`.
    pub(super) fn error(
        &self,
        span: Option<std::ops::Range<usize>>,
        field: &str,
        message: impl Into<String>,
    ) -> SpecError {
        SpecError::at(self.path, self.text, span, field, message)
    }

    /// `e` parsed, or an error at the offending character of `e`.
    fn formula(&self, parser: &Parser, e: &Expr, field: &str) -> Result<Formula, SpecError> {
        parser.parse(e.get_ref()).map_err(|err| self.formula_error(e, field, err))
    }

    fn formula_error(&self, e: &Expr, field: &str, err: FormulaError) -> SpecError {
        let text = e.get_ref();
        let quoted = quote(text);
        let message = match &err.kind {
            ErrorKind::Empty => "is empty".to_string(),
            ErrorKind::Syntax => format!("`{quoted}` does not parse: {}", err.message),
            ErrorKind::NotPolynomial => format!("`{quoted}` is not a polynomial: {}", err.message),
            ErrorKind::UnknownName(name) if name == "Hs" => format!(
                "{}; Hs = H_ell − target may be used only in J_ell, R_ell, J_zero, R_zero and the claims",
                err.message
            ),
            ErrorKind::Decimal | ErrorKind::UnknownName(_) | ErrorKind::Limit => err.message.clone(),
        };
        self.error(Some(inner_span(self.text, e, err.offset)), field, message)
    }

    fn matrix(&self, parser: &Parser, m: &Matrix, field: &str) -> Result<Vec<Vec<Formula>>, SpecError> {
        m.get_ref()
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .map(|(j, e)| self.formula(parser, e, &format!("{field}[{}][{}]", i + 1, j + 1)))
                    .collect()
            })
            .collect()
    }

    fn list(&self, parser: &Parser, list: &Spanned<Vec<Expr>>, field: &str) -> Result<Vec<Formula>, SpecError> {
        list.get_ref()
            .iter()
            .enumerate()
            .map(|(i, e)| self.formula(parser, e, &format!("{field}[{}]", i + 1)))
            .collect()
    }
}

/// The span of byte `offset` of `e`'s text in the TOML source, when the
/// string is written without escapes (`"…"` or `'…'` holding exactly the
/// text); else the span of the whole value.
fn inner_span(source: &str, e: &Expr, offset: usize) -> std::ops::Range<usize> {
    let span = e.span();
    let raw = source.get(span.clone()).unwrap_or("");
    let text = e.get_ref();
    let verbatim = raw.len() == text.len() + 2
        && (raw.starts_with('"') || raw.starts_with('\''))
        && raw.ends_with(&raw[..1])
        && &raw[1..raw.len() - 1] == text;
    if verbatim && offset <= text.len() {
        let at = span.start + 1 + offset;
        at..at + 1
    } else {
        span
    }
}

/// Every expression of `file` parsed (names and sizes already checked).
pub(super) fn read(src: Source<'_>, file: &SpecFile) -> Result<Formulas, SpecError> {
    let names = |list: &Spanned<Vec<Spanned<String>>>| -> Vec<String> {
        list.get_ref().iter().map(|s| s.get_ref().clone()).collect()
    };
    let states = names(&file.state);
    let n = states.len();
    let parameters: Vec<String> = file.parameters.iter().map(|p| p.name.get_ref().clone()).collect();
    let variables: Vec<String> = states.iter().chain(&parameters).cloned().chain(["Hs".to_string()]).collect();
    let with_hs_names: Vec<&str> = variables.iter().map(String::as_str).collect();
    let design_names = &with_hs_names[..with_hs_names.len() - 1];
    let design = Parser::new(design_names);
    let original_variables: Option<Vec<String>> =
        file.coordinates.as_ref().map(|c| names(&c.original).into_iter().chain(parameters.iter().cloned()).collect());
    let original_names: Option<Vec<&str>> = original_variables.as_ref().map(|v| v.iter().map(String::as_str).collect());
    let original = original_names.as_deref().map(Parser::new);

    let s = src.matrix(original.as_ref().unwrap_or(&design), &file.plant.s, "plant.S")?;
    let a = file.plant.a.as_ref().map(|a| src.matrix(&design, a, "plant.A")).transpose()?;
    let coordinates = match (&file.coordinates, &original, original_variables.clone()) {
        (Some(c), Some(original), Some(variables)) => Some(CoordinateFormulas {
            variables,
            to_design: src.list(original, &c.to_design, "coordinates.to_design")?,
            to_original: src.list(&design, &c.to_original, "coordinates.to_original")?,
        }),
        _ => None,
    };
    let d = &file.design;
    let h_ell = src.formula(&design, &d.h_ell, "design.H_ell")?;
    let h_zero = src.formula(&design, &d.h_zero, "design.H_zero")?;
    let target = match &d.target {
        Some(e) => {
            let t = src.formula(&design, e, "design.target")?;
            if let Some(&v) = t.vars().iter().find(|&&v| v < n) {
                return Err(src.error(
                    Some(e.span()),
                    "design.target",
                    format!(
                        "the target level must be a constant: it may use the parameters only, not the state coordinate `{}`",
                        states[v]
                    ),
                ));
            }
            Some(t)
        }
        None => None,
    };
    let hs = h_ell.sub(&target_level(target.as_ref(), &parameters, n));
    let with_hs = Parser::new(&with_hs_names).define(n + parameters.len(), &hs);
    let j_ell = src.matrix(&with_hs, &d.j_ell, "design.J_ell")?;
    let r_ell = src.matrix(&with_hs, &d.r_ell, "design.R_ell")?;
    let j_zero = src.matrix(&with_hs, &d.j_zero, "design.J_zero")?;
    let r_zero = src.matrix(&with_hs, &d.r_zero, "design.R_zero")?;
    let c = &file.claims;
    let list =
        |l: &Option<Spanned<Vec<Expr>>>, field: &str| l.as_ref().map(|l| src.list(&with_hs, l, field)).transpose();
    let one = |e: &Option<Expr>, field: &str| e.as_ref().map(|e| src.formula(&with_hs, e, field)).transpose();
    let claims = ClaimFormulas {
        energy_shaping: list(&c.energy_shaping, "claims.energy_shaping")?,
        pumping_damping: list(&c.pumping_damping, "claims.pumping_damping")?,
        shifted_energy_rate: one(&c.shifted_energy_rate, "claims.shifted_energy_rate")?,
        zero_dynamics: list(&c.zero_dynamics, "claims.zero_dynamics")?,
        dissipation: one(&c.dissipation, "claims.dissipation")?,
    };
    Ok(Formulas {
        variables,
        nstate: n,
        s,
        a,
        h_ell,
        h_zero,
        target,
        j_ell,
        r_ell,
        j_zero,
        r_zero,
        claims,
        coordinates,
    })
}

/// `target` if given, else the parameter `beta` if there is one, else 0.
fn target_level(target: Option<&Formula>, parameters: &[String], nstate: usize) -> Formula {
    if let Some(t) = target {
        return t.clone();
    }
    match parameters.iter().position(|p| p == "beta") {
        Some(k) => Formula::var(nstate + k),
        None => Formula::zero(),
    }
}

#[cfg(test)]
mod tests {
    use crate::formula::{BigRational, Formula, Node};

    fn load(name: &str) -> super::super::Spec {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("specs").join(name);
        super::super::load(&path).unwrap()
    }

    #[test]
    fn formulas_follow_the_documented_layout() {
        let spec = load("brockett-remark.toml");
        let f = spec.formulas();
        assert_eq!(f.variables, ["x1", "x2", "x3", "gamma", "beta", "Hs"]);
        assert_eq!((f.nstate, f.hs_index()), (3, 5));
        // R_ell[2][2] = gamma*Hs: the parameter gamma (3) times Hs (5).
        assert_eq!(f.r_ell[1][1], Formula::var(3).mul(&Formula::var(5)));
        assert_eq!(f.target, Some(Formula::var(4)));
        assert_eq!(f.shifted_energy(), f.h_ell.sub(&Formula::var(4)));
        // S and φ are in the original coordinates z, φ⁻¹ in x.
        let c = f.coordinates.as_ref().unwrap();
        assert_eq!(c.variables, ["z1", "z2", "z3", "gamma", "beta"]);
        assert_eq!(f.s[2][0], Formula::var(1).neg(), "S[3][1] = -z2");
        let half = BigRational::new(1.into(), 2.into());
        let at = [1, 2, 3].map(|v| BigRational::from_integer(v.into()));
        assert_eq!(c.to_design[2].eval(&at), half.clone() * BigRational::from_integer((-1).into()));
        assert_eq!(c.to_original[2].eval(&at), BigRational::from_integer((-4).into()));
        let claims = &f.claims;
        assert!(claims.dissipation.is_some() && claims.energy_shaping.as_ref().is_some_and(|l| l.len() == 2));
        assert!(f.a.is_none());
        assert_eq!(f.j_zero, vec![vec![Formula::zero()]]);
        assert!(matches!(f.h_zero.nodes().last(), Some(Node::Mul(..))));
    }

    #[test]
    fn the_default_target_is_beta_or_zero() {
        let spec = load("scaled-integrator.toml");
        assert_eq!(spec.formulas().target, None);
        assert_eq!(spec.formulas().target_level(), Formula::var(4));
    }
}
