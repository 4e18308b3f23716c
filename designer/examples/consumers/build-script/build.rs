// Designs, certifies and emits the order-6 controller into `OUT_DIR` at build time.

use std::path::PathBuf;

fn main() {
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    match designer::Config::new(6).emit_to(out.join("order6.rs")) {
        Ok(certified) => {
            let c = &certified.certificate;
            let held = c.conditions.iter().filter(|k| k.verdict == designer::Verdict::Holds).count();
            println!("cargo::rustc-env=ORDER6_CERTIFICATE={held} of {} conditions hold", c.conditions.len());
        }
        Err(e) => {
            eprintln!("designer: {e}");
            std::process::exit(1);
        }
    }
    println!("cargo::rerun-if-changed=build.rs");
}
