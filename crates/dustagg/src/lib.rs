//! dustagg: growth of dust aggregates by hit-and-stick collisions, and their structure.
//!
//! The model is that of Dominik, Paszun & Borel, "The structure of dust aggregates in
//! hierarchical coagulation" (built on Paszun & Dominik 2006, Icarus 182, 274). Inside the
//! library every length is in units of the monomer radius `r0`, so two touching monomers are
//! exactly 2 apart; physical (cgs) units appear only in the disk model and at the edges.
//!
//! A run is described by [`GrowthParams`] (the fields of a run file) and grown by [`grow`], or
//! stepped as a [`Growth`] that can be snapshotted into a [`Checkpoint`] and resumed bit for
//! bit. [`analysis`] measures the structure of the [`Aggregate`], and [`io`] reads and writes
//! aggregates and checkpoints.
//!
//! ```
//! use dustagg::{grow, GrowthMode, GrowthParams};
//!
//! let grown = grow(&GrowthParams::new(GrowthMode::Pca, 200, 1)).unwrap();
//! assert_eq!(grown.aggregate.len(), 200);
//! let phi = grown.aggregate.filling_factor_outer();
//! assert!(phi > 0.0 && phi < 1.0);
//! ```

#![warn(missing_docs)]

pub mod aggregate;
pub mod allocator;
pub mod analysis;
pub mod contact;
pub mod disk;
pub mod distance_bound;
pub mod file_report;
pub mod grid;
pub mod growth;
pub mod import_check;
pub mod io;
pub mod mass;
pub mod math;
pub mod motion;
pub mod query;
pub mod rng;
pub mod run_cache;
pub mod sphere_grid;
pub mod sweep;
pub mod voxel;

pub use aggregate::Aggregate;
pub use analysis::{structure_report, ReportOptions, StructureReport};
pub use growth::{
    grow, grow_with, Advanced, Checkpoint, Grown, Growth, GrowthError, GrowthMode, GrowthParams,
    GrowthStats, NoProgress, Progress, ProjectileKind, Stop, StopFlag, TrajectoryKind,
};
pub use io::{read_aggregate, write_npz, AggregateFile, FileError, Metadata, Overwrite};
