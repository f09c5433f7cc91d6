// The fuzz target `mcap` (fuzz/fuzz_targets/mcap.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use std::path::Path;
use wmr_nav_ros::bag::mcap_storage::read_topic_in;
use wmr_nav_ros::grid::{from_ros, FREE_THRESH, OCCUPIED_THRESH};
use wmr_nav_ros::msg::{decode, OccupancyGrid, Odometry, Twist, TwistStamped};

fn one_line(e: impl std::fmt::Display) {
    let text = e.to_string();
    assert!(!text.contains('\n'), "{text}");
}

/// MCAP storage files of rosbag2 bags: reading the topics `/map`, `/odom` and `/cmd_vel`
/// returns their messages or a one-line error, each message decodes as its type or gives a
/// one-line error, and a decoded map becomes a grid or a one-line error; nothing panics.
pub fn check(data: &[u8]) {
    for topic in ["/map", "/odom", "/cmd_vel"] {
        let mut out = Vec::new();
        if let Err(e) = read_topic_in(Path::new("bag/bag_0.mcap"), data, topic, &mut out) {
            one_line(e);
            continue;
        }
        for m in &out {
            match topic {
                "/map" => match decode::<OccupancyGrid>(&m.data) {
                    Ok(grid) => {
                        if let Ok(g) = from_ros(&grid, OCCUPIED_THRESH, FREE_THRESH) {
                            assert_eq!(g.cells().len(), g.width() * g.height());
                        }
                    }
                    Err(e) => one_line(e),
                },
                "/odom" => decode::<Odometry>(&m.data).err().into_iter().for_each(one_line),
                _ => {
                    decode::<Twist>(&m.data).err().into_iter().for_each(one_line);
                    decode::<TwistStamped>(&m.data).err().into_iter().for_each(one_line);
                }
            }
        }
    }
}
