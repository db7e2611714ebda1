//! Grids cached on disk: solved on first use, then read back, and never trusted unchecked.
//!
//! A grid file (format [`FORMAT_VERSION`]) is a first line `rgfacl-grid <format> fnv1a64=<hex>`,
//! one line of JSON (the [`ValueGrid`] without its values) and the node values as
//! little-endian `f32`. The digest covers everything after the first line (header and values),
//! so a flipped bit, a truncated or an edited file is found on read. A file is also checked
//! against what the caller asked for ([`load_checked`]): the game, the spec, the opponent and
//! the nodes they give (sizes, radii, resolution), and its values must be finite and within
//! their bounds (between the straight-approach bound $(r - d_c)/(V_p + V_e)$, less one sample,
//! and `v_cap`) and a fixed point of the iteration (one sweep leaves them as they are). A regular file that fails any check is solved afresh (one `note:` line on
//! stderr) and replaced; a path that is not a regular file (a folder, a FIFO, a device) is
//! refused without being opened.
//!
//! The file name is a hash of the game, the spec, the opponent, the solver's version
//! ([`SOLVER_VERSION`]) and the file format, so a change in any of them (for example a new
//! default integrator) solves afresh instead of reading a stale grid. Files are written
//! through a temporary file and a rename, and the cache folder is checked writable before any
//! solving starts ([`check_dir`]). A solve stopped by its `progress` callback (Ctrl-C) is an
//! error and writes nothing. The directory is `$RGFACL_CACHE_DIR`, else
//! `$XDG_CACHE_HOME/rgfacl`, else `$HOME/.cache/rgfacl`, with `optimal/` below it.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use crate::grid::PolarGrid;
use crate::solve::{solve, sweep_change, Opponent, SolveError, SolveSpec};
use crate::value::ValueGrid;
use pe_sim::config::{CheckedGameConfig, GameConfig};

/// Bumped whenever the solver's arithmetic changes, so that grids solved by an older solver
/// are solved afresh rather than read (part of every file's key).
pub const SOLVER_VERSION: u32 = 2;

/// The grid file format (the first line of every file, and part of every file's key). Format
/// 1 (no first line, no digest) files are never read: their names differ.
pub const FORMAT_VERSION: u32 = 2;

/// Largest grid file read (bytes).
const MAX_FILE: u64 = 1 << 30;

/// The message of a solve stopped by its `progress` callback (see [`load_or_solve`]).
pub const INTERRUPTED: &str = "interrupted while solving; nothing was written to the cache";

/// Why a grid could not be read, written, solved or cached; every message is one line naming
/// the file or folder.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StoreError {
    /// A path that is not a regular file (a folder, a FIFO, a device).
    #[error("{} is not a regular file (a {kind}); remove it or use another --cache folder", path.display())]
    NotRegular {
        /// The path.
        path: PathBuf,
        /// `folder` or `FIFO, socket or device`.
        kind: &'static str,
    },
    /// Reading failed (or there is no such file).
    #[error("cannot read {}: {message}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        message: String,
    },
    /// The file was read but fails a check (digest, header, nodes, values, fixed point, key).
    #[error("{} is not a usable grid file: {why}", path.display())]
    Unusable {
        /// The file.
        path: PathBuf,
        /// The check that failed.
        why: String,
    },
    /// The cache folder is a file.
    #[error("the cache folder {} is not a folder", path.display())]
    NotAFolder {
        /// The path.
        path: PathBuf,
    },
    /// The cache folder cannot be made.
    #[error("cannot create the cache folder {}: {message}", path.display())]
    CreateFolder {
        /// The folder.
        path: PathBuf,
        /// The system's reason.
        message: String,
    },
    /// The cache folder is not writable.
    #[error("cannot write in the cache folder {}: {message}", path.display())]
    NotWritable {
        /// The folder.
        path: PathBuf,
        /// The system's reason.
        message: String,
    },
    /// Writing the file failed.
    #[error("{0}")]
    Write(String),
    /// The grid could not be solved.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The solve was stopped by its `progress` callback (Ctrl-C); nothing was written.
    #[error("{}", INTERRUPTED)]
    Interrupted,
}

fn read_err(path: &Path, e: impl std::fmt::Display) -> StoreError {
    StoreError::Read {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The default cache directory (see the module docs), or `None` when no variable names one.
pub fn default_dir() -> Option<PathBuf> {
    let env = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    env("RGFACL_CACHE_DIR")
        .or_else(|| env("XDG_CACHE_HOME").map(|p| p.join("rgfacl")))
        .or_else(|| env("HOME").map(|p| p.join(".cache").join("rgfacl")))
        .map(|p| p.join("optimal"))
}

/// FNV-1a, 64 bits, of some bytes.
pub fn fnv_bytes(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

fn fnv(text: &str) -> u64 {
    fnv_bytes(text.as_bytes())
}

fn key(cfg: &GameConfig, spec: &SolveSpec, opponent: Opponent) -> String {
    // Start poses and rewards do not change the value; zero them so that they share a file.
    let mut c = cfg.clone();
    c.pursuer.x = 0.0;
    c.pursuer.y = 0.0;
    c.pursuer.theta = 0.0;
    c.evader.x = 0.0;
    c.evader.y = 0.0;
    c.evader.theta = 0.0;
    c.reward = Default::default();
    c.capture_reward = 0.0;
    serde_json::to_string(&(
        (SOLVER_VERSION, FORMAT_VERSION),
        env!("CARGO_PKG_VERSION"),
        c,
        spec,
        opponent,
    ))
    .expect("plain data serialises")
}

/// The file a grid is cached in, within `dir`.
pub fn path_in(dir: &Path, cfg: &GameConfig, spec: &SolveSpec, opponent: Opponent) -> PathBuf {
    dir.join(format!(
        "{opponent}-{:016x}.grid",
        fnv(&key(cfg, spec, opponent))
    ))
}

/// The first line of a grid file holding `digest`.
fn first_line(digest: u64) -> String {
    format!("rgfacl-grid {FORMAT_VERSION} fnv1a64={digest:016x}\n")
}

/// Writes `grid` to `path` (through a temporary file and a rename), with the digest of its
/// header and values.
pub fn save(grid: &ValueGrid, path: &Path) -> Result<(), StoreError> {
    let mut body = serde_json::to_vec(grid).map_err(|e| StoreError::Write(e.to_string()))?;
    body.push(b'\n');
    body.reserve(grid.values.len() * 4);
    for v in &grid.values {
        body.extend_from_slice(&(*v as f32).to_le_bytes());
    }
    let first = first_line(fnv_bytes(&body));
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| StoreError::CreateFolder {
            path: parent.to_path_buf(),
            message: e.to_string(),
        })?;
    }
    pe_sim::output::write_atomic(path, |w| {
        w.write_all(first.as_bytes())
            .and_then(|_| w.write_all(&body))
            .map_err(|source| pe_sim::output::OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })
    .map_err(|e| StoreError::Write(e.to_string()))
}

/// `Ok(true)` if `path` is a regular file (following symbolic links), `Ok(false)` if nothing
/// is there, and an error naming it if it is anything else (a folder, a FIFO, a device), which
/// is never opened, so never blocks.
pub fn regular_file(path: &Path) -> Result<bool, StoreError> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_file() => Ok(true),
        Ok(m) => Err(StoreError::NotRegular {
            path: path.to_path_buf(),
            kind: if m.is_dir() {
                "folder"
            } else {
                "FIFO, socket or device"
            },
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
        Err(e) => Err(read_err(path, e)),
    }
}

/// Reads a grid written by [`save`] and checks it in itself: the first line and its digest,
/// the header (a valid game and spec, the nodes they give), the number of values, every
/// value finite and within its bounds, and the values a fixed point of the iteration (one
/// sweep changes them by no more than a hundred tolerances, [`sweep_change`]; this costs one
/// sweep, a small part of a solve). Only a regular file is opened.
pub fn load(path: &Path) -> Result<ValueGrid, StoreError> {
    let bad = |why: String| StoreError::Unusable {
        path: path.to_path_buf(),
        why,
    };
    if !regular_file(path)? {
        return Err(read_err(path, "no such file"));
    }
    let f = std::fs::File::open(path).map_err(|e| read_err(path, e))?;
    let meta = f.metadata().map_err(|e| read_err(path, e))?;
    if !meta.is_file() {
        return Err(StoreError::NotRegular {
            path: path.to_path_buf(),
            kind: "FIFO, socket or device",
        });
    }
    if meta.len() > MAX_FILE {
        return Err(bad(format!("{} bytes, more than 1 GiB", meta.len())));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    f.take(MAX_FILE)
        .read_to_end(&mut bytes)
        .map_err(|e| read_err(path, e))?;
    let nl = bytes
        .iter()
        .position(|&b| b == b'\n')
        .ok_or_else(|| bad("no first line".into()))?;
    let (first, body) = bytes.split_at(nl + 1);
    let first =
        std::str::from_utf8(first).map_err(|_| bad("a first line that is not text".into()))?;
    let want = format!("rgfacl-grid {FORMAT_VERSION} fnv1a64=");
    let digest = first
        .strip_prefix(&want)
        .map(str::trim_end)
        .filter(|d| d.len() == 16)
        .and_then(|d| u64::from_str_radix(d, 16).ok())
        .ok_or_else(|| bad(format!("its first line is not `{want}<16 hex digits>`")))?;
    if fnv_bytes(body) != digest {
        return Err(bad(
            "its digest does not match its contents (changed or damaged)".into(),
        ));
    }
    let hl = body
        .iter()
        .position(|&b| b == b'\n')
        .ok_or_else(|| bad("no header line".into()))?;
    let header =
        std::str::from_utf8(&body[..hl]).map_err(|_| bad("a header that is not text".into()))?;
    let mut grid: ValueGrid =
        serde_json::from_str(header).map_err(|e| bad(format!("its header: {e}")))?;
    grid.spec
        .validate(&grid.config)
        .map_err(|e| bad(format!("its spec: {e}")))?;
    let nodes = PolarGrid::new(grid.spec.resolution, grid.config.capture_radius);
    if grid.grid != nodes {
        let show = |g: &PolarGrid| {
            format!(
                "n_r {}, r_min {}, dr0 {}, growth {}, r_max {}, n_bearing {}, n_psi {}",
                g.n_r, g.r_min, g.res.dr0, g.res.growth, g.res.r_max, g.res.n_bearing, g.res.n_psi
            )
        };
        return Err(bad(format!(
            "its nodes ({}) are not those of its spec and game ({})",
            show(&grid.grid),
            show(&nodes)
        )));
    }
    let raw = &body[hl + 1..];
    let n = nodes.len();
    if raw.len() != n * 4 || grid.stats.nodes != n {
        return Err(bad(format!(
            "{} bytes of values, expected {} ({n} nodes)",
            raw.len(),
            n * 4
        )));
    }
    grid.values = raw
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f64)
        .collect();
    check_values(&grid).map_err(|e| bad(e.to_string()))?;
    let change = sweep_change(&grid.config, &grid.spec, grid.opponent, grid.values.clone())
        .map_err(|e| bad(e.to_string()))?;
    let allowed = fixed_point_slack(&grid.spec);
    if change.is_nan() || change > allowed {
        return Err(bad(format!(
            "its values are not the solution of its game (one sweep of the iteration changes \
             them by up to {change:.3e} s, more than {allowed:.0e} s)"
        )));
    }
    Ok(grid)
}

/// How much one sweep may change a solved grid read back: a hundred tolerances, and at least
/// 1 ms (the file's `f32` rounding).
fn fixed_point_slack(spec: &SolveSpec) -> f64 {
    (100.0 * spec.tolerance).max(1e-3)
}

/// A stored value that is not finite or outside its bounds ([`check_values`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("value {value} at node {node} (r = {r:.3} m) is outside [{low:.3}, {high}]")]
struct OutOfBounds {
    /// the value
    value: f64,
    /// its node
    node: usize,
    /// the node's distance (m)
    r: f64,
    /// the lower bound
    low: f64,
    /// the upper bound
    high: f64,
}

/// Every value finite and within its bounds: no less than the straight-approach bound
/// $(r - d_c)/(V_p + V_e)$ less one sample (the robots cannot close faster), no more than
/// `v_cap`.
fn check_values(grid: &ValueGrid) -> Result<(), OutOfBounds> {
    let cfg = &grid.config;
    let g = &grid.grid;
    let per_ring = g.res.n_bearing * g.res.n_psi;
    let closing = cfg.pursuer.speed + cfg.evader.speed;
    for (n, &v) in grid.values.iter().enumerate() {
        let r = g.r(n / per_ring);
        let low = (r - cfg.capture_radius) / closing - cfg.dt - 1e-3;
        if !(v.is_finite() && v >= low.max(0.0) && v <= grid.spec.v_cap) {
            return Err(OutOfBounds {
                value: v,
                node: n,
                r,
                low: low.max(0.0),
                high: grid.spec.v_cap,
            });
        }
    }
    Ok(())
}

/// [`load`], then checked against what the caller asked for: the game (`cfg`, start poses and
/// rewards aside), `spec` and `opponent`.
pub fn load_checked(
    path: &Path,
    cfg: &GameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
) -> Result<ValueGrid, StoreError> {
    let g = load(path)?;
    if key(&g.config, &g.spec, g.opponent) != key(cfg, spec, opponent) {
        return Err(StoreError::Unusable {
            path: path.to_path_buf(),
            why: "it holds another grid (game, spec or opponent)".into(),
        });
    }
    Ok(g)
}

/// `Ok` if `dir` is (or can be made) a folder this process can write in: created if missing,
/// then a file is made and removed there. Called before any solving starts, so that a bad
/// `--cache` is found in a moment, not after minutes of work.
pub fn check_dir(dir: &Path) -> Result<(), StoreError> {
    match std::fs::metadata(dir) {
        Ok(m) if !m.is_dir() => {
            return Err(StoreError::NotAFolder {
                path: dir.to_path_buf(),
            })
        }
        Ok(_) => {}
        Err(_) => std::fs::create_dir_all(dir).map_err(|e| StoreError::CreateFolder {
            path: dir.to_path_buf(),
            message: e.to_string(),
        })?,
    }
    let probe = dir.join(format!(".rgfacl-write-test-{}", std::process::id()));
    std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .open(&probe)
        .map_err(|e| StoreError::NotWritable {
            path: dir.to_path_buf(),
            message: e.to_string(),
        })?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// The grid for (`cfg`, `spec`, `opponent`): read from `dir` if cached there and it passes
/// every check ([`load_checked`]), else solved (with `progress`) and cached. A cached file
/// that fails is solved afresh with one `note:` line on stderr; a path that is not a regular
/// file, or a cache folder that cannot be written, is an error before any solving. A solve
/// that `progress` stops (by returning `false`) is the error [`INTERRUPTED`] and writes
/// nothing. A solved grid's values are rounded to the file's `f32` first, so it is the same
/// grid either way. `Ok((grid, solved_now))`.
pub fn load_or_solve(
    dir: Option<&Path>,
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<(ValueGrid, bool), StoreError> {
    let path = dir.map(|d| path_in(d, cfg, spec, opponent));
    if let (Some(d), Some(p)) = (dir, &path) {
        check_dir(d)?;
        if regular_file(p)? {
            match load_checked(p, cfg, spec, opponent) {
                Ok(g) => return Ok((g, false)),
                Err(e) => eprintln!("note: {e}; solving it afresh"),
            }
        }
    }
    let mut stopped = false;
    let mut g = solve(cfg, spec, opponent, &mut |k, r| {
        let go = progress(k, r);
        stopped |= !go;
        go
    })?;
    if stopped {
        return Err(StoreError::Interrupted);
    }
    // The file keeps f32 values: use the solved grid as it will be read back, so that the
    // first use (solving) and every later one (reading) play the same games, bit for bit.
    for v in &mut g.values {
        *v = *v as f32 as f64;
    }
    if let Some(p) = &path {
        save(&g, p)?;
    }
    Ok((g, true))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{PolarGrid, Resolution};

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

    #[test]
    fn grids_round_trip_and_bad_files_are_refused() {
        let cfg = CheckedGameConfig::default();
        let spec = tiny();
        let mut g = solve(&cfg, &spec, Opponent::Optimal, &mut |_, _| true).unwrap();
        for v in &mut g.values {
            *v = *v as f32 as f64;
        }
        let dir = std::env::temp_dir().join(format!("rgfacl-store-{}", std::process::id()));
        let path = path_in(&dir, &cfg, &spec, Opponent::Optimal);
        save(&g, &path).unwrap();
        let back = load_checked(&path, &cfg, &spec, Opponent::Optimal).unwrap();
        assert_eq!(back.values, g.values);
        assert_eq!(back.grid, g.grid);
        // Asked for another spec: refused.
        let other = SolveSpec {
            tolerance: 2e-3,
            ..spec
        };
        assert!(load_checked(&path, &cfg, &other, Opponent::Optimal)
            .unwrap_err()
            .to_string()
            .contains("another grid"));
        // Another opponent or a moved start pose: another file, or the same one.
        assert_ne!(
            path,
            path_in(
                &dir,
                &cfg,
                &spec,
                Opponent::Law(pe_sim::strategy::Strategy::SimpleEvader)
            )
        );
        let mut moved = GameConfig::clone(&cfg);
        moved.pursuer.x = 3.0;
        assert_eq!(path, path_in(&dir, &moved, &spec, Opponent::Optimal));
        // Values that are not the game's, in a file whose digest is right: refused.
        let grid = PolarGrid::new(spec.resolution, cfg.capture_radius);
        let per_ring = grid.res.n_bearing * grid.res.n_psi;
        let wrong: Vec<f64> = (0..grid.len())
            .map(|i| (grid.r(i / per_ring) + (i % 7) as f64 * 0.125) as f32 as f64)
            .collect();
        let bad = ValueGrid::new(cfg.clone(), spec, Opponent::Optimal, grid, wrong);
        save(&bad, &path).unwrap();
        assert!(load(&path)
            .unwrap_err()
            .to_string()
            .contains("not the solution"));
        // A truncated file is refused with a message.
        save(&g, &path).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() - 3]).unwrap();
        assert!(load(&path).unwrap_err().to_string().contains("digest"));
        std::fs::write(&path, b"not json\n").unwrap();
        assert!(load(&path).unwrap_err().to_string().contains("first line"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
