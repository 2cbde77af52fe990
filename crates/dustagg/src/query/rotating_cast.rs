//! Rotating cast: the first contact of a translating, spinning rigid body with a spinning
//! target, searched in the target's rotating frame so that a step moves the projectile only
//! (O(N_p) at most), never the target (the paper's bottleneck, `ch2-methods`).
//!
//! Each projectile member keeps a time before which it cannot touch the target; measuring
//! it again moves that time on. A member's measurements depend on that member alone, so the
//! first contact is the earliest (time, member) over all of them, whatever order they are
//! measured in: the members are advanced window by window of the time line (see
//! [`rotating_cast_until`]). Three bounds give the times:
//!
//! - *Entry and exit.* A member at body distance `a` from the projectile's centre cannot touch
//!   while that centre is farther than `R_t + 2 + a` from the target's, which happens on a
//!   straight line (the target's spin turns about its centre).
//! - *Swept chords.* In the target frame a member moves on a curve whose acceleration is at
//!   most `A` (below), so over an interval `dt` it stays within `A dt^2 / 8` of the chord
//!   between its end points. With `dt` chosen so that this is at most `SWEEP_SLACK`, the chord
//!   is cast against the target's spheres at the inflated contact distance `2 + SWEEP_SLACK`
//!   (one grid sphere cast): the member cannot touch before the chord first comes that close.
//!   Members crossing the fluffy outskirts of a target thus advance by whole intervals.
//! - *Conservative advancement* (Mirtich 1996) near contact: no point of the projectile moves
//!   faster than `V = |v| + |w_p| R_p + |w_t| (D + R_p)` in the target frame while its centre is
//!   within `D = R_t + R_p + 2` of the target's, so a member at gap `g` (centre distance minus
//!   2) cannot touch before `t + g / V`. A member's own bound, from its distance to the projectile's
//!   spin axis (and near contact its distance from the target's centre), replaces `V` where it
//!   is smaller. Near contact the
//!   target's centres about the member are kept ([`NearCentres`]), so the repeated measurements
//!   of one approach read them once.
//!
//! The search stops when a member's gap is below `tolerance`: the sticking pair is at
//! `2 + tolerance` at most, and since every bound is a lower bound, no pair is ever closer
//! than 2 and no earlier contact is skipped.

mod lattice;
mod near_centres;

use super::sphere_cast::segment_cast;
use crate::grid::{SpatialGrid, CELL_SIZE};
use crate::math::{Point, Real, Rotation, Vector, CONTACT_DISTANCE};
use crate::motion::RigidMotion;
use lattice::LatticePlacements;
use near_centres::NearCentres;
use rayon::prelude::*;
use std::cmp::Ordering;

/// Largest distance of a member's path from its chord over one sweep interval.
const SWEEP_SLACK: Real = 0.1;
const _: () = assert!(CONTACT_DISTANCE + SWEEP_SLACK <= CELL_SIZE);
/// Member measurements after which a trajectory that has not touched is given up as a miss
/// (only a trajectory that grazes the target for ever could take that many).
const MAX_STEPS: u64 = 20_000_000;
/// Sweep intervals in one window of the search (see [`rotating_cast_until`]): long enough that
/// the members' loops run long, short enough that few measurements go past the contact.
const WINDOW_INTERVALS: Real = 16.0;
/// Ratio of successive sweep intervals, `2^(1/4)`, and their number (the longest is 64 times
/// the shortest).
const INTERVAL_STEP: Real = 1.189_207_115_002_721;
const INTERVAL_CLASSES: usize = 25;
/// Projectiles at least this large advance their members in parallel, in chunks of
/// `CHUNK_MEMBERS`.
const PARALLEL_MEMBERS: usize = 2048;
const CHUNK_MEMBERS: usize = 512;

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
    /// Direction of the projectile's spin (zero without spin).
    spin_axis: Vector,
    /// Sweep interval: over this time a point stays within `SWEEP_SLACK` of its chord.
    interval: Real,
    /// `reach`, the farthest the projectile's centre is from the target's in the search.
    reach: Real,
}

impl MotionBounds {
    /// With `x = R_t(t)^T u`, `u = s + v t + R_p(t) q`: `|x'| <= |u'| + |w_t| |u|` and
    /// `|x''| <= |u''| + 2 |w_t| |u'| + |w_t|^2 |u|`, where `|u'| <= |v| + |w_p| R_p`,
    /// `|u''| <= |w_p|^2 R_p` and `|u| <= reach + R_p`.
    fn new(motion: &RigidMotion, projectile_radius: Real, reach: Real) -> Self {
        let (w_t, w_p) = (motion.target_spin.length(), motion.projectile_spin.length());
        let lever = reach + projectile_radius;
        let lab_speed = motion.velocity.length() + w_p * projectile_radius;
        let mut bounds = Self {
            speed: lab_speed + w_t * lever,
            linear: motion.velocity.length(),
            projectile_spin: w_p,
            target_spin: w_t,
            spin_axis: motion.projectile_spin.normalize_or_zero(),
            interval: Real::INFINITY,
            reach,
        };
        bounds.interval = bounds.sweep_interval(projectile_radius, projectile_radius);
        bounds
    }

    /// Longest interval over which a point at distance `axial` from the projectile's spin axis
    /// and `arm` from its centre of mass stays within `SWEEP_SLACK` of its chord: the bound of
    /// [`Self::new`] with `|u'| <= |v| + |w_p| axial`, `|u''| = |w_p|^2 axial` (the point turns
    /// on a circle about that axis) and `|u| <= reach + arm`.
    fn sweep_interval(&self, axial: Real, arm: Real) -> Real {
        let (w_t, w_p) = (self.target_spin, self.projectile_spin);
        let lab_speed = self.linear + w_p * axial;
        let acceleration =
            w_p * w_p * axial + 2.0 * w_t * lab_speed + w_t * w_t * (self.reach + arm);
        if acceleration > 0.0 {
            (8.0 * SWEEP_SLACK / acceleration).sqrt()
        } else {
            Real::INFINITY
        }
    }

    /// Speed bound of the member at distance `axial` from the projectile's spin axis while it
    /// stays within `lever` of the target's centre: `|v| + |w_p| axial + |w_t| lever` (at most
    /// [`Self::speed`]). Near contact this is what limits conservative advancement:
    /// the touching members of a spinning projectile are rarely its farthest, and the target's
    /// spin moves them by their own distance from its axis, not by the farthest reach.
    #[inline]
    fn member_speed(&self, axial: Real, lever: Real) -> Real {
        (self.linear + self.projectile_spin * axial + self.target_spin * lever).min(self.speed)
    }
}

/// What one measurement of a member found.
enum Measured {
    /// Within `tolerance` of contact.
    Touching,
    /// Cannot touch before this time.
    SafeUntil(Real),
    /// Swept freely to the lattice point `end`, where it is at `position` (grid coordinates).
    Swept { end: Real, position: Point },
}

/// A member's place in the search: earliest first, ties by member index.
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

/// The earlier of two contacts, if any.
fn earlier(a: Option<Pending>, b: Option<Pending>) -> Option<Pending> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    }
}

/// One projectile member and where its search stands.
#[derive(Clone, Copy, Debug)]
struct Member {
    /// Body coordinates.
    q: Point,
    /// Distance from the projectile's spin axis through its centre of mass (a bound a little
    /// above it, for rounding).
    axial: Real,
    /// Speed bound of this member while the search lasts: `|v| + |w_p| axial + |w_t| (reach
    /// + |q|)`, since it stays within `|q|` of the projectile's centre.
    speed: Real,
    /// Index of its sweep interval in [`Search::intervals`].
    class: usize,
    /// Next time to measure it.
    time: Real,
    /// Its position at `time` when the last measurement swept to there.
    known: Option<Point>,
    /// After this time it cannot touch: its distance from the target's centre is at least
    /// the centre's, less `|q|`, and the centre is then farther than `R_t + 2 + |q|`.
    last: Real,
}

/// One rotating search: the target, the projectile and its motion.
struct Search<'a> {
    grid: &'a SpatialGrid,
    center: Point,
    radius: Real,
    bounds: MotionBounds,
    /// Start of the search and origin of the lattices of sweep end times.
    t0: Real,
    /// The sweep intervals, each its own lattice: `interval * INTERVAL_STEP^c`. A member
    /// sweeps by the longest one within its own bound ([`MotionBounds::sweep_interval`]), so
    /// that members sweeping freely share their end times in groups.
    intervals: Vec<Real>,
    /// End of the search: the projectile's centre leaves the reach sphere for good.
    t_out: Real,
    tolerance: Real,
}

/// The projectile's orientation and offset at a time (see [`RigidMotion::transform`]).
pub(super) type Placement = (Rotation, Point);

impl Search<'_> {
    /// End of the sweep interval of `class` that starts at `t`: the next point of the lattice
    /// `t0 + k interval`, with its `k`, so that members sweeping freely share their end times
    /// and the placements there are computed once. At `t_out` there is no `k`.
    fn sweep_end(&self, t: Real, class: usize) -> (Real, Option<Real>) {
        let interval = self.intervals[class];
        let mut k = ((t - self.t0) / interval).floor() + 1.0;
        if self.t0 + k * interval <= t {
            k += 1.0;
        }
        let end = self.t0 + k * interval;
        if end < self.t_out {
            (end, Some(k))
        } else {
            (self.t_out, None)
        }
    }

    /// Measures `member` at its time.
    fn measure(
        &self,
        member: &Member,
        placements: &mut LatticePlacements,
        near: &mut NearCentres,
    ) -> Measured {
        let (q, t, speed) = (member.q, member.time, member.speed);
        let place = |(rotation, offset): Placement| rotation * q + offset + self.center;
        let y = member
            .known
            .unwrap_or_else(|| place(placements.motion.transform(t)));
        let (end, lattice) = self.sweep_end(t, member.class);
        let outside = (y - self.center).length() - self.radius - CONTACT_DISTANCE;
        if outside > 0.0 && (end <= t || outside >= speed * (end - t)) {
            // The member cannot reach the target's sphere within the interval; `t_out` ends
            // the search (the projectile leaves for good, or the step ends).
            if end <= t {
                return Measured::SafeUntil(Real::INFINITY);
            }
            return Measured::SafeUntil(t + outside / speed);
        }
        // A member known to be within `2 + SWEEP_SLACK` of a centre needs no sweep: the
        // segment cast would hit at its start.
        let known_near = near.nearest(y);
        if end > t && !matches!(known_near, Some(Some(_))) {
            let at_end = place(match lattice {
                Some(k) => placements.lattice_point(member.class, k, end),
                None => placements.search_end(end),
            });
            let chord = at_end - y;
            let length = chord.length();
            if length > 0.0 {
                match segment_cast(
                    self.grid,
                    y,
                    chord / length,
                    length,
                    CONTACT_DISTANCE + SWEEP_SLACK,
                ) {
                    None => {
                        return Measured::Swept {
                            end,
                            position: at_end,
                        }
                    }
                    Some(hit) if hit.time_of_impact > 0.0 => {
                        // The start is farther than 2 + SWEEP_SLACK from every centre.
                        let swept = t + (end - t) * (hit.time_of_impact / length);
                        return Measured::SafeUntil(swept.max(t + SWEEP_SLACK / speed));
                    }
                    Some(_) => {}
                }
            }
        }
        let nearest = match known_near {
            Some(nearest) => nearest,
            None => near.refill(self.grid, y),
        };
        let gap = nearest.map_or(SWEEP_SLACK, |distance| distance - CONTACT_DISTANCE);
        if gap <= self.tolerance {
            Measured::Touching
        } else {
            // While the member moves less than `gap` it stays within `|y - c| + gap` of the
            // target's centre, so at most this fast; it cannot close the gap sooner.
            let lever = (y - self.center).length() + gap;
            let member_speed = self.bounds.member_speed(member.axial, lever);
            Measured::SafeUntil(t + gap / member_speed)
        }
    }

    /// Advances the `members` (the first is member `first`) up to `limit`, none past
    /// `earliest`, the earliest contact (time, member) known. Returns the earliest contact
    /// found among them and the measurements taken; stops at `budget` of them.
    fn advance(
        &self,
        members: &mut [Member],
        first: usize,
        limit: Real,
        mut earliest: Option<Pending>,
        placements: &mut LatticePlacements,
        budget: u64,
    ) -> (Option<Pending>, u64) {
        let mut found = None;
        let mut steps = 0;
        let mut near = NearCentres::empty();
        for (j, member) in members.iter_mut().enumerate() {
            let index = (first + j) as u32;
            let limit = limit.min(member.last);
            loop {
                let here = Pending {
                    time: member.time,
                    member: index,
                };
                if here.time > limit || earliest.is_some_and(|e| here >= e) {
                    break;
                }
                if steps >= budget {
                    return (found, steps);
                }
                steps += 1;
                match self.measure(member, placements, &mut near) {
                    Measured::Touching => {
                        (earliest, found) = (Some(here), Some(here));
                        break;
                    }
                    Measured::SafeUntil(next) => (member.time, member.known) = (next, None),
                    Measured::Swept { end, position } => {
                        (member.time, member.known) = (end, Some(position))
                    }
                }
            }
        }
        (found, steps)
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
///
/// Each member's measurements depend on that member alone, so the first contact is the
/// earliest (time, member) over the members' own sequences of measurements. The members are
/// advanced in windows of the time line, each in turn up to the window's end and none past
/// the earliest contact found so far; after the first window with a contact, that contact is
/// the earliest. Large projectiles advance their members in chunks on all cores; the result
/// does not depend on how.
pub fn rotating_cast_until(
    grid: &SpatialGrid,
    target_center: Point,
    target_radius: Real,
    body: RotatingBody,
    motion: &RigidMotion,
    max_time: Real,
    tolerance: Real,
) -> Option<RotatingHit> {
    let chunk = (body.members.len() >= PARALLEL_MEMBERS).then_some(CHUNK_MEMBERS);
    let target = (target_center, target_radius);
    rotating_cast_in_chunks(grid, target, body, motion, max_time, tolerance, chunk)
}

/// [`rotating_cast_until`], the members advanced in parallel chunks of `chunk` if given.
fn rotating_cast_in_chunks(
    grid: &SpatialGrid,
    (target_center, target_radius): (Point, Real),
    body: RotatingBody,
    motion: &RigidMotion,
    max_time: Real,
    tolerance: Real,
    chunk: Option<usize>,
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
        intervals: std::iter::successors(Some(bounds.interval), |i| Some(i * INTERVAL_STEP))
            .take(INTERVAL_CLASSES)
            .collect(),
        t_out,
        tolerance,
    };
    // A member cannot touch while the projectile's centre is farther than `R_t + 2 + |q|`
    // from the target's (rotations about that centre keep distances from it).
    let mut state: Vec<Member> = members
        .iter()
        .map(|&q| {
            let arm = q.length();
            let (time, last) = match sphere_crossing(motion, target_radius + CONTACT_DISTANCE + arm)
            {
                Some((enter, leave)) => (enter.max(t0), leave.min(t_out)),
                None => (Real::INFINITY, Real::NEG_INFINITY),
            };
            let axis = bounds.spin_axis;
            let axial = ((q - axis * q.dot(axis)).length() * (1.0 + 1e-9) + 1e-12).min(arm);
            let speed = bounds.member_speed(axial, reach + arm);
            let own = bounds.sweep_interval(axial, arm);
            let class = search.intervals.partition_point(|&i| i <= own).max(1) - 1;
            Member {
                q,
                axial,
                speed,
                class,
                time,
                known: None,
                last,
            }
        })
        .collect();
    let window = bounds.interval * WINDOW_INTERVALS;
    let mut placements = LatticePlacements::new(motion);
    let mut earliest: Option<Pending> = None;
    let mut steps = 0u64;
    let mut window_start = t0;
    loop {
        let limit = (window_start + window).min(t_out);
        let (found, taken) = if let Some(size) = chunk {
            state
                .par_chunks_mut(size)
                .enumerate()
                .map(|(c, chunk)| {
                    let mut placements = LatticePlacements::new(motion);
                    placements.cover(t0, &search.intervals, window_start, limit);
                    let budget = MAX_STEPS.saturating_sub(steps);
                    let first = c * size;
                    search.advance(chunk, first, limit, earliest, &mut placements, budget)
                })
                .reduce(|| (None, 0), |(a, m), (b, n)| (earlier(a, b), m + n))
        } else {
            placements.cover(t0, &search.intervals, window_start, limit);
            let budget = MAX_STEPS.saturating_sub(steps);
            search.advance(&mut state, 0, limit, earliest, &mut placements, budget)
        };
        steps += taken;
        earliest = earlier(earliest, found);
        if steps >= MAX_STEPS {
            return None;
        }
        if let Some(contact) = earliest {
            let (rotation, offset) = motion.transform(contact.time);
            let placed = members
                .iter()
                .map(|q| rotation * *q + offset + target_center)
                .collect();
            return Some(RotatingHit {
                time: contact.time,
                members: placed,
                steps,
            });
        }
        if limit >= t_out {
            return None;
        }
        window_start = limit;
    }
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
mod tests;
