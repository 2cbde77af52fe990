//! The command line's names for the library's run-file fields, so that errors from the
//! library (which speak of run-file fields only) also name the flag that sets the field.

use dustagg::growth::GrowthError;
use dustagg::io::FileError;

/// The `grow` flag that sets run-file field `field`.
pub fn flag_of_field(field: &str) -> Option<&'static str> {
    Some(match field {
        "mode" => "--mode",
        "n" => "--n",
        "seed" => "--seed",
        "projectile" => "--projectile",
        "projectile_size" => "--projectile-size",
        "projectiles" => "--projectiles",
        "pool" => "--pool",
        "rotation" => "--rotation",
        "projectile_rotation" => "--projectile-rotation",
        "target_spin" => "--no-target-spin",
        "trajectory" => "--trajectory",
        "mean_free_path" => "--mean-free-path",
        "walk" => "--walk",
        "gas_density_g_cm3" => "--gas-density",
        "temperature_k" => "--temperature",
        "r0_um" => "--monomer-radius-um",
        "threads" => "--threads",
        "output" => "--output",
        "checkpoint_every" => "--checkpoint-every",
        "df" => "--df",
        "kf" => "--kf",
        "radius_sd" => "--radius-sd",
        "tunable_method" => "--tunable-method",
        "subcluster_size" => "--subcluster-size",
        _ => return None,
    })
}

/// What to add to the message of `error` so that it names the flag that fixes it: the flag of
/// a growth parameter's field, or `--force` for an output that exists.
pub fn hint(error: &anyhow::Error) -> String {
    for cause in error.chain() {
        if let Some(FileError::Exists { .. }) = cause.downcast_ref::<FileError>() {
            return "; pass --force to replace it".to_string();
        }
        if let Some(flag) = cause
            .downcast_ref::<GrowthError>()
            .and_then(GrowthError::field)
            .and_then(flag_of_field)
        {
            return format!(" (flag {flag})");
        }
    }
    String::new()
}
