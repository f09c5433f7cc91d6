//! Velocity and acceleration limits of the robot (defaults: Pioneer 3-DX).

use crate::param::{positive, InvalidParam};
use serde::{Deserialize, Serialize};

/// Actuator limits, applied to the commands sent to the robot and respected by trajectories.
///
/// Defaults follow the Pioneer 3-DX as configured by ARIA's `p3dx.p` (max translational velocity
/// 1.2 m/s is the hardware limit; ARIA's default software limits are lower), kept conservative for
/// indoor work.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// Maximum linear speed |v|, m/s. Default 0.75.
    pub v_max: f64,
    /// Maximum angular speed |w|, rad/s. Default 1.745 (100 deg/s).
    pub omega_max: f64,
    /// Maximum linear acceleration |dv/dt|, m/s^2. Default 0.3.
    pub a_max: f64,
    /// Maximum angular acceleration |dw/dt|, rad/s^2. Default 1.745 (100 deg/s^2).
    pub alpha_max: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self { v_max: 0.75, omega_max: 1.745, a_max: 0.3, alpha_max: 1.745 }
    }
}

impl Limits {
    /// Clamps a command (v, w) to the speed limits.
    pub fn saturate(&self, v: f64, omega: f64) -> (f64, f64) {
        (v.clamp(-self.v_max, self.v_max), omega.clamp(-self.omega_max, self.omega_max))
    }

    /// Checks every limit is finite and positive.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first offending limit.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("robot.limits.v_max", self.v_max)?;
        positive("robot.limits.omega_max", self.omega_max)?;
        positive("robot.limits.a_max", self.a_max)?;
        positive("robot.limits.alpha_max", self.alpha_max)
    }
}
