//! The projectile's placements at the points of the sweep lattice, computed once for all the
//! members that sweep to them.

use super::{Placement, WINDOW_INTERVALS};
use crate::math::Real;
use crate::motion::RigidMotion;

/// Placements at the points `t0 + k interval` of each sweep lattice within the current
/// window, where the members sweeping freely end their chords, computed once each; any other
/// time is computed directly (conservative-advancement times rarely repeat). Each value is
/// `motion.transform(t)` for the same `t`, so the search's result does not depend on it.
pub(super) struct LatticePlacements<'a> {
    pub(super) motion: &'a RigidMotion,
    /// Per lattice: the index `k` of its first slot, and the slots.
    lattices: Vec<(Real, Vec<Option<Placement>>)>,
    /// The placement at the end of the search, where the last sweep of each member ends.
    at_end: Option<Placement>,
}

impl<'a> LatticePlacements<'a> {
    pub(super) fn new(motion: &'a RigidMotion) -> Self {
        Self {
            motion,
            lattices: Vec::new(),
            at_end: None,
        }
    }

    /// Forgets the old window's slots and makes room for the points of the lattices `t0 + k
    /// intervals[c]` in the window `start ..= end` and the one after it.
    pub(super) fn cover(&mut self, t0: Real, intervals: &[Real], start: Real, end: Real) {
        self.lattices.resize_with(intervals.len(), Default::default);
        for (&interval, (first, slots)) in intervals.iter().zip(&mut self.lattices) {
            slots.clear();
            if !interval.is_finite() {
                continue;
            }
            *first = ((start - t0) / interval).floor();
            let last = ((end - t0) / interval).ceil() + 2.0;
            let count = (last - *first).clamp(0.0, 4.0 * WINDOW_INTERVALS) as usize;
            slots.resize(count, None);
        }
    }

    /// The placement at point `k`, time `t`, of lattice `class`.
    pub(super) fn lattice_point(&mut self, class: usize, k: Real, t: Real) -> Placement {
        let motion = self.motion;
        if let Some((first, slots)) = self.lattices.get_mut(class) {
            let slot = k - *first;
            if slot >= 0.0 && slot < slots.len() as Real {
                return *slots[slot as usize].get_or_insert_with(|| motion.transform(t));
            }
        }
        motion.transform(t)
    }

    /// The placement at the search's end `t_out`.
    pub(super) fn search_end(&mut self, t_out: Real) -> Placement {
        let motion = self.motion;
        *self.at_end.get_or_insert_with(|| motion.transform(t_out))
    }
}
