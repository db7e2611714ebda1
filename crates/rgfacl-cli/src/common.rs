//! What every command shares: the `--config`/`--json`/`--quiet` flags, the run folder flags,
//! Ctrl-C, progress bars, printing, the value parsers of closed sets, and clap's errors on one
//! line.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::Result;
use clap::Args;
use fuzzy_core::Algorithm;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use pe_sim::paper::PaperGame;
use rgfacl_experiment::control::{Control, FolderMode};
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::strategy_name::StrategyName;
use rgfacl_experiment::ExperimentError;
use serde::Serialize;

/// Where a run writes: `--out DIR` (refusing a folder holding another run unless `--force`)
/// or `--resume DIR`.
#[derive(Debug, Args)]
pub struct OutArgs {
    /// Output folder; a folder holding anything but this same run is refused unless --force
    /// [default: train: runs/game{G}__{algo}__seed{S}; reproduce: runs/table{N},
    /// runs/figure{N}, or runs/paper for --all].
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    out: Option<PathBuf>,

    /// Clear the output folder first, whatever it holds.
    #[arg(long, requires = "out", conflicts_with = "resume")]
    force: bool,

    /// Continue the interrupted run in DIR (same command, configuration and version) from the
    /// trials it finished; the finished folder is the same, byte for byte, as an
    /// uninterrupted run's.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
}

impl OutArgs {
    pub fn resolve(self, default: impl FnOnce() -> PathBuf) -> (PathBuf, FolderMode) {
        match (self.resume, self.out) {
            (Some(dir), _) => (dir, FolderMode::Resume),
            (None, Some(dir)) if self.force => (dir, FolderMode::Force),
            (None, Some(dir)) => (dir, FolderMode::New),
            (None, None) => (default(), FolderMode::New),
        }
    }
}

/// Set by the first SIGINT / SIGTERM; a second one exits at once. Runs check it between
/// episodes, grid solves every 50 ms.
pub static CANCEL: AtomicBool = AtomicBool::new(false);

pub fn install_signal_handler() {
    let _ = ctrlc::set_handler(|| {
        if CANCEL.swap(true, Ordering::SeqCst) {
            eprintln!("interrupted again: exiting at once");
            std::process::exit(130);
        }
    });
}

/// An interrupted run, reported with exit code 130.
#[derive(Debug)]
pub struct Stopped(pub String);

impl std::fmt::Display for Stopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Stopped {}

/// A run's error, with an interruption said as what was kept and how to go on.
pub fn stopped(e: ExperimentError, dir: &Path) -> anyhow::Error {
    match e {
        ExperimentError::Interrupted { finished, total } => Stopped(format!(
            "interrupted: {finished} of {total} trials had finished; they are kept in `{}` \
             (its manifest.json says \"running\"); rerun the same command with `--resume {}` \
             in place of --out to finish it",
            dir.display(),
            dir.display()
        ))
        .into(),
        e => e.into(),
    }
}

/// Flags every command shares.
#[derive(Debug, Args)]
pub struct Common {
    /// A TOML run configuration: sections game, learner, evader_learner, fis, starts, evader
    /// (unknown keys are errors); every run folder's `config.toml` is one.
    #[arg(long, value_name = "FILE.toml")]
    pub config: Option<PathBuf>,

    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,

    /// No progress bar and no notes on stderr.
    #[arg(long)]
    pub quiet: bool,
}

impl Common {
    pub fn run_config(&self) -> Result<RunConfig> {
        Ok(match &self.config {
            Some(p) => RunConfig::from_toml_file(p)?,
            None => RunConfig::default(),
        })
    }
}

/// A flag's value that is not a count.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("expected a whole number >= 1, found `{found}`")]
pub struct CountError {
    /// What was given.
    pub found: String,
}

/// A count (steps, episodes, trials): a whole number >= 1.
pub fn parse_count(s: &str) -> Result<usize, CountError> {
    match s.trim().parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(CountError {
            found: s.to_string(),
        }),
    }
}

/// A learner name, listed as possible values in `--help` and in errors.
pub fn algo_parser() -> impl clap::builder::TypedValueParser<Value = Algorithm> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(Algorithm::ALL.map(Algorithm::name))
        .try_map(|s| s.parse::<Algorithm>())
}

/// A strategy name, listed as possible values in `--help` and in errors.
pub fn strategy_parser() -> impl clap::builder::TypedValueParser<Value = StrategyName> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(StrategyName::ALL.map(StrategyName::name))
        .try_map(|s| s.parse::<StrategyName>())
}

/// A game number, listed as possible values in `--help` and in errors.
pub fn game_parser() -> impl clap::builder::TypedValueParser<Value = PaperGame> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(["1", "2", "3"]).try_map(|s| s.parse::<PaperGame>())
}

/// A progress bar over `total` units (`episodes`, `points`) on stderr; hidden with `--quiet` or
/// when stderr is not a terminal.
pub fn progress_bar(total: u64, unit: &str, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(&format!(
        "{{elapsed_precise}} [{{wide_bar}}] {{pos}}/{{len}} {unit}, eta {{eta}}"
    ))
    .unwrap_or_else(|_| ProgressStyle::default_bar())
    .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// Prints `text` (a table or one JSON value) to stdout.
pub fn print_out(json: bool, value: &impl Serialize, text: impl FnOnce() -> String) -> Result<()> {
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer(&mut out, value)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", text())?;
    }
    out.flush()?;
    Ok(())
}

/// Run `work` into the run folder `dir` under a progress bar over `episodes`, Ctrl-C and the
/// folder policy `mode`; an interruption becomes the message on how to resume `dir`.
pub fn run_in_folder<T>(
    episodes: u64,
    quiet: bool,
    (dir, mode): (PathBuf, FolderMode),
    work: impl FnOnce(&Path, &Control) -> Result<T, ExperimentError>,
) -> Result<T> {
    let bar = progress_bar(episodes, "episodes", quiet);
    let tick = || bar.inc(1);
    let control = Control::new(&tick).with_cancel(&CANCEL).with_folder(mode);
    let run = work(&dir, &control);
    bar.finish_and_clear();
    let run = run.map_err(|e| stopped(e, &dir))?;
    if !quiet {
        eprintln!("wrote {}", dir.display());
    }
    Ok(run)
}

/// clap's message on one line, without its usage and help hints.
pub fn clap_one_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let kept: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
        })
        .collect();
    let msg = pe_sim::toml_text::one_line(&kept.join(" "));
    if msg.starts_with("error:") {
        msg
    } else {
        format!("error: {msg}")
    }
}
