//! The command line's progress line: which stage a design or a synthesis is
//! in, on stderr, for a run that takes more than a second.
//!
//! The binary starts it ([`start`]) and ends it ([`finish`]); the library
//! marks its stages ([`stage`]), which does nothing when no progress line is
//! running (library users and tests see nothing). The line is drawn only
//! when stderr is a terminal and only once the run has taken [`DELAY`], so a
//! fast run, a pipe or a log file never shows it; it is cleared before the
//! run prints its result, and it never goes to stdout.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How long a run goes before its progress line appears.
pub const DELAY: Duration = Duration::from_secs(1);

struct Line {
    bar: ProgressBar,
    started: Instant,
    stages: Vec<&'static str>,
    shown: bool,
}

static LINE: Mutex<Option<Line>> = Mutex::new(None);

fn with_line<T>(f: impl FnOnce(&mut Option<Line>) -> T) -> T {
    let mut guard = LINE.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    f(&mut guard)
}

/// Starts the progress line of a run described by `what` (`order 400`,
/// `synthesize chained-8.toml`), hidden until [`DELAY`] has passed.
pub fn start(what: &str) {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    if let Ok(style) = ProgressStyle::with_template("{spinner} {prefix} [{elapsed}] {msg}") {
        bar.set_style(style);
    }
    bar.set_prefix(what.to_string());
    let started = Instant::now();
    with_line(|line| *line = Some(Line { bar, started, stages: Vec::new(), shown: false }));
    std::thread::spawn(move || {
        std::thread::sleep(DELAY);
        with_line(|line| {
            // only the run that started this timer (a later one has its own)
            if let Some(line) = line.as_mut().filter(|l| l.started == started) {
                show(line);
            }
        });
    });
}

fn show(line: &mut Line) {
    if line.shown || !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        return;
    }
    line.shown = true;
    line.bar.set_draw_target(ProgressDrawTarget::stderr());
    line.bar.enable_steady_tick(Duration::from_millis(120));
}

/// Marks the start of a stage (`certificate`, `code`, `elimination`): the
/// line shows it with the time since the run started.
pub fn stage(name: &'static str) {
    with_line(|line| {
        if let Some(line) = line.as_mut() {
            line.stages.push(name);
            line.bar.set_message(name);
            if line.started.elapsed() >= DELAY {
                show(line);
            }
        }
    });
}

/// A running progress line, cleared when dropped (also on an early return).
pub struct Running;

impl Drop for Running {
    fn drop(&mut self) {
        finish();
    }
}

/// [`start`], with the line cleared when the returned guard is dropped.
pub fn running(what: &str) -> Running {
    start(what);
    Running
}

/// Clears the line and returns the stages the run went through, in order
/// (empty when no line was started).
pub fn finish() -> Vec<&'static str> {
    with_line(|line| match line.take() {
        Some(line) => {
            line.bar.finish_and_clear();
            line.stages
        }
        None => Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stages_are_recorded_only_between_start_and_finish() {
        // other tests of this binary may mark their stages meanwhile: look at ours only
        let ours = |v: Vec<&'static str>| v.into_iter().filter(|s| s.starts_with("test ")).collect::<Vec<_>>();
        stage("test before");
        start("a test");
        stage("test one");
        stage("test two");
        assert_eq!(ours(finish()), vec!["test one", "test two"]);
        stage("test after");
        assert!(ours(finish()).is_empty(), "nothing is recorded once finished");
    }
}
