//! The pursuit-evasion differential game of Awheda & Schwartz (2017), Sections 4 and 6: car-like
//! kinematics, the classical and evader strategies, the learner's view (observation and reward),
//! and single games. The game's value is in `pe-value`; training, the paper's experiments and the
//! `rgfacl` binary are in `rgfacl-experiment`.
//!
//! # Public API
//!
//! ```text
//! config    GameConfig { pursuer: RobotConfig, evader: RobotConfig, dt, capture_radius,
//!                        reward: RewardKind, capture_test: CaptureTest,
//!                        integrator: Integrator, capture_time: CaptureTime,
//!                        d_bar: Option<f64> }                       // Default = Section 6
//!           GameConfig::validate(&self) -> Result<(), ConfigError>
//!           GameConfig::checked(self) -> Result<CheckedGameConfig, ConfigError> // what a Game takes
//!           GameConfig::from_toml_str(&str) / from_toml_file(path) -> Result<GameConfig, ConfigError>
//!           GameConfig::d_bar(&self) -> f64                          // Eq. 32 unless overridden
//!           RobotConfig { speed, wheelbase, max_steer, x, y, theta }, PAPER_PURSUER, PAPER_EVADER
//!           RewardKind { ClosingDistance (default), Sparse }
//! dynamics  CarState { x, y, theta }
//!           step_car(&CarState, steer, &RobotConfig, dt) -> CarState // Eq. 27, explicit Euler
//!           step_car_exact_arc(..), step_car_with(Integrator, ..)   // exact arc of constant steer
//!           wrap_angle(f64) -> f64                                   // into (-pi, pi]
//! game      Side { Pursuer, Evader }
//!           Game::new(&CheckedGameConfig, evader_start: (f64, f64)) -> Game
//!           Game::from_states(&CheckedGameConfig, CarState, CarState) -> Game
//!           Game::reset(&mut self, evader_start), reset_states(&mut self, p, e)
//!           Game::step(&mut self, u_p, u_e) -> StepOutcome { captured, distance, reward_pursuer }
//!           Game::observe(&self, Side) -> [f64; 2]                   // [delta, delta_dot]
//!           Game::distance(), time(), capture_time(), steps(), is_captured(), pursuer(), evader(), car(Side), ...
//! strategy  Strategy { Classical, SimpleEvader, IntelligentEvader }  // FromStr + serde
//!           Strategy::steer(self, &Game, Side) -> f64                // Eqs. 28-32
//!           trait Controller { fn steer(&mut self, obs: [f64; 2], &Game, Side) -> f64; fn reset() }
//!           FnController(closure)
//! play      play_game(&GameConfig, Strategy, Strategy, evader_start, max_steps, record_path)
//!               -> Result<PlayResult, PlayError>
//!           play_controllers(&mut Game, &mut impl Controller, &mut impl Controller,
//!               max_steps, record_path) -> PlayResult
//!           PlayResult { captured, capture_time: Option<f64>, steps, min_distance,
//!                        final_distance, path: Vec<PathRow> }
//!           PathRow { t, x_p, y_p, theta_p, x_e, y_e, theta_e, d }  // the CSV columns
//! paper     PaperGame { One, Two, Three }, TABLE2_STARTS, TABLE3_STARTS, GAME3_START, ...
//! env       GameEnv::new(EnvSpec { game, evader, max_steps, start_range, min_start_distance })
//!           GameEnv::seed(u128), reset(start), step(u_p), step_both(u_p, u_e)    // one environment
//! lanes     step_lanes(&mut [Game; K], &live, &u_p, &u_e)           // K checked_steps, trig lane-wise
//!           steer_lanes(Strategy, &[Game; K], &live, Side) -> [f64; K]
//! vec_game  VecGame::new(EnvSpec { .. }, n)                         // n of them, autoreset
//!           VecGame::reset(seeds, start, mask), step(&actions, &mut StepOut)  // N games, autoreset
//! np_random NpRandom::from_seed(u128), uniform(low, high)             // numpy's PCG64 stream
//! chauffeur ChauffeurConfig::validate(), ChauffeurGame::{new, reset, reset_polar, step, observe}, // Isaacs' homicidal chauffeur
//!           ChauffeurPursuer::PurePursuit, ChauffeurEvader::{Radial, Swerve}, play_chauffeur
//! territory TerritoryConfig::validate(), TerritoryGame::{new, reset, reset_polar, step, observe}, // guarding a territory
//!           Defender::{PurePursuit, Guard}, Invader::{Straight, Flank}, play_territory
//! suite_vec SuiteBatch::new(ChauffeurEpisode | TerritoryEpisode, n, Opponent)  // n suite games
//!           SuiteBatch::reset(seeds, mask), step(&actions, &mut SuiteOut)     // autoreset
//! output    write_csv_atomic, write_json_atomic, write_atomic        // temp file + rename
//! ```
//!
//! # Driving the game from a training loop
//!
//! [`game::Game`] is plain data: [`game::Game::step`], [`game::Game::observe`] and
//! [`game::Game::reset`] never allocate, so one `Game` per trial can be reset for every episode.
//!
//! ```
//! use pe_sim::config::GameConfig;
//! use pe_sim::game::{Game, Side};
//! use pe_sim::strategy::Strategy;
//!
//! let cfg = GameConfig::default().checked().unwrap(); // a Game takes a checked config
//! let mut game = Game::new(&cfg, (-5.0, 9.0));
//! for _ in 0..600 {
//!     let s_p = game.observe(Side::Pursuer);           // learner's state (delta, delta_dot)
//!     let u_p = Strategy::Classical.steer(&game, Side::Pursuer); // or a learned controller on s_p
//!     let u_e = Strategy::SimpleEvader.steer(&game, Side::Evader);
//!     let out = game.step(u_p, u_e);
//!     let _r = out.reward_pursuer;                      // learner update goes here
//!     # let _ = s_p;
//!     if out.captured {
//!         break;
//!     }
//! }
//! assert!(game.is_captured());
//! assert!((game.time() - 10.70).abs() <= 0.05 + 1e-9); // Table 2, classical row
//! ```

#![warn(missing_docs)]

pub mod chauffeur;
pub mod config;
pub mod dynamics;
pub mod env;
pub mod game;
pub mod lanes;
pub mod np_random;
pub mod output;
pub mod paper;
pub mod play;
pub mod strategy;
pub mod suite_vec;
pub mod territory;
pub mod toml_text;
pub mod vec_game;

pub use config::{
    CaptureTest, CaptureTime, CheckedGameConfig, ConfigError, GameConfig, Integrator, RewardKind,
    RobotConfig,
};
pub use dynamics::{step_car, wrap_angle, CarState};
pub use game::{Game, Side, StepOutcome};
pub use play::{play_controllers, play_game, PathRow, PlayError, PlayResult};
pub use strategy::{Controller, Strategy};
