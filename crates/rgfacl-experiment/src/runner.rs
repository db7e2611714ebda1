//! The runners: checked plans in, results (and, with an output folder, files) out.
//!
//! | runner | what | result |
//! | --- | --- | --- |
//! | [`run_train`] | one learner, N trials, evaluated from chosen starts | [`TableRun`] |
//! | [`run_table`] | the classical row and the three learners of one table | [`TableRun`] |
//! | [`run_figure`] | game 3 with one learner; learned and classical paths | [`FigureRun`] |
//! | [`run_all`] | every table and figure, plus `REPORT.md` | [`AllResult`] |
//! | [`run_reproduce`] | whichever of the three a [`ReproducePlan`] asks for | [`ReproduceRun`] |
//!
//! Every runner reduces to one list of jobs (one trained and evaluated trial each), run in
//! parallel with rayon and collected in job order, so nothing depends on the thread count;
//! [`run_all`] puts every table's and figure's trials in one list, so both cores stay busy to
//! the end of the run.

use std::path::Path;

use rayon::prelude::*;

use super::catalogue::{Experiment, FigureSpec, Method, TableSpec};
use super::error::ExperimentError;
use super::folder;
use super::folder::{RunFolder, TrialUnit, UnitKey, MANIFEST_FORMAT};
use super::records::CHECKPOINT_VERSION;
use super::records::{ActorCriticFis, Checkpoint, CurveRow, GameRow, Records, StartSet};
use super::request::check_work;
use super::request::{Reproduce, ReproducePlan, RunOptions, TrainPlan};
use super::results::{
    eval_row, AllResult, EvalRow, ExperimentResult, FigureResult, FigureRun, PathSummary,
    TableResult, TableRun,
};
use crate::control::RunControl;
use crate::train::{evaluate, train_trial, Policy, TrainError, TrainSpec};
use pe_sim::paper::PaperGame;
use pe_sim::play::PlayResult;

/// A trained and evaluated trial.
pub(crate) struct Trained {
    pub(crate) trial: usize,
    pub(crate) checkpoint: Checkpoint,
    pub(crate) curve: Vec<CurveRow>,
    /// The evaluation games, one per start of the work, in order.
    pub(crate) evals: Vec<PlayResult>,
    /// Whether the trial was read from `.partial/` (trained by an earlier attempt) rather
    /// than trained now.
    pub(crate) resumed: bool,
}

/// The work of one experiment (or one sweep point): `trials` trials of each spec, evaluated
/// from `starts`.
pub(crate) struct Work<'a> {
    /// Names this work's trials in `.partial/` (the experiment's name, `pointNNNN` for a sweep
    /// point; empty for `train`).
    pub(crate) name: String,
    pub(crate) specs: Vec<TrainSpec>,
    pub(crate) trials: usize,
    pub(crate) starts: &'a [(f64, f64)],
    pub(crate) record_paths: bool,
    /// Whether the learning curves are kept (a sweep writes none, so its trial files stay
    /// small).
    pub(crate) record_curves: bool,
}

impl Work<'_> {
    fn jobs(&self) -> impl Iterator<Item = (&Self, usize, usize)> + '_ {
        (0..self.specs.len()).flat_map(move |s| (0..self.trials).map(move |t| (self, s, t)))
    }

    /// The name of trial `trial` of `self.specs[s]` in `.partial/`.
    pub(crate) fn key(&self, s: usize, trial: usize) -> String {
        let algorithm = self.specs[s].algorithm();
        if self.name.is_empty() {
            format!("{algorithm}_trial{trial:02}")
        } else {
            format!("{}__{algorithm}_trial{trial:02}", self.name)
        }
    }

    /// Train trial `trial` of `self.specs[s]` (no folder involved): what it learned and, if
    /// kept, its learning curve.
    pub(crate) fn train_unit(
        &self,
        s: usize,
        trial: usize,
        seed: u64,
        control: &dyn RunControl,
    ) -> Result<TrialUnit, ExperimentError> {
        let spec = &self.specs[s];
        let r = train_trial(spec, seed, trial, control).map_err(|source| match source {
            TrainError::Interrupted => ExperimentError::Interrupted {
                finished: 0,
                total: 0,
            },
            source => ExperimentError::Trial {
                within: self.name.clone(),
                algorithm: spec.algorithm(),
                trial,
                source,
            },
        })?;
        let pair = |l: &fuzzy_core::ActorCritic| ActorCriticFis {
            actor: l.actor().clone(),
            critic: l.critic.approx.clone(),
        };
        let curve = if self.record_curves {
            r.curve
                .iter()
                .map(|c| CurveRow {
                    algorithm: spec.algorithm(),
                    trial,
                    episode: c.episode,
                    captured: c.captured,
                    capture_time: c.capture_time,
                    steps: c.steps,
                    return_pursuer: c.return_pursuer,
                    mean_abs_td: c.mean_abs_td,
                })
                .collect()
        } else {
            Vec::new()
        };
        Ok(TrialUnit {
            format: MANIFEST_FORMAT,
            key: Some(self.unit_key(s, trial, seed)),
            checkpoint: Checkpoint {
                version: CHECKPOINT_VERSION,
                algorithm: spec.algorithm(),
                game: spec.game(),
                trial,
                seed,
                episodes: spec.episodes(),
                steps: spec.steps(),
                pursuer: pair(&r.pursuer),
                evader: r.evader.as_ref().map(pair),
            },
            curve,
        })
    }

    /// The key of trial `trial` of `self.specs[s]` under `seed` (its manifest digest is set
    /// when a folder records it).
    pub(crate) fn unit_key(&self, s: usize, trial: usize, seed: u64) -> UnitKey {
        let spec = &self.specs[s];
        UnitKey {
            name: self.key(s, trial),
            point: self.name.clone(),
            algorithm: spec.algorithm(),
            trial,
            seed,
            config: folder::digest_of(spec.config()),
            manifest: None,
        }
    }

    /// Whether `unit` is trial `trial` of `self.specs[s]` under `seed` (a trial file of
    /// `.partial/`, or one a Ray worker sends back): learner, game, trial, seed, episodes and
    /// steps agree, and the controllers are valid.
    pub(crate) fn check_unit(
        &self,
        s: usize,
        trial: usize,
        seed: u64,
        unit: &TrialUnit,
    ) -> Result<(), String> {
        let spec = &self.specs[s];
        let c = &unit.checkpoint;
        if unit.format != MANIFEST_FORMAT {
            return Err(format!(
                "trial file format {} (this rgfacl writes {MANIFEST_FORMAT})",
                unit.format
            ));
        }
        let want = (
            spec.algorithm(),
            spec.game(),
            trial,
            seed,
            spec.episodes(),
            spec.steps(),
        );
        let got = (c.algorithm, c.game, c.trial, c.seed, c.episodes, c.steps);
        if want != got {
            return Err(format!(
                "it is {} trial {} of game {} (seed {}, {} x {}), expected {} trial {} of game {} (seed {}, {} x {})",
                got.0, got.2, got.1, got.3, got.4, got.5, want.0, want.2, want.1, want.3, want.4,
                want.5
            ));
        }
        let mut want_key = self.unit_key(s, trial, seed);
        match &unit.key {
            Some(k) => {
                want_key.manifest = k.manifest.clone();
                if *k != want_key {
                    return Err(format!(
                        "its key ({} trial {} of `{}`, seed {}, configuration {}) is not that of \
                         {} trial {} of `{}` (seed {}, configuration {})",
                        k.algorithm,
                        k.trial,
                        k.point,
                        k.seed,
                        k.config,
                        want_key.algorithm,
                        want_key.trial,
                        want_key.point,
                        want_key.seed,
                        want_key.config
                    ));
                }
            }
            None => return Err("it holds no key".into()),
        }
        c.validate()
    }
}

/// Train (or, resuming, load) and evaluate one trial of `work.specs[s]`; with a folder, the
/// trained trial is recorded in `.partial/` before it is evaluated.
fn run_job(
    work: &Work<'_>,
    s: usize,
    trial: usize,
    seed: u64,
    folder: Option<&RunFolder>,
    control: &dyn RunControl,
) -> Result<Trained, ExperimentError> {
    let spec = &work.specs[s];
    let key = work.key(s, trial);
    let loaded = match folder {
        Some(f) => f.load_unit(&key, |u| work.check_unit(s, trial, seed, u))?,
        None => None,
    };
    let resumed = loaded.is_some();
    let unit = match loaded {
        Some(u) => {
            for _ in 0..spec.episodes() {
                control.episode_done();
            }
            u
        }
        None => {
            if control.cancelled() {
                return Err(ExperimentError::Interrupted {
                    finished: 0,
                    total: 0,
                });
            }
            let unit = work.train_unit(s, trial, seed, control)?;
            if let Some(f) = folder {
                f.store_unit(&key, &unit)?;
            }
            unit
        }
    };
    // The evaluation games are a function of the controllers, so a resumed trial replays them
    // exactly from its checkpoint.
    let (p, e) = unit.checkpoint.policies();
    // The configured evader of games 1 and 2 (`[evader]`), the game's strategy by default.
    let e = match e {
        Policy::Learned(_) => e,
        _ => spec.evader_policy(),
    };
    let cfg = spec.config().game();
    let evals = work
        .starts
        .iter()
        .map(|&st| evaluate(cfg, &p, &e, st, spec.steps(), work.record_paths))
        .collect();
    Ok(Trained {
        trial,
        checkpoint: unit.checkpoint,
        curve: unit.curve,
        evals,
        resumed,
    })
}

/// Every job of every work item, in parallel; results per work item in (spec, trial) order,
/// whatever the thread count. The first failing job in that order wins, except that an
/// interruption is reported as such, with the count of trials that finished.
pub(crate) fn run_works(
    works: &[Work<'_>],
    seed: u64,
    folder: Option<&RunFolder>,
    control: &dyn RunControl,
) -> Result<Vec<Vec<Trained>>, ExperimentError> {
    crate::control::cap_threads();
    let jobs: Vec<(&Work<'_>, usize, usize)> = works.iter().flat_map(Work::jobs).collect();
    let done = jobs
        .par_iter()
        .map(|&(w, s, t)| run_job(w, s, t, seed, folder, control))
        .collect::<Vec<_>>();
    let is_interrupt = |r: &Result<Trained, ExperimentError>| {
        matches!(r, Err(ExperimentError::Interrupted { .. }))
    };
    if done.iter().any(is_interrupt) {
        if let Some(pos) = done.iter().position(|r| r.is_err() && !is_interrupt(r)) {
            let mut done = done;
            return Err(done
                .swap_remove(pos)
                .err()
                .unwrap_or(ExperimentError::Interrupted {
                    finished: 0,
                    total: 0,
                }));
        }
        return Err(ExperimentError::Interrupted {
            finished: done.iter().filter(|r| r.is_ok()).count(),
            total: done.len(),
        });
    }
    let mut done = done.into_iter();
    works
        .iter()
        .map(|w| {
            done.by_ref()
                .take(w.specs.len() * w.trials)
                .collect::<Result<Vec<_>, _>>()
        })
        .collect()
}

/// The row of an evaluation game of a table, `train` or a figure (no sweep point; the
/// evaluation starts).
fn trial_row(
    method: Method,
    trial: Option<usize>,
    start: (usize, (f64, f64)),
    r: &PlayResult,
) -> GameRow {
    GameRow::of(None, method, StartSet::Evaluation, trial, start, r)
}

/// Rows, trial rows, curves and checkpoints of trained learners: rows in (learner, start)
/// order, trial rows in (learner, trial, start) order. `trained` holds `specs.len()` blocks of
/// trials, one per spec.
fn learner_records(
    specs: &[TrainSpec],
    trained: Vec<Trained>,
    starts: &[(f64, f64)],
    paper: impl Fn(Method, usize) -> Option<super::catalogue::PaperCell>,
    rows: &mut Vec<EvalRow>,
    records: &mut Records,
) {
    let per_spec = trained.len() / specs.len().max(1);
    for (spec, mine) in specs.iter().zip(trained.chunks(per_spec.max(1))) {
        let m: Method = spec.algorithm().into();
        for (i, &st) in starts.iter().enumerate() {
            rows.push(eval_row(
                m,
                st,
                mine.iter().map(|t| &t.evals[i]),
                paper(m, i),
            ));
        }
        for t in mine {
            for (i, &st) in starts.iter().enumerate() {
                records
                    .trials
                    .push(trial_row(m, Some(t.trial), (i, st), &t.evals[i]));
            }
        }
    }
    for t in trained {
        records.curves.extend(t.curve);
        records.checkpoints.push(t.checkpoint);
    }
}

/// Train one learner as `rgfacl train` does; with `out`, write the run folder there
/// (`config.toml` first).
pub fn run_train(
    plan: &TrainPlan,
    out: Option<&Path>,
    control: &dyn RunControl,
) -> Result<TableRun, ExperimentError> {
    let work = Work {
        name: String::new(),
        specs: vec![plan.spec.clone()],
        trials: plan.trials,
        starts: &plan.eval_starts,
        record_paths: false,
        record_curves: true,
    };
    check_work(&[(&work.specs, plan.trials, work.record_paths)])?;
    let run_folder = match out {
        Some(dir) => Some(RunFolder::open(
            dir,
            folder::Manifest::train(plan)?,
            control.folder_mode(),
        )?),
        None => None,
    };
    if let Some(f) = &run_folder {
        folder::write_config(f.dir(), &folder::Header::train(plan), plan.spec.config())?;
    }
    let trained = run_works(
        std::slice::from_ref(&work),
        plan.seed,
        run_folder.as_ref(),
        control,
    )?
    .pop()
    .unwrap_or_default();
    let mut rows = Vec::new();
    let mut records = Records::default();
    learner_records(
        &work.specs,
        trained,
        &plan.eval_starts,
        |_, _| None,
        &mut rows,
        &mut records,
    );
    let spec = &plan.spec;
    let run = TableRun {
        result: TableResult {
            table: None,
            game: spec.game(),
            episodes: spec.episodes(),
            steps: spec.steps(),
            trials: plan.trials,
            seed: plan.seed,
            evader: spec.config().evader.strategy.map(|s| s.name().to_string()),
            rows,
        },
        records,
    };
    if let Some(f) = run_folder {
        folder::write_table_run(f.dir(), &run)?;
        f.complete()?;
    }
    Ok(run)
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
