// The fuzz target `ros_yaml` (fuzz/fuzz_targets/ros_yaml.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use std::path::Path;
use wmr_nav::map::ros::parse_yaml;
use wmr_nav::map::MapParams;

/// ROS map_server YAML descriptions: [`parse_yaml`] returns a description with a positive
/// resolution, a finite origin and ordered thresholds, or a one-line error, and never panics.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match parse_yaml(Path::new("maps/map.yaml"), text, &MapParams::default()) {
        Ok(m) => {
            assert!(m.resolution.is_finite() && m.resolution > 0.0, "{m:?}");
            assert!(m.origin.iter().all(|v| v.is_finite()), "{m:?}");
            assert!(0.0 <= m.free_thresh && m.free_thresh < m.occupied_thresh, "{m:?}");
            assert!(m.occupied_thresh <= 1.0, "{m:?}");
        }
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
