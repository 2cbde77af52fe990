//! Property tests: every grid-accelerated cast agrees exactly with its brute-force twin, on
//! clouds and rays that proptest draws (and shrinks to a smallest failing case).

use dustagg::grid::SpatialGrid;
use dustagg::math::{Point, Vector};
use dustagg::query::{
    aggregate_cast, aggregate_cast_brute_force, sphere_cast, sphere_cast_brute_force,
};
use proptest::prelude::*;

/// A point within a cube of half-width `half`.
fn point(half: f64) -> impl Strategy<Value = Point> {
    (-half..half, -half..half, -half..half).prop_map(|(x, y, z)| Point::new(x, y, z))
}

/// A unit vector (components drawn in a cube, the short ones rejected).
fn direction() -> impl Strategy<Value = Vector> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_map(|(x, y, z)| Vector::new(x, y, z))
        .prop_filter("not too short", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn sphere_cast_equals_brute_force(
        points in prop::collection::vec(point(40.0), 1..300),
        origin in point(80.0),
        direction in direction(),
        reach in 0.0..200.0f64,
    ) {
        let grid = SpatialGrid::from_points(&points);
        prop_assert_eq!(
            sphere_cast(&grid, origin, direction, reach),
            sphere_cast_brute_force(&points, origin, direction, reach)
        );
    }

    #[test]
    fn aggregate_cast_equals_brute_force(
        targets in prop::collection::vec(point(30.0), 1..200),
        body in prop::collection::vec(point(8.0), 1..30),
        offset in point(60.0),
        direction in direction(),
    ) {
        let grid = SpatialGrid::from_points(&targets);
        let members: Vec<Point> = body.iter().map(|q| *q + offset - direction * 90.0).collect();
        prop_assert_eq!(
            aggregate_cast(&grid, &members, direction, 300.0),
            aggregate_cast_brute_force(&targets, &members, direction, 300.0)
        );
    }
}
