//! Learning curves of a sweep's grid (`rgfacl curve`): every trial of every point and learner
//! is trained once, and its pursuer is played noise-free from the point's validation starts
//! after every `every` episodes (and before the first), against the point's evader law. Each
//! checkpoint gives a row: the games captured and the mean ratio to the optimal pursuer's time
//! ([`super::optimal_times`], when the grid sets `[sweep] optimal_level`).
//!
//! Watching a trial changes nothing ([`crate::trial::train_trial_observed`]): the pursuer at
//! checkpoint `e` of a 3000-episode curve is the pursuer a trial of `e` episodes ends with, so
//! one run gives what a sweep at every episode count would.

use rayon::prelude::*;
use serde::Serialize;

use fuzzy_core::Algorithm;

use super::rows::mean_ratio_to_optimal;
use super::{optimal_times, SweepError, SweepPlan};
use crate::control::RunControl;
use crate::error::ExperimentError;
use crate::policy::{evaluate, Policy};
use crate::trial::{train_trial_observed, validation_starts, TrainError, TrainSpec};

/// The most checkpoints one curve may have per trial (a typo guard on `every`).
pub const MAX_CHECKPOINTS: usize = 10_000;

/// One checkpoint of one trial: a row of `curve.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckpointRow {
    /// The point's index in the grid.
    pub point: usize,
    /// The learner.
    pub algorithm: Algorithm,
    /// The trial's index.
    pub trial: usize,
    /// Training episodes done.
    pub episode: usize,
    /// Validation games played (one per start).
    pub games: usize,
    /// Games captured within the sweep's `steps`.
    pub captures: usize,
    /// Mean capture time of the captured games (s); empty without any.
    pub mean_capture_time: Option<f64>,
    /// Mean ratio to the optimal pursuer's time (a miss counts at the cap); empty without
    /// `[sweep] optimal_level`.
    pub ratio_to_optimal: Option<f64>,
}

/// The curve of every trial of `plan` (points, learners, trials, in that order, each trial's
/// checkpoints in episode order), evaluated after every `every` episodes. The trials run in
/// rayon's pool; the rows are the same whatever its size. `control` is told of every episode
/// and can stop the run ([`ExperimentError::Interrupted`]); nothing is written here.
pub fn run_curve(
    plan: &SweepPlan,
    every: usize,
    control: &dyn RunControl,
) -> Result<Vec<CheckpointRow>, SweepError> {
    if every == 0 || plan.episodes / every > MAX_CHECKPOINTS {
        return Err(ExperimentError::Invalid {
            what: "every",
            expected: "a whole number of episodes >= 1, with at most 10000 checkpoints",
            found: every.to_string(),
        }
        .into());
    }
    let optimal = optimal_times(plan, control)?;
    let n_eval = plan.eval_starts().len();
    let game = plan.game();
    let cap_of = |p: usize| plan.steps as f64 * plan.points[p].config.game.dt;
    let mut jobs = Vec::new();
    for p in 0..plan.len() {
        for &a in &plan.algorithms {
            for t in 0..plan.trials {
                jobs.push((p, a, t));
            }
        }
    }
    let law = Policy::Strategy(game.evader_strategy());
    let out: Vec<Result<Vec<CheckpointRow>, SweepError>> = jobs
        .par_iter()
        .map(|&(p, a, t)| {
            let cfg = &plan.points[p].config;
            let starts = validation_starts(cfg, plan.validation_starts);
            let opt = optimal.as_ref().map(|o| &o[p][n_eval..]);
            let spec = TrainSpec::checked(a, game, plan.episodes, plan.steps, cfg.clone());
            let mut rows = Vec::new();
            let mut watch = |episode: usize, actor: &fuzzy_core::Fis| {
                let pursuer = Policy::Learned(actor.clone());
                let times: Vec<Option<f64>> = starts
                    .iter()
                    .map(|&s| {
                        evaluate(cfg.game(), &pursuer, &law, s, plan.steps, false).capture_time
                    })
                    .collect();
                let hit: Vec<f64> = times.iter().flatten().copied().collect();
                let ratio = opt.map(|o| mean_ratio_to_optimal(times.iter().copied(), o, cap_of(p)));
                rows.push(CheckpointRow {
                    point: p,
                    algorithm: a,
                    trial: t,
                    episode,
                    games: times.len(),
                    captures: hit.len(),
                    mean_capture_time: (!hit.is_empty())
                        .then(|| hit.iter().sum::<f64>() / hit.len() as f64),
                    ratio_to_optimal: ratio,
                });
            };
            train_trial_observed(&spec, plan.seed, t, control, every, &mut watch).map_err(
                |source| match source {
                    TrainError::Interrupted => ExperimentError::Interrupted {
                        finished: 0,
                        total: 0,
                    },
                    source => ExperimentError::Trial {
                        within: format!("point{p:04}"),
                        algorithm: a,
                        trial: t,
                        source,
                    },
                },
            )?;
            Ok(rows)
        })
        .collect();
    let mut rows = Vec::new();
    for r in out {
        rows.extend(r?);
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::super::tests::plan;
    use super::*;

    #[test]
    fn a_checkpoint_is_the_pursuer_a_shorter_trial_ends_with() {
        let long = plan("[sweep]\ngame = 1\nalgorithms = [\"rgfacl\"]\nepisodes = 6\nsteps = 200\ntrials = 2\nvalidation_starts = 3\n");
        let short = plan("[sweep]\ngame = 1\nalgorithms = [\"rgfacl\"]\nepisodes = 4\nsteps = 200\ntrials = 2\nvalidation_starts = 3\n");
        let a = run_curve(&long, 4, &|| {}).unwrap();
        let b = run_curve(&short, 4, &|| {}).unwrap();
        // Checkpoints 0, 4, 6 per trial, and 0, 4 for the shorter run.
        assert_eq!(
            a.iter().map(|r| (r.trial, r.episode)).collect::<Vec<_>>(),
            [(0, 0), (0, 4), (0, 6), (1, 0), (1, 4), (1, 6)]
        );
        for (x, y) in a.iter().filter(|r| r.episode <= 4).zip(&b) {
            assert_eq!(x, y);
        }
        assert!(a
            .iter()
            .all(|r| r.games == 3 && r.ratio_to_optimal.is_none()));
        // No checkpoints is an error, not a silent empty curve.
        let err = run_curve(&long, 0, &|| {}).unwrap_err().to_string();
        assert!(err.contains("every"), "{err}");
    }
}
