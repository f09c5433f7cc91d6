// The fuzz target `bag_metadata` (fuzz/fuzz_targets/bag_metadata.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use std::path::Path;
use wmr_nav_ros::bag::metadata::parse_metadata;

/// rosbag2 `metadata.yaml`: [`parse_metadata`] returns the metadata or a one-line error, and
/// never panics.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match parse_metadata(Path::new("bag/metadata.yaml"), text) {
        Ok(m) => assert!((4..=9).contains(&m.version), "{m:?}"),
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
