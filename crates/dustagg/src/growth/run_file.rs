//! Run files: a run written down in TOML, with the same fields (and names) as
//! [`GrowthParams`] plus a few settings of how to run it (threads, output, checkpoints).
//! Unknown fields are errors with their line; [`RunFile::params`] turns the names into
//! parameters and validates them, so every front end (the command line, bindings, sweeps)
//! reads a run the same way.

use super::{
    GasDrag, GrowthError, GrowthMode, GrowthParams, ProjectileKind, TrajectoryKind, TunableMethod,
    WalkKind,
};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Seed of a run that names none.
pub const DEFAULT_SEED: u64 = 1;
/// Monomer radius of the drag law when a gas names none, in micrometres (the paper's 1 um
/// diameter).
pub const DEFAULT_R0_UM: f64 = 0.5;

/// The contents of a run file (every field optional; see `docs/growth.md` for the list).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    /// `pca`, `cca`, `hierarchical`, `bam1`, `bam2` or `tunable`.
    pub mode: Option<String>,
    /// Number of monomers.
    pub n: Option<u64>,
    /// Random seed (default [`DEFAULT_SEED`]).
    pub seed: Option<u64>,
    /// Worker threads (results never depend on it).
    pub threads: Option<usize>,
    /// Output file (`.npz`), relative to the current folder.
    pub output: Option<PathBuf>,
    /// Hierarchical: `pca` or `cca` projectiles.
    pub projectile: Option<String>,
    /// Hierarchical: monomers per projectile.
    pub projectile_size: Option<u64>,
    /// Hierarchical: number of projectiles, the initial one included.
    pub projectiles: Option<u64>,
    /// Hierarchical: draw projectiles from a pool of this many.
    pub pool: Option<u64>,
    /// Both bodies of every collision spin.
    pub rotation: Option<bool>,
    /// Hierarchical: projectiles built with rotation.
    pub projectile_rotation: Option<bool>,
    /// With rotation: `false` spins the projectile only.
    pub target_spin: Option<bool>,
    /// `ballistic` (default) or `brownian`.
    pub trajectory: Option<String>,
    /// Brownian: step length (mean free path) in `r0`.
    pub mean_free_path: Option<f64>,
    /// Brownian: `jumps` (default: first-passage jumps far from the target) or `steps`
    /// (every step walked, the reference).
    pub walk: Option<String>,
    /// Brownian, instead of `mean_free_path`: gas density \[g/cm^3\] of the drag law.
    pub gas_density_g_cm3: Option<f64>,
    /// Brownian, with `gas_density_g_cm3`: gas temperature \[K\].
    pub temperature_k: Option<f64>,
    /// Brownian, with the gas: monomer radius \[um\] (default [`DEFAULT_R0_UM`]).
    pub r0_um: Option<f64>,
    /// Events between checkpoints.
    pub checkpoint_every: Option<u64>,
    /// Tunable: fractal dimension of `N = kf (R_g / r0)^df`.
    pub df: Option<f64>,
    /// Tunable: prefactor of the law.
    pub kf: Option<f64>,
    /// Tunable: geometric standard deviation of the lognormal monomer radii (1: equal).
    pub radius_sd: Option<f64>,
    /// Tunable: `pc` (default: particle-cluster) or `cc` (FracVAL's cluster-cluster joins).
    pub tunable_method: Option<String>,
    /// Tunable `cc`: monomers per subcluster (default: FracVAL's, 5 to 50).
    pub subcluster_size: Option<u64>,
}

/// Why a run file cannot be read: the TOML parser's complaint and the line it is about.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{message}", line.map_or(String::new(), |l| format!("line {l}: ")))]
pub struct RunFileError {
    /// The line at fault (1-based), where one is known.
    pub line: Option<usize>,
    /// What is wrong, naming the field.
    pub message: String,
}

/// `Some(true)` stays, anything else is the default (no field), so one run always has one
/// set of parameters.
fn only(value: Option<bool>, kept: bool) -> Option<bool> {
    (value == Some(kept)).then_some(kept)
}

/// The name `value` of `field`, one of `choices`.
fn named<T: Copy>(
    field: &'static str,
    value: &Option<String>,
    choices: &[(&'static str, T)],
) -> Result<Option<T>, GrowthError> {
    let Some(value) = value else { return Ok(None) };
    choices
        .iter()
        .find(|(name, _)| name == value)
        .map(|(_, choice)| Some(*choice))
        .ok_or_else(|| GrowthError::UnknownName {
            field,
            value: value.clone(),
            choices: {
                let quoted: Vec<String> = choices
                    .iter()
                    .map(|(name, _)| format!("\"{name}\""))
                    .collect();
                match quoted.split_last() {
                    Some((last, rest)) if !rest.is_empty() => {
                        format!("{} or {last}", rest.join(", "))
                    }
                    _ => quoted.join(""),
                }
            },
        })
}

impl RunFile {
    /// Parses run-file text; errors name the line and the field.
    pub fn parse(text: &str) -> Result<Self, RunFileError> {
        toml::from_str(text).map_err(|error| {
            let message = error.message().replace('\n', " ");
            let line = unknown_field_line(text, &message).or_else(|| {
                error
                    .span()
                    .map(|span| text[..span.start.min(text.len())].matches('\n').count() + 1)
            });
            RunFileError { line, message }
        })
    }

    /// Every field of `self` that is given, the others from `other` (flags over a file).
    pub fn or(self, other: RunFile) -> RunFile {
        RunFile {
            mode: self.mode.or(other.mode),
            n: self.n.or(other.n),
            seed: self.seed.or(other.seed),
            threads: self.threads.or(other.threads),
            output: self.output.or(other.output),
            projectile: self.projectile.or(other.projectile),
            projectile_size: self.projectile_size.or(other.projectile_size),
            projectiles: self.projectiles.or(other.projectiles),
            pool: self.pool.or(other.pool),
            rotation: self.rotation.or(other.rotation),
            projectile_rotation: self.projectile_rotation.or(other.projectile_rotation),
            target_spin: self.target_spin.or(other.target_spin),
            trajectory: self.trajectory.or(other.trajectory),
            mean_free_path: self.mean_free_path.or(other.mean_free_path),
            walk: self.walk.or(other.walk),
            gas_density_g_cm3: self.gas_density_g_cm3.or(other.gas_density_g_cm3),
            temperature_k: self.temperature_k.or(other.temperature_k),
            r0_um: self.r0_um.or(other.r0_um),
            checkpoint_every: self.checkpoint_every.or(other.checkpoint_every),
            df: self.df.or(other.df),
            kf: self.kf.or(other.kf),
            radius_sd: self.radius_sd.or(other.radius_sd),
            tunable_method: self.tunable_method.or(other.tunable_method),
            subcluster_size: self.subcluster_size.or(other.subcluster_size),
        }
    }

    /// The gas of a Brownian run whose steps follow from the drag law: density and
    /// temperature together, the monomer radius defaulting to [`DEFAULT_R0_UM`].
    fn gas(&self) -> Result<Option<GasDrag>, GrowthError> {
        match (self.gas_density_g_cm3, self.temperature_k) {
            (Some(gas_density_g_cm3), Some(temperature_k)) => Ok(Some(GasDrag {
                gas_density_g_cm3,
                temperature_k,
                r0_um: self.r0_um.unwrap_or(DEFAULT_R0_UM),
            })),
            (None, None) if self.r0_um.is_some() => Err(GrowthError::MonomerRadiusWithoutGas),
            (None, None) => Ok(None),
            (Some(_), None) => Err(GrowthError::GasIncomplete {
                given: "gas_density_g_cm3",
                missing: "temperature_k",
            }),
            (None, Some(_)) => Err(GrowthError::GasIncomplete {
                given: "temperature_k",
                missing: "gas_density_g_cm3",
            }),
        }
    }

    /// The run's parameters, validated ([`GrowthParams::validate`]); also refuses zero
    /// `threads` and `checkpoint_every`. Defaults (ballistic, no rotation, both bodies
    /// spinning) are stored as no field, so that the same run always has the same
    /// parameters; a Brownian run's `walk` is always stored (`jumps` by default).
    pub fn params(&self) -> Result<GrowthParams, GrowthError> {
        for (field, zero) in [
            ("threads", self.threads == Some(0)),
            ("checkpoint_every", self.checkpoint_every == Some(0)),
        ] {
            if zero {
                return Err(GrowthError::Zero { field });
            }
        }
        let modes = [
            ("pca", GrowthMode::Pca),
            ("cca", GrowthMode::Cca),
            ("hierarchical", GrowthMode::Hierarchical),
            ("bam1", GrowthMode::Bam1),
            ("bam2", GrowthMode::Bam2),
            ("tunable", GrowthMode::Tunable),
        ];
        let mode = named("mode", &self.mode, &modes)?.ok_or(GrowthError::NoMode)?;
        let kinds = [("pca", ProjectileKind::Pca), ("cca", ProjectileKind::Cca)];
        let trajectories = [
            ("ballistic", TrajectoryKind::Ballistic),
            ("brownian", TrajectoryKind::Brownian),
        ];
        let trajectory = named("trajectory", &self.trajectory, &trajectories)?
            .filter(|t| *t != TrajectoryKind::Ballistic);
        let walks = [("steps", WalkKind::Steps), ("jumps", WalkKind::Jumps)];
        // A Brownian run always records its walk (see `GrowthParams::walk`).
        let walk = match named("walk", &self.walk, &walks)? {
            None if trajectory == Some(TrajectoryKind::Brownian) => Some(WalkKind::Jumps),
            walk => walk,
        };
        let methods = [("pc", TunableMethod::Pc), ("cc", TunableMethod::Cc)];
        // `pc`, the method of files written before the field existed, is stored as no field.
        let tunable_method = named("tunable_method", &self.tunable_method, &methods)?
            .filter(|m| *m != TunableMethod::Pc);
        let params = GrowthParams {
            mode,
            n: self.n,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
            projectile: named("projectile", &self.projectile, &kinds)?,
            projectile_size: self.projectile_size,
            projectiles: self.projectiles,
            pool: self.pool,
            rotation: only(self.rotation, true),
            projectile_rotation: only(self.projectile_rotation, true),
            target_spin: only(self.target_spin, false),
            trajectory,
            mean_free_path: self.mean_free_path,
            walk,
            gas: self.gas()?,
            df: self.df,
            kf: self.kf,
            radius_sd: self.radius_sd,
            tunable_method,
            subcluster_size: self.subcluster_size,
        };
        params.validate()?;
        Ok(params)
    }
}

/// The line of the key named in an "unknown field `key`" message: the parser's span for that
/// error covers the enclosing table, not the key.
fn unknown_field_line(text: &str, message: &str) -> Option<usize> {
    let key = message.strip_prefix("unknown field `")?.split('`').next()?;
    text.lines()
        .position(|line| {
            line.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map(|index| index + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_file_becomes_the_parameters_of_its_run() {
        let file = RunFile::parse(
            "mode = \"hierarchical\"\nprojectile = \"cca\"\nprojectile_size = 8\nprojectiles = 20\n\
             seed = 4\nrotation = false\ntrajectory = \"ballistic\"\n",
        )
        .unwrap();
        let mut expected = GrowthParams::hierarchical(
            ProjectileKind::Cca,
            8,
            super::super::Stop::Projectiles(20),
            4,
        );
        expected.rotation = None;
        assert_eq!(file.params().unwrap(), expected);
    }

    #[test]
    fn errors_name_the_field_and_its_line() {
        let error = RunFile::parse("mode = \"pca\"\nn = 10\nmonomers = 5\n").unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(
            error
                .to_string()
                .starts_with("line 3: unknown field `monomers`"),
            "{error}"
        );
        let bad = |text: &str| RunFile::parse(text).unwrap().params().unwrap_err();
        assert_eq!(bad("n = 10\n"), GrowthError::NoMode);
        assert!(matches!(
            bad("mode = \"pca\"\nn = 10\ntrajectory = \"diffusive\"\n"),
            GrowthError::UnknownName {
                field: "trajectory",
                ..
            }
        ));
        assert_eq!(
            bad("mode = \"pca\"\nn = 10\ntrajectory = \"brownian\"\ngas_density_g_cm3 = 1e-9\n"),
            GrowthError::GasIncomplete {
                given: "gas_density_g_cm3",
                missing: "temperature_k"
            }
        );
        assert_eq!(
            bad("mode = \"pca\"\nn = 10\nthreads = 0\n"),
            GrowthError::Zero { field: "threads" }
        );
    }

    #[test]
    fn the_tunable_method_is_pc_unless_cc_is_named() {
        let law = "mode = \"tunable\"\nn = 100\ndf = 1.8\nkf = 1.3\n";
        let read = |extra: &str| RunFile::parse(&format!("{law}{extra}")).unwrap().params();
        let pc = GrowthParams::tunable(100, 1.8, 1.3, DEFAULT_SEED);
        assert_eq!(read("").unwrap(), pc);
        assert_eq!(read("tunable_method = \"pc\"\n").unwrap(), pc);
        assert_eq!(
            read("tunable_method = \"cc\"\nsubcluster_size = 20\n").unwrap(),
            pc.with_cluster_cluster(Some(20))
        );
        assert_eq!(
            read("subcluster_size = 20\n").unwrap_err(),
            GrowthError::SubclusterWithoutCc
        );
        assert!(matches!(
            read("tunable_method = \"fracval\"\n").unwrap_err(),
            GrowthError::UnknownName {
                field: "tunable_method",
                ..
            }
        ));
        assert_eq!(
            read("tunable_method = \"cc\"\nsubcluster_size = 1\n").unwrap_err(),
            GrowthError::BadSubclusterSize { value: 1 }
        );
    }

    #[test]
    fn given_fields_win_over_the_others() {
        let flags = RunFile {
            seed: Some(9),
            ..RunFile::default()
        };
        let file = RunFile::parse("mode = \"cca\"\nn = 64\nseed = 2\n").unwrap();
        let params = flags.or(file).params().unwrap();
        assert_eq!(params, GrowthParams::new(GrowthMode::Cca, 64, 9));
    }
}
