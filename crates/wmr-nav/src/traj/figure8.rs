//! The eight-shaped reference of the paper's Example 1, eqs. (35)-(36), and a fast variant the
//! Pioneer can actually follow.
//!
//! x_r = R sin(w0 t); y_r = R (1 - cos(w0 t)) on the lower circle, R (3 + cos(w0 t)) on the upper
//! one, with w0 = 2 pi / P (P: the time one circle takes). The paper has R = 0.775 m and P = 120 s
//! (w0 = pi/60): two circles centred at (0, R) and (0, 3R) touching at (0, 2R); the lower circle
//! is run counterclockwise (w_r = +w0) on [0, P/2) and [3P/2, 2P), the upper one clockwise
//! (w_r = -w0) on [P/2, 3P/2). It starts at the origin heading +x; v_r = R w0 throughout, and w_r
//! jumps at t = P/2 and 3P/2 (the acceleration there is an impulse, reported as zero).
//!
//! # Feasibility
//!
//! At the paper's speed (4 cm/s) both of the eight's steps are within a Pioneer 3-DX's limits: it
//! reaches v_r from rest in 0.14 s and the w_r jump of 0.10 rad/s takes 0.06 s at 100 deg/s^2.
//! At 20 s per circle (v_r = 0.24 m/s, a jump of 0.63 rad/s in w_r) neither is: every controller
//! then saturates in the same way at the start and at each junction, and those transients, which
//! measure the robot's limits rather than its controller, dominate a whole-run RMS. The fast eight
//! ([`Figure8::fast`]) is therefore made feasible without changing its timing elsewhere:
//!
//! - **Start from rest** (`start_ramp` = T): the speed is g(t) times the full speed, with the
//!   smoothstep g = 3u^2 - 2u^3, u = t / T, for t < T and 1 after; the time along the eight is
//!   s(t) = T (u^3 - u^4 / 2) during the ramp and t - T/2 after it (the run lasts T/2 longer).
//! - **Curvature-continuous junctions** (`junction_blend` = a): within |u| < a of a junction, in
//!   the frame of its tangent (u along it, n to the left), the two arcs n = -+(R - sqrt(R^2 -
//!   u^2)) are replaced by the odd quintic n = c1 u + c3 u^3 + c5 u^5 that matches position,
//!   slope and second derivative at u = +-a, so curvature (and w_r) is continuous. The quintic is
//!   run at the constant speed that keeps the time of the arcs it replaces, so the reference is
//!   at exactly the pose of (35)-(36) outside the windows. With a = 0.15 m the path differs from
//!   the circles by at most 0.62 mm, and |dw_r/dt| peaks at 1.16 rad/s^2 (66 % of the Pioneer's
//!   1.745) over a 1.24 s window.
//!
//! [`Figure8::fast_raw`] is the fast eight without either (the exact shape at full speed from
//! t = 0), kept to show what the infeasible steps cost.
//!
//! # References
//! Eqs. (35)-(36), Example 1.

use super::{RefState, Trajectory};
use crate::geom::wrap_angle;
use std::f64::consts::{PI, TAU};

/// The eight: `eights` whole eights of two circles of radius `radius`, each circle taking
/// `circle_period` seconds; optionally from rest and with curvature-continuous junctions (see the
/// module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Figure8 {
    /// Circle radius R, m.
    pub radius: f64,
    /// Time for one circle P, s.
    pub circle_period: f64,
    /// Number of whole eights.
    pub eights: u32,
    /// Duration T of the speed-up from rest at the start, s (0: full speed at t = 0).
    pub start_ramp: f64,
    /// Half-width a of the curvature blend at each junction, m (0: the circles meet with a jump
    /// of curvature). Must be well below the radius.
    pub junction_blend: f64,
}

/// The speed-up of the fast eight from rest, s: peak acceleration 1.5 x 0.243 / 2 = 0.18 m/s^2
/// (61 % of the Pioneer 3-DX's 0.3 m/s^2) and 0.24 rad/s^2, leaving room for the feedback.
pub const FAST_START_RAMP_S: f64 = 2.0;

/// The half-width of the fast eight's junction blends, m: 0.62 mm from the circles at most, peak
/// |dw_r/dt| 1.16 rad/s^2 (66 % of the Pioneer 3-DX's 1.745).
pub const FAST_JUNCTION_BLEND_M: f64 = 0.15;

/// 8-point Gauss-Legendre nodes and weights on [-1, 1].
const GL_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GL_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// The odd quintic n(u) = c1 u + c3 u^3 + c5 u^5 joining the two arcs at a junction.
#[derive(Debug, Clone, Copy)]
struct Blend {
    c: [f64; 3],
    /// Half-width a, m.
    a: f64,
    /// Arc length of the quintic from u = 0 to u = a, m.
    half_length: f64,
    /// Half the time the replaced arcs take, s (in time along the eight).
    half_time: f64,
}

impl Blend {
    fn new(r: f64, a: f64, w0: f64) -> Self {
        // Match g(u) = R - sqrt(R^2 - u^2) (the arc after the junction, up to sign) at u = a.
        let q = (r * r - a * a).sqrt();
        let (g0, g1, g2) = (r - q, a / q, r * r / (q * q * q));
        // [a a^3 a^5; 1 3a^2 5a^4; 0 6a 20a^3] c = [g0 g1 g2], solved by hand: with
        // c = [x, y / a^2, z / a^4] the system is [1 1 1; 1 3 5; 0 6 20] [x y z] = [g0/a g1 a g2].
        let (b0, b1, b2) = (g0 / a, g1, g2 * a);
        // Eliminate: (3 - 1) y + (5 - 1) z = b1 - b0; 6 y + 20 z = b2.
        let (p, s) = (b1 - b0, b2);
        let z = (s - 3.0 * p) / 8.0;
        let y = (p - 4.0 * z) / 2.0;
        let x = b0 - y - z;
        let c = [x, y / (a * a), z / (a * a * a * a)];
        let mut b = Self { c, a, half_length: 0.0, half_time: Self::half_time(r, a, w0) };
        b.half_length = b.arc(a);
        b
    }

    /// Half the time the arcs replaced by a blend of half-width `a` take, s.
    fn half_time(r: f64, a: f64, w0: f64) -> f64 {
        (a / r).asin() / w0
    }

    /// n, n', n'', n''' at u.
    fn n(&self, u: f64) -> [f64; 4] {
        let [c1, c3, c5] = self.c;
        let u2 = u * u;
        [
            u * (c1 + u2 * (c3 + u2 * c5)),
            c1 + u2 * (3.0 * c3 + 5.0 * c5 * u2),
            u * (6.0 * c3 + 20.0 * c5 * u2),
            6.0 * c3 + 60.0 * c5 * u2,
        ]
    }

    /// Arc length from 0 to u (odd in u).
    fn arc(&self, u: f64) -> f64 {
        let h = 0.5 * u;
        let f = |x: f64| self.n(x)[1].hypot(1.0);
        GL_X.iter().zip(GL_W).map(|(&x, w)| w * (f(h + h * x) + f(h - h * x))).sum::<f64>() * h
    }

    /// u at arc length `s` from the junction (|s| <= half_length), by Newton's method.
    fn u_at(&self, s: f64) -> f64 {
        let mut u = s;
        for _ in 0..8 {
            let step = (self.arc(u) - s) / self.n(u)[1].hypot(1.0);
            u = (u - step).clamp(-self.a, self.a);
            if step.abs() < 1e-14 {
                break;
            }
        }
        u
    }
}

/// A point of the eight in its own time s: pose, and velocities and accelerations as rates in s.
struct EightPoint {
    x: f64,
    y: f64,
    theta: f64,
    v: f64,
    omega: f64,
    dv: f64,
    domega: f64,
}

impl Figure8 {
    /// The paper's eight: R = 0.775 m, 120 s per circle, one eight (240 s), exactly (35)-(36).
    pub fn paper() -> Self {
        Self {
            radius: 0.775,
            circle_period: 120.0,
            eights: 1,
            start_ramp: 0.0,
            junction_blend: 0.0,
        }
    }

    /// The fast eight: the same shape, 20 s per circle, two eights, starting from rest with a
    /// [`FAST_START_RAMP_S`] speed-up (81 s in all) and with [`FAST_JUNCTION_BLEND_M`] curvature
    /// blends at the junctions (see the module documentation).
    pub fn fast() -> Self {
        Self {
            radius: 0.775,
            circle_period: 20.0,
            eights: 2,
            start_ramp: FAST_START_RAMP_S,
            junction_blend: FAST_JUNCTION_BLEND_M,
        }
    }

    /// The fast eight exactly as (35)-(36) with 20 s per circle (80 s): full speed at t = 0 and a
    /// w_r jump of 0.63 rad/s at each junction, which no controller can follow under the
    /// Pioneer's acceleration limits.
    pub fn fast_raw() -> Self {
        Self { start_ramp: 0.0, junction_blend: 0.0, ..Self::fast() }
    }

    /// The eights by their command-line names: `figure8` ([`Figure8::paper`]), `figure8-fast`
    /// ([`Figure8::fast`]) and `figure8-fast-raw` ([`Figure8::fast_raw`]).
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "figure8" => Some(Self::paper()),
            "figure8-fast" => Some(Self::fast()),
            "figure8-fast-raw" => Some(Self::fast_raw()),
            _ => None,
        }
    }

    /// The time along the eight s(t), the speed factor g(t) = ds/dt and dg/dt.
    fn warp(&self, t: f64) -> (f64, f64, f64) {
        let big_t = self.start_ramp;
        if big_t <= 0.0 || t >= big_t {
            (t - 0.5 * big_t.max(0.0), 1.0, 0.0)
        } else {
            let u = t / big_t;
            let s = big_t * (u * u * u - 0.5 * u * u * u * u);
            (s, u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / big_t)
        }
    }

    /// The eight at its own time s (full speed).
    fn point(&self, s: f64) -> EightPoint {
        let p = self.circle_period;
        let w0 = TAU / p;
        let r = self.radius;
        if self.junction_blend > 0.0 {
            // Junctions at s = P/2 + kP, k = 0 .. 2 eights - 1.
            let k = ((s - 0.5 * p) / p).round();
            let last = 2.0 * f64::from(self.eights) - 1.0;
            let ds = s - (0.5 * p + k * p);
            // The window's half-width in time first: the blend (a quadrature) only inside it.
            if (0.0..=last).contains(&k) && ds.abs() < Blend::half_time(r, self.junction_blend, w0)
            {
                let blend = Blend::new(r, self.junction_blend, w0);
                return self.blended(&blend, ds, k as i64 % 2 == 0);
            }
        }
        let tau = s.rem_euclid(2.0 * p);
        let lower = tau < 0.5 * p || tau >= 1.5 * p;
        let ph = w0 * s;
        let (x, y, theta, omega) = if lower {
            (r * ph.sin(), r * (1.0 - ph.cos()), wrap_angle(ph), w0)
        } else {
            (r * ph.sin(), r * (3.0 + ph.cos()), wrap_angle(-ph), -w0)
        };
        EightPoint { x, y, theta, v: r * w0, omega, dv: 0.0, domega: 0.0 }
    }

    /// The quintic at time `ds` from a junction; `from_lower`: the lower (counterclockwise)
    /// circle comes before it.
    fn blended(&self, b: &Blend, ds: f64, from_lower: bool) -> EightPoint {
        // Every junction is at (0, 2R) heading -x: tangent T = (-1, 0), left normal N = (0, -1).
        // Before it the path turns left on the lower circle (n > 0 for u < 0) or right on the
        // upper one; n(u) = -sigma h(u) with sigma = +1 or -1.
        let sigma = if from_lower { 1.0 } else { -1.0 };
        let speed = b.half_length / b.half_time;
        let u = b.u_at(speed * ds);
        let [h, h1, h2, h3] = b.n(u);
        let (n, n1, n2, n3) = (-sigma * h, -sigma * h1, -sigma * h2, -sigma * h3);
        let m = n1.hypot(1.0);
        let kappa = n2 / (m * m * m);
        let dkappa_du = n3 / (m * m * m) - 3.0 * n2 * n2 * n1 / (m * m * m * m * m);
        EightPoint {
            x: -u,
            y: 2.0 * self.radius - n,
            theta: wrap_angle(PI + n1.atan()),
            v: speed,
            omega: speed * kappa,
            dv: 0.0,
            domega: speed * speed * dkappa_du / m,
        }
    }
}

impl Trajectory for Figure8 {
    fn sample(&self, t: f64) -> RefState {
        let t = t.clamp(0.0, self.duration());
        let (s, g, dg) = self.warp(t);
        let e = self.point(s);
        RefState {
            t,
            x: e.x,
            y: e.y,
            theta: e.theta,
            v: g * e.v,
            omega: g * e.omega,
            dv: dg * e.v + g * g * e.dv,
            domega: dg * e.omega + g * g * e.domega,
        }
    }

    fn duration(&self) -> f64 {
        2.0 * self.circle_period * f64::from(self.eights) + 0.5 * self.start_ramp.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::Limits;
    use approx::assert_relative_eq;

    #[test]
    fn paper_eight_matches_35_36() {
        let f = Figure8::paper();
        assert_relative_eq!(f.duration(), 240.0);
        for i in 0..2400 {
            let t = i as f64 * 0.1;
            let s = f.sample(t);
            let x = 0.775 * (PI * t / 60.0).sin();
            let y = if !(60.0..180.0).contains(&t) {
                0.775 * (1.0 - (PI * t / 60.0).cos())
            } else {
                0.775 * (3.0 + (PI * t / 60.0).cos())
            };
            assert_relative_eq!(s.x, x, epsilon = 1e-12);
            assert_relative_eq!(s.y, y, epsilon = 1e-12);
            assert_relative_eq!(s.v, 0.775 * PI / 60.0, epsilon = 1e-15);
            assert_relative_eq!(s.omega.abs(), PI / 60.0, epsilon = 1e-15);
        }
        let s0 = f.sample(0.0);
        assert_eq!((s0.x, s0.y, s0.theta), (0.0, 0.0, 0.0));
    }

    /// Heading and velocities are consistent with the position, and the rates with the
    /// velocities: finite differences of x, y give v (cos theta, sin theta), of theta give w, of
    /// v and w give dv and dw (away from the raw eight's w_r jumps).
    #[test]
    fn heading_velocities_and_rates_are_consistent() {
        for f in [Figure8::paper(), Figure8::fast(), Figure8::fast_raw()] {
            let h = 1e-5;
            let n = 4999;
            for i in 1..n {
                let t = f.duration() * i as f64 / n as f64;
                let (a, b, s) = (f.sample(t - h), f.sample(t + h), f.sample(t));
                if (a.omega - b.omega).abs() > 1e-3 {
                    continue;
                }
                let d = |x: f64, y: f64| (y - x) / (2.0 * h);
                assert_relative_eq!(d(a.x, b.x), s.v * s.theta.cos(), epsilon = 1e-6);
                assert_relative_eq!(d(a.y, b.y), s.v * s.theta.sin(), epsilon = 1e-6);
                assert_relative_eq!(
                    wrap_angle(b.theta - a.theta) / (2.0 * h),
                    s.omega,
                    epsilon = 1e-6
                );
                assert_relative_eq!(d(a.v, b.v), s.dv, epsilon = 1e-5);
                assert_relative_eq!(d(a.omega, b.omega), s.domega, epsilon = 1e-4);
            }
            // Continuous at the circle changes and closed at the end.
            let end = f.sample(f.duration());
            assert!(end.x.abs() < 1e-9 && end.y.abs() < 1e-9, "{f:?} ends at {end:?}");
        }
        assert_relative_eq!(Figure8::fast_raw().duration(), 80.0);
        assert_relative_eq!(Figure8::fast().duration(), 81.0);
    }

    /// The fast eight is the raw one delayed by T/2, exactly, outside the speed-up and the
    /// junction windows, and within 0.62 mm of its circles inside the windows.
    #[test]
    fn fast_eight_keeps_the_shape() {
        let (f, raw) = (Figure8::fast(), Figure8::fast_raw());
        let delay = 0.5 * f.start_ramp;
        let r = f.radius;
        let half_window = (f.junction_blend / r).asin() / (TAU / f.circle_period);
        let (mut inside, mut worst) = (0, 0.0f64);
        for i in 0..=81_000 {
            let t = i as f64 * 1e-3;
            if t < f.start_ramp {
                continue;
            }
            let (a, b) = (f.sample(t), raw.sample(t - delay));
            let s = t - delay;
            let near = (0..4).any(|k| (s - (10.0 + 20.0 * f64::from(k))).abs() < half_window);
            if near {
                inside += 1;
                // Distance to the nearer circle.
                let d_low = (a.x.hypot(a.y - r) - r).abs();
                let d_up = (a.x.hypot(a.y - 3.0 * r) - r).abs();
                worst = worst.max(d_low.min(d_up));
            } else {
                assert_relative_eq!(a.x, b.x, epsilon = 1e-9);
                assert_relative_eq!(a.y, b.y, epsilon = 1e-9);
                assert!(wrap_angle(a.theta - b.theta).abs() < 1e-9);
                assert_relative_eq!(a.omega, b.omega, epsilon = 1e-9);
                assert_relative_eq!(a.v, b.v, epsilon = 1e-9);
            }
        }
        assert!(inside > 4000, "{inside} samples in the windows");
        assert!(worst > 1e-4 && worst < 0.62e-3, "deviation from the circles {worst} m");
    }

    /// The fast eight starts at rest at the origin and asks for less than the Pioneer's limits
    /// everywhere; the raw one steps.
    #[test]
    fn fast_eight_is_feasible() {
        let lim = Limits::default();
        let f = Figure8::fast();
        let s0 = f.sample(0.0);
        assert_eq!((s0.x, s0.y, s0.theta, s0.v, s0.omega), (0.0, 0.0, 0.0, 0.0, 0.0));
        let dt = 1e-3;
        let (mut max_a, mut max_alpha, mut max_jump) = (0.0f64, 0.0f64, 0.0f64);
        let mut prev = s0;
        for i in 1..=81_000 {
            let s = f.sample(i as f64 * dt);
            max_a = max_a.max(s.dv.abs());
            max_alpha = max_alpha.max(s.domega.abs());
            max_jump = max_jump.max((s.omega - prev.omega).abs() / dt);
            max_jump = max_jump.max((s.v - prev.v).abs() / dt);
            prev = s;
        }
        assert!(max_a <= 0.7 * lim.a_max, "dv/dt {max_a}");
        assert!(max_alpha <= 0.7 * lim.alpha_max, "dw/dt {max_alpha}");
        assert!(max_jump <= 0.7 * lim.alpha_max, "finite-difference rate {max_jump}");
        let raw = Figure8::fast_raw();
        let jump = (raw.sample(10.0).omega - raw.sample(10.0 - dt).omega).abs();
        assert_relative_eq!(jump, 2.0 * TAU / 20.0, epsilon = 1e-12);
    }
}
