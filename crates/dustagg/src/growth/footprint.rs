//! What a Brownian walk tells of its reading of the target: the [`Footprint`] that a walk
//! onto a fixed target reports each distance-bound reading and each cast step to. Serial walks
//! report to `()`, which ignores them; the speculative walks of the parallel Brownian batches
//! record a `speculation::Trace`, checked against the monomers committed since.

use crate::distance_bound::Probe;
use crate::math::{Point, Real, Vector};

/// Receives the readings of the target made by a walk. `()` ignores them (serial walks).
pub(crate) trait Footprint {
    /// The distance bound was read at `at`, giving the free distance `free` and a jump or
    /// not (`jumped`).
    fn query(&mut self, at: Point, probe: Probe, free: Real, jumped: bool);
    /// The walker cast a step from `from` along the unit vector `direction` over `length`.
    fn cast(&mut self, from: Point, direction: Vector, length: Real);
}

impl Footprint for () {
    #[inline(always)]
    fn query(&mut self, _: Point, _: Probe, _: Real, _: bool) {}
    #[inline(always)]
    fn cast(&mut self, _: Point, _: Vector, _: Real) {}
}
