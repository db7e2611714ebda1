//! `rgfacl value` and `rgfacl optimal {solve,table}`: the game's value and the yardstick
//! (`pe_value`). Grids are solved on first use and cached (docs/optimal.md).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use pe_sim::strategy::Strategy;
use pe_value::api::{check_domain, game_value, parse_pose, value_grids};
use pe_value::solve::{Opponent, SolveSpec};
use pe_value::store::{check_dir, default_dir, load_or_solve};
use pe_value::yardstick::{markdown, yardstick};
use pe_value::GridLevel;
use rgfacl_experiment::run_config::RunConfig;

/// Flags shared by the value commands.
#[derive(Debug, Args)]
pub struct GridArgs {
    /// Grid level: 0 coarse (about 2 x 10^5 nodes), 1 medium, 2 fine, or ci (a 3 m test grid)
    /// [default: 0].
    #[arg(long, value_name = "L", allow_hyphen_values = true)]
    pub(crate) level: Option<GridLevel>,
    /// A TOML run configuration; its `[game]` section is the game solved.
    #[arg(long, value_name = "FILE.toml")]
    pub(crate) config: Option<PathBuf>,
    /// Where grids are cached, used as given [default: $RGFACL_CACHE_DIR, $XDG_CACHE_HOME/rgfacl or
    /// ~/.cache/rgfacl, then optimal/].
    #[arg(long, value_name = "DIR")]
    pub(crate) cache: Option<PathBuf>,
    /// No progress on stderr.
    #[arg(long)]
    pub(crate) quiet: bool,
}

impl GridArgs {
    fn resolve(
        &self,
    ) -> Result<(
        pe_sim::config::CheckedGameConfig,
        GridLevel,
        SolveSpec,
        Option<PathBuf>,
    )> {
        let cfg = match &self.config {
            Some(p) => RunConfig::from_toml_file(p)?.game.checked()?,
            None => Default::default(),
        };
        let level = self.level.unwrap_or_default();
        let spec = level.spec();
        let dir = self.cache.clone().or_else(default_dir);
        if let Some(d) = &dir {
            // A bad --cache is found now, not after minutes of solving.
            check_dir(d)?;
        }
        Ok((cfg, level, spec, dir))
    }
}

/// `rgfacl value`.
#[derive(Debug, Args)]
pub struct ValueArgs {
    /// The pursuer's pose X,Y,THETA (m, m, rad), e.g. `--pursuer=0,0,0`.
    #[arg(long, value_name = "X,Y,TH", allow_hyphen_values = true)]
    pub(crate) pursuer: String,
    /// The evader's pose X,Y,THETA, e.g. `--evader=-9,7,0`.
    #[arg(long, value_name = "X,Y,TH", allow_hyphen_values = true)]
    pub(crate) evader: String,
    /// Print one JSON object.
    #[arg(long)]
    pub(crate) json: bool,
    #[command(flatten)]
    pub(crate) grid: GridArgs,
}

/// `rgfacl optimal`.
#[derive(Debug, Args)]
pub struct OptimalArgs {
    #[command(subcommand)]
    command: OptimalCommand,
}

#[derive(Debug, Subcommand)]
enum OptimalCommand {
    /// Solve and cache the grids of a level: the value (upper and lower) and the best responses
    /// to the simple and intelligent evaders; prints each one's wall time.
    Solve(GridArgs),
    /// The yardstick at every start of Tables 2-4 (solving the grids if needed).
    Table {
        /// Print JSON rows instead of a markdown table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        grid: GridArgs,
    },
}

/// A spinner-with-text progress indication on stderr, hidden when quiet or not a terminal.
fn reporter(quiet: bool) -> impl FnMut(&str, usize, f64) -> bool {
    let bar = if quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        b.set_style(
            ProgressStyle::with_template("{elapsed_precise} {spinner} {msg}")
                .unwrap_or_else(|_| ProgressStyle::default_spinner()),
        );
        b
    };
    let mut last = String::new();
    move |what: &str, sweep: usize, residual: f64| {
        if what != last {
            last = what.to_string();
        }
        bar.set_message(format!(
            "solving {what}: sweep {sweep}, largest change {residual:.2e} s (stops below 1e-6)"
        ));
        bar.tick();
        // Ctrl-C / SIGTERM stop the solve at its next poll (nothing is cached).
        !crate::common::CANCEL.load(std::sync::atomic::Ordering::Relaxed)
    }
}

/// The progress of a grid solved on first use by `play`, `eval` or `train` (an `optimal`
/// strategy): one note on stderr when solving starts (even when stderr is not a terminal, so a
/// log says why the run waits), then the spinner of [`reporter`]. Nothing with `quiet`.
pub fn first_use_progress(quiet: bool, what: &str, level: &str) -> impl FnMut(usize, f64) -> bool {
    let mut inner = reporter(quiet);
    let mut noted = false;
    let what = what.to_string();
    let level = level.to_string();
    move |sweep, residual| {
        if !noted && !quiet {
            noted = true;
            eprintln!(
                "note: solving the {what}'s grid (optimal_level {level}) on first use: seconds at \
                 ci, about 2-3 minutes at level 0; it is cached for later runs"
            );
        }
        inner(&what, sweep, residual)
    }
}

pub fn run_value_cmd(args: ValueArgs) -> Result<()> {
    let p = parse_pose("--pursuer", &args.pursuer)?;
    let e = parse_pose("--evader", &args.evader)?;
    let (cfg, level, spec, dir) = args.grid.resolve()?;
    check_domain(&spec, &p, &e)?;
    let grids = value_grids(&cfg, &spec, dir.as_deref(), &mut reporter(args.grid.quiet))?;
    let report = game_value(&grids, level, &p, &e)?;
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        let f = |v: Option<f64>| v.map_or("escapes".to_string(), |v| format!("{v:.3} s"));
        println!(
            "value {} (lower {}), distance {:.3} m, straight-chase bound {:.3} s, level {}",
            f(report.value),
            f(report.lower),
            report.distance,
            report.straight_chase_bound,
            report.level
        );
    }
    Ok(())
}

pub fn run_optimal_cmd(args: OptimalArgs) -> Result<()> {
    match args.command {
        OptimalCommand::Solve(grid) => {
            let (cfg, _, spec, dir) = grid.resolve()?;
            let lower = spec.lower();
            let mut progress = reporter(grid.quiet);
            for (name, spec, opponent) in [
                ("upper value", spec, Opponent::Optimal),
                ("lower value", lower, Opponent::Optimal),
                (
                    "best response to simple",
                    spec,
                    Opponent::Law(Strategy::SimpleEvader),
                ),
                (
                    "best response to intelligent",
                    spec,
                    Opponent::Law(Strategy::IntelligentEvader),
                ),
            ] {
                let t = Instant::now();
                let (g, solved) =
                    load_or_solve(dir.as_deref(), &cfg, &spec, opponent, &mut |k, r| {
                        progress(name, k, r)
                    })?;
                println!(
                    "{name}: {} nodes, {} sweeps, residual {:.1e} s, {} in {:.1} s",
                    g.stats.nodes,
                    g.stats.sweeps,
                    g.stats.residual,
                    if solved {
                        "solved"
                    } else {
                        "read from the cache"
                    },
                    t.elapsed().as_secs_f64()
                );
            }
            Ok(())
        }
        OptimalCommand::Table { json, grid } => {
            let (cfg, level, spec, dir) = grid.resolve()?;
            // Every start of the table within the grid's domain, before any solving.
            pe_value::yardstick::check_starts(&cfg, &spec, level.name())?;
            let rows = yardstick(&cfg, &spec, dir.as_deref(), &mut reporter(grid.quiet))?;
            if json {
                println!("{}", serde_json::to_string(&rows)?);
            } else {
                print!("{}", markdown(&rows));
            }
            Ok(())
        }
    }
}
