//! The peers the planner benchmark compares with.
//!
//! - [`pathfinding`]: the `pathfinding` crate's A*, on our graph (the first-plan baseline).
//! - [`dstar`]: `rust_robotics_planning`'s D* Lite, replaying our replanning runs.
//! - [`protocol`]: how that peer runs in a child process with a wall-clock budget (its path
//!   extraction has no loop guard and can cycle between two cells forever, so it must be
//!   killable): the run's spec on the child's command line, one JSON line per plan back.

pub(crate) mod dstar;
pub(crate) mod pathfinding;
pub(crate) mod protocol;

use std::path::PathBuf;

/// How to start the child process that replays a run with the external peer: `program` with
/// `args` and then the run's spec as the last argument. The child must call
/// [`super::peer_child`] with that spec and its standard output.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PeerCommand {
    /// The executable.
    pub program: PathBuf,
    /// Its arguments before the spec.
    pub args: Vec<String>,
}
