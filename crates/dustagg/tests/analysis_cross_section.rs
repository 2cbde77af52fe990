//! Orientation-averaged projected area (geometric cross-section) against exact values.

mod common;

use std::f64::consts::PI;

use dustagg::analysis::{mean_projected_area, projected_area, CrossSectionOptions};
use dustagg::math::{Point, Vector};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Union area of two unit discs whose centres are `s` apart.
fn two_discs(s: f64) -> f64 {
    let lens = if s >= 2.0 {
        0.0
    } else {
        2.0 * (s / 2.0).acos() - (s / 2.0) * (4.0 - s * s).sqrt()
    };
    2.0 * PI - lens
}

#[test]
fn dimer_mean_area_closed_form_checks_against_quadrature() {
    // Seen at angle theta to its axis, a dimer of touching spheres projects to two discs
    // 2 sin(theta) apart; isotropic orientations have cos(theta) uniform in [0, 1].
    let steps = 20_000;
    let h = 1.0 / steps as f64;
    let f = |mu: f64| two_discs(2.0 * (1.0 - mu * mu).max(0.0).sqrt());
    let simpson: f64 = (0..=steps)
        .map(|k| {
            let w = if k == 0 || k == steps {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(k as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    assert!((simpson - (PI + 8.0 / 3.0)).abs() < 1e-6, "{simpson}");
}

#[test]
fn one_monomer_gives_pi() {
    let p = [Point::new(2.0, -7.0, 0.5)];
    let options = CrossSectionOptions {
        orientations: 400,
        line_spacing: 0.25,
        seed: 3,
        relative_error: 0.0,
    };
    let c = mean_projected_area(&p, &options).unwrap();
    let err = c.std_error.unwrap();
    assert!((c.mean - PI).abs() < 4.0 * err, "{c:?}");
    // For a sphere only the scan-line offset varies: the error is small but not zero.
    assert!(err > 0.0 && err < 0.01, "{c:?}");
    // Cauchy: a sphere is convex, surface 4 pi, so the mean projection is 4 pi / 4 exactly; with
    // fine scan lines every orientation is within rounding.
    let fine = CrossSectionOptions {
        orientations: 8,
        line_spacing: 1e-4,
        seed: 1,
        relative_error: 0.0,
    };
    let c = mean_projected_area(&p, &fine).unwrap();
    assert!((c.mean - PI).abs() < 1e-6, "{c:?}");
    let single = CrossSectionOptions {
        orientations: 1,
        ..Default::default()
    };
    assert_eq!(mean_projected_area(&p, &single).unwrap().std_error, None);
}

#[test]
fn dimer_gives_pi_plus_eight_thirds() {
    let p = [Point::ZERO, Point::new(1.2, 1.6, 0.0)]; // touching: |d| = 2
    let options = CrossSectionOptions {
        orientations: 4000,
        line_spacing: 0.1,
        seed: 5,
        relative_error: 0.0,
    };
    let c = mean_projected_area(&p, &options).unwrap();
    let err = c.std_error.unwrap();
    let exact = PI + 8.0 / 3.0;
    assert!((c.mean - exact).abs() < 4.0 * err, "{c:?} vs {exact}");
    // The convex hull (a capsule, surface 8 pi) would give 2 pi: clearly separated.
    assert!(2.0 * PI - c.mean > 20.0 * err, "{c:?}");
    // The spread over orientations is the real one (areas between 2 pi - lens(0)... 2 pi).
    assert!(c.std_dev.unwrap() > 0.2, "{c:?}");
}

#[test]
fn one_orientation_agrees_with_brute_force_monte_carlo() {
    let p = common::random_walk(60, 21);
    let direction = Vector::new(0.3, -0.5, 0.8).normalize();
    let (u, v) = direction.any_orthonormal_pair();
    let projected: Vec<(f64, f64)> = p.iter().map(|q| (q.dot(u), q.dot(v))).collect();
    let (x0, x1) = projected
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.0), b.max(q.0)));
    let (y0, y1) = projected
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), q| (a.min(q.1), b.max(q.1)));
    let (x0, x1, y0, y1) = (x0 - 1.0, x1 + 1.0, y0 - 1.0, y1 + 1.0);
    let box_area = (x1 - x0) * (y1 - y0);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(4);
    let samples = 400_000;
    let hits = (0..samples)
        .filter(|_| {
            let (x, y) = (rng.random_range(x0..x1), rng.random_range(y0..y1));
            projected
                .iter()
                .any(|q| (q.0 - x).powi(2) + (q.1 - y).powi(2) <= 1.0)
        })
        .count();
    let f = hits as f64 / samples as f64;
    let mc = f * box_area;
    let sigma = (f * (1.0 - f) / samples as f64).sqrt() * box_area;
    let exact = projected_area(&p, direction, 1e-3, 0.5).unwrap();
    assert!(
        (exact - mc).abs() < 5.0 * sigma,
        "{exact} vs {mc} +- {sigma}"
    );
}

#[test]
fn coarse_scan_lines_are_unbiased_over_the_offset() {
    let p = common::random_walk(200, 8);
    let direction = Vector::new(1.0, 2.0, -0.5);
    let exact = projected_area(&p, direction, 1e-3, 0.0).unwrap();
    let coarse: Vec<f64> = (0..200)
        .map(|k| projected_area(&p, direction, 0.7, (k as f64 + 0.5) / 200.0).unwrap())
        .collect();
    let m = coarse.len() as f64;
    let mean = coarse.iter().sum::<f64>() / m;
    let sd = (coarse.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (m - 1.0)).sqrt();
    // Stratified offsets: the mean is a fine quadrature of the offset average, so it is exact to
    // far better than one coarse estimate's spread; require it within 1/20 of that spread.
    assert!(sd > 0.0, "{coarse:?}");
    assert!(
        (mean - exact).abs() < 0.05 * sd + 1e-3,
        "{mean} vs {exact}, sd {sd}"
    );
}

#[test]
fn deterministic_on_any_number_of_threads() {
    let p = common::random_ball(20_000, 30.0, 6);
    let options = CrossSectionOptions {
        orientations: 16,
        line_spacing: 0.5,
        seed: 77,
        relative_error: 0.0,
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| mean_projected_area(&p, &options).unwrap())
    };
    let one = run(1);
    assert_eq!(one, run(3));
    assert_ne!(
        one.mean,
        mean_projected_area(
            &p,
            &CrossSectionOptions {
                seed: 78,
                ..options
            }
        )
        .unwrap()
        .mean
    );
}

#[test]
fn early_stop_uses_the_first_orientations_of_the_full_run() {
    let p = common::random_ball(3000, 12.0, 2);
    let early = CrossSectionOptions {
        orientations: 128,
        line_spacing: 0.5,
        seed: 9,
        relative_error: 1.0, // met after the first batch
    };
    let first = CrossSectionOptions {
        orientations: 16,
        relative_error: 0.0,
        ..early
    };
    let a = mean_projected_area(&p, &early).unwrap();
    assert_eq!(a.orientations, 16);
    assert_eq!(a, mean_projected_area(&p, &first).unwrap());
    // The default target (1e-3) is met before the maximum for a compact cluster ...
    let d = mean_projected_area(&p, &CrossSectionOptions::default()).unwrap();
    assert!(
        d.orientations < 128 && d.std_error.unwrap() <= 1e-3 * d.mean,
        "{d:?}"
    );
    // ... and never for a single sphere, whose scan-line noise is larger.
    let one = mean_projected_area(
        &[dustagg::math::Point::ZERO],
        &CrossSectionOptions::default(),
    );
    assert_eq!(one.unwrap().orientations, 128);
}
