//! Per-episode schedules for learning rates and exploration (Algorithm 1, step 3: "update the
//! learning rates α and β"). A schedule is plain data, evaluated at the start of each episode.

use serde::{Deserialize, Serialize};

use crate::error::LearnerError;

/// A value as a function of the episode index $e = 0, 1, \dots$
///
/// In TOML: `alpha = { kind = "exponential", start = 0.1, decay = 0.999 }`,
/// `sigma_n = { kind = "constant", value = 0.5 }`,
/// `beta = { kind = "linear", start = 0.05, end = 0.005, episodes = 200 }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Schedule {
    /// The same value every episode.
    Constant {
        /// the value
        value: f64,
    },
    /// $\max(\text{min}, \text{start}\cdot\text{decay}^{\max(0, e - \text{hold})})$: the
    /// research group's per-episode multiplicative decay, optionally after `hold` episodes at
    /// `start`.
    Exponential {
        /// value at episode 0
        start: f64,
        /// factor per episode, in (0, 1]
        decay: f64,
        /// lower bound
        #[serde(default)]
        min: f64,
        /// episodes kept at `start` before the decay begins
        #[serde(default)]
        hold: usize,
    },
    /// `start` for the first `hold` episodes, then linearly to `end` over `episodes` episodes,
    /// then `end` (the QLFIS papers' linear decay with the episode index).
    Linear {
        /// value at episode 0
        start: f64,
        /// value from episode `hold + episodes` on
        end: f64,
        /// length of the ramp
        episodes: usize,
        /// episodes kept at `start` before the ramp begins
        #[serde(default)]
        hold: usize,
    },
}

impl Schedule {
    /// A constant schedule.
    pub const fn constant(value: f64) -> Self {
        Schedule::Constant { value }
    }

    /// The value at episode `e`.
    pub fn at(&self, e: usize) -> f64 {
        match *self {
            Schedule::Constant { value } => value,
            Schedule::Exponential {
                start,
                decay,
                min,
                hold,
            } => {
                let k = e.saturating_sub(hold).min(i32::MAX as usize) as i32;
                (start * decay.powi(k)).max(min)
            }
            Schedule::Linear {
                start,
                end,
                episodes,
                hold,
            } => {
                if e < hold {
                    start
                } else if episodes == 0 || e - hold >= episodes {
                    end
                } else {
                    start + (end - start) * ((e - hold) as f64 / episodes as f64)
                }
            }
        }
    }

    /// Check that every value the schedule can take is finite and `>= 0` (or `> 0` when
    /// `positive`), naming `field` in the error.
    pub fn check(&self, field: &'static str, positive: bool) -> Result<(), LearnerError> {
        let expected = if positive {
            "must be finite and > 0"
        } else {
            "must be finite and >= 0"
        };
        let ok = |v: f64| v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
        let bad = |value| {
            Err(LearnerError::Hyper {
                field,
                value,
                expected,
            })
        };
        match *self {
            Schedule::Constant { value } if !ok(value) => bad(value),
            Schedule::Exponential { start, .. } if !ok(start) => bad(start),
            Schedule::Exponential { decay, .. } if !(decay > 0.0 && decay <= 1.0) => {
                Err(LearnerError::Hyper {
                    field,
                    value: decay,
                    expected: "decay must be in (0, 1]",
                })
            }
            Schedule::Exponential { min, .. } if !(min.is_finite() && min >= 0.0) => {
                Err(LearnerError::Hyper {
                    field,
                    value: min,
                    expected: "min must be finite and >= 0",
                })
            }
            Schedule::Linear { start, .. } if !ok(start) => bad(start),
            Schedule::Linear { end, .. } if !ok(end) => bad(end),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedules_evaluate_as_documented() {
        assert_eq!(Schedule::constant(0.3).at(1000), 0.3);
        let e = Schedule::Exponential {
            start: 0.1,
            decay: 0.5,
            min: 0.02,
            hold: 0,
        };
        assert_eq!(e.at(0), 0.1);
        assert_eq!(e.at(1), 0.05);
        assert_eq!(e.at(3), 0.02);
        let l = Schedule::Linear {
            start: 1.0,
            end: 0.0,
            episodes: 4,
            hold: 0,
        };
        assert_eq!(l.at(0), 1.0);
        assert_eq!(l.at(1), 0.75);
        assert_eq!(l.at(9), 0.0);
        let h = Schedule::Linear {
            start: 1.0,
            end: 0.0,
            episodes: 4,
            hold: 2,
        };
        assert_eq!((h.at(1), h.at(2), h.at(3), h.at(6)), (1.0, 1.0, 0.75, 0.0));
        let x = Schedule::Exponential {
            start: 1.0,
            decay: 0.5,
            min: 0.0,
            hold: 3,
        };
        assert_eq!((x.at(3), x.at(4), x.at(5)), (1.0, 0.5, 0.25));
    }

    #[test]
    fn bad_schedules_are_rejected_naming_the_field() {
        let e = Schedule::constant(-1.0).check("alpha", false).unwrap_err();
        assert!(e.to_string().starts_with("alpha = -1"), "{e}");
        assert!(Schedule::constant(0.0).check("sigma_n", true).is_err());
        assert!(Schedule::Exponential {
            start: 0.1,
            decay: 1.5,
            min: 0.0,
            hold: 0,
        }
        .check("beta", false)
        .is_err());
    }
}
