//! [`MissionError`]: what stops a mission before it starts (bad input).

use crate::map::OccupancyGrid;
use thiserror::Error;

/// Errors that stop a mission before it starts (bad input). A goal that becomes unreachable
/// during the run is not an error: the result says why the mission ended.
#[derive(Debug, Error)]
pub enum MissionError {
    /// The world grid does not match the map.
    #[error(
        "world map is {0} but the map is {1}: they must have the same size, resolution and origin"
    )]
    WorldMismatch(String, String),
    /// Start or goal off the map.
    #[error("{what} ({x}, {y}) is off the map")]
    OffMap {
        /// `start` or `goal`.
        what: &'static str,
        /// x, m.
        x: f64,
        /// y, m.
        y: f64,
    },
    /// Start or goal inside an obstacle.
    #[error("{what} ({x}, {y}) is inside an obstacle")]
    InObstacle {
        /// `start` or `goal`.
        what: &'static str,
        /// x, m.
        x: f64,
        /// y, m.
        y: f64,
    },
    /// No start or goal was given and the map has none of its own.
    #[error("no {0} given, and the map has none of its own")]
    NoEndpoint(&'static str),
    /// No two far-apart places with enough clearance for an automatic start and goal.
    #[error("no two free places with {0} m of clearance for an automatic start and goal")]
    NoRoom(f64),
    /// The mission loop ended before the mission finished (a bug, reported rather than hidden).
    #[error("the mission ended without a result")]
    Unfinished,
    /// A bad parameter.
    #[error(transparent)]
    Invalid(#[from] crate::param::InvalidParam),
    /// From the cost layer.
    #[error(transparent)]
    Cost(#[from] crate::cost::CostError),
    /// From the planner.
    #[error(transparent)]
    Plan(#[from] crate::plan::PlanError),
    /// From the simulator.
    #[error(transparent)]
    Sim(#[from] crate::sim::SimError),
    /// From the trajectory conversion.
    #[error(transparent)]
    Path(#[from] crate::traj::path::PathError),
    /// A bad sensor parameter.
    #[error(transparent)]
    Sensor(#[from] crate::sense::SenseError),
}

impl MissionError {
    /// The error for a world grid that does not match the map.
    pub(super) fn world_mismatch(world: &OccupancyGrid, map: &OccupancyGrid) -> Self {
        MissionError::WorldMismatch(describe(world), describe(map))
    }
}

fn describe(g: &OccupancyGrid) -> String {
    format!(
        "{} x {} cells of {} m at ({}, {})",
        g.width(),
        g.height(),
        g.resolution(),
        g.origin()[0],
        g.origin()[1]
    )
}
