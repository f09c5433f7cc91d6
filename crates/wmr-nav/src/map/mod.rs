//! Maps: the occupancy grid and its loaders (paper Sect. 4, Fig. 3, Example 2).
//!
//! - [`grid`]: [`OccupancyGrid`], cells, world <-> cell and world <-> index transforms.
//! - [`ros`]: ROS map_server YAML + PGM/PNG.
//! - [`movingai`]: Moving AI `.map`.
//! - [`floor`]: the built-in floor `builtin:floor` (the paper's Example 2).
//! - [`resample`]: conservative resampling to a coarser cell size.
//! - [`params`]: [`MapParams`], the loading settings; [`error`]: [`MapError`].
//!
//! [`load`] opens any of them from one spec string.

pub mod error;
pub mod floor;
pub mod grid;
pub mod movingai;
pub mod params;
pub mod resample;
pub mod ros;

pub use error::MapError;
pub use grid::{Cell, Occupancy, OccupancyGrid};
pub use params::MapParams;

use std::path::Path;

/// Loads a map from a spec: `builtin:floor`, a ROS map (`*.yaml` / `*.yml`) or a Moving AI map
/// (`*.map`); then applies [`MapParams::resolution`] (a new cell edge length, same cells) and
/// [`MapParams::cell_size`] (conservative resampling, see [`resample`]).
///
/// Threshold overrides apply to ROS maps only; `unknown_blocked` is read by the cost layers.
///
/// # Errors
/// [`MapError::UnknownFormat`] for any other spec; [`MapError::Invalid`] for bad `params`;
/// whatever the chosen loader or [`resample::resample`] returns.
///
/// # Examples
/// ```
/// use wmr_nav::map::{load, MapParams};
/// let p = MapParams { cell_size: Some(0.8), ..MapParams::default() };
/// let g = load("builtin:floor", &p).unwrap();
/// assert_eq!((g.width(), g.height()), (50, 32));
/// assert!(load("plan.txt", &MapParams::default()).is_err());
/// ```
pub fn load(spec: &str, params: &MapParams) -> Result<OccupancyGrid, MapError> {
    params.validate()?;
    let unknown = || MapError::UnknownFormat { spec: spec.to_string() };
    let mut grid = if let Some(name) = spec.strip_prefix("builtin:") {
        match name {
            "floor" => floor::floor(),
            _ => return Err(unknown()),
        }
    } else {
        let path = Path::new(spec);
        let ext = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("yaml" | "yml") => ros::load_yaml(path, params)?,
            Some("map") => movingai::load_map(path)?,
            _ => return Err(unknown()),
        }
    };
    if let Some(res) = params.resolution {
        let (w, h, o) = (grid.width(), grid.height(), grid.origin());
        grid = OccupancyGrid::from_cells(w, h, res, o, grid.cells().to_vec());
    }
    if let Some(cs) = params.cell_size {
        grid = resample::resample(&grid, cs)?;
    }
    Ok(grid)
}
