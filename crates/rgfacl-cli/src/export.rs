//! `rgfacl export`: a saved controller's actor or critic as a fuzzylite FLL file.

use std::path::PathBuf;

use anyhow::Result;
use clap::{Args, ValueEnum};
use rgfacl_experiment::Checkpoint;

/// Which robot's controller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Robot {
    /// The pursuer's.
    Pursuer,
    /// The evader's (game-3 controllers only).
    Evader,
}

/// Which part of an actor-critic pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Part {
    /// The actor: the steering controller.
    Actor,
    /// The critic: the value estimate.
    Critic,
}

fn name(v: impl ValueEnum) -> String {
    v.to_possible_value()
        .map(|p| p.get_name().to_string())
        .unwrap_or_default()
}

#[derive(Debug, Args)]
pub struct ExportArgs {
    /// A saved controller: `controllers/<algo>_trial<NN>.json` of a run folder.
    #[arg(long, value_name = "FILE.json")]
    controller: PathBuf,

    /// The FLL file to write.
    #[arg(long, value_name = "FILE.fll")]
    fll: PathBuf,

    /// Which robot's controller (evader: game-3 controllers only).
    #[arg(long, value_enum, default_value_t = Robot::Pursuer)]
    side: Robot,

    /// The actor (the steering controller) or the critic (the value estimate).
    #[arg(long, value_enum, default_value_t = Part::Actor)]
    part: Part,
}

pub fn run_export_cmd(args: ExportArgs) -> Result<()> {
    let c = Checkpoint::load(&args.controller)?;
    let pair = match (args.side, &c.evader) {
        (Robot::Evader, Some(e)) => e,
        (Robot::Evader, None) => anyhow::bail!(
            "`{}` has no evader (only game-3 controllers do)",
            args.controller.display()
        ),
        (Robot::Pursuer, _) => &c.pursuer,
    };
    let (fis, output) = match args.part {
        Part::Critic => (&pair.critic, "value"),
        Part::Actor => (&pair.actor, "steering"),
    };
    let engine = format!(
        "{}_{}_trial{:02}_{}_{}",
        c.algorithm,
        name(args.side),
        c.trial,
        name(args.part),
        c.game
    );
    let inputs = ["delta".to_string(), "delta_dot".to_string()];
    let text =
        fuzzy_core::fll::to_fll(fis, &engine, &inputs, output).map_err(anyhow::Error::msg)?;
    pe_sim::output::write_text_atomic(&args.fll, &text)?;
    eprintln!("wrote {}", args.fll.display());
    Ok(())
}
