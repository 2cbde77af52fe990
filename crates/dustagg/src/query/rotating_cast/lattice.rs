//! The projectile's placements at the points of the sweep lattice, computed once for all the
//! members that sweep to them.

use super::{Placement, WINDOW_INTERVALS};
use crate::math::Real;
use crate::motion::RigidMotion;

/// Placements at the sweep lattice's points `t0 + k interval` within the current window,
/// where the members sweeping freely all end their chords, computed once each; any other time
/// is computed directly (conservative-advancement times rarely repeat). Each value is
/// `motion.transform(t)` for the same `t`, so the search's result does not depend on it.
pub(super) struct LatticePlacements<'a> {
    pub(super) motion: &'a RigidMotion,
    /// Lattice index of `slots[0]`.
    first: Real,
    slots: Vec<Option<Placement>>,
    /// The placement at the end of the search, where the last sweep of each member ends.
    at_end: Option<Placement>,
}

impl<'a> LatticePlacements<'a> {
    pub(super) fn new(motion: &'a RigidMotion) -> Self {
        Self {
            motion,
            first: 0.0,
            slots: Vec::new(),
            at_end: None,
        }
    }

    /// Forgets the old window's slots and makes room for the points of the lattice `t0 + k
    /// interval` in the window `start ..= end` and the one after it.
    pub(super) fn cover(&mut self, (t0, interval): (Real, Real), start: Real, end: Real) {
        self.slots.clear();
        if !interval.is_finite() {
            return;
        }
        self.first = ((start - t0) / interval).floor();
        let last = ((end - t0) / interval).ceil() + 2.0;
        let count = (last - self.first).clamp(0.0, 4.0 * WINDOW_INTERVALS) as usize;
        self.slots.resize(count, None);
    }

    /// The placement at lattice point `k`, time `t`.
    pub(super) fn lattice_point(&mut self, k: Real, t: Real) -> Placement {
        let motion = self.motion;
        let slot = k - self.first;
        if slot >= 0.0 && slot < self.slots.len() as Real {
            *self.slots[slot as usize].get_or_insert_with(|| motion.transform(t))
        } else {
            motion.transform(t)
        }
    }

    /// The placement at the search's end `t_out`.
    pub(super) fn search_end(&mut self, t_out: Real) -> Placement {
        let motion = self.motion;
        *self.at_end.get_or_insert_with(|| motion.transform(t_out))
    }
}
