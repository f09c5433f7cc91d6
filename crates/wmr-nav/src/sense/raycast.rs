//! Exact traversal of a ray through an occupancy grid (Amanatides and Woo, "A fast voxel
//! traversal algorithm for ray tracing", Eurographics 1987).
//!
//! The ray visits, in order, every cell whose interior it crosses, and stops at the first
//! *blocked* cell (occupied or unknown: the real world has no unknown, so sensing treats unknown
//! as obstacle), at the map's edge, or at the maximum range. A ray through a grid vertex exactly
//! touches the two cells beside the vertex only at that point: it passes on diagonally if both
//! are free and is reflected (a hit on the blocked one) otherwise, so no ray slips between two
//! obstacle cells that meet at a corner.

use crate::map::{Cell, Occupancy, OccupancyGrid};

/// Why a ray stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RayEnd {
    /// It hit this blocked cell.
    Hit(Cell),
    /// Nothing within the maximum range.
    MaxRange,
    /// It left the map (or started off it) before hitting anything.
    MapEdge,
}

/// Result of casting one ray.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// Distance from the origin to where the ray stopped, m: the entry into the hit cell, the
    /// map's edge, or the maximum range.
    pub range: f64,
    /// Why it stopped.
    pub end: RayEnd,
}

/// Casts a ray from `origin` (world m) in direction `angle` (rad, world frame) up to `max_range`
/// (m), calling `visit(cell, entry_distance_m)` for every free cell it crosses before stopping.
///
/// # Examples
/// ```
/// use wmr_nav::map::{Cell, Occupancy, OccupancyGrid};
/// use wmr_nav::sense::{cast_ray, RayEnd};
///
/// let mut g = OccupancyGrid::new(10, 1, 1.0, [0.0, 0.0], Occupancy::Free);
/// g.set(Cell::new(7, 0), Occupancy::Occupied);
/// let hit = cast_ray(&g, [2.5, 0.5], 0.0, 20.0, |_, _| {});
/// assert_eq!(hit.end, RayEnd::Hit(Cell::new(7, 0)));
/// assert!((hit.range - 4.5).abs() < 1e-12);
/// ```
pub fn cast_ray(
    world: &OccupancyGrid,
    origin: [f64; 2],
    angle: f64,
    max_range: f64,
    visit: impl FnMut(Cell, f64),
) -> RayHit {
    traverse(world, origin, angle, max_range, |c| world.get(c) != Occupancy::Free, visit)
}

/// Traces a ray from `origin` (world m) in direction `angle` (rad) over the cells of `grid`
/// without regard to their state, up to `length` (m), calling `visit(cell, entry_distance_m)`
/// for every cell it crosses: the geometry a robot uses to draw a measured beam into its own map.
/// Returns where it stopped ([`RayEnd::MaxRange`] at `length`, or [`RayEnd::MapEdge`]).
pub fn trace_ray(
    grid: &OccupancyGrid,
    origin: [f64; 2],
    angle: f64,
    length: f64,
    visit: impl FnMut(Cell, f64),
) -> RayHit {
    traverse(grid, origin, angle, length, |_| false, visit)
}

/// The traversal behind [`cast_ray`] and [`trace_ray`]: stops at the first cell for which
/// `blocked` holds.
fn traverse(
    world: &OccupancyGrid,
    origin: [f64; 2],
    angle: f64,
    max_range: f64,
    is_blocked: impl Fn(Cell) -> bool,
    mut visit: impl FnMut(Cell, f64),
) -> RayHit {
    let res = world.resolution();
    let [ox, oy] = world.origin();
    let (w, h) = (world.width() as i64, world.height() as i64);
    let fx = (origin[0] - ox) / res;
    let fy = (origin[1] - oy) / res;
    let edge = RayHit { range: 0.0, end: RayEnd::MapEdge };
    if !(fx.is_finite() && fy.is_finite() && angle.is_finite()) || fx < 0.0 || fy < 0.0 {
        return edge;
    }
    let (dy, dx) = angle.sin_cos();
    // Start in the cell the ray enters (on a boundary, the one on the ray's side).
    let start =
        |f: f64, d: f64| if d < 0.0 && f == f.floor() { f as i64 - 1 } else { f.floor() as i64 };
    let (mut c, mut u) = (start(fx, dx), start(fy, dy));
    let axis = |f: f64, d: f64, i: i64| -> (i64, f64, f64) {
        if d > 0.0 {
            (1, (i as f64 + 1.0 - f) / d, 1.0 / d)
        } else if d < 0.0 {
            (-1, (f - i as f64) / -d, -1.0 / d)
        } else {
            (0, f64::INFINITY, f64::INFINITY)
        }
    };
    let (step_c, mut t_c, delta_c) = axis(fx, dx, c);
    let (step_u, mut t_u, delta_u) = axis(fy, dy, u);
    let r_max = if max_range.is_finite() { (max_range / res).max(0.0) } else { f64::INFINITY };
    let inside = |c: i64, u: i64| c >= 0 && u >= 0 && c < w && u < h;
    let cell = |c: i64, u: i64| Cell::new(c as u32, (h - 1 - u) as u32);
    let blocked = |c: i64, u: i64| is_blocked(cell(c, u));
    let mut t = 0.0;
    loop {
        if !inside(c, u) {
            return RayHit { range: t * res, end: RayEnd::MapEdge };
        }
        if blocked(c, u) {
            return RayHit { range: t * res, end: RayEnd::Hit(cell(c, u)) };
        }
        visit(cell(c, u), t * res);
        let t_next = t_c.min(t_u);
        if t_next >= r_max {
            return RayHit { range: max_range, end: RayEnd::MaxRange };
        }
        if (t_c - t_u).abs() <= 1e-9 * t_next.max(1.0) {
            // Exactly through a vertex: the side cells are touched at a point only.
            for (sc, su) in [(c + step_c, u), (c, u + step_u)] {
                if inside(sc, su) && blocked(sc, su) {
                    return RayHit { range: t_next * res, end: RayEnd::Hit(cell(sc, su)) };
                }
            }
            c += step_c;
            u += step_u;
            t_c += delta_c;
            t_u += delta_u;
        } else if t_c < t_u {
            c += step_c;
            t_c += delta_c;
        } else {
            u += step_u;
            t_u += delta_u;
        }
        t = t_next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn starting_on_a_boundary_looks_into_the_cell_ahead() {
        let mut g = OccupancyGrid::new(4, 1, 1.0, [0.0, 0.0], Occupancy::Free);
        g.set(Cell::new(2, 0), Occupancy::Occupied);
        // At x = 2 (left face of the occupied cell) looking -x: sees cells 1 and 0, then the edge.
        let mut seen = Vec::new();
        let hit = cast_ray(&g, [2.0, 0.5], std::f64::consts::PI, 10.0, |c, _| seen.push(c.col));
        assert_eq!(hit.end, RayEnd::MapEdge);
        assert_relative_eq!(hit.range, 2.0, epsilon = 1e-12);
        assert_eq!(seen, vec![1, 0]);
        // Off the map.
        assert_eq!(cast_ray(&g, [-0.1, 0.5], 0.0, 10.0, |_, _| {}).end, RayEnd::MapEdge);
    }
}
