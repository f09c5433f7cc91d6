//! [`MapParams`]: how a map is loaded (config section `map`, command-line overrides).

use super::MapError;
use crate::param::{positive, require, InvalidParam};
use serde::{Deserialize, Serialize};

/// Settings for loading a map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct MapParams {
    /// Whether unknown cells (ROS maps: between the thresholds) count as blocked for planning.
    /// Default `true`: the Willow maps have graded walls that fall between the thresholds, and
    /// they leak if unknown counts as free.
    pub unknown_blocked: bool,
    /// Overrides the YAML's `occupied_thresh` (probability in [0, 1]); default `None` (use the
    /// YAML's).
    pub occupied_thresh: Option<f64>,
    /// Overrides the YAML's `free_thresh` (probability in [0, 1]); default `None` (use the
    /// YAML's). `Some(0.02)` makes a pixel free only if its value is at least 250 (of 255), which
    /// closes the Levine map's free exterior.
    pub free_thresh: Option<f64>,
    /// Overrides the map's cell edge length, m, before any resampling; default `None`. Meant for
    /// Moving AI maps, which have no resolution and load at 1 m per cell.
    pub resolution: Option<f64>,
    /// Resamples the map to this coarser cell edge length, m (e.g. 0.4 for the paper's 40 cm
    /// cells), keeping every occupied pixel; default `None` (keep the map's resolution).
    pub cell_size: Option<f64>,
}

impl Default for MapParams {
    fn default() -> Self {
        Self {
            unknown_blocked: true,
            occupied_thresh: None,
            free_thresh: None,
            resolution: None,
            cell_size: None,
        }
    }
}

impl MapParams {
    /// Checks every value is in range.
    ///
    /// # Errors
    /// [`MapError::Invalid`] for a threshold override outside [0, 1] (or NaN), overrides with
    /// free >= occupied, or a non-positive or non-finite resolution or cell size.
    pub fn validate(&self) -> Result<(), MapError> {
        for (name, v) in
            [("map.occupied_thresh", self.occupied_thresh), ("map.free_thresh", self.free_thresh)]
        {
            if let Some(v) = v {
                require((0.0..=1.0).contains(&v), name, v, "a probability in [0, 1]")?;
            }
        }
        if let (Some(f), Some(o)) = (self.free_thresh, self.occupied_thresh) {
            if f >= o {
                let rule = format!("below `map.occupied_thresh` ({o})");
                return Err(InvalidParam::new("map.free_thresh", f, rule).into());
            }
        }
        for (name, v) in [("map.resolution", self.resolution), ("map.cell_size", self.cell_size)] {
            if let Some(v) = v {
                positive(name, v)?;
            }
        }
        Ok(())
    }
}
