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
//!
//! Before any binning, the two projections are clipped to each other: a moving sphere whose
//! projection lies outside the fixed body's projected box (grown by the reach) can touch
//! nothing, nor can a fixed sphere outside the box of the moving spheres that are left. A
//! trajectory of cluster-cluster growth aims at a disk as wide as both bodies together, so
//! most of the moving spheres and many fixed ones drop out there (and a trajectory that misses
//! often needs no bins at all). The moving body is placed by a rotation and a translation
//! ([`PlacedBody`]), and only the spheres that reach the exact test are placed in space.

use super::{ray_sphere::time_of_impact, BestHit, CastHit};
use crate::math::{
    floor_to_i64, orthonormal_basis, Point, Real, Rotation, Vector, CONTACT_DISTANCE,
};
use rayon::prelude::*;

/// Margin by which projected candidates are over-selected before the exact test. It covers
/// the rounding of the projections (about 1e-11 for coordinates of 10^4 r0) and of the exact
/// test's discriminant (about 4e-8 in the distance across the motion at that size).
const SELECTION_MARGIN: Real = 1e-6;
/// Reach of a moving sphere in the plane of projection.
const REACH: Real = CONTACT_DISTANCE + SELECTION_MARGIN;
/// Bodies with at most this many pairs of spheres are cast pair by pair, which costs less
/// than binning them (the small clusters of the first CCA levels, by the million).
const PAIRS_BY_BRUTE_FORCE: usize = 256;
/// Bodies cast pair by pair with at least this many pairs are clipped first.
const CLIP_PAIRS_FROM: usize = 16;
/// Moving bodies with fewer members left after the clipping are cast on the calling thread
/// alone.
const PARALLEL_FROM: usize = 512;
/// Bodies with fewer spheres are projected and clipped on the calling thread alone.
const PARALLEL_PROJECTION_FROM: usize = 1 << 15;

/// A rigid body of unit spheres moved from its own frame: sphere `j` lies at
/// `rotation * members[j] + offset`, evaluated in exactly that form, or at `members[j]` itself
/// for a body given in place.
#[derive(Clone, Copy, Debug)]
pub struct PlacedBody<'a> {
    members: &'a [Point],
    placement: Option<(Rotation, Vector)>,
}

impl<'a> PlacedBody<'a> {
    /// The spheres at `members`, as they are.
    pub fn at(members: &'a [Point]) -> Self {
        Self {
            members,
            placement: None,
        }
    }

    /// The spheres of `members` rotated by `rotation` about their frame's origin, then moved
    /// by `offset`.
    pub fn moved(members: &'a [Point], rotation: Rotation, offset: Vector) -> Self {
        Self {
            members,
            placement: Some((rotation, offset)),
        }
    }

    /// Number of spheres.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// Whether the body has no spheres.
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// Centre of sphere `j`.
    #[inline]
    pub fn position(&self, j: usize) -> Point {
        match self.placement {
            Some((rotation, offset)) => rotation * self.members[j] + offset,
            None => self.members[j],
        }
    }

    /// The map from a sphere's frame coordinates to its position's coordinates along `e1` and
    /// `e2`, equal to them within rounding: the basis turned back into the body's frame, so
    /// that a sphere is projected without being placed.
    fn projector(&self, (e1, e2): (Vector, Vector)) -> Projector {
        match self.placement {
            Some((rotation, offset)) => {
                let back = rotation.inverse();
                Projector {
                    e1: back * e1,
                    e2: back * e2,
                    shift: (offset.dot(e1), offset.dot(e2)),
                }
            }
            None => Projector {
                e1,
                e2,
                shift: (0.0, 0.0),
            },
        }
    }
}

/// Plane coordinates of points: `(q . e1 + shift.0, q . e2 + shift.1)`.
#[derive(Clone, Copy)]
struct Projector {
    e1: Vector,
    e2: Vector,
    shift: (Real, Real),
}

impl Projector {
    #[inline]
    fn project(&self, q: Point) -> (Real, Real) {
        (q.dot(self.e1) + self.shift.0, q.dot(self.e2) + self.shift.1)
    }
}

/// An axis-aligned box of the plane of projection.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PlaneBox {
    low: (Real, Real),
    high: (Real, Real),
}

impl PlaneBox {
    const EMPTY: Self = Self {
        low: (Real::INFINITY, Real::INFINITY),
        high: (Real::NEG_INFINITY, Real::NEG_INFINITY),
    };

    #[inline]
    fn with(self, (u, v): (Real, Real)) -> Self {
        Self {
            low: (self.low.0.min(u), self.low.1.min(v)),
            high: (self.high.0.max(u), self.high.1.max(v)),
        }
    }

    fn union(self, other: Self) -> Self {
        Self {
            low: (self.low.0.min(other.low.0), self.low.1.min(other.low.1)),
            high: (self.high.0.max(other.high.0), self.high.1.max(other.high.1)),
        }
    }

    fn grown(self, by: Real) -> Self {
        Self {
            low: (self.low.0 - by, self.low.1 - by),
            high: (self.high.0 + by, self.high.1 + by),
        }
    }

    #[inline]
    fn contains(&self, (u, v): (Real, Real)) -> bool {
        u >= self.low.0 && u <= self.high.0 && v >= self.low.1 && v <= self.high.1
    }
}

/// The box of the projections of `points`; min and max are exact, so any split of the work
/// gives the same box.
fn projected_box(points: &[Point], projector: &Projector) -> PlaneBox {
    let fold = |points: &[Point]| {
        points
            .iter()
            .fold(PlaneBox::EMPTY, |b, q| b.with(projector.project(*q)))
    };
    if points.len() < PARALLEL_PROJECTION_FROM {
        return fold(points);
    }
    points
        .par_chunks(PARALLEL_PROJECTION_FROM / 4)
        .map(fold)
        .reduce(|| PlaneBox::EMPTY, PlaneBox::union)
}

/// The indices of `points` whose projections lie in `window`, in order, with their box.
fn clipped(points: &[Point], projector: &Projector, window: PlaneBox) -> (Vec<u32>, PlaneBox) {
    let clip = |first: usize, points: &[Point]| {
        let mut kept = Vec::new();
        let mut bounds = PlaneBox::EMPTY;
        for (i, q) in (first..).zip(points) {
            let p = projector.project(*q);
            if window.contains(p) {
                kept.push(i as u32);
                bounds = bounds.with(p);
            }
        }
        (kept, bounds)
    };
    if points.len() < PARALLEL_PROJECTION_FROM {
        return clip(0, points);
    }
    let chunk = PARALLEL_PROJECTION_FROM / 4;
    let parts: Vec<(Vec<u32>, PlaneBox)> = points
        .par_chunks(chunk)
        .enumerate()
        .map(|(k, points)| clip(k * chunk, points))
        .collect();
    let mut kept = Vec::with_capacity(parts.iter().map(|(k, _)| k.len()).sum());
    let mut bounds = PlaneBox::EMPTY;
    for (part, part_bounds) in parts {
        kept.extend_from_slice(&part);
        bounds = bounds.union(part_bounds);
    }
    (kept, bounds)
}

/// First contact of the rigid body `members` moving along the unit vector `direction` by at
/// most `max_distance`, with the fixed body `targets`. Runs the moving spheres in parallel with
/// rayon; the result does not depend on the number of threads.
pub fn projected_cast(
    targets: &[Point],
    members: &[Point],
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    projected_cast_placed(targets, PlacedBody::at(members), direction, max_distance)
}

/// [`projected_cast`] of a moving body placed by a rotation and a translation: the same hit as
/// the cast of its spheres placed first.
pub fn projected_cast_placed(
    targets: &[Point],
    body: PlacedBody,
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    if targets.is_empty() || body.is_empty() {
        return None;
    }
    // Every way gives the same hit: the candidates are tested with the brute force's exact
    // test, and hits are ordered totally (`CastHit::precedes`).
    if targets.len() * body.len() <= PAIRS_BY_BRUTE_FORCE {
        return cast_pair_by_pair(targets, body, direction, max_distance);
    }
    let basis = orthonormal_basis(direction);
    let fixed = PlacedBody::at(targets).projector(basis);
    let moving = body.projector(basis);
    let (members, reached) = clipped(
        body.members,
        &moving,
        projected_box(targets, &fixed).grown(REACH),
    );
    if members.is_empty() {
        return None;
    }
    let (candidates, bounds) = clipped(targets, &fixed, reached.grown(REACH));
    if candidates.is_empty() {
        return None;
    }
    let bins = ProjectedBins::new(targets, &candidates, bounds, &fixed);
    let cast = |best: &mut BestHit, j: u32| {
        let q = body.members[j as usize];
        bins.cast(targets, &body, j, moving.project(q), direction, best);
    };
    if members.len() < PARALLEL_FROM {
        let mut best = BestHit::new(max_distance);
        for &j in &members {
            cast(&mut best, j);
        }
        return best.hit();
    }
    members
        .par_iter()
        .with_min_len(256)
        .fold(
            || BestHit::new(max_distance),
            |mut best, &j| {
                cast(&mut best, j);
                best
            },
        )
        .filter_map(|best| best.hit())
        .reduce_with(|a, b| if b.precedes(&a) { b } else { a })
}

/// Every pair, each sphere of `body` placed once. From [`CLIP_PAIRS_FROM`] pairs on, the
/// moving spheres whose projections lie beyond the fixed body's box (grown by the reach) are
/// left out first, without being placed.
fn cast_pair_by_pair(
    targets: &[Point],
    body: PlacedBody,
    direction: Vector,
    max_distance: Real,
) -> Option<CastHit> {
    let clip = (targets.len() * body.len() >= CLIP_PAIRS_FROM).then(|| {
        let basis = orthonormal_basis(direction);
        let window = projected_box(targets, &PlacedBody::at(targets).projector(basis));
        (body.projector(basis), window.grown(REACH))
    });
    let mut best = BestHit::new(max_distance);
    for j in 0..body.len() {
        if let Some((moving, window)) = &clip {
            if !window.contains(moving.project(body.members[j])) {
                continue;
            }
        }
        let q = body.position(j);
        for (i, c) in targets.iter().enumerate() {
            if let Some(t) = time_of_impact(q, direction, *c) {
                best.offer(CastHit {
                    time_of_impact: t,
                    target: i as u32,
                    projectile: j as u32,
                });
            }
        }
    }
    best.hit()
}

/// Fixed spheres sorted into square bins of the plane normal to the motion (compressed rows).
struct ProjectedBins {
    origin: (Real, Real),
    bin_size: Real,
    columns: usize,
    rows: usize,
    /// `starts[b]..starts[b + 1]` indexes `order` for bin `b`.
    starts: Vec<u32>,
    /// Indices of fixed spheres, bin by bin.
    order: Vec<u32>,
}

impl ProjectedBins {
    /// Bins over the fixed spheres `candidates` (indices into `targets`, at least one), whose
    /// projections have the box `bounds`.
    fn new(targets: &[Point], candidates: &[u32], bounds: PlaneBox, projector: &Projector) -> Self {
        let project = |i: u32| projector.project(targets[i as usize]);
        let (low, high) = (bounds.low, bounds.high);
        // Bins at least one reach wide, and no more bins than a few per sphere even for
        // elongated bodies.
        let extent = (high.0 - low.0).max(high.1 - low.1);
        let budget = 4.0 * candidates.len() as Real + 64.0;
        let bin_size = REACH.max(extent / budget.sqrt());
        let columns = ((high.0 - low.0) / bin_size).floor() as usize + 1;
        let rows = ((high.1 - low.1) / bin_size).floor() as usize + 1;
        let count = columns * rows;
        let mut bins = Self {
            origin: low,
            bin_size,
            columns,
            rows,
            // One more than the finished table: the counting sort below counts bin `k` at
            // `k + 2`, so that after the prefix sum `starts[k + 1]` is where bin `k` begins,
            // and filling it there leaves `starts[k + 1]` where bin `k + 1` begins.
            starts: vec![0; count + 2],
            order: vec![0; candidates.len()],
        };
        // At most 4 N + 64 bins: u32 keys for any N the index type allows.
        let key = |&i: &u32| {
            let (u, v) = project(i);
            bins.bin_of(u, v) as u32
        };
        let keys: Vec<u32> = if candidates.len() < PARALLEL_PROJECTION_FROM {
            candidates.iter().map(key).collect()
        } else {
            candidates
                .par_iter()
                .with_min_len(PARALLEL_PROJECTION_FROM / 4)
                .map(key)
                .collect()
        };
        for &k in &keys {
            bins.starts[k as usize + 2] += 1;
        }
        for b in 1..count + 2 {
            bins.starts[b] += bins.starts[b - 1];
        }
        for (&i, &k) in candidates.iter().zip(&keys) {
            let cursor = &mut bins.starts[k as usize + 1];
            bins.order[*cursor as usize] = i;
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

    /// Offers the contacts of sphere `j` of `body`, projected at `(u, v)`, with the fixed
    /// spheres in the bins within reach; the sphere is placed in space only if it has any.
    fn cast(
        &self,
        targets: &[Point],
        body: &PlacedBody,
        j: u32,
        (u, v): (Real, Real),
        direction: Vector,
        best: &mut BestHit,
    ) {
        let column_of = |x: Real| floor_to_i64((x - self.origin.0) / self.bin_size);
        let row_of = |y: Real| floor_to_i64((y - self.origin.1) / self.bin_size);
        let (c0, c1) = (column_of(u - REACH), column_of(u + REACH));
        let (r0, r1) = (row_of(v - REACH), row_of(v + REACH));
        if c1 < 0 || r1 < 0 || c0 >= self.columns as i64 || r0 >= self.rows as i64 {
            return;
        }
        let (c0, c1) = (c0.max(0) as usize, (c1 as usize).min(self.columns - 1));
        let (r0, r1) = (r0.max(0) as usize, (r1 as usize).min(self.rows - 1));
        let mut placed = None;
        for row in r0..=r1 {
            let first = self.starts[row * self.columns + c0] as usize;
            let last = self.starts[row * self.columns + c1 + 1] as usize;
            for &i in &self.order[first..last] {
                let q = *placed.get_or_insert_with(|| body.position(j as usize));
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
    use crate::math::{random_rotation, random_unit_vector};
    use crate::query::aggregate_cast_brute_force;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;

    /// `n` points uniform in a ball of radius `scale` about the origin.
    fn cloud(n: usize, scale: f64, rng: &mut crate::rng::EventRng) -> Vec<Point> {
        (0..n)
            .map(|_| random_unit_vector(rng) * scale * rng.random::<f64>().cbrt())
            .collect()
    }

    #[test]
    fn agrees_with_brute_force_on_random_clouds() {
        for case in 0..200u64 {
            let mut rng = event_stream(case, StreamKind::Analysis, 2);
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

    /// Rotated and moved bodies against the brute force over their placed spheres, with casts
    /// pair by pair, binned, and binned in parallel (bodies that overlap head on).
    #[test]
    fn placed_bodies_agree_with_brute_force() {
        let mut in_parallel = 0;
        for case in 0..60u64 {
            let mut rng = event_stream(case, StreamKind::Analysis, 3);
            let targets = cloud(
                rng.random_range(1..400),
                rng.random_range(4.0..30.0),
                &mut rng,
            );
            let n_members = match case % 3 {
                0 => rng.random_range(1..20),
                1 => rng.random_range(20..200),
                _ => rng.random_range(600..900),
            };
            let members = cloud(n_members, rng.random_range(4.0..25.0), &mut rng);
            for _ in 0..5 {
                let rotation = random_rotation(&mut rng);
                let direction = random_unit_vector(&mut rng);
                let aim = random_unit_vector(&mut rng) * rng.random_range(0.0..20.0);
                let offset = aim - direction * 90.0;
                let body = PlacedBody::moved(&members, rotation, offset);
                let placed: Vec<Point> = (0..members.len()).map(|j| body.position(j)).collect();
                let basis = orthonormal_basis(direction);
                let window = projected_box(&targets, &PlacedBody::at(&targets).projector(basis));
                let (left, _) = clipped(&members, &body.projector(basis), window.grown(REACH));
                in_parallel += usize::from(left.len() >= PARALLEL_FROM);
                assert_eq!(
                    projected_cast_placed(&targets, body, direction, 300.0),
                    aggregate_cast_brute_force(&targets, &placed, direction, 300.0),
                    "case {case}"
                );
            }
        }
        assert!(in_parallel > 5, "{in_parallel} casts in parallel");
    }

    /// Grazing contacts at the edges of both clippings: the moving sphere's projection lies a
    /// contact distance beyond the fixed body's box, on either axis.
    #[test]
    fn grazing_contacts_beyond_the_boxes_are_kept() {
        let targets: Vec<Point> = (0..300)
            .map(|i| Point::new(2.0 * i as f64, 0.0, 0.0))
            .collect();
        for (member, target) in [
            (Point::new(600.0, 0.0, -50.0), 299),
            (Point::new(0.0, 2.0, -50.0), 0),
            (Point::new(-2.0, 0.0, -50.0), 0),
        ] {
            let hit = projected_cast(&targets, &[member], Vector::Z, 100.0);
            assert_eq!(
                hit,
                aggregate_cast_brute_force(&targets, &[member], Vector::Z, 100.0)
            );
            assert_eq!(
                hit.map(|h| (h.target, h.time_of_impact)),
                Some((target, 50.0))
            );
        }
    }

    /// The projections split between threads give the serial box and clipping, also when
    /// some of the threads' shares keep nothing (the first points lie far outside).
    #[test]
    fn parallel_projections_equal_serial_ones() {
        let mut rng = event_stream(9, StreamKind::Analysis, 4);
        let points: Vec<Point> = (0..3 * PARALLEL_PROJECTION_FROM)
            .map(|k| {
                let far = if k < PARALLEL_PROJECTION_FROM / 2 {
                    Vector::splat(1e4)
                } else {
                    Vector::ZERO
                };
                random_unit_vector(&mut rng) * 100.0 * rng.random::<f64>() + far
            })
            .collect();
        let body = PlacedBody::moved(&points, random_rotation(&mut rng), Vector::splat(3.0));
        let projector = body.projector(orthonormal_basis(random_unit_vector(&mut rng)));
        let serial = points
            .iter()
            .fold(PlaneBox::EMPTY, |b, q| b.with(projector.project(*q)));
        assert_eq!(projected_box(&points, &projector), serial);
        let window = PlaneBox::EMPTY
            .with(projector.project(Point::splat(-50.0)))
            .with(projector.project(Point::splat(50.0)));
        let expected: Vec<u32> = (0..points.len() as u32)
            .filter(|&i| window.contains(projector.project(points[i as usize])))
            .collect();
        let (kept, bounds) = clipped(&points, &projector, window);
        assert!(!expected.is_empty() && expected.len() < points.len());
        assert_eq!(kept, expected);
        let kept_box = kept.iter().fold(PlaneBox::EMPTY, |b, &i| {
            b.with(projector.project(points[i as usize]))
        });
        assert_eq!(bounds, kept_box);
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
