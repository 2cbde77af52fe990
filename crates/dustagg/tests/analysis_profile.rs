//! Filling factors and exact volume bookkeeping on synthetic aggregates with known answers.

mod common;

use dustagg::analysis::profile::MONOMER_VOLUME;
use dustagg::analysis::{
    core_filling_factor, density_profile, enclosed_monomers, filling_factor_within,
    sphere_ball_intersection_volume, Geometry, ProfileBins,
};
use dustagg::math::Point;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

const SIMPLE_CUBIC: f64 = std::f64::consts::PI / 6.0;

#[test]
fn intersection_volume_agrees_with_monte_carlo_within_five_sigma() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    let samples = 200_000usize;
    for case in 0..40 {
        let radius: f64 = rng.random_range(0.05..6.0);
        let lo = (radius - 1.0).abs();
        let d: f64 = if case % 8 == 0 {
            rng.random_range(0.0..lo.max(1e-3))
        } else {
            rng.random_range(lo..radius + 1.0)
        };
        let centre = Point::new(d, 0.0, 0.0);
        let mut inside = 0usize;
        let mut drawn = 0usize;
        while drawn < samples {
            let q = Point::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            if q.length_squared() > 1.0 {
                continue;
            }
            drawn += 1;
            if (centre + q).length_squared() <= radius * radius {
                inside += 1;
            }
        }
        let p_mc = inside as f64 / samples as f64;
        let p = sphere_ball_intersection_volume(d, radius) / MONOMER_VOLUME;
        // Binomial standard error of the Monte Carlo fraction (at least that of one count).
        let sigma = (p * (1.0 - p) / samples as f64)
            .sqrt()
            .max(1.0 / samples as f64);
        assert!(
            (p - p_mc).abs() < 5.0 * sigma,
            "d={d} R={radius}: exact {p}, Monte Carlo {p_mc} +- {sigma}"
        );
    }
}

/// Intersection volume by slicing perpendicular to the line of centres: at abscissa x both
/// slices are discs about the axis, of squared radii R^2 - x^2 (ball) and 1 - (x - d)^2 (unit
/// sphere), so the slice area is pi min of the two: piecewise quadratic in x with one kink,
/// integrated exactly by Simpson's rule on each piece.
fn sliced_volume(d: f64, radius: f64) -> f64 {
    let lo = (-radius).max(d - 1.0);
    let hi = radius.min(d + 1.0);
    if hi <= lo {
        return 0.0;
    }
    let area = |x: f64| {
        let ball = radius * radius - x * x;
        let sphere = 1.0 - (x - d) * (x - d);
        std::f64::consts::PI * ball.min(sphere).max(0.0)
    };
    let simpson = |a: f64, b: f64| (b - a) / 6.0 * (area(a) + 4.0 * area(0.5 * (a + b)) + area(b));
    // The two squared radii are equal at the plane of the intersection circle.
    let kink = if d > 0.0 {
        (radius * radius - 1.0 + d * d) / (2.0 * d)
    } else {
        lo
    };
    if kink > lo && kink < hi {
        simpson(lo, kink) + simpson(kink, hi)
    } else {
        simpson(lo, hi)
    }
}

#[test]
fn intersection_volume_agrees_with_slice_quadrature() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(8);
    for _ in 0..2000 {
        let radius: f64 = rng.random_range(0.01..50.0);
        let d: f64 = rng.random_range(0.0..radius + 1.5);
        let exact = sphere_ball_intersection_volume(d, radius);
        let sliced = sliced_volume(d, radius);
        assert!(
            (exact - sliced).abs() < 1e-10,
            "d={d} R={radius}: {exact} vs {sliced}"
        );
    }
}

#[test]
fn shells_sum_to_the_total_monomer_volume() {
    let clusters = [
        common::random_ball(5000, 12.0, 1),
        common::random_walk(3000, 2),
        common::lattice_ball(9.0),
        vec![Point::new(5.0, 5.0, 5.0)],
    ];
    for p in &clusters {
        for bins in [
            ProfileBins::Absolute(1.0),
            ProfileBins::Absolute(0.37),
            ProfileBins::Absolute(7.0),
            ProfileBins::Relative(0.02),
        ] {
            let prof = density_profile(p, bins).unwrap();
            let n = p.len() as f64;
            let total_volume = prof.total_monomers() * MONOMER_VOLUME;
            let exact = n * MONOMER_VOLUME;
            assert!(
                (total_volume - exact).abs() < 1e-12 * exact,
                "{bins:?}: {total_volume} vs {exact}"
            );
            // ... and the shells, read as phi times shell volume, give the same total.
            let from_phi: f64 = prof
                .bins
                .iter()
                .map(|b| b.phi * (b.r_outer.powi(3) - b.r_inner.powi(3)))
                .sum();
            assert!((from_phi - n).abs() < 1e-11 * n);
            assert!(prof.bins.last().unwrap().r_outer >= prof.outer_radius);
        }
    }
}

#[test]
fn profile_cumulates_to_the_enclosed_mass() {
    let p = common::random_walk(2000, 5);
    let g = Geometry::of(&p).unwrap();
    let prof = density_profile(&p, ProfileBins::Absolute(0.5)).unwrap();
    let edges: Vec<f64> = prof.bins.iter().map(|b| b.r_outer).collect();
    let enclosed = enclosed_monomers(&p, g.centre_of_mass, &edges).unwrap();
    let mut running = 0.0;
    for (b, e) in prof.bins.iter().zip(&enclosed) {
        running += b.monomers;
        assert!((running - e).abs() < 1e-9 * (1.0 + e), "{running} {e}");
    }
}

#[test]
fn dense_lattice_ball_has_the_simple_cubic_filling_factor() {
    // Touching spheres on a simple cubic lattice of spacing 2 fill pi/6 of space. The exact
    // partial volumes make the enclosed volume a smooth average over the lattice, so a ball of
    // radius R deviates from pi/6 only through lattice effects at its surface. Measured here:
    // core 1.5e-4, phi(<6) -7.8e-3, phi(<9.5) -5e-4, phi(<13) 1.8e-3, core shells |dphi| <=
    // 2.8e-3 with mean -7e-4; the bounds are 2.5 to 10 times these (an error in the volume
    // formula or the centre moves them by far more: one monomer misplaced in the core shifts
    // the core value by 1/12^3 = 6e-4).
    let p = common::lattice_ball(24.0);
    let g = Geometry::of(&p).unwrap();
    assert!(g.centre_of_mass.length() < 1e-12);
    let core = core_filling_factor(&p, &g).unwrap();
    assert!((core - SIMPLE_CUBIC).abs() < 2e-3, "core {core}");
    for r in [6.0, 9.5, 13.0] {
        let phi = filling_factor_within(&p, Point::ZERO, r).unwrap();
        assert!((phi - SIMPLE_CUBIC).abs() < 0.02, "phi(<{r}) = {phi}");
    }
    // Shells of one lattice spacing in the core scatter about pi/6.
    let prof = density_profile(&p, ProfileBins::Absolute(2.0)).unwrap();
    let core_shells: Vec<f64> = prof
        .bins
        .iter()
        .filter(|b| b.r_inner >= 4.0 && b.r_outer <= 20.0)
        .map(|b| b.phi)
        .collect();
    let mean = core_shells.iter().sum::<f64>() / core_shells.len() as f64;
    assert!((mean - SIMPLE_CUBIC).abs() < 5e-3, "mean shell phi {mean}");
    for phi in &core_shells {
        assert!((phi - SIMPLE_CUBIC).abs() < 0.02, "shell phi {phi}");
    }
    // The global filling factor is below pi/6: the enclosing sphere has empty corners.
    assert!(g.filling_factor_outer() < SIMPLE_CUBIC);
}

#[test]
fn single_monomer() {
    let p = [Point::new(-3.0, 2.0, 1.0)];
    let g = Geometry::of(&p).unwrap();
    assert_eq!(g.filling_factor_outer(), 1.0);
    let prof = density_profile(&p, ProfileBins::Absolute(0.25)).unwrap();
    assert_eq!(prof.bins.len(), 4);
    for b in &prof.bins {
        assert!((b.phi - 1.0).abs() < 1e-12, "{b:?}");
    }
    assert!((core_filling_factor(&p, &g).unwrap() - 1.0).abs() < 1e-12);
}
