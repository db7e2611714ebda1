//! Runs with the GIL released while this thread answers signals (Ctrl-C raises
//! `KeyboardInterrupt`), with an optional progress line: the binding of
//! [`rgfacl_experiment::control`] (a run's progress, cancellation and folder mode).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

use pyo3::prelude::*;
use rgfacl_experiment::control::{Control, FolderMode, RunControl};

use pe_value::GridLevel;

use crate::error::{arg, Result};

/// Writes `text` to Python's `sys.stderr` (so notebooks show it), re-attaching to do so.
pub(crate) fn write_stderr(text: &str) {
    Python::attach(|py| {
        if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
            let _ = err.call_method1("write", (text,));
            let _ = err.call_method0("flush");
        }
    });
}

fn progress_line(label: &str, done: u64, total: u64) -> String {
    let pct = (100 * done).checked_div(total).unwrap_or(100);
    format!("\r{label}: {done}/{total} episodes ({pct}%)")
}

/// How often the calling thread wakes to check for signals (and redraw the progress line).
const SIGNAL_CHECK: Duration = Duration::from_millis(100);
/// How often the progress line is redrawn.
const PROGRESS_EVERY: u32 = 3;

/// Runs `work` on a scoped thread with the GIL released, and keeps this (the calling) thread
/// answering signals: it wakes every 100 ms, re-attaches and calls `check_signals`, so Ctrl-C
/// (or a Jupyter kernel interrupt) raises `KeyboardInterrupt` within about 0.1 s plus one
/// training episode. On a signal it sets the run's cancel flag, waits for the worker (which
/// stops before its next episode) and returns the signal's exception. With `show`, it also
/// writes `label: done/total episodes (p%)` to Python's `sys.stderr` about every 0.3 s, and a
/// last line with a newline at the end.
pub(crate) fn detached<T, F>(
    py: Python<'_>,
    label: &str,
    total: u64,
    show: bool,
    folder: FolderMode,
    work: F,
) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&dyn RunControl) -> T + Send,
{
    let (done, finished, cancel) = (
        &AtomicU64::new(0),
        &AtomicBool::new(false),
        &AtomicBool::new(false),
    );
    py.detach(|| {
        std::thread::scope(|s| {
            let me = std::thread::current();
            let worker = s.spawn(move || {
                let tick = || {
                    done.fetch_add(1, Ordering::Relaxed);
                };
                let control = Control::new(&tick).with_cancel(cancel).with_folder(folder);
                let r = work(&control);
                finished.store(true, Ordering::Release);
                me.unpark();
                r
            });
            let mut shown = None;
            let mut wakes = 0u32;
            let mut signal: Option<PyErr> = None;
            // `finished` wakes this thread as soon as the work is done; `is_finished` ends the
            // loop should the work panic instead (the panic is then re-raised by `join`).
            while !(finished.load(Ordering::Acquire) || worker.is_finished()) {
                std::thread::park_timeout(SIGNAL_CHECK);
                if signal.is_none() {
                    if let Err(e) = Python::attach(|py| py.check_signals()) {
                        cancel.store(true, Ordering::Relaxed);
                        signal = Some(e);
                    }
                }
                wakes = wakes.wrapping_add(1);
                if show && signal.is_none() && wakes % PROGRESS_EVERY == 0 {
                    let n = done.load(Ordering::Relaxed);
                    if shown != Some(n) {
                        shown = Some(n);
                        write_stderr(&progress_line(label, n, total));
                    }
                }
            }
            let out = match worker.join() {
                Ok(r) => r,
                Err(panic) => std::panic::resume_unwind(panic),
            };
            if show {
                let n = done.load(Ordering::Relaxed);
                let last = if shown == Some(n) {
                    String::new()
                } else {
                    progress_line(label, n, total)
                };
                write_stderr(&format!("{last}\n"));
            }
            match signal {
                Some(e) => Err(e),
                None => Ok(out),
            }
        })
    })
}

/// The folder policy of `force` and `resume`.
pub(crate) fn folder_mode(force: bool, resume: bool) -> Result<FolderMode> {
    match (force, resume) {
        (true, true) => Err(arg("give at most one of force=True and resume=True")),
        (true, false) => Ok(FolderMode::Force),
        (false, true) => Ok(FolderMode::Resume),
        (false, false) => Ok(FolderMode::New),
    }
}

/// Runs `work` (a grid solve) with the GIL released while this thread answers signals
/// ([`crate::control::detached`]): `work` gets a `cancelled()` to stop its solve by (return
/// `false` from the progress callback), and Ctrl-C raises `KeyboardInterrupt` within about
/// 0.1 s plus one 50 ms poll of the solver; the stopped solve writes nothing to the cache.
pub(crate) fn solving<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&(dyn Fn() -> bool + Sync)) -> T + Send,
{
    crate::control::detached(
        py,
        "",
        0,
        false,
        rgfacl_experiment::control::FolderMode::New,
        |control| work(&|| control.cancelled()),
    )
}

/// The progress of a grid solved on first use: one note on stderr when solving starts, then a
/// line every 50 sweeps; nothing when `quiet`.
pub fn first_use_note(quiet: bool, what: &str, level: GridLevel) -> impl FnMut(usize, f64) -> bool {
    let what = what.to_string();
    let mut last = 0usize;
    move |k, r| {
        // A long sweep repeats its count (the solver's polls): said once.
        if !quiet && k != last && (k == 1 || k >= last + 50) {
            if k == 1 {
                eprintln!(
                    "rgfacl: solving the {what}'s grid (level {level}) on first use: seconds at \
                     ci, about 2-3 minutes at level 0; it is cached for later runs"
                );
            }
            last = k;
            eprintln!("rgfacl: solving the {what}'s grid: sweep {k}, largest change {r:.2e} s");
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_line_counts_episodes() {
        assert_eq!(
            progress_line("rgfacl train", 50, 200),
            "\rrgfacl train: 50/200 episodes (25%)"
        );
        assert_eq!(progress_line("x", 0, 0), "\rx: 0/0 episodes (100%)");
    }
}
