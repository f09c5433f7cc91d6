//! The tracking benchmark: every controller x scenario x trajectory of Example 1 with the same
//! configuration and seed, the kinematic gain sweep, the cost of one TSK step and the simulation
//! speed.

mod result;
mod sweep;
mod table;

pub use result::{
    Comparison, Gains, Goal, MissionCheck, SweepBest, SweepPoint, TrackingReport, TrackingRow,
};

use crate::{BenchError, NamedMission};
use std::hint::black_box;
use std::time::Instant;
use wmr_nav::control::{ControlInput, ControllerKind, DynamicController, Tsk};
use wmr_nav::sim::{Scenario, TrackConfig};
use wmr_nav::traj::{Figure8, Trajectory};

/// The largest RMS tracking error a navigation mission may have for a gain set to be admissible,
/// m: twice the 2-2.5 cm every controller achieves on every map with well-behaved gains. A set
/// near the edge of stability still reaches some goals while oscillating (a1 = 4 tracks
/// basement_hallways at 7.5 cm RMS, where a1 = 3 gives 2.5 cm); such gains leave no margin for
/// anything the simulation does not model.
pub const MISSION_RMS_MAX_M: f64 = 0.05;

/// The largest a1 T (T: the controller period) a gain set may have. With perfect velocity
/// tracking the sampled longitudinal loop is e1(k+1) = (1 - a1 T) e1(k): a1 T = 1 is deadbeat and
/// anything near it rings with the robot's 0.25 s velocity lag and amplifies encoder noise
/// (a1 = 10 at 10 Hz multiplies the chattering of V_d under `noise` by 3 to 10 and saturates the
/// command on most samples). 0.5 puts the loop's pole at 0.5, the usual margin for a sampled design.
pub const MAX_A1_T: f64 = 0.5;

/// Runs the benchmark with the tracking configuration `cfg` (its seed included). With
/// `sweep_missions`, the kinematic gain sweep runs too: the missions of the navigation benchmark
/// (0.3 m/s, the built-in floor and the real maps of the data folder) decide, with the gains
/// and each of the three controllers (the set is shared by all three, so it must be usable by
/// all three), which sets are admissible; the ranking among admissible sets is the
/// kinematic-only RMS.
///
/// # Errors
/// An invalid configuration, or a mission that does not run.
pub fn run(
    cfg: &TrackConfig,
    sweep_missions: Option<&[NamedMission]>,
) -> Result<TrackingReport, BenchError> {
    let t0 = Instant::now();
    let rows = table::rows(cfg)?;
    let batch_wall_s = t0.elapsed().as_secs_f64();
    let sweep = match sweep_missions {
        Some(missions) => sweep::sweep(cfg, missions)?,
        None => Vec::new(),
    };
    let controller_step_ns = tsk_step_ns(cfg)?;
    let sim_speedup = sim_speedup(cfg)?;
    let goals = table::goals(&rows, controller_step_ns);
    let raw_comparisons = table::raw_comparisons(&rows);
    let sweep_best = sweep
        .iter()
        .filter(|p| p.admissible)
        .min_by(|a, b| a.worst_rms_m.total_cmp(&b.worst_rms_m))
        .map(|p| SweepBest { gains: p.gains, worst_rms_m: p.worst_rms_m });
    Ok(TrackingReport {
        seed: cfg.sim.seed,
        rows,
        sweep,
        sweep_best,
        kinematic_gains: Gains::of(&cfg.kinematic),
        controller_step_ns,
        sim_speedup,
        batch_wall_s,
        goals,
        raw_comparisons,
    })
}

/// Mean cost of one TSK step, ns, over many calls with varying inputs.
fn tsk_step_ns(cfg: &TrackConfig) -> Result<f64, BenchError> {
    let model = cfg.robot.dynamics()?;
    let mut c = Tsk::new(cfg.controllers.tsk, model, cfg.robot.limits)?;
    let n = 2_000_000u32;
    let start = Instant::now();
    for i in 0..n {
        let s = f64::from(i % 1000) * 1e-3;
        let inp = ControlInput {
            v_c: [0.2 + 0.05 * s, 0.3 - 0.6 * s],
            v_c_dot: [0.01, -0.02],
            v_meas: [0.2 + 0.04 * s, 0.3 - 0.5 * s],
            dt: 0.1,
        };
        black_box(c.command(black_box(&inp)));
    }
    Ok(start.elapsed().as_secs_f64() * 1e9 / f64::from(n))
}

/// Simulated seconds per wall second, one thread, the paper's eight with the TSK controller.
fn sim_speedup(cfg: &TrackConfig) -> Result<f64, BenchError> {
    let t = Figure8::paper();
    let start = Instant::now();
    let log = wmr_nav::sim::run(&t, "figure8", ControllerKind::Tsk, Scenario::All, cfg)?;
    black_box(&log);
    Ok(t.duration() / start.elapsed().as_secs_f64())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_serialises_with_the_fields_of_the_json_output() {
        let rows = vec![TrackingRow {
            trajectory: "figure8",
            scenario: Scenario::Nominal,
            controller: ControllerKind::InverseDynamics,
            metrics: wmr_nav::metrics::Metrics::default(),
        }];
        let gains = Gains { a1: 5.0, a2: 24.0, a3: 12.0 };
        let point = SweepPoint {
            gains,
            rms_nominal_m: 0.01,
            rms_mismatch_m: 0.02,
            rms_payload_m: 0.03,
            worst_rms_m: 0.03,
            offset_final_m: 0.001,
            offset_converges: true,
            missions: MissionCheck::Failed("willow-full.yaml (tsk)".into()),
            admissible: false,
            well_sampled: true,
        };
        let report = TrackingReport {
            seed: 1,
            goals: Vec::new(),
            raw_comparisons: Vec::new(),
            rows,
            sweep: vec![point],
            sweep_best: Some(SweepBest { gains, worst_rms_m: 0.03 }),
            kinematic_gains: gains,
            controller_step_ns: 150.0,
            sim_speedup: f64::NAN,
            batch_wall_s: 1.0,
        };
        let v = serde_json::to_value(&report).unwrap();
        let keys = |v: &serde_json::Value| {
            let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
            k.sort();
            k
        };
        assert_eq!(
            keys(&v),
            [
                "batch_wall_s",
                "controller_step_ns",
                "goals",
                "kinematic_gains",
                "raw_comparisons",
                "rows",
                "seed",
                "sim_speedup",
                "sweep",
                "sweep_best"
            ]
        );
        assert!(v["sim_speedup"].is_null());
        let row = &v["rows"][0];
        assert_eq!(row["controller"], "inverse-dynamics");
        assert_eq!(row["scenario"], "nominal");
        assert_eq!(row["trajectory"], "figure8");
        assert!(row["rms_position_error_m"].is_number());
        assert_eq!(
            keys(&v["sweep"][0]),
            [
                "a1",
                "a2",
                "a3",
                "admissible",
                "missions",
                "offset_converges",
                "offset_final_m",
                "rms_mismatch_m",
                "rms_nominal_m",
                "rms_payload_m",
                "worst_rms_m"
            ]
        );
        assert_eq!(v["sweep"][0]["missions"], "failed on willow-full.yaml (tsk)");
        assert_eq!(keys(&v["sweep_best"]), ["a1", "a2", "a3", "worst_rms_m"]);
        assert_eq!(keys(&v["kinematic_gains"]), ["a1", "a2", "a3"]);
        let check = |m: MissionCheck| serde_json::to_value(m).unwrap();
        assert!(check(MissionCheck::NotRun).is_null());
        assert_eq!(check(MissionCheck::Passed), "passed");
    }

    #[test]
    fn goals_and_comparisons_have_their_fields() {
        let g = Goal { goal: "x <= 1".into(), value: 0.5, limit: 1.0, met: true };
        let v = serde_json::to_value(g).unwrap();
        assert_eq!(
            v,
            serde_json::json!({ "goal": "x <= 1", "value": 0.5, "limit": 1.0, "met": true })
        );
        let c = Comparison { comparison: "a / b".into(), value: 2.0 };
        let v = serde_json::to_value(c).unwrap();
        assert_eq!(v, serde_json::json!({ "comparison": "a / b", "value": 2.0 }));
    }
}
