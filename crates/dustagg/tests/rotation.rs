//! Collisions with spinning bodies (paper ch2-rot): invariants, determinism, storage in the
//! target's body frame, and the paper's claim (eq. circ-vel-N) that the target's rotation
//! matters less and less as it outgrows its projectiles.

mod common;
use common::mean_and_error;

use dustagg::contact::check_contacts;
use dustagg::growth::{grow, Grown, GrowthMode, GrowthParams, ProjectileKind, Stop};

const TOLERANCE: f64 = 1e-9;

fn spinning(mut p: GrowthParams) -> GrowthParams {
    p.rotation = Some(true);
    p
}

#[test]
fn spinning_cca_and_hierarchical_aggregates_are_exact() {
    let runs = [
        spinning(GrowthParams::new(GrowthMode::Cca, 1024, 1)),
        spinning(GrowthParams::new(GrowthMode::Pca, 1500, 2)),
        spinning(GrowthParams::hierarchical(
            ProjectileKind::Pca,
            8,
            Stop::Projectiles(120),
            3,
        )),
        {
            let mut p =
                GrowthParams::hierarchical(ProjectileKind::Cca, 16, Stop::Projectiles(60), 4);
            p.projectile_rotation = Some(true);
            p
        },
    ];
    for p in runs {
        let Grown {
            aggregate: a,
            stats,
            ..
        } = grow(&p).unwrap();
        assert_eq!(a.len() as u64, p.final_size());
        let check = check_contacts(a.positions(), TOLERANCE).unwrap();
        assert!(check.is_valid(a.len(), TOLERANCE), "{p:?}: {check:?}");
        assert!(stats.trajectories >= stats.collisions);
        if p.mode == GrowthMode::Cca {
            for level in 0..=10 {
                for block in a.positions().chunks(1 << level) {
                    assert!(check_contacts(block, TOLERANCE)
                        .unwrap()
                        .is_valid(block.len(), TOLERANCE));
                }
            }
        }
    }
}

#[test]
fn spinning_growth_is_bit_identical_on_one_and_two_threads() {
    for p in [
        spinning(GrowthParams::new(GrowthMode::Cca, 2048, 5)),
        spinning(GrowthParams::hierarchical(
            ProjectileKind::Pca,
            4,
            Stop::Projectiles(300),
            6,
        )),
    ] {
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let grown = grow(&p).unwrap();
                (grown.aggregate, grown.stats)
            })
        };
        assert_eq!(run(1), run(2), "{p:?}");
    }
}

#[test]
fn rotation_changes_the_aggregate() {
    let plain = GrowthParams::new(GrowthMode::Cca, 512, 7);
    assert_ne!(
        grow(&plain).unwrap().aggregate,
        grow(&spinning(plain)).unwrap().aggregate
    );
}

/// `target_spin = false` spins the projectile only: a valid, different aggregate; refused where
/// it does not apply.
#[test]
fn the_target_can_stop_spinning() {
    use dustagg::growth::GrowthError;
    let mut still = spinning(GrowthParams::hierarchical(
        ProjectileKind::Pca,
        4,
        Stop::Projectiles(100),
        3,
    ));
    still.target_spin = Some(false);
    let Grown { aggregate: a, .. } = grow(&still).unwrap();
    let check = check_contacts(a.positions(), TOLERANCE).unwrap();
    assert!(check.is_valid(a.len(), TOLERANCE));
    let both = GrowthParams {
        target_spin: None,
        ..still
    };
    assert_ne!(a, grow(&both).unwrap().aggregate);
    for bad in [
        GrowthParams {
            rotation: None,
            ..still
        },
        GrowthParams {
            target_spin: Some(false),
            ..spinning(GrowthParams::new(GrowthMode::Cca, 64, 1))
        },
    ] {
        assert_eq!(bad.validate(), Err(GrowthError::TargetSpinWithoutRotation));
    }
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "statistical physics test: run with --release"
)]
fn target_rotation_matters_less_as_the_target_grows() {
    // Eq. circ-vel-N: the target's circumferential speed falls as N^-1/2 while the projectile's
    // approach speed stays, so growth with a spinning target converges to growth in which only
    // the projectile spins. The two runs share every random draw (the target's spin is drawn
    // and then zeroed), so they differ only by the target's rotation. The filling factor of
    // the material added in a stage (between N/2 and N, from the outer radii) is compared at a
    // small and a large target.
    let seeds = 40;
    let added_phi = |seed: u64, target_spin: bool, from: usize, to: usize| -> f64 {
        let mut params = GrowthParams::hierarchical(
            ProjectileKind::Pca,
            4,
            Stop::Projectiles(to as u64 / 4),
            seed,
        );
        params.rotation = Some(true);
        params.target_spin = (!target_spin).then_some(false);
        let a = grow(&params).unwrap().aggregate;
        let r = |k: usize| {
            dustagg::analysis::Geometry::of(&a.positions()[..k])
                .unwrap()
                .outer_radius
        };
        (to - from) as f64 / (r(to).powi(3) - r(from).powi(3))
    };
    let mut differences = Vec::new();
    for (from, to) in [(8, 32), (2048, 8192)] {
        let paired: Vec<(f64, f64)> = (0..seeds)
            .map(|s| (added_phi(s, false, from, to), added_phi(s, true, from, to)))
            .collect();
        let plain: Vec<f64> = paired.iter().map(|p| p.0).collect();
        let spun: Vec<f64> = paired.iter().map(|p| p.1).collect();
        let ((a, ea), (b, eb)) = (mean_and_error(&plain), mean_and_error(&spun));
        let relative = (b - a).abs() / a;
        let error = (ea * ea + eb * eb).sqrt() / a;
        eprintln!("N {from}..{to}: added phi, projectile spin only {a:.4} +- {ea:.4}, target spinning too {b:.4} +- {eb:.4}, relative difference {relative:.3} +- {error:.3}");
        differences.push((relative, error));
    }
    let ((small, small_error), (large, large_error)) = (differences[0], differences[1]);
    // At the large target the two agree within their errors (3 sigma) ...
    assert!(
        large < 3.0 * large_error,
        "large-target difference {large} +- {large_error}"
    );
    // ... and the difference is no larger than at the small target.
    assert!(large <= small + 3.0 * (small_error * small_error + large_error * large_error).sqrt());
}
