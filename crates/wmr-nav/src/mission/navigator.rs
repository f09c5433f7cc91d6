//! The robot's side of a mission: its map (the belief), cost layer, D* Lite and the trajectory it
//! tracks, and the decisions it takes on each [`Perception`]. It is built from a `Brief` (what
//! the robot is told: the map, the goal, its settings) and never holds the world or the true
//! state, so what it decides can only depend on what a robot has.
//!
//! The decisions live beside this file: [`super::replan`] (register a scan, replan, rebuild the
//! trajectory), [`super::safety`] (bumper, scan and tracking-error stops) and [`super::end`] (when
//! the mission ends, on the estimate).

use super::braking::Braking;
use super::events::{Event, StopReason};
use super::perception::Perception;
use super::replan::{build_trajectory, cell_centres, Active};
use super::result::PlannedPath;
use super::{Mission, MissionError, MissionParams};
use crate::cost::CostLayer;
use crate::geom::{distance, Pose};
use crate::map::OccupancyGrid;
use crate::plan::DStarLite;
use crate::robot::Limits;
use crate::sense::{RangeSensor, Reading};
use crate::traj::path::PathToTrajectoryParams;
use crate::traj::{RefState, Trajectory};

/// What the robot is told before it sets out. The mission's obstacles are the world's, not the
/// robot's: they are left out.
#[derive(Debug, Clone)]
pub(super) struct Brief {
    /// The map.
    pub(super) map: OccupancyGrid,
    /// The goal, m.
    pub(super) goal: [f64; 2],
    /// The mission settings, without the world's obstacles.
    pub(super) params: MissionParams,
    /// Path-to-trajectory settings.
    pub(super) trajectory: PathToTrajectoryParams,
    /// The robot's radius, m.
    pub(super) radius_m: f64,
    /// The robot's velocity and acceleration limits.
    pub(super) limits: Limits,
}

impl Brief {
    pub(super) fn of(m: &Mission) -> Self {
        Self {
            map: m.map.clone(),
            goal: m.goal,
            params: MissionParams { obstacles: Vec::new(), ..m.params.clone() },
            trajectory: m.trajectory,
            radius_m: m.track.robot.radius_m,
            limits: m.track.robot.limits,
        }
    }
}

/// Why and where the robot stopped early.
#[derive(Debug, Clone)]
pub(super) struct Stop {
    pub(super) reason: StopReason,
    pub(super) t: f64,
}

impl Stop {
    /// A scan stop (collision imminent): the one the robot may resume from.
    pub(super) fn is_scan_stop(&self) -> bool {
        matches!(self.reason, StopReason::CollisionImminent { .. })
    }
}

/// What the robot does in a sample.
#[derive(Debug, Clone)]
pub(super) enum Decision {
    /// Track this reference (`restarted`: it was rebuilt in this sample).
    Track {
        /// The reference at the sample's time.
        reference: RefState,
        /// The trajectory was rebuilt in this sample.
        restarted: bool,
    },
    /// The mission ends.
    End(StopReason),
}

/// The robot's map, planner, trajectory and the record of what it decided.
#[derive(Debug)]
pub(super) struct Navigator {
    pub(super) brief: Brief,
    /// What the robot believes: the map, updated by its scans.
    pub(super) belief: OccupancyGrid,
    /// Cells the robot itself marked occupied (so a later free reading may clear them).
    pub(super) sensed: Vec<bool>,
    /// Scans in a row that saw each cell free with no return in it.
    pub(super) free_streak: Vec<u8>,
    pub(super) layer: CostLayer,
    pub(super) planner: DStarLite,
    /// The robot's own sensor geometry, to draw its readings into its map.
    pub(super) sensor: RangeSensor,
    pub(super) active: Option<Active>,
    pub(super) stopped: Option<Stop>,
    /// The robot's stopping distance, learnt from its stops.
    pub(super) braking: Braking,
    pub(super) settle_since: Option<f64>,
    /// The readings of the latest scan.
    pub(super) last_scan: Vec<Reading>,
    /// Distance the estimate has moved since the last position fix (or the start), m.
    pub(super) since_fix_m: f64,
    last_estimate: Option<Pose>,
    /// The robot gives up at this mission time, s.
    pub(super) max_time: f64,
    pub(super) replans: u32,
    /// Times the robot set out again after a scan stop.
    pub(super) resumes: u32,
    /// Resumes since the robot last made `resume_progress_m` of progress.
    pub(super) resumes_in_row: u32,
    /// Distance the estimate has moved since the last resume, m.
    pub(super) since_resume_m: f64,
    pub(super) paths: Vec<PlannedPath>,
    pub(super) planning_ms: Vec<f64>,
    /// Cells found occupied that the map showed free (centres, in the robot's map), m.
    pub(super) discovered: Vec<[f64; 2]>,
    restarted: bool,
}

impl Navigator {
    pub(super) fn new(
        brief: Brief,
        layer: CostLayer,
        planner: DStarLite,
        sensor: RangeSensor,
        first_ms: f64,
    ) -> Self {
        let belief = brief.map.clone();
        let q = &brief.params;
        let braking =
            Braking::new(q.braking_decel_mps2, q.collision_lookahead_s, sensor.period_s());
        Self {
            braking,
            sensed: vec![false; belief.width() * belief.height()],
            free_streak: vec![0; belief.width() * belief.height()],
            belief,
            brief,
            layer,
            planner,
            sensor,
            active: None,
            stopped: None,
            settle_since: None,
            last_scan: Vec::new(),
            since_fix_m: 0.0,
            last_estimate: None,
            max_time: f64::INFINITY,
            replans: 0,
            resumes: 0,
            resumes_in_row: 0,
            since_resume_m: 0.0,
            paths: Vec::new(),
            planning_ms: vec![first_ms],
            discovered: Vec::new(),
            restarted: false,
        }
    }

    /// Records the first plan, builds its trajectory from `start` (at rest) and sets the time
    /// limit.
    pub(super) fn begin(
        &mut self,
        path: Vec<usize>,
        ms: f64,
        start: Pose,
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let planned = PlannedPath {
            t: 0.0,
            points: cell_centres(&self.brief.map, &path),
            cost: self.planner.cost(),
            planning_ms: ms,
            expansions: self.planner.stats().expansions,
        };
        self.paths.push(planned.clone());
        events.push(Event::Planned { t: 0.0, path: planned });
        self.set_active(path, 0.0, start, [0.0; 2], events)?;
        let duration = self.active.as_ref().map_or(0.0, |a| a.traj.duration());
        let p = &self.brief.params;
        self.max_time = if p.max_time_s > 0.0 {
            p.max_time_s
        } else {
            p.auto_time_factor * duration + p.auto_time_extra_s
        };
        Ok(())
    }

    /// Builds the trajectory along `path` from `pose` and `velocity` (the estimate and the
    /// measured velocities at this sample) and makes it the reference from time `t0` on.
    pub(super) fn set_active(
        &mut self,
        path: Vec<usize>,
        t0: f64,
        pose: Pose,
        velocity: [f64; 2],
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let traj = build_trajectory(&self.brief, &self.layer, &path, pose, velocity)?;
        let mut points: Vec<[f64; 2]> = Vec::new();
        for s in traj.samples() {
            if points.last().is_none_or(|&l| distance(l, [s.x, s.y]) >= 0.05) {
                points.push([s.x, s.y]);
            }
        }
        let duration_s = traj.duration();
        events.push(Event::TrajectoryRebuilt { t: t0, duration_s, points });
        self.active = Some(Active { traj, t0, path });
        self.restarted = true;
        Ok(())
    }

    /// Decides on `p`: registers its scan and replans (unless stopped), checks safety and the
    /// end of the mission, and returns the reference to track or why the mission ends.
    ///
    /// # Errors
    /// A cost-layer, planner or trajectory error while replanning.
    pub(super) fn decide(
        &mut self,
        p: &Perception,
        events: &mut Vec<Event>,
    ) -> Result<Decision, MissionError> {
        let moved =
            self.last_estimate.map_or(0.0, |l| distance(l.position(), p.estimate.position()));
        self.since_fix_m = if p.fixed { 0.0 } else { self.since_fix_m + moved };
        self.since_resume_m += moved;
        self.last_estimate = Some(p.estimate);
        if let Some(scan) = &p.scan {
            self.last_scan.clone_from(scan);
            if self.stopped.is_none() {
                self.sense_and_replan(p, events)?;
            }
        }
        let reference = self.reference(p);
        self.check_safety(p, &reference, events);
        self.resume_after_stop(p, events)?;
        if let Some(reason) = self.end_condition(p) {
            return Ok(Decision::End(reason));
        }
        let restarted = std::mem::take(&mut self.restarted);
        Ok(Decision::Track { reference: self.reference(p), restarted })
    }

    /// The robot is at rest by the mission's measure: speed and turn rate below `rest_speed`.
    pub(super) fn at_rest(&self, p: &Perception) -> bool {
        let rest = self.brief.params.rest_speed;
        p.velocity[0].abs() < rest && p.velocity[1].abs() < rest
    }

    /// Distance from the estimate to the goal, m.
    pub(super) fn goal_distance_m(&self, p: &Perception) -> f64 {
        distance(p.estimate.position(), self.brief.goal)
    }

    /// The reference at `p.t`: the active trajectory, or, once stopped, the estimate itself at
    /// rest, so that the kinematic command is zero and the robot brakes where it is (it does not
    /// drive back to where it decided to stop).
    fn reference(&self, p: &Perception) -> RefState {
        match (&self.stopped, &self.active) {
            (None, Some(a)) => a.traj.sample(p.t - a.t0),
            _ => {
                let h = p.estimate;
                RefState { t: p.t, x: h.x, y: h.y, theta: h.theta, ..Default::default() }
            }
        }
    }
}
