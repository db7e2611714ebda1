//! Golden digests: the SHA-256 of every result file (all but `timings.json`) that
//! `rgfacl reproduce --table 2`, `--table 3` and `--figure 9` write at seed 7 with 2 trials,
//! against `tests/golden/reproduce.sha256`. The arithmetic is the crates' own
//! (`rgfacl_math`), so these bytes are the same on every platform; a change that moves a
//! result byte fails here until the digests are rewritten, deliberately, with
//! `RGFACL_BLESS=1 cargo test -p rgfacl-cli --test golden` and a commit message that says why.
//!
//! The same three runs with `--config configs/euler.toml` (the earlier default model) are
//! checked against `tests/golden/reproduce-euler.sha256`: the digests the earlier default wrote
//! under the same maths (taken before the default changed; `manifest.json` is left out, since
//! its command line names the config file). It is not rewritten by blessing.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

/// (name, arguments): each is run as `rgfacl reproduce ARGS --trials 2 --seed 7 --out DIR`.
const CASES: [(&str, &[&str]); 3] = [
    ("table2", &["--table", "2"]),
    ("table3", &["--table", "3"]),
    ("figure9", &["--figure", "9"]),
];

fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<String, String>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            walk(root, &p, out);
        } else if p.file_name().is_some_and(|n| n != "timings.json") {
            let rel = p
                .strip_prefix(root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            let h = Sha256::digest(std::fs::read(&p).unwrap());
            out.insert(rel, h.iter().map(|b| format!("{b:02x}")).collect());
        }
    }
}

const EULER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../configs/euler.toml");

/// `name/file digest` lines of one case, sorted.
fn digests(name: &str, args: &[&str], scratch: &Path, config: Option<&str>) -> Vec<String> {
    let dir: PathBuf = scratch.join(name);
    let dir_s = dir.to_str().unwrap();
    let mut all = vec!["reproduce"];
    all.extend_from_slice(args);
    if let Some(c) = config {
        all.extend_from_slice(&["--config", c]);
    }
    all.extend_from_slice(&["--trials", "2", "--seed", "7", "--out", dir_s]);
    let out = common::rgfacl(&all);
    assert!(
        out.status.success(),
        "rgfacl {all:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut files = BTreeMap::new();
    walk(&dir, &dir, &mut files);
    files
        .into_iter()
        .map(|(f, h)| format!("{name}/{f} {h}"))
        .collect()
}

#[test]
fn reproduce_writes_the_golden_bytes() {
    let scratch = std::env::temp_dir().join(format!("pe-sim-golden-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    let mut lines = Vec::new();
    for (name, args) in CASES {
        lines.extend(digests(name, args, &scratch, None));
    }
    let mut euler = Vec::new();
    for (name, args) in CASES {
        euler.extend(digests(name, args, &scratch.join("euler"), Some(EULER)));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    let euler: Vec<String> = euler
        .into_iter()
        .filter(|l| !l.contains("/manifest.json "))
        .collect();
    let euler_path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/reproduce-euler.sha256"
    );
    if std::env::var_os("RGFACL_BLESS").is_some() {
        std::fs::write(euler_path, euler.join("\n") + "\n").unwrap();
    }
    let want_euler =
        std::fs::read_to_string(euler_path).expect("tests/golden/reproduce-euler.sha256");
    assert_eq!(
        euler.join("\n") + "\n",
        want_euler,
        "configs/euler.toml no longer writes the earlier default's bytes"
    );
    // The default model and the Euler model give different results.
    let results = |v: &[String]| -> Vec<String> {
        v.iter()
            .filter(|l| l.contains("/result.json "))
            .cloned()
            .collect()
    };
    let (d, e) = (results(&lines), results(&euler));
    assert_eq!(d.len(), 3);
    assert!(d.iter().all(|l| !e.contains(l)), "{d:?} against {e:?}");
    let got = lines.join("\n") + "\n";
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/reproduce.sha256");
    if std::env::var_os("RGFACL_BLESS").is_some() {
        std::fs::write(path, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(path).expect("tests/golden/reproduce.sha256");
    let (g, w): (Vec<&str>, Vec<&str>) = (got.lines().collect(), want.lines().collect());
    let moved: Vec<&str> = g.iter().filter(|l| !w.contains(l)).copied().collect();
    assert!(
        moved.is_empty() && g.len() == w.len(),
        "{} of {} result files moved (first: {:?}); a deliberate change: \
         RGFACL_BLESS=1 cargo test -p rgfacl-cli --test golden, and say why in the commit",
        moved.len(),
        w.len(),
        moved.first()
    );
}
