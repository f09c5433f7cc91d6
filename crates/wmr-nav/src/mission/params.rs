//! The mission's tables: [`MissionParams`] (`[mission]`) and [`LocalizationParams`]
//! (`[localization]`).

use super::obstacles::Shape;
use crate::control::ControllerKind;
use crate::param::{each, non_negative, positive, require, InvalidParam};
use crate::sim::Scenario;
use serde::{Deserialize, Serialize};

/// Settings of the mission (the `[mission]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct MissionParams {
    /// Distance from the goal at which it counts as reached, m. Default 0.2.
    pub goal_tolerance_m: f64,
    /// Speed below which the robot counts as having stopped at the goal, m/s. Default 0.02.
    pub goal_speed_mps: f64,
    /// Give up after this long, s; default 0 = automatic (`auto_time_factor` times the first
    /// trajectory's duration, plus `auto_time_extra_s`).
    pub max_time_s: f64,
    /// Automatic time limit: factor on the first trajectory's duration. Default 4.
    pub auto_time_factor: f64,
    /// Automatic time limit: time added to the scaled duration, s. Default 120.
    pub auto_time_extra_s: f64,
    /// Once the trajectory has ended away from the goal, how long the robot may still settle
    /// before the mission ends, s. Default 10.
    pub settle_time_s: f64,
    /// Safety stop when the estimated position is further than this from the reference, m.
    /// Default 0.75.
    pub max_tracking_error_m: f64,
    /// Safety stop when the latest scan shows an obstacle in the area the robot's disc sweeps
    /// along the arc of its measured speed and turn rate before it can stop: for this reaction
    /// time plus one scan period, then braking at `braking_decel_mps2` (v (t + t_scan) + v^2 /
    /// (2 a)), s. Default 0.3.
    pub collision_lookahead_s: f64,
    /// The deceleration the scan stop assumes the robot brakes at, m/s^2, until its own stops
    /// show a slower one (it then uses what it measured, down to a quarter of this). Default
    /// 0.2, below the slowest of the loaded robot's stops measured by
    /// `tests/it/mission_braking.rs` (the `all` plant with its payload on, every controller,
    /// from 0.3 to 0.6 m/s: 0.235 m/s^2 for tsk from 0.59 m/s, 0.26-0.41 otherwise), as a
    /// safety field is sized from the machine's measured stopping distance; the 0.3 of
    /// `[robot.limits] a_max`, at which the reference brakes, was too much for it.
    pub braking_decel_mps2: f64,
    /// After a stop the mission ends once the robot is at rest (speed below this, m/s, and turn
    /// rate below this, rad/s). Default 0.01.
    pub rest_speed: f64,
    /// After a stop the mission ends at the latest this long after it, s. Default 15.
    pub stop_timeout_s: f64,
    /// After a scan stop (collision imminent), once at rest, the robot draws its latest scan into
    /// its map, replans from its estimate and sets out again, as a navigation stack's recovery
    /// does; at most this many times in a row, after which a scan stop ends it (the count starts
    /// again once the robot has driven `resume_progress_m` since its last resume, as a
    /// navigation stack's recovery count resets on progress). 0: every scan stop ends the
    /// mission. A bumper or tracking-error stop always ends it. Default 3.
    pub safety_resumes: u32,
    /// Distance driven (by the estimate) after a resume that counts as progress and starts the
    /// count of `safety_resumes` again, m. Default 1.
    pub resume_progress_m: f64,
    /// Clearance kept beyond the robot radius when planning with the band layer (whose cells
    /// closer than radius + margin to an obstacle become lethal), m. It must cover the tracking
    /// error plus the estimate's error plus the cells' half diagonal: with 0.1, TSK grazed a door
    /// frame at the end of Example 2 on willow-full (the true disc 7 cm off the path in an
    /// S-turn: 4.7 cm of lateral tracking error, 2.6 cm of estimate error). Default 0.15.
    pub safety_margin_m: f64,
    /// A route that continues the old one is kept unless a newly sensed obstacle lies within the
    /// robot radius plus half a cell diagonal plus this margin of the rest of the trajectory, m.
    /// Default 0.05.
    pub replan_reach_margin_m: f64,
    /// Let sensed free cells clear unknown cells and obstacles the robot itself sensed earlier
    /// (and so open shorter ways). Default true.
    pub clear_free_cells: bool,
    /// With `clear_free_cells`, let sensed free cells also clear the map's own obstacles.
    /// Default false: scans are drawn through the drifting estimate, so a wall of the map seen a
    /// little off would otherwise be erased and the planner would route through it.
    pub clear_map_cells: bool,
    /// An obstacle cell is cleared only after this many scans in a row saw it free with no return
    /// in it (hysteresis: seen through a drifting estimate, the rays beside an obstacle cross its
    /// cells). Default 3.
    pub clear_after_scans: u32,
    /// A scan return that ends within this distance of an obstacle the robot's map already shows
    /// is taken as that obstacle, seen through the drifting estimate, and adds no cell, m.
    /// Default 0.2 (a few centimetres of position error and a few milliradians of heading error
    /// over a 5 m beam).
    pub registration_tolerance_m: f64,
    /// The robot's own bound on its odometry error per metre driven since the last position fix;
    /// the registration tolerance grows by it, as its estimate grows uncertain. Default 0.02.
    pub odometry_error_per_m: f64,
    /// The registration tolerance grows no further than this, m. Default 0.6.
    pub registration_tolerance_max_m: f64,
    /// Obstacles the map does not show, added to the world (`[[mission.obstacles]]`, with
    /// `shape = "rect"` and x0, y0, x1, y1, or `shape = "circle"` and x, y, r; metres).
    pub obstacles: Vec<Shape>,
    /// Dynamic controller: `kinematic`, `inverse-dynamics` or `tsk`. Default `tsk`.
    pub controller: ControllerKind,
    /// Scenario of the plant (parameter mismatch, payload, disturbances, noise). Default
    /// `nominal`.
    pub scenario: Scenario,
}

impl Default for MissionParams {
    fn default() -> Self {
        Self {
            goal_tolerance_m: 0.2,
            goal_speed_mps: 0.02,
            max_time_s: 0.0,
            auto_time_factor: 4.0,
            auto_time_extra_s: 120.0,
            settle_time_s: 10.0,
            max_tracking_error_m: 0.75,
            collision_lookahead_s: 0.3,
            braking_decel_mps2: 0.2,
            rest_speed: 0.01,
            stop_timeout_s: 15.0,
            safety_resumes: 3,
            resume_progress_m: 1.0,
            safety_margin_m: 0.15,
            replan_reach_margin_m: 0.05,
            clear_free_cells: true,
            clear_map_cells: false,
            clear_after_scans: 3,
            registration_tolerance_m: 0.2,
            odometry_error_per_m: 0.02,
            registration_tolerance_max_m: 0.6,
            obstacles: Vec::new(),
            controller: ControllerKind::Tsk,
            scenario: Scenario::Nominal,
        }
    }
}

impl MissionParams {
    /// Checks every value.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first bad key and the rule it broke.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        for s in &self.obstacles {
            s.validate()?;
        }
        positive("mission.goal_tolerance_m", self.goal_tolerance_m)?;
        positive("mission.max_tracking_error_m", self.max_tracking_error_m)?;
        positive("mission.auto_time_factor", self.auto_time_factor)?;
        positive("mission.braking_decel_mps2", self.braking_decel_mps2)?;
        for (name, v) in [
            ("mission.goal_speed_mps", self.goal_speed_mps),
            ("mission.max_time_s", self.max_time_s),
            ("mission.auto_time_extra_s", self.auto_time_extra_s),
            ("mission.settle_time_s", self.settle_time_s),
            ("mission.collision_lookahead_s", self.collision_lookahead_s),
            ("mission.rest_speed", self.rest_speed),
            ("mission.stop_timeout_s", self.stop_timeout_s),
            ("mission.resume_progress_m", self.resume_progress_m),
            ("mission.safety_margin_m", self.safety_margin_m),
            ("mission.replan_reach_margin_m", self.replan_reach_margin_m),
            ("mission.registration_tolerance_m", self.registration_tolerance_m),
            ("mission.odometry_error_per_m", self.odometry_error_per_m),
            ("mission.registration_tolerance_max_m", self.registration_tolerance_max_m),
        ] {
            non_negative(name, v)?;
        }
        Ok(())
    }
}

/// Odometry drift and its correction at known points, as in Example 2 (the `[localization]` table).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct LocalizationParams {
    /// Relative error of the right wheel's radius as the odometry assumes it (tyre wear; see
    /// `robot::encoder` for the sign). Default 0.0001. A difference between the two wheels turns
    /// into a heading drift of v * (difference) / track: 0.02 % at 0.3 m/s is 0.01 deg/s, and the
    /// lateral error grows with the square of the time: about 0.1 m after a minute, 1 m after
    /// three, which is why the position is corrected at known points.
    pub right_radius_error: f64,
    /// Relative error of the left wheel's radius. Default -0.0001.
    pub left_radius_error: f64,
    /// Relative error of the track width (scales every estimated turn). Default 0.002.
    pub track_error: f64,
    /// Known points where the position is corrected, m (the paper used four). Default: derived,
    /// the map's own (the built-in floor's four along its default route:
    /// `map::floor::FLOOR_KNOWN_POINTS`), none on other maps.
    pub known_points: Option<Vec<[f64; 2]>>,
    /// Where no known points are given, correct the position every this many metres travelled
    /// instead (a stand-in for markers spread through the building); 0 disables it. Default 10.
    pub auto_spacing_m: f64,
    /// The correction happens when the robot comes within this distance of a known point (as a
    /// marker seen there would allow), m. Default 1.5.
    pub correction_radius_m: f64,
    /// A known point can correct the position again once the robot has been further than this
    /// many correction radii from it. Default 2.
    pub rearm_factor: f64,
}

impl Default for LocalizationParams {
    fn default() -> Self {
        Self {
            right_radius_error: 0.0001,
            left_radius_error: -0.0001,
            track_error: 0.002,
            known_points: None,
            auto_spacing_m: 10.0,
            correction_radius_m: 1.5,
            rearm_factor: 2.0,
        }
    }
}

impl LocalizationParams {
    /// Checks every value.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first bad key and the rule it broke.
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("localization.correction_radius_m", self.correction_radius_m)?;
        let f = self.rearm_factor;
        require(f.is_finite() && f >= 1.0, "localization.rearm_factor", f, "finite and >= 1")?;
        non_negative("localization.auto_spacing_m", self.auto_spacing_m)?;
        for kp in self.known_points.iter().flatten() {
            each("localization.known_points", kp, f64::is_finite, "finite")?;
        }
        Ok(())
    }
}
