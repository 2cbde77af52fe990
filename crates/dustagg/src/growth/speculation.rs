//! What a Brownian walk read of its fixed target, so that a walk made speculatively against
//! the target as it was can be shown unchanged by the monomers committed since (the parallel
//! Brownian batches of `growth::sequential`, in the manner of the ballistic ones).
//!
//! A walk onto a fixed target (`growth::brownian::arrive`) depends on the target through
//! three things only: its launch sphere (centre and radius: launch, return, the tests that a
//! step cannot reach it, the free distance outside it), the readings of the distance bound
//! (each jump radius, and the steps each reading lets the walk skip) and the casts of its
//! steps. Every other quantity comes from its own random stream. With the launch sphere
//! unchanged, the walk is the serial one if
//!
//! - no new monomer lies within `R_p + 2` of the segment of a step near the target, cast or
//!   skipped (the members stay within `R_p` of the walker, and a centre farther than 2 from a
//!   member's segment is never touched by it, so every cast returns what it returned, and
//!   casting a skipped step would miss, which is the same as skipping it), and
//! - every bound reading gives, on the target with the new monomers, the same jump bit for
//!   bit, or again no jump (a reading without a jump matters only through the steps it lets
//!   the walk skip, covered above).
//!
//! Rereading every reading would cost as much as the walk, so only the *suspects* are read
//! again: those within the [`Probe::reach`] (Chebyshev distance) of a new monomer, or outside
//! the bound's box when a new monomer grew it; the others are bit for bit what they were
//! (see [`Probe`]). Both distance tests carry a slack of `1e-6` r0, far above the rounding
//! of the distances. Readings and steps are kept in chunks of `CHUNK` with bounding boxes,
//! so a new monomer far from the walk is dismissed by a few box tests.

use super::footprint::Footprint;
use super::jumps::FreeSpace;
use crate::distance_bound::{BoundCache, Pending, Probe};
use crate::math::{Point, Real, Vector, CONTACT_DISTANCE};

/// Slack (r0) of the tests that a new monomer changes no reading.
const SLACK: Real = 1e-6;
/// Readings per chunk of a [`Trace`].
const CHUNK: usize = 32;

/// An axis-aligned box.
#[derive(Clone, Copy, Debug)]
struct Aabb {
    lower: Point,
    upper: Point,
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        lower: Point::splat(Real::INFINITY),
        upper: Point::splat(Real::NEG_INFINITY),
    };

    fn union(self, other: Aabb) -> Aabb {
        Aabb {
            lower: self.lower.min(other.lower),
            upper: self.upper.max(other.upper),
        }
    }

    #[inline]
    fn contains(&self, p: Point) -> bool {
        p.cmpge(self.lower).all() && p.cmple(self.upper).all()
    }
}

/// A reading of the bound: where, what it read, the Chebyshev radius (slack included) within
/// which a new monomer may change it, and whether it lay outside the bound's box.
#[derive(Clone, Copy, Debug)]
struct Query {
    at: Point,
    reach: Real,
    free: Real,
    jumped: bool,
    outside: bool,
}

impl Query {
    fn aabb(&self) -> Aabb {
        Aabb {
            lower: self.at - Vector::splat(self.reach),
            upper: self.at + Vector::splat(self.reach),
        }
    }
}

/// A cast step of the walker.
#[derive(Clone, Copy, Debug)]
struct Cast {
    from: Point,
    direction: Vector,
    length: Real,
}

impl Cast {
    fn aabb(&self, contact: Real) -> Aabb {
        let end = self.from + self.direction * self.length;
        let r = Vector::splat(contact);
        Aabb {
            lower: self.from.min(end) - r,
            upper: self.from.max(end) + r,
        }
    }
}

/// Every reading of the target made by one walk, for [`Trace::suspects`].
#[derive(Clone, Debug)]
pub(crate) struct Trace {
    /// Distance (slack included) from a cast segment within which a centre may be touched.
    contact: Real,
    queries: Vec<Query>,
    casts: Vec<Cast>,
    /// Whether a reading of the bound lay outside its bounding box.
    outside: bool,
    query_boxes: Vec<Aabb>,
    cast_boxes: Vec<Aabb>,
    whole: Aabb,
}

impl Trace {
    /// An empty trace of a walker whose members lie within `projectile_radius` of its centre.
    pub(crate) fn new(projectile_radius: Real) -> Self {
        Self {
            contact: projectile_radius + CONTACT_DISTANCE + SLACK,
            queries: Vec::new(),
            casts: Vec::new(),
            outside: false,
            query_boxes: Vec::new(),
            cast_boxes: Vec::new(),
            whole: Aabb::EMPTY,
        }
    }

    /// This trace emptied for a new walk (keeping its buffers).
    pub(crate) fn reset(mut self, projectile_radius: Real) -> Self {
        self.contact = projectile_radius + CONTACT_DISTANCE + SLACK;
        self.queries.clear();
        self.casts.clear();
        self.outside = false;
        self.query_boxes.clear();
        self.cast_boxes.clear();
        self.whole = Aabb::EMPTY;
        self
    }

    /// Builds the chunk boxes; call once the walk is over.
    pub(crate) fn finish(&mut self) {
        let query_boxes = self
            .queries
            .chunks(CHUNK)
            .map(|chunk| chunk.iter().fold(Aabb::EMPTY, |b, q| b.union(q.aabb())));
        self.query_boxes.extend(query_boxes);
        let contact = self.contact;
        let cast_boxes = self.casts.chunks(CHUNK).map(|chunk| {
            chunk
                .iter()
                .fold(Aabb::EMPTY, |b, c| b.union(c.aabb(contact)))
        });
        self.cast_boxes.extend(cast_boxes);
        self.whole = self
            .query_boxes
            .iter()
            .chain(&self.cast_boxes)
            .fold(Aabb::EMPTY, |b, c| b.union(*c));
    }

    /// The readings that monomers at `added` may change (module docs), with the target's
    /// distance bound as it was when the walk was made having the bounding box `bound_box`:
    /// `None` if one may change a cast (the walk is then made again), else the bound readings
    /// to check again ([`Trace::readings_hold`]).
    pub(crate) fn suspects(&self, added: &[Point], bound_box: (Point, Point)) -> Option<Suspects> {
        let inside = Aabb {
            lower: bound_box.0,
            upper: bound_box.1,
        };
        let box_grown = self.outside && added.iter().any(|c| !inside.contains(*c));
        let mut queries = Vec::new();
        if !box_grown && !added.iter().any(|c| self.whole.contains(*c)) {
            return Some(Suspects { queries });
        }
        let contact_sq = self.contact * self.contact;
        for (b, chunk) in self.cast_boxes.iter().zip(self.casts.chunks(CHUNK)) {
            for c in added.iter().filter(|c| b.contains(**c)) {
                let near_cast = |s: &Cast| {
                    let t = (*c - s.from).dot(s.direction).clamp(0.0, s.length);
                    (*c - (s.from + s.direction * t)).length_squared() < contact_sq
                };
                if chunk.iter().any(near_cast) {
                    return None;
                }
            }
        }
        for (chunk_index, (b, chunk)) in self
            .query_boxes
            .iter()
            .zip(self.queries.chunks(CHUNK))
            .enumerate()
        {
            if !box_grown && !added.iter().any(|c| b.contains(*c)) {
                continue;
            }
            for (k, q) in chunk.iter().enumerate() {
                let moved = (box_grown && q.outside)
                    || added
                        .iter()
                        .any(|c| (*c - q.at).abs().max_element() < q.reach);
                if moved {
                    queries.push((chunk_index * CHUNK + k) as u32);
                }
            }
        }
        Some(Suspects { queries })
    }

    /// Whether every suspect reading of the bound leads, on `free` (the walk's free space
    /// with the target as it is now), to what it led to during the walk: the same jump, bit
    /// for bit, or no jump again. (A reading without a jump matters only through the casts it
    /// let the walk skip, which are among the casts checked by [`Trace::suspects`].)
    pub(crate) fn readings_hold(&self, suspects: &Suspects, free: &FreeSpace) -> bool {
        let mut cache = BoundCache::default();
        suspects.queries.iter().all(|&i| {
            let q = &self.queries[i as usize];
            let (now, _) = free.free_distance(q.at, &mut cache);
            if q.jumped {
                now.to_bits() == q.free.to_bits()
            } else {
                free.radius_from(now).is_none()
            }
        })
    }

    /// [`Trace::readings_hold`] on the target as it was, with the monomers `added` since
    /// (whose bounding box is `added_box`) read as inserted into its bound: each reading sees
    /// those within its reach only, the only ones that can change it ([`Probe`]).
    pub(crate) fn readings_hold_with(
        &self,
        suspects: &Suspects,
        free: &FreeSpace,
        added: &[Point],
        added_box: (Point, Point),
    ) -> bool {
        let mut cache = BoundCache::default();
        let mut near = Vec::new();
        suspects.queries.iter().all(|&i| {
            let q = &self.queries[i as usize];
            near.clear();
            near.extend(
                added
                    .iter()
                    .filter(|c| (**c - q.at).abs().max_element() < q.reach),
            );
            let (now, _) =
                free.free_distance_with(q.at, &mut cache, &Pending::new(&near, added_box));
            if q.jumped {
                now.to_bits() == q.free.to_bits()
            } else {
                free.radius_from(now).is_none()
            }
        })
    }

    /// Whether the walk reads the target with `added` included as it read it without:
    /// [`Trace::suspects`] then [`Trace::readings_hold`].
    pub(crate) fn holds_with(
        &self,
        added: &[Point],
        bound_box: (Point, Point),
        free: &FreeSpace,
    ) -> bool {
        self.suspects(added, bound_box)
            .is_some_and(|s| self.readings_hold(&s, free))
    }
}

/// The bound readings of a walk that monomers added since may have changed.
#[derive(Clone, Debug, Default)]
pub(crate) struct Suspects {
    queries: Vec<u32>,
}

impl Footprint for Trace {
    #[inline]
    fn query(&mut self, at: Point, probe: Probe, free: Real, jumped: bool) {
        self.outside |= probe.outside;
        self.queries.push(Query {
            at,
            reach: probe.reach + SLACK,
            free,
            jumped,
            outside: probe.outside,
        });
    }

    #[inline]
    fn cast(&mut self, from: Point, direction: Vector, length: Real) {
        self.casts.push(Cast {
            from,
            direction,
            length,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::distance_bound::DistanceBound;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;

    /// The reach of a bound reading is sound: points inserted at or beyond it (or anywhere
    /// inside the box, for a reading inside it) never change the reading, checked on random
    /// clouds against a bound rebuilt with the extra point.
    #[test]
    fn probe_reach_keeps_the_reading() {
        let mut rng = event_stream(3, StreamKind::Analysis, 0);
        let cloud = |n: usize, size: Real, rng: &mut crate::rng::EventRng| -> Vec<Point> {
            (0..n)
                .map(|_| {
                    Point::new(rng.random(), rng.random(), rng.random()) * size
                        - Vector::splat(size / 2.0)
                })
                .collect()
        };
        // Insertions the test lets change the reading, and some that do (the reach is not
        // vacuous).
        let (mut checked, mut changed) = (0, 0);
        for round in 0..40 {
            let points = cloud(20 + round * 5, 60.0, &mut rng);
            let bound = DistanceBound::from_points(&points);
            let (lower, upper) = bound.bounding_box();
            for _ in 0..30 {
                let p = cloud(1, 90.0, &mut rng)[0];
                let probe = bound.probe(p, &mut BoundCache::default());
                assert!(
                    probe.value
                        <= points
                            .iter()
                            .map(|q| (*q - p).length())
                            .fold(Real::INFINITY, Real::min)
                );
                for _ in 0..10 {
                    let c = cloud(1, 90.0, &mut rng)[0];
                    let far = (c - p).abs().max_element() >= probe.reach + SLACK;
                    let in_box = c.cmpge(lower).all() && c.cmple(upper).all();
                    let mut grown = bound.clone();
                    grown.insert(c);
                    let again = grown.probe(p, &mut BoundCache::default()).value;
                    if far && (in_box || !probe.outside) {
                        assert_eq!(again.to_bits(), probe.value.to_bits(), "{p} {c}");
                        checked += 1;
                    } else if again != probe.value {
                        changed += 1;
                    }
                }
            }
        }
        assert!(checked > 1000 && changed > 100, "{checked} {changed}");
    }

    #[test]
    fn trace_suspects_monomers_near_its_readings_only() {
        let mut trace = Trace::new(0.0);
        trace.cast(Point::ZERO, Vector::X, 1.0);
        trace.query(
            Point::new(10.0, 0.0, 0.0),
            Probe {
                value: 3.0,
                reach: 4.0,
                outside: false,
            },
            3.0,
            false,
        );
        trace.finish();
        let bbox = (Point::splat(-100.0), Point::splat(100.0));
        let suspects = |c: Point| trace.suspects(&[c], bbox).map(|s| s.queries.len());
        assert_eq!(suspects(Point::new(0.5, 1.9, 0.0)), None);
        assert_eq!(suspects(Point::new(-1.9, 0.0, 0.0)), None);
        assert_eq!(suspects(Point::new(0.5, 2.1, 0.0)), Some(0));
        assert_eq!(suspects(Point::new(13.9, 3.9, -3.9)), Some(1));
        assert_eq!(suspects(Point::new(14.1, 0.0, 0.0)), Some(0));
        assert_eq!(suspects(Point::new(200.0, 0.0, 0.0)), Some(0));
    }
}
