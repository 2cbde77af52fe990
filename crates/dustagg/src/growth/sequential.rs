//! Sequential growth: a target grows by one projectile per event (PCA: monomers;
//! hierarchical growth: aggregates of `N_p` monomers), each arriving on a straight line from a
//! uniformly random direction with an impact parameter uniform over a disk covering both
//! bodies, cast as a rigid body, sticking at the first contact.
//!
//! Arrivals are computed speculatively in parallel batches and committed in order. Arrival
//! `j` is cast against the target as it was at the start of its batch; it is kept only if the
//! launch sphere has not changed since and none of its trajectories passes near a projectile
//! committed since (its swept sphere of radius `R_p,j + R_p,i + 2` misses their bounding
//! spheres), else it is cast again. Every committed arrival is therefore exactly the one the
//! one-at-a-time process gives, on any number of threads and after any resume. On a large
//! target the arrivals of a batch almost never interfere, so batches run on all cores.
//!
//! A migrating monomer (BAM1, BAM2) is migrated with its speculative arrival too. Its rest
//! depends only on the monomers within `MIGRATION_REACH` of the monomer it touched first, so at
//! the commit it is kept unless one committed since lies that close, and migrated again on
//! the target as it is then otherwise; for the trajectory check of later arrivals its
//! speculative sphere is grown by `MIGRATION_REACH`, which bounds how far it can move.

pub(crate) use super::arrival::SequentialRun;
use super::arrival::{arrive, arrive_spinning, Arrival, ArrivalsInOrder};
use super::batch_check::{VerdictCursor, Verdicts};
use super::body::Projectile;
use super::brownian::TargetBound;
use super::jumps::FreeSpace;
use super::migration::{migrate, Migration, MIGRATION_REACH};
use super::progress::{Advanced, GrowthStats, Progress};
use super::speculation::Trace;
use super::steps::{drag_body, BrownianSteps, BrownianWalk, DragBody};
use super::target::{GrowingTarget, TargetBookkeeping};
use super::{GrowthError, Stop};
use crate::aggregate::Aggregate;
use crate::distance_bound::Pending;
use crate::grid::InsertSite;
use crate::math::CONTACT_DISTANCE;
use crate::math::{Point, Real};
use crate::rng::event_stream;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Largest number of arrivals computed speculatively at once.
const MAX_BATCH: usize = 128;
/// How many arrivals ahead the in-order commit prefetches the grid memory it will insert into:
/// the block's masks and cell table first ([`SpatialGrid::prefetch_insert_early`]), then the
/// entries the insertion shifts, which are found from the cell table.
///
/// [`SpatialGrid::prefetch_insert_early`]: crate::grid::SpatialGrid::prefetch_insert_early
const PREFETCH_AHEAD: usize = 4;
const PREFETCH_EARLY: usize = 10;
/// The ring of sites between the two prefetch steps: more than `PREFETCH_EARLY` arrivals.
const SITES: usize = 16;
const _: () = assert!(SITES > PREFETCH_EARLY && PREFETCH_EARLY > PREFETCH_AHEAD);
/// Monomers of the target from which casts are prefetched ([`ArrivalsInOrder`]).
const PREFETCH_CASTS_FROM: usize = 20_000_000;
/// Brownian arrivals walked speculatively at once, per thread: walks that read the same part of
/// the target conflict more often in larger batches (each conflict is walked again, one at a
/// time), and smaller ones leave threads idle at the end of a batch. Counted on DLA of 10^5:
/// 2.3% of the walks made again in batches of 8, 4.5% in batches of 16, 40% in batches of 128.
const BROWNIAN_BATCH_PER_THREAD: usize = 8;
/// Events whose projectiles are built ahead, in parallel, while the events before them run
/// one at a time (spinning or Brownian collisions): a projectile depends on its index alone.
const PREFETCH: u64 = 16;

/// A sequential run at an event boundary: enough to continue it bit for bit.
pub(crate) struct SequentialState {
    /// Monomer centres in insertion order (the target's growth frame).
    pub positions: Vec<Point>,
    /// Event of each monomer.
    pub events: Vec<u64>,
    /// The next event to run.
    pub next_event: u64,
    /// Statistics so far.
    pub stats: GrowthStats,
    /// The target's launch sphere and centre-of-mass sums, bit for bit.
    pub bookkeeping: TargetBookkeeping,
}

/// Event ids of the monomers: stored, or implicit for single-monomer runs, where event `i`
/// adds monomer `i` (no memory traffic for the largest runs).
struct EventLog {
    ids: Option<Vec<u64>>,
}

impl EventLog {
    fn push(&mut self, event: u64) {
        if let Some(ids) = &mut self.ids {
            ids.push(event);
        }
    }

    /// The ids of the first `len` monomers.
    fn to_vec(&self, len: usize) -> Vec<u64> {
        match &self.ids {
            Some(ids) => ids.clone(),
            None => (0..len as u64).collect(),
        }
    }

    fn into_vec(self, len: usize) -> Vec<u64> {
        match self.ids {
            Some(ids) => ids,
            None => (0..len as u64).collect(),
        }
    }
}

/// A sequential run in progress: the target, the event of each monomer, the statistics and
/// the next event to run.
struct Growing {
    target: GrowingTarget,
    events: EventLog,
    stats: GrowthStats,
    next_event: u64,
    /// Monomers near a migrating monomer's first contact.
    scratch: Vec<(u32, Point)>,
    /// Traces of speculative Brownian walks, kept for their buffers.
    traces: Mutex<Vec<Trace>>,
}

impl Growing {
    /// Adds the monomers of event `event` to the target, with their statistics and progress.
    fn commit(
        &mut self,
        progress: &dyn Progress,
        members: &[Point],
        (trajectories, jumps): (u64, u64),
        event: u64,
        pending: bool,
    ) {
        self.stats += GrowthStats::one_collision(trajectories, jumps);
        for &p in members {
            if pending {
                self.target.add_pending(p);
            } else {
                self.target.add(p);
            }
            self.events.push(event);
        }
        progress.advance(members.len() as u64);
        self.next_event = event + 1;
    }

    /// Runs the next event alone, with its `projectile`: a Brownian walk or a collision of
    /// spinning bodies.
    fn step_alone(&mut self, run: &SequentialRun, progress: &dyn Progress, projectile: Projectile) {
        let j = self.next_event;
        let target = &self.target;
        let (members, counts) = match &run.brownian {
            Some(steps) => {
                let mut rng = event_stream(run.seed, run.kind, j);
                let walk = &steps.walk(|| {
                    let target_body = DragBody {
                        monomers: target.len() as Real,
                        radius_of_gyration: target.radius_of_gyration(),
                    };
                    (target_body, drag_body(&projectile.members))
                });
                let walked = if run.rotation {
                    let (center, radius) = target.spin_sphere();
                    let spinning = super::brownian::SpinningTarget {
                        grid: target.grid(),
                        center,
                        radius,
                        body: target.thermal_body(),
                        spins: run.target_spin,
                    };
                    super::brownian::arrive_spinning(&spinning, &projectile, walk, &mut rng)
                } else {
                    let (center, radius) = target.bounding_sphere();
                    super::brownian::arrive(
                        target.grid(),
                        target.distance_bound(),
                        center,
                        radius,
                        &projectile,
                        walk,
                        &mut rng,
                    )
                };
                (walked.members, (walked.steps, walked.jumps))
            }
            None => {
                let (members, trajectories) = arrive_spinning(target, projectile, run, j);
                (members, (trajectories, 0))
            }
        };
        self.commit(progress, &members, counts, j, false);
    }

    /// Runs a batch of up to `batch` Brownian events (steps of one fixed length onto the fixed
    /// target) speculatively in parallel against the target as it is, and commits them in
    /// order. An arrival is kept if no monomer committed since its snapshot changes any
    /// reading of the target its walk made ([`super::speculation`]), else it is walked again
    /// on the target as it is then; the batch stops early when the launch sphere changes, as
    /// every later walk depends on it.
    fn step_brownian_batch(
        &mut self,
        run: &SequentialRun,
        progress: &dyn Progress,
        walk: &BrownianWalk,
        batch: u64,
    ) {
        let j = self.next_event;
        let target = &self.target;
        let traces = &self.traces;
        let (center, radius) = target.bounding_sphere();
        let bound = target.distance_bound();
        // Without a bound no reading is made; an infinite box then never counts as grown.
        let bound_box = bound.map_or(
            (
                Point::splat(Real::NEG_INFINITY),
                Point::splat(Real::INFINITY),
            ),
            |b| b.bounding_box(),
        );
        let walked: Vec<(Projectile, super::brownian::BrownianArrival, Trace)> = (j..j + batch)
            .into_par_iter()
            .map(|i| {
                let projectile = run.source.projectile(i);
                let mut rng = event_stream(run.seed, run.kind, i);
                let spare = traces.lock().ok().and_then(|mut pool| pool.pop());
                let mut trace = match spare {
                    Some(trace) => trace.reset(projectile.radius),
                    None => Trace::new(projectile.radius),
                };
                let arrival = super::brownian::arrive_traced(
                    target.grid(),
                    bound.map_or(TargetBound::None, TargetBound::Center),
                    center,
                    radius,
                    &projectile,
                    walk,
                    &mut rng,
                    &mut trace,
                );
                trace.finish();
                (projectile, arrival, trace)
            })
            .collect();
        // Each walk checked, in parallel, against the speculative arrivals before it (these
        // are the committed ones until the first walk is made again), with their monomers
        // read as inserted: whether it holds if they are committed.
        let speculative: Vec<Point> = walked
            .iter()
            .flat_map(|(_, a, _)| a.members.iter().copied())
            .collect();
        let mut before = Vec::with_capacity(walked.len());
        let mut count = 0;
        let mut added_box = Pending::bounding_box(&[]);
        for (_, a, _) in &walked {
            before.push((count, added_box));
            let more = Pending::bounding_box(&a.members);
            added_box = (added_box.0.min(more.0), added_box.1.max(more.1));
            count += a.members.len();
        }
        let contact = |projectile: &Projectile| projectile.radius + CONTACT_DISTANCE;
        let holds: Vec<bool> = walked
            .par_iter()
            .zip(&before)
            .map(|((projectile, _, trace), &(first, added_box))| {
                let added = &speculative[..first];
                let free = FreeSpace {
                    bound,
                    cover: None,
                    center,
                    radius,
                    contact: contact(projectile),
                    step: walk.mean_free_path,
                };
                trace
                    .suspects(added, bound_box)
                    .is_some_and(|s| trace.readings_hold_with(&s, &free, added, added_box))
            })
            .collect();
        // Walks that hold are committed as pending monomers, inserted together when the
        // batch ends or a walk must be made again on the target as it is.
        let mut added: Vec<Point> = Vec::new();
        let mut speculation_holds = true;
        for ((i, (projectile, arrival, trace)), held) in (j..).zip(walked).zip(holds) {
            if self.target.bounding_sphere() != (center, radius) {
                break;
            }
            let keep = speculation_holds && held;
            let arrival = if keep {
                arrival
            } else {
                self.target.flush();
                let bound_now = self.target.distance_bound();
                let free = FreeSpace {
                    bound: bound_now,
                    cover: None,
                    center,
                    radius,
                    contact: contact(&projectile),
                    step: walk.mean_free_path,
                };
                if !speculation_holds && trace.holds_with(&added, bound_box, &free) {
                    arrival
                } else {
                    speculation_holds = false;
                    let mut rng = event_stream(run.seed, run.kind, i);
                    super::brownian::arrive(
                        self.target.grid(),
                        bound_now,
                        center,
                        radius,
                        &projectile,
                        walk,
                        &mut rng,
                    )
                }
            };
            let counts = (arrival.steps, arrival.jumps);
            self.commit(progress, &arrival.members, counts, i, speculation_holds);
            added.extend_from_slice(&arrival.members);
            if let Ok(mut pool) = self.traces.lock() {
                pool.push(trace);
            }
        }
        self.target.flush();
    }

    /// The rest of a speculative arrival's migrating monomer, checked against the monomers
    /// `added` since its snapshot: `None` (the speculative rest stands) if none lies within
    /// reach of the centre it touched, else the rest migrated again on the target as it is
    /// now (in commit order, so it sees every earlier monomer).
    fn migrated(
        &mut self,
        run: &SequentialRun,
        arrival: &Arrival,
        added: &[(Point, Real)],
    ) -> Option<Point> {
        let m = arrival.migration?;
        let reach = MIGRATION_REACH + 1e-6;
        if added
            .iter()
            .all(|(c, _)| (*c - m.anchor).length_squared() > reach * reach)
        {
            return None;
        }
        Some(migrate(
            self.target.grid(),
            m.touched,
            m.anchor,
            m.contact,
            run.migration,
            &mut self.scratch,
        ))
    }

    /// Runs a batch of up to `batch` events speculatively in parallel and commits them in
    /// order, casting again any arrival that an earlier one of the batch disturbed; stops
    /// early when the launch sphere changes. `added` is scratch space.
    fn step_batch(
        &mut self,
        run: &SequentialRun,
        progress: &dyn Progress,
        batch: u64,
        added: &mut Vec<(Point, Real)>,
    ) {
        let j = self.next_event;
        let (center, radius) = self.target.bounding_sphere();
        let grid = self.target.grid();
        let end = j + batch;
        let arrivals: Vec<Arrival> = (0..batch as usize)
            .into_par_iter()
            .map_init(
                || ArrivalsInOrder::new(PREFETCH_CASTS_FROM),
                |order, k| order.arrive(grid, (center, radius), run, j + k as u64, end),
            )
            .collect();
        // Each arrival is checked against the speculative arrivals before it (`Verdicts`).
        // A migrating monomer ends within `MIGRATION_REACH` of its ballistic contact (both lie
        // 2 r0 from the monomer it touched first), so its speculative sphere is grown by that.
        let slack = if run.migration == Migration::None {
            0.0
        } else {
            MIGRATION_REACH
        };
        let speculative: Vec<(Point, Real)> = arrivals
            .iter()
            .map(|a| (a.center, a.radius + slack))
            .collect();
        let verdicts = Verdicts::new(&speculative, &arrivals);
        added.clear();
        // Arrivals cast again in this batch (centre, radius): an arrival whose verdict is clear
        // of every speculative arrival before it can still be disturbed by these, which landed
        // elsewhere than their speculative twins.
        let mut cast_again: Vec<(Point, Real)> = Vec::new();
        let mut cursor = VerdictCursor::new();
        // The sites found by the first prefetch step, by arrival, for the second.
        let mut sites = [InsertSite::default(); SITES];
        for (n, &(ahead, _)) in speculative.iter().take(PREFETCH_EARLY).enumerate() {
            sites[n % SITES] = self.target.grid().prefetch_insert_early(ahead);
        }
        // The other workers make the verdicts ahead of the commit, then spin until it ends
        // instead of going to sleep, so the next batch does not wait for them to wake (a futex
        // round trip per worker and batch).
        let keep_awake = AtomicBool::new(true);
        rayon::scope(|s| {
            for _ in 1..rayon::current_num_threads() {
                s.spawn(|_| {
                    verdicts.fill(&keep_awake);
                    while keep_awake.load(Ordering::Acquire) {
                        std::hint::spin_loop();
                    }
                });
            }
            for (n, (i, guess)) in (j..).zip(&arrivals).enumerate() {
                if let Some(&(ahead, _)) = speculative.get(n + PREFETCH_EARLY) {
                    sites[(n + PREFETCH_EARLY) % SITES] =
                        self.target.grid().prefetch_insert_early(ahead);
                }
                if n + PREFETCH_AHEAD < speculative.len() {
                    self.target
                        .grid()
                        .prefetch_insert(sites[(n + PREFETCH_AHEAD) % SITES]);
                }
                // A changed launch sphere changes the draws of every later event of the batch.
                if self.target.bounding_sphere() != (center, radius) {
                    break;
                }
                let keep = verdicts.get(n, &mut cursor)
                    && (cast_again.is_empty() || guess.is_undisturbed_by(&cast_again));
                let recast;
                let (arrival, rest) = if keep {
                    (guess, self.migrated(run, guess, added))
                } else {
                    recast = arrive(self.target.grid(), center, radius, run, i);
                    cast_again.push((recast.center, recast.radius));
                    (&recast, None)
                };
                let members = match &rest {
                    Some(rest) => std::slice::from_ref(rest),
                    None => arrival.members.as_slice(),
                };
                let trajectories = arrival.trajectories();
                self.commit(progress, members, (trajectories, 0), i, false);
                added.push((rest.unwrap_or(arrival.center), arrival.radius));
            }
            keep_awake.store(false, Ordering::Release);
        });
    }
}

/// A sequential run in progress: the run's description and its state.
pub(crate) struct SequentialGrowth {
    run: SequentialRun,
    growing: Growing,
    /// Scratch space of the batches.
    added: Vec<(Point, Real)>,
}

impl SequentialGrowth {
    /// A run whose target is its first projectile (event 0).
    pub(crate) fn start(run: SequentialRun) -> Self {
        let size = run.source.size();
        let mut target = keeps_bound(&run, GrowingTarget::new(size == 1));
        target.reserve(monomers_of(&run));
        for p in run.source.projectile(0).members {
            target.add(p);
        }
        let events = EventLog {
            ids: (size > 1).then(|| vec![0; size]),
        };
        let growing = Growing {
            target,
            events,
            stats: GrowthStats::default(),
            next_event: 1,
            scratch: Vec::new(),
            traces: Mutex::new(Vec::new()),
        };
        Self {
            run,
            growing,
            added: Vec::with_capacity(MAX_BATCH),
        }
    }

    /// The run continued from `state`, checked against the run: whole projectiles, one event
    /// id per monomer, no event beyond the run's last, positions the grid can index.
    pub(crate) fn restore(run: SequentialRun, state: SequentialState) -> Result<Self, GrowthError> {
        let bad = |reason: String| GrowthError::BadCheckpoint { reason };
        let size = run.source.size();
        let expected = state.next_event.saturating_mul(size as u64);
        if state.positions.len() as u64 != expected || state.next_event == 0 {
            return Err(bad(format!(
                "{} monomers before event {} of projectiles of {size}",
                state.positions.len(),
                state.next_event
            )));
        }
        if size > 1 && state.events.len() != state.positions.len() {
            return Err(bad(format!(
                "{} event ids for {} monomers",
                state.events.len(),
                state.positions.len()
            )));
        }
        if state.next_event > total_events(&run) {
            return Err(bad(format!(
                "event {} beyond the run's {}",
                state.next_event,
                total_events(&run)
            )));
        }
        let target = GrowingTarget::restore(
            &state.positions,
            state.bookkeeping,
            size == 1,
            monomers_of(&run),
        )
        .map_err(|e| bad(e.to_string()))?;
        let target = keeps_bound(&run, target);
        let growing = Growing {
            target,
            events: EventLog {
                ids: (size > 1).then_some(state.events),
            },
            stats: state.stats,
            next_event: state.next_event,
            scratch: Vec::new(),
            traces: Mutex::new(Vec::new()),
        };
        Ok(Self {
            run,
            growing,
            added: Vec::with_capacity(MAX_BATCH),
        })
    }

    /// Monomers of the finished run.
    pub(crate) fn total_work(&self) -> u64 {
        total_monomers(&self.run)
    }

    /// Monomers placed so far.
    pub(crate) fn work_done(&self) -> u64 {
        self.growing.target.len() as u64
    }

    /// Events (projectiles, the first included) of the whole run.
    pub(crate) fn total_events(&self) -> u64 {
        total_events(&self.run)
    }

    pub(crate) fn next_event(&self) -> u64 {
        self.growing.next_event
    }

    pub(crate) fn stats(&self) -> GrowthStats {
        self.growing.stats
    }

    /// The state at this event boundary, enough to continue bit for bit.
    pub(crate) fn state(&self) -> SequentialState {
        let target = &self.growing.target;
        SequentialState {
            positions: target.grid().positions_in_order(),
            events: self.growing.events.to_vec(target.len()),
            next_event: self.growing.next_event,
            stats: self.growing.stats,
            bookkeeping: target.bookkeeping(),
        }
    }

    /// Runs up to `events` more events in order, polling `progress` between batches.
    pub(crate) fn advance(&mut self, events: u64, progress: &dyn Progress) -> Advanced {
        progress.start(self.total_work(), self.work_done());
        // The commit loop runs on a worker thread, so that each batch is shared out by work
        // stealing instead of waking the pool from outside.
        let mut outcome = Advanced::Paused;
        rayon::scope(|_| outcome = self.advance_on_worker(events, progress));
        outcome
    }

    fn advance_on_worker(&mut self, events: u64, progress: &dyn Progress) -> Advanced {
        let run = &self.run;
        let growing = &mut self.growing;
        let total = total_events(run);
        let limit = growing.next_event.saturating_add(events).min(total);
        let build = |from: u64| -> Vec<Projectile> {
            (from..limit.min(from + PREFETCH))
                .into_par_iter()
                .map(|i| run.source.projectile(i))
                .collect()
        };
        let mut ready: Vec<Projectile> = Vec::new();
        while growing.next_event < limit {
            if progress.stop_requested() {
                return Advanced::Stopped;
            }
            if let (Some(BrownianSteps::Fixed(walk)), false, true) = (
                &run.brownian,
                run.rotation,
                rayon::current_num_threads() > 1,
            ) {
                // Walks onto the fixed target in speculative batches, as the ballistic ones.
                let j = growing.next_event;
                let batch = ((j / 64) as usize)
                    .clamp(1, BROWNIAN_BATCH_PER_THREAD * rayon::current_num_threads())
                    .min((limit - j) as usize) as u64;
                growing.step_brownian_batch(run, progress, walk, batch);
            } else if run.rotation || run.brownian.is_some() {
                if ready.is_empty() {
                    ready = build(growing.next_event);
                }
                // These events run one at a time; the next window's projectiles are built on
                // the other workers meanwhile (and the last of them take part when done).
                let from = growing.next_event + ready.len() as u64;
                let mut stopped = false;
                let (_, next) = rayon::join(
                    || {
                        for projectile in ready.drain(..) {
                            if progress.stop_requested() {
                                stopped = true;
                                return;
                            }
                            growing.step_alone(run, progress, projectile);
                        }
                    },
                    || build(from),
                );
                if stopped {
                    return Advanced::Stopped;
                }
                ready = next;
            } else {
                // `limit` is at most the run's last event, so the batch never passes it.
                let j = growing.next_event;
                let batch = ((j / 64) as usize)
                    .clamp(1, MAX_BATCH)
                    .min((limit - j) as usize) as u64;
                growing.step_batch(run, progress, batch, &mut self.added);
            }
        }
        if growing.next_event >= total {
            Advanced::Finished
        } else {
            Advanced::Paused
        }
    }

    /// The aggregate of the run, centred on its centre of mass; `event[i]` is the event (the
    /// projectile index) that added monomer `i`, and storage order is addition order.
    pub(crate) fn finish(self) -> (Aggregate, GrowthStats) {
        let Growing {
            target,
            events,
            stats,
            ..
        } = self.growing;
        let com = target.sum() / target.len() as f64;
        let mut positions = target.into_grid().into_positions();
        positions.iter_mut().for_each(|p| *p -= com);
        let events = events.into_vec(positions.len());
        let aggregate =
            Aggregate::from_parts(positions, events).expect("grown positions are finite");
        (aggregate, stats)
    }
}

/// `target`, keeping a distance bound if `run`'s walks jump onto a fixed target (spinning
/// walks jump by the bounding sphere only).
fn keeps_bound(run: &SequentialRun, target: GrowingTarget) -> GrowingTarget {
    match &run.brownian {
        Some(steps) if steps.jumps() && !run.rotation => target.with_distance_bound(),
        _ => target,
    }
}

/// Monomers of the whole run `run` (saturating, for a run too large to grow anyway).
fn total_monomers(run: &SequentialRun) -> u64 {
    total_events(run).saturating_mul(run.source.size() as u64)
}

/// [`total_monomers`] as a room to reserve; `usize::MAX`, a room never granted, where it does
/// not fit.
fn monomers_of(run: &SequentialRun) -> usize {
    usize::try_from(total_monomers(run)).unwrap_or(usize::MAX)
}

/// Events (projectiles, the initial one included) of the whole run `run`.
fn total_events(run: &SequentialRun) -> u64 {
    let size = run.source.size() as u64;
    match run.stop {
        Stop::Projectiles(k) => k,
        Stop::Monomers(n) => n.div_ceil(size),
    }
}
