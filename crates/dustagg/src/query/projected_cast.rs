//! Projected cast: the first contact of two rigid bodies of comparable size, one translating
//! along a direction, found by binning the fixed body's projection on the plane normal to the
//! motion.
//!
//! A moving sphere can only touch fixed spheres whose projected centres lie within the contact
//! distance of its own, so each moving sphere is tested against the fixed spheres in the 3x3
//! bins around it. For cluster-cluster collisions of fractal aggregates (fractal dimension
//! near 2 or below) each column holds O(1) spheres, so a cast costs O(N_target + N_moving)
//! whatever the distance travelled; it needs no 3-D grid of the target, which changes at every
//! collision. Candidates are selected with a small margin and then tested with the same exact
//! [`time_of_impact`] as the brute-force twin, so both give identical hits.

use super::{aggregate_cast_brute_force, ray_sphere::time_of_impact, BestHit, CastHit};
use crate::math::{floor_to_i64, orthonormal_basis, Point, Real, Vector, CONTACT_DISTANCE};
use rayon::prelude::*;

/// Margin by which projected candidates are over-selected before the exact test.
const SELECTION_MARGIN: Real = 1e-6;
/// Bodies with at most this many pairs of spheres are cast pair by pair, which costs less
/// than binning them (the small clusters of the first CCA levels, by the million).
const PAIRS_BY_BRUTE_FORCE: usize = 256;
/// Moving bodies with fewer members are cast on the calling thread alone.
const PARALLEL_FROM: usize = 512;

/// First contact of the rigid body `members` moving along the unit vector `direction` by at
/// most `max_distance`, with the fixed body `targets`. Runs the moving spheres in parallel with
/// rayon; the result does not depend on the number of threads.
pub fn projected_cast(
    targets: &[Point],
    members: &[Point],
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    if targets.is_empty() || members.is_empty() {
        return None;
    }
    // Every way gives the same hit: the candidates are tested with the brute force's exact
    // test, and hits are ordered totally (`CastHit::precedes`).
    if targets.len() * members.len() <= PAIRS_BY_BRUTE_FORCE {
        return aggregate_cast_brute_force(targets, members, direction, max_distance);
    }
    let bins = ProjectedBins::new(targets, direction);
    if members.len() < PARALLEL_FROM {
        let mut best = BestHit::new(max_distance);
        for (j, q) in members.iter().enumerate() {
            bins.cast(targets, *q, direction, j as u32, &mut best);
        }
        return best.hit();
    }
    members
        .par_iter()
        .enumerate()
        .with_min_len(256)
        .fold(
            || BestHit::new(max_distance),
            |mut best, (j, q)| {
                bins.cast(targets, *q, direction, j as u32, &mut best);
                best
            },
        )
        .filter_map(|best| best.hit())
        .reduce_with(|a, b| if b.precedes(&a) { b } else { a })
}

/// Fixed spheres sorted into square bins of the plane normal to the motion (compressed rows).
struct ProjectedBins {
    e1: Vector,
    e2: Vector,
    origin: (Real, Real),
    bin_size: Real,
    columns: usize,
    rows: usize,
    /// `starts[b]..starts[b + 1]` indexes `order` for bin `b`.
    starts: Vec<u32>,
    order: Vec<u32>,
}

impl ProjectedBins {
    fn new(targets: &[Point], direction: Vector) -> Self {
        let (e1, e2) = orthonormal_basis(direction);
        let project = |c: &Point| (c.dot(e1), c.dot(e2));
        let (mut low, mut high) = (
            (Real::INFINITY, Real::INFINITY),
            (Real::NEG_INFINITY, Real::NEG_INFINITY),
        );
        for (u, v) in targets.iter().map(project) {
            low = (low.0.min(u), low.1.min(v));
            high = (high.0.max(u), high.1.max(v));
        }
        // Bins at least one contact distance wide, and no more bins than a few per sphere even
        // for elongated bodies.
        let extent = (high.0 - low.0).max(high.1 - low.1);
        let budget = 4.0 * targets.len() as Real + 64.0;
        let bin_size = (CONTACT_DISTANCE + SELECTION_MARGIN).max(extent / budget.sqrt());
        let columns = ((high.0 - low.0) / bin_size).floor() as usize + 1;
        let rows = ((high.1 - low.1) / bin_size).floor() as usize + 1;
        let count = columns * rows;
        let mut bins = Self {
            e1,
            e2,
            origin: low,
            bin_size,
            columns,
            rows,
            // One more than the finished table: the counting sort below counts bin `k` at
            // `k + 2`, so that after the prefix sum `starts[k + 1]` is where bin `k` begins,
            // and filling it there leaves `starts[k + 1]` where bin `k + 1` begins.
            starts: vec![0; count + 2],
            order: vec![0; targets.len()],
        };
        // At most 4 N + 64 bins: u32 keys for any N the index type allows.
        let keys: Vec<u32> = targets
            .iter()
            .map(|c| {
                let (u, v) = project(c);
                bins.bin_of(u, v) as u32
            })
            .collect();
        for &k in &keys {
            bins.starts[k as usize + 2] += 1;
        }
        for b in 1..count + 2 {
            bins.starts[b] += bins.starts[b - 1];
        }
        for (i, &k) in keys.iter().enumerate() {
            let cursor = &mut bins.starts[k as usize + 1];
            bins.order[*cursor as usize] = i as u32;
            *cursor += 1;
        }
        bins.starts.truncate(count + 1);
        bins
    }

    fn bin_of(&self, u: Real, v: Real) -> usize {
        let bin = |x: Real| floor_to_i64(x / self.bin_size).max(0) as usize;
        let column = bin(u - self.origin.0).min(self.columns - 1);
        let row = bin(v - self.origin.1).min(self.rows - 1);
        row * self.columns + column
    }

    fn cast(&self, targets: &[Point], q: Point, direction: Vector, j: u32, best: &mut BestHit) {
        let (u, v) = (q.dot(self.e1), q.dot(self.e2));
        let reach = CONTACT_DISTANCE + SELECTION_MARGIN;
        let column_of = |x: Real| floor_to_i64((x - self.origin.0) / self.bin_size);
        let row_of = |y: Real| floor_to_i64((y - self.origin.1) / self.bin_size);
        let (c0, c1) = (column_of(u - reach), column_of(u + reach));
        let (r0, r1) = (row_of(v - reach), row_of(v + reach));
        if c1 < 0 || r1 < 0 || c0 >= self.columns as i64 || r0 >= self.rows as i64 {
            return;
        }
        let (c0, c1) = (c0.max(0) as usize, (c1 as usize).min(self.columns - 1));
        let (r0, r1) = (r0.max(0) as usize, (r1 as usize).min(self.rows - 1));
        for row in r0..=r1 {
            let first = self.starts[row * self.columns + c0] as usize;
            let last = self.starts[row * self.columns + c1 + 1] as usize;
            for &i in &self.order[first..last] {
                if let Some(t) = time_of_impact(q, direction, targets[i as usize]) {
                    best.offer(CastHit {
                        time_of_impact: t,
                        target: i,
                        projectile: j,
                    });
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::random_unit_vector;
    use crate::query::aggregate_cast_brute_force;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;

    #[test]
    fn agrees_with_brute_force_on_random_clouds() {
        for case in 0..200u64 {
            let mut rng = event_stream(case, StreamKind::Analysis, 2);
            let cloud = |n: usize, scale: f64, rng: &mut crate::rng::EventRng| -> Vec<Point> {
                (0..n)
                    .map(|_| random_unit_vector(rng) * scale * rng.random::<f64>().cbrt())
                    .collect()
            };
            let n_targets = rng.random_range(1..150);
            let targets = cloud(n_targets, rng.random_range(2.0..40.0), &mut rng);
            for _ in 0..10 {
                let direction = random_unit_vector(&mut rng);
                let offset = random_unit_vector(&mut rng) * 30.0 - direction * 80.0;
                // Up to 100 members, cast on one thread (pair by pair for the smallest), or, in
                // one case of ten, enough to be cast in parallel.
                let n_members = if case % 10 == 0 {
                    rng.random_range(PARALLEL_FROM..PARALLEL_FROM + 400)
                } else {
                    rng.random_range(1..100)
                };
                let members: Vec<Point> = cloud(n_members, 15.0, &mut rng)
                    .into_iter()
                    .map(|q| q + offset)
                    .collect();
                assert_eq!(
                    projected_cast(&targets, &members, direction, 300.0),
                    aggregate_cast_brute_force(&targets, &members, direction, 300.0),
                    "case {case}"
                );
            }
        }
    }

    #[test]
    fn a_straight_chain_uses_wide_bins() {
        let targets: Vec<Point> = (0..10_000)
            .map(|i| Point::new(2.0 * i as f64, 0.0, 0.0))
            .collect();
        let members = vec![Point::new(5000.0, 1.0, -50.0)];
        let hit = projected_cast(&targets, &members, Vector::Z, 100.0);
        assert_eq!(
            hit,
            aggregate_cast_brute_force(&targets, &members, Vector::Z, 100.0)
        );
        assert!(hit.is_some());
    }
}
