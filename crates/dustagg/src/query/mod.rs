//! Geometric queries between unit spheres: the contact searches of hit-and-stick growth.
//!
//! Every query that can miss returns `Option<CastHit>`. Each grid- or projection-accelerated
//! query has a brute-force twin (`*_brute_force`) that tests every pair; property tests check
//! that the two agree exactly.

mod aggregate_cast;
mod cast_lookahead;
mod projected_cast;
mod ray_sphere;
mod rotating_cast;
mod sphere_cast;

pub use aggregate_cast::{aggregate_cast, aggregate_cast_brute_force};
pub(crate) use cast_lookahead::prefetch_cast;
pub use projected_cast::{projected_cast, projected_cast_placed, PlacedBody};
pub use ray_sphere::{time_of_approach, time_of_impact};
pub use rotating_cast::{
    rotating_cast, rotating_cast_brute_force, rotating_cast_until, RotatingBody, RotatingHit,
    SPIN_CONTACT_TOLERANCE,
};
pub use sphere_cast::{sphere_cast, sphere_cast_brute_force};

use crate::math::Real;

/// The first contact of a moving body with a fixed one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CastHit {
    /// Distance travelled along the (unit) direction until the first contact, in `r0`.
    pub time_of_impact: Real,
    /// Index of the touched monomer of the fixed body.
    pub target: u32,
    /// Index of the touching monomer of the moving body (0 for a single sphere).
    pub projectile: u32,
}

impl CastHit {
    /// Whether `self` comes before `other`: earlier contact, then lower projectile index,
    /// then lower target index (a total order, so results never depend on search order).
    pub fn precedes(&self, other: &CastHit) -> bool {
        (self.time_of_impact, self.projectile, self.target)
            < (other.time_of_impact, other.projectile, other.target)
    }
}

/// The earliest hit seen so far, bounded by a largest allowed distance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BestHit {
    bound: Real,
    hit: Option<CastHit>,
}

impl BestHit {
    pub(crate) fn new(max_distance: Real) -> Self {
        Self {
            bound: max_distance,
            hit: None,
        }
    }

    /// Distance beyond which no contact can improve the result.
    #[inline]
    pub(crate) fn bound(&self) -> Real {
        self.bound
    }

    #[inline]
    pub(crate) fn offer(&mut self, candidate: CastHit) {
        if candidate.time_of_impact > self.bound {
            return;
        }
        if self.hit.is_none_or(|best| candidate.precedes(&best)) {
            self.bound = candidate.time_of_impact;
            self.hit = Some(candidate);
        }
    }

    pub(crate) fn hit(&self) -> Option<CastHit> {
        self.hit
    }
}
