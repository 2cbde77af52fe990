//! A run the library owns, after REBOUND's simulation object: [`Growth::start`] (or
//! [`Growth::resume`] from a [`Checkpoint`]), [`Growth::advance`] by any number of events,
//! [`Growth::snapshot`] at any event boundary, [`Growth::finish`] into a [`Grown`] aggregate.
//! [`grow`] does all of it at once.
//!
//! Every mode (PCA, CCA, hierarchical; with rotation; ballistic or Brownian) goes through here,
//! and every entry point validates its parameters. A run's events are its collisions, in the
//! order of their random streams: for PCA and hierarchical growth event `k` adds projectile `k`
//! (event 0 is the initial target), for CCA they are numbered level by level. However a run is
//! cut into `advance` calls, and wherever it is snapshotted and resumed, it ends with the same
//! bytes as one uninterrupted [`grow`], on any number of threads.

use super::cca::{CcaGrowth, CcaRun};
use super::hierarchical::sequential_run;
use super::progress::{Advanced, GrowthStats, NoProgress, Progress};
use super::sequential::{SequentialGrowth, SequentialState};
use super::target::TargetBookkeeping;
use super::tunable::{FractalLaw, TunableGrowth};
use super::{GrowthError, GrowthMode, GrowthParams, TunableMethod};
use crate::aggregate::Aggregate;
use crate::math::Point;
use std::time::{Duration, Instant};

/// A finished run: the aggregate, what made it, and what it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Grown {
    /// The aggregate, centred on its centre of mass (CCA: its last cluster's frame).
    pub aggregate: Aggregate,
    /// The run's parameters, as given.
    pub params: GrowthParams,
    /// Collisions and trajectories.
    pub stats: GrowthStats,
    /// Seconds spent growing (since the resume, for a resumed run).
    pub wall_time_s: f64,
    /// The event a resumed run continued from.
    pub resumed_from_event: Option<u64>,
}

/// A run at an event boundary: its parameters and everything needed to continue it bit for
/// bit. A value the caller may keep anywhere; `dustagg::io` writes and reads it as a file or
/// as bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    pub(crate) params: GrowthParams,
    /// Sequential runs: monomer centres in insertion order. CCA: every monomer.
    pub(crate) positions: Vec<Point>,
    /// Sequential runs: the event of each monomer. CCA: empty (the history is the blocks).
    pub(crate) events: Vec<u64>,
    pub(crate) next_event: u64,
    pub(crate) stats: GrowthStats,
    /// Sequential runs: the target's running sums, bit for bit.
    pub(crate) bookkeeping: Option<TargetBookkeeping>,
}

impl Checkpoint {
    /// The parameters of the run.
    pub fn params(&self) -> &GrowthParams {
        &self.params
    }

    /// The next event the run will run.
    pub fn next_event(&self) -> u64 {
        self.next_event
    }

    /// Monomers held.
    pub fn monomers(&self) -> usize {
        self.positions.len()
    }
}

enum Engine {
    Sequential(Box<SequentialGrowth>),
    Cca(CcaGrowth),
    Tunable(TunableGrowth),
}

/// The law of a valid tunable run.
fn law(params: &GrowthParams) -> FractalLaw {
    FractalLaw {
        df: params.df.unwrap_or(3.0),
        kf: params.kf.unwrap_or(1.0),
    }
}

/// The monomer radii of a valid tunable run: lognormal when `radius_sd` is above 1, drawn
/// from the seed alone (so a resume regenerates them), else `None` (unit spheres).
fn tunable_radii(params: &GrowthParams) -> Option<Vec<f64>> {
    params.polydisperse().map(|sigma| {
        super::radii::lognormal_radii(params.seed, params.final_size() as usize, sigma)
    })
}

/// The engine of a valid tunable run, continued from its first monomers `prefix` (empty for a
/// fresh run) with the statistics they had: particle-cluster, or cluster-cluster joins of
/// particle-cluster subclusters ([`TunableMethod`]).
fn tunable_engine(
    params: &GrowthParams,
    prefix: Vec<Point>,
    stats: GrowthStats,
) -> Result<TunableGrowth, GrowthError> {
    let (n, seed, law, radii) = (
        params.final_size() as usize,
        params.seed,
        law(params),
        tunable_radii(params),
    );
    match params.tunable_method() {
        TunableMethod::Pc => TunableGrowth::grow_from(n, seed, law, radii, prefix, stats),
        TunableMethod::Cc => {
            let subcluster = usize::try_from(params.subcluster_monomers()).unwrap_or(usize::MAX);
            super::tunable_cc::grow_from(n, seed, law, radii, subcluster, prefix, stats)
        }
    }
}

/// A growth run in progress (see the module documentation).
pub struct Growth {
    params: GrowthParams,
    engine: Engine,
    resumed_from_event: Option<u64>,
    elapsed: Duration,
}

impl Growth {
    /// Starts the run `params` describes, after checking them. A pooled hierarchical run builds
    /// its pool here.
    pub fn start(params: &GrowthParams) -> Result<Self, GrowthError> {
        params.validate()?;
        let started = Instant::now();
        let engine = match params.mode {
            GrowthMode::Cca => Engine::Cca(CcaGrowth::start(CcaRun::of(params))),
            GrowthMode::Tunable => {
                Engine::Tunable(tunable_engine(params, Vec::new(), GrowthStats::default())?)
            }
            GrowthMode::Pca | GrowthMode::Bam1 | GrowthMode::Bam2 | GrowthMode::Hierarchical => {
                Engine::Sequential(Box::new(SequentialGrowth::start(sequential_run(params))))
            }
        };
        Ok(Self {
            params: *params,
            engine,
            resumed_from_event: None,
            elapsed: started.elapsed(),
        })
    }

    /// Continues the run of `checkpoint` from where it was snapshotted, after checking its
    /// parameters and that its state belongs to them.
    pub fn resume(checkpoint: Checkpoint) -> Result<Self, GrowthError> {
        let Checkpoint {
            params,
            positions,
            events,
            next_event,
            stats,
            bookkeeping,
        } = checkpoint;
        params.validate()?;
        let started = Instant::now();
        let engine = match (params.mode, bookkeeping) {
            (GrowthMode::Cca, None) => Engine::Cca(CcaGrowth::restore(
                CcaRun::of(&params),
                positions,
                next_event,
                stats,
            )?),
            (GrowthMode::Tunable, None) if next_event == positions.len() as u64 => {
                Engine::Tunable(tunable_engine(&params, positions, stats)?)
            }
            (
                GrowthMode::Pca | GrowthMode::Bam1 | GrowthMode::Bam2 | GrowthMode::Hierarchical,
                Some(bookkeeping),
            ) => {
                let state = SequentialState {
                    positions,
                    events,
                    next_event,
                    stats,
                    bookkeeping,
                };
                Engine::Sequential(Box::new(SequentialGrowth::restore(
                    sequential_run(&params),
                    state,
                )?))
            }
            (mode, _) => {
                return Err(GrowthError::BadCheckpoint {
                    reason: format!("its state is not that of a {} run", mode.name()),
                })
            }
        };
        Ok(Self {
            params,
            engine,
            resumed_from_event: Some(next_event),
            elapsed: started.elapsed(),
        })
    }

    /// The run's parameters.
    pub fn params(&self) -> &GrowthParams {
        &self.params
    }

    /// The next event to run (events done so far, for CCA).
    pub fn next_event(&self) -> u64 {
        match &self.engine {
            Engine::Sequential(run) => run.next_event(),
            Engine::Cca(run) => run.next_event(),
            Engine::Tunable(run) => run.next_event(),
        }
    }

    /// Events of the whole run: projectiles (the initial one included) for PCA and
    /// hierarchical growth, collisions for CCA.
    pub fn total_events(&self) -> u64 {
        match &self.engine {
            Engine::Sequential(run) => run.total_events(),
            Engine::Cca(run) => run.total_events(),
            Engine::Tunable(run) => run.total_events(),
        }
    }

    /// The work of the whole run in the units of [`Progress`]: monomers for PCA and
    /// hierarchical growth, collisions for CCA.
    pub fn total_work(&self) -> u64 {
        match &self.engine {
            Engine::Sequential(run) => run.total_work(),
            Engine::Cca(run) => run.total_events(),
            Engine::Tunable(run) => run.total_events(),
        }
    }

    /// The work done so far, in the units of [`Progress`].
    pub fn work_done(&self) -> u64 {
        match &self.engine {
            Engine::Sequential(run) => run.work_done(),
            Engine::Cca(run) => run.next_event(),
            Engine::Tunable(run) => run.next_event(),
        }
    }

    /// Whether the last event has run.
    pub fn is_finished(&self) -> bool {
        self.next_event() >= self.total_events()
    }

    /// Statistics so far.
    pub fn stats(&self) -> GrowthStats {
        match &self.engine {
            Engine::Sequential(run) => run.stats(),
            Engine::Cca(run) => run.stats(),
            Engine::Tunable(run) => run.stats(),
        }
    }

    /// The event the run was resumed from, if it was.
    pub fn resumed_from_event(&self) -> Option<u64> {
        self.resumed_from_event
    }

    /// Runs up to `events` more events (`u64::MAX`: to the end), reporting to `progress`
    /// and stopping early at an event boundary when it asks.
    pub fn advance(&mut self, events: u64, progress: &dyn Progress) -> Advanced {
        let started = Instant::now();
        let outcome = match &mut self.engine {
            Engine::Sequential(run) => run.advance(events, progress),
            Engine::Cca(run) => run.advance(events, progress),
            Engine::Tunable(run) => run.advance(events, progress),
        };
        self.elapsed += started.elapsed();
        outcome
    }

    /// The run at its current event boundary, to be continued by [`Growth::resume`].
    pub fn snapshot(&self) -> Checkpoint {
        let (positions, events, bookkeeping) = match &self.engine {
            Engine::Sequential(run) => {
                let state = run.state();
                (state.positions, state.events, Some(state.bookkeeping))
            }
            Engine::Cca(run) => (run.positions().to_vec(), Vec::new(), None),
            Engine::Tunable(run) => (run.positions().to_vec(), Vec::new(), None),
        };
        Checkpoint {
            params: self.params,
            positions,
            events,
            next_event: self.next_event(),
            stats: self.stats(),
            bookkeeping,
        }
    }

    /// The finished run's aggregate; [`GrowthError::Unfinished`] before its last event.
    pub fn finish(self) -> Result<Grown, GrowthError> {
        if !self.is_finished() {
            return Err(GrowthError::Unfinished {
                next_event: self.next_event(),
                total: self.total_events(),
            });
        }
        let started = Instant::now();
        let (aggregate, stats) = match self.engine {
            Engine::Sequential(run) => (*run).finish(),
            Engine::Cca(run) => run.finish(),
            Engine::Tunable(run) => run.finish(),
        };
        Ok(Grown {
            aggregate,
            params: self.params,
            stats,
            wall_time_s: (self.elapsed + started.elapsed()).as_secs_f64(),
            resumed_from_event: self.resumed_from_event,
        })
    }
}

/// Grows the aggregate `params` describe, in one go.
pub fn grow(params: &GrowthParams) -> Result<Grown, GrowthError> {
    grow_with(params, &NoProgress)
}

/// [`grow`], reporting to `progress`. A run that `progress` stops cannot be finished, so this
/// returns [`GrowthError::Unfinished`]; use [`Growth`] to keep a stopped run.
pub fn grow_with(params: &GrowthParams, progress: &dyn Progress) -> Result<Grown, GrowthError> {
    let mut growth = Growth::start(params)?;
    growth.advance(u64::MAX, progress);
    growth.finish()
}
