//! Path planning on the cost graph (paper Sect. 4, eq. (34), Steps 1-4).
//!
//! - [`dstar_lite`]: the improved D* Lite, a stateful incremental planner (built once, then
//!   [`DStarLite::move_start`], [`DStarLite::update_cells`], and [`DStarLite::plan`] for the
//!   [`Plan`], or [`DStarLite::compute`] with [`DStarLite::path`] and [`DStarLite::cost`]).
//! - [`astar`](mod@astar): a one-shot A* over the same graph, written independently of the D* Lite code:
//!   the oracle of the tests and the baseline of the benchmarks.
//!
//! Both search the graph of [`crate::cost::CostMap`]: 8-connected, entry costs, no corner
//! cutting, costs in cell lengths (straight 1, diagonal sqrt(2), plus the entered cell's penalty),
//! and both do their arithmetic in the exact fixed point of [`crate::cost::fixed`] (units of
//! 2^-32 cell lengths) whenever the map's penalty table fits it, in `f64` otherwise.

pub mod astar;
pub mod dstar_lite;
mod g_values;
mod layout;
mod metric;
mod moves;
mod open_list;
mod row_divider;

pub use astar::{astar, AStarResult};
pub use dstar_lite::DStarLite;

use std::time::Duration;

/// Errors of the planners.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PlanError {
    /// A cell index does not lie on the map.
    #[error("{what} cell {index} is off the map ({len} cells)")]
    OffMap {
        /// Which cell: "start", "goal" or "changed".
        what: &'static str,
        /// The offending index.
        index: usize,
        /// Number of cells of the map.
        len: usize,
    },
    /// The map has more cells than the planner can index (u32).
    #[error("map of {0} cells is too large for the planner (at most 4294967294 cells)")]
    TooLarge(usize),
}

/// A path found by [`DStarLite::plan`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The path from the start to the goal, row-major cell indices, both ends included.
    pub cells: Vec<usize>,
    /// Its cost, cell lengths (what [`crate::cost::CostMap::path_cost`] gives for `cells`).
    pub cost: f64,
    /// Vertices expanded by the compute that found it (the running totals are in
    /// [`DStarLite::stats`]).
    pub expansions: u64,
}

/// Counters of a [`DStarLite`] planner, cumulative since it was built (or last reset).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PlanStats {
    /// Calls of [`DStarLite::compute`].
    pub computes: u64,
    /// Vertices expanded (popped and made consistent or underconsistent-reset).
    pub expansions: u64,
    /// Insertions into the open list.
    pub heap_pushes: u64,
    /// Removals of the top of the open list (expansions plus key refreshes).
    pub heap_pops: u64,
    /// Vertices whose rhs value was recomputed or lowered (UpdateVertex calls that changed state).
    pub vertex_updates: u64,
    /// Incremental computes abandoned for a search from scratch, having raised more than a
    /// quarter of the cells whose g was finite (see [`DStarLite::compute`]).
    pub restarts: u64,
    /// Cells whose level actually changed through [`DStarLite::update_cells`].
    pub cells_changed: u64,
    /// Wall-clock time of the last [`DStarLite::compute`].
    pub last_compute: Duration,
    /// Wall-clock time of all [`DStarLite::compute`] calls.
    pub total_compute: Duration,
}
