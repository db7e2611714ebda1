//! `rgfacl reproduce`: the paper's tables and figures, one or all.

use anyhow::Result;
use clap::Args;
use rgfacl_experiment::{run_reproduce, Reproduce, ReproduceRequest, ReproduceRun};

use crate::common::{parse_count, print_out, run_in_folder, Common, OutArgs};

#[derive(Debug, Args)]
#[command(
    allow_negative_numbers = true,
    group(clap::ArgGroup::new("what").required(true).args(["table", "figure", "all"]))
)]
pub struct ReproduceArgs {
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

pub fn run_reproduce_cmd(args: ReproduceArgs) -> Result<()> {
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
