//! Every figure of the paper, as PNG and SVG, with its data as CSV, in `DIR/figures/`: the
//! aggregate images (Figs. `PCA-img-nr`, `CCA-img-nr`), the filling factors (Fig. `ff-vs-np`),
//! the density profiles (Figs. `density-shells-nr`, `CCAdensity-shells-nr`,
//! `CCAdensity-shells-r`), the transition layer (Fig. `transition`), the toothing (Fig. `tooth`)
//! and the disk model (Figs. `mdot`, `rel-vel`), all drawn by `dustagg_viz`.
//!
//! The filling-factor and toothing plots are built from the CSV they are written with, so the
//! figure shows exactly the data file beside it.

use crate::experiments::Column;
use crate::results::{Results, Written};
use crate::PaperError;
use dustagg::io::read_npz;
use dustagg_viz::plot::input::{report_of, Table};
use dustagg_viz::plot::{
    plot_bytes, Curve, FillingPlot, LinePanel, LinePlot, PlotFormat, ProfilePlot, ProfileSeries,
    ToothPlot, TransitionPlot,
};
use dustagg_viz::render::{render_with_vector, RenderOptions, ScaleBar, Scene};
use dustagg_viz::VizError;
use dustagg_viz::{ColorMode, SvgOptions};
use std::fmt::Write as _;
use std::path::Path;

/// Names (without extension) of every figure, in the paper's order.
pub const FIGURES: [&str; 10] = [
    "PCA-img-nr",
    "CCA-img-nr",
    "ff-vs-np",
    "density-shells-nr",
    "CCAdensity-shells-nr",
    "CCAdensity-shells-r",
    "transition",
    "tooth",
    "mdot",
    "rel-vel",
];

/// Projectile masses of the image panels A-F.
const IMAGE_NP: [u64; 6] = [1, 4, 16, 32, 64, 256];

/// Draws every figure into `folder`.
pub(crate) fn draw_all(
    results: &Results,
    folder: &Path,
    panel_size: usize,
    out: &mut Written,
) -> Result<(), PaperError> {
    for (column, name) in [(Column::Pca, "PCA-img-nr"), (Column::Cca, "CCA-img-nr")] {
        images(results, column, folder, name, panel_size, out)?;
    }
    ff_vs_np(results, folder, out)?;
    for (column, name) in [
        (Column::Pca, "density-shells-nr"),
        (Column::Cca, "CCAdensity-shells-nr"),
        (Column::CcaRotation, "CCAdensity-shells-r"),
    ] {
        profiles(results, column, folder, name, out)?;
    }
    transition(results, folder, out)?;
    tooth(results, folder, out)?;
    mdot(results, folder, out)?;
    rel_vel(results, folder, out)?;
    Ok(())
}

fn images(
    results: &Results,
    column: Column,
    folder: &Path,
    name: &str,
    size: usize,
    out: &mut Written,
) -> Result<(), PaperError> {
    let mut csv = String::from("panel,np,file,n,r_out\n");
    let mut files = Vec::new();
    let mut labels = Vec::new();
    for (k, np) in IMAGE_NP.iter().enumerate() {
        let Some(path) = results.file(column, *np) else {
            continue;
        };
        let file = read_npz(path).map_err(PaperError::file(format!(
            "cannot render {}",
            path.display()
        )))?;
        let label = char::from(b'A' + k as u8).to_string();
        let m = results.run(column, *np);
        writeln!(
            csv,
            "{label},{np},{},{},{}",
            path.file_name()
                .map_or(String::new(), |n| n.to_string_lossy().into()),
            file.aggregate.len(),
            m.map_or(f64::NAN, |m| m.r_out)
        )?;
        files.push(file);
        labels.push(label);
    }
    let scenes: Vec<Scene> = files
        .iter()
        .zip(&labels)
        .map(|(f, label)| Scene {
            positions: f.aggregate.positions(),
            events: f.aggregate.events(),
            radii: None,
            label: Some(label.as_str()),
        })
        .collect();
    let options = RenderOptions {
        size,
        color: ColorMode::Projectile,
        scale_bar: Some(ScaleBar {
            length_um: 100.0,
            r0_um: 0.5,
        }),
        grid: Some((3, 2)),
        ..RenderOptions::default()
    };
    let (rendered, vector) = render_with_vector(&scenes, &options)
        .map_err(PaperError::figure(format!("rendering {name}")))?;
    let png = rendered
        .image
        .to_png()
        .map_err(PaperError::figure(format!("encoding {name}")))?;
    let svg = vector.to_svg(&SvgOptions::default());
    out.write(&folder.join(format!("{name}.png")), &png)?;
    out.write(&folder.join(format!("{name}.svg")), svg.text.as_bytes())?;
    out.write(&folder.join(format!("{name}.csv")), csv.as_bytes())
}

fn both_formats(
    folder: &Path,
    name: &str,
    csv: &str,
    out: &mut Written,
    draw: impl Fn(PlotFormat) -> Result<Vec<u8>, VizError>,
) -> Result<(), PaperError> {
    let drawn = |format| draw(format).map_err(PaperError::figure(format!("drawing {name}")));
    out.write(
        &folder.join(format!("{name}.png")),
        &drawn(PlotFormat::Png)?,
    )?;
    out.write(
        &folder.join(format!("{name}.svg")),
        &drawn(PlotFormat::Svg)?,
    )?;
    out.write(&folder.join(format!("{name}.csv")), csv.as_bytes())
}

fn ff_vs_np(results: &Results, folder: &Path, out: &mut Written) -> Result<(), PaperError> {
    // Error bars: the standard error over the seeds (with one seed, phi_out has none and
    // phi_p that of the mean over the regenerated projectiles).
    let mut csv = String::from("series,np,phi,phi_p,phi_err,phi_p_err\n");
    for column in Column::ALL {
        for (e, m) in results.column(column) {
            writeln!(
                csv,
                "{},{},{},{},{},{}",
                column.name(),
                e.np,
                m.phi_out,
                m.phi_p,
                m.phi_out_err.map_or(String::new(), |v| v.to_string()),
                m.phi_p_err
            )?;
        }
    }
    let figure = Table::parse("ff-vs-np.csv", &csv)
        .and_then(|table| FillingPlot::from_table(&table))
        .map_err(PaperError::figure("Fig. ff-vs-np"))?;
    both_formats(folder, "ff-vs-np", &csv, out, |f| plot_bytes(&figure, f))
}

fn profiles(
    results: &Results,
    column: Column,
    folder: &Path,
    name: &str,
    out: &mut Written,
) -> Result<(), PaperError> {
    let mut csv = String::from("np,r,r_over_r_out,phi\n");
    let mut series = Vec::new();
    let mut masses = Vec::new();
    for (e, m) in results.column(column) {
        for p in &m.report.profile {
            writeln!(csv, "{},{},{},{}", e.np, p.r, p.r_over_r_out, p.phi)?;
        }
        series.push(ProfileSeries {
            label: format!("N_p = {}", e.np),
            report: report_of(&e.stem(), &m.report).map_err(PaperError::figure(name))?,
        });
        masses.push(e.np as f64);
    }
    let figure = ProfilePlot::new(series, Some(masses), false).map_err(PaperError::figure(name))?;
    both_formats(folder, name, &csv, out, |f| plot_bytes(&figure, f))
}

fn transition(results: &Results, folder: &Path, out: &mut Written) -> Result<(), PaperError> {
    let mut csv = String::from("stage_n,r_tr_over_r_out,r,phi\n");
    let mut stages = Vec::new();
    if let Some(m) = results.run(Column::Pca, 1) {
        for (stage, layer) in m.stages.iter().zip(&m.stage_r_tr_over_r_out) {
            let n = stage.n;
            let layer = layer.map_or(String::new(), |v| v.to_string());
            for p in &stage.profile {
                writeln!(csv, "{n},{layer},{},{}", p.r, p.phi)?;
            }
            stages.push(ProfileSeries {
                label: format!("N = {n}"),
                report: report_of("transition stage", stage)
                    .map_err(PaperError::figure("Fig. transition"))?,
            });
        }
    }
    let figure = TransitionPlot::new(stages).map_err(PaperError::figure("Fig. transition"))?;
    both_formats(folder, "transition", &csv, out, |f| plot_bytes(&figure, f))
}

fn tooth(results: &Results, folder: &Path, out: &mut Written) -> Result<(), PaperError> {
    let mut csv = String::from("series,np,phi_p,phi,r_tooth_over_r_out\n");
    for column in Column::ALL {
        // Runs whose toothing radius is undefined (phi/phi_p above the projectiles' profile)
        // are left out of the figure; the report's table shows them as `-`.
        for (e, m) in results.column(column).filter(|(e, _)| e.np > 1) {
            if let Some(tooth) = m.r_tooth_over_r_out {
                writeln!(
                    csv,
                    "{},{},{},{},{tooth}",
                    column.name(),
                    e.np,
                    m.phi_p,
                    m.phi_core
                )?;
            }
        }
    }
    let figure = Table::parse("tooth.csv", &csv)
        .and_then(|table| ToothPlot::from_table(&table))
        .map_err(PaperError::figure("Fig. tooth"))?;
    both_formats(folder, "tooth", &csv, out, |f| plot_bytes(&figure, f))
}

fn mdot(results: &Results, folder: &Path, out: &mut Written) -> Result<(), PaperError> {
    let mut csv = String::from("n_target,n_projectile,cumulative_fraction\n");
    let mut curves = Vec::new();
    for (k, c) in results.relevance.accretion.iter().enumerate() {
        for (n, f) in &c.points {
            writeln!(csv, "{},{n},{f}", c.n_target)?;
        }
        curves.push(Curve {
            label: format!("N_t = 1e{}", c.n_target.log10().round()),
            points: c.points.iter().copied().filter(|p| p.1 > 0.0).collect(),
            dashed: false,
            color: k,
        });
    }
    let figure = LinePlot {
        panels: vec![LinePanel {
            title: "Cumulative mass accumulation (1 AU, r0 = 0.5 um, PCA)".into(),
            x_desc: "projectile mass N_p [monomers]".into(),
            y_desc: "cumulative fraction of dm_t/dt".into(),
            curves,
            linear_y: true,
        }],
    };
    both_formats(folder, "mdot", &csv, out, |f| plot_bytes(&figure, f))
}

fn rel_vel(results: &Results, folder: &Path, out: &mut Written) -> Result<(), PaperError> {
    let mut csv = String::from("au,material,r0_um,n_target,n_projectile_threshold\n");
    let mut panels = Vec::new();
    for (au, letter) in [(1.0, "A"), (10.0, "B")] {
        let mut curves = Vec::new();
        for (k, l) in results
            .relevance
            .thresholds
            .iter()
            .filter(|l| l.au == au)
            .enumerate()
        {
            for (nt, np) in &l.points {
                writeln!(csv, "{au},{},{},{nt},{np}", l.material, l.r0_um)?;
            }
            curves.push(Curve {
                label: format!("{} r0 = {} um", l.material, l.r0_um),
                points: l.points.clone(),
                dashed: l.material == "ice",
                color: k % 3,
            });
        }
        panels.push(LinePanel {
            title: format!("{letter}: E = 5 E_roll at {au} AU"),
            x_desc: "target mass N_t [monomers]".into(),
            y_desc: "projectile mass N_p [monomers]".into(),
            curves,
            linear_y: false,
        });
    }
    let figure = LinePlot { panels };
    both_formats(folder, "rel-vel", &csv, out, |f| plot_bytes(&figure, f))
}
