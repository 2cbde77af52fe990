//! Tests of the rotating cast against brute force, in chunks, and of the centres kept
//! near contact.

use super::near_centres::{NearCentres, NEAR_REACH};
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
        if let Some(hit) = rotating_cast(&grid, Point::ZERO, 9.0, &members, 1.0, &motion, 1e-11) {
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
        // Advanced in parallel chunks of two members, the search finds the same contact.
        let body = RotatingBody {
            members: &members,
            radius: args.1,
        };
        let inf = Real::INFINITY;
        let target = (Point::ZERO, args.0);
        let chunked = rotating_cast_in_chunks(&grid, target, body, &motion, inf, 1e-11, Some(2));
        assert_eq!(
            fast.as_ref().map(|f| (f.time.to_bits(), f.members.clone())),
            chunked.map(|c| (c.time.to_bits(), c.members)),
            "case {case}"
        );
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

/// The centres kept near a member give the grid's own nearest distance wherever they
/// answer, and they do not answer beyond their reach.
#[test]
fn near_centres_answer_as_the_grid_does() {
    use crate::math::random_unit_vector;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;
    let mut rng = event_stream(3, StreamKind::Analysis, 11);
    let cloud: Vec<Point> = (0..400)
        .map(|_| random_unit_vector(&mut rng) * rng.random_range(0.0..8.0))
        .collect();
    let grid = SpatialGrid::from_points(&cloud);
    let mut near = NearCentres::empty();
    let (mut answered, mut close) = (0, 0);
    for _ in 0..300 {
        let origin = random_unit_vector(&mut rng) * rng.random_range(0.0..9.0);
        assert!(near.nearest(origin).is_none() || (origin - near.origin).length() <= 1.0);
        let filled = near.refill(&grid, origin);
        let expected = |y: Point| grid.nearest_within(y, NEAR_REACH).map(|(_, d)| d);
        assert_eq!(filled, expected(origin));
        for _ in 0..20 {
            let y = origin + random_unit_vector(&mut rng) * rng.random_range(0.0..1.2);
            match near.nearest(y) {
                Some(distance) => {
                    answered += 1;
                    close += distance.is_some() as u32;
                    assert!((y - origin).length() <= NearCentres::MARGIN);
                    assert_eq!(distance, expected(y));
                }
                None => assert!((y - origin).length() > NearCentres::MARGIN * (1.0 - 1e-9)),
            }
        }
    }
    assert!(
        answered > 3000 && close > 1000,
        "{answered} answered, {close} close"
    );
}
