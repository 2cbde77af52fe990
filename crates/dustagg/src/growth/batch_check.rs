//! The check of a speculative batch of ballistic arrivals against the ones before it
//! (`growth::sequential`): arrival `i` stands if none of its trajectories' swept spheres
//! reaches the bounding sphere of an arrival `k < i` ([`Arrival::is_undisturbed_by`]).
//!
//! Testing every pair costs O(B^2) per batch of B arrivals, a fifth of the instructions of
//! BPCA growth at B = 128. The projectiles of a batch lie on the target, so only the part of
//! a trajectory inside the sphere that holds them all can touch one, and for most hits that
//! part is short. [`BatchIndex`] sorts the projectiles by x; a trajectory clipped to that
//! sphere and grown by the largest contact distance is a box, and only the projectiles whose
//! x falls in the box's range, and whose y and z fall in it too, get the exact test. The
//! filter leaves out only pairs that cannot touch, so each verdict is the one of the full test.
//!
//! The verdicts are made beside the in-order commit ([`Verdicts`]): the workers that would
//! otherwise wait for the commit claim the arrivals in chunks of 16 and check them, and the
//! commit reads a chunk's verdicts when it reaches it (or checks the chunk itself if no worker
//! has claimed it yet), so the check costs the commit almost nothing on two threads or more.

use super::arrival::{Arrival, Trajectory};
use crate::math::{Point, Real, Vector, CONTACT_DISTANCE};
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicUsize, Ordering};
use std::sync::OnceLock;

/// Margin (r0) of the box test over the rounding of the clipped segment and of the exact test.
const MARGIN: Real = 1e-6;

/// The projectiles of a batch, (centre, radius) in event order, sorted by x for range queries.
pub(crate) struct BatchIndex<'a> {
    projectiles: &'a [(Point, Real)],
    /// (x, event order) of every projectile, by increasing x.
    by_x: Vec<(Real, u32)>,
    /// A sphere holding every projectile's centre.
    center: Point,
    radius: Real,
    /// The largest projectile radius.
    largest: Real,
}

impl<'a> BatchIndex<'a> {
    /// Indexes `projectiles` (centre, radius), in event order.
    pub(crate) fn new(projectiles: &'a [(Point, Real)]) -> Self {
        let mut by_x: Vec<(Real, u32)> = projectiles
            .iter()
            .enumerate()
            .map(|(k, (c, _))| (c.x, k as u32))
            .collect();
        by_x.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let n = projectiles.len().max(1) as Real;
        let center = projectiles.iter().fold(Point::ZERO, |s, (c, _)| s + *c) / n;
        let radius = projectiles
            .iter()
            .fold(0.0, |r: Real, (c, _)| r.max((*c - center).length()));
        let largest = projectiles.iter().fold(0.0, |r: Real, (_, p)| r.max(*p));
        Self {
            projectiles,
            by_x,
            center,
            radius,
            largest,
        }
    }

    /// Whether `arrival` is undisturbed by the projectiles before event order `before`: the
    /// verdict of `arrival.is_undisturbed_by(&projectiles[..before])`.
    pub(crate) fn undisturbed_before(&self, arrival: &Arrival, before: usize) -> bool {
        std::iter::once(&arrival.hit)
            .chain(&arrival.misses)
            .all(|trajectory| self.trajectory_is_clear(trajectory, arrival.radius, before))
    }

    fn trajectory_is_clear(&self, trajectory: &Trajectory, radius: Real, before: usize) -> bool {
        let reach = radius + self.largest + CONTACT_DISTANCE;
        let Some((lower, upper)) = self.swept_box(trajectory, reach) else {
            return true;
        };
        let first = self.by_x.partition_point(|&(x, _)| x < lower.x);
        self.by_x[first..]
            .iter()
            .take_while(|&&(x, _)| x <= upper.x)
            .filter(|&&(_, k)| (k as usize) < before)
            .all(|&(_, k)| {
                let (center, other) = self.projectiles[k as usize];
                if center.cmplt(lower).any() || center.cmpgt(upper).any() {
                    return true;
                }
                trajectory.is_clear_of(radius, center, other)
            })
    }

    /// The box holding every point within `reach` of the trajectory's segment (from its
    /// origin to `trajectory.reach` along it) that lies within `reach` of the sphere of the
    /// projectiles' centres, or `None` when the segment misses that grown sphere.
    fn swept_box(&self, trajectory: &Trajectory, reach: Real) -> Option<(Point, Point)> {
        let (o, d) = (trajectory.origin, trajectory.direction);
        let grown = self.radius + reach + MARGIN;
        let m = o - self.center;
        let b = m.dot(d);
        let discriminant = b * b - (m.length_squared() - grown * grown);
        if discriminant < 0.0 {
            return None;
        }
        // A relative margin covers the rounding of the roots, which grows with the distances.
        let half = discriminant.sqrt();
        let slack = MARGIN * (1.0 + m.length() + grown);
        let t0 = (-b - half - slack).max(0.0);
        let t1 = (-b + half + slack).min(trajectory.reach + slack);
        if t0 > t1 {
            return None;
        }
        let (p0, p1) = (o + d * t0, o + d * t1);
        let grow = Vector::splat(reach + slack);
        Some((p0.min(p1) - grow, p0.max(p1) + grow))
    }
}

/// Arrivals checked together: a worker publishes their verdicts at once, in one cache line,
/// so the commit waits for that line once per chunk rather than once per arrival (on the
/// same line as the worker's next stores, each read would take the line back from it).
const CHUNK: usize = 16;
/// The flag of a chunk whose verdicts are made; bit `k` below it is arrival `k`'s verdict.
const DONE: u32 = 1 << 31;

/// The verdicts of one chunk, alone in its cache line.
#[repr(align(64))]
struct Slot(AtomicU32);

/// The verdicts of one batch ([`BatchIndex::undisturbed_before`] of each arrival against the
/// ones before it), made chunk by chunk by whichever thread claims a chunk first: the idle
/// workers through [`Verdicts::fill`], the commit through [`Verdicts::get`]. A verdict
/// depends on the arrivals alone, so who makes it changes nothing.
///
/// The index is built by the first worker to need it, not before the commit starts: the
/// commit, which is serial, would otherwise wait for the sort. The first chunk, if claimed
/// before the index is built (by the commit, while a worker builds it), is checked pair by
/// pair ([`Arrival::is_undisturbed_by`], at most 120 pairs), which gives the same verdicts.
pub(crate) struct Verdicts<'a> {
    projectiles: &'a [(Point, Real)],
    index: OnceLock<BatchIndex<'a>>,
    arrivals: &'a [Arrival],
    slots: Vec<Slot>,
    /// The first chunk nobody has claimed.
    next: AtomicUsize,
}

/// The chunk of verdicts the commit read last: (chunk, its slot).
pub(crate) struct VerdictCursor(usize, u32);

impl VerdictCursor {
    pub(crate) fn new() -> Self {
        Self(usize::MAX, 0)
    }
}

impl<'a> Verdicts<'a> {
    /// The verdicts of `arrivals` against the `projectiles` (centre, radius) before them, in
    /// event order.
    pub(crate) fn new(projectiles: &'a [(Point, Real)], arrivals: &'a [Arrival]) -> Self {
        Self {
            projectiles,
            index: OnceLock::new(),
            arrivals,
            slots: (0..arrivals.len().div_ceil(CHUNK))
                .map(|_| Slot(AtomicU32::new(0)))
                .collect(),
            next: AtomicUsize::new(0),
        }
    }

    /// Builds the index, then claims and checks chunks in order until none is left or `go_on`
    /// is cleared.
    pub(crate) fn fill(&self, go_on: &AtomicBool) {
        if self.arrivals.len() > CHUNK {
            self.index();
        }
        while go_on.load(Ordering::Relaxed) && self.claim_and_check() {}
    }

    fn index(&self) -> &BatchIndex<'a> {
        self.index.get_or_init(|| BatchIndex::new(self.projectiles))
    }

    /// Checks the first unclaimed chunk, if any is left.
    fn claim_and_check(&self) -> bool {
        let chunk = self.next.fetch_add(1, Ordering::Relaxed);
        let Some(slot) = self.slots.get(chunk) else {
            return false;
        };
        let first = chunk * CHUNK;
        let end = (first + CHUNK).min(self.arrivals.len());
        // The first chunk goes pair by pair unless the index is already built.
        let index = if chunk == 0 {
            self.index.get()
        } else {
            Some(self.index())
        };
        let verdicts = (first..end).fold(DONE, |bits, i| {
            let arrival = &self.arrivals[i];
            let clear = match index {
                Some(index) => index.undisturbed_before(arrival, i),
                None => arrival.is_undisturbed_by(&self.projectiles[..i]),
            };
            bits | u32::from(clear) << (i - first)
        });
        slot.0.store(verdicts, Ordering::Release);
        true
    }

    /// Whether arrival `i` is undisturbed by the arrivals before it. The commit asks in
    /// order: chunks are claimed in order, so `i`'s chunk is then either being checked by a
    /// worker (this waits for it) or the next to claim (this checks it).
    pub(crate) fn get(&self, i: usize, cursor: &mut VerdictCursor) -> bool {
        let chunk = i / CHUNK;
        if cursor.0 != chunk {
            let bits = loop {
                let bits = self.slots[chunk].0.load(Ordering::Acquire);
                if bits & DONE != 0 {
                    break bits;
                }
                if self.next.load(Ordering::Relaxed) <= chunk {
                    // Nobody has claimed the chunk: the next claim is this chunk, unless a
                    // worker takes it first, and then this waits for that worker.
                    self.claim_and_check();
                } else {
                    std::hint::spin_loop();
                }
            };
            *cursor = VerdictCursor(chunk, bits);
        }
        cursor.1 & 1 << (i % CHUNK) != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::growth::arrival::Placed;
    use crate::math::random_unit_vector;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;

    fn arrival(origin: Point, direction: Vector, reach: Real, radius: Real) -> Arrival {
        let hit = Trajectory {
            origin,
            direction,
            reach,
        };
        let center = origin + direction * reach;
        Arrival {
            misses: Vec::new(),
            hit,
            members: Placed::One(center),
            center,
            radius,
            migration: None,
        }
    }

    /// Every verdict equals the all-pairs one, on batches of projectiles on a sphere's surface
    /// (as in growth) and in a ball, monomers and aggregates, with trajectories aimed to
    /// graze projectiles at exactly the contact distance.
    #[test]
    fn verdicts_equal_the_all_pairs_test() {
        let mut disturbed = 0;
        for case in 0..60u64 {
            // Batches of every length up to 128, most not a whole number of verdict chunks.
            let len = if case % 4 == 0 {
                128
            } else {
                1 + (case as usize * 37) % 128
            };
            let mut rng = event_stream(case, StreamKind::Analysis, 11);
            let target = rng.random_range(5.0..400.0);
            let projectile_radius = if case % 3 == 0 {
                rng.random_range(0.5..20.0)
            } else {
                0.0
            };
            let surface = case % 2 == 0;
            let projectiles: Vec<(Point, Real)> = (0..len)
                .map(|_| {
                    let r = if surface {
                        target
                    } else {
                        target * rng.random::<Real>().cbrt()
                    };
                    (random_unit_vector(&mut rng) * r, projectile_radius)
                })
                .collect();
            let index = BatchIndex::new(&projectiles);
            let mut arrivals = Vec::new();
            for (i, &(center, radius)) in projectiles.iter().enumerate() {
                let direction = random_unit_vector(&mut rng);
                // Start outside the target, aimed at this projectile's final centre, or, for
                // one in four, at a point that grazes an earlier projectile.
                let mut aim = center;
                if i > 0 && i % 4 == 0 {
                    let (other, r) = projectiles[rng.random_range(0..i)];
                    let side = direction.any_orthonormal_vector();
                    aim = other + side * (radius + r + CONTACT_DISTANCE);
                }
                let start = target * 1.5 + 10.0;
                let origin = aim - direction * start;
                let reach = if i % 5 == 0 { 2.0 * start } else { start };
                let a = arrival(origin, direction, reach, radius);
                let expected = a.is_undisturbed_by(&projectiles[..i]);
                disturbed += usize::from(!expected);
                assert_eq!(
                    index.undisturbed_before(&a, i),
                    expected,
                    "case {case}, {i}"
                );
                arrivals.push(a);
            }
            // The verdicts read in order give the same, made by the reader alone or by the
            // reader and a worker at once.
            let expected: Vec<bool> = arrivals
                .iter()
                .enumerate()
                .map(|(i, a)| a.is_undisturbed_by(&projectiles[..i]))
                .collect();
            for workers in 0..=1 {
                let verdicts = Verdicts::new(&projectiles, &arrivals);
                let go_on = AtomicBool::new(true);
                std::thread::scope(|s| {
                    if workers == 1 {
                        s.spawn(|| verdicts.fill(&go_on));
                    }
                    let mut cursor = VerdictCursor::new();
                    for (i, &e) in expected.iter().enumerate() {
                        assert_eq!(verdicts.get(i, &mut cursor), e, "case {case}, {i}");
                    }
                    go_on.store(false, Ordering::Relaxed);
                });
            }
        }
        assert!(
            disturbed > 100,
            "the cases reach disturbed arrivals ({disturbed})"
        );
    }
}
