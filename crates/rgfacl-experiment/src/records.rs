//! What a run keeps per trial: evaluation games (`trials.csv`), learning curves
//! (`curves.csv`, and as grids for plotting) and the trained controllers
//! (`controllers/<algo>_trial<NN>.json`).

use std::path::Path;

use fuzzy_core::{Algorithm, Fis};
use serde::{Deserialize, Serialize};

use super::catalogue::Method;
use super::error::ExperimentError;
use crate::policy::Policy;
use pe_sim::paper::PaperGame;

/// Which starts an evaluation game was played from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartSet {
    /// The table's (or game's, or `--eval-start`) evaluation starts.
    Evaluation,
    /// A sweep's seeded validation starts.
    Validation,
}

/// One evaluation game: a row of `trials.csv` (`train`, `reproduce`) and of a sweep's
/// `games.csv`, the same columns in both.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GameRow {
    /// The sweep point (empty outside a sweep).
    pub point: Option<usize>,
    /// The method.
    pub algorithm: Method,
    /// Which starts.
    pub starts: StartSet,
    /// The trial index (empty for the classical strategy).
    pub trial: Option<usize>,
    /// Index of the start in its set.
    pub start_index: usize,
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

impl GameRow {
    /// The row of game `r`, played by `method` (trial `trial`) from start `start_index` of
    /// `starts`, `start`; `point` is the sweep point, if any.
    pub(crate) fn of(
        point: Option<usize>,
        method: Method,
        starts: StartSet,
        trial: Option<usize>,
        (start_index, start): (usize, (f64, f64)),
        r: &pe_sim::play::PlayResult,
    ) -> GameRow {
        GameRow {
            point,
            algorithm: method,
            starts,
            trial,
            start_index,
            start_x: start.0,
            start_y: start.1,
            captured: r.captured,
            capture_time: r.capture_time,
            min_distance: r.min_distance,
        }
    }
}

/// One training episode; a row of `curves.csv`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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

/// The format of checkpoint files this version writes and reads.
pub const CHECKPOINT_VERSION: u32 = 1;

/// The largest checkpoint file read (a 2-input FIS with the largest MF count the
/// configuration allows is far smaller).
pub const MAX_CHECKPOINT_BYTES: u64 = 16 << 20;

/// A trained trial's controllers; `controllers/<algo>_trial<NN>.json`. Round-trips exactly
/// through JSON. [`Checkpoint::load`] checks the format version, the game, the shapes (every
/// FIS has the 2 inputs of the game's observation) and, through [`Fis`]'s own checks, that
/// every number is finite.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The file format, [`CHECKPOINT_VERSION`].
    pub version: u32,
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

/// What is wrong with a checkpoint's JSON ([`Checkpoint::from_json_bytes`],
/// [`Checkpoint::validate`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CheckpointError {
    /// Not JSON, or not JSON of a checkpoint (serde's message).
    #[error("{message}")]
    Json {
        /// serde's message
        message: String,
    },
    /// No `version` field.
    #[error("no `version` field (not a checkpoint of this rgfacl)")]
    NoVersion,
    /// A format version other than [`CHECKPOINT_VERSION`].
    #[error("format version {found}: this rgfacl reads version {CHECKPOINT_VERSION}")]
    Version {
        /// the version found, as written
        found: String,
    },
    /// A game 3 checkpoint without the learned evader.
    #[error("game 3 checkpoint without an `evader`")]
    NoEvader,
    /// A game 1 or 2 checkpoint with a learned evader.
    #[error("game {game} checkpoint with an `evader` (only game 3 trains one)")]
    StrayEvader {
        /// the checkpoint's game
        game: PaperGame,
    },
    /// A FIS that does not take the 2 inputs $(\delta, \dot\delta)$.
    #[error("{name} has {inputs} inputs; a controller of this game takes 2 (delta, delta_dot)")]
    FisInputs {
        /// which FIS (`pursuer.actor`, ...)
        name: &'static str,
        /// its number of inputs
        inputs: usize,
    },
}

impl Checkpoint {
    /// `<algo>_trial<NN>.json`.
    pub fn file_name(&self) -> String {
        format!("{}_trial{:02}.json", self.algorithm, self.trial)
    }

    /// Read a checkpoint written by a run (at most [`MAX_CHECKPOINT_BYTES`]) and check it
    /// ([`Checkpoint::validate`]).
    pub fn load(path: &Path) -> Result<Checkpoint, ExperimentError> {
        use std::io::Read as _;
        let read_err = |source| ExperimentError::Read {
            path: path.to_path_buf(),
            source,
        };
        let file = std::fs::File::open(path).map_err(read_err)?;
        let mut bytes = Vec::new();
        file.take(MAX_CHECKPOINT_BYTES + 1)
            .read_to_end(&mut bytes)
            .map_err(read_err)?;
        let bad = |message: String| ExperimentError::Checkpoint {
            path: path.to_path_buf(),
            message,
        };
        if bytes.len() as u64 > MAX_CHECKPOINT_BYTES {
            return Err(bad(format!(
                "larger than the limit of {MAX_CHECKPOINT_BYTES} bytes"
            )));
        }
        Checkpoint::from_json_bytes(&bytes).map_err(|e| bad(e.to_string()))
    }

    /// Parse and check a checkpoint from JSON bytes (what [`Checkpoint::load`] does after
    /// reading the file); the error says what is wrong.
    pub fn from_json_bytes(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
        // The version first, so a future format is named as such rather than as a parse error.
        #[derive(Deserialize)]
        struct Version {
            version: Option<serde_json::Value>,
        }
        let json = |e: serde_json::Error| CheckpointError::Json {
            message: e.to_string(),
        };
        let v: Version = serde_json::from_slice(bytes).map_err(json)?;
        match v.version {
            None => return Err(CheckpointError::NoVersion),
            Some(serde_json::Value::Number(n)) if n.as_u64() == Some(CHECKPOINT_VERSION.into()) => {
            }
            Some(other) => {
                return Err(CheckpointError::Version {
                    found: other.to_string(),
                })
            }
        }
        let c: Checkpoint = serde_json::from_slice(bytes).map_err(json)?;
        c.validate()?;
        Ok(c)
    }

    /// Check what parsing cannot: the version, that an evader is present exactly in game 3,
    /// and that every FIS takes the 2 inputs $(\delta, \dot\delta)$.
    pub fn validate(&self) -> Result<(), CheckpointError> {
        if self.version != CHECKPOINT_VERSION {
            return Err(CheckpointError::Version {
                found: self.version.to_string(),
            });
        }
        match (self.game, &self.evader) {
            (PaperGame::Three, None) => {
                return Err(CheckpointError::NoEvader);
            }
            (PaperGame::One | PaperGame::Two, Some(_)) => {
                return Err(CheckpointError::StrayEvader { game: self.game });
            }
            _ => {}
        }
        let mut fis = vec![
            ("pursuer.actor", &self.pursuer.actor),
            ("pursuer.critic", &self.pursuer.critic),
        ];
        if let Some(e) = &self.evader {
            fis.push(("evader.actor", &e.actor));
            fis.push(("evader.critic", &e.critic));
        }
        for (name, f) in fis {
            if f.n_inputs() != 2 {
                return Err(CheckpointError::FisInputs {
                    name,
                    inputs: f.n_inputs(),
                });
            }
        }
        Ok(())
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
    pub trials: Vec<GameRow>,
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
