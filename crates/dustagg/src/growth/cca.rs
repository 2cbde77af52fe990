//! Ballistic cluster-cluster aggregation (BCCA): `2^L` monomers collide pairwise, then the
//! dimers pairwise, and so on for `L` levels; every collision joins two clusters of equal mass.
//! With rotation both clusters of every collision spin (paper `ch2-rot`; Paszun & Dominik
//! 2006); with Brownian steps the clusters meet by random walks ([`super::brownian`]; small
//! steps give DLCA).
//!
//! Storage keeps the history: after level `j` every block of `2^j` consecutive monomers is one
//! cluster, held in its own centre-of-mass frame, so every sub-cluster of the final aggregate
//! is a contiguous block. Collision `i` of level `j` joins blocks `2i` and `2i + 1` of level
//! `j - 1` and draws from stream `2^L - 2^(L-j+1) + i` (collisions numbered level by level:
//! this number is the run's event). The collisions of one level are independent and run in
//! parallel; the result does not depend on the thread count, nor on where a run is paused,
//! snapshotted or resumed, since the positions and the next event are the whole state.

use super::progress::{Advanced, GrowthStats, Progress};
use super::steps::{drag_body, BrownianSteps};
use super::trials::first_success;
use super::GrowthError;
use crate::aggregate::{center_of_mass, max_center_distance, Aggregate};
use crate::grid::SpatialGrid;
use crate::math::{launch_offset, random_rotation, random_unit_vector, Point, CONTACT_DISTANCE};
use crate::motion::{RigidMotion, ThermalBody, ThermalEncounter};
use crate::query::{projected_cast_placed, rotating_cast, PlacedBody, SPIN_CONTACT_TOLERANCE};
use crate::rng::{derived_seed, event_stream, trajectory_stream, EventRng, StreamKind};
use rayon::prelude::*;

/// Monomers of work between two polls of [`Progress::stop_requested`]: a whole level of a run
/// of 2^20 monomers, so such runs share out each level at once (about a second at most between
/// polls).
const MONOMERS_PER_POLL: usize = 1 << 20;
/// Monomers of the collisions run as one task: the first levels' collisions of a few monomers
/// each are too small to be shared out and reported one by one.
const MONOMERS_PER_TASK: usize = 1 << 12;

/// A CCA run: `2^levels` monomers, the seed of every stream, whether both clusters of a
/// collision spin, and the Brownian steps if the clusters meet by random walks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CcaRun {
    pub levels: u32,
    pub seed: u64,
    pub rotation: bool,
    pub walk: Option<BrownianSteps>,
}

impl CcaRun {
    /// The CCA run `params` describe (`params` valid, mode CCA).
    pub(crate) fn of(params: &super::GrowthParams) -> Self {
        Self {
            levels: params.n.unwrap_or(1).trailing_zeros(),
            seed: params.seed,
            rotation: params.rotation == Some(true),
            walk: params.brownian_walk(),
        }
    }
}

/// A CCA run in progress: every monomer, the next collision, and the statistics so far.
pub(crate) struct CcaGrowth {
    run: CcaRun,
    positions: Vec<Point>,
    next_event: u64,
    stats: GrowthStats,
}

/// The level of collision `event` of a run of `n` monomers, and the level's first collision.
fn level_of(n: usize, event: u64) -> (u32, u64) {
    let mut level = 1;
    loop {
        let first = (n - (n >> (level - 1))) as u64;
        let count = (n >> level) as u64;
        if event < first + count {
            return (level, first);
        }
        level += 1;
    }
}

impl CcaGrowth {
    /// A run of `2^levels` separate monomers, all at the origin of their own frames.
    pub(crate) fn start(run: CcaRun) -> Self {
        Self {
            run,
            positions: vec![Point::ZERO; 1 << run.levels],
            next_event: 0,
            stats: GrowthStats::default(),
        }
    }

    /// The run continued from `positions` (every monomer, as [`Self::positions`] gave them)
    /// before collision `next_event`.
    pub(crate) fn restore(
        run: CcaRun,
        positions: Vec<Point>,
        next_event: u64,
        stats: GrowthStats,
    ) -> Result<Self, GrowthError> {
        let n = 1usize << run.levels;
        let run = Self {
            run,
            positions,
            next_event,
            stats,
        };
        if run.positions.len() != n {
            return Err(GrowthError::BadCheckpoint {
                reason: format!("{} monomers for a CCA run of {n}", run.positions.len()),
            });
        }
        if next_event > run.total_events() {
            return Err(GrowthError::BadCheckpoint {
                reason: format!("event {next_event} beyond the run's {}", run.total_events()),
            });
        }
        if let Some(index) = run.positions.iter().position(|p| !p.is_finite()) {
            return Err(GrowthError::BadCheckpoint {
                reason: format!("monomer {index} has a non-finite coordinate"),
            });
        }
        Ok(run)
    }

    /// Collisions of the whole run, `2^L - 1`.
    pub(crate) fn total_events(&self) -> u64 {
        (1u64 << self.run.levels) - 1
    }

    pub(crate) fn next_event(&self) -> u64 {
        self.next_event
    }

    pub(crate) fn stats(&self) -> GrowthStats {
        self.stats
    }

    /// Every monomer: the blocks of finished collisions merged, the others as they were.
    pub(crate) fn positions(&self) -> &[Point] {
        &self.positions
    }

    /// Runs up to `events` more collisions, in event order.
    pub(crate) fn advance(&mut self, events: u64, progress: &dyn Progress) -> Advanced {
        let n = self.positions.len();
        let total = self.total_events();
        progress.start(total, self.next_event);
        let limit = self.next_event.saturating_add(events).min(total);
        let threads = rayon::current_num_threads();
        while self.next_event < limit {
            if progress.stop_requested() {
                return Advanced::Stopped;
            }
            let (level, first_event) = level_of(n, self.next_event);
            let block = 1usize << level;
            let count = (n >> level) as u64;
            let first = self.next_event - first_event;
            let per_poll = (MONOMERS_PER_POLL / block).max(threads) as u64;
            let chunk = (count - first).min(limit - self.next_event).min(per_poll);
            // Spinning collisions try trajectories in parallel only when the level's
            // collisions are too few to occupy every thread (the result is the same either way).
            let width = if n / block >= threads { 1 } else { threads };
            let CcaRun {
                seed,
                rotation,
                walk,
                ..
            } = self.run;
            let range = first as usize * block..(first + chunk) as usize * block;
            // Small collisions go in groups, one task and one progress report each.
            let group = (MONOMERS_PER_TASK / block).max(1);
            let level_stats: Vec<GrowthStats> = self.positions[range]
                .par_chunks_mut(block * group)
                .enumerate()
                .map(|(g, clusters)| {
                    let mut stats = GrowthStats::default();
                    for (k, cluster) in clusters.chunks_mut(block).enumerate() {
                        let event = first_event + first + (g * group + k) as u64;
                        let (trajectories, jumps) =
                            collision(cluster, seed, event, rotation, &walk, width);
                        stats += GrowthStats::one_collision(trajectories, jumps);
                    }
                    progress.advance(stats.collisions);
                    stats
                })
                .collect();
            for s in level_stats {
                self.stats += s;
            }
            self.next_event += chunk;
        }
        if self.next_event == total {
            Advanced::Finished
        } else {
            Advanced::Paused
        }
    }

    /// The aggregate of a finished run; `event[i] = i`, the history being the blocks.
    pub(crate) fn finish(self) -> (Aggregate, GrowthStats) {
        let n = self.positions.len() as u64;
        let aggregate = Aggregate::from_parts(self.positions, (0..n).collect())
            .expect("grown positions are finite");
        (aggregate, self.stats)
    }
}

/// Collision `event`: joins the two halves of `cluster` and moves the result to its centre of
/// mass. Returns the number of trajectories (Brownian: straight steps) and of Brownian jumps.
fn collision(
    cluster: &mut [Point],
    seed: u64,
    event: u64,
    rotation: bool,
    walk: &Option<BrownianSteps>,
    width: usize,
) -> (u64, u64) {
    let mut rng = event_stream(seed, StreamKind::CcaCollision, event);
    let half = cluster.len() / 2;
    let (a, b) = cluster.split_at_mut(half);
    let trajectories = match (walk, rotation) {
        (Some(steps), spinning) => {
            let walk = &steps.walk(|| (drag_body(a), drag_body(b)));
            if spinning {
                super::brownian::collide_spinning(a, b, walk, &mut rng)
            } else {
                super::brownian::collide(a, b, walk, &mut rng)
            }
        }
        (None, true) => {
            let event_seed = derived_seed(seed, StreamKind::CcaCollision, event);
            (collide_spinning(a, b, event_seed, width), 0)
        }
        (None, false) => (collide(a, b, &mut rng), 0),
    };
    let com = center_of_mass(cluster);
    cluster.iter_mut().for_each(|p| *p -= com);
    trajectories
}

/// Sticks cluster `b` onto cluster `a` (both in their centre-of-mass frames): `b` gets a uniform
/// random orientation, then arrives from a uniform random direction with an impact parameter
/// uniform over a disk of radius `R_a + R_b + 2`. Rotating only `b` is statistically the same
/// as rotating both, since `a`'s orientation is already uniform relative to the direction.
/// Returns the number of trajectories drawn.
fn collide(a: &[Point], b: &mut [Point], rng: &mut EventRng) -> u64 {
    let radius_a = max_center_distance(a, Point::ZERO);
    let radius_b = max_center_distance(b, Point::ZERO);
    let radii = radius_a + radius_b;
    let start_distance = radii + CONTACT_DISTANCE + 1.0;
    let mut trajectories = 0;
    loop {
        trajectories += 1;
        let rotation = random_rotation(rng);
        let direction = random_unit_vector(rng);
        let offset = launch_offset(rng, direction, radii + CONTACT_DISTANCE, start_distance);
        let body = PlacedBody::moved(b, rotation, offset);
        if let Some(hit) = projected_cast_placed(a, body, direction, 2.0 * start_distance) {
            // Placed as the cast placed it, then moved to the contact.
            let shift = direction * hit.time_of_impact;
            let stick = |q: &mut Point| *q = (rotation * *q + offset) + shift;
            if b.len() < PLACED_IN_PARALLEL_FROM {
                b.iter_mut().for_each(stick);
            } else {
                b.par_iter_mut().with_min_len(1 << 13).for_each(stick);
            }
            return trajectories;
        }
    }
}

/// Moving clusters from which the monomers are stuck on in parallel.
const PLACED_IN_PARALLEL_FROM: usize = 1 << 15;

/// Sticks cluster `b` onto cluster `a` (both in their centre-of-mass frames) with thermal
/// translation and spin of both; `b` is returned in `a`'s body frame at contact. Each
/// trajectory has its own stream (from `event_seed`), and `width` are tried at once. Returns
/// the number of trajectories up to the hit.
fn collide_spinning(a: &[Point], b: &mut [Point], event_seed: u64, width: usize) -> u64 {
    let grid = SpatialGrid::from_points(a);
    let target = ThermalBody::of(a);
    let radius_a = max_center_distance(a, Point::ZERO);
    let radius_b = max_center_distance(b, Point::ZERO);
    let b_start: &[Point] = b;
    let attempt = |k: u64| {
        let mut rng = trajectory_stream(event_seed, k);
        let orientation = random_rotation(&mut rng);
        let body: Vec<Point> = b_start.iter().map(|q| orientation * *q).collect();
        let encounter = ThermalEncounter::draw(&mut rng, &target, &ThermalBody::of(&body));
        let direction = encounter.velocity.normalize();
        let reach = radius_a + radius_b + CONTACT_DISTANCE;
        let start = launch_offset(&mut rng, direction, reach, reach + 1.0);
        let motion = RigidMotion {
            start,
            velocity: encounter.velocity,
            target_spin: encounter.target_spin,
            projectile_spin: encounter.projectile_spin,
        };
        rotating_cast(
            &grid,
            Point::ZERO,
            radius_a,
            &body,
            radius_b,
            &motion,
            SPIN_CONTACT_TOLERANCE,
        )
    };
    let (k, hit) = first_success(width, attempt);
    b.copy_from_slice(&hit.members);
    k + 1
}
