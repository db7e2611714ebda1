//! The pursuit-evasion differential game of Section 4: two car-like robots, one step every $T$.
//!
//! ## Description
//!
//! A fast pursuer $p$ tries to come within the capture radius of a slower but more manoeuvrable
//! evader $e$ (Fig. 2 of the paper). Both move at constant speed and choose only a steering angle.
//! [`Game`] advances both robots together, tests capture, and gives each side the learner's view
//! of it: an observation $(\delta, \dot\delta)$ and a reward. It does not choose actions (see
//! [`crate::strategy`]) and does not stop itself: the caller decides when an episode ends.
//!
//! ## State (observation)
//!
//! The line of sight (LoS) angle from the pursuer to the evader, and each side's angle difference
//! (Eq. 29, with `atan2` and the difference wrapped into $(-\pi, \pi]$):
//!
//! $$ \lambda = \operatorname{atan2}(y_e - y_p,\thickspace x_e - x_p), \qquad
//!    \delta_\kappa = \operatorname{wrap}(\lambda - \theta_\kappa) \tag{29} $$
//!
//! Side $\kappa$ observes $[\delta_\kappa, \dot\delta_\kappa]$ ([`Game::observe`]) with
//! $\dot\delta_{\kappa,t} = \operatorname{wrap}(\delta_{\kappa,t} - \delta_{\kappa,t-1}) / T$ and
//! $\dot\delta = 0$ before the first step.
//!
//! | index | observation | unit | range |
//! |---|---|---|---|
//! | 0 | $\delta_\kappa$ | rad | $(-\pi, \pi]$ |
//! | 1 | $\dot\delta_\kappa$ | rad/s | $(-\pi/T, \pi/T]$ |
//!
//! ## Action
//!
//! Each side's steering angle $u_\kappa$ (rad); any real value is accepted and clamped to
//! $[-u_{\kappa\max}, u_{\kappa\max}]$ ($0.5$ rad for the pursuer, $1$ rad for the evader).
//!
//! ## Dynamics
//!
//! Both cars follow Eq. (27), integrated by one explicit Euler step each from the same instant
//! ([`crate::dynamics::step_car`], run through its cached form
//! [`crate::dynamics::CarStepper`]): actions are computed from the state at $t$, then both cars
//! move to $t + T$. With `integrator = "exact_arc"` each car instead follows the exact arc of its
//! constant steering over the sample ([`crate::dynamics::step_car_exact_arc`]).
//!
//! ## Reward
//!
//! With $D_t$ the distance before the step and $D_{t+1}$ after it, the default
//! ([`RewardKind::ClosingDistance`], traced to the authors' group; `docs/hyperparameters.md`) is the closing distance normalised by its
//! largest possible value,
//!
//! $$ r_{p,t} = \frac{D_t - D_{t+1}}{(V_p + V_e)\thinspace T} \in [-1, 1], \qquad r_{e,t} = -r_{p,t}. $$
//!
//! [`RewardKind::Sparse`] gives $r_p = 1$ on the capturing step and $0$ otherwise.
//!
//! ## Termination
//!
//! Capture when the distance (Eq. 33) drops below the capture radius, checked after each step:
//!
//! $$ d = \sqrt{(x_e - x_p)^2 + (y_e - y_p)^2} < d_c \tag{33} $$
//!
//! The capture time is (steps taken) $\times T$, or (steps taken $+ 1$) $\times T$ with
//! `capture_time = "steps_plus_one"` ([`Game::capture_time`]). Truncation at the episode length (600 steps in
//! game 1, 3000 in games 2 and 3) is the caller's. The paper does not say when within a sample
//! the test is applied: by default ([`CaptureTest::AfterStep`]) after both robots have moved;
//! with [`CaptureTest::Sequential`] also after the pursuer's move and before the evader's,
//! as if the pursuer moved first.
//!
//! ## Starting state
//!
//! The pursuer at its configured pose (the paper: $(0, 0)$, heading 0); the evader at the given
//! start with its configured heading (the paper: heading 0, position random in training or one of
//! the tables' starts in evaluation).
//!
//! ## Parameters
//!
//! | symbol | field | default | unit |
//! |---|---|---|---|
//! | $V_p$, $L_p$, $u_{p\max}$ | `pursuer.speed`, `.wheelbase`, `.max_steer` | 2, 0.3, 0.5 | m/s, m, rad |
//! | $V_e$, $L_e$, $u_{e\max}$ | `evader.speed`, `.wheelbase`, `.max_steer` | 1, 0.3, 1.0 | m/s, m, rad |
//! | $T$ | `dt` | 0.05 | s |
//! | $d_c$ | `capture_radius` | 0.1 | m |
//! | $\bar d$ | `d_bar` (optional override) | $L_p/\tan u_{p\max} \approx 0.549$ | m |

use rgfacl_math as math;
use serde::{Deserialize, Serialize};

use crate::config::{
    CaptureTest, CaptureTime, CheckedGameConfig, ConfigError, GameConfig, Integrator, RewardKind,
    RobotConfig,
};
use crate::dynamics::{step_car_exact_arc, wrap_angle, CarState, CarStepper};

/// Which robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The pursuer $p$.
    Pursuer,
    /// The evader $e$.
    Evader,
}

impl std::str::FromStr for Side {
    type Err = GameError;
    /// `"pursuer"` or `"evader"`.
    fn from_str(s: &str) -> Result<Self, GameError> {
        match s {
            "pursuer" => Ok(Side::Pursuer),
            "evader" => Ok(Side::Evader),
            other => Err(GameError::UnknownSide {
                found: other.to_string(),
            }),
        }
    }
}

impl Side {
    /// Both sides, pursuer first.
    pub const BOTH: [Side; 2] = [Side::Pursuer, Side::Evader];

    /// 0 for the pursuer, 1 for the evader.
    #[inline]
    pub fn index(self) -> usize {
        match self {
            Side::Pursuer => 0,
            Side::Evader => 1,
        }
    }

    /// The opponent.
    #[inline]
    pub fn other(self) -> Side {
        match self {
            Side::Pursuer => Side::Evader,
            Side::Evader => Side::Pursuer,
        }
    }
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Side::Pursuer => "pursuer",
            Side::Evader => "evader",
        })
    }
}

/// What can go wrong when naming a [`Side`] or checking a [`Game`] that did not come from
/// [`Game::new`] (a deserialised one).
#[derive(Debug, thiserror::Error)]
pub enum GameError {
    /// A side name that is neither `"pursuer"` nor `"evader"`.
    #[error("side must be \"pursuer\" or \"evader\", got {found:?}")]
    UnknownSide {
        /// The name given.
        found: String,
    },
    /// The saved configuration failed [`GameConfig::validate`].
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// Stepping constants that are not those of the game's configuration.
    #[error("the game's stepping constants do not match its configuration")]
    StepperMismatch,
    /// A NaN or infinite number in the game's state.
    #[error("the game state holds a non-finite number")]
    NonFiniteState,
}

/// A steering value that is NaN or infinite, refused by [`Game::checked_step`].
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{side:?} steering must be a finite number (rad), found {value}")]
pub struct NonFiniteSteer {
    /// The robot.
    pub side: Side,
    /// The value found.
    pub value: f64,
}

/// What one [`Game::step`] produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// $d < d_c$ after the step.
    pub captured: bool,
    /// Distance $d$ after the step (m).
    pub distance: f64,
    /// The pursuer's reward for the step; the evader's is its negative.
    pub reward_pursuer: f64,
}

impl StepOutcome {
    /// The evader's reward, $-r_p$.
    #[inline]
    pub fn reward_evader(&self) -> f64 {
        -self.reward_pursuer
    }

    /// The reward of `side`.
    #[inline]
    pub fn reward(&self, side: Side) -> f64 {
        match side {
            Side::Pursuer => self.reward_pursuer,
            Side::Evader => -self.reward_pursuer,
        }
    }
}

/// The game state: both cars, the step count and what the observations need. Plain data (no heap);
/// stepping, observing and resetting never allocate. Serialises its configuration and its state
/// only ([`SavedGame`]: both poses, the step count, the rates of the angle differences, whether
/// it has captured), for saving a game part-way (e.g. Python's pickle); what follows from them
/// (the stepping constants, $\bar d$, the reward scale, the distance and the angles) is worked
/// out again when it is read, and reading checks the configuration and the numbers.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(into = "SavedGame", try_from = "SavedGame")]
pub struct Game {
    pub(crate) cfg: CheckedGameConfig,
    d_bar: f64,
    /// $1 / ((V_p + V_e) T)$.
    pub(crate) reward_scale: f64,
    /// Eq. (27) for the pursuer and the evader with `cfg.dt`, constants worked out once.
    steppers: [CarStepper; 2],
    pub(crate) pursuer: CarState,
    pub(crate) evader: CarState,
    pub(crate) steps: usize,
    pub(crate) distance: f64,
    pub(crate) los: f64,
    pub(crate) delta: [f64; 2],
    pub(crate) delta_dot: [f64; 2],
    pub(crate) captured: bool,
}

/// What a [`Game`] serialises: its configuration and its state, nothing derived from them.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedGame {
    /// The configuration.
    pub cfg: GameConfig,
    /// The pursuer's pose.
    pub pursuer: CarState,
    /// The evader's pose.
    pub evader: CarState,
    /// Steps since the episode began.
    pub steps: usize,
    /// $\dot\delta$ of the pursuer and the evader (rad/s): the one observation the poses do not
    /// determine.
    pub delta_dot: [f64; 2],
    /// Whether the pursuer has captured (with the sequential capture test, possibly part-way
    /// through the last step, so not a function of the poses).
    pub captured: bool,
}

impl From<Game> for SavedGame {
    fn from(g: Game) -> Self {
        SavedGame {
            cfg: g.cfg.into_inner(),
            pursuer: g.pursuer,
            evader: g.evader,
            steps: g.steps,
            delta_dot: g.delta_dot,
            captured: g.captured,
        }
    }
}

impl TryFrom<SavedGame> for Game {
    type Error = GameError;

    fn try_from(s: SavedGame) -> Result<Self, GameError> {
        let cfg = s.cfg.checked()?;
        let mut g = Game::from_states(&cfg, s.pursuer, s.evader);
        g.steps = s.steps;
        g.delta_dot = s.delta_dot;
        g.captured = s.captured;
        g.check()?;
        Ok(g)
    }
}

impl Game {
    /// A game with the pursuer at its configured pose and the evader at `evader_start` with its
    /// configured heading.
    pub fn new(cfg: &CheckedGameConfig, evader_start: (f64, f64)) -> Self {
        let p = CarState::new(cfg.pursuer.x, cfg.pursuer.y, cfg.pursuer.theta);
        let e = CarState::new(evader_start.0, evader_start.1, cfg.evader.theta);
        Self::from_states(cfg, p, e)
    }

    /// A game from arbitrary poses of both cars (headings are wrapped).
    pub fn from_states(cfg: &CheckedGameConfig, pursuer: CarState, evader: CarState) -> Self {
        let mut g = Self {
            cfg: cfg.clone(),
            d_bar: cfg.d_bar(),
            reward_scale: 1.0 / ((cfg.pursuer.speed + cfg.evader.speed) * cfg.dt),
            steppers: [
                CarStepper::new(&cfg.pursuer, cfg.dt),
                CarStepper::new(&cfg.evader, cfg.dt),
            ],
            pursuer,
            evader,
            steps: 0,
            distance: 0.0,
            los: 0.0,
            delta: [0.0; 2],
            delta_dot: [0.0; 2],
            captured: false,
        };
        g.reset_states(pursuer, evader);
        g
    }

    /// Starts a new episode: pursuer at its configured pose, evader at `evader_start`.
    pub fn reset(&mut self, evader_start: (f64, f64)) {
        let p = CarState::new(
            self.cfg.pursuer.x,
            self.cfg.pursuer.y,
            self.cfg.pursuer.theta,
        );
        let e = CarState::new(evader_start.0, evader_start.1, self.cfg.evader.theta);
        self.reset_states(p, e);
    }

    /// Starts a new episode from arbitrary poses.
    pub fn reset_states(&mut self, pursuer: CarState, evader: CarState) {
        self.pursuer = CarState::new(pursuer.x, pursuer.y, pursuer.theta);
        self.evader = CarState::new(evader.x, evader.y, evader.theta);
        self.steps = 0;
        self.update_geometry();
        self.delta_dot = [0.0; 2];
        self.captured = self.distance < self.cfg.capture_radius;
    }

    /// Check a game that did not come from [`Game::new`] (e.g. deserialised): finite state (its
    /// configuration is a [`CheckedGameConfig`]).
    pub fn check(&self) -> Result<(), GameError> {
        let steppers = [
            CarStepper::new(&self.cfg.pursuer, self.cfg.dt),
            CarStepper::new(&self.cfg.evader, self.cfg.dt),
        ];
        if self.steppers != steppers {
            return Err(GameError::StepperMismatch);
        }
        let nums = [
            self.d_bar,
            self.reward_scale,
            self.pursuer.x,
            self.pursuer.y,
            self.pursuer.theta,
            self.evader.x,
            self.evader.y,
            self.evader.theta,
            self.distance,
            self.los,
            self.delta[0],
            self.delta[1],
            self.delta_dot[0],
            self.delta_dot[1],
        ];
        if nums.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(GameError::NonFiniteState)
        }
    }

    /// [`Game::step`] for steering from outside the library: a NaN or infinite `u_p` or `u_e`
    /// is refused (the game is left unchanged) instead of propagating into the state.
    pub fn checked_step(&mut self, u_p: f64, u_e: f64) -> Result<StepOutcome, NonFiniteSteer> {
        for (side, u) in [(Side::Pursuer, u_p), (Side::Evader, u_e)] {
            if !u.is_finite() {
                return Err(NonFiniteSteer { side, value: u });
            }
        }
        Ok(self.step(u_p, u_e))
    }

    /// Advances both cars by one sample with steering `u_p` and `u_e` (each clamped to its robot's
    /// limit), then checks capture and computes the reward. The steering must be finite (the
    /// library's strategies and learners only produce finite values; it is checked in debug
    /// builds); [`Game::checked_step`] checks it for callers that cannot promise that.
    #[inline]
    pub fn step(&mut self, u_p: f64, u_e: f64) -> StepOutcome {
        debug_assert!(u_p.is_finite() && u_e.is_finite(), "non-finite steering");
        let before = self.distance;
        let dt = self.cfg.dt;
        self.pursuer = match self.cfg.integrator {
            Integrator::Euler => self.steppers[0].step(&self.pursuer, u_p),
            Integrator::ExactArc => step_car_exact_arc(&self.pursuer, u_p, &self.cfg.pursuer, dt),
        };
        let captured_midway = self.cfg.capture_test == CaptureTest::Sequential && {
            let (dx, dy) = (
                self.evader.x - self.pursuer.x,
                self.evader.y - self.pursuer.y,
            );
            (dx * dx + dy * dy).sqrt() < self.cfg.capture_radius
        };
        self.evader = match self.cfg.integrator {
            Integrator::Euler => self.steppers[1].step(&self.evader, u_e),
            Integrator::ExactArc => step_car_exact_arc(&self.evader, u_e, &self.cfg.evader, dt),
        };
        self.steps += 1;
        let old_delta = self.delta;
        self.update_geometry();
        self.delta_dot = [
            wrap_angle(self.delta[0] - old_delta[0]) / dt,
            wrap_angle(self.delta[1] - old_delta[1]) / dt,
        ];
        self.captured = captured_midway || self.distance < self.cfg.capture_radius;
        let captured = self.captured;
        let mut reward_pursuer = match self.cfg.reward {
            RewardKind::ClosingDistance => (before - self.distance) * self.reward_scale,
            RewardKind::Sparse => {
                if captured {
                    1.0
                } else {
                    0.0
                }
            }
        };
        if captured {
            reward_pursuer += self.cfg.capture_reward;
        }
        StepOutcome {
            captured,
            distance: self.distance,
            reward_pursuer,
        }
    }

    #[inline]
    fn update_geometry(&mut self) {
        let dx = self.evader.x - self.pursuer.x;
        let dy = self.evader.y - self.pursuer.y;
        self.distance = (dx * dx + dy * dy).sqrt();
        self.los = math::atan2(dy, dx);
        self.delta = [
            wrap_angle(self.los - self.pursuer.theta),
            wrap_angle(self.los - self.evader.theta),
        ];
    }

    /// The learner's state for `side`: $[\delta_\kappa, \dot\delta_\kappa]$ (rad, rad/s).
    #[inline]
    pub fn observe(&self, side: Side) -> [f64; 2] {
        [self.delta[side.index()], self.delta_dot[side.index()]]
    }

    /// $\delta_\kappa$ of Eq. (29), wrapped into $(-\pi, \pi]$.
    #[inline]
    pub fn delta(&self, side: Side) -> f64 {
        self.delta[side.index()]
    }

    /// The LoS angle $\lambda = \operatorname{atan2}(y_e - y_p, x_e - x_p)$ (rad).
    #[inline]
    pub fn los_angle(&self) -> f64 {
        self.los
    }

    /// Distance $d$ (Eq. 33) (m).
    #[inline]
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// Whether the evader has been captured: $d < d_c$ now or, under
    /// [`CaptureTest::Sequential`], at the last step's midway test.
    #[inline]
    pub fn is_captured(&self) -> bool {
        self.captured
    }

    /// Steps taken since the start or the last reset.
    #[inline]
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Elapsed time, steps $\times T$ (s).
    #[inline]
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.cfg.dt
    }

    /// The time to report for a capture now, by the config's `capture_time` count: steps
    /// $\times T$ (the default, the same as [`Game::time`]) or (steps $+ 1$) $\times T$ (0 when
    /// no step has been taken).
    #[inline]
    pub fn capture_time(&self) -> f64 {
        match self.cfg.capture_time {
            CaptureTime::Steps => self.time(),
            CaptureTime::StepsPlusOne if self.steps == 0 => 0.0,
            CaptureTime::StepsPlusOne => (self.steps + 1) as f64 * self.cfg.dt,
        }
    }

    /// The pursuer's pose.
    #[inline]
    pub fn pursuer(&self) -> &CarState {
        &self.pursuer
    }

    /// The evader's pose.
    #[inline]
    pub fn evader(&self) -> &CarState {
        &self.evader
    }

    /// The pose of `side`.
    #[inline]
    pub fn car(&self, side: Side) -> &CarState {
        match side {
            Side::Pursuer => &self.pursuer,
            Side::Evader => &self.evader,
        }
    }

    /// The parameters of `side`.
    #[inline]
    pub fn robot(&self, side: Side) -> &RobotConfig {
        match side {
            Side::Pursuer => &self.cfg.pursuer,
            Side::Evader => &self.cfg.evader,
        }
    }

    /// The intelligent evader's switching distance $\bar d$ (Eq. 32 or the override) (m).
    #[inline]
    pub fn d_bar(&self) -> f64 {
        self.d_bar
    }

    /// The configuration this game was built from.
    #[inline]
    pub fn config(&self) -> &CheckedGameConfig {
        &self.cfg
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn a_saved_game_holds_its_configuration_and_state_only_and_continues_exactly() {
        for cfg in [
            GameConfig::default(),
            GameConfig {
                integrator: Integrator::Euler,
                ..GameConfig::default()
            },
        ] {
            let mut g = Game::new(&cfg.clone().checked().unwrap(), (-5.0, 9.0));
            for k in 0..37 {
                g.step(0.3 * (k as f64).sin(), -0.2);
            }
            let text = serde_json::to_string(&g).unwrap();
            for derived in [
                "steppers",
                "d_bar\":",
                "reward_scale",
                "\"los\"",
                "\"distance\"",
            ] {
                assert!(!text.contains(derived), "{derived} in {text}");
            }
            let mut back: Game = serde_json::from_str(&text).unwrap();
            assert_eq!(serde_json::to_string(&back).unwrap(), text);
            for _ in 0..50 {
                let (a, b) = (g.step(0.1, 0.4), back.step(0.1, 0.4));
                assert_eq!(format!("{a:?}"), format!("{b:?}"));
                assert_eq!(g.observe(Side::Pursuer), back.observe(Side::Pursuer));
            }
            // Reading checks: a derived field is an unknown key, a bad configuration or a
            // non-finite pose is refused.
            let with_derived = text.replacen('{', "{\"d_bar\":0.5,", 1);
            assert!(serde_json::from_str::<Game>(&with_derived).is_err());
            let bad_dt = text.replace("\"dt\":0.05", "\"dt\":-1.0");
            assert_ne!(bad_dt, text);
            let e = serde_json::from_str::<Game>(&bad_dt)
                .unwrap_err()
                .to_string();
            assert!(e.contains("dt"), "{e}");
        }
    }

    #[test]
    fn checked_step_refuses_non_finite_steering_and_leaves_the_game_alone() {
        let cfg = GameConfig::default();
        let mut g = Game::new(&cfg.clone().checked().unwrap(), (-5.0, 9.0));
        let before = (*g.pursuer(), *g.evader(), g.steps());
        for (u_p, u_e) in [
            (f64::NAN, 0.0),
            (0.0, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NAN),
        ] {
            let e = g.checked_step(u_p, u_e).unwrap_err();
            assert!(e.to_string().contains("finite"), "{e}");
        }
        assert_eq!((*g.pursuer(), *g.evader(), g.steps()), before);
        assert!(g.checked_step(0.1, -0.1).is_ok());
        assert_eq!(g.steps(), 1);
    }

    #[test]
    fn initial_observation_has_zero_rate() {
        let g = Game::new(&Default::default(), (-5.0, 9.0));
        let los = 9f64.atan2(-5.0);
        assert_eq!(g.observe(Side::Pursuer), [los, 0.0]);
        assert_eq!(g.observe(Side::Evader), [los, 0.0]);
        assert_eq!(g.distance(), (25.0f64 + 81.0).sqrt());
        assert_eq!((g.steps(), g.time()), (0, 0.0));
    }

    #[test]
    fn delta_dot_uses_the_wrapped_difference() {
        // Evader just behind the pursuer's left-rear, LoS near +pi: moving the pursuer along x
        // pushes the LoS across the +-pi cut; the rate must stay small, not jump by 2pi/T.
        let cfg = GameConfig::default();
        let mut g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(-5.0, 1e-3, 0.0),
        );
        assert!(g.delta(Side::Pursuer) > 3.0);
        g.step(0.0, 0.0);
        // Pursuer moved 0.1 m along +x, the evader 0.05 m along +x: LoS still ~pi.
        let [delta, rate] = g.observe(Side::Pursuer);
        assert!(delta > 3.0);
        assert!(rate.abs() < 1.0, "rate {rate}");
        // Now cross the cut: evader just below the axis.
        let mut g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(-5.0, 1e-4, -PI / 2.0),
        );
        g.step(0.0, 0.0);
        let [delta, rate] = g.observe(Side::Pursuer);
        assert!(delta < -3.0, "crossed to the negative side: {delta}");
        assert!(rate.abs() < 1.0, "rate {rate}");
    }

    #[test]
    fn closing_distance_reward_is_normalised_and_antisymmetric() {
        let cfg = GameConfig::default();
        // Head-on: the pursuer runs at the evader which runs at the pursuer -> closing at V_p + V_e.
        let mut g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(10.0, 0.0, PI),
        );
        let out = g.step(0.0, 0.0);
        assert!((out.reward_pursuer - 1.0).abs() < 1e-12, "{out:?}");
        assert_eq!(out.reward_evader(), -out.reward_pursuer);
        assert_eq!(out.reward(Side::Evader), -out.reward_pursuer);
        assert!(!out.captured);
        assert!((out.distance - (10.0 - 0.15)).abs() < 1e-12);
    }

    #[test]
    fn capture_is_strictly_below_the_radius() {
        let cfg = GameConfig::default();
        let g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(0.1, 0.0, 0.0),
        );
        assert!(!g.is_captured(), "d = d_c is not a capture");
        let mut g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(0.22, 0.0, 0.0),
        );
        // The pursuer gains 0.05 m per step: 0.17 after one, 0.12 after two, 0.07 after three.
        assert!(!g.step(0.0, 0.0).captured);
        let two = g.step(0.0, 0.0);
        assert!(!two.captured);
        assert!((two.distance - 0.12).abs() < 1e-12);
        let three = g.step(0.0, 0.0);
        assert!(three.captured);
        assert_eq!(g.steps(), 3);
        assert!((g.time() - 0.15).abs() < 1e-12);
    }

    #[test]
    fn sparse_reward_pays_only_on_capture() {
        let cfg = GameConfig {
            reward: RewardKind::Sparse,
            ..GameConfig::default()
        };
        let mut g = Game::from_states(
            &cfg.clone().checked().unwrap(),
            CarState::new(0.0, 0.0, 0.0),
            CarState::new(0.3, 0.0, PI),
        );
        assert_eq!(g.step(0.0, 0.0).reward_pursuer, 0.0);
        let out = g.step(0.0, 0.0);
        assert!(out.captured);
        assert_eq!(out.reward_pursuer, 1.0);
        assert_eq!(out.reward_evader(), -1.0);
    }

    #[test]
    fn reset_restores_the_start() {
        let cfg = GameConfig::default();
        let mut g = Game::new(&cfg.clone().checked().unwrap(), (3.0, 4.0));
        let fresh = g.clone();
        for _ in 0..10 {
            g.step(0.3, -0.7);
        }
        g.reset((3.0, 4.0));
        assert_eq!(g.pursuer(), fresh.pursuer());
        assert_eq!(g.evader(), fresh.evader());
        assert_eq!(g.observe(Side::Pursuer), fresh.observe(Side::Pursuer));
        assert_eq!(g.observe(Side::Evader), fresh.observe(Side::Evader));
        assert_eq!(g.steps(), 0);
    }

    #[test]
    fn sequential_capture_test_catches_a_pass_between_the_two_moves() {
        // The pursuer steps 0.1 m onto 0.06 m behind where the evader was; the evader then
        // steps 0.05 m away, ending 0.11 m ahead: a capture only for the sequential test.
        let mut cfg = GameConfig::default();
        let p = CarState::new(0.0, 0.0, 0.0);
        let e = CarState::new(0.16, 0.0, 0.0);
        let mut g = Game::from_states(&cfg.clone().checked().unwrap(), p, e);
        let out = g.step(0.0, 0.0);
        assert!(!out.captured && !g.is_captured());
        assert!(out.distance > cfg.capture_radius);
        cfg.capture_test = CaptureTest::Sequential;
        let mut g = Game::from_states(&cfg.clone().checked().unwrap(), p, e);
        let out = g.step(0.0, 0.0);
        assert!(out.captured && g.is_captured());
        assert!(
            out.distance > cfg.capture_radius,
            "captured midway, not at the end"
        );
        g.reset_states(p, e);
        assert!(!g.is_captured(), "a reset clears the capture");
    }
}
