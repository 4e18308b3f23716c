//! Spec files: any polynomial driftless system `ẋ = S(x)u` with a partition and
//! a choice of `H, J, R` (Proposition 1 and Remark 1), written in TOML.
//!
//! [`load`] reads and checks everything that needs no algebra (names, sizes,
//! the partition) and parses every expression with the strict
//! [`formula`](crate::formula) parser — unknown symbols, non-polynomial
//! expressions, decimals and expressions over the size limits are reported
//! there, at their field, line and column, without Symbolica; the parsed
//! expressions are [`Spec::formulas`]. [`Spec::build`] (on the symbolic
//! thread) turns them into exact polynomials, checks that `J` is skew and
//! that `target` is proven `≥ 0`, and yields the
//! [`Plant`](crate::plant::Plant) and [`Design`](crate::design::Design) that
//! the chained form would give, so everything after (certificate, code) is the
//! same machinery.

mod annihilator;
mod build;
pub mod convert;
pub mod file;
mod formulas;

use std::path::{Path, PathBuf};

pub use crate::error::SpecError;
use file::SpecFile;
use formulas::Source;
pub use formulas::{ClaimFormulas, CoordinateFormulas, Formulas};

/// A spec file that has passed the checks that need no algebra.
#[derive(Debug)]
pub struct Spec {
    /// Where it was read from.
    pub path: PathBuf,
    /// Its text (for locating errors).
    pub source: String,
    /// The parsed file.
    pub file: SpecFile,
    /// Every expression, parsed.
    formulas: Formulas,
}

/// Rust's keywords (strict, reserved and weak), `Self`, the prelude's enum
/// variants — as a pattern (`let [None, b, c] = *x;`,
/// `let Params { Some, .. } = *p;`) they match instead of binding — and the
/// primitive types (a module or binding of that name shadows them).
const RUST: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self",
    "static", "struct", "super", "trait", "true", "try", "type", "unsafe", "use", "where", "while", "abstract",
    "become", "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "union",
    "Self", "None", "Some", "Ok", "Err", "bool", "char", "str", "f32", "f64", "i8", "i16", "i32", "i64", "i128",
    "isize", "u8", "u16", "u32", "u64", "u128", "usize",
];

/// Names of the generated code: its arguments, locals, types and functions
/// (a state `control` shadows the function `closed_loop` calls).
const GENERATED: &[&str] = &[
    "x",
    "p",
    "u",
    "xdot",
    "u_of_x",
    "hs",
    "Hs",
    "Params",
    "ORDER",
    "single",
    "core",
    "std",
    "control",
    "energy_shaping",
    "pumping_damping",
    "closed_loop",
    "partial_energy",
    "total_energy",
    "lyapunov",
    "dissipation",
];

/// C keywords up to C23 (those Rust does not already reserve), with GNU's `asm`.
const C: &[&str] = &[
    "auto",
    "case",
    "default",
    "double",
    "float",
    "goto",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "short",
    "signed",
    "sizeof",
    "switch",
    "typedef",
    "unsigned",
    "void",
    "volatile",
    "alignas",
    "alignof",
    "asm",
    "constexpr",
    "nullptr",
    "static_assert",
    "thread_local",
    "typeof_unqual",
];

/// C++ keywords and alternative tokens (C++23) that neither Rust nor C
/// already reserves: the C header's `extern "C"` guards invite C++.
const CPP: &[&str] = &[
    "and",
    "and_eq",
    "bitand",
    "bitor",
    "catch",
    "char8_t",
    "char16_t",
    "char32_t",
    "class",
    "compl",
    "concept",
    "consteval",
    "constinit",
    "const_cast",
    "co_await",
    "co_return",
    "co_yield",
    "decltype",
    "delete",
    "dynamic_cast",
    "explicit",
    "export",
    "friend",
    "import",
    "module",
    "mutable",
    "namespace",
    "new",
    "noexcept",
    "not",
    "not_eq",
    "operator",
    "or",
    "or_eq",
    "private",
    "protected",
    "public",
    "reinterpret_cast",
    "requires",
    "static_cast",
    "template",
    "this",
    "throw",
    "typeid",
    "typename",
    "using",
    "wchar_t",
    "xor",
    "xor_eq",
];

/// Macros GCC and Clang predefine in GNU mode (`gcc -std=gnu99 -dM -E`):
/// `linux` and `unix` on Linux, `i386` on 32-bit x86, the others on their
/// targets.
const GNU_MACROS: &[&str] = &["linux", "unix", "i386", "sun", "sparc", "mips", "vax", "m68k", "mc68000", "hppa"];

/// Names Symbolica reads as built-in constants or functions.
const SYMBOLICA: &[&str] = &["e", "i", "pi", "exp", "log", "sin", "cos", "sqrt", "der", "coeff", "conj"];

/// Whether `name` would break the emitted Rust, C or the C header read as
/// C++ (checked with rustc 1.95, GCC 12 and G++ 12 on the emitted files) or
/// is a Symbolica built-in.
fn is_reserved(name: &str) -> bool {
    [RUST, GENERATED, C, CPP, GNU_MACROS, SYMBOLICA].iter().any(|list| list.contains(&name))
}

/// Whether `name` is snake case as rustc's `non_snake_case` lint reads it
/// (no uppercase letter, no `__`): the emitted Rust binds every name as a
/// variable or a field, and consumers build with `-D warnings`.
fn is_snake_case(name: &str) -> bool {
    !name.chars().any(|c| c.is_ascii_uppercase()) && !name.contains("__")
}

/// Whether `name` begins with the prefix of the emitted C's functions and
/// macros (`epd_…`, `EPD_…`, in any case).
fn has_c_prefix(name: &str) -> bool {
    name.get(..4).is_some_and(|p| p.eq_ignore_ascii_case("epd_"))
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic()) && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `t0`, `u1`, …: temporaries and inputs of the generated code.
fn is_generated_name(s: &str) -> bool {
    let digits = |rest: &str| !rest.is_empty() && rest.chars().all(|c| c.is_ascii_digit());
    s.strip_prefix('t').is_some_and(digits) || s.strip_prefix('u').is_some_and(digits)
}

impl Spec {
    fn error(&self, span: Option<std::ops::Range<usize>>, field: &str, message: impl Into<String>) -> SpecError {
        SpecError::at(&self.path, &self.source, span, field, message)
    }

    /// The generated module's name.
    pub fn name(&self) -> &str {
        self.file.name.get_ref()
    }

    /// Every expression of the spec, parsed (variable layout in [`Formulas`]).
    pub fn formulas(&self) -> &Formulas {
        &self.formulas
    }
}

/// Reads `path`, checks names, sizes and the partition, and parses every
/// expression.
pub fn load(path: &Path) -> Result<Spec, SpecError> {
    let source = std::fs::read_to_string(path).map_err(|e| SpecError {
        path: path.to_path_buf(),
        at: None,
        field: String::new(),
        message: format!("cannot read the spec file ({e})"),
    })?;
    parse(path, source)
}

/// Checks and parses a spec given as text (`path` only names it in errors).
pub fn parse(path: &Path, source: String) -> Result<Spec, SpecError> {
    let file: SpecFile = match toml::from_str(&source) {
        Ok(f) => f,
        Err(e) => return Err(SpecError::at(path, &source, e.span(), "", e.message().to_string())),
    };
    let src = Source { path, text: &source };
    check(src, &file)?;
    let formulas = formulas::read(src, &file)?;
    Ok(Spec { path: path.to_path_buf(), source, file, formulas })
}

/// The checks that need no algebra, in the order their errors take
/// precedence: the module name, the names, the parameters' signs, the sizes
/// of `S` and `A`, the partition, the sizes of `J` and `R`, the law, the claims.
fn check(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    check_module_name(spec, f)?;
    check_text(spec, f)?;
    check_coordinates(spec, f)?;
    check_names(spec, f)?;
    check_signs(spec, f)?;
    let m = check_plant(spec, f)?;
    let (ell, zero) = check_partition(spec, f)?;
    check_design(spec, f, ell, zero)?;
    check_claims(spec, f, m, zero)
}

/// `name`: a lowercase Rust identifier, not `lib` and not reserved.
fn check_module_name(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    let name = f.name.get_ref();
    if !is_identifier(name) || !is_snake_case(name) || name == "lib" || is_reserved(name) {
        return Err(spec.error(
            Some(f.name.span()),
            "name",
            format!("`{name}` is not a lowercase Rust identifier usable as a module name"),
        ));
    }
    Ok(())
}

/// `title`, `source` and every parameter's `doc`: one line of printable text,
/// since each reaches the emitted files as a comment ([`unprintable`]).
fn check_text(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    let mut fields = vec![(f.title.as_ref(), "title"), (f.source.as_ref(), "source")];
    fields.extend(f.parameters.iter().map(|p| (p.doc.as_ref(), "parameter.doc")));
    for (text, field) in fields.into_iter().filter_map(|(t, field)| t.map(|t| (t, field))) {
        if let Some((c, class)) = text.get_ref().chars().find_map(|c| unprintable(c).map(|class| (c, class))) {
            return Err(spec.error(
                Some(text.span()),
                field,
                format!(
                    "contains U+{:04X}, {class}, which a comment of the emitted Rust or C cannot carry (one line of printable text)",
                    c as u32
                ),
            ));
        }
    }
    Ok(())
}

/// The Unicode class of `c` when no emitted comment can carry it: controls
/// (Cc: newline, carriage return, tab, …), format characters (Cf: the
/// text-direction overrides U+202A–U+202E and isolates U+2066–U+2069, which
/// rustc and `gcc -Werror` reject, zero-width characters, the BOM) and the
/// line and paragraph separators (Zl, Zp).
fn unprintable(c: char) -> Option<&'static str> {
    use unicode_properties::{GeneralCategory, UnicodeGeneralCategory};
    match c.general_category() {
        GeneralCategory::Control => Some("a control character"),
        GeneralCategory::Format => Some("a format character"),
        GeneralCategory::LineSeparator => Some("a line separator"),
        GeneralCategory::ParagraphSeparator => Some("a paragraph separator"),
        _ => None,
    }
}

/// At least two states, and the `[coordinates]` lists one entry per state.
fn check_coordinates(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    let states = f.state.get_ref();
    if states.len() < 2 {
        return Err(spec.error(Some(f.state.span()), "state", "needs at least two state coordinates"));
    }
    let Some(c) = &f.coordinates else {
        return Ok(());
    };
    let n = states.len();
    for (list, field) in [(&c.to_design, "coordinates.to_design"), (&c.to_original, "coordinates.to_original")] {
        if list.get_ref().len() != n {
            return Err(spec.error(Some(list.span()), field, format!("needs {n} entries, one per coordinate")));
        }
    }
    if c.original.get_ref().len() != n {
        return Err(spec.error(
            Some(c.original.span()),
            "coordinates.original",
            format!("needs {n} coordinates, like state"),
        ));
    }
    Ok(())
}

/// Every state, parameter and original coordinate: usable in the emitted
/// code and declared once.
fn check_names(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    let mut names = f.state.get_ref().iter().map(|s| (s, "state")).collect::<Vec<_>>();
    names.extend(f.parameters.iter().map(|p| (&p.name, "parameter.name")));
    if let Some(c) = &f.coordinates {
        names.extend(c.original.get_ref().iter().map(|s| (s, "coordinates.original")));
    }
    let mut seen: Vec<&str> = Vec::new();
    for (s, field) in names {
        let n = s.get_ref().as_str();
        if !is_identifier(n) || is_reserved(n) || is_generated_name(n) || has_c_prefix(n) {
            return Err(spec.error(
                Some(s.span()),
                field,
                format!(
                    "`{n}` is not usable as a name (an identifier, not reserved in Rust, C, C++ or the generated code)"
                ),
            ));
        }
        if !is_snake_case(n) {
            return Err(spec.error(
                Some(s.span()),
                field,
                format!("`{n}` is not snake case (lowercase letters, digits, single `_`): the emitted Rust would warn"),
            ));
        }
        if seen.contains(&n) {
            return Err(spec.error(Some(s.span()), field, format!("`{n}` is declared twice")));
        }
        seen.push(n);
    }
    Ok(())
}

/// Every parameter's sign: `> 0` or `>= 0`.
fn check_signs(spec: Source<'_>, f: &SpecFile) -> Result<(), SpecError> {
    for p in &f.parameters {
        let sign = p.sign.get_ref().split_whitespace().collect::<String>();
        if sign != ">0" && sign != ">=0" {
            return Err(spec.error(
                Some(p.sign.span()),
                "parameter.sign",
                format!("`{}` must be \"> 0\" or \">= 0\"", p.sign.get_ref()),
            ));
        }
    }
    Ok(())
}

/// `S` is `n × m` with `1 ≤ m < n`, `A` (if given) `n × (n − m)`: the number of inputs `m`.
fn check_plant(spec: Source<'_>, f: &SpecFile) -> Result<usize, SpecError> {
    let n = f.state.get_ref().len();
    let s = f.plant.s.get_ref();
    let m = s.first().map_or(0, Vec::len);
    if s.len() != n || m == 0 || m >= n || s.iter().any(|row| row.len() != m) {
        return Err(spec.error(
            Some(f.plant.s.span()),
            "plant.S",
            format!("S must be {n} × m with 1 ≤ m < {n} (one row per state, the same number of columns in every row)"),
        ));
    }
    if let Some(a) = &f.plant.a {
        let rows = a.get_ref();
        if rows.len() != n || rows.iter().any(|r| r.len() != n - m) {
            return Err(spec.error(Some(a.span()), "plant.A", format!("A must be {n} × {} (n × (n − m))", n - m)));
        }
    }
    Ok(m)
}

/// `ell` and `zero` name states and together permute them: their sizes.
fn check_partition(spec: Source<'_>, f: &SpecFile) -> Result<(usize, usize), SpecError> {
    let states = f.state.get_ref();
    let index = |list: &toml::Spanned<Vec<toml::Spanned<String>>>, field: &str| -> Result<Vec<usize>, SpecError> {
        list.get_ref()
            .iter()
            .map(|v| {
                states.iter().position(|s| s.get_ref() == v.get_ref()).ok_or_else(|| {
                    spec.error(Some(v.span()), field, format!("`{}` is not a state coordinate", v.get_ref()))
                })
            })
            .collect()
    };
    let ell = index(&f.partition.ell, "partition.ell")?;
    let zero = index(&f.partition.zero, "partition.zero")?;
    let (sizes, partition) = ((ell.len(), zero.len()), crate::plant::Partition { ell, zero });
    if sizes.0 == 0 || sizes.1 == 0 || !partition.is_permutation_of(states.len()) {
        return Err(spec.error(
            Some(f.partition.ell.span()),
            "partition",
            "ell and zero must be non-empty and together list every state coordinate exactly once (a permutation)",
        ));
    }
    Ok(sizes)
}

/// `J` and `R` of each block square of its block's size; the law `polynomial` or `rational`.
fn check_design(spec: Source<'_>, f: &SpecFile, ell: usize, zero: usize) -> Result<(), SpecError> {
    let d = &f.design;
    for (m, field, size) in [
        (&d.j_ell, "design.J_ell", ell),
        (&d.r_ell, "design.R_ell", ell),
        (&d.j_zero, "design.J_zero", zero),
        (&d.r_zero, "design.R_zero", zero),
    ] {
        let rows = m.get_ref();
        if rows.len() != size || rows.iter().any(|r| r.len() != size) {
            return Err(spec.error(
                Some(m.span()),
                field,
                format!("must be {size} × {size}, like the partition it acts on"),
            ));
        }
    }
    if let Some(law) = &d.law
        && law.get_ref() != "polynomial"
        && law.get_ref() != "rational"
    {
        return Err(spec.error(Some(law.span()), "design.law", "must be \"polynomial\" or \"rational\""));
    }
    Ok(())
}

/// The claims: one entry per input (energy shaping, pumping–damping) and per
/// zero-block coordinate (zero dynamics).
fn check_claims(spec: Source<'_>, f: &SpecFile, m: usize, zero: usize) -> Result<(), SpecError> {
    let c = &f.claims;
    for (list, field, size) in [
        (&c.energy_shaping, "claims.energy_shaping", m),
        (&c.pumping_damping, "claims.pumping_damping", m),
        (&c.zero_dynamics, "claims.zero_dynamics", zero),
    ] {
        if let Some(list) = list
            && list.get_ref().len() != size
        {
            return Err(spec.error(Some(list.span()), field, format!("needs {size} entries")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "toy"
state = ["a", "b", "c"]
[[parameter]]
name = "gamma"
sign = "> 0"
[plant]
S = [["1", "0"], ["0", "1"], ["b", "0"]]
[partition]
ell = ["a", "b"]
zero = ["c"]
[design]
H_ell = "(a^2 + b^2)/2"
H_zero = "c^2/2"
target = "0"
J_ell = [["0", "-c"], ["c", "0"]]
R_ell = [["0", "0"], ["0", "gamma*Hs"]]
J_zero = [["0"]]
R_zero = [["b^2"]]
"#;

    fn err(text: &str) -> String {
        parse(Path::new("t.toml"), text.to_string()).unwrap_err().to_string()
    }

    #[test]
    fn a_good_spec_passes_the_textual_checks() {
        let spec = parse(Path::new("t.toml"), GOOD.to_string()).unwrap();
        assert_eq!(spec.name(), "toy");
    }

    #[test]
    fn textual_errors_point_at_the_field() {
        let e = err(&GOOD.replace("zero = [\"c\"]", "zero = [\"b\"]"));
        assert!(e.starts_with("t.toml:10:7: partition: "), "{e}");
        let e = err(&GOOD.replace("[\"b\", \"0\"]]", "[\"b\"]]"));
        assert!(e.contains("plant.S") && e.contains("3 × m"), "{e}");
        let e = err(&GOOD.replace("R_zero = [[\"b^2\"]]", "R_zero = [[\"b^2\", \"0\"]]"));
        assert!(e.contains("design.R_zero") && e.contains("1 × 1"), "{e}");
        let e = err(&GOOD.replace("\"> 0\"", "\"< 0\""));
        assert!(e.contains("parameter.sign"), "{e}");
        let e = err(&GOOD.replace("state = [\"a\", \"b\", \"c\"]", "state = [\"a\", \"b\", \"fn\"]"));
        assert!(e.contains("`fn` is not usable"), "{e}");
        // Names the C output uses for itself, and C keywords, are refused too.
        for name in ["u", "xdot", "int", "double"] {
            let e = err(&GOOD.replace("state = [\"a\", \"b\", \"c\"]", &format!("state = [\"a\", \"b\", \"{name}\"]")));
            assert!(e.contains(&format!("`{name}` is not usable")), "{e}");
        }
        let e = err(&GOOD.replace("zero = [\"c\"]", "zero = [\"q\"]"));
        assert!(e.contains("`q` is not a state coordinate"), "{e}");
        let e = err(&format!("{GOOD}\nbogus = 1\n"));
        assert!(e.contains("unknown field `bogus`"), "{e}");
        assert_eq!(e.lines().count(), 1);
    }

    /// [`GOOD`] with its third state coordinate `c` renamed.
    fn third_state(name: &str) -> String {
        GOOD.replace("\"c\"", &format!("\"{name}\""))
            .replace("\"-c\"", &format!("\"-{name}\""))
            .replace("\"c^2/2\"", &format!("\"{name}^2/2\""))
    }

    /// Names that break the emitted Rust (`let [None, b, c] = *x;`), the
    /// emitted C (`linux` is a macro in GNU mode) or collide with the C
    /// prefix, refused as a state and as a parameter.
    #[test]
    fn names_that_break_the_emitted_code_are_refused() {
        let names = "None Some Ok Err Self f32 f64 bool char str i8 i16 i32 i64 i128 isize u8 u16 u32 u64 u128 usize \
                     control closed_loop lyapunov true false nullptr static_assert thread_local alignas alignof typeof \
                     typeof_unqual constexpr asm linux unix i386 epd_x EPD_ORDER3_H Epd_y";
        for name in names.split_whitespace() {
            let e = err(&third_state(name));
            assert!(e.starts_with("t.toml:3:") && e.contains(&format!("state: `{name}` is not usable")), "{e}");
            let e = err(&GOOD.replace("name = \"gamma\"", &format!("name = \"{name}\"")));
            assert!(e.contains(&format!("parameter.name: `{name}` is not usable")), "{e}");
        }
        // Near misses stay usable.
        assert!(parse(Path::new("t.toml"), third_state("c")).is_ok(), "the renaming keeps GOOD good");
        for name in ["none", "none_2", "linux2", "epd", "x_epd_", "controls", "f65"] {
            assert!(parse(Path::new("t.toml"), third_state(name)).is_ok(), "{name}");
        }
    }
}
