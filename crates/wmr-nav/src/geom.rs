//! Angles, poses and planar geometry: the bottom layer every other module may use. It imports
//! nothing from the rest of the crate.
//!
//! - [`wrap_angle`]: an angle into (-pi, pi].
//! - [`Pose`]: a planar pose `{ x, y, theta }` (m, m, rad).
//! - [`distance`]: the Euclidean distance between two world points.
//! - [`distance_to_arc`]: the distance from a point to the arc a robot drives from its own frame's
//!   origin at constant curvature.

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

/// Distance (m) from the point `p` to the arc that starts at the origin heading along +x and
/// turns at constant curvature `kappa` (1/m, positive to the left) for the arc length `length`
/// (m, at least 0): the path of a robot's centre, in the robot's frame, if it kept its current
/// ratio of turn rate to speed. A curvature below 1e-9 / m counts as straight.
///
/// ```
/// use wmr_nav::geom::distance_to_arc;
/// // A quarter circle of radius 1 to the left ends at (1, 1); the centre is (0, 1).
/// assert!((distance_to_arc([0.0, 1.0], 1.0, std::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-12);
/// assert!((distance_to_arc([2.0, 1.0], 1.0, std::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-12);
/// ```
pub fn distance_to_arc(p: [f64; 2], kappa: f64, length: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, TAU};
    let length = length.max(0.0);
    if kappa.abs() < 1e-9 {
        return distance(p, [p[0].clamp(0.0, length), 0.0]);
    }
    let radius = 1.0 / kappa.abs();
    let sweep = kappa.abs() * length;
    // Mirror a right turn onto a left one: centre (0, radius), the arc counter-clockwise from
    // the angle -pi/2 (the origin) through `sweep`.
    let q = [p[0], p[1] * kappa.signum()];
    let (dx, dy) = (q[0], q[1] - radius);
    let along = (dy.atan2(dx) + FRAC_PI_2).rem_euclid(TAU);
    if sweep >= TAU || along <= sweep {
        return (dx.hypot(dy) - radius).abs();
    }
    let end = [radius * sweep.sin(), radius * (1.0 - sweep.cos())];
    distance(q, [0.0, 0.0]).min(distance(q, end))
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

    /// Brute force: the smallest distance to 20,001 points of the arc, x = sin(k s) / k,
    /// y = (1 - cos(k s)) / k (x = s, y = 0 when straight).
    fn sampled(p: [f64; 2], k: f64, l: f64) -> f64 {
        (0..=20_000)
            .map(|i| {
                let s = l * i as f64 / 20_000.0;
                let q = if k == 0.0 {
                    [s, 0.0]
                } else {
                    [(k * s).sin() / k, (1.0 - (k * s).cos()) / k]
                };
                distance(p, q)
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn distance_to_arc_matches_the_sampled_arc() {
        let points = [
            [0.3, 0.1],
            [-0.2, 0.0],
            [1.0, -1.0],
            [0.0, 2.5],
            [2.0, 0.4],
            [0.5, -0.05],
            [0.0, 0.0],
        ];
        for k in [0.0, 0.5, -0.5, 2.0, -3.0, 10.0] {
            for l in [0.0, 0.1, 0.8, 2.0, 7.0] {
                for p in points {
                    let exact = distance_to_arc(p, k, l);
                    // The samples are at most l / 20000 apart along the arc.
                    let tol = l / 20_000.0 + 1e-12;
                    let brute = sampled(p, k, l);
                    assert!(
                        exact <= brute + 1e-12 && brute - exact <= tol,
                        "{p:?} k {k} l {l}: {exact} vs {brute}"
                    );
                }
            }
        }
    }

    #[test]
    fn distance_to_arc_by_hand() {
        // Straight ahead 1 m: beside its middle, beyond its end, behind its start.
        assert!((distance_to_arc([0.5, 0.3], 0.0, 1.0) - 0.3).abs() < 1e-12);
        assert!((distance_to_arc([1.3, 0.4], 0.0, 1.0) - 0.5).abs() < 1e-12);
        assert!((distance_to_arc([-0.3, 0.4], 0.0, 1.0) - 0.5).abs() < 1e-12);
        // A half circle of radius 0.5 to the right ends at (0, -1); its centre is 0.5 away.
        assert!((distance_to_arc([0.0, -0.5], -2.0, PI / 2.0) - 0.5).abs() < 1e-12);
        assert!(distance_to_arc([0.0, -1.0], -2.0, PI / 2.0) < 1e-12);
        // The left half circle passes 1 m from that point, at its start.
        assert!((distance_to_arc([0.0, -1.0], 2.0, PI / 2.0) - 1.0).abs() < 1e-12);
    }
}
