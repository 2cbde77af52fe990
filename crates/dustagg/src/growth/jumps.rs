//! First-passage jumps of Brownian walks (walk-on-spheres; Muller 1956, Ann. Math. Stat. 27,
//! 569; for off-lattice DLA Tolman & Meakin 1989, Phys. Rev. A 40, 428). A walker whose
//! centre is farther than `rho` (plus contact and margin) from every target monomer cannot
//! touch anything until it leaves the ball of radius `rho` about it, and Brownian motion
//! started at a ball's centre leaves it at a uniformly random point of its sphere. So the
//! steps inside that ball are replaced by one jump to such a point: the hitting distribution
//! on the target is a harmonic function of the start, and the mean over any sphere inside the
//! free region keeps it (the mean-value property), whatever `rho`.
//!
//! The walk of the model is not Brownian motion but straight steps of fixed length `L`. It
//! leaves a free ball about its start in a uniformly random direction too (by symmetry), at
//! a radius between `rho` and `rho + L`, and its hitting distribution differs from the
//! Brownian one only within a few steps of the target. So jumps are made only where they
//! change nothing that matters:
//!
//! - the ball must be free with a margin of one step: the walker's centre is at least
//!   `rho + L` from every point where the projectile could touch, so the exact walk it
//!   replaces (whose last step ends within `rho + L`) could not have touched either;
//! - `rho >= MIN_JUMP_STEPS L` (4 steps): closer to the target, every step is walked and
//!   cast as before, so contacts are exact (2 r0 within 1e-9, no overlaps) and the final
//!   approach is the step walk's. For `L` larger than the target no jump is ever made, and
//!   the walk is the step walk draw for draw (the ballistic limit is unchanged).
//!
//! The free distance is `max(DistanceBound, distance to the target's bounding sphere)` minus
//! the projectile's radius and the contact distance 2 ([`crate::distance_bound`]). A cluster
//! walking onto another cluster (DLCA) asks the bound at the balls of its cover instead of at
//! its centre ([`super::cover`]): the free distance is then the smallest of its members'
//! bounds minus 2, which stays large while two fluffy clusters interpenetrate. A
//! spinning target ([`spinning_free_radius`]) turns during a jump, so only its bounding
//! sphere, which every orientation keeps, is used.
//!
//! # Time and rotation
//!
//! A step of a spinning walk lasts `dt = L / v`, with `v` the Maxwell speed of the reduced
//! mass `mu` drawn for each step (`growth::brownian`), so the walk's diffusion coefficient is
//! `D = L^2 / (6 <dt>)` and a jump stands for a mean exit time `rho^2 / (6 D) = (rho / L)^2`
//! steps. Over each step a body turns by the rotation vector `omega dt`, `omega` normal with
//! covariance `I^-1` (kT = 1); the steps are independent, so over `n = (rho / L)^2` steps the
//! summed rotation vector has covariance `n <dt^2> I^-1 = rho^2 mu I^-1` (`<1/v^2> = mu` for
//! the Maxwell speed). [`jump_rotation`] draws one rotation with that vector; once its
//! variance `rho^2 mu tr(I^-1)` exceeds `UNIFORM_AFTER` (60 rad^2, where the orientation's
//! memory has decayed by `exp(-20)`) it draws a uniformly random rotation instead. Drawing the
//! sum as one rotation neglects the non-commutation of the many small turns, a second-order
//! effect for small turns and none once the orientation is uniform.

use super::cover::ProjectileCover;
use super::footprint::Footprint;
use crate::distance_bound::{BoundCache, DistanceBound, Pending, Probe};
use crate::math::{
    random_rotation, random_unit_vector_by_rejection, Point, Real, Rotation, CONTACT_DISTANCE,
};
use crate::motion::{thermal_angular_velocity, ThermalBody};
use crate::rng::EventRng;

/// Smallest jump, in steps `L`.
pub const MIN_JUMP_STEPS: Real = 4.0;

/// Variance (rad^2) of the summed rotation vector past which a jump's rotation is uniform.
const UNIFORM_AFTER: Real = 60.0;

/// Net displacement (r0) after which the free distance is asked again when the last answer
/// allowed no jump: the bound changes on the scale of its finest cells.
const REQUERY: Real = 0.5 * crate::distance_bound::FINEST_CELL;

/// Where the free distance was last asked and what it was, to skip asking again after small
/// moves, and to skip the casts of steps that cannot reach the target (the distance to the
/// target is 1-Lipschitz, so `free - |p - at|` bounds it at `p`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct LastQuery {
    at: Point,
    free: Real,
    /// The bound's blocks read last (the target does not change during a walk).
    cache: BoundCache,
}

impl LastQuery {
    pub(crate) fn none() -> Self {
        Self {
            at: Point::splat(Real::INFINITY),
            free: 0.0,
            cache: BoundCache::default(),
        }
    }

    /// Forgets where the bound was asked (keeping the cache).
    fn forget(&mut self) {
        self.at = Point::splat(Real::INFINITY);
        self.free = 0.0;
    }

    /// The free distance at `p`: every projectile member lies at least this minus the
    /// projectile's radius from every target monomer (for a walker without a cover, a lower
    /// bound on the distance from `p` itself).
    #[inline]
    pub(crate) fn free_at(&self, p: Point) -> Real {
        self.free - (p - self.at).length()
    }
}

/// The free region of a walk: the target's distance bound (`None`: bounding sphere only) and
/// sphere, the projectile's contact reach (its radius plus 2), the step length, and a cover
/// of the projectile's members (`None`: its bounding sphere only; used with `bound`).
pub(crate) struct FreeSpace<'a> {
    pub bound: Option<&'a DistanceBound>,
    pub cover: Option<&'a ProjectileCover>,
    pub center: Point,
    pub radius: Real,
    pub contact: Real,
    pub step: Real,
}

impl FreeSpace<'_> {
    /// The free distance at `p` (see [`LastQuery::free_at`]), and the reading of the bound it
    /// took (`None` where the bounding sphere or the cover decides).
    pub(crate) fn free_distance(&self, p: Point, cache: &mut BoundCache) -> (Real, Option<Probe>) {
        self.free_distance_over(p, cache, None)
    }

    /// [`FreeSpace::free_distance`] with the target's `pending` monomers read as inserted
    /// into its bound ([`DistanceBound::probe_with`]; walks without a cover only).
    pub(crate) fn free_distance_with(
        &self,
        p: Point,
        cache: &mut BoundCache,
        pending: &Pending,
    ) -> (Real, Option<Probe>) {
        debug_assert!(self.cover.is_none());
        self.free_distance_over(p, cache, Some(pending))
    }

    #[inline(always)]
    fn free_distance_over(
        &self,
        p: Point,
        cache: &mut BoundCache,
        pending: Option<&Pending>,
    ) -> (Real, Option<Probe>) {
        let sphere = (p - self.center).length() - self.radius;
        let threshold = self.contact + (MIN_JUMP_STEPS + 1.0) * self.step;
        // Asking the bound only helps when the sphere alone does not allow a jump.
        if sphere >= threshold {
            (sphere, None)
        } else {
            match (self.bound, self.cover) {
                // The members' gap `g` to the target frees the walker's centre by `g` plus
                // the projectile's radius, in the terms of the bounding sphere.
                (Some(bound), Some(cover)) => {
                    let radius = self.contact - CONTACT_DISTANCE;
                    let free = cover
                        .gap_at_least(bound, p, threshold - radius, cache)
                        .map_or(sphere, |gap| sphere.max(gap + radius));
                    (free, None)
                }
                (Some(bound), None) => {
                    let probe = match pending {
                        Some(pending) => bound.probe_with(p, cache, pending),
                        None => bound.probe(p, cache),
                    };
                    (sphere.max(probe.value), Some(probe))
                }
                (None, _) => (sphere, None),
            }
        }
    }

    /// The radius of a jump from free distance `free` (`None`: walk steps).
    pub(crate) fn radius_from(&self, free: Real) -> Option<Real> {
        let rho = free - self.contact - self.step;
        (rho >= MIN_JUMP_STEPS * self.step).then_some(rho)
    }

    /// The radius of the jump the walker at `p` may make (`None`: walk steps).
    pub(crate) fn jump_radius(&self, p: Point) -> Option<Real> {
        self.radius_from(self.free_distance(p, &mut BoundCache::default()).0)
    }

    /// Jumps the walker at `walker` while it is free, at most until it passes `outer` from
    /// the centre (where the walk returns it). Asks the bound again only after the walker
    /// moved `REQUERY` from where it last allowed no jump. Returns the jumps made; the bound's
    /// readings go to `footprint`.
    pub(crate) fn jump(
        &self,
        rng: &mut EventRng,
        walker: &mut Point,
        outer: Real,
        last: &mut LastQuery,
        footprint: &mut impl Footprint,
    ) -> u64 {
        let mut jumps = 0;
        if (*walker - last.at).length_squared() < REQUERY * REQUERY {
            return 0;
        }
        loop {
            let (free, probe) = self.free_distance(*walker, &mut last.cache);
            (last.at, last.free) = (*walker, free);
            let rho = self.radius_from(free);
            if let Some(probe) = probe {
                footprint.query(*walker, probe, free, rho.is_some());
            }
            let Some(rho) = rho else {
                return jumps;
            };
            *walker += random_unit_vector_by_rejection(rng) * rho;
            jumps += 1;
            if (*walker - self.center).length_squared() > outer * outer {
                last.forget();
                return jumps;
            }
        }
    }
}

/// The free radius of a spinning walk: the target's bounding sphere only (it turns during a
/// jump), minus the projectile's reach and one step; `None` below `MIN_JUMP_STEPS` steps.
pub(crate) fn spinning_free_radius(
    center: Point,
    radius: Real,
    contact: Real,
    step: Real,
    p: Point,
) -> Option<Real> {
    FreeSpace {
        bound: None,
        cover: None,
        center,
        radius,
        contact,
        step,
    }
    .jump_radius(p)
}

/// The rotation of `body` over a jump of radius `rho`, with reduced mass `reduced`
/// (module docs): normal rotation vector of covariance `rho^2 mu I^-1`, uniform past
/// `UNIFORM_AFTER`.
pub(crate) fn jump_rotation(
    rng: &mut EventRng,
    body: &ThermalBody,
    reduced: Real,
    rho: Real,
) -> Rotation {
    let inverse = body.inertia.inverse();
    let variance = rho * rho * reduced * (inverse.x_axis.x + inverse.y_axis.y + inverse.z_axis.z);
    if !variance.is_finite() || variance >= UNIFORM_AFTER {
        return random_rotation(rng);
    }
    let turn = thermal_angular_velocity(rng, body.inertia) * (rho * reduced.sqrt());
    let angle = turn.length();
    if angle > 0.0 {
        Rotation::from_axis_angle(turn / angle, angle)
    } else {
        Rotation::IDENTITY
    }
}
