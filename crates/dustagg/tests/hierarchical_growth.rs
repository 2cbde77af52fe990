//! Hierarchical growth: invariants, storage order, stopping rules, determinism and resume.

use dustagg::contact::check_contacts;
use dustagg::growth::{grow, Grown, GrowthMode, GrowthParams, ProjectileKind, Stop};

mod common;
use common::checkpoints::{finish_from, grow_with_snapshots};

const TOLERANCE: f64 = 1e-9;

fn params(kind: ProjectileKind, size: u64, stop: Stop, seed: u64) -> GrowthParams {
    GrowthParams::hierarchical(kind, size, stop, seed)
}

#[test]
fn hierarchical_aggregates_are_exact_and_every_stage_is_one_body() {
    for (kind, size, count) in [
        (ProjectileKind::Pca, 16, 150),
        (ProjectileKind::Cca, 32, 80),
    ] {
        let p = params(kind, size, Stop::Projectiles(count), 3);
        let Grown {
            aggregate: a,
            stats,
            ..
        } = grow(&p).unwrap();
        assert_eq!(a.len() as u64, size * count);
        assert_eq!(stats.collisions, count - 1);
        let check = check_contacts(a.positions(), TOLERANCE).unwrap();
        assert!(check.is_valid(a.len(), TOLERANCE), "{kind:?}: {check:?}");
        // Storage order is addition order: projectile k is block k, and each prefix is the
        // target after that collision.
        for (k, block) in a.events().chunks(size as usize).enumerate() {
            assert!(block.iter().all(|&e| e == k as u64));
        }
        for stage in [1, 2, 5, count / 2, count] {
            let prefix = &a.positions()[..(stage * size) as usize];
            let check = check_contacts(prefix, TOLERANCE).unwrap();
            assert!(
                check.is_valid(prefix.len(), TOLERANCE),
                "{kind:?} stage {stage}: {check:?}"
            );
        }
    }
}

#[test]
fn stopping_at_a_size_takes_the_first_projectile_that_reaches_it() {
    let Grown { aggregate: a, .. } =
        grow(&params(ProjectileKind::Pca, 16, Stop::Monomers(1000), 1)).unwrap();
    assert_eq!(a.len(), 1008);
    let Grown { aggregate: a, .. } =
        grow(&params(ProjectileKind::Pca, 16, Stop::Monomers(1024), 1)).unwrap();
    assert_eq!(a.len(), 1024);
}

#[test]
fn pool_of_projectiles_grows_a_valid_aggregate() {
    let mut p = params(ProjectileKind::Cca, 8, Stop::Projectiles(200), 2);
    p.pool = Some(5);
    let Grown { aggregate: a, .. } = grow(&p).unwrap();
    assert_eq!(a.len(), 1600);
    assert!(check_contacts(a.positions(), TOLERANCE)
        .unwrap()
        .is_valid(a.len(), TOLERANCE));
    p.pool = None;
    assert_ne!(
        grow(&p).unwrap().aggregate,
        a,
        "a pool of 5 differs from fresh projectiles"
    );
}

#[test]
fn hierarchical_growth_is_bit_identical_on_one_and_two_threads() {
    let p = params(ProjectileKind::Pca, 8, Stop::Projectiles(1500), 9);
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
    assert_eq!(run(1), run(2));
}

#[test]
fn invalid_hierarchical_parameters_are_refused() {
    use dustagg::growth::GrowthError;
    let mut p = params(ProjectileKind::Cca, 12, Stop::Projectiles(10), 0);
    assert!(matches!(
        p.validate(),
        Err(GrowthError::NotPowerOfTwo {
            field: "projectile_size",
            ..
        })
    ));
    p.projectile_size = Some(0);
    assert_eq!(
        p.validate(),
        Err(GrowthError::Zero {
            field: "projectile_size"
        })
    );
    p.projectile_size = Some(8);
    p.n = Some(100);
    assert_eq!(p.validate(), Err(GrowthError::TwoSizes));
    p.n = None;
    p.projectile = None;
    assert_eq!(p.validate(), Err(GrowthError::NoProjectileKind));
    let mut pca = GrowthParams::new(GrowthMode::Pca, 10, 0);
    pca.projectiles = Some(3);
    assert_eq!(
        pca.validate(),
        Err(GrowthError::NotHierarchical {
            field: "projectiles"
        })
    );
}

#[test]
fn resuming_from_any_checkpoint_gives_the_uninterrupted_result() {
    for p in [
        params(ProjectileKind::Pca, 4, Stop::Projectiles(3000), 4),
        GrowthParams::new(GrowthMode::Pca, 20_000, 4),
    ] {
        let (whole, snapshots) = grow_with_snapshots(&p, 500);
        assert!(snapshots.len() >= 3, "{} checkpoints", snapshots.len());
        assert_eq!(
            whole.aggregate,
            grow(&p).unwrap().aggregate,
            "checkpointing changes nothing"
        );
        for checkpoint in snapshots {
            let at = checkpoint.next_event();
            let resumed = finish_from(checkpoint);
            assert_eq!(resumed.resumed_from_event, Some(at));
            let resumed = (resumed.aggregate, resumed.stats);
            let whole = (whole.aggregate.clone(), whole.stats);
            assert_eq!(resumed, whole, "resumed at event {at}");
        }
    }
}
