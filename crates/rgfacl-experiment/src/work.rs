//! The trial engine every runner shares: a `Work` is one list of jobs (one trained and
//! evaluated trial each) run in parallel with rayon, written to the run folder's `.partial/`
//! as each finishes, and collected in job order, so nothing depends on the thread count.

use rayon::prelude::*;

use crate::catalogue::Method;
use crate::control::RunControl;
use crate::error::ExperimentError;
use crate::folder;
use crate::folder::{RunFolder, TrialUnit, UnitError, UnitKey, MANIFEST_FORMAT};
use crate::policy::{evaluate, Policy};
use crate::records::CHECKPOINT_VERSION;
use crate::records::{ActorCriticFis, Checkpoint, CurveRow, GameRow, Records, StartSet};
use crate::results::{eval_row, EvalRow};
use crate::trial::lockstep::{train_group, train_group_each, LANES};
use crate::trial::{train_trial, TrainError, TrainSpec, TrialResult};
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
    /// The jobs: for each spec, its trials in one contiguous group per thread trained in
    /// lockstep ([`train_group`], lanes refilled from the group as trials finish) when every
    /// group has at least [`LANES`] trials, else one by one; in (spec, trial) order.
    /// `RGFACL_LOCKSTEP=0` in the environment trains every trial one by one (the scalar
    /// reference; the same bytes).
    fn jobs(&self, threads: usize) -> Vec<(&Self, usize, Vec<usize>)> {
        let lockstep = std::env::var("RGFACL_LOCKSTEP").map_or(true, |v| v.trim() != "0");
        let threads = threads.max(1);
        let mut jobs = Vec::new();
        for s in 0..self.specs.len() {
            if lockstep && self.trials >= LANES * threads {
                let chunk = self.trials.div_ceil(threads);
                let all: Vec<usize> = (0..self.trials).collect();
                jobs.extend(all.chunks(chunk).map(|g| (self, s, g.to_vec())));
            } else {
                jobs.extend((0..self.trials).map(|t| (self, s, vec![t])));
            }
        }
        jobs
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
    #[cfg(test)]
    pub(crate) fn train_unit(
        &self,
        s: usize,
        trial: usize,
        seed: u64,
        control: &dyn RunControl,
    ) -> Result<TrialUnit, ExperimentError> {
        self.unit_of(
            s,
            trial,
            seed,
            train_trial(&self.specs[s], seed, trial, control),
        )
    }

    /// [`Work::train_unit`] for each of `trials` (several: in lockstep, [`train_group`]), in
    /// order.
    pub(crate) fn train_units(
        &self,
        s: usize,
        trials: &[usize],
        seed: u64,
        control: &dyn RunControl,
    ) -> Vec<Result<TrialUnit, ExperimentError>> {
        let results = match trials {
            [t] => vec![train_trial(&self.specs[s], seed, *t, control)],
            _ => train_group::<LANES>(&self.specs[s], seed, trials, control),
        };
        trials
            .iter()
            .zip(results)
            .map(|(&t, r)| self.unit_of(s, t, seed, r))
            .collect()
    }

    /// The trial unit of trial `trial` of `self.specs[s]` from its training result.
    fn unit_of(
        &self,
        s: usize,
        trial: usize,
        seed: u64,
        r: Result<TrialResult, TrainError>,
    ) -> Result<TrialUnit, ExperimentError> {
        let spec = &self.specs[s];
        let r = r.map_err(|source| match source {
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
    ) -> Result<(), UnitError> {
        let spec = &self.specs[s];
        let c = &unit.checkpoint;
        if unit.format != MANIFEST_FORMAT {
            return Err(UnitError::Format { found: unit.format });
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
            return Err(UnitError::OtherTrial { got, want });
        }
        let mut want_key = self.unit_key(s, trial, seed);
        match &unit.key {
            Some(k) => {
                want_key.manifest = k.manifest.clone();
                if *k != want_key {
                    return Err(UnitError::OtherKey {
                        found: Box::new(k.clone()),
                        want: Box::new(want_key),
                    });
                }
            }
            None => return Err(UnitError::NoKey),
        }
        Ok(c.validate()?)
    }
}

/// Train (or, resuming, load) and evaluate trials `trials` of `work.specs[s]`, those to train
/// in lockstep when there are several ([`train_group`]: each trial exactly as
/// [`train_trial`] trains it); with a folder, each trained trial is recorded in `.partial/`
/// before it is evaluated. One result per trial, in order.
fn run_group(
    work: &Work<'_>,
    s: usize,
    trials: &[usize],
    seed: u64,
    folder: Option<&RunFolder>,
    control: &dyn RunControl,
) -> Vec<Result<Trained, ExperimentError>> {
    let spec = &work.specs[s];
    let mut out: Vec<Option<Result<Trained, ExperimentError>>> =
        trials.iter().map(|_| None).collect();
    let mut to_train = Vec::new();
    for (i, &trial) in trials.iter().enumerate() {
        let key = work.key(s, trial);
        let loaded = match folder {
            Some(f) => f.load_unit(&key, |u| work.check_unit(s, trial, seed, u)),
            None => Ok(None),
        };
        match loaded {
            Err(e) => out[i] = Some(Err(e)),
            Ok(Some(u)) => {
                for _ in 0..spec.episodes() {
                    control.episode_done();
                }
                out[i] = Some(Ok(evaluate_unit(work, s, trial, u, true)));
            }
            Ok(None) => to_train.push(i),
        }
    }
    if !to_train.is_empty() {
        if control.cancelled() {
            for &i in &to_train {
                out[i] = Some(Err(ExperimentError::Interrupted {
                    finished: 0,
                    total: 0,
                }));
            }
        } else {
            let ts: Vec<usize> = to_train.iter().map(|&i| trials[i]).collect();
            // Each trial is kept in `.partial/` as soon as it is trained, while the group's
            // other trials still train.
            let mut finish = |j: usize, r: Result<TrialResult, TrainError>| {
                let (i, trial) = (to_train[j], ts[j]);
                let done = work.unit_of(s, trial, seed, r).and_then(|unit| {
                    if let Some(f) = folder {
                        f.store_unit(&work.key(s, trial), &unit)?;
                    }
                    Ok(evaluate_unit(work, s, trial, unit, false))
                });
                out[i] = Some(done);
            };
            match ts.as_slice() {
                [t] => finish(0, train_trial(spec, seed, *t, control)),
                _ => train_group_each::<LANES>(spec, seed, &ts, control, &mut finish),
            }
        }
    }
    out.into_iter()
        .map(|r| r.expect("every trial has a result"))
        .collect()
}

/// Evaluate a trained (or resumed) trial from every start of the work.
fn evaluate_unit(
    work: &Work<'_>,
    s: usize,
    trial: usize,
    unit: TrialUnit,
    resumed: bool,
) -> Trained {
    let spec = &work.specs[s];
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
    Trained {
        trial,
        checkpoint: unit.checkpoint,
        curve: unit.curve,
        evals,
        resumed,
    }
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
    let threads = rayon::current_num_threads();
    let jobs: Vec<(&Work<'_>, usize, Vec<usize>)> =
        works.iter().flat_map(|w| w.jobs(threads)).collect();
    let done = jobs
        .par_iter()
        .map(|(w, s, ts)| run_group(w, *s, ts, seed, folder, control))
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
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
pub(crate) fn trial_row(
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
pub(crate) fn learner_records(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run_config::RunConfig;
    use fuzzy_core::Algorithm;
    use pe_sim::paper::PaperGame;

    /// The runner's lane groups train every trial as `train_unit` (the scalar path) does, on
    /// any thread count: one group per spec (lanes refilled) on 1 thread, all one by one on
    /// 3 threads (too few trials for 3 groups of 8).
    #[test]
    fn lane_groups_train_and_evaluate_as_the_scalar_path() {
        let mut cfg = RunConfig::default();
        cfg.starts.min_distance = 1.0;
        cfg.starts.max_distance = 3.0;
        let specs = [Algorithm::Rgfacl, Algorithm::Facl]
            .map(|a| TrainSpec::new(a, PaperGame::Two, 2, 60, cfg.clone()).unwrap())
            .to_vec();
        let starts = [(-3.0, 2.0)];
        let work = Work {
            name: "w".into(),
            specs,
            trials: 2 * LANES + 3,
            starts: &starts,
            record_paths: false,
            record_curves: true,
        };
        let print = |t: &Trained| {
            (
                serde_json::to_string(&t.checkpoint).unwrap(),
                serde_json::to_string(&t.curve).unwrap(),
                format!("{:?}", t.evals),
            )
        };
        let want: Vec<_> = (0..2)
            .flat_map(|s| (0..work.trials).map(move |t| (s, t)))
            .map(|(s, t)| {
                let unit = work.train_unit(s, t, 4, &|| {}).unwrap();
                print(&evaluate_unit(&work, s, t, unit, false))
            })
            .collect();
        for threads in [1, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let groups = pool.install(|| work.jobs(rayon::current_num_threads()));
            let grouped = groups.iter().filter(|(_, _, ts)| ts.len() > 1).count();
            assert_eq!(grouped, if threads == 1 { 2 } else { 0 });
            let got = pool.install(|| run_works(std::slice::from_ref(&work), 4, None, &|| {}));
            let got: Vec<_> = got.unwrap().remove(0).iter().map(print).collect();
            assert_eq!(got, want, "{threads} threads");
        }
    }
}
