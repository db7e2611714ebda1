//! `rgfacl`: the command line of the reproduction. Thin by design: each subcommand parses its
//! flags into the library's request type ([`rgfacl_experiment::PlayRequest`],
//! [`rgfacl_experiment::EvalRequest`], [`rgfacl_experiment::TrainRequest`],
//! [`rgfacl_experiment::ReproduceRequest`], ...), which owns the defaults and every check,
//! calls the runner and prints. A flag left out is `None`, so the library's default applies,
//! the same one Python gets. One file per command family:
//!
//! | file | commands |
//! | --- | --- |
//! | `play.rs` | `play`, `eval` |
//! | `train.rs` | `train` |
//! | `reproduce.rs` | `reproduce` |
//! | `sweep.rs` | `sweep`, `curve` |
//! | `value.rs` | `value`, `optimal solve`, `optimal table` |
//! | `exploit.rs` | `exploit` |
//! | `export.rs` | `export` |
//! | `baird.rs` | `baird` |
//! | `common.rs` | the flags, progress, printing and parsers they share |
//!
//! Long runs show a progress bar on stderr unless `--quiet` or stderr is not a terminal. Every
//! error, clap's included, is printed as one `error: ...` line on stderr with exit code 2.
//! Add a subcommand by adding a variant to [`Command`], its `Args` struct and one `run_*`
//! function in its file.

mod baird;
mod common;
mod exploit;
mod export;
mod play;
mod reproduce;
mod suite;
mod sweep;
mod train;
mod value;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use common::{clap_one_line, install_signal_handler, Stopped};

/// Reproduction of Awheda & Schwartz (2017), "A residual gradient fuzzy reinforcement learning
/// algorithm for differential games".
#[derive(Debug, Parser)]
#[command(name = "rgfacl", version, about, long_about = None, subcommand_required = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Play one noise-free game between two strategies (fixed, or optimal on a solved grid) and
    /// print the outcome.
    Play(play::PlayArgs),
    /// Train one learner for N independent trials and evaluate each trained pursuer
    /// (noise-free) from the evaluation starts.
    Train(train::TrainArgs),
    /// Run one of the paper's Tables 2-4 or Figures 4-9, or all of them, and print ours beside
    /// the paper's numbers.
    Reproduce(reproduce::ReproduceArgs),
    /// Baird's counterexample (the 7-state star) through the learners' critic with a linear
    /// approximator: the weight norm after each sweep, direct against residual gradient.
    Baird(baird::BairdArgs),
    /// Train and score every point of a grid of run configurations (docs/sweep.md): rows per
    /// point, learner and start set in DIR/rows.csv and DIR/rows.json.
    Sweep(sweep::SweepArgs),
    /// Learning curves of a grid (the layout of `sweep`'s): every trial played noise-free from
    /// the validation starts every N episodes, with the ratio to optimal play; one CSV.
    Curve(sweep::CurveArgs),
    /// Play one noise-free game with a saved controller (`controllers/<algo>_trial<NN>.json`
    /// of a run folder) as the pursuer (and, game 3, its learned evader).
    Eval(play::EvalArgs),
    /// Write a saved controller's actor (or critic) as a fuzzylite FLL file.
    Export(export::ExportArgs),
    /// The game's value (the capture time under optimal play) of two poses (docs/optimal.md).
    Value(suite::ValueCmd),
    /// The learners on the suite's other games, scored as ratios to the value (docs/suite.md).
    Suite(suite::SuiteArgs),
    /// Solve and cache the value and best-response grids, or print the yardstick table.
    Optimal(value::OptimalArgs),
    /// Exploitability, a lower bound: train evaders against a saved pursuer (frozen) and
    /// report the capture time they force, beside V* and the intelligent evader's time.
    Exploit(exploit::ExploitArgs),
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
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                // `rgfacl optimal` alone: its short help (the subcommands), not one long line.
                eprint!("{}", e.render());
                return ExitCode::from(2);
            }
            eprintln!("{}", clap_one_line(&e));
            return ExitCode::from(2);
        }
    };
    install_signal_handler();
    let result = match cli.command {
        Command::Play(args) => play::run_play_cmd(args),
        Command::Train(args) => train::run_train_cmd(args),
        Command::Reproduce(args) => reproduce::run_reproduce_cmd(args),
        Command::Eval(args) => play::run_eval_cmd(args),
        Command::Export(args) => export::run_export_cmd(args),
        Command::Baird(args) => baird::run_baird_cmd(args),
        Command::Sweep(args) => sweep::run_sweep_cmd(args),
        Command::Curve(args) => sweep::run_curve_cmd(args),
        Command::Value(args) => suite::run_value_cmd(args),
        Command::Suite(args) => suite::run_suite_cmd(args),
        Command::Optimal(args) => value::run_optimal_cmd(args),
        Command::Exploit(args) => exploit::run_exploit_cmd(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.downcast_ref::<Stopped>().is_some() => {
            eprintln!("{e}");
            ExitCode::from(130)
        }
        Err(e) if e.to_string().contains(pe_value::store::INTERRUPTED) => {
            // A grid solve stopped by Ctrl-C / SIGTERM: nothing was cached.
            let msg = pe_sim::toml_text::one_line(&e.to_string());
            if msg.starts_with("interrupted") {
                eprintln!("{msg}");
            } else {
                eprintln!("interrupted: {msg}");
            }
            ExitCode::from(130)
        }
        Err(e) => {
            // Library errors already include their cause in their message: print the top level
            // only (anyhow's `{:#}` would repeat the cause).
            eprintln!("error: {}", pe_sim::toml_text::one_line(&e.to_string()));
            ExitCode::from(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{clap_one_line, Cli};
    use clap::{CommandFactory, Parser};
    use proptest::prelude::{prop, prop_assert, prop_oneof, proptest, ProptestConfig};
    use proptest::strategy::Strategy;

    #[test]
    fn the_command_line_is_well_formed() {
        Cli::command().debug_assert();
    }

    fn token() -> impl Strategy<Value = String> {
        let known = prop::sample::select(vec![
            "play",
            "train",
            "reproduce",
            "eval",
            "export",
            "exploit",
            "--game",
            "--algo",
            "--episodes",
            "--steps",
            "--trials",
            "--seed",
            "--eval-start",
            "--eval-start=-5,9",
            "--out",
            "--force",
            "--resume",
            "--config",
            "--json",
            "--quiet",
            "--table",
            "--figure",
            "--all",
            "--pursuer",
            "--evader",
            "--evader-start",
            "--evader-start=1e308,0",
            "--path",
            "--controller",
            "--fll",
            "--side",
            "--part",
            "--help",
            "--version",
            "-h",
            "1",
            "2",
            "3",
            "9",
            "0",
            "-1",
            "rgfacl",
            "qlfis",
            "facl",
            "classical",
            "simple",
            "intelligent",
            "optimal",
            "--optimal-level",
            "ci",
            "nan",
            "inf",
            "1e308",
            "18446744073709551616",
            "x,y",
            "1,2,3",
            "",
            "=",
            "--",
            "-",
            "\u{0}",
            "é",
        ])
        .prop_map(str::to_string);
        prop_oneof![4 => known, 1 => "\\PC{0,12}"]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

        /// Random argument vectors: the parser returns a command or an error, never panics,
        /// and every error renders as one line.
        #[test]
        fn the_parser_never_panics(args in prop::collection::vec(token(), 0..8)) {
            let argv = std::iter::once("rgfacl".to_string()).chain(args);
            if let Err(e) = Cli::try_parse_from(argv) {
                let line = clap_one_line(&e);
                prop_assert!(line.starts_with("error:") || e.kind() == clap::error::ErrorKind::DisplayHelp
                    || e.kind() == clap::error::ErrorKind::DisplayVersion
                    || e.kind() == clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand);
                prop_assert!(!line.contains('\n'));
            }
        }
    }
}
