//! The `inverse-dynamics` controller: exact inversion of (6) with the nominal (possibly wrong)
//! parameters, plus the same Lambda feedback as the TSK controller; not adaptive.
//!
//! V_d = k-inverse of (6) at dV/dt = dV_c/dt + Lambda e_v, e_v = V - V_c:
//! v_d = k1 u1 - k3 w^2 + k4 v, w_d = k2 u2 + k5 v w + k6 w, u = dV_c/dt + Lambda e_v.
//! With exact parameters the velocity error obeys de_v/dt = Lambda e_v. This is the classic
//! dynamic compensation of Martins et al. (2008) and the baseline for the adaptive controller.
//!
//! # References
//! Eq. (6); the same Lambda as (19).

use super::dynamic::{Command, CommandLimiter, ControlInput, DynamicController};
use super::lyapunov::{diag, is_hurwitz, mul_vec, Mat2, HURWITZ};
use super::ControlError;
use crate::param::{require, InvalidParam};
use crate::robot::{DynParams, Limits};
use serde::{Deserialize, Serialize};

/// Parameters of the `inverse-dynamics` controller (the `[inverse_dynamics]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct InverseDynamicsParams {
    /// Lambda, Hurwitz, 1/s, row-major. Default [[-5, 0], [0, -5]] (the TSK default).
    pub lambda: Mat2,
}

impl Default for InverseDynamicsParams {
    fn default() -> Self {
        Self { lambda: diag(-5.0, -5.0) }
    }
}

impl InverseDynamicsParams {
    /// Checks Lambda is Hurwitz.
    ///
    /// # Errors
    /// [`InvalidParam`] for `inverse_dynamics.lambda`.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        let l = &self.lambda;
        require(is_hurwitz(l), "inverse_dynamics.lambda", format_args!("{l:?}"), HURWITZ)
    }
}

/// The `inverse-dynamics` controller.
#[derive(Debug, Clone)]
pub struct InverseDynamics {
    params: InverseDynamicsParams,
    model: DynParams,
    limiter: CommandLimiter,
    bound: [f64; 2],
}

impl InverseDynamics {
    /// A controller assuming the parameters `model`.
    ///
    /// # Errors
    /// Lambda not Hurwitz, or invalid `model`.
    pub fn new(
        params: InverseDynamicsParams,
        model: DynParams,
        limits: Limits,
    ) -> Result<Self, ControlError> {
        params.validate()?;
        model.validate().map_err(ControlError::InvalidModel)?;
        let bound = [4.0 * limits.v_max, 4.0 * limits.omega_max];
        Ok(Self { params, model, limiter: CommandLimiter::new(limits), bound })
    }
}

impl DynamicController for InverseDynamics {
    fn command(&mut self, input: &ControlInput) -> Command {
        let v = sanitize(input.v_meas, self.bound);
        let e = [v[0] - input.v_c[0], v[1] - input.v_c[1]];
        let fb = mul_vec(&self.params.lambda, e);
        let u = [input.v_c_dot[0] + fb[0], input.v_c_dot[1] + fb[1]];
        let [k1, k2, k3, k4, k5, k6] = self.model.k;
        let raw =
            [k1 * u[0] - k3 * v[1] * v[1] + k4 * v[0], k2 * u[1] + k5 * v[0] * v[1] + k6 * v[1]];
        self.limiter.apply(raw, input.dt)
    }
    fn reset(&mut self) {
        self.limiter.reset();
    }
    fn name(&self) -> &'static str {
        "inverse-dynamics"
    }
}

/// Replaces non-finite components by zero and clamps to +-bound.
pub(crate) fn sanitize(v: [f64; 2], bound: [f64; 2]) -> [f64; 2] {
    let f = |x: f64, b: f64| if x.is_finite() { x.clamp(-b, b) } else { 0.0 };
    [f(v[0], bound[0]), f(v[1], bound[1])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{Plant, PlantState};

    /// With exact parameters and continuous-time control, the velocity error decays as
    /// exp(Lambda t): check one sample of a fast loop against that.
    #[test]
    fn exact_model_gives_the_lambda_error_dynamics() {
        let k = DynParams::PIONEER_2018;
        let limits = Limits { a_max: 1e9, alpha_max: 1e9, v_max: 1e9, omega_max: 1e9 };
        let mut c = InverseDynamics::new(InverseDynamicsParams::default(), k, limits).unwrap();
        let mut plant = Plant::new(k, PlantState { v: 0.3, omega: 0.2, ..Default::default() });
        let vc = [0.5, -0.3];
        let h = 1e-4;
        for _ in 0..10_000 {
            let st = plant.state;
            let cmd = c.command(&ControlInput {
                v_c: vc,
                v_c_dot: [0.0; 2],
                v_meas: [st.v, st.omega],
                dt: h,
            });
            plant.rk4_step(cmd.v_d, [0.0; 2], h);
        }
        // After 1 s: e = e0 exp(-5) (to the O(h) error of the zero-order hold).
        let (e0, e1) = ((0.3f64 - 0.5, 0.2f64 + 0.3), (-5.0f64).exp());
        assert!((plant.state.v - 0.5 - e0.0 * e1).abs() < 1e-4);
        assert!((plant.state.omega + 0.3 - e0.1 * e1).abs() < 1e-4);
    }

    #[test]
    fn rejects_non_hurwitz_lambda() {
        let p = InverseDynamicsParams { lambda: diag(-1.0, 2.0) };
        assert!(InverseDynamics::new(p, DynParams::PIONEER_2008, Limits::default()).is_err());
    }
}
