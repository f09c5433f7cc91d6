//! The occupancy grid: cells, resolution, origin and the world <-> cell transforms (world points
//! to cells and row-major indices, and back to cell centres).
//!
//! Row 0 is the *top* row (the first line of a Moving AI map, the first row of a ROS image);
//! world y points up (ROS convention). The centre of cell (col, row) lies at
//! `x = ox + (col + 0.5) * res`, `y = oy + (height - 1 - row + 0.5) * res`, where `(ox, oy)` is the
//! world position of the lower-left corner of the lower-left cell.

use serde::{Deserialize, Serialize};

/// State of one grid cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[repr(u8)]
pub enum Occupancy {
    /// Known free space.
    Free = 0,
    /// Known obstacle.
    Occupied = 1,
    /// Not observed (ROS maps: between the thresholds).
    Unknown = 2,
}

/// A cell address: column (x, grows right) and row (y, grows *down*, row 0 = top).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize,
)]
pub struct Cell {
    /// Column, 0 = left.
    pub col: u32,
    /// Row, 0 = top.
    pub row: u32,
}

impl Cell {
    /// A cell from column and row.
    pub const fn new(col: u32, row: u32) -> Self {
        Self { col, row }
    }
}

/// A rectangular occupancy grid with metric resolution and origin.
#[derive(Debug, Clone, PartialEq)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    /// Cell edge length, m.
    resolution: f64,
    /// World position (m) of the lower-left corner of the lower-left cell.
    origin: [f64; 2],
    cells: Vec<Occupancy>,
}

impl OccupancyGrid {
    /// A grid of `width x height` cells, all `fill`.
    ///
    /// # Panics
    /// If `resolution` is not finite and positive (loaders validate before calling).
    pub fn new(
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        fill: Occupancy,
    ) -> Self {
        assert!(resolution.is_finite() && resolution > 0.0, "resolution must be positive");
        Self { width, height, resolution, origin, cells: vec![fill; width * height] }
    }

    /// A grid from row-major cells (row 0 first).
    ///
    /// # Panics
    /// If `cells.len() != width * height` or the resolution is not positive.
    pub fn from_cells(
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        cells: Vec<Occupancy>,
    ) -> Self {
        assert_eq!(cells.len(), width * height, "cell count must be width * height");
        assert!(resolution.is_finite() && resolution > 0.0, "resolution must be positive");
        Self { width, height, resolution, origin, cells }
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Cell edge length, m.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    /// World position (m) of the lower-left corner of the map.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }
    /// Number of cells.
    pub fn len(&self) -> usize {
        self.cells.len()
    }
    /// True if the grid has no cells.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }
    /// All cells, row-major, row 0 (top) first.
    pub fn cells(&self) -> &[Occupancy] {
        &self.cells
    }
    /// Mutable access to all cells.
    pub fn cells_mut(&mut self) -> &mut [Occupancy] {
        &mut self.cells
    }
    /// Row-major index of a cell.
    #[inline]
    pub fn index(&self, c: Cell) -> usize {
        c.row as usize * self.width + c.col as usize
    }
    /// The cell at a row-major index.
    #[inline]
    pub fn cell_at(&self, index: usize) -> Cell {
        Cell::new((index % self.width) as u32, (index / self.width) as u32)
    }
    /// True if the cell lies on the grid.
    pub fn contains(&self, col: i64, row: i64) -> bool {
        col >= 0 && row >= 0 && (col as usize) < self.width && (row as usize) < self.height
    }
    /// State of a cell.
    #[inline]
    pub fn get(&self, c: Cell) -> Occupancy {
        self.cells[self.index(c)]
    }
    /// Sets the state of a cell.
    pub fn set(&mut self, c: Cell, v: Occupancy) {
        let i = self.index(c);
        self.cells[i] = v;
    }
    /// World coordinates (m) of a cell's centre.
    pub fn cell_to_world(&self, c: Cell) -> [f64; 2] {
        [
            self.origin[0] + (c.col as f64 + 0.5) * self.resolution,
            self.origin[1] + ((self.height - 1 - c.row as usize) as f64 + 0.5) * self.resolution,
        ]
    }
    /// The cell not shown free (occupied or unknown) whose square lies nearest the world point
    /// `p`, with that distance (m), if one lies within `search` m; the first of equals in
    /// row-then-column order from the bottom. Cells off the map do not count; a non-finite point
    /// has none.
    pub fn nearest_blocked(&self, p: [f64; 2], search: f64) -> Option<(f64, Cell)> {
        let res = self.resolution;
        let fx = (p[0] - self.origin[0]) / res;
        let fy = (p[1] - self.origin[1]) / res;
        if !fx.is_finite() || !fy.is_finite() {
            return None;
        }
        let reach = (search / res).ceil() as i64 + 1;
        let (cx, cy) = (fx.floor() as i64, fy.floor() as i64);
        let h = self.height as i64;
        let mut best: Option<(f64, Cell)> = None;
        for uy in cy - reach..=cy + reach {
            for ux in cx - reach..=cx + reach {
                let row = h - 1 - uy;
                if !self.contains(ux, row) {
                    continue;
                }
                let cell = Cell::new(ux as u32, row as u32);
                if self.get(cell) == Occupancy::Free {
                    continue;
                }
                let dx = (ux as f64 - fx).max(fx - (ux as f64 + 1.0)).max(0.0);
                let dy = (uy as f64 - fy).max(fy - (uy as f64 + 1.0)).max(0.0);
                let d = (dx * dx + dy * dy).sqrt() * res;
                if d <= search && best.is_none_or(|(b, _)| d < b) {
                    best = Some((d, cell));
                }
            }
        }
        best
    }
    /// The cell containing a world point, or `None` off the map (or for a non-finite point).
    pub fn world_to_cell(&self, p: [f64; 2]) -> Option<Cell> {
        let fx = (p[0] - self.origin[0]) / self.resolution;
        let fy = (p[1] - self.origin[1]) / self.resolution;
        if !fx.is_finite() || !fy.is_finite() || fx < 0.0 || fy < 0.0 {
            return None;
        }
        let (col, up) = (fx.floor() as usize, fy.floor() as usize);
        if col >= self.width || up >= self.height {
            return None;
        }
        Some(Cell::new(col as u32, (self.height - 1 - up) as u32))
    }
    /// The row-major index of the cell containing a world point (m), or `None` off the map (or
    /// for a non-finite point): [`OccupancyGrid::world_to_cell`] then [`OccupancyGrid::index`].
    #[inline]
    pub fn world_to_index(&self, p: [f64; 2]) -> Option<usize> {
        self.world_to_cell(p).map(|c| self.index(c))
    }
    /// World coordinates (m) of the centre of the cell at a row-major index:
    /// [`OccupancyGrid::cell_at`] then [`OccupancyGrid::cell_to_world`].
    #[inline]
    pub fn index_to_world(&self, index: usize) -> [f64; 2] {
        self.cell_to_world(self.cell_at(index))
    }
    /// Width and height of the map, m.
    pub fn extent(&self) -> [f64; 2] {
        [self.width as f64 * self.resolution, self.height as f64 * self.resolution]
    }
    /// True where a cell counts as blocked, `unknown_blocked` saying how unknown cells count.
    #[inline]
    pub fn is_blocked(&self, c: Cell, unknown_blocked: bool) -> bool {
        match self.get(c) {
            Occupancy::Free => false,
            Occupancy::Occupied => true,
            Occupancy::Unknown => unknown_blocked,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn world_cell_round_trip() {
        let g = OccupancyGrid::new(10, 5, 0.4, [-1.0, 2.0], Occupancy::Free);
        let c = Cell::new(3, 1);
        let p = g.cell_to_world(c);
        assert_relative_eq!(p[0], -1.0 + 3.5 * 0.4);
        assert_relative_eq!(p[1], 2.0 + 3.5 * 0.4);
        assert_eq!(g.world_to_cell(p), Some(c));
        assert_eq!(g.world_to_cell([-1.01, 2.0]), None);
        assert_eq!(g.world_to_cell([f64::NAN, 2.0]), None);
        assert_eq!(g.world_to_cell([-1.0 + 4.0, 2.0]), None);
        assert_eq!(g.world_to_cell([-1.0, 2.0]), Some(Cell::new(0, 4)));
    }

    #[test]
    fn world_index_round_trip() {
        let g = OccupancyGrid::new(10, 5, 0.4, [-1.0, 2.0], Occupancy::Free);
        for i in 0..g.len() {
            let p = g.index_to_world(i);
            assert_eq!(p, g.cell_to_world(g.cell_at(i)));
            assert_eq!(g.world_to_index(p), Some(i));
        }
        assert_eq!(g.world_to_index([-1.0, 2.0]), Some(g.index(Cell::new(0, 4))));
        assert_eq!(g.world_to_index([-1.01, 2.0]), None);
        assert_eq!(g.world_to_index([2.0, f64::INFINITY]), None);
    }
}
