//! `rgfacl value --game homicidal-chauffeur|guarding-territory`: the values of the suite's other
//! games (`pe_value::suite_api`); `--game two-cars` (the default) is `rgfacl value` as before
//! (`optimal.rs`).
//!
//! ```text
//! rgfacl value --game homicidal-chauffeur --pursuer=0,0,0 --evader=-1,0.5 [--level ci]
//!     [--set evader_speed=0.4 --set capture_radius=0.5] [--config chauffeur.toml] [--json]
//! rgfacl value --game guarding-territory --pursuer=DX,DY --evader=IX,IY   # defender, invader
//!     [--set defender_speed=1.5 --set territory=1,2] [--json]
//! ```
//!
//! `--config` is a TOML file of the game's keys (the same keys as `--set`, which is applied over
//! it). For guarding a territory `--pursuer` is the defender's position and `--evader` the
//! invader's.

use anyhow::{anyhow, bail, Result};
use clap::Args;
use pe_value::GridLevel;

use pe_value::suite_api::{SuiteGame, SuiteValueRequest};

use crate::value::{run_value_cmd as run_two_cars, ValueArgs};

/// `rgfacl value`, with the game to value.
#[derive(Debug, Args)]
pub struct ValueCmd {
    /// The game: two-cars (the paper's, default), homicidal-chauffeur or guarding-territory.
    #[arg(long, value_name = "GAME", default_value = "two-cars")]
    game: String,
    /// A parameter of the homicidal chauffeur or guarding a territory, KEY=VALUE (repeatable),
    /// e.g. `--set evader_speed=0.4`, `--set territory=1,2`.
    #[arg(long = "set", value_name = "KEY=VALUE", allow_hyphen_values = true)]
    set: Vec<String>,
    #[command(flatten)]
    inner: ValueArgs,
}

/// Runs `rgfacl value`.
pub fn run_value_cmd(args: ValueCmd) -> Result<()> {
    let game: SuiteGame = args.game.parse()?;
    if game == SuiteGame::TwoCars {
        if !args.set.is_empty() {
            bail!("--set applies to the homicidal chauffeur and guarding a territory; the game of two cars takes --config");
        }
        return run_two_cars(args.inner);
    }
    let inner = &args.inner;
    if inner.grid.cache.is_some() {
        bail!(
            "--cache applies to the game of two cars only (the {} is solved in memory)",
            args.game
        );
    }
    let map = params(inner.grid.config.as_deref(), &args.set)?;
    let level = inner.grid.level;
    if game == SuiteGame::HomicidalChauffeur && !inner.grid.quiet && level != Some(GridLevel::Ci) {
        eprintln!(
            "rgfacl: solving the homicidal chauffeur's value (about 10 s in a release build)"
        );
    }
    let report = SuiteValueRequest {
        game,
        pursuer: &numbers("--pursuer", &inner.pursuer)?,
        evader: &numbers("--evader", &inner.evader)?,
        level,
        config: &map,
        names: ["--pursuer", "--evader"],
    }
    .value()?;
    if inner.json {
        println!("{}", serde_json::to_string(&report)?);
    } else if report.escapes {
        println!("value: inf (the evader escapes)");
    } else if report.error_bound > 0.0 {
        println!(
            "value: {:.4} {} (+- {:.3} {})",
            report.value, report.unit, report.error_bound, report.unit
        );
    } else {
        println!("value: {:.6} {}", report.value, report.unit);
    }
    Ok(())
}

/// Comma-separated numbers (their count and finiteness are the request's to check).
fn numbers(what: &str, s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|t| t.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| anyhow!("{what} must be comma-separated numbers, found `{s}`"))
}

/// The game's parameters from a TOML file and `--set` pairs, as a JSON map.
fn params(
    file: Option<&std::path::Path>,
    set: &[String],
) -> Result<serde_json::Map<String, serde_json::Value>> {
    let mut map = serde_json::Map::new();
    if let Some(path) = file {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow!("cannot read config file `{}`: {e}", path.display()))?;
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let (k, v) = line
                .split_once('=')
                .ok_or_else(|| anyhow!("{}:{}: expected KEY = VALUE", path.display(), n + 1))?;
            let v = v.trim().trim_start_matches('[').trim_end_matches(']');
            map.insert(k.trim().to_string(), value_of(k.trim(), v)?);
        }
    }
    for pair in set {
        let (k, v) = pair
            .split_once('=')
            .ok_or_else(|| anyhow!("--set takes KEY=VALUE, found `{pair}`"))?;
        map.insert(k.trim().to_string(), value_of(k.trim(), v.trim())?);
    }
    Ok(map)
}

fn value_of(key: &str, v: &str) -> Result<serde_json::Value> {
    let parts: Vec<&str> = v.split(',').map(str::trim).collect();
    let num = |t: &str| -> Result<serde_json::Value> {
        if let Ok(i) = t.parse::<u64>() {
            return Ok(serde_json::Value::from(i));
        }
        let x: f64 = t
            .parse()
            .map_err(|_| anyhow!("`{key}` must be a number, found `{t}`"))?;
        if !x.is_finite() {
            bail!("`{key}` must be a finite number, found {x}");
        }
        Ok(serde_json::Value::from(x))
    };
    if parts.len() == 1 {
        num(parts[0])
    } else {
        Ok(serde_json::Value::Array(
            parts.into_iter().map(num).collect::<Result<_>>()?,
        ))
    }
}

/// `rgfacl suite`.
#[derive(Debug, Args)]
pub struct SuiteArgs {
    /// Independent learners per game, role and algorithm [default: 100].
    #[arg(long, value_name = "N")]
    trials: Option<usize>,
    /// Training episodes per learner [default: 100].
    #[arg(long, value_name = "N")]
    episodes: Option<usize>,
    /// Fixed evaluation starts per game, the same for every learner [default: 10].
    #[arg(long, value_name = "N")]
    eval_starts: Option<usize>,
    /// Base seed [default: 2017].
    #[arg(long, value_name = "S")]
    seed: Option<u64>,
    /// The chauffeur's grid level: ci (seconds) or 0, the standard grid (about 10 s more)
    /// [default: ci].
    #[arg(long, value_name = "L")]
    level: Option<GridLevel>,
    /// Write the markdown table here too (it is always printed).
    #[arg(long, value_name = "FILE.md")]
    out: Option<std::path::PathBuf>,
    /// Write every per-trial score as JSON here.
    #[arg(long, value_name = "FILE.json")]
    json: Option<std::path::PathBuf>,
    /// No progress on stderr.
    #[arg(long)]
    quiet: bool,
}

/// Runs `rgfacl suite`: the learners on the homicidal chauffeur and guarding a territory,
/// scored as ratios to the value (docs/suite.md).
pub fn run_suite_cmd(args: SuiteArgs) -> Result<()> {
    use rgfacl_suite::{markdown, run_suite, SuiteSettings};
    // The defaults are the library's (SuiteSettings::default), the same Python gets.
    let d = SuiteSettings::default();
    let settings = SuiteSettings {
        trials: args.trials.unwrap_or(d.trials),
        episodes: args.episodes.unwrap_or(d.episodes),
        eval_starts: args.eval_starts.unwrap_or(d.eval_starts),
        seed: args.seed.unwrap_or(d.seed),
        chauffeur_level: args.level.unwrap_or(d.chauffeur_level),
    };
    let quiet = args.quiet;
    let cancelled = || crate::common::CANCEL.load(std::sync::atomic::Ordering::Relaxed);
    let table = match run_suite(
        &settings,
        |line| {
            if !quiet {
                eprintln!("rgfacl suite: {line}");
            }
        },
        &cancelled,
    ) {
        Err(e @ rgfacl_suite::SuiteRunError::Stopped) => {
            return Err(crate::common::Stopped(e.to_string()).into())
        }
        other => other?,
    };
    let md = markdown(&table);
    print!("{md}");
    if let Some(p) = &args.out {
        write_text(p, &md)?;
    }
    if let Some(p) = &args.json {
        let text = serde_json::to_string_pretty(&table)?;
        write_text(p, &text)?;
    }
    Ok(())
}

fn write_text(p: &std::path::Path, text: &str) -> Result<()> {
    use std::io::Write;
    pe_sim::output::write_atomic(p, |w| {
        w.write_all(text.as_bytes())
            .map_err(|source| pe_sim::output::OutputError::Io {
                path: p.to_path_buf(),
                source,
            })
    })
    .map_err(|e| anyhow!("{e}"))
}
