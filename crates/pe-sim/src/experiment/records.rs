//! What a run keeps per trial: evaluation games (`trials.csv`), learning curves
//! (`curves.csv`, and as grids for plotting) and the trained controllers
//! (`controllers/<algo>_trial<NN>.json`).

use std::path::Path;

use fuzzy_core::{Algorithm, Fis};
use serde::{Deserialize, Serialize};

use super::catalogue::Method;
use super::error::ExperimentError;
use crate::paper::PaperGame;
use crate::train::Policy;

/// One evaluation game of one trial; a row of `trials.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrialRow {
    /// The method.
    pub algorithm: Method,
    /// The trial index (empty for the classical strategy).
    pub trial: Option<usize>,
    /// Evader start $x$ (m).
    pub start_x: f64,
    /// Evader start $y$ (m).
    pub start_y: f64,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), empty without capture.
    pub capture_time: Option<f64>,
    /// Smallest distance reached (m).
    pub min_distance: f64,
}

/// One training episode; a row of `curves.csv`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveRow {
    /// The learner.
    pub algorithm: Algorithm,
    /// The trial index.
    pub trial: usize,
    /// The episode index from 0.
    pub episode: usize,
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), empty without capture.
    pub capture_time: Option<f64>,
    /// Steps played.
    pub steps: usize,
    /// Undiscounted sum of the pursuer's rewards.
    #[serde(rename = "return")]
    pub return_pursuer: f64,
    /// Mean $|\Delta_t|$ of the pursuer's critic.
    pub mean_abs_td: f64,
}

/// A trained actor and critic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActorCriticFis {
    /// The actor (fuzzy logic controller).
    pub actor: Fis,
    /// The critic.
    pub critic: Fis,
}

/// A trained trial's controllers; `controllers/<algo>_trial<NN>.json`. Round-trips exactly
/// through JSON.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The learner.
    pub algorithm: Algorithm,
    /// The game, 1 to 3.
    pub game: PaperGame,
    /// The trial index.
    pub trial: usize,
    /// The run seed.
    pub seed: u64,
    /// Episodes trained.
    pub episodes: usize,
    /// Steps per episode.
    pub steps: usize,
    /// The pursuer.
    pub pursuer: ActorCriticFis,
    /// The evader (game 3 only).
    pub evader: Option<ActorCriticFis>,
}

impl Checkpoint {
    /// `<algo>_trial<NN>.json`.
    pub fn file_name(&self) -> String {
        format!("{}_trial{:02}.json", self.algorithm, self.trial)
    }

    /// Read a checkpoint written by a run.
    pub fn load(path: &Path) -> Result<Checkpoint, ExperimentError> {
        let text = std::fs::read_to_string(path).map_err(|source| ExperimentError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        serde_json::from_str(&text).map_err(|e| ExperimentError::Checkpoint {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }

    /// The learned pursuer, and the learned evader (game 3) or the game's evader strategy.
    pub fn policies(&self) -> (Policy, Policy) {
        let p = Policy::Learned(self.pursuer.actor.clone());
        let e = match &self.evader {
            Some(e) => Policy::Learned(e.actor.clone()),
            None => Policy::Strategy(self.game.evader_strategy()),
        };
        (p, e)
    }
}

/// The per-trial records of a run: evaluation games, learning curves, controllers.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Records {
    /// `trials.csv`.
    pub trials: Vec<TrialRow>,
    /// `curves.csv`.
    pub curves: Vec<CurveRow>,
    /// `controllers/*.json`.
    pub checkpoints: Vec<Checkpoint>,
}

/// One learner's learning curves, each a `trials x episodes` grid in row-major order (row =
/// trial, column = episode): what notebooks plot.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveGrid {
    /// The learner.
    pub algorithm: Algorithm,
    /// Capture time (s), NaN without capture.
    pub capture_time: Vec<f64>,
    /// Undiscounted return of the pursuer.
    pub return_pursuer: Vec<f64>,
    /// Mean |TD error| of the pursuer's critic.
    pub mean_abs_td: Vec<f64>,
    /// Steps played.
    pub steps: Vec<i64>,
    /// Whether the pursuer captured.
    pub captured: Vec<bool>,
}

/// The rows of `curves.csv` as one grid per learner, learners in order of first appearance.
/// Cells no row fills (none, for a finished run) stay NaN / 0 / false.
pub fn curve_grids(rows: &[CurveRow], trials: usize, episodes: usize) -> Vec<CurveGrid> {
    let n = trials * episodes;
    let mut grids: Vec<CurveGrid> = Vec::new();
    for r in rows {
        if r.trial >= trials || r.episode >= episodes {
            continue;
        }
        let i = match grids.iter().position(|g| g.algorithm == r.algorithm) {
            Some(i) => i,
            None => {
                grids.push(CurveGrid {
                    algorithm: r.algorithm,
                    capture_time: vec![f64::NAN; n],
                    return_pursuer: vec![f64::NAN; n],
                    mean_abs_td: vec![f64::NAN; n],
                    steps: vec![0; n],
                    captured: vec![false; n],
                });
                grids.len() - 1
            }
        };
        let g = &mut grids[i];
        let k = r.trial * episodes + r.episode;
        g.capture_time[k] = r.capture_time.unwrap_or(f64::NAN);
        g.return_pursuer[k] = r.return_pursuer;
        g.mean_abs_td[k] = r.mean_abs_td;
        g.steps[k] = i64::try_from(r.steps).unwrap_or(i64::MAX);
        g.captured[k] = r.captured;
    }
    grids
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(algorithm: Algorithm, trial: usize, episode: usize, t: Option<f64>) -> CurveRow {
        CurveRow {
            algorithm,
            trial,
            episode,
            captured: t.is_some(),
            capture_time: t,
            steps: 7,
            return_pursuer: 1.5,
            mean_abs_td: 0.25,
        }
    }

    #[test]
    fn curve_grids_put_trial_k_episode_e_at_row_k_column_e() {
        let rows = [
            row(Algorithm::Qlfis, 1, 0, Some(3.0)),
            row(Algorithm::Rgfacl, 0, 1, None),
            row(Algorithm::Qlfis, 0, 2, Some(4.0)),
            row(Algorithm::Qlfis, 5, 0, Some(9.0)), // out of range: ignored
        ];
        let g = curve_grids(&rows, 2, 3);
        assert_eq!(g.len(), 2);
        assert_eq!(
            (g[0].algorithm, g[1].algorithm),
            (Algorithm::Qlfis, Algorithm::Rgfacl)
        );
        let q = &g[0];
        assert_eq!(q.capture_time[3], 3.0);
        assert_eq!(q.capture_time[2], 4.0);
        assert!(q.capture_time[0].is_nan() && q.capture_time[5].is_nan());
        assert_eq!(q.captured, [false, false, true, true, false, false]);
        assert_eq!(q.steps, [0, 0, 7, 7, 0, 0]);
        assert!(g[1].capture_time[1].is_nan() && !g[1].captured[1]);
        assert_eq!(g[1].return_pursuer[1], 1.5);
        assert_eq!(g[1].mean_abs_td[1], 0.25);
    }
}
