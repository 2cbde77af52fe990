//! `ProjectileCover`: a hierarchy of bounding balls over a cluster projectile's members, so
//! that a Brownian walk of one cluster onto another (DLCA) can ask the target's
//! [`DistanceBound`] how far the nearest pair of members is, not only how far the two
//! bounding spheres are.
//!
//! Two fluffy clusters interpenetrate: their bounding spheres overlap long before any two
//! members touch, so a bound from the spheres alone allows no jump in the region where the
//! walk spends most of its steps, and each step casts every member. With the cover,
//!
//! - a jump is made wherever every member is farther than `2 + 5 L` from every target
//!   monomer (the floor of the module `jumps`), the smallest of the members' bounds found by
//!   branch and bound over the balls (a ball whose bound already exceeds the best member's is
//!   not opened);
//! - a step casts only the members that the bound cannot clear of the target by the contact
//!   distance plus the step, found the same way; the others cannot touch during the step, so
//!   the step's contact is the one all members' casts give.
//!
//! The bound at a point `x` is a lower bound on the distance from `x` to every target centre,
//! so `bound(walker + c) - r` bounds it for every member in the ball `(c, r)`, and the walk's
//! free distance is 1-Lipschitz in the walker's position, as for a single walker.
//!
//! The hierarchy groups `FAN` members at a time in the order of their cells' Morton codes,
//! then `FAN` balls at a time, up to one ball.

use crate::distance_bound::{BoundCache, DistanceBound};
use crate::math::{Point, Real};

/// Members (or balls) per ball of the level above.
const FAN: usize = 8;
/// Cell edge of the Morton order of the members, in r0.
const ORDER_CELL: Real = 2.0;

/// One ball of the hierarchy: centre (body frame) and radius, and the range of its children
/// in the level below (members for the lowest level).
#[derive(Clone, Copy, Debug)]
struct Ball {
    center: Point,
    radius: Real,
    first: u32,
    end: u32,
}

/// Bounding balls over a projectile's members (body frame, about the walker; module docs).
#[derive(Clone, Debug)]
pub(crate) struct ProjectileCover {
    /// The members, in Morton order.
    members: Vec<Point>,
    /// `order[k]`: the index, among the members as given, of `members[k]`.
    order: Vec<u32>,
    /// `levels[0]` groups members; `levels[k + 1]` groups balls of `levels[k]`; the last level
    /// holds one ball.
    levels: Vec<Vec<Ball>>,
}

/// Spreads the low 21 bits of `v` to every third bit.
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | (x << 32)) & 0x001f_0000_0000_ffff;
    x = (x | (x << 16)) & 0x001f_0000_ff00_00ff;
    x = (x | (x << 8)) & 0x100f_00f0_0f00_f00f;
    x = (x | (x << 4)) & 0x10c3_0c30_c30c_30c3;
    x = (x | (x << 2)) & 0x1249_2492_4924_9249;
    x
}

/// The ball about the bounding box of `points`.
fn bounding_ball(points: impl Iterator<Item = (Point, Real)> + Clone) -> (Point, Real) {
    let (lower, upper) = points.clone().fold(
        (
            Point::splat(Real::INFINITY),
            Point::splat(Real::NEG_INFINITY),
        ),
        |(lo, hi), (c, _)| (lo.min(c), hi.max(c)),
    );
    let center = (lower + upper) * 0.5;
    let radius = points.fold(0.0, |r: Real, (c, rc)| r.max((c - center).length() + rc));
    (center, radius)
}

impl ProjectileCover {
    /// The cover of `members` (body frame; at least one), which it takes over: a walk with a
    /// cover holds its members only here, and [`ProjectileCover::placed`] gives them back in
    /// their order.
    pub(crate) fn new(members: Vec<Point>) -> Self {
        let lower = members
            .iter()
            .fold(Point::splat(Real::INFINITY), |lo, p| lo.min(*p));
        let key = |p: &Point| {
            let cell = ((*p - lower) / ORDER_CELL).floor();
            spread(cell.x as u64) | (spread(cell.y as u64) << 1) | (spread(cell.z as u64) << 2)
        };
        let mut order: Vec<u32> = (0..members.len() as u32).collect();
        order.sort_by_cached_key(|&i| key(&members[i as usize]));
        let members: Vec<Point> = order.iter().map(|&i| members[i as usize]).collect();
        // Ball `k` of a level, about the `FAN` members or balls below it.
        fn group(k: usize, below: impl ExactSizeIterator<Item = (Point, Real)> + Clone) -> Ball {
            let first = (k * FAN) as u32;
            let end = first + below.len() as u32;
            let (center, radius) = bounding_ball(below);
            Ball {
                center,
                radius,
                first,
                end,
            }
        }
        let lowest: Vec<Ball> = members
            .chunks(FAN)
            .enumerate()
            .map(|(k, chunk)| group(k, chunk.iter().map(|p| (*p, 0.0))))
            .collect();
        let mut levels = vec![lowest];
        while let Some(below) = levels.last().filter(|level| level.len() > 1) {
            let level = below
                .chunks(FAN)
                .enumerate()
                .map(|(k, chunk)| group(k, chunk.iter().map(|b| (b.center, b.radius))))
                .collect();
            levels.push(level);
        }
        Self {
            members,
            order,
            levels,
        }
    }

    /// The members, moved by `walker`, in the order they were given: put back in place (by
    /// following the cycles of the permutation), so the cover's members become the result
    /// without a second copy of them, when a collision holds the most memory.
    pub(crate) fn into_placed(self, walker: Point) -> Vec<Point> {
        const PLACED: u32 = u32::MAX;
        let Self {
            mut members,
            mut order,
            levels,
        } = self;
        drop(levels);
        for start in 0..members.len() {
            if order[start] == PLACED {
                continue;
            }
            // `members[k]` belongs at `order[k]`: carry each along its cycle.
            let mut carried = members[start];
            let mut at = std::mem::replace(&mut order[start], PLACED) as usize;
            while at != start {
                std::mem::swap(&mut carried, &mut members[at]);
                at = std::mem::replace(&mut order[at], PLACED) as usize;
            }
            members[start] = carried;
        }
        for q in &mut members {
            *q = walker + *q;
        }
        members
    }

    /// The smallest lower bound, over the members with the walker at `walker`, on their
    /// distance to every centre of `bound`, if it is at least `floor`; `None` as soon as one
    /// member's bound is below `floor`.
    pub(crate) fn gap_at_least(
        &self,
        bound: &DistanceBound,
        walker: Point,
        floor: Real,
        cache: &mut BoundCache,
    ) -> Option<Real> {
        let mut best = Real::INFINITY;
        let top = self.levels.len() - 1;
        self.descend(bound, walker, floor, cache, top, 0..1, &mut best)
            .then_some(best)
    }

    /// Branch and bound below the balls `range` of level `level`: opens them nearest first,
    /// skipping those whose bound is no smaller than `best`. Returns false when a member's
    /// bound is below `floor`.
    #[allow(clippy::too_many_arguments)]
    fn descend(
        &self,
        bound: &DistanceBound,
        walker: Point,
        floor: Real,
        cache: &mut BoundCache,
        level: usize,
        range: std::ops::Range<u32>,
        best: &mut Real,
    ) -> bool {
        let mut open = [(0.0, 0u32); FAN];
        let mut n = 0;
        for i in range {
            let ball = &self.levels[level][i as usize];
            let value = bound.probe(walker + ball.center, cache).value - ball.radius;
            if value < *best {
                open[n] = (value, i);
                n += 1;
            }
        }
        open[..n].sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        for &(value, i) in &open[..n] {
            if value >= *best {
                break;
            }
            let ball = &self.levels[level][i as usize];
            if level == 0 {
                for q in &self.members[ball.first as usize..ball.end as usize] {
                    let value = bound.probe(walker + *q, cache).value;
                    if value < floor {
                        return false;
                    }
                    *best = best.min(value);
                }
            } else if !self.descend(
                bound,
                walker,
                floor,
                cache,
                level - 1,
                ball.first..ball.end,
                best,
            ) {
                return false;
            }
        }
        true
    }

    /// Calls `visit(member)` for every member (body frame) whose bound, with the walker at
    /// `walker`, is at most `reach`: every member that may lie within `reach` of a centre of
    /// `bound`, in Morton order.
    pub(crate) fn for_each_within_reach(
        &self,
        bound: &DistanceBound,
        walker: Point,
        reach: Real,
        cache: &mut BoundCache,
        mut visit: impl FnMut(Point),
    ) {
        let top = self.levels.len() - 1;
        self.visit_near(bound, walker, reach, cache, top, 0..1, &mut visit);
    }

    #[allow(clippy::too_many_arguments)]
    fn visit_near(
        &self,
        bound: &DistanceBound,
        walker: Point,
        reach: Real,
        cache: &mut BoundCache,
        level: usize,
        range: std::ops::Range<u32>,
        visit: &mut impl FnMut(Point),
    ) {
        for i in range {
            let ball = &self.levels[level][i as usize];
            if bound.probe(walker + ball.center, cache).value - ball.radius > reach {
                continue;
            }
            if level == 0 {
                for q in &self.members[ball.first as usize..ball.end as usize] {
                    if bound.probe(walker + *q, cache).value <= reach {
                        visit(*q);
                    }
                }
            } else {
                let range = ball.first..ball.end;
                self.visit_near(bound, walker, reach, cache, level - 1, range, visit);
            }
        }
    }
}

/// The members of a walking cover that may touch the target during the next steps: those
/// whose bound, when the list was made with the walker at `at`, was at most the contact
/// distance plus the longest step plus `margin`. The distance to the target is 1-Lipschitz in
/// the walker's position, so while the walker stays within `margin` of `at`, every member
/// that can touch during a step is on the list, and the steps cast the list without reading
/// the bound again.
pub(crate) struct NearMembers<'a> {
    cover: &'a ProjectileCover,
    bound: &'a DistanceBound,
    /// Contact distance plus the longest step: the reach of one step.
    step_reach: Real,
    margin: Real,
    at: Point,
    members: Vec<Point>,
    cache: BoundCache,
}

impl<'a> NearMembers<'a> {
    /// An empty list for steps of at most `step_reach` (contact plus step), made again after
    /// the walker moves `margin`.
    pub(crate) fn new(
        cover: &'a ProjectileCover,
        bound: &'a DistanceBound,
        step_reach: Real,
        margin: Real,
    ) -> Self {
        Self {
            cover,
            bound,
            step_reach,
            margin,
            at: Point::splat(Real::INFINITY),
            members: Vec::new(),
            cache: BoundCache::default(),
        }
    }

    /// Contact distance plus the longest step the list serves.
    pub(crate) fn step_reach(&self) -> Real {
        self.step_reach
    }

    /// Every member (body frame) that may touch the target during a step of at most the step
    /// reach from `walker` (and maybe more).
    pub(crate) fn at(&mut self, walker: Point) -> &[Point] {
        if (walker - self.at).length_squared() > self.margin * self.margin {
            self.at = walker;
            self.members.clear();
            let reach = self.step_reach + self.margin;
            let members = &mut self.members;
            self.cover
                .for_each_within_reach(self.bound, walker, reach, &mut self.cache, |q| {
                    members.push(q)
                });
        }
        &self.members
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{event_stream, StreamKind};
    use rand::RngExt;

    fn brute_gap(target: &[Point], members: &[Point], walker: Point) -> Real {
        members
            .iter()
            .flat_map(|q| target.iter().map(move |t| (walker + *q - *t).length()))
            .fold(Real::INFINITY, Real::min)
    }

    fn cloud(n: usize, spread: Real, seed: u64) -> Vec<Point> {
        let mut rng = event_stream(seed, StreamKind::Analysis, 0);
        (0..n)
            .map(|_| {
                Point::new(
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                ) * spread
            })
            .collect()
    }

    #[test]
    fn the_gap_bounds_the_nearest_pair_and_the_reach_keeps_every_near_member() {
        let target = cloud(400, 60.0, 1);
        let bound = DistanceBound::from_points(&target);
        for (n, seed) in [(1, 2), (7, 3), (9, 4), (300, 5), (1000, 6)] {
            let members = cloud(n, 40.0, seed);
            let cover = ProjectileCover::new(members.clone());
            assert_eq!(cover.members.len(), n);
            // The members come back in their order.
            let shift = Point::new(3.0, -7.5, 0.25);
            let expected: Vec<Point> = members.iter().map(|q| shift + *q).collect();
            assert_eq!(cover.clone().into_placed(shift), expected);
            let mut rng = event_stream(seed, StreamKind::Analysis, 1);
            for _ in 0..200 {
                let walker = Point::new(
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                    rng.random::<Real>() - 0.5,
                ) * 200.0;
                let truth = brute_gap(&target, &members, walker);
                let mut cache = BoundCache::default();
                // With no floor the branch and bound returns a lower bound on the nearest pair.
                let gap = cover
                    .gap_at_least(&bound, walker, Real::NEG_INFINITY, &mut cache)
                    .unwrap();
                assert!(gap <= truth, "gap {gap} > nearest pair {truth}");
                // It is no smaller than the smallest of the members' own bounds (a ball is
                // left closed when its own bound shows that its members are farther).
                let smallest = members
                    .iter()
                    .map(|q| bound.lower_bound(walker + *q))
                    .fold(Real::INFINITY, Real::min);
                assert!(gap >= smallest);
                // A floor above it gives `None`, a floor at or below it the same value.
                assert_eq!(
                    cover.gap_at_least(&bound, walker, gap + 1e-9, &mut cache),
                    None
                );
                assert_eq!(
                    cover.gap_at_least(&bound, walker, gap, &mut cache),
                    Some(gap)
                );
                // Every member within the reach of a target centre is visited, once.
                let reach = 6.0;
                let mut visited = Vec::new();
                cover.for_each_within_reach(&bound, walker, reach, &mut cache, |q| visited.push(q));
                for q in &members {
                    let near = target.iter().any(|t| (walker + *q - *t).length() <= reach);
                    let count = visited.iter().filter(|v| *v == q).count();
                    assert!(count <= 1);
                    assert!(!near || count == 1, "member {q} within reach not visited");
                }
            }
        }
    }

    #[test]
    fn the_near_list_holds_every_member_a_step_can_bring_into_contact() {
        let target = cloud(400, 50.0, 7);
        let bound = DistanceBound::from_points_from_level(&target, 1);
        let members = cloud(500, 40.0, 8);
        let cover = ProjectileCover::new(members.clone());
        let (step_reach, margin) = (3.0, 2.5);
        let mut near = NearMembers::new(&cover, &bound, step_reach, margin);
        let mut rng = event_stream(9, StreamKind::Analysis, 2);
        let mut walker = Point::new(30.0, -10.0, 5.0);
        let mut rebuilt = 0;
        for _ in 0..2000 {
            walker += Point::new(
                rng.random::<Real>() - 0.5,
                rng.random::<Real>() - 0.5,
                rng.random::<Real>() - 0.5,
            );
            let before = near.at;
            let list = near.at(walker).to_vec();
            rebuilt += usize::from(near.at != before);
            for q in &members {
                let touchable = target
                    .iter()
                    .any(|t| (walker + *q - *t).length() <= step_reach);
                assert!(!touchable || list.contains(q), "member {q} missing");
            }
        }
        // The list is reused: made again only after the walker strays the margin.
        assert!(rebuilt > 10 && rebuilt < 1000, "{rebuilt} rebuilds");
    }
}
