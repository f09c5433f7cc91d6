//! Paths of a run as `nav_msgs/Path`: planned cell centres and reference trajectories, each pose
//! heading along the path to the next point.

use crate::frames::MAP;
use crate::msg::{builtin::Time, std_msgs::Header, Path, Pose, PoseStamped};

/// The points as a path in `map` at `stamp`; each pose faces the next point (the last keeps the
/// heading of the segment before it).
pub fn path(points: &[[f64; 2]], stamp: Time) -> Path {
    let mut heading = 0.0;
    let poses = points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            if let Some(n) = points.get(i + 1) {
                heading = (n[1] - p[1]).atan2(n[0] - p[0]);
            }
            let pose = Pose::planar(wmr_nav::geom::Pose::new(p[0], p[1], heading));
            PoseStamped { header: Header::new(stamp, MAP), pose }
        })
        .collect();
    Path { header: Header::new(stamp, MAP), poses }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_face_the_next_point() {
        let p = path(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0]], Time::default());
        let yaws: Vec<f64> = p.poses.iter().map(|s| s.pose.orientation.yaw()).collect();
        let half_pi = std::f64::consts::FRAC_PI_2;
        assert!(
            (yaws[0] - half_pi).abs() < 1e-12 && yaws[1].abs() < 1e-12 && yaws[2].abs() < 1e-12
        );
        assert_eq!(p.header.frame_id, "map");
    }
}
