//! Toothing radius and the zeta fit (`ch2-tooth`, eq. `phi-fit`).

mod common;

use dustagg::analysis::{
    enclosed_monomers, mean_cumulative_profile, toothing_radius, zeta_fit, Geometry,
};
use dustagg::math::Point;
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

fn ensemble() -> Vec<Vec<Point>> {
    (0..12)
        .map(|k| common::random_walk(64 + 8 * k, 100 + k as u64))
        .collect()
}

/// Exact ensemble-mean `phi_p(r)` straight from the positions.
fn phi_p(projectiles: &[Vec<Point>], r: f64) -> f64 {
    let total: f64 = projectiles
        .iter()
        .map(|p| {
            let c = Geometry::of(p).unwrap().centre_of_mass;
            enclosed_monomers(p, c, &[r]).unwrap()[0]
        })
        .sum();
    total / projectiles.len() as f64 / r.powi(3)
}

#[test]
fn mean_cumulative_profile_reaches_the_mean_mass() {
    let e = ensemble();
    let prof = mean_cumulative_profile(&e, 0.05).unwrap();
    let mean_n = e.iter().map(|p| p.len() as f64).sum::<f64>() / e.len() as f64;
    assert!((prof.mean_n - mean_n).abs() < 1e-12);
    assert!((prof.monomers.last().unwrap() - mean_n).abs() < 1e-9 * mean_n);
    assert!(prof.monomers.windows(2).all(|w| w[1] >= w[0] - 1e-12));
    assert_eq!(prof.monomers[0], 0.0);
    // Deterministic.
    assert_eq!(prof, mean_cumulative_profile(&e, 0.05).unwrap());
}

#[test]
fn toothing_radius_solves_the_defining_equation() {
    let e = ensemble();
    let prof = mean_cumulative_profile(&e, 0.01).unwrap();
    for phi in [0.005, 0.01, 0.02] {
        let t = toothing_radius(phi, &prof).unwrap();
        let target = phi / 0.15;
        // Outermost root of the exact function: phi_p(r_tooth) = target, and phi_p stays below
        // the target outside it.
        let residual = phi_p(&e, t.r_tooth) / target - 1.0;
        assert!(
            residual.abs() < 1e-4,
            "phi={phi}: {t:?}, residual {residual}"
        );
        for k in 1..50 {
            let r = t.r_tooth + 0.05 * k as f64;
            assert!(phi_p(&e, r) < target, "phi={phi}: crossing again at {r}");
        }
        assert!((t.r_tooth_over_r_out - t.r_tooth / prof.mean_outer_radius).abs() < 1e-15);
    }
    // A target above any projectile density has no solution.
    assert!(toothing_radius(0.9, &prof).is_err());
}

/// Pull statistics `(zeta_hat - zeta) / err` over 200 synthetic data sets of 40 pairs on
/// eq. `phi-fit` (zeta = 0.368, log10) with uniform noise of half-width `abs + rel phi_p`.
fn pulls(abs: f64, rel: f64, pick: fn(&dustagg::analysis::ZetaFit) -> (f64, f64)) -> (f64, f64) {
    let zeta = 0.368;
    let mut pulls = Vec::new();
    for seed in 0..200u64 {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let phi_p: Vec<f64> = (0..40)
            .map(|_| 10f64.powf(rng.random_range(-2.5..-0.8)))
            .collect();
        let phi: Vec<f64> = phi_p
            .iter()
            .map(|&p| {
                0.15 * p - zeta * p * p.log10() + (abs + rel * p) * rng.random_range(-1.0..1.0)
            })
            .collect();
        let f = zeta_fit(&phi_p, &phi).unwrap();
        assert_eq!(f.points, 40);
        assert!((f.phi_ln.zeta * 10f64.ln() - f.phi_log10.zeta).abs() < 1e-12);
        let (z, e) = pick(&f);
        pulls.push((z - zeta) / e);
    }
    let m = pulls.len() as f64;
    let mean = pulls.iter().sum::<f64>() / m;
    let sd = (pulls.iter().map(|p| (p - mean).powi(2)).sum::<f64>() / (m - 1.0)).sqrt();
    (mean, sd)
}

#[test]
fn zeta_fit_recovers_a_known_zeta_with_an_honest_error() {
    // Pulls of an unbiased fit with correct errors have mean 0 and spread 1 (Student t with 39
    // degrees of freedom: sd 1.026); over 200 trials their standard errors are 0.07 and 0.05,
    // so the bounds below are 4 sigma.
    // Equal absolute errors in phi: the fit of eq. phi-fit as written is the right one.
    let (mean, sd) = pulls(2e-4, 0.0, |f| (f.phi_log10.zeta, f.phi_log10.zeta_err));
    assert!(
        mean.abs() < 0.3 && (sd - 1.026).abs() < 0.2,
        "phi fit: {mean} {sd}"
    );
    // Relative errors: the fit of phi / phi_p (Fig. tooth a) is the right one ...
    let (mean, sd) = pulls(0.0, 0.05, |f| (f.ratio_log10.zeta, f.ratio_log10.zeta_err));
    assert!(
        mean.abs() < 0.3 && (sd - 1.026).abs() < 0.2,
        "ratio fit: {mean} {sd}"
    );
    // ... and the unweighted one understates its error there (measured pull sd 1.9).
    let (_, sd) = pulls(0.0, 0.05, |f| (f.phi_log10.zeta, f.phi_log10.zeta_err));
    assert!(sd > 1.5, "phi fit under relative noise: {sd}");
}
