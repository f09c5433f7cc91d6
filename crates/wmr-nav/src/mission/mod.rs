//! The navigation mission of the paper's Example 2 (Figs. 12-13): plan with the improved D* Lite,
//! convert the path to a trajectory, track it with the kinematic + dynamic controllers, sense
//! obstacles the map does not show, update D* Lite, replan from the robot's cell, rebuild the
//! trajectory, correct the odometry at known points, stop at the goal.
//!
//! A program builds a [`Mission`] from a [`Config`](crate::config::Config) and a [`Site`] (a map
//! and what comes with it) with [`MissionBuilder`], starts it ([`Mission::start`]) and advances
//! it one controller period at a time ([`MissionRun::step`]), which reports [`Event`]s; [`run`]
//! is that loop.
//!
//! ```
//! use wmr_nav::config::Config;
//! use wmr_nav::mission::{Event, MissionBuilder, Site};
//! let mission = MissionBuilder::new(&Config::default(), Site::floor()).build().unwrap();
//! let mut run = mission.start().unwrap();
//! let first = run.step().unwrap();
//! assert!(matches!(first[0], Event::Planned { .. }));
//! ```
//!
//! - [`params`]: the `[mission]` and `[localization]` tables.
//! - [`site`], [`builder`]: a mission from a configuration and a map, with the mission's policy.
//! - [`state`]: the mission in progress and its step, in three parts: the world's side
//!   ([`world`], with the position fixes of [`localization`]) makes the robot's [`Perception`];
//!   the robot's side ([`navigator`], with [`replan`], [`safety`] and [`end`]) decides on it
//!   alone; the controllers act and the plant moves. Ground truth reaches only the evaluation.
//! - [`events`], [`result`]: what a step reports; what the mission did.
//! - [`obstacles`], [`collision`], [`setup`]: obstacle shapes; disc-vs-grid checks; an automatic
//!   start, goal and corridor-closing obstacle for any map.

pub mod braking;
pub mod builder;
pub mod collision;
pub mod end;
pub mod error;
pub mod events;
pub mod localization;
pub mod navigator;
pub mod obstacles;
pub mod params;
pub mod perception;
pub mod replan;
pub mod result;
pub mod safety;
pub mod setup;
pub mod site;
pub mod state;
pub mod world;

pub use builder::{mission_cost, MissionBuilder};
pub use error::MissionError;
pub use events::{Event, StopReason};
pub use obstacles::Shape;
pub use params::{LocalizationParams, MissionParams};
pub use perception::Perception;
pub use result::{MissionResult, MissionSummary, PathSummary, PlannedPath};
pub use site::Site;
pub use state::MissionRun;

use crate::cost::CostParams;
use crate::map::OccupancyGrid;
use crate::sense::SensorParams;
use crate::sim::TrackConfig;
use crate::traj::path::PathToTrajectoryParams;

/// Everything a mission needs, resolved: what [`MissionBuilder`] makes, [`Mission::start`] runs.
#[derive(Debug, Clone)]
pub struct Mission {
    /// What the robot knows: the map.
    pub map: OccupancyGrid,
    /// What is really there (same size, resolution and origin), before `params.obstacles`.
    pub world: OccupancyGrid,
    /// Start position, m.
    pub start: [f64; 2],
    /// Start heading, rad; `None` = along the first planned segment.
    pub start_heading: Option<f64>,
    /// Goal position, m.
    pub goal: [f64; 2],
    /// Mission settings.
    pub params: MissionParams,
    /// Odometry drift and correction.
    pub localization: LocalizationParams,
    /// Cost layer settings.
    pub cost: CostParams,
    /// Whether unknown cells are blocked for planning.
    pub unknown_blocked: bool,
    /// Path-to-trajectory settings.
    pub trajectory: PathToTrajectoryParams,
    /// Range sensor settings.
    pub sensor: SensorParams,
    /// Robot, controllers, simulation and scenario settings.
    pub track: TrackConfig,
}

/// Runs a mission to its end: [`Mission::start`], then [`MissionRun::step`] until it finishes.
/// `progress` is called every 50 controller samples with the mission time, s.
///
/// # Errors
/// [`MissionError`] for bad input (start/goal off the map or in an obstacle, mismatched world,
/// bad parameters). A goal that becomes unreachable is not an error: the result says why.
pub fn run(m: &Mission, mut progress: impl FnMut(f64)) -> Result<MissionResult, MissionError> {
    let mut run = m.start()?;
    while !run.is_finished() {
        if run.samples().is_multiple_of(50) {
            progress(run.time());
        }
        run.step()?;
    }
    run.into_result().ok_or(MissionError::Unfinished)
}
