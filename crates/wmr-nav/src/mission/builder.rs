//! [`MissionBuilder`]: a [`Mission`] from a [`Config`], a [`Site`] and optionally the world, with
//! the mission's policy: band costs with a lethal zone of the robot radius plus the safety margin,
//! shortcuts that keep the band's clearance, the site's known points, and for Example 2 an
//! automatic start and goal and obstacles the map does not show.

use super::setup::{corridor_closure, far_apart_pair};
use super::site::Site;
use super::{Mission, MissionError};
use crate::config::Config;
use crate::cost::{CostLayer, CostMode, CostParams};
use crate::map::OccupancyGrid;
use crate::plan::DStarLite;
use crate::traj::path::PathToTrajectoryParams;

/// Builds a [`Mission`]; see the module docs for the policy.
///
/// # Examples
/// ```
/// use wmr_nav::config::Config;
/// use wmr_nav::mission::{MissionBuilder, Site};
/// let mission = MissionBuilder::new(&Config::default(), Site::floor()).example2().build().unwrap();
/// assert_eq!(mission.params.obstacles.len(), 2);
/// ```
#[derive(Debug, Clone)]
pub struct MissionBuilder<'a> {
    config: &'a Config,
    site: Site,
    world: Option<OccupancyGrid>,
    start: Option<([f64; 2], Option<f64>)>,
    goal: Option<[f64; 2]>,
    example2: bool,
}

impl<'a> MissionBuilder<'a> {
    /// A mission on `site` with the settings of `config`.
    pub fn new(config: &'a Config, site: Site) -> Self {
        Self { config, site, world: None, start: None, goal: None, example2: false }
    }

    /// What is really there (same size, resolution and origin as the map); default: the map.
    pub fn world(mut self, world: OccupancyGrid) -> Self {
        self.world = Some(world);
        self
    }

    /// The start position, m, and heading, rad (`None`: along the first planned segment);
    /// default: the site's.
    pub fn start(mut self, xy: [f64; 2], heading: Option<f64>) -> Self {
        self.start = Some((xy, heading));
        self
    }

    /// The goal position, m; default: the site's.
    pub fn goal(mut self, xy: [f64; 2]) -> Self {
        self.goal = Some(xy);
        self
    }

    /// The paper's Example 2: where neither the site nor the caller gives both start and goal, both
    /// are chosen far apart in the map's largest free region; unless the configuration lists
    /// obstacles, the site's own are added, or on a map without any, a wall closing a corridor of
    /// the first plan while another route remains.
    pub fn example2(mut self) -> Self {
        self.example2 = true;
        self
    }

    /// The mission.
    ///
    /// # Errors
    /// An invalid table, no start or goal (none given, none of the site's, not Example 2), no room
    /// for an automatic start and goal, or a cost layer that cannot be built.
    pub fn build(self) -> Result<Mission, MissionError> {
        let c = self.config;
        let track = c.track();
        track.validate()?;
        c.trajectory.validate()?;
        c.mission.validate()?;
        c.localization.validate()?;
        let cost = mission_cost(&c.cost, c.mission.safety_margin_m);
        cost.validate()?;
        let trajectory = mission_trajectory(&c.trajectory, &cost);
        let unknown_blocked = c.map.unknown_blocked;
        let site = &self.site;
        // Example 2 needs the layer for an automatic start and goal or a corridor closure.
        let layer = match self.example2 {
            true => Some(crate::cost::build(&site.map, &cost, unknown_blocked)?),
            false => None,
        };
        let caller_gave_both = self.start.is_some() && self.goal.is_some();
        let site_has_both = site.start.is_some() && site.goal.is_some();
        let ((start, heading), goal) = match &layer {
            Some(layer) if !caller_gave_both && !site_has_both => {
                let min_clearance = cost.band_min_m.max(0.5);
                let (s, g) = far_apart_pair(&site.map, layer, min_clearance)
                    .ok_or(MissionError::NoRoom(min_clearance))?;
                ((s, None), g)
            }
            _ => {
                let start = self.start.or(site.start.map(|s| (s, None)));
                let goal = self.goal.or(site.goal);
                (
                    start.ok_or(MissionError::NoEndpoint("start"))?,
                    goal.ok_or(MissionError::NoEndpoint("goal"))?,
                )
            }
        };
        let mut params = c.mission.clone();
        if let Some(layer) = layer.as_ref().filter(|_| params.obstacles.is_empty()) {
            params.obstacles = if site.example_obstacles.is_empty() {
                closure(&site.map, layer, start, goal)?.into_iter().collect()
            } else {
                site.example_obstacles.clone()
            };
        }
        let mut localization = c.localization.clone();
        if localization.known_points.is_none() {
            localization.known_points = Some(site.known_points.clone());
        }
        Ok(Mission {
            world: self.world.unwrap_or_else(|| site.map.clone()),
            map: self.site.map,
            start,
            start_heading: heading,
            goal,
            params,
            localization,
            cost,
            unknown_blocked,
            trajectory,
            sensor: c.sensor,
            track,
        })
    }
}

/// The cost layer of a mission: the configured mode, `band` when none is set, on every kind of
/// map (a robot needs clearance from the walls), and in band mode a lethal zone of the robot
/// radius plus `safety_margin_m` unless the table sets one: the paper's band rule alone lets a
/// path run 20 cm from a wall, closer than the Pioneer's 25 cm radius.
pub fn mission_cost(cost: &CostParams, safety_margin_m: f64) -> CostParams {
    let mode = cost.mode();
    let mut out = CostParams { mode: Some(mode), ..cost.clone() };
    if mode == CostMode::Band && out.band_lethal_radius_m.is_none() {
        out.band_lethal_radius_m = Some(out.robot_radius_m + safety_margin_m);
    }
    out
}

/// The path-to-trajectory settings of a mission: with band costs the shortcuts keep at least the
/// band's clearance (`band_min_m` from the walls), unless the table sets a margin.
fn mission_trajectory(t: &PathToTrajectoryParams, cost: &CostParams) -> PathToTrajectoryParams {
    let mut out = *t;
    if cost.mode() == CostMode::Band && t.shortcut_margin_m.is_none() {
        out.shortcut_margin_m = Some(t.shortcut_margin().max(cost.band_min_m - t.robot_radius_m));
    }
    out
}

/// A wall closing a corridor of the first plan from `start` to `goal`, if there is one.
fn closure(
    map: &OccupancyGrid,
    layer: &CostLayer,
    start: [f64; 2],
    goal: [f64; 2],
) -> Result<Option<super::Shape>, MissionError> {
    let index = |p| map.index(map.world_to_cell(p).unwrap_or_default());
    let mut planner = DStarLite::new(layer.costmap().clone(), index(start), index(goal))?;
    if !planner.compute() {
        return Ok(None);
    }
    Ok(planner.path().and_then(|path| corridor_closure(map, layer, &path)))
}
