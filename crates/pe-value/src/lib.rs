//! # pe-value
//!
//! The game's value and optimal strategies: the yardstick for learned pursuers.
//!
//! The paper's game is Isaacs' game of two cars (Eq. 27 for both robots). Its value $V^*$ is
//! the capture time when both sides play optimally; the pursuer's best response to a fixed
//! evader law (Eqs. 30-32) is the least capture time against that law. Both are computed here
//! on a polar grid of the relative state by semi-Lagrangian value iteration of the *sampled*
//! game, one sample of the configured model at a time ([`model`], [`grid`], [`solve`](mod@solve)); the
//! optimal players steer by one-step lookahead on the grid ([`value`], [`player`]).
//! `docs/optimal.md` gives the method, its measured error and the results.

#![warn(missing_docs)]

pub mod api;
pub mod chauffeur;
pub mod error;
pub mod grid;
pub mod level;
pub mod model;
pub mod player;
pub mod solve;
pub mod store;
pub mod suite_api;
pub mod territory;
pub mod value;
pub mod yardstick;

pub use error::OptimalError;
pub use grid::{GridError, PolarGrid, Resolution};
pub use level::{GridLevel, LevelError};
pub use model::{Next, Relative, RelativeModel};
pub use player::OptimalPlayer;
pub use solve::{solve, Opponent, SolveSpec, SolveStats};
pub use value::ValueGrid;
