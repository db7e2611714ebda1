//! Rendering results for people: the paper's table layout as text (`rgfacl reproduce`), as
//! markdown beside the paper's numbers, and `REPORT.md`.

use std::fmt::Write as _;

use pe_value::GridLevel;

use super::catalogue::{game_description, Method};
use super::error::ExperimentError;
use super::results::{
    AllResult, EvalRow, ExperimentResult, FigureResult, PathSummary, TableResult,
};
use crate::reproduce::RunOptions;

fn fmt_start((x, y): (f64, f64)) -> String {
    format!("({x}, {y})")
}

/// A cell as the paper prints it: "13.05 100%", or "No capture".
pub fn format_cell(capture_time: Option<f64>, capture_rate: f64) -> String {
    match capture_time {
        Some(t) if capture_rate > 0.0 => format!("{t:.2} {:.0}%", capture_rate * 100.0),
        _ => "No capture".to_string(),
    }
}

impl TableResult {
    fn starts(&self) -> Vec<(f64, f64)> {
        let mut s: Vec<(f64, f64)> = Vec::new();
        for r in &self.rows {
            let p = (r.start[0], r.start[1]);
            if !s.contains(&p) {
                s.push(p);
            }
        }
        s
    }

    fn methods(&self) -> Vec<Method> {
        let mut m = Vec::new();
        for r in &self.rows {
            if !m.contains(&r.algorithm) {
                m.push(r.algorithm);
            }
        }
        m
    }

    fn row(&self, m: Method, start: (f64, f64)) -> Option<&EvalRow> {
        self.rows
            .iter()
            .find(|r| r.algorithm == m && (r.start[0], r.start[1]) == start)
    }

    fn title(&self) -> String {
        let game = match &self.evader {
            Some(e) => format!("{e} evader, configured"),
            None => game_description(self.game).to_string(),
        };
        let what = match self.table {
            Some(n) => format!("Table {n}"),
            None => match self.rows.first() {
                Some(r) => format!("Train {}", r.algorithm.name().to_uppercase()),
                None => "Train".to_string(),
            },
        };
        format!(
            "{what}: game {} ({game}), {} episode{} x {} steps, {} trial{}, seed {}",
            self.game,
            self.episodes,
            if self.episodes == 1 { "" } else { "s" },
            self.steps,
            self.trials,
            if self.trials == 1 { "" } else { "s" },
            self.seed
        )
    }

    /// The table in the paper's layout: one row per method, one column per start, cells
    /// "mean capture time rate" over the trials, each followed by a `paper:` line with the
    /// paper's numbers where it reports them.
    pub fn render_text(&self) -> String {
        let starts = self.starts();
        let label_w = 22;
        let col_w = 14;
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.title());
        let _ = writeln!(
            s,
            "cells: mean capture time (s) over the trials that captured, and the capture rate"
        );
        let _ = write!(s, "{:<label_w$}", "Algorithm");
        for &st in &starts {
            let _ = write!(s, "{:<col_w$}", fmt_start(st));
        }
        let _ = writeln!(s);
        for m in self.methods() {
            let _ = write!(s, "{:<label_w$}", m.label());
            let mut paper = Vec::new();
            for &st in &starts {
                let cell = self
                    .row(m, st)
                    .map(|r| {
                        paper.push(r.paper);
                        format_cell(r.summary.mean_capture_time, r.summary.capture_rate)
                    })
                    .unwrap_or_default();
                let _ = write!(s, "{cell:<col_w$}");
            }
            let _ = writeln!(s);
            if paper.iter().any(Option::is_some) {
                let _ = write!(s, "{:<label_w$}", "  paper:");
                for p in paper {
                    let cell = p
                        .map(|p| format_cell(p.capture_time, p.capture_rate))
                        .unwrap_or_default();
                    let _ = write!(s, "{cell:<col_w$}");
                }
                let _ = writeln!(s);
            }
        }
        trim_lines(&s)
    }

    /// The table as markdown: ours (mean ± std, rate) and the paper's on the next row.
    pub fn render_markdown(&self) -> String {
        let starts = self.starts();
        let mut s = String::new();
        let _ = write!(s, "| Algorithm |");
        for &st in &starts {
            let _ = write!(s, " {} |", fmt_start(st));
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|{}", "---|".repeat(starts.len()));
        for m in self.methods() {
            let _ = write!(s, "| {} |", m.label());
            let mut paper = Vec::new();
            for &st in &starts {
                let cell = match self.row(m, st) {
                    Some(r) => {
                        paper.push(r.paper);
                        let ci = rate_interval(r);
                        let c = &r.summary;
                        match (c.mean_capture_time, c.capture_time_sd_population) {
                            (Some(t), Some(sd)) if c.games > 1 => format!(
                                "{t:.2} ± {sd:.2}, {:.0}% ({}/{}{ci})",
                                c.capture_rate * 100.0,
                                c.captures,
                                c.games
                            ),
                            (None, _) if c.games > 1 => format!("No capture (0/{}{ci})", c.games),
                            (t, _) => format_cell(t, c.capture_rate),
                        }
                    }
                    None => String::new(),
                };
                let _ = write!(s, " {cell} |");
            }
            let _ = writeln!(s);
            if paper.iter().any(Option::is_some) {
                let _ = write!(s, "| *paper* |");
                for p in paper {
                    let cell = p
                        .map(|p| format_cell(p.capture_time, p.capture_rate))
                        .unwrap_or_default();
                    let _ = write!(s, " *{cell}* |");
                }
                let _ = writeln!(s);
            }
        }
        s
    }
}

/// The level of the optimal pursuer that `REPORT.md`'s ratios divide by.
pub const REPORT_OPTIMAL_LEVEL: GridLevel = GridLevel::Coarse;

impl TableResult {
    /// The distance from optimal play, as markdown: per method and start, the mean capture
    /// time over the trials that captured divided by the optimal pursuer's time against the
    /// table's evader from the same start (level [`REPORT_OPTIMAL_LEVEL`], its upper-value grid
    /// read from the cache `dir`; nothing is solved). Without a cached grid, a line saying so
    /// and the command that makes it. Empty for a configured evader.
    pub fn render_ratios(&self, opts: &RunOptions, dir: Option<&std::path::Path>) -> String {
        if self.evader.is_some() {
            return String::new();
        }
        let level = REPORT_OPTIMAL_LEVEL;
        let starts = self.starts();
        let law = self.game.evader_strategy();
        let times = dir.and_then(|d| {
            pe_value::yardstick::cached_optimal_times(
                opts.config.game(),
                level,
                d,
                law,
                &starts,
                self.steps,
            )
        });
        let Some(times) = times else {
            return format!(
                "Distance from optimal play: not computed, as the level-{level} value grid of \
                 this game is not cached (`rgfacl optimal solve --level {level}` solves it once, \
                 in a few minutes; then rerun).\n\n"
            );
        };
        let mut s = format!(
            "Distance from optimal play: the mean capture time above divided by the optimal \
             pursuer's time against the {law} evader from the same start (lookahead on the \
             level-{level} value grid, played noise-free; its times are in the first row).\n\n| |"
        );
        for &st in &starts {
            let _ = write!(s, " {} |", fmt_start(st));
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "|---|{}", "---|".repeat(starts.len()));
        let _ = write!(s, "| optimal pursuer (s) |");
        for t in &times {
            let _ = write!(s, " {} |", t.map_or("-".into(), |t| format!("{t:.2}")));
        }
        let _ = writeln!(s);
        for m in self.methods() {
            let _ = write!(s, "| {} |", m.label());
            for (&st, opt) in starts.iter().zip(&times) {
                let cell = match (
                    self.row(m, st).and_then(|r| r.summary.mean_capture_time),
                    opt,
                ) {
                    (Some(t), Some(o)) => format!("{:.3}", t / o),
                    _ => "-".into(),
                };
                let _ = write!(s, " {cell} |");
            }
            let _ = writeln!(s);
        }
        s.push('\n');
        s
    }
}

/// `; 95 % CI a-b %`: the Wilson score interval of a cell's capture rate, for cells over
/// several trials.
fn rate_interval(r: &EvalRow) -> String {
    let c = &r.summary;
    if c.games > 1 {
        format!(
            "; 95% CI {:.0}-{:.0}%",
            c.capture_rate_lo * 100.0,
            c.capture_rate_hi * 100.0
        )
    } else {
        String::new()
    }
}

fn describe_path(p: &PathSummary) -> String {
    match p.capture_time {
        Some(t) => format!(
            "captured at {t:.2} s ({} steps); min distance {:.4} m",
            p.steps, p.min_distance
        ),
        None => format!(
            "no capture in {} steps; min distance {:.4} m, final distance {:.4} m",
            p.steps, p.min_distance, p.final_distance
        ),
    }
}

impl FigureResult {
    fn title(&self) -> String {
        format!(
            "Figure {}: game 3 (both robots learn with {}), {} episodes x {} steps, {} trial{}, seed {}, evader start {}",
            self.figure,
            self.algorithm.name().to_uppercase(),
            self.episodes,
            self.steps,
            self.trials,
            if self.trials == 1 { "" } else { "s" },
            self.seed,
            fmt_start((self.start[0], self.start[1]))
        )
    }

    /// A short summary: captured?, capture time and smallest distance of the learned paths
    /// and of the classical one, and what the paper says.
    pub fn render_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.title());
        for p in &self.learned {
            let _ = writeln!(
                s,
                "learned (trial {}): {}",
                p.trial.unwrap_or(0),
                describe_path(p)
            );
        }
        let _ = writeln!(s, "classical:         {}", describe_path(&self.classical));
        let _ = writeln!(s, "paper: {}", self.paper);
        s
    }

    /// The summary as a markdown table.
    pub fn render_markdown(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "| paths from {} | captured | capture time (s) | min distance (m) | file |",
            fmt_start((self.start[0], self.start[1]))
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        let line = |s: &mut String, who: String, p: &PathSummary, file: String| {
            let _ = writeln!(
                s,
                "| {who} | {} | {} | {:.4} | `{file}` |",
                if p.captured { "yes" } else { "no" },
                p.capture_time.map_or("-".into(), |t| format!("{t:.2}")),
                p.min_distance
            );
        };
        for p in &self.learned {
            let t = p.trial.unwrap_or(0);
            line(
                &mut s,
                format!("learned vs learned, trial {t}"),
                p,
                format!("figure{}/learned_path_trial{t:02}.csv", self.figure),
            );
        }
        line(
            &mut s,
            "classical vs classical".into(),
            &self.classical,
            format!("figure{}/classical_path.csv", self.figure),
        );
        let _ = writeln!(s, "\nPaper: {}.", self.paper);
        s
    }
}

impl ExperimentResult {
    /// See [`TableResult::render_text`] and [`FigureResult::render_text`].
    pub fn render_text(&self) -> String {
        match self {
            ExperimentResult::Table(t) => t.render_text(),
            ExperimentResult::Figure(f) => f.render_text(),
        }
    }
}

fn trim_lines(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for l in s.lines() {
        out.push_str(l.trim_end());
        out.push('\n');
    }
    out
}

/// `REPORT.md` of `reproduce --all`: every table (ours beside the paper's) and figure summary,
/// with the seed and the trials. Nothing in it depends on the machine or the thread count
/// (timings go to `timings.json`).
pub fn report_markdown(all: &AllResult, opts: &RunOptions) -> Result<String, ExperimentError> {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Reproduction of Awheda & Schwartz (2017), Section 6\n\n\
         Produced by `rgfacl reproduce --all`: seed {}, trials per table {} (paper: 20), trials \
         per figure {} (paper: 1). The full configuration of each experiment (learner \
         hyperparameters included) is the `config.toml` in its folder; its header says how to \
         rerun it. The configuration used is at the end of this report; wall time and thread \
         count are in `timings.json`.\n\n\
         Table cells, ours: mean capture time (s) over the trials whose trained pursuer captured \
         the evader in the noise-free evaluation game, ± the population standard deviation, and \
         the capture rate (captures/trials; 95% CI: the Wilson score interval). *Paper* rows: the numbers the paper reports (Table 2 \
         gives no rates; every row captured).\n",
        all.seed,
        opts.trials.map_or("20".into(), |t| t.to_string()),
        opts.trials.map_or("1".into(), |t| t.to_string()),
    );
    let cache = pe_value::store::default_dir();
    for r in &all.experiments {
        match r {
            ExperimentResult::Table(t) => {
                let _ = writeln!(
                    s,
                    "## {}\n\n{}\n{}Files: `table{}/`.\n",
                    t.title(),
                    t.render_markdown(),
                    t.render_ratios(opts, cache.as_deref()),
                    t.table.unwrap_or(0)
                );
            }
            ExperimentResult::Figure(f) => {
                let _ = writeln!(s, "## {}\n\n{}", f.title(), f.render_markdown());
            }
        }
    }
    let _ = writeln!(
        s,
        "## Configuration\n\nThe resolved run configuration (`--config` reads it back; the \
         settings the paper leaves out are explained in `docs/hyperparameters.md`):\n\n\
         ```toml\n{}\n```",
        opts.config.to_toml_string()?.trim_end()
    );
    Ok(s)
}
