//! The docs' example commands are run (issue #27): every `rgfacl ...` line of README.md and
//! docs/*.md is either in [`RUN`] (it finishes in seconds: run here, and where the doc quotes
//! its output on the next line as `# {...}` or `# ...`, that output is compared) or skipped by
//! a rule of [`SKIP`] that says why. A command in neither fails the test, so a new example is
//! classified when it is written; an entry of [`RUN`] the doc no longer holds fails too.
//! Numbers in results sections are not commands and are not read.

use std::path::{Path, PathBuf};

/// (file, the command's arguments as the doc writes them after `rgfacl`): run, exit 0.
const RUN: &[(&str, &str)] = &[
    (
        "README.md",
        "play --game 2 --evader-start=-9,7 --json --path path.csv",
    ),
    ("README.md", "baird --sweeps 1000"),
    (
        "docs/optimal.md",
        "value --pursuer=0,0,0 --evader=2,0,0 --level ci --json",
    ),
    (
        "README.md",
        "value --game homicidal-chauffeur --pursuer=0,0,0 --evader=2,0.5 --level ci",
    ),
    (
        "README.md",
        "value --game guarding-territory --pursuer=-1,0 --evader=-3,0",
    ),
];

/// (a word of the command, why it is not run here): the first rule one of whose words is a
/// word of the command applies.
const SKIP: &[(&str, &str)] = &[
    ("[", "a synopsis with optional flags"),
    (
        "reproduce",
        "trains the paper's tables or figures: minutes to hours",
    ),
    (
        "train",
        "trains 20 trials of 200 episodes or reads a run.toml: minutes",
    ),
    (
        "sweep",
        "a full sweep (100 trials per point) or the synopsis",
    ),
    (
        "eval",
        "needs a trained run folder (runs/x); run_folder.rs runs eval",
    ),
    (
        "export",
        "needs a trained run folder (runs/x); run_folder.rs runs export",
    ),
    (
        "--level 0",
        "solves or reads the level-0 grids: minutes, not in CI",
    ),
    (
        "--optimal-level 0",
        "solves or reads the level-0 grids: minutes, not in CI",
    ),
    (
        "optimal",
        "plays on the level-0 grids (the default level): minutes, not in CI",
    ),
    ("value", "the default level 0: minutes to solve, not in CI"),
    (
        "suite",
        "trains 1200 learners on the suite's games: about 75 s in release",
    ),
    (
        "curve",
        "trains a grid's trials for thousands of episodes: minutes",
    ),
    (
        "exploit",
        "needs a trained run folder (runs/x); cli_exploit.rs runs exploit",
    ),
];

/// The subcommands: a line `rgfacl <word> ...` whose word is not one is prose.
const SUBCOMMANDS: &[&str] = &[
    "play",
    "train",
    "reproduce",
    "baird",
    "sweep",
    "eval",
    "export",
    "value",
    "optimal",
    "curve",
    "exploit",
    "suite",
];

/// Whether the rule `word` matches the command `cmd` (whole words; `[` anywhere).
fn matches(cmd: &str, word: &str) -> bool {
    if word == "[" {
        return cmd.contains('[');
    }
    let words: Vec<&str> = cmd.split_whitespace().collect();
    let want: Vec<&str> = word.split_whitespace().collect();
    words.windows(want.len()).any(|w| w == want.as_slice())
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every `rgfacl` command of a markdown file: (its arguments, the line after it).
fn commands(text: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let t = line.trim().trim_start_matches("$ ");
        let args = t
            .strip_prefix("cargo run --release -p rgfacl-cli --bin rgfacl -- ")
            .or_else(|| t.strip_prefix("rgfacl "));
        if let Some(args) = args {
            // A trailing comment is not part of the command.
            let args = args.split("  #").next().unwrap_or(args).trim();
            let next = lines.get(i + 1).map_or("", |l| l.trim()).to_string();
            out.push((args.to_string(), next));
        }
    }
    out
}

fn docs() -> Vec<(String, String)> {
    let mut files = vec!["README.md".to_string()];
    let mut md: Vec<String> = std::fs::read_dir(repo().join("docs"))
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".md"))
        .map(|n| format!("docs/{n}"))
        .collect();
    md.sort();
    files.extend(md);
    files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(repo().join(&f)).unwrap();
            (f, text)
        })
        .collect()
}

/// Splits a doc's command line into arguments (no quoting in the docs' commands).
fn argv(args: &str) -> Vec<String> {
    args.split_whitespace().map(str::to_string).collect()
}

#[test]
fn the_docs_example_commands_run_and_print_what_the_docs_quote() {
    // The `ci` grids are shared with cli_value.rs (solved once, by whichever runs first):
    // `$RGFACL_CACHE_DIR/optimal` is its `--cache`.
    let cache = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-value-grids");
    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join("doc-examples");
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();
    let mut unclassified = Vec::new();
    let mut skipped = Vec::new();
    let mut ran = 0;
    let all = docs();
    for &(file, cmd) in RUN {
        let text = &all.iter().find(|(f, _)| f == file).unwrap().1;
        assert!(
            commands(text).iter().any(|(c, _)| c == cmd),
            "{file} no longer holds `rgfacl {cmd}`: update RUN"
        );
    }
    for (file, text) in &all {
        for (cmd, next) in commands(text) {
            if RUN.contains(&(file.as_str(), cmd.as_str())) {
                let out = std::process::Command::new(env!("CARGO_BIN_EXE_rgfacl"))
                    .args(argv(&cmd))
                    .current_dir(&work)
                    .env("RGFACL_CACHE_DIR", &cache)
                    .env_remove("RAYON_NUM_THREADS")
                    .output()
                    .unwrap();
                let stdout = String::from_utf8_lossy(&out.stdout);
                assert!(
                    out.status.success(),
                    "{file}: `rgfacl {cmd}` failed: {}",
                    String::from_utf8_lossy(&out.stderr)
                );
                if let Some(quoted) = next.strip_prefix("# {") {
                    assert_eq!(
                        stdout.trim(),
                        format!("{{{quoted}"),
                        "{file}: `rgfacl {cmd}` prints another line than the doc quotes"
                    );
                }
                ran += 1;
                continue;
            }
            if !cmd
                .split_whitespace()
                .next()
                .is_some_and(|w| SUBCOMMANDS.contains(&w))
            {
                continue;
            }
            match SKIP.iter().find(|(word, _)| matches(&cmd, word)) {
                Some((_, why)) => skipped.push(format!("{file}: rgfacl {cmd} ({why})")),
                None => unclassified.push(format!("{file}: rgfacl {cmd}")),
            }
        }
    }
    assert_eq!(ran, RUN.len());
    assert!(
        unclassified.is_empty(),
        "example commands neither run nor skipped (add them to RUN or SKIP): {unclassified:#?}"
    );
    eprintln!(
        "skipped {} example commands:\n{}",
        skipped.len(),
        skipped.join("\n")
    );
    let _ = std::fs::remove_dir_all(&work);
}
