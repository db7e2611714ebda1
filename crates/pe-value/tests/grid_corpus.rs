//! A corpus of corrupted grid files (issue #27): values changed, bits flipped, header fields
//! edited (with the digest left stale and with it recomputed), truncated, empty, the old format,
//! another grid's file, a FIFO, a folder, a device. None is used: every damaged regular file is
//! refused on read, naming it (one of each kind is also followed through `load_or_solve`:
//! solved afresh, the same values as a clean solve, and replaced), anything else is refused
//! with an error naming it, without being opened; none panics, none blocks. A tiny grid keeps
//! every solve short. `scripts/grid_corpus.py` runs the same kinds of damage through the
//! binary on the `ci` grid.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use pe_sim::config::CheckedGameConfig;
use pe_value::grid::Resolution;
use pe_value::solve::{Opponent, SolveSpec};
use pe_value::store::{fnv_bytes, load_checked, load_or_solve, path_in, StoreError, INTERRUPTED};

fn tiny() -> SolveSpec {
    SolveSpec {
        resolution: Resolution {
            dr0: 0.1,
            growth: 0.2,
            r_max: 1.0,
            n_bearing: 8,
            n_psi: 8,
        },
        tolerance: 1e-3,
        ..SolveSpec::ci()
    }
}

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("grid-corpus-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// `load_or_solve` on another thread; `None` if it has not returned within a minute (a hang:
/// the corpus holds a FIFO, whose opening would block).
fn attempt(d: &Path, spec: SolveSpec) -> Option<Result<(Vec<f64>, bool), String>> {
    let (tx, rx) = mpsc::channel();
    let d = d.to_path_buf();
    std::thread::spawn(move || {
        let cfg = CheckedGameConfig::default();
        let r = std::panic::catch_unwind(|| {
            load_or_solve(Some(&d), &cfg, &spec, Opponent::Optimal, &mut |_, _| true)
                .map(|(g, solved)| (g.values, solved))
                .map_err(|e| e.to_string())
        })
        .unwrap_or_else(|_| Err("PANIC".into()));
        let _ = tx.send(r);
    });
    rx.recv_timeout(Duration::from_secs(60)).ok()
}

/// A grid file's parts: first line, header (JSON), values.
fn parts(bytes: &[u8]) -> (Vec<u8>, serde_json::Value, Vec<f32>) {
    let a = bytes.iter().position(|&b| b == b'\n').unwrap();
    let b = a + 1 + bytes[a + 1..].iter().position(|&b| b == b'\n').unwrap();
    let header = serde_json::from_slice(&bytes[a + 1..b]).unwrap();
    let values = bytes[b + 1..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    (bytes[..=a].to_vec(), header, values)
}

fn join(first: &[u8], header: &serde_json::Value, values: &[f32], redigest: bool) -> Vec<u8> {
    let mut body = serde_json::to_vec(header).unwrap();
    body.push(b'\n');
    for v in values {
        body.extend_from_slice(&v.to_le_bytes());
    }
    let mut out = if redigest {
        format!("rgfacl-grid 2 fnv1a64={:016x}\n", fnv_bytes(&body)).into_bytes()
    } else {
        first.to_vec()
    };
    out.extend_from_slice(&body);
    out
}

type Damage = Box<dyn Fn(&Path)>;

/// An edit of a grid file's header and values.
type Edit = fn(&mut serde_json::Value, &mut Vec<f32>);

#[test]
fn no_corrupted_grid_file_is_used_and_none_panics_or_hangs() {
    let spec = tiny();
    let lower = spec.lower();
    let cfg = CheckedGameConfig::default();
    let clean_dir = dir("clean");
    let (truth, solved) = attempt(&clean_dir, spec).unwrap().unwrap();
    assert!(solved);
    let (other, _) = attempt(&clean_dir, lower).unwrap().unwrap();
    assert_ne!(truth, other);
    let file = path_in(&clean_dir, &cfg, &spec, Opponent::Optimal);
    let raw = std::fs::read(&file).unwrap();
    let other_raw = std::fs::read(path_in(&clean_dir, &cfg, &lower, Opponent::Optimal)).unwrap();
    // Read back unchanged: the same values, not solved again.
    assert_eq!(attempt(&clean_dir, spec), Some(Ok((truth.clone(), false))));

    let edit = |f: Edit, redigest: bool| -> Damage {
        let raw = raw.clone();
        Box::new(move |p: &Path| {
            let (first, mut h, mut v) = parts(&raw);
            f(&mut h, &mut v);
            std::fs::write(p, join(&first, &h, &v, redigest)).unwrap();
        })
    };
    let bytes = |b: Vec<u8>| -> Damage { Box::new(move |p: &Path| std::fs::write(p, &b).unwrap()) };
    let mut regular: Vec<(String, Damage)> = Vec::new();
    for redigest in [false, true] {
        let edits: [(&str, Edit); 11] = [
            ("every value 0.5", |_, v| {
                v.iter_mut().for_each(|x| *x = 0.5)
            }),
            ("sign bits flipped", |_, v| {
                v.iter_mut().for_each(|x| *x = -*x)
            }),
            ("values 1e30", |_, v| v.iter_mut().for_each(|x| *x = 1e30)),
            ("values NaN", |_, v| {
                v.iter_mut().for_each(|x| *x = f32::NAN)
            }),
            ("r_min -5", |h, _| h["grid"]["r_min"] = (-5.0).into()),
            ("n_r 0", |h, _| h["grid"]["n_r"] = 0.into()),
            ("n_r 1", |h, _| h["grid"]["n_r"] = 1.into()),
            ("r_max 30", |h, _| h["grid"]["res"]["r_max"] = 30.0.into()),
            ("n_psi 16", |h, _| h["grid"]["res"]["n_psi"] = 16.into()),
            ("v_cap 0.1", |h, _| h["spec"]["v_cap"] = 0.1.into()),
            ("dt 0.2", |h, _| h["config"]["dt"] = 0.2.into()),
        ];
        for (name, f) in edits {
            let tag = if redigest { " (digest recomputed)" } else { "" };
            regular.push((format!("{name}{tag}"), edit(f, redigest)));
        }
    }
    let header_end = {
        let a = raw.iter().position(|&b| b == b'\n').unwrap();
        a + 1 + raw[a + 1..].iter().position(|&b| b == b'\n').unwrap()
    };
    let first_end = raw.iter().position(|&b| b == b'\n').unwrap() + 1;
    regular.push(("empty".into(), bytes(Vec::new())));
    regular.push((
        "truncated by 3 bytes".into(),
        bytes(raw[..raw.len() - 3].to_vec()),
    ));
    regular.push((
        "truncated to half".into(),
        bytes(raw[..raw.len() / 2].to_vec()),
    ));
    regular.push(("header only".into(), bytes(raw[..=header_end].to_vec())));
    regular.push((
        "4 bytes appended".into(),
        bytes([&raw[..], &[0; 4]].concat()),
    ));
    regular.push(("the old format".into(), bytes(raw[first_end..].to_vec())));
    regular.push(("another grid's file".into(), bytes(other_raw.clone())));
    // Bit flips spread over the whole file (first line, header, values).
    let mut state = 27u64;
    for _ in 0..24 {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let bit = (state >> 33) as usize % (raw.len() * 8);
        let mut b = raw.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        regular.push((format!("bit {bit} flipped"), bytes(b)));
    }

    // Every damaged file is refused on read (none panics); a few of them (one of each kind:
    // a flipped bit, values with a recomputed digest, a truncated file) also go the whole way
    // through `load_or_solve` (each re-solve costs a second or two in a debug build): solved
    // afresh, the clean solve's values, and the file replaced by a good one.
    let mut through_done = [false; 3];
    let through = [
        "bit ",
        "every value 0.5 (digest recomputed)",
        "truncated by 3 bytes",
    ];
    let mut used = Vec::new();
    for (i, (name, damage)) in regular.iter().enumerate() {
        let d = dir(&format!("case{i}"));
        std::fs::create_dir_all(&d).unwrap();
        let p = path_in(&d, &cfg, &spec, Opponent::Optimal);
        damage(&p);
        let read = std::panic::catch_unwind(|| load_checked(&p, &cfg, &spec, Opponent::Optimal));
        match read {
            Err(_) => panic!("{name}: panics"),
            Ok(Ok(_)) => used.push(name.clone()),
            Ok(Err(e)) => assert!(
                e.to_string().contains(&p.display().to_string()),
                "{name}: {e}"
            ),
        }
        let kind = through.iter().position(|t| name.starts_with(t));
        if let Some(k) = kind.filter(|&k| !through_done[k]) {
            match attempt(&d, spec) {
                None => panic!("{name}: hangs"),
                Some(Err(e)) => panic!("{name}: {e}"),
                Some(Ok((values, solved))) => {
                    assert!(solved && values == truth, "{name}: used");
                }
            }
            assert_eq!(
                load_checked(&p, &cfg, &spec, Opponent::Optimal)
                    .map(|g| g.values)
                    .as_ref(),
                Ok(&truth),
                "{name}"
            );
            through_done[k] = true;
        }
        let _ = std::fs::remove_dir_all(&d);
    }
    assert_eq!(through_done, [true; 3]);
    assert!(used.is_empty(), "used: {used:?}");

    // Not regular files: refused, naming the path, without opening (a FIFO would block).
    let mut specials: Vec<(&str, Damage)> = vec![
        (
            "a folder",
            Box::new(|p: &Path| std::fs::create_dir(p).unwrap()),
        ),
        (
            "a device",
            Box::new(|p: &Path| std::os::unix::fs::symlink("/dev/zero", p).unwrap()),
        ),
    ];
    if std::process::Command::new("mkfifo")
        .arg("--version")
        .output()
        .is_ok()
    {
        specials.push((
            "a FIFO",
            Box::new(|p: &Path| {
                assert!(std::process::Command::new("mkfifo")
                    .arg(p)
                    .status()
                    .unwrap()
                    .success())
            }),
        ));
    }
    for (name, damage) in specials {
        let d = dir(&format!("special-{}", name.replace(' ', "-")));
        std::fs::create_dir_all(&d).unwrap();
        let p = path_in(&d, &cfg, &spec, Opponent::Optimal);
        damage(&p);
        let e = attempt(&d, spec)
            .unwrap_or_else(|| panic!("{name}: hangs"))
            .unwrap_err();
        assert!(
            e.contains("not a regular file") && e.contains(&p.display().to_string()),
            "{name}: {e}"
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}

#[test]
fn a_bad_cache_folder_is_refused_before_solving_and_an_interrupted_solve_writes_nothing() {
    let cfg = CheckedGameConfig::default();
    let spec = tiny();
    let base = dir("folders");
    std::fs::create_dir_all(&base).unwrap();
    let file = base.join("a-file");
    std::fs::write(&file, b"x").unwrap();
    for (d, what) in [
        (file.clone(), "is not a folder"),
        (file.join("below"), "cannot create the cache folder"),
        (
            PathBuf::from("/dev/null/x"),
            "cannot create the cache folder",
        ),
    ] {
        let mut sweeps = 0;
        let e = load_or_solve(Some(&d), &cfg, &spec, Opponent::Optimal, &mut |_, _| {
            sweeps += 1;
            true
        })
        .unwrap_err()
        .to_string();
        assert!(e.contains(what), "{}: {e}", d.display());
        assert_eq!(sweeps, 0, "{}: solved before refusing", d.display());
    }
    // Stopped by its progress callback (as Ctrl-C does): an error, and no file.
    let d = base.join("cache");
    let e = load_or_solve(Some(&d), &cfg, &spec, Opponent::Optimal, &mut |k, _| k < 2).unwrap_err();
    assert_eq!(e, StoreError::Interrupted);
    assert_eq!(e.to_string(), INTERRUPTED);
    let left: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
    assert!(left.is_empty(), "{left:?}");
    let _ = std::fs::remove_dir_all(&base);
}
