//! The run configuration: everything a training run is configured by, as one TOML file with
//! sections `[game]` ([`GameConfig`]), `[learner]` and `[evader_learner]`
//! ([`fuzzy_core::LearnerConfig`]), `[fis]` ([`FisInit`]), `[starts]` ([`StartConfig`]) and
//! `[evader]` ([`EvaderConfig`]: who the evader is in games 1 and 2, e.g. `optimal`).
//! Every command reads this one layout, `play` included (it uses the `[game]` section), and
//! every run folder's `config.toml` is one.
//!
//! The settings the paper leaves out, their defaults and where each comes from are in
//! `docs/hyperparameters.md`.

use std::path::Path;

use fuzzy_core::{Fis, LearnerConfig};
use serde::{Deserialize, Serialize};

use crate::strategy_name::StrategyName;
use crate::trial::TrainError;
use pe_sim::config::{read_config_file, to_toml, CheckedGameConfig, ConfigError, GameConfig};
use pe_sim::toml_text::describe_error;
use pe_value::GridLevel;

/// How the initial actor and critic FIS are laid out (the paper: 2 inputs, 3 Gaussian MFs each,
/// 9 rules; it gives no initial values). Means spread evenly over each range, neighbours
/// crossing at 1/2 ([`Fis::grid`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FisInit {
    /// MFs per input ($h$; the paper: 3).
    pub n_mfs: usize,
    /// Range of $\delta$ (rad) covered by the MFs.
    pub delta_range: [f64; 2],
    /// Range of $\dot\delta$ (rad/s) covered by the MFs.
    pub delta_dot_range: [f64; 2],
    /// Initial actor consequents (zero, as in the authors' group's earlier work; see `docs/hyperparameters.md`).
    pub actor_consequent: f64,
    /// Initial critic consequents (zero, as in the authors' group's earlier work; see `docs/hyperparameters.md`).
    pub critic_consequent: f64,
    /// Lower bound kept on every MF width while learning (rad for $\delta$, rad/s for
    /// $\dot\delta$). 0.2 by default: with the library's floor of 1e-3, residual-gradient
    /// training drove some widths to the floor (spike MFs); see `docs/hyperparameters.md`.
    pub sigma_floor: f64,
}

impl Default for FisInit {
    fn default() -> Self {
        FisInit {
            n_mfs: 3,
            delta_range: [-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2],
            delta_dot_range: [-6.0, 6.0],
            actor_consequent: 0.0,
            critic_consequent: 0.0,
            sigma_floor: 0.2,
        }
    }
}

impl FisInit {
    /// A fresh FIS with all consequents `k0`.
    pub fn build(&self, k0: f64) -> Result<Fis, TrainError> {
        let mut fis = Fis::grid(
            &[
                (self.delta_range[0], self.delta_range[1]),
                (self.delta_dot_range[0], self.delta_dot_range[1]),
            ],
            self.n_mfs,
            k0,
        )?;
        fis.set_sigma_floor(self.sigma_floor)?;
        Ok(fis)
    }
}

/// Where the evader starts in training episodes (the paper: "a random position"; the distance
/// is not given). Uniform angle around the pursuer's start and uniform distance in
/// `[min_distance, max_distance]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StartConfig {
    /// Nearest training start (m).
    pub min_distance: f64,
    /// Farthest training start (m).
    pub max_distance: f64,
}

impl Default for StartConfig {
    fn default() -> Self {
        StartConfig {
            min_distance: 5.0,
            max_distance: 15.0,
        }
    }
}

/// Who plays the evader of games 1 and 2 (`[evader]`; game 3's evader learns). Left out, the
/// game's own evader: simple in game 1, intelligent in game 2.
///
/// ```toml
/// [evader]
/// strategy = "optimal"   # classical, simple, intelligent or optimal
/// optimal_level = "0"    # the optimal evader's grid: 0 (default), 1, 2 or ci (a 3 m domain)
/// ```
///
/// The optimal evader's grid is read from the cache (`$RGFACL_CACHE_DIR`, else
/// `$XDG_CACHE_HOME/rgfacl`, else `~/.cache/rgfacl`, then `optimal/`) or solved there on first
/// use: seconds at `ci`, about 2-3 minutes at level 0. Training and evaluation starts must lie
/// within the grid's domain ([`pe_value::OptimalPlayer::check_start`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EvaderConfig {
    /// The evader's strategy (default: the game's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub strategy: Option<StrategyName>,
    /// The optimal players' grid level: `0`, `1`, `2` or `ci`.
    pub optimal_level: GridLevel,
}

impl EvaderConfig {
    /// Whether nothing is set (the section is then left out of a written file, so that run
    /// folders written before it existed read back the same).
    pub fn is_default(&self) -> bool {
        *self == EvaderConfig::default()
    }
}

/// Everything a training run is configured by, as one TOML file:
/// `[game]`, `[learner]`, `[evader_learner]` (game 3; defaults to `[learner]`), `[fis]`,
/// `[starts]`, `[evader]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct RunConfig {
    /// The game's constants (Section 6).
    pub game: GameConfig,
    /// The pursuer's learner settings.
    pub learner: LearnerConfig,
    /// The evader's learner settings in game 3 (default: the same as `learner`).
    pub evader_learner: Option<LearnerConfig>,
    /// Initial FIS layout.
    pub fis: FisInit,
    /// Training starts.
    pub starts: StartConfig,
    /// The evader of games 1 and 2 (default: the game's).
    #[serde(skip_serializing_if = "EvaderConfig::is_default")]
    pub evader: EvaderConfig,
}

impl RunConfig {
    /// Parse TOML text (sections `game`, `learner`, `evader_learner`, `fis`, `starts`, `evader`; unknown
    /// keys are errors, missing keys keep their defaults) and check it. `origin` names the file
    /// in error messages, which give `file:line:column`.
    pub fn from_toml_str(text: &str, origin: Option<&Path>) -> Result<Self, TrainError> {
        let cfg: RunConfig = toml::from_str(text).map_err(|e| {
            let (location, message) = describe_error(&e, text, origin);
            ConfigError::Toml { location, message }
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// Read a TOML file (at most [`pe_sim::config::MAX_CONFIG_BYTES`]) as
    /// [`RunConfig::from_toml_str`] reads text.
    pub fn from_toml_file(path: &Path) -> Result<Self, TrainError> {
        Self::from_toml_str(&read_config_file(path)?, Some(path))
    }

    /// The resolved configuration as TOML; [`RunConfig::from_toml_str`] reads it back exactly.
    pub fn to_toml_string(&self) -> Result<String, TrainError> {
        Ok(to_toml(self)?)
    }

    /// [`RunConfig::validate`], and the configuration as the proof of it: whatever holds a
    /// [`CheckedRunConfig`] relies on the check without repeating it.
    pub fn checked(self) -> Result<CheckedRunConfig, TrainError> {
        self.validate()?;
        Ok(CheckedRunConfig {
            game: self.game.clone().checked()?,
            cfg: self,
        })
    }

    /// Check everything once.
    pub fn validate(&self) -> Result<(), TrainError> {
        self.game.validate()?;
        self.learner.clone().check()?;
        if let Some(l) = &self.evader_learner {
            l.clone().check()?;
        }
        self.fis.build(0.0)?;
        let s = &self.starts;
        if !(s.min_distance.is_finite() && s.min_distance > self.game.capture_radius) {
            return Err(TrainError::Setting {
                field: "starts.min_distance",
                value: s.min_distance.to_string(),
                expected: "must be finite and larger than the capture radius",
            });
        }
        if !(s.max_distance.is_finite() && s.max_distance >= s.min_distance) {
            return Err(TrainError::Setting {
                field: "starts.max_distance",
                value: s.max_distance.to_string(),
                expected: "must be finite and >= starts.min_distance",
            });
        }
        Ok(())
    }
}

/// A [`RunConfig`] that has passed [`RunConfig::validate`]; made only by
/// [`RunConfig::checked`] (or from the default), so the plans, specs and sweep points that hold
/// one rely on the check without repeating it. Reads as the configuration (`Deref`) and
/// serialises as it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(transparent)]
pub struct CheckedRunConfig {
    cfg: RunConfig,
    /// `cfg.game`, checked with it.
    #[serde(skip)]
    game: CheckedGameConfig,
}

impl CheckedRunConfig {
    /// The configuration.
    pub fn into_inner(self) -> RunConfig {
        self.cfg
    }

    /// The game's configuration, checked with the rest.
    pub fn game(&self) -> &CheckedGameConfig {
        &self.game
    }
}

impl Default for CheckedRunConfig {
    /// The defaults, which are valid (a test checks it).
    fn default() -> Self {
        CheckedRunConfig {
            cfg: RunConfig::default(),
            game: CheckedGameConfig::default(),
        }
    }
}

impl std::ops::Deref for CheckedRunConfig {
    type Target = RunConfig;
    fn deref(&self) -> &RunConfig {
        &self.cfg
    }
}

#[cfg(test)]
mod checked_tests {
    use super::*;

    #[test]
    fn the_defaults_are_valid_and_a_bad_config_is_never_checked() {
        assert_eq!(
            RunConfig::default().checked().unwrap(),
            CheckedRunConfig::default()
        );
        let mut bad = RunConfig::default();
        bad.learner.gamma = 1.5;
        assert!(bad.checked().is_err());
    }
}
