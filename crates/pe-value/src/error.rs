//! Why an optimal player could not be set up or used: an unknown grid level, a grid that could
//! not be solved or read, or a game that starts outside the solved domain.

use pe_sim::game::Side;

use crate::level::LevelError;
use crate::solve::Opponent;
use crate::store::StoreError;

/// An optimal player's setup error; every message is one line naming the problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimalError {
    /// Not one of the levels `0`, `1`, `2`, `ci`.
    #[error("optimal_level: {0}")]
    Level(#[from] LevelError),
    /// Solving, caching or reading a grid failed.
    #[error("the optimal {side}'s grid: {source}")]
    Grid {
        /// The side the grid was for.
        side: Side,
        /// What went wrong.
        source: StoreError,
    },
    /// The grid was solved for another game configuration than the one played.
    #[error(
        "the optimal {side}'s grid: the optimal player's grid was solved for a different game \
         configuration"
    )]
    OtherGame {
        /// The side asked for.
        side: Side,
    },
    /// The optimal evader was given a best-response grid.
    #[error(
        "the optimal {side}'s grid: the optimal evader needs the game's value grid, not the best \
         response to `{opponent}`"
    )]
    NotTheValue {
        /// The side asked for.
        side: Side,
        /// The grid's opponent.
        opponent: Opponent,
    },
    /// The robots start farther apart than the grid covers.
    #[error(
        "the optimal {side}'s grid (optimal_level {level}) covers distances up to {r_max} m, \
         but {what} puts the robots {distance:.3} m apart; use starts within {r_max} m or a \
         level that covers them (0, 1 and 2 cover 18 m)"
    )]
    OutOfDomain {
        /// The side played optimally.
        side: Side,
        /// The grid level.
        level: String,
        /// The grid's outer radius (m).
        r_max: f64,
        /// Which start (`the evader start (x, y)`, `starts.max_distance = d`).
        what: String,
        /// The distance found (m).
        distance: f64,
    },
    /// `optimal` was asked for where it is not available.
    #[error("{0}")]
    Unsupported(String),
}
