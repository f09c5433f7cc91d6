//! The mission loop (Fig. 13): sense -> update D* Lite -> replan -> rebuild the trajectory ->
//! track, at the controller's sample period, until the goal is reached or the run must stop.

use super::collision::{clearance, disc_collides};
use super::obstacles::Shape;
use crate::control::ControllerKind;
use crate::cost::{CostLayer, CostParams};
use crate::geom::Pose;
use crate::map::{Cell, Occupancy, OccupancyGrid};
use crate::metrics::Metrics;
use crate::plan::DStarLite;
use crate::sense::{RangeSensor, SensorParams};
use crate::sim::{Log, Scenario, Simulator, TrackConfig};
use crate::traj::path::{from_path_with_initial_state, PathToTrajectoryParams, StartState};
use crate::traj::{SampledTrajectory, Trajectory};
use serde::{Deserialize, Serialize};
use std::time::Instant;
use thiserror::Error;

/// Settings of the mission (the `[mission]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MissionParams {
    /// Distance from the goal at which it counts as reached, m. Default 0.2.
    pub goal_tolerance_m: f64,
    /// Give up after this long, s; default 0 = automatic (four times the first plan's length at the
    /// trajectory's speed, plus 120 s).
    pub max_time_s: f64,
    /// Safety stop when the estimated position is further than this from the reference, m.
    /// Default 0.75.
    pub max_tracking_error_m: f64,
    /// Safety stop when the robot's disc, moved ahead along its heading by its speed times this
    /// look-ahead, would overlap an obstacle of the world, s. Default 0.3.
    pub collision_lookahead_s: f64,
    /// Clearance kept beyond the robot radius when planning with the band layer (whose cells
    /// closer than radius + margin to an obstacle become lethal), m. Default 0.1.
    pub safety_margin_m: f64,
    /// Let sensed free cells clear obstacles of the map (and so open shorter ways). Default true.
    pub clear_free_cells: bool,
    /// Obstacles the map does not show, added to the world (`[[mission.obstacles]]`, with
    /// `shape = "rect"` and x0, y0, x1, y1, or `shape = "circle"` and x, y, r; metres).
    pub obstacles: Vec<Shape>,
    /// Dynamic controller. Default `tsk`.
    pub controller: ControllerKind,
    /// Scenario of the plant (parameter mismatch, payload, disturbances, noise). Default
    /// `nominal`.
    pub scenario: Scenario,
}

impl Default for MissionParams {
    fn default() -> Self {
        Self {
            goal_tolerance_m: 0.2,
            max_time_s: 0.0,
            max_tracking_error_m: 0.75,
            collision_lookahead_s: 0.3,
            safety_margin_m: 0.1,
            clear_free_cells: true,
            obstacles: Vec::new(),
            controller: ControllerKind::Tsk,
            scenario: Scenario::Nominal,
        }
    }
}

/// Odometry drift and its correction at known points, as in Example 2 (the `[localization]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LocalizationParams {
    /// Relative error of the right wheel's radius as the odometry assumes it (tyre wear; see
    /// `robot::encoder` for the sign). Default 0.0001. A difference between the two wheels turns
    /// into a heading drift of v * (difference) / track: 0.02 % at 0.3 m/s is 0.01 deg/s, and the
    /// lateral error grows with the square of the time: about 0.1 m after a minute, 1 m after three, which is why
    /// the position is corrected at known points.
    pub right_radius_error: f64,
    /// Relative error of the left wheel's radius. Default -0.0001.
    pub left_radius_error: f64,
    /// Relative error of the track width (scales every estimated turn). Default 0.002.
    pub track_error: f64,
    /// Known points where the position is corrected, m (the paper used four). Default: none; the
    /// built-in floor supplies its four.
    pub known_points: Vec<[f64; 2]>,
    /// Where no known points are given, correct the position every this many metres travelled
    /// instead (a stand-in for markers spread through the building); 0 disables it. Default 10.
    pub auto_spacing_m: f64,
    /// The correction happens when the robot comes within this distance of a known point (as a
    /// marker seen there would allow), m. Default 1.5.
    pub correction_radius_m: f64,
}

impl Default for LocalizationParams {
    fn default() -> Self {
        Self {
            right_radius_error: 0.0001,
            left_radius_error: -0.0001,
            track_error: 0.002,
            known_points: Vec::new(),
            auto_spacing_m: 10.0,
            correction_radius_m: 1.5,
        }
    }
}

/// Everything a mission needs.
#[derive(Debug, Clone)]
pub struct Mission {
    /// What the robot knows: the map.
    pub map: OccupancyGrid,
    /// What is really there (same size, resolution and origin), before `params.obstacles`.
    pub world: OccupancyGrid,
    /// Start pose [x, y, theta] (m, m, rad); `None` heading = along the first planned segment.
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
    /// Range sensor.
    pub sensor: SensorParams,
    /// Robot, controllers, simulation, scenario.
    pub track: TrackConfig,
}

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
#[derive(Debug, Clone)]
pub struct MissionResult {
    /// True if the robot ended within the goal tolerance.
    pub reached_goal: bool,
    /// Why the run ended.
    pub reason: String,
    /// Collision events (the disc starting to overlap an obstacle of the world).
    pub collisions: u32,
    /// Replans that changed the path (the first plan not counted).
    pub replans: u32,
    /// Distance travelled (ground truth), m.
    pub distance_m: f64,
    /// Mission time, s.
    pub time_s: f64,
    /// Final distance from the goal, m.
    pub final_goal_distance_m: f64,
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
    /// The whole run, one record per controller sample.
    pub log: Log,
    /// The world the robot moved in (map + obstacles).
    pub world: OccupancyGrid,
}

/// Errors that stop a mission before it starts (bad input).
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
    /// A bad parameter.
    #[error(transparent)]
    Invalid(#[from] crate::param::InvalidParam),
    /// A bad sensor parameter.
    #[error(transparent)]
    Sensor(#[from] crate::sense::SenseError),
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

/// Why and where the robot stopped early.
struct Stop {
    reason: String,
    t: f64,
    /// The estimated pose held from the stop on.
    hold: Pose,
}

impl Stop {
    fn new(reason: String, t: f64, hold: Pose) -> Self {
        Self { reason, t, hold }
    }
}

/// State of the trajectory being tracked.
struct Active {
    traj: SampledTrajectory,
    t0: f64,
    path: Vec<usize>,
}

/// Runs a mission to its end. `progress` is called now and then with (mission time, s).
///
/// # Errors
/// [`MissionError`] for bad input (start/goal off the map or in an obstacle, mismatched world,
/// bad parameters). A goal that becomes unreachable is not an error: the result says why.
pub fn run(m: &Mission, mut progress: impl FnMut(f64)) -> Result<MissionResult, MissionError> {
    validate(m)?;
    let mut world = m.world.clone();
    for s in &m.params.obstacles {
        s.paint(&mut world);
    }
    let mut belief = m.map.clone();
    let mut layer: CostLayer = crate::cost::build(&belief, &m.cost, m.unknown_blocked)?;
    let cell_of = |p: [f64; 2], what| {
        m.map.world_to_cell(p).ok_or(MissionError::OffMap { what, x: p[0], y: p[1] })
    };
    let (sc, gc) = (cell_of(m.start, "start")?, cell_of(m.goal, "goal")?);
    for (what, c, p) in [("start", sc, m.start), ("goal", gc, m.goal)] {
        if layer.costmap().is_blocked(m.map.index(c)) || world.get(c) != Occupancy::Free {
            return Err(MissionError::InObstacle { what, x: p[0], y: p[1] });
        }
    }
    let radius = m.track.robot.radius_m;
    let mut planner = DStarLite::new(layer.costmap().clone(), m.map.index(sc), m.map.index(gc))?;
    let t_plan = Instant::now();
    let found = planner.compute();
    let first_ms = t_plan.elapsed().as_secs_f64() * 1e3;
    let mut paths = Vec::new();
    let mut planning_ms = vec![first_ms];
    let centres = |p: &[usize]| cell_centres(&m.map, p);

    let mut track = m.track.clone();
    track.robot.encoder.right_radius_error = m.localization.right_radius_error;
    track.robot.encoder.left_radius_error = m.localization.left_radius_error;
    track.robot.encoder.track_error = m.localization.track_error;
    let first_path = if found { planner.path() } else { None };
    let heading = m.start_heading.unwrap_or_else(|| match &first_path {
        Some(p) if p.len() > 1 => {
            let pts = centres(&p[..2]);
            (pts[1][1] - m.start[1]).atan2(pts[1][0] - m.start[0])
        }
        _ => 0.0,
    });
    let start_pose = Pose::at(m.start, heading);
    let mut sim = Simulator::for_scenario(
        &track,
        m.params.controller,
        m.params.scenario,
        start_pose,
        f64::INFINITY,
    )?;
    let mut log = Log {
        controller: m.params.controller.name().to_string(),
        scenario: m.params.scenario.name().to_string(),
        trajectory: "mission".to_string(),
        dt_control: sim.dt(),
        limits: track.robot.limits,
        records: Vec::new(),
    };
    let mut result = MissionResult {
        reached_goal: false,
        reason: String::new(),
        collisions: 0,
        replans: 0,
        distance_m: 0.0,
        time_s: 0.0,
        final_goal_distance_m: f64::NAN,
        paths: Vec::new(),
        planning_ms: Vec::new(),
        corrections: Vec::new(),
        known_points: Vec::new(),
        discovered_obstacles: Vec::new(),
        metrics: Metrics::default(),
        log: Log::default(),
        world: OccupancyGrid::new(1, 1, 1.0, [0.0, 0.0], Occupancy::Free),
    };
    let Some(first_path) = first_path else {
        result.reason = "no path from start to goal on the map".into();
        result.planning_ms = planning_ms;
        result.final_goal_distance_m = dist(m.start, m.goal);
        result.world = world;
        return Ok(result);
    };
    paths.push(PlannedPath {
        t: 0.0,
        points: centres(&first_path),
        cost: planner.cost(),
        planning_ms: first_ms,
        expansions: planner.stats().expansions,
    });
    let mut active =
        Active { traj: build(m, &layer, &first_path, &sim)?, t0: 0.0, path: first_path };
    let max_time = if m.params.max_time_s > 0.0 {
        m.params.max_time_s
    } else {
        4.0 * active.traj.duration() + 120.0
    };
    let sensor = RangeSensor::new(m.sensor)?;
    let sense_every = ((1.0 / (m.sensor.rate_hz * sim.dt())).round() as u64).max(1);
    let known_points = m.localization.known_points.clone();
    let periodic = if known_points.is_empty() && m.localization.auto_spacing_m > 0.0 {
        Some(m.localization.auto_spacing_m)
    } else {
        None
    };
    let mut travelled_at_fix = 0.0;
    let mut fixes: Vec<[f64; 2]> = Vec::new();
    let mut armed = vec![true; known_points.len()];
    let mut in_contact = false;
    let mut stopped: Option<Stop> = None;
    let mut last_pos = start_pose.position();
    let mut k: u64 = 0;
    let mut settle_since: Option<f64> = None;

    loop {
        let t = sim.time();
        if k.is_multiple_of(50) {
            progress(t);
        }
        let truth = sim.true_pose();
        // Step 3: sense, update the map and D* Lite.
        if stopped.is_none() && k.is_multiple_of(sense_every) {
            let obs = sensor.observe(&world, truth);
            let mut changed: Vec<Cell> = Vec::new();
            for &c in &obs.occupied {
                if belief.get(c) != Occupancy::Occupied {
                    if belief.get(c) == Occupancy::Free {
                        result.discovered_obstacles.push(belief.cell_to_world(c));
                    }
                    belief.set(c, Occupancy::Occupied);
                    changed.push(c);
                }
            }
            if m.params.clear_free_cells {
                for &c in &obs.free {
                    if belief.get(c) != Occupancy::Free {
                        belief.set(c, Occupancy::Free);
                        changed.push(c);
                    }
                }
            }
            if !changed.is_empty() {
                let t_up = Instant::now();
                let levels = layer.apply_changes(&belief, &changed)?;
                if !levels.is_empty() {
                    planner.update_cells(&levels)?;
                    let est = sim.estimate();
                    let rc = belief
                        .world_to_cell(est.position())
                        .map(|c| belief.index(c))
                        .filter(|&i| !layer.costmap().is_blocked(i))
                        .unwrap_or(planner.start());
                    planner.move_start(rc)?;
                    let exp0 = planner.stats().expansions;
                    let ok = planner.compute();
                    let ms = t_up.elapsed().as_secs_f64() * 1e3;
                    planning_ms.push(ms);
                    match planner.path().filter(|_| ok) {
                        None => {
                            stopped = Some(Stop::new(
                                format!("goal unreachable: obstacles sensed at t = {t:.1} s close every way to the goal"),
                                t,
                                sim.estimate(),
                            ));
                        }
                        Some(p) => {
                            let blocked_now: Vec<[f64; 2]> = changed
                                .iter()
                                .filter(|c| belief.get(**c) == Occupancy::Occupied)
                                .map(|&c| belief.cell_to_world(c))
                                .collect();
                            let reach = radius
                                + belief.resolution() * std::f64::consts::FRAC_1_SQRT_2
                                + 0.05;
                            let too_close = trajectory_passes_near(&active, t, &blocked_now, reach);
                            if !same_route(&active.path, &p) || too_close {
                                result.replans += 1;
                                paths.push(PlannedPath {
                                    t,
                                    points: centres(&p),
                                    cost: planner.cost(),
                                    planning_ms: ms,
                                    expansions: planner.stats().expansions - exp0,
                                });
                                active =
                                    Active { traj: build(m, &layer, &p, &sim)?, t0: t, path: p };
                                sim.reference_restarted();
                            }
                        }
                    }
                }
            }
        }
        // Reference: the active trajectory, or a hold at the current estimate once stopped.
        let reference = if let Some(stop) = &stopped {
            let p = stop.hold;
            crate::traj::RefState { t, x: p.x, y: p.y, theta: p.theta, ..Default::default() }
        } else {
            active.traj.sample(t - active.t0)
        };
        let rec = sim.step_sample(&reference);
        let err = rec.posture_error[0].hypot(rec.posture_error[1]);
        log.records.push(rec);
        k += 1;
        let truth = sim.true_pose();
        let pos = truth.position();
        result.distance_m += dist(pos, last_pos);
        last_pos = pos;

        // Safety: collisions, imminent collisions, tracking error.
        let touching = disc_collides(&world, pos, radius);
        if touching && !in_contact {
            result.collisions += 1;
        }
        in_contact = touching;
        let v = sim.true_state().v;
        if stopped.is_none() && v > 0.0 {
            let ahead = [
                pos[0] + truth.theta.cos() * v * m.params.collision_lookahead_s,
                pos[1] + truth.theta.sin() * v * m.params.collision_lookahead_s,
            ];
            if !touching && clearance(&world, ahead, radius) < radius {
                stopped = Some(Stop::new(
                    format!("safety stop at t = {t:.1} s: collision imminent"),
                    t,
                    sim.estimate(),
                ));
            }
        }
        if stopped.is_none() && err > m.params.max_tracking_error_m {
            stopped = Some(Stop::new(
                format!(
                    "safety stop at t = {t:.1} s: tracking error {err:.2} m above {:.2} m",
                    m.params.max_tracking_error_m
                ),
                t,
                sim.estimate(),
            ));
        }
        // Localization: correct the odometry at known points (Example 2). The estimate was last
        // updated at the start of this sample, from the encoders read then; the next read adds
        // the motion since, so the correction is the true pose of that moment.
        let fix_pose = log.records.last().map_or(truth, |r| r.pose);
        for (i, kp) in known_points.iter().enumerate() {
            let d = dist(pos, *kp);
            if armed[i] && d < m.localization.correction_radius_m {
                sim.odometry_mut().correct(fix_pose);
                result.corrections.push((sim.time(), *kp));
                armed[i] = false;
            } else if d > 2.0 * m.localization.correction_radius_m {
                armed[i] = true;
            }
        }
        if let Some(spacing) = periodic {
            if result.distance_m - travelled_at_fix >= spacing {
                sim.odometry_mut().correct(fix_pose);
                result.corrections.push((sim.time(), pos));
                fixes.push(pos);
                travelled_at_fix = result.distance_m;
            }
        }
        // End conditions.
        let now = sim.time();
        let goal_d = dist(pos, m.goal);
        if stopped.is_none() && now - active.t0 >= active.traj.duration() {
            if goal_d <= m.params.goal_tolerance_m && v.abs() < 0.02 {
                result.reached_goal = true;
                result.reason = "reached the goal".into();
                break;
            }
            let since = *settle_since.get_or_insert(now);
            if now - since > 10.0 {
                result.reason = format!("trajectory ended {goal_d:.2} m from the goal");
                break;
            }
        }
        if let Some(stop) = &stopped {
            let at_rest = v.abs() < 0.01 && sim.true_state().omega.abs() < 0.01;
            if at_rest || now - stop.t > 15.0 {
                result.reason = stop.reason.clone();
                break;
            }
        }
        if now > max_time {
            result.reason =
                format!("time limit of {max_time:.0} s reached {goal_d:.2} m from the goal");
            break;
        }
    }
    result.known_points = if periodic.is_some() { fixes } else { known_points };
    result.time_s = sim.time();
    result.final_goal_distance_m = dist(last_pos, m.goal);
    result.metrics = Metrics::of(&log);
    result.log = log;
    result.paths = paths;
    result.planning_ms = planning_ms;
    result.world = world;
    Ok(result)
}

/// The trajectory along `path` from the robot's current estimated pose and velocity.
fn build(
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
fn cell_centres(map: &OccupancyGrid, path: &[usize]) -> Vec<[f64; 2]> {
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
        if last.is_some_and(|l| dist(l, q) < 0.05) {
            continue;
        }
        last = Some(q);
        if points.iter().any(|p| dist(*p, q) < reach) {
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

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn validate(m: &Mission) -> Result<(), MissionError> {
    let (a, b) = (&m.map, &m.world);
    if a.width() != b.width()
        || a.height() != b.height()
        || a.resolution() != b.resolution()
        || a.origin() != b.origin()
    {
        return Err(MissionError::WorldMismatch(describe(b), describe(a)));
    }
    for s in &m.params.obstacles {
        s.validate()?;
    }
    let p = &m.params;
    for (name, v) in [
        ("mission.goal_tolerance_m", p.goal_tolerance_m),
        ("mission.max_tracking_error_m", p.max_tracking_error_m),
        ("localization.correction_radius_m", m.localization.correction_radius_m),
    ] {
        crate::param::positive(name, v)?;
    }
    for (name, v) in [
        ("mission.max_time_s", p.max_time_s),
        ("mission.collision_lookahead_s", p.collision_lookahead_s),
        ("localization.auto_spacing_m", m.localization.auto_spacing_m),
    ] {
        crate::param::non_negative(name, v)?;
    }
    for kp in &m.localization.known_points {
        crate::param::each("localization.known_points", kp, f64::is_finite, "finite")?;
    }
    Ok(())
}
