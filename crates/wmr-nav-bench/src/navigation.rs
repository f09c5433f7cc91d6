//! The navigation benchmark: already-built Example 2 missions (on the built-in floor and the real
//! building maps, each with an obstacle closing a corridor of its first plan), each run with every
//! controller: goal reached, collisions, replans, distance, time and planning cost.

use crate::{BenchError, NamedMission};
use serde::Serialize;
use std::time::Instant;
use wmr_nav::control::ControllerKind;

/// The largest final distance to the goal for a run to meet the goal, m.
pub const GOAL_DISTANCE_MAX_M: f64 = 0.2;

/// The whole benchmark. The field names are those of `wmr-nav bench navigation --json`.
#[derive(Debug, Clone, Serialize)]
pub struct NavigationReport {
    /// One row per mission and controller.
    pub rows: Vec<NavigationRow>,
    /// Whether every TSK run meets the goal (the benchmark's verdict).
    pub all_tsk_runs_meet_goal: bool,
}

/// One mission with one controller.
#[derive(Debug, Clone, Serialize)]
pub struct NavigationRow {
    /// The map's file name.
    pub map: String,
    /// The controller.
    pub controller: ControllerKind,
    /// Whether the robot really reached the goal (true pose within the tolerance).
    pub reached_goal: bool,
    /// Why the mission ended, as a class (`goal_reached`, `no_path`, `safety_stop`,
    /// `tracking_error`, `timeout`), decided on the robot's estimate.
    pub stop_reason: &'static str,
    /// Collisions.
    pub collisions: u32,
    /// Replans.
    pub replans: u32,
    /// Distance driven, m.
    pub distance_m: f64,
    /// Simulated time, s.
    pub time_s: f64,
    /// Final distance to the goal (true pose), m.
    pub final_goal_distance_m: f64,
    /// Final distance to the goal of the robot's estimate, m.
    pub final_goal_distance_estimated_m: f64,
    /// Odometry corrections (position fixes).
    pub odometry_corrections: usize,
    /// RMS position tracking error, m.
    pub rms_position_error_m: f64,
    /// Planning time over the mission, ms.
    pub planning_ms_total: f64,
    /// The longest plan, ms.
    pub planning_ms_max: f64,
    /// Time the mission's setup took, ms.
    pub setup_ms: f64,
    /// Wall time of the run, s.
    pub wall_s: f64,
    /// Simulated seconds per wall second.
    pub sim_speedup: f64,
    /// Reached within [`GOAL_DISTANCE_MAX_M`], no collision, at least one replan.
    pub meets_goal: bool,
    /// Why the mission ended (in the table, not in the JSON).
    #[serde(skip)]
    pub reason: String,
}

/// What the benchmark is doing, for a progress display.
#[derive(Debug)]
#[non_exhaustive]
pub enum Progress<'a> {
    /// A run starts.
    Start {
        /// The map.
        map: &'a str,
        /// The controller.
        controller: ControllerKind,
    },
    /// A run is done.
    Done(&'a NavigationRow),
}

/// Runs every mission with every controller.
///
/// # Errors
/// A mission that does not run.
pub fn run(
    missions: &[NamedMission],
    progress: &mut dyn FnMut(Progress<'_>),
) -> Result<NavigationReport, BenchError> {
    let mut rows = Vec::new();
    let mut all_ok = true;
    for (name, mission, setup_ms) in missions {
        for kind in ControllerKind::ALL {
            let mut m = mission.clone();
            m.params.controller = kind;
            progress(Progress::Start { map: name, controller: kind });
            let t = Instant::now();
            let r = wmr_nav::mission::run(&m, |_| {})?;
            let wall = t.elapsed().as_secs_f64();
            let ok = r.reached_goal
                && r.collisions == 0
                && r.replans >= 1
                && r.final_goal_distance_m <= GOAL_DISTANCE_MAX_M;
            if kind == ControllerKind::Tsk {
                all_ok &= ok;
            }
            let row = NavigationRow {
                map: name.clone(),
                controller: kind,
                reached_goal: r.reached_goal,
                stop_reason: r.reason.code(),
                collisions: r.collisions,
                replans: r.replans,
                distance_m: r.distance_m,
                time_s: r.time_s,
                final_goal_distance_m: r.final_goal_distance_m,
                final_goal_distance_estimated_m: r.final_goal_distance_estimated_m,
                odometry_corrections: r.corrections.len(),
                rms_position_error_m: r.metrics.rms_position_error_m,
                planning_ms_total: r.planning_ms.iter().sum::<f64>(),
                planning_ms_max: r.planning_ms.iter().cloned().fold(0.0, f64::max),
                setup_ms: *setup_ms,
                wall_s: wall,
                sim_speedup: r.time_s / wall.max(1e-9),
                meets_goal: ok,
                reason: r.reason.to_string(),
            };
            progress(Progress::Done(&row));
            rows.push(row);
        }
    }
    Ok(NavigationReport { rows, all_tsk_runs_meet_goal: all_ok })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_missions_meet_the_goal_vacuously() {
        let r = run(&[], &mut |_| {}).unwrap();
        assert!(r.rows.is_empty() && r.all_tsk_runs_meet_goal);
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(v, serde_json::json!({ "rows": [], "all_tsk_runs_meet_goal": true }));
    }
}
