//! Synthesis: *finding* `J` and `R` that solve the matching PDE, for any
//! polynomial driftless system of a spec file whose `[design]` gives only
//! `H_ell`, `H_zero` and `target` (and the spec its partition).
//!
//! 1. [`ansatz`]: `J_ℓ`, `J_0` skew with polynomial entries of degree `≤ D`,
//!    `R_ℓ = γ·Hs·R̃` and `R_0` diagonal with nonnegative combinations of
//!    squares of monomials; C1 becomes an exact linear system over ℚ.
//! 2. [`linear`]: its reduced row echelon form and the basis of its
//!    solutions — the whole family, with its dimension.
//! 3. [`family`]: the admissible members (`R̃ ≠ 0`, `R_0 ≠ 0`, damping
//!    coefficients `≥ 0`), and one chosen deterministically by an exact
//!    linear program ([`simplex`]); or, when there is none, a Farkas
//!    certificate re-checked exactly.
//! 4. [`preference`]: the cheapest member compared with a few pure
//!    alternatives by their invariant sets (the LaSalle step); fewer sets
//!    besides the target wins.
//! 5. [`text`]: the chosen `J`, `R` written into the spec, which the ordinary
//!    certificate then decides — synthesis proposes, the certificate (and its
//!    independent cross-check) proves.
//!
//! What is searched: the ansatz above, for the `H`, partition and `A(x)` the
//! spec gives — with diagonal damping first and, when no diagonal member
//! exists, full damping ([`Damping::Gram`]: Gram forms with diagonally
//! dominant Gram matrices). What is not: other energies, Gram matrices that
//! are `⪰ 0` without being diagonally dominant, other partitions.

mod ansatz;
pub mod compare;
mod family;
mod linear;
mod modular;
mod preference;
mod simplex;
mod text;

use std::path::{Path, PathBuf};

use num_rational::BigRational;

pub use ansatz::{Block, Damping, GAIN, Unknown};
pub use family::{Choice, Family, Moving, OwnCoordinate};
pub use linear::{Echelon, SparseRow};

use crate::error::Error;
use crate::pipeline::Controller;

/// The degrees `--degree` accepts.
pub const DEGREES: std::ops::RangeInclusive<u32> = 1..=6;

/// The fields of `[design]` that synthesis finds (and the input must leave out).
const FOUND: [&str; 4] = ["J_ell", "R_ell", "J_zero", "R_zero"];

/// What one synthesis found.
#[derive(Clone, Debug)]
pub struct Synthesis {
    /// The spec's name.
    pub name: String,
    /// The degree of the ansatz.
    pub degree: u32,
    /// The state coordinates (the names of the unknowns' monomials).
    pub states: Vec<String>,
    /// All solutions of the ansatz.
    pub family: Family,
    /// The chosen member and its certificate, or why there is none.
    pub outcome: Outcome,
    /// Inputs the cheapest member left identically 0, and what the choice did about them.
    pub moving: Moving,
    /// The damping of the ansatz the family is of.
    pub damping: Damping,
    /// Why the diagonal ansatz had no member, when [`DampingSearch::Auto`]
    /// went on to Gram damping (or did not, and why).
    pub diagonal: Option<String>,
    /// Why the chosen member is the one it is (the `preference` module); empty when
    /// there is no certified member.
    pub why: String,
    /// The input spec, as read.
    input: Input,
}

/// A spec for synthesis, read once: its text, where it is, and the sizes of
/// `x_ℓ` and `x_0`.
#[derive(Clone, Debug)]
struct Input {
    path: PathBuf,
    source: String,
    n_ell: usize,
    n_zero: usize,
}

impl Input {
    /// Reads the spec at `path` and checks it with zero matrices in place of
    /// `J` and `R`: the [`crate::spec::Spec`] of the system to synthesize for.
    fn read(path: &Path) -> Result<(Input, crate::spec::Spec), Error> {
        let source = std::fs::read_to_string(path).map_err(|e| Error::Read { path: path.to_path_buf(), source: e })?;
        let (n_ell, n_zero) = input_shape(path, &source)?;
        let zeros = |n: usize| vec![vec!["0".to_string(); n]; n];
        let placeholders = [("J_ell", n_ell), ("R_ell", n_ell), ("J_zero", n_zero), ("R_zero", n_zero)]
            .map(|(key, n)| text::toml_matrix(key, &zeros(n)))
            .concat();
        let spec = parse_with(path, &source, &placeholders)?;
        Ok((Input { path: path.to_path_buf(), source, n_ell, n_zero }, spec))
    }

    /// The complete spec of member `c` of `family`: the input with the
    /// member's `J`, `R` in `[design]`.
    fn complete(
        &self,
        family: &Family,
        c: &[BigRational],
        layout: &Layout<'_>,
        moving: &Moving,
    ) -> Result<String, Error> {
        let name = self.path.file_name().map_or_else(String::new, |f| f.to_string_lossy().into_owned());
        complete(&name, &self.source, family, c, layout, moving)
            .ok_or_else(|| Error::Synthesis(format!("{}: no [design] table header", self.path.display())))
    }
}

/// The end of a synthesis.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// A member was chosen and written into a complete spec; `controller` is
    /// the ordinary certificate of that spec (it may not hold).
    Chosen {
        /// The member's coefficients.
        member: Vec<BigRational>,
        /// The complete spec text.
        spec: String,
        /// Its design and certificate.
        controller: Box<Controller>,
    },
    /// No admissible member at this degree.
    Infeasible {
        /// Why, with the certificate.
        reason: String,
        /// The Farkas vector.
        farkas: Vec<BigRational>,
    },
}

impl Synthesis {
    /// Whether the chosen member's certificate holds and its law is not
    /// identically zero: `designer --spec OUT` would certify it.
    pub fn certified(&self) -> bool {
        match &self.outcome {
            Outcome::Chosen { controller, .. } => controller.holds() && !law_is_zero(controller),
            Outcome::Infeasible { .. } => false,
        }
    }

    /// The complete spec text of member `c` of the family, and the input's
    /// path (which names it in errors).
    fn spec_text(&self, c: &[BigRational]) -> Result<(String, &Path), Error> {
        let layout = Layout {
            states: &self.states,
            n_ell: self.input.n_ell,
            n_zero: self.input.n_zero,
            degree: self.degree,
            damping: self.damping,
            fallback: self.diagonal.is_some(),
        };
        Ok((self.input.complete(&self.family, c, &layout, &Moving::default())?, &self.input.path))
    }

    /// Member `c` designed and certified from its complete spec text (which
    /// is returned with it).
    pub(crate) fn certify_member(&self, c: &[BigRational]) -> Result<(String, Controller), Error> {
        let (text, path) = self.spec_text(c)?;
        let controller = crate::pipeline::from_spec(crate::spec::parse(path, text.clone())?)?;
        Ok((text, controller))
    }

    /// A readable name of unknown `k` (`J_ℓ[x1,x2]·x3²`).
    pub fn unknown_name(&self, k: usize) -> String {
        let u = &self.family.unknowns[k];
        let block = match u.block {
            Block::JEll => "J_ℓ",
            Block::JZero => "J_0",
            Block::RTilde => "R̃",
            Block::RZero => "R_0",
        };
        let monomial = |m: &[u32]| -> String {
            let factors: Vec<String> = m
                .iter()
                .enumerate()
                .filter(|(_, e)| **e > 0)
                .map(|(v, &e)| if e == 1 { self.states[v].clone() } else { format!("{}^{e}", self.states[v]) })
                .collect();
            if factors.is_empty() { "1".into() } else { factors.join("·") }
        };
        match &u.pair {
            // the Gram entry G[(i, a), (j, b)]
            Some((a, b)) => format!("G_{block}[({},{}),({},{})]", u.row + 1, monomial(a), u.col + 1, monomial(b)),
            None => format!("{block}[{},{}]·{}", u.row + 1, u.col + 1, monomial(&u.monomial)),
        }
    }
}

/// Whether every `u` of the controller's law is 0 (the trivial closed loop).
pub fn law_is_zero(controller: &Controller) -> bool {
    preference::law_is_zero(controller)
}

/// The default budget of the ansatz's unknowns ([`synthesize_within`]): order
/// 8 at degree 6 (64 383 unknowns) synthesizes in about 25 s in a release
/// build; the elimination grows about quadratically beyond.
pub const MAX_UNKNOWNS: u64 = 100_000;

/// The budget of Gram entries off the diagonal (Gram damping is refused, or
/// not tried, above it): the exact simplex works on a dense tableau of big
/// rationals, two columns per entry. Release build, 2-core machine: the
/// Brockett integrator at degree 2 has 34 entries (0.06 s), at degree 4 235
/// (9.5 s); the three-input Heisenberg system 115 (1.4 s); chained order 5
/// 291 (10.7 s); order 6 616 (110 s, refused).
pub const MAX_GRAM_ENTRIES: u64 = 300;

/// Which damping ansatz to search.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DampingSearch {
    /// Diagonal damping; when no diagonal member exists (a Farkas proof),
    /// Gram damping, if its entries fit [`MAX_GRAM_ENTRIES`].
    #[default]
    Auto,
    /// Diagonal damping only.
    Diagonal,
    /// Gram damping only.
    Gram,
}

/// [`synthesize_within`] the default budget [`MAX_UNKNOWNS`].
pub fn synthesize(path: &Path, degree: u32) -> Result<Synthesis, Error> {
    synthesize_within(path, degree, MAX_UNKNOWNS)
}

/// [`synthesize_with`] [`DampingSearch::Auto`].
pub fn synthesize_within(path: &Path, degree: u32, max_unknowns: u64) -> Result<Synthesis, Error> {
    synthesize_with(path, degree, max_unknowns, DampingSearch::Auto)
}

/// Reads the spec at `path` (J and R left out), finds the family of degree
/// `degree` with the damping `search` says, chooses a member and certifies
/// it. Bad input is an error; an empty family or a member whose certificate
/// fails is a result. An ansatz of more than `max_unknowns` unknowns
/// (counted before anything is built, `ansatz::count_with`) is refused up front.
pub fn synthesize_with(path: &Path, degree: u32, max_unknowns: u64, search: DampingSearch) -> Result<Synthesis, Error> {
    if !DEGREES.contains(&degree) {
        return Err(Error::Synthesis(format!(
            "--degree {degree} is outside {}..={} (the degree of the polynomial entries of J)",
            DEGREES.start(),
            DEGREES.end()
        )));
    }
    let (input, spec) = Input::read(path)?;
    let (n_ell, n_zero) = (input.n_ell, input.n_zero);
    if !spec.file.parameters.iter().any(|p| p.name.get_ref() == GAIN && p.sign.get_ref().trim() == "> 0") {
        return Err(Error::Synthesis(format!(
            "{}: synthesis needs a parameter `{GAIN}` declared \"> 0\" (R_ℓ = γ·Hs·R̃)",
            path.display()
        )));
    }
    let name = spec.name().to_string();
    let states: Vec<String> = spec.file.state.get_ref().iter().map(|s| s.get_ref().clone()).collect();
    let n = states.len();
    let first = if search == DampingSearch::Gram { Damping::Gram } else { Damping::Diagonal };
    let count = ansatz::count_with(n, n_ell, n_zero, degree, first);
    if count > max_unknowns {
        return Err(Error::Synthesis(format!(
            "--degree {degree} gives an ansatz of {count} unknowns for {n} states, above the budget of {max_unknowns} \
             (raise it with --max-unknowns, or lower --degree)"
        )));
    }
    let gram_entries =
        ansatz::count_with(n, n_ell, n_zero, degree, Damping::Gram) - ansatz::count(n, n_ell, n_zero, degree);
    if first == Damping::Gram && gram_entries > MAX_GRAM_ENTRIES {
        return Err(Error::Synthesis(format!(
            "--damping gram at degree {degree} has {gram_entries} Gram entries off the diagonal for {n} states, \
             above the budget of {MAX_GRAM_ENTRIES} (lower --degree)"
        )));
    }
    let mut found = search_family(spec, n, (n_ell, n_zero), degree, first)?;
    let mut diagonal = None;
    if let (DampingSearch::Auto, (Choice::Infeasible { reason, .. }, _)) = (search, &found.1) {
        let total = ansatz::count_with(n, n_ell, n_zero, degree, Damping::Gram);
        if gram_entries > MAX_GRAM_ENTRIES || total > max_unknowns {
            diagonal = Some(format!(
                "{reason}; full (Gram) damping not searched: {gram_entries} entries off the diagonal ({total} unknowns), \
                 above the budget of {MAX_GRAM_ENTRIES} entries and {max_unknowns} unknowns"
            ));
        } else {
            diagonal = Some(reason.clone());
            found = search_family(Input::read(path)?.1, n, (n_ell, n_zero), degree, Damping::Gram)?;
        }
    }
    let (family, (choice, moving), damping) = found;
    let outcome = match choice {
        Choice::Infeasible { reason, farkas } => {
            let reason = match (&diagonal, damping) {
                (Some(d), Damping::Gram) => format!("diagonal damping: {d}; full damping: {reason}"),
                (Some(d), Damping::Diagonal) => d.clone(),
                (None, _) => reason,
            };
            Outcome::Infeasible { reason, farkas }
        }
        Choice::Member(member) => {
            let fallback = diagonal.is_some();
            let layout = Layout { states: &states, n_ell, n_zero, degree, damping, fallback };
            let spec_text = input.complete(&family, &member, &layout, &moving)?;
            let spec = crate::spec::parse(path, spec_text.clone())?;
            crate::progress::stage("certificate of the member");
            let controller = crate::pipeline::from_spec(spec)?;
            Outcome::Chosen { member, spec: spec_text, controller: Box::new(controller) }
        }
    };
    let mut s =
        Synthesis { name, degree, states, family, outcome, moving, damping, diagonal, why: String::new(), input };
    if s.certified()
        && let Outcome::Chosen { member, controller, .. } = &s.outcome
    {
        crate::progress::stage("invariant sets of the alternatives");
        let (preferred, why) =
            preference::fewer_undesired_sets(&s.family, member, controller, |c| s.certify_member(c))?;
        s.why = why;
        if let Some(p) = preferred {
            s.outcome = Outcome::Chosen { member: p.member, spec: p.spec, controller: Box::new(p.controller) };
        }
    }
    Ok(s)
}

/// The family of the ansatz with `damping` and its choice.
fn search_family(
    spec: crate::spec::Spec,
    n: usize,
    (n_ell, n_zero): (usize, usize),
    degree: u32,
    damping: Damping,
) -> Result<(Family, (Choice, Moving), Damping), Error> {
    crate::progress::stage("ansatz");
    let (unknowns, equations, own) = crate::symbolic_thread::try_run(move || -> Result<_, Error> {
        let (plant, design) = spec.build()?;
        let unknowns = ansatz::unknowns_with(n, n_ell, n_zero, degree, damping);
        let equations = ansatz::equations(&plant, &design, &unknowns);
        Ok((unknowns, equations, own_coordinates(&plant)))
    })??;
    crate::progress::stage("elimination");
    let family = Family::new(unknowns, equations);
    crate::progress::stage("members");
    let choice = family.choose_moving(&own);
    Ok((family, choice, damping))
}

/// For each input, the coordinate it drives alone (its row of `S` is the
/// input's unit vector), if any.
fn own_coordinates(plant: &crate::plant::Plant) -> Vec<Option<OwnCoordinate>> {
    let s = &plant.s;
    let unit = |row: usize, i: usize| {
        (0..s.cols()).all(|j| if j == i { s.get(row, j).is_one() } else { s.get(row, j).is_zero() })
    };
    (0..s.cols())
        .map(|i| {
            let row = (0..s.rows()).find(|&r| unit(r, i))?;
            let at = |part: &[usize]| part.iter().position(|&x| x == row);
            match (at(&plant.partition.ell), at(&plant.partition.zero)) {
                (Some(slot), _) => Some(OwnCoordinate { damping: Block::RTilde, slot }),
                (None, Some(slot)) => Some(OwnCoordinate { damping: Block::RZero, slot }),
                (None, None) => None,
            }
        })
        .collect()
}

/// The sizes of `x_ℓ` and `x_0`, after checking that `[design]` leaves `J`
/// and `R` out (a TOML error is reported as the spec parser reports it).
fn input_shape(path: &Path, source: &str) -> Result<(usize, usize), Error> {
    let table: toml::Table = match toml::from_str(source) {
        Ok(t) => t,
        Err(_) => {
            return Err(crate::spec::parse(path, source.to_string())
                .err()
                .map_or_else(|| Error::Synthesis(format!("{}: not a TOML file", path.display())), Error::from));
        }
    };
    let design = table.get("design").and_then(toml::Value::as_table);
    if let Some(key) = design.and_then(|d| FOUND.iter().find(|k| d.contains_key(**k))) {
        return Err(Error::Synthesis(format!(
            "{}: [design] gives {key}: synthesize finds J and R itself; leave them out (or certify the given ones with `designer --spec`)",
            path.display()
        )));
    }
    let count =
        |key: &str| table.get("partition").and_then(|p| p.get(key)).and_then(toml::Value::as_array).map_or(0, Vec::len);
    Ok((count("ell"), count("zero")))
}

/// The spec `source` with `lines` in its `[design]` table, parsed and
/// checked; an error's line is that of `source`.
fn parse_with(path: &Path, source: &str, lines: &str) -> Result<crate::spec::Spec, Error> {
    let Some((text, at)) = text::into_design(source, lines) else {
        return Err(crate::spec::parse(path, source.to_string()).err().map_or_else(
            || Error::Synthesis(format!("{}: synthesis needs a [design] table (with H_ell, H_zero)", path.display())),
            Error::from,
        ));
    };
    let added = lines.matches('\n').count();
    crate::spec::parse(path, text).map_err(|mut e| {
        if let Some((line, column)) = e.at
            && line >= at + added
        {
            e.at = Some((line - added, column));
        }
        Error::from(e)
    })
}

/// What the complete spec's matrices are written over.
#[derive(Clone, Copy)]
struct Layout<'a> {
    states: &'a [String],
    n_ell: usize,
    n_zero: usize,
    degree: u32,
    damping: Damping,
    /// Gram damping because the diagonal ansatz had no member.
    fallback: bool,
}

/// The complete spec: `source` with the member's `J`, `R` in `[design]`.
fn complete(
    input: &str,
    source: &str,
    family: &Family,
    c: &[BigRational],
    layout: &Layout<'_>,
    moving: &Moving,
) -> Option<String> {
    let Layout { states, n_ell, n_zero, degree, damping, fallback } = *layout;
    let inputs = Moving::names;
    let mut moves = String::new();
    if !moving.revived.is_empty() {
        moves.push_str(&format!(
            "# The cheapest such member left {} identically 0; this one damps the coordinate each input drives\n\
             # alone where a member can (its diagonal entry of R̃ or R_0 summing to at least 1).\n",
            inputs(&moving.revived)
        ));
    }
    if !moving.dead.is_empty() {
        moves.push_str(&format!(
            "# {} is identically 0 in this member: no better admissible member damps the coordinate it drives alone.\n",
            inputs(&moving.dead)
        ));
    }
    let m = |block, size| text::matrix(&family.unknowns, c, block, size, states);
    let lines = [
        format!(
            "# J and R found by `designer synthesize --degree {degree}` (from {input}): the ansatz has {} unknowns, C1 gives {} equations of rank {},\n\
             # so the family of solutions has dimension {}. The member below minimises Σ(1 + deg m)·r_m over the\n\
             # damping coefficients r_m ≥ 0 (those of R̃ and those of R_0 each summing to at least 1), with every\n\
             # free J coordinate 0. The certificate of `designer --spec` decides it.\n{gram}{moves}",
            family.unknowns.len(),
            family.equations.len(),
            family.echelon.rank(),
            family.dimension(),
            input = input,
            gram = match (damping, fallback) {
                (Damping::Gram, true) => {
                    "# Full damping: no diagonal member exists, so R̃ and R_0 are Gram forms m(x)ᵀ·G·m(x) whose Gram\n\
                     # matrices G are diagonally dominant with a nonnegative diagonal (|G_pq| counted in r_m both ways).\n"
                }
                (Damping::Gram, false) => {
                    "# Full damping (--damping gram): R̃ and R_0 are Gram forms m(x)ᵀ·G·m(x) whose Gram matrices G\n\
                     # are diagonally dominant with a nonnegative diagonal (|G_pq| counted in r_m both ways).\n"
                }
                (Damping::Diagonal, _) => "",
            },
        ),
        text::toml_matrix("J_ell", &m(Block::JEll, n_ell)),
        text::toml_matrix("R_ell", &text::with_gain(m(Block::RTilde, n_ell), GAIN)),
        text::toml_matrix("J_zero", &m(Block::JZero, n_zero)),
        text::toml_matrix("R_zero", &m(Block::RZero, n_zero)),
    ]
    .concat();
    text::into_design(source, &lines).map(|(text, _)| text)
}

/// The coordinates in `family` (synthesized from the spec at `input`) of the
/// `J`, `R` of the complete spec at `design`, or `None` when they are outside
/// the ansatz (a `J` entry of higher degree, an `R_ℓ` that is not `γ·Hs`
/// times a diagonal of squares, …). The two specs must describe the same
/// system — state, parameters, `S`, `A`, partition, `H_ℓ`, `H_0` and target
/// — or it is an error. With [`Family::contains`] this decides whether a
/// known design is a member.
pub fn coordinates_of(family: &Family, input: &Path, design: &Path) -> Result<Option<Vec<BigRational>>, Error> {
    let (_, synthesized) = Input::read(input)?;
    let known = crate::spec::load(design)?;
    let unknowns = family.unknowns.clone();
    let (name_in, name_known) = (input.display().to_string(), design.display().to_string());
    crate::symbolic_thread::try_run(move || -> Result<_, Error> {
        let (plant_a, design_a) = synthesized.build()?;
        let (plant_b, design_b) = known.build()?;
        let same = plant_a.ring.names() == plant_b.ring.names()
            && plant_a.s.entries() == plant_b.s.entries()
            && plant_a.a.entries() == plant_b.a.entries()
            && plant_a.partition.ell == plant_b.partition.ell
            && plant_a.partition.zero == plant_b.partition.zero
            && design_a.h_ell == design_b.h_ell
            && design_a.h_zero == design_b.h_zero
            && design_a.beta == design_b.beta;
        if !same {
            return Err(Error::Synthesis(format!(
                "{name_known} is not the system of {name_in} (state, S, A, partition, H or target differ)"
            )));
        }
        Ok(ansatz::coordinates(&plant_b, &design_b, &unknowns))
    })?
}
