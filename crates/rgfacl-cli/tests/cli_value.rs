//! `rgfacl value`: the game's value on the small test grid as JSON; bad input is one `error:`
//! line with exit code 2.

use std::path::Path;

mod common;
use common::{assert_bad_input, rgfacl};

fn cache() -> String {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli-value-grids")
        .join("optimal") // as RGFACL_CACHE_DIR=.../cli-value-grids gives (doc_examples.rs)
        .display()
        .to_string()
}

#[test]
fn value_prints_json_at_least_the_straight_chase_bound() {
    let c = cache();
    let out = rgfacl(&[
        "value",
        "--pursuer=0,0,0",
        "--evader=2,0,0",
        "--level",
        "ci",
        "--json",
        "--quiet",
        "--cache",
        &c,
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let value = v["value"].as_f64().unwrap();
    assert!((1.9..=2.25).contains(&value), "{v}");
    assert_eq!(v["straight_chase_bound"].as_f64(), Some(1.9));
    assert_eq!(v["level"], "ci");
}

#[test]
fn bad_value_input_is_one_error_line() {
    let c = cache();
    for (p, e, level) in [
        ("0,0", "1,0,0", "ci"),
        ("0,0,0,0", "1,0,0", "ci"),
        ("nan,0,0", "1,0,0", "ci"),
        ("0,0,0", "inf,0,0", "ci"),
        ("0,0,0", "a,b,c", "ci"),
        ("0,0,0", "2e4,0,0", "ci"),
        ("0,0,0", "3.5,0,0", "ci"),
        ("0,0,0", "1,0,0", "3"),
        ("0,0,0", "1,0,0", "-1"),
    ] {
        let pursuer = format!("--pursuer={p}");
        let evader = format!("--evader={e}");
        let line = assert_bad_input(&[
            "value", &pursuer, &evader, "--level", level, "--quiet", "--cache", &c,
        ]);
        assert!(!line.contains("panick"), "{line}");
    }
    assert_bad_input(&["value", "--pursuer=0,0,0"]);
}
