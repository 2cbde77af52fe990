//! Provenance stored with every aggregate: format, version, mode, parameters, seed, timing.
//! Typed, so that a file says exactly what run made it; io owns its reading and writing.

use crate::growth::{Grown, GrowthMode, GrowthParams, GrowthStats};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Name of the native aggregate format, stored in every file.
pub const FORMAT_NAME: &str = "dustagg-aggregate";
/// Version of the native aggregate format.
pub const FORMAT_VERSION: u32 = 1;
/// The `mode` of an aggregate that dustagg did not grow (read from a sphere list).
pub const IMPORTED_MODE: &str = "imported";

/// Metadata of an aggregate file (the `meta.json` member of the `.npz`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metadata {
    /// Always [`FORMAT_NAME`].
    pub format: String,
    /// Format version, [`FORMAT_VERSION`] when written by this library.
    pub format_version: u32,
    /// Version of dustagg that wrote the file.
    pub dustagg_version: String,
    /// Growth mode; `None` (stored as [`IMPORTED_MODE`]) for foreign data.
    #[serde(serialize_with = "write_mode", deserialize_with = "read_mode")]
    pub mode: Option<GrowthMode>,
    /// Number of monomers.
    pub n: u64,
    /// Seed of the run, if grown.
    pub seed: Option<u64>,
    /// Every parameter of the run, as given in the run file (`None` for foreign data).
    pub parameters: Option<GrowthParams>,
    /// Wall-clock seconds the growth took (since the resume, for a resumed run).
    pub wall_time_s: Option<f64>,
    /// Run statistics (collisions, trajectories).
    #[serde(default)]
    pub stats: Option<GrowthStats>,
    /// The event a resumed run continued from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resumed_from_event: Option<u64>,
    /// What `event[i]` means for this mode.
    #[serde(default)]
    pub event_meaning: String,
    /// Unix time of writing, in seconds.
    #[serde(default)]
    pub created_unix_s: Option<u64>,
}

fn write_mode<S: Serializer>(mode: &Option<GrowthMode>, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(mode.map_or(IMPORTED_MODE, GrowthMode::name))
}

fn read_mode<'de, D: Deserializer<'de>>(d: D) -> Result<Option<GrowthMode>, D::Error> {
    let name = String::deserialize(d)?;
    match GrowthMode::from_name(&name) {
        Some(mode) => Ok(Some(mode)),
        None if name == IMPORTED_MODE => Ok(None),
        None => Err(serde::de::Error::custom(format!(
            "mode {name:?} is unknown (pca, cca, hierarchical, bam1, bam2, tunable or {IMPORTED_MODE})"
        ))),
    }
}

impl Metadata {
    /// Metadata of `n` monomers that dustagg did not grow.
    pub fn imported(n: u64) -> Self {
        Self {
            format: FORMAT_NAME.to_string(),
            format_version: FORMAT_VERSION,
            dustagg_version: env!("CARGO_PKG_VERSION").to_string(),
            mode: None,
            n,
            seed: None,
            parameters: None,
            wall_time_s: None,
            stats: None,
            resumed_from_event: None,
            event_meaning: String::new(),
            created_unix_s: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .ok()
                .map(|d| d.as_secs()),
        }
    }

    /// Metadata of an aggregate of `n` monomers grown by the run `params`.
    pub fn for_run(params: &GrowthParams, n: u64, stats: &GrowthStats, wall_time_s: f64) -> Self {
        Self {
            mode: Some(params.mode),
            seed: Some(params.seed),
            parameters: Some(*params),
            wall_time_s: Some(wall_time_s),
            stats: Some(*stats),
            event_meaning: params.event_meaning().to_string(),
            ..Self::imported(n)
        }
    }

    /// The name of the mode as stored (`pca`, `cca`, `hierarchical`, `bam1`, `bam2`, `imported`).
    pub fn mode_name(&self) -> &'static str {
        self.mode.map_or(IMPORTED_MODE, GrowthMode::name)
    }

    /// Whether the file holds exactly the run `params` (same parameters and seed).
    pub fn holds_run(&self, params: &GrowthParams) -> bool {
        self.parameters.as_ref() == Some(params)
    }
}

impl From<Grown> for super::AggregateFile {
    /// The file of a finished run: its aggregate and [`Metadata::for_run`].
    fn from(grown: Grown) -> Self {
        let n = grown.aggregate.len() as u64;
        let mut metadata = Metadata::for_run(&grown.params, n, &grown.stats, grown.wall_time_s);
        metadata.resumed_from_event = grown.resumed_from_event;
        Self {
            aggregate: grown.aggregate,
            metadata,
        }
    }
}
