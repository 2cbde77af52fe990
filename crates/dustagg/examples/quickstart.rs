//! Grows a BPCA aggregate, measures its structure and writes it: the library in a few lines.
//!
//! `cargo run --release -p dustagg --example quickstart` writes `out/quickstart-pca.npz`.

use dustagg::analysis::{structure_report, ReportOptions};
use dustagg::io::{write_npz, AggregateFile, Overwrite};
use dustagg::{grow, GrowthMode, GrowthParams};
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 10^4 monomers added one by one on ballistic trajectories, seed 1.
    let params = GrowthParams::new(GrowthMode::Pca, 10_000, 1);
    let grown = grow(&params)?;
    let aggregate = &grown.aggregate;
    let report = structure_report(
        aggregate.positions(),
        aggregate.events(),
        &ReportOptions::default(),
    )?;
    println!("{} monomers grown in {:.2} s", report.n, grown.wall_time_s);
    println!("r_g = {:.2} r0, r_out = {:.2} r0", report.r_g, report.r_out);
    println!(
        "phi_out = {:.4}, phi_core = {:.4}",
        report.phi_out, report.phi_core
    );
    if let Some(df) = report.df {
        println!("Df = {:.3} +- {:.3}", df, report.df_err.unwrap_or(f64::NAN));
    }
    std::fs::create_dir_all("out")?;
    let path = Path::new("out/quickstart-pca.npz");
    write_npz(path, &AggregateFile::from(grown), Overwrite::Allow)?;
    println!("wrote {}", path.display());
    Ok(())
}
