//! Tunable cluster-cluster aggregation (`tunable_method = "cc"`): subclusters built by the
//! particle-cluster algorithm of `tunable`, then joined pairwise, level by level, so that every
//! joined cluster follows `N = k_f (R_g / a)^D_f` exactly, as in Filippov, Zurita & Rosner
//! (2000, J. Colloid Interface Sci. 229, 261, section 3) and FracVAL (Morán et al. 2019,
//! Comput. Phys. Commun. 239, 225; facts below from the authors' Fortran release, module
//! `CCA_module`, read in a redistribution).
//!
//! - **Subclusters.** `n` monomers make `floor(n / N_sub)` subclusters of `N_sub` and one of
//!   the remainder, as FracVAL's `PCA_Subclusters`; `N_sub` defaults to FracVAL's rule
//!   ([`super::params::default_subcluster_size`]). Subcluster `s` is grown by the
//!   particle-cluster placement of `tunable` from the radii of its own monomers (swaps stay
//!   inside it, as FracVAL passes each subcluster its slice of the radii), monomer `k` of the
//!   run drawing from its own stream ([`StreamKind::TunableSubcluster`]).
//! - **Pairs.** At each level the clusters are ordered by size (FracVAL's `sortrows`) and each
//!   is paired with the first later one for which the separation `Γ` below is real and within
//!   the two clusters' reach (FracVAL's `CCA_Generate_pairs`: `Γ < R_max1 + R_max2`; here the
//!   reach counts the monomer radii, the exact bound). A cluster without a partner goes up a
//!   level unjoined (FracVAL keeps only the odd one out and otherwise fails); a level that
//!   joins no pair fails the run, so it cannot loop.
//! - **The join.** By the parallel-axis theorem, with number weights and `q = N R_g^2` each
//!   cluster's central moment, the joined cluster has `N R_g^2 = q_1 + q_2 + N_1 N_2 / N Γ^2`,
//!   so its centres of mass go `Γ^2 = N / (N_1 N_2) (N R_law(N)^2 - q_1 - q_2)` apart (FracVAL's
//!   `Gamma_pc`, which weights by monomer volume and takes the subclusters' `R_g` from the law;
//!   dustagg weights by number, as its `R_g`, and uses the clusters' actual moments, so the law
//!   holds to rounding at every join even where a small subcluster is still off it).
//! - **Contact.** Monomer `i` of the fixed cluster (distance `d_i` from its centre) and `j` of
//!   the moving one (`d_j`) can touch at `s = a_i + a_j` with the centres `Γ` apart when the
//!   distance `t` between `i` and the moving centre fits both `|Γ - d_i| <= t <= Γ + d_i` and
//!   `|s - d_j| <= t <= s + d_j` (FracVAL's `CCA_Random_select_list` keeps the pairs with
//!   `D_1max + D_2max > Γ` and `|D_2max - D_1max| < Γ`, `D = d + a`). `i` is drawn among the
//!   monomers that some `j` can reach (a range of the distances, sorted), then `j` among the
//!   `j` it can reach, as FracVAL draws a monomer of cluster 1 and then one of its list.
//! - **Placement.** For the pair, `t` is drawn in its interval, the moving centre on the circle
//!   at `Γ` from the fixed centre and `t` from `i`, monomer `j` on the circle at `s` from `i`
//!   and `d_j` from that centre, and the moving cluster is turned so that `j` lies there, then
//!   spun by a random angle about the line from its centre to `j` (FracVAL's re-tries spin the
//!   cluster about that line, up to 359 times per pair). The first placement with no monomer
//!   closer than `a_i + a_k` (less 1e-9) to another is taken; [`SPIN_TRIES`] placements per
//!   pair, [`PAIR_TRIES`] pairs, then the run fails naming the join.
//! - **Order.** The joined cluster lists the fixed (larger) cluster's monomers, then the moving
//!   one's, so every subcluster and every joined cluster is a contiguous block of the output.
//!   Subclusters are grown, and the joins of one level run, in parallel; each draws from its
//!   own stream, so the bytes do not depend on the thread count.

use super::progress::GrowthStats;
use super::tunable::{
    place_monodisperse_with, place_polydisperse_with, FractalLaw, RestartedStart, TunableGrowth,
};
use super::GrowthError;
use crate::grid::SpatialGrid;
use crate::math::{
    orthonormal_basis, random_rotation, random_unit_vector, Point, Real, Rotation, CONTACT_DISTANCE,
};
use crate::rng::{event_stream, EventRng, StreamKind};
use crate::sphere_grid::SphereGrid;
use rand::RngExt;
use rayon::prelude::*;

/// Monomer pairs tried for one join before the run fails.
pub const PAIR_TRIES: usize = 256;

/// Random placements (circle points and spins) tried for one monomer pair.
pub const SPIN_TRIES: usize = 32;

/// Attempts at each subcluster: a subcluster the particle-cluster placement cannot finish
/// (two large monomers first make a pair already larger than the law's three; a compact law
/// runs out of room) is grown again from other streams with its radii in another order.
pub const SUBCLUSTER_TRIES: u64 = 8;

/// Below this distance from its cluster's centre a monomer is taken to sit on the centre (a
/// cluster of one monomer): any direction will do.
const AT_CENTRE: Real = 1e-9;

/// Positions, radii (polydisperse runs) and placement tries of each monomer, in output order.
type Grown = (Vec<Point>, Option<Vec<Real>>, Vec<u64>);

/// The overlap index of a fixed cluster.
enum Index {
    Unit(Box<SpatialGrid>),
    Spheres(SphereGrid),
}

/// One cluster: its monomers in output order, their radii (empty: unit spheres), the
/// placement tries charged to each, and its overlap index once it has been a fixed cluster.
struct Cluster {
    positions: Vec<Point>,
    radii: Vec<Real>,
    tries: Vec<u64>,
    index: Option<Index>,
}

/// What pairing needs of a cluster: size, centre, central moment and reach.
#[derive(Clone, Copy)]
struct Summary {
    n: usize,
    centre: Point,
    moment: Real,
    reach: Real,
}

impl Cluster {
    fn len(&self) -> usize {
        self.positions.len()
    }

    fn radius(&self, k: usize) -> Real {
        self.radii.get(k).copied().unwrap_or(1.0)
    }

    fn largest(&self) -> Real {
        if self.radii.is_empty() {
            1.0
        } else {
            self.radii.iter().copied().fold(0.0, Real::max)
        }
    }

    fn summary(&self) -> Summary {
        let n = self.len();
        let centre = self.positions.iter().fold(Point::ZERO, |s, p| s + *p) / n as Real;
        let moment = self
            .positions
            .iter()
            .map(|p| (*p - centre).length_squared())
            .sum();
        let reach = (0..n)
            .map(|k| (self.positions[k] - centre).length() + self.radius(k))
            .fold(0.0, Real::max);
        Summary {
            n,
            centre,
            moment,
            reach,
        }
    }

    /// Builds the overlap index (cells for spheres up to `largest` with radii).
    fn index(&mut self, largest: Option<Real>) -> &Index {
        if self.index.is_none() {
            self.index = Some(match largest {
                None => Index::Unit(Box::new(SpatialGrid::from_points(&self.positions))),
                Some(a) => {
                    let mut grid = SphereGrid::new(a);
                    for (x, r) in self.positions.iter().zip(&self.radii) {
                        grid.insert(*x, *r);
                    }
                    Index::Spheres(grid)
                }
            });
        }
        self.index.as_ref().expect("just built")
    }
}

impl Index {
    /// Whether a monomer of radius `a` at `x` would overlap one of the cluster by more than
    /// 1e-9.
    fn overlaps(&self, x: Point, a: Real) -> bool {
        match self {
            Index::Unit(grid) => grid.any_closer_than(x, CONTACT_DISTANCE - 1e-9),
            Index::Spheres(grid) => grid.overlaps(x, a, 1e-9),
        }
    }

    fn insert(&mut self, x: Point, a: Real) {
        match self {
            Index::Unit(grid) => {
                grid.insert(x);
            }
            Index::Spheres(grid) => {
                grid.insert(x, a);
            }
        }
    }
}

/// The separation of the centres at which clusters `a` and `b` join on `law`, if real.
fn separation(law: FractalLaw, a: &Summary, b: &Summary) -> Option<Real> {
    let (na, nb) = (a.n as Real, b.n as Real);
    let n = na + nb;
    let r = law.radius_of_gyration(a.n + b.n);
    let gamma2 = n / (na * nb) * (n * r * r - a.moment - b.moment);
    (gamma2 > 0.0).then(|| gamma2.sqrt())
}

/// The cluster-cluster run of `n` monomers following `law` from `seed`, with subclusters of
/// `subcluster` monomers, continued from its first monomers `prefix` (empty for a fresh run)
/// with the statistics `stats` they had: grown from its start, the checkpoint's monomers
/// checked against it ([`TunableGrowth::regrown`]).
pub(crate) fn grow_from(
    n: usize,
    seed: u64,
    law: FractalLaw,
    radii: Option<Vec<Real>>,
    subcluster: usize,
    prefix: Vec<Point>,
    stats: GrowthStats,
) -> Result<TunableGrowth, GrowthError> {
    if prefix.len() > n || radii.as_ref().is_some_and(|r| r.len() != n) {
        return Err(GrowthError::BadCheckpoint {
            reason: format!("{} monomers of a tunable run of {n}", prefix.len()),
        });
    }
    TunableGrowth::regrown(grow(n, seed, law, radii, subcluster)?, prefix, stats)
}

/// Grows the `n` monomers of a cluster-cluster run with subclusters of `subcluster`
/// monomers; `radii` as drawn (`None`: unit spheres).
fn grow(
    n: usize,
    seed: u64,
    law: FractalLaw,
    radii: Option<Vec<Real>>,
    subcluster: usize,
) -> Result<Grown, GrowthError> {
    let stopped = |stage: String, reason: String| GrowthError::TunableJoinInfeasible {
        stage,
        df: law.df,
        kf: law.kf,
        reason,
    };
    let largest = radii
        .as_ref()
        .map(|r| r.iter().copied().fold(0.0, Real::max));
    let size = subcluster.max(1);
    let count = n.div_ceil(size);
    let built: Vec<Result<Cluster, GrowthError>> = (0..count)
        .into_par_iter()
        .map(|s| {
            let start = s * size;
            let end = (start + size).min(n);
            let (mut spent, mut best) = (0, 0);
            let mut attempt = 0;
            loop {
                match subcluster_attempt(law, seed, radii.as_deref(), (start, end), attempt) {
                    Ok(mut cluster) => {
                        cluster.tries[0] += spent;
                        return Ok(cluster);
                    }
                    Err((tries, placed, reason)) => {
                        spent += tries;
                        best = best.max(placed);
                        attempt += 1;
                        if attempt == SUBCLUSTER_TRIES {
                            return Err(stopped(
                                format!(
                                    "in subcluster {s} of {count} (monomers {start} to {}), with at most {best} of its {} monomers placed in {SUBCLUSTER_TRIES} attempts",
                                    end - 1,
                                    end - start
                                ),
                                reason,
                            ));
                        }
                    }
                }
            }
        })
        .collect();
    let mut clusters = Vec::with_capacity(count);
    for cluster in built {
        clusters.push(cluster?);
    }
    let mut level = 0;
    let mut joins = 0u64;
    while clusters.len() > 1 {
        let summaries: Vec<Summary> = clusters.iter().map(Cluster::summary).collect();
        let mut order: Vec<usize> = (0..clusters.len()).collect();
        order.sort_by_key(|&c| summaries[c].n);
        let mut paired = vec![false; clusters.len()];
        let mut pairs = Vec::new();
        for (at, &i) in order.iter().enumerate() {
            if paired[i] {
                continue;
            }
            let partner = order[at + 1..].iter().copied().find(|&j| {
                !paired[j]
                    && separation(law, &summaries[i], &summaries[j])
                        .is_some_and(|g| g <= summaries[i].reach + summaries[j].reach)
            });
            if let Some(j) = partner {
                paired[i] = true;
                paired[j] = true;
                // The later (larger or equal) cluster stays put; the other moves.
                pairs.push((j, i, joins));
                joins += 1;
            }
        }
        if pairs.is_empty() {
            let sizes: Vec<String> = order.iter().map(|&c| summaries[c].n.to_string()).collect();
            return Err(stopped(
                format!("at level {level}, with clusters of {} monomers", sizes.join(", ")),
                "no two clusters can be joined on the law: the separation it asks is beyond their reach".to_string(),
            ));
        }
        let mut slots: Vec<Option<Cluster>> = clusters.into_iter().map(Some).collect();
        let work: Vec<(Cluster, Cluster, Summary, Summary, u64)> = pairs
            .iter()
            .map(|&(a, b, join)| {
                let fixed = slots[a].take().expect("paired once");
                let moving = slots[b].take().expect("paired once");
                (fixed, moving, summaries[a], summaries[b], join)
            })
            .collect();
        let joined: Vec<Result<Cluster, (String, String)>> = work
            .into_par_iter()
            .map(|(fixed, moving, sa, sb, join)| {
                let mut rng = event_stream(seed, StreamKind::TunableJoin, join);
                let (nf, nm) = (fixed.len(), moving.len());
                join_pair(fixed, moving, &sa, &sb, law, largest, &mut rng).map_err(|why| {
                    (
                        format!(
                            "at level {level}, join {join}: clusters of {nf} and {nm} monomers"
                        ),
                        why,
                    )
                })
            })
            .collect();
        let mut next = Vec::with_capacity(joined.len() + 1);
        for cluster in joined {
            next.push(cluster.map_err(|(stage, why)| stopped(stage, why))?);
        }
        next.extend(order.iter().filter_map(|&c| slots[c].take()));
        clusters = next;
        level += 1;
    }
    let Cluster {
        positions,
        radii: placed_radii,
        tries,
        ..
    } = clusters.pop().expect("at least one cluster");
    Ok((positions, radii.map(|_| placed_radii), tries))
}

/// Attempt `attempt` at the subcluster of monomers `start..end`: monomer `k` draws from stream
/// `attempt 2^32 + k` (indices of monomers are below 2^32), and the radii are rotated left by
/// `attempt`. `Err`: the tries charged (one per monomer placed, the failed attempt's own
/// count being lost), the monomers placed and why it stopped.
fn subcluster_attempt(
    law: FractalLaw,
    seed: u64,
    radii: Option<&[Real]>,
    (start, end): (usize, usize),
    attempt: u64,
) -> Result<Cluster, (u64, u64, String)> {
    let restart = RestartedStart {
        seed,
        kind: StreamKind::TunableSubcluster,
        first: start,
        attempt,
    };
    let stream = |k: usize| restart.stream(k);
    let placed = match radii {
        None => place_monodisperse_with(end - start, law, Vec::new(), &stream)
            .map(|(p, t)| (p, Vec::new(), t)),
        Some(r) => {
            place_polydisperse_with(end - start, law, restart.radii(&r[start..end]), &stream)
        }
    };
    match placed {
        Ok((positions, radii, tries)) => Ok(Cluster {
            positions,
            radii,
            tries,
            index: None,
        }),
        Err(GrowthError::TunableInfeasible { placed, reason, .. }) => {
            Err((placed.max(1), placed, reason))
        }
        Err(other) => Err((1, 0, other.to_string())),
    }
}

/// Joins `moving` to `fixed` on the law (see the module documentation); `Err` says why not.
fn join_pair(
    mut fixed: Cluster,
    moving: Cluster,
    sf: &Summary,
    sm: &Summary,
    law: FractalLaw,
    largest: Option<Real>,
    rng: &mut EventRng,
) -> Result<Cluster, String> {
    let gamma = separation(law, sf, sm)
        .ok_or("the two clusters together are already larger than the law allows")?;
    let by_distance = |c: &Cluster, centre: Point| {
        let mut d: Vec<(Real, u32)> = c
            .positions
            .iter()
            .enumerate()
            .map(|(k, p)| ((*p - centre).length(), k as u32))
            .collect();
        d.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        d
    };
    let df = by_distance(&fixed, sf.centre);
    let dm = by_distance(&moving, sm.centre);
    let (dm_min, dm_max) = (dm[0].0, dm[dm.len() - 1].0);
    let widest = fixed.largest() + moving.largest();
    // Fixed monomers that some moving one can touch: d_i + d_j + s >= Γ and
    // |d_i - d_j| <= Γ + s.
    let lo = df.partition_point(|x| x.0 < gamma - widest - dm_max);
    let hi = df.partition_point(|x| x.0 <= dm_max + gamma + widest);
    let lo = lo.max(df.partition_point(|x| x.0 < dm_min - gamma - widest));
    if lo >= hi {
        return Err(format!(
            "no monomer pair can touch with the centres {gamma:.3} apart, as the law asks (the clusters reach {:.3} and {:.3})",
            sf.reach, sm.reach
        ));
    }
    fixed.index(largest);
    let mut tries = 0u64;
    let mut placed: Vec<Point> = Vec::with_capacity(moving.len());
    for _ in 0..PAIR_TRIES {
        let (di, i) = df[rng.random_range(lo..hi)];
        let i = i as usize;
        let ai = fixed.radius(i);
        let reach = ai + moving.largest();
        let j_lo = dm.partition_point(|x| x.0 < (gamma - reach - di).max(di - gamma - reach));
        let j_hi = dm.partition_point(|x| x.0 <= di + gamma + reach);
        if j_lo >= j_hi {
            continue;
        }
        let (dj, j) = dm[rng.random_range(j_lo..j_hi)];
        let j = j as usize;
        let s = ai + moving.radius(j);
        let t_lo = (s - dj).abs().max((gamma - di).abs());
        let t_hi = (s + dj).min(gamma + di);
        if t_lo > t_hi {
            continue;
        }
        let xi = fixed.positions[i] - sf.centre;
        let bj = moving.positions[j] - sm.centre;
        for _ in 0..SPIN_TRIES {
            tries += 1;
            let Some((c, rotation)) = place(xi, di, bj, dj, gamma, s, t_lo, t_hi, rng) else {
                continue;
            };
            let index = fixed.index.as_ref().expect("built above");
            placed.clear();
            placed.extend(
                moving
                    .positions
                    .iter()
                    .map(|p| sf.centre + c + rotation * (*p - sm.centre)),
            );
            if free_of(index, &placed, &moving, sf) {
                return Ok(merge(fixed, moving, placed, tries));
            }
        }
    }
    Err(format!(
        "no placement of {tries} tried ({PAIR_TRIES} monomer pairs, {SPIN_TRIES} turns each) with the centres {gamma:.3} apart is free of overlaps"
    ))
}

/// Whether the moving monomers at `placed` overlap none of the fixed cluster (index `index`,
/// summary `sf`). A monomer farther from the fixed centre than the fixed cluster's reach plus
/// its own radius cannot touch it and is not looked up; those within half the reach, where
/// the fixed cluster is densest, are looked up first, so that most failing placements fail
/// early.
fn free_of(index: &Index, placed: &[Point], moving: &Cluster, sf: &Summary) -> bool {
    let inner2 = (0.5 * sf.reach).powi(2);
    for pass in 0..2 {
        for (k, x) in placed.iter().enumerate() {
            let a = moving.radius(k);
            let d2 = (*x - sf.centre).length_squared();
            let within = if pass == 0 {
                d2 < inner2
            } else {
                d2 >= inner2 && d2 < (sf.reach + a).powi(2)
            };
            if within && index.overlaps(*x, a) {
                return false;
            }
        }
    }
    true
}

/// One random placement of the moving cluster for the pair `i` (at `xi` from the fixed
/// centre, `di` away) and `j` (at `bj` from the moving centre, `dj` away) touching at `s`,
/// the centres `gamma` apart: the moving centre (relative to the fixed one) and the rotation
/// of the moving cluster about its centre. `None` for a degenerate draw.
#[allow(clippy::too_many_arguments)]
fn place(
    xi: Point,
    di: Real,
    bj: Point,
    dj: Real,
    gamma: Real,
    s: Real,
    t_lo: Real,
    t_hi: Real,
    rng: &mut EventRng,
) -> Option<(Point, Rotation)> {
    // The moving centre: |c| = Γ, |c - x_i| = t.
    let c = if di < AT_CENTRE {
        gamma * random_unit_vector(rng)
    } else {
        let t = t_lo + (t_hi - t_lo) * rng.random::<Real>();
        let u = xi / di;
        let along = (gamma * gamma - t * t + di * di) / (2.0 * di);
        let across = (gamma * gamma - along * along).max(0.0).sqrt();
        let (e1, e2) = orthonormal_basis(u);
        let angle = rng.random_range(0.0..std::f64::consts::TAU);
        along * u + across * (angle.cos() * e1 + angle.sin() * e2)
    };
    // Monomer j: |x_j - x_i| = s, |x_j - c| = d_j.
    let v = c - xi;
    let t = v.length();
    if dj < AT_CENTRE {
        return ((t - s).abs() < 1e-9).then(|| (c, random_rotation(rng)));
    }
    if t < AT_CENTRE {
        return None;
    }
    let w_hat = v / t;
    let along = (s * s - dj * dj + t * t) / (2.0 * t);
    let across = (s * s - along * along).max(0.0).sqrt();
    let (f1, f2) = orthonormal_basis(w_hat);
    let angle = rng.random_range(0.0..std::f64::consts::TAU);
    let xj = xi + along * w_hat + across * (angle.cos() * f1 + angle.sin() * f2);
    let w = xj - c;
    let axis = w / w.length();
    let turn = Rotation::from_rotation_arc(bj / dj, axis);
    let spin = Rotation::from_axis_angle(axis, rng.random_range(0.0..std::f64::consts::TAU));
    Some((c, spin * turn))
}

/// The joined cluster: the fixed monomers, then the moving ones at `placed`; the join's tries
/// are charged to the first moving monomer.
fn merge(mut fixed: Cluster, moving: Cluster, placed: Vec<Point>, tries: u64) -> Cluster {
    let mut index = fixed.index.take().expect("built for the join");
    for (k, x) in placed.iter().enumerate() {
        index.insert(*x, moving.radius(k));
    }
    fixed.positions.extend(placed);
    fixed.radii.extend(&moving.radii);
    let start = fixed.tries.len();
    fixed.tries.extend(&moving.tries);
    fixed.tries[start] += tries;
    fixed.index = Some(index);
    fixed
}
