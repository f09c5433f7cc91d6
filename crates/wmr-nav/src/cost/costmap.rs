//! The planner's graph: an 8-connected grid whose cells carry a cost level.
//!
//! Every cell holds one byte, its *level*; a table of 256 entries gives the extra cost (in cell
//! lengths) of *entering* a cell of that level, [`LETHAL`] meaning "cannot be entered". Moving from
//! cell `s` to a neighbour `t` costs `step + penalty(t)`, with `step` 1 for a straight move and
//! sqrt(2) for a diagonal one. A diagonal move also needs both cells beside it free of
//! [`LETHAL`]: no corner cutting.
//!
//! The map keeps two bytes per cell: the level, and the moves allowed out of the cell
//! ([`CostMap::moves`]: the corner rule and lethal cells folded in, updated with the levels), so
//! the planner stays within 16 bytes per cell in all (see `plan::dstar_lite`). The penalty table
//! is also kept in the planners' fixed point ([`crate::cost::fixed`]).

use super::fixed::{fits_fixed_point, fixed_table, FIXED_INF, FIXED_STEP};
use super::moves;

/// Level of a cell that cannot be entered.
pub const LETHAL: u8 = 255;
/// Level of a cell with no extra cost.
pub const FREE: u8 = 0;

/// Length of a diagonal step, in cell lengths.
pub const SQRT2: f64 = std::f64::consts::SQRT_2;

/// The eight moves `(dcol, drow, step length)`: straight moves first, then diagonals.
/// This order is the deterministic tie-breaking order of the planners.
pub const MOVES: [(i32, i32, f64); 8] = [
    (1, 0, 1.0),
    (0, 1, 1.0),
    (-1, 0, 1.0),
    (0, -1, 1.0),
    (1, 1, SQRT2),
    (-1, 1, SQRT2),
    (-1, -1, SQRT2),
    (1, -1, SQRT2),
];

/// An 8-connected grid graph with per-cell entry costs.
#[derive(Debug, Clone, PartialEq)]
pub struct CostMap {
    width: usize,
    height: usize,
    levels: Vec<u8>,
    /// Per cell, the moves allowed out of it (bit `k`: [`MOVES`]`[k]`), following the levels.
    moves: Vec<u8>,
    penalty: Box<[f64; 256]>,
    /// The penalties in the planners' fixed point ([`crate::cost::fixed`]).
    fixed: Box<[u64; 256]>,
    /// Whether the planners use the fixed-point costs on this map.
    fixed_point: bool,
}

impl CostMap {
    /// A map of `width x height` cells, blocked where `blocked[i]` is true, no penalties.
    ///
    /// # Panics
    /// If `blocked.len() != width * height`.
    pub fn from_blocked(width: usize, height: usize, blocked: &[bool]) -> Self {
        assert_eq!(blocked.len(), width * height);
        let levels = blocked.iter().map(|&b| if b { LETHAL } else { FREE }).collect();
        Self::from_levels(width, height, levels, Self::default_table())
    }

    /// A map from levels and the penalty table (`table[LETHAL]` is forced to infinity).
    ///
    /// # Panics
    /// If `levels.len() != width * height`, or a penalty is negative or NaN.
    pub fn from_levels(
        width: usize,
        height: usize,
        levels: Vec<u8>,
        mut table: [f64; 256],
    ) -> Self {
        assert_eq!(levels.len(), width * height);
        table[LETHAL as usize] = f64::INFINITY;
        assert!(table.iter().all(|p| *p >= 0.0), "penalties must be non-negative");
        Self {
            width,
            height,
            moves: moves::all(width, height, &levels),
            levels,
            fixed: Box::new(fixed_table(&table)),
            fixed_point: fits_fixed_point(width, height, &table),
            penalty: Box::new(table),
        }
    }

    /// The table with no penalties (all levels but [`LETHAL`] cost nothing extra).
    pub fn default_table() -> [f64; 256] {
        let mut t = [0.0; 256];
        t[LETHAL as usize] = f64::INFINITY;
        t
    }

    /// Number of columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Number of rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Number of cells.
    pub fn len(&self) -> usize {
        self.levels.len()
    }
    /// True if there are no cells.
    pub fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }
    /// All levels, row-major.
    pub fn levels(&self) -> &[u8] {
        &self.levels
    }
    /// The penalty table.
    pub fn table(&self) -> &[f64; 256] {
        &self.penalty
    }
    /// Level of cell `i`.
    #[inline]
    pub fn level(&self, i: usize) -> u8 {
        self.levels[i]
    }
    /// Sets the level of cell `i`; returns the old level. The allowed moves within one cell of
    /// it are recomputed when its lethality changes.
    #[inline]
    pub fn set_level(&mut self, i: usize, level: u8) -> u8 {
        let old = std::mem::replace(&mut self.levels[i], level);
        if (old == LETHAL) != (level == LETHAL) {
            moves::update_around(&mut self.moves, self.width, self.height, &self.levels, i);
        }
        old
    }
    /// The moves allowed out of cell `i` (and, the relation being symmetric, into it): bit `k`
    /// is set when [`MOVES`]`[k]` is allowed, that is when [`CostMap::neighbor`]`(i, k)` is
    /// `Some`. Kept by the map, so a planner walks the set bits with no bounds or corner checks.
    #[inline]
    pub fn moves(&self, i: usize) -> u8 {
        self.moves[i]
    }
    /// Extra cost of entering cell `i` (infinite if lethal).
    #[inline]
    pub fn penalty(&self, i: usize) -> f64 {
        self.penalty[self.levels[i] as usize]
    }
    /// Whether the planners search this map with the exact fixed-point costs of
    /// [`crate::cost::fixed`] (true unless its size and largest finite penalty do not fit them).
    #[inline]
    pub fn uses_fixed_point(&self) -> bool {
        self.fixed_point
    }
    /// The penalty table in fixed point (units of `2^-32` cell lengths, see
    /// [`crate::cost::fixed`]).
    #[inline]
    pub fn fixed_table(&self) -> &[u64; 256] {
        &self.fixed
    }
    /// Extra cost of entering cell `i` in fixed point.
    #[inline]
    pub fn fixed_penalty(&self, i: usize) -> u64 {
        self.fixed[self.levels[i] as usize]
    }
    /// [`CostMap::successor`] in fixed point: the neighbour and the move's cost in units.
    #[inline]
    pub fn successor_fixed(&self, i: usize, m: usize) -> Option<(usize, u64)> {
        self.neighbor(i, m).map(|j| (j, FIXED_STEP[m] + self.fixed_penalty(j)))
    }
    /// Cost of a path in fixed point (units), `None` if two consecutive cells are not joined by
    /// an allowed move.
    pub fn path_cost_fixed(&self, path: &[usize]) -> Option<u64> {
        path.windows(2).try_fold(0u64, |acc, w| {
            let c = (0..8).find_map(|m| self.successor_fixed(w[0], m).filter(|(j, _)| *j == w[1]));
            c.map(|(_, c)| acc.saturating_add(c).min(FIXED_INF))
        })
    }
    /// True if cell `i` cannot be entered.
    #[inline]
    pub fn is_blocked(&self, i: usize) -> bool {
        self.levels[i] == LETHAL
    }
    /// Row-major index of (col, row).
    #[inline]
    pub fn index(&self, col: usize, row: usize) -> usize {
        row * self.width + col
    }
    /// (col, row) of index `i`.
    #[inline]
    pub fn coords(&self, i: usize) -> (usize, usize) {
        (i % self.width, i / self.width)
    }

    /// Index of the neighbour of `i` by move `m` (an index into [`MOVES`]), if it is on the map and
    /// the move is allowed: both ends not lethal, and for a diagonal both side cells not lethal.
    #[inline]
    pub fn neighbor(&self, i: usize, m: usize) -> Option<usize> {
        let (c, r) = self.coords(i);
        let (dc, dr, step) = MOVES[m];
        let nc = c as i64 + dc as i64;
        let nr = r as i64 + dr as i64;
        if nc < 0 || nr < 0 || nc as usize >= self.width || nr as usize >= self.height {
            return None;
        }
        let j = nr as usize * self.width + nc as usize;
        if self.is_blocked(i) || self.is_blocked(j) {
            return None;
        }
        if step > 1.0 {
            let side_a = r * self.width + nc as usize;
            let side_b = nr as usize * self.width + c;
            if self.is_blocked(side_a) || self.is_blocked(side_b) {
                return None;
            }
        }
        Some(j)
    }

    /// Cost of the move from `i` to its neighbour by move `m`, and that neighbour; `None` if the
    /// move is not allowed.
    #[inline]
    pub fn successor(&self, i: usize, m: usize) -> Option<(usize, f64)> {
        self.neighbor(i, m).map(|j| (j, MOVES[m].2 + self.penalty(j)))
    }

    /// Cost of the direct move from `a` to `b` if they are neighbours and the move is allowed.
    pub fn edge_cost(&self, a: usize, b: usize) -> Option<f64> {
        (0..8).find_map(|m| self.successor(a, m).filter(|(j, _)| *j == b).map(|(_, c)| c))
    }

    /// Consistent heuristic between two cells: the octile distance (penalties are never negative,
    /// so it never overestimates).
    #[inline]
    pub fn octile(&self, a: usize, b: usize) -> f64 {
        let (ac, ar) = self.coords(a);
        let (bc, br) = self.coords(b);
        let dx = ac.abs_diff(bc) as f64;
        let dy = ar.abs_diff(br) as f64;
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        hi + (SQRT2 - 1.0) * lo
    }

    /// Cost of a path given as cell indices, `None` if two consecutive cells are not joined by an
    /// allowed move.
    pub fn path_cost(&self, path: &[usize]) -> Option<f64> {
        path.windows(2).try_fold(0.0, |acc, w| self.edge_cost(w[0], w[1]).map(|c| acc + c))
    }

    /// Bytes held by this map (levels, allowed moves and tables).
    pub fn heap_bytes(&self) -> usize {
        self.levels.capacity()
            + self.moves.capacity()
            + std::mem::size_of::<[f64; 256]>()
            + std::mem::size_of::<[u64; 256]>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_corner_cutting() {
        // 2x2 with one blocked cell: the diagonal between the two free corners is forbidden.
        let m = CostMap::from_blocked(2, 2, &[false, true, false, false]);
        assert_eq!(m.edge_cost(0, 3), None);
        assert_eq!(m.edge_cost(0, 2), Some(1.0));
        assert_eq!(m.edge_cost(2, 3), Some(1.0));
        let open = CostMap::from_blocked(2, 2, &[false; 4]);
        assert_eq!(open.edge_cost(0, 3), Some(SQRT2));
    }

    #[test]
    fn entering_cost_is_directed() {
        let mut t = CostMap::default_table();
        t[1] = 1.0;
        let m = CostMap::from_levels(2, 1, vec![0, 1], t);
        assert_eq!(m.edge_cost(0, 1), Some(2.0));
        assert_eq!(m.edge_cost(1, 0), Some(1.0));
        assert_eq!(m.path_cost(&[0, 1, 0]), Some(3.0));
    }
}
