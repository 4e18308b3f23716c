//! `designer-check FILE.json`: checks a certificate and prints one line.
//!
//! Exit 0 and `certificate holds: N statements` (`…, K of them
//! refutations` when K are counterexamples) when every statement and file
//! binding holds; exit 1 and `statement <id>: <reason>` (or
//! `file <path>: <reason>`) for the first that does not; exit 2 and one line
//! on stderr for malformed input or a refused size.

use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    // `args_os`: a path that is not UTF-8 must not panic.
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    let [path] = args.as_slice() else {
        eprintln!("usage: designer-check FILE.json");
        return ExitCode::from(2);
    };
    match designer_check::check_file(Path::new(path)) {
        Ok(report) => {
            match report.refutations {
                0 => println!("certificate holds: {} statements", report.statements),
                k => println!("certificate holds: {} statements, {k} of them refutations", report.statements),
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            // One line, whatever the input's strings contain.
            let line = e.to_string().replace(['\n', '\r'], " ");
            if e.exit_code() == 2 {
                eprintln!("{line}");
                return ExitCode::from(2);
            }
            println!("{line}");
            ExitCode::from(1)
        }
    }
}
