//! The optimal strategies as players: steer by one-step lookahead on a solved grid.

use std::sync::Arc;

use super::model::Relative;
use super::solve::Opponent;
use super::value::ValueGrid;
use crate::game::{Game, Side};
use crate::strategy::Controller;

/// Either side's optimal player, looked up from a [`ValueGrid`].
///
/// As the pursuer it minimises, over its steering values, the worst next value over the
/// evader's (or, on a best-response grid, the value after the evader law's steering); as the
/// evader it maximises, over its steering values, the best next value over the pursuer's (an
/// [`Opponent::Optimal`] grid only). The game it plays must have the grid's configuration
/// ([`OptimalPlayer::check_game`]).
#[derive(Debug, Clone)]
pub struct OptimalPlayer {
    grid: Arc<ValueGrid>,
}

impl OptimalPlayer {
    /// A player on `grid`.
    pub fn new(grid: Arc<ValueGrid>) -> Self {
        OptimalPlayer { grid }
    }

    /// The grid.
    pub fn grid(&self) -> &ValueGrid {
        &self.grid
    }

    /// `Ok` if this player can steer `side` in games of `cfg`: the grid was solved for `cfg`,
    /// and for the evader it is the game's value (not a best response).
    pub fn check_game(&self, cfg: &crate::config::GameConfig, side: Side) -> Result<(), String> {
        if !same_game(&self.grid.config, cfg) {
            return Err(
                "the optimal player's grid was solved for a different game configuration".into(),
            );
        }
        if side == Side::Evader && self.grid.opponent != Opponent::Optimal {
            return Err(format!(
                "the optimal evader needs the game's value grid, not the best response to `{}`",
                self.grid.opponent
            ));
        }
        Ok(())
    }
}

/// Whether two configurations give the same game dynamics, capture and time count (start poses,
/// rewards and the evader-law switching distance aside; a best-response grid also depends on
/// `d_bar`, compared separately).
pub fn same_game(a: &crate::config::GameConfig, b: &crate::config::GameConfig) -> bool {
    let robot = |r: &crate::config::RobotConfig| (r.speed, r.wheelbase, r.max_steer);
    robot(&a.pursuer) == robot(&b.pursuer)
        && robot(&a.evader) == robot(&b.evader)
        && a.dt == b.dt
        && a.capture_radius == b.capture_radius
        && a.capture_test == b.capture_test
        && a.integrator == b.integrator
        && a.capture_time == b.capture_time
        && a.d_bar() == b.d_bar()
}

impl Controller for OptimalPlayer {
    fn steer(&mut self, _obs: [f64; 2], game: &Game, side: Side) -> f64 {
        let rel = Relative::of(game.pursuer(), game.evader());
        match side {
            Side::Pursuer => self.grid.pursuer_steer(&rel),
            Side::Evader => self.grid.evader_steer(&rel),
        }
    }
}
