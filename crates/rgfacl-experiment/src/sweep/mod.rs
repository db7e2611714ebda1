//! `rgfacl sweep`: many run configurations, each trained and scored the same way, one row per
//! (point, learner, start set). The grid file's layout, the output files and every column are
//! described in `docs/sweep.md`.
//!
//! A sweep is a client of the trial engine ([`crate::work`]): a point is the runner's work item
//! `pointNNNN`, whose trials are the runner's jobs, run in the runner's run folder
//! ([`super::folder::RunFolder`]: `manifest.json` first, every finished trial recorded in
//! `.partial/`, the folder policy of `--out`, `--force` and `--resume DIR`, the version check).
//! What is a sweep's own lives here, one concept per module:
//!
//! | module | what |
//! | --- | --- |
//! | [`grid`] | the grid file, its dotted keys, and the checked plan ([`SweepRequest`], [`SweepPlan`]) |
//! | [`rows`] | the summary and per-game rows, and `rows.json` / `rows.csv` ([`SweepRow`], [`GameRow`]) |
//! | [`curve`] | learning curves of a grid: noise-free checkpoints of every trial ([`curve::run_curve`], `rgfacl curve`) |
//! | this module | running a plan through the runner, and the pieces a Ray driver uses ([`open_sweep`], [`train_trial_units`], [`store_trial_unit`]) |
//!
//! **Flow.** [`run_sweep`] opens the folder for the plan (writing `manifest.json`, then
//! `grid.toml`: the resolved grid), runs every trial not yet in `.partial/` (all points' trials
//! in one rayon pool), evaluates each trained pursuer noise-free from the point's evaluation
//! and validation starts, writes `rows.json`, `rows.csv` and `games.csv`, and marks the
//! manifest complete. A killed sweep keeps every trial it finished, including those of the
//! points in flight; `--resume DIR` reruns only the rest.
//!
//! **Determinism.** Trial `k` of every learner at every point is trained with `(seed, k)`
//! ([`crate::trial::train_trial`]), so learners and points are compared on the same training
//! starts and exploration streams (paired comparisons), and a trial is a function of the
//! resolved grid, its point, learner and index alone: the same bytes whatever the thread
//! count, whether it ran in this process, before a `--resume`, or in a Ray worker.

pub mod curve;
pub mod grid;
pub mod rows;

use std::path::Path;

use fuzzy_core::Algorithm;

pub use grid::{
    SweepPlan, SweepPoint, SweepRequest, SweepTarget, DEFAULT_VALIDATION_STARTS, MAX_POINTS,
};
pub use rows::{GameRow, Param, PointResult, StartSet, SweepRow, SweepRun};

use rows::{push_games, summary, Outcome};

use super::catalogue::Method;
use super::error::ExperimentError;
use super::folder::{Manifest, RunFolder, TrialUnit};
use crate::control::{FolderMode, RunControl};
use crate::policy::{evaluate, Policy};
use crate::trial::TrainSpec;
use crate::work::{run_works, Trained, Work};
use pe_sim::output::{write_csv_atomic, write_text_atomic, OutputError};
use pe_value::yardstick::optimal_pursuer_times;
use pe_value::OptimalPlayer;

/// Why a sweep could not be set up, run or written.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The grid file is not valid TOML, or has an unknown or ill-formed entry.
    #[error("grid {location}: {message}")]
    Grid {
        /// `file:line:column`, or the file, or `text`.
        location: String,
        /// What is wrong.
        message: String,
    },
    /// One point's configuration is invalid (an unknown key, a value of the wrong type or out of
    /// range).
    #[error("grid point {index} ({params}): {message}")]
    Point {
        /// The point's index from 0.
        index: usize,
        /// The point's overrides, `key = value, ...`.
        params: String,
        /// What is wrong.
        message: String,
    },
    /// A trial that is not one of this grid's: a point index past the end of the grid, a
    /// learner the grid does not run, a trial index past its trials.
    #[error("no trial {trial} of {algorithm} at point {point} in this grid ({points} points, {trials} trials of {algorithms})")]
    NoSuchTrial {
        /// The point asked for.
        point: usize,
        /// The learner asked for.
        algorithm: Algorithm,
        /// The trial asked for.
        trial: usize,
        /// Points in the grid.
        points: usize,
        /// Trials per learner and point.
        trials: usize,
        /// The grid's learners.
        algorithms: String,
    },
    /// Everything the runner reports: a setting out of range, a failed trial, an
    /// interruption, a folder that holds another run, a file that cannot be written.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
}

impl From<OutputError> for SweepError {
    fn from(e: OutputError) -> Self {
        SweepError::Experiment(e.into())
    }
}

/// One trial of a sweep: the runner's job (point, learner, trial).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrialKey {
    /// The point's index.
    pub point: usize,
    /// The learner.
    pub algorithm: Algorithm,
    /// The trial's index.
    pub trial: usize,
}

impl SweepPlan {
    /// The runner's work items, one per point, evaluated from `starts[point]`.
    fn works<'a>(&self, starts: &'a [Vec<(f64, f64)>]) -> Vec<Work<'a>> {
        let game = self.game();
        self.points
            .iter()
            .zip(starts)
            .enumerate()
            .map(|(i, (p, starts))| Work {
                name: format!("point{i:04}"),
                // The plan's values and the point's configuration were checked by `resolve`.
                specs: self
                    .algorithms
                    .iter()
                    .map(|&a| {
                        TrainSpec::checked(a, game, self.episodes, self.steps, p.config.clone())
                    })
                    .collect(),
                trials: self.trials,
                starts,
                record_paths: false,
                record_curves: false,
            })
            .collect()
    }

    /// The runner's manifest of this sweep: the resolved grid is its configuration.
    fn manifest(&self) -> Manifest {
        let grid = toml::from_str::<toml::Value>(&self.resolved_toml())
            .ok()
            .and_then(|v| serde_json::to_value(v).ok())
            .unwrap_or(serde_json::Value::Null);
        Manifest::sweep("rgfacl sweep --grid grid.toml".into(), self.seed, grid)
    }

    /// Training episodes of the whole sweep (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        let trials = self.len() * self.algorithms.len() * self.trials;
        trials as u64 * self.episodes as u64
    }

    /// `key`'s learner index, after checking that the grid has that trial.
    fn spec_index(&self, key: TrialKey) -> Result<usize, SweepError> {
        let s = self.algorithms.iter().position(|&a| a == key.algorithm);
        match s {
            Some(s) if key.point < self.len() && key.trial < self.trials => Ok(s),
            _ => Err(SweepError::NoSuchTrial {
                point: key.point,
                algorithm: key.algorithm,
                trial: key.trial,
                points: self.len(),
                trials: self.trials,
                algorithms: self
                    .algorithms
                    .iter()
                    .map(|a| a.name())
                    .collect::<Vec<_>>()
                    .join(", "),
            }),
        }
    }
}

/// Open `out` for the plan under `mode` (the runner's folder policy: a new folder, `--force`,
/// or `--resume`), writing `manifest.json` and then `grid.toml`; returns the folder and the
/// trials it does not hold yet, in (point, learner, trial) order.
pub fn open_sweep(
    plan: &SweepPlan,
    out: &Path,
    mode: FolderMode,
) -> Result<(RunFolder, Vec<TrialKey>), SweepError> {
    let folder = RunFolder::open(out, plan.manifest(), mode)?;
    write_text_atomic(&out.join("grid.toml"), &plan.resolved_toml())?;
    let no_starts: Vec<Vec<(f64, f64)>> = vec![Vec::new(); plan.len()];
    let mut todo = Vec::new();
    for (point, w) in plan.works(&no_starts).iter().enumerate() {
        for (s, &algorithm) in plan.algorithms.iter().enumerate() {
            for trial in 0..plan.trials {
                if !folder.has_unit(&w.key(s, trial)) {
                    todo.push(TrialKey {
                        point,
                        algorithm,
                        trial,
                    });
                }
            }
        }
    }
    Ok((folder, todo))
}

/// Train trials of the plan (those of one point and learner together, in lockstep), with no
/// folder involved (a Ray worker's task), and return their trial files' JSON texts in the order of `keys`, which
/// [`store_trial_unit`] records. Every key is checked before any trial runs.
pub fn train_trial_units(
    plan: &SweepPlan,
    keys: &[TrialKey],
    control: &dyn RunControl,
) -> Result<Vec<String>, SweepError> {
    let specs = keys
        .iter()
        .map(|&k| plan.spec_index(k))
        .collect::<Result<Vec<_>, _>>()?;
    let no_starts: Vec<Vec<(f64, f64)>> = vec![Vec::new(); plan.len()];
    let works = plan.works(&no_starts);
    // The keys of one point and learner are trained together, in lockstep
    // (`crate::work::Work::train_units`: each trial as `train_trial` trains it).
    let mut groups: std::collections::BTreeMap<(usize, usize), Vec<usize>> = Default::default();
    for (i, (k, &s)) in keys.iter().zip(&specs).enumerate() {
        groups.entry((k.point, s)).or_default().push(i);
    }
    let mut texts: Vec<Option<Result<String, SweepError>>> = keys.iter().map(|_| None).collect();
    for ((point, s), idx) in groups {
        let trials: Vec<usize> = idx.iter().map(|&i| keys[i].trial).collect();
        let units = works[point].train_units(s, &trials, plan.seed, control);
        for (&i, u) in idx.iter().zip(units) {
            texts[i] = Some(u.map(|u| u.to_json()).map_err(SweepError::from));
        }
    }
    texts
        .into_iter()
        .map(|t| t.expect("every key is trained"))
        .collect()
}

/// Record a trial file's text (from [`train_trial_units`], e.g. in a Ray worker) in the sweep
/// folder `out` that [`open_sweep`] opened for this plan, after checking that it is that trial.
pub fn store_trial_unit(
    plan: &SweepPlan,
    out: &Path,
    key: TrialKey,
    text: &str,
) -> Result<(), SweepError> {
    let s = plan.spec_index(key)?;
    let folder = RunFolder::attach(out, plan.manifest())?;
    let no_starts: Vec<Vec<(f64, f64)>> = vec![Vec::new(); plan.len()];
    let works = plan.works(&no_starts);
    let w = &works[key.point];
    let name = w.key(s, key.trial);
    let bad = |message: String| ExperimentError::Checkpoint {
        path: out.join(format!("{name} (from a worker)")),
        message,
    };
    let unit = TrialUnit::from_json(text).map_err(|e| bad(e.to_string()))?;
    w.check_unit(s, key.trial, plan.seed, &unit)
        .map_err(|e| bad(e.to_string()))?;
    folder.store_unit(&name, &unit)?;
    Ok(())
}

/// Run the sweep into `out` under the folder policy `mode`: open the folder
/// ([`open_sweep`]), train every trial not yet recorded (all points' trials in one rayon pool,
/// each recorded in `.partial/` as it finishes), evaluate, write `rows.json`, `rows.csv` and
/// `games.csv`, and mark the run complete. `control` is told of every training episode (a
/// recorded trial counts its episodes at once) and can stop the sweep between episodes: the
/// finished trials stay, `--resume DIR` continues ([`ExperimentError::Interrupted`]).
pub fn run_sweep(
    plan: &SweepPlan,
    out: &Path,
    mode: FolderMode,
    control: &dyn RunControl,
) -> Result<SweepRun, SweepError> {
    // The optimal pursuer's times first: a grid not cached is solved before any training.
    let optimal = optimal_times(plan, control)?;
    let (folder, _) = open_sweep(plan, out, mode)?;
    let starts: Vec<Vec<(f64, f64)>> = (0..plan.len()).map(|i| plan.scoring_starts(i)).collect();
    let works = plan.works(&starts);
    let trained = run_works(&works, plan.seed, Some(&folder), control)?;
    let run = SweepRun {
        points: trained
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let opt = optimal.as_ref().map(|o| o[i].as_slice());
                point_result(plan, i, &starts[i], t, opt)
            })
            .collect(),
        resumed_trials: trained.iter().flatten().filter(|t| t.resumed).count(),
    };
    write_text_atomic(&out.join("rows.json"), &run.rows_json())?;
    write_text_atomic(&out.join("rows.csv"), &run.rows_csv(&plan.axes))?;
    write_csv_atomic(
        &out.join("games.csv"),
        run.points.iter().flat_map(|p| p.games.iter()),
    )?;
    folder.complete()?;
    Ok(run)
}

/// The optimal pursuer's capture time from every scoring start of every point
/// (`[sweep] optimal_level`; `None` without it): the pursuer steering on the level's
/// upper-value grid (read from the default cache, or solved there first) against the point's
/// evader law, noise-free, for at most the sweep's `steps`. Points with the same game share a
/// grid. `control` can stop a solve.
pub fn optimal_times(
    plan: &SweepPlan,
    control: &dyn RunControl,
) -> Result<Option<Vec<Vec<Option<f64>>>>, SweepError> {
    let Some(level) = plan.optimal_level else {
        return Ok(None);
    };
    let dir = pe_value::store::default_dir();
    let law = plan.game().evader_strategy();
    // Points with the same game share one player (one grid read or solved).
    let mut players: Vec<(&pe_sim::config::GameConfig, OptimalPlayer)> = Vec::new();
    let mut out = Vec::with_capacity(plan.len());
    for (i, p) in plan.points.iter().enumerate() {
        let game = p.config.game();
        let player = match players.iter().find(|(g, _)| *g == &**game) {
            Some((_, pl)) => pl.clone(),
            None => {
                let pl = OptimalPlayer::load(
                    game,
                    pe_sim::game::Side::Pursuer,
                    level,
                    dir.as_deref(),
                    &mut |_, _| !control.cancelled(),
                )
                .map_err(ExperimentError::from)?;
                players.push((game, pl.clone()));
                pl
            }
        };
        out.push(optimal_pursuer_times(
            game,
            &player,
            law,
            &plan.scoring_starts(i),
            plan.steps,
        ));
    }
    Ok(Some(out))
}

/// Point `index`'s rows and games: the classical pursuer once, then every learner's trials
/// (`trained`, in learner then trial order), on the evaluation starts and then the
/// validation starts (`starts` holds both, in that order). `optimal`: the optimal pursuer's
/// time from each of `starts` ([`optimal_times`]), for the rows' ratios.
fn point_result(
    plan: &SweepPlan,
    index: usize,
    starts: &[(f64, f64)],
    trained: &[Trained],
    optimal: Option<&[Option<f64>]>,
) -> PointResult {
    let cap = plan.steps as f64 * plan.points[index].config.game.dt;
    let cfg = &plan.points[index].config;
    let game = plan.game();
    let n_eval = plan.eval_starts().len();
    let (eval, val) = starts.split_at(n_eval);
    let sets = [(StartSet::Evaluation, eval), (StartSet::Validation, val)];
    let opt_of = |set: StartSet| {
        optimal.map(|o| match set {
            StartSet::Evaluation => &o[..n_eval],
            StartSet::Validation => &o[n_eval..],
        })
    };
    let mut rows = Vec::new();
    let mut games = Vec::new();
    let cp = Policy::Strategy(game.pursuer_strategy());
    let ce = Policy::Strategy(game.evader_strategy());
    for (set, starts) in sets {
        let per_trial = [starts
            .iter()
            .map(|&s| Outcome::from(&evaluate(cfg.game(), &cp, &ce, s, plan.steps, false)))
            .collect::<Vec<_>>()];
        rows.push(summary("classical", set, &per_trial, opt_of(set), cap));
        push_games(
            &mut games,
            index,
            Method::Classical,
            set,
            starts,
            &per_trial,
            true,
        );
    }
    for (a, mine) in plan.algorithms.iter().zip(trained.chunks(plan.trials)) {
        let mut offset = 0;
        for (set, starts) in sets {
            let per_trial: Vec<Vec<Outcome>> = mine
                .iter()
                .map(|t| {
                    t.evals[offset..offset + starts.len()]
                        .iter()
                        .map(Outcome::from)
                        .collect()
                })
                .collect();
            offset += starts.len();
            rows.push(summary(a.name(), set, &per_trial, opt_of(set), cap));
            push_games(
                &mut games,
                index,
                (*a).into(),
                set,
                starts,
                &per_trial,
                false,
            );
        }
    }
    PointResult {
        point: index,
        params: plan.points[index].params.clone(),
        rows,
        games,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plan of a grid file's text (shared with the submodules' tests).
    pub(super) fn plan(text: &str) -> SweepPlan {
        SweepRequest {
            text: text.into(),
            ..Default::default()
        }
        .resolve()
        .unwrap()
    }

    fn scratch(name: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("pe-sim-sweep-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    const GRID: &str = "[sweep]\ngame = 1\nalgorithms = [\"qlfis\", \"rgfacl\"]\nepisodes = 2\nsteps = 40\ntrials = 3\nvalidation_starts = 2\n[grid]\n\"learner.gamma\" = [0.8, 0.9]\n";

    #[test]
    fn a_sweep_is_thread_count_independent_and_has_its_rows() {
        let plan = plan(GRID);
        let (a, b) = (scratch("t1"), scratch("t2"));
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let ra = one
            .install(|| run_sweep(&plan, &a, FolderMode::New, &|| {}))
            .unwrap();
        let rb = run_sweep(&plan, &b, FolderMode::New, &|| {}).unwrap();
        assert_eq!(ra, rb);
        for f in ["rows.json", "rows.csv", "games.csv", "grid.toml"] {
            assert_eq!(
                std::fs::read(a.join(f)).unwrap(),
                std::fs::read(b.join(f)).unwrap(),
                "{f}"
            );
        }
        let p = &ra.points[1];
        assert_eq!(p.rows.len(), 6);
        assert_eq!(p.rows[2].algorithm, "qlfis");
        assert_eq!(p.rows[2].trial_captures.len(), 3);
        let per_set = plan.eval_starts().len() + 2;
        assert_eq!(p.games.len(), per_set + 2 * 3 * per_set);
        assert!(
            !a.join(".partial").exists(),
            "a complete run drops .partial/"
        );
        for d in [a, b] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }

    #[test]
    fn a_cancelled_sweep_keeps_nothing_half_done_and_resumes() {
        let plan = plan(GRID);
        let out = scratch("cancel");
        let flag = std::sync::atomic::AtomicBool::new(true);
        let nothing = || {};
        let stop = crate::control::Control::new(&nothing).with_cancel(&flag);
        assert!(matches!(
            run_sweep(&plan, &out, FolderMode::New, &stop),
            Err(SweepError::Experiment(ExperimentError::Interrupted { .. }))
        ));
        assert!(!out.join("rows.json").exists());
        let done = run_sweep(&plan, &out, FolderMode::Resume, &|| {}).unwrap();
        assert_eq!(done.points.len(), 2);
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn a_trial_record_is_checked_against_its_name_and_the_run_on_resume() {
        let plan = plan(GRID);
        let out = scratch("records");
        let (_, todo) = open_sweep(&plan, &out, FolderMode::New).unwrap();
        // Record point 0's qlfis trials 0 and 1 and point 1's qlfis trial 0, as an interrupted
        // attempt would have.
        let keys: Vec<TrialKey> = todo
            .iter()
            .copied()
            .filter(|k| k.algorithm == fuzzy_core::Algorithm::Qlfis && k.trial < 2)
            .filter(|k| k.point == 0 || k.trial == 0)
            .collect();
        assert_eq!(keys.len(), 3);
        let texts = train_trial_units(&plan, &keys, &|| {}).unwrap();
        for (&k, text) in keys.iter().zip(&texts) {
            store_trial_unit(&plan, &out, k, text).unwrap();
        }
        let partial = out.join(crate::folder::PARTIAL_DIR);
        let file = |n: &str| partial.join(format!("{n}.json"));
        let t00 = std::fs::read(file("point0000__qlfis_trial00")).unwrap();
        let t01 = std::fs::read(file("point0000__qlfis_trial01")).unwrap();
        let p1 = std::fs::read(file("point0001__qlfis_trial00")).unwrap();
        let strip_key = {
            let mut v: serde_json::Value = serde_json::from_slice(&t00).unwrap();
            v.as_object_mut().unwrap().remove("key");
            serde_json::to_vec(&v).unwrap()
        };
        let other_run = {
            let mut v: serde_json::Value = serde_json::from_slice(&t00).unwrap();
            v["key"]["manifest"] = "0000000000000000".into();
            serde_json::to_vec(&v).unwrap()
        };
        for (what, bytes, needle) in [
            ("trial 01's file", &t01, "not of `point0000__qlfis_trial00`"),
            ("point 1's file", &p1, "not of `point0000__qlfis_trial00`"),
            ("no key", &strip_key, "holds no key"),
            ("another run's", &other_run, "another run"),
        ] {
            std::fs::write(file("point0000__qlfis_trial00"), bytes).unwrap();
            let e = run_sweep(&plan, &out, FolderMode::Resume, &|| {})
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("point0000__qlfis_trial00.json") && e.contains(needle),
                "{what}: {e}"
            );
        }
        // The right file again: resumed, and the rows are those of an uninterrupted sweep.
        std::fs::write(file("point0000__qlfis_trial00"), &t00).unwrap();
        let resumed = run_sweep(&plan, &out, FolderMode::Resume, &|| {}).unwrap();
        // The refused attempts trained and recorded the other nine trials before they failed.
        assert_eq!(resumed.resumed_trials, 12);
        let fresh = scratch("records-fresh");
        run_sweep(&plan, &fresh, FolderMode::New, &|| {}).unwrap();
        assert_eq!(
            std::fs::read(out.join("rows.json")).unwrap(),
            std::fs::read(fresh.join("rows.json")).unwrap()
        );
        for d in [out, fresh] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }

    #[test]
    fn force_clears_only_a_run_folder_or_an_empty_one() {
        let plan = plan(GRID);
        let out = scratch("force");
        std::fs::create_dir_all(out.join("sub")).unwrap();
        std::fs::write(out.join("thesis.txt"), "mine").unwrap();
        std::fs::write(out.join("sub").join("data.csv"), "1,2").unwrap();
        let e = open_sweep(&plan, &out, FolderMode::Force)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("no manifest.json") && e.contains(&out.display().to_string()),
            "{e}"
        );
        assert_eq!(
            std::fs::read_to_string(out.join("thesis.txt")).unwrap(),
            "mine"
        );
        assert!(out.join("sub").join("data.csv").is_file());
        // An empty folder, and a folder of another run, are cleared.
        let empty = scratch("force-empty");
        std::fs::create_dir_all(&empty).unwrap();
        open_sweep(&plan, &empty, FolderMode::Force).unwrap();
        let other = plan_with_seed(2);
        open_sweep(&other, &empty, FolderMode::Force).unwrap();
        for d in [out, empty] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }

    fn plan_with_seed(seed: u64) -> SweepPlan {
        SweepRequest {
            text: GRID.into(),
            seed: Some(seed),
            ..Default::default()
        }
        .resolve()
        .unwrap()
    }

    #[test]
    fn trials_trained_elsewhere_and_stored_give_the_same_bytes() {
        let plan = plan(GRID);
        let (local, remote) = (scratch("local"), scratch("remote"));
        run_sweep(&plan, &local, FolderMode::New, &|| {}).unwrap();
        let (_, todo) = open_sweep(&plan, &remote, FolderMode::New).unwrap();
        assert_eq!(todo.len(), 2 * 2 * 3);
        // In tasks of 1, 2 and the rest, as the Ray driver may batch them.
        let (one, rest) = todo.split_at(1);
        let (two, rest) = rest.split_at(2);
        for keys in [one, two, rest] {
            let texts = train_trial_units(&plan, keys, &|| {}).unwrap();
            assert_eq!(texts.len(), keys.len());
            for (&k, text) in keys.iter().zip(&texts) {
                store_trial_unit(&plan, &remote, k, text).unwrap();
            }
        }
        // A trial stored under another key is refused, naming what it is.
        let k0 = todo[0];
        let text = train_trial_units(&plan, &[k0], &|| {}).unwrap().remove(0);
        let wrong = TrialKey { trial: 1, ..k0 };
        let e = store_trial_unit(&plan, &remote, wrong, &text).unwrap_err();
        assert!(e.to_string().contains("expected"), "{e}");
        // A bad key anywhere in a task is refused before anything trains.
        let e = train_trial_units(&plan, &[k0, TrialKey { point: 2, ..k0 }], &|| {}).unwrap_err();
        assert!(matches!(e, SweepError::NoSuchTrial { .. }), "{e}");
        let (_, left) = open_sweep(&plan, &remote, FolderMode::Resume).unwrap();
        assert!(left.is_empty());
        run_sweep(&plan, &remote, FolderMode::Resume, &|| {}).unwrap();
        for f in [
            "rows.json",
            "rows.csv",
            "games.csv",
            "grid.toml",
            "manifest.json",
        ] {
            assert_eq!(
                std::fs::read(local.join(f)).unwrap(),
                std::fs::read(remote.join(f)).unwrap(),
                "{f}"
            );
        }
        for d in [local, remote] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }
}
