//! Who steers a side of a noise-free game ([`Policy`]: a fixed strategy, a learned actor or
//! an optimal player), and one such game played ([`evaluate`]): what `play`, `eval`, the
//! evaluation of every trained trial and the sweeps' scores run.

use fuzzy_core::Fis;
use pe_sim::config::CheckedGameConfig;
use pe_sim::game::{Game, Side};
use pe_sim::play::{play_controllers, PlayResult};
use pe_sim::strategy::{Controller, Strategy};
use pe_value::{GridLevel, OptimalError, OptimalPlayer};

use crate::strategy_name::StrategyName;

/// Who drives a side in an evaluation game.
#[derive(Debug, Clone, PartialEq)]
pub enum Policy {
    /// A fixed strategy.
    Strategy(Strategy),
    /// A learned actor.
    Learned(Fis),
    /// The optimal player of a solved grid (`optimal`).
    Optimal(OptimalPlayer),
}

impl Policy {
    /// The policy a strategy name means for `side` in games of `cfg`: the fixed strategy
    /// (checked for the side), or the optimal player on `level`'s grid, read from the cache
    /// `dir` or solved there first ([`OptimalPlayer::load`]).
    pub fn from_name(
        name: StrategyName,
        side: Side,
        cfg: &CheckedGameConfig,
        level: GridLevel,
        dir: Option<&std::path::Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<Policy, OptimalError> {
        match name {
            StrategyName::Fixed(s) => {
                s.check_side(side)
                    .map_err(|e| OptimalError::Unsupported(e.to_string()))?;
                Ok(Policy::Strategy(s))
            }
            StrategyName::Optimal => Ok(Policy::Optimal(OptimalPlayer::load(
                cfg, side, level, dir, progress,
            )?)),
        }
    }

    /// The name `play --json` reports: the strategy's, `fis` or `optimal`.
    pub fn name(&self) -> String {
        match self {
            Policy::Strategy(s) => s.name().to_string(),
            Policy::Learned(_) => "fis".to_string(),
            Policy::Optimal(_) => "optimal".to_string(),
        }
    }
}

impl Controller for Policy {
    #[inline]
    fn steer(&mut self, obs: [f64; 2], game: &Game, side: Side) -> f64 {
        match self {
            Policy::Strategy(s) => Strategy::steer(*s, game, side),
            // Observations are always finite and bounded (|delta| <= pi, |delta_dot| <= 2 pi / T),
            // so evaluation cannot fail; 0 (straight ahead) is the fallback all the same.
            Policy::Learned(f) => f.eval(&obs).unwrap_or(0.0),
            Policy::Optimal(o) => o.steer(obs, game, side),
        }
    }
}

/// Play one noise-free evaluation game between two policies from `start`.
pub fn evaluate(
    cfg: &CheckedGameConfig,
    pursuer: &Policy,
    evader: &Policy,
    start: (f64, f64),
    steps: usize,
    record_path: bool,
) -> PlayResult {
    let mut game = Game::new(cfg, start);
    let (mut p, mut e) = (pursuer.clone(), evader.clone());
    play_controllers(&mut game, &mut p, &mut e, steps, record_path)
}
