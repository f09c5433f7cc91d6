//! The viewer's data format: what the page reads, from the server's event stream or from the
//! report's embedded replay. Every message is one JSON object with a `kind`:
//!
//! - `header`: the run's map ([`MapData`]), start, goal, the obstacles the world holds from the
//!   start, the controller, scenario and plant, the controller period and the sensor's bearings
//!   ([`RunHeader`]);
//! - `sample`: one controller sample ([`SampleFrame`]): true pose, estimate, reference,
//!   velocities, posture error, adaptive parameters, and the scan's ranges when one was taken;
//! - the mission's own events as [`wmr_nav::mission::Event`] serialises them (`planned`,
//!   `replanned`, `cells_sensed`, `trajectory_rebuilt`, `odometry_corrected`, `collision`,
//!   `safety_stop`, `resumed`, `finished` with the summary);
//! - `obstacle_added`: an obstacle dropped into the world during the run ([`ObstacleAdded`]).
//!
//! Grids travel as base64 of one byte per cell, row 0 (the top row) first: occupancy 0 free,
//! 1 occupied, 2 unknown; cost levels 0-255 with the penalty of each level in `penalties` (cell
//! lengths, `null` for lethal). A scan's ranges are one byte per beam, `q / 250 * range_m` metres
//! (2 cm steps for a 5 m sensor; 250 = no return within range). Lengths are in metres, angles in
//! radians, rounded to 0.1 mm and 0.1 mrad.

use base64::engine::general_purpose::STANDARD;
use base64::Engine;
use serde::Serialize;
use wmr_nav::cost::{CostError, CostParams};
use wmr_nav::geom::Pose;
use wmr_nav::mission::{Mission, Shape, Site};
use wmr_nav::sense::{RangeSensor, Reading};
use wmr_nav::sim::SampleRecord;

/// Quantisation of the scan's ranges: a byte `q` is `q / RANGE_STEPS * range_m`.
pub const RANGE_STEPS: f64 = 250.0;

/// A map as the viewer draws it and lets a person pick start and goal on it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapData {
    /// The map's name (`builtin:floor`, or the file as given).
    pub name: String,
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Cell edge, m.
    pub resolution: f64,
    /// World position of the lower-left corner, m.
    pub origin: [f64; 2],
    /// Occupancy, base64, one byte per cell (0 free, 1 occupied, 2 unknown), row 0 = top first.
    pub cells: String,
    /// The mission's cost layer: levels, base64, one byte per cell, same order.
    pub cost: String,
    /// Penalty of each level, cell lengths; `null` = lethal.
    pub penalties: Vec<Option<f64>>,
    /// The map's own start and goal, if it has them, m.
    pub start: Option<[f64; 2]>,
    /// See `start`.
    pub goal: Option<[f64; 2]>,
    /// Where the odometry is corrected, m.
    pub known_points: Vec<[f64; 2]>,
    /// The obstacles of the map's Example 2 (offered to the page), m.
    pub example_obstacles: Vec<Shape>,
}

impl MapData {
    /// The map of `site` with the cost layer a mission with `cost` would plan on.
    ///
    /// # Errors
    /// [`CostError`] if the cost layer cannot be built.
    pub fn new(
        name: &str,
        site: &Site,
        cost: &CostParams,
        unknown_blocked: bool,
    ) -> Result<Self, CostError> {
        let map = &site.map;
        let layer = wmr_nav::cost::build(map, cost, unknown_blocked)?;
        let cells: Vec<u8> = map.cells().iter().map(|&c| c as u8).collect();
        let table = layer.costmap().table();
        Ok(Self {
            name: name.to_string(),
            width: map.width(),
            height: map.height(),
            resolution: map.resolution(),
            origin: map.origin(),
            cells: STANDARD.encode(&cells),
            cost: STANDARD.encode(layer.costmap().levels()),
            penalties: table.iter().map(|&p| p.is_finite().then_some(round(p))).collect(),
            start: site.start,
            goal: site.goal,
            known_points: site.known_points.clone(),
            example_obstacles: site.example_obstacles.clone(),
        })
    }

    /// The map a mission runs on (its map, cost layer and known points).
    ///
    /// # Errors
    /// [`CostError`] if the cost layer cannot be built.
    pub fn of_mission(name: &str, m: &Mission) -> Result<Self, CostError> {
        let site = Site {
            map: m.map.clone(),
            start: Some(m.start),
            goal: Some(m.goal),
            known_points: m.localization.known_points.clone().unwrap_or_default(),
            example_obstacles: Vec::new(),
        };
        Self::new(name, &site, &m.cost, m.unknown_blocked)
    }
}

/// The sensor as the viewer needs it to draw the rays.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensorData {
    /// Maximum range, m.
    pub range_m: f64,
    /// Beam bearings in the robot frame, rad, in the order of a scan's ranges.
    pub bearings: Vec<f64>,
}

/// The first message of a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunHeader {
    /// Always `header`.
    pub kind: &'static str,
    /// A title for the run (the map and controller, or the report's caption).
    pub title: String,
    /// The map and cost layer the robot starts with.
    pub map: MapData,
    /// Start, m.
    pub start: [f64; 2],
    /// Goal, m.
    pub goal: [f64; 2],
    /// Goal tolerance, m.
    pub goal_tolerance_m: f64,
    /// Obstacles in the world from the start that the map does not show.
    pub obstacles: Vec<Shape>,
    /// Dynamic controller.
    pub controller: &'static str,
    /// Plant scenario.
    pub scenario: &'static str,
    /// Plant model.
    pub plant: &'static str,
    /// Controller period, s.
    pub dt: f64,
    /// The robot's radius, m.
    pub robot_radius_m: f64,
    /// The range sensor.
    pub sensor: SensorData,
    /// Speed-up over real time of a live run (`None`: as fast as possible, or a replay).
    pub speedup: Option<f64>,
}

impl RunHeader {
    /// The header of a run of `m`, its map named `map_name`.
    ///
    /// # Errors
    /// [`CostError`] if the cost layer cannot be built (a sensor that cannot be built gives no
    /// bearings rather than an error: the mission itself refuses it when it starts).
    pub fn new(title: &str, map_name: &str, m: &Mission) -> Result<Self, CostError> {
        let bearings = RangeSensor::new(m.sensor).map(|s| s.bearings().to_vec());
        Ok(Self {
            kind: "header",
            title: title.to_string(),
            map: MapData::of_mission(map_name, m)?,
            start: m.start,
            goal: m.goal,
            goal_tolerance_m: m.params.goal_tolerance_m,
            obstacles: m.params.obstacles.clone(),
            controller: m.params.controller.name(),
            scenario: m.params.scenario.name(),
            plant: m.track.plant.model.name(),
            dt: m.track.sim.dt_control,
            robot_radius_m: m.track.robot.radius_m,
            sensor: SensorData {
                range_m: m.sensor.range_m,
                bearings: bearings.unwrap_or_default().into_iter().map(round).collect(),
            },
            speedup: None,
        })
    }
}

/// One controller sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleFrame {
    /// Always `sample`.
    pub kind: &'static str,
    /// Time, s.
    pub t: f64,
    /// True pose [x, y, theta] (evaluation only: the robot never sees it).
    pub pose: [f64; 3],
    /// The odometry's estimate.
    pub est: [f64; 3],
    /// The reference.
    pub r#ref: [f64; 3],
    /// True velocities [v, w], m/s, rad/s.
    pub v: [f64; 2],
    /// Reference velocities.
    pub v_ref: [f64; 2],
    /// The command sent [v_d, w_d].
    pub v_d: [f64; 2],
    /// Posture error (3) the controller used, robot frame [e1, e2, e3].
    pub e: [f64; 3],
    /// Position error, truth against the reference, m.
    pub err: f64,
    /// TSK's blended adaptive estimates [A11, A12, A21, A22, B11, B12, B21, B22], if any.
    pub adaptive: Option<[f64; 8]>,
    /// The command was saturated.
    pub sat: bool,
    /// The scan taken at this sample, ranges as base64 bytes (see the module docs).
    pub scan: Option<String>,
}

impl SampleFrame {
    /// The frame of `rec`, with the scan's `readings` if one was taken (`range_m` the sensor's
    /// maximum range).
    pub fn new(rec: &SampleRecord, readings: Option<&[Reading]>, range_m: f64) -> Self {
        let scan = readings.map(|rs| {
            let q: Vec<u8> = rs
                .iter()
                .map(|r| (r.range / range_m * RANGE_STEPS).round().clamp(0.0, RANGE_STEPS) as u8)
                .collect();
            STANDARD.encode(q)
        });
        Self {
            kind: "sample",
            t: round(rec.t),
            pose: pose(rec.pose),
            est: pose(rec.est_pose),
            r#ref: pose(rec.ref_pose),
            v: rec.vel.map(round),
            v_ref: rec.ref_vel.map(round),
            v_d: rec.v_d.map(round),
            e: rec.posture_error.map(round),
            err: round(rec.position_error()),
            adaptive: rec.adaptive.map(|a| a.map(|x| round_sig(x, 6))),
            sat: rec.saturated,
            scan,
        }
    }
}

/// An obstacle dropped into the world during a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObstacleAdded {
    /// Always `obstacle_added`.
    pub kind: &'static str,
    /// Mission time, s.
    pub t: f64,
    /// The shape, m.
    pub shape: Shape,
}

impl ObstacleAdded {
    /// The message for `shape` dropped at `t`.
    pub fn new(t: f64, shape: Shape) -> Self {
        Self { kind: "obstacle_added", t, shape }
    }
}

fn pose(p: Pose) -> [f64; 3] {
    [round(p.x), round(p.y), round(p.theta)]
}

/// Rounded to 1e-4 (0.1 mm, 0.1 mrad): the viewer draws, it does not compute.
fn round(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

/// Rounded to `sig` significant digits.
fn round_sig(x: f64, sig: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(sig - 1 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use wmr_nav::config::Config;
    use wmr_nav::map::{Occupancy, OccupancyGrid};
    use wmr_nav::mission::mission_cost;

    #[test]
    fn a_map_travels_as_one_byte_per_cell_top_row_first() {
        let mut g = OccupancyGrid::new(3, 2, 0.5, [1.0, 2.0], Occupancy::Free);
        g.set(wmr_nav::map::Cell::new(2, 0), Occupancy::Occupied);
        g.set(wmr_nav::map::Cell::new(0, 1), Occupancy::Unknown);
        let c = Config::default();
        let cost = mission_cost(&c.cost, c.mission.safety_margin_m);
        let d = MapData::new("t", &Site::new(g), &cost, true).unwrap();
        assert_eq!(STANDARD.decode(&d.cells).unwrap(), vec![0, 0, 1, 2, 0, 0]);
        let levels = STANDARD.decode(&d.cost).unwrap();
        assert_eq!(levels.len(), 6);
        assert_eq!(levels[2], wmr_nav::cost::LETHAL);
        assert_eq!(d.penalties.len(), 256);
        assert_eq!(d.penalties[255], None, "lethal has no finite penalty");
        assert_eq!(d.penalties[0], Some(0.0));
    }

    #[test]
    fn ranges_are_quantised_to_the_sensor_range() {
        let rec = SampleRecord::default();
        let rs = [
            Reading { bearing: 0.0, range: 5.0 },
            Reading { bearing: 0.1, range: 1.01 },
            Reading { bearing: 0.2, range: 0.0 },
        ];
        let f = SampleFrame::new(&rec, Some(&rs), 5.0);
        let q = STANDARD.decode(f.scan.unwrap()).unwrap();
        assert_eq!(q, vec![250, 51, 0], "1.01 m is 50.5 steps of 2 cm, rounded up");
        let json = serde_json::to_value(SampleFrame::new(&rec, None, 5.0)).unwrap();
        assert_eq!(json["kind"], "sample");
        assert!(json["ref"].is_array(), "the reference is named `ref`");
        assert!(json["scan"].is_null());
    }

    #[test]
    fn rounding() {
        assert_eq!(round(1.234_56), 1.2346);
        assert_eq!(round_sig(123_456.7, 3), 123_000.0);
        assert_eq!(round_sig(-0.000_123_456, 2), -0.000_12);
    }
}
