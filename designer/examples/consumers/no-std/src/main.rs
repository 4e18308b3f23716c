//! The generated controllers without the standard library.
//!
//! `#![no_std]` and `#![no_main]`, with our own `#[panic_handler]`: if anything
//! in the dependency graph linked `std`, its panic handler would clash with
//! this one and the crate would not build. It runs on the host through the C
//! runtime's `main` (libc's `write` is the only foreign function), which is as
//! close to firmware as a machine with only the host target installed gets.

#![no_std]
#![no_main]

use core::ffi::{CStr, c_char, c_int};
use core::fmt::Write;

use generated::order6;

#[link(name = "c")]
unsafe extern "C" {
    fn write(fd: c_int, buf: *const u8, count: usize) -> isize;
}

/// A fixed buffer that `core::fmt` writes into.
struct Line {
    buf: [u8; 512],
    len: usize,
}

impl Write for Line {
    fn write_str(&mut self, s: &str) -> core::fmt::Result {
        let end = self.len + s.len();
        if end > self.buf.len() {
            return Err(core::fmt::Error);
        }
        self.buf[self.len..end].copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

fn print(args: core::fmt::Arguments) {
    let mut line = Line { buf: [0; 512], len: 0 };
    if line.write_fmt(args).is_err() {
        fail(3);
    }
    // SAFETY: `line.buf[..line.len]` is initialised memory we own.
    let _ = unsafe { write(1, line.buf.as_ptr(), line.len) };
}

fn fail(code: c_int) -> ! {
    unsafe extern "C" {
        fn exit(code: c_int) -> !;
    }
    // SAFETY: libc's exit, which never returns.
    unsafe { exit(code) }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    fail(101)
}

/// The precompiled `core` of a std target is built for unwinding and refers to
/// a personality routine; with `panic = "abort"` nothing ever unwinds, so it is
/// never called (firmware targets ship a `core` built for abort and need none).
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}

/// The `i`-th command-line argument as a number.
fn arg(argv: *const *const c_char, i: usize) -> f64 {
    // SAFETY: the C runtime passes `argc` valid NUL-terminated strings; `main` checks `i < argc`.
    let text = unsafe { CStr::from_ptr(*argv.add(i)) };
    match text.to_str().ok().and_then(|s| s.parse().ok()) {
        Some(v) => v,
        None => fail(2),
    }
}

/// `no-std GAMMA BETA X1 … X6`
#[unsafe(no_mangle)]
pub extern "C" fn main(argc: c_int, argv: *const *const c_char) -> c_int {
    if argc != 3 + order6::ORDER as c_int {
        fail(2);
    }
    let (gamma, beta) = (arg(argv, 1), arg(argv, 2));
    let x: [f64; order6::ORDER] = core::array::from_fn(|i| arg(argv, 3 + i));
    let p = order6::Params { gamma, beta };
    let u = order6::control(&x, &p);
    print(format_args!("control {:?} {:?}\n", u[0], u[1]));
    let single = order6::single::Params { gamma: gamma as f32, beta: beta as f32 };
    let v = order6::single::control(&x.map(|e| e as f32), &single);
    print(format_args!("control_f32 {:?} {:?}\n", v[0], v[1]));
    print(format_args!("lyapunov {:?}\n", order6::lyapunov(&x, &p)));
    0
}
