//! [`MissionRun`]: a mission in progress, advanced one controller period at a time by
//! [`MissionRun::step`], which reports what happened as [`Event`]s (Fig. 13: sense -> update
//! D* Lite -> replan -> rebuild the trajectory -> track).
//!
//! A step has three parts, and data flows one way through them: the world's side
//! ([`super::world`]) turns the simulation into the robot's [`Perception`]; the robot's side
//! ([`super::navigator`]) decides on it alone; the controllers act on the odometry and the plant
//! moves; then the world's side accounts for the truth (distance, collisions).

use super::events::{Event, StopReason};
use super::localization::FixSource;
use super::navigator::{Brief, Decision, Navigator};
use super::perception::Perception;
use super::replan::cell_centres;
use super::result::MissionResult;
use super::world::WorldSide;
use super::{Mission, MissionError};
use crate::cost::CostLayer;
use crate::geom::{distance, Pose};
use crate::map::{Occupancy, OccupancyGrid};
use crate::metrics::Metrics;
use crate::plan::DStarLite;
use crate::sense::RangeSensor;
use crate::sim::{Log, Simulator};
use std::time::Instant;

/// A mission in progress. Built by [`Mission::start`]; [`MissionRun::step`] until
/// [`MissionRun::is_finished`]; then [`MissionRun::into_result`].
#[derive(Debug)]
pub struct MissionRun {
    m: Mission,
    world: WorldSide,
    nav: Navigator,
    sim: Simulator,
    /// Controller samples done.
    k: u64,
    log: Log,
    last_perception: Option<Perception>,
    result: Option<MissionResult>,
    pending: Vec<Event>,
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
        let layer = crate::cost::build(&m.map, &m.cost, m.unknown_blocked)?;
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
        let fixes = FixSource::new(&m.localization);
        let radius = m.track.robot.radius_m;
        let world = WorldSide::new(
            world,
            sensor.clone(),
            sense_every,
            fixes,
            radius,
            start_pose.position(),
        );
        let nav = Navigator::new(Brief::of(&m), layer, planner, sensor, first_ms);
        let mut run = Self {
            m,
            world,
            nav,
            sim,
            k: 0,
            log,
            last_perception: None,
            result: None,
            pending: Vec::new(),
        };
        match first_path {
            Some(path) => run.nav.begin(path, first_ms, start_pose, &mut run.pending)?,
            None => run.finish_without_path(),
        }
        Ok(run)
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
        let p = self.world.perceive(self.k, &mut self.sim, &mut events);
        let decision = self.nav.decide(&p, &mut events);
        self.last_perception = Some(p);
        match decision? {
            Decision::End(reason) => self.finish(reason, &mut events),
            Decision::Track { reference, restarted } => {
                if restarted {
                    self.sim.reference_restarted();
                }
                let rec = self.sim.act(&reference);
                self.log.records.push(rec);
                self.k += 1;
                self.world.account(t, &self.sim, &mut events);
            }
        }
        Ok(events)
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

    /// The robot's map as it stands (the map, updated by what the sensor saw, drawn through the
    /// robot's estimated pose).
    pub fn belief(&self) -> &OccupancyGrid {
        &self.nav.belief
    }

    /// What the robot perceived at the last step (estimate, measured velocity, scan, bumper).
    pub fn perception(&self) -> Option<&Perception> {
        self.last_perception.as_ref()
    }

    /// Puts an obstacle into the world while the mission runs (an obstacle someone drops in the
    /// robot's way). Only the world changes: the robot learns of it as its sensor sees it, as of
    /// any obstacle its map does not show. Returns the world cells that became occupied.
    ///
    /// # Errors
    /// [`MissionError::Invalid`] for a shape with non-finite coordinates or an empty size.
    pub fn add_obstacle(&mut self, shape: super::Shape) -> Result<usize, MissionError> {
        shape.validate()?;
        Ok(self.world.add_obstacle(&shape))
    }

    /// The result, once the mission has finished.
    pub fn result(&self) -> Option<&MissionResult> {
        self.result.as_ref()
    }

    /// The result, once the mission has finished; `None` before.
    pub fn into_result(self) -> Option<MissionResult> {
        self.result
    }

    /// Ends the mission: the result (evaluated on the truth), and the [`Event::Finished`] with
    /// its summary.
    fn finish(&mut self, reason: StopReason, events: &mut Vec<Event>) {
        let log = std::mem::take(&mut self.log);
        let goal = self.m.goal;
        let final_goal_distance_m = distance(self.world.last_pos, goal);
        let estimate = self.sim.estimate().position();
        let result = MissionResult {
            reached_goal: final_goal_distance_m <= self.m.params.goal_tolerance_m,
            reason,
            collisions: self.world.collisions,
            replans: self.nav.replans,
            resumes: self.nav.resumes,
            distance_m: self.world.distance_m,
            time_s: self.sim.time(),
            final_goal_distance_m,
            final_goal_distance_estimated_m: distance(estimate, goal),
            paths: std::mem::take(&mut self.nav.paths),
            planning_ms: std::mem::take(&mut self.nav.planning_ms),
            known_points: self.world.fixes.points_in_force(),
            corrections: std::mem::take(&mut self.world.corrections),
            discovered_obstacles: std::mem::take(&mut self.nav.discovered),
            metrics: Metrics::of(&log),
            log,
            world: self.world.grid.clone(),
        };
        let summary = Box::new(result.summary());
        events.push(Event::Finished { t: result.time_s, reason, summary });
        self.result = Some(result);
    }

    /// The map has no path: the mission ends before it starts moving.
    fn finish_without_path(&mut self) {
        let (s, g) = (self.m.start, self.m.goal);
        let result = MissionResult {
            reached_goal: false,
            reason: StopReason::NoPath,
            collisions: 0,
            replans: 0,
            resumes: 0,
            distance_m: 0.0,
            time_s: 0.0,
            final_goal_distance_m: distance(s, g),
            final_goal_distance_estimated_m: distance(s, g),
            paths: Vec::new(),
            planning_ms: std::mem::take(&mut self.nav.planning_ms),
            known_points: Vec::new(),
            corrections: Vec::new(),
            discovered_obstacles: Vec::new(),
            metrics: Metrics::default(),
            log: Log::default(),
            world: self.world.grid.clone(),
        };
        let summary = Box::new(result.summary());
        self.pending.push(Event::Finished { t: 0.0, reason: StopReason::NoPath, summary });
        self.result = Some(result);
    }
}

#[cfg(test)]
impl MissionRun {
    /// The robot's side, for tests of its decisions on perceptions they make up.
    pub(super) fn navigator_mut(&mut self) -> &mut Navigator {
        &mut self.nav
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::mission::{MissionBuilder, Shape, Site};
    use crate::sim::Scenario;

    /// The robot's decisions are a function of what it perceives: a second navigator, inside a
    /// mission whose truth differs (another obstacle in its world, another plant), fed the first
    /// mission's perceptions, decides exactly the same at every sample, and ends with the same map.
    #[test]
    fn decisions_depend_on_perceptions_only() {
        let m = MissionBuilder::new(&Config::default(), Site::floor()).example2().build().unwrap();
        let mut other = m.clone();
        other.params.obstacles.push(Shape::Circle { x: 30.0, y: 4.2, r: 0.3 });
        other.params.scenario = Scenario::All;
        let (mut a, mut b) = (m.start().unwrap(), other.start().unwrap());
        let mut replans = 0;
        for _ in 0..2500 {
            let (mut ea, mut eb) = (Vec::new(), Vec::new());
            let p = a.world.perceive(a.k, &mut a.sim, &mut ea);
            // b's truth goes its own way; only a's perceptions reach b's navigator.
            b.world.perceive(b.k, &mut b.sim, &mut Vec::new());
            let da = a.nav.decide(&p, &mut ea).unwrap();
            let db = b.nav.decide(&p, &mut eb).unwrap();
            assert_eq!(format!("{da:?}"), format!("{db:?}"), "t = {}", p.t);
            replans += ea.iter().filter(|e| matches!(e, Event::Replanned { .. })).count();
            let Decision::Track { reference, restarted } = da else { break };
            for run in [&mut a, &mut b] {
                if restarted {
                    run.sim.reference_restarted();
                }
                run.sim.act(&reference);
                run.k += 1;
                run.world.account(p.t, &run.sim, &mut Vec::new());
            }
        }
        assert!(replans >= 1, "the run must include a replan");
        assert_eq!(a.nav.belief, b.nav.belief);
        let (ta, tb) = (a.sim.true_pose(), b.sim.true_pose());
        assert!(distance(ta.position(), tb.position()) > 1e-3, "the truths must differ");
    }
}
