//! `rgfacl value --game homicidal-chauffeur|guarding-territory`: values as text and JSON; bad
//! input is one `error:` line with exit code 2.

mod common;
use common::{assert_bad_input, rgfacl};

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = rgfacl(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_chauffeur_straight_ahead_is_the_straight_chase() {
    let v = json_of(&[
        "value",
        "--game",
        "homicidal-chauffeur",
        "--pursuer=1,1,1.5707963267948966",
        "--evader=1,3",
        "--level",
        "ci",
        "--json",
    ]);
    // Straight ahead 2 m: (2 - 0.5) / (1 - 0.5) = 3 s.
    let value = v["value"].as_f64().unwrap();
    let err = v["error_bound"].as_f64().unwrap();
    assert!((value - 3.0).abs() <= err, "{v}");
    assert_eq!(v["escapes"], false);
}

#[test]
fn the_territory_closed_form_with_set() {
    let v = json_of(&[
        "value",
        "--game",
        "guarding_territory",
        "--pursuer=-1,0",
        "--evader=-3,0",
        "--set",
        "defender_speed=2",
        "--json",
    ]);
    // Apollonius disc [-5, -7/3] on the axis: 7/3 - 0.5 = 11/6.
    assert!(
        (v["value"].as_f64().unwrap() - 11.0 / 6.0).abs() < 1e-9,
        "{v}"
    );
    let out = rgfacl(&[
        "value",
        "--game",
        "guarding-territory",
        "--pursuer=-1,0",
        "--evader=-3,0",
    ]);
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        "value: 1.500000 m"
    );
}

#[test]
fn bad_input_is_one_error_line() {
    for args in [
        &[
            "value",
            "--game",
            "chess",
            "--pursuer=0,0,0",
            "--evader=1,1",
        ][..],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0",
            "--evader=1,1",
            "--level",
            "ci",
        ],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0,0",
            "--evader=nan,1",
            "--level",
            "ci",
        ],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0,0",
            "--evader=1,1",
            "--level",
            "ci",
            "--set",
            "evader_speed=1",
        ],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0,0",
            "--evader=1,1",
            "--level",
            "ci",
            "--set",
            "pursuer_speed=-1",
        ],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0,0",
            "--evader=30,1",
            "--level",
            "ci",
        ],
        &[
            "value",
            "--game",
            "homicidal-chauffeur",
            "--pursuer=0,0,0",
            "--evader=1,1",
            "--level",
            "7",
        ],
        &[
            "value",
            "--game",
            "guarding-territory",
            "--pursuer=0,0",
            "--evader=0,0",
        ],
        &[
            "value",
            "--game",
            "guarding-territory",
            "--pursuer=0,0",
            "--evader=1,0",
            "--set",
            "spede=1",
        ],
        &[
            "value",
            "--game",
            "guarding-territory",
            "--pursuer=0,0",
            "--evader=1,0",
            "--set",
            "invader_speed=2",
        ],
        &[
            "value",
            "--game",
            "guarding-territory",
            "--pursuer=0,0",
            "--evader=1,0",
            "--level",
            "ci",
        ],
        &["value", "--pursuer=0,0,0", "--evader=1,0,0", "--set", "x=1"],
    ] {
        assert_bad_input(args);
    }
}

#[test]
fn a_tiny_suite_writes_its_table() {
    let out_md = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("suite-table.md");
    let out = rgfacl(&[
        "suite",
        "--trials",
        "2",
        "--episodes",
        "1",
        "--eval-starts",
        "1",
        "--quiet",
        "--out",
        out_md.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8(out.stdout).unwrap();
    let written = std::fs::read_to_string(&out_md).unwrap();
    assert_eq!(printed, written);
    // A header, its rule, 3 learners and 2 reference players for 2 games x 2 roles.
    assert_eq!(written.lines().count(), 22, "{written}");
    assert!(written.contains("| guarding_territory | defender | optimal |"));
    assert_bad_input(&["suite", "--trials", "1"]);
    assert_bad_input(&["suite", "--level", "7", "--trials", "2"]);
}
