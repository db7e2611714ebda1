//! The run folder, written atomically file by file with [`pe_sim::output`]:
//!
//! | file | what |
//! | --- | --- |
//! | `config.toml` | first: the full resolved [`RunConfig`], after a comment header saying how to rerun it |
//! | `controllers/<algo>_trial<NN>.json` | the trained controllers ([`super::Checkpoint`]) |
//! | `curves.csv` | one row per training episode ([`super::CurveRow`]) |
//! | `trials.csv` | one row per evaluation game ([`super::GameRow`], the columns of a sweep's `games.csv`) |
//! | `learned_path_trial<NN>.csv`, `classical_path.csv` | figures: the paths ([`pe_sim::play::PathRow`]) |
//! | `result.json` | last: the result `--json` prints |
//! | `REPORT.md` | `reproduce --all`: every table and figure, ours beside the paper's |
//! | `timings.json` | `reproduce --all`: wall time and thread count, the one file that varies run to run |
//!
//! Everything but `timings.json` is a function of the command, the configuration and the
//! seed: the same bytes whatever the number of threads.

use std::fmt::Write as _;
use std::path::Path;

use fuzzy_core::Algorithm;
use serde::Serialize;

use super::catalogue::Experiment;
use super::error::ExperimentError;
use super::records::Records;
use super::report::report_markdown;
use super::results::{AllResult, FigureRun, TableRun};
use crate::reproduce::RunOptions;
use crate::run_config::RunConfig;
use crate::train::TrainPlan;
use pe_sim::output::{write_csv_atomic, write_json_atomic, write_text_atomic};
use pe_sim::paper::PaperGame;

/// What the header of `config.toml` says about the run.
pub(crate) struct Header {
    command: &'static str,
    experiment: String,
    rerun: String,
    algorithms: Vec<Algorithm>,
    game: PaperGame,
    episodes: usize,
    steps: usize,
    trials: usize,
    seed: u64,
}

impl Header {
    pub(crate) fn train(plan: &TrainPlan) -> Header {
        let s = &plan.spec;
        Header {
            command: "train",
            experiment: format!("game{}__{}__seed{}", s.game(), s.algorithm(), plan.seed),
            rerun: plan.rerun(),
            algorithms: vec![s.algorithm()],
            game: s.game(),
            episodes: s.episodes(),
            steps: s.steps(),
            trials: plan.trials,
            seed: plan.seed,
        }
    }

    pub(crate) fn experiment(e: &Experiment, opts: &RunOptions) -> Header {
        let (flag, number, game, algorithms, (episodes, steps, trials)) = match e {
            Experiment::Table(t) => (
                "table",
                t.number,
                t.game,
                t.learners.to_vec(),
                opts.resolve(t.episodes, t.steps, t.trials),
            ),
            Experiment::Figure(f) => (
                "figure",
                f.number,
                PaperGame::Three,
                vec![f.algorithm],
                opts.resolve(f.episodes, f.steps, f.trials),
            ),
        };
        Header {
            command: "reproduce",
            experiment: e.name(),
            rerun: format!(
                "rgfacl reproduce --{flag} {number} --trials {trials} --seed {}{}",
                opts.seed,
                opts.override_flags()
            ),
            algorithms,
            game,
            episodes,
            steps,
            trials,
            seed: opts.seed,
        }
    }
}

fn create_dir(dir: &Path) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(dir).map_err(|source| ExperimentError::CreateDir {
        path: dir.to_path_buf(),
        source,
    })
}

/// `config.toml`: a comment header (how to rerun, command, algorithms, game, episodes, steps,
/// trials, seed), then the full resolved configuration, which `--config` reads back.
pub(crate) fn write_config(dir: &Path, h: &Header, cfg: &RunConfig) -> Result<(), ExperimentError> {
    let body = cfg.to_toml_string()?;
    create_dir(dir)?;
    let mut text = String::new();
    let algos: Vec<String> = h.algorithms.iter().map(|a| format!("\"{a}\"")).collect();
    let _ = writeln!(
        text,
        "# Resolved configuration of an rgfacl run (Awheda & Schwartz 2017 reproduction).\n\
         # Rerun: {} --config config.toml\n\
         # command = \"{}\"\n\
         # experiment = \"{}\"\n\
         # algorithms = [{}]\n\
         # game = {}\n\
         # episodes = {}\n\
         # steps = {}\n\
         # trials = {}\n\
         # seed = {}\n",
        h.rerun,
        h.command,
        h.experiment,
        algos.join(", "),
        h.game,
        h.episodes,
        h.steps,
        h.trials,
        h.seed
    );
    text.push_str(&body);
    if !text.ends_with('\n') {
        text.push('\n');
    }
    Ok(write_text_atomic(&dir.join("config.toml"), &text)?)
}

fn write_records(dir: &Path, rec: &Records) -> Result<(), ExperimentError> {
    let cdir = dir.join("controllers");
    create_dir(&cdir)?;
    for c in &rec.checkpoints {
        write_json_atomic(&cdir.join(c.file_name()), c)?;
    }
    write_csv_atomic(&dir.join("curves.csv"), &rec.curves)?;
    write_csv_atomic(&dir.join("trials.csv"), &rec.trials)?;
    Ok(())
}

/// A table's (or `train`'s) records, then `result.json`.
pub(crate) fn write_table_run(dir: &Path, run: &TableRun) -> Result<(), ExperimentError> {
    write_records(dir, &run.records)?;
    write_json_atomic(&dir.join("result.json"), &run.result)?;
    Ok(())
}

/// A figure's records and paths, then `result.json`.
pub(crate) fn write_figure_run(dir: &Path, run: &FigureRun) -> Result<(), ExperimentError> {
    write_records(dir, &run.records)?;
    for (t, path) in run.learned_paths.iter().enumerate() {
        write_csv_atomic(&dir.join(format!("learned_path_trial{t:02}.csv")), path)?;
    }
    write_csv_atomic(&dir.join("classical_path.csv"), &run.classical_path)?;
    write_json_atomic(&dir.join("result.json"), &run.result)?;
    Ok(())
}

/// `REPORT.md` of `reproduce --all`.
pub(crate) fn write_report(
    dir: &Path,
    all: &AllResult,
    opts: &RunOptions,
) -> Result<(), ExperimentError> {
    Ok(write_text_atomic(
        &dir.join("REPORT.md"),
        &report_markdown(all, opts)?,
    )?)
}

/// What `timings.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timings {
    /// Worker threads (rayon's pool).
    pub threads: usize,
    /// Wall time of the whole run (s).
    pub wall_seconds: f64,
}

/// `timings.json`: the one file of a run folder that varies from run to run.
pub fn write_timings(dir: &Path, t: &Timings) -> Result<(), ExperimentError> {
    write_json_atomic(&dir.join("timings.json"), t)?;
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// The manifest, the folder policy and the finished trials of an unfinished run
// ---------------------------------------------------------------------------------------------

/// The format of `manifest.json` (and of the trial files of `.partial/`); a folder written
/// with another format is not resumed.
pub const MANIFEST_FORMAT: u32 = 1;

/// `manifest.json`: written first with `status = "running"`, rewritten last with `"complete"`.
/// Two runs are the same run when everything but `status` is equal.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Manifest {
    /// [`MANIFEST_FORMAT`].
    pub format: u32,
    /// `running` until the run has written everything, then `complete`.
    pub status: String,
    /// The version of rgfacl that wrote the folder.
    pub version: String,
    /// The command that reruns this run (without `--config`).
    pub command: String,
    /// The run seed.
    pub seed: u64,
    /// The full resolved configuration.
    pub config: serde_json::Value,
}

impl Manifest {
    fn new(command: String, seed: u64, cfg: &RunConfig) -> Result<Manifest, ExperimentError> {
        let config = serde_json::to_value(cfg).map_err(|e| ExperimentError::Invalid {
            what: "config",
            expected: "a configuration that can be written as JSON",
            found: e.to_string(),
        })?;
        Ok(Manifest {
            format: MANIFEST_FORMAT,
            status: STATUS_RUNNING.into(),
            version: env!("CARGO_PKG_VERSION").into(),
            command,
            seed,
            config,
        })
    }

    /// A sweep's manifest: its configuration is the resolved grid (as JSON), which names
    /// every point's configuration, the trials and the seed.
    pub(crate) fn sweep(command: String, seed: u64, grid: serde_json::Value) -> Manifest {
        Manifest {
            format: MANIFEST_FORMAT,
            status: STATUS_RUNNING.into(),
            version: env!("CARGO_PKG_VERSION").into(),
            command,
            seed,
            config: grid,
        }
    }

    pub(crate) fn train(plan: &TrainPlan) -> Result<Manifest, ExperimentError> {
        Manifest::new(plan.rerun(), plan.seed, plan.spec.config())
    }

    pub(crate) fn experiment(
        e: &Experiment,
        opts: &RunOptions,
    ) -> Result<Manifest, ExperimentError> {
        let h = Header::experiment(e, opts);
        Manifest::new(h.rerun, opts.seed, &opts.config)
    }

    pub(crate) fn all(opts: &RunOptions) -> Result<Manifest, ExperimentError> {
        let mut command = format!("rgfacl reproduce --all --seed {}", opts.seed);
        if let Some(t) = opts.trials {
            let _ = write!(command, " --trials {t}");
        }
        command.push_str(&opts.override_flags());
        Manifest::new(command, opts.seed, &opts.config)
    }

    /// The digest of the manifest with its status aside: the same for every attempt at a run.
    pub(crate) fn digest(&self) -> String {
        let mut m = self.clone();
        m.status = String::new();
        digest_of(&m)
    }

    /// What differs from `other`, ignoring `status`; empty for the same run.
    fn differences(&self, other: &Manifest) -> Vec<&'static str> {
        let mut d = Vec::new();
        if self.format != other.format {
            d.push("format");
        }
        if self.version != other.version {
            d.push("version");
        }
        if self.command != other.command {
            d.push("command");
        }
        if self.seed != other.seed {
            d.push("seed");
        }
        if self.config != other.config {
            d.push("config");
        }
        d
    }
}

const STATUS_RUNNING: &str = "running";
const STATUS_COMPLETE: &str = "complete";
const MANIFEST: &str = "manifest.json";
/// Where an unfinished run keeps its finished trials; removed when the run completes.
pub const PARTIAL_DIR: &str = ".partial";

/// A finished trial of an unfinished run, `.partial/<unit>.json`: what it learned and its
/// learning curve (its evaluation games are replayed from the controllers on resume).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub(crate) struct TrialUnit {
    pub(crate) format: u32,
    /// What the record is of: checked against its file name, the run's manifest and the trial
    /// the run expects there before it is resumed (a record without one is refused).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) key: Option<UnitKey>,
    pub(crate) checkpoint: super::records::Checkpoint,
    pub(crate) curve: Vec<super::records::CurveRow>,
}

/// The key a trial record holds: the unit it is (its file name, point, learner, trial, seed),
/// a digest of its resolved configuration and of the run's manifest.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct UnitKey {
    /// The file's name in `.partial/`, without `.json`.
    pub(crate) name: String,
    /// The work it belongs to (`pointNNNN` in a sweep, the experiment's name; empty for
    /// `train`).
    pub(crate) point: String,
    /// The learner.
    pub(crate) algorithm: fuzzy_core::Algorithm,
    /// The trial index.
    pub(crate) trial: usize,
    /// The run seed.
    pub(crate) seed: u64,
    /// FNV-1a 64 (hex) of the trial's resolved run configuration as JSON.
    pub(crate) config: String,
    /// FNV-1a 64 (hex) of the run's manifest (its status aside), set when recorded in a
    /// folder.
    pub(crate) manifest: Option<String>,
}

/// FNV-1a 64 of a value's JSON, as 16 hex digits.
pub(crate) fn digest_of<T: Serialize>(v: &T) -> String {
    let text = serde_json::to_string(v).unwrap_or_default();
    format!("{:016x}", pe_value::store::fnv_bytes(text.as_bytes()))
}

/// A trial's identity as a record shows it: learner, game, trial, seed, episodes, steps.
pub(crate) type TrialId = (Algorithm, PaperGame, usize, u64, usize, usize);

/// Why a trial file (or a Ray worker's trial) is not the trial a run expects there.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum UnitError {
    /// Not JSON of a trial unit (serde's message).
    #[error("{message}")]
    Json {
        /// serde's message
        message: String,
    },
    /// A trial file of `.partial/` without a key.
    #[error("it holds no key (point, learner, trial, seed, configuration), so it cannot be trusted as this trial; remove it to train the trial again")]
    Unkeyed,
    /// A trial file whose key names another file.
    #[error("it is the record of `{found}`, not of `{key}` (files renamed or copied?); remove it to train the trial again")]
    Renamed {
        /// the name its key holds
        found: String,
        /// the file's name
        key: String,
    },
    /// A trial file recorded for another run.
    #[error("it was recorded for another run (its manifest digest differs); remove it to train the trial again")]
    OtherRun,
    /// A trial file format other than [`MANIFEST_FORMAT`].
    #[error("trial file format {found} (this rgfacl writes {MANIFEST_FORMAT})")]
    Format {
        /// the format found
        found: u32,
    },
    /// A record of another trial.
    #[error(
        "it is {} trial {} of game {} (seed {}, {} x {}), expected {} trial {} of game {} (seed {}, {} x {})",
        .got.0, .got.2, .got.1, .got.3, .got.4, .got.5,
        .want.0, .want.2, .want.1, .want.3, .want.4, .want.5
    )]
    OtherTrial {
        /// what the record is
        got: TrialId,
        /// what the run expects
        want: TrialId,
    },
    /// A record whose key is not the expected one.
    #[error(
        "its key ({} trial {} of `{}`, seed {}, configuration {}) is not that of {} trial {} of `{}` (seed {}, configuration {})",
        .found.algorithm, .found.trial, .found.point, .found.seed, .found.config,
        .want.algorithm, .want.trial, .want.point, .want.seed, .want.config
    )]
    OtherKey {
        /// the key the record holds
        found: Box<UnitKey>,
        /// the key expected
        want: Box<UnitKey>,
    },
    /// A record without a key.
    #[error("it holds no key")]
    NoKey,
    /// A record whose controllers are not valid.
    #[error(transparent)]
    Checkpoint(#[from] super::records::CheckpointError),
}

impl TrialUnit {
    /// Parse a trial file's (or a Ray worker's) JSON text.
    pub(crate) fn from_json(text: &str) -> Result<TrialUnit, UnitError> {
        serde_json::from_str(text).map_err(|e| UnitError::Json {
            message: e.to_string(),
        })
    }

    /// The JSON text of a trial file.
    pub(crate) fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

/// An output folder opened for a run: the manifest is written, the policy applied.
#[derive(Debug)]
pub struct RunFolder {
    dir: std::path::PathBuf,
    manifest: Manifest,
}

fn dir_entries(dir: &Path) -> Result<Vec<std::path::PathBuf>, ExperimentError> {
    let rd = std::fs::read_dir(dir).map_err(|source| ExperimentError::Read {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut v = Vec::new();
    for e in rd {
        let e = e.map_err(|source| ExperimentError::Read {
            path: dir.to_path_buf(),
            source,
        })?;
        v.push(e.path());
    }
    Ok(v)
}

fn read_manifest(dir: &Path) -> Option<Manifest> {
    let text = std::fs::read_to_string(dir.join(MANIFEST)).ok()?;
    serde_json::from_str(&text).ok()
}

fn remove_path(p: &Path) -> Result<(), ExperimentError> {
    let r = if p.is_dir() && !p.is_symlink() {
        std::fs::remove_dir_all(p)
    } else {
        std::fs::remove_file(p)
    };
    r.map_err(|source| ExperimentError::Clear {
        path: p.to_path_buf(),
        source,
    })
}

/// Empty `dir` (its contents, not `dir` itself); refuses a folder that holds the working
/// directory.
fn clear_dir(dir: &Path) -> Result<(), ExperimentError> {
    if let (Ok(d), Ok(cwd)) = (dir.canonicalize(), std::env::current_dir()) {
        if cwd.starts_with(&d) {
            return Err(ExperimentError::FolderInUse {
                path: dir.to_path_buf(),
                why: "it holds the working directory; --force will not clear it",
            });
        }
    }
    for p in dir_entries(dir)? {
        remove_path(&p)?;
    }
    Ok(())
}

/// Remove the temporary files a killed writer can leave (`.<name>.tmp-<pid>-<n>`), anywhere
/// under `dir`.
fn remove_temporaries(dir: &Path) -> Result<(), ExperimentError> {
    for p in dir_entries(dir)? {
        let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
        if p.is_dir() && !p.is_symlink() {
            remove_temporaries(&p)?;
        } else if name.is_some_and(|n| n.starts_with('.') && n.contains(".tmp-")) {
            remove_path(&p)?;
        }
    }
    Ok(())
}

/// `Ok` if the folder's manifest `old` is of the run `manifest` describes (everything but the
/// status equal); else the error naming what differs.
fn same_run(dir: &Path, old: &Manifest, manifest: &Manifest) -> Result<(), ExperimentError> {
    let diff = old.differences(manifest);
    if diff.is_empty() {
        Ok(())
    } else {
        Err(ExperimentError::ResumeMismatch {
            path: dir.to_path_buf(),
            fields: diff.join(", "),
            was: old.command.clone(),
        })
    }
}

impl RunFolder {
    /// Open `dir` for the run `manifest` describes under `mode`, then write the manifest
    /// (`status = "running"`). Nothing is written when the folder is refused.
    pub(crate) fn open(
        dir: &Path,
        manifest: Manifest,
        mode: crate::control::FolderMode,
    ) -> Result<RunFolder, ExperimentError> {
        use crate::control::FolderMode;
        let exists = dir.is_dir();
        if dir.exists() && !exists {
            return Err(ExperimentError::FolderInUse {
                path: dir.to_path_buf(),
                why: "it is a file, not a folder",
            });
        }
        let empty = !exists || dir_entries(dir)?.is_empty();
        let old = if exists { read_manifest(dir) } else { None };
        match mode {
            FolderMode::Resume => {
                let Some(old) = old else {
                    return Err(ExperimentError::FolderInUse {
                        path: dir.to_path_buf(),
                        why: "it holds no manifest.json of an rgfacl run, so there is nothing to resume",
                    });
                };
                same_run(dir, &old, &manifest)?;
                remove_temporaries(dir)?;
                if old.status == STATUS_COMPLETE {
                    let partial = dir.join(PARTIAL_DIR);
                    if partial.exists() {
                        remove_path(&partial)?;
                    }
                    return Err(ExperimentError::AlreadyComplete {
                        path: dir.to_path_buf(),
                    });
                }
            }
            FolderMode::Force => {
                // Only a folder of an rgfacl run (its manifest) or an empty one is cleared:
                // --force never deletes a folder of other files.
                if exists && !empty && old.is_none() {
                    return Err(ExperimentError::FolderInUse {
                        path: dir.to_path_buf(),
                        why: "it holds files but no manifest.json of an rgfacl run, and --force \
                              clears only a run folder or an empty one; remove its files \
                              yourself or use another --out",
                    });
                }
                if exists {
                    clear_dir(dir)?;
                }
            }
            FolderMode::New => {
                let same = old
                    .as_ref()
                    .is_some_and(|o| o.differences(&manifest).is_empty());
                if !empty && !same {
                    return Err(ExperimentError::FolderInUse {
                        path: dir.to_path_buf(),
                        why: if old.is_some() {
                            "it holds another run (a different command, configuration, seed or version); \
                             use --force to clear it, --resume to continue that run, or another --out"
                        } else {
                            "it is not empty and holds no rgfacl run; use --force to clear it or another --out"
                        },
                    });
                }
                if same {
                    let unfinished = old.as_ref().is_some_and(|o| o.status != STATUS_COMPLETE);
                    if unfinished && dir.join(PARTIAL_DIR).exists() {
                        return Err(ExperimentError::FolderInUse {
                            path: dir.to_path_buf(),
                            why:
                                "it holds an unfinished attempt at this same run; use --resume to \
                                  continue it, or --force to start again",
                        });
                    }
                    if unfinished {
                        // An attempt with no finished trial: nothing to keep.
                        clear_dir(dir)?;
                    } else {
                        // The same complete run again: rerun it in place. Every file is
                        // replaced atomically as it is rewritten (with the same bytes), so a
                        // rerun that is stopped part-way loses nothing of the complete one.
                        remove_temporaries(dir)?;
                    }
                }
            }
        }
        create_dir(dir)?;
        let f = RunFolder {
            dir: dir.to_path_buf(),
            manifest,
        };
        write_json_atomic(&dir.join(MANIFEST), &f.manifest)?;
        Ok(f)
    }

    /// The folder of an unfinished run of `manifest` that another process opened (the driver
    /// of a Ray sweep storing what its workers send): nothing is written, and a folder that
    /// holds another run, or a finished one, is refused.
    pub(crate) fn attach(dir: &Path, manifest: Manifest) -> Result<RunFolder, ExperimentError> {
        let Some(old) = read_manifest(dir) else {
            return Err(ExperimentError::FolderInUse {
                path: dir.to_path_buf(),
                why: "it holds no manifest.json of an rgfacl run: open it for the run first",
            });
        };
        same_run(dir, &old, &manifest)?;
        if old.status == STATUS_COMPLETE {
            return Err(ExperimentError::AlreadyComplete {
                path: dir.to_path_buf(),
            });
        }
        Ok(RunFolder {
            dir: dir.to_path_buf(),
            manifest,
        })
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    fn unit_path(&self, key: &str) -> std::path::PathBuf {
        self.dir.join(PARTIAL_DIR).join(format!("{key}.json"))
    }

    /// The finished trial `key`, if an earlier attempt recorded it; `check` says whether it
    /// is the trial the run expects there (its message is the error otherwise).
    pub(crate) fn load_unit(
        &self,
        key: &str,
        check: impl FnOnce(&TrialUnit) -> Result<(), UnitError>,
    ) -> Result<Option<TrialUnit>, ExperimentError> {
        let path = self.unit_path(key);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => return Err(ExperimentError::Read { path, source }),
        };
        let unit = TrialUnit::from_json(&text)
            .and_then(|u| self.check_key(key, &u).map(|()| u))
            .and_then(|u| check(&u).map(|()| u))
            .map_err(|e| ExperimentError::Checkpoint {
                path,
                message: e.to_string(),
            })?;
        Ok(Some(unit))
    }

    /// `Ok` if `unit`'s key names the file `key` and this run's manifest.
    fn check_key(&self, key: &str, unit: &TrialUnit) -> Result<(), UnitError> {
        let Some(k) = &unit.key else {
            return Err(UnitError::Unkeyed);
        };
        if k.name != key {
            return Err(UnitError::Renamed {
                found: k.name.clone(),
                key: key.to_string(),
            });
        }
        if k.manifest.as_deref() != Some(self.manifest.digest().as_str()) {
            return Err(UnitError::OtherRun);
        }
        Ok(())
    }

    /// Whether trial `key` is recorded.
    pub(crate) fn has_unit(&self, key: &str) -> bool {
        self.unit_path(key).is_file()
    }

    /// Record the finished trial `key` durably (atomic write, synced).
    pub(crate) fn store_unit(&self, key: &str, unit: &TrialUnit) -> Result<(), ExperimentError> {
        let mut unit = unit.clone();
        match &mut unit.key {
            Some(k) if k.name == key => k.manifest = Some(self.manifest.digest()),
            _ => {
                return Err(ExperimentError::Checkpoint {
                    path: self.unit_path(key),
                    message: "the trial to record holds another key".into(),
                })
            }
        }
        create_dir(&self.dir.join(PARTIAL_DIR))?;
        write_json_atomic(&self.unit_path(key), &unit)?;
        Ok(())
    }

    /// Trials recorded so far.
    pub fn finished_units(&self) -> usize {
        std::fs::read_dir(self.dir.join(PARTIAL_DIR))
            .map(|rd| {
                rd.filter_map(Result::ok)
                    .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
                    .count()
            })
            .unwrap_or(0)
    }

    /// Mark the run complete (rewrite the manifest), then drop `.partial/`.
    pub(crate) fn complete(mut self) -> Result<(), ExperimentError> {
        self.manifest.status = STATUS_COMPLETE.into();
        write_json_atomic(&self.dir.join(MANIFEST), &self.manifest)?;
        let partial = self.dir.join(PARTIAL_DIR);
        if partial.exists() {
            remove_path(&partial)?;
        }
        Ok(())
    }
}
