//! Hierarchical-growth benchmark: the PCA column of the paper's Table `agg-mass` (N_p = 2^0 ..
//! 2^8 at the table's final masses), with wall time, peak memory, and ns per added monomer as
//! the target grows (per tenth of the final mass).
//!
//! `cargo bench -p dustagg --bench hierarchical` runs the whole column (each case in its own
//! process, for an honest peak memory); `-- 256` runs only N_p = 256.

use dustagg::growth::Stop;
mod common;
use common::Tenths;

use dustagg::growth::{grow_with, Grown, GrowthParams, ProjectileKind};
use std::time::Instant;

/// Table agg-mass, PCA column: (N_p, final N / N_p).
const PCA_COLUMN: [(u64, u64); 9] = [
    (1, 497_500),
    (2, 328_500),
    (4, 296_250),
    (8, 210_000),
    (16, 140_625),
    (32, 87_500),
    (64, 81_500),
    (128, 45_625),
    (256, 25_900),
];

fn peak_rss_bytes() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    Some(line.split_whitespace().nth(1)?.parse::<u64>().ok()? * 1024)
}

/// The allocator of the `dustagg` command built with its `mimalloc` feature, with this
/// crate's feature of that name.
#[cfg(feature = "mimalloc")]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    // As the `dustagg` command does, so the peak memory measured is the one it sees.
    dustagg::allocator::return_large_blocks_when_freed();
    let chosen: Vec<u64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let cases: Vec<(u64, u64)> = PCA_COLUMN
        .iter()
        .copied()
        .filter(|(np, _)| chosen.is_empty() || chosen.contains(np))
        .collect();
    if std::env::var_os("DUSTAGG_BENCH_CHILD").is_none() {
        println!(
            "{:>4} {:>8} {:>9} {:>8} {:>9} {:>9}  ns per added monomer, by tenth of the final mass",
            "N_p", "K", "N", "wall_s", "peak_MiB", "B/monomer"
        );
        let exe = std::env::current_exe().expect("own path");
        let started = Instant::now();
        for (np, _) in &cases {
            let status = std::process::Command::new(&exe)
                .arg(np.to_string())
                .env("DUSTAGG_BENCH_CHILD", "1")
                .status()
                .expect("benchmark child runs");
            assert!(status.success(), "N_p = {np} failed");
        }
        println!("total {:.1} s", started.elapsed().as_secs_f64());
        return;
    }
    for (np, k) in cases {
        let params = GrowthParams::hierarchical(ProjectileKind::Pca, np, Stop::Projectiles(k), 1);
        let tenths = Tenths::new();
        let Grown { aggregate, .. } = grow_with(&params, &tenths).expect("valid parameters");
        let wall = tenths.start.elapsed().as_secs_f64();
        let n = aggregate.len() as u64;
        let peak = peak_rss_bytes().unwrap_or(0);
        let mut costs = Vec::new();
        let (mut n0, mut t0) = (0u64, 0.0);
        for &(n1, t1) in tenths.marks().iter() {
            if n1 > n0 {
                costs.push(format!("{:.0}", (t1 - t0) * 1e9 / (n1 - n0) as f64));
            }
            (n0, t0) = (n1, t1);
        }
        println!(
            "{np:>4} {k:>8} {n:>9} {wall:>8.2} {:>9.1} {:>9.1}  {}",
            peak as f64 / (1 << 20) as f64,
            peak as f64 / n as f64,
            costs.join(" ")
        );
    }
}
