//! Issue #27 on the command line: what can be checked is refused before any grid is solved
//! (a bad `--cache`, `optimal table` on a grid too small for its starts, game 3 with a
//! configured evader in `play` and `eval`), and `rgfacl optimal` alone prints its short help.

use std::path::{Path, PathBuf};

mod common;
use common::{assert_bad_input, rgfacl};

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-trust-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn grids_in(d: &Path) -> usize {
    std::fs::read_dir(d).map_or(0, |r| {
        r.filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "grid"))
        })
        .count()
    })
}

#[test]
fn a_bad_cache_is_refused_before_solving() {
    let d = tmp("cache");
    let file = d.join("a-file");
    std::fs::write(&file, "user data").unwrap();
    let below = file.join("x");
    for (cache, what) in [
        (file.display().to_string(), "is not a folder"),
        (
            below.display().to_string(),
            "cannot create the cache folder",
        ),
        ("/dev/null/x".to_string(), "cannot create the cache folder"),
    ] {
        for cmd in [
            vec!["value", "--pursuer=0,0,0", "--evader=2,0,0"],
            vec!["optimal", "solve"],
        ] {
            // Level ci: were the check missed, the test would solve (seconds), not hang.
            let mut args = cmd.clone();
            args.extend(["--level", "ci", "--quiet", "--cache", &cache]);
            let line = assert_bad_input(&args);
            assert!(line.contains(what), "{args:?}: {line}");
        }
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "user data");
}

#[test]
fn optimal_table_refuses_starts_beyond_the_grid_before_solving() {
    let d = tmp("table");
    let c = d.display().to_string();
    let line = assert_bad_input(&[
        "optimal", "table", "--level", "ci", "--quiet", "--cache", &c,
    ]);
    assert!(
        line.contains("14.142 m") && line.contains("level ci"),
        "{line}"
    );
    assert_eq!(grids_in(&d), 0, "solved before refusing");
}

#[test]
fn game_3_with_a_configured_evader_is_refused_in_play_and_eval() {
    let d = tmp("game3");
    let cfg = d.join("optimal.toml");
    std::fs::write(
        &cfg,
        "[evader]\nstrategy = \"optimal\"\noptimal_level = \"ci\"\n",
    )
    .unwrap();
    let cfg = cfg.display().to_string();
    let c = d.display().to_string();
    let line = assert_bad_input(&[
        "play", "--game", "3", "--config", &cfg, "--cache", &c, "--quiet",
    ]);
    assert!(line.contains("applies to games 1 and 2"), "{line}");
    assert_eq!(grids_in(&d), 0);
    // eval: the check comes before the controller is read (a missing one is not noticed).
    let line = assert_bad_input(&[
        "eval",
        "--controller",
        "no-such-controller.json",
        "--game",
        "3",
        "--config",
        &cfg,
        "--quiet",
    ]);
    assert!(line.contains("applies to games 1 and 2"), "{line}");
}

#[test]
fn optimal_alone_prints_its_short_help() {
    let out = rgfacl(&["optimal"]);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("Usage: rgfacl optimal <COMMAND>"),
        "{stderr}"
    );
    assert!(
        stderr.lines().any(|l| l.trim_start().starts_with("solve")),
        "{stderr}"
    );
    assert!(stderr.lines().all(|l| l.len() < 200), "{stderr}");
}

#[test]
fn sigint_and_sigterm_stop_a_grid_solve_and_cache_nothing() {
    // dt = 0.01 s: the `ci` grids take ten times the sweeps, so the solve is still running
    // when the signal comes (the handler is installed before any work).
    let d = tmp("signal");
    let cfg = d.join("fine.toml");
    std::fs::write(&cfg, "[game]\ndt = 0.01\n").unwrap();
    for signal in ["-INT", "-TERM"] {
        let cache = d.join(format!("cache{signal}"));
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_rgfacl"))
            .args([
                "value",
                "--pursuer=0,0,0",
                "--evader=2,0,0",
                "--level",
                "ci",
            ])
            .arg("--config")
            .arg(&cfg)
            .arg("--cache")
            .arg(&cache)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Signal once the handlers are installed (not after a guessed delay): a signal before
        // the solve's first poll is seen there, one during the solve at its next.
        let have_proc = std::path::Path::new("/proc/self/status").is_file();
        while have_proc
            && !(common::catches_signal(child.id(), 2) && common::catches_signal(child.id(), 15))
        {
            assert!(
                child.try_wait().unwrap().is_none(),
                "{signal}: ended before the signal"
            );
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        if !have_proc {
            std::thread::sleep(std::time::Duration::from_secs(1));
        }
        let pid = child.id().to_string();
        assert!(std::process::Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success());
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(130), "{signal}: {stderr}");
        assert!(
            stderr.starts_with("interrupted") && stderr.contains("nothing was written"),
            "{signal}: {stderr}"
        );
        assert!(out.stdout.is_empty());
        let left: Vec<_> = std::fs::read_dir(&cache)
            .map(|r| r.filter_map(Result::ok).map(|e| e.file_name()).collect())
            .unwrap_or_default();
        assert!(left.is_empty(), "{signal}: left {left:?}");
    }
}
