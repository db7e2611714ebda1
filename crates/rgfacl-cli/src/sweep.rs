//! `rgfacl sweep`: its flags and the command (`rgfacl_experiment::sweep`, docs/sweep.md).

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use rgfacl_experiment::control::{Control, FolderMode};

use crate::common::{parse_count, progress_bar, stopped, Stopped, CANCEL};

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("folder").required(true).args(["out", "resume"])))]
pub(crate) struct SweepArgs {
    /// The grid file: `[sweep]` (what each point runs), `[grid]` (full product of dotted config
    /// keys) or `[[points]]` (listed points), optional `[base]` or `base = FILE`
    /// [default with --resume: the folder's grid.toml].
    #[arg(long, value_name = "GRID.toml")]
    grid: Option<PathBuf>,

    /// Output folder: manifest.json, grid.toml, then rows.json, rows.csv, games.csv; a folder
    /// holding anything but this same sweep is refused unless --force.
    #[arg(long, value_name = "DIR", conflicts_with = "resume")]
    out: Option<PathBuf>,

    /// Clear the output folder first, whatever it holds.
    #[arg(long, requires = "out", conflicts_with = "resume")]
    force: bool,

    /// Continue the interrupted sweep in DIR (same grid, --trials, --seed and version) from
    /// the trials it finished, those of unfinished points included; the finished folder is
    /// the same, byte for byte, as an uninterrupted sweep's.
    #[arg(long, value_name = "DIR")]
    resume: Option<PathBuf>,

    #[command(flatten)]
    plan: PlanFlags,
}

/// The flags `sweep` and `curve` share: the grid's trials and seed overridden, and quiet.
#[derive(Debug, Args)]
pub(crate) struct PlanFlags {
    /// Trials per learner and point instead of the grid's.
    #[arg(long, value_name = "N", value_parser = parse_count)]
    trials: Option<usize>,

    /// Run seed instead of the grid's; trial k is seeded from (seed, k) at every point.
    #[arg(long, value_name = "S")]
    seed: Option<u64>,

    /// No progress bar and no notes on stderr.
    #[arg(long)]
    quiet: bool,
}

impl PlanFlags {
    /// The grid file `path` read and resolved with these overrides.
    fn resolve(&self, path: &std::path::Path) -> Result<rgfacl_experiment::sweep::SweepPlan> {
        let mut req = rgfacl_experiment::sweep::SweepRequest::from_file(path)?;
        req.trials = self.trials;
        req.seed = self.seed;
        Ok(req.resolve()?)
    }
}

pub(crate) fn run_sweep_cmd(args: SweepArgs) -> Result<()> {
    use rgfacl_experiment::sweep::{run_sweep, SweepError};
    let (dir, mode) = match (args.resume, args.out) {
        (Some(dir), _) => (dir, FolderMode::Resume),
        (None, Some(dir)) if args.force => (dir, FolderMode::Force),
        (None, Some(dir)) => (dir, FolderMode::New),
        (None, None) => unreachable!("clap requires --out or --resume"),
    };
    let grid = args.grid.unwrap_or_else(|| dir.join("grid.toml"));
    let quiet = args.plan.quiet;
    let plan = args.plan.resolve(&grid)?;
    note_optimal_solve(&plan, quiet);
    let bar = progress_bar(plan.total_episodes(), "episodes", quiet);
    let tick = || bar.inc(1);
    let control = Control::new(&tick).with_cancel(&CANCEL).with_folder(mode);
    let run = run_sweep(&plan, &dir, mode, &control);
    bar.finish_and_clear();
    let run = match run {
        Err(SweepError::Experiment(e)) => return Err(stopped(e, &dir)),
        run => run?,
    };
    if !quiet {
        let trials = plan.len() * plan.algorithms.len() * plan.trials;
        eprintln!(
            "{} points, {} rows; {} of {trials} trials trained now, {} resumed: wrote {}",
            plan.len(),
            run.points.iter().map(|p| p.rows.len()).sum::<usize>(),
            trials - run.resumed_trials,
            run.resumed_trials,
            dir.display()
        );
    }
    Ok(())
}

#[derive(Debug, Args)]
pub(crate) struct CurveArgs {
    /// The grid file (the layout of `rgfacl sweep`'s): every point, learner and trial is
    /// trained once and played noise-free from the point's validation starts at every
    /// checkpoint; with `[sweep] optimal_level`, the rows carry the ratio to optimal play.
    #[arg(long, value_name = "GRID.toml")]
    grid: PathBuf,

    /// Evaluate after every N episodes (and before the first).
    #[arg(long, value_name = "N", value_parser = parse_count)]
    every: usize,

    /// The CSV file to write (point, algorithm, trial, episode, games, captures,
    /// mean_capture_time, ratio_to_optimal); written whole at the end, never half.
    #[arg(long, value_name = "FILE.csv")]
    out: PathBuf,

    #[command(flatten)]
    plan: PlanFlags,
}

/// One note on stderr when the grid's optimal pursuer is not cached and will be solved first.
fn note_optimal_solve(plan: &rgfacl_experiment::sweep::SweepPlan, quiet: bool) {
    use pe_value::solve::Opponent;
    let (Some(level), Some(point), false) = (plan.optimal_level, plan.points.first(), quiet) else {
        return;
    };
    let spec = level.spec();
    let cached = pe_value::store::default_dir().is_some_and(|d| {
        pe_value::store::path_in(&d, point.config.game(), &spec, Opponent::Optimal).is_file()
    });
    if !cached {
        eprintln!(
            "note: solving the optimal pursuer's grid (optimal_level {level}) on first use: \
             seconds at ci, about 2-3 minutes at level 0; it is cached for later runs"
        );
    }
}

pub(crate) fn run_curve_cmd(args: CurveArgs) -> Result<()> {
    use rgfacl_experiment::sweep::curve::run_curve;
    use rgfacl_experiment::sweep::SweepError;
    let quiet = args.plan.quiet;
    let plan = args.plan.resolve(&args.grid)?;
    if let Some(parent) = args.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        if !parent.is_dir() {
            anyhow::bail!(
                "--out {}: the folder {} does not exist",
                args.out.display(),
                parent.display()
            );
        }
    }
    if args.out.is_dir() {
        anyhow::bail!(
            "--out {}: is a folder; give a file name",
            args.out.display()
        );
    }
    note_optimal_solve(&plan, quiet);
    let bar = progress_bar(plan.total_episodes(), "episodes", quiet);
    let tick = || bar.inc(1);
    let control = Control::new(&tick).with_cancel(&CANCEL);
    let rows = run_curve(&plan, args.every, &control);
    bar.finish_and_clear();
    let rows = match rows {
        Err(SweepError::Experiment(rgfacl_experiment::ExperimentError::Interrupted { .. })) => {
            return Err(Stopped(format!(
                "interrupted: nothing was written to {}",
                args.out.display()
            ))
            .into())
        }
        rows => rows?,
    };
    pe_sim::output::write_csv_atomic(&args.out, rows.iter())?;
    if !quiet {
        eprintln!(
            "{} checkpoint rows: wrote {}",
            rows.len(),
            args.out.display()
        );
    }
    Ok(())
}
