//! The target's centres about a member near contact, read from the grid once for the many
//! conservative-advancement steps of one approach.

use super::SWEEP_SLACK;
use crate::grid::SpatialGrid;
use crate::math::{Point, Real, CONTACT_DISTANCE};

/// The target's centres within `2 + SWEEP_SLACK + MARGIN` of `origin`, kept while members near
/// contact are measured again and again: for any point within `MARGIN` of `origin` they hold
/// every centre within `2 + SWEEP_SLACK` of it, so the gap found from them is the grid's own
/// (the same distances, the same nearest).
pub(super) struct NearCentres {
    pub(super) origin: Point,
    /// Largest distance from `origin` at which a query is answered; below zero when empty.
    pub(super) covers: Real,
    centres: Vec<Point>,
}

impl NearCentres {
    /// Extra reach over `2 + SWEEP_SLACK`: how far a member may move before a refill.
    pub(super) const MARGIN: Real = 1.0;

    /// Holds no centres and answers nowhere.
    pub(super) fn empty() -> Self {
        Self {
            origin: Point::ZERO,
            covers: -1.0,
            centres: Vec::new(),
        }
    }

    /// Distance from `y` to the nearest centre within `2 + SWEEP_SLACK`, if any; `None` when
    /// `y` is not covered.
    pub(super) fn nearest(&self, y: Point) -> Option<Option<Real>> {
        if (y - self.origin).length() > self.covers {
            return None;
        }
        let reach2 = NEAR_REACH * NEAR_REACH;
        let nearest2 = self
            .centres
            .iter()
            .map(|&p| (p - y).length_squared())
            .filter(|&d2| d2 <= reach2)
            .fold(None, |best: Option<Real>, d2| {
                Some(best.map_or(d2, |b| b.min(d2)))
            });
        Some(nearest2.map(Real::sqrt))
    }

    /// Collects the centres about `y` and answers for it.
    pub(super) fn refill(&mut self, grid: &SpatialGrid, y: Point) -> Option<Real> {
        let reach = NEAR_REACH + Self::MARGIN;
        self.centres.clear();
        grid.for_each_within(y, reach, |_, p| self.centres.push(p));
        self.origin = y;
        // A relative margin far above the rounding of the distances compared.
        self.covers = Self::MARGIN * (1.0 - 1e-9);
        self.nearest(y).flatten()
    }
}

/// Centre distance within which a member's sweep would stop at its start, so that it is measured
/// by its gap instead (`2 + SWEEP_SLACK`).
pub(super) const NEAR_REACH: Real = CONTACT_DISTANCE + SWEEP_SLACK;
