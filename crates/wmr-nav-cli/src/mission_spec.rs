//! A mission as the command line describes it (map, world, start, goal as text), turned into the
//! library's [`Mission`] by its [`MissionBuilder`]. Shared by `navigate`, `demo` and
//! `bench navigation`.

use crate::common;
use anyhow::Context;
use wmr_nav::config::Config;
use wmr_nav::cost::CostMode;
use wmr_nav::mission::{Mission, MissionBuilder, MissionError};

/// The command-line description of a mission.
#[derive(Debug, Clone, Default)]
pub struct MissionSpec<'a> {
    /// `--map`: a ROS YAML, a Moving AI .map, or builtin:floor.
    pub map: &'a str,
    /// The map itself, loaded elsewhere (`--map-bag`); `map` then only names it.
    pub grid: Option<wmr_nav::map::OccupancyGrid>,
    /// `--world`: what is really there; default the map.
    pub world: Option<&'a str>,
    /// `--start X,Y[,THETA]`.
    pub start: Option<&'a str>,
    /// `--goal X,Y`.
    pub goal: Option<&'a str>,
    /// The paper's Example 2: automatic start and goal where none are given, and obstacles the
    /// map does not show.
    pub example2: bool,
}

/// Builds the mission (the map's settings come from `config.map`).
///
/// # Errors
/// A map or world that does not load, a malformed point, a missing start or goal, or what the
/// builder rejects.
pub fn build(spec: &MissionSpec, config: &Config) -> anyhow::Result<Mission> {
    let site = match &spec.grid {
        Some(grid) => wmr_nav::mission::Site::new(grid.clone()),
        None => common::load_site(spec.map, &config.map)?,
    };
    let mut b = MissionBuilder::new(config, site);
    if let Some(w) = spec.world {
        b = b.world(common::load_map(w, &config.map).context("--world")?);
    }
    if let Some(s) = spec.start {
        let v = common::parse_point(s, "--start", true)?;
        b = b.start([v[0], v[1]], v.get(2).copied());
    }
    if let Some(s) = spec.goal {
        let v = common::parse_point(s, "--goal", false)?;
        b = b.goal([v[0], v[1]]);
    }
    if spec.example2 {
        b = b.example2();
    }
    let m = b.build().map_err(|e| match e {
        MissionError::NoEndpoint(what) => {
            anyhow::anyhow!("--{what} is required for map `{}`", spec.map)
        }
        e => anyhow::Error::new(e).context(format!("map `{}`", spec.map)),
    })?;
    if m.cost.mode() == CostMode::Uniform {
        eprintln!(
            "warning: uniform costs keep no clearance from walls; the robot's {} m radius may touch them",
            m.cost.robot_radius_m
        );
    }
    Ok(m)
}
