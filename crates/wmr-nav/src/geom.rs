//! Angles, poses and planar geometry: the bottom layer every other module may use. It imports
//! nothing from the rest of the crate.
//!
//! - [`wrap_angle`]: an angle into (-pi, pi].
//! - [`Pose`]: a planar pose `{ x, y, theta }` (m, m, rad).
//! - [`distance`]: the Euclidean distance between two world points.

use serde::{Deserialize, Serialize};

/// Wraps an angle (rad) to (-pi, pi].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if a > -PI && a <= PI {
        return a;
    }
    let r = (a + PI).rem_euclid(TAU) - PI;
    if r <= -PI {
        r + TAU
    } else {
        r
    }
}

/// Euclidean distance between the world points `a` and `b` (m).
#[inline]
pub fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// A planar pose in the world frame: position (m) and heading (rad, counter-clockwise from +x).
///
/// The heading is whatever the producer says; [`Pose::wrapped`] brings it into (-pi, pi].
///
/// ```
/// use wmr_nav::geom::Pose;
/// let p = Pose::new(1.0, 2.0, 7.0).wrapped();
/// assert_eq!(p.position(), [1.0, 2.0]);
/// assert!((p.theta - (7.0 - std::f64::consts::TAU)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    /// Position x, m.
    pub x: f64,
    /// Position y, m.
    pub y: f64,
    /// Heading, rad.
    pub theta: f64,
}

impl Pose {
    /// A pose from its position (m) and heading (rad).
    #[inline]
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }

    /// A pose at the world point `p` (m) with heading `theta` (rad).
    #[inline]
    pub const fn at(p: [f64; 2], theta: f64) -> Self {
        Self { x: p[0], y: p[1], theta }
    }

    /// The position `[x, y]`, m.
    #[inline]
    pub const fn position(&self) -> [f64; 2] {
        [self.x, self.y]
    }

    /// The same pose with the heading wrapped to (-pi, pi].
    #[inline]
    pub fn wrapped(self) -> Self {
        Self { theta: wrap_angle(self.theta), ..self }
    }

    /// Every component finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.theta.is_finite()
    }

    /// `[x, y, theta]`, for code that handles the components alike (hashing, array columns).
    #[inline]
    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.theta]
    }
}

/// `[x, y, theta]` as a pose.
impl From<[f64; 3]> for Pose {
    fn from(p: [f64; 3]) -> Self {
        Self::new(p[0], p[1], p[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wraps_into_half_open_interval() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5 + 4.0 * PI) - 0.5).abs() < 1e-12);
        assert!((wrap_angle(-0.5 - 4.0 * PI) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn pose_conversions_and_distance() {
        let p = Pose::from([1.0, -2.0, 0.5]);
        assert_eq!(p, Pose::at([1.0, -2.0], 0.5));
        assert_eq!(p.to_array(), [1.0, -2.0, 0.5]);
        assert!(p.is_finite() && !Pose::new(f64::NAN, 0.0, 0.0).is_finite());
        assert_eq!(distance([0.0, 0.0], [3.0, 4.0]), 5.0);
        assert_eq!(distance([3.0, 4.0], [0.0, 0.0]), 5.0);
    }
}
