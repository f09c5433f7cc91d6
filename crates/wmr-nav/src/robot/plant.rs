//! The plant: unicycle kinematics (1) driven by the velocity dynamics (6), integrated by a fixed
//! step fourth-order Runge-Kutta scheme.
//!
//! # References
//! Eqs. (1) and (6).

use super::DynParams;
use crate::geom::Pose;

/// The plant's state. `theta` is not wrapped (it is the integral of the angular velocity, which
/// the wheel-encoder model needs); use [`PlantState::pose`] for the wrapped pose.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PlantState {
    /// Position x, m.
    pub x: f64,
    /// Position y, m.
    pub y: f64,
    /// Heading, rad, unwrapped.
    pub theta: f64,
    /// Linear velocity v, m/s.
    pub v: f64,
    /// Angular velocity w, rad/s.
    pub omega: f64,
    /// Signed distance travelled by the axle midpoint, m (the integral of v).
    pub s: f64,
}

impl PlantState {
    /// A robot at rest at `pose`.
    pub fn at_rest(pose: Pose) -> Self {
        Self { x: pose.x, y: pose.y, theta: pose.theta, ..Default::default() }
    }

    /// The pose with theta wrapped to (-pi, pi].
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta).wrapped()
    }

    /// Every component finite.
    pub fn is_finite(&self) -> bool {
        [self.x, self.y, self.theta, self.v, self.omega, self.s].iter().all(|v| v.is_finite())
    }

    fn add_scaled(&self, d: &[f64; 6], h: f64) -> Self {
        Self {
            x: self.x + h * d[0],
            y: self.y + h * d[1],
            theta: self.theta + h * d[2],
            v: self.v + h * d[3],
            omega: self.omega + h * d[4],
            s: self.s + h * d[5],
        }
    }
}

/// The plant: parameters K of (6) and the state.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    /// The parameters of (6) (may change during a run: payload).
    pub params: DynParams,
    /// The state.
    pub state: PlantState,
}

impl Plant {
    /// A plant with parameters `params` in state `state`.
    pub fn new(params: DynParams, state: PlantState) -> Self {
        Self { params, state }
    }

    /// The state derivative for command `cmd` = [v_d, w_d] and additive disturbance
    /// `dist` = [dv, dw] (m/s^2, rad/s^2) on (6).
    #[inline]
    pub fn derivative(&self, st: &PlantState, cmd: [f64; 2], dist: [f64; 2]) -> [f64; 6] {
        let (sin, cos) = st.theta.sin_cos();
        let a = self.params.accel(st.v, st.omega, cmd[0], cmd[1]);
        [st.v * cos, st.v * sin, st.omega, a[0] + dist[0], a[1] + dist[1], st.v]
    }

    /// Advances the state by one RK4 step of length `h` (s) with the command and disturbance held.
    pub fn rk4_step(&mut self, cmd: [f64; 2], dist: [f64; 2], h: f64) {
        let s0 = self.state;
        let k1 = self.derivative(&s0, cmd, dist);
        let k2 = self.derivative(&s0.add_scaled(&k1, 0.5 * h), cmd, dist);
        let k3 = self.derivative(&s0.add_scaled(&k2, 0.5 * h), cmd, dist);
        let k4 = self.derivative(&s0.add_scaled(&k3, h), cmd, dist);
        let mut d = [0.0; 6];
        for i in 0..6 {
            d[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
        }
        self.state = s0.add_scaled(&d, h);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// With k3 = k5 = 0, (6) is two decoupled first-order lags:
    /// v(t) = (v_d / k4)(1 - exp(-k4 t / k1)), w(t) = (w_d / k6)(1 - exp(-k6 t / k2)); and the
    /// distance is s(t) = (v_d/k4)(t - (k1/k4)(1 - exp(-k4 t/k1))).
    #[test]
    fn step_response_matches_the_analytic_solution() {
        let p = DynParams { k: [0.3, 0.25, 0.0, 0.9, 0.0, 1.1] };
        let mut plant = Plant::new(p, PlantState::default());
        let (vd, wd, h) = (0.5, 0.8, 1e-3);
        for step in 1..=3000 {
            plant.rk4_step([vd, wd], [0.0, 0.0], h);
            let t = step as f64 * h;
            let v = vd / 0.9 * (1.0 - (-0.9 * t / 0.3).exp());
            let w = wd / 1.1 * (1.0 - (-1.1 * t / 0.25).exp());
            assert_relative_eq!(plant.state.v, v, epsilon = 1e-10);
            assert_relative_eq!(plant.state.omega, w, epsilon = 1e-10);
            let s = vd / 0.9 * (t - 0.3 / 0.9 * (1.0 - (-0.9 * t / 0.3).exp()));
            assert_relative_eq!(plant.state.s, s, epsilon = 1e-10);
            let th = wd / 1.1 * (t - 0.25 / 1.1 * (1.0 - (-1.1 * t / 0.25).exp()));
            assert_relative_eq!(plant.state.theta, th, epsilon = 1e-10);
        }
    }

    #[test]
    fn a_constant_twist_draws_a_circle() {
        // Start at the steady state of (v, w) = (0.2, 0.4): radius 0.5 m about (0, 0.5).
        let p = DynParams::PIONEER_2008;
        let cmd = p.steady_command(0.2, 0.4);
        let mut plant = Plant::new(p, PlantState { v: 0.2, omega: 0.4, ..Default::default() });
        for _ in 0..10_000 {
            plant.rk4_step(cmd, [0.0, 0.0], 1e-3);
        }
        let st = plant.state;
        assert_relative_eq!(st.x.hypot(st.y - 0.5), 0.5, epsilon = 1e-9);
        assert_relative_eq!(st.theta, 4.0, epsilon = 1e-9);
    }
}
