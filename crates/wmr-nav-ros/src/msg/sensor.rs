//! `sensor_msgs`: [`LaserScan`].

use super::{cdr_struct, std_msgs::Header, RosMessage};

/// `sensor_msgs/msg/LaserScan`: ranges at evenly spaced angles, counter-clockwise, in the
/// header's frame (REP 117: +inf for no return within `range_max`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaserScan {
    /// Stamp (of the first ray) and the sensor's frame.
    pub header: Header,
    /// Angle of the first range, rad.
    pub angle_min: f32,
    /// Angle of the last range, rad.
    pub angle_max: f32,
    /// Angle between ranges, rad.
    pub angle_increment: f32,
    /// Time between ranges, s.
    pub time_increment: f32,
    /// Time between scans, s.
    pub scan_time: f32,
    /// Minimum range, m.
    pub range_min: f32,
    /// Maximum range, m.
    pub range_max: f32,
    /// Ranges, m.
    pub ranges: Vec<f32>,
    /// Intensities (empty: none).
    pub intensities: Vec<f32>,
}
cdr_struct!(LaserScan {
    header,
    angle_min,
    angle_max,
    angle_increment,
    time_increment,
    scan_time,
    range_min,
    range_max,
    ranges,
    intensities,
});
impl RosMessage for LaserScan {
    const TYPE: &'static str = "sensor_msgs/msg/LaserScan";
}
