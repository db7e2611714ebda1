//! The paper's three games and the numbers it reports for the classical strategies, as data.
//!
//! | game | pursuer | evader | steps per episode | evaluation starts |
//! |---|---|---|---|---|
//! | 1 | learns (classical baseline) | simple, Eq. (30) | 600 | Table 2 |
//! | 2 | learns (classical baseline) | intelligent, Eqs. (30)-(32) | 3000 | Tables 3-4 |
//! | 3 | learns (classical baseline) | learns (classical baseline) | 3000 | Figs. 4-9: $(-10, -10)$ |

use serde::{Deserialize, Serialize};

use crate::strategy::Strategy;

/// Evader starts of Table 2 (game 1).
pub const TABLE2_STARTS: [(f64, f64); 4] = [(-5.0, 9.0), (-10.0, -6.0), (7.0, 4.0), (5.0, -10.0)];

/// Table 2's classical row: capture times (s) of the classical pursuer against the simple evader
/// from [`TABLE2_STARTS`].
pub const TABLE2_CLASSICAL_CAPTURE_TIMES: [f64; 4] = [10.70, 12.40, 8.05, 11.20];

/// Evader starts of Tables 3 and 4 (game 2). The classical pursuer never captures from them.
pub const TABLE3_STARTS: [(f64, f64); 4] = [(-9.0, 7.0), (-7.0, -10.0), (6.0, 9.0), (3.0, -9.0)];

/// Evader start of the game-3 path figures (Figs. 4-9).
pub const GAME3_START: (f64, f64) = (-10.0, -10.0);

/// A game number the paper does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the paper has no game {0}: expected 1 (simple evader), 2 (intelligent evader) or 3 (both learn)")]
pub struct UnknownGame(pub String);

/// One of the paper's three games. Serialised as its number (`"game": 2`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "i64", into = "u8")]
pub enum PaperGame {
    /// Game 1: the evader follows Eq. (30).
    One,
    /// Game 2: the evader follows Eqs. (30)-(32).
    Two,
    /// Game 3: both robots learn; the baseline has both classical.
    Three,
}

impl PaperGame {
    /// All three games.
    pub const ALL: [PaperGame; 3] = [PaperGame::One, PaperGame::Two, PaperGame::Three];

    /// Game number 1, 2 or 3; any other number is an error naming it.
    pub fn from_number(n: i64) -> Result<Self, UnknownGame> {
        match n {
            1 => Ok(PaperGame::One),
            2 => Ok(PaperGame::Two),
            3 => Ok(PaperGame::Three),
            _ => Err(UnknownGame(n.to_string())),
        }
    }

    /// The game's number.
    pub fn number(self) -> u8 {
        match self {
            PaperGame::One => 1,
            PaperGame::Two => 2,
            PaperGame::Three => 3,
        }
    }

    /// The pursuer's fixed (baseline) strategy: classical in every game.
    pub fn pursuer_strategy(self) -> Strategy {
        Strategy::Classical
    }

    /// The evader's fixed strategy (game 3: the classical baseline).
    pub fn evader_strategy(self) -> Strategy {
        match self {
            PaperGame::One => Strategy::SimpleEvader,
            PaperGame::Two => Strategy::IntelligentEvader,
            PaperGame::Three => Strategy::Classical,
        }
    }

    /// Steps per episode: 600 in game 1, 3000 in games 2 and 3.
    pub fn episode_steps(self) -> usize {
        match self {
            PaperGame::One => 600,
            PaperGame::Two | PaperGame::Three => 3000,
        }
    }

    /// The evader starts the paper evaluates from.
    pub fn evaluation_starts(self) -> &'static [(f64, f64)] {
        match self {
            PaperGame::One => &TABLE2_STARTS,
            PaperGame::Two => &TABLE3_STARTS,
            PaperGame::Three => std::slice::from_ref(&GAME3_START),
        }
    }
}

impl TryFrom<i64> for PaperGame {
    type Error = UnknownGame;
    fn try_from(n: i64) -> Result<Self, UnknownGame> {
        PaperGame::from_number(n)
    }
}

impl From<PaperGame> for u8 {
    fn from(g: PaperGame) -> u8 {
        g.number()
    }
}

impl std::str::FromStr for PaperGame {
    type Err = UnknownGame;
    /// `"1"`, `"2"` or `"3"`, as on the command line.
    fn from_str(s: &str) -> Result<Self, UnknownGame> {
        s.trim()
            .parse::<i64>()
            .map_err(|_| UnknownGame(format!("`{s}`")))
            .and_then(PaperGame::from_number)
    }
}

impl std::fmt::Display for PaperGame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.number())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for g in PaperGame::ALL {
            assert_eq!(PaperGame::from_number(g.number().into()), Ok(g));
            assert_eq!(g.to_string().parse::<PaperGame>(), Ok(g));
            let json = serde_json::to_string(&g).unwrap();
            assert_eq!(json, g.number().to_string());
            assert_eq!(serde_json::from_str::<PaperGame>(&json).unwrap(), g);
        }
        for bad in [0, 4, -1, 300] {
            let e = PaperGame::from_number(bad).unwrap_err().to_string();
            assert!(e.contains(&format!("no game {bad}")), "{e}");
        }
        assert!("x".parse::<PaperGame>().is_err());
        assert!(serde_json::from_str::<PaperGame>("7").is_err());
    }

    #[test]
    fn episode_lengths_are_the_papers() {
        assert_eq!(PaperGame::One.episode_steps(), 600);
        assert_eq!(PaperGame::Two.episode_steps(), 3000);
        assert_eq!(PaperGame::Three.episode_steps(), 3000);
    }
}
