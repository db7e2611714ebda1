//! Per-episode schedules for learning rates and exploration (Algorithm 1, step 3: "update the
//! learning rates α and β"). A schedule is plain data, evaluated at the start of each episode.

use rgfacl_math as math;
use serde::{Deserialize, Serialize};

use crate::error::{LearnerError, ScheduleError};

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
                (start * math::powi(decay, k)).max(min)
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

    /// Check that no value the schedule takes exceeds `max` (`start`, `value`, `end` and
    /// `min`; a checked schedule only moves between them), naming `field` in the error.
    pub fn check_at_most(
        &self,
        field: &'static str,
        max: f64,
        expected: &'static str,
    ) -> Result<(), LearnerError> {
        let values: &[f64] = match self {
            Schedule::Constant { value } => &[*value],
            Schedule::Exponential { start, min, .. } => &[*start, *min],
            Schedule::Linear { start, end, .. } => &[*start, *end],
        };
        match values.iter().find(|v| v.is_nan() || **v > max) {
            Some(&value) => Err(LearnerError::Hyper {
                field,
                value,
                expected,
            }),
            None => Ok(()),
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

/// A schedule as written in a configuration file: any subset of its fields. Fields left out
/// keep the default schedule's when the kind is the default's (so `[learner.alpha]` with only
/// `start = 0.01` keeps the default decay); a different `kind` needs its own fields.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SchedulePatch {
    kind: Option<String>,
    value: Option<f64>,
    start: Option<f64>,
    decay: Option<f64>,
    min: Option<f64>,
    end: Option<f64>,
    episodes: Option<usize>,
    hold: Option<usize>,
}

impl SchedulePatch {
    pub(crate) fn apply(self, base: Schedule) -> Result<Schedule, ScheduleError> {
        let base_kind = match base {
            Schedule::Constant { .. } => "constant",
            Schedule::Exponential { .. } => "exponential",
            Schedule::Linear { .. } => "linear",
        };
        let kind = self.kind.as_deref().unwrap_or(base_kind);
        let same = kind == base_kind;
        let need = |v: Option<f64>, from_base: Option<f64>, field: &'static str| {
            v.or(if same { from_base } else { None })
                .ok_or_else(|| ScheduleError::MissingField {
                    field,
                    kind: kind.to_string(),
                })
        };
        let (b_value, b_start, b_decay, b_min, b_end, b_eps, b_hold) = match base {
            Schedule::Constant { value } => (Some(value), None, None, None, None, None, None),
            Schedule::Exponential {
                start,
                decay,
                min,
                hold,
            } => (
                None,
                Some(start),
                Some(decay),
                Some(min),
                None,
                None,
                Some(hold),
            ),
            Schedule::Linear {
                start,
                end,
                episodes,
                hold,
            } => (
                None,
                Some(start),
                None,
                None,
                Some(end),
                Some(episodes),
                Some(hold),
            ),
        };
        let hold = || self.hold.or(if same { b_hold } else { None }).unwrap_or(0);
        let stray = |fields: &[(&'static str, bool)]| match fields.iter().find(|(_, set)| *set) {
            Some(&(field, _)) => Err(ScheduleError::StrayField {
                field,
                kind: kind.to_string(),
            }),
            None => Ok(()),
        };
        match kind {
            "constant" => {
                stray(&[
                    ("start", self.start.is_some()),
                    ("decay", self.decay.is_some()),
                    ("min", self.min.is_some()),
                    ("end", self.end.is_some()),
                    ("episodes", self.episodes.is_some()),
                    ("hold", self.hold.is_some()),
                ])?;
                Ok(Schedule::Constant {
                    value: need(self.value, b_value, "value")?,
                })
            }
            "exponential" => {
                stray(&[
                    ("value", self.value.is_some()),
                    ("end", self.end.is_some()),
                    ("episodes", self.episodes.is_some()),
                ])?;
                Ok(Schedule::Exponential {
                    start: need(self.start, b_start, "start")?,
                    decay: need(self.decay, b_decay, "decay")?,
                    min: self.min.or(if same { b_min } else { None }).unwrap_or(0.0),
                    hold: hold(),
                })
            }
            "linear" => {
                stray(&[
                    ("value", self.value.is_some()),
                    ("decay", self.decay.is_some()),
                    ("min", self.min.is_some()),
                ])?;
                let episodes = self
                    .episodes
                    .or(if same { b_eps } else { None })
                    .ok_or_else(|| ScheduleError::MissingField {
                        field: "episodes",
                        kind: kind.to_string(),
                    })?;
                Ok(Schedule::Linear {
                    start: need(self.start, b_start, "start")?,
                    end: need(self.end, b_end, "end")?,
                    episodes,
                    hold: hold(),
                })
            }
            other => Err(ScheduleError::UnknownKind {
                kind: other.to_string(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_partial_schedule_keeps_the_default_fields() {
        let c: crate::LearnerConfig =
            serde_json::from_str(r#"{"alpha": {"start": 0.01}}"#).unwrap();
        let d = crate::LearnerConfig::default();
        match (c.alpha, d.alpha) {
            (
                Schedule::Exponential {
                    start,
                    decay,
                    min,
                    hold,
                },
                Schedule::Exponential {
                    decay: d2,
                    min: m2,
                    hold: h2,
                    ..
                },
            ) => {
                assert_eq!(start, 0.01);
                assert_eq!((decay, min, hold), (d2, m2, h2));
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(c.beta, d.beta);
        let e = serde_json::from_str::<crate::LearnerConfig>(
            r#"{"alpha": {"kind": "linear", "start": 0.1}}"#,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("missing field `episodes`"), "{e}");
        let e = serde_json::from_str::<crate::LearnerConfig>(r#"{"alpha": {"value": 0.1}}"#)
            .unwrap_err()
            .to_string();
        assert!(e.contains("does not belong"), "{e}");
        let c: crate::LearnerConfig =
            serde_json::from_str(r#"{"alpha": {"kind": "constant", "value": 0.1}}"#).unwrap();
        assert_eq!(c.alpha, Schedule::constant(0.1));
    }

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
