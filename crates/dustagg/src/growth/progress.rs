//! What a run has done and how it is told to stop: [`GrowthStats`], [`Advanced`] (how a call
//! of [`super::Growth::advance`] ended) and [`Progress`] (reports, and requests to stop).

use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Receives progress reports of a run and may ask it to stop. Work is counted in monomers
/// placed for sequential (PCA, hierarchical) runs and in collisions for CCA. Every method must
/// be cheap: `advance` is called from worker threads.
pub trait Progress: Sync {
    /// Called at the start of every [`super::Growth::advance`]: the work of the whole run and
    /// the part of it already done (by earlier calls, or before a resume).
    fn start(&self, _total: u64, _done: u64) {}
    /// Reports that `amount` more units of work are done.
    fn advance(&self, _amount: u64) {}
    /// Polled between events: `true` makes the run stop at the next event boundary, from where
    /// it can be snapshotted or advanced again (for Ctrl-C, or a time limit).
    fn stop_requested(&self) -> bool {
        false
    }
}

/// A progress sink that ignores every report and never stops a run.
pub struct NoProgress;

impl Progress for NoProgress {}

/// A flag that stops a run when raised, from any thread (a signal handler, another task);
/// clones share the flag.
#[derive(Clone, Debug, Default)]
pub struct StopFlag(Arc<AtomicBool>);

impl StopFlag {
    /// A lowered flag.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every run watching this flag to stop.
    pub fn raise(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether the flag is raised.
    pub fn is_raised(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

impl Progress for StopFlag {
    fn stop_requested(&self) -> bool {
        self.is_raised()
    }
}

/// What a growth run did besides producing the aggregate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct GrowthStats {
    /// Collisions that stuck.
    pub collisions: u64,
    /// Trajectories drawn, misses included (Brownian runs: straight steps of the walks).
    pub trajectories: u64,
    /// Brownian runs walked with jumps: first-passage jumps that replaced steps
    /// (`growth::brownian`); stored only when there were any.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub jumps: u64,
}

impl GrowthStats {
    /// One collision that stuck after `trajectories` trajectories and `jumps` jumps.
    pub(crate) fn one_collision(trajectories: u64, jumps: u64) -> Self {
        Self {
            collisions: 1,
            trajectories,
            jumps,
        }
    }
}

impl std::ops::AddAssign for GrowthStats {
    fn add_assign(&mut self, other: Self) {
        self.collisions += other.collisions;
        self.trajectories += other.trajectories;
        self.jumps += other.jumps;
    }
}

fn is_zero(value: &u64) -> bool {
    *value == 0
}

/// How a [`super::Growth::advance`] call ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Advanced {
    /// The run has run its last event; [`super::Growth::finish`] gives the aggregate.
    Finished,
    /// The asked-for number of events ran; the run can go on.
    Paused,
    /// [`Progress::stop_requested`] asked the run to stop; it stands at an event boundary.
    Stopped,
}
