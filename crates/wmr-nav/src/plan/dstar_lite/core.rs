//! The planner's state, generic over its arithmetic ([`Metric`]): the per-cell tables, the
//! inconsistent vertices' records and the open list, and everything but the search itself.

use crate::cost::{CostMap, MOVES};
use crate::plan::g_values::{GValues, FRESH};
use crate::plan::layout::{Layout, RowMajor};
use crate::plan::metric::Metric;
use crate::plan::moves;
use crate::plan::open_list::Queue;
use crate::plan::PlanStats;

/// An inconsistent vertex whose g is finite: its g and rhs values and the key of its newest
/// open-list entry (older entries of the cell, with other keys, are stale).
#[derive(Debug, Clone, Copy)]
pub(super) struct Record<M: Metric> {
    pub g: M,
    pub rhs: M,
    pub key: M::Key,
}

/// An incremental compute that raises more than this fraction of the cells whose g is finite
/// (see [`Core::raise_limit`]) is abandoned for a search from scratch.
const RAISED_FRACTION: u64 = 4;

/// The default least number of raised cells at which a compute is abandoned (see
/// `DStarLite::set_restart_floor`): on small trees a repair is always cheap.
const RESTART_FLOOR: u64 = 1024;

/// D* Lite on one arithmetic, in one layout of its tables.
#[derive(Debug, Clone)]
pub(crate) struct Core<M: Metric, L: Layout> {
    pub costs: CostMap,
    /// The layout of the per-cell tables (see [`crate::plan::layout`]). The vertices of the
    /// search (the open list's entries, the start, the goal) are indices in it.
    pub layout: L,
    /// Per cell: a word (see [`crate::plan::g_values`]): consistent, fresh (g infinite, rhs the
    /// value) or a record's index.
    pub g: GValues<M>,
    pub records: Vec<Record<M>>,
    /// Indices of free records.
    pub free: Vec<u32>,
    pub open: M::Queue,
    /// Number of inconsistent vertices.
    pub open_count: usize,
    /// The cost map's own layout: its indices' coordinates and its moves' offsets.
    pub grid: RowMajor,
    /// The start and the goal (vertices: indices in the layout).
    pub start: u32,
    pub start_col: u32,
    pub start_row: u32,
    pub goal: u32,
    /// Start at the last synchronisation of `km`.
    pub last: u32,
    pub km: M,
    pub found: bool,
    pub pending: bool,
    /// Whether some open-list key may be out of date (computed before the last change of the
    /// start and `km`); until then a popped key is always fresh and is not recomputed, and every
    /// inconsistent vertex has an entry with its exact key.
    pub stale_keys: bool,
    /// Whether the first entry of a fresh cell to come up is its newest, with its current key
    /// (true from a new planner or a rebuilt open list until a cell changes or an underconsistent
    /// vertex is expanded: until then a fresh cell only ever gets lower values, and a cell that
    /// was expanded never becomes fresh again). While it holds and the keys are not stale, a
    /// fresh cell's key is not recomputed when it comes up.
    pub exact_fresh: bool,
    /// Cells whose g is finite: expanded from fresh and not raised since (a record's
    /// overconsistent expansion lowers a finite g and leaves the count).
    pub settled: u64,
    /// The least number of raised cells at which an incremental compute is abandoned.
    pub restart_floor: u64,
    pub stats: PlanStats,
}

impl<M: Metric, L: Layout> Core<M, L> {
    /// A planner on `costs` from cell `start` to cell `goal` (cost-map indices, checked by the
    /// caller), or `None` if its tables would have `u32::MAX` entries or more.
    pub fn new(costs: CostMap, start: u32, goal: u32) -> Option<Self> {
        let layout = L::new(costs.width(), costs.height())?;
        let grid = RowMajor::new(costs.width(), costs.height())?;
        let mut p = Self {
            g: GValues::new(layout.len()),
            layout,
            records: Vec::new(),
            free: Vec::new(),
            open: M::Queue::new(),
            open_count: 0,
            grid,
            costs,
            start: 0,
            start_col: 0,
            start_row: 0,
            goal: 0,
            last: 0,
            km: M::ZERO,
            found: false,
            pending: true,
            stale_keys: false,
            exact_fresh: true,
            settled: 0,
            restart_floor: RESTART_FLOOR,
            stats: PlanStats::default(),
        };
        p.init(start, goal);
        Some(p)
    }

    /// Forgets the search state (see `DStarLite::reset`).
    pub fn reset(&mut self, start: u32, goal: u32) {
        self.g.reset();
        self.records.clear();
        self.free.clear();
        self.open.clear();
        self.open_count = 0;
        self.init(start, goal);
    }

    /// Abandons the search state for a search from scratch from the current start on the current
    /// costs (an incremental repair past [`Core::raise_limit`]).
    pub fn restart(&mut self) {
        let (start, goal) = (self.start_cell(), self.goal_cell());
        self.stats.restarts += 1;
        self.reset(start, goal);
    }

    /// The underconsistent expansions (cells raised) an incremental compute may do before it is
    /// abandoned for a search from scratch: a quarter of the cells whose g is finite, at least
    /// [`Core::restart_floor`]. (A search from scratch raises no cell: with no finite g there is
    /// no record, and only a record can be underconsistent.)
    ///
    /// A raised cell costs its raise, the rhs recomputations of the neighbours that depended on
    /// it (3.25 per expansion in replanning) and, mostly, its lowering again: about five
    /// expansions of a search from scratch (275 against 50-60 ns each, measured). A repair that
    /// has raised a quarter of the tree has so spent about what a search from scratch over the
    /// tree costs, with as much again to come. When the robot finds the corridor ahead closed in
    /// a maze explored under the freespace assumption, such repairs cost 6-7 times a search
    /// from scratch (docs/planner-performance.md, seventh round); a repair below the limit runs
    /// as before. The count is of operations, not of time, so that the plans do not depend on
    /// the machine's speed.
    pub fn raise_limit(&self) -> u64 {
        (self.settled / RAISED_FRACTION).max(self.restart_floor)
    }

    /// The vertex (the index in the layout) of cost-map cell `i`.
    pub fn vertex(&self, i: u32) -> u32 {
        let (c, r) = self.grid.coords(i);
        self.layout.index(c, r)
    }

    /// The start's cost-map index.
    pub fn start_cell(&self) -> u32 {
        self.layout.cell(self.start, self.start_col, self.start_row)
    }

    /// The goal's cost-map index.
    pub fn goal_cell(&self) -> u32 {
        let (c, r) = self.layout.coords(self.goal);
        self.layout.cell(self.goal, c, r)
    }

    fn init(&mut self, start: u32, goal: u32) {
        self.start = self.vertex(start);
        self.last = self.start;
        self.goal = self.vertex(goal);
        (self.start_col, self.start_row) = self.grid.coords(start);
        self.km = M::ZERO;
        self.found = false;
        self.pending = true;
        self.stale_keys = false;
        self.exact_fresh = true;
        self.settled = 0;
        // rhs(goal) = 0, g(goal) = inf: the goal is the only inconsistent vertex.
        let (c, r) = self.grid.coords(goal);
        self.set_rhs(self.goal, c, r, M::ZERO);
    }

    /// Number of inconsistent vertices.
    pub fn open_len(&self) -> usize {
        self.open_count
    }

    /// g value of cell `v`.
    #[inline(always)]
    pub fn g_of(&self, v: u32) -> M {
        let (val, tag) = self.g.get_both(v);
        self.g_from(val, tag)
    }

    /// g value of a cell whose word decodes to `(val, tag)`.
    #[inline(always)]
    pub fn g_from(&self, val: M, tag: u32) -> M {
        match tag {
            0 => val,
            FRESH => M::INF,
            _ => self.records[tag as usize - 1].g,
        }
    }

    /// g value of cost-map cell `v`, `None` off the map.
    pub fn try_g(&self, v: usize) -> Option<M> {
        (v < self.costs.len()).then(|| self.g_of(self.vertex(v as u32)))
    }

    /// Bytes held by the buffers.
    pub fn heap_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.g.heap_bytes()
            + self.records.capacity() * std::mem::size_of::<Record<M>>()
            + self.free.capacity() * std::mem::size_of::<u32>()
            + self.open.heap_bytes()
            + self.costs.heap_bytes()
    }

    pub fn move_start(&mut self, new_start: u32) {
        let v = self.vertex(new_start);
        if v != self.start {
            self.start = v;
            (self.start_col, self.start_row) = self.grid.coords(new_start);
            self.pending = true;
        }
    }

    /// See `DStarLite::update_cells` (indices checked by the caller).
    pub fn update_cells(&mut self, changes: &[(usize, u8)]) {
        let mut affected: Vec<u32> = Vec::new();
        let (w, h) = (self.costs.width(), self.costs.height());
        // The cost map recomputes the allowed moves around each cell whose lethality changes.
        for &(i, level) in changes {
            if self.costs.set_level(i, level) == level {
                continue;
            }
            self.stats.cells_changed += 1;
            let (c, r) = (i % w, i / w);
            for rr in r.saturating_sub(1)..=(r + 1).min(h - 1) {
                for cc in c.saturating_sub(1)..=(c + 1).min(w - 1) {
                    affected.push((rr * w + cc) as u32);
                }
            }
        }
        if affected.is_empty() {
            return;
        }
        affected.sort_unstable();
        affected.dedup();
        self.pending = true;
        self.exact_fresh = false;
        self.sync_km();
        let goal = self.goal_cell();
        for i in affected {
            if i != goal {
                let (cv, rv) = self.grid.coords(i);
                let v = self.layout.index(cv, rv);
                let r = self.compute_rhs(v, cv, rv);
                self.set_rhs(v, cv, rv, r);
            }
        }
    }

    /// The start's g value if a path is known and nothing is pending, else infinity.
    fn start_value(&self) -> M {
        if self.found && !self.pending {
            self.g_of(self.start)
        } else {
            M::INF
        }
    }

    /// The greedy descent from the start to the goal: `step(cell, k)` for every move, with the
    /// cost-map cell it enters and the move's index in [`MOVES`]; false (nothing stepped) if no
    /// path is known or changes are pending, or if the descent fails (see `DStarLite::path`).
    #[inline(always)]
    fn descend(&self, mut step: impl FnMut(u32, usize)) -> bool {
        if self.start_value().order(M::INF).is_ge() {
            return false;
        }
        let mut cur = self.start;
        let (mut col, mut row) = (self.start_col, self.start_row);
        let mut cell = self.start_cell();
        while cur != self.goal {
            let (_, k) = self.best_successor::<true>(cur, col, row);
            let next = if k < 8 { cur.wrapping_add(self.layout.offset(col, k)) } else { u32::MAX };
            if next == u32::MAX || self.g_of(next) >= self.g_of(cur) {
                debug_assert!(false, "D* Lite path descent failed at cell {cell}");
                return false;
            }
            cell = cell.wrapping_add(self.grid.offset(col, k));
            step(cell, k);
            (col, row) = moves::neighbour_coords(col, row, k);
            cur = next;
        }
        true
    }

    /// Moves a path has at most: every move costs at least one cell length, so g(start) (room
    /// for the callers' vectors at once, not by doubling).
    fn room(&self) -> usize {
        (self.g_of(self.start).to_f64() as usize).min(self.costs.len())
    }

    /// The cost of a move `k` into cost-map cell `cell`, `f64` cell lengths.
    #[inline(always)]
    fn step_cost(&self, cell: u32, k: usize) -> f64 {
        MOVES[k].2 + self.costs.penalty(cell as usize)
    }

    /// The moves' costs summed from the goal back to the start (the order in which D* Lite adds
    /// them up into g values, so that with `f64` costs this is the start's g value).
    fn sum_back(steps: &[f64]) -> f64 {
        steps.iter().rev().fold(0.0, |acc, &s| s + acc)
    }

    /// The path by greedy descent and its cost in `f64` cell lengths (see [`Core::sum_back`]);
    /// see `DStarLite::path`.
    pub fn path_and_cost(&self) -> Option<(Vec<usize>, f64)> {
        let room = self.room();
        let mut path = Vec::with_capacity(room.saturating_add(1));
        let mut steps: Vec<f64> = Vec::with_capacity(room);
        path.push(self.start_cell() as usize);
        self.descend(|cell, k| {
            path.push(cell as usize);
            steps.push(self.step_cost(cell, k));
        })
        .then(|| (path, Self::sum_back(&steps)))
    }

    pub fn path(&self) -> Option<Vec<usize>> {
        let mut path = Vec::with_capacity(self.room().saturating_add(1));
        path.push(self.start_cell() as usize);
        self.descend(|cell, _| path.push(cell as usize)).then_some(path)
    }

    /// The cost of [`Core::path`] without building it: only the moves' costs are kept, to be
    /// summed in the order of [`Core::path_and_cost`].
    pub fn cost(&self) -> f64 {
        let mut steps: Vec<f64> = Vec::with_capacity(self.room());
        if self.descend(|cell, k| steps.push(self.step_cost(cell, k))) {
            Self::sum_back(&steps)
        } else {
            f64::INFINITY
        }
    }
}
