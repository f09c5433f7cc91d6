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
//!   underconsistent vertices come first (needed for correctness), and among overconsistent ones
//!   the one put in last (with the fixed-point costs; the one reached from the vertex just
//!   expanded, nearer the start, like A*'s "prefer larger g") or the one with the larger rhs
//!   (with `f64` costs). The search stops when the start is consistent and the top key is not
//!   smaller than the start's key `[g(start) + km, overconsistent]`, which an overconsistent tie
//!   never is. The correctness argument (sketch): at termination every overconsistent vertex has
//!   first key `>= g(start) + km` and every underconsistent one `> g(start) + km`; following a
//!   true shortest path from the start to the goal, a g that is too large would put an
//!   overconsistent vertex with a smaller key on it, and following the argmin chain of the start,
//!   a g that is too small would meet an inconsistent vertex with a key `<= g(start) + km`. The
//!   same argument applied to a popped overconsistent vertex shows that its rhs is then its true
//!   goal distance, as in A*.
//! - **Exact arithmetic.** Whenever the map's penalty table fits it, costs, g, rhs, the
//!   heuristic and `km` are integers in units of `2^-32` cell lengths ([`crate::cost::fixed`]),
//!   so every comparison is exact: keys tie exactly where they tie in the integer graph, and the
//!   first key components taken out of the open list within one compute never decrease (Koenig
//!   and Likhachev's lemma: with a consistent heuristic, a vertex put in while another is expanded
//!   has a key at least the expanded one's; the integer octile distance is consistent for the
//!   integer steps, see [`crate::cost::fixed::octile_fixed`]). That is what lets the open list be
//!   a radix heap (see `plan::open_list`). Between computes, a start move only raises keys (`km`
//!   grows by the octile distance the start moved, by the triangle inequality), and a cell change
//!   may put in a key below the last one taken out, which re-bases the heap once. The path found
//!   is optimal for the integer costs and within a relative `2^-31` of the optimum for the `f64`
//!   ones; the cost reported is the `f64` sum of its moves.
//! - **Floating point.** On tables the fixed point does not fit (penalties near `f64::MAX`, say),
//!   costs are `f64` cell lengths; keys are compared with [`f64::total_cmp`] (a total order, no
//!   NaN can arise: only non-negative finite values and `+inf` are ever added, never subtracted
//!   from one another), in a binary heap (rounding may make a key a little below the last one
//!   taken out). Underconsistent keys are lowered by a margin of `1e-9 * (1 + g)` so that a tie
//!   with the start's key that rounding turned into a near-tie is still expanded; expanding a
//!   vertex early is always safe.
//! - **Lazy deletion.** A vertex whose key changes gets a new open-list entry; the old one stays
//!   and is skipped when it comes to the top (its cell is consistent, or it is not the cell's
//!   newest entry). No entry is moved or removed in the middle of the list. When stale entries
//!   outnumber the inconsistent vertices (by two to one, plus 4096), the list is rebuilt from
//!   its own entries (every inconsistent vertex has one) at the start of a compute, which bounds
//!   its size across long missions.
//! - **km drift.** `km` is only advanced when the planner has work to do after a move, by the
//!   octile distance from the last synchronised start, and when it passes [`KM_REKEY`] every key in
//!   the open list is recomputed with `km = 0` (O(open list)). So `km` stays small (and, in
//!   `f64`, its rounding error far below the margin above), whatever the number of moves.
//! - **Restarts.** An incremental compute that raises (expands underconsistent) more than a
//!   quarter of the cells whose g is finite, and at least [`DStarLite::set_restart_floor`]'s
//!   number (1024 by default), is abandoned for a search from scratch from the current start.
//!   When a robot navigating a maze under the freespace assumption finds the corridor ahead
//!   closed, the repair can cost six to seven times a search from scratch: it raises most of
//!   the tree and lowers it again, and a raised cell costs about five expansions of a search
//!   from scratch. The limit counts operations, not time, so the plans do not depend on the
//!   machine.
//! - **Blocked start or goal.** A lethal cell has no moves in or out. `compute` then reports no path
//!   at once and leaves the pending work in the open list for when the cell is freed.
//!
//! # Data layout (where the time goes)
//!
//! The state is one table of 8-byte words over `u32` cell indices, allocated as zeroed memory so
//! that building a planner writes nothing and a search touches only the cells it reaches (see
//! `plan::g_values`). On maps at least 2048 cells wide the table is laid out in strips of 64
//! columns rather than in the cost map's rows, so that the rows above and below a cell are 512
//! bytes away, not a row's length, and a search's pages follow the area it covers (see
//! `plan::layout`). A word is a consistent cell's g (= rhs), or a *fresh* cell's rhs with a
//! flag (g infinite: the frontier, the only inconsistent kind a first plan makes), or the index
//! of a record holding g, rhs and the key (a cell whose g is finite and wrong, after a change),
//! kept in a table reused through a free list. The cost map keeps, beside each cell's level,
//! its byte of allowed moves (the corner rule, lethal cells and the map's border folded in,
//! updated with the levels). An expansion finds the popped cell's coordinates once (a
//! multiplication, not a division); inside the border it reads the eight neighbours' words as
//! three rows of three and tests them all without a branch (one integer comparison each rejects
//! a neighbour that cannot be lowered, whatever its kind), then visits only the ones to lower,
//! reached by a fixed index offset, with their coordinates (for the heuristic) from the move's
//! step: no bounds check, corner check or division per neighbour. A new or changed key is one
//! append to a bucket of the radix heap.
//!
//! # Memory
//!
//! Per cell: the word (8 bytes), and in the cost map the level and the move byte (2 bytes) =
//! 10 bytes; rhs values of consistent cells are their g, fresh cells keep theirs in the word,
//! and only recorded cells (24 bytes a record with fixed-point costs) need more. The open list
//! holds 12 bytes per entry.
//!
//! # References
//!
//! - S. Koenig, M. Likhachev, *D\* Lite*, AAAI 2002 (Fig. 4, the optimized version).
//! - Li et al. 2016, Sect. 4, eq. (34) and Steps 1-4 (the paper's improved D\* Lite; its
//!   wall-clearance costs live in the cost layer).

use super::layout::{RowMajor, Strips, STRIPS_FROM};
use super::metric::Metric;
use super::{Plan, PlanError, PlanStats};
use crate::cost::CostMap;

mod core;
mod search;

use self::core::Core;

/// When `km` exceeds this (cell lengths), all open-list keys are recomputed with `km = 0`.
pub const KM_REKEY: f64 = 65536.0;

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
/// assert!((p.costs().path_cost(&path).unwrap() - p.cost()).abs() < 1e-9);
/// assert!((p.cost() - (2.0 + 2.0 * std::f64::consts::SQRT_2)).abs() < 1e-9);
/// ```
#[derive(Debug, Clone)]
pub struct DStarLite {
    inner: Inner,
}

/// The planner on the map's arithmetic (see [`crate::cost::fixed`]) and in the layout of its
/// width (see `plan::layout`; the rare `f64` planners keep the cost map's).
#[derive(Debug, Clone)]
enum Inner {
    Fixed(Core<u64, RowMajor>),
    FixedStrips(Core<u64, Strips>),
    Float(Core<f64, RowMajor>),
}

/// Runs `$e` with `$p` bound to the planner's core, whichever its arithmetic.
macro_rules! with_core {
    ($self:expr, $p:ident => $e:expr) => {
        match $self {
            Inner::Fixed($p) => $e,
            Inner::FixedStrips($p) => $e,
            Inner::Float($p) => $e,
        }
    };
}

impl DStarLite {
    /// A planner from `start` to `goal` on `costs` (moved in; see [`DStarLite::costs`]). No search
    /// is done until [`DStarLite::compute`]. A blocked start or goal is allowed: there is simply
    /// no path until it is freed. Construction allocates the per-cell table as zeroed memory and
    /// writes none of it: its cost does not grow with the map (beyond the allocation).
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
        let too_large = PlanError::TooLarge(n);
        let inner = if costs.uses_fixed_point() && costs.width() >= STRIPS_FROM {
            Inner::FixedStrips(Core::new(costs, start as u32, goal as u32).ok_or(too_large)?)
        } else if costs.uses_fixed_point() {
            Inner::Fixed(Core::new(costs, start as u32, goal as u32).ok_or(too_large)?)
        } else {
            Inner::Float(Core::new(costs, start as u32, goal as u32).ok_or(too_large)?)
        };
        Ok(Self { inner })
    }

    /// Forgets all search state and plans anew from `start` to `goal` on the current costs,
    /// reusing what does not depend on them (cheaper than building a new planner). Counters are
    /// kept.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if `start` or `goal` is not a cell of the map.
    pub fn reset(&mut self, start: usize, goal: usize) -> Result<(), PlanError> {
        let n = self.costs().len();
        check(start, n, "start")?;
        check(goal, n, "goal")?;
        with_core!(&mut self.inner, p => p.reset(start as u32, goal as u32));
        Ok(())
    }

    /// The cost graph the planner works on (with every change applied so far).
    pub fn costs(&self) -> &CostMap {
        with_core!(&self.inner, p => &p.costs)
    }

    /// Gives the cost graph back.
    pub fn into_costs(self) -> CostMap {
        with_core!(self.inner, p => p.costs)
    }

    /// Counters since the planner was built.
    pub fn stats(&self) -> &PlanStats {
        with_core!(&self.inner, p => &p.stats)
    }

    /// The current start cell.
    pub fn start(&self) -> usize {
        with_core!(&self.inner, p => p.start_cell() as usize)
    }

    /// The goal cell.
    pub fn goal(&self) -> usize {
        with_core!(&self.inner, p => p.goal_cell() as usize)
    }

    /// The key modifier `km` (cell lengths).
    pub fn km(&self) -> f64 {
        with_core!(&self.inner, p => p.km.to_f64())
    }

    /// Whether the planner searches with the exact fixed-point costs ([`crate::cost::fixed`]);
    /// false on maps whose penalty table does not fit them, which are searched in `f64`.
    pub fn uses_fixed_point(&self) -> bool {
        matches!(self.inner, Inner::Fixed(_) | Inner::FixedStrips(_))
    }

    /// Current g value of a cell (its estimated cost to the goal, cell lengths; infinite if
    /// unknown or unreachable), or `None` off the map.
    pub fn g(&self, cell: usize) -> Option<f64> {
        with_core!(&self.inner, p => p.try_g(cell).map(Metric::to_f64))
    }

    /// Number of vertices in the open list (the inconsistent ones).
    pub fn open_len(&self) -> usize {
        with_core!(&self.inner, p => p.open_len())
    }

    /// Bytes the planner holds, from the capacities of its buffers (the cost map included).
    pub fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>() + with_core!(&self.inner, p => p.heap_bytes())
    }

    /// Moves the start (the robot's cell). Call [`DStarLite::compute`] before reading the path.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if the cell is not on the map.
    pub fn move_start(&mut self, new_start: usize) -> Result<(), PlanError> {
        check(new_start, self.costs().len(), "start")?;
        with_core!(&mut self.inner, p => p.move_start(new_start as u32));
        Ok(())
    }

    /// Sets the level of cells (`(cell, level)`; [`crate::cost::LETHAL`] blocks a cell, any other
    /// level frees it with that level's penalty) and updates every vertex whose outgoing edges
    /// changed: the cell itself (its moves out), its eight neighbours (their moves into it) and,
    /// through the corner rule, the diagonal moves passing beside it (which join two of those
    /// neighbours). Cost increases and decreases are both handled by recomputing those vertices'
    /// rhs values. The allowed-move bytes of those cells are recomputed on their next use.
    ///
    /// # Errors
    /// [`PlanError::OffMap`] if a cell is not on the map; then nothing is changed.
    pub fn update_cells(&mut self, changes: &[(usize, u8)]) -> Result<(), PlanError> {
        let n = self.costs().len();
        if let Some(&(bad, _)) = changes.iter().find(|(i, _)| *i >= n) {
            return Err(PlanError::OffMap { what: "changed", index: bad, len: n });
        }
        with_core!(&mut self.inner, p => p.update_cells(changes));
        Ok(())
    }

    /// ComputeShortestPath: brings the g values up to date for the current start, goal and costs.
    /// Returns whether a path exists. Does no work (and returns false) while the start or the goal
    /// is blocked.
    ///
    /// An incremental compute that raises (expands underconsistent) more than a quarter of the
    /// cells whose g is finite, and at least [`DStarLite::set_restart_floor`]'s number, is
    /// abandoned for a search from scratch from the current start ([`PlanStats::restarts`]):
    /// such a repair has spent about what a search from scratch costs with as much again to
    /// come (a raised cell costs about five expansions of a search from scratch). The result is
    /// the same shortest path cost either way.
    pub fn compute(&mut self) -> bool {
        with_core!(&mut self.inner, p => p.compute())
    }

    /// Sets the least number of cells an incremental compute must raise before it may restart
    /// from scratch (see [`DStarLite::compute`]; 1024 by default, `u64::MAX` never restarts).
    pub fn set_restart_floor(&mut self, cells: u64) {
        with_core!(&mut self.inner, p => p.restart_floor = cells);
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
    /// assert!((plan.cost - 2.0 * std::f64::consts::SQRT_2).abs() < 1e-9);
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
        let before = self.stats().expansions;
        if !self.compute() {
            return None;
        }
        let (cells, cost) = with_core!(&self.inner, p => p.path_and_cost())?;
        Some(Plan { cells, cost, expansions: self.stats().expansions - before })
    }

    /// Cost of the current path ([`DStarLite::path`]) from the start to the goal, cell lengths:
    /// the `f64` costs of its moves summed from the goal back (what [`CostMap::path_cost`] gives
    /// for it, up to the order of the additions). Infinite if there is none, or if changes are
    /// pending (call [`DStarLite::compute`] first). The search itself runs on the map's
    /// arithmetic: with fixed-point costs the path is optimal for them, and so within a
    /// relative `2^-31` of the optimum of the `f64` costs (see [`crate::cost::fixed`]).
    pub fn cost(&self) -> f64 {
        with_core!(&self.inner, p => p.cost())
    }

    /// The path from the start to the goal (cells, both ends included), by greedy descent: from
    /// each cell the neighbour `s'` minimising `c(s, s') + g(s')`, ties broken by the order of
    /// [`crate::cost::MOVES`]. `None` if there is no path or changes are pending. The g values
    /// strictly decrease along the path (each step costs at least 1), which is checked: a
    /// violation would be a bug and gives `None` (and a debug assertion) instead of a loop.
    pub fn path(&self) -> Option<Vec<usize>> {
        with_core!(&self.inner, p => p.path())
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
    use crate::cost::LETHAL;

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

    /// Maps from [`STRIPS_FROM`] cells wide are searched in strips, narrower ones in the cost
    /// map's layout; both find the octile distance on an open grid, a wall's detour, and after
    /// a reset the path between two other cells.
    #[test]
    fn the_layout_follows_the_width() {
        for (w, strips) in [(STRIPS_FROM - 1, false), (STRIPS_FROM, true), (STRIPS_FROM + 70, true)]
        {
            let h = 5;
            let mut m = CostMap::from_blocked(w, h, &vec![false; w * h]);
            let (s, g) = (m.index(3, 2), m.index(w - 2, 1));
            let open = m.octile(s, g);
            let mut p = DStarLite::new(m.clone(), s, g).unwrap();
            assert_eq!(matches!(p.inner, Inner::FixedStrips(_)), strips, "width {w}");
            assert!(p.compute());
            assert!((p.cost() - open).abs() < 1e-9, "width {w}");
            // A wall across the map but for its bottom row, at a strip's first column.
            let wall: Vec<(usize, u8)> = (0..h - 1).map(|r| (m.index(64, r), LETHAL)).collect();
            p.update_cells(&wall).unwrap();
            for &(i, l) in &wall {
                m.set_level(i, l);
            }
            assert!(p.compute());
            let a = crate::plan::astar(&m, s, g).unwrap().found.unwrap().1;
            assert!((p.cost() - a).abs() < 1e-9, "width {w}: {} against A* {a}", p.cost());
            assert!(m.path_cost(&p.path().unwrap()).is_some());
            // Planned anew between other cells, across the last strip's padding.
            let (s2, g2) = (m.index(w - 1, 4), m.index(0, 0));
            p.reset(s2, g2).unwrap();
            assert!(p.compute());
            assert_eq!((p.start(), p.goal()), (s2, g2));
            let a = crate::plan::astar(&m, s2, g2).unwrap().found.unwrap().1;
            assert!((p.cost() - a).abs() < 1e-9, "width {w} after a reset");
        }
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
