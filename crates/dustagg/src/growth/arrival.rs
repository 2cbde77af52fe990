//! One arrival of sequential growth: a projectile on straight trajectories from random
//! directions until it touches the target (or, with rotation, a collision of spinning bodies),
//! and for BAM1/BAM2 runs where its monomer comes to rest after migrating
//! (`growth::migration`). The sequential engine computes arrivals speculatively
//! and commits them in order.

use super::body::{Projectile, ProjectileSource};
use super::migration::{migrate, touched_centre, Migration};
use super::steps::BrownianSteps;
use super::target::GrowingTarget;
use super::trials::first_success;
use super::Stop;
use crate::grid::SpatialGrid;
use crate::math::{
    launch_offset, random_rotation, random_unit_vector, Point, Real, Vector, CONTACT_DISTANCE,
};
use crate::motion::{RigidMotion, ThermalBody, ThermalEncounter};
use crate::query::{
    aggregate_cast, prefetch_cast, rotating_cast, sphere_cast, time_of_approach,
    SPIN_CONTACT_TOLERANCE,
};
use crate::rng::{derived_seed, event_stream, trajectory_stream, EventRng, StreamKind};
use std::cell::RefCell;

/// A sequential run: where projectiles come from, the seed, the family of event streams, and
/// when to stop.
pub(crate) struct SequentialRun {
    /// The projectiles.
    pub source: Box<dyn ProjectileSource>,
    /// Seed of every stream of the run.
    pub seed: u64,
    /// Stream family of the collision events.
    pub kind: StreamKind,
    /// When to stop.
    pub stop: Stop,
    /// Whether both bodies spin (thermal translation and rotation, `ch2-rot`); such runs commit
    /// one arrival at a time.
    pub rotation: bool,
    /// With `rotation`: whether the target spins too. `false` spins the projectile only: the
    /// paper's picture once the target has outgrown its projectiles (`ch2-methods`, eq.
    /// `circ-vel-N`). The target's spin is drawn either way, so the two share every other draw.
    pub target_spin: bool,
    /// Brownian trajectories (`growth::brownian`); such runs commit one arrival at a time.
    pub brownian: Option<BrownianSteps>,
    /// How far each monomer migrates after its ballistic contact (BAM1, BAM2; ballistic
    /// monomer runs only).
    pub migration: Migration,
}

/// One straight trajectory of an arriving projectile's centre.
pub(crate) struct Trajectory {
    pub(crate) origin: Point,
    pub(crate) direction: Vector,
    /// Distance searched along the direction; the hit distance for the final trajectory.
    pub(crate) reach: Real,
}

impl Trajectory {
    /// Whether a sphere of `radius` moved along this trajectory stays clear of contact with
    /// the sphere of `other` about `center` up to its reach.
    pub(crate) fn is_clear_of(&self, radius: Real, center: Point, other: Real) -> bool {
        let distance = radius + other + CONTACT_DISTANCE;
        time_of_approach(self.origin, self.direction, center, distance)
            .is_none_or(|t| t > self.reach)
    }
}

/// Where an arrival's monomers stick: a single monomer needs no allocation, which matters
/// because arrivals are built on worker threads and dropped on the committing one.
pub(crate) enum Placed {
    One(Point),
    Many(Vec<Point>),
}

impl Placed {
    pub(crate) fn as_slice(&self) -> &[Point] {
        match self {
            Placed::One(p) => std::slice::from_ref(p),
            Placed::Many(members) => members,
        }
    }
}

/// The outcome of one arrival.
pub(crate) struct Arrival {
    pub(crate) misses: Vec<Trajectory>,
    pub(crate) hit: Trajectory,
    /// Where the projectile's monomers stick.
    pub(crate) members: Placed,
    /// Final centre and radius of the projectile.
    pub(crate) center: Point,
    pub(crate) radius: Real,
    /// A migrating monomer: where it first touched and the centre it touched.
    pub(crate) migration: Option<Migrated>,
}

/// How a migrating monomer came to rest: its ballistic contact, the index and centre of the
/// monomer it touched first. The migration depends only on monomers within
/// `MIGRATION_REACH` of that centre.
#[derive(Clone, Copy)]
pub(crate) struct Migrated {
    pub(crate) contact: Point,
    pub(crate) touched: u32,
    pub(crate) anchor: Point,
}

thread_local! {
    /// Monomers near a migrating monomer's first contact, per worker thread.
    static NEAR_CONTACT: RefCell<Vec<(u32, Point)>> = const { RefCell::new(Vec::new()) };
}

impl Arrival {
    pub(crate) fn trajectories(&self) -> u64 {
        self.misses.len() as u64 + 1
    }

    /// Whether the arrival is unchanged by the projectiles `added` (centre, radius) committed
    /// after its target snapshot: no trajectory's swept sphere reaches their bounding spheres.
    /// For monomers the test is exact (contact at 2); otherwise it is conservative.
    pub(crate) fn is_undisturbed_by(&self, added: &[(Point, Real)]) -> bool {
        std::iter::once(&self.hit)
            .chain(&self.misses)
            .all(|trajectory| {
                added
                    .iter()
                    .all(|&(center, radius)| trajectory.is_clear_of(self.radius, center, radius))
            })
    }
}

/// Event `j` with both bodies spinning: thermal relative velocity and spins
/// ([`ThermalEncounter`]), contact found in
/// the target's rotating frame; the projectile sticks in the target's body frame. Each
/// trajectory has its own stream, so trajectories are tried on all cores at once. Returns the
/// stuck monomers and the number of trajectories up to the hit.
pub(crate) fn arrive_spinning(
    target: &GrowingTarget,
    projectile: Projectile,
    run: &SequentialRun,
    j: u64,
) -> (Vec<Point>, u64) {
    let event_seed = derived_seed(run.seed, run.kind, j);
    let (com, target_radius) = target.spin_sphere();
    let target_body = target.thermal_body();
    let single = projectile.members.len() == 1;
    let attempt = |k: u64| {
        let mut rng = trajectory_stream(event_seed, k);
        let body = if single {
            projectile.members.clone()
        } else {
            let orientation = random_rotation(&mut rng);
            projectile
                .members
                .iter()
                .map(|q| orientation * *q)
                .collect()
        };
        let encounter = ThermalEncounter::draw(&mut rng, &target_body, &ThermalBody::of(&body));
        let direction = encounter.velocity.normalize();
        let reach = target_radius + projectile.radius + CONTACT_DISTANCE;
        let start = launch_offset(&mut rng, direction, reach, reach + 1.0);
        let motion = RigidMotion {
            start,
            velocity: encounter.velocity,
            target_spin: if run.target_spin {
                encounter.target_spin
            } else {
                Vector::ZERO
            },
            projectile_spin: encounter.projectile_spin,
        };
        rotating_cast(
            target.grid(),
            com,
            target_radius,
            &body,
            projectile.radius,
            &motion,
            SPIN_CONTACT_TOLERANCE,
        )
    };
    let (k, hit) = first_success(rayon::current_num_threads(), attempt);
    (hit.members, k + 1)
}

/// The launch of a projectile of radius `projectile_radius` at the launch sphere of `radius`:
/// the radius of the disk its trajectories start on, how far behind the sphere's centre that
/// disk lies, and how far a trajectory is searched.
#[inline]
fn launch_geometry(radius: Real, projectile_radius: Real) -> (Real, Real, Real) {
    let disk_radius = radius + projectile_radius + CONTACT_DISTANCE;
    let start_distance = disk_radius + 1.0;
    (disk_radius, start_distance, 2.0 * start_distance)
}

/// A trajectory's start and direction: a random direction, and a start on the disk of
/// `disk_radius` across it, `start_distance` behind the launch sphere's centre `center`.
#[inline]
fn draw_launch(
    rng: &mut EventRng,
    center: Point,
    disk_radius: Real,
    start_distance: Real,
) -> (Point, Vector) {
    let direction = random_unit_vector(rng);
    let origin = center + launch_offset(rng, direction, disk_radius, start_distance);
    (origin, direction)
}

/// The first trajectory of an event of single monomers, drawn ahead of its cast, with the
/// event's stream as it is after the draw.
struct FirstLaunch {
    rng: EventRng,
    origin: Point,
    direction: Vector,
}

/// The first trajectory of event `j` of a run of single monomers, as [`arrive`] draws it;
/// `None` for other projectiles.
fn first_launch(center: Point, radius: Real, run: &SequentialRun, j: u64) -> Option<FirstLaunch> {
    if run.source.size() != 1 {
        return None;
    }
    let mut rng = event_stream(run.seed, run.kind, j);
    let (disk_radius, start_distance, _) = launch_geometry(radius, 0.0);
    let (origin, direction) = draw_launch(&mut rng, center, disk_radius, start_distance);
    Some(FirstLaunch {
        rng,
        origin,
        direction,
    })
}

/// Arrivals made in order by one worker. On a grid of at least `prefetch_from` monomers, the
/// memory of each event's first cast is asked for while the event before it runs
/// ([`prefetch_cast`]): there a cast's lines come from memory, each a few hundred nanoseconds,
/// and asked for ahead they arrive together; on smaller grids it costs more instructions
/// than it saves. The arrivals are those of [`arrive`]: an event's first trajectory is drawn
/// ahead from its own stream, which the event then goes on with.
pub(crate) struct ArrivalsInOrder {
    prefetch_from: usize,
    /// The next event and its first trajectory, drawn and prefetched.
    next: Option<(u64, FirstLaunch)>,
}

impl ArrivalsInOrder {
    /// A worker's arrivals, prefetched on grids of at least `prefetch_from` monomers.
    pub(crate) fn new(prefetch_from: usize) -> Self {
        Self {
            prefetch_from,
            next: None,
        }
    }

    /// Event `j` of the batch that ends before `end`, from the launch sphere `(center,
    /// radius)`.
    pub(crate) fn arrive(
        &mut self,
        grid: &SpatialGrid,
        (center, radius): (Point, Real),
        run: &SequentialRun,
        j: u64,
        end: u64,
    ) -> Arrival {
        if grid.len() < self.prefetch_from {
            return arrive(grid, center, radius, run, j);
        }
        let first = match self.next.take() {
            Some((i, first)) if i == j => Some(first),
            _ => None,
        };
        if j + 1 < end {
            if let Some(next) = first_launch(center, radius, run, j + 1) {
                let (_, _, reach) = launch_geometry(radius, 0.0);
                prefetch_cast(grid, next.origin, next.direction, reach);
                self.next = Some((j + 1, next));
            }
        }
        arrive_drawn(grid, center, radius, run, j, first)
    }
}

/// Event `j`: draws trajectories aimed at the launch sphere `(center, radius)` until the
/// projectile touches the target.
pub(crate) fn arrive(
    grid: &SpatialGrid,
    center: Point,
    radius: Real,
    run: &SequentialRun,
    j: u64,
) -> Arrival {
    arrive_drawn(grid, center, radius, run, j, None)
}

/// [`arrive`], with the first trajectory `first` already drawn ([`first_launch`]).
fn arrive_drawn(
    grid: &SpatialGrid,
    center: Point,
    radius: Real,
    run: &SequentialRun,
    j: u64,
    first: Option<FirstLaunch>,
) -> Arrival {
    let (mut rng, mut first_ray) = match first {
        Some(f) => (f.rng, Some((f.origin, f.direction))),
        None => (event_stream(run.seed, run.kind, j), None),
    };
    // Single monomers (PCA) are not asked of the source: they need no allocation.
    let projectile = if run.source.size() == 1 {
        Projectile {
            members: Vec::new(),
            radius: 0.0,
        }
    } else {
        run.source.projectile(j)
    };
    let projectile_radius = projectile.radius;
    let (disk_radius, start_distance, reach) = launch_geometry(radius, projectile_radius);
    let single = projectile.members.len() <= 1;
    let mut members = projectile.members;
    let body = if single { Vec::new() } else { members.clone() };
    let mut misses = Vec::new();
    loop {
        let rotation = (!single).then(|| random_rotation(&mut rng));
        let (origin, direction) = match first_ray.take() {
            Some(ray) => ray,
            None => draw_launch(&mut rng, center, disk_radius, start_distance),
        };
        let hit = match rotation {
            None => sphere_cast(grid, origin, direction, reach),
            Some(rotation) => {
                for (m, q) in members.iter_mut().zip(&body) {
                    *m = rotation * *q + origin;
                }
                aggregate_cast(grid, &members, direction, reach)
            }
        };
        match hit {
            Some(hit) => {
                let t = hit.time_of_impact;
                let hit_target = hit.target;
                let shift = direction * t;
                let mut migration = None;
                let members = if single {
                    let contact = origin + shift;
                    // PCA asks nothing more of the grid; a migrating monomer needs the centre
                    // it touched.
                    let anchor = (run.migration != Migration::None)
                        .then(|| touched_centre(grid, hit_target, contact))
                        .flatten();
                    match anchor {
                        Some(anchor) => {
                            migration = Some(Migrated {
                                contact,
                                touched: hit_target,
                                anchor,
                            });
                            Placed::One(NEAR_CONTACT.with_borrow_mut(|near| {
                                migrate(grid, hit_target, anchor, contact, run.migration, near)
                            }))
                        }
                        _ => Placed::One(contact),
                    }
                } else {
                    members.iter_mut().for_each(|m| *m += shift);
                    Placed::Many(members)
                };
                let hit = Trajectory {
                    origin,
                    direction,
                    reach: t,
                };
                let center = match members {
                    Placed::One(p) => p,
                    Placed::Many(_) => origin + shift,
                };
                return Arrival {
                    misses,
                    hit,
                    members,
                    center,
                    radius: projectile_radius,
                    migration,
                };
            }
            None => misses.push(Trajectory {
                origin,
                direction,
                reach,
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::growth::body::Monomers;

    fn same_trajectory(a: &Trajectory, b: &Trajectory) -> bool {
        a.origin == b.origin && a.direction == b.direction && a.reach == b.reach
    }

    /// Arrivals made in order, with their first trajectories drawn ahead, are those made one
    /// by one: every trajectory, missed or hit, and where the monomer sticks. A ball of
    /// lattice sites, half of them taken, is missed by some first trajectories, so the check
    /// covers events whose stream goes on after the draw made ahead.
    #[test]
    fn arrivals_in_order_are_those_made_one_by_one() {
        let mut grid = SpatialGrid::new_compact();
        let mut rng = event_stream(11, StreamKind::PcaMonomer, 0);
        for x in -6i32..=6 {
            for y in -6i32..=6 {
                for z in -6i32..=6 {
                    let p = Point::new(x as Real, y as Real, z as Real) * 2.0;
                    if p.length() <= 12.0 && random_unit_vector(&mut rng).x > 0.0 {
                        grid.insert(p);
                    }
                }
            }
        }
        let run = SequentialRun {
            source: Box::new(Monomers),
            seed: 5,
            kind: StreamKind::PcaMonomer,
            stop: Stop::Monomers(1_000),
            rotation: false,
            target_spin: true,
            brownian: None,
            migration: Migration::None,
        };
        let sphere = (Point::ZERO, grid.radius_about_origin().expect("not empty"));
        let mut order = ArrivalsInOrder::new(0);
        let mut missed_first = 0;
        // Consecutive events, then a gap (a worker that took another share of the batch).
        for j in (0..40).chain(45..60).chain([70]) {
            let ahead = order.arrive(&grid, sphere, &run, j, 64);
            let alone = arrive(&grid, sphere.0, sphere.1, &run, j);
            assert_eq!(ahead.misses.len(), alone.misses.len(), "event {j}");
            for (a, b) in ahead.misses.iter().zip(&alone.misses) {
                assert!(
                    same_trajectory(a, b),
                    "event {j}: a missed trajectory differs"
                );
            }
            assert!(same_trajectory(&ahead.hit, &alone.hit), "event {j}");
            assert_eq!(ahead.center, alone.center, "event {j}");
            missed_first += usize::from(!alone.misses.is_empty());
        }
        assert!(missed_first >= 5, "{missed_first} events missed first");
    }
}
