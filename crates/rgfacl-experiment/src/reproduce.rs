//! `reproduce`: the paper's Tables 2-4 and Figures 4-9 of Section 6, one, or all of them
//! with `REPORT.md`, at the paper's settings (trials, episodes and steps may be overridden).
//!
//! | runner | what | result |
//! | --- | --- | --- |
//! | [`run_table`] | the classical row and the three learners of one table | [`TableRun`] |
//! | [`run_figure`] | game 3 with one learner; learned and classical paths | [`FigureRun`] |
//! | [`run_all`] | every table and figure, plus `REPORT.md` | [`AllResult`] |
//! | [`run_reproduce`] | whichever of the three a [`ReproducePlan`] asks for | [`ReproduceRun`] |
//!
//! Every runner reduces to one list of jobs ([`crate::work`]); [`run_all`] puts every table's
//! and figure's trials in one list, so both cores stay busy to the end of the run.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use pe_sim::paper::PaperGame;

use crate::catalogue::{Experiment, FigureSpec, Method, TableSpec};
use crate::control::RunControl;
use crate::error::ExperimentError;
use crate::folder::{self, RunFolder};
use crate::limits::check_work;
use crate::limits::{count_in, Sealed, DEFAULT_SEED, MAX_EPISODES, MAX_STEPS, MAX_TRIALS};
use crate::policy::{evaluate, Policy};
use crate::records::Records;
use crate::results::eval_row;
use crate::results::{
    AllResult, ExperimentResult, FigureResult, FigureRun, PathSummary, TableResult, TableRun,
};
use crate::run_config::{CheckedRunConfig, RunConfig};
use crate::trial::TrainSpec;
use crate::work::{learner_records, run_works, trial_row, Trained, Work};

/// Which of the paper's results to reproduce.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reproduce {
    /// One of Tables 2-4.
    Table(u8),
    /// One of Figures 4-9.
    Figure(u8),
    /// Tables 2-4 and Figures 4-9, plus `REPORT.md`.
    All,
}

/// What `reproduce` runs: the paper's settings for each table and figure, with optional
/// overrides (trials; episodes and steps for quick checks only).
#[derive(Debug, Clone, PartialEq)]
pub struct ReproduceRequest {
    /// Which results.
    pub what: Reproduce,
    /// The run seed.
    pub seed: Option<u64>,
    /// Trials per learner instead of the paper's (tables: 20; figures: 1).
    pub trials: Option<usize>,
    /// Episodes per trial instead of the paper's.
    pub episodes: Option<usize>,
    /// Steps per episode instead of the paper's.
    pub steps: Option<usize>,
    /// The run configuration.
    pub config: RunConfig,
}

impl ReproduceRequest {
    /// The paper's settings for `what`, seed 1, the default configuration.
    pub fn new(what: Reproduce) -> Self {
        ReproduceRequest {
            what,
            seed: None,
            trials: None,
            episodes: None,
            steps: None,
            config: RunConfig::default(),
        }
    }

    /// Check everything once.
    pub fn resolve(self) -> Result<ReproducePlan, ExperimentError> {
        let experiments = match self.what {
            Reproduce::Table(n) => vec![Experiment::Table(TableSpec::get(n)?)],
            Reproduce::Figure(n) => vec![Experiment::Figure(FigureSpec::get(n)?)],
            Reproduce::All => Experiment::all(),
        };
        for (what, v, limit) in [
            ("trials", self.trials, MAX_TRIALS),
            ("episodes", self.episodes, MAX_EPISODES),
            ("steps", self.steps, MAX_STEPS),
        ] {
            if let Some(v) = v {
                count_in(what, v, limit)?;
            }
        }
        let config = self.config.checked()?;
        if let Some(name) = config.evader.strategy {
            return Err(pe_value::OptimalError::Unsupported(format!(
                "reproduce plays the paper's evaders; [evader] strategy = {name:?} is for train \
                 (remove the [evader] section)"
            ))
            .into());
        }
        Ok(ReproducePlan {
            what: self.what,
            experiments,
            opts: RunOptions {
                seed: self.seed.unwrap_or(DEFAULT_SEED),
                trials: self.trials,
                episodes: self.episodes,
                steps: self.steps,
                config,
                _sealed: Sealed,
            },
        })
    }
}

/// Settings shared by the experiments of one `reproduce` run: seed, configuration, and the
/// overrides of the paper's trials, episodes and steps. Checked: made by
/// [`ReproduceRequest::resolve`] only.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// The run seed; trial `k` is seeded from `(seed, k)`.
    pub seed: u64,
    /// Trials per learner instead of the paper's.
    pub trials: Option<usize>,
    /// Episodes per trial instead of the paper's.
    pub episodes: Option<usize>,
    /// Steps per episode instead of the paper's.
    pub steps: Option<usize>,
    /// The run configuration, checked.
    pub config: CheckedRunConfig,
    _sealed: Sealed,
}

impl RunOptions {
    /// `(episodes, steps, trials)` with the overrides applied to the given defaults.
    pub fn resolve(&self, episodes: usize, steps: usize, trials: usize) -> (usize, usize, usize) {
        (
            self.episodes.unwrap_or(episodes),
            self.steps.unwrap_or(steps),
            self.trials.unwrap_or(trials),
        )
    }

    /// The overrides as command-line flags, for the rerun line of `config.toml`.
    pub(crate) fn override_flags(&self) -> String {
        let mut s = String::new();
        if let Some(e) = self.episodes {
            let _ = write!(s, " --episodes {e}");
        }
        if let Some(st) = self.steps {
            let _ = write!(s, " --steps {st}");
        }
        s
    }
}

/// A checked [`ReproduceRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct ReproducePlan {
    /// Which results were asked for.
    pub what: Reproduce,
    /// The experiments, tables first.
    pub experiments: Vec<Experiment>,
    /// Seed, overrides and configuration.
    pub opts: RunOptions,
}

impl ReproducePlan {
    /// Episodes trained over the whole run (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        self.experiments
            .iter()
            .map(|e| e.total_episodes(&self.opts))
            .sum()
    }

    /// The default output folder: `runs/table3`, `runs/figure6`, or `runs/paper` for all.
    pub fn default_out(&self) -> PathBuf {
        match (self.what, self.experiments.first()) {
            (Reproduce::All, _) | (_, None) => PathBuf::from("runs/paper"),
            (_, Some(e)) => Path::new("runs").join(e.name()),
        }
    }
}

fn table_work(table: &'static TableSpec, opts: &RunOptions) -> Work<'static> {
    let (episodes, steps, trials) = opts.resolve(table.episodes, table.steps, table.trials);
    Work {
        name: Experiment::Table(table).name(),
        specs: table
            .learners
            .iter()
            .map(|&a| TrainSpec::checked(a, table.game, episodes, steps, opts.config.clone()))
            .collect(),
        trials,
        starts: table.starts,
        record_paths: false,
        record_curves: true,
    }
}

fn figure_work(fig: &'static FigureSpec, opts: &RunOptions) -> Work<'static> {
    let (episodes, steps, trials) = opts.resolve(fig.episodes, fig.steps, fig.trials);
    Work {
        name: Experiment::Figure(fig).name(),
        specs: vec![TrainSpec::checked(
            fig.algorithm,
            PaperGame::Three,
            episodes,
            steps,
            opts.config.clone(),
        )],
        trials,
        starts: std::slice::from_ref(&fig.start),
        record_paths: true,
        record_curves: true,
    }
}

/// The classical row, then the learners' rows, of a table whose trials are trained.
fn table_run(
    table: &TableSpec,
    opts: &RunOptions,
    work: &Work<'_>,
    trained: Vec<Trained>,
) -> TableRun {
    let (episodes, steps, trials) = opts.resolve(table.episodes, table.steps, table.trials);
    let mut rows = Vec::new();
    let mut records = Records::default();
    let classical = Policy::Strategy(table.game.pursuer_strategy());
    let evader = Policy::Strategy(table.game.evader_strategy());
    for (i, &st) in table.starts.iter().enumerate() {
        let r = evaluate(opts.config.game(), &classical, &evader, st, steps, false);
        let paper = table.paper_cell(Method::Classical, i);
        rows.push(eval_row(Method::Classical, st, [&r], paper));
        records
            .trials
            .push(trial_row(Method::Classical, None, (i, st), &r));
    }
    learner_records(
        &work.specs,
        trained,
        table.starts,
        |m, i| table.paper_cell(m, i),
        &mut rows,
        &mut records,
    );
    TableRun {
        result: TableResult {
            table: Some(table.number),
            game: table.game,
            episodes,
            steps,
            trials,
            seed: opts.seed,
            evader: None,
            rows,
        },
        records,
    }
}

/// The learned paths (one per trial) and the classical one of a figure whose trials are
/// trained.
fn figure_run(fig: &FigureSpec, opts: &RunOptions, trained: Vec<Trained>) -> FigureRun {
    let (episodes, steps, trials) = opts.resolve(fig.episodes, fig.steps, fig.trials);
    let game = PaperGame::Three;
    let classical = evaluate(
        opts.config.game(),
        &Policy::Strategy(game.pursuer_strategy()),
        &Policy::Strategy(game.evader_strategy()),
        fig.start,
        steps,
        true,
    );
    let mut records = Records::default();
    let mut learned = Vec::new();
    let mut learned_paths = Vec::new();
    let m: Method = fig.algorithm.into();
    for t in &trained {
        learned.push(PathSummary::new(Some(t.trial), &t.evals[0]));
        records
            .trials
            .push(trial_row(m, Some(t.trial), (0, fig.start), &t.evals[0]));
    }
    records.trials.push(trial_row(
        Method::Classical,
        None,
        (0, fig.start),
        &classical,
    ));
    for mut t in trained {
        learned_paths.push(std::mem::take(&mut t.evals[0].path));
        records.curves.extend(t.curve);
        records.checkpoints.push(t.checkpoint);
    }
    FigureRun {
        result: FigureResult {
            figure: fig.number,
            game,
            algorithm: fig.algorithm,
            episodes,
            steps,
            trials,
            seed: opts.seed,
            start: [fig.start.0, fig.start.1],
            learned,
            classical: PathSummary::new(None, &classical),
            paper: fig.paper,
        },
        records,
        learned_paths,
        classical_path: classical.path,
    }
}

/// A table's or a figure's run.
#[derive(Debug, Clone, PartialEq)]
pub enum ExperimentRun {
    /// A table.
    Table(TableRun),
    /// A figure.
    Figure(FigureRun),
}

impl ExperimentRun {
    /// The result printed by `--json`.
    pub fn result(&self) -> ExperimentResult {
        match self {
            ExperimentRun::Table(t) => ExperimentResult::Table(t.result.clone()),
            ExperimentRun::Figure(f) => ExperimentResult::Figure(f.result.clone()),
        }
    }
}

fn work_of(e: &Experiment, opts: &RunOptions) -> Work<'static> {
    match *e {
        Experiment::Table(t) => table_work(t, opts),
        Experiment::Figure(f) => figure_work(f, opts),
    }
}

/// Run `experiments` with all their trials in one parallel pool; with a folder, each into
/// `<folder>/<name>` when `nested` (`reproduce --all`), else into the folder itself. Every
/// `config.toml` is written before any training starts.
fn run_experiments(
    experiments: &[Experiment],
    opts: &RunOptions,
    run_folder: Option<&RunFolder>,
    nested: bool,
    control: &dyn RunControl,
) -> Result<Vec<ExperimentRun>, ExperimentError> {
    let dir_of = |e: &Experiment| {
        run_folder.map(|f| {
            if nested {
                f.dir().join(e.name())
            } else {
                f.dir().to_path_buf()
            }
        })
    };
    for e in experiments {
        if let Some(dir) = dir_of(e) {
            folder::write_config(&dir, &folder::Header::experiment(e, opts), &opts.config)?;
        }
    }
    let works: Vec<Work<'static>> = experiments.iter().map(|e| work_of(e, opts)).collect();
    let trained = run_works(&works, opts.seed, run_folder, control)?;
    let mut runs = Vec::with_capacity(experiments.len());
    for ((e, work), trained) in experiments.iter().zip(&works).zip(trained) {
        let run = match *e {
            Experiment::Table(t) => ExperimentRun::Table(table_run(t, opts, work, trained)),
            Experiment::Figure(f) => ExperimentRun::Figure(figure_run(f, opts, trained)),
        };
        if let Some(dir) = dir_of(e) {
            match &run {
                ExperimentRun::Table(t) => folder::write_table_run(&dir, t)?,
                ExperimentRun::Figure(f) => folder::write_figure_run(&dir, f)?,
            }
        }
        runs.push(run);
    }
    Ok(runs)
}

/// Check the sizes of `experiments` against the limits, then open `out` (if any) for them.
fn open_for(
    experiments: &[Experiment],
    opts: &RunOptions,
    out: Option<&Path>,
    manifest: impl FnOnce() -> Result<folder::Manifest, ExperimentError>,
    control: &dyn RunControl,
) -> Result<Option<RunFolder>, ExperimentError> {
    let works: Vec<Work<'static>> = experiments.iter().map(|e| work_of(e, opts)).collect();
    let sizes: Vec<_> = works
        .iter()
        .map(|w| (&w.specs[..], w.trials, w.record_paths))
        .collect();
    check_work(&sizes)?;
    match out {
        Some(dir) => Ok(Some(RunFolder::open(
            dir,
            manifest()?,
            control.folder_mode(),
        )?)),
        None => Ok(None),
    }
}

fn run_one(
    e: Experiment,
    opts: &RunOptions,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<ExperimentRun, ExperimentError> {
    let f = open_for(
        &[e],
        opts,
        out,
        || folder::Manifest::experiment(&e, opts),
        control,
    )?;
    let Some(run) = run_experiments(&[e], opts, f.as_ref(), false, control)?.pop() else {
        unreachable!("one experiment in, one run out")
    };
    if let Some(f) = f {
        f.complete()?;
    }
    Ok(run)
}

/// Run one of Tables 2-4: the classical row and the table's learners; with `out`, write the
/// run folder there (`manifest.json` and `config.toml` first).
pub fn run_table(
    table: &'static TableSpec,
    opts: &RunOptions,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<TableRun, ExperimentError> {
    match run_one(Experiment::Table(table), opts, out, control)? {
        ExperimentRun::Table(t) => Ok(t),
        ExperimentRun::Figure(_) => unreachable!("one table in, one table out"),
    }
}

/// Run one of Figures 4-9: game 3 with the figure's learner for both robots, then the paths
/// from the figure's start (learned vs learned per trial, classical vs classical once); with
/// `out`, write the run folder there (`manifest.json` and `config.toml` first).
pub fn run_figure(
    fig: &'static FigureSpec,
    opts: &RunOptions,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<FigureRun, ExperimentError> {
    match run_one(Experiment::Figure(fig), opts, out, control)? {
        ExperimentRun::Figure(f) => Ok(f),
        ExperimentRun::Table(_) => unreachable!("one figure in, one figure out"),
    }
}

/// Run Tables 2-4 and Figures 4-9; with `out`, `out/manifest.json` first, each into
/// `out/table2`, ..., `out/figure9`, the combined `out/REPORT.md`, `out/timings.json`, and last
/// the manifest marked complete.
pub fn run_all(
    opts: &RunOptions,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<AllResult, ExperimentError> {
    let t0 = std::time::Instant::now();
    let experiments = Experiment::all();
    let f = open_for(
        &experiments,
        opts,
        out,
        || folder::Manifest::all(opts),
        control,
    )?;
    let runs = run_experiments(&experiments, opts, f.as_ref(), true, control)?;
    let all = AllResult {
        seed: opts.seed,
        experiments: runs.iter().map(ExperimentRun::result).collect(),
    };
    if let Some(f) = f {
        folder::write_report(f.dir(), &all, opts)?;
        let timings = folder::Timings {
            threads: rayon::current_num_threads(),
            wall_seconds: t0.elapsed().as_secs_f64(),
        };
        folder::write_timings(f.dir(), &timings)?;
        f.complete()?;
    }
    Ok(all)
}

/// What [`run_reproduce`] returns.
#[derive(Debug, Clone, PartialEq)]
pub enum ReproduceRun {
    /// One table or figure.
    One(Box<ExperimentRun>),
    /// Everything.
    All(AllResult),
}

/// Run a checked `reproduce` request; with `out`, write there (see [`run_all`],
/// [`run_table`], [`run_figure`]).
pub fn run_reproduce(
    plan: &ReproducePlan,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<ReproduceRun, ExperimentError> {
    let opts = &plan.opts;
    if plan.what == Reproduce::All {
        return Ok(ReproduceRun::All(run_all(opts, out, control)?));
    }
    match plan.experiments[..] {
        [e] => Ok(ReproduceRun::One(Box::new(run_one(e, opts, out, control)?))),
        _ => unreachable!("a table or figure plan holds one experiment"),
    }
}
