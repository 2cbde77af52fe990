//! The contact network of an aggregate: the invariants of exact hit-and-stick (paper
//! `ch2-methods`): every monomer touches another at distance 2, no pair is closer, and the
//! aggregate is one connected body.

use crate::grid::{GridFull, SpatialGrid};
use crate::math::{Point, Real, CONTACT_DISTANCE};
use crate::sphere_grid::SphereGrid;
use serde::Serialize;

/// Contact statistics of a set of unit spheres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactCheck {
    /// Smallest centre distance among pairs closer than `2 + tolerance` (infinite if none).
    /// With radii: `2 + min (d_ij - a_i - a_j)`, the distance unit spheres with the smallest
    /// gap would have, so that the same bounds apply.
    pub min_distance: Real,
    /// Monomers whose nearest neighbour is farther than `2 + tolerance`.
    pub isolated: usize,
    /// Pairs at distance `2 +- tolerance`.
    pub contacts: usize,
    /// Connected components of the contact graph.
    pub components: usize,
}

impl ContactCheck {
    /// Whether the set is one rigid hit-and-stick aggregate within `tolerance`.
    pub fn is_valid(&self, n: usize, tolerance: Real) -> bool {
        (n < 2 || self.min_distance >= CONTACT_DISTANCE - tolerance)
            && self.isolated == 0
            && self.components == 1.min(n)
    }
}

/// Walks the contact graph of unit spheres at `positions`: pairs closer than
/// `2 + tolerance` are joined, and `pair(d)` is called once per such pair with its centre
/// distance. Returns `(isolated, components)`: monomers joined to none (when there are two or
/// more), and connected parts. Fails only for input so heavily overlapping that it cannot be
/// indexed. [`check_contacts`] and the import check both read the graph through this.
pub(crate) fn contact_graph(
    positions: &[Point],
    tolerance: Real,
    pair: impl FnMut(Real),
) -> Result<(usize, usize), GridFull> {
    let grid = SpatialGrid::try_from_points(positions)?;
    let reach = CONTACT_DISTANCE + tolerance;
    Ok(walk_graph(
        positions.len(),
        |i, joined| {
            let p = positions[i];
            grid.for_each_within(p, reach, |j, q| joined(j, (q - p).length()));
        },
        pair,
    ))
}

/// The contact graph of spheres of radii `radii` (one per monomer, finite and > 0): as
/// [`contact_graph`], with pairs whose gap `d_ij - a_i - a_j` is below `tolerance` joined and
/// `pair(gap)` called once per such pair. `None` radii are unit spheres ([`contact_graph`],
/// with the gap `d - 2`).
pub(crate) fn sphere_contact_graph(
    positions: &[Point],
    radii: Option<&[Real]>,
    tolerance: Real,
    mut pair: impl FnMut(Real),
) -> Result<(usize, usize), GridFull> {
    let Some(radii) = radii else {
        return contact_graph(positions, tolerance, |d| pair(d - CONTACT_DISTANCE));
    };
    let grid = SphereGrid::from_spheres(positions, radii);
    Ok(walk_graph(
        positions.len(),
        |i, joined| {
            let (p, a) = (positions[i], radii[i]);
            grid.for_each_near(p, |j, q, b| {
                let gap = (q - p).length() - (a + b);
                if gap < tolerance {
                    joined(j, gap);
                }
            });
        },
        pair,
    ))
}

/// Union-find over `n` monomers: `joined_to(i, joined)` calls `joined(j, value)` for every
/// monomer `j` joined to `i` (itself included or not), and `pair(value)` is called once per
/// pair. Returns `(isolated, components)` as [`contact_graph`].
fn walk_graph(
    n: usize,
    mut joined_to: impl FnMut(usize, &mut dyn FnMut(u32, Real)),
    mut pair: impl FnMut(Real),
) -> (usize, usize) {
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn root(parent: &mut [u32], mut i: u32) -> u32 {
        while parent[i as usize] != i {
            parent[i as usize] = parent[parent[i as usize] as usize];
            i = parent[i as usize];
        }
        i
    }
    let mut isolated = 0;
    for i in 0..n {
        let mut touching = false;
        joined_to(i, &mut |j, value| {
            if j as usize == i {
                return;
            }
            touching = true;
            if (j as usize) > i {
                pair(value);
                let (x, y) = (root(&mut parent, i as u32), root(&mut parent, j));
                parent[x.max(y) as usize] = x.min(y);
            }
        });
        if !touching && n > 1 {
            isolated += 1;
        }
    }
    let components = (0..n as u32).filter(|&i| root(&mut parent, i) == i).count();
    (isolated, components)
}

/// [`check_contacts`] for spheres of radii `radii` (`None`: unit spheres, exactly
/// [`check_contacts`]): contacts are pairs at `a_i + a_j +- tolerance`.
pub fn check_sphere_contacts(
    positions: &[Point],
    radii: Option<&[Real]>,
    tolerance: Real,
) -> Result<ContactCheck, GridFull> {
    if radii.is_none() {
        return check_contacts(positions, tolerance);
    }
    let (mut min_gap, mut contacts) = (Real::INFINITY, 0);
    let (isolated, components) = sphere_contact_graph(positions, radii, tolerance, |gap| {
        min_gap = min_gap.min(gap);
        contacts += 1;
    })?;
    Ok(ContactCheck {
        min_distance: CONTACT_DISTANCE + min_gap,
        isolated,
        contacts,
        components,
    })
}

/// Checks the contact invariants with pairs closer than `2 + tolerance` counted as contacts.
/// Fails only for input so heavily overlapping that it cannot be indexed.
pub fn check_contacts(positions: &[Point], tolerance: Real) -> Result<ContactCheck, GridFull> {
    let (mut min_distance, mut contacts) = (Real::INFINITY, 0);
    let (isolated, components) = contact_graph(positions, tolerance, |d| {
        min_distance = min_distance.min(d);
        contacts += 1;
    })?;
    Ok(ContactCheck {
        min_distance,
        isolated,
        contacts,
        components,
    })
}
