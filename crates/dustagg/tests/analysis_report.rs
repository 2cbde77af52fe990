//! The structure report: keys, `None` instead of NaN, and values on known aggregates.

mod common;

use std::time::Instant;

use dustagg::analysis::{
    core_filling_factor, density_profile, growth_stages, mean_projected_area, structure_report,
    CrossSectionOptions, FractalMethod, Geometry, ProfileBins, ReportOptions,
};

#[test]
fn chain_report() {
    let p = common::chain(2000);
    let events: Vec<u64> = (0..p.len() as u64).collect();
    let r = structure_report(&p, &events, &ReportOptions::default()).unwrap();
    assert_eq!(r.n, 2000);
    assert!((r.df.unwrap() - 1.0).abs() < 1e-6, "{:?}", r.df);
    assert!((r.r_out - 2000.0).abs() < 1e-9);
    // A straight chain seen at angle theta to its axis projects to collinear discs 2 sin(theta)
    // apart; each disc adds pi - lens(2 sin theta) to the union (the earlier discs cover no more
    // of it than its neighbour does), whose orientation mean is 8/3 (as for the dimer). So the
    // exact mean is pi + 8/3 (N - 1).
    let c = r.cross_section.unwrap();
    let err = r.cross_section_err.unwrap();
    let exact = std::f64::consts::PI + 8.0 / 3.0 * (p.len() as f64 - 1.0);
    assert!((c - exact).abs() < 4.0 * err, "{c} +- {err} vs {exact}");
    assert!(err < 0.05 * exact, "{err}");
    let json = serde_json::to_value(&r).unwrap();
    assert!(json["df_err"].is_number() && json["profile"].is_array());
}

#[test]
fn lattice_ball_report_and_block_method() {
    let p = common::lattice_ball(16.0);
    let events: Vec<u64> = (0..p.len() as u64).collect();
    let options = ReportOptions {
        cross_section: None,
        ..Default::default()
    };
    let r = structure_report(&p, &events, &options).unwrap();
    assert!(
        (r.phi_core - std::f64::consts::PI / 6.0).abs() < 0.01,
        "{}",
        r.phi_core
    );
    assert!((r.df.unwrap() - 3.0).abs() < 0.05, "{:?}", r.df);
    assert_eq!(r.cross_section, None);
    assert!(r.r_tr_over_r_out.unwrap() < 0.2);
    let json = serde_json::to_string(&r).unwrap();
    assert!(json.contains("\"cross_section\":null"), "{json}");
    // The block method on a non-power-of-two onion ball still runs (complete blocks only).
    let blocks = ReportOptions {
        fractal: FractalMethod::Blocks { min_block_size: 16 },
        ..options
    };
    let b = structure_report(&p, &events, &blocks).unwrap();
    assert!(b.df.is_some());
    assert_eq!(structure_report(&p, &events, &options).unwrap(), r);
}

/// Speed on 10^6 random points in a ball (phi = 0.15): `cargo test --release -p dustagg --test
/// analysis_report -- --ignored --nocapture`. Prints timings; asserts nothing about them.
#[test]
#[ignore]
fn speed_on_a_million_points() {
    let n = 1_000_000;
    let radius = (n as f64 / 0.15).cbrt();
    let p = common::random_ball(n, radius, 1);
    let events: Vec<u64> = (0..n as u64).collect();
    let t = Instant::now();
    let g = Geometry::of(&p).unwrap();
    println!("geometry            {:8.3} s", t.elapsed().as_secs_f64());
    let t = Instant::now();
    let prof = density_profile(&p, ProfileBins::Absolute(1.0)).unwrap();
    println!(
        "profile (1 r0 bins) {:8.3} s  ({} shells)",
        t.elapsed().as_secs_f64(),
        prof.bins.len()
    );
    let t = Instant::now();
    let phi = core_filling_factor(&p, &g).unwrap();
    println!(
        "core phi            {:8.3} s  ({phi:.4})",
        t.elapsed().as_secs_f64()
    );
    let t = Instant::now();
    let stages = growth_stages(&p, &events, Some(32)).unwrap();
    println!(
        "growth stages       {:8.3} s  ({} stages)",
        t.elapsed().as_secs_f64(),
        stages.len()
    );
    for spacing in [0.25, 0.5] {
        let o = CrossSectionOptions {
            orientations: 100,
            line_spacing: spacing,
            seed: 1,
            relative_error: 0.0,
        };
        let t = Instant::now();
        let c = mean_projected_area(&p, &o).unwrap();
        println!(
            "cross-section x100 {:8.3} s  (spacing {spacing}: {:.1} +- {:.1}, sd {:.1})",
            t.elapsed().as_secs_f64(),
            c.mean,
            c.std_error.unwrap(),
            c.std_dev.unwrap()
        );
    }
    let t = Instant::now();
    let c = mean_projected_area(&p, &CrossSectionOptions::default()).unwrap();
    println!(
        "cross-section dflt {:8.3} s  ({} orientations: {:.1} +- {:.1})",
        t.elapsed().as_secs_f64(),
        c.orientations,
        c.mean,
        c.std_error.unwrap()
    );
    let t = Instant::now();
    let r = structure_report(&p, &events, &ReportOptions::default()).unwrap();
    println!(
        "full report         {:8.3} s  (df {:?})",
        t.elapsed().as_secs_f64(),
        r.df
    );
    println!("threads: {}", rayon::current_num_threads());
}
