//! Rotating cast: the first contact of a translating, spinning rigid body with a spinning
//! target, searched in the target's rotating frame so that a step moves the projectile only
//! (O(N_p) at most), never the target (the paper's bottleneck, `ch2-methods`).
//!
//! Each projectile member keeps a time before which it cannot touch the target; a priority
//! queue takes the member with the earliest such time, which is where the search stands, and
//! measures it again. Two bounds give that time:
//!
//! - *Swept chords.* In the target frame a member moves on a curve whose acceleration is at
//!   most `A` (below), so over an interval `dt` it stays within `A dt^2 / 8` of the chord
//!   between its end points. With `dt` chosen so that this is at most `SWEEP_SLACK`, the chord
//!   is cast against the target's spheres at the inflated contact distance `2 + SWEEP_SLACK`
//!   (one grid sphere cast): the member cannot touch before the chord first comes that close.
//!   Members crossing the fluffy outskirts of a target thus advance by whole intervals.
//! - *Conservative advancement* (Mirtich 1996) near contact: no point of the projectile moves
//!   faster than `V = |v| + |w_p| R_p + |w_t| (D + R_p)` in the target frame while its centre is
//!   within `D = R_t + R_p + 2` of the target's, so a member at gap `g` (centre distance minus
//!   2) cannot touch before `t + g / V`.
//!
//! The search stops when a member's gap is below `tolerance`: the sticking pair is at
//! `2 + tolerance` at most, and since every bound is a lower bound, no pair is ever closer
//! than 2 and no earlier contact is skipped.

use super::sphere_cast::segment_cast;
use crate::grid::{SpatialGrid, CELL_SIZE};
use crate::math::{Point, Real, Rotation, CONTACT_DISTANCE};
use crate::motion::RigidMotion;
use rayon::prelude::*;
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// Largest distance of a member's path from its chord over one sweep interval.
const SWEEP_SLACK: Real = 0.1;
const _: () = assert!(CONTACT_DISTANCE + SWEEP_SLACK <= CELL_SIZE);
/// Member measurements after which a trajectory that has not touched is given up as a miss
/// (only a trajectory that grazes the target for ever could take that many).
const MAX_STEPS: u64 = 20_000_000;
/// Projectiles at least this large measure their first bounds in parallel.
const PARALLEL_MEMBERS: usize = 2048;

/// The first contact found by [`rotating_cast`].
#[derive(Clone, Debug, PartialEq)]
pub struct RotatingHit {
    /// Time of the contact (units of the motion).
    pub time: Real,
    /// The projectile's monomers at contact, in the target's frame (grid coordinates).
    pub members: Vec<Point>,
    /// Member measurements taken.
    pub steps: u64,
}

/// Bounds on how a projectile point moves in the target frame while the projectile's centre
/// is within `reach` of the target's.
#[derive(Clone, Copy, Debug)]
struct MotionBounds {
    /// Largest speed `V`.
    speed: Real,
    /// `|v|`, `|w_p|` and `|w_t|`, for the speed bound of one member.
    linear: Real,
    projectile_spin: Real,
    target_spin: Real,
    /// Sweep interval: over this time a point stays within `SWEEP_SLACK` of its chord.
    interval: Real,
}

impl MotionBounds {
    /// With `x = R_t(t)^T u`, `u = s + v t + R_p(t) q`: `|x'| <= |u'| + |w_t| |u|` and
    /// `|x''| <= |u''| + 2 |w_t| |u'| + |w_t|^2 |u|`, where `|u'| <= |v| + |w_p| R_p`,
    /// `|u''| <= |w_p|^2 R_p` and `|u| <= reach + R_p`.
    fn new(motion: &RigidMotion, projectile_radius: Real, reach: Real) -> Self {
        let (w_t, w_p) = (motion.target_spin.length(), motion.projectile_spin.length());
        let lever = reach + projectile_radius;
        let lab_speed = motion.velocity.length() + w_p * projectile_radius;
        let speed = lab_speed + w_t * lever;
        let acceleration =
            w_p * w_p * projectile_radius + 2.0 * w_t * lab_speed + w_t * w_t * lever;
        let interval = if acceleration > 0.0 {
            (8.0 * SWEEP_SLACK / acceleration).sqrt()
        } else {
            Real::INFINITY
        };
        Self {
            speed,
            linear: motion.velocity.length(),
            projectile_spin: w_p,
            target_spin: w_t,
            interval,
        }
    }

    /// Speed bound of the member at body distance `arm` from the projectile's centre of mass
    /// while it stays within `lever` of the target's centre: `|v| + |w_p| arm + |w_t| lever`
    /// (at most [`Self::speed`]). Near contact this is what limits conservative advancement:
    /// the touching members of a spinning projectile are rarely its farthest, and the target's
    /// spin moves them by their own distance from its axis, not by the farthest reach.
    #[inline]
    fn member_speed(&self, arm: Real, lever: Real) -> Real {
        (self.linear + self.projectile_spin * arm + self.target_spin * lever).min(self.speed)
    }
}

/// What one measurement of a member found.
enum Measured {
    /// Within `tolerance` of contact.
    Touching,
    /// Cannot touch before this time.
    SafeUntil(Real),
}

/// A member's safe time in the priority queue: earliest first, ties by member index.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pending {
    time: Real,
    member: u32,
}

impl Eq for Pending {}

impl PartialOrd for Pending {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Pending {
    fn cmp(&self, other: &Self) -> Ordering {
        self.time
            .total_cmp(&other.time)
            .then(self.member.cmp(&other.member))
    }
}

/// One rotating search: the target, the projectile and its motion.
struct Search<'a> {
    grid: &'a SpatialGrid,
    center: Point,
    radius: Real,
    bounds: MotionBounds,
    /// Start of the search and origin of the lattice of sweep end times.
    t0: Real,
    /// End of the search: the projectile's centre leaves the reach sphere for good.
    t_out: Real,
    tolerance: Real,
}

/// The projectile's orientation and offset at a time (see [`RigidMotion::transform`]).
type Placement = (Rotation, Point);

impl Search<'_> {
    /// End of the sweep interval that starts at `t`: the next point of the lattice
    /// `t0 + k interval`, so that members sweeping freely share their end times and the
    /// placements there are computed once.
    fn sweep_end(&self, t: Real) -> Real {
        let interval = self.bounds.interval;
        let mut k = ((t - self.t0) / interval).floor() + 1.0;
        if self.t0 + k * interval <= t {
            k += 1.0;
        }
        (self.t0 + k * interval).min(self.t_out)
    }

    /// Measures body point `q` at time `t`; `placement(t)` gives the motion's transform.
    fn measure(
        &self,
        q: Point,
        t: Real,
        placement: &mut impl FnMut(Real) -> Placement,
    ) -> Measured {
        let speed = self.bounds.speed;
        let place = |(rotation, offset): Placement| rotation * q + offset + self.center;
        let y = place(placement(t));
        let end = self.sweep_end(t);
        let outside = (y - self.center).length() - self.radius - CONTACT_DISTANCE;
        if outside > 0.0 && (end <= t || outside >= speed * (end - t)) {
            // The member cannot reach the target's sphere within the interval; `t_out` ends
            // the search (the projectile leaves for good, or the step ends).
            if end <= t {
                return Measured::SafeUntil(Real::INFINITY);
            }
            return Measured::SafeUntil(t + outside / speed);
        }
        if end > t {
            let chord = place(placement(end)) - y;
            let length = chord.length();
            if length > 0.0 {
                match segment_cast(
                    self.grid,
                    y,
                    chord / length,
                    length,
                    CONTACT_DISTANCE + SWEEP_SLACK,
                ) {
                    None => return Measured::SafeUntil(end),
                    Some(hit) if hit.time_of_impact > 0.0 => {
                        // The start is farther than 2 + SWEEP_SLACK from every centre.
                        let swept = t + (end - t) * (hit.time_of_impact / length);
                        return Measured::SafeUntil(swept.max(t + SWEEP_SLACK / speed));
                    }
                    Some(_) => {}
                }
            }
        }
        let gap = self
            .grid
            .nearest_within(y, CONTACT_DISTANCE + SWEEP_SLACK)
            .map_or(SWEEP_SLACK, |(_, distance)| distance - CONTACT_DISTANCE);
        if gap <= self.tolerance {
            Measured::Touching
        } else {
            // While the member moves less than `gap` it stays within `|y - c| + gap` of the
            // target's centre, so at most this fast; it cannot close the gap sooner.
            let lever = (y - self.center).length() + gap;
            let member_speed = self.bounds.member_speed(q.length(), lever);
            Measured::SafeUntil(t + gap / member_speed)
        }
    }
}

/// Placements already computed, by the bits of their time; cleared when it grows large
/// (the times of conservative-advancement steps rarely repeat).
struct PlacementCache<'a> {
    motion: &'a RigidMotion,
    known: rustc_hash::FxHashMap<u64, Placement>,
}

impl PlacementCache<'_> {
    const MAX_ENTRIES: usize = 4096;

    fn get(&mut self, t: Real) -> Placement {
        if self.known.len() >= Self::MAX_ENTRIES {
            self.known.clear();
        }
        let motion = self.motion;
        *self
            .known
            .entry(t.to_bits())
            .or_insert_with(|| motion.transform(t))
    }
}

/// Contact tolerance of every spinning collision in growth: the sticking pair ends at
/// `2 + SPIN_CONTACT_TOLERANCE` at most (in `r0`).
pub const SPIN_CONTACT_TOLERANCE: Real = 1e-10;

/// First contact of the projectile `members` (body coordinates about its centre of mass,
/// largest centre distance `projectile_radius`) moving as `motion` relative to the target in
/// `grid`, which spins about `target_center` (grid coordinates) and has all centres within
/// `target_radius` of it. Returns `None` if the projectile passes by.
pub fn rotating_cast(
    grid: &SpatialGrid,
    target_center: Point,
    target_radius: Real,
    members: &[Point],
    projectile_radius: Real,
    motion: &RigidMotion,
    tolerance: Real,
) -> Option<RotatingHit> {
    let body = RotatingBody {
        members,
        radius: projectile_radius,
    };
    rotating_cast_until(
        grid,
        target_center,
        target_radius,
        body,
        motion,
        Real::INFINITY,
        tolerance,
    )
}

/// A rigid projectile: members in body coordinates about its centre of mass, and their
/// largest distance from it.
#[derive(Clone, Copy, Debug)]
pub struct RotatingBody<'a> {
    /// Member centres, body coordinates.
    pub members: &'a [Point],
    /// Largest member distance from the centre of mass.
    pub radius: Real,
}

/// [`rotating_cast`] over the times `0 ..= max_time` only: one straight, spinning step of a
/// Brownian walk.
pub fn rotating_cast_until(
    grid: &SpatialGrid,
    target_center: Point,
    target_radius: Real,
    body: RotatingBody,
    motion: &RigidMotion,
    max_time: Real,
    tolerance: Real,
) -> Option<RotatingHit> {
    let (members, projectile_radius) = (body.members, body.radius);
    let reach = target_radius + projectile_radius + CONTACT_DISTANCE;
    let (t_in, t_out) = sphere_crossing(motion, reach)?;
    let t_out = t_out.min(max_time);
    if t_in.max(0.0) > t_out {
        return None;
    }
    let bounds = MotionBounds::new(motion, projectile_radius, reach);
    if bounds.speed == 0.0 {
        return None;
    }
    let t0 = t_in.max(0.0);
    let search = Search {
        grid,
        center: target_center,
        radius: target_radius,
        bounds,
        t0,
        t_out,
        tolerance,
    };
    // Every member starts at t0 and sweeps to the same first lattice time.
    let first_end = search.sweep_end(t0);
    let (at_start, at_first_end) = (motion.transform(t0), motion.transform(first_end));
    let first = |(j, q): (usize, &Point)| {
        let mut placement = |t: Real| match t {
            t if t == t0 => at_start,
            t if t == first_end => at_first_end,
            t => motion.transform(t),
        };
        let time = match search.measure(*q, t0, &mut placement) {
            Measured::Touching => t0,
            Measured::SafeUntil(time) => time,
        };
        Reverse(Pending {
            time,
            member: j as u32,
        })
    };
    let pending: Vec<Reverse<Pending>> = if members.len() >= PARALLEL_MEMBERS {
        members
            .par_iter()
            .enumerate()
            .with_min_len(512)
            .map(first)
            .collect()
    } else {
        members.iter().enumerate().map(first).collect()
    };
    let mut queue = BinaryHeap::from(pending);
    let mut cache = PlacementCache {
        motion,
        known: Default::default(),
    };
    let mut steps = members.len() as u64;
    // The earliest member is measured and, unless it touches, its entry is moved to its new
    // time in place (one sift instead of a pop and a push); the order is total, so the
    // sequence of members measured is that of any priority queue.
    while let Some(mut earliest) = queue.peek_mut() {
        let Reverse(next) = *earliest;
        if next.time > t_out || steps >= MAX_STEPS {
            return None;
        }
        steps += 1;
        let q = members[next.member as usize];
        match search.measure(q, next.time, &mut |t| cache.get(t)) {
            Measured::Touching => {
                let (rotation, offset) = motion.transform(next.time);
                let placed = members
                    .iter()
                    .map(|q| rotation * *q + offset + target_center)
                    .collect();
                return Some(RotatingHit {
                    time: next.time,
                    members: placed,
                    steps,
                });
            }
            Measured::SafeUntil(time) => earliest.0.time = time,
        }
    }
    None
}

/// Brute-force twin of [`rotating_cast`]: conservative advancement of the whole projectile,
/// the gap measured against every target sphere at every step. Slow; for tests.
pub fn rotating_cast_brute_force(
    targets: &[Point],
    target_center: Point,
    target_radius: Real,
    members: &[Point],
    projectile_radius: Real,
    motion: &RigidMotion,
    tolerance: Real,
) -> Option<RotatingHit> {
    let reach = target_radius + projectile_radius + CONTACT_DISTANCE;
    let (t_in, t_out) = sphere_crossing(motion, reach)?;
    let speed = MotionBounds::new(motion, projectile_radius, reach).speed;
    if speed == 0.0 {
        return None;
    }
    let mut t = t_in.max(0.0);
    let mut steps = 0;
    while t <= t_out && steps < MAX_STEPS {
        steps += 1;
        let (rotation, offset) = motion.transform(t);
        let placed: Vec<Point> = members
            .iter()
            .map(|q| rotation * *q + offset + target_center)
            .collect();
        let gap = placed
            .iter()
            .flat_map(|y| targets.iter().map(move |c| (*y - *c).length()))
            .fold(Real::INFINITY, Real::min)
            - CONTACT_DISTANCE;
        if gap <= tolerance {
            return Some(RotatingHit {
                time: t,
                members: placed,
                steps,
            });
        }
        t += gap / speed;
    }
    None
}

/// Interval of times during which the projectile's centre is within `reach` of the target's.
fn sphere_crossing(motion: &RigidMotion, reach: Real) -> Option<(Real, Real)> {
    let (p, v) = (motion.start, motion.velocity);
    let a = v.length_squared();
    if a == 0.0 {
        return None;
    }
    let b = p.dot(v);
    let c = p.length_squared() - reach * reach;
    let discriminant = b * b - a * c;
    if discriminant < 0.0 {
        return None;
    }
    let root = discriminant.sqrt();
    let t_out = (-b + root) / a;
    (t_out >= 0.0).then_some(((-b - root) / a, t_out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vector;
    use crate::query::sphere_cast;

    #[test]
    fn without_spin_it_finds_the_ballistic_contact() {
        let targets: Vec<Point> = (0..20)
            .map(|i| Point::new(2.0 * i as f64 - 19.0, 0.3 * (i % 3) as f64, 0.0))
            .collect();
        let grid = SpatialGrid::from_points(&targets);
        for k in 0..20 {
            let start = Point::new(-5.0 + k as f64 * 0.7, 0.9, 40.0);
            let motion = RigidMotion {
                start,
                velocity: Vector::new(0.0, 0.0, -3.0),
                target_spin: Vector::ZERO,
                projectile_spin: Vector::ZERO,
            };
            let rotating = rotating_cast(
                &grid,
                Point::ZERO,
                20.0,
                &[Point::ZERO],
                0.0,
                &motion,
                1e-11,
            );
            let ballistic = sphere_cast(&grid, start, Vector::new(0.0, 0.0, -1.0), 100.0);
            match (rotating, ballistic) {
                (Some(r), Some(b)) => {
                    assert!(
                        (r.time * 3.0 - b.time_of_impact).abs() < 1e-9,
                        "{} vs {}",
                        r.time * 3.0,
                        b.time_of_impact
                    );
                    let d = targets
                        .iter()
                        .map(|c| (*c - r.members[0]).length())
                        .fold(f64::INFINITY, f64::min);
                    assert!((2.0 - 1e-12..=2.0 + 1e-10).contains(&d));
                }
                (None, None) => {}
                other => panic!("disagree: {other:?}"),
            }
        }
    }

    #[test]
    fn a_spinning_target_is_touched_without_overlap() {
        let targets: Vec<Point> = (0..30)
            .map(|i| Point::new(2.0 * (i % 6) as f64 - 5.0, 2.0 * (i / 6) as f64 - 4.0, 0.0))
            .collect();
        let grid = SpatialGrid::from_points(&targets);
        let members = [Point::new(-1.0, 0.0, 0.0), Point::new(1.0, 0.0, 0.0)];
        let mut hits = 0;
        for k in 0..50 {
            let motion = RigidMotion {
                start: Point::new(0.3 * k as f64 - 7.0, 1.1, 30.0),
                velocity: Vector::new(0.0, 0.0, -1.0),
                target_spin: Vector::new(0.05, 0.2, 0.4),
                projectile_spin: Vector::new(1.0, 0.0, 0.3),
            };
            if let Some(hit) = rotating_cast(&grid, Point::ZERO, 9.0, &members, 1.0, &motion, 1e-11)
            {
                hits += 1;
                let d = hit
                    .members
                    .iter()
                    .flat_map(|m| targets.iter().map(move |c| (*c - *m).length()))
                    .fold(f64::INFINITY, f64::min);
                assert!((2.0 - 1e-12..=2.0 + 1e-9).contains(&d), "distance {d}");
                assert!(
                    ((hit.members[0] - hit.members[1]).length() - 2.0).abs() < 1e-12,
                    "the projectile stays rigid"
                );
            }
        }
        assert!(hits > 10);
    }

    /// Random fluffy targets and spinning projectiles: the queue-and-sweep search and the
    /// whole-body conservative advancement against every sphere find the same first contact.
    #[test]
    fn agrees_with_brute_force_on_random_bodies() {
        use crate::math::random_unit_vector;
        use crate::rng::{event_stream, StreamKind};
        use rand::RngExt;
        let chain = |rng: &mut crate::rng::EventRng, n: usize| {
            // A random walk of touching spheres that never overlaps.
            let mut points = vec![Point::ZERO];
            while points.len() < n {
                let from = points[rng.random_range(0..points.len())];
                let next = from + random_unit_vector(rng) * 2.0;
                if points.iter().all(|p| (*p - next).length() >= 2.0 - 1e-12) {
                    points.push(next);
                }
            }
            let com = crate::aggregate::center_of_mass(&points);
            points.iter().map(|p| *p - com).collect::<Vec<_>>()
        };
        let mut hits = 0;
        for case in 0..60u64 {
            let mut rng = event_stream(case, StreamKind::Analysis, 7);
            let (n_t, n_p) = (rng.random_range(5..60), rng.random_range(1..12));
            let targets = chain(&mut rng, n_t);
            let members = chain(&mut rng, n_p);
            let radius = |ps: &[Point]| ps.iter().map(|p| p.length()).fold(0.0, Real::max);
            let (target_radius, projectile_radius) = (radius(&targets), radius(&members));
            let reach = target_radius + projectile_radius + CONTACT_DISTANCE;
            let direction = random_unit_vector(&mut rng);
            let aim = random_unit_vector(&mut rng) * rng.random_range(0.0..reach);
            let motion = RigidMotion {
                start: aim - direction * (reach + 5.0),
                velocity: direction * rng.random_range(0.5..2.0),
                target_spin: random_unit_vector(&mut rng) * rng.random_range(0.0..0.2),
                projectile_spin: random_unit_vector(&mut rng) * rng.random_range(0.0..1.0),
            };
            let grid = SpatialGrid::from_points(&targets);
            let args = (target_radius, projectile_radius);
            let fast = rotating_cast(&grid, Point::ZERO, args.0, &members, args.1, &motion, 1e-11);
            let slow = rotating_cast_brute_force(
                &targets,
                Point::ZERO,
                args.0,
                &members,
                args.1,
                &motion,
                1e-11,
            );
            match (fast, slow) {
                (Some(f), Some(s)) => {
                    hits += 1;
                    assert!(
                        (f.time - s.time).abs() < 1e-8,
                        "case {case}: {} vs {}",
                        f.time,
                        s.time
                    );
                    for (a, b) in f.members.iter().zip(&s.members) {
                        assert!((*a - *b).length() < 1e-7, "case {case}");
                    }
                    let closest = f
                        .members
                        .iter()
                        .flat_map(|m| targets.iter().map(move |c| (*c - *m).length()))
                        .fold(Real::INFINITY, Real::min);
                    assert!(
                        (2.0 - 1e-12..=2.0 + 1e-10).contains(&closest),
                        "case {case}"
                    );
                }
                (None, None) => {}
                (f, s) => panic!("case {case}: fast {f:?}, brute force {s:?}"),
            }
        }
        assert!(hits > 20, "only {hits} hits");
    }
}
