//! The kinematic gain sweep.

use super::result::{Gains, MissionCheck, SweepPoint};
use super::{MAX_A1_T, MISSION_RMS_MAX_M};
use crate::{BenchError, NamedMission};
use rayon::prelude::*;
use wmr_nav::control::{ControllerKind, KinematicGains};
use wmr_nav::metrics::Metrics;
use wmr_nav::sim::{Scenario, TrackConfig};
use wmr_nav::traj::Figure8;

/// The gain grid.
fn grid() -> Vec<Gains> {
    let mut grid = Vec::new();
    for a1 in [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 10.0] {
        for a2 in [8.0, 16.0, 24.0, 32.0, 48.0, 64.0] {
            for a3 in [3.0, 6.0, 8.0, 10.0, 12.0, 16.0] {
                grid.push(Gains { a1, a2, a3 });
            }
        }
    }
    grid
}

/// `cfg` with other kinematic gains.
fn with(cfg: &TrackConfig, g: Gains) -> TrackConfig {
    let mut c = cfg.clone();
    c.kinematic = KinematicGains { a1: g.a1, a2: g.a2, a3: g.a3, ..cfg.kinematic };
    c
}

/// The kinematic-only sweep on figure8-fast: RMS position error under nominal, mismatch and
/// payload, and the final error from the offset start, for every gain set; then, best first
/// among the sets that converge from the offset and keep a1 T <= [`MAX_A1_T`], the `missions`
/// with the gains and each controller, until a set passes them all: the best admissible set.
pub(crate) fn sweep(
    cfg: &TrackConfig,
    missions: &[NamedMission],
) -> Result<Vec<SweepPoint>, BenchError> {
    let mut points =
        grid().into_par_iter().map(|g| point(cfg, g)).collect::<Result<Vec<_>, BenchError>>()?;
    let mut order: Vec<usize> = (0..points.len()).filter(|&i| points[i].candidate()).collect();
    order.sort_by(|&a, &b| points[a].worst_rms_m.total_cmp(&points[b].worst_rms_m));
    // Candidates in parallel, a batch per round, each running the missions one by one and
    // stopping at its first failure; the best passing set of a round ends the search.
    let batch = rayon::current_num_threads().max(1);
    for chunk in order.chunks(batch) {
        let results: Vec<MissionCheck> = chunk
            .par_iter()
            .map(|&i| check_missions(&with(cfg, points[i].gains), missions))
            .collect::<Result<_, BenchError>>()?;
        let mut found = false;
        for (&i, r) in chunk.iter().zip(results) {
            if found {
                break;
            }
            found = r == MissionCheck::Passed;
            points[i].missions = r;
        }
        if found {
            break;
        }
    }
    for p in &mut points {
        p.admissible = p.candidate() && p.missions == MissionCheck::Passed;
    }
    Ok(points)
}

/// One gain set on figure8-fast, missions not run yet.
fn point(cfg: &TrackConfig, g: Gains) -> Result<SweepPoint, BenchError> {
    let c = with(cfg, g);
    let m = |s| -> Result<Metrics, BenchError> {
        let f = Figure8::fast();
        let log = wmr_nav::sim::run(&f, "figure8-fast", ControllerKind::Kinematic, s, &c)?;
        Ok(Metrics::of(&log))
    };
    let nominal = m(Scenario::Nominal)?.rms_position_error_m;
    let mismatch = m(Scenario::Mismatch)?.rms_position_error_m;
    let payload = m(Scenario::Payload)?.rms_position_error_m;
    let offset_final = m(Scenario::Offset)?.final_position_error_m;
    Ok(SweepPoint {
        gains: g,
        rms_nominal_m: nominal,
        rms_mismatch_m: mismatch,
        rms_payload_m: payload,
        worst_rms_m: nominal.max(mismatch).max(payload),
        offset_final_m: offset_final,
        offset_converges: offset_final < 5e-3,
        missions: MissionCheck::NotRun,
        admissible: false,
        well_sampled: g.a1 * cfg.sim.dt_control <= MAX_A1_T + 1e-12,
    })
}

/// Every mission with every controller and the tracking configuration `c`, until the first
/// failure.
fn check_missions(c: &TrackConfig, missions: &[NamedMission]) -> Result<MissionCheck, BenchError> {
    for kind in ControllerKind::ALL {
        for (name, m, _) in missions {
            let mut m = m.clone();
            m.track = c.clone();
            m.params.controller = kind;
            let r = wmr_nav::mission::run(&m, |_| {})?;
            let ok = r.reached_goal
                && r.collisions == 0
                && r.metrics.rms_position_error_m <= MISSION_RMS_MAX_M;
            if !ok {
                return Ok(MissionCheck::Failed(format!("{name} ({kind})")));
            }
        }
    }
    Ok(MissionCheck::Passed)
}
