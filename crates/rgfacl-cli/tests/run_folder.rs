//! Run folders that can be trusted: a run killed with SIGKILL part-way and resumed ends with
//! the same bytes as an uninterrupted one; SIGINT stops a run and keeps what finished; `--out`
//! refuses a folder holding another run unless `--force`.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::rgfacl_env;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pe-sim-run-folder-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every file under `dir` (relative path -> bytes), `timings.json` aside.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, d: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else if p.file_name().unwrap() != "timings.json" {
                out.insert(
                    p.strip_prefix(root).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn units(dir: &Path) -> usize {
    std::fs::read_dir(dir.join(".partial"))
        .map(|rd| {
            rd.filter_map(Result::ok)
                .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
                .count()
        })
        .unwrap_or(0)
}

/// `reproduce --all`, small: 15 trials (9 of tables, 6 of figures).
const ALL: [&str; 11] = [
    "reproduce",
    "--all",
    "--trials",
    "1",
    "--episodes",
    "40",
    "--steps",
    "300",
    "--seed",
    "3",
    "--quiet",
];

fn spawn(args: &[&str], out_flag: &str, dir: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_rgfacl"))
        .args(args)
        .arg(out_flag)
        .arg(dir)
        .env("RAYON_NUM_THREADS", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Start the run, wait until at least `k` trials are recorded, signal it.
fn interrupt_after(args: &[&str], dir: &Path, k: usize, signal: &str) -> std::process::Output {
    let mut child = spawn(args, "--out", dir);
    let t0 = Instant::now();
    while units(dir) < k {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run finished before {k} trials were recorded; make it longer"
        );
        assert!(t0.elapsed() < Duration::from_secs(300), "run too slow");
        std::thread::sleep(Duration::from_millis(2));
    }
    let pid = child.id().to_string();
    let ok = Command::new("kill").args([signal, &pid]).status().unwrap();
    assert!(ok.success());
    child.wait_with_output().unwrap()
}

#[test]
fn sigkill_then_resume_gives_the_bytes_of_an_uninterrupted_run() {
    let base = scratch("kill");
    let (reference, killed) = (base.join("reference"), base.join("killed"));
    let mut args: Vec<&str> = ALL.to_vec();
    let r = rgfacl_env(
        &[&args[..], &["--out", reference.to_str().unwrap()]].concat(),
        Some("2"),
    );
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));

    let out = interrupt_after(&args, &killed, 4, "-KILL");
    assert!(!out.status.success());
    // Killed part-way: the manifest says running, and no file is truncated (every JSON parses).
    let manifest = std::fs::read_to_string(killed.join("manifest.json")).unwrap();
    assert!(manifest.contains("\"status\": \"running\""), "{manifest}");
    for (p, bytes) in tree(&killed) {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if name.ends_with(".json") && !name.starts_with('.') {
            serde_json::from_slice::<serde_json::Value>(&bytes)
                .unwrap_or_else(|e| panic!("{} is not whole JSON: {e}", p.display()));
        }
    }
    let kept = units(&killed);
    assert!((4..15).contains(&kept), "kept {kept} trials");
    eprintln!("SIGKILL after {kept} of 15 trials were recorded");

    // A different run may not resume it.
    let mut other = args.clone();
    other[7] = "301";
    let o = rgfacl_env(
        &[&other[..], &["--resume", killed.to_str().unwrap()]].concat(),
        None,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot resume"));

    args.push("--resume");
    args.push(killed.to_str().unwrap());
    let r = rgfacl_env(&args, Some("2"));
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let (a, b) = (tree(&reference), tree(&killed));
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (p, bytes) in &a {
        assert!(b[p] == *bytes, "{} differs", p.display());
    }
    assert!(a.contains_key(Path::new("REPORT.md")));
    assert!(a.contains_key(Path::new("table2/controllers/rgfacl_trial00.json")));
    assert!(!killed.join(".partial").exists());
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn sigint_stops_a_train_run_and_says_what_it_kept() {
    let base = scratch("int");
    let dir = base.join("run");
    let args = [
        "train",
        "--game",
        "1",
        "--episodes",
        "120",
        "--steps",
        "600",
        "--trials",
        "6",
        "--quiet",
    ];
    let out = interrupt_after(&args, &dir, 1, "-INT");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("interrupted:") && stderr.contains("--resume"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    let kept = units(&dir);
    assert!((1..6).contains(&kept), "kept {kept}");
    assert!(stderr.contains(&format!("{kept} of 6 trials")), "{stderr}");
    // Plain --out of the same run does not throw the finished trials away.
    let again = rgfacl_env(
        &[&args[..], &["--out", dir.to_str().unwrap()]].concat(),
        None,
    );
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("unfinished attempt"));
    assert_eq!(units(&dir), kept);
    // A rerun of a complete run that is stopped part-way keeps the complete run's files.
    let done = base.join("done");
    let first = rgfacl_env(
        &[&args[..], &["--out", done.to_str().unwrap()]].concat(),
        None,
    );
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let complete = tree(&done);
    let stopped = interrupt_after(&args, &done, 1, "-INT");
    assert_eq!(stopped.status.code(), Some(130));
    let after = tree(&done);
    for name in ["result.json", "trials.csv", "curves.csv"] {
        assert_eq!(after[Path::new(name)], complete[Path::new(name)], "{name}");
    }
    // A folder written by another version is not resumed.
    let manifest = dir.join("manifest.json");
    let text = std::fs::read_to_string(&manifest).unwrap();
    let version = format!("\"version\": \"{}\"", env!("CARGO_PKG_VERSION"));
    assert!(text.contains(&version), "{text}");
    std::fs::write(&manifest, text.replace(&version, "\"version\": \"0.0.1\"")).unwrap();
    let other = rgfacl_env(
        &[&args[..], &["--resume", dir.to_str().unwrap()]].concat(),
        None,
    );
    assert_eq!(other.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&other.stderr).contains("differs in version"));
    std::fs::write(&manifest, text).unwrap();
    // Resume finishes it; the folder equals an uninterrupted run's.
    let resumed = rgfacl_env(
        &[&args[..], &["--resume", dir.to_str().unwrap()]].concat(),
        None,
    );
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let fresh = base.join("fresh");
    let r = rgfacl_env(
        &[&args[..], &["--out", fresh.to_str().unwrap()]].concat(),
        None,
    );
    assert!(r.status.success());
    assert_eq!(tree(&dir), tree(&fresh));
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn out_refuses_another_run_and_force_clears_it() {
    let base = scratch("out");
    let dir = base.join("run");
    let d = dir.to_str().unwrap();
    let run = |episodes: &str, extra: &[&str]| {
        rgfacl_env(
            &[
                &[
                    "train",
                    "--game",
                    "1",
                    "--episodes",
                    episodes,
                    "--steps",
                    "50",
                    "--trials",
                    "2",
                    "--quiet",
                    "--out",
                    d,
                ][..],
                extra,
            ]
            .concat(),
            None,
        )
    };
    assert!(run("2", &[]).status.success());
    // The same run again is fine.
    assert!(run("2", &[]).status.success());
    let refused = run("3", &[]);
    assert_eq!(refused.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&refused.stderr);
    assert!(
        msg.contains("holds another run") && msg.contains("--force"),
        "{msg}"
    );
    std::fs::write(dir.join("stale.txt"), "old").unwrap();
    assert!(run("3", &["--force"]).status.success());
    assert!(!dir.join("stale.txt").exists());
    let m = std::fs::read_to_string(dir.join("manifest.json")).unwrap();
    assert!(
        m.contains("--episodes 3") && m.contains("\"status\": \"complete\""),
        "{m}"
    );
    // A folder with foreign files and no manifest is refused, and left untouched.
    let foreign = base.join("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
    let r = rgfacl_env(
        &[
            "train",
            "--episodes",
            "1",
            "--steps",
            "10",
            "--trials",
            "1",
            "--out",
            foreign.to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(std::fs::read_dir(&foreign).unwrap().count(), 1);
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn eval_and_export_run_a_saved_controller() {
    let base = scratch("eval");
    let dir = base.join("g3");
    let r = rgfacl_env(
        &[
            "train",
            "--game",
            "3",
            "--episodes",
            "2",
            "--steps",
            "60",
            "--trials",
            "1",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ],
        None,
    );
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let ck = dir.join("controllers/rgfacl_trial00.json");
    let c = ck.to_str().unwrap();
    // eval replays the evaluation game of the run: the same outcome as trials.csv's row.
    let trials = std::fs::read_to_string(dir.join("trials.csv")).unwrap();
    let row = trials.lines().nth(1).unwrap().to_string();
    let f: Vec<&str> = row.split(',').collect();
    let start = format!("--evader-start={},{}", f[5], f[6]);
    let e = rgfacl_env(
        &["eval", "--controller", c, &start, "--steps", "60", "--json"],
        None,
    );
    assert!(e.status.success(), "{}", String::from_utf8_lossy(&e.stderr));
    let v: serde_json::Value = serde_json::from_slice(&e.stdout).unwrap();
    assert_eq!(
        (
            v["game"].as_u64(),
            v["pursuer"].as_str(),
            v["evader"].as_str()
        ),
        (Some(3), Some("fis"), Some("fis"))
    );
    let min_distance: f64 = row.rsplit(',').next().unwrap().parse().unwrap();
    assert_eq!(v["min_distance"].as_f64(), Some(min_distance), "{row}");
    // Against game 1's evader instead.
    let g1 = rgfacl_env(&["eval", "--controller", c, "--game", "1", "--json"], None);
    assert!(g1.status.success());
    assert!(String::from_utf8_lossy(&g1.stdout).contains("\"evader\":\"simple\""));
    // export writes FLL for each robot and part.
    for (side, part) in [("pursuer", "actor"), ("evader", "critic")] {
        let fll = base.join(format!("{side}_{part}.fll"));
        let x = rgfacl_env(
            &[
                "export",
                "--controller",
                c,
                "--fll",
                fll.to_str().unwrap(),
                "--side",
                side,
                "--part",
                part,
            ],
            None,
        );
        assert!(x.status.success(), "{}", String::from_utf8_lossy(&x.stderr));
        let text = std::fs::read_to_string(&fll).unwrap();
        assert!(
            text.starts_with("Engine: ") && text.contains("InputVariable: delta_dot"),
            "{text}"
        );
    }
    let _ = std::fs::remove_dir_all(&base);
}
