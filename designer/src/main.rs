//! `designer`: see `designer --help` and the README.

use std::process::ExitCode;

mod huge_pages;

#[cfg(target_os = "linux")]
#[global_allocator]
static ALLOCATOR: huge_pages::HugePages = huge_pages::HugePages;

fn main() -> ExitCode {
    huge_pages::keep_freed_memory();
    designer_common::cli::run_reporting_panics(|| designer::internal::cli::main_with(std::env::args_os()))
}
