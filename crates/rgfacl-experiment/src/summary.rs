//! One summary of evaluation games, for every command that aggregates them: a table cell of
//! `train` and `reproduce` (one method from one start, over the trials; [`super::EvalRow`]) and
//! a sweep row (one method over a start set, over trials x starts; [`super::sweep::SweepRow`]).
//! Each statistic is named by its estimator.
//!
//! | field | estimator |
//! | --- | --- |
//! | `capture_rate` | captures / games |
//! | `capture_rate_lo`, `capture_rate_hi` | 95 % Wilson score interval (Wilson 1927) |
//! | `mean_capture_time` | the mean over the capturing games (s) |
//! | `capture_time_sd_population` | their population standard deviation (divisor $n$) |
//! | `capture_time_sd_sample` | their sample standard deviation (divisor $n - 1$) |
//! | `capture_time_lo`, `capture_time_hi` | 95 % Student-t interval of the mean, the capturing games taken as independent |
//! | `mean_min_distance` | the mean over the games of the smallest distance reached (m) |

use serde::{Deserialize, Serialize};

use pe_sim::play::PlayResult;

/// The outcome of one evaluation game, as a summary needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Whether the pursuer captured.
    pub captured: bool,
    /// Capture time (s), `None` without capture.
    pub capture_time: Option<f64>,
    /// Smallest distance reached (m).
    pub min_distance: f64,
}

impl From<&PlayResult> for Outcome {
    fn from(r: &PlayResult) -> Self {
        Outcome {
            captured: r.captured,
            capture_time: r.capture_time,
            min_distance: r.min_distance,
        }
    }
}

/// A summary of evaluation games; the module doc names each estimator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaptureSummary {
    /// Games summarised.
    pub games: usize,
    /// Games that ended in capture.
    pub captures: usize,
    /// captures / games (0 without games).
    pub capture_rate: f64,
    /// Lower end of the 95 % Wilson interval of the capture rate.
    pub capture_rate_lo: f64,
    /// Upper end of it.
    pub capture_rate_hi: f64,
    /// Mean capture time over the capturing games (s); `None` without any.
    pub mean_capture_time: Option<f64>,
    /// Population standard deviation of those times (s); `None` without any.
    pub capture_time_sd_population: Option<f64>,
    /// Sample standard deviation of those times (s); `None` below two.
    pub capture_time_sd_sample: Option<f64>,
    /// Lower end of the 95 % t interval of the mean capture time (s); `None` below two.
    pub capture_time_lo: Option<f64>,
    /// Upper end of it (s).
    pub capture_time_hi: Option<f64>,
    /// Mean over the games of the smallest distance reached (m).
    pub mean_min_distance: f64,
}

impl CaptureSummary {
    /// The summary of `games`.
    pub fn of<'a>(games: impl IntoIterator<Item = &'a Outcome>) -> CaptureSummary {
        let (mut n_games, mut min_d) = (0usize, 0.0);
        let mut times = Vec::new();
        let mut captures = 0usize;
        for g in games {
            n_games += 1;
            min_d += g.min_distance;
            captures += usize::from(g.captured);
            if let Some(t) = g.capture_time {
                times.push(t);
            }
        }
        let n = times.len();
        let mean = (n > 0).then(|| times.iter().sum::<f64>() / n as f64);
        let sd_population =
            mean.map(|m| (times.iter().map(|t| (t - m) * (t - m)).sum::<f64>() / n as f64).sqrt());
        let (lo, hi) =
            match rgfacl_stats::wilson(captures as u64, n_games as u64, rgfacl_stats::Z95) {
                Ok(i) => (i.lo, i.hi),
                Err(_) => (0.0, 1.0),
            };
        // Only for one time or none (or non-finite times, which capture times never are).
        let interval = rgfacl_stats::mean_interval(&times, 0.95).ok();
        CaptureSummary {
            games: n_games,
            captures,
            capture_rate: if n_games > 0 {
                captures as f64 / n_games as f64
            } else {
                0.0
            },
            capture_rate_lo: lo,
            capture_rate_hi: hi,
            mean_capture_time: mean,
            capture_time_sd_population: sd_population,
            capture_time_sd_sample: interval.as_ref().map(|m| m.sd),
            capture_time_lo: interval.as_ref().map(|m| m.interval.lo),
            capture_time_hi: interval.as_ref().map(|m| m.interval.hi),
            mean_min_distance: if n_games > 0 {
                min_d / n_games as f64
            } else {
                0.0
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn game(t: Option<f64>, d: f64) -> Outcome {
        Outcome {
            captured: t.is_some(),
            capture_time: t,
            min_distance: d,
        }
    }

    #[test]
    fn each_estimator_is_what_its_name_says() {
        let g = [
            game(Some(1.0), 0.05),
            game(Some(2.0), 0.05),
            game(Some(3.0), 0.08),
            game(None, 0.82),
        ];
        let s = CaptureSummary::of(&g);
        assert_eq!((s.games, s.captures, s.capture_rate), (4, 3, 0.75));
        assert_eq!(s.mean_capture_time, Some(2.0));
        assert_eq!(s.capture_time_sd_sample, Some(1.0));
        let pop = s.capture_time_sd_population.unwrap();
        assert!((pop - (2.0f64 / 3.0).sqrt()).abs() < 1e-15, "{pop}");
        // 3 of 4: Wilson (0.3006, 0.9544).
        assert!((s.capture_rate_lo - 0.3006).abs() < 1e-4, "{s:?}");
        assert!((s.capture_rate_hi - 0.9544).abs() < 1e-4, "{s:?}");
        // t(0.975, 2) = 4.3027: 2 +- 4.3027 / sqrt(3).
        let half = 4.302_652_729_911_275 / 3f64.sqrt();
        assert!((s.capture_time_hi.unwrap() - 2.0 - half).abs() < 1e-9);
        assert!((2.0 - s.capture_time_lo.unwrap() - half).abs() < 1e-9);
        assert!((s.mean_min_distance - 0.25).abs() < 1e-15);
        let one = CaptureSummary::of(&g[..1]);
        assert_eq!(one.capture_time_sd_population, Some(0.0));
        assert_eq!(
            (one.capture_time_sd_sample, one.capture_time_lo),
            (None, None)
        );
        let none = CaptureSummary::of(&[]);
        assert_eq!((none.games, none.capture_rate), (0, 0.0));
        assert_eq!((none.capture_rate_lo, none.capture_rate_hi), (0.0, 1.0));
        assert_eq!(none.mean_capture_time, None);
    }
}
