//! Writing result files atomically: a temporary file in the target's directory, then a rename.
//!
//! A failure at any point (bad directory, full disk, serialisation error) leaves no half-written
//! file and never touches an existing file at the target path.

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use serde::Serialize;

/// Why an output file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The file system refused.
    #[error("cannot write `{}`: {source}", path.display())]
    Io {
        /// The target path.
        path: PathBuf,
        /// The underlying error.
        source: io::Error,
    },
    /// The target path has no file name (e.g. it ends in `/` or is `..`).
    #[error("cannot write `{}`: not a file path", path.display())]
    NotAFile {
        /// The target path.
        path: PathBuf,
    },
    /// A row could not be encoded as CSV.
    #[error("cannot write CSV `{}`: {source}", path.display())]
    Csv {
        /// The target path.
        path: PathBuf,
        /// The underlying error.
        source: csv::Error,
    },
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes `path` by calling `fill` on a buffered temporary file next to it, syncing it and renaming
/// it over `path`. On any error the temporary file is removed and `path` is left as it was.
pub fn write_atomic<F>(path: &Path, fill: F) -> Result<(), OutputError>
where
    F: FnOnce(&mut BufWriter<File>) -> Result<(), OutputError>,
{
    let name = path.file_name().ok_or_else(|| OutputError::NotAFile {
        path: path.to_path_buf(),
    })?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let io_err = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    let tmp = dir.join(format!(
        ".{}.tmp-{}-{}",
        name.to_string_lossy(),
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let file = OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&tmp)
        .map_err(io_err)?;
    let result = (|| {
        let mut w = BufWriter::new(file);
        fill(&mut w)?;
        let file = w.into_inner().map_err(|e| io_err(e.into_error()))?;
        file.sync_all().map_err(io_err)?;
        drop(file);
        fs::rename(&tmp, path).map_err(io_err)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Writes `rows` as CSV with a header row (the field names) to `path`, atomically.
pub fn write_csv_atomic<'a, T, I>(path: &Path, rows: I) -> Result<(), OutputError>
where
    T: Serialize + 'a,
    I: IntoIterator<Item = &'a T>,
{
    write_atomic(path, |w| {
        let csv_err = |source| OutputError::Csv {
            path: path.to_path_buf(),
            source,
        };
        let mut csv = csv::Writer::from_writer(w);
        for row in rows {
            csv.serialize(row).map_err(csv_err)?;
        }
        csv.flush().map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        })
    })
}

/// Writes `text` to `path`, atomically.
pub fn write_text_atomic(path: &Path, text: &str) -> Result<(), OutputError> {
    write_atomic(path, |w| {
        w.write_all(text.as_bytes())
            .map_err(|source| OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })
}

/// Writes `value` as pretty JSON (with a final newline) to `path`, atomically.
pub fn write_json_atomic<T: Serialize + ?Sized>(path: &Path, value: &T) -> Result<(), OutputError> {
    write_atomic(path, |w| {
        serde_json::to_writer_pretty(&mut *w, value).map_err(|e| OutputError::Io {
            path: path.to_path_buf(),
            source: e.into(),
        })?;
        w.write_all(b"\n").map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::play::PathRow;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("pe-sim-output-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn row(t: f64) -> PathRow {
        PathRow {
            t,
            x_p: 0.0,
            y_p: 0.0,
            theta_p: 0.0,
            x_e: 1.0,
            y_e: 2.0,
            theta_e: 0.5,
            d: 5f64.sqrt(),
        }
    }

    #[test]
    fn csv_has_header_and_rows_and_no_leftovers() {
        let dir = scratch("csv");
        let path = dir.join("path.csv");
        write_csv_atomic(&path, &[row(0.0), row(0.05)]).unwrap();
        let text = fs::read_to_string(&path).unwrap();
        let lines: Vec<_> = text.lines().collect();
        assert_eq!(lines[0], "t,x_p,y_p,theta_p,x_e,y_e,theta_e,d");
        assert_eq!(lines.len(), 3);
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            1,
            "temporary file left behind"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn failure_keeps_the_existing_file() {
        let dir = scratch("keep");
        let path = dir.join("path.csv");
        fs::write(&path, "precious\n").unwrap();
        let err = write_atomic(&path, |w| {
            w.write_all(b"half").unwrap();
            Err(OutputError::NotAFile { path: path.clone() })
        });
        assert!(err.is_err());
        assert_eq!(fs::read_to_string(&path).unwrap(), "precious\n");
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            1,
            "temporary file left behind"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn missing_directory_is_an_error_naming_the_path() {
        let dir = scratch("missing");
        let path = dir.join("no/such/dir/path.csv");
        let msg = write_csv_atomic(&path, &[row(0.0)])
            .unwrap_err()
            .to_string();
        assert!(msg.contains("no/such/dir/path.csv"), "{msg}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn json_round_trips() {
        let dir = scratch("json");
        let path = dir.join("r.json");
        write_json_atomic(&path, &row(1.0)).unwrap();
        let back: PathRow = serde_json::from_str(&fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(back, row(1.0));
        fs::remove_dir_all(&dir).unwrap();
    }
}
