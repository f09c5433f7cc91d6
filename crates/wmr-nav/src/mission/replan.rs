//! Step 3 of the improved D* Lite in a mission: sense, update the robot's map and D* Lite, replan
//! from the robot's cell, and rebuild the trajectory when the route changed or a newly sensed
//! obstacle lies close to it.

use super::events::{Event, StopReason};
use super::result::PlannedPath;
use super::state::{MissionRun, Stop};
use super::{Mission, MissionError};
use crate::cost::CostLayer;
use crate::geom::distance;
use crate::map::{Cell, Occupancy, OccupancyGrid};
use crate::sim::Simulator;
use crate::traj::path::{from_path_with_initial_state, StartState};
use crate::traj::SampledTrajectory;
use std::time::Instant;

/// Trajectory samples closer than this to the last one checked are skipped when looking for
/// obstacles near the trajectory, m.
const NEAR_CHECK_SPACING_M: f64 = 0.05;

/// The trajectory being tracked.
#[derive(Debug, Clone)]
pub(super) struct Active {
    pub(super) traj: SampledTrajectory,
    /// Mission time at which it starts, s.
    pub(super) t0: f64,
    /// The cell path it follows.
    pub(super) path: Vec<usize>,
}

impl MissionRun {
    /// Senses the world from the robot's pose; if the robot's map changed, updates the cost layer
    /// and D* Lite and replans.
    pub(super) fn sense_and_replan(
        &mut self,
        t: f64,
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let obs = self.sensor.observe(&self.world, self.sim.true_pose());
        let mut changed: Vec<Cell> = Vec::new();
        let (mut occupied, mut freed) = (Vec::new(), Vec::new());
        for &c in &obs.occupied {
            let was = self.belief.get(c);
            if was != Occupancy::Occupied {
                if was == Occupancy::Free {
                    self.tally.discovered.push(self.belief.cell_to_world(c));
                }
                self.belief.set(c, Occupancy::Occupied);
                changed.push(c);
                occupied.push(self.belief.cell_to_world(c));
            }
        }
        if self.m.params.clear_free_cells {
            for &c in &obs.free {
                if self.belief.get(c) != Occupancy::Free {
                    self.belief.set(c, Occupancy::Free);
                    changed.push(c);
                    freed.push(self.belief.cell_to_world(c));
                }
            }
        }
        if changed.is_empty() {
            return Ok(());
        }
        events.push(Event::CellsSensed { t, occupied, freed });
        let t_up = Instant::now();
        let levels = self.layer.apply_changes(&self.belief, &changed)?;
        if levels.is_empty() {
            return Ok(());
        }
        self.planner.update_cells(&levels)?;
        self.planner.move_start(self.robot_cell())?;
        let exp0 = self.planner.stats().expansions;
        let ok = self.planner.compute();
        let ms = t_up.elapsed().as_secs_f64() * 1e3;
        self.tally.planning_ms.push(ms);
        match self.planner.path().filter(|_| ok) {
            None => {
                let reason = StopReason::GoalUnreachable { t };
                self.stopped = Some(Stop { reason, t, hold: self.sim.estimate() });
                events.push(Event::SafetyStop { t, reason });
            }
            Some(path) => self.maybe_rebuild(t, path, &changed, ms, exp0, events)?,
        }
        Ok(())
    }

    /// The robot's cell on the map (from its estimate), or the planner's start if that cell is
    /// off the map or blocked.
    fn robot_cell(&self) -> usize {
        let est = self.sim.estimate();
        self.belief
            .world_to_index(est.position())
            .filter(|&i| !self.layer.costmap().is_blocked(i))
            .unwrap_or(self.planner.start())
    }

    /// Follows the new `path` if it leaves the old route, or if a cell that just became blocked
    /// lies close to the rest of the trajectory.
    fn maybe_rebuild(
        &mut self,
        t: f64,
        path: Vec<usize>,
        changed: &[Cell],
        ms: f64,
        exp0: u64,
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let blocked_now: Vec<[f64; 2]> = changed
            .iter()
            .filter(|c| self.belief.get(**c) == Occupancy::Occupied)
            .map(|&c| self.belief.cell_to_world(c))
            .collect();
        let reach = self.m.track.robot.radius_m
            + self.belief.resolution() * std::f64::consts::FRAC_1_SQRT_2
            + self.m.params.replan_reach_margin_m;
        let Some(active) = &self.active else { return Ok(()) };
        let too_close = trajectory_passes_near(active, t, &blocked_now, reach);
        if same_route(&active.path, &path) && !too_close {
            return Ok(());
        }
        self.tally.replans += 1;
        let planned = PlannedPath {
            t,
            points: cell_centres(&self.m.map, &path),
            cost: self.planner.cost(),
            planning_ms: ms,
            expansions: self.planner.stats().expansions - exp0,
        };
        self.tally.paths.push(planned.clone());
        events.push(Event::Replanned { t, path: planned });
        self.set_active(path, t)?;
        events.append(&mut self.pending);
        self.sim.reference_restarted();
        Ok(())
    }
}

/// The trajectory along `path` from the robot's current estimated pose and velocity.
pub(super) fn build_trajectory(
    m: &Mission,
    layer: &CostLayer,
    path: &[usize],
    sim: &Simulator,
) -> Result<SampledTrajectory, MissionError> {
    let mut pts = cell_centres(&m.map, path);
    let est = sim.estimate();
    if let Some(p0) = pts.first_mut() {
        *p0 = est.position();
    }
    if pts.len() == 1 {
        pts.push(m.goal);
    }
    let st = sim.true_state();
    let start = StartState { pose: est, v: st.v.max(0.0), omega: st.omega };
    let grid = belief_snapshot(layer, &m.map);
    Ok(from_path_with_initial_state(&pts, &grid, &start, &m.track.robot.limits, &m.trajectory)?)
}

/// World positions of the centres of the cells of `path`.
pub(super) fn cell_centres(map: &OccupancyGrid, path: &[usize]) -> Vec<[f64; 2]> {
    path.iter().map(|&i| map.cell_to_world(map.cell_at(i))).collect()
}

/// The grid the trajectory must keep clear of: the robot's current belief, as cost-layer blocked
/// cells (so unknown cells count as the planner counts them).
fn belief_snapshot(layer: &CostLayer, map: &OccupancyGrid) -> OccupancyGrid {
    let cm = layer.costmap();
    let cells = (0..cm.len())
        .map(|i| if cm.is_blocked(i) { Occupancy::Occupied } else { Occupancy::Free })
        .collect();
    OccupancyGrid::from_cells(map.width(), map.height(), map.resolution(), map.origin(), cells)
}

/// True if the rest of the active trajectory (from time `t`) passes within `reach` of a point.
fn trajectory_passes_near(active: &Active, t: f64, points: &[[f64; 2]], reach: f64) -> bool {
    if points.is_empty() {
        return false;
    }
    let samples = active.traj.samples();
    let t_rel = t - active.t0 + active.traj.start_time();
    let from = samples.partition_point(|s| s.t < t_rel);
    let mut last: Option<[f64; 2]> = None;
    for s in &samples[from..] {
        let q = [s.x, s.y];
        if last.is_some_and(|l| distance(l, q) < NEAR_CHECK_SPACING_M) {
            continue;
        }
        last = Some(q);
        if points.iter().any(|p| distance(*p, q) < reach) {
            return true;
        }
    }
    false
}

/// True if `new` continues along `old`: it is a tail of `old`, or is once its first cell (the
/// robot's, which may lie beside the old path) is dropped.
fn same_route(old: &[usize], new: &[usize]) -> bool {
    old.ends_with(new) || (new.len() > 1 && old.ends_with(&new[1..]))
}
