//! `geometry_msgs`: vectors, points, quaternions, poses, twists and transforms, plain and
//! stamped; planar helpers (a heading to a quaternion and back).

use super::{cdr_struct, std_msgs::Header, RosMessage};

/// `geometry_msgs/msg/Vector3`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}
cdr_struct!(Vector3 { x, y, z });

/// `geometry_msgs/msg/Point`, m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// z, m.
    pub z: f64,
}
cdr_struct!(Point { x, y, z });

/// `geometry_msgs/msg/Quaternion` (default: the identity, w = 1, as in the `.msg`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}
cdr_struct!(Quaternion { x, y, z, w });

impl Default for Quaternion {
    fn default() -> Self {
        Self { x: 0.0, y: 0.0, z: 0.0, w: 1.0 }
    }
}

impl Quaternion {
    /// The rotation by `yaw` (rad) about z.
    pub fn from_yaw(yaw: f64) -> Self {
        let (s, c) = (0.5 * yaw).sin_cos();
        Self { x: 0.0, y: 0.0, z: s, w: c }
    }

    /// The rotation about z, rad in (-pi, pi] (the projection of any rotation onto the plane).
    pub fn yaw(&self) -> f64 {
        let siny = 2.0 * (self.w * self.z + self.x * self.y);
        let cosy = 1.0 - 2.0 * (self.y * self.y + self.z * self.z);
        siny.atan2(cosy)
    }
}

/// `geometry_msgs/msg/Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Position, m.
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}
cdr_struct!(Pose { position, orientation });

impl Pose {
    /// The planar pose (x, y, heading) as a ROS pose.
    pub fn planar(p: wmr_nav::geom::Pose) -> Self {
        Self {
            position: Point { x: p.x, y: p.y, z: 0.0 },
            orientation: Quaternion::from_yaw(p.theta),
        }
    }

    /// The planar part: x, y and the yaw.
    pub fn to_planar(&self) -> wmr_nav::geom::Pose {
        wmr_nav::geom::Pose::new(self.position.x, self.position.y, self.orientation.yaw())
    }
}

/// `geometry_msgs/msg/PoseStamped`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PoseStamped {
    /// Stamp and frame.
    pub header: Header,
    /// The pose.
    pub pose: Pose,
}
cdr_struct!(PoseStamped { header, pose });
impl RosMessage for PoseStamped {
    const TYPE: &'static str = "geometry_msgs/msg/PoseStamped";
}

/// `geometry_msgs/msg/PoseWithCovariance` (covariance row-major 6x6: x, y, z, roll, pitch, yaw).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseWithCovariance {
    /// The pose.
    pub pose: Pose,
    /// Its covariance.
    pub covariance: [f64; 36],
}
impl Default for PoseWithCovariance {
    fn default() -> Self {
        Self { pose: Pose::default(), covariance: [0.0; 36] }
    }
}
cdr_struct!(PoseWithCovariance { pose, covariance });

/// `geometry_msgs/msg/Twist`: linear (m/s) and angular (rad/s) velocity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Twist {
    /// Linear velocity, m/s.
    pub linear: Vector3,
    /// Angular velocity, rad/s.
    pub angular: Vector3,
}
cdr_struct!(Twist { linear, angular });
impl RosMessage for Twist {
    const TYPE: &'static str = "geometry_msgs/msg/Twist";
}

impl Twist {
    /// A unicycle's twist: forward speed `v` (m/s) and turn rate `omega` (rad/s).
    pub fn unicycle(v: f64, omega: f64) -> Self {
        Self {
            linear: Vector3 { x: v, ..Vector3::default() },
            angular: Vector3 { z: omega, ..Vector3::default() },
        }
    }
}

/// `geometry_msgs/msg/TwistStamped`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TwistStamped {
    /// Stamp and frame.
    pub header: Header,
    /// The twist.
    pub twist: Twist,
}
cdr_struct!(TwistStamped { header, twist });
impl RosMessage for TwistStamped {
    const TYPE: &'static str = "geometry_msgs/msg/TwistStamped";
}

/// `geometry_msgs/msg/TwistWithCovariance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwistWithCovariance {
    /// The twist.
    pub twist: Twist,
    /// Its covariance, row-major 6x6.
    pub covariance: [f64; 36],
}
impl Default for TwistWithCovariance {
    fn default() -> Self {
        Self { twist: Twist::default(), covariance: [0.0; 36] }
    }
}
cdr_struct!(TwistWithCovariance { twist, covariance });

/// `geometry_msgs/msg/Vector3Stamped`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Vector3Stamped {
    /// Stamp and frame.
    pub header: Header,
    /// The vector.
    pub vector: Vector3,
}
cdr_struct!(Vector3Stamped { header, vector });
impl RosMessage for Vector3Stamped {
    const TYPE: &'static str = "geometry_msgs/msg/Vector3Stamped";
}

/// `geometry_msgs/msg/Transform`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Transform {
    /// Translation, m.
    pub translation: Vector3,
    /// Rotation.
    pub rotation: Quaternion,
}
cdr_struct!(Transform { translation, rotation });

impl Transform {
    /// The planar transform of a pose (translation x, y; rotation about z).
    pub fn planar(p: wmr_nav::geom::Pose) -> Self {
        Self {
            translation: Vector3 { x: p.x, y: p.y, z: 0.0 },
            rotation: Quaternion::from_yaw(p.theta),
        }
    }
}

/// `geometry_msgs/msg/TransformStamped`: the pose of `child_frame_id` in `header.frame_id`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TransformStamped {
    /// Stamp and parent frame.
    pub header: Header,
    /// The child frame.
    pub child_frame_id: String,
    /// The transform.
    pub transform: Transform,
}
cdr_struct!(TransformStamped { header, child_frame_id, transform });
