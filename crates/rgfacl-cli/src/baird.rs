//! `rgfacl baird`: Baird's counterexample through the learners' critic.

use anyhow::Result;
use clap::Args;

use crate::common::{parse_count, print_out};

#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct BairdArgs {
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

pub fn run_baird_cmd(args: BairdArgs) -> Result<()> {
    let settings = fuzzy_core::baird::BairdSettings {
        sweeps: args.sweeps,
        alpha: args.alpha,
        record_every: args.record_every,
        ..Default::default()
    };
    let run = fuzzy_core::baird::run(&settings)?;
    print_out(args.json, &run, || run.render_text())
}
