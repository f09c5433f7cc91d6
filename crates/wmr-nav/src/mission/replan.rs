//! Step 3 of the improved D* Lite in a mission: draw a scan into the robot's map through its
//! estimated pose, update D* Lite, replan from the robot's cell, and rebuild the trajectory when
//! the route changed or a newly sensed obstacle lies close to it.

use super::events::{Event, StopReason};
use super::navigator::{Brief, Navigator};
use super::perception::Perception;
use super::result::PlannedPath;
use super::MissionError;
use crate::cost::CostLayer;
use crate::geom::{distance, Pose};
use crate::map::{Cell, Occupancy, OccupancyGrid};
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

impl Navigator {
    /// Draws the scan of `p` into the robot's map from its estimated pose; if the map changed,
    /// updates the cost layer and D* Lite and replans.
    pub(super) fn sense_and_replan(
        &mut self,
        p: &Perception,
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let t = p.t;
        let t_up = Instant::now();
        let Some(changed) = self.register_scan(p, events)? else { return Ok(()) };
        let exp0 = self.planner.stats().expansions;
        let ok = self.replan_from(p.estimate)?;
        let ms = t_up.elapsed().as_secs_f64() * 1e3;
        self.planning_ms.push(ms);
        match self.planner.path().filter(|_| ok) {
            None => self.stop(p, StopReason::GoalUnreachable { t }, events),
            Some(path) => self.maybe_rebuild(p, path, &changed, ms, exp0, events)?,
        }
        Ok(())
    }

    /// Moves D* Lite's start to the robot's estimated cell and replans; true if a path exists.
    ///
    /// # Errors
    /// A start off the planner's map.
    pub(super) fn replan_from(&mut self, est: Pose) -> Result<bool, MissionError> {
        self.planner.move_start(self.robot_cell(est))?;
        Ok(self.planner.compute())
    }

    /// Draws the scan of `p` into the robot's map through its estimated pose and passes the
    /// change to the cost layer and D* Lite; returns the changed cells if the planner's costs
    /// changed.
    pub(super) fn register_scan(
        &mut self,
        p: &Perception,
        events: &mut Vec<Event>,
    ) -> Result<Option<Vec<Cell>>, MissionError> {
        let t = p.t;
        let Some(readings) = &p.scan else { return Ok(None) };
        let q = &self.brief.params;
        let base = q.registration_tolerance_m;
        let grown = base + q.odometry_error_per_m * self.since_fix_m;
        let explained = grown.min(q.registration_tolerance_max_m.max(base));
        let obs = self.sensor.register(&self.belief, p.estimate, readings, explained);
        let mut changed: Vec<Cell> = Vec::new();
        let (mut occupied, mut freed) = (Vec::new(), Vec::new());
        for &c in &obs.occupied {
            let i = self.belief.index(c);
            self.free_streak[i] = 0;
            let was = self.belief.get(c);
            if was != Occupancy::Occupied {
                if was == Occupancy::Free {
                    self.discovered.push(self.belief.cell_to_world(c));
                }
                self.belief.set(c, Occupancy::Occupied);
                self.sensed[i] = true;
                changed.push(c);
                occupied.push(self.belief.cell_to_world(c));
            }
        }
        if self.brief.params.clear_free_cells {
            let q = &self.brief.params;
            for &c in &obs.free {
                let i = self.belief.index(c);
                let clear = match self.belief.get(c) {
                    Occupancy::Free => false,
                    Occupancy::Unknown => true,
                    Occupancy::Occupied if self.sensed[i] || q.clear_map_cells => {
                        self.free_streak[i] = self.free_streak[i].saturating_add(1);
                        u32::from(self.free_streak[i]) >= q.clear_after_scans
                    }
                    Occupancy::Occupied => false,
                };
                if clear {
                    self.belief.set(c, Occupancy::Free);
                    (self.sensed[i], self.free_streak[i]) = (false, 0);
                    changed.push(c);
                    freed.push(self.belief.cell_to_world(c));
                }
            }
        }
        if changed.is_empty() {
            return Ok(None);
        }
        events.push(Event::CellsSensed { t, occupied, freed });
        let levels = self.layer.apply_changes(&self.belief, &changed)?;
        if levels.is_empty() {
            return Ok(None);
        }
        self.planner.update_cells(&levels)?;
        Ok(Some(changed))
    }

    /// The cell to plan from: the robot's cell on the map (from its estimate) if the planner may
    /// pass it; if it lies in the lethal band around an obstacle (the robot strayed towards one,
    /// or sensed one close by), the nearest passable cell within the band's width plus a cell
    /// whose centre the robot reaches in a straight line without crossing an occupied cell, so
    /// that the new path leads out of the band from where the robot is, not from where it last
    /// planned; the planner's current start if there is none.
    fn robot_cell(&self, est: Pose) -> usize {
        let cm = self.layer.costmap();
        let Some(here) = self.belief.world_to_index(est.position()) else {
            return self.planner.start();
        };
        if !cm.is_blocked(here) {
            return here;
        }
        let res = self.belief.resolution();
        let reach_m = self.brief.radius_m + self.brief.params.safety_margin_m + res;
        let reach = (reach_m / res).ceil() as i64;
        let c = self.belief.cell_at(here);
        let (col, row) = (i64::from(c.col), i64::from(c.row));
        let mut best: Option<(f64, usize)> = None;
        for r in row - reach..=row + reach {
            for k in col - reach..=col + reach {
                if !self.belief.contains(k, r) {
                    continue;
                }
                let i = self.belief.index(Cell::new(k as u32, r as u32));
                let centre = self.belief.index_to_world(i);
                let d = distance(centre, est.position());
                let better = best.is_none_or(|(b, _)| d < b);
                if better
                    && d <= reach_m
                    && !cm.is_blocked(i)
                    && self.line_free(est.position(), centre)
                {
                    best = Some((d, i));
                }
            }
        }
        best.map_or(self.planner.start(), |(_, i)| i)
    }

    /// True if the segment from `a` to `b` crosses no cell of the robot's map that is occupied
    /// (checked every quarter cell).
    fn line_free(&self, a: [f64; 2], b: [f64; 2]) -> bool {
        let step = 0.25 * self.belief.resolution();
        let n = (distance(a, b) / step).ceil().max(1.0) as usize;
        (0..=n).all(|j| {
            let f = j as f64 / n as f64;
            let q = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
            self.belief.world_to_cell(q).is_none_or(|c| self.belief.get(c) != Occupancy::Occupied)
        })
    }

    /// Follows the new `path` if it leaves the old route, or if a cell that just became blocked
    /// lies close to the rest of the trajectory.
    fn maybe_rebuild(
        &mut self,
        p: &Perception,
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
        let t = p.t;
        let reach = self.brief.radius_m
            + self.belief.resolution() * std::f64::consts::FRAC_1_SQRT_2
            + self.brief.params.replan_reach_margin_m;
        let Some(active) = &self.active else { return Ok(()) };
        let too_close = trajectory_passes_near(active, t, &blocked_now, reach);
        if same_route(&active.path, &path) && !too_close {
            return Ok(());
        }
        self.replans += 1;
        let planned = PlannedPath {
            t,
            points: cell_centres(&self.brief.map, &path),
            cost: self.planner.cost(),
            planning_ms: ms,
            expansions: self.planner.stats().expansions - exp0,
        };
        self.paths.push(planned.clone());
        events.push(Event::Replanned { t, path: planned });
        self.set_active(path, t, p.estimate, p.velocity, events)
    }
}

/// The trajectory along `path` from the robot's estimated pose `est` and measured `velocity`
/// (v, omega) at this sample.
pub(super) fn build_trajectory(
    b: &Brief,
    layer: &CostLayer,
    path: &[usize],
    est: Pose,
    velocity: [f64; 2],
) -> Result<SampledTrajectory, MissionError> {
    let mut pts = cell_centres(&b.map, path);
    if let Some(p0) = pts.first_mut() {
        *p0 = est.position();
    }
    if pts.len() == 1 {
        pts.push(b.goal);
    }
    let start = StartState { pose: est, v: velocity[0].max(0.0), omega: velocity[1] };
    let grid = belief_snapshot(layer, &b.map);
    Ok(from_path_with_initial_state(&pts, &grid, &start, &b.limits, &b.trajectory)?)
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
