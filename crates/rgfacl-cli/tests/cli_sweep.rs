//! `rgfacl sweep`: a 2 x 2 grid through the binary, thread-count independence, resume after
//! SIGKILL with the same bytes, and bad grids rejected before anything runs.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{assert_bad_input, rgfacl_env};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pe-sim-cli-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const GRID_2X2: &str = r#"[sweep]
game = 1
algorithms = ["rgfacl", "qlfis"]
episodes = 3
steps = 200
trials = 2
validation_starts = 3

[grid]
"learner.gamma" = [0.8, 0.9]
"game.capture_test" = ["after_step", "sequential"]
"#;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn sweep(grid: &Path, out: &Path, extra: &[&str], threads: Option<&str>) {
    let mut args = vec![
        "sweep",
        "--grid",
        grid.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ];
    args.extend_from_slice(extra);
    let o = rgfacl_env(&args, threads);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

const FILES: [&str; 4] = ["grid.toml", "rows.json", "rows.csv", "games.csv"];

#[test]
fn two_by_two_grid_rows_and_thread_count_independence() {
    let dir = scratch("2x2");
    let grid = write(&dir, "grid.toml", GRID_2X2);
    sweep(&grid, &dir.join("t1"), &[], Some("1"));
    sweep(&grid, &dir.join("t2"), &[], Some("2"));
    for f in FILES {
        assert_eq!(
            read(&dir.join("t1").join(f)),
            read(&dir.join("t2").join(f)),
            "{f} differs between 1 and 2 threads"
        );
    }
    let out = dir.join("t2");
    let csv = read(&out.join("rows.csv"));
    let lines: Vec<&str> = csv.lines().collect();
    // 4 points x (classical + 2 learners) x (evaluation, validation) rows, after the header.
    assert_eq!(lines.len(), 1 + 4 * 3 * 2, "{csv}");
    assert!(lines[0].starts_with("point,learner.gamma,game.capture_test,algorithm,starts,"));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&read(&out.join("rows.json"))).unwrap();
    assert_eq!(rows.len(), 24);
    // Point order: the last axis varies fastest.
    let at = |i: usize, k: &str| rows[i][k].clone();
    assert_eq!(at(0, "learner.gamma"), 0.8);
    assert_eq!(at(6, "game.capture_test"), "sequential");
    assert_eq!(at(12, "learner.gamma"), 0.9);
    for r in &rows {
        let (games, captures) = (
            r["games"].as_u64().unwrap(),
            r["captures"].as_u64().unwrap(),
        );
        let rate = r["capture_rate"].as_f64().unwrap();
        assert_eq!(rate, captures as f64 / games as f64);
        let (lo, hi) = (
            r["capture_rate_lo"].as_f64().unwrap(),
            r["capture_rate_hi"].as_f64().unwrap(),
        );
        assert!(lo <= rate && rate <= hi && 0.0 <= lo && hi <= 1.0, "{r}");
        let per: u64 = r["trial_captures"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .sum();
        assert_eq!(per, captures);
        let starts = if r["starts"] == "evaluation" { 4 } else { 3 };
        let trials = if r["algorithm"] == "classical" { 1 } else { 2 };
        assert_eq!(games, starts * trials, "{r}");
    }
    // games.csv: one line per evaluation game.
    let games = read(&out.join("games.csv"));
    let total: u64 = rows.iter().map(|r| r["games"].as_u64().unwrap()).sum();
    assert_eq!(games.lines().count() as u64, 1 + total);
    // The resolved grid reruns to the same bytes.
    sweep(&out.join("grid.toml"), &dir.join("again"), &[], None);
    for f in FILES {
        assert_eq!(read(&out.join(f)), read(&dir.join("again").join(f)), "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The trial files of `.partial/`, by name.
fn partial_units(out: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(out.join(".partial"))
        .map(|d| {
            d.filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".json") && !n.starts_with('.'))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn resume_after_sigkill_keeps_the_finished_trials_of_unfinished_points() {
    let dir = scratch("kill");
    // Four points of three trials, each trial long enough that the kill lands between two
    // trials of one point.
    let grid = write(
        &dir,
        "grid.toml",
        r#"[sweep]
game = 2
algorithms = ["rgfacl"]
episodes = 12
steps = 1500
trials = 3
validation_starts = 2

[grid]
"learner.gamma" = [0.8, 0.9]
"learner.sigma_n.value" = [0.3, 0.5]
"#,
    );
    let full = dir.join("full");
    sweep(&grid, &full, &[], None);
    assert!(!full.join(".partial").exists());

    let cut = dir.join("cut");
    // One thread: the trials run in order, so the first trial file is point 0's first trial.
    let mut child = Command::new(env!("CARGO_BIN_EXE_rgfacl"))
        .args(["sweep", "--grid", grid.to_str().unwrap(), "--out"])
        .arg(&cut)
        .arg("--quiet")
        .env("RAYON_NUM_THREADS", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while partial_units(&cut).is_empty() && t0.elapsed() < Duration::from_secs(300) {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    let kept = partial_units(&cut);
    let of_point = |p: usize| {
        kept.iter()
            .filter(|n| n.starts_with(&format!("point{p:04}__")))
            .count()
    };
    assert!(
        (0..4).any(|p| (1..3).contains(&of_point(p))),
        "the kill should land inside a point (between two of its three trials): {kept:?}"
    );
    assert!(!cut.join("rows.json").exists(), "killed before the rows");
    let manifest = read(&cut.join("manifest.json"));
    assert!(manifest.contains("\"running\""), "{manifest}");

    // Without --resume the folder is refused; with it, only the rest is trained.
    let o = rgfacl_env(
        &[
            "sweep",
            "--grid",
            grid.to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
            "--quiet",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    // --resume DIR alone reads the folder's grid.toml.
    let o = rgfacl_env(&["sweep", "--resume", cut.to_str().unwrap()], None);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let resumed = format!(
        "{} of 12 trials trained now, {} resumed",
        12 - kept.len(),
        kept.len()
    );
    assert!(err.contains(&resumed), "expected `{resumed}` in: {err}");
    for f in FILES {
        assert_eq!(
            read(&full.join(f)),
            read(&cut.join(f)),
            "{f} differs after resume"
        );
    }
    assert_eq!(
        read(&full.join("manifest.json")),
        read(&cut.join("manifest.json"))
    );
    assert!(!cut.join(".partial").exists());
    // A different grid (here: another seed) cannot resume into the folder, and a complete
    // folder has nothing to resume.
    let o = rgfacl_env(
        &[
            "sweep",
            "--grid",
            grid.to_str().unwrap(),
            "--resume",
            cut.to_str().unwrap(),
            "--seed",
            "2",
            "--quiet",
        ],
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("differs in seed, config"), "{err}");
    let o = rgfacl_env(&["sweep", "--resume", cut.to_str().unwrap()], None);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("already complete"));
    // --force clears a folder holding another sweep.
    let other = write(&dir, "other.toml", GRID_2X2);
    sweep(&other, &cut, &["--force"], None);
    assert!(read(&cut.join("grid.toml")).contains("qlfis"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_grids_are_one_line_errors_before_anything_runs() {
    let dir = scratch("bad");
    for (i, (text, needle)) in [
        (
            "[sweep]\ngame = 2\n[grid]\n\"learner.gama\" = [0.8]\n",
            "gama",
        ),
        (
            "[sweep]\ngame = 2\n[grid]\n\"learner.gamma\" = [0.8, -1.0]\n",
            "point 1",
        ),
        ("[sweep]\ngame = 2\nbase = \"nope.toml\"\n", "nope.toml"),
        ("[sweep]\ngame = 2\n[grid]\nx = [\n", "grid"),
        ("[grid]\n\"learner.gamma\" = [0.8]\n", "table"),
    ]
    .into_iter()
    .enumerate()
    {
        let grid = write(&dir, &format!("g{i}.toml"), text);
        let out = dir.join(format!("out{i}"));
        let msg = assert_bad_input(&[
            "sweep",
            "--grid",
            grid.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(msg.contains(needle), "{text:?}: {msg}");
        assert!(!out.exists(), "{text:?}: wrote {}", out.display());
    }
    let msg = assert_bad_input(&["sweep", "--grid", "/no/such/grid.toml", "--out", "x"]);
    assert!(msg.contains("/no/such/grid.toml"), "{msg}");
    // Where to write: --out DIR or --resume DIR, not both, not neither; --force needs --out.
    let msg = assert_bad_input(&["sweep", "--grid", "/no/such/grid.toml"]);
    assert!(msg.contains("--out") && msg.contains("--resume"), "{msg}");
    let msg = assert_bad_input(&["sweep", "--grid", "g.toml", "--out", "a", "--resume", "b"]);
    assert!(msg.contains("cannot be used with"), "{msg}");
    let msg = assert_bad_input(&["sweep", "--grid", "g.toml", "--resume", "b", "--force"]);
    assert!(msg.contains("--force"), "{msg}");
    let msg = assert_bad_input(&["sweep", "--resume", dir.join("nothing").to_str().unwrap()]);
    assert!(msg.contains("grid.toml"), "{msg}");
    let grid = write(&dir, "ok.toml", GRID_2X2);
    assert_bad_input(&[
        "sweep",
        "--grid",
        grid.to_str().unwrap(),
        "--out",
        dir.join("o").to_str().unwrap(),
        "--trials",
        "0",
    ]);
    std::fs::remove_dir_all(&dir).unwrap();
}
