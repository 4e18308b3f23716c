//! The expression language: JSON objects evaluated to matrices of rational
//! functions.
//!
//! Every value is a matrix; a scalar is a `1×1` matrix. An expression is a
//! JSON object with one key (two for `grad`):
//!
//! | form | value |
//! | --- | --- |
//! | `{"ref": "H"}` | the named object |
//! | `{"const": "1/2"}` | a `1×1` constant |
//! | `{"var": "z1"}` | a `1×1` variable |
//! | `{"add": [E, …]}` | the sum, all operands of one shape |
//! | `{"sub": [E, E]}` | the difference, same shape |
//! | `{"neg": E}` | the negation |
//! | `{"mul": [E, …]}` | products left to right (see below) |
//! | `{"transpose": E}` | the transpose |
//! | `{"grad": E, "wrt": [v, …]}` | the column of `∂E/∂v`, `E` being `1×1` |
//! | `{"entry": [E, i, j]}` | entry `(i, j)`, 0-based, as `1×1` |
//! | `{"pow": [E, k]}` | `E^k` for `1×1` `E`, `0 ≤ k ≤ 64` |
//! | `{"jacobian": E, "wrt": [v, …]}` | `E` a column; entry `(i, j)` is `∂E_i/∂v_j` |
//! | `{"subst": E, "with": {v: E1, …}}` | `E` with each `v` replaced by the `1×1` `E1`, all at once |
//! | `{"den": [name, i, j]}` | the denominator written for entry `(i, j)` of the named object |
//! | `{"num": [name, i, j]}` | its numerator |
//! | `{"det": E}` | the determinant of the square `E` (at most 12×12), by Laplace expansion |
//!
//! **Products.** `mul` folds from the left. At each step, if either operand
//! is `1×1` it scales every entry of the other (so `A·c` and `c·A` are both
//! allowed for a scalar `c`); otherwise it is the matrix product and the
//! inner dimensions must agree.
//!
//! **Derivatives** of rational functions use the quotient rule, unreduced.
//! Differentiating with respect to a variable of a trig pair is refused:
//! `∂/∂c` alone does not respect `c² + s² = 1` (it maps `c² + s² − 1` to
//! `2c`), so its value would depend on how the input was written. The angle
//! `θ` of a triple `[c, s, θ]` is allowed: its derivative is
//! `∂/∂θ + c·∂/∂s − s·∂/∂c`, the chain rule through `cos θ`, `sin θ`.
//!
//! **Substitution** replaces variables that are neither in a trig pair nor
//! an angle (replacing `c` alone would not respect the relation), and a
//! denominator that becomes zero fails the statement.
//!
//! Shape errors and unknown names are malformed input (exit 2).

use std::collections::BTreeMap;

use num_rational::BigRational;
use serde::{Deserialize, Deserializer};
use serde_json::Value;

use crate::Failure;
use crate::poly::{MAX_PRODUCTS, Poly, parse_rational};
use crate::ratfun::{RatFun, Ring};

/// The largest number of rows or columns of any matrix.
pub const MAX_DIM: usize = 10_000;
/// The largest number of entries of any matrix.
pub const MAX_ENTRIES: usize = 1_000_000;
/// The largest exponent of `pow`.
pub const MAX_POW: u32 = 64;
/// The largest side of a matrix whose `det` is taken (`2^12` minors).
pub const MAX_DET: usize = 12;

/// A parsed expression.
#[derive(Debug, Clone)]
pub enum Expr {
    /// A named object.
    Ref(String),
    /// A rational constant.
    Const(BigRational),
    /// A variable.
    Var(String),
    /// A sum.
    Add(Vec<Expr>),
    /// A difference.
    Sub(Box<Expr>, Box<Expr>),
    /// A negation.
    Neg(Box<Expr>),
    /// A left-to-right product.
    Mul(Vec<Expr>),
    /// A transpose.
    Transpose(Box<Expr>),
    /// A gradient with respect to the named variables.
    Grad(Box<Expr>, Vec<String>),
    /// One entry, as a scalar.
    Entry(Box<Expr>, usize, usize),
    /// A power of a scalar.
    Pow(Box<Expr>, u32),
    /// The Jacobian of a column with respect to the named variables.
    Jacobian(Box<Expr>, Vec<String>),
    /// Simultaneous substitution of scalars for the named variables.
    Subst(Box<Expr>, Vec<(String, Expr)>),
    /// The written denominator of an object's entry.
    Den(String, usize, usize),
    /// The written numerator of an object's entry.
    Num(String, usize, usize),
    /// A determinant.
    Det(Box<Expr>),
}

/// The forms with a second key: `grad` and `jacobian` take `wrt`, `subst` takes `with`.
const COMPANIONS: [(&str, &str); 3] = [("grad", "wrt"), ("jacobian", "wrt"), ("subst", "with")];

impl<'de> Deserialize<'de> for Expr {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Value::deserialize(d)?;
        parse(&v).map_err(serde::de::Error::custom)
    }
}

fn text(v: &Value) -> Result<String, String> {
    v.as_str().map(str::to_string).ok_or_else(|| format!("expected a string, found {v}"))
}

fn list(v: &Value, len: Option<usize>) -> Result<&Vec<Value>, String> {
    match v.as_array() {
        Some(a) if !a.is_empty() && len.is_none_or(|n| a.len() == n) => Ok(a),
        _ => Err(format!("expected a list of {} items, found {v}", len.map_or("1 or more".into(), |n| n.to_string()))),
    }
}

fn index(v: &Value) -> Result<usize, String> {
    v.as_u64().and_then(|n| usize::try_from(n).ok()).ok_or_else(|| format!("expected an index, found {v}"))
}

fn boxed(v: &Value) -> Result<Box<Expr>, String> {
    parse(v).map(Box::new)
}

fn parse_all(items: &[Value]) -> Result<Vec<Expr>, String> {
    items.iter().map(parse).collect()
}

/// Parses one expression from JSON.
pub fn parse(v: &Value) -> Result<Expr, String> {
    let obj = v.as_object().ok_or_else(|| format!("an expression must be a JSON object, found {v}"))?;
    let companion = COMPANIONS.iter().find(|(k, _)| obj.contains_key(*k));
    let (key, arg) = match companion {
        Some((k, c)) if obj.len() == 2 && obj.contains_key(*c) => (k.to_string(), &obj[*k]),
        None if obj.len() == 1 => obj.iter().next().map(|(k, a)| (k.clone(), a)).expect("one key"),
        _ => {
            return Err(format!("an expression has one key (grad, jacobian: and wrt; subst: and with), found {v}"));
        }
    };
    let names = |key: &str| -> Result<Vec<String>, String> { list(&obj[key], None)?.iter().map(text).collect() };
    Ok(match key.as_str() {
        "ref" => Expr::Ref(text(arg)?),
        "const" => Expr::Const(parse_rational(&text(arg)?).map_err(|f| f.message())?),
        "var" => Expr::Var(text(arg)?),
        "add" => Expr::Add(parse_all(list(arg, None)?)?),
        "mul" => Expr::Mul(parse_all(list(arg, None)?)?),
        "sub" => {
            let a = list(arg, Some(2))?;
            Expr::Sub(boxed(&a[0])?, boxed(&a[1])?)
        }
        "neg" => Expr::Neg(boxed(arg)?),
        "transpose" => Expr::Transpose(boxed(arg)?),
        "grad" => Expr::Grad(boxed(arg)?, names("wrt")?),
        "jacobian" => Expr::Jacobian(boxed(arg)?, names("wrt")?),
        "subst" => {
            let with = obj["with"].as_object().filter(|m| !m.is_empty());
            let with = with.ok_or_else(|| format!("subst needs a nonempty object \"with\", found {v}"))?;
            let images = with.iter().map(|(name, e)| Ok((name.clone(), parse(e)?)));
            Expr::Subst(boxed(arg)?, images.collect::<Result<_, String>>()?)
        }
        "den" | "num" => {
            let a = list(arg, Some(3))?;
            let (name, i, j) = (text(&a[0])?, index(&a[1])?, index(&a[2])?);
            if key == "den" { Expr::Den(name, i, j) } else { Expr::Num(name, i, j) }
        }
        "det" => Expr::Det(boxed(arg)?),
        "entry" => {
            let a = list(arg, Some(3))?;
            Expr::Entry(boxed(&a[0])?, index(&a[1])?, index(&a[2])?)
        }
        "pow" => {
            let a = list(arg, Some(2))?;
            let k = index(&a[1])?;
            let k = u32::try_from(k)
                .ok()
                .filter(|&k| k <= MAX_POW)
                .ok_or_else(|| format!("limit exceeded: pow exponent {k} is larger than {MAX_POW}"))?;
            Expr::Pow(boxed(&a[0])?, k)
        }
        other => return Err(format!("unknown expression form {other:?}")),
    })
}

/// A matrix of rational functions, entries row by row.
#[derive(Debug, Clone)]
pub struct Matrix {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// The entries, row-major.
    pub entries: Vec<RatFun>,
}

fn malformed(m: String) -> Failure {
    Failure::Malformed(m)
}

/// Refuses empty shapes and shapes beyond [`MAX_DIM`] or [`MAX_ENTRIES`].
pub fn check_shape(rows: usize, cols: usize) -> Result<(), Failure> {
    if rows == 0 || cols == 0 || rows > MAX_DIM || cols > MAX_DIM {
        return Err(malformed(format!("limit exceeded: a {rows}×{cols} matrix (dimensions must be 1..={MAX_DIM})")));
    }
    if rows * cols > MAX_ENTRIES {
        return Err(malformed(format!("limit exceeded: a matrix of more than {MAX_ENTRIES} entries")));
    }
    Ok(())
}

impl Matrix {
    /// Builds a `rows × cols` matrix entry by entry, refusing oversize shapes.
    pub fn build(
        rows: usize,
        cols: usize,
        mut f: impl FnMut(usize, usize) -> Result<RatFun, Failure>,
    ) -> Result<Matrix, Failure> {
        check_shape(rows, cols)?;
        let mut entries = Vec::with_capacity(rows * cols);
        for i in 0..rows {
            for j in 0..cols {
                entries.push(f(i, j)?);
            }
        }
        Ok(Matrix { rows, cols, entries })
    }

    /// Entry `(i, j)`.
    pub fn at(&self, i: usize, j: usize) -> Result<&RatFun, Failure> {
        (i < self.rows && j < self.cols)
            .then(|| self.entries.get(i * self.cols + j))
            .flatten()
            .ok_or_else(|| malformed(format!("entry ({i},{j}) of a {}×{} matrix", self.rows, self.cols)))
    }

    /// The only entry of a `1×1` matrix.
    pub fn scalar(&self) -> Result<&RatFun, Failure> {
        if (self.rows, self.cols) != (1, 1) {
            return Err(malformed(format!("expected a scalar, found a {}×{} matrix", self.rows, self.cols)));
        }
        self.at(0, 0)
    }

    /// The transpose.
    pub fn transpose(&self) -> Result<Matrix, Failure> {
        Matrix::build(self.cols, self.rows, |i, j| self.at(j, i).cloned())
    }

    fn same_shape(&self, other: &Matrix) -> Result<(), Failure> {
        if (self.rows, self.cols) != (other.rows, other.cols) {
            return Err(malformed(format!(
                "dimension mismatch: {}×{} against {}×{}",
                self.rows, self.cols, other.rows, other.cols
            )));
        }
        Ok(())
    }

    /// The entrywise sum.
    pub fn add(&self, other: &Matrix, ring: &Ring) -> Result<Matrix, Failure> {
        self.same_shape(other)?;
        Matrix::build(self.rows, self.cols, |i, j| self.at(i, j)?.add(other.at(i, j)?, ring))
    }

    /// The entrywise difference.
    pub fn sub(&self, other: &Matrix, ring: &Ring) -> Result<Matrix, Failure> {
        self.same_shape(other)?;
        Matrix::build(self.rows, self.cols, |i, j| self.at(i, j)?.sub(other.at(i, j)?, ring))
    }

    /// The product, with the `1×1` scaling rule.
    pub fn mul(&self, other: &Matrix, ring: &Ring) -> Result<Matrix, Failure> {
        if let Ok(c) = self.scalar() {
            return Matrix::build(other.rows, other.cols, |i, j| c.mul(other.at(i, j)?, ring));
        }
        if let Ok(c) = other.scalar() {
            return Matrix::build(self.rows, self.cols, |i, j| self.at(i, j)?.mul(c, ring));
        }
        if self.rows * self.cols * other.cols > MAX_PRODUCTS {
            return Err(malformed(format!("limit exceeded: more than {MAX_PRODUCTS} entry products")));
        }
        if self.cols != other.rows {
            return Err(malformed(format!(
                "dimension mismatch: cannot multiply {}×{} by {}×{}",
                self.rows, self.cols, other.rows, other.cols
            )));
        }
        Matrix::build(self.rows, other.cols, |i, j| {
            let mut sum = RatFun::constant(ring.nvars(), BigRational::default());
            for k in 0..self.cols {
                sum = sum.add(&self.at(i, k)?.mul(other.at(k, j)?, ring)?, ring)?;
            }
            Ok(sum)
        })
    }
}

/// The determinant of a square matrix by Laplace expansion along the rows:
/// `minor[S]`, for a set `S` of `k` columns, is the determinant of rows
/// `0..k` and the columns `S`, and expanding along row `k − 1`,
/// `minor[S] = Σ_{j ∈ S} (−1)^{#{l ∈ S : l > j}}·a_{k−1, j}·minor[S ∖ {j}]`.
fn determinant(m: &Matrix, ring: &Ring) -> Result<RatFun, Failure> {
    let n = m.rows;
    if m.cols != n {
        return Err(malformed(format!("det of a {}×{} matrix", m.rows, m.cols)));
    }
    if n > MAX_DET {
        return Err(malformed(format!("limit exceeded: det of a {n}×{n} matrix (at most {MAX_DET})")));
    }
    let mut minor: Vec<Option<RatFun>> = vec![None; 1 << n];
    minor[0] = Some(RatFun::constant(ring.nvars(), BigRational::from_integer(1.into())));
    for set in 1usize..(1 << n) {
        let k = set.count_ones() as usize;
        let mut sum = RatFun::constant(ring.nvars(), BigRational::default());
        for j in (0..n).filter(|&j| set & (1 << j) != 0) {
            let a = m.at(k - 1, j)?;
            if a.is_zero(ring)? {
                continue;
            }
            let rest = minor[set & !(1 << j)].as_ref().expect("smaller sets come first");
            let term = a.mul(rest, ring)?;
            let above = (set >> (j + 1)).count_ones();
            sum = if above % 2 == 0 { sum.add(&term, ring)? } else { sum.sub(&term, ring)? };
        }
        minor[set] = Some(sum);
    }
    Ok(minor[(1 << n) - 1].take().expect("the full set"))
}

/// Where expressions are evaluated: the ring and the named objects.
pub struct Env {
    /// The ring.
    pub ring: Ring,
    /// The named objects.
    pub objects: BTreeMap<String, Matrix>,
}

impl Env {
    /// The variable `name` as a rational function.
    pub fn var(&self, name: &str) -> Result<RatFun, Failure> {
        let i = self.ring.index(name).ok_or_else(|| malformed(format!("unknown variable {name:?}")))?;
        Ok(RatFun::poly(Poly::var(self.ring.nvars(), i)))
    }

    fn one(entry: RatFun) -> Result<Matrix, Failure> {
        Matrix::build(1, 1, |_, _| Ok(entry.clone()))
    }

    /// Evaluates an expression that must be a scalar.
    pub fn scalar(&self, e: &Expr) -> Result<RatFun, Failure> {
        self.eval(e)?.scalar().cloned()
    }

    /// Evaluates an expression.
    pub fn eval(&self, e: &Expr) -> Result<Matrix, Failure> {
        let ring = &self.ring;
        match e {
            Expr::Ref(name) => {
                self.objects.get(name).cloned().ok_or_else(|| malformed(format!("unknown object {name:?}")))
            }
            Expr::Const(c) => Env::one(RatFun::constant(ring.nvars(), c.clone())),
            Expr::Var(name) => Env::one(self.var(name)?),
            Expr::Add(items) => self.fold(items, |a, b| a.add(b, ring)),
            Expr::Mul(items) => self.fold(items, |a, b| a.mul(b, ring)),
            Expr::Sub(a, b) => self.eval(a)?.sub(&self.eval(b)?, ring),
            Expr::Neg(a) => {
                let m = self.eval(a)?;
                Matrix::build(m.rows, m.cols, |i, j| Ok(m.at(i, j)?.neg()))
            }
            Expr::Transpose(a) => self.eval(a)?.transpose(),
            Expr::Grad(a, wrt) => {
                let f = self.scalar(a)?;
                let wrt = self.derivative_variables(wrt)?;
                Matrix::build(wrt.len(), 1, |i, _| f.deriv(wrt[i], ring))
            }
            Expr::Jacobian(a, wrt) => {
                let m = self.eval(a)?;
                if m.cols != 1 {
                    return Err(malformed(format!("jacobian of a {}×{} matrix, not a column", m.rows, m.cols)));
                }
                let wrt = self.derivative_variables(wrt)?;
                Matrix::build(m.rows, wrt.len(), |i, j| m.at(i, 0)?.deriv(wrt[j], ring))
            }
            Expr::Subst(a, with) => {
                let m = self.eval(a)?;
                let mut images = vec![None; ring.nvars()];
                for (name, e) in with {
                    let v = ring.index(name).ok_or_else(|| malformed(format!("unknown variable {name:?}")))?;
                    if ring.is_trig(v) || ring.is_angle(v) {
                        return Err(malformed(format!("cannot substitute for the trig variable or angle {name:?}")));
                    }
                    images[v] = Some(self.scalar(e)?);
                }
                Matrix::build(m.rows, m.cols, |i, j| m.at(i, j)?.subst(&images, ring))
            }
            Expr::Den(name, i, j) | Expr::Num(name, i, j) => {
                let object = self.objects.get(name).ok_or_else(|| malformed(format!("unknown object {name:?}")))?;
                let f = object.at(*i, *j)?;
                Env::one(RatFun::poly(if matches!(e, Expr::Den(..)) { f.den.clone() } else { f.num.clone() }))
            }
            Expr::Det(a) => Env::one(determinant(&self.eval(a)?, ring)?),
            Expr::Entry(a, i, j) => Env::one(self.eval(a)?.at(*i, *j)?.clone()),
            Expr::Pow(a, k) => Env::one(self.scalar(a)?.pow(*k, ring)?),
        }
    }

    /// The indices of `names` for a derivative: variables outside the trig
    /// pairs (an angle among them differentiates by the chain rule).
    fn derivative_variables(&self, names: &[String]) -> Result<Vec<usize>, Failure> {
        let ring = &self.ring;
        names
            .iter()
            .map(|name| {
                let v = ring.index(name).ok_or_else(|| malformed(format!("unknown variable {name:?}")))?;
                if ring.is_trig(v) {
                    return Err(malformed(format!("cannot differentiate with respect to trig variable {name:?}")));
                }
                Ok(v)
            })
            .collect()
    }

    fn fold(
        &self,
        items: &[Expr],
        op: impl Fn(&Matrix, &Matrix) -> Result<Matrix, Failure>,
    ) -> Result<Matrix, Failure> {
        let (first, rest) = items.split_first().ok_or_else(|| malformed("an empty list".to_string()))?;
        rest.iter().try_fold(self.eval(first)?, |acc, e| op(&acc, &self.eval(e)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn env() -> Env {
        let ring = Ring {
            names: vec!["x".into(), "y".into(), "c".into(), "s".into(), "t".into()],
            trig: vec![(2, 3)],
            angles: vec![(4, 2, 3)],
        };
        let a =
            Matrix::build(2, 3, |i, j| Ok(RatFun::constant(5, BigRational::from_integer((3 * i + j).into())))).unwrap();
        Env { ring, objects: BTreeMap::from([("A".to_string(), a)]) }
    }

    fn eval(v: Value) -> Result<Matrix, Failure> {
        env().eval(&parse(&v).map_err(Failure::Malformed)?)
    }

    #[test]
    fn products_scale_by_scalars_and_check_dimensions() {
        let m = eval(json!({"mul": [{"ref": "A"}, {"const": "2"}, {"transpose": {"ref": "A"}}]})).unwrap();
        assert_eq!((m.rows, m.cols), (2, 2));
        // 2 * A A^T: entry (0,1) = 2 * (0*3 + 1*4 + 2*5) = 28
        let want = RatFun::constant(5, BigRational::from_integer(28.into()));
        let r = &env().ring;
        assert!(m.at(0, 1).unwrap().residual(&want, r).unwrap().is_zero());
        assert!(matches!(eval(json!({"mul": [{"ref": "A"}, {"ref": "A"}]})), Err(Failure::Malformed(_))));
        assert!(matches!(eval(json!({"add": [{"ref": "A"}, {"const": "1"}]})), Err(Failure::Malformed(_))));
    }

    #[test]
    fn gradients_entries_and_refusals() {
        // grad of x^2 y wrt (x, y) = (2xy, x^2); entry (1,0) is x^2
        let g = json!({"grad": {"mul": [{"pow": [{"var": "x"}, 2]}, {"var": "y"}]}, "wrt": ["x", "y"]});
        let e = eval(json!({"sub": [{"entry": [g, 1, 0]}, {"pow": [{"var": "x"}, 2]}]})).unwrap();
        assert!(e.scalar().unwrap().is_zero(&env().ring).unwrap());
        for bad in [
            json!({"grad": {"var": "c"}, "wrt": ["c"]}),
            json!({"grad": {"ref": "A"}, "wrt": ["x"]}),
            json!({"entry": [{"ref": "A"}, 2, 0]}),
            json!({"ref": "B"}),
            json!({"var": "z"}),
            json!({"pow": [{"var": "x"}, 65]}),
            json!({"add": [], "mul": []}),
            json!({"frobnicate": 1}),
            json!({"jacobian": {"ref": "A"}, "wrt": ["x"]}),
            json!({"jacobian": {"var": "x"}, "wrt": ["s"]}),
            json!({"subst": {"var": "x"}, "with": {"c": {"var": "y"}}}),
            json!({"subst": {"var": "x"}, "with": {"t": {"var": "y"}}}),
            json!({"subst": {"var": "x"}, "with": {}}),
            json!({"subst": {"var": "x"}, "with": {"x": {"ref": "A"}}}),
            json!({"subst": {"var": "x"}, "wrt": ["x"]}),
            json!({"den": ["B", 0, 0]}),
            json!({"den": ["A", 2, 0]}),
        ] {
            assert!(matches!(eval(bad.clone()), Err(Failure::Malformed(_))), "{bad}");
        }
    }

    #[test]
    fn jacobians_substitutions_and_denominators() {
        let r = env().ring;
        // jacobian of (x·y, t·c) wrt (x, t) = [[y, 0], [0, c − t·s]]
        let column = json!({"mul": [{"ref": "A"}, {"const": "0"}]});
        assert!(eval(json!({"jacobian": column, "wrt": ["x"]})).is_err(), "A·0 is 2×3, not a column");
        let mut env = env();
        let xy = RatFun::poly(Poly::var(5, 0).mul(&Poly::var(5, 1)).unwrap());
        let tc = RatFun::poly(Poly::var(5, 4).mul(&Poly::var(5, 2)).unwrap());
        env.objects.insert("F".into(), Matrix { rows: 2, cols: 1, entries: vec![xy, tc] });
        let jac = env.eval(&parse(&json!({"jacobian": {"ref": "F"}, "wrt": ["x", "t"]})).unwrap()).unwrap();
        assert_eq!((jac.rows, jac.cols), (2, 2));
        let c_minus_ts = Poly::var(5, 2).sub(&Poly::var(5, 4).mul(&Poly::var(5, 3)).unwrap()).unwrap();
        assert!(jac.at(1, 1).unwrap().residual(&RatFun::poly(c_minus_ts), &r).unwrap().is_zero());
        assert!(jac.at(1, 0).unwrap().is_zero(&r).unwrap());
        // (x·y)(x := y + 1, y := x) = (y + 1)·x, all at once
        let sub = json!({"subst": {"entry": [{"ref": "F"}, 0, 0]},
                         "with": {"x": {"add": [{"var": "y"}, {"const": "1"}]}, "y": {"var": "x"}}});
        let got = env.scalar(&parse(&sub).unwrap()).unwrap();
        let want = Poly::var(5, 1).add(&Poly::constant(5, BigRational::from_integer(1.into()))).unwrap();
        let want = RatFun::poly(want.mul(&Poly::var(5, 0)).unwrap());
        assert!(got.residual(&want, &r).unwrap().is_zero());
        // det [[x·y], ...] of the 2×2 jacobian above: y·(c − t·s)
        let det = env.scalar(&parse(&json!({"det": {"jacobian": {"ref": "F"}, "wrt": ["x", "t"]}})).unwrap()).unwrap();
        let want = RatFun::poly(Poly::var(5, 1).mul(&jac.at(1, 1).unwrap().num).unwrap());
        assert!(det.residual(&want, &r).unwrap().is_zero());
        let a_det = env.scalar(&parse(&json!({"det": {"mul": [{"ref": "A"}, {"transpose": {"ref": "A"}}]}})).unwrap());
        // A Aᵀ = [[5, 14], [14, 50]]: det 250 − 196 = 54
        assert_eq!(a_det.unwrap().num.constant_value(), Some(BigRational::from_integer(54.into())));
        assert!(env.eval(&parse(&json!({"det": {"ref": "A"}})).unwrap()).is_err(), "A is not square");
        // the written denominator of a polynomial entry is 1
        let den = env.scalar(&parse(&json!({"den": ["F", 1, 0]})).unwrap()).unwrap();
        assert_eq!(den.num.constant_value(), Some(BigRational::from_integer(1.into())));
    }

    #[test]
    fn determinants_have_the_sign_of_the_permutation() {
        let r = env().ring;
        let q = |x: i64| RatFun::constant(5, BigRational::from_integer(x.into()));
        let matrix =
            |rows: [[i64; 3]; 3]| Matrix { rows: 3, cols: 3, entries: rows.iter().flatten().map(|&x| q(x)).collect() };
        for (rows, want) in [
            ([[0, 1, 0], [0, 0, 1], [1, 0, 0]], 1),
            ([[0, 1, 0], [1, 0, 0], [0, 0, 1]], -1),
            ([[2, 0, 1], [1, 3, 0], [0, 1, 4]], 25),
        ] {
            let got = determinant(&matrix(rows), &r).unwrap();
            assert_eq!(got.num.constant_value(), Some(BigRational::from_integer(want.into())), "{rows:?}");
        }
    }
}
