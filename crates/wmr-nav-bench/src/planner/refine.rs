//! Finer copies of a map for the scaling runs: each cell split into `k x k` cells of the same
//! occupancy (the map's geometry unchanged, `k^2` times the cells), as a SLAM map made at a finer
//! resolution of the same building would roughly be.

use wmr_nav::map::{Cell, OccupancyGrid};

/// `grid` with every cell split into `k x k` cells (`k >= 1`), resolution divided by `k`.
pub(crate) fn refine(grid: &OccupancyGrid, k: usize) -> OccupancyGrid {
    let (w, h) = (grid.width() * k, grid.height() * k);
    let cells = (0..w * h)
        .map(|i| grid.get(Cell::new(((i % w) / k) as u32, ((i / w) / k) as u32)))
        .collect();
    OccupancyGrid::from_cells(w, h, grid.resolution() / k as f64, grid.origin(), cells)
}

/// The cell of the refined map at the centre of the `k x k` block of coarse cell `(col, row)`.
pub(crate) fn refined_cell((col, row): (usize, usize), k: usize) -> (usize, usize) {
    (col * k + k / 2, row * k + k / 2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use wmr_nav::map::Occupancy;

    #[test]
    fn each_cell_becomes_a_block() {
        let mut g = OccupancyGrid::new(3, 2, 0.1, [1.0, 2.0], Occupancy::Free);
        g.set(Cell::new(2, 0), Occupancy::Occupied);
        g.set(Cell::new(0, 1), Occupancy::Unknown);
        let f = refine(&g, 2);
        assert_eq!((f.width(), f.height(), f.origin()), (6, 4, [1.0, 2.0]));
        assert!((f.resolution() - 0.05).abs() < 1e-15);
        for r in 0..4u32 {
            for c in 0..6u32 {
                assert_eq!(f.get(Cell::new(c, r)), g.get(Cell::new(c / 2, r / 2)), "({c}, {r})");
            }
        }
        assert_eq!(refined_cell((2, 1), 2), (5, 3));
        assert_eq!(refine(&g, 1), g);
    }
}
