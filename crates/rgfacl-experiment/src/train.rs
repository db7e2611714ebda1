//! `train`: one learner on one game, N independent trials, each trained pursuer evaluated
//! noise-free from the evaluation starts; with an output folder, the run folder.
//!
//! [`TrainRequest`] holds what the caller said (`None`: the default), [`TrainRequest::resolve`]
//! fills the defaults and checks everything once into a [`TrainPlan`], and [`run_train`] runs
//! it. Defaults: RGFACL; game 2; 200 episodes; the game's episode length; 20 trials; seed 1;
//! the game's paper starts. A configured optimal evader (`[evader] strategy = "optimal"`) has
//! its starts checked against its grid level before the grid is read or solved.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use fuzzy_core::Algorithm;
use pe_sim::game::Side;
use pe_sim::paper::PaperGame;

use crate::control::RunControl;
use crate::error::ExperimentError;
use crate::folder::{self, RunFolder};
use crate::limits::{
    at_most, check_start, check_work, count_in, Sealed, DEFAULT_SEED, MAX_EPISODES,
    MAX_EVAL_STARTS, MAX_STEPS, MAX_TRIALS,
};
use crate::play::check_optimal;
use crate::records::Records;
use crate::results::{TableResult, TableRun};
use crate::run_config::RunConfig;
use crate::trial::TrainSpec;
use crate::work::{learner_records, run_works, Work};

/// `train`'s learner when none is given.
pub const DEFAULT_ALGORITHM: Algorithm = Algorithm::Rgfacl;
/// `train`'s game when none is given.
pub const DEFAULT_TRAIN_GAME: PaperGame = PaperGame::Two;
/// `train`'s episodes per trial when none is given.
pub const DEFAULT_EPISODES: usize = 200;
/// `train`'s trials when none is given (the paper's 20).
pub const DEFAULT_TRIALS: usize = 20;

/// What `train` runs: one learner on one game, `trials` independent trials, each trained
/// pursuer evaluated (noise-free) from every evaluation start. `None` fields take the
/// defaults of the module table.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TrainRequest {
    /// The learner.
    pub algorithm: Option<Algorithm>,
    /// The game (game 3: the learned pursuer is evaluated against the learned evader).
    pub game: Option<PaperGame>,
    /// Episodes per trial.
    pub episodes: Option<usize>,
    /// Steps per episode, and the evaluation game's limit.
    pub steps: Option<usize>,
    /// Independent trials.
    pub trials: Option<usize>,
    /// The run seed.
    pub seed: Option<u64>,
    /// Evader starts of the evaluation games.
    pub eval_starts: Option<Vec<(f64, f64)>>,
    /// The run configuration.
    pub config: RunConfig,
}

/// A checked [`TrainRequest`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrainPlan {
    /// What each trial trains.
    pub spec: TrainSpec,
    /// Independent trials.
    pub trials: usize,
    /// The run seed.
    pub seed: u64,
    /// Evader starts of the evaluation games.
    pub eval_starts: Vec<(f64, f64)>,
    _sealed: Sealed,
}

impl TrainRequest {
    /// Fill the defaults and check everything once. A configured optimal evader
    /// (`[evader] strategy = "optimal"`) has its grid read from the default cache or solved
    /// there first, silently; [`TrainRequest::resolve_with`] shows progress.
    pub fn resolve(self) -> Result<TrainPlan, ExperimentError> {
        self.resolve_with(pe_value::store::default_dir().as_deref(), &mut |_, _| true)
    }

    /// [`TrainRequest::resolve`] with the optimal evader's grid cached in `dir` and `progress`
    /// told each sweep while it solves (as in [`pe_value::OptimalPlayer::load`]).
    pub fn resolve_with(
        self,
        dir: Option<&Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<TrainPlan, ExperimentError> {
        let algorithm = self.algorithm.unwrap_or(DEFAULT_ALGORITHM);
        let game = self.game.unwrap_or(DEFAULT_TRAIN_GAME);
        let episodes = count_in(
            "episodes",
            self.episodes.unwrap_or(DEFAULT_EPISODES),
            MAX_EPISODES,
        )?;
        let steps = count_in(
            "steps",
            self.steps.unwrap_or(game.episode_steps()),
            MAX_STEPS,
        )?;
        let trials = count_in("trials", self.trials.unwrap_or(DEFAULT_TRIALS), MAX_TRIALS)?;
        let eval_starts = self
            .eval_starts
            .unwrap_or_else(|| game.evaluation_starts().to_vec());
        if eval_starts.is_empty() {
            return Err(ExperimentError::Invalid {
                what: "eval_starts",
                expected: "at least one start",
                found: "none".into(),
            });
        }
        at_most("eval_starts", eval_starts.len(), MAX_EVAL_STARTS)?;
        for &s in &eval_starts {
            check_start("eval_starts", s)?;
        }
        let config = self.config.checked()?;
        if config.evader.strategy == Some(crate::strategy_name::StrategyName::Optimal)
            && game != PaperGame::Three
        {
            // The starts are checked against the level before its grid is solved.
            let p = &config.game.pursuer;
            for &(x, y) in &eval_starts {
                pe_value::OptimalPlayer::level_covers(
                    config.evader.optimal_level,
                    Side::Evader,
                    rgfacl_math::hypot(x - p.x, y - p.y),
                    &format!("the evaluation start ({x}, {y})"),
                )?;
            }
        }
        let spec = TrainSpec::checked(algorithm, game, episodes, steps, config)
            .with_configured_evader(dir, progress)?;
        let cfg = &spec.config().game;
        for &s in &eval_starts {
            check_optimal(Side::Evader, &spec.evader_policy(), cfg, s)?;
        }
        Ok(TrainPlan {
            spec,
            trials,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
            eval_starts,
            _sealed: Sealed,
        })
    }
}

impl TrainPlan {
    /// Episodes trained over all trials (for a progress bar).
    pub fn total_episodes(&self) -> u64 {
        (self.trials as u64).saturating_mul(self.spec.episodes() as u64)
    }

    /// The default output folder, cleanrl style: `runs/game2__rgfacl__seed7`.
    pub fn default_out(&self) -> PathBuf {
        Path::new("runs").join(format!(
            "game{}__{}__seed{}",
            self.spec.game(),
            self.spec.algorithm(),
            self.seed
        ))
    }

    /// The command that reruns this plan (with `--config config.toml` appended by the folder).
    pub fn rerun(&self) -> String {
        let s = &self.spec;
        let mut rerun = format!(
            "rgfacl train --algo {} --game {} --episodes {} --steps {} --trials {} --seed {}",
            s.algorithm(),
            s.game(),
            s.episodes(),
            s.steps(),
            self.trials,
            self.seed
        );
        for (x, y) in &self.eval_starts {
            let _ = write!(rerun, " --eval-start={x},{y}");
        }
        rerun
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
