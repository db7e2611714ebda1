//! Strategy names as the command line, the run configuration and Python give them: one of the
//! fixed [`Strategy`]s of Eqs. 28-32, or `optimal`, either side's optimal player on a solved
//! value grid ([`pe_value::OptimalPlayer`]; built by [`crate::policy::Policy::from_name`]).

use serde::{Deserialize, Serialize};

use pe_sim::game::Side;
use pe_sim::strategy::Strategy;

/// Every accepted name, in the order errors list them.
pub const NAMES: &str = "classical, simple, intelligent, optimal";

/// A named strategy: fixed (plain data) or the optimal player (which needs a grid).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum StrategyName {
    /// One of the paper's fixed strategies.
    Fixed(Strategy),
    /// The optimal player of either side: lookahead on the game's value grid (the upper value
    /// for the pursuer, the lower value for the evader).
    Optimal,
}

impl StrategyName {
    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            StrategyName::Fixed(s) => s.name(),
            StrategyName::Optimal => "optimal",
        }
    }

    /// Every name, the fixed strategies first.
    pub const ALL: [StrategyName; 4] = [
        StrategyName::Fixed(Strategy::Classical),
        StrategyName::Fixed(Strategy::SimpleEvader),
        StrategyName::Fixed(Strategy::IntelligentEvader),
        StrategyName::Optimal,
    ];

    /// Whether the strategy is defined for `side` (`optimal` is defined for both).
    pub fn supports(self, side: Side) -> bool {
        match self {
            StrategyName::Fixed(s) => s.supports(side),
            StrategyName::Optimal => true,
        }
    }
}

impl std::fmt::Display for StrategyName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a text does not name a [`StrategyName`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StrategyNameError {
    /// A name that is none of `classical`, `simple`, `intelligent`, `optimal`.
    #[error("unknown strategy {found:?}; expected one of: {names}", names = NAMES)]
    UnknownStrategy {
        /// The name given.
        found: String,
    },
}

impl std::str::FromStr for StrategyName {
    type Err = StrategyNameError;
    /// `classical`, `simple`, `intelligent` or `optimal`.
    fn from_str(s: &str) -> Result<Self, StrategyNameError> {
        StrategyName::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| StrategyNameError::UnknownStrategy {
                found: s.to_string(),
            })
    }
}

impl TryFrom<String> for StrategyName {
    type Error = StrategyNameError;
    fn try_from(s: String) -> Result<Self, StrategyNameError> {
        s.parse()
    }
}

impl From<StrategyName> for String {
    fn from(s: StrategyName) -> String {
        s.name().to_string()
    }
}

impl From<Strategy> for StrategyName {
    fn from(s: Strategy) -> Self {
        StrategyName::Fixed(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_ones_are_named() {
        for s in StrategyName::ALL {
            assert_eq!(s.name().parse::<StrategyName>(), Ok(s));
            assert_eq!(serde_json::to_string(&s).unwrap(), format!("\"{s}\""));
        }
        let e = "optimum".parse::<StrategyName>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown strategy \"optimum\"; expected one of: classical, simple, intelligent, optimal"
        );
        assert!(serde_json::from_str::<StrategyName>("\"best\"").is_err());
        assert!(StrategyName::Optimal.supports(Side::Pursuer));
        assert!(!StrategyName::Fixed(Strategy::SimpleEvader).supports(Side::Pursuer));
    }
}
