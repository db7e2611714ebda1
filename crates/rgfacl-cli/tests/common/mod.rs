//! Helpers shared by the command-line tests.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs the built `rgfacl` binary, with `RAYON_NUM_THREADS` set to `threads` (or unset).
pub fn rgfacl_env(args: &[&str], threads: Option<&str>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_rgfacl"));
    cmd.args(args);
    match threads {
        Some(n) => cmd.env("RAYON_NUM_THREADS", n),
        None => cmd.env_remove("RAYON_NUM_THREADS"),
    };
    cmd.output().expect("the rgfacl binary runs")
}

/// Runs the built `rgfacl` binary.
pub fn rgfacl(args: &[&str]) -> Output {
    rgfacl_env(args, None)
}

/// Bad input: exit code 2, nothing on stdout, one `error: ...` line on stderr, no panic.
#[track_caller]
pub fn assert_bad_input(args: &[&str]) -> String {
    let out = rgfacl(args);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?}: stderr {stderr:?}");
    assert!(
        out.stdout.is_empty(),
        "{args:?}: stdout {:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr:?}");
    assert!(
        stderr.ends_with('\n') && stderr.lines().count() == 1,
        "{args:?}: {stderr:?}"
    );
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr:?}");
    stderr
}

/// Whether process `pid` catches signal number `sig` yet (its handler is installed), from
/// /proc (`false` where there is no /proc).
#[allow(dead_code)] // not every test binary sends signals
pub fn catches_signal(pid: u32, sig: u32) -> bool {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("SigCgt:"))
        .and_then(|m| u64::from_str_radix(m.trim(), 16).ok())
        .is_some_and(|m| m & (1 << (sig - 1)) != 0)
}
