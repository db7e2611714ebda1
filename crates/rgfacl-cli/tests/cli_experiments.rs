//! `rgfacl train` and `rgfacl reproduce`: byte-identical output whatever the thread count, the
//! run folder (config.toml first, then the records), and bad input as one `error:` line with
//! exit code 2 and nothing written.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::{assert_bad_input, rgfacl, rgfacl_env};

use rgfacl_experiment::policy::evaluate;
use rgfacl_experiment::Checkpoint;

/// A fresh, empty scratch directory under cargo's per-target temporary directory.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("exp-{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[track_caller]
fn ok(out: &Output) -> String {
    assert_eq!(
        out.status.code(),
        Some(0),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// Every file under `dir`, relative path and bytes, sorted by path.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, Vec<u8>)>) {
        for e in fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().to_string_lossy().into_owned();
                out.push((rel, fs::read(&p).unwrap()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// The determinism check of issue 4 on a small table-3 run: twice with two threads and once
/// with one, the printed JSON and every file written are the same bytes.
#[test]
fn reproduce_table3_json_is_identical_across_runs_and_thread_counts() {
    let base = scratch("det-table3");
    let run = |name: &str, threads: &str| {
        let dir = base.join(name);
        let out = rgfacl_env(
            &[
                "reproduce",
                "--table",
                "3",
                "--seed",
                "7",
                "--trials",
                "3",
                "--episodes",
                "4",
                "--steps",
                "500",
                "--json",
                "--quiet",
                "--out",
                s(&dir),
            ],
            Some(threads),
        );
        let stdout = ok(&out);
        assert!(out.stderr.is_empty(), "--quiet: {:?}", out.stderr);
        (stdout, tree(&dir))
    };
    let (a, files_a) = run("a", "2");
    let (b, files_b) = run("b", "2");
    let (c, files_c) = run("c", "1");
    assert_eq!(a, b, "same seed, same thread count");
    assert_eq!(a, c, "one thread against two");
    assert_eq!(files_a, files_b);
    assert_eq!(files_a, files_c);
    assert_eq!(a.lines().count(), 1);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(
        (
            &v["table"],
            &v["game"],
            &v["seed"],
            &v["trials"],
            &v["episodes"],
            &v["steps"]
        ),
        (
            &3.into(),
            &2.into(),
            &7.into(),
            &3.into(),
            &4.into(),
            &500.into()
        )
    );
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 16, "4 methods x 4 starts");
    let algos: Vec<&str> = rows
        .iter()
        .map(|r| r["algorithm"].as_str().unwrap())
        .collect();
    for (i, m) in ["classical", "rgfacl", "qlfis", "facl"].iter().enumerate() {
        assert!(algos[4 * i..4 * i + 4].iter().all(|a| a == m), "{algos:?}");
    }
    assert_eq!(rows[0]["start"], serde_json::json!([-9.0, 7.0]));
    assert_eq!(rows[4]["paper"]["capture_time"], 13.05);
    assert_eq!(rows[8]["paper"]["capture_rate"], 0.2);
    for r in rows {
        let rate = r["capture_rate"].as_f64().unwrap();
        assert_eq!(rate == 0.0, r["mean_capture_time"].is_null(), "{r}");
        assert_eq!(
            rate == 0.0,
            r["capture_time_sd_population"].is_null(),
            "{r}"
        );
    }
}

#[test]
fn train_game3_is_identical_across_thread_counts() {
    let base = scratch("det-train3");
    let run = |name: &str, threads: &str| {
        let dir = base.join(name);
        let args = [
            "train",
            "--algo",
            "qlfis",
            "--game",
            "3",
            "--episodes",
            "3",
            "--steps",
            "300",
            "--trials",
            "3",
            "--seed",
            "11",
            "--json",
            "--quiet",
            "--out",
            s(&dir),
        ];
        (ok(&rgfacl_env(&args, Some(threads))), tree(&dir))
    };
    let (a, fa) = run("a", "1");
    let (b, fb) = run("b", "2");
    assert_eq!(a, b);
    assert_eq!(fa, fb);
    let v: serde_json::Value = serde_json::from_str(&a).unwrap();
    assert_eq!(v["rows"][0]["start"], serde_json::json!([-10.0, -10.0]));
    assert_eq!(v["rows"][0]["games"], 3);
    assert!(v.get("table").is_none());
}

fn mtime(p: &Path) -> std::time::SystemTime {
    fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn out_writes_config_first_then_the_records_and_reruns_from_its_config() {
    let base = scratch("out");
    let dir = base.join("run");
    let args = [
        "train",
        "--algo",
        "rgfacl",
        "--game",
        "1",
        "--episodes",
        "3",
        "--steps",
        "200",
        "--trials",
        "2",
        "--seed",
        "5",
        "--eval-start=-5,9",
        "--eval-start=7,4",
        "--json",
        "--out",
        s(&dir),
    ];
    let out = rgfacl(&args);
    let stdout = ok(&out);
    // Not a terminal: no progress bar, only the note of where the run went.
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr, format!("wrote {}\n", dir.display()));

    let files: Vec<String> = tree(&dir).into_iter().map(|(p, _)| p).collect();
    assert_eq!(
        files,
        [
            "config.toml",
            "controllers/rgfacl_trial00.json",
            "controllers/rgfacl_trial01.json",
            "curves.csv",
            "manifest.json",
            "result.json",
            "trials.csv"
        ]
    );
    let config = dir.join("config.toml");
    for f in &files[1..] {
        assert!(
            mtime(&config) <= mtime(&dir.join(f)),
            "{f} before config.toml"
        );
    }
    let text = fs::read_to_string(&config).unwrap();
    assert!(text.starts_with("# Resolved configuration"), "{text}");
    for line in [
        "# Rerun: rgfacl train --algo rgfacl --game 1 --episodes 3 --steps 200 --trials 2 --seed 5 --eval-start=-5,9 --eval-start=7,4 --config config.toml",
        "# command = \"train\"",
        "# algorithms = [\"rgfacl\"]",
        "# game = 1",
        "# episodes = 3",
        "# steps = 200",
        "# trials = 2",
        "# seed = 5",
        "[learner]",
        "[game.pursuer]",
        "[fis]",
        "[starts]",
    ] {
        assert!(text.lines().any(|l| l == line), "missing {line:?} in\n{text}");
    }

    let trials = fs::read_to_string(dir.join("trials.csv")).unwrap();
    let mut lines = trials.lines();
    assert_eq!(
        lines.next(),
        Some("point,algorithm,starts,trial,start_index,start_x,start_y,captured,capture_time,min_distance")
    );
    assert_eq!(lines.count(), 4, "2 trials x 2 starts");
    let curves = fs::read_to_string(dir.join("curves.csv")).unwrap();
    let mut lines = curves.lines();
    assert_eq!(
        lines.next(),
        Some("algorithm,trial,episode,captured,capture_time,steps,return,mean_abs_td")
    );
    assert_eq!(lines.count(), 6, "2 trials x 3 episodes");
    let result: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    assert_eq!(
        result,
        serde_json::from_str::<serde_json::Value>(&stdout).unwrap()
    );

    // A checkpoint replays its trial's evaluation games exactly.
    let cp = Checkpoint::load(&dir.join("controllers/rgfacl_trial01.json")).unwrap();
    assert_eq!(
        (cp.trial, cp.seed, cp.game.number(), cp.episodes),
        (1, 5, 1, 3)
    );
    let (p, e) = cp.policies();
    let cfg = pe_sim::config::CheckedGameConfig::default();
    let r = evaluate(&cfg, &p, &e, (7.0, 4.0), 200, false);
    let row = trials
        .lines()
        .find(|l| l.starts_with(",rgfacl,evaluation,1,") && l.contains(",7.0,4.0,"))
        .unwrap()
        .to_string();
    let want = format!(
        ",rgfacl,evaluation,1,1,7.0,4.0,{},{},{}",
        r.captured,
        r.capture_time.map(|t| t.to_string()).unwrap_or_default(),
        r.min_distance
    );
    assert_eq!(row, want);

    // The written config reruns the same experiment.
    let again = base.join("again");
    let mut rerun: Vec<&str> = args[..args.len() - 1].to_vec();
    rerun.extend([s(&again), "--config", s(&config), "--quiet"]);
    assert_eq!(ok(&rgfacl(&rerun)), stdout);
    assert_eq!(
        fs::read(again.join("trials.csv")).unwrap(),
        trials.as_bytes()
    );
}

#[test]
fn figure_writes_learned_and_classical_paths() {
    let dir = scratch("figure").join("fig");
    let out = rgfacl(&[
        "reproduce",
        "--figure",
        "9",
        "--episodes",
        "2",
        "--steps",
        "400",
        "--trials",
        "2",
        "--quiet",
        "--out",
        s(&dir),
    ]);
    let text = ok(&out);
    assert!(text.starts_with("Figure 9: game 3"), "{text}");
    assert!(
        text.contains("learned (trial 1):") && text.contains("classical:"),
        "{text}"
    );
    assert!(text.contains("paper: "), "{text}");
    let header = "t,x_p,y_p,theta_p,x_e,y_e,theta_e,d";
    for f in [
        "learned_path_trial00.csv",
        "learned_path_trial01.csv",
        "classical_path.csv",
    ] {
        let csv = fs::read_to_string(dir.join(f)).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some(header), "{f}");
        assert_eq!(
            lines.next().unwrap().split(',').nth(4),
            Some("-10.0"),
            "{f}"
        );
    }
    for f in ["config.toml", "trials.csv", "curves.csv", "result.json"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let cp = Checkpoint::load(&dir.join("controllers/rgfacl_trial01.json")).unwrap();
    assert!(
        cp.evader.is_some(),
        "game 3 checkpoints hold the evader too"
    );
    let v: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
    assert_eq!(
        (&v["figure"], &v["algorithm"]),
        (&9.into(), &"rgfacl".into())
    );
    assert_eq!(v["learned"].as_array().unwrap().len(), 2);
    assert_eq!(v["classical"]["trial"], serde_json::Value::Null);
}

#[test]
fn reproduce_all_writes_every_experiment_and_the_report() {
    let dir = scratch("all").join("paper");
    let out = rgfacl(&[
        "reproduce",
        "--all",
        "--trials",
        "1",
        "--episodes",
        "1",
        "--steps",
        "100",
        "--quiet",
        "--out",
        s(&dir),
    ]);
    let text = ok(&out);
    for n in 2..=4 {
        assert!(text.contains(&format!("Table {n}: ")), "{text}");
        assert!(dir.join(format!("table{n}/result.json")).is_file());
    }
    for n in 4..=9 {
        assert!(text.contains(&format!("Figure {n}: ")), "{text}");
        assert!(dir.join(format!("figure{n}/classical_path.csv")).is_file());
    }
    let report = fs::read_to_string(dir.join("REPORT.md")).unwrap();
    assert!(report.starts_with("# Reproduction of Awheda & Schwartz (2017)"));
    assert!(
        report.contains("seed 1") && report.contains("wall time"),
        "{report}"
    );
    assert!(report.contains("| *paper* | *13.05 100%* |"), "{report}");
    assert!(report.contains("## Figure 6"), "{report}");
}

/// Bad input: one line, exit 2, and the output folder is never created.
#[test]
fn bad_input_is_one_line_exit_2_and_writes_nothing() {
    let base = scratch("bad");
    let out = base.join("never");
    let config = |name: &str, text: &str| {
        let p = base.join(name);
        fs::write(&p, text).unwrap();
        format!("--config {}", p.display())
    };
    let unknown_key = config("unknown.toml", "[learner]\ngama = 0.9\n");
    let gamma = config("gamma.toml", "[learner]\ngamma = 1.5\n");
    let sigma0 = config(
        "sigma0.toml",
        "[learner.sigma_n]\nkind = \"constant\"\nvalue = 0.0\n",
    );
    let sigma_num = config("sigmanum.toml", "[learner]\nsigma_n = 0\n");
    let game_key = config("gamekey.toml", "[game]\nsampling = 0.05\n");
    let dt0 = config("dt0.toml", "[game]\ndt = 0.0\n");
    let starts = config("starts.toml", "[starts]\nmin_distance = 0.0\n");
    let evader = config("evader.toml", "[evader_learner]\ngamma = -0.1\n");
    let section = config("section.toml", "[trainer]\nx = 1\n");
    let train = "train --episodes 1";
    let tr = "train --algo rgfacl --game 1 --episodes 1";
    let rep = "reproduce --episodes 1";
    let cases: Vec<(String, &str)> = vec![
        (format!("{train} --algo sarsa --game 1"), "sarsa"),
        (format!("{train} --algo rgfacl --game 4"), "--game"),
        (format!("{train} --algo rgfacl --game 0"), "--game"),
        (format!("{train} --algo rgfacl --game two"), "--game"),
        (format!("{tr} --trials 0"), "--trials"),
        (format!("{tr} --episodes 0"), "--episodes"),
        (format!("{tr} --steps 0"), "--steps"),
        (format!("{tr} --trials -2"), "--trials"),
        (format!("{tr} --seed -1"), "--seed"),
        (format!("{tr} --eval-start=abc"), "--eval-start"),
        (format!("{tr} --eval-start=5"), "--eval-start"),
        (format!("{tr} --eval-start=1,2,3"), "--eval-start"),
        (format!("{tr} --eval-start=nan,1"), "--eval-start"),
        (format!("{tr} --eval-start"), "--eval-start"),
        (format!("{tr} {unknown_key}"), "unknown field `gama`"),
        (format!("{tr} {gamma}"), "gamma"),
        (format!("{tr} {sigma0}"), "sigma_n"),
        (format!("{tr} {sigma_num}"), "sigma_n"),
        (format!("{tr} {game_key}"), "unknown field `sampling`"),
        (format!("{tr} {dt0}"), "`dt`"),
        (format!("{tr} {starts}"), "starts.min_distance"),
        (format!("{tr} {evader}"), "gamma"),
        (format!("{tr} {section}"), "unknown field `trainer`"),
        (
            format!("{tr} --config /no/such/run.toml"),
            "/no/such/run.toml",
        ),
        (format!("{tr} --bogus"), "--bogus"),
        (rep.to_string(), "--table"),
        (format!("{rep} --table 1"), "--table"),
        (format!("{rep} --table 5"), "--table"),
        (format!("{rep} --table x"), "--table"),
        (format!("{rep} --figure 3"), "--figure"),
        (format!("{rep} --figure 10"), "--figure"),
        (format!("{rep} --table 3 --figure 4"), "cannot be used with"),
        (format!("{rep} --table 3 --all"), "cannot be used with"),
        (format!("{rep} --table 3 --trials 0"), "--trials"),
        (format!("{rep} --table 3 --episodes 0"), "--episodes"),
        (
            format!("{rep} --table 3 {unknown_key}"),
            "unknown field `gama`",
        ),
        (format!("{rep} --all {gamma}"), "gamma"),
        (format!("{rep} --figure 6 {sigma0}"), "sigma_n"),
    ];
    for (line, want) in &cases {
        let mut args: Vec<&str> = line.split_whitespace().collect();
        args.splice(1..1, ["--out", s(&out)]);
        let msg = assert_bad_input(&args);
        assert!(msg.contains(want), "{line}: {msg}");
        assert!(!out.exists(), "{line} created {}", out.display());
    }
}

#[test]
fn help_lists_the_documented_flags_only() {
    for (args, flags) in [
        (
            &["train", "--help"][..],
            &[
                "--algo",
                "--game",
                "--episodes",
                "--steps",
                "--trials",
                "--seed",
                "--config",
                "--eval-start",
                "--out",
                "--json",
                "--quiet",
            ][..],
        ),
        (
            &["reproduce", "--help"],
            &[
                "--table", "--figure", "--all", "--trials", "--seed", "--out", "--json", "--quiet",
                "--config",
            ],
        ),
    ] {
        let text = ok(&rgfacl(args));
        for f in flags {
            assert!(text.contains(f), "{args:?} lacks {f}:\n{text}");
        }
        if args[0] == "reproduce" {
            assert!(
                !text.contains("--episodes") && !text.contains("--steps"),
                "{text}"
            );
        }
    }
}

/// The default model (exact arc, capture after both moves, (steps + 1) x T) prints Table 2's
/// classical row exactly as the paper does: 10.70, 12.40, 8.05 and 11.20 s, each captured.
#[test]
fn reproduce_table2_prints_the_papers_classical_row_by_default() {
    let dir = scratch("table2-classical");
    let out = rgfacl(&[
        "reproduce",
        "--table",
        "2",
        "--trials",
        "1",
        "--episodes",
        "1",
        "--json",
        "--out",
        s(&dir),
    ]);
    let v: serde_json::Value = serde_json::from_str(&ok(&out)).unwrap();
    let classical: Vec<(f64, f64)> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["algorithm"] == "classical")
        .map(|r| {
            let t = r["mean_capture_time"].as_f64().unwrap();
            (
                format!("{t:.2}").parse().unwrap(),
                r["capture_rate"].as_f64().unwrap(),
            )
        })
        .collect();
    assert_eq!(
        classical,
        [(10.70, 1.0), (12.40, 1.0), (8.05, 1.0), (11.20, 1.0)],
        "{v}"
    );
    let _ = fs::remove_dir_all(&dir);
}
