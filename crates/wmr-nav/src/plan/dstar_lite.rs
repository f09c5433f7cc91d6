//! The improved D* Lite planner (paper Sect. 4, eq. (34), Steps 1-4): the optimized D* Lite of
//! Koenig and Likhachev on the cost graph of [`CostMap`].
//!
//! # Algorithm
//!
//! A backward search from the goal: `g(s)` estimates the cost from `s` to the goal, `rhs(s) =
//! min over successors s' of c(s, s') + g(s')` (0 at the goal), and the open list holds exactly
//! the inconsistent vertices (`g != rhs`). Keys are `[min(g, rhs) + h(start, s) + km, ...]` with the
//! consistent octile heuristic `h`; `km` grows by `h(s_last, s_start)` when the start has moved,
//! so old keys stay lower bounds and nothing needs re-sorting. Only the vertices whose edges
//! changed are updated (`UpdateVertex`), and a popped vertex whose key has grown is reinserted
//! (the `k_old < k_new` rule). The graph is directed: `c(s, t) = step + penalty(t)`.
//!
//! # Where this differs from the textbook version, and why
//!
//! - **Tie-breaking.** The textbook second key component `min(g, rhs)` expands, among vertices of
//!   equal first key, the one *nearest the goal* first; on open octile grids thousands of cells tie
//!   and all of them must be expanded before the search may stop. Here, on equal first keys,
//!   underconsistent vertices come first (needed for correctness), and among overconsistent ones the
//!   one with the larger rhs (nearest the start, A*'s "prefer larger g") first. The search stops
//!   when the start is consistent and the top key is not smaller than the start's key
//!   `[g(start) + km, overconsistent, g(start)]`, which an overconsistent tie never is. The
//!   correctness argument (sketch): at termination every overconsistent vertex has first key
//!   `>= g(start) + km` and every underconsistent one `> g(start) + km`; following a true shortest
//!   path from the start to the goal, a g that is too large would put an overconsistent vertex
//!   with a smaller key on it, and following the argmin chain of the start, a g that is too small
//!   would meet an inconsistent vertex with a key `<= g(start) + km`. The same argument applied to a
//!   popped overconsistent vertex shows that its rhs is then its true goal distance, as in A*.
//! - **Floating point.** Costs are `f64` cell lengths; keys are compared with
//!   [`f64::total_cmp`] (a total order, no NaN can arise: only non-negative finite values and
//!   `+inf` are ever added, never subtracted from one another). Underconsistent keys are lowered by a
//!   margin of `1e-9 * (1 + g)` so that a tie with the start's key that rounding turned into a
//!   near-tie is still expanded; expanding a vertex early is always safe.
//! - **km drift.** `km` is only advanced when the planner has work to do after a move, by the
//!   octile distance from the last synchronised start, and when it passes [`KM_REKEY`] every key in
//!   the open list is recomputed with `km = 0` (exact, O(open list)). So `km` stays small and its
//!   rounding error far below the margin above, whatever the number of moves.
//! - **Blocked start or goal.** A lethal cell has no moves in or out. `compute` then reports no path
//!   at once and leaves the pending work in the open list for when the cell is freed.
//!
//! # Memory
//!
//! Per cell: `g` (8 bytes), the open-list position (4 bytes) and the cost level (1 byte) = 13 bytes;
//! rhs values live only in open-list entries (24 bytes each), since a vertex outside the open list
//! is consistent and its rhs equals its g.
//!
//! # References
//!
//! - S. Koenig, M. Likhachev, *D\* Lite*, AAAI 2002 (Fig. 4, the optimized version).
//! - Li et al. 2016, Sect. 4, eq. (34) and Steps 1-4 (the paper's improved D\* Lite; its
//!   wall-clearance costs live in the cost layer).

use super::open_list::{Entry, OpenList};
use super::{Plan, PlanError, PlanStats};
use crate::cost::{CostMap, LETHAL, SQRT2};
use std::time::Instant;

/// When `km` exceeds this (cell lengths), all open-list keys are recomputed with `km = 0`.
pub const KM_REKEY: f64 = 65536.0;

/// Relative margin by which underconsistent keys are lowered (see the module docs).
const UNDER_MARGIN: f64 = 1e-9;

/// Calls `f(neighbour, step)` for every allowed move out of (equivalently, into) cell `i`, in the
/// order of [`crate::cost::MOVES`]: both ends not lethal, and for a diagonal both side cells not
/// lethal (no corner cutting). The relation is symmetric, so the same cells are the predecessors.
#[inline(always)]
fn for_each_neighbor(costs: &CostMap, i: usize, mut f: impl FnMut(usize, f64)) {
    let lv = costs.levels();
    if lv[i] == LETHAL {
        return;
    }
    let w = costs.width();
    let (c, r) = (i % w, i / w);
    let fe = c + 1 < w && lv[i + 1] != LETHAL;
    let fw = c > 0 && lv[i - 1] != LETHAL;
    let fs = r + 1 < costs.height() && lv[i + w] != LETHAL;
    let fn_ = r > 0 && lv[i - w] != LETHAL;
    if fe {
        f(i + 1, 1.0);
    }
    if fs {
        f(i + w, 1.0);
    }
    if fw {
        f(i - 1, 1.0);
    }
    if fn_ {
        f(i - w, 1.0);
    }
    if fe && fs && lv[i + w + 1] != LETHAL {
        f(i + w + 1, SQRT2);
    }
    if fw && fs && lv[i + w - 1] != LETHAL {
        f(i + w - 1, SQRT2);
    }
    if fw && fn_ && lv[i - w - 1] != LETHAL {
        f(i - w - 1, SQRT2);
    }
    if fe && fn_ && lv[i - w + 1] != LETHAL {
        f(i - w + 1, SQRT2);
    }
}

/// The improved D* Lite planner: built once on a [`CostMap`], then stepped.
///
/// ```
/// use wmr_nav::cost::{CostMap, LETHAL};
/// use wmr_nav::plan::DStarLite;
///
/// // 5 x 3 open map, start at the left, goal at the right.
/// let map = CostMap::from_blocked(5, 3, &[false; 15]);
/// let (start, goal) = (map.index(0, 1), map.index(4, 1));
/// let mut p = DStarLite::new(map, start, goal).unwrap();
/// assert!(p.compute());
/// assert_eq!(p.cost(), 4.0);
///
/// // A wall appears in column 2 except at the bottom: replan around it.
/// let wall = [(2, 0), (2, 1)].map(|(c, r)| (p.costs().index(c, r), LETHAL));
/// p.update_cells(&wall).unwrap();
/// assert!(p.compute());
/// let path = p.path().unwrap();
/// assert_eq!(p.costs().path_cost(&path), Some(p.cost()));
/// assert!((p.cost() - (2.0 + 2.0 * std::f64::consts::SQRT_2)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone)]
pub struct DStarLite {
    costs: CostMap,
    g: Vec<f64>,
    open: OpenList,
    start: usize,
    start_col: usize,
    start_row: usize,
    goal: usize,
    /// Start at the last synchronisation of `km`.
    last: usize,
    km: f64,
    found: bool,
    pending: bool,
    stats: PlanStats,
}

impl DStarLite {
    /// A planner from `start` to `goal` on `costs` (moved in; see [`DStarLite::costs`]). No search
    /// is done until [`DStarLite::compute`]. A blocked start or goal is allowed: there is simply
    /// no path until it is freed.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if `start` or `goal` is not a cell of the map,
    /// [`PlanError::TooLarge`] if the map has `u32::MAX` cells or more.
    pub fn new(costs: CostMap, start: usize, goal: usize) -> Result<Self, PlanError> {
        let n = costs.len();
        if n >= u32::MAX as usize {
            return Err(PlanError::TooLarge(n));
        }
        check(start, n, "start")?;
        check(goal, n, "goal")?;
        let mut p = Self {
            g: vec![f64::INFINITY; n],
            open: OpenList::new(n),
            costs,
            start,
            start_col: 0,
            start_row: 0,
            goal,
            last: start,
            km: 0.0,
            found: false,
            pending: true,
            stats: PlanStats::default(),
        };
        p.init(start, goal);
        Ok(p)
    }

    /// Forgets all search state and plans anew from `start` to `goal` on the current costs,
    /// reusing the memory (cheaper than building a new planner). Counters are kept.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if `start` or `goal` is not a cell of the map.
    pub fn reset(&mut self, start: usize, goal: usize) -> Result<(), PlanError> {
        let n = self.costs.len();
        check(start, n, "start")?;
        check(goal, n, "goal")?;
        self.g.fill(f64::INFINITY);
        self.open.clear();
        self.init(start, goal);
        Ok(())
    }

    fn init(&mut self, start: usize, goal: usize) {
        self.start = start;
        self.last = start;
        self.goal = goal;
        (self.start_col, self.start_row) = self.costs.coords(start);
        self.km = 0.0;
        self.found = false;
        self.pending = true;
        // rhs(goal) = 0, g(goal) = inf: the goal is the only inconsistent vertex.
        let e = self.key(goal, f64::INFINITY, 0.0);
        self.open.upsert(e);
        self.stats.heap_pushes += 1;
    }

    /// The cost graph the planner works on (with every change applied so far).
    pub fn costs(&self) -> &CostMap {
        &self.costs
    }

    /// Gives the cost graph back.
    pub fn into_costs(self) -> CostMap {
        self.costs
    }

    /// Counters since the planner was built.
    pub fn stats(&self) -> &PlanStats {
        &self.stats
    }

    /// The current start cell.
    pub fn start(&self) -> usize {
        self.start
    }

    /// The goal cell.
    pub fn goal(&self) -> usize {
        self.goal
    }

    /// The key modifier `km` (cell lengths).
    pub fn km(&self) -> f64 {
        self.km
    }

    /// Current g value of a cell (its estimated cost to the goal, cell lengths; infinite if
    /// unknown or unreachable), or `None` off the map.
    pub fn g(&self, cell: usize) -> Option<f64> {
        self.g.get(cell).copied()
    }

    /// Number of vertices in the open list.
    pub fn open_len(&self) -> usize {
        self.open.len()
    }

    /// Bytes the planner holds, from the capacities of its buffers (the cost map included).
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.g.capacity() * std::mem::size_of::<f64>()
            + self.open.heap_bytes()
            + self.costs.heap_bytes()
    }

    /// Moves the start (the robot's cell). Call [`DStarLite::compute`] before reading the path.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if the cell is not on the map.
    pub fn move_start(&mut self, new_start: usize) -> Result<(), PlanError> {
        check(new_start, self.costs.len(), "start")?;
        if new_start != self.start {
            self.start = new_start;
            (self.start_col, self.start_row) = self.costs.coords(new_start);
            self.pending = true;
        }
        Ok(())
    }

    /// Sets the level of cells (`(cell, level)`; [`LETHAL`] blocks a cell, any other level frees it
    /// with that level's penalty) and updates every vertex whose outgoing edges changed: the cell
    /// itself (its moves out), its eight neighbours (their moves into it) and, through the corner
    /// rule, the diagonal moves passing beside it (which join two of those neighbours). Cost
    /// increases and decreases are both handled by recomputing those vertices' rhs values.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if a cell is not on the map; then nothing is changed.
    pub fn update_cells(&mut self, changes: &[(usize, u8)]) -> Result<(), PlanError> {
        let n = self.costs.len();
        if let Some(&(bad, _)) = changes.iter().find(|(i, _)| *i >= n) {
            return Err(PlanError::OffMap { what: "changed", index: bad, len: n });
        }
        let mut affected: Vec<usize> = Vec::new();
        let w = self.costs.width();
        let h = self.costs.height();
        for &(i, level) in changes {
            if self.costs.set_level(i, level) == level {
                continue;
            }
            self.stats.cells_changed += 1;
            let (c, r) = (i % w, i / w);
            for rr in r.saturating_sub(1)..=(r + 1).min(h - 1) {
                for cc in c.saturating_sub(1)..=(c + 1).min(w - 1) {
                    affected.push(rr * w + cc);
                }
            }
        }
        if affected.is_empty() {
            return Ok(());
        }
        affected.sort_unstable();
        affected.dedup();
        self.pending = true;
        self.sync_km();
        for v in affected {
            if v != self.goal {
                let r = self.compute_rhs(v);
                self.set_rhs(v, r);
            }
        }
        Ok(())
    }

    /// ComputeShortestPath: brings the g values up to date for the current start, goal and costs.
    /// Returns whether a path exists. Does no work (and returns false) while the start or the goal is
    /// blocked.
    pub fn compute(&mut self) -> bool {
        let t0 = Instant::now();
        self.stats.computes += 1;
        self.pending = false;
        if self.costs.is_blocked(self.start) || self.costs.is_blocked(self.goal) {
            self.found = false;
            self.finish(t0);
            return false;
        }
        self.sync_km();
        let start = self.start;
        while let Some(&top) = self.open.top() {
            let gs = self.g[start];
            let rhs_s = self.rhs(start);
            if gs == rhs_s {
                let start_key = Entry { k1: gs + self.km, rhs: gs, cell: 0, under: false };
                if !top.before(&start_key) {
                    break;
                }
            }
            self.stats.heap_pops += 1;
            let u = top.cell as usize;
            let gu = self.g[u];
            let fresh = self.key(u, gu, top.rhs);
            if top.before(&fresh) {
                self.open.upsert(fresh);
                continue;
            }
            self.stats.expansions += 1;
            // u's predecessors (the graph is undirected) and the cost of entering u.
            let c_in = self.costs.penalty(u);
            let goal = self.goal;
            let mut preds = [(0usize, 0.0f64); 8];
            let mut np = 0;
            for_each_neighbor(&self.costs, u, |s, step| {
                preds[np] = (s, step);
                np += 1;
            });
            if gu > top.rhs {
                // Overconsistent: u's goal distance is now known.
                let gnew = top.rhs;
                self.g[u] = gnew;
                self.open.remove(u);
                for &(s, step) in &preds[..np] {
                    if s != goal {
                        let cand = (step + c_in) + gnew;
                        if cand < self.rhs(s) {
                            self.set_rhs(s, cand);
                        }
                    }
                }
            } else {
                // Underconsistent: raise u to infinity and repair whoever relied on it.
                let gold = gu;
                self.g[u] = f64::INFINITY;
                self.set_rhs(u, top.rhs);
                for &(s, step) in &preds[..np] {
                    if s != goal && self.rhs(s) == (step + c_in) + gold {
                        let r = self.compute_rhs(s);
                        self.set_rhs(s, r);
                    }
                }
            }
        }
        self.found = self.g[start].is_finite() && self.g[start] == self.rhs(start);
        self.finish(t0);
        self.found
    }

    fn finish(&mut self, t0: Instant) {
        let dt = t0.elapsed();
        self.stats.last_compute = dt;
        self.stats.total_compute += dt;
    }

    /// Brings the search up to date ([`DStarLite::compute`]) and returns the path with its cost
    /// and the work this compute did, or `None` if there is no path (or the start or the goal is
    /// blocked).
    ///
    /// ```
    /// use wmr_nav::cost::{CostMap, LETHAL};
    /// use wmr_nav::plan::DStarLite;
    ///
    /// // 3 x 3 open map from the top-left to the bottom-right corner: one diagonal run.
    /// let map = CostMap::from_blocked(3, 3, &[false; 9]);
    /// let mut p = DStarLite::new(map, 0, 8).unwrap();
    /// let plan = p.plan().expect("a path");
    /// assert_eq!(plan.cells, vec![0, 4, 8]);
    /// assert_eq!(plan.cost, 2.0 * std::f64::consts::SQRT_2);
    /// assert!(plan.expansions > 0);
    ///
    /// // Nothing changed: the next plan is the same and costs no expansion.
    /// assert_eq!(p.plan().map(|q| (q.cells, q.expansions)), Some((plan.cells, 0)));
    ///
    /// // Walls around the goal: no path any more.
    /// p.update_cells(&[(5, LETHAL), (7, LETHAL), (4, LETHAL)]).unwrap();
    /// assert_eq!(p.plan(), None);
    /// ```
    pub fn plan(&mut self) -> Option<Plan> {
        let before = self.stats.expansions;
        if !self.compute() {
            return None;
        }
        let cells = self.path()?;
        Some(Plan { cells, cost: self.cost(), expansions: self.stats.expansions - before })
    }

    /// Cost of the current path from the start to the goal (cell lengths), infinite if there is
    /// none, or if changes are pending (call [`DStarLite::compute`] first).
    pub fn cost(&self) -> f64 {
        if self.found && !self.pending {
            self.g[self.start]
        } else {
            f64::INFINITY
        }
    }

    /// The path from the start to the goal (cells, both ends included), by greedy descent: from
    /// each cell the neighbour `s'` minimising `c(s, s') + g(s')`, ties broken by the order of
    /// [`crate::cost::MOVES`]. `None` if there is no path or changes are pending. The g values
    /// strictly decrease along the path (each step costs at least 1), which is checked: a
    /// violation would be a bug and gives `None` (and a debug assertion) instead of a loop.
    pub fn path(&self) -> Option<Vec<usize>> {
        if !self.found || self.pending {
            return None;
        }
        let mut path = vec![self.start];
        let mut cur = self.start;
        while cur != self.goal {
            let mut best = f64::INFINITY;
            let mut next = usize::MAX;
            for_each_neighbor(&self.costs, cur, |j, step| {
                let v = (step + self.costs.penalty(j)) + self.g[j];
                if v < best {
                    best = v;
                    next = j;
                }
            });
            if next == usize::MAX || self.g[next] >= self.g[cur] {
                debug_assert!(false, "D* Lite path descent failed at cell {cur}");
                return None;
            }
            path.push(next);
            cur = next;
        }
        Some(path)
    }

    /// rhs of `v`: stored in its open-list entry if inconsistent, else equal to g.
    #[inline]
    fn rhs(&self, v: usize) -> f64 {
        match self.open.get(v) {
            Some(e) => e.rhs,
            None => self.g[v],
        }
    }

    /// Sets rhs(v) = r and puts v in, moves it within, or takes it out of the open list.
    #[inline]
    fn set_rhs(&mut self, v: usize, r: f64) {
        self.stats.vertex_updates += 1;
        let gv = self.g[v];
        if r == gv {
            self.open.remove(v);
        } else {
            let e = self.key(v, gv, r);
            if self.open.upsert(e) {
                self.stats.heap_pushes += 1;
            }
        }
    }

    /// min over successors s' of c(v, s') + g(s').
    #[inline]
    fn compute_rhs(&self, v: usize) -> f64 {
        let mut best = f64::INFINITY;
        for_each_neighbor(&self.costs, v, |j, step| {
            let x = (step + self.costs.penalty(j)) + self.g[j];
            if x < best {
                best = x;
            }
        });
        best
    }

    /// Octile distance from the start to `v`.
    #[inline]
    fn h(&self, v: usize) -> f64 {
        let w = self.costs.width();
        let dx = (v % w).abs_diff(self.start_col) as f64;
        let dy = (v / w).abs_diff(self.start_row) as f64;
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        hi + (SQRT2 - 1.0) * lo
    }

    #[inline]
    fn key(&self, v: usize, g: f64, rhs: f64) -> Entry {
        let h = self.h(v);
        if g < rhs {
            let k1 = g + h + self.km - UNDER_MARGIN * (1.0 + g);
            Entry { k1, rhs, cell: v as u32, under: true }
        } else {
            Entry { k1: rhs + h + self.km, rhs, cell: v as u32, under: false }
        }
    }

    /// Advances km for a start that moved since the last synchronisation; rekeys if km is large.
    fn sync_km(&mut self) {
        if self.last != self.start {
            self.km += self.costs.octile(self.last, self.start);
            self.last = self.start;
        }
        if self.km > KM_REKEY {
            self.km = 0.0;
            let g = &self.g;
            let (w, sc, sr) = (self.costs.width(), self.start_col, self.start_row);
            self.open.rekey(|e| {
                let v = e.cell as usize;
                let dx = (v % w).abs_diff(sc) as f64;
                let dy = (v / w).abs_diff(sr) as f64;
                let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
                let h = hi + (SQRT2 - 1.0) * lo;
                if e.under {
                    g[v] + h - UNDER_MARGIN * (1.0 + g[v])
                } else {
                    e.rhs + h
                }
            });
        }
    }
}

fn check(i: usize, len: usize, what: &'static str) -> Result<(), PlanError> {
    if i < len {
        Ok(())
    } else {
        Err(PlanError::OffMap { what, index: i, len })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::MOVES;

    fn xorshift(s: &mut u64) -> u64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        *s
    }

    #[test]
    fn neighbours_match_the_cost_map() {
        let mut s = 99u64;
        for _ in 0..50 {
            let (w, h) = (1 + (xorshift(&mut s) % 7) as usize, 1 + (xorshift(&mut s) % 7) as usize);
            let blocked: Vec<bool> =
                (0..w * h).map(|_| xorshift(&mut s).is_multiple_of(3)).collect();
            let m = CostMap::from_blocked(w, h, &blocked);
            for i in 0..w * h {
                let mut mine = Vec::new();
                for_each_neighbor(&m, i, |j, step| mine.push((j, step)));
                let theirs: Vec<(usize, f64)> = (0..MOVES.len())
                    .filter_map(|k| m.neighbor(i, k).map(|j| (j, MOVES[k].2)))
                    .collect();
                assert_eq!(mine, theirs, "cell {i} of {w}x{h}");
            }
        }
    }

    #[test]
    fn start_equals_goal() {
        let m = CostMap::from_blocked(3, 3, &[false; 9]);
        let mut p = DStarLite::new(m, 4, 4).unwrap();
        assert!(p.compute());
        assert_eq!(p.cost(), 0.0);
        assert_eq!(p.path(), Some(vec![4]));
    }

    #[test]
    fn off_map_is_an_error() {
        let m = CostMap::from_blocked(3, 3, &[false; 9]);
        assert!(matches!(
            DStarLite::new(m.clone(), 9, 0),
            Err(PlanError::OffMap { what: "start", .. })
        ));
        assert!(DStarLite::new(m.clone(), 0, 10).is_err());
        let mut p = DStarLite::new(m, 0, 8).unwrap();
        assert!(p.move_start(9).is_err());
        assert!(p.update_cells(&[(3, LETHAL), (100, LETHAL)]).is_err());
        assert_eq!(p.costs().level(3), 0, "nothing applied on error");
    }

    #[test]
    fn open_grid_costs_octile_and_expands_few() {
        let m = CostMap::from_blocked(60, 40, &vec![false; 2400]);
        let (s, g) = (m.index(2, 3), m.index(55, 30));
        let expected = m.octile(s, g);
        let mut p = DStarLite::new(m, s, g).unwrap();
        assert!(p.compute());
        assert!((p.cost() - expected).abs() < 1e-12);
        // With the tie-breaking of this module an open grid expands about one line of cells,
        // not the parallelogram of all shortest paths (27 x 53 = 1431 cells).
        assert!(p.stats().expansions < 200, "{} expansions", p.stats().expansions);
    }
}
