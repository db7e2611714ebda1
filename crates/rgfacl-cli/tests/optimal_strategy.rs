//! `optimal` as a strategy name: `rgfacl play` and `rgfacl eval` with an optimal side, a
//! training run against the optimal evader (`[evader] strategy = "optimal"`), and the errors of
//! an unknown name or level and of starts beyond the grid. Every test uses the `ci` grid (a 3 m
//! domain, solved in seconds) and starts within it, with its own cache folder.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;
use common::assert_bad_input;

use fuzzy_core::Algorithm;
use pe_sim::game::Side;
use pe_sim::paper::PaperGame;
use pe_value::OptimalError;
use rgfacl_experiment::policy::Policy;
use rgfacl_experiment::run_config::RunConfig;
use rgfacl_experiment::trial::{train_trial, TrainSpec};

fn tmp(name: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("optimal-strategy-{name}"))
}

/// One cache for every test of this file (each grid is solved once; writes are atomic).
fn cache() -> PathBuf {
    tmp("grids")
}

/// Runs the binary with the grids cached in [`cache`] (`--cache` and `$RGFACL_CACHE_DIR`).
fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rgfacl"))
        .args(args)
        .env("RGFACL_CACHE_DIR", cache())
        .output()
        .expect("the rgfacl binary runs")
}

#[track_caller]
fn ok(args: &[&str]) -> Output {
    let out = run(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn play_path(evader: &str, file: &str) -> (serde_json::Value, String) {
    let path = tmp(file);
    let c = cache().display().to_string();
    let p = path.display().to_string();
    let out = ok(&[
        "play",
        "--evader",
        evader,
        "--optimal-level",
        "ci",
        "--cache",
        &c,
        "--evader-start=1.5,1",
        "--steps",
        "200",
        "--json",
        "--quiet",
        "--path",
        &p,
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    (v, std::fs::read_to_string(&path).unwrap())
}

#[test]
fn play_with_the_optimal_evader_is_deterministic_and_not_the_simple_evader() {
    let (v, path) = play_path("optimal", "opt-1.csv");
    assert_eq!(v["evader"], "optimal");
    assert_eq!(v["pursuer"], "classical");
    let (_, again) = play_path("optimal", "opt-2.csv");
    assert_eq!(path, again, "same inputs, same bytes");
    let (s, simple) = play_path("simple", "simple.csv");
    assert_eq!(s["evader"], "simple");
    assert_ne!(path, simple, "the optimal evader must steer differently");
    // The optimal evader does not steer along the line of sight at the start: its first move
    // differs from the simple evader's.
    let second_row = |text: &str| text.lines().nth(2).unwrap().to_string();
    assert_ne!(second_row(&path), second_row(&simple));
}

#[test]
fn play_with_the_optimal_pursuer_captures_the_simple_evader() {
    let c = cache().display().to_string();
    let out = ok(&[
        "play",
        "--pursuer",
        "optimal",
        "--optimal-level",
        "ci",
        "--cache",
        &c,
        "--evader-start=-1,1.5",
        "--json",
        "--quiet",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["pursuer"], "optimal");
    assert_eq!(v["captured"], true, "{v}");
}

const OPTIMAL_RUN: &str = r#"
[starts]
min_distance = 1.0
max_distance = 2.5

[evader]
strategy = "optimal"
optimal_level = "ci"
"#;

const SIMPLE_RUN: &str = r#"
[starts]
min_distance = 1.0
max_distance = 2.5

[evader]
strategy = "simple"
"#;

fn write_config(name: &str, text: &str) -> String {
    let p = tmp(name);
    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

/// Trains on tiny settings into `dir`; returns the bytes of every file the run wrote.
fn train_into(config: &str, dir: &str) -> Vec<(String, Vec<u8>)> {
    let out = tmp(dir);
    let o = out.display().to_string();
    ok(&[
        "train",
        "--config",
        config,
        "--episodes",
        "3",
        "--steps",
        "80",
        "--trials",
        "2",
        "--eval-start=1.5,1",
        "--eval-start=-1,2",
        "--out",
        &o,
        "--force",
        "--quiet",
    ]);
    let mut files = Vec::new();
    for f in ["result.json", "trials.csv", "curves.csv", "config.toml"] {
        files.push((f.to_string(), std::fs::read(out.join(f)).unwrap()));
    }
    let mut cs: Vec<_> = std::fs::read_dir(out.join("controllers"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    cs.sort();
    for c in cs {
        files.push((c.display().to_string(), std::fs::read(&c).unwrap()));
    }
    files
}

#[test]
fn training_against_the_optimal_evader_is_deterministic() {
    let opt = write_config("optimal-run.toml", OPTIMAL_RUN);
    let a = train_into(&opt, "train-a");
    let b = train_into(&opt, "train-b");
    assert_eq!(a.len(), b.len());
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        if name.ends_with(".json") && name.contains("controllers") || !name.contains('/') {
            assert_eq!(x, y, "{name} differs between two identical runs");
        }
    }
    let result: serde_json::Value = serde_json::from_slice(&a[0].1).unwrap();
    assert_eq!(result["evader"], "optimal", "{result}");
    let toml = String::from_utf8(a[3].1.clone()).unwrap();
    assert!(toml.contains("strategy = \"optimal\""), "{toml}");
    // Against the simple evader the same seeds learn something else.
    let simple = write_config("simple-run.toml", SIMPLE_RUN);
    let s = train_into(&simple, "train-simple");
    assert_ne!(a[2].1, s[2].1, "curves.csv must depend on the evader");

    // The trained controller plays the optimal evader through `eval`.
    let controller = tmp("train-a")
        .join("controllers")
        .join("rgfacl_trial00.json");
    let c = controller.display().to_string();
    let out = ok(&[
        "eval",
        "--controller",
        &c,
        "--evader",
        "optimal",
        "--optimal-level",
        "ci",
        "--evader-start=1.5,1",
        "--steps",
        "100",
        "--json",
        "--quiet",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (&v["pursuer"], &v["evader"]),
        (&"fis".into(), &"optimal".into())
    );
    let line = assert_bad_input(&[
        "eval",
        "--controller",
        &c,
        "--evader",
        "optimal",
        "--optimal-level",
        "ci",
        "--evader-start=4,0",
    ]);
    assert!(line.contains("covers distances up to 3 m"), "{line}");
}

#[test]
fn bad_optimal_input_is_one_error_line() {
    let c = cache().display().to_string();
    let line = assert_bad_input(&["play", "--evader", "optimum"]);
    assert!(line.contains("optimal"), "{line}");
    let line = assert_bad_input(&["play", "--evader", "optimal", "--optimal-level", "3"]);
    assert!(line.contains("--optimal-level"), "{line}");
    let line = assert_bad_input(&[
        "play",
        "--evader",
        "optimal",
        "--optimal-level",
        "ci",
        "--cache",
        &c,
        "--evader-start=-9,7",
    ]);
    assert!(
        line.contains("covers distances up to 3 m") && line.contains("11.402 m apart"),
        "{line}"
    );
    let line = assert_bad_input(&[
        "play",
        "--pursuer",
        "optimal",
        "--optimal-level",
        "ci",
        "--evader-start=0,3.5",
    ]);
    assert!(line.contains("optimal pursuer"), "{line}");

    // Training: starts beyond the grid, a bad level in the file, game 3, reproduce, sweeps.
    let far = write_config(
        "far-run.toml",
        "[evader]\nstrategy = \"optimal\"\noptimal_level = \"ci\"\n",
    );
    let line = assert_bad_input(&["train", "--config", &far, "--eval-start=1,1", "--quiet"]);
    assert!(line.contains("starts.max_distance = 15"), "{line}");
    let line = assert_bad_input(&["train", "--config", &far, "--quiet"]);
    assert!(line.contains("the evaluation start (-9, 7)"), "{line}");
    let bad_level = write_config(
        "bad-level.toml",
        "[evader]\nstrategy = \"optimal\"\noptimal_level = \"fine\"\n",
    );
    let line = assert_bad_input(&["train", "--config", &bad_level, "--quiet"]);
    assert!(line.contains("optimal_level = \"fine\""), "{line}");
    let bad_name = write_config("bad-name.toml", "[evader]\nstrategy = \"best\"\n");
    let line = assert_bad_input(&["train", "--config", &bad_name, "--quiet"]);
    assert!(line.contains("unknown strategy \"best\""), "{line}");
    let opt = write_config("optimal-run-errors.toml", OPTIMAL_RUN);
    let line = assert_bad_input(&["train", "--config", &opt, "--game", "3", "--quiet"]);
    assert!(line.contains("game 3's evader learns"), "{line}");
    let line = assert_bad_input(&["reproduce", "--table", "3", "--config", &opt, "--quiet"]);
    assert!(
        line.contains("reproduce plays the paper's evaders"),
        "{line}"
    );
}

#[test]
fn the_library_names_and_checks_the_optimal_evader() {
    let dir = cache();
    let mut cfg = RunConfig::from_toml_str(OPTIMAL_RUN, None).unwrap();
    let spec = |cfg: RunConfig| {
        TrainSpec::new_with_cache(
            Algorithm::Rgfacl,
            PaperGame::Two,
            2,
            60,
            cfg,
            Some(&dir),
            &mut |_, _| true,
        )
    };
    let s = spec(cfg.clone()).unwrap();
    assert!(matches!(s.evader_policy(), Policy::Optimal(_)));
    let r = train_trial(&s, 1, 0, &|| {}).unwrap();
    assert_eq!(r.curve.len(), 2);
    cfg.starts.max_distance = 3.5;
    let e = spec(cfg).unwrap_err();
    assert!(e.to_string().contains("starts.max_distance = 3.5"), "{e}");
    // A level that is not one is refused where it is parsed.
    let e = "9".parse::<pe_value::GridLevel>().unwrap_err();
    assert!(matches!(OptimalError::from(e), OptimalError::Level(_)));
    let e = Policy::from_name(
        "simple".parse().unwrap(),
        Side::Pursuer,
        &Default::default(),
        pe_value::GridLevel::Ci,
        Some(&dir),
        &mut |_, _| true,
    )
    .unwrap_err();
    assert!(e.to_string().contains("cannot steer the pursuer"), "{e}");
}

/// Regression: a grid used as solved kept f64 values while its file keeps f32, so a run that
/// solved the grid played other games than every later run that read it (found by the
/// determinism test above). The solved grid is now the grid as read back.
#[test]
fn a_solved_grid_is_the_grid_read_back() {
    use pe_value::store::load_or_solve;
    use pe_value::{Opponent, SolveSpec};
    let dir = tmp(&format!("fresh-grids-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let cfg = pe_sim::config::CheckedGameConfig::default();
    let spec = SolveSpec::ci();
    let (solved, now) =
        load_or_solve(Some(&dir), &cfg, &spec, Opponent::Optimal, &mut |_, _| true).unwrap();
    let (read, again) =
        load_or_solve(Some(&dir), &cfg, &spec, Opponent::Optimal, &mut |_, _| true).unwrap();
    assert!(now && !again);
    assert_eq!(solved.values, read.values);
    let _ = std::fs::remove_dir_all(&dir);
}
