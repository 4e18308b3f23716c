//! The found `J`, `R` as spec text: expressions in the spec syntax, and the
//! `[design]` table of the input completed with them.

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use super::ansatz::{Block, Unknown};

/// `Σ c·x^α` in the spec syntax (`x3*x4 - (1/2)*x1^2`), `"0"` when empty.
pub fn polynomial(terms: &[(&[u32], &BigRational)], names: &[String]) -> String {
    let mut out = String::new();
    for (k, (exps, c)) in terms.iter().enumerate() {
        let monomial: Vec<String> = exps
            .iter()
            .enumerate()
            .filter(|(_, e)| **e > 0)
            .map(|(v, &e)| if e == 1 { names[v].clone() } else { format!("{}^{e}", names[v]) })
            .collect();
        let magnitude = c.abs();
        let number = if magnitude.is_integer() { magnitude.to_string() } else { format!("({magnitude})") };
        let body = match (monomial.is_empty(), magnitude.is_one()) {
            (true, _) => number,
            (false, true) => monomial.join("*"),
            (false, false) => format!("{number}*{}", monomial.join("*")),
        };
        match (k, c.is_negative()) {
            (0, true) => out.push_str(&format!("-{body}")),
            (0, false) => out.push_str(&body),
            (_, true) => out.push_str(&format!(" - {body}")),
            (_, false) => out.push_str(&format!(" + {body}")),
        }
    }
    if out.is_empty() { "0".into() } else { out }
}

/// The entries of `block` (`size × size`) of the member `c`, as expressions.
pub fn matrix(
    unknowns: &[Unknown],
    c: &[BigRational],
    block: Block,
    size: usize,
    names: &[String],
) -> Vec<Vec<String>> {
    // each entry's terms in the order of the unknowns, equal monomials merged
    let mut entries = vec![vec![Vec::<(&[u32], BigRational)>::new(); size]; size];
    for (u, v) in unknowns.iter().zip(c) {
        if u.block != block || v.is_zero() {
            continue;
        }
        let m = u.monomial.as_slice();
        match (&u.pair, u.row == u.col) {
            (None, _) => add_term(&mut entries[u.row][u.col], m, v.clone()),
            // a Gram entry off the diagonal: x^{a+b} in [i][j] and [j][i], twice in [i][i]
            (Some(_), true) => add_term(&mut entries[u.row][u.row], m, v * BigRational::from_integer(2.into())),
            (Some(_), false) => {
                add_term(&mut entries[u.row][u.col], m, v.clone());
                add_term(&mut entries[u.col][u.row], m, v.clone());
            }
        }
    }
    let mut out = vec![vec!["0".to_string(); size]; size];
    for i in 0..size {
        for j in 0..size {
            let terms: Vec<(&[u32], &BigRational)> =
                entries[i][j].iter().filter(|(_, v)| !v.is_zero()).map(|(m, v)| (*m, v)).collect();
            if !terms.is_empty() {
                out[i][j] = polynomial(&terms, names);
                if matches!(block, Block::JEll | Block::JZero) {
                    let negated: Vec<(&[u32], BigRational)> = terms.iter().map(|(m, v)| (*m, -(*v).clone())).collect();
                    let refs: Vec<(&[u32], &BigRational)> = negated.iter().map(|(m, v)| (*m, v)).collect();
                    out[j][i] = polynomial(&refs, names);
                }
            }
        }
    }
    out
}

/// Adds `v·x^m` to the terms of one entry (a monomial met before is merged).
fn add_term<'a>(entry: &mut Vec<(&'a [u32], BigRational)>, m: &'a [u32], v: BigRational) {
    match entry.iter_mut().find(|(e, _)| *e == m) {
        Some((_, c)) => *c += v,
        None => entry.push((m, v)),
    }
}

/// `R_ℓ = γ·Hs·R̃` entry by entry.
pub fn with_gain(r_tilde: Vec<Vec<String>>, gain: &str) -> Vec<Vec<String>> {
    r_tilde
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|e| match e.as_str() {
                    "0" => e,
                    "1" => format!("{gain}*Hs"),
                    // one rational constant (a Gram entry): no second pair of parentheses
                    _ if e.starts_with('(') && !e.contains(' ') => format!("{gain}*Hs*{e}"),
                    _ if e.starts_with("-(") && !e.contains(' ') => format!("-{gain}*Hs*{}", &e[1..]),
                    _ => format!("{gain}*Hs*({e})"),
                })
                .collect()
        })
        .collect()
}

/// A TOML array of arrays of strings, one row per line.
pub fn toml_matrix(key: &str, m: &[Vec<String>]) -> String {
    let rows: Vec<String> = m
        .iter()
        .map(|row| format!("  [{}],", row.iter().map(|e| format!("\"{e}\"")).collect::<Vec<_>>().join(", ")))
        .collect();
    format!("{key} = [\n{}\n]\n", rows.join("\n"))
}

/// `text` with `lines` added at the end of its `[design]` table (before the
/// next table header), and the 1-based line where they start; `None` when
/// the file has no `[design]` header line.
pub fn into_design(text: &str, lines: &str) -> Option<(String, usize)> {
    let all: Vec<&str> = text.split_inclusive('\n').collect();
    let header = |l: &str| l.trim_start().starts_with('[');
    let start = all.iter().position(|l| l.trim().split('#').next().is_some_and(|h| h.trim() == "[design]"))?;
    let mut end = all[start + 1..].iter().position(|l| header(l)).map_or(all.len(), |k| start + 1 + k);
    // Keep the comments and blank lines that lead into the next table with it.
    while end > start + 1 && (all[end - 1].trim().is_empty() || all[end - 1].trim_start().starts_with('#')) {
        end -= 1;
    }
    let mut out = String::new();
    for l in &all[..end] {
        out.push_str(l);
    }
    if !out.ends_with('\n') {
        out.push('\n');
    }
    let at = out.matches('\n').count() + 1;
    out.push_str(lines);
    for l in &all[end..] {
        out.push_str(l);
    }
    Some((out, at))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn polynomials_print_in_the_spec_syntax() {
        let names = vec!["x1".to_string(), "x2".to_string(), "x3".to_string()];
        let (a, b, c) = ([0u32, 0, 1], [2u32, 0, 0], [0u32, 0, 0]);
        assert_eq!(polynomial(&[(&a, &q(-1, 1))], &names), "-x3");
        assert_eq!(polynomial(&[(&a, &q(1, 1)), (&b, &q(-1, 2)), (&c, &q(3, 1))], &names), "x3 - (1/2)*x1^2 + 3");
        assert_eq!(polynomial(&[], &names), "0");
    }

    #[test]
    fn lines_go_at_the_end_of_the_design_table() {
        let text = "name = \"a\"\n[design]\nH_ell = \"x1\"\n\n# claims follow\n[claims]\nx = 1\n";
        let (out, at) = into_design(text, "J_ell = []\n").unwrap();
        assert_eq!(out, "name = \"a\"\n[design]\nH_ell = \"x1\"\nJ_ell = []\n\n# claims follow\n[claims]\nx = 1\n");
        assert_eq!(at, 4);
        assert!(into_design("name = 1\n", "x\n").is_none());
    }
}
