//! The experiments of the paper (Table `agg-mass`), their sizes at each scale, and the cache of
//! grown aggregates: a run whose file already holds its parameters and seed is reused, and a
//! run interrupted after a checkpoint continues from it.
//!
//! Checkpoints: every run of Table `agg-mass` is sequential (hierarchical growth, PCA included
//! as `N_p = 1`), so it can be continued bit for bit from an event boundary. A run is checked
//! [`CHECKS_PER_RUN`] times (every 1/16 of its projectiles), and a check writes
//! `runs/STEM.npz.checkpoint` (atomically, the library's format, as `dustagg grow` writes it)
//! only when at least the checkpoint interval (`--checkpoint-seconds`, default
//! [`DEFAULT_CHECKPOINT_SECONDS`]) of growth has passed since the run (or this invocation's
//! part of it) started or last wrote one. Short runs (every run at `--quick`, CCA^a runs of a
//! few projectiles) therefore write none, and the largest full-size run (6.6 million monomers,
//! a 200 MB checkpoint) writes one or two. A later invocation resumes a run from its checkpoint
//! when the checkpoint holds the run's parameters and seed; a checkpoint of another run (another
//! scale in the same folder) or a damaged one is reported in one warning line and the run
//! starts afresh, replacing it: a checkpoint is a cache of partial work, never a result. The
//! checkpoint is deleted once the run's aggregate is written.

use anyhow::{bail, Context};
use dustagg::growth::{Advanced, Growth, GrowthParams, Progress, ProjectileKind, Stop};
use dustagg::io::{
    checkpoint_path, read_checkpoint, read_npz, write_checkpoint, write_npz, AggregateFile,
    FileError, Overwrite,
};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Seed of every run of the reproduction.
pub const SEED: u64 = 1;

/// A column of Table `agg-mass`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Column {
    /// PCA projectiles, no rotation.
    Pca,
    /// CCA projectiles, no rotation.
    Cca,
    /// CCA projectiles built with rotation, onto a spinning target (the table's CCA^a).
    CcaRotation,
}

impl Column {
    /// All columns, in the table's order.
    pub const ALL: [Column; 3] = [Column::Pca, Column::Cca, Column::CcaRotation];

    /// Short name used in file names and series labels.
    pub fn name(self) -> &'static str {
        match self {
            Column::Pca => "PCA",
            Column::Cca => "CCA",
            Column::CcaRotation => "CCA^a",
        }
    }

    fn slug(self) -> &'static str {
        match self {
            Column::Pca => "pca",
            Column::Cca => "cca",
            Column::CcaRotation => "cca-rot",
        }
    }

    /// Final `N/N_p` of Table `agg-mass` for `N_p = 2^0 .. 2^8` (`None`: the table's `--`).
    fn paper_projectiles(self) -> [Option<u64>; 9] {
        match self {
            Column::Pca => [
                Some(497_500),
                Some(328_500),
                Some(296_250),
                Some(210_000),
                Some(140_625),
                Some(87_500),
                Some(81_500),
                Some(45_625),
                Some(25_900),
            ],
            Column::Cca => [
                Some(497_500),
                Some(328_500),
                Some(198_900),
                Some(125_000),
                Some(112_150),
                Some(60_290),
                Some(42_000),
                None,
                Some(26_500),
            ],
            Column::CcaRotation => [
                Some(40_300),
                Some(11_400),
                Some(6_080),
                Some(3_840),
                Some(1_880),
                Some(1_090),
                Some(750),
                Some(460),
                Some(245),
            ],
        }
    }
}

/// The size of the `--` entry (CCA, `N_p = 128`), interpolated between its neighbours
/// (42,000 at 64 and 26,500 at 256), as Table `agg-mass` gives none.
pub const INTERPOLATED_CCA_128: u64 = 35_000;

/// One hierarchical run of Table `agg-mass`.
#[derive(Clone, Debug)]
pub struct Experiment {
    /// Its column.
    pub column: Column,
    /// Projectile mass `N_p`.
    pub np: u64,
    /// Final `N/N_p` of the paper (for the interpolated entry: the interpolation).
    pub paper_projectiles: u64,
    /// Whether the paper's table has `--` here and the size is interpolated.
    pub interpolated: bool,
    /// Projectiles of this run at the chosen scale.
    pub projectiles: u64,
}

impl Experiment {
    /// The run's growth parameters.
    pub fn params(&self) -> GrowthParams {
        let kind = match self.column {
            Column::Pca => ProjectileKind::Pca,
            Column::Cca | Column::CcaRotation => ProjectileKind::Cca,
        };
        let mut params =
            GrowthParams::hierarchical(kind, self.np, Stop::Projectiles(self.projectiles), SEED);
        if self.column == Column::CcaRotation {
            params.rotation = Some(true);
            params.projectile_rotation = Some(true);
        }
        params
    }

    /// File stem, e.g. `pca-np256`.
    pub fn stem(&self) -> String {
        format!("{}-np{}-seed{SEED}", self.column.slug(), self.np)
    }

    /// Monomers of the final aggregate.
    pub fn monomers(&self) -> u64 {
        self.projectiles * self.np
    }

    /// A rough cost estimate, for scheduling the longest runs first.
    pub fn cost(&self) -> f64 {
        let base = self.monomers() as f64;
        match self.column {
            // CCA projectiles cost their own build; rotation costs ~100x per monomer.
            Column::Pca => base,
            Column::Cca => base * 1.5,
            Column::CcaRotation => base * 60.0,
        }
    }
}

/// Every run of Table `agg-mass`, final masses divided by `divisor` (at least 2 projectiles).
pub fn experiments(divisor: u64) -> Vec<Experiment> {
    let mut list = Vec::new();
    for column in Column::ALL {
        for (k, paper) in column.paper_projectiles().into_iter().enumerate() {
            let (paper_projectiles, interpolated) = match paper {
                Some(p) => (p, false),
                None => (INTERPOLATED_CCA_128, true),
            };
            let projectiles =
                ((paper_projectiles as f64 / divisor.max(1) as f64).round() as u64).max(2);
            list.push(Experiment {
                column,
                np: 1 << k,
                paper_projectiles,
                interpolated,
                projectiles,
            });
        }
    }
    list
}

/// How often a run is checked for a checkpoint: every 1/16 of its projectiles. Each check
/// copies the target (a few tens of milliseconds at 6 million monomers), so 16 checks cost
/// well under 1% of a run's growth.
pub const CHECKS_PER_RUN: u64 = 16;

/// Default seconds of a run's growth between its checkpoints.
pub const DEFAULT_CHECKPOINT_SECONDS: f64 = 30.0;

/// What happened to one run.
pub struct Grown {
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
pub fn remove_stale_temporaries(experiments: &[Experiment], folder: &Path) -> anyhow::Result<()> {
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
    let entries =
        std::fs::read_dir(folder).with_context(|| format!("cannot list {}", folder.display()))?;
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let stale = names.iter().any(|prefix| {
            name.strip_prefix(prefix.as_str())
                .is_some_and(|pid| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
        });
        if stale && !name.ends_with(&own) {
            std::fs::remove_file(entry.path())
                .with_context(|| format!("cannot remove {}", entry.path().display()))?;
        }
    }
    Ok(())
}

/// The run `params` continued from the checkpoint at `checkpoint`, if that holds this run and
/// can be resumed. Any other checkpoint is reported through `warn` and ignored (it is replaced
/// as the run goes on).
fn resume_growth(
    checkpoint: &Path,
    params: &GrowthParams,
    stem: &str,
    warn: &dyn Fn(String),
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
    warn(format!(
        "warning: cannot resume {stem} from {}: {why}; growing {stem} afresh",
        checkpoint.display()
    ));
    None
}

/// Grows `experiment` into `folder`, or reuses the file there if it holds the same run, or
/// continues it from its checkpoint (see the module notes). A file of another run is replaced
/// only with `force`. Checkpoints are written after `checkpoint_seconds` of growth; `say`
/// prints a line (a resume, a warning).
pub fn grow_or_reuse(
    experiment: &Experiment,
    folder: &Path,
    force: bool,
    checkpoint_seconds: f64,
    progress: &dyn Progress,
    say: &dyn Fn(String),
) -> anyhow::Result<Grown> {
    let params = experiment.params();
    params
        .validate()
        .with_context(|| format!("parameters of {}", experiment.stem()))?;
    let path = folder.join(format!("{}.npz", experiment.stem()));
    let checkpoint = checkpoint_path(&path);
    if path.exists() {
        match read_npz(&path) {
            Ok(existing) if existing.metadata.holds_run(&params) => {
                // Left by an invocation stopped between writing the file and removing it.
                if checkpoint.exists() {
                    std::fs::remove_file(&checkpoint)
                        .with_context(|| format!("cannot remove {}", checkpoint.display()))?;
                }
                progress.advance(experiment.monomers());
                return Ok(Grown {
                    path,
                    reused: true,
                    wall_time_s: existing.metadata.wall_time_s.unwrap_or(0.0),
                    resumed_from: existing.metadata.resumed_from_event,
                });
            }
            _ if !force => bail!(
                "{} holds another run (or cannot be read); give --force to grow it again, or another -o folder",
                path.display()
            ),
            _ => {}
        }
    }
    let stem = experiment.stem();
    let mut growth = match resume_growth(&checkpoint, &params, &stem, say) {
        Some(growth) => {
            say(format!(
                "  resuming {stem} from {} at projectile {} of {}",
                checkpoint.display(),
                growth.next_event(),
                experiment.projectiles
            ));
            growth
        }
        None => Growth::start(&params).with_context(|| format!("growing {stem}"))?,
    };
    // The bar counts every run's monomers: those placed before this invocation count too.
    progress.advance(growth.work_done());
    let every = (experiment.projectiles / CHECKS_PER_RUN).max(1);
    let interval = Duration::from_secs_f64(checkpoint_seconds);
    let mut last = Instant::now();
    while growth.advance(every, progress) != Advanced::Finished {
        if last.elapsed() >= interval {
            write_checkpoint(&checkpoint, &growth.snapshot())
                .with_context(|| format!("writing {}", checkpoint.display()))?;
            last = Instant::now();
        }
    }
    let grown = growth.finish().with_context(|| format!("growing {stem}"))?;
    let (wall_time_s, resumed_from) = (grown.wall_time_s, grown.resumed_from_event);
    let file = AggregateFile::from(grown);
    write_npz(&path, &file, Overwrite::Allow)
        .with_context(|| format!("writing {}", path.display()))?;
    if checkpoint.exists() {
        std::fs::remove_file(&checkpoint)
            .with_context(|| format!("cannot remove {}", checkpoint.display()))?;
    }
    Ok(Grown {
        path,
        reused: false,
        wall_time_s,
        resumed_from,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use dustagg::growth::NoProgress;
    use std::cell::RefCell;
    use std::sync::atomic::{AtomicBool, Ordering};

    fn experiment(column: Column, np: u64, projectiles: u64) -> Experiment {
        Experiment {
            column,
            np,
            paper_projectiles: projectiles,
            interpolated: false,
            projectiles,
        }
    }

    /// Runs `params` for `every` events and writes its checkpoint to `path`, as a run killed
    /// right after its first checkpoint leaves it.
    fn stopped_after_first_checkpoint(params: &GrowthParams, every: u64, path: &Path) {
        let mut growth = Growth::start(params).unwrap();
        assert_eq!(growth.advance(every, &NoProgress), Advanced::Paused);
        write_checkpoint(path, &growth.snapshot()).unwrap();
    }

    /// Grows `e` in a fresh folder, uninterrupted, with checkpoints at every check.
    fn uninterrupted(e: &Experiment) -> (AggregateFile, tempfile::TempDir) {
        let dir = tempfile::tempdir().unwrap();
        let grown = grow_or_reuse(e, dir.path(), false, 0.0, &NoProgress, &|_| {}).unwrap();
        assert!(!grown.reused && grown.resumed_from.is_none());
        assert!(!checkpoint_path(&grown.path).exists());
        (read_npz(&grown.path).unwrap(), dir)
    }

    fn assert_same_aggregate(a: &AggregateFile, b: &AggregateFile, what: &str) {
        let bits = |f: &AggregateFile| -> Vec<u64> {
            f.aggregate
                .positions()
                .iter()
                .flat_map(|p| p.to_array())
                .map(f64::to_bits)
                .collect()
        };
        assert_eq!(a.aggregate.len(), b.aggregate.len(), "{what}: size");
        assert!(bits(a) == bits(b), "{what}: positions differ");
        assert_eq!(a.aggregate.events(), b.aggregate.events(), "{what}: events");
        assert_eq!(a.metadata.parameters, b.metadata.parameters, "{what}");
        assert_eq!(a.metadata.stats, b.metadata.stats, "{what}: statistics");
    }

    #[test]
    fn a_run_stopped_after_a_checkpoint_resumes_to_the_uninterrupted_aggregate() {
        // PCA monomers (batched arrivals, implicit events), fresh CCA projectiles, and a
        // spinning CCA^a run (one arrival at a time).
        for e in [
            experiment(Column::Pca, 1, 3000),
            experiment(Column::Cca, 4, 160),
            experiment(Column::CcaRotation, 2, 40),
        ] {
            let what = e.stem();
            let (whole, _keep) = uninterrupted(&e);

            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join(format!("{what}.npz"));
            let checkpoint = checkpoint_path(&path);
            let every = (e.projectiles / 3).max(1);
            stopped_after_first_checkpoint(&e.params(), every, &checkpoint);
            assert!(checkpoint.exists() && !path.exists(), "{what}");

            let lines = RefCell::new(Vec::new());
            let say = |line: String| lines.borrow_mut().push(line);
            let grown = grow_or_reuse(&e, dir.path(), false, 0.0, &NoProgress, &say).unwrap();
            let from = grown.resumed_from.expect("resumed from the checkpoint");
            assert!(
                from >= every && from < e.projectiles,
                "{what}: event {from}"
            );
            assert!(
                lines.borrow().iter().any(|l| l.contains("resuming")),
                "{what}: {:?}",
                lines.borrow()
            );
            assert!(
                !checkpoint.exists(),
                "{what}: checkpoint removed at the end"
            );
            let resumed = read_npz(&path).unwrap();
            assert_same_aggregate(&whole, &resumed, &what);
            assert_eq!(resumed.metadata.resumed_from_event, Some(from));

            // Reused afterwards, and still known as resumed.
            let again = grow_or_reuse(&e, dir.path(), false, 0.0, &NoProgress, &say).unwrap();
            assert!(again.reused);
            assert_eq!(again.resumed_from, Some(from));
        }
    }

    #[test]
    fn a_foreign_or_damaged_checkpoint_is_reported_and_the_run_starts_afresh() {
        let e = experiment(Column::Cca, 4, 120);
        let (whole, _keep) = uninterrupted(&e);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(format!("{}.npz", e.stem()));
        let checkpoint = checkpoint_path(&path);

        // A checkpoint of the same run at another scale (more projectiles).
        let other = experiment(Column::Cca, 4, 240).params();
        stopped_after_first_checkpoint(&other, 50, &checkpoint);
        let damaged = dir.path().join("damaged.npz.checkpoint");
        std::fs::write(&damaged, b"not a checkpoint").unwrap();

        for (bad, needle) in [
            (checkpoint.clone(), "belongs to another run"),
            (damaged, "damaged checkpoint"),
        ] {
            if bad != checkpoint {
                std::fs::rename(&bad, &checkpoint).unwrap();
            }
            let _ = std::fs::remove_file(&path);
            let lines = RefCell::new(Vec::new());
            let say = |line: String| lines.borrow_mut().push(line);
            let grown = grow_or_reuse(&e, dir.path(), false, 0.0, &NoProgress, &say).unwrap();
            let lines = lines.into_inner();
            assert_eq!(grown.resumed_from, None);
            assert_eq!(lines.len(), 1, "{lines:?}");
            assert!(
                lines[0].starts_with("warning: cannot resume") && lines[0].contains(needle),
                "{lines:?}"
            );
            assert!(!lines[0].contains("--resume"), "{lines:?}");
            assert!(!checkpoint.exists());
            assert_same_aggregate(&whole, &read_npz(&path).unwrap(), needle);
        }
    }

    /// Progress that notes whether the run's checkpoint file exists while the run grows.
    struct Watch {
        checkpoint: PathBuf,
        seen: AtomicBool,
    }

    impl Progress for Watch {
        fn advance(&self, _amount: u64) {
            if self.checkpoint.exists() {
                self.seen.store(true, Ordering::Relaxed);
            }
        }
    }

    #[test]
    fn checkpoints_are_written_after_the_interval_and_removed_at_the_end() {
        let e = experiment(Column::Cca, 8, 64);
        for (seconds, expected) in [(0.0, true), (1e6, false)] {
            let dir = tempfile::tempdir().unwrap();
            let watch = Watch {
                checkpoint: checkpoint_path(&dir.path().join(format!("{}.npz", e.stem()))),
                seen: AtomicBool::new(false),
            };
            grow_or_reuse(&e, dir.path(), false, seconds, &watch, &|_| {}).unwrap();
            assert_eq!(watch.seen.load(Ordering::Relaxed), expected, "{seconds} s");
            assert!(!watch.checkpoint.exists());
        }
    }

    #[test]
    fn stale_temporary_files_of_the_runs_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let e = experiment(Column::Pca, 2, 10);
        let stale = dir
            .path()
            .join(format!(".{}.npz.checkpoint.tmp-1", e.stem()));
        let own = dir
            .path()
            .join(format!(".{}.npz.tmp-{}", e.stem(), std::process::id()));
        let foreign = dir.path().join(".notes.txt.tmp-1");
        for f in [&stale, &own, &foreign] {
            std::fs::write(f, b"x").unwrap();
        }
        remove_stale_temporaries(std::slice::from_ref(&e), dir.path()).unwrap();
        assert!(!stale.exists() && own.exists() && foreign.exists());
    }
}
