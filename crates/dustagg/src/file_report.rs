//! The full analysis of an aggregate file, as `dustagg analyze --json` writes it: the
//! [`StructureReport`] of the aggregate, the transition layer at earlier growth stages
//! (`ch2-surf-effect`), and, for hierarchical files, the measures of the run's own projectiles
//! regenerated from its parameters and seed (`ch2-tooth`). It sits above `analysis` (which
//! works on slices) and `growth` (which rebuilds the projectiles).

use crate::analysis::{
    halving_stages, projectile_measures, structure_report_spheres, transition_at_stages_spheres,
    AnalysisError, CrossSectionOptions, FractalMethod, ProfileBins, ProjectileMeasures,
    ReportOptions, StructureReport, TransitionOptions,
};
use crate::growth::{regenerate_projectiles, GrowthParams, ProjectileKind};
use crate::io::AggregateFile;
use serde::Serialize;

/// What to measure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FileReportOptions {
    /// Shells of the density profile.
    pub bins: ProfileBins,
    /// Random orientations of the projected area (0 skips it).
    pub orientations: usize,
    /// Growth stages (halvings of the mass) at which the transition layer is measured.
    pub stages: usize,
    /// Projectiles regenerated from a hierarchical file's run (0 skips them).
    pub tooth_samples: usize,
}

impl Default for FileReportOptions {
    /// The defaults of `dustagg analyze`.
    fn default() -> Self {
        Self {
            bins: ProfileBins::Absolute(1.0),
            orientations: 128,
            stages: 5,
            tooth_samples: 64,
        }
    }
}

/// The transition layer at one growth stage.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StageLayer {
    /// Monomers at this stage.
    pub n: usize,
    /// Thickness of the layer over the outer radius.
    pub r_tr_over_r_out: Option<f64>,
    /// Volume fraction of the layer (eq. `transition-Vrat`).
    pub v_tr_over_v: Option<f64>,
    /// Lower end of the thickness's range.
    pub r_tr_over_r_out_low: Option<f64>,
    /// Upper end of the thickness's range.
    pub r_tr_over_r_out_high: Option<f64>,
}

/// The full analysis of one aggregate file (keys as in `dustagg analyze --json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FileReport {
    /// Every structure measure of the aggregate.
    #[serde(flatten)]
    pub structure: StructureReport,
    /// Growth mode of the file (`imported` for foreign data).
    pub mode: &'static str,
    /// Seed of the run, if grown.
    pub seed: Option<u64>,
    /// The run's parameters, if grown.
    pub parameters: Option<GrowthParams>,
    /// The transition layer at halvings of the mass.
    pub transition_stages: Vec<StageLayer>,
    /// Hierarchical files: mean filling factor of the run's projectiles.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phi_p: Option<f64>,
    /// Hierarchical files: how the projectiles were built.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projectile_kind: Option<&'static str>,
    /// Hierarchical files: mean outer radius of the projectiles \[r0\].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projectile_r_out: Option<f64>,
    /// CCA projectiles: their mean fractal dimension over sub-cluster blocks.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projectile_df_blocks: Option<f64>,
    /// Toothing radius \[r0\] (`ch2-tooth`), where it is defined.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub r_tooth: Option<f64>,
    /// Toothing radius over the projectiles' outer radius.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub r_tooth_over_r_out: Option<f64>,
}

/// The measures of the first `samples` projectiles of the hierarchical run `params`,
/// regenerated exactly from its seed, for an aggregate whose core filling factor is
/// `phi_core`; `None` for runs without projectiles of their own.
pub fn run_projectile_measures(
    params: &GrowthParams,
    samples: usize,
    phi_core: f64,
) -> Result<Option<(ProjectileKind, ProjectileMeasures)>, AnalysisError> {
    let Some(sample) = regenerate_projectiles(params, samples) else {
        return Ok(None);
    };
    let cca = sample.kind == ProjectileKind::Cca;
    let measures = projectile_measures(&sample.members, cca, phi_core)?;
    Ok(Some((sample.kind, measures)))
}

/// Analyses `file` as `dustagg analyze` does.
pub fn file_report(
    file: &AggregateFile,
    options: &FileReportOptions,
) -> Result<FileReport, AnalysisError> {
    let a = &file.aggregate;
    let params = file.metadata.parameters;
    let fractal = params
        .as_ref()
        .map_or_else(FractalMethod::default, FractalMethod::for_params);
    let report_options = ReportOptions {
        bins: options.bins,
        fractal,
        transition: TransitionOptions::default(),
        cross_section: (options.orientations > 0).then(|| CrossSectionOptions {
            orientations: options.orientations,
            ..CrossSectionOptions::default()
        }),
    };
    let structure =
        structure_report_spheres(a.positions(), a.radii(), a.events(), &report_options)?;
    let stages = halving_stages(a.events(), options.stages);
    let layers = transition_at_stages_spheres(
        a.positions(),
        a.radii(),
        &stages,
        options.bins,
        &TransitionOptions::default(),
    )?;
    let transition_stages = layers
        .iter()
        .map(|s| StageLayer {
            n: s.n,
            r_tr_over_r_out: s.layer.map(|l| l.thickness_over_r_out),
            v_tr_over_v: s.layer.map(|l| l.volume_fraction),
            r_tr_over_r_out_low: s.layer.and_then(|l| l.thickness_over_r_out_low),
            r_tr_over_r_out_high: s.layer.and_then(|l| l.thickness_over_r_out_high),
        })
        .collect();
    let projectiles = match &params {
        Some(p) => run_projectile_measures(p, options.tooth_samples, structure.phi_core)?,
        None => None,
    };
    let mut report = FileReport {
        structure,
        mode: file.metadata.mode_name(),
        seed: file.metadata.seed,
        parameters: params,
        transition_stages,
        phi_p: None,
        projectile_kind: None,
        projectile_r_out: None,
        projectile_df_blocks: None,
        r_tooth: None,
        r_tooth_over_r_out: None,
    };
    if let Some((kind, measures)) = projectiles {
        report.phi_p = Some(measures.phi_p);
        report.projectile_kind = Some(kind.name());
        report.projectile_r_out = Some(measures.r_out);
        if !measures.df_each.is_empty() {
            let n = measures.df_each.len() as f64;
            report.projectile_df_blocks = Some(measures.df_each.iter().sum::<f64>() / n);
        }
        if let Some(tooth) = measures.tooth {
            report.r_tooth = Some(tooth.r_tooth);
            report.r_tooth_over_r_out = Some(tooth.r_tooth_over_r_out);
        }
    }
    Ok(report)
}
