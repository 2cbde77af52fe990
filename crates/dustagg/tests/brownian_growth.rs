//! Brownian trajectories (`growth::brownian`): contact invariants in every mode, determinism
//! across thread counts and resumes, the exact return to the launch sphere, and validation.

use dustagg::contact::check_contacts;
use dustagg::growth::brownian::return_point;
use dustagg::growth::{
    grow, GasDrag, GrowthError, GrowthMode, GrowthParams, ProjectileKind, Stop, TrajectoryKind,
};
use dustagg::math::Point;
use dustagg::rng::{event_stream, StreamKind};

mod common;
use common::checkpoints::{finish_from, grow_on_threads, grow_with_snapshots};

/// The runs checked here, small enough for debug builds: PCA, CCA and hierarchical growth with
/// PCA and CCA projectiles, at a short and a long step, without and with spinning bodies.
fn runs() -> Vec<GrowthParams> {
    let mut runs = Vec::new();
    for (i, l) in [2.0, 40.0].into_iter().enumerate() {
        for rotation in [None, Some(true)] {
            let seed = 10 + i as u64;
            let mut these = vec![
                GrowthParams::new(GrowthMode::Pca, 400, seed).with_brownian(l),
                GrowthParams::new(GrowthMode::Cca, 256, seed).with_brownian(l),
            ];
            for kind in [ProjectileKind::Pca, ProjectileKind::Cca] {
                let p = GrowthParams::hierarchical(kind, 8, Stop::Projectiles(40), seed);
                these.push(p.with_brownian(l));
            }
            for mut p in these {
                p.rotation = rotation;
                runs.push(p);
            }
        }
    }
    // Step lengths from the gas: dense enough that the walks are diffusive.
    for mode in [GrowthMode::Pca, GrowthMode::Cca] {
        let mut p = GrowthParams::new(mode, 256, 12).with_brownian(1.0);
        p.mean_free_path = None;
        p.gas = Some(dense_gas());
        runs.push(p);
    }
    runs
}

/// Gas in which two monomers walk with steps of about 10 r0 (Epstein drag, 1e-6 g/cm^3).
fn dense_gas() -> GasDrag {
    GasDrag {
        gas_density_g_cm3: 1e-6,
        temperature_k: 280.0,
        r0_um: 0.5,
    }
}

fn on_threads(threads: usize, params: &GrowthParams) -> dustagg::aggregate::Aggregate {
    grow_on_threads(threads, params).aggregate
}

#[test]
fn brownian_aggregates_are_exact_hit_and_stick_and_deterministic() {
    for params in runs() {
        let one = on_threads(1, &params);
        assert_eq!(one.len() as u64, params.final_size(), "{params:?}");
        let check = check_contacts(one.positions(), 1e-9).expect("indexable");
        assert!(check.is_valid(one.len(), 1e-9), "{params:?}: {check:?}");
        assert_eq!(
            one,
            on_threads(2, &params),
            "{params:?}: thread count matters"
        );
    }
}

#[test]
fn brownian_growth_differs_from_ballistic_and_ballistic_is_the_default() {
    let ballistic = GrowthParams::new(GrowthMode::Pca, 300, 3);
    let explicit = GrowthParams {
        trajectory: Some(TrajectoryKind::Ballistic),
        ..ballistic
    };
    let a = grow(&ballistic).unwrap().aggregate;
    assert_eq!(a, grow(&explicit).unwrap().aggregate);
    let b = grow(&ballistic.with_brownian(2.0)).unwrap();
    assert_ne!(a, b.aggregate);
    // Brownian statistics count straight steps: many per collision at L = 2.
    assert!(
        b.stats.trajectories > 20 * b.stats.collisions,
        "{:?}",
        b.stats
    );
}

#[test]
fn resumed_brownian_runs_equal_uninterrupted_ones() {
    let p = GrowthParams::hierarchical(ProjectileKind::Pca, 4, Stop::Projectiles(120), 5)
        .with_brownian(3.0);
    let (whole, snapshots) = grow_with_snapshots(&p, 40);
    assert!(snapshots.len() >= 2, "{} checkpoints", snapshots.len());
    assert_eq!(whole.aggregate, grow(&p).unwrap().aggregate);
    for checkpoint in snapshots {
        let resumed = finish_from(checkpoint);
        assert_eq!(
            (resumed.aggregate, resumed.stats),
            (whole.aggregate.clone(), whole.stats)
        );
    }
}

#[test]
fn return_to_the_launch_sphere_has_the_exact_first_passage_statistics() {
    // For h harmonic outside the sphere and vanishing at infinity, h(x) = E[h(Y); return]
    // (Kakutani 1944). h = 1/|y| tests the return probability R/r; h = 1/|y - z| with z
    // inside the sphere tests the Poisson kernel's shape, independently of how it is sampled.
    let (radius, draws) = (3.0, 400_000u64);
    let center = Point::new(1.0, -2.0, 0.5);
    let x = center + Point::new(2.0, 4.0, 4.0); // r = 6 = 2 R
    let z = center + Point::new(0.0, 0.0, 2.0);
    let (mut returned, mut sum_center, mut sum_z, mut sum_z_sq) = (0u64, 0.0, 0.0, 0.0);
    let mut rng = event_stream(1, StreamKind::Analysis, 77);
    for _ in 0..draws {
        if let Some(y) = return_point(&mut rng, center, radius, x) {
            assert!(((y - center).length() - radius).abs() < 1e-12);
            returned += 1;
            sum_center += 1.0 / (y - center).length();
            let h = 1.0 / (y - z).length();
            sum_z += h;
            sum_z_sq += h * h;
        }
    }
    let n = draws as f64;
    let p = returned as f64 / n;
    let p_err = (0.5 * 0.5 / n).sqrt();
    assert!((p - 0.5).abs() < 4.0 * p_err, "return probability {p}");
    assert!((sum_center / n - 1.0 / 6.0).abs() < 4.0 * p_err / radius);
    let mean = sum_z / n;
    let error = ((sum_z_sq / n - mean * mean) / n).sqrt();
    let expected = 1.0 / (x - z).length();
    assert!(
        (mean - expected).abs() < 4.0 * error,
        "E[h] = {mean} +- {error}, h(x) = {expected}"
    );
}

#[test]
fn bad_brownian_parameters_are_refused_before_any_work() {
    let pca = GrowthParams::new(GrowthMode::Pca, 100, 1);
    let cases = [
        (
            GrowthParams {
                trajectory: Some(TrajectoryKind::Brownian),
                ..pca
            },
            GrowthError::NoMeanFreePath,
        ),
        (
            GrowthParams {
                mean_free_path: Some(2.0),
                ..pca
            },
            GrowthError::NotBrownian,
        ),
        (
            pca.with_brownian(0.0),
            GrowthError::BadMeanFreePath { value: 0.0 },
        ),
        (
            pca.with_brownian(-1.0),
            GrowthError::BadMeanFreePath { value: -1.0 },
        ),
    ];
    let mut gas_run = pca.with_brownian(1.0);
    gas_run.gas = Some(dense_gas());
    let mut gas_without_brownian = pca;
    gas_without_brownian.gas = Some(dense_gas());
    let mut bad_gas = gas_run;
    bad_gas.mean_free_path = None;
    bad_gas.gas = Some(GasDrag {
        temperature_k: -5.0,
        ..dense_gas()
    });
    let cases = cases.into_iter().chain([
        (gas_run, GrowthError::TwoStepLengths),
        (gas_without_brownian, GrowthError::GasNotBrownian),
    ]);
    assert!(
        matches!(bad_gas.validate(), Err(GrowthError::BadGas { reason }) if reason.contains("temperature_k"))
    );
    for (params, error) in cases {
        assert_eq!(params.validate(), Err(error.clone()), "{params:?}");
        assert_eq!(grow(&params).err(), Some(error));
    }
    for bad in [f64::NAN, f64::INFINITY] {
        assert!(matches!(
            pca.with_brownian(bad).validate(),
            Err(GrowthError::BadMeanFreePath { .. })
        ));
    }
}
