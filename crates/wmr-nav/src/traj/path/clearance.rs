//! Clearance of points and segments against an occupancy grid: the free-corridor check of the
//! smoothed path.
//!
//! The clearance of a point is its Euclidean distance to the nearest *blocked cell square*
//! (occupied or unknown cells, and everything off the map), so a disc of radius `r` centred at
//! the point is collision-free exactly when the clearance is at least `r`. Segments and curves are
//! checked at points spaced [`Clearance::step`] apart; since the clearance is 1-Lipschitz, a
//! requirement of `r + step / 2` at the check points guarantees `r` everywhere between them.
//!
//! A summed-area table of blocked cells answers "is any blocked cell within this square window"
//! in O(1), so points far from obstacles (most of them) never read the cells around them.

use crate::map::{Occupancy, OccupancyGrid};

/// Local clearance queries on a grid (only the cells within the queried radius are read).
#[derive(Debug, Clone)]
pub(crate) struct Clearance<'a> {
    grid: &'a OccupancyGrid,
    res: f64,
    origin: [f64; 2],
    width: i64,
    height: i64,
    step: f64,
    /// `sat[u * (width + 1) + c]`: blocked cells with column < c and up-index < u.
    sat: Vec<u32>,
}

impl<'a> Clearance<'a> {
    /// Queries on `grid`, with segment check points at most `min(resolution / 4, 0.02)` m apart.
    pub(crate) fn new(grid: &'a OccupancyGrid) -> Self {
        let res = grid.resolution();
        let (w, h) = (grid.width(), grid.height());
        let mut sat = vec![0u32; (w + 1) * (h + 1)];
        let cells = grid.cells();
        for u in 0..h {
            let row = &cells[(h - 1 - u) * w..(h - u) * w];
            let mut run = 0u32;
            for (c, cell) in row.iter().enumerate() {
                run += u32::from(*cell != Occupancy::Free);
                sat[(u + 1) * (w + 1) + c + 1] = sat[u * (w + 1) + c + 1] + run;
            }
        }
        Self {
            grid,
            res,
            origin: grid.origin(),
            width: w as i64,
            height: h as i64,
            step: (res / 4.0).min(0.02),
            sat,
        }
    }

    /// True if no blocked cell (and nothing off the map) lies in columns `c0..=c1`, up-indices
    /// `u0..=u1`.
    #[inline]
    fn window_free(&self, c0: i64, c1: i64, u0: i64, u1: i64) -> bool {
        if c0 < 0 || u0 < 0 || c1 >= self.width || u1 >= self.height {
            return false;
        }
        let w1 = (self.width + 1) as usize;
        let (c0, c1, u0, u1) = (c0 as usize, c1 as usize + 1, u0 as usize, u1 as usize + 1);
        let s = &self.sat;
        s[u1 * w1 + c1] + s[u0 * w1 + c0] == s[u0 * w1 + c1] + s[u1 * w1 + c0]
    }

    /// Spacing of the check points along segments and curves, m.
    pub(crate) fn step(&self) -> f64 {
        self.step
    }

    #[inline]
    fn blocked(&self, col: i64, up: i64) -> bool {
        if col < 0 || up < 0 || col >= self.width || up >= self.height {
            return true;
        }
        let row = (self.height - 1 - up) as usize;
        self.grid.cells()[row * self.width as usize + col as usize] != Occupancy::Free
    }

    /// Distance (m) from `p` to the nearest blocked cell, capped at `cap` (0 for a non-finite
    /// point).
    pub(crate) fn at(&self, p: [f64; 2], cap: f64) -> f64 {
        let fx = (p[0] - self.origin[0]) / self.res;
        let fy = (p[1] - self.origin[1]) / self.res;
        if !(fx.is_finite() && fy.is_finite()) {
            return 0.0;
        }
        let cr = (cap / self.res).max(0.0);
        let mut best2 = cr * cr;
        let (c0, c1) = ((fx - cr).floor() as i64, (fx + cr).floor() as i64);
        let (u0, u1) = ((fy - cr).floor() as i64, (fy + cr).floor() as i64);
        if self.window_free(c0, c1, u0, u1) {
            return cr * self.res;
        }
        for u in u0..=u1 {
            let dy = ((fy - (u as f64 + 0.5)).abs() - 0.5).max(0.0);
            let dy2 = dy * dy;
            if dy2 >= best2 {
                continue;
            }
            for c in c0..=c1 {
                let dx = ((fx - (c as f64 + 0.5)).abs() - 0.5).max(0.0);
                let d2 = dx * dx + dy2;
                if d2 < best2 && self.blocked(c, u) {
                    best2 = d2;
                }
            }
        }
        best2.sqrt() * self.res
    }

    /// True if every check point of segment `a -> b` has clearance at least `required`.
    pub(crate) fn segment_clear(&self, a: [f64; 2], b: [f64; 2], required: f64) -> bool {
        let n = self.points(a, b);
        (0..=n).all(|i| {
            let u = i as f64 / n as f64;
            self.at(lerp2(a, b, u), required) >= required - 1e-12
        })
    }

    /// The smallest clearance over the check points of segment `a -> b`, capped at `cap`.
    pub(crate) fn segment_min(&self, a: [f64; 2], b: [f64; 2], cap: f64) -> f64 {
        let n = self.points(a, b);
        let mut m = cap;
        for i in 0..=n {
            let u = i as f64 / n as f64;
            m = m.min(self.at(lerp2(a, b, u), m));
            if m <= 0.0 {
                break;
            }
        }
        m
    }

    fn points(&self, a: [f64; 2], b: [f64; 2]) -> usize {
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        ((len / self.step).ceil() as usize).max(1)
    }
}

#[inline]
fn lerp2(a: [f64; 2], b: [f64; 2], u: f64) -> [f64; 2] {
    [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::Cell;
    use approx::assert_relative_eq;

    #[test]
    fn distance_to_cell_squares_and_map_edge() {
        // 10 x 10 cells of 0.1 m, origin (0, 0); one occupied cell at col 5, up 5 (row 4).
        let mut g = OccupancyGrid::new(10, 10, 0.1, [0.0, 0.0], Occupancy::Free);
        g.set(Cell::new(5, 4), Occupancy::Occupied);
        let c = Clearance::new(&g);
        // Left of the cell's left face (x = 0.5) by 0.15 m, at its mid height.
        assert_relative_eq!(c.at([0.35, 0.55], 1.0), 0.15, epsilon = 1e-12);
        // Diagonal from its lower-left corner (0.5, 0.5).
        assert_relative_eq!(c.at([0.47, 0.46], 1.0), 0.05, epsilon = 1e-12);
        // Near the map's left edge: the outside counts as blocked.
        assert_relative_eq!(c.at([0.03, 0.2], 1.0), 0.03, epsilon = 1e-12);
        // Inside the occupied cell.
        assert_eq!(c.at([0.55, 0.55], 1.0), 0.0);
        // Capped.
        assert_relative_eq!(c.at([0.2, 0.2], 0.05), 0.05);
        assert!(c.segment_clear([0.2, 0.2], [0.2, 0.8], 0.1));
        assert!(!c.segment_clear([0.2, 0.55], [0.8, 0.55], 0.1));
        assert_relative_eq!(c.segment_min([0.2, 0.2], [0.45, 0.2], 1.0), 0.2, epsilon = 1e-9);
    }
}
