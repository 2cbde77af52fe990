//! Transition layer (`ch2-surf-effect`) on synthetic profiles with a known answer.

mod common;

use dustagg::analysis::transition::volume_fraction_of_thickness;
use dustagg::analysis::{transition_at_stages, transition_layer, ProfileBins, TransitionOptions};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// Profile `1/r + 0.15 (+ noise in the core)` out to `r_knee`, then falling below the fit by
/// `a (r - r_knee)^2`: the layer begins where that equals `delta_phi`.
fn synthetic(noise: f64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(9);
    let (r_knee, a) = (35.0, 0.01 / 16.0);
    let radii: Vec<f64> = (0..500).map(|k| 0.05 + 0.1 * k as f64).collect();
    let phi = radii
        .iter()
        .map(|&r| {
            let base = 1.0 / r + 0.15;
            let drop = if r > r_knee {
                a * (r - r_knee).powi(2)
            } else {
                0.0
            };
            let jitter = if r <= 25.0 {
                noise * rng.random_range(-1.0..1.0)
            } else {
                0.0
            };
            (base - drop + jitter).max(0.0)
        })
        .collect();
    (radii, phi)
}

#[test]
fn finds_the_known_onset_of_a_synthetic_profile() {
    let (radii, phi) = synthetic(0.0);
    let t = transition_layer(&radii, &phi, 50.0, &TransitionOptions::default()).unwrap();
    assert!((t.phi0 - 0.15).abs() < 1e-12, "{t:?}");
    // a (r - 35)^2 = 0.01 at r = 39: thickness 11, r_tr / r_out = 0.22.
    assert!((t.onset_radius - 39.0).abs() < 1e-3, "{t:?}");
    assert!((t.thickness_over_r_out - 0.22).abs() < 1e-4, "{t:?}");
    let v = 1.0 - (39.0f64 / 50.0).powi(3);
    assert!((t.volume_fraction - v).abs() < 1e-4, "{t:?}");
    assert!(
        (volume_fraction_of_thickness(t.thickness_over_r_out) - t.volume_fraction).abs() < 1e-12
    );
    // The +-10 % criterion range: a (r - 35)^2 = 0.011 and 0.009.
    let low = (50.0 - 35.0 - 4.0 * 1.1f64.sqrt()) / 50.0;
    let high = (50.0 - 35.0 - 4.0 * 0.9f64.sqrt()) / 50.0;
    assert!(
        (t.thickness_over_r_out_low.unwrap() - low).abs() < 1e-4,
        "{t:?}"
    );
    assert!(
        (t.thickness_over_r_out_high.unwrap() - high).abs() < 1e-4,
        "{t:?}"
    );
}

#[test]
fn noisy_core_gives_phi0_within_its_error() {
    let (radii, phi) = synthetic(0.004);
    let t = transition_layer(&radii, &phi, 50.0, &TransitionOptions::default()).unwrap();
    // Uniform noise of half-width 0.004 has sigma 0.004 / sqrt(3); the fit's error must say so.
    let expected_err = 0.004 / 3f64.sqrt() / (t.core_bins as f64).sqrt();
    assert!(
        (t.phi0_err / expected_err - 1.0).abs() < 0.2,
        "{t:?} vs {expected_err}"
    );
    assert!((t.phi0 - 0.15).abs() < 4.0 * t.phi0_err, "{t:?}");
    // The onset moves only by the phi0 error over the slope of the drop there (2 a 4 = 0.005).
    assert!(
        (t.onset_radius - 39.0).abs() < 4.0 * t.phi0_err / 0.005 + 1e-3,
        "{t:?}"
    );
}

#[test]
fn a_profile_that_never_drops_has_no_layer() {
    let radii: Vec<f64> = (0..100).map(|k| 0.5 + k as f64).collect();
    let phi: Vec<f64> = radii.iter().map(|r| 1.0 / r + 0.1).collect();
    assert!(transition_layer(&radii, &phi, 100.0, &TransitionOptions::default()).is_err());
    assert!(transition_layer(&radii, &phi[1..], 100.0, &TransitionOptions::default()).is_err());
}

#[test]
fn dense_ball_layer_is_about_one_monomer_and_thins_relative_to_r_out() {
    // Growth stages of an onion-grown lattice ball: the profile falls only at the surface,
    // within about one monomer diameter (measured 1.3 - 1.6 r0), so r_tr / r_out shrinks as the
    // ball grows, as the paper's inset shows for PCA aggregates.
    let p = common::lattice_ball(40.0);
    let n = p.len();
    let sizes: Vec<usize> = (0..5).map(|k| n >> (4 - k)).collect();
    let stages = transition_at_stages(
        &p,
        &sizes,
        ProfileBins::Absolute(1.0),
        &TransitionOptions::default(),
    )
    .unwrap();
    let mut last = f64::INFINITY;
    for s in &stages {
        let t = s.layer.expect("layer");
        assert!(t.thickness > 0.5 && t.thickness < 3.0, "{s:?}");
        assert!(t.thickness_over_r_out < last, "{s:?}");
        last = t.thickness_over_r_out;
    }
    assert!(transition_at_stages(
        &p,
        &[0],
        ProfileBins::Absolute(1.0),
        &TransitionOptions::default()
    )
    .is_err());
}
