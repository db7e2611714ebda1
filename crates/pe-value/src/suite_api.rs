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
