//! The disk relevance model (paper `ch2-relevance`): the gas of Table `mdot-model` and the
//! relative velocity of a pair of aggregates, as JSON.

use super::error;
use dustagg::disk::constants::MICROMETRE_CM;
use dustagg::disk::drag::{ParticleModel, ProjectedArea};
use dustagg::disk::nebula::TablePreset;
use dustagg::disk::velocity::VelocityModel;
use pyo3::prelude::*;

/// The gas of Table `mdot-model` at `au` (1 or 10) in cgs, as JSON.
#[pyfunction]
pub fn disk_summary(au: f64) -> PyResult<String> {
    let preset = TablePreset::from_au(au).map_err(error)?;
    let t = preset.values();
    let nebula = preset.nebula();
    let json = serde_json::json!({
        "r_au": t.r_au,
        "rho_g": nebula.rho_gas_g_cm3,
        "c_s": nebula.sound_speed_cm_s,
        "lambda": nebula.mean_free_path_cm,
        "temperature": nebula.temperature_k,
        "tau_l": nebula.large_eddy_time_s,
        "alpha": nebula.alpha,
        "tau_s": nebula.smallest_eddy_time_s(),
        "reynolds": nebula.reynolds_number(),
    });
    Ok(json.to_string())
}

/// Relative velocity (Brownian, turbulent, total) and stopping times of aggregates of `n1`
/// and `n2` monomers of radius `r0_um` and filling factor `phi` in the gas at `au`, as JSON.
#[pyfunction]
#[pyo3(signature = (n1, n2, au=1.0, r0_um=0.5, phi=0.15, rho_bulk=2.65))]
pub fn disk_pair(
    n1: f64,
    n2: f64,
    au: f64,
    r0_um: f64,
    phi: f64,
    rho_bulk: f64,
) -> PyResult<String> {
    for (name, n) in [("n1", n1), ("n2", n2)] {
        if !(n.is_finite() && n >= 1.0) {
            return Err(error(format!(
                "{name} = {n}: give a number of monomers >= 1"
            )));
        }
    }
    let nebula = TablePreset::from_au(au).map_err(error)?.nebula();
    let particles = ParticleModel::new(
        r0_um * MICROMETRE_CM,
        rho_bulk,
        ProjectedArea::FillingFactor(phi),
    )
    .map_err(error)?;
    let v = VelocityModel::default().relative_velocity(&nebula, &particles, n1, n2);
    let json = serde_json::json!({
        "n1": n1, "n2": n2, "r0": particles.r0_cm, "phi": phi,
        "m1": v.mass_g[0], "m2": v.mass_g[1],
        "tau_f1": v.stopping_time_s[0], "tau_f2": v.stopping_time_s[1],
        "st1": v.stokes_number[0], "st2": v.stokes_number[1], "st12_star": v.stokes_star,
        "dv_brownian": v.brownian_cm_s, "dv_turbulent": v.turbulent_cm_s, "dv_total": v.total_cm_s,
    });
    Ok(json.to_string())
}
