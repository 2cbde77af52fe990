//! Hit-and-stick growth (paper `ch2-methods`): particle-cluster (PCA), cluster-cluster (CCA)
//! and hierarchical aggregation, with ballistic or Brownian trajectories, with or without
//! rotation (`ch2-rot`).
//!
//! A collision draws a uniformly random direction and an impact parameter uniform over a disk
//! that covers both bodies (radius `R_t + R_p + 2`, with `R` the largest centre distance from
//! each body's reference centre); the first contact sticks. A trajectory that misses is
//! discarded and a new one drawn from the same event stream, which changes cost, never the
//! statistics. Trajectories may instead be Brownian walks ([`brownian`]).
//!
//! The modules are layered, each using only those above it in this list:
//!
//! | module | what |
//! |---|---|
//! | `error` | [`GrowthError`]: why a run cannot start or go on, naming the field |
//! | `params` | [`GrowthParams`], their validation, [`GrowthMode`], [`Stop`] |
//! | `steps` | Brownian step lengths: fixed, or from the gas ([`GasDrag`]) |
//! | `progress`, `trials` | [`Progress`], stopping, [`GrowthStats`]; first-success search |
//! | `body`, `target`, `migration` | [`Projectile`] and [`ProjectileSource`]; the growing target; BAM1/BAM2 migration |
//! | `speculation` | what a Brownian walk read of its target, and whether monomers added since change it |
//! | `cover` | bounding balls over a cluster projectile's members, for cluster-cluster walks |
//! | `jumps` | first-passage jumps of Brownian walks across free space (walk-on-spheres) |
//! | [`brownian`] | Brownian walks onto a fixed or a spinning target |
//! | `arrival` | one arrival of sequential growth: straight or spinning, with migration |
//! | `radii` | lognormal monomer radii of polydisperse tunable runs |
//! | `cca`, `sequential`, `tunable`, `tunable_cc` | the engines: CCA levels; one projectile per event; tunable PCA (equal or lognormal monomers); tunable cluster-cluster joins of tunable subclusters |
//! | `hierarchical` | projectiles built by the engines, fresh or pooled; the run's engine |
//! | `run` | [`Growth`], [`Checkpoint`], [`Grown`], [`grow`] |
//! | [`run_file`] | [`RunFile`]: a run written down in TOML, read into [`GrowthParams`] |

mod arrival;
mod batch_check;
mod body;
pub mod brownian;
mod cca;
mod cover;
mod error;
mod footprint;
mod hierarchical;
mod jumps;
mod migration;
mod params;
mod progress;
mod radii;
mod run;
pub mod run_file;
mod sequential;
mod speculation;
mod steps;
mod target;
mod trials;
mod tunable;
mod tunable_cc;

pub use body::{Monomers, Projectile, ProjectileSource};
pub use error::GrowthError;
pub use hierarchical::{
    regenerate_projectiles, FreshProjectiles, ProjectilePool, RegeneratedProjectiles,
};
pub use params::{
    default_subcluster_size, GrowthMode, GrowthParams, ProjectileKind, Stop, TrajectoryKind,
    TunableMethod, WalkKind, MAX_MONOMERS, MAX_RADIUS_SD,
};
pub use progress::{Advanced, GrowthStats, NoProgress, Progress, StopFlag};
pub use run::{grow, grow_with, Checkpoint, Grown, Growth};
pub use run_file::{RunFile, RunFileError};
pub use steps::{drag_body, BrownianSteps, BrownianWalk, DragBody, GasDrag};
pub use target::TargetBookkeeping;
pub use tunable::ANGLE_TRIES;
