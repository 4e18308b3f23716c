//! `designer-sim`: see `designer-sim --help` and the README.

use std::process::ExitCode;

fn main() -> ExitCode {
    // A panic is a bug; report it in one line, without a backtrace.
    std::panic::set_hook(Box::new(|info| {
        let message = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| (*s).to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        let at = info.location().map(|l| format!(" at {}:{}", l.file(), l.line())).unwrap_or_default();
        eprintln!("error: internal error (please report): {message}{at}");
    }));
    std::panic::catch_unwind(|| designer_sim::cli::main_with(std::env::args_os())).unwrap_or(ExitCode::from(3))
}
