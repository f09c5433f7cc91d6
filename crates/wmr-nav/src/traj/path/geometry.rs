//! Geometry of the smoothed path: pieces whose curvature varies linearly with arc length
//! (straight lines, arcs, clothoids), and the symmetric clothoid pair that rounds a corner.
//!
//! A corner of deflection `delta` is rounded by two clothoids of equal length `L`: curvature rises
//! linearly from 0 to `kappa_m = delta / L` and falls back to 0, so the heading turns by `delta / 2`
//! on each. Curvature is continuous (hence so is `w_r = kappa v_r`), and the pair is tangent to
//! both legs at distance `d` from the corner, `d` proportional to `L` with a factor depending only
//! on `delta` (Fresnel integrals, evaluated numerically here).

/// A piece of path starting at pose `(x, y, theta)`, of length `len`, with curvature
/// `k0 + dk * s` at arc length `s` from its start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Piece {
    pub x: f64,
    pub y: f64,
    pub theta: f64,
    pub len: f64,
    pub k0: f64,
    pub dk: f64,
}

/// Gauss-Legendre 3-point nodes and weights on [-1, 1].
const GL3: [(f64, f64); 3] =
    [(-0.774_596_669_241_483_4, 5.0 / 9.0), (0.0, 8.0 / 9.0), (0.774_596_669_241_483_4, 5.0 / 9.0)];

/// Moves a pose by arc length `ds` along a curve of curvature `k + dk * u` (`u` from 0 to `ds`):
/// exact heading, position by 3-point Gauss-Legendre quadrature (exact for lines and accurate to
/// O(ds^7) otherwise).
#[inline]
pub(crate) fn advance(pose: [f64; 3], k: f64, dk: f64, ds: f64) -> [f64; 3] {
    let heading = |u: f64| pose[2] + k * u + 0.5 * dk * u * u;
    if k == 0.0 && dk == 0.0 {
        let (s, c) = pose[2].sin_cos();
        return [pose[0] + ds * c, pose[1] + ds * s, pose[2]];
    }
    let (mut x, mut y) = (0.0, 0.0);
    for (xi, w) in GL3 {
        let (s, c) = heading(0.5 * ds * (1.0 + xi)).sin_cos();
        x += w * c;
        y += w * s;
    }
    [pose[0] + 0.5 * ds * x, pose[1] + 0.5 * ds * y, heading(ds)]
}

impl Piece {
    /// The straight line from `a` to `b`.
    pub(crate) fn line(a: [f64; 2], b: [f64; 2]) -> Self {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        Self { x: a[0], y: a[1], theta: dy.atan2(dx), len: dx.hypot(dy), k0: 0.0, dk: 0.0 }
    }

    /// Pose at arc length `s` from the start (unwrapped heading).
    pub(crate) fn pose_at(&self, s: f64) -> [f64; 3] {
        let n = ((s / 0.02).ceil() as usize).max(1);
        let h = s / n as f64;
        let mut p = [self.x, self.y, self.theta];
        for i in 0..n {
            p = advance(p, self.k0 + self.dk * (i as f64 * h), self.dk, h);
        }
        p
    }

    /// Pose at the end.
    pub(crate) fn end(&self) -> [f64; 3] {
        self.pose_at(self.len)
    }

    /// Curvature at arc length `s`, 1/m.
    pub(crate) fn curvature(&self, s: f64) -> f64 {
        self.k0 + self.dk * s
    }
}

/// Distance from the corner to the tangent points, per unit clothoid length, for a deflection of
/// `|delta|` (< pi).
pub(crate) fn tangent_per_length(delta_abs: f64) -> f64 {
    let unit = Piece { x: 0.0, y: 0.0, theta: 0.0, len: 1.0, k0: 0.0, dk: delta_abs };
    let n = 64;
    let mut p = [0.0, 0.0, 0.0];
    for i in 0..n {
        let h = 1.0 / n as f64;
        p = advance(p, unit.curvature(i as f64 * h), unit.dk, h);
    }
    p[0] + p[1] * (0.5 * delta_abs).tan()
}

/// The clothoid pair rounding corner `v`, entered with heading `heading_in` and left with
/// `heading_in + delta` (`0 < |delta| < pi`), tangent to the legs at distance `d` from `v`.
pub(crate) fn clothoid_corner(v: [f64; 2], heading_in: f64, delta: f64, d: f64) -> [Piece; 2] {
    let len = d / tangent_per_length(delta.abs());
    let km = delta / len;
    let (s, c) = heading_in.sin_cos();
    let first =
        Piece { x: v[0] - d * c, y: v[1] - d * s, theta: heading_in, len, k0: 0.0, dk: km / len };
    let mid = first.end();
    let second =
        Piece { x: mid[0], y: mid[1], theta: heading_in + 0.5 * delta, len, k0: km, dk: -km / len };
    [first, second]
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    #[test]
    fn advance_on_an_arc_matches_the_circle() {
        // Quarter circle of radius 2 from the origin heading +x: ends at (2, 2) heading pi/2.
        let arc = Piece { x: 0.0, y: 0.0, theta: 0.0, len: PI, k0: 0.5, dk: 0.0 };
        let e = arc.end();
        assert_relative_eq!(e[0], 2.0, epsilon = 1e-10);
        assert_relative_eq!(e[1], 2.0, epsilon = 1e-10);
        assert_relative_eq!(e[2], FRAC_PI_2, epsilon = 1e-12);
    }

    #[test]
    fn clothoid_pair_is_tangent_to_both_legs() {
        for (delta, heading) in [(FRAC_PI_2, 0.3), (-FRAC_PI_4, -2.0), (2.5, 1.0), (1e-4, 0.0)] {
            let v = [1.0, -2.0];
            let d = 0.7;
            let [a, b] = clothoid_corner(v, heading, delta, d);
            let e = b.end();
            let out = heading + delta;
            assert_relative_eq!(e[0], v[0] + d * out.cos(), epsilon = 1e-9);
            assert_relative_eq!(e[1], v[1] + d * out.sin(), epsilon = 1e-9);
            assert_relative_eq!(e[2], out, epsilon = 1e-12);
            assert_relative_eq!(a.curvature(a.len), b.k0, epsilon = 1e-12);
            assert_relative_eq!(b.curvature(b.len), 0.0, epsilon = 1e-12);
        }
    }
}
