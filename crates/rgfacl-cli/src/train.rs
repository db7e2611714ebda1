//! `rgfacl train`: one learner, N trials, into a run folder.

use anyhow::Result;
use clap::Args;
use fuzzy_core::Algorithm;
use pe_sim::paper::PaperGame;
use pe_sim::play::parse_point;
use rgfacl_experiment::{run_train, TrainRequest};

use crate::common::{
    algo_parser, game_parser, parse_count, print_out, run_in_folder, Common, OutArgs,
};
use crate::value::first_use_progress;

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TrainArgs {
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

pub fn run_train_cmd(args: TrainArgs) -> Result<()> {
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
    let level = req.config.evader.optimal_level;
    let cache = pe_value::store::default_dir();
    let mut progress = first_use_progress(args.common.quiet, "optimal evader", level.name());
    let plan = req.resolve_with(cache.as_deref(), &mut progress)?;
    let run = run_in_folder(
        plan.total_episodes(),
        args.common.quiet,
        args.out.resolve(|| plan.default_out()),
        |dir, control| run_train(&plan, Some(dir), control),
    )?;
    print_out(args.common.json, &run.result, || run.result.render_text())
}
