//! How a long run is driven from outside: progress ticks, cancellation, and what to do with an
//! output folder that already holds files.
//!
//! Every runner and [`crate::trial::train_trial`] take a `&dyn RunControl`. A plain closure
//! `&|| bar.inc(1)` is one (it ticks and never cancels); [`Control`] adds a shared cancel flag
//! (set by a signal handler, or by the Python bindings on `KeyboardInterrupt`) and the folder
//! policy ([`FolderMode`]). Runs check the flag between episodes and before starting a trial,
//! so a run stops within one episode of the flag being set (a few milliseconds of work); the
//! check is one relaxed atomic load per episode, nothing per step.

use std::sync::atomic::{AtomicBool, Ordering};

/// What a run does with an output folder that is not empty.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FolderMode {
    /// Refuse a folder that holds anything but an earlier run of the same command,
    /// configuration and version (which is rerun from scratch).
    #[default]
    New,
    /// Clear the folder first, whatever it holds.
    Force,
    /// Continue an interrupted run of the same command, configuration and version from the
    /// trials it finished; refuse any other folder.
    Resume,
}

/// Progress, cancellation and folder policy of one run.
pub trait RunControl: Sync {
    /// Called after every training episode.
    fn episode_done(&self) {}
    /// Whether the run should stop now (checked between episodes).
    fn cancelled(&self) -> bool {
        false
    }
    /// What to do with a non-empty output folder.
    fn folder_mode(&self) -> FolderMode {
        FolderMode::New
    }
}

impl<F: Fn() + Sync + ?Sized> RunControl for F {
    fn episode_done(&self) {
        self()
    }
}

/// A [`RunControl`] from parts: a progress tick, an optional cancel flag, a folder policy.
pub struct Control<'a> {
    /// Called after every episode.
    pub progress: &'a (dyn Fn() + Sync),
    /// Stop when this becomes `true`.
    pub cancel: Option<&'a AtomicBool>,
    /// What to do with a non-empty output folder.
    pub folder: FolderMode,
}

impl<'a> Control<'a> {
    /// Ticks `progress`, never cancels, [`FolderMode::New`].
    pub fn new(progress: &'a (dyn Fn() + Sync)) -> Self {
        Control {
            progress,
            cancel: None,
            folder: FolderMode::New,
        }
    }

    /// Stop when `flag` becomes `true`.
    pub fn with_cancel(mut self, flag: &'a AtomicBool) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// Use `mode` for a non-empty output folder.
    pub fn with_folder(mut self, mode: FolderMode) -> Self {
        self.folder = mode;
        self
    }
}

impl RunControl for Control<'_> {
    fn episode_done(&self) {
        (self.progress)()
    }
    fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }
    fn folder_mode(&self) -> FolderMode {
        self.folder
    }
}

/// The most worker threads a run uses, whatever `RAYON_NUM_THREADS` asks for: four per core
/// the machine has, and never more than 256 (more threads than trials only cost start-up).
pub fn max_threads() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    cores.saturating_mul(4).clamp(1, 256)
}

/// Build rayon's global pool with at most [`max_threads`] threads when `RAYON_NUM_THREADS`
/// asks for more (once; a pool already built is kept).
pub fn cap_threads() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let asked = std::env::var("RAYON_NUM_THREADS")
            .ok()
            .and_then(|v| v.trim().parse::<usize>().ok());
        if let Some(n) = asked {
            let cap = max_threads();
            if n > cap {
                let _ = rayon::ThreadPoolBuilder::new()
                    .num_threads(cap)
                    .build_global();
            }
        }
    });
}
