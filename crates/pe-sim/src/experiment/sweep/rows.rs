//! The rows of a sweep: one summary row per (point, method, start set) ([`SweepRow`], in
//! `rows.json` and `rows.csv`) and one row per evaluation game ([`GameRow`], `games.csv`),
//! assembled from the runner's trained trials.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize, Serializer};

use crate::experiment::catalogue::Method;
pub use crate::experiment::records::{GameRow, StartSet};
use crate::play::PlayResult;

/// 95 % Wilson score interval of `k` successes in `n` trials ([`rgfacl_stats::wilson`]);
/// `(0, 1)` for `n = 0`.
fn wilson95(k: usize, n: usize) -> (f64, f64) {
    match rgfacl_stats::wilson(k as u64, n as u64, rgfacl_stats::Z95) {
        Ok(i) => (i.lo, i.hi),
        Err(_) => (0.0, 1.0),
    }
}

/// Mean, sample standard deviation and 95 % t interval of `xs` ([`rgfacl_stats::mean_interval`]):
/// `None`s where undefined (no values; one value for the deviation and the interval).
fn mean_interval(xs: &[f64]) -> (Option<f64>, Option<f64>, Option<(f64, f64)>) {
    match xs {
        [] => (None, None, None),
        [x] => (Some(*x), None, None),
        _ => match rgfacl_stats::mean_interval(xs, 0.95) {
            Ok(m) => (
                Some(m.mean),
                Some(m.sd),
                Some((m.interval.lo, m.interval.hi)),
            ),
            // Only for non-finite values, which capture times never are.
            Err(_) => (None, None, None),
        },
    }
}

/// A grid axis and its value at one point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Param {
    /// The dotted key.
    pub key: String,
    /// Its value in the point's configuration (JSON; `null` where the configuration leaves an
    /// optional key unset).
    pub value: serde_json::Value,
}

/// One (point, method, start set) summary row. Column meanings: `docs/sweep.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRow {
    /// `rgfacl`, `qlfis`, `facl`, or `classical`.
    pub algorithm: String,
    /// Which starts.
    pub starts: StartSet,
    /// Trials (1 for the deterministic classical pursuer).
    pub trials: usize,
    /// Evaluation games: trials x starts.
    pub games: usize,
    /// Games that ended in capture.
    pub captures: usize,
    /// captures / games.
    pub capture_rate: f64,
    /// Lower end of the 95 % Wilson interval of the capture rate.
    pub capture_rate_lo: f64,
    /// Upper end of it.
    pub capture_rate_hi: f64,
    /// Mean capture time over the capturing games (s).
    pub mean_capture_time: Option<f64>,
    /// Sample standard deviation of those times (s).
    pub capture_time_sd_sample: Option<f64>,
    /// Lower end of the 95 % t interval of the mean capture time (s).
    pub capture_time_lo: Option<f64>,
    /// Upper end of it (s).
    pub capture_time_hi: Option<f64>,
    /// Mean over the games of the smallest distance reached (m).
    pub mean_min_distance: f64,
    /// Captures of each trial, in trial order (paired comparisons between learners and points).
    pub trial_captures: Vec<usize>,
}

/// One point's result: its rows and games.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// The point's index.
    pub point: usize,
    /// The grid axes' values.
    pub params: Vec<Param>,
    /// Summary rows: classical first, then the learners in grid order; evaluation then
    /// validation starts for each.
    pub rows: Vec<SweepRow>,
    /// Every evaluation game, in row order, then trial, then start.
    pub games: Vec<GameRow>,
}

/// A row of `rows.json`: the point, its axes, then the summary, as one flat object.
struct FlatRow<'a> {
    point: usize,
    params: &'a [Param],
    row: &'a SweepRow,
}

impl Serialize for FlatRow<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let row = serde_json::to_value(self.row).map_err(serde::ser::Error::custom)?;
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("point", &self.point)?;
        for p in self.params {
            m.serialize_entry(&p.key, &p.value)?;
        }
        // The row's fields in declaration order (serde_json keeps struct field order when it
        // writes, but its `Value` map may not: so go through the struct's own order).
        for (k, v) in row_fields(&row) {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// The fields of a struct that derives `Deserialize`, in declaration order: the names its
/// derived `deserialize_struct` call hands to the deserializer. So the columns of `rows.csv`
/// come from [`SweepRow`] itself, not from a list kept by hand beside it.
fn struct_fields<T: serde::de::DeserializeOwned>() -> &'static [&'static str] {
    use serde::de::{Error, Visitor};
    use std::cell::Cell;

    #[derive(Debug)]
    struct Stop;
    impl std::fmt::Display for Stop {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("field names read")
        }
    }
    impl std::error::Error for Stop {}
    impl Error for Stop {
        fn custom<M: std::fmt::Display>(_: M) -> Self {
            Stop
        }
    }
    struct Names<'a>(&'a Cell<&'static [&'static str]>);
    impl<'de> serde::Deserializer<'de> for Names<'_> {
        type Error = Stop;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Stop> {
            Err(Stop)
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Stop> {
            self.0.set(fields);
            Err(Stop)
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map enum
            identifier ignored_any
        }
    }
    let names = Cell::new(&[][..]);
    let _ = T::deserialize(Names(&names));
    names.get()
}

/// `row`'s fields (its JSON `v`) in [`SweepRow`]'s declaration order.
fn row_fields(v: &serde_json::Value) -> impl Iterator<Item = (&'static str, &serde_json::Value)> {
    struct_fields::<SweepRow>()
        .iter()
        .map(move |k| (*k, v.get(*k).unwrap_or(&serde_json::Value::Null)))
}

/// A JSON value as one CSV field: strings bare, `null` empty, lists space-separated, anything
/// else its JSON text.
fn csv_field(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::Null => String::new(),
        serde_json::Value::String(s) => s.clone(),
        serde_json::Value::Array(a) if a.iter().all(|x| x.is_number()) => a
            .iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(" "),
        other => other.to_string(),
    }
}

/// The outcome of one evaluation game, as the rows need it.
#[derive(Clone, Copy)]
pub(super) struct Outcome {
    captured: bool,
    capture_time: Option<f64>,
    min_distance: f64,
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

/// Summary of `per_trial[t][i]` (trial `t`, start `i`).
pub(super) fn summary(algorithm: &str, starts: StartSet, per_trial: &[Vec<Outcome>]) -> SweepRow {
    let games = per_trial.iter().map(Vec::len).sum::<usize>();
    let times: Vec<f64> = per_trial
        .iter()
        .flatten()
        .filter_map(|o| o.capture_time)
        .collect();
    let captures = per_trial.iter().flatten().filter(|o| o.captured).count();
    let (lo, hi) = wilson95(captures, games);
    let (mean, sd, ci) = mean_interval(&times);
    let min_d = per_trial
        .iter()
        .flatten()
        .map(|o| o.min_distance)
        .sum::<f64>();
    SweepRow {
        algorithm: algorithm.to_string(),
        starts,
        trials: per_trial.len(),
        games,
        captures,
        capture_rate: if games > 0 {
            captures as f64 / games as f64
        } else {
            0.0
        },
        capture_rate_lo: lo,
        capture_rate_hi: hi,
        mean_capture_time: mean,
        capture_time_sd_sample: sd,
        capture_time_lo: ci.map(|c| c.0),
        capture_time_hi: ci.map(|c| c.1),
        mean_min_distance: if games > 0 { min_d / games as f64 } else { 0.0 },
        trial_captures: per_trial
            .iter()
            .map(|t| t.iter().filter(|o| o.captured).count())
            .collect(),
    }
}

#[allow(clippy::too_many_arguments)]
pub(super) fn push_games(
    out: &mut Vec<GameRow>,
    point: usize,
    algorithm: Method,
    set: StartSet,
    starts: &[(f64, f64)],
    per_trial: &[Vec<Outcome>],
    classical: bool,
) {
    for (t, games) in per_trial.iter().enumerate() {
        for (i, (o, &(x, y))) in games.iter().zip(starts).enumerate() {
            out.push(GameRow {
                point: Some(point),
                algorithm,
                starts: set,
                trial: (!classical).then_some(t),
                start_index: i,
                start_x: x,
                start_y: y,
                captured: o.captured,
                capture_time: o.capture_time,
                min_distance: o.min_distance,
            });
        }
    }
}

/// What a finished sweep holds.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRun {
    /// Every point's result, in index order.
    pub points: Vec<PointResult>,
    /// Trials read from `.partial/` (finished by an earlier, interrupted attempt) rather than
    /// trained by this call.
    pub resumed_trials: usize,
}

impl SweepRun {
    /// `rows.json`'s text: one flat object per summary row, points in order.
    pub fn rows_json(&self) -> String {
        let rows: Vec<FlatRow<'_>> = self
            .points
            .iter()
            .flat_map(|p| {
                p.rows.iter().map(|row| FlatRow {
                    point: p.point,
                    params: &p.params,
                    row,
                })
            })
            .collect();
        let mut s = serde_json::to_string_pretty(&rows).unwrap_or_default();
        s.push('\n');
        s
    }

    /// `rows.csv`'s text: the same rows and columns as `rows.json`.
    pub fn rows_csv(&self, axes: &[String]) -> String {
        let mut s = String::new();
        let mut header: Vec<&str> = vec!["point"];
        header.extend(axes.iter().map(String::as_str));
        header.extend(struct_fields::<SweepRow>());
        let _ = writeln!(s, "{}", csv_line(header.iter().map(|h| h.to_string())));
        for p in &self.points {
            for row in &p.rows {
                let v = serde_json::to_value(row).unwrap_or_default();
                let fields = std::iter::once(p.point.to_string())
                    .chain(p.params.iter().map(|x| csv_field(&x.value)))
                    .chain(row_fields(&v).map(|(_, x)| csv_field(x)));
                let _ = writeln!(s, "{}", csv_line(fields));
            }
        }
        s
    }
}

/// One CSV line, quoting fields that need it.
fn csv_line(fields: impl Iterator<Item = String>) -> String {
    fields
        .map(|f| {
            if f.contains([',', '"', '\n', '\r']) {
                format!("\"{}\"", f.replace('"', "\"\""))
            } else {
                f
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_columns_are_the_row_types_fields_in_order() {
        let f = struct_fields::<SweepRow>();
        assert_eq!(f.len(), 14);
        assert_eq!(f[0], "algorithm");
        assert_eq!(f[9], "capture_time_sd_sample");
        assert_eq!(f[13], "trial_captures");
        assert_eq!(struct_fields::<GameRow>()[0], "point");
    }

    #[test]
    fn wilson_matches_known_values() {
        // 8 of 10: (0.4902, 0.9433) (Wilson 1927; any textbook table).
        let (lo, hi) = wilson95(8, 10);
        assert!(
            (lo - 0.4902).abs() < 1e-4 && (hi - 0.9433).abs() < 1e-4,
            "{lo} {hi}"
        );
        let (lo, hi) = wilson95(0, 20);
        assert!(lo == 0.0 && (hi - 0.1611).abs() < 1e-4, "{lo} {hi}");
        assert_eq!(wilson95(0, 0), (0.0, 1.0));
    }

    /// The 97.5 % quantile of Student's t with `df` degrees of freedom.
    fn t975(df: usize) -> f64 {
        rgfacl_stats::student_t_quantile(0.975, df as f64).unwrap()
    }

    #[test]
    fn t_quantile_is_the_students() {
        assert!((t975(2) - 4.302_652_729_911_275).abs() < 1e-9);
        assert!((t975(30) - 2.042).abs() < 1e-3);
        assert!((t975(31) - 2.0395).abs() < 1e-3, "{}", t975(31));
        assert!((t975(120) - 1.9799).abs() < 1e-3, "{}", t975(120));
        let (m, sd, ci) = mean_interval(&[1.0, 2.0, 3.0]);
        assert_eq!((m, sd), (Some(2.0), Some(1.0)));
        let (lo, hi) = ci.unwrap();
        assert!(
            (hi - 2.0 - 4.302_652_729_911_275 / 3f64.sqrt()).abs() < 1e-9
                && (2.0 - lo - (hi - 2.0)).abs() < 1e-12
        );
    }
}
