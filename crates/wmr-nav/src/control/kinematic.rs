//! The kinematic backstepping law: posture error (3), error dynamics (4), velocity command (5),
//! and the Lyapunov function M1 of (23).
//!
//! # References
//! Li et al. 2016, eqs. (3)-(5), (23)-(27); Kanayama et al. (1990).

use crate::geom::{wrap_angle, Pose};
use crate::param::{non_negative, positive, InvalidParam};
use crate::traj::RefState;
use serde::{Deserialize, Serialize};

/// Gains of the kinematic law (5), shared by every dynamic controller. The defaults (5, 24, 12)
/// are the best set of the gain sweep of `wmr-nav bench tracking`; `docs/tuning.md` in the
/// repository says how they were chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct KinematicGains {
    /// a1, gain on the longitudinal error e1, 1/s. Default 5.
    pub a1: f64,
    /// a2, gain on the lateral error e2 (multiplied by v_r), 1/m^2. Default 24.
    pub a2: f64,
    /// a3, gain on sin(e3) (multiplied by v_r), 1/m. Default 12.
    pub a3: f64,
    /// Floor on the speed that multiplies a2 and a3, m/s. Law (5) corrects e2 and e3 only through
    /// v_r, so a reference at rest (v_r = 0) would leave a heading or lateral error uncorrected;
    /// below this speed the law uses it instead of v_r (so a robot at rest turns toward the
    /// reference heading). Above it, (5) is unchanged. Default 0.01 (a quarter of the paper's
    /// 0.04 m/s).
    pub rest_speed: f64,
    /// Acceleration the longitudinal correction may ask for, m/s^2 (0: law (5) as printed).
    /// Law (5) asks for v_r + a1 e1 however large e1 is; a robot whose acceleration is limited then
    /// overshoots and, for a large enough error, falls into a growing oscillation along its path
    /// (a1 = 3 with the Pioneer's 0.3 m/s^2: once |de1/dt| exceeds a_max / a1 = 0.1 m/s). With a
    /// limit A the correction a1 e1 becomes the time-optimal one beyond e_l = A / a1^2:
    /// sign(e1) sqrt(2 A (|e1| - e_l / 2)), continuous with its slope at e_l, so (5) is unchanged
    /// for small errors and M1 of (23) still never increases (e1 times the correction is >= 0).
    /// Default 0.2 (two thirds of the Pioneer's 0.3 m/s^2; e_l = 8 mm with a1 = 5).
    pub accel_limit: f64,
}

impl Default for KinematicGains {
    fn default() -> Self {
        Self { a1: 5.0, a2: 24.0, a3: 12.0, rest_speed: 0.01, accel_limit: 0.2 }
    }
}

impl KinematicGains {
    /// Checks a1, a2, a3 are finite and positive, `rest_speed` and `accel_limit` finite and
    /// non-negative.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first offending gain.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("kinematic.a1", self.a1)?;
        positive("kinematic.a2", self.a2)?;
        positive("kinematic.a3", self.a3)?;
        non_negative("kinematic.rest_speed", self.rest_speed)?;
        non_negative("kinematic.accel_limit", self.accel_limit)
    }

    /// The longitudinal correction: a1 e1, or beyond e_l = A / a1^2 the time-optimal
    /// sign(e1) sqrt(2 A (|e1| - e_l / 2)) (see [`KinematicGains::accel_limit`]).
    #[inline]
    pub fn longitudinal(&self, e1: f64) -> f64 {
        let a = self.accel_limit;
        let lin = a / (self.a1 * self.a1);
        if a <= 0.0 || e1.abs() <= lin {
            self.a1 * e1
        } else {
            (2.0 * a * (e1.abs() - 0.5 * lin)).sqrt().copysign(e1)
        }
    }

    /// The velocity command V_c = [v_c, w_c] of (5) for posture error `e` and reference `r`.
    ///
    /// # References
    /// Eq. (5), with the rest rule of [`KinematicGains::rest_speed`].
    #[inline]
    pub fn command(&self, e: [f64; 3], r: &RefState) -> [f64; 2] {
        let vr_gain = r.v.max(self.rest_speed);
        [
            r.v * e[2].cos() + self.longitudinal(e[0]),
            r.omega + self.a2 * vr_gain * e[1] + self.a3 * vr_gain * e[2].sin(),
        ]
    }
}

/// The posture error (3) q_e = [e1, e2, e3]: the reference pose in the robot's frame, e3 wrapped.
///
/// # References
/// Eq. (3).
#[inline]
pub fn posture_error(pose: Pose, r: &RefState) -> [f64; 3] {
    let (sin, cos) = pose.theta.sin_cos();
    let (dx, dy) = (r.x - pose.x, r.y - pose.y);
    [cos * dx + sin * dy, -sin * dx + cos * dy, wrap_angle(r.theta - pose.theta)]
}

/// The error dynamics (4): d q_e / dt for posture error `e`, robot velocities `v` = [v, w] and
/// reference velocities `vr` = [v_r, w_r].
///
/// # References
/// Eq. (4).
#[inline]
pub fn error_rates(e: [f64; 3], v: [f64; 2], vr: [f64; 2]) -> [f64; 3] {
    [-v[0] + v[1] * e[1] + vr[0] * e[2].cos(), -v[1] * e[0] + vr[0] * e[2].sin(), vr[1] - v[1]]
}

/// The Lyapunov function (23): M1 = (e1^2 + e2^2)/2 + (1 - cos e3)/a2.
///
/// # References
/// Eq. (23).
#[inline]
pub fn lyapunov_m1(e: [f64; 3], a2: f64) -> f64 {
    0.5 * (e[0] * e[0] + e[1] * e[1]) + (1.0 - e[2].cos()) / a2
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn posture_error_is_the_reference_in_the_robot_frame() {
        let r = RefState { x: 1.0, y: 2.0, theta: 0.5, ..Default::default() };
        let e = posture_error(Pose::new(1.0, 1.0, std::f64::consts::FRAC_PI_2), &r);
        // The reference is 1 m along +y = straight ahead of a robot heading +y.
        assert_relative_eq!(e[0], 1.0, epsilon = 1e-12);
        assert_relative_eq!(e[1], 0.0, epsilon = 1e-12);
        assert_relative_eq!(e[2], 0.5 - std::f64::consts::FRAC_PI_2, epsilon = 1e-12);
    }

    /// (4) against a central finite difference of (3) along a robot moving by (1) and a
    /// reference moving consistently with its own velocities.
    #[test]
    fn error_dynamics_match_finite_differences() {
        for &(v, w, vr, wr) in &[(0.3, 0.2, 0.5, -0.4), (-0.2, 1.0, 0.1, 0.3), (0.0, 0.0, 0.7, 0.0)]
        {
            let robot = |t: f64| -> [f64; 3] {
                // Constant twist from (0.1, -0.2, 0.4).
                let th = 0.4 + w * t;
                if w == 0.0 {
                    [0.1 + v * t * 0.4f64.cos(), -0.2 + v * t * 0.4f64.sin(), th]
                } else {
                    [
                        0.1 + v / w * (th.sin() - 0.4f64.sin()),
                        -0.2 - v / w * (th.cos() - 0.4f64.cos()),
                        th,
                    ]
                }
            };
            let refr = |t: f64| -> RefState {
                let th = -0.3 + wr * t;
                let (x, y) = if wr == 0.0 {
                    (0.5 + vr * t * (-0.3f64).cos(), 0.6 + vr * t * (-0.3f64).sin())
                } else {
                    (
                        0.5 + vr / wr * (th.sin() - (-0.3f64).sin()),
                        0.6 - vr / wr * (th.cos() - (-0.3f64).cos()),
                    )
                };
                RefState { t, x, y, theta: th, v: vr, omega: wr, ..Default::default() }
            };
            let (t, h) = (1.3, 1e-5);
            let e = posture_error(robot(t).into(), &refr(t));
            let ep = posture_error(robot(t + h).into(), &refr(t + h));
            let em = posture_error(robot(t - h).into(), &refr(t - h));
            let rates = error_rates(e, [v, w], [vr, wr]);
            for i in 0..3 {
                assert_relative_eq!(rates[i], (ep[i] - em[i]) / (2.0 * h), epsilon = 1e-7);
            }
        }
    }

    /// With perfect velocity tracking (V = V_c), M1 of (23) never increases, by (27):
    /// dM1/dt = -a1 e1^2 - (a3 v_r / a2) sin^2 e3 <= 0 for v_r >= 0 (with the acceleration
    /// limit, -e1 times the shaped correction in place of -a1 e1^2), for the law as printed and
    /// for the default.
    #[test]
    fn m1_never_increases_under_the_kinematic_law() {
        for g in
            [KinematicGains::default(), KinematicGains { accel_limit: 0.0, ..Default::default() }]
        {
            m1_never_increases_with(g);
        }
    }

    fn m1_never_increases_with(g: KinematicGains) {
        let mut rng = crate::rng::Rng::new(0x1234_5678);
        let mut rnd = || rng.uniform();
        for _ in 0..2000 {
            let e = [rnd() - 0.5, rnd() - 0.5, (rnd() - 0.5) * 6.0];
            let r = RefState {
                v: rnd() * 0.8 + g.rest_speed,
                omega: rnd() * 2.0 - 1.0,
                ..Default::default()
            };
            let vc = g.command(e, &r);
            let de = error_rates(e, vc, [r.v, r.omega]);
            let dm1 = e[0] * de[0] + e[1] * de[1] + e[2].sin() / g.a2 * de[2];
            let bound = -e[0] * g.longitudinal(e[0]) - g.a3 * r.v / g.a2 * e[2].sin().powi(2);
            assert!(dm1 <= 1e-12, "dM1/dt = {dm1} > 0 at e = {e:?}");
            assert_relative_eq!(dm1, bound, epsilon = 1e-9);
        }
    }

    /// Integrating the closed loop (1)+(5) with V = V_c: M1 decreases along the solution.
    #[test]
    fn m1_decreases_along_a_simulated_solution() {
        let g = KinematicGains { a1: 1.0, a2: 8.0, a3: 3.0, rest_speed: 0.0, accel_limit: 0.0 };
        let r = |t: f64| RefState {
            t,
            x: 0.3 * t,
            y: 0.0,
            theta: 0.0,
            v: 0.3,
            omega: 0.0,
            ..Default::default()
        };
        let mut q = [-0.2, 0.3, 0.8];
        let h = 1e-4;
        let mut m_prev = lyapunov_m1(posture_error(q.into(), &r(0.0)), g.a2);
        for i in 0..100_000 {
            let t = i as f64 * h;
            let vc = g.command(posture_error(q.into(), &r(t)), &r(t));
            q = [q[0] + h * vc[0] * q[2].cos(), q[1] + h * vc[0] * q[2].sin(), q[2] + h * vc[1]];
            let m = lyapunov_m1(posture_error(q.into(), &r(t + h)), g.a2);
            assert!(m <= m_prev + 1e-9, "M1 rose from {m_prev} to {m} at t = {t}");
            m_prev = m;
        }
        assert!(m_prev < 1e-3);
    }

    /// The shaped longitudinal correction is a1 e1 up to e_l = A / a1^2, continuous with its
    /// slope there, odd, and beyond it the speed from which the robot stops within |e1| at A
    /// (v^2 = 2 A (|e1| - e_l / 2)).
    #[test]
    fn longitudinal_correction_is_shaped_beyond_the_linear_zone() {
        let g = KinematicGains { a1: 4.0, accel_limit: 0.2, ..Default::default() };
        let el = 0.2 / 16.0;
        assert_relative_eq!(g.longitudinal(0.5 * el), 2.0 * el, epsilon = 1e-15);
        let h = 1e-9;
        assert_relative_eq!(g.longitudinal(el - h), g.longitudinal(el + h), epsilon = 1e-7);
        let slope = (g.longitudinal(el + h) - g.longitudinal(el)) / h;
        assert_relative_eq!(slope, 4.0, epsilon = 1e-5);
        for e in [0.05, 0.3, 2.0] {
            assert_relative_eq!(g.longitudinal(e), (0.4 * (e - 0.5 * el)).sqrt(), epsilon = 1e-12);
            assert_relative_eq!(g.longitudinal(-e), -g.longitudinal(e));
            assert!(g.longitudinal(e) < 4.0 * e);
        }
        let off = KinematicGains { accel_limit: 0.0, ..g };
        assert_relative_eq!(off.longitudinal(2.0), 8.0);
        assert!(KinematicGains { accel_limit: -1.0, ..g }.validate().is_err());
    }

    #[test]
    fn rejects_non_positive_gains() {
        assert!(KinematicGains { a1: 0.0, ..Default::default() }.validate().is_err());
        assert!(KinematicGains { a3: -1.0, ..Default::default() }.validate().is_err());
        assert!(KinematicGains { a2: f64::NAN, ..Default::default() }.validate().is_err());
        assert!(KinematicGains::default().validate().is_ok());
    }
}
