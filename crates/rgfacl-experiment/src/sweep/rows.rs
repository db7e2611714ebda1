//! The rows of a sweep: one summary row per (point, method, start set) ([`SweepRow`], in
//! `rows.json` and `rows.csv`) and one row per evaluation game ([`GameRow`], `games.csv`),
//! assembled from the runner's trained trials.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize, Serializer};

use crate::catalogue::Method;
pub use crate::records::{GameRow, StartSet};
use crate::summary::CaptureSummary;
pub use crate::summary::Outcome;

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
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepRow {
    /// `rgfacl`, `qlfis`, `facl`, or `classical`.
    pub algorithm: String,
    /// Which starts.
    pub starts: StartSet,
    /// Trials (1 for the deterministic classical pursuer).
    pub trials: usize,
    /// The games' summary (trials x starts games; its fields are this row's, each named by its
    /// estimator).
    #[serde(flatten)]
    pub summary: CaptureSummary,
    /// The mean over the games of the capture time divided by the optimal pursuer's from the
    /// same start (`[sweep] optimal_level`; a game not captured counts at the cap, `steps` x
    /// T, on either side); `None` without a level.
    pub ratio_to_optimal: Option<f64>,
    /// Captures of each trial, in trial order (paired comparisons between learners and points).
    pub trial_captures: Vec<usize>,
    /// Each trial's mean ratio to the optimal pursuer's time over the starts, in trial order
    /// (empty without a level).
    pub trial_ratio_to_optimal: Vec<f64>,
}

/// One point's result: its rows and games.
#[derive(Debug, Clone, PartialEq, Serialize)]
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
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("point", &self.point)?;
        for p in self.params {
            m.serialize_entry(&p.key, &p.value)?;
        }
        // The row's fields in its own serialisation order.
        for (k, v) in ordered_fields(self.row) {
            m.serialize_entry(&k, &v)?;
        }
        m.end()
    }
}

/// `v`'s fields in the order its `Serialize` writes them (flattened fields in place), with
/// their values: the columns of `rows.csv` and the keys of `rows.json` come from [`SweepRow`]
/// itself, not from a list kept by hand beside it.
fn ordered_fields<T: Serialize>(v: &T) -> Vec<(String, serde_json::Value)> {
    use serde::de::{MapAccess, Visitor};

    struct Fields(Vec<(String, serde_json::Value)>);
    struct FieldsVisitor;
    impl<'de> Visitor<'de> for FieldsVisitor {
        type Value = Fields;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("an object")
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Fields, A::Error> {
            let mut out = Vec::new();
            while let Some(entry) = map.next_entry::<String, serde_json::Value>()? {
                out.push(entry);
            }
            Ok(Fields(out))
        }
    }
    impl<'de> Deserialize<'de> for Fields {
        fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            d.deserialize_map(FieldsVisitor)
        }
    }
    // Writing JSON text keeps the serialisation order (a `serde_json::Value` map would sort).
    serde_json::to_string(v)
        .ok()
        .and_then(|text| serde_json::from_str::<Fields>(&text).ok())
        .map_or_else(Vec::new, |f| f.0)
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

/// The ratio of one game's capture time to the optimal pursuer's from its start, a game not
/// captured (on either side) counting at `cap` (s).
pub fn ratio_to_optimal(time: Option<f64>, optimal: Option<f64>, cap: f64) -> f64 {
    time.unwrap_or(cap) / optimal.unwrap_or(cap)
}

/// The mean over starts of [`ratio_to_optimal`]: `times[i]` is one pursuer's capture time from
/// start `i`, `optimal[i]` the optimal pursuer's (0 without games).
pub fn mean_ratio_to_optimal(
    times: impl ExactSizeIterator<Item = Option<f64>>,
    optimal: &[Option<f64>],
    cap: f64,
) -> f64 {
    let n = times.len();
    let sum: f64 = times
        .zip(optimal)
        .map(|(t, &v)| ratio_to_optimal(t, v, cap))
        .sum();
    sum / n.max(1) as f64
}

/// Summary of `per_trial[t][i]` (trial `t`, start `i`); `optimal[i]`, the optimal pursuer's
/// time from start `i` ([`super::optimal_times`]), gives the ratios, a miss counting at `cap`.
pub(super) fn summary(
    algorithm: &str,
    starts: StartSet,
    per_trial: &[Vec<Outcome>],
    optimal: Option<&[Option<f64>]>,
    cap: f64,
) -> SweepRow {
    let trial_ratio_to_optimal: Vec<f64> = match optimal {
        Some(opt) => per_trial
            .iter()
            .map(|t| mean_ratio_to_optimal(t.iter().map(|o| o.capture_time), opt, cap))
            .collect(),
        None => Vec::new(),
    };
    let games: usize = per_trial.iter().map(Vec::len).sum();
    let ratio = (optimal.is_some() && games > 0).then(|| {
        let sum: f64 = per_trial
            .iter()
            .zip(&trial_ratio_to_optimal)
            .map(|(t, r)| r * t.len() as f64)
            .sum();
        sum / games as f64
    });
    SweepRow {
        algorithm: algorithm.to_string(),
        starts,
        trials: per_trial.len(),
        summary: CaptureSummary::of(per_trial.iter().flatten()),
        ratio_to_optimal: ratio,
        trial_captures: per_trial
            .iter()
            .map(|t| t.iter().filter(|o| o.captured).count())
            .collect(),
        trial_ratio_to_optimal,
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
        let mut header: Vec<String> = vec!["point".into()];
        header.extend(axes.iter().cloned());
        // The row type's own columns (every row has the same).
        let first = self.points.first().and_then(|p| p.rows.first());
        header.extend(first.map_or_else(Vec::new, |r| {
            ordered_fields(r).into_iter().map(|(k, _)| k).collect()
        }));
        let _ = writeln!(s, "{}", csv_line(header.into_iter()));
        for p in &self.points {
            for row in &p.rows {
                let fields = std::iter::once(p.point.to_string())
                    .chain(p.params.iter().map(|x| csv_field(&x.value)))
                    .chain(ordered_fields(row).into_iter().map(|(_, x)| csv_field(&x)));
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
        let g = [Outcome {
            captured: true,
            capture_time: Some(3.0),
            min_distance: 0.05,
        }];
        let row = summary(
            "rgfacl",
            StartSet::Evaluation,
            &[g.to_vec(), g.to_vec()],
            None,
            150.0,
        );
        let keys: Vec<String> = ordered_fields(&row).into_iter().map(|(k, _)| k).collect();
        assert_eq!(
            keys,
            [
                "algorithm",
                "starts",
                "trials",
                "games",
                "captures",
                "capture_rate",
                "capture_rate_lo",
                "capture_rate_hi",
                "mean_capture_time",
                "capture_time_sd_population",
                "capture_time_sd_sample",
                "capture_time_lo",
                "capture_time_hi",
                "mean_min_distance",
                "ratio_to_optimal",
                "trial_captures",
                "trial_ratio_to_optimal"
            ]
        );
        assert_eq!(row.trial_captures, [1, 1]);
        assert_eq!(row.summary.games, 2);
        assert_eq!(row.ratio_to_optimal, None);
        assert!(row.trial_ratio_to_optimal.is_empty());
    }

    #[test]
    fn ratios_to_optimal_count_a_miss_at_the_cap() {
        let hit = |t: f64| Outcome {
            captured: true,
            capture_time: Some(t),
            min_distance: 0.05,
        };
        let miss = Outcome {
            captured: false,
            capture_time: None,
            min_distance: 2.0,
        };
        // Two starts whose optimal times are 10 s and 20 s (the second not captured by the
        // optimal pursuer either: the cap, 100 s).
        let opt = [Some(10.0), None];
        let per_trial = [vec![hit(12.0), hit(50.0)], vec![miss, miss]];
        let row = summary(
            "rgfacl",
            StartSet::Validation,
            &per_trial,
            Some(&opt),
            100.0,
        );
        // Trial 0: (1.2 + 0.5) / 2; trial 1: (10 + 1) / 2.
        assert_eq!(row.trial_ratio_to_optimal, [0.85, 5.5]);
        assert_eq!(row.ratio_to_optimal, Some((1.2 + 0.5 + 10.0 + 1.0) / 4.0));
        assert_eq!(ratio_to_optimal(Some(5.0), Some(10.0), 100.0), 0.5);
    }
}
