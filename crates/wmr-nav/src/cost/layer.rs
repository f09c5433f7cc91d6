//! [`CostLayer`]: an occupancy grid turned into the planner's [`CostMap`] by one of the cost
//! rules, with the clearance field kept for plots and for incremental updates.
//!
//! Blocked cells (occupied, and unknown when `unknown_blocked`) are [`LETHAL`] in every mode and are
//! the walls the clearance is measured to. With `unknown_blocked == false` unknown cells are
//! plain free cells.
//!
//! # Incremental updates
//! When the navigation mission senses cells that differ from the map, only cells within the
//! rule's influence radius `R` ([`CostLayer::influence_radius`]) of a changed cell can change
//! level. [`CostLayer::changed_levels`] recomputes the exact clearance transform on a window around
//! the changed cells: the box around them grown by `m = ceil(R / res) + 1` cells is the zone whose
//! levels are recomputed, and the transform runs on the box grown by `2 m`. A zone cell whose true
//! clearance is below `R` has its nearest wall within `m` cells, inside the window, so its value
//! is exact; one whose clearance is `R` or more gets a window value of at least `R`, and the level
//! does not depend on the clearance beyond `R`. Cells outside the zone are at least `(m + 1/2)`
//! cells from every changed cell, farther than `R`, so their levels cannot change. The result
//! equals a full rebuild (tested).

use super::band::BandRule;
use super::clearance::{clearance_m, quarter_sq, MAX_SIDE};
use super::inflation::InflationRule;
use super::{CostError, CostMap, CostMode, CostParams, FREE, LETHAL};
use crate::map::{Cell, OccupancyGrid};

/// The level rule of a mode on one resolution.
#[derive(Debug, Clone, PartialEq)]
enum Rule {
    Uniform,
    Band(BandRule),
    Inflation(InflationRule),
}

impl Rule {
    fn new(params: &CostParams, resolution: f64) -> Self {
        match params.mode() {
            CostMode::Uniform => Rule::Uniform,
            CostMode::Band => Rule::Band(BandRule::new(params, resolution)),
            CostMode::Inflation => Rule::Inflation(InflationRule::new(params, resolution)),
        }
    }

    #[inline]
    fn level(&self, q: i64, blocked: bool) -> u8 {
        match self {
            Rule::Uniform => {
                if blocked {
                    LETHAL
                } else {
                    FREE
                }
            }
            Rule::Band(b) => b.level(q, blocked),
            Rule::Inflation(i) => i.level(q, blocked),
        }
    }

    fn influence_m(&self) -> f64 {
        match self {
            Rule::Uniform => 0.0,
            Rule::Band(b) => b.influence_m(),
            Rule::Inflation(i) => i.influence_m(),
        }
    }

    fn table(&self) -> [f64; 256] {
        match self {
            Rule::Uniform => CostMap::default_table(),
            Rule::Band(b) => b.table(),
            Rule::Inflation(i) => i.table(),
        }
    }
}

/// A cost map built from an occupancy grid, with its clearance field.
#[derive(Debug, Clone, PartialEq)]
pub struct CostLayer {
    costmap: CostMap,
    clearance: Vec<f32>,
    params: CostParams,
    resolution: f64,
    unknown_blocked: bool,
    rule: Rule,
}

/// Blocked mask of a grid: occupied cells, and unknown ones if `unknown_blocked`.
pub fn blocked_mask(grid: &OccupancyGrid, unknown_blocked: bool) -> Vec<bool> {
    use crate::map::Occupancy;
    grid.cells()
        .iter()
        .map(|&o| match o {
            Occupancy::Free => false,
            Occupancy::Occupied => true,
            Occupancy::Unknown => unknown_blocked,
        })
        .collect()
}

/// Builds the cost layer of `grid` (see the module docs and [`CostParams`]).
///
/// # Errors
/// [`CostError::Invalid`] for bad parameters; [`CostError::TooLarge`] for a grid side above
/// 2^30 cells.
///
/// # Examples
/// ```
/// use wmr_nav::cost::{build, CostParams, FREE};
/// use wmr_nav::cost::band::OFF_BAND;
/// use wmr_nav::map::{Occupancy, OccupancyGrid, Cell};
/// // A 2.0 m hallway on 40 cm cells: wall, 5 free rows, wall.
/// let mut g = OccupancyGrid::new(3, 7, 0.4, [0.0, 0.0], Occupancy::Free);
/// for c in 0..3 {
///     g.set(Cell::new(c, 0), Occupancy::Occupied);
///     g.set(Cell::new(c, 6), Occupancy::Occupied);
/// }
/// let layer = build(&g, &CostParams::default(), true).unwrap();
/// let col1: Vec<u8> = (1..6).map(|r| layer.costmap().level(g.index(Cell::new(1, r)))).collect();
/// assert_eq!(col1, vec![OFF_BAND, FREE, OFF_BAND, FREE, OFF_BAND]);
/// ```
pub fn build(
    grid: &OccupancyGrid,
    params: &CostParams,
    unknown_blocked: bool,
) -> Result<CostLayer, CostError> {
    params.validate()?;
    let (w, h) = (grid.width(), grid.height());
    if w > MAX_SIDE || h > MAX_SIDE {
        return Err(CostError::TooLarge { width: w, height: h });
    }
    let res = grid.resolution();
    let rule = Rule::new(params, res);
    let blocked = blocked_mask(grid, unknown_blocked);
    let q = quarter_sq(w, h, &blocked);
    let levels = q.iter().zip(&blocked).map(|(&q, &b)| rule.level(q, b)).collect();
    let clearance = q.iter().map(|&q| clearance_m(q, res) as f32).collect();
    let costmap = CostMap::from_levels(w, h, levels, rule.table());
    Ok(CostLayer {
        costmap,
        clearance,
        params: params.clone(),
        resolution: res,
        unknown_blocked,
        rule,
    })
}

/// The window of an incremental update.
struct Window {
    /// Columns and rows of the transform window, half-open.
    wc: (usize, usize),
    wr: (usize, usize),
    /// Columns and rows of the zone whose levels are recomputed, half-open.
    zc: (usize, usize),
    zr: (usize, usize),
    /// Transform values on the window, row-major.
    q: Vec<i64>,
    /// Blocked mask on the window.
    blocked: Vec<bool>,
}

impl CostLayer {
    /// The planner's graph.
    pub fn costmap(&self) -> &CostMap {
        &self.costmap
    }
    /// Mutable access to the graph (e.g. to apply [`CostLayer::changed_levels`] by hand).
    pub fn costmap_mut(&mut self) -> &mut CostMap {
        &mut self.costmap
    }
    /// The graph, consuming the layer.
    pub fn into_costmap(self) -> CostMap {
        self.costmap
    }
    /// Clearance of every cell (row-major), m: 0 on blocked cells, infinite on a map without
    /// walls. After [`CostLayer::apply_changes`] it is exact where below
    /// [`CostLayer::influence_radius`] and may be out of date beyond it;
    /// [`CostLayer::refresh_clearance`] recomputes it in full.
    pub fn clearance(&self) -> &[f32] {
        &self.clearance
    }
    /// The parameters the layer was built with.
    pub fn params(&self) -> &CostParams {
        &self.params
    }
    /// Whether unknown cells count as blocked.
    pub fn unknown_blocked(&self) -> bool {
        self.unknown_blocked
    }
    /// Clearance, m, beyond which a cell's level no longer depends on its clearance
    /// (0 for uniform, `band_max_m` (or the lethal radius) for band, the inflation radius for
    /// inflation).
    pub fn influence_radius(&self) -> f64 {
        self.rule.influence_m()
    }

    fn check(&self, grid: &OccupancyGrid, changed: &[Cell]) -> Result<(), CostError> {
        let (w, h) = (self.costmap.width(), self.costmap.height());
        if grid.width() != w || grid.height() != h || grid.resolution() != self.resolution {
            return Err(CostError::Mismatch {
                msg: format!(
                    "grid is {} x {} cells of {} m, the layer {w} x {h} of {} m",
                    grid.width(),
                    grid.height(),
                    grid.resolution(),
                    self.resolution
                ),
            });
        }
        if let Some(c) = changed.iter().find(|c| c.col as usize >= w || c.row as usize >= h) {
            return Err(CostError::Mismatch {
                msg: format!("cell ({}, {}) is off the {w} x {h} grid", c.col, c.row),
            });
        }
        Ok(())
    }

    /// Cells of margin around changed cells (see the module docs).
    fn margin(&self) -> usize {
        let r = self.rule.influence_m();
        if r > 0.0 {
            (r / self.resolution).ceil() as usize + 1
        } else {
            0
        }
    }

    /// Boxes `[c0, c1, r0, r1]` (inclusive) around groups of changed cells: cells whose windows
    /// would overlap share a box, far-apart groups get their own (at most `MAX_BOXES`; beyond
    /// that, one box around everything).
    fn boxes(&self, changed: &[Cell]) -> Vec<[usize; 4]> {
        const MAX_BOXES: usize = 32;
        let reach = 4 * self.margin() + 1;
        let near = |a: &[usize; 4], b: &[usize; 4]| {
            let gap = |lo0: usize, hi0: usize, lo1: usize, hi1: usize| {
                lo1.saturating_sub(hi0).max(lo0.saturating_sub(hi1))
            };
            gap(a[0], a[1], b[0], b[1]) <= reach && gap(a[2], a[3], b[2], b[3]) <= reach
        };
        let union = |a: [usize; 4], b: [usize; 4]| {
            [a[0].min(b[0]), a[1].max(b[1]), a[2].min(b[2]), a[3].max(b[3])]
        };
        let mut boxes: Vec<[usize; 4]> = Vec::new();
        for c in changed {
            let b = [c.col as usize, c.col as usize, c.row as usize, c.row as usize];
            if let Some(a) = boxes.iter_mut().find(|a| near(a, &b)) {
                *a = union(*a, b);
            } else if boxes.len() < MAX_BOXES {
                boxes.push(b);
            } else {
                let cell =
                    |c: &Cell| [c.col as usize, c.col as usize, c.row as usize, c.row as usize];
                return vec![changed.iter().fold(b, |acc, c| union(acc, cell(c)))];
            }
        }
        // Growing boxes may have brought two of them close: merge until none are.
        'merge: loop {
            for i in 0..boxes.len() {
                for j in i + 1..boxes.len() {
                    if near(&boxes[i], &boxes[j]) {
                        boxes[i] = union(boxes[i], boxes[j]);
                        boxes.swap_remove(j);
                        continue 'merge;
                    }
                }
            }
            break boxes;
        }
    }

    fn window(&self, grid: &OccupancyGrid, [c0, c1, r0, r1]: [usize; 4]) -> Window {
        let (w, h) = (grid.width(), grid.height());
        let m = self.margin();
        let grow = |lo: usize, hi: usize, by: usize, n: usize| {
            (lo.saturating_sub(by), (hi.saturating_add(by) + 1).min(n))
        };
        let (zc, zr) = (grow(c0, c1, m, w), grow(r0, r1, m, h));
        let (wc, wr) = (grow(c0, c1, 2 * m, w), grow(r0, r1, 2 * m, h));
        let ww = wc.1 - wc.0;
        let mut blocked = Vec::with_capacity(ww * (wr.1 - wr.0));
        for row in wr.0..wr.1 {
            for col in wc.0..wc.1 {
                blocked
                    .push(grid.is_blocked(Cell::new(col as u32, row as u32), self.unknown_blocked));
            }
        }
        let q = quarter_sq(ww, wr.1 - wr.0, &blocked);
        Window { wc, wr, zc, zr, q, blocked }
    }

    /// The level changes that `changed` cells of `grid` (the grid *after* the change, same size and
    /// resolution as the layer) cause: `(cell index, new level)` for every cell whose level
    /// differs from the layer's current one, in row-major order. Equal to rebuilding the layer
    /// from `grid` and comparing (see the module docs); the layer itself is not modified.
    ///
    /// # Errors
    /// [`CostError::Mismatch`] if `grid` has another size or resolution, or a cell is off it.
    pub fn changed_levels(
        &self,
        grid: &OccupancyGrid,
        changed: &[Cell],
    ) -> Result<Vec<(usize, u8)>, CostError> {
        self.check(grid, changed)?;
        if changed.is_empty() {
            return Ok(Vec::new());
        }
        let mut out: Vec<(usize, u8)> = Vec::new();
        for b in self.boxes(changed) {
            out.extend(self.diff(grid, &self.window(grid, b)));
        }
        out.sort_unstable();
        out.dedup();
        Ok(out)
    }

    fn diff(&self, grid: &OccupancyGrid, win: &Window) -> Vec<(usize, u8)> {
        let ww = win.wc.1 - win.wc.0;
        let mut out = Vec::new();
        for row in win.zr.0..win.zr.1 {
            for col in win.zc.0..win.zc.1 {
                let k = (row - win.wr.0) * ww + (col - win.wc.0);
                let lvl = self.rule.level(win.q[k], win.blocked[k]);
                let i = row * grid.width() + col;
                if self.costmap.level(i) != lvl {
                    out.push((i, lvl));
                }
            }
        }
        out
    }

    /// Like [`CostLayer::changed_levels`], and applies the changes to the layer's cost map and its
    /// clearance field (exact below the influence radius, see [`CostLayer::clearance`]). Returns
    /// the changes applied.
    ///
    /// # Errors
    /// As [`CostLayer::changed_levels`].
    pub fn apply_changes(
        &mut self,
        grid: &OccupancyGrid,
        changed: &[Cell],
    ) -> Result<Vec<(usize, u8)>, CostError> {
        self.check(grid, changed)?;
        if changed.is_empty() {
            return Ok(Vec::new());
        }
        let windows: Vec<Window> =
            self.boxes(changed).into_iter().map(|b| self.window(grid, b)).collect();
        let mut out: Vec<(usize, u8)> = Vec::new();
        for win in &windows {
            out.extend(self.diff(grid, win));
        }
        out.sort_unstable();
        out.dedup();
        for &(i, lvl) in &out {
            self.costmap.set_level(i, lvl);
        }
        let r = self.rule.influence_m();
        for win in &windows {
            let ww = win.wc.1 - win.wc.0;
            for row in win.zr.0..win.zr.1 {
                for col in win.zc.0..win.zc.1 {
                    let k = (row - win.wr.0) * ww + (col - win.wc.0);
                    let i = row * grid.width() + col;
                    let d = clearance_m(win.q[k], self.resolution);
                    if d < r || f64::from(self.clearance[i]) < r || win.blocked[k] {
                        self.clearance[i] = d as f32;
                    }
                }
            }
        }
        Ok(out)
    }

    /// Recomputes the whole clearance field from `grid` (O(cells)); levels are left as they are.
    ///
    /// # Errors
    /// [`CostError::Mismatch`] if `grid` has another size or resolution.
    pub fn refresh_clearance(&mut self, grid: &OccupancyGrid) -> Result<(), CostError> {
        self.check(grid, &[])?;
        let blocked = blocked_mask(grid, self.unknown_blocked);
        let q = quarter_sq(grid.width(), grid.height(), &blocked);
        for (c, &q) in self.clearance.iter_mut().zip(&q) {
            *c = clearance_m(q, self.resolution) as f32;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::Occupancy;

    #[test]
    fn uniform_is_lethal_or_free() {
        let mut g = OccupancyGrid::new(3, 2, 1.0, [0.0, 0.0], Occupancy::Free);
        g.set(Cell::new(1, 0), Occupancy::Occupied);
        g.set(Cell::new(2, 1), Occupancy::Unknown);
        let p = CostParams { mode: Some(CostMode::Uniform), ..CostParams::default() };
        let l = build(&g, &p, true).unwrap();
        assert_eq!(l.costmap().levels(), &[FREE, LETHAL, FREE, FREE, FREE, LETHAL]);
        let l = build(&g, &p, false).unwrap();
        assert_eq!(l.costmap().levels(), &[FREE, LETHAL, FREE, FREE, FREE, FREE]);
        assert_eq!(l.clearance()[4], 0.5);
    }

    #[test]
    fn update_rejects_a_foreign_grid() {
        let g = OccupancyGrid::new(3, 2, 1.0, [0.0, 0.0], Occupancy::Free);
        let l = build(&g, &CostParams::default(), true).unwrap();
        let other = OccupancyGrid::new(2, 2, 1.0, [0.0, 0.0], Occupancy::Free);
        assert!(l.changed_levels(&other, &[Cell::new(0, 0)]).is_err());
        assert!(l.changed_levels(&g, &[Cell::new(3, 0)]).is_err());
        assert_eq!(l.changed_levels(&g, &[]), Ok(vec![]));
    }
}
