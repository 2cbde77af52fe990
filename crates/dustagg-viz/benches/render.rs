//! Render benchmark: wall time of `dustagg_viz::render` (projection, tile bucketing,
//! visibility, occlusion, shading, scale bar) and of PNG encoding at 1024x1024.
//!
//! `cargo bench -p dustagg-viz --bench render` renders BPCA aggregates of 10^5 and 10^6
//! monomers grown on the spot; `cargo bench -p dustagg-viz --bench render -- FILE.npz ...`
//! renders existing files instead (e.g. `dustagg grow --mode pca --n 10000000 -o big.npz`).

use dustagg::growth::{grow, GrowthMode, GrowthParams};
use dustagg_viz::render::{render, RenderOptions, Scene};
use std::time::Instant;

fn bench(name: &str, positions: &[glam::DVec3], events: &[u64]) {
    let scene = Scene {
        positions,
        events,
        radii: None,
        label: None,
    };
    let options = RenderOptions::default();
    let _ = render(&[scene], &options).expect("warm-up render");
    let started = Instant::now();
    let rendered = render(&[scene], &options).expect("render");
    let render_s = started.elapsed().as_secs_f64();
    let started = Instant::now();
    let png = rendered.image.to_png().expect("png");
    let png_s = started.elapsed().as_secs_f64();
    println!(
        "{name}: {} monomers, 1024x1024: render {render_s:.3} s, PNG {png_s:.3} s ({} kB), {} threads",
        positions.len(),
        png.len() / 1024,
        rayon::current_num_threads()
    );
}

fn main() {
    let files: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a.ends_with(".npz") || a.ends_with(".txt"))
        .collect();
    if files.is_empty() {
        for n in [100_000, 1_000_000] {
            let params = GrowthParams::new(GrowthMode::Pca, n as u64, 1);
            let aggregate = grow(&params).expect("valid parameters").aggregate;
            bench(
                &format!("pca:{n}"),
                aggregate.positions(),
                aggregate.events(),
            );
        }
    }
    for file in files {
        let started = Instant::now();
        let loaded =
            dustagg::io::read_aggregate(std::path::Path::new(&file)).expect("readable file");
        println!("{file}: read in {:.2} s", started.elapsed().as_secs_f64());
        bench(
            &file,
            loaded.aggregate.positions(),
            loaded.aggregate.events(),
        );
    }
}
