//! Every crate's modules form layers that only point down: no import cycle
//! in `designer`, `designer-sim`, `designer-sos` or `designer-common`, one
//! level of submodules deep (`sweep::classify` and `sweep::certify` are
//! nodes, `a::b::c` counts as `a::b`); in `designer` errors at the bottom
//! and the independent cross-check blind to the prover.
//!
//! The graph is read from the source text ([`graph`]): every path to a
//! module of the crate (`crate::…`, `super::…`, a child's name, inside `use`
//! groups too) outside comments and the unit-test module at the end of a
//! file is an edge, with re-exports followed to where a name comes from.

#[path = "layers/graph.rs"]
mod graph;

use std::collections::BTreeSet;
use std::path::Path;

use graph::{Crate, Graph, cycles, top_level};

/// The module graph of the crate whose sources are `dir` (relative to `designer/`).
fn crate_graph(dir: &str) -> Graph {
    Crate::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join(dir)).graph()
}

/// The graph of `designer`'s top-level modules.
fn designer() -> Graph {
    top_level(&crate_graph("src"))
}

#[test]
fn no_crate_has_an_import_cycle() {
    // (crate, sources, at least this many modules, at least this many edges)
    let crates = [
        ("designer", "src", 80, 200),
        ("designer-sim", "sim/src", 30, 100),
        ("designer-sos", "sos/src", 7, 10),
        ("designer-common", "common/src", 3, 0),
        ("designer-check", "check/src", 6, 8),
    ];
    for (name, dir, modules, edges) in crates {
        let graph = crate_graph(dir);
        let found = graph.values().map(BTreeSet::len).sum::<usize>();
        assert!(graph.len() >= modules && found >= edges, "{name}: the scan found the modules and edges: {graph:#?}");
        let circles: Vec<String> = cycles(&graph).iter().map(ToString::to_string).collect();
        assert!(circles.is_empty(), "{name}: import cycle(s):\n  {}\nthe graph: {graph:#?}", circles.join("\n  "));
    }
}

#[test]
fn errors_are_at_the_bottom() {
    let graph = designer();
    let error = &graph["error"];
    assert!(error.is_empty(), "`error` imports {error:?}: errors are the bottom layer");
    // designer-sim's errors name a law and format numbers, from leaves only.
    let sim = crate_graph("sim/src");
    for below in &sim["error"] {
        assert!(sim[below].is_empty(), "designer-sim's `error` imports `{below}`, which imports {:?}", sim[below]);
    }
}

#[test]
fn the_notation_sits_below_certificate_and_codegen() {
    let graph = designer();
    for lower in ["notation", "algebra", "formula"] {
        for upper in ["certificate", "codegen", "pipeline", "crosscheck", "report", "config", "cli"] {
            assert!(!graph[lower].contains(upper), "`{lower}` imports `{upper}`, a layer above it");
        }
    }
    assert!(!graph["codegen"].contains("certificate"), "the code generator takes preformatted certificate lines");
}

#[test]
fn the_cross_check_shares_no_arithmetic_with_the_prover() {
    // It may read the certificate's verdict types and the emitted program, but
    // never the Symbolica-based algebra, design, law or certificate checks.
    let graph = designer();
    let crosscheck = &graph["crosscheck"];
    for forbidden in ["algebra", "design", "control_law", "plant", "symbolic_thread"] {
        assert!(!crosscheck.contains(forbidden), "crosscheck imports `{forbidden}`");
    }
}

/// Each package of `Cargo.lock` with the packages it depends on (every
/// version of a name merged, dev-dependencies included: more than `cargo
/// tree` shows, never less).
fn locked_dependencies() -> Graph {
    let lock = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("Cargo.lock")).unwrap();
    let mut graph = Graph::new();
    for package in lock.split("[[package]]").skip(1) {
        let name = package.lines().find_map(|l| l.strip_prefix("name = ")).unwrap().trim_matches('"');
        let deps = package.split_once("dependencies = [").map_or("", |(_, rest)| rest.split(']').next().unwrap());
        let names = deps.split(',').map(|d| d.trim().trim_matches('"')).filter(|d| !d.is_empty());
        graph.entry(name.to_string()).or_default().extend(names.map(|d| d.split(' ').next().unwrap().to_string()));
    }
    graph
}

/// The crates below the design step point down too: `designer-common` is a
/// leaf of the workspace, and neither it, `designer-sim` nor `designer-sos`
/// reaches Symbolica (what `cargo tree -p …` would list).
#[test]
fn the_numeric_crates_reach_no_symbolica() {
    let locked = locked_dependencies();
    let reach = |from: &str| -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.to_string()];
        while let Some(p) = stack.pop() {
            stack.extend(locked.get(&p).into_iter().flatten().filter(|d| seen.insert(d.to_string())).cloned());
        }
        seen
    };
    assert!(reach("designer").contains("symbolica"), "the scan of Cargo.lock sees the design step's Symbolica");
    for light in ["designer-common", "designer-sim", "designer-sos", "designer-check"] {
        let below = reach(light);
        assert!(below.len() > 3, "{light} has dependencies: {below:?}");
        for heavy in ["symbolica", "numerica", "graphica", "designer"] {
            assert!(!below.contains(heavy), "{light} reaches {heavy}");
        }
    }
    // The checker shares nothing with the prover: not even the SOS crate's arithmetic.
    for prover in ["designer-sos", "designer-common", "designer-sim"] {
        assert!(!reach("designer-check").contains(prover), "designer-check reaches the prover's {prover}");
    }
    let common = &locked["designer-common"];
    for member in ["designer-sim", "designer-sos", "generated", "acceptance"] {
        assert!(!common.contains(member), "designer-common depends on the workspace's {member}: it is the leaf");
    }
}

/// `graph` from `(node, imports)` pairs.
fn graph_of(edges: &[(&str, &[&str])]) -> Graph {
    edges.iter().map(|(n, to)| (n.to_string(), to.iter().map(|t| t.to_string()).collect())).collect()
}

#[test]
fn the_cycle_finder_finds_every_circle_and_only_circles() {
    let g =
        graph_of(&[("a", &["b"]), ("b", &["c"]), ("c", &["a", "d"]), ("d", &[]), ("e", &["a", "f"]), ("f", &["e"])]);
    let found = cycles(&g);
    let shown: Vec<String> = found.iter().map(ToString::to_string).collect();
    assert_eq!(shown, ["a → b → c → a", "e → f → e"]);
    assert_eq!(found[0].members, ["a", "b", "c"].map(String::from).into());
    // A longer circle than its shortest cycle says how many it holds.
    let g = graph_of(&[("a", &["b", "c"]), ("b", &["a"]), ("c", &["a"])]);
    assert_eq!(cycles(&g)[0].to_string(), "a → b → a (a circle of 3: a, b, c)");
    // Arrows one way only: no circle.
    let g = graph_of(&[("a", &["b", "c"]), ("b", &["c"]), ("c", &[])]);
    assert!(cycles(&g).is_empty());
}

/// A crate from `(file, text)` pairs: `a/mod.rs` is the module `a`, `a/b.rs` is `a::b`.
fn synthetic(files: &[(&str, &str)]) -> Graph {
    let module = |file: &str| -> Vec<String> {
        let file = file.trim_end_matches(".rs");
        let mut parts: Vec<String> = file.split('/').map(String::from).collect();
        if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
            parts.pop();
        }
        parts
    };
    Crate::from_texts(files.iter().map(|(f, text)| (module(f), text.to_string()))).graph()
}

#[test]
fn the_scan_follows_paths_groups_and_re_exports() {
    let graph = synthetic(&[
        ("lib.rs", "mod error;\nmod simulate;\nmod cli;\npub use error::Error;\npub use simulate::Setup;"),
        // A group, a comment, a root re-export, and the unit tests at the end.
        (
            "cli.rs",
            "use crate::{simulate::{limits::MAX, Setup}, Error};\n// crate::sweep\n#[cfg(test)]\nmod tests {\n    \
             use crate::sweep::Grid;\n}",
        ),
        ("error.rs", "use crate::simulate::Kind;\npub enum Error { Law(Kind) }"),
        // A re-export the module itself does not use is not an edge; one it uses is.
        (
            "simulate/mod.rs",
            "pub mod kind;\npub mod limits;\npub use kind::Kind;\npub use limits::MAX;\npub use num::Rational;\nfn f() -> usize { \
             MAX }",
        ),
        ("simulate/kind.rs", "pub enum Kind { Epd }"),
        // A name the parent brings in from another crate is that crate's.
        (
            "simulate/limits.rs",
            "pub const MAX: usize = 1;\nfn g() { super::super::error::ok(); super::Rational::new(); }",
        ),
        ("simulate/limits/deep.rs", "fn h() { crate::cli::run(); }"),
        ("sweep/mod.rs", "pub mod grid;\nfn r() { grid::Grid::new(); }"),
        ("sweep/grid.rs", "pub struct Grid;\nuse super::super::simulate::Setup;"),
    ]);
    let expected = graph_of(&[
        ("cli", &["error", "simulate", "simulate::limits"]),
        ("error", &["simulate::kind"]),
        ("simulate", &["simulate::limits"]),
        ("simulate::kind", &[]),
        ("simulate::limits", &["cli", "error"]),
        ("sweep", &["sweep::grid"]),
        ("sweep::grid", &["simulate"]),
    ]);
    assert_eq!(graph, expected);
    // The deep module counts as its parent, which closes a circle through `cli`
    // (and `simulate`, which uses `limits`, and which `cli` uses).
    let shown: Vec<String> = cycles(&graph).iter().map(ToString::to_string).collect();
    assert_eq!(shown, ["cli → simulate::limits → cli (a circle of 3: cli, simulate, simulate::limits)"]);
}

/// The public surface is deliberate: `lib.rs` declares every module private
/// except `report` (the certificate for a reader and a program) and the
/// hidden `internal` (what the workspace's own tests reach into); the rest is
/// a `pub use` list.
#[test]
fn the_modules_are_private_behind_a_pub_use_list() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src").join("lib.rs")).unwrap();
    let public: Vec<&str> = lib
        .lines()
        .filter_map(|l| l.strip_prefix("pub mod "))
        .map(|rest| rest.trim_end_matches([';', ' ', '{']))
        .collect();
    assert_eq!(public, ["report", "internal"], "public modules of designer");
    let private = lib.lines().filter(|l| l.starts_with("mod ")).count();
    assert!(private >= 15, "the modules are declared privately ({private})");
    assert!(lib.contains("#![warn(missing_docs)]"));
    let hidden = lib.find("#[doc(hidden)]\npub mod internal").is_some();
    assert!(hidden, "internal is hidden from the docs");
}
