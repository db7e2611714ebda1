//! The values of the suite's other games behind one interface, shared by `rgfacl value --game`
//! and Python's `rgfacl.game_value(..., game=...)`: game names, configurations from key-value
//! maps (checked, unknown keys refused), the chauffeur's grid levels and a per-process cache of
//! its solved grids.

use crate::level::GridLevel;
use std::sync::{Arc, Mutex};

use serde::Serialize;

use crate::chauffeur::{solve_chauffeur, ChauffeurSpec, ChauffeurValue, ChauffeurValueError};
use crate::territory::{solve_territory, TerritoryValueError};
use pe_sim::chauffeur::{ChauffeurConfig, ChauffeurError};
use pe_sim::dynamics::CarState;
use pe_sim::territory::{TerritoryConfig, TerritoryError};

/// Why a suite value could not be given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SuiteError {
    /// Not a known game name.
    #[error(
        "unknown game `{0}`; expected one of: two-cars, homicidal-chauffeur, guarding-territory"
    )]
    UnknownGame(String),
    /// A configuration key or value was refused.
    #[error("{game} config: {message}")]
    Config {
        /// The game.
        game: &'static str,
        /// What is wrong (one line).
        message: String,
    },
    /// A grid level the chauffeur has no grid of (it has `ci` and `0`, the standard grid).
    #[error(
        "level for the homicidal chauffeur must be `ci` or `0` (the standard grid), found `{0}`"
    )]
    Level(GridLevel),
    /// The chauffeur's value failed.
    #[error(transparent)]
    Chauffeur(#[from] ChauffeurValueError),
    /// Guarding a territory's value failed.
    #[error(transparent)]
    Territory(#[from] TerritoryValueError),
    /// A player's numbers are not as many as the game takes.
    #[error("{what} takes {want} numbers, found {found}")]
    Count {
        /// The argument (`--pursuer`, `evader`).
        what: String,
        /// The counts it takes (`3`, `2 or 3`).
        want: &'static str,
        /// How many were given.
        found: usize,
    },
    /// A player's number is NaN or infinite.
    #[error("{what} must be finite numbers, found {x}")]
    NotFinite {
        /// The argument.
        what: String,
        /// The first such number.
        x: f64,
    },
    /// A grid level given for guarding a territory, whose value is in closed form.
    #[error("the level does not apply to guarding a territory (its value is in closed form)")]
    NoLevel,
    /// The game of two cars asked of the suite's interface (`pe_value::api` is its own).
    #[error("the game of two cars is valued by pe_value::api, not the suite's interface")]
    TwoCars,
}

/// A suite game's value as `rgfacl value --game G` and `rgfacl.game_value(game=G)` ask it:
/// the players' numbers (the chauffeur: the car's `(x, y, theta)` and the evader's `(x, y)` or
/// `(x, y, heading)`; the territory: the defender's and the invader's `(x, y)`), the
/// chauffeur's grid level (default `0`, the standard grid; none for the territory) and the
/// game's keys. Each front end parses its arguments into one and calls [`Self::value`].
#[derive(Debug, Clone, Copy)]
pub struct SuiteValueRequest<'a> {
    /// The game.
    pub game: SuiteGame,
    /// The pursuer's (the defender's) numbers.
    pub pursuer: &'a [f64],
    /// The evader's (the invader's) numbers.
    pub evader: &'a [f64],
    /// The chauffeur's grid level.
    pub level: Option<GridLevel>,
    /// The game's configuration keys.
    pub config: &'a serde_json::Map<String, serde_json::Value>,
    /// How the front end names the two players' arguments (`--pursuer`, `pursuer`).
    pub names: [&'a str; 2],
}

impl SuiteValueRequest<'_> {
    /// The value: the configuration, the level and the numbers checked, then solved (the
    /// chauffeur's grid once per process) or given in closed form.
    pub fn value(&self) -> Result<SuiteValue, SuiteError> {
        let [p_name, e_name] = self.names;
        match self.game {
            SuiteGame::HomicidalChauffeur => {
                let cfg = chauffeur_config(self.config)?;
                let spec = chauffeur_spec(self.level.unwrap_or_default())?;
                let p = check_numbers(p_name, self.pursuer, &[3], "3")?;
                let e = check_numbers(e_name, self.evader, &[2, 3], "2 or 3")?;
                chauffeur_value(&cfg, &spec, CarState::new(p[0], p[1], p[2]), (e[0], e[1]))
            }
            SuiteGame::GuardingTerritory => {
                if self.level.is_some() {
                    return Err(SuiteError::NoLevel);
                }
                let cfg = territory_config(self.config)?;
                let d =
                    check_numbers(&format!("{p_name} (the defender)"), self.pursuer, &[2], "2")?;
                let i = check_numbers(&format!("{e_name} (the invader)"), self.evader, &[2], "2")?;
                territory_value(&cfg, (d[0], d[1]), (i[0], i[1]))
            }
            SuiteGame::TwoCars => Err(SuiteError::TwoCars),
        }
    }
}

/// `xs` if it has one of `counts` numbers, all finite.
fn check_numbers<'x>(
    what: &str,
    xs: &'x [f64],
    counts: &[usize],
    want: &'static str,
) -> Result<&'x [f64], SuiteError> {
    if !counts.contains(&xs.len()) {
        return Err(SuiteError::Count {
            what: what.to_string(),
            want,
            found: xs.len(),
        });
    }
    if let Some(&x) = xs.iter().find(|x| !x.is_finite()) {
        return Err(SuiteError::NotFinite {
            what: what.to_string(),
            x,
        });
    }
    Ok(xs)
}

impl From<ChauffeurError> for SuiteError {
    fn from(e: ChauffeurError) -> Self {
        SuiteError::Chauffeur(e.into())
    }
}

impl From<TerritoryError> for SuiteError {
    fn from(e: TerritoryError) -> Self {
        SuiteError::Territory(e.into())
    }
}

/// The games of the suite.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SuiteGame {
    /// The paper's game of two cars (`pe_value::api`).
    TwoCars,
    /// Isaacs' homicidal chauffeur.
    HomicidalChauffeur,
    /// Guarding a territory.
    GuardingTerritory,
}

impl std::str::FromStr for SuiteGame {
    type Err = SuiteError;
    /// Dashes or underscores: `homicidal-chauffeur`, `guarding_territory`, `two-cars`.
    fn from_str(s: &str) -> Result<Self, SuiteError> {
        match s.replace('_', "-").as_str() {
            "two-cars" => Ok(SuiteGame::TwoCars),
            "homicidal-chauffeur" => Ok(SuiteGame::HomicidalChauffeur),
            "guarding-territory" => Ok(SuiteGame::GuardingTerritory),
            _ => Err(SuiteError::UnknownGame(s.into())),
        }
    }
}

fn from_map<T: serde::de::DeserializeOwned>(
    game: &'static str,
    map: &serde_json::Map<String, serde_json::Value>,
) -> Result<T, SuiteError> {
    serde_json::from_value(serde_json::Value::Object(map.clone())).map_err(|e| SuiteError::Config {
        game,
        message: pe_sim::toml_text::one_line(&e.to_string()),
    })
}

/// The chauffeur's configuration: its defaults with the keys of `map` (`pursuer_speed`,
/// `turn_radius`, `evader_speed`, `capture_radius`, `dt`, `max_steps`) set; checked.
pub fn chauffeur_config(
    map: &serde_json::Map<String, serde_json::Value>,
) -> Result<ChauffeurConfig, SuiteError> {
    let cfg: ChauffeurConfig = from_map("homicidal_chauffeur", map)?;
    cfg.validate()?;
    Ok(cfg)
}

/// Guarding a territory's configuration: its defaults with the keys of `map`
/// (`defender_speed`, `invader_speed`, `capture_radius`, `territory` as `[x, y]`,
/// `territory_radius`, `dt`, `max_steps`) set; checked.
pub fn territory_config(
    map: &serde_json::Map<String, serde_json::Value>,
) -> Result<TerritoryConfig, SuiteError> {
    let cfg: TerritoryConfig = from_map("guarding_territory", map)?;
    cfg.validate()?;
    Ok(cfg)
}

/// The chauffeur's grid of a level: `ci` ([`ChauffeurSpec::ci`]) or `0`, the standard grid
/// ([`ChauffeurSpec::standard`]).
pub fn chauffeur_spec(level: GridLevel) -> Result<ChauffeurSpec, SuiteError> {
    match level {
        GridLevel::Ci => Ok(ChauffeurSpec::ci()),
        GridLevel::Coarse => Ok(ChauffeurSpec::standard()),
        other => Err(SuiteError::Level(other)),
    }
}

type Cache = Vec<(ChauffeurConfig, ChauffeurSpec, Arc<ChauffeurValue>)>;
static CACHE: Mutex<Cache> = Mutex::new(Vec::new());

/// The chauffeur's value grid for `cfg` (its `dt` and `max_steps` do not matter) and `spec`,
/// solved once per process and kept (the last 8).
pub fn cached_chauffeur(
    cfg: &ChauffeurConfig,
    spec: &ChauffeurSpec,
) -> Result<Arc<ChauffeurValue>, SuiteError> {
    let key = ChauffeurConfig {
        dt: ChauffeurConfig::default().dt,
        max_steps: ChauffeurConfig::default().max_steps,
        ..*cfg
    };
    if let Ok(c) = CACHE.lock() {
        if let Some((_, _, v)) = c.iter().find(|(k, s, _)| *k == key && s == spec) {
            return Ok(Arc::clone(v));
        }
    }
    let v = Arc::new(solve_chauffeur(&key, spec)?);
    if let Ok(mut c) = CACHE.lock() {
        if c.len() >= 8 {
            c.remove(0);
        }
        c.push((key, *spec, Arc::clone(&v)));
    }
    Ok(v)
}

/// One value of the suite, as `rgfacl value --json` prints it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SuiteValue {
    /// The game.
    pub game: SuiteGame,
    /// The value: seconds to capture (the chauffeur) or the invader's distance to the territory
    /// at capture (m); `None` in JSON where the evader escapes.
    #[serde(serialize_with = "finite_or_null")]
    pub value: f64,
    /// Whether the evader escapes (the chauffeur only).
    pub escapes: bool,
    /// The stated error of the value (0 for a closed form).
    pub error_bound: f64,
    /// The unit of the value.
    pub unit: &'static str,
    /// How it was obtained.
    pub method: &'static str,
}

fn finite_or_null<S: serde::Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else {
        s.serialize_none()
    }
}

/// The chauffeur's value of a car pose and an evader position (world frame).
pub fn chauffeur_value(
    cfg: &ChauffeurConfig,
    spec: &ChauffeurSpec,
    pursuer: CarState,
    evader: (f64, f64),
) -> Result<SuiteValue, SuiteError> {
    for (f, v) in [
        ("pursuer.x", pursuer.x),
        ("pursuer.y", pursuer.y),
        ("pursuer.theta", pursuer.theta),
        ("evader.x", evader.0),
        ("evader.y", evader.1),
    ] {
        pe_sim::chauffeur::finite(f, v)?;
    }
    cfg.validate()?;
    spec.validate(cfg)?;
    // The domain is checked before minutes of solving.
    let (x, y) = pe_sim::chauffeur::to_car_frame(&pursuer, evader);
    let d = rgfacl_math::hypot(x, y);
    if d > spec.r_max {
        return Err(ChauffeurValueError::OutOfDomain {
            distance: d,
            r_max: spec.r_max,
        }
        .into());
    }
    let grid = cached_chauffeur(cfg, spec)?;
    let value = grid.value_world(&pursuer, evader)?;
    Ok(SuiteValue {
        game: SuiteGame::HomicidalChauffeur,
        value,
        escapes: value.is_infinite(),
        error_bound: grid.error_bound(),
        unit: "s",
        method: "semi-Lagrangian value iteration on the reduced state (pe_value::chauffeur)",
    })
}

/// Guarding a territory's value of a defender and an invader position (closed form).
pub fn territory_value(
    cfg: &TerritoryConfig,
    defender: (f64, f64),
    invader: (f64, f64),
) -> Result<SuiteValue, SuiteError> {
    let s = solve_territory(cfg, defender, invader)?;
    Ok(SuiteValue {
        game: SuiteGame::GuardingTerritory,
        value: s.value,
        escapes: false,
        error_bound: 0.0,
        unit: "m",
        method: "closed form from the dominance region (pe_value::territory)",
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn map(v: serde_json::Value) -> serde_json::Map<String, serde_json::Value> {
        v.as_object().unwrap().clone()
    }

    #[test]
    fn configs_from_maps_are_checked() {
        let c = chauffeur_config(&map(json!({"evader_speed": 0.3}))).unwrap();
        assert_eq!(c.evader_speed, 0.3);
        for bad in [
            json!({"evader_speed": 1.5}),
            json!({"spede": 1.0}),
            json!({"turn_radius": "x"}),
            json!({"capture_radius": -1.0}),
        ] {
            let e = chauffeur_config(&map(bad.clone())).unwrap_err();
            assert!(!e.to_string().contains('\n'), "{e}");
        }
        let t = territory_config(&map(json!({"territory": [1.0, 2.0]}))).unwrap();
        assert_eq!(t.territory, (1.0, 2.0));
        assert!(territory_config(&map(json!({"invader_speed": 3.0}))).is_err());
        assert!("homicidal_chauffeur".parse::<SuiteGame>().is_ok());
        assert!("chess".parse::<SuiteGame>().is_err());
        assert!(chauffeur_spec(GridLevel::Fine).is_err());
        assert_eq!(chauffeur_spec(GridLevel::Ci).unwrap(), ChauffeurSpec::ci());
    }

    #[test]
    fn values_and_their_errors() {
        let cfg = ChauffeurConfig::default();
        let spec = ChauffeurSpec::ci();
        let v = chauffeur_value(&cfg, &spec, CarState::new(0.0, 0.0, 0.0), (2.0, 0.0)).unwrap();
        assert!((v.value - 3.0).abs() <= v.error_bound, "{v:?}");
        let far = chauffeur_value(&cfg, &spec, CarState::new(0.0, 0.0, 0.0), (20.0, 0.0));
        assert!(matches!(far, Err(SuiteError::Chauffeur(_))));
        let nan = chauffeur_value(&cfg, &spec, CarState::new(f64::NAN, 0.0, 0.0), (2.0, 0.0));
        assert!(nan.is_err());
        let t = territory_value(&TerritoryConfig::default(), (-1.0, 0.0), (-3.0, 0.0)).unwrap();
        assert!((t.value - 1.5).abs() < 1e-12);
        let s = serde_json::to_string(&SuiteValue {
            value: f64::INFINITY,
            ..t
        })
        .unwrap();
        assert!(s.contains("\"value\":null"), "{s}");
    }
}
