//! `nav_msgs`: [`OccupancyGrid`] with [`MapMetaData`], [`Path`], [`Odometry`].

use super::{builtin::Time, cdr_struct, geometry::*, std_msgs::Header, CdrField, RosMessage};
use crate::cdr::{CdrError, CdrReader, CdrWriter};

/// `nav_msgs/msg/MapMetaData`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MapMetaData {
    /// When the map was loaded.
    pub map_load_time: Time,
    /// Cell edge, m.
    pub resolution: f32,
    /// Cells along x.
    pub width: u32,
    /// Cells along y.
    pub height: u32,
    /// The pose of cell (0, 0)'s corner (the lower-left of the map) in the map frame.
    pub origin: Pose,
}
cdr_struct!(MapMetaData { map_load_time, resolution, width, height, origin });

/// `nav_msgs/msg/OccupancyGrid`: row-major from the origin (row 0 = lowest y), occupancy
/// probabilities 0-100, -1 unknown.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OccupancyGrid {
    /// Stamp and frame.
    pub header: Header,
    /// Size, resolution, origin.
    pub info: MapMetaData,
    /// The cells.
    pub data: Vec<i8>,
}

impl CdrField for OccupancyGrid {
    fn write(&self, w: &mut CdrWriter) {
        self.header.write(w);
        self.info.write(w);
        w.i8_seq(&self.data);
    }
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        Ok(Self { header: Header::read(r)?, info: MapMetaData::read(r)?, data: r.i8_seq()? })
    }
}
impl RosMessage for OccupancyGrid {
    const TYPE: &'static str = "nav_msgs/msg/OccupancyGrid";
}

/// `nav_msgs/msg/Path`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Path {
    /// Stamp and frame.
    pub header: Header,
    /// The poses along the path.
    pub poses: Vec<PoseStamped>,
}
cdr_struct!(Path { header, poses });
impl RosMessage for Path {
    const TYPE: &'static str = "nav_msgs/msg/Path";
}

/// `nav_msgs/msg/Odometry`: pose in `header.frame_id`, twist in `child_frame_id`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Odometry {
    /// Stamp and the pose's frame.
    pub header: Header,
    /// The twist's frame (the robot's).
    pub child_frame_id: String,
    /// The pose.
    pub pose: PoseWithCovariance,
    /// The twist.
    pub twist: TwistWithCovariance,
}
cdr_struct!(Odometry { header, child_frame_id, pose, twist });
impl RosMessage for Odometry {
    const TYPE: &'static str = "nav_msgs/msg/Odometry";
}
