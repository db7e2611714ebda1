//! Grids cached on disk: solved on first use, then read back.
//!
//! A grid file is one line of JSON (the [`ValueGrid`] without its values) followed by the node
//! values as little-endian `f32`. The file name is a hash of the game, the spec, the
//! opponent and the solver's version ([`SOLVER_VERSION`]), so a change in any of them (for example a new default integrator) solves afresh
//! instead of reading a stale grid. The directory is `$RGFACL_CACHE_DIR`, else
//! `$XDG_CACHE_HOME/rgfacl`, else `$HOME/.cache/rgfacl`, with `optimal/` below it.

use std::io::{BufRead, Read, Write};
use std::path::{Path, PathBuf};

use super::solve::{solve, Opponent, SolveSpec};
use super::value::ValueGrid;
use crate::config::{CheckedGameConfig, GameConfig};

/// Bumped whenever the solver's arithmetic changes, so that grids solved by an older solver
/// are solved afresh rather than read (part of every file's key).
pub const SOLVER_VERSION: u32 = 2;

/// Largest grid file read (bytes).
const MAX_FILE: u64 = 1 << 30;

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

/// FNV-1a, 64 bits.
fn fnv(text: &str) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for b in text.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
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
    serde_json::to_string(&(SOLVER_VERSION, env!("CARGO_PKG_VERSION"), c, spec, opponent))
        .expect("plain data serialises")
}

/// The file a grid is cached in, within `dir`.
pub fn path_in(dir: &Path, cfg: &GameConfig, spec: &SolveSpec, opponent: Opponent) -> PathBuf {
    dir.join(format!(
        "{opponent}-{:016x}.grid",
        fnv(&key(cfg, spec, opponent))
    ))
}

/// Writes `grid` to `path` (through a temporary file and a rename).
pub fn save(grid: &ValueGrid, path: &Path) -> Result<(), String> {
    let mut bytes = serde_json::to_vec(grid).map_err(|e| e.to_string())?;
    bytes.push(b'\n');
    bytes.reserve(grid.values.len() * 4);
    for v in &grid.values {
        bytes.extend_from_slice(&(*v as f32).to_le_bytes());
    }
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent)
            .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    }
    crate::output::write_atomic(path, |w| {
        w.write_all(&bytes)
            .map_err(|source| crate::output::OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })
    .map_err(|e| e.to_string())
}

/// Reads a grid written by [`save`].
pub fn load(path: &Path) -> Result<ValueGrid, String> {
    let f =
        std::fs::File::open(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut r = std::io::BufReader::new(f.take(MAX_FILE));
    let mut header = String::new();
    r.read_line(&mut header)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut grid: ValueGrid = serde_json::from_str(header.trim_end())
        .map_err(|e| format!("{} is not a grid file: {e}", path.display()))?;
    let n = grid.grid.len();
    let mut raw = Vec::new();
    r.read_to_end(&mut raw)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if raw.len() != n * 4 {
        return Err(format!(
            "{} holds {} bytes of values, expected {}",
            path.display(),
            raw.len(),
            n * 4
        ));
    }
    grid.values = raw
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f64)
        .collect();
    if grid.values.iter().any(|v| !v.is_finite()) {
        return Err(format!("{} holds a non-finite value", path.display()));
    }
    Ok(grid)
}

/// The grid for (`cfg`, `spec`, `opponent`): read from `dir` if cached there, else solved (with
/// `progress`) and cached. A solved grid's values are rounded to the file's `f32` first, so it
/// is the same grid either way. `Ok((grid, solved_now))`.
pub fn load_or_solve(
    dir: Option<&Path>,
    cfg: &CheckedGameConfig,
    spec: &SolveSpec,
    opponent: Opponent,
    progress: &mut dyn FnMut(usize, f64) -> bool,
) -> Result<(ValueGrid, bool), String> {
    let path = dir.map(|d| path_in(d, cfg, spec, opponent));
    if let Some(p) = &path {
        if p.exists() {
            if let Ok(g) = load(p) {
                if key(&g.config, &g.spec, g.opponent) == key(cfg, spec, opponent) {
                    return Ok((g, false));
                }
            }
        }
    }
    let mut g = solve(cfg, spec, opponent, progress)?;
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
    use crate::optimal::grid::PolarGrid;

    #[test]
    fn grids_round_trip_and_bad_files_are_refused() {
        let cfg = CheckedGameConfig::default();
        let spec = SolveSpec::ci();
        let grid = PolarGrid::new(spec.resolution, cfg.capture_radius);
        let values: Vec<f64> = (0..grid.len()).map(|i| (i % 977) as f64 * 0.25).collect();
        let g = ValueGrid::new(cfg.clone(), spec, Opponent::Optimal, grid, values.clone());
        let dir = std::env::temp_dir().join(format!("rgfacl-store-{}", std::process::id()));
        let path = path_in(&dir, &cfg, &spec, Opponent::Optimal);
        save(&g, &path).unwrap();
        let back = load(&path).unwrap();
        assert_eq!(back.values, values);
        assert_eq!(back.grid, g.grid);
        // Another opponent or a moved start pose: another file, or the same one.
        assert_ne!(
            path,
            path_in(
                &dir,
                &cfg,
                &spec,
                Opponent::Law(crate::strategy::Strategy::SimpleEvader)
            )
        );
        let mut moved = GameConfig::clone(&cfg);
        moved.pursuer.x = 3.0;
        assert_eq!(path, path_in(&dir, &moved, &spec, Opponent::Optimal));
        // A truncated file is refused with a message.
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() - 3]).unwrap();
        assert!(load(&path).unwrap_err().contains("bytes of values"));
        std::fs::write(&path, b"not json\n").unwrap();
        assert!(load(&path).unwrap_err().contains("not a grid file"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
