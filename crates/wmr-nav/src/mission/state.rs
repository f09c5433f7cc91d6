//! [`MissionRun`]: a mission in progress, advanced one controller period at a time by
//! [`MissionRun::step`], which reports what happened as [`Event`]s (Fig. 13: sense -> update
//! D* Lite -> replan -> rebuild the trajectory -> track).
//!
//! The parts of a step live beside this file: [`super::replan`] (sense and replan),
//! [`super::safety`] (collisions and safety stops), [`super::localization`] (odometry
//! corrections) and [`super::end`] (when the mission ends).

use super::events::{Event, StopReason};
use super::localization::Localization;
use super::replan::{build_trajectory, cell_centres, Active};
use super::result::{MissionResult, PlannedPath};
use super::{Mission, MissionError};
use crate::cost::CostLayer;
use crate::geom::{distance, Pose};
use crate::map::{Occupancy, OccupancyGrid};
use crate::metrics::Metrics;
use crate::plan::DStarLite;
use crate::sense::RangeSensor;
use crate::sim::{Log, Simulator};
use crate::traj::{RefState, Trajectory};
use std::time::Instant;

/// Why and where the robot stopped early.
#[derive(Debug, Clone)]
pub(super) struct Stop {
    pub(super) reason: StopReason,
    pub(super) t: f64,
    /// The estimated pose held from the stop on.
    pub(super) hold: Pose,
}

/// Counts and records that end up in the [`MissionResult`].
#[derive(Debug, Clone, Default)]
pub(super) struct Tally {
    pub(super) collisions: u32,
    pub(super) replans: u32,
    pub(super) distance_m: f64,
    pub(super) paths: Vec<PlannedPath>,
    pub(super) planning_ms: Vec<f64>,
    pub(super) corrections: Vec<(f64, [f64; 2])>,
    pub(super) discovered: Vec<[f64; 2]>,
}

/// A mission in progress. Built by [`Mission::start`]; [`MissionRun::step`] until
/// [`MissionRun::is_finished`]; then [`MissionRun::into_result`].
#[derive(Debug)]
pub struct MissionRun {
    pub(super) m: Mission,
    /// The world: the mission's world grid with its obstacles painted in.
    pub(super) world: OccupancyGrid,
    /// What the robot believes: the map, updated by the sensor.
    pub(super) belief: OccupancyGrid,
    pub(super) layer: CostLayer,
    pub(super) planner: DStarLite,
    pub(super) sim: Simulator,
    pub(super) sensor: RangeSensor,
    /// Sense every this many controller samples.
    pub(super) sense_every: u64,
    pub(super) active: Option<Active>,
    pub(super) max_time: f64,
    pub(super) loc: Localization,
    pub(super) in_contact: bool,
    pub(super) stopped: Option<Stop>,
    pub(super) settle_since: Option<f64>,
    pub(super) last_pos: [f64; 2],
    /// Controller samples done.
    pub(super) k: u64,
    pub(super) log: Log,
    pub(super) tally: Tally,
    pub(super) result: Option<MissionResult>,
    pub(super) pending: Vec<Event>,
}

impl Mission {
    /// Starts the mission: checks it, builds the cost layer, plans the first path and the
    /// trajectory along it. The first [`MissionRun::step`] reports the plan.
    ///
    /// # Errors
    /// [`MissionError`] for bad input (start or goal off the map or in an obstacle, a world that
    /// does not match the map, bad parameters).
    pub fn start(&self) -> Result<MissionRun, MissionError> {
        MissionRun::new(self.clone())
    }
}

impl MissionRun {
    fn new(m: Mission) -> Result<Self, MissionError> {
        validate(&m)?;
        let mut world = m.world.clone();
        for s in &m.params.obstacles {
            s.paint(&mut world);
        }
        let belief = m.map.clone();
        let layer = crate::cost::build(&belief, &m.cost, m.unknown_blocked)?;
        let (start, goal) = endpoints(&m, &layer, &world)?;
        let mut planner = DStarLite::new(layer.costmap().clone(), start, goal)?;
        let t_plan = Instant::now();
        let found = planner.compute();
        let first_ms = t_plan.elapsed().as_secs_f64() * 1e3;
        let first_path = if found { planner.path() } else { None };
        let heading = m.start_heading.unwrap_or_else(|| match &first_path {
            Some(p) if p.len() > 1 => {
                let next = cell_centres(&m.map, &p[1..2])[0];
                (next[1] - m.start[1]).atan2(next[0] - m.start[0])
            }
            _ => 0.0,
        });
        let start_pose = Pose::at(m.start, heading);
        let mut track = m.track.clone();
        track.robot.encoder.right_radius_error = m.localization.right_radius_error;
        track.robot.encoder.left_radius_error = m.localization.left_radius_error;
        track.robot.encoder.track_error = m.localization.track_error;
        let (kind, scenario) = (m.params.controller, m.params.scenario);
        let sim = Simulator::for_scenario(&track, kind, scenario, start_pose, f64::INFINITY)?;
        let log = Log {
            controller: kind.name().to_string(),
            scenario: scenario.name().to_string(),
            trajectory: "mission".to_string(),
            dt_control: sim.dt(),
            limits: track.robot.limits,
            records: Vec::new(),
        };
        let sensor = RangeSensor::new(m.sensor)?;
        let sense_every = ((1.0 / (m.sensor.rate_hz * sim.dt())).round() as u64).max(1);
        let mut run = Self {
            loc: Localization::new(&m.localization),
            m,
            world,
            belief,
            layer,
            planner,
            sim,
            sensor,
            sense_every,
            active: None,
            max_time: f64::INFINITY,
            in_contact: false,
            stopped: None,
            settle_since: None,
            last_pos: start_pose.position(),
            k: 0,
            log,
            tally: Tally { planning_ms: vec![first_ms], ..Tally::default() },
            result: None,
            pending: Vec::new(),
        };
        match first_path {
            Some(path) => run.begin(path, first_ms)?,
            None => run.finish_without_path(),
        }
        Ok(run)
    }

    /// Records the first plan, builds its trajectory and sets the time limit.
    fn begin(&mut self, path: Vec<usize>, ms: f64) -> Result<(), MissionError> {
        let planned = PlannedPath {
            t: 0.0,
            points: cell_centres(&self.m.map, &path),
            cost: self.planner.cost(),
            planning_ms: ms,
            expansions: self.planner.stats().expansions,
        };
        self.tally.paths.push(planned.clone());
        self.pending.push(Event::Planned { t: 0.0, path: planned });
        self.set_active(path, 0.0)?;
        let duration = self.active.as_ref().map_or(0.0, |a| a.traj.duration());
        let p = &self.m.params;
        self.max_time = if p.max_time_s > 0.0 {
            p.max_time_s
        } else {
            p.auto_time_factor * duration + p.auto_time_extra_s
        };
        Ok(())
    }

    /// Builds the trajectory along `path` from the current estimate and makes it the reference
    /// from time `t0` on.
    pub(super) fn set_active(&mut self, path: Vec<usize>, t0: f64) -> Result<(), MissionError> {
        let traj = build_trajectory(&self.m, &self.layer, &path, &self.sim)?;
        let mut points: Vec<[f64; 2]> = Vec::new();
        for s in traj.samples() {
            if points.last().is_none_or(|&l| distance(l, [s.x, s.y]) >= 0.05) {
                points.push([s.x, s.y]);
            }
        }
        let duration_s = traj.duration();
        self.pending.push(Event::TrajectoryRebuilt { t: t0, duration_s, points });
        self.active = Some(Active { traj, t0, path });
        Ok(())
    }

    /// Advances the mission by one controller period and returns what happened. After the
    /// mission has finished, returns no events.
    ///
    /// # Errors
    /// A cost-layer, planner or trajectory error while replanning (bad input that only shows
    /// during the run, such as a trajectory that cannot be built).
    pub fn step(&mut self) -> Result<Vec<Event>, MissionError> {
        let mut events = std::mem::take(&mut self.pending);
        if self.result.is_some() {
            return Ok(events);
        }
        let t = self.sim.time();
        if self.stopped.is_none() && self.k.is_multiple_of(self.sense_every) {
            self.sense_and_replan(t, &mut events)?;
        }
        let reference = self.reference(t);
        let rec = self.sim.step_sample(&reference);
        let err = rec.posture_error[0].hypot(rec.posture_error[1]);
        self.log.records.push(rec);
        self.k += 1;
        let truth = self.sim.true_pose();
        let pos = truth.position();
        self.tally.distance_m += distance(pos, self.last_pos);
        self.last_pos = pos;
        self.check_safety(t, truth, err, &mut events);
        self.localize(pos, &mut events);
        if let Some(reason) = self.end_condition(pos) {
            self.finish(reason, &mut events);
        }
        Ok(events)
    }

    /// The reference: the active trajectory, or a hold at the estimate once stopped.
    fn reference(&self, t: f64) -> RefState {
        match (&self.stopped, &self.active) {
            (None, Some(a)) => a.traj.sample(t - a.t0),
            (stop, _) => {
                let p = stop.as_ref().map_or_else(|| self.sim.estimate(), |s| s.hold);
                RefState { t, x: p.x, y: p.y, theta: p.theta, ..Default::default() }
            }
        }
    }

    /// True once the mission has ended (the last event was [`Event::Finished`]).
    pub fn is_finished(&self) -> bool {
        self.result.is_some()
    }

    /// Mission time, s.
    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// Controller samples done.
    pub fn samples(&self) -> u64 {
        self.k
    }

    /// The mission being run.
    pub fn mission(&self) -> &Mission {
        &self.m
    }

    /// The log so far, one record per controller sample.
    pub fn log(&self) -> &Log {
        self.result.as_ref().map_or(&self.log, |r| &r.log)
    }

    /// The robot's map as it stands (the map, updated by what the sensor saw).
    pub fn belief(&self) -> &OccupancyGrid {
        &self.belief
    }

    /// The result, once the mission has finished.
    pub fn result(&self) -> Option<&MissionResult> {
        self.result.as_ref()
    }

    /// The result, once the mission has finished; `None` before.
    pub fn into_result(self) -> Option<MissionResult> {
        self.result
    }

    /// Ends the mission: the result, and the [`Event::Finished`] with its summary.
    pub(super) fn finish(&mut self, reason: StopReason, events: &mut Vec<Event>) {
        let tally = std::mem::take(&mut self.tally);
        let log = std::mem::take(&mut self.log);
        let goal = self.m.goal;
        let result = MissionResult {
            reached_goal: reason == StopReason::ReachedGoal,
            reason,
            collisions: tally.collisions,
            replans: tally.replans,
            distance_m: tally.distance_m,
            time_s: self.sim.time(),
            final_goal_distance_m: distance(self.last_pos, goal),
            paths: tally.paths,
            planning_ms: tally.planning_ms,
            known_points: self.loc.points_in_force(),
            corrections: tally.corrections,
            discovered_obstacles: tally.discovered,
            metrics: Metrics::of(&log),
            log,
            world: self.world.clone(),
        };
        let summary = Box::new(result.summary());
        events.push(Event::Finished { t: result.time_s, reason, summary });
        self.result = Some(result);
    }

    /// The map has no path: the mission ends before it starts moving.
    fn finish_without_path(&mut self) {
        let (s, g) = (self.m.start, self.m.goal);
        let tally = std::mem::take(&mut self.tally);
        let result = MissionResult {
            reached_goal: false,
            reason: StopReason::NoPath,
            collisions: 0,
            replans: 0,
            distance_m: 0.0,
            time_s: 0.0,
            final_goal_distance_m: distance(s, g),
            paths: Vec::new(),
            planning_ms: tally.planning_ms,
            known_points: Vec::new(),
            corrections: Vec::new(),
            discovered_obstacles: Vec::new(),
            metrics: Metrics::default(),
            log: Log::default(),
            world: self.world.clone(),
        };
        let summary = Box::new(result.summary());
        self.pending.push(Event::Finished { t: 0.0, reason: StopReason::NoPath, summary });
        self.result = Some(result);
    }
}

/// The cells of the start and goal, which must be on the map and free.
fn endpoints(
    m: &Mission,
    layer: &CostLayer,
    world: &OccupancyGrid,
) -> Result<(usize, usize), MissionError> {
    let cell_of = |p: [f64; 2], what| {
        m.map.world_to_cell(p).ok_or(MissionError::OffMap { what, x: p[0], y: p[1] })
    };
    let (sc, gc) = (cell_of(m.start, "start")?, cell_of(m.goal, "goal")?);
    for (what, c, p) in [("start", sc, m.start), ("goal", gc, m.goal)] {
        if layer.costmap().is_blocked(m.map.index(c)) || world.get(c) != Occupancy::Free {
            return Err(MissionError::InObstacle { what, x: p[0], y: p[1] });
        }
    }
    Ok((m.map.index(sc), m.map.index(gc)))
}

fn validate(m: &Mission) -> Result<(), MissionError> {
    let (a, b) = (&m.map, &m.world);
    if a.width() != b.width()
        || a.height() != b.height()
        || a.resolution() != b.resolution()
        || a.origin() != b.origin()
    {
        return Err(MissionError::world_mismatch(b, a));
    }
    m.params.validate()?;
    Ok(m.localization.validate()?)
}
