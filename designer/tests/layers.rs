//! The crate's modules form layers that only point down: no import cycle
//! between the top-level modules of `designer/src`, errors at the bottom, and
//! the independent cross-check blind to the prover.
//!
//! The graph is read from the source text: every `crate::module` path (also
//! inside `use crate::{a, b::c}` groups) outside comments and outside the
//! unit-test module at the end of a file is an edge from the file's top-level
//! module to `module`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Graph = BTreeMap<String, BTreeSet<String>>;

/// Every `.rs` file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The text without `//` comments and without the `#[cfg(test)] mod tests`
/// block (always last in a file here).
fn code(text: &str) -> String {
    let text = match text.find("#[cfg(test)]\nmod tests") {
        Some(at) => &text[..at],
        None => text,
    };
    text.lines().map(|line| line.split_once("//").map_or(line, |(code, _)| code)).collect::<Vec<_>>().join("\n")
}

/// The first identifier of each `crate::…` path in `code`.
fn referenced_modules(code: &str) -> BTreeSet<String> {
    let ident = |s: &str| s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>();
    let mut out = BTreeSet::new();
    for (at, _) in code.match_indices("crate::") {
        let rest = &code[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let group = &group[..group.find('}').unwrap_or(group.len())];
            out.extend(group.split(',').map(|item| ident(item.trim())).filter(|m| !m.is_empty()));
        } else {
            out.insert(ident(rest));
        }
    }
    // Items re-exported at the root (`crate::Error`) are not modules.
    out.retain(|m| m.chars().next().is_some_and(|c| c.is_lowercase()));
    out
}

/// The module graph of `designer/src`.
fn graph() -> Graph {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&src, &mut files);
    let mut graph = Graph::new();
    for file in files {
        let relative = file.strip_prefix(&src).unwrap();
        let top = relative.components().next().unwrap().as_os_str().to_string_lossy();
        let top = top.trim_end_matches(".rs").to_string();
        if top == "lib" || top == "main" {
            continue;
        }
        let text = std::fs::read_to_string(&file).unwrap();
        let mut refs = referenced_modules(&code(&text));
        refs.remove(&top);
        graph.entry(top).or_default().extend(refs);
    }
    graph
}

/// A cycle through `start`, if there is one (depth-first search).
fn cycle(graph: &Graph) -> Option<Vec<String>> {
    fn visit(graph: &Graph, node: &str, path: &mut Vec<String>, done: &mut BTreeSet<String>) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|p| p == node) {
            let mut cycle = path[at..].to_vec();
            cycle.push(node.to_string());
            return Some(cycle);
        }
        if done.contains(node) {
            return None;
        }
        path.push(node.to_string());
        for next in graph.get(node).into_iter().flatten() {
            if let Some(c) = visit(graph, next, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph.keys().find_map(|node| visit(graph, node, &mut Vec::new(), &mut done))
}

#[test]
fn the_module_graph_has_no_cycle() {
    let graph = graph();
    assert!(graph.len() > 10, "the scan found the modules: {graph:?}");
    if let Some(cycle) = cycle(&graph) {
        panic!("import cycle: {}\nthe graph: {graph:#?}", cycle.join(" → "));
    }
}

#[test]
fn errors_are_at_the_bottom() {
    let graph = graph();
    let error = &graph["error"];
    assert!(error.is_empty(), "`error` imports {error:?}: errors are the bottom layer");
}

#[test]
fn the_notation_sits_below_certificate_and_codegen() {
    let graph = graph();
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
    let graph = graph();
    let crosscheck = &graph["crosscheck"];
    for forbidden in ["algebra", "design", "control_law", "plant", "engine"] {
        assert!(!crosscheck.contains(forbidden), "crosscheck imports `{forbidden}`");
    }
}

#[test]
fn the_scan_sees_edges_and_cycles() {
    // The scanner itself: a `use crate::{a, b::c}` group and a plain path are
    // edges; a comment is not; a two-module loop is a cycle.
    let refs =
        referenced_modules(&code("use crate::{alpha, beta::Gamma};\n// crate::delta\nlet x = crate::epsilon::f();"));
    assert_eq!(refs, ["alpha", "beta", "epsilon"].iter().map(|s| s.to_string()).collect());
    let mut g = Graph::new();
    g.entry("a".into()).or_default().insert("b".into());
    g.entry("b".into()).or_default().insert("a".into());
    assert!(cycle(&g).is_some());
    g.get_mut("b").unwrap().clear();
    assert!(cycle(&g).is_none());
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
