//! Wheel-encoder geometry and calibration of a differential-drive robot (default: Pioneer 3-DX).

use crate::param::{positive, require, InvalidParam};
use serde::{Deserialize, Serialize};

/// Wheel encoders: resolution and geometry, and the odometry's calibration errors.
///
/// Defaults from ARIA's Pioneer 3-DX parameter file `p3dx.p`: `DistConvFactor` 0.485 mm per
/// position unit (the resolution of the odometry the firmware reports) and `DiffConvFactor`
/// 0.0056 (angular velocity = DiffConvFactor/2 x wheel speed difference in mm/s, i.e. an
/// effective track of 2/0.0056 mm = 0.357 m); wheel radius 97.5 mm (195 mm tyres).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct EncoderParams {
    /// Wheel travel per encoder count, m. Default 0.000485.
    pub tick_m: f64,
    /// True effective track (distance between the wheel contact points), m. Default 0.357.
    pub track_m: f64,
    /// Wheel radius, m (documentation of the geometry; odometry works in wheel travel). Default
    /// 0.0975.
    pub wheel_radius_m: f64,
    /// Relative error of the wheel radius the odometry assumes (e.g. 0.01: the odometry believes
    /// the wheels 1% larger than they are, as after tyre wear). Right wheel; dimensionless.
    /// Default 0.
    pub right_radius_error: f64,
    /// Relative error of the left wheel's assumed radius; dimensionless. Default 0.
    pub left_radius_error: f64,
    /// Relative error of the track the odometry assumes; dimensionless. Default 0.
    pub track_error: f64,
}

impl Default for EncoderParams {
    fn default() -> Self {
        Self {
            tick_m: 0.000485,
            track_m: 0.357,
            wheel_radius_m: 0.0975,
            right_radius_error: 0.0,
            left_radius_error: 0.0,
            track_error: 0.0,
        }
    }
}

impl EncoderParams {
    /// Checks resolution, track and radius are finite and positive and the relative errors are in
    /// (-0.5, 0.5).
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first offending field.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("robot.encoder.tick_m", self.tick_m)?;
        positive("robot.encoder.track_m", self.track_m)?;
        positive("robot.encoder.wheel_radius_m", self.wheel_radius_m)?;
        for (name, v) in [
            ("robot.encoder.right_radius_error", self.right_radius_error),
            ("robot.encoder.left_radius_error", self.left_radius_error),
            ("robot.encoder.track_error", self.track_error),
        ] {
            require(v > -0.5 && v < 0.5, name, v, "in (-0.5, 0.5)")?;
        }
        Ok(())
    }
}
