//! The bad inputs of issue 9 and more, each expected to give one clear `error: ...` line, exit
//! code 2, no panic, no abort, and no file left behind in the output folder. Prints the tally
//! (tried / clean errors / other); any "other" fails the test.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pe-sim-bad-inputs-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// One case: the argument vector, and a fragment the error must contain.
struct Case {
    args: Vec<String>,
    expect: &'static str,
    env: Option<(&'static str, &'static str)>,
}

fn case(args: &[&str], expect: &'static str) -> Case {
    Case {
        args: args.iter().map(|s| s.to_string()).collect(),
        expect,
        env: None,
    }
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn every_bad_input_is_one_clean_error_and_leaves_no_files() {
    let dir = scratch();
    let out = dir.join("out");
    let o = out.to_str().unwrap().to_string();
    let cfg = |name: &str, text: &str| write(&dir, name, text);
    let dt = cfg("dt.toml", "[game]\ndt = 1e300\n");
    let alpha = cfg(
        "alpha.toml",
        "[learner.alpha]\nkind = \"exponential\"\nstart = 1e308\ndecay = 0.9\n",
    );
    let beta = cfg("beta.toml", "[learner.beta]\nstart = 2.0\n");
    let sigma = cfg(
        "sigma.toml",
        "[learner.sigma_n]\nkind = \"constant\"\nvalue = 1e9\n",
    );
    let speed = cfg("speed.toml", "[game.pursuer]\nspeed = 1e12\n");
    let pos = cfg("pos.toml", "[game.evader]\nx = 1e200\n");
    let unknown = cfg("unknown.toml", "[game]\ndtt = 0.05\n");
    let kind = cfg(
        "kind.toml",
        "[learner.alpha]\nkind = \"cosine\"\nstart = 0.1\n",
    );
    let stray = cfg("stray.toml", "[learner.alpha]\nvalue = 0.1\n");
    let garbage = cfg("garbage.toml", "\u{0}\u{1}not toml [[[");
    let big = dir.join("big.toml");
    std::fs::write(&big, vec![b'#'; (1 << 20) + 10]).unwrap();
    let big = big.to_str().unwrap().to_string();
    let ck = |name: &str, text: &str| write(&dir, name, text);
    let ck_v99 = ck("v99.json", "{\"version\": 99, \"algorithm\": \"rgfacl\"}");
    let ck_nov = ck("nov.json", "{\"algorithm\": \"rgfacl\", \"game\": 1}");
    let ck_game7 = ck(
        "g7.json",
        "{\"version\": 1, \"algorithm\": \"rgfacl\", \"game\": 7, \"trial\": 0, \"seed\": 1, \"episodes\": 1, \"steps\": 1, \"pursuer\": null, \"evader\": null}",
    );
    let ck_trunc = ck("trunc.json", "{\"version\": 1, \"algo");
    let ck_bin = ck("bin.json", "\u{7f}ELF\u{0}\u{0}");
    let missing = dir.join("no-such.json").to_str().unwrap().to_string();

    let mut cases = vec![
        // Sizes (each used to allocate or run without bound).
        case(
            &["train", "--trials", "100000000", "--out", &o],
            "trials must be at most",
        ),
        case(
            &["train", "--episodes", "100000000", "--out", &o],
            "episodes must be at most",
        ),
        case(
            &["train", "--steps", "100000000", "--out", &o],
            "steps must be at most",
        ),
        case(
            &[
                "train",
                "--trials",
                "10000",
                "--episodes",
                "100000",
                "--out",
                &o,
            ],
            "learning-curve rows",
        ),
        case(
            &["train", "--trials", "18446744073709551616", "--out", &o],
            "--trials",
        ),
        case(
            &["reproduce", "--all", "--trials", "5000", "--out", &o],
            "learning-curve rows",
        ),
        case(
            &[
                "reproduce",
                "--figure",
                "4",
                "--trials",
                "5000",
                "--steps",
                "3000",
                "--out",
                &o,
            ],
            "path rows",
        ),
        case(
            &[
                "play",
                "--steps",
                "18446744073709551615",
                "--path",
                &format!("{o}/p.csv"),
            ],
            "steps must be at most",
        ),
        case(&["train", "--config", "/dev/zero", "--out", &o], "limit"),
        case(
            &["train", "--config", &big, "--out", &o],
            "limit of 1048576 bytes",
        ),
        // Out-of-range values that used to run until "learning diverged".
        case(
            &["train", "--config", &dt, "--out", &o],
            "`dt` must be in (0, 1] s",
        ),
        case(
            &["train", "--config", &alpha, "--out", &o],
            "must be at most 1",
        ),
        case(&["train", "--config", &beta, "--out", &o], "beta = 2"),
        case(&["train", "--config", &sigma, "--out", &o], "sigma_n"),
        case(&["train", "--config", &speed, "--out", &o], "pursuer.speed"),
        case(&["train", "--config", &pos, "--out", &o], "evader.x"),
        case(&["train", "--config", &unknown, "--out", &o], "dtt"),
        case(
            &["train", "--config", &kind, "--out", &o],
            "unknown schedule kind",
        ),
        case(
            &["train", "--config", &stray, "--out", &o],
            "does not belong",
        ),
        case(
            &["train", "--config", &garbage, "--out", &o],
            "invalid config",
        ),
        case(&["play", "--config", &dt], "`dt` must be"),
        case(&["play", "--evader-start=1e308,0"], "evader_start must be"),
        case(&["play", "--evader-start=nan,0"], "two finite numbers"),
        case(&["play", "--evader-start=inf,inf"], "two finite numbers"),
        case(&["play", "--evader-start=1,2,3"], "--evader-start"),
        case(
            &["train", "--eval-start=20000,0", "--out", &o],
            "eval_starts must be",
        ),
        case(&["train", "--eval-start=x,0", "--out", &o], "--eval-start"),
        // Counts and names.
        case(&["train", "--trials", "0", "--out", &o], "--trials"),
        case(&["train", "--episodes", "-3", "--out", &o], "--episodes"),
        case(&["train", "--algo", "sarsa", "--out", &o], "sarsa"),
        case(&["train", "--game", "7", "--out", &o], "--game"),
        case(&["reproduce", "--table", "9"], "--table"),
        case(&["reproduce", "--figure", "2"], "--figure"),
        case(&["reproduce"], "required"),
        case(
            &["reproduce", "--table", "2", "--figure", "4"],
            "cannot be used",
        ),
        case(&["play", "--pursuer", "simple"], "pursuer"),
        case(&["frobnicate"], "frobnicate"),
        // Folders.
        case(
            &[
                "train",
                "--resume",
                &dir.join("nothing").to_string_lossy(),
                "--episodes",
                "1",
            ],
            "nothing to resume",
        ),
        case(&["train", "--force", "--episodes", "1"], "--out"),
        case(&["train", "--out", &o, "--resume", &o], "cannot be used"),
        case(
            &[
                "train",
                "--episodes",
                "1",
                "--steps",
                "5",
                "--trials",
                "1",
                "--out",
                &dt,
            ],
            "is a file",
        ),
        // Checkpoints.
        case(&["eval", "--controller", &missing], "cannot read"),
        case(&["eval", "--controller", &ck_v99], "format version 99"),
        case(&["eval", "--controller", &ck_nov], "no `version` field"),
        case(&["eval", "--controller", &ck_game7], "game"),
        case(&["eval", "--controller", &ck_trunc], "invalid checkpoint"),
        case(&["eval", "--controller", &ck_bin], "invalid checkpoint"),
        case(&["eval", "--controller", "/dev/zero"], "invalid checkpoint"),
        case(
            &[
                "export",
                "--controller",
                &ck_v99,
                "--fll",
                &format!("{o}/a.fll"),
            ],
            "format version 99",
        ),
        case(
            &[
                "export",
                "--controller",
                &missing,
                "--fll",
                &format!("{o}/a.fll"),
            ],
            "cannot read",
        ),
        case(&["eval"], "--controller"),
    ];
    cases.push(Case {
        env: Some(("RAYON_NUM_THREADS", "5000")),
        ..case(&["train", "--trials", "0", "--out", &o], "--trials")
    });

    let (mut clean, mut other) = (0usize, Vec::new());
    for c in &cases {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_rgfacl"));
        cmd.args(&c.args);
        if let Some((k, v)) = c.env {
            cmd.env(k, v);
        }
        let r = cmd.output().unwrap();
        let stderr = String::from_utf8_lossy(&r.stderr).into_owned();
        let one_line = stderr.starts_with("error: ") && stderr.lines().count() == 1;
        let left = out.exists();
        let ok = r.status.code() == Some(2)
            && r.stdout.is_empty()
            && one_line
            && stderr.contains(c.expect)
            && !stderr.contains("panicked")
            && !left;
        if ok {
            clean += 1;
        } else {
            other.push(format!(
                "{:?}: code {:?}, files left: {left}, stderr {stderr:?}",
                c.args,
                r.status.code()
            ));
        }
        let _ = std::fs::remove_dir_all(&out);
    }
    eprintln!(
        "CLI bad inputs: tried {}, clean errors {clean}, other {}",
        cases.len(),
        other.len()
    );
    assert!(other.is_empty(), "not clean:\n{}", other.join("\n"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn many_threads_asked_for_are_capped() {
    let dir = std::env::temp_dir().join(format!("pe-sim-threads-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let t0 = std::time::Instant::now();
    let out = common::rgfacl_env(
        &[
            "reproduce",
            "--all",
            "--episodes",
            "1",
            "--steps",
            "5",
            "--trials",
            "1",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ],
        Some("5000"),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("timings.json")).unwrap()).unwrap();
    let threads = t["threads"].as_u64().unwrap() as usize;
    assert!(
        threads <= rgfacl_experiment::control::max_threads() && threads <= 256,
        "{threads} threads"
    );
    eprintln!(
        "RAYON_NUM_THREADS=5000: {threads} threads, {:?}",
        t0.elapsed()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
