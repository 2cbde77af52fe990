//! dustagg: growth of dust aggregates by hit-and-stick collisions, and their structure.
//!
//! The model is that of Dominik, Paszun & Borel, "The structure of dust aggregates in
//! hierarchical coagulation" (built on Paszun & Dominik 2006, Icarus 182, 274). Inside the
//! library every length is in units of the monomer radius `r0`, so two touching monomers are
//! exactly 2 apart; physical (cgs) units appear only in the disk model and at the edges.

#![warn(missing_docs)]

pub mod aggregate;
pub mod analysis;
pub mod contact;
pub mod disk;
pub mod grid;
pub mod growth;
pub mod io;
pub mod mass;
pub mod math;
pub mod motion;
pub mod query;
pub mod rng;

pub use aggregate::Aggregate;
pub use analysis::{structure_report, ReportOptions, StructureReport};
pub use growth::{
    grow, grow_with, Advanced, Checkpoint, Grown, Growth, GrowthError, GrowthMode, GrowthParams,
    GrowthStats, NoProgress, Progress, ProjectileKind, Stop, StopFlag, TrajectoryKind,
};
pub use io::{read_aggregate, write_npz, AggregateFile, FileError, Metadata, Overwrite};
