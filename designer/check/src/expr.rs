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
//!
//! **Products.** `mul` folds from the left. At each step, if either operand
//! is `1×1` it scales every entry of the other (so `A·c` and `c·A` are both
//! allowed for a scalar `c`); otherwise it is the matrix product and the
//! inner dimensions must agree.
//!
//! **Derivatives** of rational functions use the quotient rule, unreduced.
//! Differentiating with respect to a variable of a trig pair is refused:
//! `∂/∂c` alone does not respect `c² + s² = 1` (it maps `c² + s² − 1` to
//! `2c`), so its value would depend on how the input was written.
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
}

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
    let is_grad = obj.contains_key("grad");
    let expected = if is_grad { 2 } else { 1 };
    let (key, arg) = match obj.iter().find(|(k, _)| !is_grad || k.as_str() == "grad") {
        Some(kv) if obj.len() == expected => kv,
        _ => return Err(format!("an expression has one key (grad: grad and wrt), found {v}")),
    };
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
        "grad" => {
            let wrt = obj.get("wrt").ok_or_else(|| format!("grad needs \"wrt\", found {v}"))?;
            let names = list(wrt, None)?.iter().map(text).collect::<Result<_, _>>()?;
            Expr::Grad(boxed(arg)?, names)
        }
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
                Matrix::build(wrt.len(), 1, |i, _| {
                    let name = &wrt[i];
                    let v = ring.index(name).ok_or_else(|| malformed(format!("unknown variable {name:?}")))?;
                    if ring.is_trig(v) {
                        return Err(malformed(format!("cannot differentiate with respect to trig variable {name:?}")));
                    }
                    f.deriv(v, ring)
                })
            }
            Expr::Entry(a, i, j) => Env::one(self.eval(a)?.at(*i, *j)?.clone()),
            Expr::Pow(a, k) => Env::one(self.scalar(a)?.pow(*k, ring)?),
        }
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
        let ring = Ring { names: vec!["x".into(), "y".into(), "c".into(), "s".into()], trig: vec![(2, 3)] };
        let a =
            Matrix::build(2, 3, |i, j| Ok(RatFun::constant(4, BigRational::from_integer((3 * i + j).into())))).unwrap();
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
        let want = RatFun::constant(4, BigRational::from_integer(28.into()));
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
        ] {
            assert!(matches!(eval(bad.clone()), Err(Failure::Malformed(_))), "{bad}");
        }
    }
}
