//! Every emitted file compiles: the Rust (`#![no_std]`, as an `include!`d
//! module) with `rustc`, the C with the system C compiler in strict C99 and in
//! GNU mode (where `linux` and `unix` are predefined macros) — for every
//! shipped spec that certifies, for spec parameters in `J`, `R_0` and `H`,
//! and for a corpus of random certifying specs with random
//! names and parameters.

use std::path::Path;
use std::process::Command;

use acceptance::specgen;
use designer::Config;
use rand::SeedableRng;

/// Emits `spec` (a file) as Rust and C into `dir` and compiles both; panics
/// with the compiler's message if either does not compile.
fn emit_and_compile(spec: &Path, dir: &Path) {
    let name = designer::Config::from_spec(spec).module_name().expect("module name");
    let rust = dir.join(format!("{name}.rs"));
    Config::from_spec(spec).emit_to(&rust).unwrap_or_else(|e| panic!("{}: {e}", spec.display()));
    let c_dir = dir.join("c");
    std::fs::create_dir_all(&c_dir).expect("c dir");
    Config::from_spec(spec).emit_c_to(&c_dir).unwrap_or_else(|e| panic!("{}: {e}", spec.display()));

    let lib = dir.join(format!("{name}_lib.rs"));
    std::fs::write(&lib, format!("#![no_std]\n#![deny(warnings)]\ninclude!(\"{name}.rs\");\n")).expect("write lib");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc)
        .args(["--edition", "2024", "--crate-type", "lib", "--emit", "metadata", "--crate-name"])
        .arg(format!("{name}_check"))
        .arg("--out-dir")
        .arg(dir)
        .arg(&lib)
        .output()
        .expect("run rustc");
    assert!(
        out.status.success(),
        "{}: the emitted Rust does not compile:\n{}",
        spec.display(),
        String::from_utf8_lossy(&out.stderr)
    );

    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    for std in ["c99", "gnu99"] {
        for stem in [format!("epd_{name}"), format!("epd_{name}f")] {
            let out = Command::new(&cc)
                .args([&format!("-std={std}"), "-pedantic", "-Wall", "-Wextra", "-Werror", "-c", "-o"])
                .arg(dir.join(format!("{stem}.{std}.o")))
                .arg(c_dir.join(format!("{stem}.c")))
                .output()
                .expect("run the C compiler");
            assert!(
                out.status.success(),
                "{}: the emitted C ({stem}.c, -std={std}) does not compile:\n{}",
                spec.display(),
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    // The header from C++ (its `extern "C"` guards invite it).
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    for stem in [format!("epd_{name}"), format!("epd_{name}f")] {
        let out = Command::new(&cxx)
            .args(["-x", "c++", "-std=c++17", "-pedantic", "-Wall", "-Wextra", "-Werror", "-fsyntax-only"])
            .arg(c_dir.join(format!("{stem}.h")))
            .output()
            .expect("run the C++ compiler");
        assert!(
            out.status.success(),
            "{}: the emitted header {stem}.h does not compile as C++:\n{}",
            spec.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn every_shipped_spec_compiles() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut compiled = 0;
    // The hand-written specs and the complete specs synthesis wrote.
    for specs in ["designer/specs", "designer/specs/synth/found"] {
        for entry in std::fs::read_dir(acceptance::workspace().join(specs)).expect("specs") {
            let path = entry.expect("entry").path();
            if path.is_dir() || path.file_name().is_some_and(|n| n.to_string_lossy().contains("wrong")) {
                continue;
            }
            emit_and_compile(&path, dir.path());
            compiled += 1;
        }
    }
    assert!(compiled >= 14, "only {compiled} specs");
}

/// A parameter `k` in `J_ℓ` and `R_0` of the Brockett design reaches
/// `energy_shaping`, `partial_energy` and `total_energy`, which must then take
/// `Params` (else the Rust fails with E0425 and the C with "'k' undeclared").
#[test]
fn parameters_reach_every_function_that_reads_them() {
    let text = r#"
name = "brockett_k"
state = ["z1", "z2", "z3"]
[[parameter]]
name = "gamma"
sign = "> 0"
[[parameter]]
name = "beta"
sign = ">= 0"
[[parameter]]
name = "k"
sign = "> 0"
[plant]
S = [["1", "0"], ["0", "1"], ["-z2", "z1"]]
[partition]
ell = ["z1", "z2"]
zero = ["z3"]
[design]
H_ell = "(z1^2 + z2^2)/2"
H_zero = "z3^2/2"
target = "beta"
J_ell = [["0", "k*z3"], ["-k*z3", "0"]]
R_ell = [["gamma*Hs", "0"], ["0", "gamma*Hs"]]
J_zero = [["0"]]
R_zero = [["k*(z1^2 + z2^2)"]]
"#;
    let dir = tempfile::tempdir().expect("tempdir");
    let spec = dir.path().join("brockett_k.toml");
    std::fs::write(&spec, text).expect("write");
    emit_and_compile(&spec, dir.path());
    let rust = std::fs::read_to_string(dir.path().join("brockett_k.rs")).expect("emitted");
    assert!(rust.contains("pub fn energy_shaping(x: &[f64; ORDER], p: &Params)"), "{rust}");
}

/// Text of every Unicode class a comment can carry, in every text field
/// (`title`, `source`, a parameter's `doc`), with the comment delimiters and
/// escapes of Rust, C and the templates: the files compile (the classes the
/// designer refuses are `designer/tests/all/specs.rs`).
#[test]
fn text_of_every_printable_class_reaches_the_comments_intact() {
    // Lu Ll Lt Lm Lo Mn Mc Me Nd Nl No Pc Pd Ps Pe Pi Pf Po Sm Sc Sk So Zs Co Cn,
    // then what a comment or a template could read as syntax.
    let text = "A a \\u01c5 \\u02b0 漢 e\\u0301 \\u0903 \\u20dd \\u0663 Ⅻ ½ ‿ — ( ) « » ¡ ∑ € ^ 😀 \\u00a0 \\u3000 \\ue000 \\u0378 \
                */ /* // \\\\ ??/ ??= \\\" ' ` {{ x }} {% if %} {# #} #[ ] </a> &amp; %s $x";
    let spec = format!(
        r#"
name = "texts"
title = "{text}"
source = "{text}"
state = ["z1", "z2", "z3"]
[[parameter]]
name = "gamma"
sign = "> 0"
doc = "{text}"
[[parameter]]
name = "beta"
sign = ">= 0"
doc = "{text}"
[plant]
S = [["1", "0"], ["0", "1"], ["-z2", "z1"]]
[partition]
ell = ["z1", "z2"]
zero = ["z3"]
[design]
H_ell = "(z1^2 + z2^2)/2"
H_zero = "z3^2/2"
target = "beta"
J_ell = [["0", "z3"], ["-z3", "0"]]
R_ell = [["gamma*Hs", "0"], ["0", "gamma*Hs"]]
J_zero = [["0"]]
R_zero = [["z1^2 + z2^2"]]
"#
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("texts.toml");
    std::fs::write(&path, spec).expect("write");
    emit_and_compile(&path, dir.path());
    let rust = std::fs::read_to_string(dir.path().join("texts.rs")).expect("emitted");
    assert!(rust.contains("漢") && rust.contains("😀"), "the text reaches the Rust");
}

/// A corpus of random certifying specs: random state and parameter names
/// (some close to reserved words), random positive weights with parameter
/// powers up to 40.
#[test]
fn random_certifying_specs_compile() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(0x0c0d_e000);
    let dir = tempfile::tempdir().expect("tempdir");
    for k in 0..12 {
        let g = specgen::valid(&mut rng, 40);
        let case = dir.path().join(format!("case{k}"));
        std::fs::create_dir_all(&case).expect("case dir");
        let spec = case.join("spec.toml");
        std::fs::write(&spec, &g.text).expect("write");
        emit_and_compile(&spec, &case);
    }
}
