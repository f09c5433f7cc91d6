//! M2 of (24), logged along every TSK run, against the plant's true parameters: where Theorem 1's
//! assumptions hold (the plant in the model class, (6) with other parameters than the
//! controller's model; a smooth reference; no saturation; a disturbance, here only the k3 w^2 and
//! k5 v w terms the linearization leaves out, below K_v) it does not increase. The paper's eight
//! breaks the smoothness twice: w_r steps from one circle to the other, V_c jumps and the
//! command saturates there; those samples are the exceptions.

use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::sim::Scenario;
use wmr_nav::traj::Figure8;

#[test]
fn m2_does_not_increase_where_theorem_1_holds() {
    let config = Config::default();
    let log = wmr_nav::sim::run(
        &Figure8::paper(),
        "figure8",
        ControllerKind::Tsk,
        Scenario::Mismatch,
        &config.track(),
    )
    .unwrap();
    let r = &log.records;
    let m2: Vec<f64> = r.iter().map(|s| s.m2.expect("TSK logs M2")).collect();
    assert!(m2.iter().all(|m| m.is_finite() && *m > 0.0));
    let mut exceptions = 0;
    for k in 1..r.len() {
        let increase = m2[k] - m2[k - 1];
        let w_step = (r[k].ref_vel[1] - r[k - 1].ref_vel[1]).abs() > 1e-3;
        if w_step || r[k].saturated || r[k - 1].saturated {
            exceptions += 1;
            continue;
        }
        // The theorem is continuous-time; the update laws' Euler step leaves a second-order
        // residual (measured at most 7e-6 of M2 here, at the start-up).
        assert!(increase <= 1e-5 * m2[0], "M2 rose by {increase:.3e} at t = {:.1} s", r[k].t);
    }
    assert!(exceptions <= 12, "{exceptions} samples outside the theorem's assumptions");
    assert!(m2[m2.len() - 1] < m2[0], "M2 from {} to {}", m2[0], m2[m2.len() - 1]);
    // The other controllers have no M2.
    let kin = wmr_nav::sim::run(
        &Figure8::paper(),
        "figure8",
        ControllerKind::Kinematic,
        Scenario::Mismatch,
        &config.track(),
    )
    .unwrap();
    assert!(kin.records.iter().all(|s| s.m2.is_none()));
}

/// A payload change moves the true parameters, so M2 measured against them jumps: the estimates
/// are suddenly wrong. (M2 is an evaluation; it is never fed back.)
#[test]
fn m2_jumps_when_the_payload_changes_the_plant() {
    let config = Config::default();
    let log = wmr_nav::sim::run(
        &Figure8::paper(),
        "figure8",
        ControllerKind::Tsk,
        Scenario::Payload,
        &config.track(),
    )
    .unwrap();
    let m2: Vec<f64> = log.records.iter().map(|s| s.m2.unwrap()).collect();
    let biggest = m2.windows(2).map(|w| w[1] - w[0]).fold(f64::MIN, f64::max);
    assert!(biggest > 0.1 * m2[0], "largest rise {biggest:.3e}");
}
