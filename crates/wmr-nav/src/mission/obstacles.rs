//! Obstacles that the map does not show, given as shapes in world metres (config `[[mission.obstacles]]`).

use crate::map::{Cell, Occupancy, OccupancyGrid};
use crate::param::{require, InvalidParam};
use serde::{Deserialize, Serialize};

/// A shape in world coordinates, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(tag = "shape", rename_all = "lowercase", deny_unknown_fields)]
pub enum Shape {
    /// Axis-aligned rectangle from `(x0, y0)` to `(x1, y1)`, m.
    Rect {
        /// Lower-left x, m.
        x0: f64,
        /// Lower-left y, m.
        y0: f64,
        /// Upper-right x, m.
        x1: f64,
        /// Upper-right y, m.
        y1: f64,
    },
    /// Disc of radius `r` centred at `(x, y)`, m.
    Circle {
        /// Centre x, m.
        x: f64,
        /// Centre y, m.
        y: f64,
        /// Radius, m.
        r: f64,
    },
}

impl Shape {
    /// Checks all coordinates are finite and sizes positive.
    ///
    /// # Errors
    /// [`InvalidParam`] for `mission.obstacles`, showing the shape.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        const NAME: &str = "mission.obstacles";
        match *self {
            Shape::Rect { x0, y0, x1, y1 } => {
                let shape = format_args!("rect ({x0}, {y0})-({x1}, {y1})");
                let finite = [x0, y0, x1, y1].iter().all(|v| v.is_finite());
                require(finite, NAME, shape, "a rectangle with finite corners")?;
                let rule = "a non-empty rectangle (x1 > x0 and y1 > y0)";
                require(x1 > x0 && y1 > y0, NAME, shape, rule)
            }
            Shape::Circle { x, y, r } => {
                let shape = format_args!("circle at ({x}, {y}) of radius {r}");
                let ok = x.is_finite() && y.is_finite() && r.is_finite() && r > 0.0;
                require(ok, NAME, shape, "a circle with a finite centre and a finite radius > 0")
            }
        }
    }

    /// True if the shape overlaps the square cell centred at `c` with edge `res`.
    fn overlaps_cell(&self, c: [f64; 2], res: f64) -> bool {
        let h = res / 2.0;
        match *self {
            Shape::Rect { x0, y0, x1, y1 } => {
                c[0] + h > x0 && c[0] - h < x1 && c[1] + h > y0 && c[1] - h < y1
            }
            Shape::Circle { x, y, r } => {
                let dx = (x - c[0]).abs() - h;
                let dy = (y - c[1]).abs() - h;
                let (dx, dy) = (dx.max(0.0), dy.max(0.0));
                dx * dx + dy * dy < r * r
            }
        }
    }

    /// Bounding box `[xmin, ymin, xmax, ymax]`, m.
    pub fn bounds(&self) -> [f64; 4] {
        match *self {
            Shape::Rect { x0, y0, x1, y1 } => [x0, y0, x1, y1],
            Shape::Circle { x, y, r } => [x - r, y - r, x + r, y + r],
        }
    }

    /// Marks every cell the shape overlaps as occupied; returns the cells changed.
    pub fn paint(&self, grid: &mut OccupancyGrid) -> Vec<Cell> {
        let res = grid.resolution();
        let b = self.bounds();
        let (Some(lo), Some(hi)) = (clamp_cell(grid, [b[0], b[1]]), clamp_cell(grid, [b[2], b[3]]))
        else {
            return Vec::new();
        };
        let mut changed = Vec::new();
        for row in hi.row..=lo.row {
            for col in lo.col..=hi.col {
                let cell = Cell::new(col, row);
                if self.overlaps_cell(grid.cell_to_world(cell), res)
                    && grid.get(cell) != Occupancy::Occupied
                {
                    grid.set(cell, Occupancy::Occupied);
                    changed.push(cell);
                }
            }
        }
        changed
    }
}

/// The cell containing `p` after clamping `p` onto the map, or `None` for an empty map.
fn clamp_cell(grid: &OccupancyGrid, p: [f64; 2]) -> Option<Cell> {
    if grid.is_empty() {
        return None;
    }
    let o = grid.origin();
    let e = grid.extent();
    let eps = grid.resolution() * 1e-9;
    let x = p[0].clamp(o[0], o[0] + e[0] - eps);
    let y = p[1].clamp(o[1], o[1] + e[1] - eps);
    grid.world_to_cell([x, y])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paints_rectangles_and_circles() {
        let mut g = OccupancyGrid::new(10, 10, 1.0, [0.0, 0.0], Occupancy::Free);
        let n = Shape::Rect { x0: 2.0, y0: 2.0, x1: 4.0, y1: 3.0 }.paint(&mut g);
        assert_eq!(n.len(), 2);
        assert_eq!(g.get(g.world_to_cell([2.5, 2.5]).unwrap()), Occupancy::Occupied);
        assert_eq!(g.get(g.world_to_cell([4.5, 2.5]).unwrap()), Occupancy::Free);
        let c = Shape::Circle { x: 7.0, y: 7.0, r: 0.9 }.paint(&mut g);
        assert_eq!(c.len(), 4, "a disc at a cell corner touches the four cells around it");
        assert!(Shape::Rect { x0: 1.0, y0: 1.0, x1: 1.0, y1: 2.0 }.validate().is_err());
        assert!(Shape::Circle { x: 1.0, y: f64::NAN, r: 1.0 }.validate().is_err());
    }
}
