//! `prefetch_cast`: asks for the memory of a sphere cast before it begins. A cast's blocks are
//! known from its ray alone, so the first lines it reads in each stored block can be asked
//! for while an earlier cast runs. Hints only: nothing here changes a result.

use super::sphere_cast::{clip_to_bounds, Walk};
use crate::grid::{SpatialGrid, BLOCK_SIZE};
use crate::math::{Point, Real, Vector, CONTACT_DISTANCE};

/// Blocks looked at along a ray at most: a BPCA cast crosses 11-15 at 10^7-10^8.
const MAX_BLOCKS: usize = 20;
/// Stored blocks whose lines are asked for: a cast ends in its third or fourth.
const STORED_BLOCKS: usize = 4;

/// Asks for the near masks, entry headers and cell tables of the first stored blocks that the
/// cast of a unit sphere from `origin` along the unit vector `direction` (at most
/// `max_distance`) will walk. Kept out of line, and the clip and the walk's start it shares with
/// the cast marked `#[inline]`: without, the cast itself compiled to 10% more instructions.
#[inline(never)]
pub(crate) fn prefetch_cast(
    grid: &SpatialGrid,
    origin: Point,
    direction: Vector,
    max_distance: Real,
) {
    let inverse = Vector::ONE / direction;
    let Some((t_in, t_out)) = clip_to_bounds(grid, origin, direction, inverse, CONTACT_DISTANCE)
    else {
        return;
    };
    let t_out = t_out.min(max_distance);
    if t_in > t_out {
        return;
    }
    let mut walk = Walk::new(origin, direction, inverse, t_in, BLOCK_SIZE);
    let mut stored = 0;
    for _ in 0..MAX_BLOCKS {
        stored += usize::from(grid.prefetch_block_for_cast(walk.cell));
        if stored == STORED_BLOCKS || walk.exit() >= t_out {
            return;
        }
        walk.advance(origin, inverse, BLOCK_SIZE);
    }
}
