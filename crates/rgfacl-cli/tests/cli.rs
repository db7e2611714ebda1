//! The `rgfacl` binary: good runs print what was asked; every bad input is one `error:` line on
//! stderr, exit code 2, nothing on stdout, no panic.

use std::fs;
use std::path::{Path, PathBuf};

mod common;
use common::{assert_bad_input, rgfacl};

/// A fresh scratch directory under cargo's per-target temporary directory.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn write_config(name: &str, text: &str) -> PathBuf {
    let path = scratch(&format!("cfg-{name}")).join("game.toml");
    fs::write(&path, text).unwrap();
    path
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = rgfacl(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        text.lines().count(),
        1,
        "one JSON object on one line: {text}"
    );
    serde_json::from_str(&text).unwrap()
}

#[test]
fn play_game1_json_has_the_table2_capture() {
    let v = json(&[
        "play",
        "--game",
        "1",
        "--pursuer",
        "classical",
        "--evader-start=-5,9",
        "--json",
    ]);
    assert_eq!(v["captured"], true);
    assert!((v["capture_time"].as_f64().unwrap() - 10.70).abs() < 1e-9);
    // (steps + 1) x T under the default model: 213 samples, 10.70 s.
    assert_eq!(v["steps"], 213);
    assert!(v["min_distance"].as_f64().unwrap() < 0.1);
    assert_eq!(v["evader"], "simple");
    assert_eq!(v["max_steps"], 600);
}

#[test]
fn play_game2_defaults_to_the_intelligent_evader_and_3000_steps() {
    // The start may also be given as a separate word even though it begins with '-'.
    let v = json(&["play", "--game", "2", "--evader-start", "-9,7", "--json"]);
    assert_eq!(v["evader"], "intelligent");
    assert_eq!(v["captured"], false);
    assert!(v["capture_time"].is_null());
    assert_eq!(v["steps"], 3000);
}

#[test]
fn play_prints_one_sentence_without_json() {
    let out = rgfacl(&["play", "--game", "1", "--evader-start=7,4"]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(text.contains("captured at t = 8.05 s"), "{text}");
}

#[test]
fn steps_and_config_are_honoured() {
    let v = json(&[
        "play",
        "--game",
        "1",
        "--evader-start=-5,9",
        "--steps",
        "10",
        "--json",
    ]);
    assert_eq!(
        (v["captured"].as_bool(), v["steps"].as_u64()),
        (Some(false), Some(10))
    );
    // A slower evader is caught sooner.
    let cfg = write_config("slow", "[game.evader]\nspeed = 0.5\n");
    let v = json(&[
        "play",
        "--evader-start=-5,9",
        "--json",
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert!(v["capture_time"].as_f64().unwrap() < 10.0, "{v}");
}

#[test]
fn path_csv_has_the_columns_and_every_step_and_no_leftovers() {
    let dir = scratch("path");
    let path = dir.join("game.csv");
    fs::write(&path, "old contents\n").unwrap();
    let v = json(&[
        "play",
        "--game",
        "3",
        "--evader-start=-10,-10",
        "--json",
        "--path",
        path.to_str().unwrap(),
    ]);
    let text = fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x_p,y_p,theta_p,x_e,y_e,theta_e,d"));
    assert_eq!(lines.count() as u64, v["steps"].as_u64().unwrap() + 1);
    let names: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["game.csv"], "temporary file left behind");
}

#[test]
fn writing_the_path_changes_no_result() {
    // Under every capture-time convention, `--path` only adds the file.
    for convention in ["steps", "steps_plus_one"] {
        let cfg = write_config(
            &format!("ct-{convention}"),
            &format!("[game]\ncapture_time = \"{convention}\"\n"),
        );
        let path = scratch(&format!("path-{convention}")).join("game.csv");
        let args = [
            "play",
            "--game",
            "1",
            "--json",
            "--config",
            cfg.to_str().unwrap(),
        ];
        let plain = json(&args);
        let with_path = json(&[&args[..], &["--path", path.to_str().unwrap()]].concat());
        assert_eq!(plain, with_path, "{convention}");
        assert!(plain["captured"].as_bool().unwrap());
    }
}

#[test]
fn failed_run_leaves_an_existing_path_file_alone() {
    let dir = scratch("keep");
    let path = dir.join("game.csv");
    fs::write(&path, "precious\n").unwrap();
    assert_bad_input(&[
        "play",
        "--pursuer",
        "simple",
        "--path",
        path.to_str().unwrap(),
    ]);
    // The target is a directory: the rename fails, the directory and its contents survive.
    let target = dir.join("a-directory");
    fs::create_dir(&target).unwrap();
    fs::write(target.join("inside"), "x").unwrap();
    let msg = assert_bad_input(&[
        "play",
        "--evader-start=7,4",
        "--path",
        target.to_str().unwrap(),
    ]);
    assert!(msg.contains("a-directory"), "{msg}");
    assert!(target.join("inside").is_file());
    assert_eq!(fs::read_to_string(&path).unwrap(), "precious\n");
    let mut names: Vec<_> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["a-directory", "game.csv"],
        "temporary file left behind"
    );
}

#[test]
fn bad_evader_start_is_exit_2() {
    for bad in [
        "--evader-start=abc",
        "--evader-start=5",
        "--evader-start=1,2,3",
        "--evader-start=nan,1",
        "--evader-start=1,inf",
        "--evader-start=",
        "--evader-start=5;9",
    ] {
        let msg = assert_bad_input(&["play", bad]);
        assert!(msg.contains("--evader-start"), "{msg}");
    }
    assert_bad_input(&["play", "--evader-start"]);
}

#[test]
fn unknown_or_misplaced_strategy_is_exit_2() {
    let msg = assert_bad_input(&["play", "--pursuer", "sneaky"]);
    assert!(msg.contains("possible values"), "{msg}");
    assert_bad_input(&["play", "--evader", "dumb"]);
    let msg = assert_bad_input(&["play", "--pursuer", "intelligent"]);
    assert!(msg.contains("cannot steer the pursuer"), "{msg}");
}

#[test]
fn non_positive_sampling_time_or_speed_is_exit_2() {
    for (name, text, field) in [
        ("dt0", "[game]\ndt = 0.0\n", "`dt`"),
        ("dtneg", "[game]\ndt = -0.05\n", "`dt`"),
        ("vp", "[game.pursuer]\nspeed = 0\n", "`pursuer.speed`"),
        ("ve", "[game.evader]\nspeed = -1.0\n", "`evader.speed`"),
        (
            "steer",
            "[game.evader]\nmax_steer = 0.0\n",
            "`evader.max_steer`",
        ),
        (
            "radius",
            "[game]\ncapture_radius = -0.1\n",
            "`capture_radius`",
        ),
    ] {
        let cfg = write_config(name, text);
        let msg = assert_bad_input(&["play", "--config", cfg.to_str().unwrap()]);
        assert!(msg.contains(field), "{text:?}: {msg}");
    }
}

#[test]
fn unknown_toml_key_is_exit_2() {
    let cfg = write_config("unknown", "[game]\ndt = 0.05\ncapture = 0.1\n");
    let msg = assert_bad_input(&["play", "--config", cfg.to_str().unwrap()]);
    assert!(
        msg.contains("unknown field `capture`") && msg.contains("game.toml:3:1"),
        "{msg}"
    );
    // The flat layout of the game section alone is not a run configuration.
    let cfg = write_config("flat", "dt = 0.05\n");
    let msg = assert_bad_input(&["play", "--config", cfg.to_str().unwrap()]);
    assert!(msg.contains("unknown field `dt`"), "{msg}");
    let cfg = write_config("unknown-robot", "[game.evader]\nvelocity = 1.0\n");
    let msg = assert_bad_input(&["play", "--config", cfg.to_str().unwrap()]);
    assert!(msg.contains("unknown field `velocity`"), "{msg}");
    let cfg = write_config("syntax", "dt = = 1\n");
    assert_bad_input(&["play", "--config", cfg.to_str().unwrap()]);
    assert_bad_input(&["play", "--config", "/no/such/config.toml"]);
}

#[test]
fn other_bad_arguments_are_exit_2() {
    // No subcommand: the short help on stderr (not squashed into one line), exit 2.
    let out = common::rgfacl(&[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        out.stdout.is_empty() && stderr.contains("Usage: rgfacl <COMMAND>"),
        "{stderr}"
    );
    assert_bad_input(&["train", "--bogus"]);
    assert_bad_input(&["train", "--game", "4"]);
    assert_bad_input(&["play", "--game", "4"]);
    assert_bad_input(&["play", "--game", "x"]);
    assert_bad_input(&["play", "--steps", "0"]);
    assert_bad_input(&["play", "--steps", "-3"]);
    assert_bad_input(&["play", "--bogus"]);
    assert_bad_input(&["play", "--path", "/no/such/dir/game.csv"]);
}

#[test]
fn help_and_version_succeed() {
    for args in [&["--help"][..], &["play", "--help"], &["--version"]] {
        let out = rgfacl(args);
        assert_eq!(out.status.code(), Some(0), "{args:?}");
        assert!(!out.stdout.is_empty());
    }
}

#[test]
fn baird_prints_both_updates_and_rejects_bad_settings() {
    let v = json(&["baird", "--sweeps", "50", "--json"]);
    let norm = |g: &str| -> Vec<f64> {
        v[g]["weight_norm"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (direct, residual) = (norm("direct"), norm("residual"));
    assert_eq!((direct.len(), residual.len()), (51, 51));
    assert!(direct[50] > direct[0] && residual[50] < residual[0], "{v}");
    let out = rgfacl(&["baird", "--sweeps", "2"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("direct |w|"));
    for bad in [["--alpha", "-1"], ["--alpha", "nan"], ["--sweeps", "0"]] {
        let mut args = vec!["baird"];
        args.extend(bad);
        let msg = assert_bad_input(&args);
        assert!(
            msg.contains(bad[0].trim_start_matches("--")),
            "{bad:?}: {msg}"
        );
    }
}
