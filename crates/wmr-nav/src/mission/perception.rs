//! The boundary between the robot and the world: [`Perception`], everything the robot's
//! decisions (replanning, trajectory rebuilding, safety, the end of the mission) see at one
//! controller sample. It holds what a robot has: its odometry estimate at this sample (after any
//! position fix), the velocities its encoders measured, the range readings of a scan in its own
//! frame, and bumper contact. The true pose and the world grid are not in it; the mission's
//! world side ([`super::world`]) makes it, and only metrics, logs and figures see the truth.

use crate::geom::Pose;
use crate::sense::Reading;
use serde::Serialize;

/// What the robot knows at one controller sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Perception {
    /// Mission time of the sample, s.
    pub t: f64,
    /// The odometry's pose estimate at this sample (a position fix taken now included).
    pub estimate: Pose,
    /// Linear and angular velocity measured by the encoders over the last period, m/s, rad/s.
    pub velocity: [f64; 2],
    /// The velocity command V_d = [v, w] the robot sent in the previous period, m/s, rad/s
    /// (what its wheels are being driven to, which its measured speed follows with a lag).
    pub command: [f64; 2],
    /// The range readings of a scan taken at this sample (robot frame), when one is due.
    pub scan: Option<Vec<Reading>>,
    /// The bumper is pressed (the robot touches an obstacle).
    pub bumper: bool,
    /// A position fix reset the estimate at this sample (the robot knows where it is).
    pub fixed: bool,
}
