//! Cost layers (paper Sect. 4, Figs. 3-4): turn an occupancy grid into the planner's graph.
//!
//! - [`costmap`]: the graph itself, one cost level per cell, entry costs, no corner cutting;
//!   `moves`, the per-cell bytes of allowed moves it keeps.
//! - [`fixed`]: the planners' exact fixed-point costs (units of 2^-32 cell lengths).
//! - [`clearance`]: exact Euclidean distance from each cell centre to the nearest wall.
//! - [`band`]: the paper's rule, +1 for each cell entered outside the preferred band.
//! - [`inflation`]: nav2-style inflation, lethal inside the robot radius, exponential decay.
//! - [`layer`]: [`CostLayer`] and [`build`]: grid + [`CostParams`] -> [`CostMap`], with
//!   incremental updates when cells change.
//! - [`params`]: [`CostParams`], [`CostMode`]; [`error`]: [`CostError`].

pub mod band;
pub mod clearance;
pub mod costmap;
pub mod error;
pub mod fixed;
pub mod inflation;
pub mod layer;
mod moves;
pub mod params;

pub use costmap::{CostMap, FREE, LETHAL, MOVES, SQRT2};
pub use error::CostError;
pub use layer::{blocked_mask, build, CostLayer};
pub use params::{CostMode, CostParams};
