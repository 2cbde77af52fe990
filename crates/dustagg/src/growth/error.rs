//! [`GrowthError`]: why a growth run cannot start or go on, naming the run-file field at fault
//! ([`GrowthError::field`]) and the fix. The top layer of `growth`: every other module may
//! return it.

/// Why a growth run cannot start.
#[derive(Clone, Debug, thiserror::Error, PartialEq)]
pub enum GrowthError {
    /// An aggregate needs at least one monomer.
    #[error("n = 0: an aggregate needs at least one monomer; give n >= 1")]
    NoMonomers,
    /// No size given.
    #[error("no size: give n (monomers){}", if *.hierarchical { " or projectiles (count)" } else { "" })]
    NoSize {
        /// Whether the run is hierarchical (which may stop at a projectile count instead).
        hierarchical: bool,
    },
    /// Both ways of stopping given.
    #[error(
        "both n and projectiles are given: hierarchical growth stops at one of them; give only one"
    )]
    TwoSizes,
    /// CCA doubles the mass at every level.
    #[error(
        "{field} = {n} is not a power of two: CCA builds 2^k monomers; use {below} or {above}"
    )]
    NotPowerOfTwo {
        /// The field at fault.
        field: &'static str,
        /// Its value.
        n: u64,
        /// The power of two below it.
        below: u64,
        /// The power of two above it.
        above: u64,
    },
    /// Beyond what the grid can index.
    #[error("{n} monomers exceed the largest supported size {max}; give a smaller size")]
    TooLarge {
        /// Monomers asked for.
        n: u64,
        /// The largest size.
        max: u64,
    },
    /// A parameter that must be at least one is zero.
    #[error("{field} = 0: give {field} >= 1")]
    Zero {
        /// The field at fault.
        field: &'static str,
    },
    /// Hierarchical growth needs to know how projectiles are built.
    #[error("hierarchical growth needs the projectile kind: give projectile = \"pca\" or \"cca\"")]
    NoProjectileKind,
    /// A hierarchical-only parameter in another mode.
    #[error(
        "{field} applies to hierarchical growth only; use mode = \"hierarchical\" or leave it out"
    )]
    NotHierarchical {
        /// The field at fault.
        field: &'static str,
    },
    // --- Brownian trajectories (growth::brownian) ---
    /// Brownian trajectories without a step length.
    #[error("brownian trajectories need the mean free path: give mean_free_path = L in r0, or the gas (gas_density_g_cm3 and temperature_k)")]
    NoMeanFreePath,
    /// Both a fixed step length and a gas to derive it from.
    #[error("mean_free_path and the gas (gas_density_g_cm3, temperature_k) both set the step length; give one of them")]
    TwoStepLengths,
    /// `target_spin` where it does not apply.
    #[error("target_spin applies to pca and hierarchical runs with rotation; give rotation = true with mode pca or hierarchical, or leave it out")]
    TargetSpinWithoutRotation,
    /// Gas parameters without Brownian trajectories.
    #[error("the gas (gas_density_g_cm3, temperature_k) sets brownian step lengths only; give trajectory = \"brownian\" or leave the gas out")]
    GasNotBrownian,
    /// Gas parameters the drag law cannot use.
    #[error("gas: {reason}")]
    BadGas {
        /// The drag model's complaint, naming the field.
        reason: String,
    },
    /// A mean free path without Brownian trajectories.
    #[error("mean_free_path applies to brownian trajectories only; give trajectory = \"brownian\" or leave it out")]
    NotBrownian,
    /// A walk kind without Brownian trajectories.
    #[error("walk applies to brownian trajectories only; give trajectory = \"brownian\" or leave it out")]
    WalkNotBrownian,
    /// A step length that is not a positive finite number.
    #[error("mean_free_path = {value}: give a finite length > 0 in r0")]
    BadMeanFreePath {
        /// The value given.
        value: f64,
    },
    /// A setting that BAM1, BAM2 and tunable runs do not take.
    #[error("{field} does not apply to mode {mode}, which places monomers without spin or Brownian walks onto a fixed target; leave {field} out or use mode = \"pca\"")]
    NotForMode {
        /// The field at fault.
        field: &'static str,
        /// The mode (`bam1`, `bam2` or `tunable`).
        mode: &'static str,
    },
    // --- tunable aggregation (growth::tunable) ---
    /// Tunable aggregation without its law.
    #[error("tunable aggregation needs {missing}: give df = D_f (1 < D_f <= 3) and kf = k_f (> 0) of N = kf (R_g / r0)^df")]
    NoFractalLaw {
        /// The field missing.
        missing: &'static str,
    },
    /// A law that is not one.
    #[error("{field} = {value}: give df with 1 < df <= 3 and kf > 0, both finite")]
    BadFractalLaw {
        /// The field at fault.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A geometric standard deviation of the radii out of range.
    #[error("radius_sd = {value}: give the geometric standard deviation of the monomer radii, finite, from 1 (equal monomers) to 3")]
    BadRadiusSd {
        /// Its value.
        value: f64,
    },
    /// `df`, `kf` or `radius_sd` outside tunable aggregation.
    #[error("{field} applies to mode = \"tunable\" only; use that mode or leave {field} out")]
    NotTunable {
        /// The field at fault.
        field: &'static str,
    },
    /// The law cannot be continued from the aggregate grown so far.
    #[error("tunable aggregation with df = {df}, kf = {kf} cannot go past {placed} monomers: {reason}; try another df, kf or radius_sd")]
    TunableInfeasible {
        /// Monomers placed.
        placed: u64,
        /// The fractal dimension.
        df: f64,
        /// The prefactor.
        kf: f64,
        /// Why.
        reason: String,
    },
    /// A join or subcluster of a cluster-cluster tunable run that cannot follow the law.
    #[error("tunable cluster-cluster aggregation with df = {df}, kf = {kf} stops {stage}: {reason}; try another df, kf or subcluster_size, or tunable_method = \"pc\"")]
    TunableJoinInfeasible {
        /// How far the run got (the subcluster or the join, with the monomers joined so far).
        stage: String,
        /// The fractal dimension.
        df: f64,
        /// The prefactor.
        kf: f64,
        /// Why.
        reason: String,
    },
    /// A subcluster size without the cluster-cluster method.
    #[error("subcluster_size applies to tunable_method = \"cc\" only; give that method or leave subcluster_size out")]
    SubclusterWithoutCc,
    /// A subcluster too small to be built.
    #[error(
        "subcluster_size = {value}: give 2 or more monomers per subcluster (FracVAL uses 5 to 50)"
    )]
    BadSubclusterSize {
        /// Its value.
        value: u64,
    },
    // --- run files (growth::run_file) ---
    /// No growth mode.
    #[error(
        "no growth mode: give mode = \"pca\", \"cca\", \"hierarchical\", \"bam1\" or \"bam2\""
    )]
    NoMode,
    /// A name that is not one of its field's choices.
    #[error("{field} = {value:?} is unknown; use {choices}")]
    UnknownName {
        /// The field at fault.
        field: &'static str,
        /// The name given.
        value: String,
        /// The names it may take.
        choices: String,
    },
    /// Half of the gas.
    #[error("{given} needs {missing}: the drag law's gas takes both, or leave both out")]
    GasIncomplete {
        /// The field given.
        given: &'static str,
        /// The field missing.
        missing: &'static str,
    },
    /// A monomer radius without a gas.
    #[error(
        "r0_um applies to a gas only; give gas_density_g_cm3 and temperature_k or leave it out"
    )]
    MonomerRadiusWithoutGas,
    // --- runs in progress (growth::run) ---
    /// `finish` before the last event.
    #[error(
        "the run is at event {next_event} of {total}: advance it to the end before finishing it"
    )]
    Unfinished {
        /// The next event to run.
        next_event: u64,
        /// Events of the whole run.
        total: u64,
    },
    /// A checkpoint that does not describe a state of its run.
    #[error("damaged checkpoint ({reason})")]
    BadCheckpoint {
        /// What is wrong with it.
        reason: String,
    },
}

impl GrowthError {
    /// The run-file field the error is about, if one is (so that a front end can name its own
    /// spelling of it, such as a command-line flag).
    pub fn field(&self) -> Option<&'static str> {
        match self {
            GrowthError::NoMonomers | GrowthError::TooLarge { .. } => Some("n"),
            GrowthError::NoSize { .. } | GrowthError::TwoSizes => Some("n"),
            GrowthError::NotPowerOfTwo { field, .. }
            | GrowthError::Zero { field }
            | GrowthError::NotHierarchical { field }
            | GrowthError::NotForMode { field, .. }
            | GrowthError::BadFractalLaw { field, .. }
            | GrowthError::NotTunable { field } => Some(field),
            GrowthError::NoFractalLaw { missing } => Some(missing),
            GrowthError::BadRadiusSd { .. } => Some("radius_sd"),
            GrowthError::TunableInfeasible { .. } => Some("df"),
            GrowthError::TunableJoinInfeasible { .. } => Some("df"),
            GrowthError::SubclusterWithoutCc | GrowthError::BadSubclusterSize { .. } => {
                Some("subcluster_size")
            }
            GrowthError::NoProjectileKind => Some("projectile"),
            GrowthError::NoMeanFreePath
            | GrowthError::NotBrownian
            | GrowthError::BadMeanFreePath { .. } => Some("mean_free_path"),
            GrowthError::TwoStepLengths | GrowthError::GasNotBrownian => Some("gas_density_g_cm3"),
            GrowthError::BadGas { .. } => Some("gas_density_g_cm3"),
            GrowthError::TargetSpinWithoutRotation => Some("target_spin"),
            GrowthError::WalkNotBrownian => Some("walk"),
            GrowthError::NoMode => Some("mode"),
            GrowthError::UnknownName { field, .. } => Some(field),
            GrowthError::GasIncomplete { missing, .. } => Some(missing),
            GrowthError::MonomerRadiusWithoutGas => Some("r0_um"),
            GrowthError::Unfinished { .. } | GrowthError::BadCheckpoint { .. } => None,
        }
    }
}
