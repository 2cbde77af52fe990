//! The growing target of sequential (particle-cluster and hierarchical) growth: its grid and a
//! bounding sphere kept up to date in O(1) per monomer.

use crate::distance_bound::DistanceBound;
use crate::grid::SpatialGrid;
use crate::math::{Point, Real};
use serde::{Deserialize, Serialize};

/// A target that grows by single monomers, with a sphere that encloses every centre.
///
/// The sphere's centre is the centre of mass at the last re-centring, and its radius is the
/// exact largest centre distance from that centre. Re-centring costs O(N) and happens each
/// time N doubles, so it costs O(1) per monomer and keeps the sphere close to the smallest
/// one about the centre of mass.
pub(crate) struct GrowingTarget {
    grid: SpatialGrid,
    bookkeeping: TargetBookkeeping,
    /// The distance bound of Brownian walks with jumps (kept only for them).
    bound: Option<DistanceBound>,
    /// Monomers counted in the bookkeeping but not yet in the grid and the bound
    /// ([`GrowingTarget::add_pending`]).
    pending: Vec<Point>,
}

/// Everything about a target besides its monomers, bit for bit (for checkpoints).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TargetBookkeeping {
    /// Sum of all centres, as `f64` bit patterns.
    sum_bits: [u64; 3],
    center_bits: [u64; 3],
    radius_bits: u64,
    next_recentre: usize,
    /// Sums of `x x^T` (xx, yy, zz, xy, xz, yz), as `f64` bit patterns (for the inertia).
    #[serde(default)]
    second_moment_bits: [u64; 6],
}

impl TargetBookkeeping {
    fn sum(&self) -> Point {
        Point::from_array(self.sum_bits.map(f64::from_bits))
    }

    fn center(&self) -> Point {
        Point::from_array(self.center_bits.map(f64::from_bits))
    }

    fn radius(&self) -> Real {
        f64::from_bits(self.radius_bits)
    }
}

fn bits(p: Point) -> [u64; 3] {
    p.to_array().map(f64::to_bits)
}

impl GrowingTarget {
    /// An empty target; `compact` targets (grown from single monomers) use the grid layout
    /// that is fastest for dense aggregates.
    pub(crate) fn new(compact: bool) -> Self {
        Self {
            grid: if compact {
                SpatialGrid::new_compact()
            } else {
                SpatialGrid::new()
            },
            bookkeeping: TargetBookkeeping {
                sum_bits: bits(Point::ZERO),
                center_bits: bits(Point::ZERO),
                radius_bits: 0.0f64.to_bits(),
                next_recentre: 1,
                second_moment_bits: [0.0f64.to_bits(); 6],
            },
            bound: None,
            pending: Vec::new(),
        }
    }

    /// The target keeping a [`DistanceBound`] of its monomers from now on (built from those
    /// it holds).
    pub(crate) fn with_distance_bound(mut self) -> Self {
        let mut bound = DistanceBound::new();
        self.grid.for_each_position(|p| bound.insert(p));
        self.bound = Some(bound);
        self
    }

    /// The distance bound, if the target keeps one (without the pending monomers).
    pub(crate) fn distance_bound(&self) -> Option<&DistanceBound> {
        debug_assert!(self.pending.is_empty());
        self.bound.as_ref()
    }

    /// A target rebuilt from its monomers in insertion order and its saved bookkeeping, with
    /// room reserved for the `room` monomers it will hold in all ([`SpatialGrid::reserve`]);
    /// fails only if the positions overlap too heavily to index (a damaged checkpoint).
    pub(crate) fn restore(
        positions: &[Point],
        bookkeeping: TargetBookkeeping,
        compact: bool,
        room: usize,
    ) -> Result<Self, crate::grid::GridFull> {
        let mut grid = if compact {
            SpatialGrid::new_compact()
        } else {
            SpatialGrid::new()
        };
        grid.reserve(room);
        for p in positions {
            grid.try_insert(*p)?;
        }
        Ok(Self {
            grid,
            bookkeeping,
            bound: None,
            pending: Vec::new(),
        })
    }

    /// Makes room for `additional` more monomers where it pays ([`SpatialGrid::reserve`]).
    pub(crate) fn reserve(&mut self, additional: usize) {
        self.grid.reserve(additional);
    }

    pub(crate) fn bookkeeping(&self) -> TargetBookkeeping {
        self.bookkeeping
    }

    /// The grid of the monomers (without the pending ones).
    pub(crate) fn grid(&self) -> &SpatialGrid {
        debug_assert!(self.pending.is_empty());
        &self.grid
    }

    pub(crate) fn into_grid(mut self) -> SpatialGrid {
        self.flush();
        self.grid
    }

    /// Monomers, the pending ones included.
    pub(crate) fn len(&self) -> usize {
        self.grid.len() + self.pending.len()
    }

    /// Sum of all centres (for the centre of mass).
    pub(crate) fn sum(&self) -> Point {
        self.bookkeeping.sum()
    }

    /// Centre and radius of a sphere that contains every monomer centre.
    pub(crate) fn bounding_sphere(&self) -> (Point, Real) {
        (self.bookkeeping.center(), self.bookkeeping.radius())
    }

    /// Centre of mass.
    pub(crate) fn center_of_mass(&self) -> Point {
        self.sum() / self.len().max(1) as Real
    }

    /// Inertia tensor about the centre of mass in `m0 r0^2`, monomers as solid spheres
    /// ([`crate::mass::inertia_from_central_moments`]), from the running second moments.
    pub(crate) fn inertia(&self) -> glam::DMat3 {
        let n = self.len();
        let c = self.center_of_mass();
        let s = self.bookkeeping.second_moment_bits.map(f64::from_bits);
        let m = n as Real;
        let central = [
            s[0] - m * c.x * c.x,
            s[1] - m * c.y * c.y,
            s[2] - m * c.z * c.z,
            s[3] - m * c.x * c.y,
            s[4] - m * c.x * c.z,
            s[5] - m * c.y * c.z,
        ];
        crate::mass::inertia_from_central_moments(n, central)
    }

    /// The target as thermal motion sees it: its mass and inertia tensor.
    pub(crate) fn thermal_body(&self) -> crate::motion::ThermalBody {
        crate::motion::ThermalBody {
            mass: self.len() as Real,
            inertia: self.inertia(),
        }
    }

    /// The sphere about the centre of mass that holds every centre (the launch sphere grown by
    /// the centre's offset from its centre): the frame in which a target spins.
    pub(crate) fn spin_sphere(&self) -> (Point, Real) {
        let (center, radius) = self.bounding_sphere();
        let com = self.center_of_mass();
        (com, radius + (com - center).length())
    }

    /// Radius of gyration about the centre of mass, from the running second moments.
    pub(crate) fn radius_of_gyration(&self) -> Real {
        let n = self.len().max(1) as Real;
        let s = self.bookkeeping.second_moment_bits.map(f64::from_bits);
        ((s[0] + s[1] + s[2]) / n - self.center_of_mass().length_squared())
            .max(0.0)
            .sqrt()
    }

    pub(crate) fn add(&mut self, p: Point) {
        debug_assert!(self.pending.is_empty());
        self.grid.insert(p);
        if let Some(bound) = &mut self.bound {
            bound.insert(p);
        }
        self.account(p);
    }

    /// Adds `p` to the bookkeeping now and to the grid and the bound at the next
    /// [`GrowingTarget::flush`] (or re-centring): the same target once flushed, with the
    /// insertions of many monomers made together, on two threads.
    pub(crate) fn add_pending(&mut self, p: Point) {
        self.pending.push(p);
        self.account(p);
    }

    /// Inserts the pending monomers into the grid and the bound, in order (the grid beside
    /// the bound's coarse levels, [`DistanceBound::extend_beside`]).
    pub(crate) fn flush(&mut self) {
        if self.pending.is_empty() {
            return;
        }
        let pending = std::mem::take(&mut self.pending);
        let grid = &mut self.grid;
        let mut into_grid = || {
            for p in &pending {
                grid.insert(*p);
            }
        };
        match &mut self.bound {
            Some(bound) => bound.extend_beside(&pending, into_grid),
            None => into_grid(),
        }
        self.pending = pending;
        self.pending.clear();
    }

    /// Counts `p`, which is in the grid or pending, in the sums and the sphere.
    fn account(&mut self, p: Point) {
        let book = &mut self.bookkeeping;
        book.sum_bits = bits(book.sum() + p);
        let products = [
            p.x * p.x,
            p.y * p.y,
            p.z * p.z,
            p.x * p.y,
            p.x * p.z,
            p.y * p.z,
        ];
        for (sum, product) in book.second_moment_bits.iter_mut().zip(products) {
            *sum = (f64::from_bits(*sum) + product).to_bits();
        }
        let len = self.len();
        if len >= self.bookkeeping.next_recentre {
            self.flush();
            let book = &mut self.bookkeeping;
            let center = book.sum() / len as Real;
            let mut radius2: Real = 0.0;
            self.grid
                .for_each_position(|q| radius2 = radius2.max((q - center).length_squared()));
            book.center_bits = bits(center);
            book.radius_bits = radius2.sqrt().to_bits();
            book.next_recentre = 2 * len;
        } else {
            let book = &mut self.bookkeeping;
            book.radius_bits = book.radius().max((p - book.center()).length()).to_bits();
        }
    }
}
