//! The topic names of a recorded run.

/// The robot's map (`nav_msgs/OccupancyGrid`, transient local).
pub const MAP: &str = "/map";
/// Every plan and replan (`nav_msgs/Path`).
pub const PLAN: &str = "/plan";
/// The trajectory being tracked (`nav_msgs/Path`).
pub const REFERENCE: &str = "/reference";
/// The reference pose at each controller sample (`geometry_msgs/PoseStamped`).
pub const REFERENCE_POSE: &str = "/reference_pose";
/// The odometry estimate (`nav_msgs/Odometry`).
pub const ODOM: &str = "/odom";
/// The true pose and velocities (`nav_msgs/Odometry`).
pub const GROUND_TRUTH: &str = "/ground_truth";
/// The velocity command sent (`geometry_msgs/TwistStamped`).
pub const CMD_VEL: &str = "/cmd_vel";
/// The range scans (`sensor_msgs/LaserScan`).
pub const SCAN: &str = "/scan";
/// `map -> odom -> base_link` (`tf2_msgs/TFMessage`).
pub const TF: &str = "/tf";
/// `base_link -> laser` (`tf2_msgs/TFMessage`, transient local).
pub const TF_STATIC: &str = "/tf_static";
/// The posture error (3) the controller used, robot frame (`geometry_msgs/Vector3Stamped`).
pub const TRACKING_ERROR: &str = "/tracking_error";
/// The blended adaptive estimates of the TSK controller (`std_msgs/Float64MultiArray`).
pub const ADAPTIVE_PARAMS: &str = "/adaptive_params";
