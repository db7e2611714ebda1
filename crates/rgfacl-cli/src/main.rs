//! `rgfacl`: the command line of the reproduction. Thin by design: each subcommand parses its
//! flags into the library's request type ([`rgfacl_experiment::PlayRequest`],
//! [`rgfacl_experiment::TrainRequest`], [`rgfacl_experiment::ReproduceRequest`]), which owns
//! the defaults and every check, calls the runner and prints. A flag left out is `None`, so the
//! library's default applies, the same one Python gets.
//!
//! Long runs show a progress bar on stderr unless `--quiet` or stderr is not a terminal. Every
//! error, clap's included, is printed as one `error: ...` line on stderr with exit code 2.
//! Add a subcommand by adding a variant to [`Command`], its `Args` struct and one `run_*`
//! function.

mod exploit;
mod optimal;
mod suite;
mod sweep;

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use clap::{Args, Parser, Subcommand};
use fuzzy_core::Algorithm;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use std::sync::atomic::{AtomicBool, Ordering};

use pe_sim::game::Side;
use pe_sim::paper::PaperGame;
use pe_sim::play::parse_point;
use rgfacl_experiment::control::{Control, FolderMode};
use rgfacl_experiment::strategy_name::StrategyName;
use rgfacl_experiment::train::{Policy, RunConfig};
use rgfacl_experiment::{
    check_game3_evader, run_play, run_reproduce, run_train, Checkpoint, ExperimentError,
    PlayRequest, Reproduce, ReproduceRequest, ReproduceRun, TrainRequest,
};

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
    Play(PlayArgs),
    /// Train one learner for N independent trials and evaluate each trained pursuer
    /// (noise-free) from the evaluation starts.
    Train(TrainArgs),
    /// Run one of the paper's Tables 2-4 or Figures 4-9, or all of them, and print ours beside
    /// the paper's numbers.
    Reproduce(ReproduceArgs),
    /// Baird's counterexample (the 7-state star) through the learners' critic with a linear
    /// approximator: the weight norm after each sweep, direct against residual gradient.
    Baird(BairdArgs),
    /// Train and score every point of a grid of run configurations (docs/sweep.md): rows per
    /// point, learner and start set in DIR/rows.csv and DIR/rows.json.
    Sweep(sweep::SweepArgs),
    /// Learning curves of a grid (the layout of `sweep`'s): every trial played noise-free from
    /// the validation starts every N episodes, with the ratio to optimal play; one CSV.
    Curve(sweep::CurveArgs),
    /// Play one noise-free game with a saved controller (`controllers/<algo>_trial<NN>.json`
    /// of a run folder) as the pursuer (and, game 3, its learned evader).
    Eval(EvalArgs),
    /// Write a saved controller's actor (or critic) as a fuzzylite FLL file.
    Export(ExportArgs),
    /// The game's value (the capture time under optimal play) of two poses (docs/optimal.md).
    Value(suite::ValueCmd),
    /// The learners on the suite's other games, scored as ratios to the value (docs/suite.md).
    Suite(suite::SuiteArgs),
    /// Solve and cache the value and best-response grids, or print the yardstick table.
    Optimal(optimal::OptimalArgs),
    /// Exploitability, a lower bound: train evaders against a saved pursuer (frozen) and
    /// report the capture time they force, beside V* and the intelligent evader's time.
    Exploit(exploit::ExploitArgs),
}

/// Where a run writes: `--out DIR` (refusing a folder holding another run unless `--force`)
/// or `--resume DIR`.
#[derive(Debug, Args)]
struct OutArgs {
    /// Output folder; a folder holding anything but this same run is refused unless --force
    /// [default: train: runs/game{G}__{algo}__seed{S}; reproduce: runs/table{N},
    /// runs/figure{N}, or runs/paper for --all].
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    out: Option<PathBuf>,

    /// Clear the output folder first, whatever it holds.
    #[arg(long, requires = "out", conflicts_with = "resume")]
    force: bool,

    /// Continue the interrupted run in DIR (same command, configuration and version) from the
    /// trials it finished; the finished folder is the same, byte for byte, as an
    /// uninterrupted run's.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,
}

impl OutArgs {
    fn resolve(self, default: impl FnOnce() -> PathBuf) -> (PathBuf, FolderMode) {
        match (self.resume, self.out) {
            (Some(dir), _) => (dir, FolderMode::Resume),
            (None, Some(dir)) if self.force => (dir, FolderMode::Force),
            (None, Some(dir)) => (dir, FolderMode::New),
            (None, None) => (default(), FolderMode::New),
        }
    }
}

/// Set by the first SIGINT / SIGTERM; a second one exits at once. Runs check it between
/// episodes, grid solves every 50 ms.
static CANCEL: AtomicBool = AtomicBool::new(false);

fn install_signal_handler() {
    let _ = ctrlc::set_handler(|| {
        if CANCEL.swap(true, Ordering::SeqCst) {
            eprintln!("interrupted again: exiting at once");
            std::process::exit(130);
        }
    });
}

/// An interrupted run, reported with exit code 130.
#[derive(Debug)]
struct Stopped(String);

impl std::fmt::Display for Stopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Stopped {}

/// A run's error, with an interruption said as what was kept and how to go on.
fn stopped(e: ExperimentError, dir: &Path) -> anyhow::Error {
    match e {
        ExperimentError::Interrupted { finished, total } => Stopped(format!(
            "interrupted: {finished} of {total} trials had finished; they are kept in `{}` \
             (its manifest.json says \"running\"); rerun the same command with `--resume {}` \
             in place of --out to finish it",
            dir.display(),
            dir.display()
        ))
        .into(),
        e => e.into(),
    }
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct BairdArgs {
    /// Synchronous sweeps (each updates every state once toward its transition).
    #[arg(long, value_name = "N", default_value_t = fuzzy_core::baird::BairdSettings::default().sweeps, value_parser = parse_count)]
    sweeps: usize,

    /// Step size per sweep (0.01, the textbook's, shows the direct update diverge; the residual
    /// update needs a larger one, e.g. 0.8, to reach zero value error quickly).
    #[arg(long, value_name = "A", default_value_t = fuzzy_core::baird::BairdSettings::default().alpha)]
    alpha: f64,

    /// Print every k-th sweep (the first and the last are always printed).
    #[arg(long, value_name = "K", default_value_t = 1, value_parser = parse_count)]
    record_every: usize,

    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
}

fn run_baird_cmd(args: BairdArgs) -> Result<()> {
    let settings = fuzzy_core::baird::BairdSettings {
        sweeps: args.sweeps,
        alpha: args.alpha,
        record_every: args.record_every,
        ..Default::default()
    };
    let run = fuzzy_core::baird::run(&settings)?;
    print_out(args.json, &run, || run.render_text())
}

/// Flags every command shares.
#[derive(Debug, Args)]
struct Common {
    /// A TOML run configuration: sections game, learner, evader_learner, fis, starts, evader
    /// (unknown keys are errors); every run folder's `config.toml` is one.
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,

    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,

    /// No progress bar and no notes on stderr.
    #[arg(long)]
    quiet: bool,
}

impl Common {
    fn run_config(&self) -> Result<RunConfig> {
        Ok(match &self.config {
            Some(p) => RunConfig::from_toml_file(p)?,
            None => RunConfig::default(),
        })
    }
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct TrainArgs {
    /// The learner: the proposed RGFACL, or the baselines QLFIS and FACL [default: rgfacl].
    #[arg(long, value_name = "ALGO", value_parser = algo_parser())]
    algo: Option<Algorithm>,

    /// The paper's game: 1 = simple evader, 2 = intelligent evader, 3 = both robots learn
    /// (evaluated learned pursuer vs learned evader) [default: 2].
    #[arg(long, value_parser = game_parser())]
    game: Option<PaperGame>,

    /// Training episodes per trial [default: 200].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    episodes: Option<usize>,

    /// Steps per episode, also the evaluation game's limit [default: the game's episode
    /// length, 600 or 3000].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    steps: Option<usize>,

    /// Independent trials, trained in parallel [default: 20].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    trials: Option<usize>,

    /// Run seed; trial k is seeded from (seed, k) [default: 1].
    #[arg(long, value_name = "S")]
    seed: Option<u64>,

    /// An evaluation start of the evader, e.g. `--eval-start=-5,9`; repeat for more
    /// [default: the game's paper starts].
    #[arg(long = "eval-start", value_name = "X,Y", value_parser = parse_point,
          allow_hyphen_values = true, action = clap::ArgAction::Append)]
    eval_start: Vec<(f64, f64)>,

    // --out, --force, --resume.
    #[command(flatten)]
    out: OutArgs,

    #[command(flatten)]
    common: Common,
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

    /// Run seed; trial k is seeded from (seed, k) [default: 1].
    #[arg(long, value_name = "S")]
    seed: Option<u64>,

    // --out, --force, --resume.
    #[command(flatten)]
    out: OutArgs,

    #[command(flatten)]
    common: Common,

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
    /// 3 = both classical (3000 steps) [default: 1].
    #[arg(long, value_parser = game_parser())]
    game: Option<PaperGame>,

    /// The pursuer's strategy; optimal: lookahead on the game's upper-value grid
    /// (--optimal-level) [default: classical].
    #[arg(long, value_parser = strategy_parser())]
    pursuer: Option<StrategyName>,

    /// The evader's strategy; optimal: lookahead on the game's lower-value grid
    /// (--optimal-level) [default: the config's evader.strategy, else simple in game 1,
    /// intelligent in game 2, classical in game 3].
    #[arg(long, value_parser = strategy_parser())]
    evader: Option<StrategyName>,

    #[command(flatten)]
    game_run: GameRunArgs,

    #[command(flatten)]
    common: Common,
}

/// The flags of one noise-free game that `play` and `eval` share.
#[derive(Debug, Args)]
struct GameRunArgs {
    /// The evader's start, e.g. `--evader-start=-5,9` [default: the config's game.evader x, y,
    /// (-10, -10) unless changed].
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    evader_start: Option<(f64, f64)>,

    /// Maximum number of steps [default: the game's episode length, 600 or 3000].
    #[arg(long, value_name = "N", value_parser = parse_count)]
    steps: Option<usize>,

    /// Write the trajectory (t, x_p, y_p, theta_p, x_e, y_e, theta_e, d) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    path: Option<PathBuf>,

    /// The optimal players' grid: 0 (coarse, 18 m), 1, 2, or ci (a 3 m test grid); solved on
    /// first use, then cached [default: the config's evader.optimal_level, 0].
    #[arg(long, value_name = "L")]
    optimal_level: Option<String>,

    /// Where the optimal players' grids are cached, used as given [default: as `rgfacl value`].
    #[arg(long, value_name = "DIR")]
    cache: Option<PathBuf>,
}

impl GameRunArgs {
    /// Refuses an `optimal` side whose game starts beyond its level's grid, before the grid is
    /// solved (the play request checks it again on the loaded grid).
    fn check_start(&self, config: &RunConfig, names: [Option<StrategyName>; 2]) -> Result<()> {
        let level = self
            .optimal_level
            .as_deref()
            .unwrap_or(&config.evader.optimal_level);
        let (x, y) = self
            .evader_start
            .unwrap_or((config.game.evader.x, config.game.evader.y));
        let p = &config.game.pursuer;
        for (name, side) in names.into_iter().zip([Side::Pursuer, Side::Evader]) {
            if name == Some(StrategyName::Optimal) {
                pe_value::OptimalPlayer::level_covers(
                    level,
                    side,
                    rgfacl_math::hypot(x - p.x, y - p.y),
                    &format!("the evader start ({x}, {y})"),
                )?;
            }
        }
        Ok(())
    }

    /// The policy `name` means for `side` (an `optimal` one solving its grid on first use).
    fn policy(
        &self,
        name: StrategyName,
        side: Side,
        config: &RunConfig,
        quiet: bool,
    ) -> Result<Policy> {
        let level = self
            .optimal_level
            .as_deref()
            .unwrap_or(&config.evader.optimal_level);
        let dir = self.cache.clone().or_else(pe_value::store::default_dir);
        let what = format!("optimal {side}");
        let mut progress = optimal::first_use_progress(quiet, &what, level);
        Ok(Policy::from_name(
            name,
            side,
            &config.game.clone().checked()?,
            level,
            dir.as_deref(),
            &mut progress,
        )?)
    }
}

fn run_play_cmd(args: PlayArgs) -> Result<()> {
    let config = args.common.run_config()?;
    if args.evader.is_none() {
        check_game3_evader(
            args.game
                .unwrap_or(rgfacl_experiment::request::DEFAULT_PLAY_GAME),
            &config,
        )?;
    }
    let quiet = args.common.quiet;
    let g = &args.game_run;
    g.check_start(
        &config,
        [args.pursuer, args.evader.or(config.evader.strategy)],
    )?;
    let pursuer = args
        .pursuer
        .map(|n| g.policy(n, Side::Pursuer, &config, quiet))
        .transpose()?;
    let evader = args
        .evader
        .or(config.evader.strategy)
        .map(|n| g.policy(n, Side::Evader, &config, quiet))
        .transpose()?;
    let req = PlayRequest {
        game: args.game,
        pursuer,
        evader,
        evader_start: args.game_run.evader_start,
        steps: args.game_run.steps,
        config,
        record_path: args.game_run.path.is_some(),
    };
    let report = play_to(&req.resolve()?, args.game_run.path.as_deref())?;
    print_out(args.common.json, &report, || report.render_text())
}

/// Play `plan`; with `path`, stream the trajectory to that CSV file row by row (atomically:
/// the file appears, whole, when the game is over), so memory stays constant whatever
/// `--steps` is.
fn play_to(
    plan: &rgfacl_experiment::PlayPlan,
    path: Option<&Path>,
) -> Result<rgfacl_experiment::PlayReport> {
    let Some(path) = path else {
        return Ok(run_play(plan));
    };
    let mut report = None;
    pe_sim::output::write_atomic(path, |w| {
        let mut csv = csv::Writer::from_writer(w);
        let mut failed = None;
        let r = rgfacl_experiment::run_play_streaming(plan, |row| {
            if failed.is_none() {
                if let Err(e) = csv.serialize(row) {
                    failed = Some(e);
                }
            }
        });
        report = Some(r);
        let csv_err = |source| pe_sim::output::OutputError::Csv {
            path: path.to_path_buf(),
            source,
        };
        if let Some(e) = failed {
            return Err(csv_err(e));
        }
        csv.flush()
            .map_err(|source| pe_sim::output::OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })?;
    report.ok_or_else(|| anyhow::anyhow!("internal error: the game was not played"))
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

/// A strategy name, listed as possible values in `--help` and in errors.
fn strategy_parser() -> impl clap::builder::TypedValueParser<Value = StrategyName> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(StrategyName::ALL.map(StrategyName::name))
        .try_map(|s| s.parse::<StrategyName>())
}

/// A game number, listed as possible values in `--help` and in errors.
fn game_parser() -> impl clap::builder::TypedValueParser<Value = PaperGame> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(["1", "2", "3"]).try_map(|s| s.parse::<PaperGame>())
}

/// A progress bar over `total` units (`episodes`, `points`) on stderr; hidden with `--quiet` or
/// when stderr is not a terminal.
fn progress_bar(total: u64, unit: &str, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    let style = ProgressStyle::with_template(&format!(
        "{{elapsed_precise}} [{{wide_bar}}] {{pos}}/{{len}} {unit}, eta {{eta}}"
    ))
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

/// Run `work` into the run folder `dir` under a progress bar over `episodes`, Ctrl-C and the
/// folder policy `mode`; an interruption becomes the message on how to resume `dir`.
fn run_in_folder<T>(
    episodes: u64,
    quiet: bool,
    (dir, mode): (PathBuf, FolderMode),
    work: impl FnOnce(&Path, &Control) -> Result<T, ExperimentError>,
) -> Result<T> {
    let bar = progress_bar(episodes, "episodes", quiet);
    let tick = || bar.inc(1);
    let control = Control::new(&tick).with_cancel(&CANCEL).with_folder(mode);
    let run = work(&dir, &control);
    bar.finish_and_clear();
    let run = run.map_err(|e| stopped(e, &dir))?;
    if !quiet {
        eprintln!("wrote {}", dir.display());
    }
    Ok(run)
}

fn run_train_cmd(args: TrainArgs) -> Result<()> {
    let req = TrainRequest {
        algorithm: args.algo,
        game: args.game,
        episodes: args.episodes,
        steps: args.steps,
        trials: args.trials,
        seed: args.seed,
        eval_starts: (!args.eval_start.is_empty()).then_some(args.eval_start),
        config: args.common.run_config()?,
    };
    let level = req.config.evader.optimal_level.clone();
    let cache = pe_value::store::default_dir();
    let mut progress = optimal::first_use_progress(args.common.quiet, "optimal evader", &level);
    let plan = req.resolve_with(cache.as_deref(), &mut progress)?;
    let run = run_in_folder(
        plan.total_episodes(),
        args.common.quiet,
        args.out.resolve(|| plan.default_out()),
        |dir, control| run_train(&plan, Some(dir), control),
    )?;
    print_out(args.common.json, &run.result, || run.result.render_text())
}

fn run_reproduce_cmd(args: ReproduceArgs) -> Result<()> {
    let what = match (args.table, args.figure, args.all) {
        (Some(n), _, _) => Reproduce::Table(n),
        (_, Some(n), _) => Reproduce::Figure(n),
        _ => Reproduce::All,
    };
    let req = ReproduceRequest {
        what,
        seed: args.seed,
        trials: args.trials,
        episodes: args.episodes,
        steps: args.steps,
        config: args.common.run_config()?,
    };
    let plan = req.resolve()?;
    let run = run_in_folder(
        plan.total_episodes(),
        args.common.quiet,
        args.out.resolve(|| plan.default_out()),
        |dir, control| run_reproduce(&plan, Some(dir), control),
    )?;
    match run {
        ReproduceRun::All(all) => print_out(args.common.json, &all, || {
            all.experiments
                .iter()
                .map(|e| e.render_text())
                .collect::<Vec<_>>()
                .join("\n")
        }),
        ReproduceRun::One(one) => {
            let result = one.result();
            print_out(args.common.json, &result, || result.render_text())
        }
    }
}

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
struct EvalArgs {
    /// A saved controller: `controllers/<algo>_trial<NN>.json` of a run folder.
    #[arg(long, value_name = "FILE.json")]
    controller: PathBuf,

    /// The game: 1 (simple evader), 2 (intelligent evader) or 3 (the controller's own learned
    /// evader, game-3 controllers only) [default: the controller's game].
    #[arg(long, value_parser = game_parser())]
    game: Option<PaperGame>,

    /// The evader instead of the game's: a fixed strategy, or optimal (lookahead on the game's
    /// lower-value grid, --optimal-level) [default: the config's evader.strategy, else the
    /// game's evader].
    #[arg(long, value_parser = strategy_parser())]
    evader: Option<StrategyName>,

    #[command(flatten)]
    game_run: GameRunArgs,

    #[command(flatten)]
    common: Common,
}

fn run_eval_cmd(args: EvalArgs) -> Result<()> {
    let config = args.common.run_config()?;
    if let (None, Some(game)) = (args.evader, args.game) {
        check_game3_evader(game, &config)?;
    }
    let c = Checkpoint::load(&args.controller)?;
    let game = args.game.unwrap_or(c.game);
    if args.evader.is_none() {
        check_game3_evader(game, &config)?;
    }
    let named = args.evader.or(config.evader.strategy);
    args.game_run.check_start(&config, [None, named])?;
    let evader = match (game, &c.evader, named) {
        (_, _, Some(n)) => args
            .game_run
            .policy(n, Side::Evader, &config, args.common.quiet)?,
        (PaperGame::Three, Some(e), None) => Policy::Learned(e.actor.clone()),
        (PaperGame::Three, None, None) => {
            anyhow::bail!(
                "game 3 needs a game-3 controller (one with a learned evader); `{}` is from game {}",
                args.controller.display(),
                c.game
            )
        }
        (g, _, None) => Policy::Strategy(g.evader_strategy()),
    };
    let req = PlayRequest {
        game: Some(game),
        pursuer: Some(Policy::Learned(c.pursuer.actor.clone())),
        evader: Some(evader),
        evader_start: args.game_run.evader_start,
        steps: args.game_run.steps,
        config,
        record_path: args.game_run.path.is_some(),
    };
    let report = play_to(&req.resolve()?, args.game_run.path.as_deref())?;
    print_out(args.common.json, &report, || report.render_text())
}

#[derive(Debug, Args)]
struct ExportArgs {
    /// A saved controller: `controllers/<algo>_trial<NN>.json` of a run folder.
    #[arg(long, value_name = "FILE.json")]
    controller: PathBuf,

    /// The FLL file to write.
    #[arg(long, value_name = "FILE.fll")]
    fll: PathBuf,

    /// Which robot's controller (evader: game-3 controllers only).
    #[arg(long, value_parser = ["pursuer", "evader"], default_value = "pursuer")]
    side: String,

    /// The actor (the steering controller) or the critic (the value estimate).
    #[arg(long, value_parser = ["actor", "critic"], default_value = "actor")]
    part: String,
}

fn run_export_cmd(args: ExportArgs) -> Result<()> {
    let c = Checkpoint::load(&args.controller)?;
    let pair = match (args.side.as_str(), &c.evader) {
        ("evader", Some(e)) => e,
        ("evader", None) => anyhow::bail!(
            "`{}` has no evader (only game-3 controllers do)",
            args.controller.display()
        ),
        _ => &c.pursuer,
    };
    let (fis, output) = match args.part.as_str() {
        "critic" => (&pair.critic, "value"),
        _ => (&pair.actor, "steering"),
    };
    let engine = format!(
        "{}_{}_trial{:02}_{}_{}",
        c.algorithm, args.side, c.trial, args.part, c.game
    );
    let inputs = ["delta".to_string(), "delta_dot".to_string()];
    let text =
        fuzzy_core::fll::to_fll(fis, &engine, &inputs, output).map_err(anyhow::Error::msg)?;
    pe_sim::output::write_text_atomic(&args.fll, &text)?;
    eprintln!("wrote {}", args.fll.display());
    Ok(())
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
    let msg = pe_sim::toml_text::one_line(&kept.join(" "));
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
        Command::Play(args) => run_play_cmd(args),
        Command::Train(args) => run_train_cmd(args),
        Command::Reproduce(args) => run_reproduce_cmd(args),
        Command::Eval(args) => run_eval_cmd(args),
        Command::Export(args) => run_export_cmd(args),
        Command::Baird(args) => run_baird_cmd(args),
        Command::Sweep(args) => sweep::run_sweep_cmd(args),
        Command::Curve(args) => sweep::run_curve_cmd(args),
        Command::Value(args) => suite::run_value_cmd(args),
        Command::Suite(args) => suite::run_suite_cmd(args),
        Command::Optimal(args) => optimal::run_optimal_cmd(args),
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
