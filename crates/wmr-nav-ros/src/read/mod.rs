//! What the project takes from a robot's bags.
//!
//! - [`map`]: [`last_map`], the last `nav_msgs/OccupancyGrid` of a topic as the project's grid.
//! - [`align`]: [`aligned_rows`], odometry and velocity commands on one clock, the rows
//!   `t, v_cmd, omega_cmd, v, omega` of an identification log.

pub mod align;
pub mod map;

pub use align::{aligned_rows, AlignedRow};
pub use map::last_map;
