//! Collision checks of the robot's disc against a ground-truth occupancy grid.

use crate::map::OccupancyGrid;

/// Distance (m) from `p` to the nearest occupied (or unknown) cell square within `search` m,
/// or `f64::INFINITY` if none is that close. Cells off the map do not count.
pub fn clearance(world: &OccupancyGrid, p: [f64; 2], search: f64) -> f64 {
    if !(p[0].is_finite() && p[1].is_finite()) {
        return 0.0;
    }
    world.nearest_blocked(p, search).map_or(f64::INFINITY, |(d, _)| d)
}

/// True if a disc of `radius` m centred at `p` overlaps a non-free cell.
pub fn disc_collides(world: &OccupancyGrid, p: [f64; 2], radius: f64) -> bool {
    clearance(world, p, radius) < radius
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{Cell, Occupancy};
    use approx::assert_relative_eq;

    #[test]
    fn clearance_to_a_wall() {
        let mut g = OccupancyGrid::new(10, 10, 0.5, [0.0, 0.0], Occupancy::Free);
        // wall column at x in [2.5, 3.0)
        for row in 0..10 {
            g.set(Cell::new(5, row), Occupancy::Occupied);
        }
        assert_relative_eq!(clearance(&g, [2.0, 2.2], 2.0), 0.5, epsilon = 1e-12);
        assert_relative_eq!(clearance(&g, [3.4, 2.2], 2.0), 0.4, epsilon = 1e-12);
        assert!(clearance(&g, [0.2, 2.2], 1.0).is_infinite());
        assert!(disc_collides(&g, [2.3, 1.0], 0.25));
        assert!(!disc_collides(&g, [2.2, 1.0], 0.25));
    }
}
