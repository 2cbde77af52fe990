//! The sphere cast against its brute-force twin: random clouds, compact grids, far clouds,
//! grazing rays and axis-aligned rays.

use super::*;
use crate::math::random_unit_vector;
use crate::rng::{event_stream, StreamKind};
use rand::RngExt;

/// Asserts that the grid's cast gives the brute-force cast over `points`, naming `context`.
fn assert_agrees(
    grid: &SpatialGrid,
    points: &[Point],
    (origin, direction, max): (Point, Vector, Real),
    context: impl std::fmt::Display,
) {
    assert_eq!(
        sphere_cast(grid, origin, direction, max),
        sphere_cast_brute_force(points, origin, direction, max),
        "{context}"
    );
}

#[test]
fn hits_a_single_sphere_head_on() {
    let grid = SpatialGrid::from_points(&[Point::new(10.0, 0.0, 0.0)]);
    let hit = sphere_cast(&grid, Point::ZERO, Vector::X, 100.0).unwrap();
    assert_eq!(
        hit,
        CastHit {
            time_of_impact: 8.0,
            target: 0,
            projectile: 0
        }
    );
    assert_eq!(sphere_cast(&grid, Point::ZERO, Vector::X, 7.9), None);
    assert_eq!(sphere_cast(&grid, Point::ZERO, -Vector::X, 100.0), None);
}

/// The layout of compact targets (every block dense, blocks found through the dense
/// index) gives the casts of a scan: balls of non-overlapping unit spheres like a BPCA
/// target, near the origin and far from it (where the index box is rebuilt as it grows),
/// and a second cloud far away that makes the box too sparse to keep.
#[test]
fn compact_grids_agree_with_brute_force() {
    for case in 0..40u64 {
        let mut rng = event_stream(case, StreamKind::Analysis, 5);
        // Balls wider than the index's first box (16 blocks, 272 r0) make it grow.
        let scale = rng.random_range(5.0..400.0);
        let shift = if case % 2 == 0 {
            Point::ZERO
        } else {
            random_unit_vector(&mut rng) * rng.random_range(100.0..1e5)
        };
        let mut grid = SpatialGrid::new_compact();
        let mut points: Vec<Point> = Vec::new();
        for k in 0..3000 {
            let far = case % 5 == 0 && k % 7 == 0;
            let center = if far {
                shift + Point::splat(5e4)
            } else {
                shift
            };
            let p = center + random_unit_vector(&mut rng) * scale * rng.random::<f64>().cbrt();
            if !grid.any_closer_than(p, 2.0) {
                grid.insert(p);
                points.push(p);
            }
        }
        assert_eq!(grid.positions(), &points[..]);
        for _ in 0..60 {
            let direction = random_unit_vector(&mut rng);
            let aim = points[rng.random_range(0..points.len())];
            let origin = aim - direction * (scale * 2.0) + random_unit_vector(&mut rng);
            let max = rng.random_range(0.0..6.0 * scale);
            assert_agrees(
                &grid,
                &points,
                (origin, direction, max),
                format_args!("case {case}"),
            );
        }
    }
}

#[test]
fn agrees_with_brute_force_on_random_clouds() {
    for case in 0..200u64 {
        let mut rng = event_stream(case, StreamKind::Analysis, 0);
        let scale = rng.random_range(2.0..200.0);
        let n = rng.random_range(1..400);
        let points: Vec<Point> = (0..n)
            .map(|_| random_unit_vector(&mut rng) * scale * rng.random::<f64>().cbrt())
            .collect();
        let grid = SpatialGrid::from_points(&points);
        for _ in 0..50 {
            let direction = random_unit_vector(&mut rng);
            let origin = random_unit_vector(&mut rng) * scale * 1.5;
            let max = rng.random_range(0.0..4.0 * scale);
            assert_agrees(
                &grid,
                &points,
                (origin, direction, max),
                format_args!("case {case}"),
            );
        }
    }
}

/// Clouds far from the origin, where the clip sphere about the origin is loose and the
/// ray meets it at a grazing angle or after a long run.
#[test]
fn clouds_far_from_the_origin_agree_with_brute_force() {
    for case in 0..50u64 {
        let mut rng = event_stream(case, StreamKind::Analysis, 1);
        let shift = random_unit_vector(&mut rng) * rng.random_range(100.0..1e5);
        let points: Vec<Point> = (0..200)
            .map(|_| shift + random_unit_vector(&mut rng) * 30.0 * rng.random::<f64>().cbrt())
            .collect();
        let grid = SpatialGrid::from_points(&points);
        for _ in 0..50 {
            let direction = random_unit_vector(&mut rng);
            let origin = shift - direction * 60.0 + random_unit_vector(&mut rng) * 35.0;
            assert_agrees(
                &grid,
                &points,
                (origin, direction, 200.0),
                format_args!("case {case}"),
            );
        }
    }
}

/// Rays that graze a sphere within 1e-9 of the contact distance, or that end within 1e-9
/// of a contact, near the origin and up to 1e6 r0 from it: the coarse test of the grid
/// must keep every such sphere (its centre is known there to about 1e-6 only).
#[test]
fn grazing_rays_and_contacts_at_the_segment_end_agree_with_brute_force() {
    use crate::math::orthonormal_basis;
    for (case, shift) in [0.0, 1e3, 1e6].into_iter().enumerate() {
        let mut rng = event_stream(case as u64, StreamKind::Analysis, 9);
        let origin_of_cloud = random_unit_vector(&mut rng) * shift;
        let points: Vec<Point> = (0..300)
            .map(|_| origin_of_cloud + random_unit_vector(&mut rng) * 25.0 * rng.random::<f64>())
            .collect();
        let grid = SpatialGrid::from_points(&points);
        for k in 0..400 {
            let c = points[k % points.len()];
            let direction = random_unit_vector(&mut rng);
            let (e1, _) = orthonormal_basis(direction);
            let eps = if k % 2 == 0 { 1e-9 } else { -1e-9 };
            let (origin, max) = if k % 4 < 2 {
                // Closest approach 2 +- 1e-9 from c.
                (c - direction * 6.0 + e1 * (CONTACT_DISTANCE + eps), 12.0)
            } else {
                // Head-on, the segment ending 1e-9 before or after the contact.
                (c - direction * 5.0, 3.0 + eps)
            };
            assert_agrees(
                &grid,
                &points,
                (origin, direction, max),
                format_args!("shift {shift}, ray {k}"),
            );
        }
    }
}

#[test]
fn axis_aligned_rays_agree_with_brute_force() {
    let points: Vec<Point> = (0..50)
        .map(|i| Point::new(4.0 * i as f64, 0.5, -0.25))
        .collect();
    let grid = SpatialGrid::from_points(&points);
    for axis in [Vector::X, -Vector::X, Vector::Y, -Vector::Z] {
        for k in 0..40 {
            let origin = Point::new(k as f64 * 5.1 - 10.0, -30.0 * axis.y, 30.0 * axis.z);
            assert_agrees(&grid, &points, (origin, axis, 1e3), "");
        }
    }
}

/// A direction with a subnormal component, whose inverse overflows to infinity, from a start on
/// a cell face: that axis is walked as one the ray does not move along (a face time of
/// `0 * inf` would be NaN), and the hits are those of the brute-force cast.
#[test]
fn rays_with_a_subnormal_component_agree_with_brute_force() {
    let points: Vec<Point> = (0..40)
        .map(|i| Point::new(3.0 * i as f64, 1.5 * (i % 3) as f64, -0.5))
        .collect();
    let grid = SpatialGrid::from_points(&points);
    let tiny = 1e-310;
    assert!(tiny > 0.0 && (1.0 / tiny as Real).is_infinite());
    for (d, direction) in [
        Vector::new(1.0, -tiny, 0.0),
        Vector::new(-1.0, tiny, 0.0),
        Vector::new(1.0, 0.0, -tiny),
        Vector::new(-1.0, -tiny, tiny),
    ]
    .into_iter()
    .enumerate()
    {
        for k in 0..30 {
            // y on the cell faces 0, 2.125, 4.25 and between them.
            let y = [0.0, CELL_SIZE, 2.0 * CELL_SIZE, 1.0][k % 4];
            let x = if direction.x > 0.0 { -20.0 } else { 140.0 };
            let origin = Point::new(x, y, [-0.5, 0.0, 1.25][k % 3]);
            let context = format!("direction {d}, start {k}");
            assert_agrees(&grid, &points, (origin, direction, 1e3), context);
        }
    }
}
