//! `rgfacl`: the command line of the reproduction. Thin by design: parse, call `pe_sim`, print.
//!
//! `play` plays one game between fixed strategies; `train` trains one learner
//! ([`pe_sim::experiment::run_train`]); `reproduce` runs the paper's tables and figures
//! ([`pe_sim::experiment::Experiment`], [`pe_sim::experiment::run_all`]). Long runs show a
//! progress bar on stderr unless `--quiet` or stderr is not a terminal.
//!
//! Every error, clap's included, is printed as one `error: ...` line on stderr with exit code 2.
//! Add a subcommand by adding a variant to [`Command`], its `Args` struct and one `run_*` function.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use fuzzy_core::Algorithm;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use pe_sim::config::GameConfig;
use pe_sim::experiment::{
    load_run_config, run_all, run_train, train_run_name, Experiment, FigureSpec, RunOptions,
    TableSpec, TrainRequest,
};
use pe_sim::output::write_csv_atomic;
use pe_sim::paper::PaperGame;
use pe_sim::play::{parse_point, play_game, PlayResult};
use pe_sim::strategy::Strategy;

/// Reproduction of Awheda & Schwartz (2017), "A residual gradient fuzzy reinforcement learning
/// algorithm for differential games".
#[derive(Debug, Parser)]
#[command(
    name = "rgfacl",
    version,
    about,
    long_about = None,
    subcommand_required = true,
    arg_required_else_help = false
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Play one noise-free game between two fixed strategies and print the outcome.
    Play(PlayArgs),
    /// Train one learner for N independent trials and evaluate each trained pursuer
    /// (noise-free) from the evaluation starts.
    Train(TrainArgs),
    /// Run one of the paper's Tables 2-4 or Figures 4-9, or all of them, and print ours beside
    /// the paper's numbers.
    Reproduce(ReproduceArgs),
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct TrainArgs {
    /// The learner: the proposed RGFACL, or the baselines QLFIS and FACL.
    #[arg(long, value_name = "ALGO", value_parser = algo_parser())]
    algo: Algorithm,

    /// The paper's game: 1 = simple evader, 2 = intelligent evader, 3 = both robots learn
    /// (evaluated learned pursuer vs learned evader).
    #[arg(long, value_parser = clap::value_parser!(u8).range(1..=3))]
    game: u8,

    /// Training episodes per trial.
    #[arg(long, value_name = "N", default_value_t = 200, value_parser = parse_count)]
    episodes: usize,

    /// Steps per episode, also the evaluation game's limit [default: the game's episode
    /// length, 600 or 3000].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    steps: Option<usize>,

    /// Independent trials, trained in parallel.
    #[arg(long, value_name = "N", default_value_t = 20, value_parser = parse_count)]
    trials: usize,

    /// Run seed; trial k is seeded from (seed, k).
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,

    /// A TOML run configuration: sections game, learner, evader_learner, fis, starts (unknown
    /// keys are errors).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,

    /// An evaluation start of the evader, e.g. `--eval-start=-5,9`; repeat for more
    /// [default: the game's paper starts].
    #[arg(long = "eval-start", value_name = "X,Y", value_parser = parse_point,
          allow_hyphen_values = true, action = clap::ArgAction::Append)]
    eval_start: Vec<(f64, f64)>,

    /// Output folder; by default `runs/game<G>__<algo>__seed<S>`.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,

    /// No progress bar and no notes on stderr.
    #[arg(long)]
    quiet: bool,
}

#[derive(Debug, Args)]
#[command(
    allow_negative_numbers = true,
    group(clap::ArgGroup::new("what").required(true).args(["table", "figure", "all"]))
)]
struct ReproduceArgs {
    /// One of the paper's tables: 2 (game 1, 200 episodes x 600 steps), 3 (game 2, 200 x 3000)
    /// or 4 (game 2, 1000 x 3000).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(2..=4))]
    table: Option<u8>,

    /// One of the paper's figures: 4-6 (game 3, 200 episodes) or 7-9 (500 episodes), learners
    /// FACL, QLFIS, RGFACL.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(4..=9))]
    figure: Option<u8>,

    /// Tables 2-4 and Figures 4-9, into DIR/table2 ... DIR/figure9, and DIR/REPORT.md.
    #[arg(long)]
    all: bool,

    /// Trials per learner [default: the paper's, 20 for tables and 1 for figures].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    trials: Option<usize>,

    /// Run seed; trial k is seeded from (seed, k).
    #[arg(long, value_name = "S", default_value_t = 1)]
    seed: u64,

    /// A TOML run configuration: sections game, learner, evader_learner, fis, starts (unknown
    /// keys are errors).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,

    /// Output folder; by default `runs/table<N>`, `runs/figure<N>`, or `runs/paper` for --all.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,

    /// No progress bar and no notes on stderr.
    #[arg(long)]
    quiet: bool,

    /// Episodes instead of the paper's (quick checks and tests only).
    #[arg(long, value_name = "N", value_parser = parse_count, hide = true)]
    episodes: Option<usize>,

    /// Steps instead of the paper's (quick checks and tests only).
    #[arg(long, value_name = "N", value_parser = parse_count, hide = true)]
    steps: Option<usize>,
}

#[derive(Debug, Args)]
struct PlayArgs {
    /// The paper's game: 1 = simple evader (600 steps), 2 = intelligent evader (3000 steps),
    /// 3 = both classical (3000 steps).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=3))]
    game: u8,

    /// The pursuer's strategy.
    #[arg(long, value_enum, default_value_t = Strategy::Classical)]
    pursuer: Strategy,

    /// The evader's strategy [default: simple in game 1, intelligent in game 2, classical in game 3].
    #[arg(long, value_enum)]
    evader: Option<Strategy>,

    /// The evader's start, e.g. `--evader-start=-5,9` [default: the config's evader x, y].
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    evader_start: Option<(f64, f64)>,

    /// Maximum number of steps [default: the game's episode length, 600 or 3000].
    #[arg(long, value_name = "N", value_parser = parse_steps)]
    steps: Option<usize>,

    /// A TOML file overriding the game constants (unknown keys are errors).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,

    /// Print one JSON object instead of a sentence.
    #[arg(long)]
    json: bool,

    /// Write the trajectory (t, x_p, y_p, theta_p, x_e, y_e, theta_e, d) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    path: Option<PathBuf>,
}

/// The JSON printed by `play --json`.
#[derive(Serialize)]
struct PlayReport<'a> {
    game: u8,
    pursuer: Strategy,
    evader: Strategy,
    evader_start: [f64; 2],
    dt: f64,
    max_steps: usize,
    #[serde(flatten)]
    result: &'a PlayResult,
}

fn run_play(args: PlayArgs) -> Result<()> {
    let game = PaperGame::from_number(args.game).context("--game must be 1, 2 or 3")?;
    let cfg = match &args.config {
        Some(path) => GameConfig::from_toml_file(path)?,
        None => GameConfig::default(),
    };
    let evader = args.evader.unwrap_or(game.evader_strategy());
    let start = args.evader_start.unwrap_or((cfg.evader.x, cfg.evader.y));
    let max_steps = args.steps.unwrap_or(game.episode_steps());
    let result = play_game(
        &cfg,
        args.pursuer,
        evader,
        start,
        max_steps,
        args.path.is_some(),
    )?;
    if let Some(path) = &args.path {
        write_csv_atomic(path, &result.path)?;
    }
    let mut out = std::io::stdout().lock();
    if args.json {
        let report = PlayReport {
            game: args.game,
            pursuer: args.pursuer,
            evader,
            evader_start: [start.0, start.1],
            dt: cfg.dt,
            max_steps,
            result: &result,
        };
        serde_json::to_writer(&mut out, &report)?;
        writeln!(out)?;
    } else {
        let who = format!(
            "game {}: {} pursuer vs {} evader from ({}, {})",
            args.game, args.pursuer, evader, start.0, start.1
        );
        match result.capture_time {
            Some(t) => writeln!(
                out,
                "{who}: captured at t = {t:.2} s ({} steps); min distance {:.4} m",
                result.steps, result.min_distance
            )?,
            None => writeln!(
                out,
                "{who}: no capture in {} steps ({:.2} s); min distance {:.4} m, final distance {:.4} m",
                result.steps,
                result.steps as f64 * cfg.dt,
                result.min_distance,
                result.final_distance
            )?,
        }
    }
    out.flush()?;
    Ok(())
}

/// A step count: a whole number >= 1.
fn parse_steps(s: &str) -> Result<usize, String> {
    parse_count(s)
}

/// A count (steps, episodes, trials): a whole number >= 1.
fn parse_count(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("expected a whole number >= 1, found `{s}`")),
    }
}

/// A learner name, listed as possible values in `--help` and in errors.
fn algo_parser() -> impl clap::builder::TypedValueParser<Value = Algorithm> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(Algorithm::ALL.map(Algorithm::name))
        .try_map(|s| s.parse::<Algorithm>())
}

/// A progress bar over `total` episodes on stderr; hidden with `--quiet` or when stderr is not
/// a terminal.
fn progress_bar(total: u64, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(
        "{elapsed_precise} [{wide_bar}] {pos}/{len} episodes, eta {eta}",
    )
    .unwrap_or_else(|_| ProgressStyle::default_bar())
    .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// Prints `text` (a table or one JSON value) to stdout.
fn print_out(json: bool, value: &impl Serialize, text: impl FnOnce() -> String) -> Result<()> {
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer(&mut out, value)?;
        writeln!(out)?;
    } else {
        write!(out, "{}", text())?;
    }
    out.flush()?;
    Ok(())
}

fn note(quiet: bool, dir: &Path) {
    if !quiet {
        eprintln!("wrote {}", dir.display());
    }
}

fn run_config(path: Option<&Path>) -> Result<pe_sim::train::RunConfig> {
    Ok(match path {
        Some(p) => load_run_config(p)?,
        None => pe_sim::train::RunConfig::default(),
    })
}

fn run_train_cmd(args: TrainArgs) -> Result<()> {
    let game = PaperGame::from_number(args.game).context("--game must be 1, 2 or 3")?;
    let mut req = TrainRequest::new(args.algo, game);
    req.episodes = args.episodes;
    req.steps = args.steps.unwrap_or(game.episode_steps());
    req.trials = args.trials;
    req.seed = args.seed;
    if !args.eval_start.is_empty() {
        req.eval_starts = args.eval_start;
    }
    req.config = run_config(args.config.as_deref())?;
    req.validate()?;
    let dir = args
        .out
        .unwrap_or_else(|| Path::new("runs").join(train_run_name(game, args.algo, args.seed)));
    let bar = progress_bar(req.total_episodes(), args.quiet);
    let run = run_train(&req, Some(&dir), &|| bar.inc(1));
    bar.finish_and_clear();
    let run = run?;
    note(args.quiet, &dir);
    print_out(args.json, &run.result, || run.result.render_text())
}

fn run_reproduce(args: ReproduceArgs) -> Result<()> {
    let opts = RunOptions {
        seed: args.seed,
        trials: args.trials,
        episodes: args.episodes,
        steps: args.steps,
        config: run_config(args.config.as_deref())?,
    };
    opts.validate()?;
    if args.all {
        let dir = args.out.unwrap_or_else(|| PathBuf::from("runs/paper"));
        let total = Experiment::all()
            .iter()
            .map(|e| e.total_episodes(&opts))
            .sum();
        let bar = progress_bar(total, args.quiet);
        let all = run_all(&opts, Some(&dir), &|| bar.inc(1));
        bar.finish_and_clear();
        let all = all?;
        note(args.quiet, &dir);
        return print_out(args.json, &all, || {
            all.experiments
                .iter()
                .map(|e| e.render_text())
                .collect::<Vec<_>>()
                .join("\n")
        });
    }
    let experiment = match (args.table, args.figure) {
        (Some(n), _) => Experiment::Table(TableSpec::get(n)?),
        (_, Some(n)) => Experiment::Figure(FigureSpec::get(n)?),
        _ => anyhow::bail!("one of --table, --figure or --all is required"),
    };
    let dir = args
        .out
        .unwrap_or_else(|| Path::new("runs").join(experiment.name()));
    let bar = progress_bar(experiment.total_episodes(&opts), args.quiet);
    let result = experiment.run(&opts, Some(&dir), &|| bar.inc(1));
    bar.finish_and_clear();
    let result = result?;
    note(args.quiet, &dir);
    print_out(args.json, &result, || result.render_text())
}

/// Joins a multi-line message into one line.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// clap's message on one line, without its usage and help hints.
fn clap_one_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let kept: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("Usage:") && !l.starts_with("For more information")
        })
        .collect();
    let msg = one_line(&kept.join(" "));
    if msg.starts_with("error:") {
        msg
    } else {
        format!("error: {msg}")
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            eprintln!("{}", clap_one_line(&e));
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Play(args) => run_play(args),
        Command::Train(args) => run_train_cmd(args),
        Command::Reproduce(args) => run_reproduce(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Library errors already include their cause in their message: print the top level
            // only (anyhow's `{:#}` would repeat the cause).
            eprintln!("error: {}", one_line(&e.to_string()));
            ExitCode::from(2)
        }
    }
}
