//! Rotation benchmark: cost per collision of hierarchical growth with both bodies spinning
//! (`ch2-rot`, Table `agg-mass` column CCA^a) against the same growth without rotation, as the
//! target grows.
//!
//! `cargo bench -p dustagg --bench rotation` runs N_p = 1 (40,300 projectiles) and N_p = 256
//! CCA projectiles (245), the table's sizes; `-- x10` runs ten times as many projectiles.

use dustagg::growth::Stop;
mod common;
use common::Tenths;

use dustagg::growth::{grow_with, GrowthParams, ProjectileKind};

/// Grows `params` and returns the wall time and, per tenth of the final mass, the target size
/// at its end and the milliseconds per collision within it.
fn run(params: &GrowthParams, projectile_size: u64) -> (f64, Vec<(u64, f64)>) {
    let tenths = Tenths::new();
    grow_with(params, &tenths).expect("valid parameters");
    let wall = tenths.start.elapsed().as_secs_f64();
    let marks = tenths.marks();
    let mut costs = Vec::new();
    let (mut n0, mut t0) = (0u64, 0.0);
    for (n1, t1) in marks {
        if n1 > n0 {
            let collisions = (n1 - n0) as f64 / projectile_size as f64;
            costs.push((n1, (t1 - t0) * 1e3 / collisions));
        }
        (n0, t0) = (n1, t1);
    }
    (wall, costs)
}

/// The allocator of the `dustagg` command built with its `mimalloc` feature, with this
/// crate's feature of that name.
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    // As the `dustagg` command does, so the peak memory measured is the one it sees.
    dustagg::allocator::return_large_blocks_when_freed();
    let scale = if std::env::args().any(|a| a == "x10") {
        10
    } else {
        1
    };
    println!(
        "{:>4} {:>8} {:>10} {:>12} {:>12} {:>7}",
        "N_p", "K", "N_t", "ms/coll", "ms/coll rot", "ratio"
    );
    for (np, kind, k) in [
        (1, ProjectileKind::Pca, 40_300),
        (256, ProjectileKind::Cca, 245),
    ] {
        let k = k * scale;
        let plain = GrowthParams::hierarchical(kind, np, Stop::Projectiles(k), 1);
        let mut spinning = plain;
        spinning.rotation = Some(true);
        spinning.projectile_rotation = Some(np > 1).filter(|&b| b);
        let (wall_plain, plain_costs) = run(&plain, np);
        let (wall_spin, spin_costs) = run(&spinning, np);
        for ((n, a), (_, b)) in plain_costs.iter().zip(&spin_costs) {
            println!("{np:>4} {k:>8} {n:>10} {a:>12.4} {b:>12.4} {:>7.1}", b / a);
        }
        println!(
            "{np:>4} {k:>8} {:>10} wall {wall_plain:.2} s without, {wall_spin:.2} s with rotation",
            "total"
        );
    }
}
