//! A range sensor on the robot: a 2D laser or a ring of sonars, ray-cast on the world grid.
//!
//! A sensor has `beams` at fixed bearings in the robot frame, mounted at the robot's centre. A
//! laser beam is one ray. A sonar beam is a cone of `beam_width_deg`, sampled by
//! `rays_per_beam` rays; it reports the *nearest* echo in the cone, as a sonar does. Each scan
//! gives one range per beam; the cells it saw are, per ray, every cell crossed before the beam's
//! range (free) and the cell hit at that range (occupied). Blocked and unknown world cells stop
//! rays (the real world has no unknown).
//!
//! Optional Gaussian range noise (off by default) perturbs the reported ranges only; it is a
//! pure function of the seed, the pose and the beam, so a run is reproducible. The observed cells
//! always follow the ray-traced geometry.
//!
//! Defaults: laser 240 degrees, 181 beams, 5 m, 10 Hz (a SICK-/Hokuyo-class scanner); sonar ring:
//! the Pioneer 3-DX's 16 sonars (two arrays of 8, at bearings +-10, +-30, +-50, +-90 degrees in
//! front and +-130, +-150, +-170, +-90 behind, as in ARIA's `p3dx.p`), 15-degree cones, 5 m,
//! 10 Hz.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::raycast::{cast_ray, trace_ray, RayEnd};
use crate::geom::{wrap_angle, Pose};
use crate::map::{Cell, Occupancy, OccupancyGrid};
use crate::param::{non_negative, positive, require, InvalidParam};
use crate::rng::splitmix64;

/// Which sensor.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "kebab-case")]
pub enum SensorKind {
    /// A scanning laser range finder: thin beams over a field of view.
    #[default]
    Laser,
    /// A ring of sonars with wide cones.
    SonarRing,
}

/// Parameters of the range sensor. Fields left unset take the kind's default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct SensorParams {
    /// `"laser"` or `"sonar-ring"`. Default `"laser"`.
    pub kind: SensorKind,
    /// Maximum range, m. Default 5.0.
    pub range_m: f64,
    /// Field of view, degrees, centred on the robot's heading. Default: laser 240, sonar ring 360.
    pub fov_deg: Option<f64>,
    /// Number of beams. Default: laser 181 (evenly over the field of view), sonar ring 16 (the
    /// Pioneer 3-DX's bearings; setting `beams` or `fov_deg` spreads them evenly instead).
    pub beams: Option<usize>,
    /// Cone width of one beam, degrees. Default: laser 0 (one ray), sonar ring 15.
    pub beam_width_deg: Option<f64>,
    /// Rays sampling a cone of non-zero width. Default 5.
    pub rays_per_beam: usize,
    /// Scans per second, Hz. Default 10.
    pub rate_hz: f64,
    /// Standard deviation of the range noise, m. Default 0 (none).
    pub noise_std_m: f64,
    /// Seed of the range noise. Default 0.
    pub seed: u64,
}

impl Default for SensorParams {
    fn default() -> Self {
        Self {
            kind: SensorKind::Laser,
            range_m: 5.0,
            fov_deg: None,
            beams: None,
            beam_width_deg: None,
            rays_per_beam: 5,
            rate_hz: 10.0,
            noise_std_m: 0.0,
            seed: 0,
        }
    }
}

impl SensorParams {
    /// Checks every field is in range.
    ///
    /// # Errors
    /// [`InvalidParam`] naming the first offending field (as in the `[sensor]` table).
    pub fn validate(&self) -> Result<(), InvalidParam> {
        positive("sensor.range_m", self.range_m)?;
        positive("sensor.rate_hz", self.rate_hz)?;
        non_negative("sensor.noise_std_m", self.noise_std_m)?;
        if let Some(f) = self.fov_deg {
            require(f > 0.0 && f <= 360.0, "sensor.fov_deg", f, "in (0, 360]")?;
        }
        if let Some(n) = self.beams {
            require((1..=100_000).contains(&n), "sensor.beams", n, "in 1..=100000")?;
        }
        if let Some(w) = self.beam_width_deg {
            require((0.0..180.0).contains(&w), "sensor.beam_width_deg", w, "in [0, 180)")?;
        }
        let k = self.rays_per_beam;
        require((1..=1000).contains(&k), "sensor.rays_per_beam", k, "in 1..=1000")
    }
}

/// The Pioneer 3-DX's sonar bearings, degrees (front array, then rear array).
const PIONEER_SONARS_DEG: [f64; 16] = [
    90.0, 50.0, 30.0, 10.0, -10.0, -30.0, -50.0, -90.0, -90.0, -130.0, -150.0, -170.0, 170.0,
    150.0, 130.0, 90.0,
];

/// Errors of the sensing area.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SenseError {
    /// A parameter is out of range.
    #[error(transparent)]
    Invalid(#[from] InvalidParam),
}

/// One beam of a scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    /// Bearing in the robot frame, rad (0 = ahead, positive = left).
    pub bearing: f64,
    /// Measured range, m (the maximum range when nothing was hit).
    pub range: f64,
    /// Why the (nearest) ray stopped.
    pub end: RayEnd,
}

impl Beam {
    /// World position of the beam's end point for a scan taken at `pose`.
    pub fn endpoint(&self, pose: Pose) -> [f64; 2] {
        let a = pose.theta + self.bearing;
        [pose.x + self.range * a.cos(), pose.y + self.range * a.sin()]
    }
}

/// What a robot gets from one beam: a bearing in its own frame and a range. Unlike [`Beam`], it
/// does not say which cell of the world the beam hit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Reading {
    /// Bearing in the robot frame, rad (0 = ahead, positive = left).
    pub bearing: f64,
    /// Measured range, m; the sensor's maximum range means no return.
    pub range: f64,
}

/// A scan: the pose it was taken at and one reading per beam.
#[derive(Debug, Clone, PartialEq)]
pub struct Scan {
    /// Robot pose (m, m, rad).
    pub pose: Pose,
    /// The readings, in the sensor's beam order.
    pub beams: Vec<Beam>,
}

impl Scan {
    /// The readings a robot gets from this scan (bearing and range per beam, robot frame).
    pub fn readings(&self) -> Vec<Reading> {
        self.beams.iter().map(|b| Reading { bearing: b.bearing, range: b.range }).collect()
    }
}

/// The cells a scan saw, sorted and without duplicates; a cell seen both ways counts as occupied.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Observation {
    /// Cells where a ray stopped (obstacles).
    pub occupied: Vec<Cell>,
    /// Cells crossed by a ray before its beam's range.
    pub free: Vec<Cell>,
}

impl Observation {
    /// An observation from the cells seen, in any order and with repeats: sorted, deduplicated,
    /// and a cell seen both ways kept as occupied.
    fn sorted(mut occupied: Vec<Cell>, mut free: Vec<Cell>) -> Self {
        occupied.sort_unstable();
        occupied.dedup();
        free.sort_unstable();
        free.dedup();
        free.retain(|c| occupied.binary_search(c).is_err());
        Observation { occupied, free }
    }

    /// The observed cells whose state differs from `belief` (what the planner thinks), with their
    /// observed state: newly seen obstacles (`Occupied`) and freed cells (`Free`), sorted by cell.
    /// Cells off `belief` are skipped.
    pub fn changes(&self, belief: &OccupancyGrid) -> Vec<(Cell, Occupancy)> {
        let on = |c: &Cell| belief.contains(c.col as i64, c.row as i64);
        let mut out: Vec<(Cell, Occupancy)> = self
            .occupied
            .iter()
            .filter(|c| on(c) && belief.get(**c) != Occupancy::Occupied)
            .map(|c| (*c, Occupancy::Occupied))
            .chain(
                self.free
                    .iter()
                    .filter(|c| on(c) && belief.get(**c) != Occupancy::Free)
                    .map(|c| (*c, Occupancy::Free)),
            )
            .collect();
        out.sort_by_key(|(c, _)| *c);
        out
    }
}

/// A range sensor built from validated [`SensorParams`].
#[derive(Debug, Clone, PartialEq)]
pub struct RangeSensor {
    params: SensorParams,
    bearings: Vec<f64>,
    offsets: Vec<f64>,
}

impl RangeSensor {
    /// A sensor from its parameters.
    ///
    /// # Errors
    /// [`SenseError::Invalid`] naming the first out-of-range field ([`SensorParams::validate`]).
    pub fn new(params: SensorParams) -> Result<Self, SenseError> {
        params.validate()?;
        let sonar = params.kind == SensorKind::SonarRing;
        let bearings = if sonar && params.beams.is_none() && params.fov_deg.is_none() {
            PIONEER_SONARS_DEG.iter().map(|d| d.to_radians()).collect()
        } else {
            let fov = params.fov_deg.unwrap_or(if sonar { 360.0 } else { 240.0 }).to_radians();
            let n = params.beams.unwrap_or(if sonar { 16 } else { 181 });
            spread(fov, n)
        };
        let width = params.beam_width_deg.unwrap_or(if sonar { 15.0 } else { 0.0 }).to_radians();
        let offsets = if width > 0.0 && params.rays_per_beam > 1 {
            let k = params.rays_per_beam;
            (0..k).map(|j| -0.5 * width + width * j as f64 / (k - 1) as f64).collect()
        } else {
            vec![0.0]
        };
        Ok(Self { params, bearings, offsets })
    }

    /// The parameters.
    pub fn params(&self) -> &SensorParams {
        &self.params
    }

    /// Beam bearings in the robot frame, rad.
    pub fn bearings(&self) -> &[f64] {
        &self.bearings
    }

    /// Angular offsets of the rays within a beam, rad (one zero offset for a thin beam).
    pub fn ray_offsets(&self) -> &[f64] {
        &self.offsets
    }

    /// What a robot that believes it is at `pose` makes of `readings` in its map `grid`: along
    /// each ray of each beam, drawn from `pose`, the cells crossed before the measured range are
    /// free; where the range is short of the maximum, the cell just beyond the end of the beam's
    /// central ray is occupied (for a wide sonar beam the robot cannot tell which of its rays
    /// returned, and takes the axis), unless the end lies within `explained_m` of a cell `grid`
    /// does not show free (occupied or unknown): that return is taken as the nearest such cell
    /// (reported occupied), seen from a slightly wrong pose (data association; without it a drift of
    /// millimetres puts the end of every grazing beam into the free cell beside the wall); a
    /// return within `explained_m` of the map's edge adds nothing. For the same reason a cell entered less
    /// than `explained_m` before a return is not counted free. Cells off the map are skipped. With
    /// `pose` the true pose, thin beams and `explained_m` = 0, this equals
    /// [`RangeSensor::observed_cells`] of the world.
    pub fn register(
        &self,
        grid: &OccupancyGrid,
        pose: Pose,
        readings: &[Reading],
        explained_m: f64,
    ) -> Observation {
        let mut occupied = Vec::new();
        let mut free = Vec::new();
        let origin = pose.position();
        let max = self.params.range_m;
        for r in readings {
            let range = r.range.clamp(0.0, max);
            let tol = 1e-9 * range.max(1.0);
            let hit = range < max - tol;
            for off in &self.offsets {
                let angle = pose.theta + r.bearing + off;
                // A cell entered within `explained_m` of a return is as ambiguous as the return.
                let free_until = if hit { range - tol - explained_m.max(0.0) } else { range - tol };
                trace_ray(grid, origin, angle, range, |c, t| {
                    if t < free_until {
                        free.push(c);
                    }
                });
            }
            if hit {
                let a = pose.theta + r.bearing;
                // Just past the end: the surface is the entry into the cell the beam hit.
                let past = range + 1e-6 * grid.resolution();
                let end = [origin[0] + past * a.cos(), origin[1] + past * a.sin()];
                let known = if explained_m > 0.0 {
                    grid.nearest_blocked(end, explained_m).map(|(_, c)| c)
                } else {
                    None
                };
                if known.is_none() && explained_m > 0.0 && near_edge(grid, end, explained_m) {
                    // The edge of the map bounds what is known: a return there explains itself.
                    continue;
                }
                if let Some(c) = known.or_else(|| grid.world_to_cell(end)) {
                    occupied.push(c);
                }
            }
        }
        Observation::sorted(occupied, free)
    }

    /// Time between scans, s.
    pub fn period_s(&self) -> f64 {
        1.0 / self.params.rate_hz
    }

    /// The nearest ray of beam `b` at `pose`, calling `visit` for each free cell of each ray.
    fn cast_beam(
        &self,
        world: &OccupancyGrid,
        pose: Pose,
        b: usize,
        mut visit: impl FnMut(usize, Cell, f64),
    ) -> (f64, RayEnd, Vec<(f64, RayEnd)>) {
        let mut best = (f64::INFINITY, RayEnd::MaxRange);
        let mut rays = Vec::with_capacity(self.offsets.len());
        for (j, off) in self.offsets.iter().enumerate() {
            let angle = pose.theta + self.bearings[b] + off;
            let hit =
                cast_ray(world, pose.position(), angle, self.params.range_m, |c, t| visit(j, c, t));
            if hit.range < best.0 {
                best = (hit.range, hit.end);
            }
            rays.push((hit.range, hit.end));
        }
        (best.0, best.1, rays)
    }

    /// One scan of `world` from `pose` (m, m, rad).
    pub fn scan(&self, world: &OccupancyGrid, pose: Pose) -> Scan {
        let beams = (0..self.bearings.len())
            .map(|b| {
                let (mut range, end, _) = self.cast_beam(world, pose, b, |_, _, _| {});
                if self.params.noise_std_m > 0.0 && matches!(end, RayEnd::Hit(_)) {
                    range = (range + self.params.noise_std_m * self.gaussian(pose, b))
                        .clamp(0.0, self.params.range_m);
                }
                Beam { bearing: self.bearings[b], range, end }
            })
            .collect();
        Scan { pose, beams }
    }

    /// The cells a scan from `pose` sees free (crossed before the beam's range) and occupied
    /// (where a ray stops at the beam's range), for comparing with the planner's map.
    pub fn observed_cells(&self, world: &OccupancyGrid, pose: Pose) -> Observation {
        let mut occupied = Vec::new();
        let mut free = Vec::new();
        let mut crossed: Vec<(Cell, f64)> = Vec::new();
        for b in 0..self.bearings.len() {
            crossed.clear();
            let (range, _, rays) = self.cast_beam(world, pose, b, |_, c, t| crossed.push((c, t)));
            let tol = 1e-9 * range.max(1.0);
            free.extend(crossed.iter().filter(|(_, t)| *t < range - tol).map(|(c, _)| *c));
            for (r, end) in rays {
                if let RayEnd::Hit(c) = end {
                    if r <= range + tol {
                        occupied.push(c);
                    }
                }
            }
        }
        Observation::sorted(occupied, free)
    }

    /// Same as [`RangeSensor::observed_cells`].
    pub fn observe(&self, world: &OccupancyGrid, pose: Pose) -> Observation {
        self.observed_cells(world, pose)
    }

    /// A standard normal deviate, a pure function of the seed, the pose and the beam.
    fn gaussian(&self, pose: Pose, beam: usize) -> f64 {
        let mut h = self.params.seed ^ 0x9e37_79b9_7f4a_7c15;
        for v in pose.to_array() {
            h = splitmix64(h ^ v.to_bits());
        }
        h = splitmix64(h ^ beam as u64);
        let u1 = ((h >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
        let u2 = ((splitmix64(h) >> 11) as f64) / (1u64 << 53) as f64;
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// True if `p` lies within `d` (m) of the edge of `grid`, or off it.
fn near_edge(grid: &OccupancyGrid, p: [f64; 2], d: f64) -> bool {
    let [ox, oy] = grid.origin();
    let [w, h] = grid.extent();
    let (x, y) = (p[0] - ox, p[1] - oy);
    x.min(y).min(w - x).min(h - y) <= d
}

/// `n` bearings evenly over a field of view `fov` (rad) centred on 0; a full circle has no
/// duplicate at +-pi.
fn spread(fov: f64, n: usize) -> Vec<f64> {
    use std::f64::consts::TAU;
    if n == 1 {
        return vec![0.0];
    }
    if fov >= TAU - 1e-12 {
        return (0..n).map(|i| wrap_angle(i as f64 * TAU / n as f64)).collect();
    }
    (0..n).map(|i| -0.5 * fov + fov * i as f64 / (n - 1) as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn default_beams_follow_the_kind() {
        let laser = RangeSensor::new(SensorParams::default()).unwrap();
        assert_eq!(laser.bearings().len(), 181);
        assert_relative_eq!(laser.bearings()[0], -120f64.to_radians(), epsilon = 1e-12);
        assert_relative_eq!(laser.bearings()[180], 120f64.to_radians(), epsilon = 1e-12);
        assert_relative_eq!(laser.bearings()[90], 0.0, epsilon = 1e-12);
        assert_relative_eq!(laser.period_s(), 0.1);
        let sonar =
            RangeSensor::new(SensorParams { kind: SensorKind::SonarRing, ..Default::default() })
                .unwrap();
        assert_eq!(sonar.bearings().len(), 16);
        assert_eq!(sonar.offsets.len(), 5);
        assert_relative_eq!(
            sonar.offsets[4] - sonar.offsets[0],
            15f64.to_radians(),
            epsilon = 1e-12
        );
        let ring = RangeSensor::new(SensorParams {
            kind: SensorKind::SonarRing,
            beams: Some(8),
            ..Default::default()
        })
        .unwrap();
        assert_relative_eq!(ring.bearings()[4].abs(), std::f64::consts::PI, epsilon = 1e-12);
    }

    #[test]
    fn gaussian_is_standard_normal_ish_and_deterministic() {
        let s = RangeSensor::new(SensorParams { seed: 7, ..Default::default() }).unwrap();
        let pose = Pose::new(1.0, 2.0, 0.5);
        let xs: Vec<f64> = (0..20_000).map(|b| s.gaussian(pose, b)).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        assert!(mean.abs() < 0.03 && (var - 1.0).abs() < 0.05, "mean {mean} var {var}");
        assert_eq!(s.gaussian(pose, 3), s.gaussian(pose, 3));
    }

    /// The oracle of registration: a robot that knows its true pose and reads a thin-beam laser
    /// without noise draws exactly the cells the world's rays saw.
    #[test]
    fn registering_from_the_true_pose_matches_the_world_rays() {
        let mut world = OccupancyGrid::new(40, 30, 0.1, [0.0, 0.0], Occupancy::Free);
        for (c, r) in [(20, 10), (21, 10), (22, 11), (5, 25), (30, 3), (31, 3), (12, 14)] {
            world.set(Cell::new(c, r), Occupancy::Occupied);
        }
        let s = RangeSensor::new(SensorParams { range_m: 2.0, ..Default::default() }).unwrap();
        for pose in
            [Pose::new(1.53, 1.71, 0.3), Pose::new(2.9, 0.8, 2.2), Pose::new(0.5, 2.5, -1.0)]
        {
            let scan = s.scan(&world, pose);
            let seen = s.observed_cells(&world, pose);
            let drawn = s.register(&world, pose, &scan.readings(), 0.0);
            assert!(!seen.occupied.is_empty() && !seen.free.is_empty());
            assert_eq!(drawn, seen, "pose {pose:?}");
        }
    }

    /// A robot whose estimate is off by `d` draws the obstacle `d` away from where it is.
    #[test]
    fn registering_from_a_shifted_estimate_shifts_the_obstacle() {
        let mut world = OccupancyGrid::new(40, 10, 0.1, [0.0, 0.0], Occupancy::Free);
        world.set(Cell::new(30, 5), Occupancy::Occupied);
        let s =
            RangeSensor::new(SensorParams { range_m: 3.0, beams: Some(1), ..Default::default() })
                .unwrap();
        let truth = Pose::new(0.55, 0.45, 0.0);
        let scan = s.scan(&world, truth);
        assert!((scan.beams[0].range - 2.45).abs() < 1e-9);
        let believed = Pose::new(0.35, 0.45, 0.0);
        let drawn = s.register(&world, believed, &scan.readings(), 0.0);
        assert_eq!(drawn.occupied, vec![Cell::new(28, 5)]);
        assert_eq!(world.get(Cell::new(28, 5)), Occupancy::Free);
        // Drawn into a map that already shows the obstacle, within 0.25 m of it: explained.
        let explained = s.register(&world, believed, &scan.readings(), 0.25);
        assert_eq!(explained.occupied, vec![Cell::new(30, 5)]);
        let unexplained = s.register(&world, believed, &scan.readings(), 0.15);
        assert_eq!(unexplained.occupied, vec![Cell::new(28, 5)]);
    }
}
