//! What a mission step reports: [`Event`]s, and [`StopReason`], why a mission ended or stopped.

use super::result::{MissionSummary, PlannedPath};
use crate::geom::Pose;
use serde::Serialize;
use std::fmt;

/// Something that happened during one step of a mission (one controller period). Serialised with
/// a `kind` tag: `{"kind": "replanned", "t": 159.5, "path": {...}}`.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Event {
    /// The first plan, from the start to the goal on the map.
    Planned {
        /// Mission time, s.
        t: f64,
        /// The path.
        path: PlannedPath,
    },
    /// A new route after the sensed cells changed the map (a path that only continues the old
    /// route is not reported).
    Replanned {
        /// Mission time, s.
        t: f64,
        /// The new path.
        path: PlannedPath,
    },
    /// The range sensor changed the robot's map.
    CellsSensed {
        /// Mission time, s.
        t: f64,
        /// Centres of the cells newly marked occupied, m.
        occupied: Vec<[f64; 2]>,
        /// Centres of the cells newly marked free, m.
        freed: Vec<[f64; 2]>,
    },
    /// A reference trajectory was built (after the first plan and after every replan).
    TrajectoryRebuilt {
        /// Mission time at which it starts, s.
        t: f64,
        /// Its duration, s.
        duration_s: f64,
        /// Its positions, m, at least 5 cm apart (for drawing).
        points: Vec<[f64; 2]>,
    },
    /// The odometry was reset to a position fix (a known point, or a periodic fix).
    OdometryCorrected {
        /// Mission time, s.
        t: f64,
        /// Where the fix was taken (the known point, or the robot's position), m.
        at: [f64; 2],
        /// The estimate before the correction.
        before: Pose,
        /// The estimate after it.
        after: Pose,
    },
    /// The robot's disc started to overlap an obstacle of the world.
    Collision {
        /// Mission time, s.
        t: f64,
        /// The robot's position, m.
        at: [f64; 2],
    },
    /// The robot stops early: it brakes to rest where it is.
    SafetyStop {
        /// Mission time, s.
        t: f64,
        /// Why.
        reason: StopReason,
    },
    /// After a scan stop the robot, at rest, replanned from its estimate and set out again (see
    /// `[mission] safety_resumes`); a `replanned` event with the new path comes before it.
    Resumed {
        /// Mission time, s.
        t: f64,
        /// How many times it has set out again so far in this mission.
        count: u32,
    },
    /// The mission ended; always the last event.
    Finished {
        /// Mission time, s.
        t: f64,
        /// Why it ended.
        reason: StopReason,
        /// Its summary.
        summary: Box<MissionSummary>,
    },
}

impl Event {
    /// The event's `kind`, as serialised.
    pub fn kind(&self) -> &'static str {
        match self {
            Event::Planned { .. } => "planned",
            Event::Replanned { .. } => "replanned",
            Event::CellsSensed { .. } => "cells_sensed",
            Event::TrajectoryRebuilt { .. } => "trajectory_rebuilt",
            Event::OdometryCorrected { .. } => "odometry_corrected",
            Event::Collision { .. } => "collision",
            Event::SafetyStop { .. } => "safety_stop",
            Event::Resumed { .. } => "resumed",
            Event::Finished { .. } => "finished",
        }
    }
}

/// Why a mission ended, or why the robot stopped early. `Display` gives the sentence printed by
/// the command line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum StopReason {
    /// The estimate within the goal tolerance, at rest.
    ReachedGoal,
    /// The map had no path from the start to the goal.
    NoPath,
    /// Sensed obstacles closed every way to the goal.
    GoalUnreachable {
        /// When, s.
        t: f64,
    },
    /// The latest scan showed an obstacle where the robot, moved ahead by its look-ahead, would
    /// be.
    CollisionImminent {
        /// When, s.
        t: f64,
    },
    /// The bumper was pressed.
    Bumper {
        /// When, s.
        t: f64,
    },
    /// The estimate strayed too far from the reference.
    TrackingError {
        /// When, s.
        t: f64,
        /// The error, m.
        error_m: f64,
        /// The limit, m.
        limit_m: f64,
    },
    /// The trajectory ended and the robot settled away from the goal.
    TrajectoryEnded {
        /// Distance from the goal, m.
        goal_distance_m: f64,
    },
    /// The time limit was reached.
    TimeLimit {
        /// The limit, s.
        limit_s: f64,
        /// Distance from the goal, m.
        goal_distance_m: f64,
    },
}

impl StopReason {
    /// The reason's class, as `stop_reason` in the summary: `goal_reached` (the estimate within
    /// the goal tolerance), `no_path` (none on the map, or sensed obstacles closed every way),
    /// `safety_stop` (bumper or scan), `tracking_error` (the estimate strayed from the reference,
    /// or the trajectory ended with the robot settled away from the goal) or `timeout`.
    pub fn code(&self) -> &'static str {
        match self {
            StopReason::ReachedGoal => "goal_reached",
            StopReason::NoPath | StopReason::GoalUnreachable { .. } => "no_path",
            StopReason::CollisionImminent { .. } | StopReason::Bumper { .. } => "safety_stop",
            StopReason::TrackingError { .. } | StopReason::TrajectoryEnded { .. } => {
                "tracking_error"
            }
            StopReason::TimeLimit { .. } => "timeout",
        }
    }

    /// Every reason's name, finer than [`Self::code`]: what [`Self::name`] returns.
    pub const NAMES: [&'static str; 8] = [
        "goal_reached",
        "no_path",
        "goal_unreachable",
        "collision_imminent",
        "bumper",
        "tracking_error",
        "trajectory_ended",
        "time_limit",
    ];

    /// The reason itself, one of [`Self::NAMES`].
    pub fn name(&self) -> &'static str {
        match self {
            StopReason::ReachedGoal => "goal_reached",
            StopReason::NoPath => "no_path",
            StopReason::GoalUnreachable { .. } => "goal_unreachable",
            StopReason::CollisionImminent { .. } => "collision_imminent",
            StopReason::Bumper { .. } => "bumper",
            StopReason::TrackingError { .. } => "tracking_error",
            StopReason::TrajectoryEnded { .. } => "trajectory_ended",
            StopReason::TimeLimit { .. } => "time_limit",
        }
    }
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            StopReason::ReachedGoal => write!(f, "reached the goal"),
            StopReason::NoPath => write!(f, "no path from start to goal on the map"),
            StopReason::GoalUnreachable { t } => write!(
                f,
                "goal unreachable: obstacles sensed at t = {t:.1} s close every way to the goal"
            ),
            StopReason::CollisionImminent { t } => {
                write!(f, "safety stop at t = {t:.1} s: the scan shows a collision imminent")
            }
            StopReason::Bumper { t } => write!(f, "safety stop at t = {t:.1} s: bumper pressed"),
            StopReason::TrackingError { t, error_m, limit_m } => write!(
                f,
                "safety stop at t = {t:.1} s: tracking error {error_m:.2} m above {limit_m:.2} m"
            ),
            StopReason::TrajectoryEnded { goal_distance_m } => {
                write!(f, "trajectory ended {goal_distance_m:.2} m from the goal (estimated)")
            }
            StopReason::TimeLimit { limit_s, goal_distance_m } => write!(
                f,
                "time limit of {limit_s:.0} s reached {goal_distance_m:.2} m from the goal \
                 (estimated)"
            ),
        }
    }
}
