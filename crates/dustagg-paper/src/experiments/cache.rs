//! The cache of grown aggregates in `runs/`: a run whose file already holds its parameters and
//! seed is reused, and a run interrupted after a checkpoint continues from it.
//!
//! Checkpoints: every run of Table `agg-mass` is sequential (hierarchical growth, PCA included
//! as `N_p = 1`), so it can be continued bit for bit from an event boundary. A run is checked
//! [`CHECKS_PER_RUN`] times (every 1/16 of its projectiles), and a check writes
//! `runs/STEM.npz.checkpoint` (atomically, the library's format, as `dustagg grow` writes it)
//! only when at least the checkpoint interval ([`crate::Options::checkpoint_seconds`], default
//! [`crate::DEFAULT_CHECKPOINT_SECONDS`]) of growth has passed since the run (or this
//! invocation's part of it) started or last wrote one. Short runs (every run at the quick
//! scale, CCA^a runs of a few projectiles) therefore write none, and the largest full-size run
//! (6.6 million monomers, a 200 MB checkpoint) writes one or two. A later invocation resumes a
//! run from its checkpoint when the checkpoint holds the run's parameters and seed; a
//! checkpoint of another run (another scale in the same folder) or a damaged one is reported in
//! one warning and the run starts afresh, replacing it: a checkpoint is a cache of partial
//! work, never a result. The checkpoint is deleted once the run's aggregate is written.
//!
//! [`grow_or_reuse`] is the one place of the crate that calls the growth engine and its file
//! formats for runs.

use super::Experiment;
use crate::{Message, PaperError};
use dustagg::growth::{Advanced, Growth, GrowthParams, Progress};
use dustagg::io::{
    checkpoint_path, read_checkpoint, read_npz, write_checkpoint, write_npz, AggregateFile,
    FileError, Overwrite,
};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

#[cfg(test)]
mod tests;

/// How often a run is checked for a checkpoint: every 1/16 of its projectiles. Each check
/// copies the target (a few tens of milliseconds at 6 million monomers), so 16 checks cost
/// well under 1% of a run's growth.
pub(crate) const CHECKS_PER_RUN: u64 = 16;

/// What happened to one run.
pub(crate) struct Grown {
    /// The aggregate file.
    pub path: PathBuf,
    /// Whether the file was already there with the same parameters.
    pub reused: bool,
    /// Growth wall time [s] (of the original run when reused; of the part after the resume
    /// for a resumed run).
    pub wall_time_s: f64,
    /// The event (projectile index) the run continued from, if it was resumed from a
    /// checkpoint (now or, for a reused file, when it was grown).
    pub resumed_from: Option<u64>,
}

/// Removes the temporary files that an invocation killed while writing left in `folder`
/// (`.NAME.tmp-PID`, see `dustagg::io::write_atomically`) for the files of `experiments`:
/// an interrupted checkpoint write can leave hundreds of megabytes.
pub(crate) fn remove_stale_temporaries(
    experiments: &[Experiment],
    folder: &Path,
) -> Result<(), PaperError> {
    let own = format!(".tmp-{}", std::process::id());
    let names: Vec<String> = experiments
        .iter()
        .flat_map(|e| {
            let npz = format!("{}.npz", e.stem());
            [
                format!(".{}.checkpoint.tmp-", npz),
                format!(".{npz}.tmp-"),
                format!(".{}.analysis.json.tmp-", e.stem()),
            ]
        })
        .collect();
    let entries = std::fs::read_dir(folder)
        .map_err(PaperError::io(format!("cannot list {}", folder.display())))?;
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let stale = names.iter().any(|prefix| {
            name.strip_prefix(prefix.as_str())
                .is_some_and(|pid| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
        });
        if stale && !name.ends_with(&own) {
            remove(&entry.path())?;
        }
    }
    Ok(())
}

/// Removes `path`.
fn remove(path: &Path) -> Result<(), PaperError> {
    std::fs::remove_file(path).map_err(PaperError::io(format!("cannot remove {}", path.display())))
}

/// The warning that the checkpoint of `stem` is not used, and `why`.
fn not_resumed(stem: &str, checkpoint: &Path, why: &str) -> Message {
    Message::Warning(format!(
        "cannot resume {stem} from {}: {why}; growing {stem} afresh",
        checkpoint.display()
    ))
}

/// The run `params` continued from the checkpoint at `checkpoint`, if that holds this run and
/// can be resumed. Any other checkpoint is reported through `say` and ignored (it is replaced
/// as the run goes on).
fn resume_growth(
    checkpoint: &Path,
    params: &GrowthParams,
    stem: &str,
    say: &dyn Fn(Message),
) -> Option<Growth> {
    if !checkpoint.exists() {
        return None;
    }
    let why = match read_checkpoint(checkpoint) {
        Ok(saved) if saved.params() == params => match Growth::resume(saved) {
            Ok(growth) => return Some(growth),
            Err(error) => error.to_string(),
        },
        Ok(saved) => format!(
            "it belongs to another run ({})",
            serde_json::to_string(saved.params()).unwrap_or_default()
        ),
        Err(FileError::Invalid { reason, .. }) => reason,
        Err(other) => other.to_string(),
    };
    say(not_resumed(stem, checkpoint, &why));
    None
}

/// Grows `experiment` into `folder`, or reuses the file there if it holds the same run, or
/// continues it from its checkpoint (see the module notes). A file of another run is replaced
/// only with `force`. Checkpoints are written after `checkpoint_seconds` of growth; `say`
/// receives the messages (a resume, a warning).
pub(crate) fn grow_or_reuse(
    experiment: &Experiment,
    folder: &Path,
    force: bool,
    checkpoint_seconds: f64,
    progress: &dyn Progress,
    say: &dyn Fn(Message),
) -> Result<Grown, PaperError> {
    let stem = experiment.stem();
    let params = experiment.params();
    let invalid = |source| PaperError::Parameters {
        stem: stem.clone(),
        source,
    };
    params.validate().map_err(invalid)?;
    let path = folder.join(format!("{stem}.npz"));
    let checkpoint = checkpoint_path(&path);
    if path.exists() {
        match read_npz(&path) {
            Ok(existing) if existing.metadata.holds_run(&params) => {
                // Left by an invocation stopped between writing the file and removing it.
                if checkpoint.exists() {
                    remove(&checkpoint)?;
                }
                progress.advance(experiment.monomers());
                return Ok(Grown {
                    path,
                    reused: true,
                    wall_time_s: existing.metadata.wall_time_s.unwrap_or(0.0),
                    resumed_from: existing.metadata.resumed_from_event,
                });
            }
            _ if !force => return Err(PaperError::ForeignRun { path }),
            _ => {}
        }
    }
    let mut growth = match resume_growth(&checkpoint, &params, &stem, say) {
        Some(growth) => {
            say(Message::Resuming {
                stem: stem.clone(),
                checkpoint: checkpoint.clone(),
                from: growth.next_event(),
                of: experiment.projectiles,
            });
            growth
        }
        None => Growth::start(&params).map_err(invalid)?,
    };
    // The bar counts every run's monomers: those placed before this invocation count too.
    progress.advance(growth.work_done());
    let every = (experiment.projectiles / CHECKS_PER_RUN).max(1);
    let interval = Duration::from_secs_f64(checkpoint_seconds);
    let mut last = Instant::now();
    while growth.advance(every, progress) != Advanced::Finished {
        if last.elapsed() >= interval {
            write_checkpoint(&checkpoint, &growth.snapshot()).map_err(PaperError::file(
                format!("writing {}", checkpoint.display()),
            ))?;
            last = Instant::now();
        }
    }
    let grown = growth.finish().map_err(invalid)?;
    let (wall_time_s, resumed_from) = (grown.wall_time_s, grown.resumed_from_event);
    let file = AggregateFile::from(grown);
    write_npz(&path, &file, Overwrite::Allow)
        .map_err(PaperError::file(format!("writing {}", path.display())))?;
    if checkpoint.exists() {
        remove(&checkpoint)?;
    }
    Ok(Grown {
        path,
        reused: false,
        wall_time_s,
        resumed_from,
    })
}
