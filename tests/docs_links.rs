//! Every reference in the documentation leads somewhere in this repository:
//!
//! - every relative Markdown link and image in every `.md` file (the README,
//!   the book in `docs/`, the consumers' README) names a file or directory
//!   that exists, inside the repository, and its `#anchor`, when the target is
//!   Markdown, is one of the target's headings or explicit `id`s;
//! - every repository path cited in a code span — in those Markdown files and
//!   in the comments of every Rust source (`designer/src/…`,
//!   `generated/…`, `docs/paper.md#slip-4`, `templates/…`) — exists, with its
//!   anchor.
//!
//! It only reads files: no Symbolica, no designer.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

/// The first path components that make a code span a repository path.
const ROOTS: [&str; 6] = ["designer", "generated", "tests", "templates", "docs", ".ci"];

/// What a Markdown text refers to, and what it offers as anchors.
#[derive(Debug, Default, PartialEq)]
struct Markdown {
    /// The destinations of its links and images.
    links: Vec<String>,
    /// The text of its inline code spans.
    code: Vec<String>,
    /// Its anchors: the slug of every heading, every HTML `id`/`name`.
    anchors: BTreeSet<String>,
}

/// GitHub's anchor of a heading: lower case, every character but letters,
/// digits, `-`, `_` and spaces dropped, spaces turned into `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The values of `id="…"` and `name="…"` attributes in an HTML fragment.
fn html_ids(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attribute in ["id=\"", "name=\""] {
        for (at, _) in html.match_indices(attribute) {
            let preceded_by_space = at == 0 || html[..at].ends_with(char::is_whitespace);
            let rest = &html[at + attribute.len()..];
            if let (true, Some(end)) = (preceded_by_space, rest.find('"')) {
                out.push(rest[..end].to_string());
            }
        }
    }
    out
}

/// Reads a Markdown text as CommonMark with GitHub's tables.
fn markdown(text: &str) -> Markdown {
    let mut md = Markdown::default();
    let mut heading: Option<String> = None;
    let mut seen: Vec<String> = Vec::new();
    for event in Parser::new_ext(text, Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH) {
        match event {
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                md.links.push(dest_url.to_string());
            }
            Event::Start(Tag::Heading { .. }) => heading = Some(String::new()),
            Event::End(TagEnd::Heading(_)) => {
                let base = slug(&heading.take().unwrap_or_default());
                let count = seen.iter().filter(|s| **s == base).count();
                md.anchors.insert(if count == 0 { base.clone() } else { format!("{base}-{count}") });
                seen.push(base);
            }
            Event::Text(t) => {
                if let Some(h) = heading.as_mut() {
                    h.push_str(&t);
                }
            }
            Event::Code(c) => {
                if let Some(h) = heading.as_mut() {
                    h.push_str(&c);
                }
                md.code.push(c.to_string());
            }
            Event::Html(h) | Event::InlineHtml(h) => md.anchors.extend(html_ids(&h)),
            _ => {}
        }
    }
    md
}

/// The comment of one line of Rust: what follows the first `//` (also `///`,
/// `//!`) outside a string literal.
fn comment_of(line: &str) -> Option<&str> {
    let bytes = line.as_bytes();
    let mut in_string = false;
    let mut i = 0;
    while i + 1 < bytes.len() {
        match bytes[i] {
            b'\\' if in_string => i += 1,
            b'"' => in_string = !in_string,
            b'/' if !in_string && bytes[i + 1] == b'/' => return Some(&line[i + 2..]),
            _ => {}
        }
        i += 1;
    }
    None
}

/// The code spans (text between backticks) in the comments of a Rust source.
fn comment_code_spans(source: &str) -> Vec<String> {
    source
        .lines()
        .filter_map(comment_of)
        .flat_map(|comment| comment.split('`').skip(1).step_by(2).map(str::to_string).collect::<Vec<_>>())
        .collect()
}

/// Whether a path component is a placeholder such as `orderN.rs`,
/// `epd_orderNf.h` or `chained-N.toml`: a capital `N` right after a lower-case
/// letter, `-` or `_`, and not before another capital.
fn is_placeholder(component: &str) -> bool {
    let chars: Vec<char> = component.chars().collect();
    chars.iter().enumerate().any(|(i, &c)| {
        c == 'N'
            && i > 0
            && (chars[i - 1].is_lowercase() || matches!(chars[i - 1], '-' | '_'))
            && !chars.get(i + 1).is_some_and(|n| n.is_uppercase())
    })
}

/// The repository paths a code span cites, with `{a,b}` expanded, or `None`
/// when it is not a path of this repository: a first component outside
/// [`ROOTS`], spaces, placeholders (`<name>`, `…`, `*`, the `N` of
/// `orderN.rs`), or an output under a `target` directory.
fn cited_paths(span: &str) -> Option<Vec<String>> {
    let span = span.trim();
    let first = span.split('/').next()?;
    if !ROOTS.contains(&first) || !span.contains('/') {
        return None;
    }
    let placeholder = |c: char| c.is_whitespace() || "<>…*$()[]=:;'\"".contains(c);
    if span.chars().any(placeholder) || span.split('/').any(|part| part == "target") {
        return None;
    }
    let path_part = span.split('#').next().unwrap_or(span);
    if path_part.split('/').any(is_placeholder) {
        return None;
    }
    Some(expand_braces(span))
}

/// `a/{b,c}.rs` → `a/b.rs`, `a/c.rs` (each group in turn).
fn expand_braces(text: &str) -> Vec<String> {
    let (Some(open), Some(close)) = (text.find('{'), text.find('}')) else {
        return vec![text.to_string()];
    };
    if close < open {
        return vec![text.to_string()];
    }
    text[open + 1..close]
        .split(',')
        .flat_map(|choice| expand_braces(&format!("{}{choice}{}", &text[..open], &text[close + 1..])))
        .collect()
}

/// `path` without `.` and `..` components (lexically, without touching the
/// file system), or `None` if it climbs above its start.
fn normalise(path: &Path) -> Option<PathBuf> {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            Component::CurDir => {}
            Component::ParentDir => {
                if !out.pop() {
                    return None;
                }
            }
            other => out.push(other),
        }
    }
    Some(out)
}

/// The anchors of a Markdown file (empty if it cannot be read).
fn anchors_of(file: &Path) -> BTreeSet<String> {
    std::fs::read_to_string(file).map(|t| markdown(&t).anchors).unwrap_or_default()
}

/// Whether `target` (relative to the repository `root`, with an optional
/// `#anchor`) exists; `None` when it does, else what is wrong.
fn check_target(root: &Path, relative: &Path, anchor: Option<&str>) -> Option<String> {
    let Some(normal) = normalise(relative) else {
        return Some("points outside the repository".to_string());
    };
    let full = root.join(&normal);
    if !full.exists() {
        return Some("does not exist".to_string());
    }
    match anchor {
        Some(a) if !a.is_empty() && normal.extension().is_some_and(|e| e == "md") => {
            (!anchors_of(&full).contains(a)).then(|| format!("has no anchor #{a} in {}", normal.display()))
        }
        _ => None,
    }
}

/// The crate directory of a file: its nearest ancestor below `root` that has
/// a `Cargo.toml`, relative to `root`.
fn crate_dir(root: &Path, file: &Path) -> PathBuf {
    let mut dir = file.parent().unwrap_or(Path::new("")).to_path_buf();
    while !dir.as_os_str().is_empty() {
        if root.join(&dir).join("Cargo.toml").is_file() {
            return dir;
        }
        dir.pop();
    }
    PathBuf::new()
}

/// The problems with a cited repository path in `file` (relative to `root`):
/// it must exist relative to the repository root, or to the crate of the
/// citing file (a `tests/…` path cited in `designer/sim/src` may be one in
/// `designer/sim/tests`).
fn check_cited(root: &Path, file: &Path, cited: &str) -> Option<String> {
    let (path, anchor) = match cited.split_once('#') {
        Some((p, a)) => (p, Some(a)),
        None => (cited, None),
    };
    // a citation that resolves from the workspace root is fine
    let from_root = check_target(root, Path::new(path), anchor)?;
    let from_crate = check_target(root, &crate_dir(root, file).join(path), anchor);
    from_crate.map(|_| format!("{}: `{cited}` {from_root}", file.display()))
}

/// The problems with a Markdown link `destination` in `file`.
fn check_link(root: &Path, file: &Path, destination: &str) -> Option<String> {
    if destination.contains("://") || destination.starts_with("mailto:") {
        return None;
    }
    let (path, anchor) = match destination.split_once('#') {
        Some((p, a)) => (p, Some(a)),
        None => (destination, None),
    };
    let target = if path.is_empty() { file.to_path_buf() } else { file.parent().unwrap_or(Path::new("")).join(path) };
    check_target(root, &target, anchor).map(|why| format!("{}: link ({destination}) {why}", file.display()))
}

/// Every problem in one file, `relative` to the repository `root`.
fn problems_in(root: &Path, relative: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(root.join(relative)) else {
        return vec![format!("{}: not readable as UTF-8", relative.display())];
    };
    let (links, spans) = match relative.extension().and_then(|e| e.to_str()) {
        Some("md") => {
            let md = markdown(&text);
            (md.links, md.code)
        }
        Some("rs") => (Vec::new(), comment_code_spans(&text)),
        _ => return Vec::new(),
    };
    let mut out: Vec<String> = links.iter().filter_map(|l| check_link(root, relative, l)).collect();
    for span in spans {
        for cited in cited_paths(&span).unwrap_or_default() {
            out.extend(check_cited(root, relative, &cited));
        }
    }
    out
}

/// Every `.md` and `.rs` file under `dir` (relative to `root`), skipping
/// build output (`target`) and version control.
fn documents(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(root.join(dir)) else { return };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let relative = dir.join(&name);
        let Ok(kind) = entry.file_type() else { continue };
        if kind.is_dir() {
            if name != "target" && name != ".git" {
                documents(root, &relative, out);
            }
        } else if relative.extension().is_some_and(|e| e == "md" || e == "rs") {
            out.push(relative);
        }
    }
}

/// The repository root.
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf()
}

#[test]
fn every_link_anchor_and_cited_path_in_the_docs_exists() {
    let root = workspace();
    let mut files = Vec::new();
    documents(&root, Path::new(""), &mut files);
    files.sort();
    let markdown_files = files.iter().filter(|f| f.extension().is_some_and(|e| e == "md")).count();
    assert!(files.contains(&PathBuf::from("README.md")) && files.contains(&PathBuf::from("docs/SUMMARY.md")));
    assert!(markdown_files >= 10 && files.len() > 100, "the walk found the documents: {files:?}");
    let problems: Vec<String> = files.iter().flat_map(|f| problems_in(&root, f)).collect();
    assert!(problems.is_empty(), "{} broken references:\n{}", problems.len(), problems.join("\n"));
}

#[test]
fn every_chapter_of_the_summary_is_a_file_and_the_readme_links_the_book() {
    let root = workspace();
    let summary = markdown(&std::fs::read_to_string(root.join("docs/SUMMARY.md")).unwrap());
    assert!(summary.links.len() >= 10, "chapters: {:?}", summary.links);
    for chapter in &summary.links {
        assert!(root.join("docs").join(chapter).is_file(), "docs/SUMMARY.md lists {chapter}, which is not a file");
    }
    let readme = markdown(&std::fs::read_to_string(root.join("README.md")).unwrap());
    assert!(readme.links.iter().any(|l| l == "docs/SUMMARY.md"), "the README links the book");
}

#[test]
fn the_reader_finds_links_code_spans_headings_and_ids() {
    let md = markdown(
        "# The Paper, restated\n\n## 3. Design in `build.rs`\n\n## Notes\n\n## Notes\n\n\
         <a id=\"eq-u\"></a>\nSee [the law](paper.md#eq-u), ![a figure](../fig.png) and `designer/src/lib.rs`.\n\n\
         ```sh\ncargo run -- `not a span`\n```\n",
    );
    assert_eq!(md.links, ["paper.md#eq-u", "../fig.png"]);
    assert_eq!(md.code, ["build.rs", "designer/src/lib.rs"]);
    let anchors: Vec<&str> = md.anchors.iter().map(String::as_str).collect();
    assert_eq!(anchors, ["3-design-in-buildrs", "eq-u", "notes", "notes-1", "the-paper-restated"]);
}

#[test]
fn only_repository_paths_are_cited_paths() {
    assert_eq!(cited_paths("designer/src/lib.rs"), Some(vec!["designer/src/lib.rs".to_string()]));
    assert_eq!(
        cited_paths("designer/src/codegen/robot/{rust,c}.rs"),
        Some(vec!["designer/src/codegen/robot/rust.rs".to_string(), "designer/src/codegen/robot/c.rs".to_string()])
    );
    assert_eq!(cited_paths("docs/paper.md#slip-4"), Some(vec!["docs/paper.md#slip-4".to_string()]));
    for not_a_path in [
        "src/main.rs",
        "designer::Config",
        "cargo run -p designer",
        "generated/src/orderN.rs",
        "generated/c/epd_orderNf.h",
        "designer/specs/synth/chained-N.toml",
        "designer/fuzz/corpus/<target>/",
        "generated/bench/target/criterion/controllers.md",
        "DIR/report.md",
    ] {
        assert_eq!(cited_paths(not_a_path), None, "{not_a_path}");
    }
    assert_eq!(cited_paths("docs/CONTRIBUTING.md"), Some(vec!["docs/CONTRIBUTING.md".to_string()]));
    assert_eq!(
        comment_code_spans(
            "let x = 1; // see `docs/a.md`\n//! and `tests/b.rs`, `x`\nlet s = \"// `no`\"; let t = \"\\\"\"; // `yes`\n"
        ),
        ["docs/a.md", "tests/b.rs", "x", "yes"]
    );
}

#[test]
fn a_broken_link_anchor_or_path_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    std::fs::create_dir_all(root.join("docs")).unwrap();
    std::fs::create_dir_all(root.join("designer/src")).unwrap();
    std::fs::write(root.join("docs/b.md"), "# B\n\n## There\n\n<a id=\"eq-q\"></a>\n").unwrap();
    std::fs::write(
        root.join("docs/a.md"),
        "[fine](b.md#there), [fine too](b.md#eq-q), [self](#a), [web](https://example.org/x.md)\n\n\
         # A\n\n[missing](missing.md), [wrong anchor](b.md#nowhere), [outside](../../elsewhere.md), \
         `docs/b.md#there`, `docs/gone.md`, `docs/b.md#gone`\n",
    )
    .unwrap();
    std::fs::write(root.join("designer/src/lib.rs"), "//! See `docs/b.md#there` and `designer/src/nothing.rs`.\n")
        .unwrap();
    let mut problems = problems_in(root, Path::new("docs/a.md"));
    problems.extend(problems_in(root, Path::new("designer/src/lib.rs")));
    assert_eq!(
        problems,
        [
            "docs/a.md: link (missing.md) does not exist",
            "docs/a.md: link (b.md#nowhere) has no anchor #nowhere in docs/b.md",
            "docs/a.md: link (../../elsewhere.md) points outside the repository",
            "docs/a.md: `docs/gone.md` does not exist",
            "docs/a.md: `docs/b.md#gone` has no anchor #gone in docs/b.md",
            "designer/src/lib.rs: `designer/src/nothing.rs` does not exist",
        ]
    );
}
