//! Frames of a recorded run (REP 105) and the planar pose algebra that links them.
//!
//! `map` is the world frame of the mission's map. `base_link` is the robot. `odom` is the
//! frame in which the robot's odometry is continuous: the position fixes of the mission
//! (odometry corrections) move `map -> odom`, never `odom -> base_link`. `laser` is the range
//! sensor, mounted at the robot's centre (an identity static transform).

use wmr_nav::geom::{wrap_angle, Pose};

/// The world frame.
pub const MAP: &str = "map";
/// The odometry frame.
pub const ODOM: &str = "odom";
/// The robot's frame.
pub const BASE_LINK: &str = "base_link";
/// The range sensor's frame.
pub const LASER: &str = "laser";

/// `a ∘ b`: the pose `b`, given in the frame `a`, expressed in `a`'s parent frame.
pub fn compose(a: Pose, b: Pose) -> Pose {
    let (s, c) = a.theta.sin_cos();
    Pose::new(a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta))
}

/// The inverse transform: `compose(inverse(a), a)` is the identity.
pub fn inverse(a: Pose) -> Pose {
    let (s, c) = a.theta.sin_cos();
    Pose::new(-c * a.x - s * a.y, s * a.x - c * a.y, wrap_angle(-a.theta))
}

/// The transform `map -> odom`, which starts as the identity and absorbs each odometry
/// correction so that the robot's pose in `odom` stays continuous.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OdomFrame {
    map_to_odom: Pose,
}

impl OdomFrame {
    /// `map -> odom`.
    pub fn map_to_odom(&self) -> Pose {
        self.map_to_odom
    }

    /// The robot's pose in `odom` for its estimated pose `est` in `map`.
    pub fn odom_pose(&self, est: Pose) -> Pose {
        compose(inverse(self.map_to_odom), est)
    }

    /// The estimate jumped from `before` to `after` (both in `map`) at a position fix: the pose
    /// in `odom` keeps its value and `map -> odom` takes the jump.
    pub fn correct(&mut self, before: Pose, after: Pose) {
        let in_odom = self.odom_pose(before);
        self.map_to_odom = compose(after, inverse(in_odom));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Pose, b: Pose) -> bool {
        (a.x - b.x).abs() < 1e-12
            && (a.y - b.y).abs() < 1e-12
            && wrap_angle(a.theta - b.theta).abs() < 1e-12
    }

    #[test]
    fn compose_with_inverse_is_identity() {
        let a = Pose::new(1.0, -2.0, 0.7);
        assert!(close(compose(inverse(a), a), Pose::default()));
        assert!(close(compose(a, inverse(a)), Pose::default()));
        let b = Pose::new(0.5, 0.0, 0.0);
        assert!(close(
            compose(Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), b),
            Pose::new(0.0, 0.5, std::f64::consts::FRAC_PI_2)
        ));
    }

    #[test]
    fn a_correction_moves_map_to_odom_and_keeps_odom_continuous() {
        let mut f = OdomFrame::default();
        let before = Pose::new(3.0, 1.0, 0.2);
        let after = Pose::new(3.1, 0.9, 0.25);
        let odom_before = f.odom_pose(before);
        f.correct(before, after);
        assert!(close(f.odom_pose(after), odom_before));
        assert!(close(compose(f.map_to_odom(), f.odom_pose(after)), after));
        f.correct(after, Pose::new(3.0, 1.0, 0.2));
        assert!(close(f.map_to_odom(), Pose::default()));
    }
}
