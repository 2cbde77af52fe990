//! Brownian trajectories (paper `ch2-methods`, first paragraph): the
//! projectile moves in straight steps of one stopping length `L` (the mean free path, in `r0`)
//! and then takes a new uniformly random direction. Ballistic growth is the limit `L -> inf`;
//! for `L` much smaller than the bodies the growth is diffusion-limited: DLA for monomers onto
//! a cluster, DLCA for equal clusters.
//!
//! # The walk
//!
//! The walker is the projectile's centre of mass; without rotation the projectile keeps one
//! random orientation until it is replaced (below; `arrive_spinning` turns both bodies).
//! Every step is a rigid cast of length `L` against the fixed target ([`sphere_cast`] per
//! member against the target's [`SpatialGrid`]), so the contact geometry is exactly that of
//! ballistic growth: the first contact sticks, at distance 2 within rounding, and nothing
//! ever overlaps. A step whose swept ball cannot reach the sphere `R_t + R_p + 2` around the
//! target is taken without a cast.
//! Step lengths are fixed at `L` (the paper's "after one stopping length").
//!
//! # Launch
//!
//! A walker starts on the launch sphere of radius `R_launch = R_t + R_p + 2 + 1` about the
//! target's centre, at a uniformly random point: the hitting distribution of a sphere that
//! encloses the target, for a diffusing point coming from infinity, is uniform by symmetry.
//! Its first direction is drawn inward with the cosine (Lambert) law and its first step is
//! the residual of a step in progress, uniform on `(0, L)`: that is how an isotropic flux of
//! walkers with fixed steps crosses the sphere. For `L -> inf` this launch gives straight
//! lines uniform in direction and impact parameter, the ballistic process exactly; for small
//! `L` the walker forgets its first step after a few more, and the launch is the usual one of
//! off-lattice DLA (Meakin 1983; Tolman & Meakin 1989).
//!
//! # Return from far away (no kill radius)
//!
//! A walker that reaches `R_out = 2 R_launch + 4 L` at the end of a step is not killed (that
//! would bias the growth towards the side it left from) but returned with the exact
//! first-passage statistics of a diffusing point at distance `r` from the centre outside a
//! sphere of radius `R < r` (Kakutani 1944; the "return to the launch sphere" of off-lattice
//! DLA, e.g. Sander, Sander & Ziff 1994, Computers in Physics 8, 420, and Tolman & Meakin
//! 1989, Phys. Rev. A 40, 428):
//!
//! - it ever reaches the sphere with probability `R / r` (the exterior harmonic function that
//!   is 1 on the sphere and 0 at infinity); otherwise it escapes, and is replaced by a fresh
//!   walker from infinity, which by the above starts uniformly on the sphere, in a fresh
//!   random orientation: projectiles of every orientation arrive, each orientation at the
//!   rate it hits, as in the ballistic trials (a new orientation per trial). Keeping one
//!   orientation until a hit would weight every orientation alike;
//! - given that it does, it hits the sphere at `y` with the exterior Poisson kernel, density
//!   `(r^2 - R^2) / (4 pi R |x - y|^3)` with respect to area. With `s = |x - y|` (from `r - R`
//!   to `r + R`), the area element is `2 pi R s ds / r`, so `1/s` is uniform between
//!   `1 / (r + R)` and `1 / (r - R)`, which [`return_point`] inverts in closed form.
//!
//! Both continue as a launch from that point. The return is exact for Brownian motion; for the
//! walk of steps `L` it holds up to `O(L / R_out)`, which the `4 L` in `R_out` keeps small.

use super::body::Projectile;
use super::cover::{NearMembers, ProjectileCover};
use super::footprint::Footprint;
use super::jumps::{FreeSpace, LastQuery};
use super::steps::BrownianWalk;
use crate::distance_bound::DistanceBound;
use crate::grid::SpatialGrid;
use crate::math::CONTACT_DISTANCE;
use crate::math::{
    orthonormal_basis, random_rotation, random_unit_vector, random_unit_vector_by_rejection, Point,
    Real, Rotation, Vector,
};
use crate::motion::{RigidMotion, ThermalBody, ThermalEncounter};
use crate::query::{rotating_cast_until, sphere_cast, RotatingBody, SPIN_CONTACT_TOLERANCE};
use crate::rng::EventRng;
use rand::RngExt;
use std::f64::consts::TAU;

/// Gap between the contact sphere `R_t + R_p + 2` and the launch sphere, in `r0`.
const LAUNCH_MARGIN: Real = 1.0;

/// Slack of the test that a step cannot reach the target (rounding of the distances).
const REACH_SLACK: Real = 1e-6;

/// Members from which a cluster walking onto another is walked with its cover
/// ([`collide`]).
const COVER_FROM: usize = 16;

/// The finest level of the target's bound for a walk with a cover: cells of 4 r0. At the
/// finest level (2 r0) each monomer of a fluffy target marks the cells within 10 r0 of it,
/// 184 bytes per monomer for DLCA; from 4 r0 cells, 49, and DLCA of 2^18 walked faster with
/// it (16.7 s against 22.8 s, the same steps and jumps within 2%).
const COVER_FINEST_LEVEL: usize = 1;

/// How far, in steps, a walker with a cover moves before the list of its members near the
/// target is made again (`cover::NearMembers`). DLCA of 2^18 at L = 1 grew in 5.1-5.3 s with
/// 3, 5.3-5.7 s with 2, and 7.0-7.1 s reading the bound at every step; at L = 10 the margin
/// made no difference.
const NEAR_MARGIN_STEPS: Real = 3.0;

impl BrownianWalk {
    /// Radius beyond which a walker is returned to the launch sphere.
    fn outer_radius(&self, launch: Real) -> Real {
        2.0 * launch + 4.0 * self.mean_free_path
    }
}

/// The point where a diffusing point at `position` first hits the sphere `(center, radius)`,
/// or `None` if it escapes to infinity (see the module documentation). `position` must lie
/// outside the sphere.
pub fn return_point(
    rng: &mut EventRng,
    center: Point,
    radius: Real,
    position: Point,
) -> Option<Point> {
    let offset = position - center;
    let r = offset.length();
    debug_assert!(r > radius, "the walker is outside the sphere");
    if rng.random::<Real>() * r >= radius {
        return None;
    }
    // 1/s uniform on [1/(r+R), 1/(r-R)]; then cos(theta) from s^2 = r^2 + R^2 - 2 r R cos.
    let (near, far) = (1.0 / (r - radius), 1.0 / (r + radius));
    let s = 1.0 / (far + rng.random::<Real>() * (near - far));
    let cos = ((r * r + radius * radius - s * s) / (2.0 * r * radius)).clamp(-1.0, 1.0);
    let sin = (1.0 - cos * cos).max(0.0).sqrt();
    let axis = offset / r;
    let (e1, e2) = orthonormal_basis(axis);
    let azimuth = TAU * rng.random::<Real>();
    let unit = axis * cos + (e1 * azimuth.cos() + e2 * azimuth.sin()) * sin;
    Some(center + unit * radius)
}

/// A walker launched at `at` on the launch sphere about `center`: an inward direction with the
/// cosine law about the inward normal, and the residual length of the step in progress.
fn launch_from(
    rng: &mut EventRng,
    center: Point,
    at: Point,
    walk: &BrownianWalk,
) -> (Vector, Real) {
    let inward = (center - at).normalize();
    let (e1, e2) = orthonormal_basis(inward);
    let sin_sq = rng.random::<Real>();
    let (sin, cos) = (sin_sq.sqrt(), (1.0 - sin_sq).sqrt());
    let azimuth = TAU * rng.random::<Real>();
    let direction = inward * cos + (e1 * azimuth.cos() + e2 * azimuth.sin()) * sin;
    // `1 - u` lies in (0, 1]: a residual step is never empty.
    let residual = walk.mean_free_path * (1.0 - rng.random::<Real>());
    (direction.normalize(), residual)
}

/// First contact of the rigid body `body + walker` moving by `length` along `direction` with
/// the spheres of `grid`, members at more than `reach + length` from `center` skipped (they
/// cannot touch). Same result as [`crate::query::aggregate_cast`]: earliest contact, then
/// lowest member index. A walk with a cover passes only the members on its list of those
/// near the target (`cover::NearMembers`): the others cannot touch during the step, so the
/// contact is the same.
fn cast_body(
    grid: &SpatialGrid,
    body: &[Point],
    walker: Point,
    direction: Vector,
    length: Real,
    center: Point,
    reach: Real,
) -> Option<Real> {
    let mut best: Option<Real> = None;
    let limit = reach + length + REACH_SLACK;
    for q in body {
        let origin = walker + *q;
        if (origin - center).length_squared() > limit * limit {
            continue;
        }
        let bound = best.unwrap_or(length);
        if let Some(hit) = sphere_cast(grid, origin, direction, bound) {
            if best.is_none_or(|t| hit.time_of_impact < t) {
                best = Some(hit.time_of_impact);
            }
        }
    }
    best
}

/// Where a Brownian projectile sticks, and how many straight steps and jumps it took.
pub(crate) struct BrownianArrival {
    /// The projectile's monomers where they stick.
    pub members: Vec<Point>,
    /// Straight steps taken, the final one included (counted as trajectories).
    pub steps: u64,
    /// First-passage jumps ([`super::jumps`]) that replaced steps.
    pub jumps: u64,
}

/// Walks `projectile` (random orientation) onto the fixed target held in `grid`, whose centres
/// all lie within `radius` of `center`, drawing everything from `rng`. With `walk.jumps`,
/// free stretches are crossed by first-passage jumps ([`super::jumps`]), using `bound` (the
/// target's [`DistanceBound`]; `None`: its bounding sphere only).
pub(crate) fn arrive(
    grid: &SpatialGrid,
    bound: Option<&DistanceBound>,
    center: Point,
    radius: Real,
    projectile: &Projectile,
    walk: &BrownianWalk,
    rng: &mut EventRng,
) -> BrownianArrival {
    let bound = bound.map_or(TargetBound::None, TargetBound::Center);
    arrive_traced(grid, bound, center, radius, projectile, walk, rng, &mut ())
}

/// Where the free distance of a walk comes from besides the target's bounding sphere: the
/// target's distance bound at the walker's centre, or at the members of the projectile's
/// cover (a walk of two clusters; module `cover`), or nothing.
#[derive(Clone, Copy)]
pub(crate) enum TargetBound<'a> {
    None,
    Center(&'a DistanceBound),
    Members(&'a DistanceBound),
}

/// [`arrive`], telling `footprint` every reading of the target it makes: each reading of the
/// distance bound and each cast step (the speculative walks of [`super::speculation`]). The
/// readings of a `TargetBound::Members` walk are not told (such walks are never speculative).
#[allow(clippy::too_many_arguments)]
pub(crate) fn arrive_traced(
    grid: &SpatialGrid,
    bound: TargetBound,
    center: Point,
    radius: Real,
    projectile: &Projectile,
    walk: &BrownianWalk,
    rng: &mut EventRng,
    footprint: &mut impl Footprint,
) -> BrownianArrival {
    let margin = NEAR_MARGIN_STEPS * walk.mean_free_path;
    let step_reach = CONTACT_DISTANCE + walk.mean_free_path + REACH_SLACK;
    let reach = radius + projectile.radius + CONTACT_DISTANCE;
    let mut first = Some(oriented(projectile, rng));
    let (spheres, mut walker, (mut direction, mut length)) = start(rng, center, reach, walk);
    let (mut steps, mut jumps) = (0u64, 0u64);
    // One pass per projectile from infinity: a walker that escapes is replaced by a fresh
    // projectile, with a fresh orientation (module docs).
    loop {
        // Drawn once the last pass's members are dropped (one copy of them at a time).
        let members = first.take().unwrap_or_else(|| oriented(projectile, rng));
        // A walk with a cover holds the members only in the cover.
        let (body, cover) = match bound {
            TargetBound::Members(target) if walk.jumps => {
                let cover = ProjectileCover::new(members);
                (Vec::new(), Some((cover, target)))
            }
            _ => (members, None),
        };
        let mut near = cover
            .as_ref()
            .map(|(cover, target)| NearMembers::new(cover, target, step_reach, margin));
        let free = FreeSpace {
            bound: match bound {
                TargetBound::None => None,
                TargetBound::Center(b) | TargetBound::Members(b) => Some(b),
            },
            cover: cover.as_ref().map(|(cover, _)| cover),
            center,
            radius,
            contact: projectile.radius + CONTACT_DISTANCE,
            step: walk.mean_free_path,
        };
        let mut last = LastQuery::none();
        loop {
            steps += 1;
            // The whole body stays within `projectile.radius` of the walker: a step that ends
            // and starts far enough cannot touch (distance to the segment >= |d| - length).
            let distance = (walker - center).length();
            // With jumps, the last distance bound also shows steps that cannot touch.
            let clear = walk.jumps && last.free_at(walker) - free.contact > length + REACH_SLACK;
            let hit = if distance - length > reach + REACH_SLACK {
                None
            } else {
                // A step the bound clears reads the target too: with a smaller bound it is cast.
                footprint.cast(walker, direction, length);
                if clear {
                    None
                } else {
                    let members = match near.as_mut() {
                        Some(near) => {
                            debug_assert!(CONTACT_DISTANCE + length <= near.step_reach());
                            near.at(walker)
                        }
                        None => &body,
                    };
                    cast_body(
                        grid,
                        members,
                        walker,
                        direction,
                        length,
                        center,
                        radius + 2.0,
                    )
                }
            };
            if let Some(t) = hit {
                walker += direction * t;
                // The body becomes the arrival in place (no second copy of the members).
                let members = match cover {
                    Some((cover, _)) => cover.into_placed(walker),
                    None => {
                        let mut body = body;
                        body.iter_mut().for_each(|q| *q = walker + *q);
                        body
                    }
                };
                return BrownianArrival {
                    members,
                    steps,
                    jumps,
                };
            }
            walker += direction * length;
            if walk.jumps {
                jumps += free.jump(rng, &mut walker, spheres.1, &mut last, footprint);
            }
            let mut replaced = false;
            (direction, length) = next_step(rng, center, spheres, &mut walker, walk, |_, fresh| {
                replaced = fresh
            });
            // A lone monomer has no orientation to draw.
            if replaced && projectile.members.len() > 1 {
                break;
            }
        }
    }
}

/// The projectile's members about its centre in a uniformly random orientation (a single
/// monomer: no draw).
fn oriented(projectile: &Projectile, rng: &mut EventRng) -> Vec<Point> {
    if projectile.members.len() == 1 {
        vec![Point::ZERO]
    } else {
        let rotation = random_rotation(rng);
        projectile.members.iter().map(|q| rotation * *q).collect()
    }
}

/// The start of a walk onto a target whose contact sphere (centres within `reach` of the
/// projectile's centre can touch) is about `center`: the launch and outer radii, a uniform
/// point of the launch sphere, and the first direction and step length.
fn start(
    rng: &mut EventRng,
    center: Point,
    reach: Real,
    walk: &BrownianWalk,
) -> ((Real, Real), Point, (Vector, Real)) {
    let launch = reach + LAUNCH_MARGIN;
    let walker = center + random_unit_vector(rng) * launch;
    let first = launch_from(rng, center, walker, walk);
    ((launch, walk.outer_radius(launch)), walker, first)
}

/// The next step of a walker that ended a step at `walker` without contact. Beyond the outer
/// sphere (`spheres = (launch, outer)` radii about `center`) it is returned to the launch
/// sphere without bias, or replaced by a fresh walker, and relaunched; otherwise it turns to a
/// uniformly random direction. `relaunched` runs between the return and the new launch, told
/// whether the walker was replaced. Returns the direction and the step length.
fn next_step(
    rng: &mut EventRng,
    center: Point,
    (launch, outer): (Real, Real),
    walker: &mut Point,
    walk: &BrownianWalk,
    mut relaunched: impl FnMut(&mut EventRng, bool),
) -> (Vector, Real) {
    if (*walker - center).length_squared() > outer * outer {
        let returned = return_point(rng, center, launch, *walker);
        *walker = returned.unwrap_or_else(|| center + random_unit_vector(rng) * launch);
        relaunched(rng, returned.is_none());
        launch_from(rng, center, *walker, walk)
    } else {
        (random_unit_vector_by_rejection(rng), walk.mean_free_path)
    }
}

/// Sticks cluster `b` onto cluster `a` (both in their centre-of-mass frames) by a Brownian walk
/// of `b` (random orientation) against a grid of `a`; `b` is left where it sticks. Returns the
/// numbers of straight steps and of jumps.
pub(crate) fn collide(
    a: &[Point],
    b: &mut [Point],
    walk: &BrownianWalk,
    rng: &mut EventRng,
) -> (u64, u64) {
    let grid = SpatialGrid::from_points(a);
    let radius = crate::aggregate::max_center_distance(a, Point::ZERO);
    let projectile = Projectile {
        radius: crate::aggregate::max_center_distance(b, Point::ZERO),
        members: b.to_vec(),
    };
    // Clusters of `COVER_FROM` members or more are walked with their cover (module `cover`):
    // fluffy clusters interpenetrate, so their bounding spheres free little space. Smaller
    // ones use the target's bound at their centre only where `a` is much larger than their
    // reach plus the jump floor; otherwise `a`'s sphere alone frees as much space, and
    // building the bound would cost more than it saves.
    let floor = projectile.radius
        + CONTACT_DISTANCE
        + (super::jumps::MIN_JUMP_STEPS + 1.0) * walk.mean_free_path;
    let members = b.len() >= COVER_FROM;
    let finest = if members { COVER_FINEST_LEVEL } else { 0 };
    let bound = (walk.jumps && (members || radius > 4.0 * floor))
        .then(|| DistanceBound::from_points_from_level(a, finest));
    let bound = match &bound {
        None => TargetBound::None,
        Some(bound) if members => TargetBound::Members(bound),
        Some(bound) => TargetBound::Center(bound),
    };
    let arrival = arrive_traced(
        &grid,
        bound,
        Point::ZERO,
        radius,
        &projectile,
        walk,
        rng,
        &mut (),
    );
    b.copy_from_slice(&arrival.members);
    (arrival.steps, arrival.jumps)
}

/// The target of a spinning walk: its grid, centre of mass (grid coordinates), largest centre
/// distance from it, and mass and inertia tensor about it.
pub(crate) struct SpinningTarget<'a> {
    pub grid: &'a SpatialGrid,
    pub center: Point,
    pub radius: Real,
    pub body: ThermalBody,
    /// Whether the target spins (its spin is drawn either way).
    pub spins: bool,
}

/// A Brownian walk with both bodies spinning (`ch2-methods`, Paszun & Dominik 2006). Each
/// step moves the projectile's centre by its length (one mean free path, the first a uniform
/// fraction of it) at a relative speed drawn from the Maxwell distribution of the reduced
/// mass, while both bodies spin at fresh thermal angular velocities ([`ThermalEncounter`],
/// drawn afresh for every step); the step lasts
/// `length / speed`, so a body turns by about `omega L / v` per step. Contact is searched in
/// the target's rotating frame ([`rotating_cast_until`]), and the walker's position and
/// orientation are carried into that frame at the end of each step. Launch and return are
/// those of [`arrive`]; a returned walker gets a fresh random orientation. As `L -> infinity`
/// this is the ballistic collision of two spinning bodies.
pub(crate) fn arrive_spinning(
    target: &SpinningTarget,
    projectile: &Projectile,
    walk: &BrownianWalk,
    rng: &mut EventRng,
) -> BrownianArrival {
    let mut body = oriented(projectile, rng);
    let center = target.center;
    let reach = target.radius + projectile.radius + CONTACT_DISTANCE;
    let (spheres, mut walker, (mut direction, mut length)) = start(rng, center, reach, walk);
    let (mut steps, mut jumps) = (0u64, 0u64);
    let contact = projectile.radius + CONTACT_DISTANCE;
    let projectile_mass = projectile.members.len().max(1) as Real;
    let reduced = target.body.mass * projectile_mass / (target.body.mass + projectile_mass);
    loop {
        steps += 1;
        let encounter = ThermalEncounter::draw(rng, &target.body, &ThermalBody::of(&body));
        let speed = encounter.velocity.length();
        let motion = RigidMotion {
            start: walker - center,
            velocity: direction * speed,
            target_spin: if target.spins {
                encounter.target_spin
            } else {
                Vector::ZERO
            },
            projectile_spin: encounter.projectile_spin,
        };
        let duration = length / speed;
        if (walker - center).length() - length <= reach + REACH_SLACK {
            let moving = RotatingBody {
                members: &body,
                radius: projectile.radius,
            };
            if let Some(hit) = rotating_cast_until(
                target.grid,
                center,
                target.radius,
                moving,
                &motion,
                duration,
                SPIN_CONTACT_TOLERANCE,
            ) {
                return BrownianArrival {
                    members: hit.members,
                    steps,
                    jumps,
                };
            }
        }
        let (rotation, offset) = motion.transform(duration);
        body.iter_mut().for_each(|q| *q = rotation * *q);
        walker = center + offset;
        if walk.jumps {
            let free = |p| {
                super::jumps::spinning_free_radius(
                    center,
                    target.radius,
                    contact,
                    walk.mean_free_path,
                    p,
                )
            };
            while let Some(rho) = free(walker) {
                // The lab and target frames coincide at the start of the jump; both bodies
                // turn over its mean exit time, and the walker is carried into the target's
                // frame at its end.
                let landed = walker - center + random_unit_vector_by_rejection(rng) * rho;
                let turn = super::jumps::jump_rotation(rng, &ThermalBody::of(&body), reduced, rho);
                let frame = if target.spins {
                    super::jumps::jump_rotation(rng, &target.body, reduced, rho).inverse()
                } else {
                    Rotation::IDENTITY
                };
                body.iter_mut().for_each(|q| *q = frame * (turn * *q));
                walker = center + frame * landed;
                jumps += 1;
                if (walker - center).length_squared() > spheres.1 * spheres.1 {
                    break;
                }
            }
        }
        (direction, length) = next_step(rng, center, spheres, &mut walker, walk, |rng, _| {
            body = oriented(projectile, rng)
        });
    }
}

/// [`collide`] with both clusters spinning ([`arrive_spinning`]).
pub(crate) fn collide_spinning(
    a: &[Point],
    b: &mut [Point],
    walk: &BrownianWalk,
    rng: &mut EventRng,
) -> (u64, u64) {
    let grid = SpatialGrid::from_points(a);
    let target = SpinningTarget {
        grid: &grid,
        center: Point::ZERO,
        radius: crate::aggregate::max_center_distance(a, Point::ZERO),
        body: ThermalBody::of(a),
        spins: true,
    };
    let projectile = Projectile {
        radius: crate::aggregate::max_center_distance(b, Point::ZERO),
        members: b.to_vec(),
    };
    let arrival = arrive_spinning(&target, &projectile, walk, rng);
    b.copy_from_slice(&arrival.members);
    (arrival.steps, arrival.jumps)
}
