//! Where Symbolica runs.
//!
//! Without a licence key Symbolica runs in restricted mode: **one Symbolica
//! thread per user at a time**. A second thread — in this process or in another
//! process of the same user — that touches Symbolica while the first thread is
//! alive aborts the whole process. (Measured here: the allowance is held by a
//! thread until that thread exits, even when it is idle.)
//!
//! So every symbolic computation of this crate goes through [`run`]: jobs are
//! serialised by a mutex, and each runs on a fresh thread that is joined before
//! the next job starts, which releases the allowance. Callers on any number of
//! threads (tests, a GUI, rayon) therefore never abort. Results cross back to
//! the caller as plain data; Symbolica values never leave the job.
//!
//! Across processes, a job also holds an advisory file lock per user
//! ([`lock_path`]) from before its thread starts until after it has exited: a
//! second `designer` (or a build script, or a test binary) started meanwhile
//! waits, saying so once on stderr, instead of aborting.
//!
//! This respects the restriction — it only ever uses one thread — it does not
//! work around it.

use std::fs::{File, OpenOptions};
use std::panic::{self, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Mutex;

use crate::algebra::LimitExceeded;

static JOBS: Mutex<()> = Mutex::new(());

thread_local! {
    static ON_ENGINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `job` on the symbolic thread and returns its result. A panic inside the
/// job is re-raised on the caller's thread (so is a [`LimitExceeded`]; use
/// [`try_run`] to receive it as a value). Nested calls run inline.
pub fn run<R: Send + 'static>(job: impl FnOnce() -> R + Send + 'static) -> R {
    match try_run(job) {
        Ok(value) => value,
        Err(limit) => panic::resume_unwind(Box::new(limit)),
    }
}

/// [`run`], with a design that would exceed the exact arithmetic's limits
/// ([`crate::algebra::mul`] raising [`LimitExceeded`]) returned as `Err`: the
/// job is abandoned as a whole, nothing it computed survives.
pub fn try_run<R: Send + 'static>(job: impl FnOnce() -> R + Send + 'static) -> Result<R, LimitExceeded> {
    let limit = |payload: Box<dyn std::any::Any + Send>| match payload.downcast::<LimitExceeded>() {
        Ok(limit) => Err(*limit),
        Err(other) => panic::resume_unwind(other),
    };
    if ON_ENGINE.with(|flag| flag.get()) {
        return panic::catch_unwind(AssertUnwindSafe(job)).or_else(limit);
    }
    let _serial = JOBS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let _across_processes = ProcessLock::acquire();
    let worker = std::thread::Builder::new()
        .name("symbolica".into())
        .stack_size(64 << 20)
        .spawn(move || {
            ON_ENGINE.with(|flag| flag.set(true));
            panic::catch_unwind(AssertUnwindSafe(job))
        })
        .expect("spawn the symbolic thread");
    match worker.join() {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(payload)) | Err(payload) => limit(payload),
    }
}

/// The per-user lock file: `$XDG_RUNTIME_DIR` if set, else the temporary
/// directory, named after the user.
pub fn lock_path() -> PathBuf {
    #[cfg(unix)]
    let user = {
        use std::os::unix::fs::MetadataExt;
        std::fs::metadata("/proc/self").map(|m| format!("uid{}", m.uid())).ok()
    };
    #[cfg(not(unix))]
    let user: Option<String> = None;
    let user = user
        .or_else(|| std::env::var("USER").ok())
        .or_else(|| std::env::var("USERNAME").ok())
        .unwrap_or_else(|| "user".into());
    let user: String = user.chars().filter(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == '_').collect();
    let dir = std::env::var_os("XDG_RUNTIME_DIR").map(PathBuf::from).unwrap_or_else(std::env::temp_dir);
    dir.join(format!("designer-symbolica-{user}.lock"))
}

/// An exclusive advisory lock on [`lock_path`], released on drop. If the lock
/// file cannot be opened at all, the job runs unlocked (as before the lock
/// existed) rather than failing.
struct ProcessLock(Option<File>);

impl ProcessLock {
    fn acquire() -> ProcessLock {
        let path = lock_path();
        let file = OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .or_else(|_| File::open(&path));
        let Ok(file) = file else { return ProcessLock(None) };
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                static SAID: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
                if !SAID.swap(true, std::sync::atomic::Ordering::Relaxed) {
                    eprintln!(
                        "designer: waiting for another design to finish (Symbolica allows one at a time per user; lock {})",
                        path.display()
                    );
                }
                if file.lock().is_err() {
                    return ProcessLock(None);
                }
            }
            Err(std::fs::TryLockError::Error(_)) => return ProcessLock(None),
        }
        ProcessLock(Some(file))
    }
}

impl Drop for ProcessLock {
    fn drop(&mut self) {
        if let Some(file) = &self.0 {
            let _ = file.unlock();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn concurrent_callers_are_serialised() {
        let handles: Vec<_> = (0..4)
            .map(|k| {
                std::thread::spawn(move || {
                    run(move || {
                        let r = crate::algebra::Ring::chained(4);
                        crate::algebra::mul(&r.x(1), &r.x(k % 4 + 1)).to_string()
                    })
                })
            })
            .collect();
        let out: Vec<String> = handles.into_iter().map(|h| h.join().unwrap()).collect();
        assert_eq!(out[0], "x1^2");
        assert_eq!(out[1], "x1*x2");
    }

    #[test]
    fn panics_cross_back_to_the_caller() {
        let caught = std::panic::catch_unwind(|| run(|| panic!("inside")));
        assert!(caught.is_err());
    }
}
