//! The optimal strategies as players: steer by one-step lookahead on a solved grid.
//!
//! [`OptimalPlayer::load`] builds the player of one side at a grid level (`0`, `1`, `2`, `ci`),
//! reading its grid from the cache or solving it there first (see [`crate::store`]): the
//! pursuer steers on the upper-value grid, the evader on the lower-value grid.
//!
//! **The domain.** A grid covers distances up to its outer radius `r_max` (18 m at levels 0-2,
//! 3 m at `ci`). A game that *starts* farther apart is refused ([`OptimalPlayer::check_start`]).
//! Once playing, a state beyond `r_max` is read through the grid's far-field extension (the
//! value at `r_max` plus the straight chase's growth, [`ValueGrid::value_rel`]), so the player
//! keeps steering by lookahead there; it never fails mid-game.

use std::path::Path;
use std::sync::Arc;

use crate::error::OptimalError;
use crate::level::GridLevel;
use crate::model::Relative;
use crate::solve::Opponent;
use crate::store::load_or_solve;
use crate::value::ValueGrid;
use pe_sim::config::CheckedGameConfig;
use pe_sim::dynamics::CarState;
use pe_sim::game::{Game, Side};
use pe_sim::strategy::Controller;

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

    /// The optimal player of `side` in games of `cfg` on the grid of `level`: read from the
    /// cache `dir` (`None`: no cache) or solved first, telling `progress` (sweep, largest
    /// change; return `false` to stop) while it solves (seconds at `ci`, minutes at level 0).
    pub fn load(
        cfg: &CheckedGameConfig,
        side: Side,
        level: GridLevel,
        dir: Option<&Path>,
        progress: &mut dyn FnMut(usize, f64) -> bool,
    ) -> Result<Self, OptimalError> {
        let spec = level.spec().for_side(side);
        let (grid, _) = load_or_solve(dir, cfg, &spec, Opponent::Optimal, progress)
            .map_err(|source| OptimalError::Grid { side, source })?;
        let player = OptimalPlayer::new(Arc::new(grid));
        player.check_game(cfg, side)?;
        Ok(player)
    }

    /// `Ok` if a game of this player starting from these poses is within the grid's domain;
    /// `what` names the start in the error (`the evader start (x, y)`).
    pub fn check_start(
        &self,
        side: Side,
        pursuer: &CarState,
        evader: &CarState,
        what: &str,
    ) -> Result<(), OptimalError> {
        let d = rgfacl_math::hypot(evader.x - pursuer.x, evader.y - pursuer.y);
        self.check_distance(side, d, what)
    }

    /// `Ok` if robots `distance` apart are within the grid's domain (see [`Self::check_start`]).
    pub fn check_distance(
        &self,
        side: Side,
        distance: f64,
        what: &str,
    ) -> Result<(), OptimalError> {
        covers(
            &self.level(),
            self.grid.spec.resolution.r_max,
            side,
            distance,
            what,
        )
    }

    /// [`Self::check_distance`] before any grid is loaded or solved: `Ok` if the grid of
    /// `level` covers robots `distance` apart.
    pub fn level_covers(
        level: GridLevel,
        side: Side,
        distance: f64,
        what: &str,
    ) -> Result<(), OptimalError> {
        covers(
            level.name(),
            level.spec().resolution.r_max,
            side,
            distance,
            what,
        )
    }

    /// The grid's level name (`0`, `1`, `2`, `ci`), or `custom`.
    pub fn level(&self) -> String {
        GridLevel::of_spec(&self.grid.spec)
            .map_or("custom", GridLevel::name)
            .to_string()
    }

    /// The grid.
    pub fn grid(&self) -> &ValueGrid {
        &self.grid
    }

    /// `Ok` if this player can steer `side` in games of `cfg`: the grid was solved for `cfg`,
    /// and for the evader it is the game's value (not a best response).
    pub fn check_game(
        &self,
        cfg: &pe_sim::config::GameConfig,
        side: Side,
    ) -> Result<(), OptimalError> {
        if !same_game(&self.grid.config, cfg) {
            return Err(OptimalError::OtherGame { side });
        }
        if side == Side::Evader && self.grid.opponent != Opponent::Optimal {
            return Err(OptimalError::NotTheValue {
                side,
                opponent: self.grid.opponent,
            });
        }
        Ok(())
    }
}

fn covers(
    level: &str,
    r_max: f64,
    side: Side,
    distance: f64,
    what: &str,
) -> Result<(), OptimalError> {
    if distance <= r_max {
        Ok(())
    } else {
        Err(OptimalError::OutOfDomain {
            side,
            level: level.to_string(),
            r_max,
            what: what.to_string(),
            distance,
        })
    }
}

impl PartialEq for OptimalPlayer {
    /// The same grid: the same game, spec and opponent (the values follow from them).
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.grid, &other.grid)
            || (same_game(&self.grid.config, &other.grid.config)
                && self.grid.spec == other.grid.spec
                && self.grid.opponent == other.grid.opponent)
    }
}

/// Whether two configurations give the same game dynamics, capture and time count (start poses,
/// rewards and the evader-law switching distance aside; a best-response grid also depends on
/// `d_bar`, compared separately).
pub fn same_game(a: &pe_sim::config::GameConfig, b: &pe_sim::config::GameConfig) -> bool {
    let robot = |r: &pe_sim::config::RobotConfig| (r.speed, r.wheelbase, r.max_steer);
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
