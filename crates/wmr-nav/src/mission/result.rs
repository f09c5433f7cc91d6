//! What a mission did: [`MissionResult`] (everything, for logs and figures) and
//! [`MissionSummary`] (the numbers, as `--json` prints them).

use super::events::StopReason;
use crate::map::OccupancyGrid;
use crate::metrics::Metrics;
use crate::sim::Log;
use serde::Serialize;

/// A path the planner produced, in world metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlannedPath {
    /// Time of the plan, s.
    pub t: f64,
    /// Cell centres, m.
    pub points: Vec<[f64; 2]>,
    /// Cost, cell lengths.
    pub cost: f64,
    /// Planning time (cell updates and D* Lite), ms.
    pub planning_ms: f64,
    /// Vertices expanded by this compute.
    pub expansions: u64,
}

/// What a mission did.
#[derive(Debug, Clone, Serialize)]
pub struct MissionResult {
    /// True if the robot really ended within the goal tolerance (its true pose; the robot
    /// decides on its estimate, see `reason`).
    pub reached_goal: bool,
    /// Why the run ended (decided on the robot's estimate).
    pub reason: StopReason,
    /// Collision events (the disc starting to overlap an obstacle of the world).
    pub collisions: u32,
    /// Replans that changed the path (the first plan not counted).
    pub replans: u32,
    /// Times the robot set out again after a scan stop (`[mission] safety_resumes`).
    pub resumes: u32,
    /// Distance travelled (ground truth), m.
    pub distance_m: f64,
    /// Mission time, s.
    pub time_s: f64,
    /// Final distance from the goal (true pose), m.
    pub final_goal_distance_m: f64,
    /// Final distance from the goal of the robot's estimate, m.
    pub final_goal_distance_estimated_m: f64,
    /// The first plan and every replanned path.
    pub paths: Vec<PlannedPath>,
    /// Planning time of every compute (first plan included), ms.
    pub planning_ms: Vec<f64>,
    /// The known points in force, or where the periodic position fixes happened.
    pub known_points: Vec<[f64; 2]>,
    /// Times and places of the odometry corrections.
    pub corrections: Vec<(f64, [f64; 2])>,
    /// Cells found occupied that the map showed free (world frame centres), m.
    pub discovered_obstacles: Vec<[f64; 2]>,
    /// Tracking metrics over the run (against the reference in force at each sample).
    pub metrics: Metrics,
    /// The whole run, one record per controller sample (written as CSV, not serialised here).
    #[serde(skip)]
    pub log: Log,
    /// The world the robot moved in, map + obstacles (drawn, not serialised here).
    #[serde(skip)]
    pub world: OccupancyGrid,
}

/// One planned path in a [`MissionSummary`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PathSummary {
    /// Time of the plan, s.
    pub t: f64,
    /// Cost, cell lengths.
    pub cost: f64,
    /// Number of cells.
    pub cells: usize,
    /// Planning time, ms.
    pub planning_ms: f64,
    /// Vertices expanded.
    pub expansions: u64,
}

/// The numbers of a mission: what `wmr-nav navigate --json` prints and `summary.json` holds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissionSummary {
    /// True if the robot really ended within the goal tolerance (true pose).
    pub reached_goal: bool,
    /// Why the run ended, as a class: `goal_reached`, `no_path`, `safety_stop`,
    /// `tracking_error` or `timeout` ([`StopReason::code`]; decided on the estimate).
    pub stop_reason: &'static str,
    /// Why the run ended, as a sentence.
    pub reason: String,
    /// Why the run ended, as data.
    pub stop: StopReason,
    /// Collision events.
    pub collisions: u32,
    /// Replans that changed the path.
    pub replans: u32,
    /// Times the robot set out again after a scan stop.
    pub resumes: u32,
    /// Distance travelled, m.
    pub distance_m: f64,
    /// Mission time, s.
    pub time_s: f64,
    /// Final distance from the goal (true pose), m.
    pub final_goal_distance_m: f64,
    /// Final distance from the goal of the robot's estimate, m.
    pub final_goal_distance_estimated_m: f64,
    /// Planning time of every compute, ms.
    pub planning_ms: Vec<f64>,
    /// Number of odometry corrections.
    pub odometry_corrections: usize,
    /// Number of cells found occupied that the map showed free.
    pub discovered_obstacle_cells: usize,
    /// The first plan and every replan.
    pub paths: Vec<PathSummary>,
    /// Tracking metrics over the run.
    #[serde(flatten)]
    pub metrics: Metrics,
}

impl MissionResult {
    /// The summary of the run.
    pub fn summary(&self) -> MissionSummary {
        MissionSummary {
            reached_goal: self.reached_goal,
            stop_reason: self.reason.code(),
            reason: self.reason.to_string(),
            stop: self.reason,
            collisions: self.collisions,
            replans: self.replans,
            resumes: self.resumes,
            distance_m: self.distance_m,
            time_s: self.time_s,
            final_goal_distance_m: self.final_goal_distance_m,
            final_goal_distance_estimated_m: self.final_goal_distance_estimated_m,
            planning_ms: self.planning_ms.clone(),
            odometry_corrections: self.corrections.len(),
            discovered_obstacle_cells: self.discovered_obstacles.len(),
            paths: self
                .paths
                .iter()
                .map(|p| PathSummary {
                    t: p.t,
                    cost: p.cost,
                    cells: p.points.len(),
                    planning_ms: p.planning_ms,
                    expansions: p.expansions,
                })
                .collect(),
            metrics: self.metrics,
        }
    }
}
