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
//! This respects the restriction — it only ever uses one thread — it does not
//! work around it.

use std::panic::{self, AssertUnwindSafe};
use std::sync::Mutex;

static JOBS: Mutex<()> = Mutex::new(());

thread_local! {
    static ON_ENGINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs `job` on the symbolic thread and returns its result. A panic inside the
/// job is re-raised on the caller's thread. Nested calls run inline.
pub fn run<R: Send + 'static>(job: impl FnOnce() -> R + Send + 'static) -> R {
    if ON_ENGINE.with(|flag| flag.get()) {
        return job();
    }
    let _serial = JOBS.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let worker = std::thread::Builder::new()
        .name("symbolica".into())
        .stack_size(64 << 20)
        .spawn(move || {
            ON_ENGINE.with(|flag| flag.set(true));
            panic::catch_unwind(AssertUnwindSafe(job))
        })
        .expect("spawn the symbolic thread");
    match worker.join() {
        Ok(Ok(value)) => value,
        Ok(Err(payload)) | Err(payload) => panic::resume_unwind(payload),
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
