//! Tracking metrics of a run, against ground truth (and one against the odometry estimate).
//!
//! Integrals are sums over the controller samples times the sample period (rectangle rule).
//! Velocity errors compare the true velocities with the reference v_r, w_r.
//!
//! A reference can ask for more than the robot can do: (35)-(36) start at full speed from a
//! robot at rest, and w_r jumps where the circles meet; under the acceleration limits no
//! controller follows there, and on a fast reference (`figure8-fast-raw`) those transients
//! dominate the whole-run RMS.
//! [`Metrics::rms_position_error_feasible_m`] therefore also gives the RMS over the samples more
//! than [`SETTLE_S`] after any such infeasible step of the reference.

use crate::geom::distance;
use crate::sim::Log;
use serde::{Deserialize, Serialize};

/// The metrics of one run. Field names are those of `wmr-nav track --json`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Metrics {
    /// RMS of the position error |p_r - p|, m.
    pub rms_position_error_m: f64,
    /// Maximum position error, m.
    pub max_position_error_m: f64,
    /// Position error at the last sample, m.
    pub final_position_error_m: f64,
    /// RMS of the heading error wrap(theta_r - theta), rad.
    pub rms_heading_error_rad: f64,
    /// RMS of v - v_r, m/s.
    pub rms_linear_velocity_error_mps: f64,
    /// RMS of w - w_r, rad/s.
    pub rms_angular_velocity_error_radps: f64,
    /// Integral of the absolute position error, m*s.
    pub iae_position: f64,
    /// Integral of the squared position error, m^2*s.
    pub ise_position: f64,
    /// Integral of time times the absolute position error, m*s^2.
    pub itae_position: f64,
    /// RMS of the position error against the odometry estimate (what the controllers see), m.
    pub rms_estimate_error_m: f64,
    /// RMS of the odometry's own position error |p_est - p|, m.
    pub rms_odometry_error_m: f64,
    /// Control effort of the linear command, integral of v_d^2, m^2/s.
    pub control_effort_v: f64,
    /// Control effort of the angular command, integral of w_d^2, rad^2/s.
    pub control_effort_omega: f64,
    /// Chattering of v_d: its total variation, sum |v_d(k) - v_d(k-1)|, m/s.
    pub chattering_v: f64,
    /// Chattering of w_d: its total variation, rad/s.
    pub chattering_omega: f64,
    /// RMS of the position error over the samples more than [`SETTLE_S`] after the reference
    /// last stepped faster than the limits allow (including the start from rest), m.
    pub rms_position_error_feasible_m: f64,
    /// Samples whose command the limits changed.
    pub saturation_count: u64,
    /// Number of samples.
    pub samples: u64,
    /// Duration covered, s.
    pub duration_s: f64,
}

/// Time after an infeasible step of the reference excluded from
/// [`Metrics::rms_position_error_feasible_m`], s.
pub const SETTLE_S: f64 = 5.0;

fn rms(sum_sq: f64, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        (sum_sq / n as f64).sqrt()
    }
}

/// A tracking run's names and metrics, as `wmr-nav track --json` prints them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// The reference trajectory's name.
    pub trajectory: String,
    /// The dynamic controller's name.
    pub controller: String,
    /// The scenario's name.
    pub scenario: String,
    /// The seed of the run, where it matters to the reader.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// The metrics.
    #[serde(flatten)]
    pub metrics: Metrics,
}

impl RunSummary {
    /// The summary of `log` (its names) with its metrics `m`.
    pub fn new(log: &Log, metrics: Metrics, seed: Option<u64>) -> Self {
        Self {
            trajectory: log.trajectory.clone(),
            controller: log.controller.clone(),
            scenario: log.scenario.clone(),
            seed,
            metrics,
        }
    }
}

impl Metrics {
    /// The metrics of `log`.
    pub fn of(log: &Log) -> Self {
        let dt = log.dt_control;
        let n = log.records.len();
        let mut m = Metrics { samples: n as u64, ..Default::default() };
        let (mut sp, mut sh, mut sv, mut sw, mut se, mut so) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        let mut prev_vd: Option<[f64; 2]> = None;
        // The robot starts at rest: a reference that starts moving faster than the limits allow is
        // a step at t = 0.
        let (mut prev_ref, mut last_jump) = ([0.0f64; 2], f64::NEG_INFINITY);
        let (mut sf, mut nf) = (0.0, 0usize);
        let (dv_max, dw_max) = (log.limits.a_max * dt * 1.5, log.limits.alpha_max * dt * 1.5);
        for r in &log.records {
            if (r.ref_vel[0] - prev_ref[0]).abs() > dv_max
                || (r.ref_vel[1] - prev_ref[1]).abs() > dw_max
            {
                last_jump = r.t;
            }
            prev_ref = r.ref_vel;
            if r.t > last_jump + SETTLE_S {
                let ep = r.position_error();
                sf += ep * ep;
                nf += 1;
            }
            let ep = r.position_error();
            sp += ep * ep;
            m.max_position_error_m = m.max_position_error_m.max(ep);
            m.iae_position += ep * dt;
            m.ise_position += ep * ep * dt;
            m.itae_position += r.t * ep * dt;
            let eh = r.world_error()[2];
            sh += eh * eh;
            let (ev, ew) = (r.vel[0] - r.ref_vel[0], r.vel[1] - r.ref_vel[1]);
            sv += ev * ev;
            sw += ew * ew;
            let ee = r.estimate_position_error();
            se += ee * ee;
            let eo = distance(r.pose.position(), r.est_pose.position());
            so += eo * eo;
            m.control_effort_v += r.v_d[0] * r.v_d[0] * dt;
            m.control_effort_omega += r.v_d[1] * r.v_d[1] * dt;
            if let Some(p) = prev_vd {
                m.chattering_v += (r.v_d[0] - p[0]).abs();
                m.chattering_omega += (r.v_d[1] - p[1]).abs();
            }
            prev_vd = Some(r.v_d);
            m.saturation_count += u64::from(r.saturated);
        }
        m.rms_position_error_m = rms(sp, n);
        m.rms_heading_error_rad = rms(sh, n);
        m.rms_linear_velocity_error_mps = rms(sv, n);
        m.rms_angular_velocity_error_radps = rms(sw, n);
        m.rms_estimate_error_m = rms(se, n);
        m.rms_odometry_error_m = rms(so, n);
        m.rms_position_error_feasible_m = rms(sf, nf);
        m.final_position_error_m = log.records.last().map_or(0.0, |r| r.position_error());
        m.duration_s = log.records.last().map_or(0.0, |r| r.t);
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Pose;
    use crate::sim::SampleRecord;
    use approx::assert_relative_eq;

    #[test]
    fn metrics_of_a_hand_made_log() {
        // Errors 0.3 and 0.4 m (3-4-5 triangles), heading error 0.1 then -0.1.
        let mk = |t: f64, dx: f64, dy: f64, th: f64, vd: f64| SampleRecord {
            t,
            ref_pose: Pose::new(1.0, 1.0, 0.0),
            pose: Pose::new(1.0 - dx, 1.0 - dy, th),
            est_pose: Pose::new(1.0, 1.0, 0.0),
            ref_vel: [0.5, 0.0],
            vel: [0.4, 0.1],
            v_d: [vd, 0.0],
            saturated: vd > 1.0,
            ..Default::default()
        };
        let log = Log {
            dt_control: 0.5,
            records: vec![mk(0.0, 0.3, 0.0, -0.1, 0.2), mk(0.5, 0.0, 0.4, 0.1, 2.0)],
            ..Default::default()
        };
        let m = Metrics::of(&log);
        assert_relative_eq!(m.rms_position_error_m, (0.125f64).sqrt(), epsilon = 1e-12);
        assert_relative_eq!(m.max_position_error_m, 0.4);
        assert_relative_eq!(m.final_position_error_m, 0.4);
        assert_relative_eq!(m.rms_heading_error_rad, 0.1, epsilon = 1e-12);
        assert_relative_eq!(m.rms_linear_velocity_error_mps, 0.1, epsilon = 1e-12);
        assert_relative_eq!(m.rms_angular_velocity_error_radps, 0.1, epsilon = 1e-12);
        assert_relative_eq!(m.iae_position, 0.35, epsilon = 1e-12);
        assert_relative_eq!(m.ise_position, 0.125, epsilon = 1e-12);
        assert_relative_eq!(m.itae_position, 0.1, epsilon = 1e-12);
        assert_relative_eq!(m.rms_estimate_error_m, 0.0);
        assert_relative_eq!(m.chattering_v, 1.8, epsilon = 1e-12);
        assert_relative_eq!(m.control_effort_v, 0.5 * (0.04 + 4.0), epsilon = 1e-12);
        assert_eq!(m.saturation_count, 1);
    }

    /// The after-transient RMS leaves out the 5 s after a reference step the limits do not allow
    /// (a start at full speed counts), and nothing when the reference ramps up feasibly.
    #[test]
    fn after_transient_rms_skips_only_infeasible_steps() {
        let log_with = |speed: &dyn Fn(f64) -> f64| {
            let records = (0..200)
                .map(|i| {
                    let t = f64::from(i) * 0.1;
                    // Error 1 m for the first 5 s, 0.1 m after.
                    let e = if t <= 5.0 { 1.0 } else { 0.1 };
                    SampleRecord {
                        t,
                        ref_pose: Pose::new(e, 0.0, 0.0),
                        ref_vel: [speed(t), 0.0],
                        ..Default::default()
                    }
                })
                .collect();
            Log { dt_control: 0.1, records, ..Default::default() }
        };
        let step = Metrics::of(&log_with(&|_| 0.5));
        assert_relative_eq!(step.rms_position_error_feasible_m, 0.1, epsilon = 1e-12);
        // 0.02 m/s per sample: within 0.3 m/s^2 x 0.1 s.
        let ramp = Metrics::of(&log_with(&|t: f64| (0.2 * t).min(0.5)));
        assert_relative_eq!(ramp.rms_position_error_feasible_m, ramp.rms_position_error_m);
        assert!(ramp.rms_position_error_m > 0.5);
    }
}
