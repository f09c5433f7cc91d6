//! Paths to trajectories (paper Sect. 4, last paragraphs, and Fig. 5): turn the planner's path
//! (cell centres, world metres) into a time-parameterized reference q_r(t), v_r(t), w_r(t).
//!
//! Two methods, chosen by [`PathToTrajectoryParams::method`]:
//!
//! - [`PathMethod::Paper`]: the paper's construction. Cell centres are joined by straight segments
//!   traversed at the desired constant speed, so a diagonal step (sqrt(2) cells) takes sqrt(2) times
//!   as long as a straight one and the whole path takes `length / speed`. The heading is the
//!   segment's and *jumps* at corners: w_r would be an impulse there. We keep the paper's timing
//!   exactly and represent the corner by the jump itself, `w_r = 0` on every segment (the sampled
//!   trajectory's interpolation turns the heading within one sample interval). Inserting turns in
//!   place instead would change the paper's timing, which is the point of its Fig. 5. The
//!   reference starts at the desired speed and drops to rest in the last sample interval.
//! - [`PathMethod::Smooth`] (default): line-of-sight shortcutting of the cell path (the robot's
//!   disc checked against the grid), corners rounded with clothoid pairs (curvature continuous)
//!   that stay in the free corridor, a velocity profile by a forward-backward pass under the
//!   robot's [`Limits`] and a lateral-acceleration limit, a turn in place at the start where the
//!   start heading requires it, and a smooth lead-in from a moving start (see
//!   [`from_path_with_initial_state`]).
//!
//! This module owns what both methods share: the parameters, the start state, the errors, the
//! entry points and the sample times. The methods live in private submodules that import from
//! here and never from each other: `paper` (the paper's method), `smooth` (the smooth method),
//! and the smooth method's parts `clearance` (disc-against-grid checks), `geometry` (lines, arcs,
//! clothoid corners) and `profile` (velocity profiles, turns in place).
//!
//! # References
//! Li et al. 2016, Sect. 4 and Fig. 5 (path to trajectory at a desired speed).

mod clearance;
mod geometry;
mod paper;
mod profile;
mod smooth;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::SampledTrajectory;
use crate::geom::Pose;
use crate::map::OccupancyGrid;
use crate::param::{non_negative, positive, require, InvalidParam};
use crate::robot::Limits;

/// How a path becomes a trajectory.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "kebab-case")]
pub enum PathMethod {
    /// The paper's: straight segments between cell centres at a constant speed (Fig. 5).
    Paper,
    /// Shortcut, clothoid-rounded path with a limit-respecting velocity profile.
    #[default]
    Smooth,
}

/// Parameters of the path-to-trajectory conversion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct PathToTrajectoryParams {
    /// Conversion method, `"paper"` or `"smooth"`. Default `"smooth"`.
    pub method: PathMethod,
    /// Desired speed, m/s: the paper's constant speed, the smooth method's cruise speed (both
    /// capped by `v_max`). Default: derived, 0.3 for the smooth method and 0.2 for the paper's
    /// ([`PathToTrajectoryParams::speed`]): the paper's corners are heading steps, which the
    /// robot follows about 1.7 s late, so its lateral error at a corner grows with the speed
    /// (0.55 m at 0.3 m/s, 0.33 m at 0.2 m/s on the built-in floor); at 0.2 m/s it stays within
    /// the 0.35 m between the band's centre line and the robot touching a wall.
    pub speed_mps: Option<f64>,
    /// Time between trajectory samples, s. Default 0.02.
    pub sample_dt_s: f64,
    /// Robot radius, m: the clearance the smoothed path keeps from every blocked cell. Default
    /// 0.25 (Pioneer 3-DX).
    pub robot_radius_m: f64,
    /// Shortcut the cell path by line of sight (smooth method). Default true.
    pub shortcut: bool,
    /// Extra clearance a shortcut keeps beyond the robot radius, m, leaving room for the corner
    /// rounding to cut inwards. Default: derived, 0.05 ([`DEFAULT_SHORTCUT_MARGIN_M`]); in a
    /// navigation mission with band costs at least `cost.band_min_m - robot_radius_m`, so that
    /// shortcuts keep the clearance the band keeps.
    pub shortcut_margin_m: Option<f64>,
    /// Largest distance from a corner at which its rounding may begin, m (smooth method; larger is
    /// smoother and faster, and cuts the corner more). Default 1.0.
    pub corner_tangent_max_m: f64,
    /// Lateral acceleration limit v_r w_r, m/s^2 (smooth method). Default 0.5.
    pub lateral_accel_max_mps2: f64,
    /// Fraction of each robot limit (v, w, a, alpha) the reference may use; the rest is headroom
    /// for the tracking controller's corrections. In (0, 1]. Default 0.9.
    pub limit_fraction: f64,
    /// Arc-length step of the velocity profile, m. Default 0.01.
    pub profile_ds_m: f64,
}

impl Default for PathToTrajectoryParams {
    fn default() -> Self {
        Self {
            method: PathMethod::Smooth,
            speed_mps: None,
            sample_dt_s: 0.02,
            robot_radius_m: 0.25,
            shortcut: true,
            shortcut_margin_m: None,
            corner_tangent_max_m: 1.0,
            lateral_accel_max_mps2: 0.5,
            limit_fraction: 0.9,
            profile_ds_m: 0.01,
        }
    }
}

/// The shortcut margin when none is set, m.
pub const DEFAULT_SHORTCUT_MARGIN_M: f64 = 0.05;
/// The smooth method's cruise speed when none is set, m/s.
pub const DEFAULT_SMOOTH_SPEED_MPS: f64 = 0.3;
/// The paper method's constant speed when none is set, m/s (see `speed_mps`).
pub const DEFAULT_PAPER_SPEED_MPS: f64 = 0.2;

impl PathToTrajectoryParams {
    /// The desired speed in force, m/s: the one set, else the method's default
    /// ([`DEFAULT_SMOOTH_SPEED_MPS`], [`DEFAULT_PAPER_SPEED_MPS`]).
    pub fn speed(&self) -> f64 {
        self.speed_mps.unwrap_or(match self.method {
            PathMethod::Smooth => DEFAULT_SMOOTH_SPEED_MPS,
            PathMethod::Paper => DEFAULT_PAPER_SPEED_MPS,
        })
    }

    /// The shortcut margin in force, m: the one set, else [`DEFAULT_SHORTCUT_MARGIN_M`].
    pub fn shortcut_margin(&self) -> f64 {
        self.shortcut_margin_m.unwrap_or(DEFAULT_SHORTCUT_MARGIN_M)
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first offending field (as in the `[trajectory]` table).
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("trajectory.speed_mps", self.speed())?;
        positive("trajectory.sample_dt_s", self.sample_dt_s)?;
        positive("trajectory.corner_tangent_max_m", self.corner_tangent_max_m)?;
        positive("trajectory.lateral_accel_max_mps2", self.lateral_accel_max_mps2)?;
        positive("trajectory.profile_ds_m", self.profile_ds_m)?;
        non_negative("trajectory.robot_radius_m", self.robot_radius_m)?;
        non_negative("trajectory.shortcut_margin_m", self.shortcut_margin())?;
        let f = self.limit_fraction;
        require(f > 0.0 && f <= 1.0, "trajectory.limit_fraction", f, "in (0, 1]")
    }
}

/// The robot's state where a trajectory starts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StartState {
    /// Pose: m, m, rad.
    pub pose: Pose,
    /// Linear speed, m/s (negative values count as 0: the smooth reference never reverses).
    pub v: f64,
    /// Angular speed, rad/s.
    pub omega: f64,
}

/// Errors of the path-to-trajectory conversion.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PathError {
    /// The path has no point.
    #[error("path is empty")]
    EmptyPath,
    /// A path point is NaN or infinite.
    #[error("path point {index} is not finite")]
    NonFinitePoint {
        /// Index of the point in the path.
        index: usize,
    },
    /// The start pose or velocity is NaN or infinite.
    #[error("start state is not finite")]
    NonFiniteStart,
    /// A conversion parameter or a robot limit is out of range.
    #[error(transparent)]
    Invalid(#[from] InvalidParam),
    /// The trajectory would need more samples than allowed.
    #[error("trajectory would need {samples} samples (more than {max}); raise sample_dt_s")]
    TooManySamples {
        /// Samples needed.
        samples: usize,
        /// The maximum.
        max: usize,
    },
}

/// Most samples a converted trajectory may have.
pub const MAX_SAMPLES: usize = 20_000_000;

/// Converts a path to a trajectory starting at rest at the path's first point with heading
/// `start_heading` (rad).
///
/// `path` lists world points (m), normally the planner's cell centres from the robot's cell to
/// the goal; `grid` is the map they were planned on (blocked and unknown cells, and the outside,
/// are kept `robot_radius_m` away by the smooth method).
///
/// # Errors
/// [`PathError`] for an empty or non-finite path, a non-finite heading, invalid limits or
/// parameters.
///
/// # Examples
/// ```
/// use wmr_nav::map::{Occupancy, OccupancyGrid};
/// use wmr_nav::robot::Limits;
/// use wmr_nav::traj::path::{from_path, PathMethod, PathToTrajectoryParams};
/// use wmr_nav::traj::Trajectory;
///
/// let grid = OccupancyGrid::new(20, 20, 0.1, [0.0, 0.0], Occupancy::Free);
/// let path = [[0.55, 0.55], [0.65, 0.55], [0.75, 0.65]];
/// let params = PathToTrajectoryParams { method: PathMethod::Paper, ..Default::default() };
/// let tr = from_path(&path, &grid, 0.0, &Limits::default(), &params)?;
/// let expected = (0.1 + 0.1 * 2f64.sqrt()) / 0.2;
/// assert!((tr.duration() - expected).abs() < 1e-9);
/// # Ok::<(), wmr_nav::traj::path::PathError>(())
/// ```
pub fn from_path(
    path: &[[f64; 2]],
    grid: &OccupancyGrid,
    start_heading: f64,
    limits: &Limits,
    params: &PathToTrajectoryParams,
) -> Result<SampledTrajectory, PathError> {
    let p0 = path.first().ok_or(PathError::EmptyPath)?;
    let start = StartState { pose: Pose::at(*p0, start_heading), v: 0.0, omega: 0.0 };
    from_path_with_initial_state(path, grid, &start, limits, params)
}

/// Converts a path to a trajectory starting from the robot's current pose and velocity, so a
/// trajectory rebuilt after a replan continues the old reference without a jump.
///
/// Smooth method: the trajectory starts exactly at `start` (pose, `v`, `omega`). At rest it turns
/// in place towards the path first. When moving, it relaxes the current curvature `omega / v` to
/// zero along a short clothoid, runs straight on and joins the (shortcut) path through a rounded
/// corner; if no such lead-in fits the limits, it brakes along its current arc, turns in place and
/// starts again from rest. The path's first point (the robot's cell centre) is kept only if the
/// line-of-sight shortcut does not skip it.
///
/// Paper method: the start state is ignored (the paper's reference starts at the first cell
/// centre, heading along the first segment, at the desired speed).
///
/// # Errors
/// As [`from_path`], and [`PathError::NonFiniteStart`].
pub fn from_path_with_initial_state(
    path: &[[f64; 2]],
    grid: &OccupancyGrid,
    start: &StartState,
    limits: &Limits,
    params: &PathToTrajectoryParams,
) -> Result<SampledTrajectory, PathError> {
    if path.is_empty() {
        return Err(PathError::EmptyPath);
    }
    if let Some(index) = path.iter().position(|p| !(p[0].is_finite() && p[1].is_finite())) {
        return Err(PathError::NonFinitePoint { index });
    }
    if !(start.pose.is_finite() && start.v.is_finite() && start.omega.is_finite()) {
        return Err(PathError::NonFiniteStart);
    }
    limits.validate()?;
    params.validate()?;
    let samples = match params.method {
        PathMethod::Paper => paper::samples(path, limits, params)?,
        PathMethod::Smooth => smooth::samples(path, grid, start, limits, params)?,
    };
    // Samples are finite with increasing times by construction; `new` only fails otherwise.
    SampledTrajectory::new(samples).ok_or_else(|| {
        let dt = params.sample_dt_s;
        let rule = "large enough for increasing sample times";
        PathError::Invalid(InvalidParam::new("trajectory.sample_dt_s", dt, rule))
    })
}

/// Sample times `0, dt, 2 dt, ...` up to `total`, which is always the last.
pub(crate) fn sample_times(total: f64, dt: f64) -> Result<Vec<f64>, PathError> {
    let n = (total / dt).floor();
    if !(n.is_finite() && n < MAX_SAMPLES as f64) {
        let samples = if n.is_finite() { n as usize } else { usize::MAX };
        return Err(PathError::TooManySamples { samples, max: MAX_SAMPLES });
    }
    let n = n as usize;
    let mut ts: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
    while ts.len() > 1 && total - ts[ts.len() - 1] < 1e-9 {
        ts.pop();
    }
    if total > 0.0 || ts.is_empty() {
        ts.push(total);
    }
    ts.dedup();
    Ok(ts)
}
