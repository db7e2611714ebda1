//! Game configuration: the constants of Section 6 of the paper as checked defaults.
//!
//! [`GameConfig::default()`] is the paper's game: a pursuer with $V_p = 2$ m/s, $L_p = 0.3$ m,
//! $|u_p| \le 0.5$ rad starting at $(0, 0)$ with heading $0$; an evader with $V_e = 1$ m/s,
//! $L_e = 0.3$ m, $|u_e| \le 1$ rad and heading $0$; sampling time $T = 0.05$ s and capture
//! radius $d_c = 0.1$ m. Every field can be changed from a TOML file; unknown keys are rejected.
//!
//! ```toml
//! dt = 0.05                 # sampling time T (s)
//! capture_radius = 0.1      # d_c (m)
//! reward = "closing_distance"
//! integrator = "exact_arc"  # Eq. 27 solved exactly for the steering held over a sample; or "euler"
//! capture_time = "steps_plus_one"  # capture time (steps + 1) x T; or "steps": steps x T
//!
//! [pursuer]                 # a partial table keeps the pursuer's other defaults
//! speed = 2.0               # V (m/s)
//! wheelbase = 0.3           # L (m)
//! max_steer = 0.5           # u_max (rad)
//! x = 0.0                   # start (m)
//! y = 0.0
//! theta = 0.0               # start heading (rad)
//!
//! [evader]
//! speed = 1.0
//! ```
//!
//! A partial `[pursuer]` or `[evader]` table is filled from *that robot's* paper defaults, not from
//! a shared robot default.

use rgfacl_math as math;
use std::f64::consts::FRAC_PI_2;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Deserializer, Serialize};

use crate::toml_text::{describe_error, one_line};

/// Ways a configuration can be wrong. Each message names the field and the value found.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// A quantity that must be a positive, finite number is not.
    #[error("`{field}` must be a finite number > 0, found {value}")]
    NotPositive {
        /// Dotted path of the field, e.g. `pursuer.speed`.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A quantity that must be finite (a start position or heading) is not.
    #[error("`{field}` must be a finite number, found {value}")]
    NotFinite {
        /// Dotted path of the field, e.g. `evader.x`.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// A quantity outside the range this simulation accepts (far beyond any physical robot or
    /// game, where distances, times or learning would overflow).
    #[error("`{field}` must be {range}, found {value}")]
    OutOfRange {
        /// Dotted path of the field, e.g. `dt`.
        field: &'static str,
        /// The value found.
        value: f64,
        /// The accepted range, in words.
        range: &'static str,
    },
    /// A steering limit at or beyond $\pi/2$, where $\tan u$ of Eq. (27) is unbounded.
    #[error("`{field}` must be below pi/2 = 1.5707963 rad (tan(u) in Eq. 27 is unbounded there), found {value}")]
    SteerTooLarge {
        /// Dotted path of the field, e.g. `evader.max_steer`.
        field: &'static str,
        /// The value found.
        value: f64,
    },
    /// The TOML text could not be parsed or had an unknown key or a wrong type.
    #[error("invalid config{}: {message}", location.as_deref().map(|l| format!(" at {l}")).unwrap_or_default())]
    Toml {
        /// `file:line:column` or `line:column` of the problem, when known.
        location: Option<String>,
        /// The parser's message on one line (e.g. "unknown field `spede`, expected one of ...").
        message: String,
    },
    /// A configuration could not be written as TOML (never expected for a valid one).
    #[error("cannot write the configuration as TOML: {0}")]
    TomlWrite(String),
    /// The config file is larger than [`MAX_CONFIG_BYTES`] (no configuration is that long).
    #[error("config file `{}` is larger than the limit of {limit} bytes", path.display())]
    TooLarge {
        /// The file asked for.
        path: PathBuf,
        /// The limit, [`MAX_CONFIG_BYTES`].
        limit: u64,
    },
    /// The config file could not be read.
    #[error("cannot read config file `{}`: {source}", path.display())]
    Io {
        /// The file asked for.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// What the learner is rewarded for; see [`crate::game`] for the formulas.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RewardKind {
    /// $r_t = (D_t - D_{t+1}) / ((V_p + V_e) T)$ for the pursuer, its negative for the evader
    /// (traced to the authors' group; `docs/hyperparameters.md`). Lies in $[-1, 1]$.
    #[default]
    ClosingDistance,
    /// $r_t = 1$ for the pursuer on the step that captures, $0$ otherwise; negated for the evader.
    Sparse,
}

/// When the capture test $d < d_c$ (Eq. 33) is applied within a sample. The paper does not say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CaptureTest {
    /// After both robots have moved (they move simultaneously). Reproduces Table 2's classical
    /// row to the sample at three of its four starts.
    #[default]
    AfterStep,
    /// Also after the pursuer's move and before the evader's, as if within a sample the pursuer
    /// moved first (both steering commands still come from the state at $t$).
    Sequential,
}

/// How Eq. (27) is integrated over one sample (the steering held constant over it either way).
/// The paper does not say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// One explicit Euler step from the heading at the start of the sample
    /// ([`crate::dynamics::step_car`]).
    Euler,
    /// The exact solution for constant steering: a circular arc of radius $L / \tan u$, or a
    /// straight segment when $u = 0$ ([`crate::dynamics::step_car_exact_arc`]). The default:
    /// the exact solution of Eq. 27 for the sampled steering, the one model under which all
    /// four classical times of Table 2 come out as printed.
    #[default]
    ExactArc,
}

/// How a capture time is counted from the number of samples played. The paper reports whole
/// multiples of $T$ but does not say which.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CaptureTime {
    /// (steps taken) $\times T$: the time at the end of the capturing sample.
    Steps,
    /// (steps taken $+ 1$) $\times T$, as if the sample in which capture is detected were counted
    /// too. A capture at the start (no step taken) still counts as time 0. The default.
    #[default]
    StepsPlusOne,
}

/// One car-like robot: its parameters (Eq. 27) and its starting pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// Speed $V$ (m/s), constant.
    pub speed: f64,
    /// Wheelbase $L$ (m).
    pub wheelbase: f64,
    /// Steering limit $u_{\max}$ (rad); steering is clamped to $[-u_{\max}, u_{\max}]$.
    pub max_steer: f64,
    /// Start position $x$ (m). For the evader this is only the fallback start: games take an
    /// explicit evader start.
    pub x: f64,
    /// Start position $y$ (m) (see `x`).
    pub y: f64,
    /// Start heading $\theta$ (rad).
    pub theta: f64,
}

impl RobotConfig {
    /// The paper's pursuer: $V_p = 2$, $L_p = 0.3$, $u_{p\max} = 0.5$, start $(0, 0)$, heading 0.
    pub const PAPER_PURSUER: RobotConfig = RobotConfig {
        speed: 2.0,
        wheelbase: 0.3,
        max_steer: 0.5,
        x: 0.0,
        y: 0.0,
        theta: 0.0,
    };

    /// The paper's evader: $V_e = 1$, $L_e = 0.3$, $u_{e\max} = 1$, heading 0. The paper draws its
    /// start at random; the fallback start $(-10, -10)$ is the one of its Figs. 4-9.
    pub const PAPER_EVADER: RobotConfig = RobotConfig {
        speed: 1.0,
        wheelbase: 0.3,
        max_steer: 1.0,
        x: -10.0,
        y: -10.0,
        theta: 0.0,
    };

    /// Checks this robot; `names` are the dotted field names used in error messages, in the
    /// order speed, wheelbase, max_steer, x, y, theta.
    fn validate(&self, names: [&'static str; 6]) -> Result<(), ConfigError> {
        positive(names[0], self.speed)?;
        at_most(names[0], self.speed, MAX_SPEED, "in (0, 1000] m/s")?;
        positive(names[1], self.wheelbase)?;
        at_most(names[1], self.wheelbase, MAX_LENGTH, "in (0, 10000] m")?;
        positive(names[2], self.max_steer)?;
        if self.max_steer >= FRAC_PI_2 {
            return Err(ConfigError::SteerTooLarge {
                field: names[2],
                value: self.max_steer,
            });
        }
        finite(names[3], self.x)?;
        at_most(names[3], self.x.abs(), MAX_LENGTH, "within +-10000 m")?;
        finite(names[4], self.y)?;
        at_most(names[4], self.y.abs(), MAX_LENGTH, "within +-10000 m")?;
        finite(names[5], self.theta)?;
        at_most(names[5], self.theta.abs(), MAX_ANGLE, "within +-1000 rad")?;
        Ok(())
    }

    /// The smallest turning radius $L / \tan(u_{\max})$ (m).
    pub fn min_turn_radius(&self) -> f64 {
        self.wheelbase / math::tan(self.max_steer)
    }
}

/// A partial robot table read from TOML; missing fields keep the robot's own defaults.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotPatch {
    speed: Option<f64>,
    wheelbase: Option<f64>,
    max_steer: Option<f64>,
    x: Option<f64>,
    y: Option<f64>,
    theta: Option<f64>,
}

impl RobotPatch {
    fn apply(self, mut base: RobotConfig) -> RobotConfig {
        let fields = [
            (self.speed, &mut base.speed),
            (self.wheelbase, &mut base.wheelbase),
            (self.max_steer, &mut base.max_steer),
            (self.x, &mut base.x),
            (self.y, &mut base.y),
            (self.theta, &mut base.theta),
        ];
        for (patch, slot) in fields {
            if let Some(v) = patch {
                *slot = v;
            }
        }
        base
    }
}

fn de_pursuer<'de, D: Deserializer<'de>>(d: D) -> Result<RobotConfig, D::Error> {
    Ok(RobotPatch::deserialize(d)?.apply(RobotConfig::PAPER_PURSUER))
}

fn de_evader<'de, D: Deserializer<'de>>(d: D) -> Result<RobotConfig, D::Error> {
    Ok(RobotPatch::deserialize(d)?.apply(RobotConfig::PAPER_EVADER))
}

/// The whole game's configuration. `Default` is the paper's Section 6.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GameConfig {
    /// The pursuer's parameters and start pose.
    #[serde(deserialize_with = "de_pursuer")]
    pub pursuer: RobotConfig,
    /// The evader's parameters, start heading and fallback start position.
    #[serde(deserialize_with = "de_evader")]
    pub evader: RobotConfig,
    /// Sampling time $T$ (s): controllers act and the state is integrated every $T$.
    pub dt: f64,
    /// Capture radius $d_c$ (m): capture when $d < d_c$ (Eq. 33), checked after each step.
    pub capture_radius: f64,
    /// The learner's reward (default: the closing distance).
    pub reward: RewardKind,
    /// When the capture test is applied within a sample (default: after both robots moved).
    pub capture_test: CaptureTest,
    /// How Eq. (27) is integrated over a sample (default: the exact arc for the steering held
    /// over the sample; `configs/euler.toml` selects the earlier default, explicit Euler).
    pub integrator: Integrator,
    /// How capture times are counted (default: (steps + 1) $\times T$).
    pub capture_time: CaptureTime,
    /// Added to the pursuer's reward on the step that captures (negated for the evader).
    /// 0 (the default) leaves the closing-distance reward as it is; a positive value makes capture
    /// itself worth something, which the closing-distance reward alone does not.
    pub capture_reward: f64,
    /// Optional override of the intelligent evader's switching distance $\bar d$ (m). When absent
    /// (the default), $\bar d = L_p / \tan(u_{p\max})$ (Eq. 32), derived from the pursuer.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub d_bar: Option<f64>,
}

impl Default for GameConfig {
    fn default() -> Self {
        Self {
            pursuer: RobotConfig::PAPER_PURSUER,
            evader: RobotConfig::PAPER_EVADER,
            dt: 0.05,
            capture_radius: 0.1,
            reward: RewardKind::ClosingDistance,
            capture_test: CaptureTest::AfterStep,
            integrator: Integrator::ExactArc,
            capture_time: CaptureTime::StepsPlusOne,
            capture_reward: 0.0,
            d_bar: None,
        }
    }
}

/// A [`GameConfig`] that has passed [`GameConfig::validate`]: made only by
/// [`GameConfig::checked`] (or from the default), so a [`crate::game::Game`], which is built
/// from one, relies on the check without repeating it. Reads as the configuration (`Deref`) and
/// serialises as it; reading one (a cached value grid, say) checks it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GameConfig", into = "GameConfig")]
pub struct CheckedGameConfig(GameConfig);

impl TryFrom<GameConfig> for CheckedGameConfig {
    type Error = ConfigError;
    fn try_from(c: GameConfig) -> Result<Self, ConfigError> {
        c.checked()
    }
}

impl From<CheckedGameConfig> for GameConfig {
    fn from(c: CheckedGameConfig) -> Self {
        c.0
    }
}

impl CheckedGameConfig {
    /// The configuration.
    pub fn into_inner(self) -> GameConfig {
        self.0
    }
}

impl Default for CheckedGameConfig {
    /// The defaults, which are valid (a test checks it).
    fn default() -> Self {
        CheckedGameConfig(GameConfig::default())
    }
}

impl std::ops::Deref for CheckedGameConfig {
    type Target = GameConfig;
    fn deref(&self) -> &GameConfig {
        &self.0
    }
}

impl GameConfig {
    /// The configuration as a [`CheckedGameConfig`], after [`GameConfig::validate`].
    pub fn checked(self) -> Result<CheckedGameConfig, ConfigError> {
        self.validate()?;
        Ok(CheckedGameConfig(self))
    }

    /// Checks every field: positive and finite $T$, speeds, wheelbases, steering limits (below
    /// $\pi/2$), capture radius and $\bar d$ override; finite start poses.
    pub fn validate(&self) -> Result<(), ConfigError> {
        positive("dt", self.dt)?;
        at_most("dt", self.dt, MAX_DT, "in (0, 1] s")?;
        positive("capture_radius", self.capture_radius)?;
        at_most(
            "capture_radius",
            self.capture_radius,
            MAX_LENGTH,
            "in (0, 10000] m",
        )?;
        self.pursuer.validate([
            "pursuer.speed",
            "pursuer.wheelbase",
            "pursuer.max_steer",
            "pursuer.x",
            "pursuer.y",
            "pursuer.theta",
        ])?;
        self.evader.validate([
            "evader.speed",
            "evader.wheelbase",
            "evader.max_steer",
            "evader.x",
            "evader.y",
            "evader.theta",
        ])?;
        if let Some(d) = self.d_bar {
            positive("d_bar", d)?;
            at_most("d_bar", d, MAX_LENGTH, "in (0, 10000] m")?;
        }
        if !self.capture_reward.is_finite() {
            return Err(ConfigError::NotFinite {
                field: "capture_reward",
                value: self.capture_reward,
            });
        }
        at_most(
            "capture_reward",
            self.capture_reward.abs(),
            MAX_REWARD,
            "within +-1e6",
        )?;
        Ok(())
    }

    /// The intelligent evader's switching distance $\bar d$ (Eq. 32) unless overridden.
    pub fn d_bar(&self) -> f64 {
        self.d_bar.unwrap_or_else(|| self.pursuer.min_turn_radius())
    }

    /// Parses TOML (unknown keys rejected, missing keys defaulted) and validates the result.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        Self::parse(text, None)
    }

    /// Reads and parses a TOML file, then validates it; errors name the file and line.
    pub fn from_toml_file(path: impl AsRef<Path>) -> Result<Self, ConfigError> {
        let path = path.as_ref();
        Self::parse(&read_config_file(path)?, Some(path))
    }

    /// The configuration as TOML text (round-trips through [`GameConfig::from_toml_str`]).
    pub fn to_toml_string(&self) -> Result<String, ConfigError> {
        to_toml(self)
    }

    fn parse(text: &str, path: Option<&Path>) -> Result<Self, ConfigError> {
        let cfg: GameConfig = toml::from_str(text).map_err(|e| {
            let (location, message) = describe_error(&e, text, path);
            ConfigError::Toml { location, message }
        })?;
        cfg.validate()?;
        Ok(cfg)
    }
}

/// `value` as TOML text; an error rather than an empty string if it cannot be written.
pub fn to_toml<T: Serialize>(value: &T) -> Result<String, ConfigError> {
    toml::to_string(value).map_err(|e| ConfigError::TomlWrite(one_line(&e.to_string())))
}

/// The largest configuration file read (1 MiB): a config is a few hundred bytes, so anything
/// larger is a wrong path (`/dev/zero`, a data file), refused before it is read into memory.
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;

/// The text of a configuration file, at most [`MAX_CONFIG_BYTES`] long (read through a bounded
/// reader, so a device or a growing file cannot exhaust memory).
pub fn read_config_file(path: &Path) -> Result<String, ConfigError> {
    use std::io::Read as _;
    let io = |source| ConfigError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(MAX_CONFIG_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_CONFIG_BYTES {
        return Err(ConfigError::TooLarge {
            path: path.to_path_buf(),
            limit: MAX_CONFIG_BYTES,
        });
    }
    String::from_utf8(bytes).map_err(|e| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("not UTF-8 text ({e})"),
        ))
    })
}

fn positive(field: &'static str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ConfigError::NotPositive { field, value })
    }
}

/// The largest sampling time (s); the paper's is 0.05 s.
pub const MAX_DT: f64 = 1.0;
/// The largest speed (m/s); the paper's robots drive at 1 and 2 m/s.
pub const MAX_SPEED: f64 = 1e3;
/// The largest length or |coordinate| (m): wheelbase, capture radius, start positions.
pub const MAX_LENGTH: f64 = 1e4;
/// The largest |heading| (rad) of a start.
pub const MAX_ANGLE: f64 = 1e3;
/// The largest |capture reward|.
pub const MAX_REWARD: f64 = 1e6;

fn at_most(
    field: &'static str,
    value: f64,
    max: f64,
    range: &'static str,
) -> Result<(), ConfigError> {
    if value <= max {
        Ok(())
    } else {
        Err(ConfigError::OutOfRange {
            field,
            value,
            range,
        })
    }
}

fn finite(field: &'static str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::NotFinite { field, value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_valid_config_is_checked_and_reading_one_checks_it() {
        assert_eq!(
            GameConfig::default().checked().unwrap(),
            CheckedGameConfig::default()
        );
        let bad = GameConfig {
            dt: -0.05,
            ..Default::default()
        };
        assert!(bad
            .clone()
            .checked()
            .unwrap_err()
            .to_string()
            .contains("dt"));
        let text = serde_json::to_string(&bad).unwrap();
        let e = serde_json::from_str::<CheckedGameConfig>(&text).unwrap_err();
        assert!(e.to_string().contains("dt"), "{e}");
        // Written and read as the plain configuration.
        let good = serde_json::to_string(&CheckedGameConfig::default()).unwrap();
        assert_eq!(good, serde_json::to_string(&GameConfig::default()).unwrap());
        assert_eq!(
            serde_json::from_str::<CheckedGameConfig>(&good).unwrap(),
            CheckedGameConfig::default()
        );
    }

    #[test]
    fn default_is_the_papers_section_6() {
        let c = GameConfig::default();
        assert_eq!(c.pursuer.speed, 2.0);
        assert_eq!(c.pursuer.wheelbase, 0.3);
        assert_eq!(c.pursuer.max_steer, 0.5);
        assert_eq!((c.pursuer.x, c.pursuer.y, c.pursuer.theta), (0.0, 0.0, 0.0));
        assert_eq!(c.evader.speed, 1.0);
        assert_eq!(c.evader.wheelbase, 0.3);
        assert_eq!(c.evader.max_steer, 1.0);
        assert_eq!(c.evader.theta, 0.0);
        assert_eq!(c.dt, 0.05);
        assert_eq!(c.capture_radius, 0.1);
        assert_eq!(c.reward, RewardKind::ClosingDistance);
        c.validate().unwrap();
    }

    #[test]
    fn d_bar_is_eq_32_unless_overridden() {
        let mut c = GameConfig::default();
        assert!((c.d_bar() - 0.3 / 0.5f64.tan()).abs() < 1e-15);
        c.d_bar = Some(0.7);
        assert_eq!(c.d_bar(), 0.7);
    }

    #[test]
    fn empty_toml_is_the_default() {
        assert_eq!(
            GameConfig::from_toml_str("").unwrap(),
            GameConfig::default()
        );
    }

    #[test]
    fn toml_round_trips() {
        let c = GameConfig {
            dt: 0.01,
            reward: RewardKind::Sparse,
            d_bar: Some(0.4),
            ..GameConfig::default()
        };
        assert_eq!(
            GameConfig::from_toml_str(&c.to_toml_string().unwrap()).unwrap(),
            c
        );
    }

    #[test]
    fn partial_robot_table_keeps_that_robots_defaults() {
        let c = GameConfig::from_toml_str("[evader]\nspeed = 1.5\n").unwrap();
        assert_eq!(c.evader.speed, 1.5);
        assert_eq!(
            c.evader.max_steer, 1.0,
            "evader default, not the pursuer's 0.5"
        );
        assert_eq!(c.pursuer, RobotConfig::PAPER_PURSUER);
    }

    #[test]
    fn unknown_top_level_key_is_rejected_with_its_name_and_line() {
        let err = GameConfig::from_toml_str("dt = 0.05\nsampling = 3\n").unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("unknown field `sampling`"), "{msg}");
        assert!(msg.contains("2:1"), "{msg}");
        assert!(!msg.contains('\n'), "{msg}");
    }

    #[test]
    fn unknown_robot_key_is_rejected() {
        let msg = GameConfig::from_toml_str("[pursuer]\nspede = 2\n")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("unknown field `spede`"), "{msg}");
    }

    #[test]
    fn bad_values_name_the_field_and_value() {
        for (toml, field) in [
            ("dt = 0.0", "`dt`"),
            ("dt = -0.05", "`dt`"),
            ("dt = nan", "`dt`"),
            ("capture_radius = 0", "`capture_radius`"),
            ("[pursuer]\nspeed = -2.0", "`pursuer.speed`"),
            ("[evader]\nwheelbase = 0.0", "`evader.wheelbase`"),
            ("[evader]\nmax_steer = 0.0", "`evader.max_steer`"),
            ("[evader]\nmax_steer = 2.0", "`evader.max_steer`"),
            ("[pursuer]\nx = inf", "`pursuer.x`"),
            ("d_bar = -1.0", "`d_bar`"),
        ] {
            let msg = GameConfig::from_toml_str(toml).unwrap_err().to_string();
            assert!(msg.contains(field), "{toml:?} gave {msg}");
        }
    }

    #[test]
    fn capture_test_is_read_from_toml() {
        let c = GameConfig::from_toml_str("capture_test = \"sequential\"").unwrap();
        assert_eq!(c.capture_test, CaptureTest::Sequential);
        assert_eq!(GameConfig::default().capture_test, CaptureTest::AfterStep);
        let e = GameConfig::from_toml_str("capture_test = \"early\"").unwrap_err();
        assert!(
            e.to_string().contains("early") || e.to_string().contains("variant"),
            "{e}"
        );
    }

    #[test]
    fn unknown_reward_kind_is_rejected() {
        assert!(GameConfig::from_toml_str("reward = \"dense\"").is_err());
        assert_eq!(
            GameConfig::from_toml_str("reward = \"sparse\"")
                .unwrap()
                .reward,
            RewardKind::Sparse
        );
    }
}
