//! The project's occupancy grid as a `nav_msgs/OccupancyGrid` and back.
//!
//! ROS stores rows from the origin up (row 0 = lowest y); the project's grid stores row 0 at the
//! top. Values: free 0, occupied 100, unknown -1. Reading, a value is occupied above the
//! occupied threshold and free below the free threshold (map_server's defaults 0.65 and 0.25,
//! or [`MapParams`](wmr_nav::map::MapParams)' overrides), unknown otherwise, and -1 (or any
//! value outside 0-100) is unknown. The resolution, a float32 in the message, is read as the
//! shortest decimal of that float32 (0.05, not 0.0500000007).

use crate::msg::{builtin::Time, std_msgs::Header, MapMetaData, OccupancyGrid as RosGrid, Pose};
use wmr_nav::map::{Occupancy, OccupancyGrid};

/// map_server's default occupied threshold.
pub const OCCUPIED_THRESH: f64 = 0.65;
/// map_server's default free threshold.
pub const FREE_THRESH: f64 = 0.25;

/// The grid as a ROS map in frame `frame` at `stamp`.
pub fn to_ros(grid: &OccupancyGrid, stamp: Time, frame: &str) -> RosGrid {
    let (w, h) = (grid.width(), grid.height());
    let mut data = Vec::with_capacity(w * h);
    for ros_row in 0..h {
        let row = &grid.cells()[(h - 1 - ros_row) * w..(h - ros_row) * w];
        data.extend(row.iter().map(|c| match c {
            Occupancy::Free => 0,
            Occupancy::Occupied => 100,
            Occupancy::Unknown => -1,
        }));
    }
    let o = grid.origin();
    let info = MapMetaData {
        map_load_time: stamp,
        resolution: grid.resolution() as f32,
        width: w as u32,
        height: h as u32,
        origin: Pose::planar(wmr_nav::geom::Pose::new(o[0], o[1], 0.0)),
    };
    RosGrid { header: Header::new(stamp, frame), info, data }
}

/// The ROS map as the project's grid with the thresholds `occupied` and `free` (probabilities,
/// 0-1).
///
/// # Errors
/// A sentence saying why the map cannot be a grid: a data length other than width x height, a
/// resolution that is not positive, an origin rotated about z (or tilted).
pub fn from_ros(msg: &RosGrid, occupied: f64, free: f64) -> Result<OccupancyGrid, String> {
    let (w, h) = (msg.info.width as usize, msg.info.height as usize);
    if w.checked_mul(h) != Some(msg.data.len()) {
        return Err(format!("{} cells for a {w} x {h} map", msg.data.len()));
    }
    // The message's resolution is a float32: take the shortest decimal that is that float32
    // (0.05 for 0.05f32, not 0.0500000007), the value a map's YAML gave.
    let res: f64 = msg.info.resolution.to_string().parse().unwrap_or(f64::NAN);
    if !(res.is_finite() && res > 0.0) {
        return Err(format!("resolution {res}"));
    }
    let origin = msg.info.origin;
    let yaw = origin.orientation.yaw();
    let q = origin.orientation;
    if yaw.abs() > 1e-9 || q.x.abs() > 1e-9 || q.y.abs() > 1e-9 {
        return Err(format!("an origin rotated by {yaw} rad (only unrotated maps are read)"));
    }
    let classify = |v: i8| match v {
        0..=100 if f64::from(v) / 100.0 > occupied => Occupancy::Occupied,
        0..=100 if f64::from(v) / 100.0 < free => Occupancy::Free,
        _ => Occupancy::Unknown,
    };
    let mut cells = Vec::with_capacity(w * h);
    for row in 0..h {
        let ros_row = h - 1 - row;
        cells.extend(msg.data[ros_row * w..(ros_row + 1) * w].iter().map(|v| classify(*v)));
    }
    let o = [origin.position.x, origin.position.y];
    Ok(OccupancyGrid::from_cells(w, h, res, o, cells))
}

#[cfg(test)]
mod tests {
    use super::*;
    use wmr_nav::map::Cell;

    #[test]
    fn rows_flip_and_values_round_trip() {
        let mut g = OccupancyGrid::new(3, 2, 0.05, [1.0, -2.0], Occupancy::Free);
        g.set(Cell::new(0, 0), Occupancy::Occupied); // top-left
        g.set(Cell::new(2, 1), Occupancy::Unknown); // bottom-right
        let ros = to_ros(&g, Time::default(), "map");
        assert_eq!(ros.data, [0, 0, -1, 100, 0, 0]);
        assert_eq!((ros.info.width, ros.info.height), (3, 2));
        assert_eq!(ros.info.origin.position.x, 1.0);
        assert_eq!(from_ros(&ros, OCCUPIED_THRESH, FREE_THRESH).unwrap(), g);
    }

    #[test]
    fn thresholds_classify_intermediate_values() {
        let mut ros = to_ros(
            &OccupancyGrid::new(4, 1, 1.0, [0.0, 0.0], Occupancy::Free),
            Time::default(),
            "map",
        );
        ros.data = vec![20, 50, 70, 101];
        let g = from_ros(&ros, OCCUPIED_THRESH, FREE_THRESH).unwrap();
        use Occupancy::*;
        assert_eq!(g.cells(), [Free, Unknown, Occupied, Unknown]);
    }

    #[test]
    fn bad_maps_are_refused() {
        let good = to_ros(
            &OccupancyGrid::new(2, 2, 1.0, [0.0, 0.0], Occupancy::Free),
            Time::default(),
            "map",
        );
        let mut short = good.clone();
        short.data.pop();
        assert!(from_ros(&short, 0.65, 0.25).unwrap_err().contains("3 cells"));
        let mut rotated = good.clone();
        rotated.info.origin = Pose::planar(wmr_nav::geom::Pose::new(0.0, 0.0, 0.3));
        assert!(from_ros(&rotated, 0.65, 0.25).unwrap_err().contains("rotated"));
        let mut flat = good;
        flat.info.resolution = 0.0;
        assert!(from_ros(&flat, 0.65, 0.25).is_err());
    }
}
