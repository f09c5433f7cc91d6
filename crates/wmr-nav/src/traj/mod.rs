//! Reference trajectories q_r(t), v_r(t), w_r(t) (paper eqs. 2, 35-36, Fig. 5).
//!
//! - [`sampled`]: a trajectory given by samples, interpolated (CSV files, converted paths).
//! - [`path`]: planner paths to trajectories, the paper's method and a smoothed one (Fig. 5).
//! - [`figure8`]: the eight-shaped reference of Example 1, eqs. (35)-(36).
//! - [`csv`]: trajectories from CSV files (`t,x,y,theta,v,omega`).

pub mod csv;
pub mod figure8;
pub mod path;
pub mod sampled;

pub use csv::{load_csv, parse_csv, TrajError};
pub use figure8::Figure8;
pub use sampled::SampledTrajectory;

use crate::geom::Pose;
use serde::{Deserialize, Serialize};

/// The reference at one instant: pose, velocities and their rates, SI units.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RefState {
    /// Time, s.
    pub t: f64,
    /// Position x, m.
    pub x: f64,
    /// Position y, m.
    pub y: f64,
    /// Heading, rad, wrapped to (-pi, pi].
    pub theta: f64,
    /// Linear velocity v_r, m/s.
    pub v: f64,
    /// Angular velocity w_r, rad/s.
    pub omega: f64,
    /// Linear acceleration dv_r/dt, m/s^2.
    pub dv: f64,
    /// Angular acceleration dw_r/dt, rad/s^2.
    pub domega: f64,
}

impl RefState {
    /// The reference pose (x, y, theta).
    #[inline]
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// A time-parameterized reference trajectory on `[0, duration]`.
pub trait Trajectory {
    /// The reference at time `t` (clamped to `[0, duration]`; after the end, the final pose at rest
    /// for trajectories that end at rest).
    fn sample(&self, t: f64) -> RefState;
    /// Duration, s.
    fn duration(&self) -> f64;
}
