//! The `.msg` definitions of the message types of [`crate::msg`], and the `ros2msg` schema
//! rosbag2 stores for a topic: the type's definition followed by the definition of every type it
//! uses, depth first, each once, each after a line of 80 `=` and a line `MSG: pkg/Type`.
//!
//! The definitions are those of the ROS 2 interface packages (Jazzy/Kilted), without their
//! comments; nested types are always written with their package (`geometry_msgs/Pose`).
//!
//! # References
//! ROS 2 design, *Interface definitions* (the `.msg` format); the MCAP `ros2` profile
//! (`schema_encoding` `ros2msg`, dependencies concatenated with `MSG:` separators, as the
//! rosbag2 MCAP storage plugin writes them).

/// The separator line between the definitions of a schema (80 `=`).
pub const SEPARATOR: &str =
    "================================================================================";

/// `(pkg/Type, .msg text)` of every type of [`crate::msg`] and of the types they use.
const DEFINITIONS: &[(&str, &str)] = &[
    ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"),
    ("std_msgs/Header", "builtin_interfaces/Time stamp\nstring frame_id\n"),
    ("std_msgs/MultiArrayDimension", "string label\nuint32 size\nuint32 stride\n"),
    ("std_msgs/MultiArrayLayout", "std_msgs/MultiArrayDimension[] dim\nuint32 data_offset\n"),
    ("std_msgs/Float64MultiArray", "std_msgs/MultiArrayLayout layout\nfloat64[] data\n"),
    ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z\n"),
    ("geometry_msgs/Quaternion", "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"),
    ("geometry_msgs/Pose", "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n"),
    ("geometry_msgs/PoseStamped", "std_msgs/Header header\ngeometry_msgs/Pose pose\n"),
    ("geometry_msgs/PoseWithCovariance", "geometry_msgs/Pose pose\nfloat64[36] covariance\n"),
    ("geometry_msgs/Twist", "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n"),
    ("geometry_msgs/TwistStamped", "std_msgs/Header header\ngeometry_msgs/Twist twist\n"),
    ("geometry_msgs/TwistWithCovariance", "geometry_msgs/Twist twist\nfloat64[36] covariance\n"),
    ("geometry_msgs/Vector3Stamped", "std_msgs/Header header\ngeometry_msgs/Vector3 vector\n"),
    (
        "geometry_msgs/Transform",
        "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
    ),
    (
        "geometry_msgs/TransformStamped",
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
    ),
    (
        "nav_msgs/MapMetaData",
        "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\n\
         uint32 height\ngeometry_msgs/Pose origin\n",
    ),
    ("nav_msgs/OccupancyGrid", "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data\n"),
    ("nav_msgs/Path", "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n"),
    (
        "nav_msgs/Odometry",
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n\
         geometry_msgs/TwistWithCovariance twist\n",
    ),
    (
        "sensor_msgs/LaserScan",
        "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n\
         float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n\
         float32[] ranges\nfloat32[] intensities\n",
    ),
    ("tf2_msgs/TFMessage", "geometry_msgs/TransformStamped[] transforms\n"),
];

/// `pkg/Type` of a full type name `pkg/msg/Type` (names without `/msg/` are returned as given).
pub fn short_name(full: &str) -> String {
    full.replacen("/msg/", "/", 1)
}

/// The `.msg` text of `pkg/Type` (or `pkg/msg/Type`), if it is one of ours.
pub fn definition(name: &str) -> Option<&'static str> {
    let short = short_name(name);
    DEFINITIONS.iter().find(|(n, _)| *n == short).map(|(_, d)| *d)
}

/// The nested types a definition uses, in order of their fields (array suffixes dropped).
pub fn dependencies(text: &str) -> Vec<&str> {
    text.lines()
        .filter_map(|line| line.split_whitespace().next())
        .map(|ty| ty.split('[').next().unwrap_or(ty))
        .filter(|ty| ty.contains('/'))
        .collect()
}

/// The `ros2msg` schema of a type (`pkg/msg/Type`): its definition, then each type it uses,
/// depth first, once each. `None` if the type or one it uses is not in [`crate::msg`].
///
/// ```
/// let s = wmr_nav_ros::schema::ros2msg("geometry_msgs/msg/PoseStamped").unwrap();
/// assert!(s.starts_with("std_msgs/Header header\ngeometry_msgs/Pose pose\n"));
/// assert_eq!(s.matches("\nMSG: ").count(), 5); // Header, Time, Pose, Point, Quaternion
/// ```
pub fn ros2msg(full_name: &str) -> Option<String> {
    let mut out = definition(full_name)?.to_string();
    let mut seen = vec![short_name(full_name)];
    append_dependencies(definition(full_name)?, &mut seen, &mut out)?;
    Some(out)
}

fn append_dependencies(text: &str, seen: &mut Vec<String>, out: &mut String) -> Option<()> {
    for dep in dependencies(text) {
        if seen.iter().any(|s| s == dep) {
            continue;
        }
        seen.push(dep.to_string());
        let def = definition(dep)?;
        out.push_str(SEPARATOR);
        out.push_str("\nMSG: ");
        out.push_str(dep);
        out.push('\n');
        out.push_str(def);
        append_dependencies(def, seen, out)?;
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_nested_type_is_defined() {
        for (name, text) in DEFINITIONS {
            for dep in dependencies(text) {
                assert!(definition(dep).is_some(), "{name} uses undefined {dep}");
            }
        }
    }

    #[test]
    fn odometry_schema_lists_each_dependency_once_depth_first() {
        let s = ros2msg("nav_msgs/msg/Odometry").unwrap();
        let order: Vec<&str> = s.lines().filter_map(|l| l.strip_prefix("MSG: ")).collect();
        let want = [
            "std_msgs/Header",
            "builtin_interfaces/Time",
            "geometry_msgs/PoseWithCovariance",
            "geometry_msgs/Pose",
            "geometry_msgs/Point",
            "geometry_msgs/Quaternion",
            "geometry_msgs/TwistWithCovariance",
            "geometry_msgs/Twist",
            "geometry_msgs/Vector3",
        ];
        assert_eq!(order, want);
        assert!(s.contains(&format!("twist\n{SEPARATOR}\nMSG: std_msgs/Header\n")));
        assert_eq!(SEPARATOR.len(), 80);
    }

    #[test]
    fn unknown_types_have_no_schema() {
        assert_eq!(ros2msg("my_msgs/msg/Thing"), None);
        assert_eq!(short_name("nav_msgs/msg/Path"), "nav_msgs/Path");
    }
}
