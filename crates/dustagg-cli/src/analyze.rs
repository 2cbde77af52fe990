//! `dustagg analyze`: every structure measure of the paper for one aggregate file, as a
//! summary on stdout, a JSON report and a CSV density profile.

use anyhow::{bail, Context};
use clap::Args;
use dustagg::analysis::{
    fractal_dimension_blocks, halving_stages, mean_cumulative_profile, structure_report,
    toothing_radius, transition_at_stages, CrossSectionOptions, FractalMethod, Geometry,
    ProfileBins, ReportOptions, TransitionOptions,
};
use dustagg::growth::{FreshProjectiles, ProjectileSource};
use dustagg::growth::{GrowthMode, GrowthParams, ProjectileKind};
use dustagg::io::{check_destination, read_aggregate, write_atomically, Overwrite};
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `dustagg analyze`.
#[derive(Args, Debug)]
pub struct AnalyzeArgs {
    /// Aggregate file (.npz or .txt).
    pub file: PathBuf,
    /// Write the full report as JSON to this file (`-` for stdout).
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the density profile as CSV (r, r_over_r_out, phi) to this file.
    #[arg(long)]
    pub profile: Option<PathBuf>,
    /// Shell width of the density profile in r0 (default 1).
    #[arg(long, allow_negative_numbers = true, conflicts_with = "relative_bin")]
    pub bin_width: Option<f64>,
    /// Shell width of the density profile as a fraction of r_out instead.
    #[arg(long, allow_negative_numbers = true)]
    pub relative_bin: Option<f64>,
    /// Random orientations for the projected area (0 skips it).
    #[arg(long, default_value_t = 128)]
    pub orientations: usize,
    /// Growth stages (halvings of the mass) at which the transition layer is measured.
    #[arg(long, default_value_t = 5)]
    pub stages: usize,
    /// Projectiles regenerated from a hierarchical file's own run for the toothing radius.
    #[arg(long, default_value_t = 64)]
    pub tooth_samples: usize,
    /// Replace output files that exist.
    #[arg(long)]
    pub force: bool,
}

/// Runs `dustagg analyze`.
pub fn run(args: AnalyzeArgs) -> anyhow::Result<()> {
    let overwrite = if args.force {
        Overwrite::Allow
    } else {
        Overwrite::Refuse
    };
    for path in [&args.json, &args.profile].into_iter().flatten() {
        if path.as_os_str() != "-" {
            check_destination(path, overwrite)?;
        }
    }
    let bins = match (args.bin_width, args.relative_bin) {
        (Some(w), _) if !(w > 0.0 && w.is_finite()) => {
            bail!("--bin-width {w}: give a positive shell width in r0")
        }
        (_, Some(f)) if !(f > 0.0 && f < 1.0) => {
            bail!("--relative-bin {f}: give a fraction of r_out between 0 and 1")
        }
        (Some(w), _) => ProfileBins::Absolute(w),
        (None, Some(f)) => ProfileBins::Relative(f),
        (None, None) => ProfileBins::Absolute(1.0),
    };
    let file = read_aggregate(&args.file)?;
    let a = &file.aggregate;
    let params: Option<GrowthParams> = file.metadata.parameters;
    let fractal = fractal_method(params.as_ref());
    let options = ReportOptions {
        bins,
        fractal,
        transition: TransitionOptions::default(),
        cross_section: (args.orientations > 0).then(|| CrossSectionOptions {
            orientations: args.orientations,
            ..CrossSectionOptions::default()
        }),
    };
    let context = || args.file.display().to_string();
    let report = structure_report(a.positions(), a.events(), &options).with_context(context)?;
    let mut json = serde_json::to_value(&report)?;
    json["file"] = json!(args.file.display().to_string());
    json["mode"] = json!(file.metadata.mode_name());
    json["seed"] = json!(file.metadata.seed);
    json["parameters"] = json!(file.metadata.parameters);

    let stages = halving_stages(a.events(), args.stages);
    let layers = transition_at_stages(a.positions(), &stages, bins, &TransitionOptions::default())
        .with_context(context)?;
    json["transition_stages"] = layers
        .iter()
        .map(|s| {
            json!({
                "n": s.n,
                "r_tr_over_r_out": s.layer.map(|l| l.thickness_over_r_out),
                "v_tr_over_v": s.layer.map(|l| l.volume_fraction),
                "r_tr_over_r_out_low": s.layer.map(|l| l.thickness_over_r_out_low),
                "r_tr_over_r_out_high": s.layer.map(|l| l.thickness_over_r_out_high),
            })
        })
        .collect();

    // Hierarchical files: regenerate a sample of the run's own projectiles (exactly, from the
    // seed) for the projectile filling factor and the toothing radius (ch2-tooth).
    if let Some(p) = &params {
        if let Some(measures) =
            projectile_measures(p, report.phi_core, args.tooth_samples).with_context(context)?
        {
            json["phi_p"] = json!(measures.phi_p);
            json["projectile_kind"] = json!(measures.kind.name());
            json["projectile_r_out"] = json!(measures.r_out);
            if !measures.df_each.is_empty() {
                let n = measures.df_each.len() as f64;
                json["projectile_df_blocks"] = json!(measures.df_each.iter().sum::<f64>() / n);
            }
            if let Some(tooth) = measures.tooth {
                json["r_tooth"] = json!(tooth.r_tooth);
                json["r_tooth_over_r_out"] = json!(tooth.r_tooth_over_r_out);
            }
        }
    }

    if let Some(path) = &args.profile {
        write_atomically(path, overwrite, |w| {
            writeln!(w, "r,r_over_r_out,phi")?;
            for point in &report.profile {
                writeln!(w, "{},{},{}", point.r, point.r_over_r_out, point.phi)?;
            }
            Ok(())
        })?;
    }
    let text = serde_json::to_string_pretty(&json)?;
    match &args.json {
        Some(path) if path.as_os_str() == "-" => {
            writeln!(std::io::stdout(), "{text}")?;
            return Ok(());
        }
        Some(path) => write_atomically(path, overwrite, |w| writeln!(w, "{text}"))?,
        None => {}
    }
    let show = |v: &serde_json::Value| match v.as_f64() {
        Some(x) => format!("{x:.5}"),
        None => "-".to_string(),
    };
    let mut out = std::io::stdout();
    writeln!(
        out,
        "{}: {} monomers ({})",
        args.file.display(),
        report.n,
        file.metadata.mode_name()
    )?;
    for (label, key) in [
        ("r_g [r0]", "r_g"),
        ("r_out [r0]", "r_out"),
        ("phi_out (eq. ff)", "phi_out"),
        ("phi_c (sqrt(5/3) r_g)", "phi_c"),
        ("phi_core (r < r_out/2)", "phi_core"),
        ("Df (eq. Df)", "df"),
        ("Df error", "df_err"),
        ("k0", "k0"),
        ("r_tr / r_out", "r_tr_over_r_out"),
        ("V_tr / V", "v_tr_over_v"),
        ("cross-section [r0^2]", "cross_section"),
        ("projectile phi_p", "phi_p"),
        ("r_tooth / r_out,p", "r_tooth_over_r_out"),
    ] {
        if let Some(value) = json.get(key) {
            writeln!(out, "  {label:<24} {}", show(value))?;
        }
    }
    Ok(())
}

/// How the fractal dimension of a file is fitted: sub-cluster blocks for CCA files, the growth
/// history (32 stages per octave, outer half of the mass) for everything else.
pub fn fractal_method(params: Option<&GrowthParams>) -> FractalMethod {
    match params.map(|p| p.mode) {
        Some(GrowthMode::Cca) => FractalMethod::Blocks {
            min_block_size: CCA_MIN_BLOCK,
        },
        _ => FractalMethod::Stages {
            stages_per_octave: 32,
        },
    }
}

/// Smallest sub-cluster block of CCA fractal-dimension fits (monomers).
pub const CCA_MIN_BLOCK: usize = 16;

/// What a sample of a hierarchical run's own projectiles says (`ch2-tooth`).
#[derive(Clone, Debug)]
pub struct ProjectileMeasures {
    /// How the projectiles were built.
    pub kind: ProjectileKind,
    /// Mean projectile filling factor `phi_p` (eq. `ff` of each projectile, averaged).
    pub phi_p: f64,
    /// Mean projectile outer radius [r0].
    pub r_out: f64,
    /// Filling factor `phi_out` of each regenerated projectile (for the spread of `phi_p`).
    pub phi_each: Vec<f64>,
    /// CCA projectiles of at least 64 monomers: the fractal dimension of each regenerated
    /// projectile over its sub-cluster blocks of >= 16 monomers (as for CCA files; `ch2-tooth`
    /// quotes Df ~ 2.0 without rotation and ~ 1.5 with). Empty otherwise.
    pub df_each: Vec<f64>,
    /// Toothing radius for the aggregate's core filling factor, if it is defined.
    pub tooth: Option<dustagg::analysis::Toothing>,
}

/// Regenerates `samples` of a hierarchical run's projectiles exactly from its seed (built with
/// rotation when the run's were) and measures their filling factor, mean cumulative profile and
/// the toothing radius for `phi_core`. `None` for other runs, monomer projectiles or no samples.
pub fn projectile_measures(
    params: &GrowthParams,
    phi_core: f64,
    samples: usize,
) -> Result<Option<ProjectileMeasures>, dustagg::analysis::AnalysisError> {
    let GrowthParams {
        mode: GrowthMode::Hierarchical,
        projectile: Some(kind),
        ..
    } = *params
    else {
        return Ok(None);
    };
    let size = params.projectile_size.unwrap_or(1) as usize;
    if size <= 1 || samples == 0 {
        return Ok(None);
    }
    let source = FreshProjectiles::new(kind, size, params.seed)
        .with_rotation(params.projectile_rotation == Some(true));
    let sample: Vec<Vec<dustagg::math::Point>> = (0..samples as u64)
        .map(|i| source.projectile(i).members)
        .collect();
    let phi_each = sample
        .iter()
        .map(|p| Geometry::of(p).map(|g| g.filling_factor_outer()))
        .collect::<Result<Vec<_>, _>>()?;
    let profile = mean_cumulative_profile(&sample, 0.25)?;
    let df_each = if kind == ProjectileKind::Cca && size >= 4 * CCA_MIN_BLOCK {
        sample
            .iter()
            .map(|p| fractal_dimension_blocks(p, CCA_MIN_BLOCK).map(|fit| fit.df))
            .collect::<Result<Vec<_>, _>>()?
    } else {
        Vec::new()
    };
    Ok(Some(ProjectileMeasures {
        kind,
        phi_p: profile.mean_filling_factor,
        r_out: profile.mean_outer_radius,
        phi_each,
        df_each,
        tooth: toothing_radius(phi_core, &profile).ok(),
    }))
}
