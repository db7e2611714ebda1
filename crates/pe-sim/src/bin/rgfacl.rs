//! `rgfacl`: the command line of the reproduction. Thin by design: parse, call `pe_sim`, print.
//!
//! Every error, clap's included, is printed as one `error: ...` line on stderr with exit code 2.
//! Add a subcommand by adding a variant to [`Command`], its `Args` struct and one `run_*` function.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use serde::Serialize;

use pe_sim::config::GameConfig;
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
    match s.trim().parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("expected a whole number >= 1, found `{s}`")),
    }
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
