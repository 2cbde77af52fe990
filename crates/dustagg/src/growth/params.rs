//! What a growth run is: its parameters ([`GrowthParams`], exactly the fields of a run file),
//! their validation (a [`GrowthError`] names the run-file field at fault and the fix), and the
//! small enums that describe a run. Everything else in `growth` builds on this module and
//! `error`.

use super::error::GrowthError;
use super::steps::{BrownianSteps, BrownianWalk, GasDrag};
use serde::{Deserialize, Serialize};

/// How hierarchical projectiles are built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProjectileKind {
    /// Ballistic PCA aggregates of `N_p` monomers.
    Pca,
    /// Ballistic CCA aggregates of `N_p = 2^k` monomers.
    Cca,
}

impl ProjectileKind {
    /// The name used in run files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            ProjectileKind::Pca => "pca",
            ProjectileKind::Cca => "cca",
        }
    }
}

/// How bodies move between collisions.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TrajectoryKind {
    /// Straight lines (the paper's choice, the low-density limit).
    #[default]
    Ballistic,
    /// Straight steps of one mean free path, each in a new random direction.
    Brownian,
}

impl TrajectoryKind {
    /// The name used in run files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            TrajectoryKind::Ballistic => "ballistic",
            TrajectoryKind::Brownian => "brownian",
        }
    }
}

/// How a Brownian walk crosses the space far from the target (`growth::brownian`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WalkKind {
    /// Every step of length `L` is walked and cast (the reference).
    Steps,
    /// Far from the target, the steps inside a free ball are replaced by one first-passage
    /// jump to a uniform point of its sphere (walk-on-spheres); near it, exact steps.
    #[default]
    Jumps,
}

impl WalkKind {
    /// The name used in run files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            WalkKind::Steps => "steps",
            WalkKind::Jumps => "jumps",
        }
    }
}

/// How a tunable run builds its aggregate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TunableMethod {
    /// Sequential particle-cluster aggregation (Filippov, Zurita & Rosner 2000, section 2):
    /// every prefix from three monomers on follows the law. The method of every tunable run
    /// file and checkpoint that names none.
    #[default]
    Pc,
    /// Cluster-cluster aggregation as in FracVAL (Morán et al. 2019): subclusters built by
    /// `Pc`, then joined pairwise, level by level, each join on the law.
    Cc,
}

impl TunableMethod {
    /// The name used in run files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            TunableMethod::Pc => "pc",
            TunableMethod::Cc => "cc",
        }
    }
}

/// Monomers per subcluster of a cluster-cluster tunable run of `n` monomers that names none:
/// FracVAL's rule (Morán et al. 2019; the authors' Fortran release, `CCA_sub`): 5 below 50
/// monomers, 50 above 500, else a tenth of `n`.
pub fn default_subcluster_size(n: u64) -> u64 {
    if n < 50 {
        5
    } else if n > 500 {
        50
    } else {
        n / 10
    }
}

/// When a sequential (PCA or hierarchical) run stops.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// After this many projectiles, the initial one included (paper Table `agg-mass`).
    Projectiles(u64),
    /// At the first projectile that brings the target to at least this many monomers.
    Monomers(u64),
}

/// Largest aggregate the engine grows (the grid indexes monomers with 32-bit integers).
pub const MAX_MONOMERS: u64 = (u32::MAX - 1) as u64;

/// Largest geometric standard deviation of tunable monomer radii: radii then span up to
/// `sigma_g^4 = 81` between the smallest and the largest.
pub const MAX_RADIUS_SD: f64 = 3.0;

/// How an aggregate is grown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GrowthMode {
    /// Ballistic particle-cluster aggregation: monomers added one at a time.
    Pca,
    /// Ballistic cluster-cluster aggregation: pairs of equal clusters, level by level.
    Cca,
    /// Hierarchical growth: a target grown from projectiles of `N_p` monomers.
    Hierarchical,
    /// BAM1 (Shen, Draine & Johnson 2008, section 2.1): PCA whose monomers roll over their
    /// first contact to a second.
    Bam1,
    /// BAM2 (Shen, Draine & Johnson 2008, section 2.1): BAM1 whose monomers then roll over
    /// their two contacts to a third.
    Bam2,
    /// Tunable particle-cluster aggregation (Filippov et al. 2000): every prefix from three
    /// monomers on follows `N = kf (R_g / r0)^df`.
    Tunable,
}

impl GrowthMode {
    /// The name used in run files and metadata.
    pub fn name(self) -> &'static str {
        match self {
            GrowthMode::Pca => "pca",
            GrowthMode::Cca => "cca",
            GrowthMode::Hierarchical => "hierarchical",
            GrowthMode::Bam1 => "bam1",
            GrowthMode::Bam2 => "bam2",
            GrowthMode::Tunable => "tunable",
        }
    }

    /// Every mode, in the order of the documentation.
    pub const ALL: [GrowthMode; 6] = [
        GrowthMode::Pca,
        GrowthMode::Cca,
        GrowthMode::Hierarchical,
        GrowthMode::Bam1,
        GrowthMode::Bam2,
        GrowthMode::Tunable,
    ];

    /// The mode of a run-file name (`"pca"`, `"cca"`, `"hierarchical"`, `"bam1"`, `"bam2"`,
    /// `"tunable"`).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Whether monomers migrate after their first contact (BAM1, BAM2).
    pub fn migrates(self) -> bool {
        matches!(self, GrowthMode::Bam1 | GrowthMode::Bam2)
    }

    /// What `event[i]` of an aggregate grown in this mode means (stored in every file).
    pub fn event_meaning(self) -> &'static str {
        match self {
            GrowthMode::Pca => "event k added monomer k (event 0 is the seed monomer)",
            GrowthMode::Bam1 | GrowthMode::Bam2 => "event k added monomer k (event 0 is the seed monomer), at its place after migration",
            GrowthMode::Tunable => "event k added monomer k; every prefix of 3 or more monomers follows the run's fractal law",
            GrowthMode::Cca => "event[i] = i; every sub-cluster of level j is the contiguous block of 2^j monomers",
            GrowthMode::Hierarchical => "event k added projectile k (event 0 is the initial target); a prefix of the file is the target at that stage",
        }
    }
}

/// Parameters of a growth run (they are stored, as given, in every output file).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GrowthParams {
    /// Growth mode.
    pub mode: GrowthMode,
    /// Monomers of the final aggregate (hierarchical: stop at the first projectile reaching it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n: Option<u64>,
    /// Seed of every random stream of the run.
    pub seed: u64,
    /// Hierarchical: how projectiles are built.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projectile: Option<ProjectileKind>,
    /// Hierarchical: monomers per projectile `N_p` (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projectile_size: Option<u64>,
    /// Hierarchical: stop after this many projectiles, the initial one included.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projectiles: Option<u64>,
    /// Hierarchical: draw projectiles from a pool of this many pre-built ones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pool: Option<u64>,
    /// Both bodies of every collision spin (thermal translation and rotation, `ch2-rot`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation: Option<bool>,
    /// Hierarchical: projectiles are built with rotation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projectile_rotation: Option<bool>,
    /// PCA and hierarchical runs with `rotation`: `Some(false)` spins the projectile only, the
    /// paper's picture once the target has stopped rotating (`ch2-methods`, eq.
    /// `circ-vel-N`). Default: both bodies spin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_spin: Option<bool>,
    /// How bodies move: ballistic (default) or Brownian (`growth::brownian`). Applies to the
    /// run's own collisions; hierarchical projectiles are built ballistically.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trajectory: Option<TrajectoryKind>,
    /// Brownian: the step length (mean free path), in `r0`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean_free_path: Option<f64>,
    /// Brownian: how the walk is computed ([`WalkKind`]). Run files and
    /// [`GrowthParams::with_brownian`] always give it (`jumps` unless told `steps`); no field
    /// on a Brownian run means `steps`, the only walk of the files and checkpoints written
    /// before the field existed, so that they keep their meaning.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub walk: Option<WalkKind>,
    /// Brownian, instead of `mean_free_path`: steps of one stopping length of each
    /// collision's bodies in this gas ([`GasDrag`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gas: Option<GasDrag>,
    /// Tunable: fractal dimension `D_f` of the law `N = k_f (R_g / r0)^D_f`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub df: Option<f64>,
    /// Tunable: prefactor `k_f` of the law.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kf: Option<f64>,
    /// Tunable: geometric standard deviation `sigma_g` of the lognormal monomer radii
    /// (truncated at `sigma_g^2` about the geometric mean, as in FracVAL); 1 or absent:
    /// monodisperse unit spheres.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_sd: Option<f64>,
    /// Tunable: how the aggregate is built ([`TunableMethod`]); absent: `pc`, the only method
    /// of the files and checkpoints written before the field existed. Run files store `pc`
    /// as no field, so that one run has one set of parameters.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tunable_method: Option<TunableMethod>,
    /// Tunable `cc`: monomers per subcluster (default [`default_subcluster_size`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subcluster_size: Option<u64>,
}

impl GrowthParams {
    /// A PCA or CCA run of `n` monomers.
    pub fn new(mode: GrowthMode, n: u64, seed: u64) -> Self {
        Self {
            mode,
            n: Some(n),
            seed,
            projectile: None,
            projectile_size: None,
            projectiles: None,
            pool: None,
            rotation: None,
            projectile_rotation: None,
            target_spin: None,
            trajectory: None,
            mean_free_path: None,
            walk: None,
            gas: None,
            df: None,
            kf: None,
            radius_sd: None,
            tunable_method: None,
            subcluster_size: None,
        }
    }

    /// A tunable run of `n` monomers following `N = kf (R_g / r0)^df`.
    pub fn tunable(n: u64, df: f64, kf: f64, seed: u64) -> Self {
        Self {
            df: Some(df),
            kf: Some(kf),
            ..Self::new(GrowthMode::Tunable, n, seed)
        }
    }

    /// The same tunable run built by cluster-cluster aggregation ([`TunableMethod::Cc`]) with
    /// subclusters of `subcluster_size` monomers (`None`: [`default_subcluster_size`]).
    pub fn with_cluster_cluster(mut self, subcluster_size: Option<u64>) -> Self {
        self.tunable_method = Some(TunableMethod::Cc);
        self.subcluster_size = subcluster_size;
        self
    }

    /// The method of a tunable run (`pc` when none is named).
    pub fn tunable_method(&self) -> TunableMethod {
        self.tunable_method.unwrap_or_default()
    }

    /// Monomers per subcluster of a `cc` tunable run (given, or FracVAL's default).
    pub fn subcluster_monomers(&self) -> u64 {
        self.subcluster_size
            .unwrap_or_else(|| default_subcluster_size(self.final_size()))
    }

    /// What `event[i]` of an aggregate grown by this run means (stored in every file).
    pub fn event_meaning(&self) -> &'static str {
        match (self.mode, self.tunable_method()) {
            (GrowthMode::Tunable, TunableMethod::Cc) => "event k placed monomer k; every subcluster and every joined cluster is a contiguous block and follows the run's fractal law",
            (mode, _) => mode.event_meaning(),
        }
    }

    /// Checks the fields of the fractal law: both given exactly for tunable runs, in range.
    fn validate_law(&self) -> Result<(), GrowthError> {
        if self.mode != GrowthMode::Tunable {
            for (field, given) in [
                ("df", self.df.is_some()),
                ("kf", self.kf.is_some()),
                ("radius_sd", self.radius_sd.is_some()),
                ("tunable_method", self.tunable_method.is_some()),
                ("subcluster_size", self.subcluster_size.is_some()),
            ] {
                if given {
                    return Err(GrowthError::NotTunable { field });
                }
            }
            return Ok(());
        }
        let df = self.df.ok_or(GrowthError::NoFractalLaw { missing: "df" })?;
        let kf = self.kf.ok_or(GrowthError::NoFractalLaw { missing: "kf" })?;
        if !(df.is_finite() && df > 1.0 && df <= 3.0) {
            return Err(GrowthError::BadFractalLaw {
                field: "df",
                value: df,
            });
        }
        if !(kf.is_finite() && kf > 0.0) {
            return Err(GrowthError::BadFractalLaw {
                field: "kf",
                value: kf,
            });
        }
        if let Some(value) = self.radius_sd {
            if !(value.is_finite() && (1.0..=MAX_RADIUS_SD).contains(&value)) {
                return Err(GrowthError::BadRadiusSd { value });
            }
        }
        if let Some(size) = self.subcluster_size {
            if self.tunable_method() != TunableMethod::Cc {
                return Err(GrowthError::SubclusterWithoutCc);
            }
            if size < 2 {
                return Err(GrowthError::BadSubclusterSize { value: size });
            }
        }
        Ok(())
    }

    /// The geometric standard deviation of the monomer radii when they differ (`radius_sd`
    /// given and above 1), else `None` (unit spheres).
    pub fn polydisperse(&self) -> Option<f64> {
        self.radius_sd.filter(|s| *s > 1.0)
    }

    /// A hierarchical run with projectiles of `projectile_size` monomers built by `projectile`.
    pub fn hierarchical(
        projectile: ProjectileKind,
        projectile_size: u64,
        stop: Stop,
        seed: u64,
    ) -> Self {
        let (n, projectiles) = match stop {
            Stop::Monomers(n) => (Some(n), None),
            Stop::Projectiles(k) => (None, Some(k)),
        };
        Self {
            n,
            projectile: Some(projectile),
            projectile_size: Some(projectile_size),
            projectiles,
            ..Self::new(GrowthMode::Hierarchical, 0, seed)
        }
    }

    /// Number of monomers the run ends with (hierarchical with `n`: rounded up to whole
    /// projectiles).
    pub fn final_size(&self) -> u64 {
        let size = self.projectile_size.unwrap_or(1).max(1);
        match (self.projectiles, self.n) {
            (Some(k), _) => k.saturating_mul(size),
            (None, Some(n)) => n.div_ceil(size).saturating_mul(size),
            (None, None) => 0,
        }
    }

    /// When a sequential run stops (`projectiles` first, then `n`; parameters valid).
    pub fn stop(&self) -> Stop {
        match (self.projectiles, self.n) {
            (Some(k), _) => Stop::Projectiles(k),
            (None, n) => Stop::Monomers(n.unwrap_or(1)),
        }
    }

    /// Monomers of every projectile (`N_p`; 1 for PCA and CCA).
    pub fn projectile_monomers(&self) -> u64 {
        self.projectile_size.unwrap_or(1).max(1)
    }

    /// The same run with Brownian trajectories of step `mean_free_path` (in `r0`), walked with
    /// first-passage jumps ([`WalkKind::Jumps`]).
    pub fn with_brownian(mut self, mean_free_path: f64) -> Self {
        self.trajectory = Some(TrajectoryKind::Brownian);
        self.mean_free_path = Some(mean_free_path);
        self.walk = Some(WalkKind::Jumps);
        self
    }

    /// The same run walked as `walk` (Brownian runs).
    pub fn with_walk(mut self, walk: WalkKind) -> Self {
        self.walk = Some(walk);
        self
    }

    /// The Brownian steps of the run, if its trajectories are Brownian (parameters valid).
    pub fn brownian_walk(&self) -> Option<BrownianSteps> {
        let jumps = self.walk == Some(WalkKind::Jumps);
        match (self.trajectory, self.mean_free_path, self.gas) {
            (Some(TrajectoryKind::Brownian), Some(mean_free_path), _) => {
                Some(BrownianSteps::Fixed(BrownianWalk {
                    mean_free_path,
                    jumps,
                }))
            }
            (Some(TrajectoryKind::Brownian), None, Some(gas)) => {
                Some(BrownianSteps::Gas { gas, jumps })
            }
            _ => None,
        }
    }

    /// Checks the Brownian fields: a finite positive step exactly when trajectories are
    /// Brownian.
    fn validate_trajectory(&self) -> Result<(), GrowthError> {
        let brownian = self.trajectory == Some(TrajectoryKind::Brownian);
        if self.walk.is_some() && !brownian {
            return Err(GrowthError::WalkNotBrownian);
        }
        if let Some(gas) = self.gas {
            if !brownian {
                return Err(GrowthError::GasNotBrownian);
            }
            if self.mean_free_path.is_some() {
                return Err(GrowthError::TwoStepLengths);
            }
            return gas.validate().map_err(|e| GrowthError::BadGas {
                reason: e.to_string(),
            });
        }
        match (brownian, self.mean_free_path) {
            (true, None) => Err(GrowthError::NoMeanFreePath),
            (false, Some(_)) => Err(GrowthError::NotBrownian),
            (true, Some(value)) if !(value.is_finite() && value > 0.0) => {
                Err(GrowthError::BadMeanFreePath { value })
            }
            _ => Ok(()),
        }
    }

    /// Checks the parameters before any work is done.
    pub fn validate(&self) -> Result<(), GrowthError> {
        self.validate_trajectory()?;
        self.validate_law()?;
        if self.mode.migrates() || self.mode == GrowthMode::Tunable {
            for (field, given) in [
                ("rotation", self.rotation == Some(true)),
                (
                    "trajectory",
                    self.trajectory == Some(TrajectoryKind::Brownian),
                ),
            ] {
                if given {
                    return Err(GrowthError::NotForMode {
                        field,
                        mode: self.mode.name(),
                    });
                }
            }
        }
        if self.target_spin.is_some()
            && (self.rotation != Some(true) || self.mode == GrowthMode::Cca)
        {
            return Err(GrowthError::TargetSpinWithoutRotation);
        }
        let hierarchical = self.mode == GrowthMode::Hierarchical;
        if !hierarchical {
            for (field, given) in [
                ("projectile", self.projectile.is_some()),
                ("projectile_size", self.projectile_size.is_some()),
                ("projectiles", self.projectiles.is_some()),
                ("pool", self.pool.is_some()),
                ("projectile_rotation", self.projectile_rotation.is_some()),
            ] {
                if given {
                    return Err(GrowthError::NotHierarchical { field });
                }
            }
        }
        match (self.n, self.projectiles) {
            (None, None) => return Err(GrowthError::NoSize { hierarchical }),
            (Some(_), Some(_)) => return Err(GrowthError::TwoSizes),
            (Some(0), _) => return Err(GrowthError::NoMonomers),
            (_, Some(0)) => {
                return Err(GrowthError::Zero {
                    field: "projectiles",
                })
            }
            _ => {}
        }
        if hierarchical {
            let kind = self.projectile.ok_or(GrowthError::NoProjectileKind)?;
            let size = self.projectile_size.unwrap_or(1);
            if size == 0 {
                return Err(GrowthError::Zero {
                    field: "projectile_size",
                });
            }
            if self.pool == Some(0) {
                return Err(GrowthError::Zero { field: "pool" });
            }
            if kind == ProjectileKind::Cca && !size.is_power_of_two() {
                let above = size.next_power_of_two();
                return Err(GrowthError::NotPowerOfTwo {
                    field: "projectile_size",
                    n: size,
                    below: above / 2,
                    above,
                });
            }
        }
        let n = self.final_size();
        if n > MAX_MONOMERS {
            return Err(GrowthError::TooLarge {
                n,
                max: MAX_MONOMERS,
            });
        }
        if let (GrowthMode::Cca, Some(n)) = (self.mode, self.n) {
            if !n.is_power_of_two() {
                let above = n.next_power_of_two();
                return Err(GrowthError::NotPowerOfTwo {
                    field: "n",
                    n,
                    below: above / 2,
                    above,
                });
            }
        }
        Ok(())
    }
}
