//! The grid levels of the paper's game: a closed set, typed once, for the run configuration
//! (`[evader] optimal_level`, `[sweep] optimal_level`), the command line (`--level`,
//! `--optimal-level`) and the Python bindings alike.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::solve::SolveSpec;

/// One of the solver's named grids. `0`, `1` and `2` cover the paper's starts (18 m) at three
/// resolutions; `ci` is the 3 m test grid. Written and read as its name (`"0"`, `"1"`, `"2"`,
/// `"ci"`), in TOML, JSON and on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum GridLevel {
    /// Level 0, coarse (the default): 64 bearings, 48 headings, 18 m.
    #[default]
    #[cfg_attr(feature = "clap", value(name = "0"))]
    Coarse,
    /// Level 1, medium: 1.5 times level 0's resolution in every direction.
    #[cfg_attr(feature = "clap", value(name = "1"))]
    Medium,
    /// Level 2, fine: 2.25 times level 0's resolution in every direction.
    #[cfg_attr(feature = "clap", value(name = "2"))]
    Fine,
    /// The 3 m test grid (about $10^4$ nodes), for tests and quick checks.
    #[cfg_attr(feature = "clap", value(name = "ci"))]
    Ci,
}

/// A level name that is not `0`, `1`, `2` or `ci`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "level must be 0 (coarse), 1 (medium), 2 (fine) or ci (the 3 m test grid), found `{found}`"
)]
pub struct LevelError {
    /// What was given, trimmed.
    pub found: String,
}

impl GridLevel {
    /// Every level, coarse to fine, then `ci`.
    pub const ALL: [GridLevel; 4] = [
        GridLevel::Coarse,
        GridLevel::Medium,
        GridLevel::Fine,
        GridLevel::Ci,
    ];

    /// The level's name: `0`, `1`, `2` or `ci`.
    pub fn name(self) -> &'static str {
        match self {
            GridLevel::Coarse => "0",
            GridLevel::Medium => "1",
            GridLevel::Fine => "2",
            GridLevel::Ci => "ci",
        }
    }

    /// The level's grid and solver settings (the upper value's; [`SolveSpec::lower`] gives
    /// the lower value's).
    pub fn spec(self) -> SolveSpec {
        match self {
            GridLevel::Coarse => SolveSpec::paper(0),
            GridLevel::Medium => SolveSpec::paper(1),
            GridLevel::Fine => SolveSpec::paper(2),
            GridLevel::Ci => SolveSpec::ci(),
        }
    }

    /// The level whose spec is `spec` (either value's), if any.
    pub fn of_spec(spec: &SolveSpec) -> Option<GridLevel> {
        let upper = SolveSpec {
            evader_first: false,
            ..*spec
        };
        GridLevel::ALL.into_iter().find(|l| l.spec() == upper)
    }
}

impl fmt::Display for GridLevel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for GridLevel {
    type Err = LevelError;

    fn from_str(s: &str) -> Result<Self, LevelError> {
        let s = s.trim();
        GridLevel::ALL
            .into_iter()
            .find(|l| l.name() == s)
            .ok_or_else(|| LevelError {
                found: s.to_string(),
            })
    }
}

impl TryFrom<String> for GridLevel {
    type Error = LevelError;

    fn try_from(s: String) -> Result<Self, LevelError> {
        s.parse()
    }
}

impl From<GridLevel> for String {
    fn from(l: GridLevel) -> String {
        l.name().to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_others_are_refused() {
        for l in GridLevel::ALL {
            assert_eq!(l.name().parse::<GridLevel>(), Ok(l));
            assert_eq!(GridLevel::of_spec(&l.spec()), Some(l));
            assert_eq!(GridLevel::of_spec(&l.spec().lower()), Some(l));
        }
        assert_eq!(" 2 ".parse::<GridLevel>(), Ok(GridLevel::Fine));
        for bad in ["3", "-1", "", "fine", "CI"] {
            let e = bad.parse::<GridLevel>().unwrap_err();
            assert!(e.to_string().contains("level must be 0"), "{e}");
        }
        assert_eq!(GridLevel::Ci.spec(), SolveSpec::ci());
        assert_eq!(GridLevel::default(), GridLevel::Coarse);
        let json = serde_json::to_string(&GridLevel::Medium).unwrap();
        assert_eq!(json, "\"1\"");
        assert!(serde_json::from_str::<GridLevel>("\"7\"").is_err());
    }
}
