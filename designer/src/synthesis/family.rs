//! The family of all solutions of the ansatz, and the one member chosen.
//!
//! The solutions of `M c = 0` form a linear space; its basis comes from the
//! reduced row echelon form of `M` ([`super::linear::Echelon`]). A member is
//! *admissible* when its coefficients of squares (the diagonals of `R̃` and
//! `R_0`, or of their Gram matrices) are `≥ 0` with `R̃ ≠ 0` and `R_0 ≠ 0`,
//! which excludes the trivial `J = R = 0`, and, with Gram damping, each
//! Gram matrix is diagonally dominant (its entries off the diagonal have
//! either sign). Normalisation: the coefficients of the squares of `R̃` sum
//! to *at least* 1, and so do those of `R_0`. The admissible damping coefficients form a cone (the
//! system is homogeneous), so every admissible member has a positive
//! multiple that meets these inequalities: the normalisation loses nothing,
//! and an infeasible program proves that no admissible member exists.
//!
//! The choice, deterministic: the echelon rows whose pivot is a damping
//! unknown constrain the damping coefficients alone; an exact linear program
//! ([`super::simplex`]) minimises `Σ (1 + deg m)·r_m` over them (prefer
//! damping of low degree; Bland's rule breaks ties towards the first
//! unknown). Then every free `J` coordinate is 0 and each pivot `J`
//! coefficient follows from its row: the basic solution, which uses the
//! leftmost — lowest-degree — unknowns that can match.

use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

use super::ansatz::Unknown;
use super::linear::{Echelon, SparseRow, apply};
use super::simplex::{self, Lp};

/// All solutions of the ansatz.
#[derive(Clone, Debug)]
pub struct Family {
    /// The unknown coefficients, in column order.
    pub unknowns: Vec<Unknown>,
    /// The equations `M` (one row per monomial of a component of C1).
    pub equations: Vec<SparseRow>,
    /// `M` reduced.
    pub echelon: Echelon,
    /// A basis of the solutions.
    pub basis: Vec<SparseRow>,
}

/// The chosen member, or why there is none.
#[derive(Clone, Debug)]
pub enum Choice {
    /// The coefficients of the chosen member (one per unknown).
    Member(Vec<BigRational>),
    /// No admissible member: a Farkas vector `y` over the program's rows,
    /// re-checked exactly.
    Infeasible {
        /// Why, in a sentence.
        reason: String,
        /// `y`: one entry per damping row, then per dominance row (Gram
        /// damping), then per normalisation (R̃, R_0, then any extra sets).
        farkas: Vec<BigRational>,
    },
}

impl Family {
    /// The family of `equations` over `unknowns`.
    pub fn new(unknowns: Vec<Unknown>, equations: Vec<SparseRow>) -> Family {
        let echelon = Echelon::reduce(unknowns.len(), equations.clone());
        let basis = echelon.kernel();
        Family { unknowns, equations, echelon, basis }
    }

    /// The dimension of the family.
    pub fn dimension(&self) -> usize {
        self.basis.len()
    }

    /// The sparse vector `v` over the unknowns (a basis vector) as one coefficient per unknown.
    pub fn dense(&self, v: &SparseRow) -> Vec<BigRational> {
        super::linear::dense(v, self.unknowns.len())
    }

    /// Whether `c` (one coefficient per unknown) solves every equation: exact.
    pub fn contains(&self, c: &[BigRational]) -> bool {
        c.len() == self.unknowns.len() && apply(&self.equations, c).iter().all(Zero::is_zero)
    }

    /// Whether `c` is admissible: in the family, the coefficients of squares
    /// `≥ 0`, both damping blocks nonzero, and each Gram matrix (with
    /// [`super::ansatz::Damping::Gram`]) diagonally dominant.
    pub fn admissible(&self, c: &[BigRational]) -> bool {
        c.len() == self.unknowns.len() && self.contains(c) && self.damping_admissible(c.iter().enumerate())
    }

    /// Whether the basis vector `v` is admissible: [`Family::admissible`]
    /// without re-checking `M·v = 0`, which holds by construction (`v` is a
    /// kernel vector of the exact, verified RREF) and cost `nnz(M)` big
    /// rational products per vector (order 8 at degree 3: 4 s for the count).
    pub fn basis_vector_admissible(&self, v: &SparseRow) -> bool {
        self.damping_admissible(v.iter().map(|(k, c)| (*k, c)))
    }

    /// The damping conditions of [`Family::admissible`] on the nonzero
    /// coefficients `c` (by column).
    fn damping_admissible<'a>(&self, c: impl Iterator<Item = (usize, &'a BigRational)>) -> bool {
        use super::ansatz::Block;
        let mut nonzero = [false; 2];
        // per Gram basis element (block, row, a): its diagonal entry minus Σ |entries off it|
        let mut margin: std::collections::HashMap<(Block, usize, Vec<u32>), BigRational> = Default::default();
        for (k, v) in c.filter(|(_, v)| !v.is_zero()) {
            let u = &self.unknowns[k];
            if !u.block.is_damping() {
                continue;
            }
            nonzero[usize::from(u.block == Block::RZero)] = true;
            match &u.pair {
                None if v.is_negative() => return false,
                None => *margin.entry(gram_element(u)).or_insert_with(BigRational::zero) += v,
                Some((a, b)) => {
                    for key in [(u.block, u.row, a.clone()), (u.block, u.col, b.clone())] {
                        *margin.entry(key).or_insert_with(BigRational::zero) -= v.abs();
                    }
                }
            }
        }
        nonzero == [true, true] && margin.values().all(|m| !m.is_negative())
    }

    /// The damping unknowns (their columns) and the echelon rows whose pivot
    /// is one of them, dense over those columns: they constrain the damping
    /// alone (their entries left of the pivot are 0, and the damping unknowns
    /// are the last columns).
    fn damping_system(&self) -> (Vec<usize>, Vec<Vec<BigRational>>) {
        let damping: Vec<usize> = (0..self.unknowns.len()).filter(|&k| self.unknowns[k].block.is_damping()).collect();
        let local = |k: usize| damping.iter().position(|&d| d == k);
        let e = self
            .echelon
            .rows
            .iter()
            .filter(|(p, _)| self.unknowns[*p].block.is_damping())
            .map(|(_, row)| {
                let mut dense = vec![BigRational::zero(); damping.len()];
                for (k, v) in row {
                    dense[local(*k).expect("damping column")] = v.clone();
                }
                dense
            })
            .collect();
        (damping, e)
    }

    /// The member with damping `z` (over the damping unknowns, which must
    /// satisfy their rows): every free `J` coordinate 0, each pivot `J`
    /// coefficient from its row.
    fn with_damping(&self, damping: &[usize], z: &[BigRational]) -> Vec<BigRational> {
        let mut c = vec![BigRational::zero(); self.unknowns.len()];
        for (&k, v) in damping.iter().zip(z) {
            c[k] = v.clone();
        }
        for (p, row) in &self.echelon.rows {
            if !self.unknowns[*p].block.is_damping() {
                let rest = row.iter().filter(|(k, _)| *k != p).map(|(k, a)| a * &c[*k]);
                c[*p] = -rest.fold(BigRational::zero(), |s, t| s + t);
            }
        }
        c
    }

    /// The "pure" admissible members: one square in `R̃` and one in `R_0`,
    /// each with coefficient 1, whenever the damping rows allow it; ordered
    /// by total degree, then column. The alternatives `--compare` simulates.
    pub fn pure_members(&self) -> Vec<Vec<BigRational>> {
        let (damping, e) = self.damping_system();
        let of = |block| {
            damping
                .iter()
                .enumerate()
                .filter(move |(_, k)| self.unknowns[**k].block == block && self.unknowns[**k].is_square())
                .map(|(i, _)| i)
        };
        let degree = |i: usize| self.unknowns[damping[i]].monomial.iter().sum::<u32>();
        let mut pairs: Vec<(usize, usize)> = of(super::ansatz::Block::RTilde)
            .flat_map(|i| of(super::ansatz::Block::RZero).map(move |j| (i, j)))
            .filter(|&(i, j)| e.iter().all(|row| (&row[i] + &row[j]).is_zero()))
            .collect();
        pairs.sort_by_key(|&(i, j)| (degree(i) + degree(j), i, j));
        pairs
            .into_iter()
            .map(|(i, j)| {
                let z: Vec<BigRational> = (0..damping.len()).map(|k| indicator(k == i || k == j)).collect();
                self.with_damping(&damping, &z)
            })
            .collect()
    }

    /// The deterministic choice of the module docs.
    pub fn choose(&self) -> Choice {
        self.choose_with(&[])
    }

    /// [`Family::choose`] with more normalisations: for each set in `extra`
    /// (damping unknowns, by column), their coefficients also sum to at
    /// least 1. The sets of [`Family::choose_moving`] are the damping of
    /// one input's own coordinate.
    pub fn choose_with(&self, extra: &[Vec<usize>]) -> Choice {
        let (damping, rows) = self.damping_system();
        let lp = DampingLp::new(self, &damping, rows, extra);
        match simplex::minimize(&lp.e, &lp.b, &lp.w) {
            Lp::Optimal(z) => Choice::Member(self.with_damping(&damping, &lp.damping_of(&z))),
            Lp::Infeasible(y) if simplex::farkas_holds(&lp.e, &lp.b, &y) => Choice::Infeasible {
                reason: lp.infeasible(),
                farkas: y,
            },
            Lp::Infeasible(_) => Choice::Infeasible {
                reason: "the linear program found no admissible member, but its Farkas certificate did not re-check (a bug: please report it)".into(),
                farkas: vec![],
            },
            // w ≥ 0 and z ≥ 0: bounded below; kept for completeness.
            Lp::Unbounded => Choice::Infeasible { reason: "the linear program is unbounded (a bug: please report it)".into(), farkas: vec![] },
        }
    }
}

/// The Gram basis element `(block, row, a)` whose diagonal entry the square
/// `u` is (`u.monomial = 2a`).
fn gram_element(u: &Unknown) -> (super::ansatz::Block, usize, Vec<u32>) {
    (u.block, u.row, u.monomial.iter().map(|e| e / 2).collect())
}

/// The linear program of [`Family::choose_with`], `min wᵀz`, `E z = b`,
/// `z ≥ 0`. Columns: each coefficient of a square; each Gram entry off the
/// diagonal as `g⁺ − g⁻`; a slack per Gram basis element `p` of the
/// dominance row `G_pp − Σ_{q≠p}(g⁺_pq + g⁻_pq) − s_p = 0` (so
/// `G_pp ≥ Σ |G_pq|`); a slack per normalisation `Σ_{k∈set} r_k − s = 1`
/// (R̃, R_0, then the extra sets). Rows: the damping rows of the echelon
/// form, the dominance rows, the normalisations.
struct DampingLp {
    e: Vec<Vec<BigRational>>,
    b: Vec<BigRational>,
    w: Vec<BigRational>,
    /// For each damping unknown (local index): its column, and its `g⁻` column.
    columns: Vec<(usize, Option<usize>)>,
    /// The number of damping rows, dominance rows and normalisations.
    counts: (usize, usize, usize),
}

impl DampingLp {
    fn new(family: &Family, damping: &[usize], rows: Vec<Vec<BigRational>>, extra: &[Vec<usize>]) -> DampingLp {
        use super::ansatz::Block;
        let unknown = |i: usize| &family.unknowns[damping[i]];
        let mut columns = Vec::with_capacity(damping.len());
        let mut width = 0;
        for i in 0..damping.len() {
            let minus = unknown(i).is_cross().then_some(width + 1);
            columns.push((width, minus));
            width += 1 + usize::from(minus.is_some());
        }
        // the Gram basis elements with an entry off the diagonal: a dominance row each
        let mut elements: Vec<(Block, usize, Vec<u32>)> = Vec::new();
        for i in 0..damping.len() {
            if let Some((a, b)) = &unknown(i).pair {
                for key in
                    [(unknown(i).block, unknown(i).row, a.clone()), (unknown(i).block, unknown(i).col, b.clone())]
                {
                    if !elements.contains(&key) {
                        elements.push(key);
                    }
                }
            }
        }
        let sets: Vec<Vec<bool>> = [Block::RTilde, Block::RZero]
            .into_iter()
            .map(|block| {
                damping.iter().map(|&k| family.unknowns[k].block == block && family.unknowns[k].is_square()).collect()
            })
            .chain(extra.iter().map(|set| damping.iter().map(|k| set.contains(k)).collect()))
            .collect();
        let slack0 = width;
        width += elements.len() + sets.len();
        let zero_row = || vec![BigRational::zero(); width];
        let mut e = Vec::new();
        for r in &rows {
            let mut row = zero_row();
            for (i, v) in r.iter().enumerate().filter(|(_, v)| !v.is_zero()) {
                row[columns[i].0] = v.clone();
                if let Some(m) = columns[i].1 {
                    row[m] = -v.clone();
                }
            }
            e.push(row);
        }
        for (p, key) in elements.iter().enumerate() {
            let mut row = zero_row();
            for i in 0..damping.len() {
                let u = unknown(i);
                match &u.pair {
                    None if u.block.is_damping() && gram_element(u) == *key => row[columns[i].0] = BigRational::one(),
                    Some((a, b)) => {
                        let hits = usize::from((u.block, u.row, a.clone()) == *key)
                            + usize::from((u.block, u.col, b.clone()) == *key);
                        if hits > 0 {
                            let h = -BigRational::from_integer(hits.into());
                            row[columns[i].0] = h.clone();
                            row[columns[i].1.expect("g⁻ column")] = h;
                        }
                    }
                    None => {}
                }
            }
            row[slack0 + p] = -BigRational::one();
            e.push(row);
        }
        let mut b = vec![BigRational::zero(); e.len()];
        for (j, set) in sets.iter().enumerate() {
            let mut row = zero_row();
            for (i, &on) in set.iter().enumerate() {
                row[columns[i].0] = indicator(on);
            }
            row[slack0 + elements.len() + j] = -BigRational::one();
            e.push(row);
            b.push(BigRational::one());
        }
        // cost: Σ (1 + deg m) over the damping columns (both halves of a Gram entry)
        let mut w = vec![BigRational::zero(); width];
        for (i, &(plus, minus)) in columns.iter().enumerate() {
            let cost = BigRational::from_integer((1 + unknown(i).degree()).into());
            if let Some(m) = minus {
                w[m] = cost.clone();
            }
            w[plus] = cost;
        }
        DampingLp { e, b, w, columns, counts: (rows.len(), elements.len(), sets.len()) }
    }

    /// The damping coefficients (local index) of the program's solution `z`.
    fn damping_of(&self, z: &[BigRational]) -> Vec<BigRational> {
        self.columns
            .iter()
            .map(|&(plus, minus)| match minus {
                None => z[plus].clone(),
                Some(m) => &z[plus] - &z[m],
            })
            .collect()
    }

    fn infeasible(&self) -> String {
        let (rows, dominance, sets) = self.counts;
        if dominance == 0 {
            format!(
                "no member of the family has R̃ ⪰ 0 and R_0 ⪰ 0 (nonnegative coefficients of squares) with both nonzero: \
                 a Farkas certificate over the {rows} damping equations and the {sets} normalisations (each sum ≥ 1), re-checked exactly"
            )
        } else {
            format!(
                "no member of the family has R̃ and R_0 Gram forms with diagonally dominant Gram matrices, both nonzero: \
                 a Farkas certificate over the {rows} damping equations, the {dominance} dominance rows and the {sets} normalisations, \
                 re-checked exactly (Gram matrices ⪰ 0 that are not diagonally dominant are not searched)"
            )
        }
    }
}

/// The coordinate an input drives alone: the state whose row of `S` is the
/// unit vector of that input (`ż_s = u_i`). With the matching PDE holding, the
/// closed loop is `S·u = (J − R)∇H`, so `u_i` is row `s` of `(J − R)∇H`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OwnCoordinate {
    /// `R̃` when the coordinate is in `x_ℓ`, `R_0` when it is in `x_0`.
    pub damping: super::ansatz::Block,
    /// Its position in `x_ℓ` (or `x_0`).
    pub slot: usize,
}

/// What [`Family::choose_moving`] did about inputs that would never move.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Moving {
    /// The inputs (0-based) that were identically 0 in the cheapest member
    /// and whose own coordinate is damped in the chosen one (the certified
    /// law then says whether they move: `designer synthesize` prints it).
    pub revived: Vec<usize>,
    /// The inputs identically 0 in the chosen member (no admissible member
    /// damps them all).
    pub dead: Vec<usize>,
}

impl Moving {
    /// The inputs `v` (0-based) by their names: `u1, u3`.
    pub fn names(v: &[usize]) -> String {
        v.iter().map(|i| format!("u{}", i + 1)).collect::<Vec<_>>().join(", ")
    }
}

impl OwnCoordinate {
    fn j_block(self) -> super::ansatz::Block {
        match self.damping {
            super::ansatz::Block::RTilde => super::ansatz::Block::JEll,
            _ => super::ansatz::Block::JZero,
        }
    }

    /// Whether unknown `u` can move this coordinate: its damping, or a `J`
    /// entry in its row or column.
    fn touched_by(self, u: &Unknown) -> bool {
        (u.block == self.damping || u.block == self.j_block()) && (u.row == self.slot || u.col == self.slot)
    }
}

impl Family {
    /// The inputs (0-based, among those with an own coordinate) that are
    /// identically 0 in member `c`: their row of `J − R` is zero, so row `s`
    /// of `(J − R)∇H`, which is `u_i`, is the zero polynomial.
    pub fn dead_inputs(&self, c: &[BigRational], own: &[Option<OwnCoordinate>]) -> Vec<usize> {
        own.iter()
            .enumerate()
            .filter_map(|(i, o)| o.map(|o| (i, o)))
            .filter(|(_, o)| self.unknowns.iter().zip(c).all(|(u, v)| v.is_zero() || !o.touched_by(u)))
            .map(|(i, _)| i)
            .collect()
    }

    /// [`Family::choose`], then, when an input is identically 0 in that
    /// member, the cheapest member that damps the own coordinate of every
    /// input (its `R̃` or `R_0` diagonal entry summing to at least 1), or
    /// failing that of each dead input; when no admissible member does
    /// either (or the member found leaves as many inputs dead, or kills one
    /// that moved), the first choice stands and the inputs are reported as dead.
    pub fn choose_moving(&self, own: &[Option<OwnCoordinate>]) -> (Choice, Moving) {
        let first = self.choose();
        let Choice::Member(c) = &first else { return (first, Moving::default()) };
        let dead = self.dead_inputs(c, own);
        if dead.is_empty() {
            return (first, Moving::default());
        }
        let damping_of = |o: OwnCoordinate| -> Vec<usize> {
            (0..self.unknowns.len())
                .filter(|&k| {
                    let u = &self.unknowns[k];
                    u.block == o.damping && u.row == o.slot && u.is_square()
                })
                .collect()
        };
        // Every input's own coordinate damped (full damping of the actuated
        // directions) if some member allows it, else only the dead inputs'.
        let all: Vec<Vec<usize>> = own.iter().flatten().map(|&o| damping_of(o)).collect();
        let only_dead: Vec<Vec<usize>> = dead.iter().filter_map(|&i| own[i]).map(damping_of).collect();
        for sets in [all, only_dead] {
            if let Choice::Member(moving) = self.choose_with(&sets) {
                let still = self.dead_inputs(&moving, own);
                // better only: fewer dead inputs, and none that moved before
                if still.len() < dead.len() && still.iter().all(|i| dead.contains(i)) {
                    let revived = dead.iter().copied().filter(|i| !still.contains(i)).collect();
                    return (Choice::Member(moving), Moving { revived, dead: still });
                }
            }
        }
        (first, Moving { revived: vec![], dead })
    }
}

fn indicator(on: bool) -> BigRational {
    if on { BigRational::one() } else { BigRational::zero() }
}
