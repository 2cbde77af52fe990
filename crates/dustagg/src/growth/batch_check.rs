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

use super::arrival::{Arrival, Trajectory};
use crate::math::{Point, Real, Vector, CONTACT_DISTANCE};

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
            let mut rng = event_stream(case, StreamKind::Analysis, 11);
            let target = rng.random_range(5.0..400.0);
            let projectile_radius = if case % 3 == 0 {
                rng.random_range(0.5..20.0)
            } else {
                0.0
            };
            let surface = case % 2 == 0;
            let projectiles: Vec<(Point, Real)> = (0..128)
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
            }
        }
        assert!(
            disturbed > 100,
            "the cases reach disturbed arrivals ({disturbed})"
        );
    }
}
