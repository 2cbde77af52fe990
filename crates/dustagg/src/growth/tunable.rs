//! Tunable particle-cluster aggregation: aggregates that follow a prescribed fractal law
//! `N = k_f (R_g / r0)^D_f` at every size, in the manner of Filippov, Zurita & Rosner (2000, J.
//! Colloid Interface Sci. 229, 261, section 2) and of the particle-cluster stage of FracVAL
//! (Morán et al. 2019, Comput. Phys. Commun. 239, 225).
//!
//! By the parallel-axis theorem, adding a monomer at `x` to `N` monomers of centre of mass `c`
//! gives `(N + 1) R_g'^2 = N R_g^2 + N / (N + 1) |x - c|^2`. Monomer `N + 1` is therefore put at
//! the distance `G = sqrt((N + 1) / N ((N + 1) R_law(N + 1)^2 - N R_g^2))` from `c` at which the
//! law holds exactly for `N + 1`, touching one monomer and overlapping none. Each step aims at
//! the law from the radius the aggregate actually has, so rounding never accumulates.
//!
//! - `R_g` is that of the monomer centres (equal masses; eq. `r-gyr`), the definition FracVAL
//!   uses for monodisperse monomers.
//! - Monomers 0 and 1 are a touching pair: one or two unit spheres cannot follow the law
//!   (two have `R_g = 1`, so only `k_f = 2` fits). From `N = 3` the law holds at every step
//!   where it can be reached: where it asks a distance beyond every monomer's reach (a small
//!   aggregate too compact for a low `D_f` or `k_f`: three unit spheres reach at most
//!   `R_g = 1.63`, and `D_f = 1.5, k_f = 1` asks 2.08), the monomer goes
//!   [`BOOTSTRAP_MARGIN`] short of the farthest reach instead, so the aggregate grows outwards
//!   until the law can be met; after that it is met at every step.
//! - Placement: the monomers `j` whose distance `d_j` from `c` is within `2 r0` of `G` can be
//!   touched there; the touching positions form a circle (spheres of radii `G` about `c` and 2
//!   about `j`). They are tried in a random order, each at up to [`ANGLE_TRIES`] random points
//!   of its circle, and the first point 2 r0 or more from every monomer is taken.
//! - If none is free, the law cannot be continued from this aggregate: the run fails with
//!   [`GrowthError::TunableInfeasible`], naming how far it got, instead of retrying.
//! - Polydisperse monomers (`radius_sd` > 1; radii from `growth::radii`, lengths in units of
//!   the geometric mean radius `a_g`): the law is `N = k_f (R_g / a_g)^D_f` with `R_g` of the
//!   centres, each monomer counted once, as FracVAL combines gyration radii with the monomer
//!   counts as weights (Morán et al. 2019; FracVAL also adds each monomer's own
//!   `sqrt(3/5) a_i`, which dustagg's point-centre `R_g` leaves out, as for equal monomers).
//!   Monomer `k` touches `j` at `a_j + a_k`: the candidates are those within `a_j + a_k` of `G`,
//!   the circle is that of radius `a_j + a_k` about `j`, and a point is free when it is at least
//!   `a_i + a_k` (less 1e-9) from every monomer `i` ([`SphereGrid`]). A monomer the law cannot
//!   place swaps radii with a later one, as FracVAL does ([`place_polydisperse`]); a run that
//!   fails within its first monomers starts again with others first; a resume regrows the run
//!   and checks the checkpoint's monomers against it.
//!
//! Every monomer is placed when the run starts (or resumes, from its checkpoint's monomers:
//! each event draws from its own stream, so the continuation is bit-identical), so a failure is
//! reported before any output; `advance` then runs through the events like the other engines.

use super::progress::{Advanced, GrowthStats, Progress};
use super::GrowthError;
use crate::aggregate::Aggregate;
use crate::grid::SpatialGrid;
use crate::math::{orthonormal_basis, random_unit_vector, Point, Real, CONTACT_DISTANCE};
use crate::rng::{event_stream, StreamKind};
use crate::sphere_grid::SphereGrid;
use rand::RngExt;

/// Random points tried on the circle of each candidate monomer.
pub const ANGLE_TRIES: usize = 24;

/// While the law asks a distance beyond the reach of every monomer (the aggregate is still too
/// compact, as for three monomers at `D_f = 1.5, k_f = 1`), monomers go this much short of the
/// farthest reach instead, so that the touching circle has room.
const BOOTSTRAP_MARGIN: Real = 0.5;

/// The law `N = k_f (R_g / r0)^D_f` of a tunable run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FractalLaw {
    /// Fractal dimension.
    pub df: Real,
    /// Prefactor.
    pub kf: Real,
}

impl FractalLaw {
    /// The radius of gyration the law gives `n` monomers, in `r0`.
    pub(crate) fn radius_of_gyration(&self, n: usize) -> Real {
        (n as Real / self.kf).powf(1.0 / self.df)
    }
}

/// A tunable run: every monomer placed when it starts or resumes (so that a failure is
/// reported before any output), then advanced event by event like the other engines.
pub(crate) struct TunableGrowth {
    /// Every monomer of the run.
    positions: Vec<Point>,
    /// Every monomer's radius (polydisperse runs), in units of the geometric mean radius.
    radii: Option<Vec<Real>>,
    /// Monomers (events) run so far.
    done: usize,
    /// Monomers it was resumed with, and the statistics it had then.
    resumed_at: usize,
    resumed_stats: GrowthStats,
    /// Placement tries of each event from `resumed_at` on.
    trajectories: Vec<u64>,
}

impl TunableGrowth {
    /// The run of `n` monomers following `law` from `seed`, continued from its first
    /// monomers `prefix` (empty for a fresh run) with the statistics `stats` they had; fails
    /// where the law cannot be continued. `radii` (one per monomer, or `None` for unit
    /// spheres) are the monomers' radii as drawn; the law holds for the number-weighted radius
    /// of gyration of the centres, as in FracVAL (see the module documentation).
    pub(crate) fn grow_from(
        n: usize,
        seed: u64,
        law: FractalLaw,
        radii: Option<Vec<Real>>,
        prefix: Vec<Point>,
        stats: GrowthStats,
    ) -> Result<Self, GrowthError> {
        if prefix.len() > n || radii.as_ref().is_some_and(|r| r.len() != n) {
            return Err(GrowthError::BadCheckpoint {
                reason: format!("{} monomers of a tunable run of {n}", prefix.len()),
            });
        }
        let resumed_at = prefix.len();
        match radii {
            None => {
                let (positions, trajectories) = place_monodisperse(n, seed, law, prefix)?;
                Ok(Self {
                    positions,
                    radii: None,
                    done: resumed_at,
                    resumed_at,
                    resumed_stats: stats,
                    trajectories,
                })
            }
            Some(radii) => {
                // Swaps make the radius of monomer k depend on every earlier placement: the
                // run is regrown from its start and the checkpoint's monomers must agree.
                let (positions, radii, tries) = place_polydisperse(n, seed, law, radii)?;
                Self::regrown((positions, Some(radii), tries), prefix, stats)
            }
        }
    }

    /// A run of which every monomer is placed (`positions`, `radii` as placed, the placement
    /// tries of each), continued from its first monomers `prefix` with the statistics `stats`
    /// they had: a run regrown from its start on resume (polydisperse swaps, and the joins of
    /// `tunable_cc`, make each monomer depend on the whole run), whose checkpoint's monomers
    /// must be its own.
    pub(super) fn regrown(
        (positions, radii, mut trajectories): (Vec<Point>, Option<Vec<Real>>, Vec<u64>),
        prefix: Vec<Point>,
        stats: GrowthStats,
    ) -> Result<Self, GrowthError> {
        let resumed_at = prefix.len();
        if positions.get(..resumed_at) != Some(&prefix[..]) {
            return Err(GrowthError::BadCheckpoint {
                reason: "its monomers are not those of its run".to_string(),
            });
        }
        trajectories.drain(..resumed_at);
        Ok(Self {
            positions,
            radii,
            done: resumed_at,
            resumed_at,
            resumed_stats: stats,
            trajectories,
        })
    }

    /// Events (monomers) of the whole run.
    pub(crate) fn total_events(&self) -> u64 {
        self.positions.len() as u64
    }

    /// The next event to run.
    pub(crate) fn next_event(&self) -> u64 {
        self.done as u64
    }

    /// Runs up to `events` more events.
    pub(crate) fn advance(&mut self, events: u64, progress: &dyn Progress) -> Advanced {
        let total = self.positions.len();
        progress.start(total as u64, self.done as u64);
        let limit = (self.done as u64).saturating_add(events).min(total as u64) as usize;
        progress.advance((limit - self.done) as u64);
        self.done = limit;
        if self.done == total {
            Advanced::Finished
        } else {
            Advanced::Paused
        }
    }

    /// The monomers placed so far, in order.
    pub(crate) fn positions(&self) -> &[Point] {
        &self.positions[..self.done]
    }

    /// The radii of every monomer of the run (polydisperse runs).
    #[cfg(test)]
    pub(crate) fn radii(&self) -> Option<&[Real]> {
        self.radii.as_deref()
    }

    /// Statistics so far: one collision per monomer after the first, one trajectory per
    /// position tried.
    pub(crate) fn stats(&self) -> GrowthStats {
        let run = self.done.saturating_sub(self.resumed_at);
        let tried: u64 = self.trajectories[..run].iter().sum();
        GrowthStats {
            collisions: self.done.saturating_sub(1) as u64,
            trajectories: self.resumed_stats.trajectories + tried,
            jumps: 0,
        }
    }

    /// The aggregate centred on its centre of mass; event `k` added monomer `k`.
    pub(crate) fn finish(self) -> (Aggregate, GrowthStats) {
        let stats = self.stats();
        let com = match &self.radii {
            None => crate::aggregate::center_of_mass(&self.positions),
            Some(r) => crate::mass::weighted_center_of_mass(&self.positions, r),
        };
        let positions: Vec<Point> = self.positions.iter().map(|p| *p - com).collect();
        let events = (0..positions.len() as u64).collect();
        let aggregate = Aggregate::from_parts(positions, events)
            .and_then(|a| a.with_radii(self.radii))
            .expect("grown positions are finite and radii positive");
        (aggregate, stats)
    }
}

/// Monomers that may take the place of one the law cannot place (FracVAL's `Search_list`
/// tries every remaining one; a few dozen suffice where any can be placed).
const SWAP_TRIES: usize = 32;

/// Candidates (in their random order) tried for one radius of a polydisperse run before
/// another monomer takes its place: a compact aggregate offers thousands at the distance the
/// law asks, and a radius that fits none of the first few hundred rarely fits the rest, so the
/// cap keeps a failing law from taking minutes to fail.
const POLY_CANDIDATES: usize = 256;

/// Places unit monomers `prefix.len()..n` after `prefix`; returns every position and the
/// placement tries of each new one.
fn place_monodisperse(
    n: usize,
    seed: u64,
    law: FractalLaw,
    prefix: Vec<Point>,
) -> Result<(Vec<Point>, Vec<u64>), GrowthError> {
    place_monodisperse_with(n, law, prefix, &|k| {
        event_stream(seed, StreamKind::Tunable, k as u64)
    })
}

/// [`place_monodisperse`] with monomer `k` drawing from `stream(k)` (the subclusters of
/// `tunable_cc` draw from their own streams).
pub(super) fn place_monodisperse_with(
    n: usize,
    law: FractalLaw,
    prefix: Vec<Point>,
    stream: &dyn Fn(usize) -> crate::rng::EventRng,
) -> Result<(Vec<Point>, Vec<u64>), GrowthError> {
    let mut body = Body::new(None, n);
    for p in &prefix {
        body.add_checked(*p, 1.0)?;
    }
    let mut trajectories = Vec::with_capacity(n - prefix.len());
    for k in prefix.len()..n {
        let mut rng = stream(k);
        let mut tries = 0;
        let x = body
            .place(k, 1.0, law, &mut rng, &mut tries, usize::MAX)
            .map_err(|why| infeasible(k, law, why.message(k, None)))?;
        trajectories.push(tries);
        body.add(x, 1.0);
    }
    Ok((body.positions, trajectories))
}

/// Positions, radii in the order placed, and the placement tries of each monomer.
pub(super) type Placed = (Vec<Point>, Vec<Real>, Vec<u64>);

/// Restarts of a polydisperse run that fails within its first [`RESTART_BELOW`] monomers.
const RESTARTS: u64 = 8;

/// A polydisperse run that fails before this many monomers are placed is restarted (see
/// [`place_polydisperse`]); a later failure is the law's, and is reported.
const RESTART_BELOW: u64 = 16;

/// Places the `n` monomers of radii `radii`. Where the law cannot place monomer `k`, up to
/// [`SWAP_TRIES`] later monomers, drawn from `k`'s stream, take its place (their radii swap),
/// as FracVAL does; returns the positions, the radii in the order placed and the tries.
///
/// Swaps cannot mend the first pair: two large first monomers can already be wider than the
/// law allows three monomers to be (at `sigma_g = 1.5`, 1-6 runs of 32 per law of the
/// feasibility grid stopped at 2 or 3 monomers, `D_f` 1.5-2.5, `k_f` 1.0-1.6). A run that fails
/// within its first [`RESTART_BELOW`] monomers therefore starts again, up to [`RESTARTS`]
/// times: attempt `a` draws monomer `k` from stream `a 2^32 + k` and rotates the radii left by
/// `a`, so that other monomers come first. Attempt 0 is the run as it was before restarts
/// existed (same bytes wherever it succeeds).
fn place_polydisperse(
    n: usize,
    seed: u64,
    law: FractalLaw,
    radii: Vec<Real>,
) -> Result<Placed, GrowthError> {
    let mut attempt = 0;
    loop {
        let restart = RestartedStart {
            seed,
            kind: StreamKind::Tunable,
            first: 0,
            attempt,
        };
        let placed = place_polydisperse_with(n, law, restart.radii(&radii), &|k| restart.stream(k));
        match placed {
            Err(GrowthError::TunableInfeasible { placed, .. })
                if placed < RESTART_BELOW && attempt + 1 < RESTARTS =>
            {
                attempt += 1;
            }
            Err(GrowthError::TunableInfeasible {
                placed,
                df,
                kf,
                reason,
            }) if attempt > 0 => {
                return Err(GrowthError::TunableInfeasible {
                    placed,
                    df,
                    kf,
                    reason: format!(
                        "{reason} (in each of {RESTARTS} starts with other first monomers)"
                    ),
                })
            }
            other => return other,
        }
    }
}

/// Attempt `attempt` at placing the monomers `first..` of a run or subcluster (attempt 0 is
/// the first start): monomer `first + k` draws from stream `attempt 2^32 + first + k` of
/// `kind` (indices of monomers are below 2^32), and the radii are rotated left by `attempt`,
/// so that other monomers come first. Full runs ([`place_polydisperse`]) and the subclusters
/// of cluster-cluster runs (`tunable_cc`) restart this way, each with its own rule for when.
pub(super) struct RestartedStart {
    pub seed: u64,
    pub kind: StreamKind,
    pub first: usize,
    pub attempt: u64,
}

impl RestartedStart {
    /// The stream of the `k`-th monomer placed.
    pub fn stream(&self, k: usize) -> crate::rng::EventRng {
        event_stream(
            self.seed,
            self.kind,
            (self.attempt << 32) + (self.first + k) as u64,
        )
    }

    /// `radii` in this attempt's order.
    pub fn radii(&self, radii: &[Real]) -> Vec<Real> {
        let mut mine = radii.to_vec();
        if !mine.is_empty() {
            let turn = (self.attempt as usize) % mine.len();
            mine.rotate_left(turn);
        }
        mine
    }
}

/// [`place_polydisperse`] with monomer `k` drawing from `stream(k)`.
pub(super) fn place_polydisperse_with(
    n: usize,
    law: FractalLaw,
    mut radii: Vec<Real>,
    stream: &dyn Fn(usize) -> crate::rng::EventRng,
) -> Result<Placed, GrowthError> {
    let largest = radii.iter().copied().fold(0.0, Real::max);
    let mut body = Body::new(Some(largest), n);
    let mut trajectories = Vec::with_capacity(n);
    for k in 0..n {
        let mut rng = stream(k);
        let mut tries = 0;
        let mut swaps = 0;
        let x = loop {
            match body.place(k, radii[k], law, &mut rng, &mut tries, POLY_CANDIDATES) {
                Ok(x) => break x,
                Err(why) if swaps < SWAP_TRIES && k + 1 < n => {
                    let _ = why;
                    swaps += 1;
                    let j = rng.random_range(k + 1..n);
                    radii.swap(k, j);
                }
                Err(why) => {
                    let tried = if swaps > 0 {
                        format!(" (and {swaps} others in its place)")
                    } else {
                        String::new()
                    };
                    return Err(infeasible(k, law, why.message(k, Some((radii[k], tried)))));
                }
            }
        };
        trajectories.push(tries);
        body.add(x, radii[k]);
    }
    Ok((body.positions, radii, trajectories))
}

/// Why one monomer cannot be placed.
#[derive(Clone, Copy, Debug)]
enum Unplaced {
    /// The aggregate's own `R_g` already exceeds the law's.
    TooLarge,
    /// No monomer is within contact reach of the distance `G` the law asks.
    NoCandidate(Real),
    /// Every touching position at `G` overlaps a monomer.
    Overlaps,
}

impl Unplaced {
    /// The reason, for monomer `k` of radius `radius` (polydisperse runs, with a note on the
    /// monomers tried in its place).
    fn message(self, k: usize, radius: Option<(Real, String)>) -> String {
        let which = match &radius {
            None => String::new(),
            Some((a, tried)) => format!(" for monomer {k} (radius {a:.3} a_g){tried}"),
        };
        match self {
            Unplaced::TooLarge => "the aggregate is already larger".to_string(),
            Unplaced::NoCandidate(reach) => format!("no monomer lies within contact reach of the distance from the centre of mass the law asks ({reach:.3}){which}"),
            Unplaced::Overlaps => match radius {
                None => "every position the law allows overlaps a monomer".to_string(),
                Some(_) => format!("every position the law allows{which} overlaps a monomer"),
            },
        }
    }
}

/// The aggregate being placed: its monomers, their index (a [`SpatialGrid`] of unit spheres,
/// or a [`SphereGrid`] with radii), the shells of candidates and the running sums of the
/// centres.
struct Body {
    positions: Vec<Point>,
    radii: Vec<Real>,
    grid: SpatialGrid,
    spheres: Option<SphereGrid>,
    largest: Real,
    shells: Shells,
    candidates: Vec<(usize, Real)>,
    sum: Point,
    sum_squares: Real,
}

impl Body {
    /// An empty body of unit spheres (`largest` = `None`) or of spheres up to `largest`.
    fn new(largest: Option<Real>, n: usize) -> Self {
        Self {
            positions: Vec::with_capacity(n),
            radii: Vec::with_capacity(if largest.is_some() { n } else { 0 }),
            grid: SpatialGrid::new(),
            spheres: largest.map(SphereGrid::new),
            largest: largest.unwrap_or(1.0),
            shells: Shells::new(),
            candidates: Vec::new(),
            sum: Point::ZERO,
            sum_squares: 0.0,
        }
    }

    /// Adds a monomer of a checkpoint, which may not fit the grid.
    fn add_checked(&mut self, x: Point, a: Real) -> Result<(), GrowthError> {
        if self.spheres.is_none() {
            self.grid
                .try_insert(x)
                .map_err(|e| GrowthError::BadCheckpoint {
                    reason: e.to_string(),
                })?;
            self.grid_added(x, a);
            return Ok(());
        }
        self.add(x, a);
        Ok(())
    }

    /// Adds a monomer of radius `a` at `x`.
    fn add(&mut self, x: Point, a: Real) {
        match &mut self.spheres {
            None => {
                self.grid.insert(x);
            }
            Some(s) => {
                s.insert(x, a);
            }
        }
        self.grid_added(x, a);
    }

    fn grid_added(&mut self, x: Point, a: Real) {
        if self.spheres.is_some() {
            self.radii.push(a);
        }
        self.shells.add(self.positions.len(), x);
        self.positions.push(x);
        self.sum += x;
        self.sum_squares += x.length_squared();
    }

    fn radius(&self, j: usize) -> Real {
        if self.spheres.is_some() {
            self.radii[j]
        } else {
            1.0
        }
    }

    /// Where monomer `k` of radius `a_k` goes: touching one monomer, overlapping none, at the
    /// distance from the centre at which the law holds for `k + 1` monomers (the module
    /// documentation). `tries` counts the positions tried; at most `max_candidates` of the
    /// shuffled candidates are tried.
    fn place(
        &mut self,
        k: usize,
        a_k: Real,
        law: FractalLaw,
        rng: &mut crate::rng::EventRng,
        tries: &mut u64,
        max_candidates: usize,
    ) -> Result<Point, Unplaced> {
        match k {
            0 => return Ok(Point::ZERO),
            1 => return Ok(random_unit_vector(rng) * (self.radius(0) + a_k)),
            _ => {}
        }
        // Adding a monomer at x raises the central moment sum |x_i - c|^2 by k / (k + 1)
        // |x - c|^2 (parallel axes), which fixes |x - c| for the R_g the law gives k + 1.
        let count = k as Real;
        let c = self.sum / count;
        let inertia = (self.sum_squares - self.sum.length_squared() / count).max(0.0);
        let wanted = (count + 1.0) * law.radius_of_gyration(k + 1).powi(2);
        let reach2 = (count + 1.0) / count * (wanted - inertia);
        if reach2 <= 0.0 {
            return Err(Unplaced::TooLarge);
        }
        let mut reach = reach2.sqrt();
        let radii = self.spheres.is_some().then_some(&self.radii[..]);
        let window = Window {
            radii,
            new: a_k,
            largest: self.largest,
        };
        let mut candidates = std::mem::take(&mut self.candidates);
        self.shells
            .candidates(&self.positions, c, reach, window, &mut candidates);
        if candidates.is_empty() {
            let (farthest, bootstrap) = match radii {
                None => {
                    let d = self
                        .positions
                        .iter()
                        .map(|p| (*p - c).length())
                        .fold(0.0, Real::max);
                    (
                        d + CONTACT_DISTANCE,
                        d + CONTACT_DISTANCE - BOOTSTRAP_MARGIN,
                    )
                }
                Some(r) => {
                    let d = self
                        .positions
                        .iter()
                        .zip(r)
                        .map(|(p, a)| (*p - c).length() + a)
                        .fold(0.0, Real::max);
                    (d + a_k, d + a_k - BOOTSTRAP_MARGIN * a_k)
                }
            };
            if reach > farthest {
                // Too compact to reach the law yet: grow outwards as far as sensible.
                reach = bootstrap;
                self.shells
                    .candidates(&self.positions, c, reach, window, &mut candidates);
            }
        }
        let reach2 = reach * reach;
        if candidates.is_empty() {
            self.candidates = candidates;
            return Err(Unplaced::NoCandidate(reach));
        }
        // Fisher-Yates: candidates in a random order.
        for i in (1..candidates.len()).rev() {
            candidates.swap(i, rng.random_range(0..=i));
        }
        let mut placed = None;
        'search: for &(j, d) in candidates.iter().take(max_candidates) {
            let u = (self.positions[j] - c) / d;
            let contact = self.radius(j) + a_k;
            let along = (reach2 - contact * contact + d * d) / (2.0 * d);
            let across = (reach2 - along * along).max(0.0).sqrt();
            let (e1, e2) = orthonormal_basis(u);
            for _ in 0..ANGLE_TRIES {
                *tries += 1;
                let angle = rng.random_range(0.0..std::f64::consts::TAU);
                let x = c + along * u + across * (angle.cos() * e1 + angle.sin() * e2);
                let free = match &self.spheres {
                    None => !self.grid.any_closer_than(x, CONTACT_DISTANCE - 1e-9),
                    Some(s) => !s.overlaps(x, a_k, 1e-9),
                };
                if free {
                    placed = Some(x);
                    break 'search;
                }
            }
        }
        self.candidates = candidates;
        placed.ok_or(Unplaced::Overlaps)
    }
}

/// The monomers sorted into unit shells of distance from an origin near the centre of mass, so
/// that those at a given distance from the centre are found without a scan of all of them.
struct Shells {
    origin: Point,
    shells: Vec<Vec<u32>>,
}

impl Shells {
    /// The origin is moved (and the shells rebuilt) when the centre of mass strays this far.
    const STRAY: Real = 1.0;

    fn new() -> Self {
        Self {
            origin: Point::ZERO,
            shells: Vec::new(),
        }
    }

    fn add(&mut self, j: usize, p: Point) {
        let shell = (p - self.origin).length() as usize;
        if self.shells.len() <= shell {
            self.shells.resize_with(shell + 1, Vec::new);
        }
        self.shells[shell].push(j as u32);
    }

    /// Fills `candidates` with the monomers `j` (index, distance from `c`) whose distance from
    /// `c` is within contact reach (`2 r0`; `a_j + a_new` with radii) of `reach`, in index
    /// order.
    fn candidates(
        &mut self,
        positions: &[Point],
        c: Point,
        reach: Real,
        window: Window,
        candidates: &mut Vec<(usize, Real)>,
    ) {
        if (c - self.origin).length() > Self::STRAY {
            self.origin = c;
            self.shells.iter_mut().for_each(Vec::clear);
            for (j, p) in positions.iter().enumerate() {
                self.add(j, *p);
            }
        }
        let stray = (c - self.origin).length();
        let widest = window.largest + window.new;
        let low = (reach - widest - stray).max(0.0) as usize;
        let high = ((reach + widest + stray) as usize).min(self.shells.len().saturating_sub(1));
        candidates.clear();
        for shell in self.shells.get(low..=high).unwrap_or(&[]) {
            for &j in shell {
                let d = (positions[j as usize] - c).length();
                let contact = window.radii.map_or(1.0, |r| r[j as usize]) + window.new;
                if (d - reach).abs() <= contact && d > 1e-12 {
                    candidates.push((j as usize, d));
                }
            }
        }
        candidates.sort_unstable_by_key(|&(j, _)| j);
    }
}

/// The radii a candidate search needs: every monomer's (`None`: unit spheres), the new
/// monomer's and the largest.
#[derive(Clone, Copy)]
struct Window<'a> {
    radii: Option<&'a [Real]>,
    new: Real,
    largest: Real,
}

fn infeasible(placed: usize, law: FractalLaw, reason: String) -> GrowthError {
    GrowthError::TunableInfeasible {
        placed: placed as u64,
        df: law.df,
        kf: law.kf,
        reason,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::check_contacts;

    #[test]
    fn every_prefix_from_three_follows_the_law_with_exact_contacts() {
        let law = FractalLaw { df: 1.8, kf: 1.3 };
        let run = TunableGrowth::grow_from(2000, 4, law, None, Vec::new(), GrowthStats::default())
            .unwrap();
        let positions = &run.positions;
        for n in (3..=2000).step_by(7).chain([2000]) {
            let r_g = crate::mass::radius_of_gyration(&positions[..n]);
            let expected = law.radius_of_gyration(n);
            assert!(
                (r_g / expected - 1.0).abs() < 1e-9,
                "N = {n}: {r_g} vs {expected}"
            );
        }
        let check = check_contacts(positions, 1e-9).unwrap();
        assert!(check.is_valid(positions.len(), 1e-9), "{check:?}");
    }

    #[test]
    fn a_law_too_open_for_small_aggregates_is_met_once_they_have_grown() {
        // Three unit spheres reach at most R_g = sqrt(8/3) = 1.63 (a straight chain); D_f = 1.5,
        // k_f = 1 asks 3^(2/3) = 2.08. The run grows outwards until it can follow the law.
        let law = FractalLaw { df: 1.5, kf: 1.0 };
        let run = TunableGrowth::grow_from(500, 1, law, None, Vec::new(), GrowthStats::default())
            .unwrap();
        let positions = &run.positions;
        let r_g = crate::mass::radius_of_gyration(&positions[..2]);
        assert!((r_g - 1.0).abs() < 1e-12);
        let met = (3..=500)
            .find(|&n| {
                let r_g = crate::mass::radius_of_gyration(&positions[..n]);
                (r_g / law.radius_of_gyration(n) - 1.0).abs() < 1e-9
            })
            .unwrap();
        eprintln!("law met from N = {met}");
        assert!(met > 3 && met < 50, "{met}");
        for n in met..=500 {
            let r_g = crate::mass::radius_of_gyration(&positions[..n]);
            assert!(
                (r_g / law.radius_of_gyration(n) - 1.0).abs() < 1e-9,
                "N = {n}"
            );
        }
        let check = check_contacts(positions, 1e-9).unwrap();
        assert!(check.is_valid(positions.len(), 1e-9), "{check:?}");
    }

    #[test]
    fn polydisperse_monomers_follow_the_law_and_swaps_only_reorder_the_radii() {
        let law = FractalLaw { df: 2.1, kf: 1.6 };
        let drawn = crate::growth::radii::lognormal_radii(0, 1500, 1.5);
        let run = TunableGrowth::grow_from(
            1500,
            0,
            law,
            Some(drawn.clone()),
            Vec::new(),
            GrowthStats::default(),
        )
        .unwrap();
        let mut placed = run.radii().unwrap().to_vec();
        let swapped = placed.iter().zip(&drawn).filter(|(a, b)| a != b).count();
        // Seed 0 draws a monomer of 2.27 a_g fifth, which no position of the law fits.
        assert!(swapped > 0, "no swap");
        placed.sort_by(Real::total_cmp);
        let mut sorted = drawn;
        sorted.sort_by(Real::total_cmp);
        assert_eq!(placed, sorted);
        let r_g = crate::mass::radius_of_gyration(&run.positions);
        assert!((r_g / law.radius_of_gyration(1500) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_run_whose_first_monomers_cannot_follow_the_law_restarts() {
        // Seed 15 at D_f = 1.8, k_f = 1.3, sigma_g = 1.5: the first start stops at two
        // monomers, whatever the swaps; a restart with other first monomers grows.
        let law = FractalLaw { df: 1.8, kf: 1.3 };
        let drawn = crate::growth::radii::lognormal_radii(15, 1024, 1.5);
        let first = place_polydisperse_with(1024, law, drawn.clone(), &|k| {
            event_stream(15, StreamKind::Tunable, k as u64)
        });
        assert!(
            matches!(first, Err(GrowthError::TunableInfeasible { placed, .. }) if placed < RESTART_BELOW),
            "{first:?}"
        );
        let run = TunableGrowth::grow_from(
            1024,
            15,
            law,
            Some(drawn.clone()),
            Vec::new(),
            GrowthStats::default(),
        )
        .unwrap();
        let r_g = crate::mass::radius_of_gyration(&run.positions);
        assert!((r_g / law.radius_of_gyration(1024) - 1.0).abs() < 1e-9);
        let mut placed = run.radii().unwrap().to_vec();
        placed.sort_by(Real::total_cmp);
        let mut sorted = drawn;
        sorted.sort_by(Real::total_cmp);
        assert_eq!(placed, sorted);
        let radii = run.radii().unwrap().to_vec();
        let check =
            crate::contact::check_sphere_contacts(&run.positions, Some(&radii), 1e-9).unwrap();
        assert!(check.is_valid(1024, 1e-9), "{check:?}");
    }

    #[test]
    fn a_law_that_cannot_be_continued_fails_naming_how_far_it_got() {
        // D_f = 3, k_f = 12: more compact than unit spheres can be (three would need
        // R_g = 0.63; a touching triangle has 1.15).
        let error = TunableGrowth::grow_from(
            2000,
            1,
            FractalLaw { df: 3.0, kf: 12.0 },
            None,
            Vec::new(),
            GrowthStats::default(),
        )
        .err()
        .unwrap();
        assert!(
            matches!(error, GrowthError::TunableInfeasible { .. }),
            "{error}"
        );
        eprintln!("{error}");
    }
}
