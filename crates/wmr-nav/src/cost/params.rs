//! [`CostParams`] and [`CostMode`]: which cost layer, with which numbers (config section `cost`).

use super::CostError;
use crate::param::{non_negative, InvalidParam};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which cost layer the planner uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum CostMode {
    /// Octile step costs only (straight 1, diagonal sqrt(2)); Moving AI checks use it.
    Uniform,
    /// The paper's rule: +penalty for every free cell entered outside the preferred band.
    Band,
    /// nav2-style inflation: lethal inside the robot radius, then an exponential decay.
    Inflation,
}

impl CostMode {
    /// The mode's name as written in configs and on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            CostMode::Uniform => "uniform",
            CostMode::Band => "band",
            CostMode::Inflation => "inflation",
        }
    }
}

impl fmt::Display for CostMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl FromStr for CostMode {
    type Err = CostError;
    /// Parses `uniform`, `band` or `inflation` (ASCII case ignored).
    fn from_str(s: &str) -> Result<Self, CostError> {
        match s.trim().to_ascii_lowercase().as_str() {
            "uniform" => Ok(CostMode::Uniform),
            "band" => Ok(CostMode::Band),
            "inflation" => Ok(CostMode::Inflation),
            _ => Err(CostError::UnknownMode { given: s.to_string() }),
        }
    }
}

/// Parameters of the cost layers. Costs are in cell lengths (a straight step costs 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct CostParams {
    /// Which layer: `uniform`, `band` or `inflation`. Default: derived, `band` (except that `plan`
    /// and `scen` use `uniform` on Moving AI maps, whose benchmark lengths are uniform-cost; a
    /// navigation mission uses `band` on every map).
    pub mode: Option<CostMode>,
    /// Band mode: lower end of the preferred clearance band, m (inclusive); default 0.4.
    pub band_min_m: f64,
    /// Band mode: upper end of the preferred clearance band, m (exclusive); default 0.8. With
    /// 40 cm cells, [0.4, 0.8) holds exactly the second ring of cells from a wall (clearance
    /// 0.6 m: centres 60 cm from the wall surface), the paper's yellow cells.
    pub band_max_m: f64,
    /// Band mode: extra cost of entering a free cell outside the band, in cell lengths of the map
    /// in use; default 1.0 (the paper's +1 on 40 cm cells). A path of length L m through off-band
    /// cells enters about L / resolution of them, so its extra cost is `band_penalty_cells * L`
    /// metres whatever the cell size: in metres the penalty per cell scales with the cell length,
    /// and the same metric path costs the same.
    pub band_penalty_cells: f64,
    /// Band mode: cells with clearance below this, m, are lethal. Default: derived; unset for a
    /// plan (the paper's rule: every free cell can be entered, off-band ones cost the penalty),
    /// the robot radius plus `mission.safety_margin_m` in a navigation mission.
    pub band_lethal_radius_m: Option<f64>,
    /// Inflation mode: robot radius, m; cells with clearance below it are lethal; default 0.25
    /// (the Pioneer 3-DX's).
    pub robot_radius_m: f64,
    /// Inflation mode: clearance, m, from which on no inflation cost is added; default 1.0.
    pub inflation_radius_m: f64,
    /// Inflation mode: decay rate k of `exp(-k (d - r))`, 1/m; default 3.0 (nav2's default).
    pub cost_scaling_factor: f64,
    /// Inflation mode: extra cost at clearance = robot radius, cell lengths; default 4.0.
    pub inflation_max_penalty: f64,
}

impl Default for CostParams {
    fn default() -> Self {
        Self {
            mode: None,
            band_min_m: 0.4,
            band_max_m: 0.8,
            band_penalty_cells: 1.0,
            band_lethal_radius_m: None,
            robot_radius_m: 0.25,
            inflation_radius_m: 1.0,
            cost_scaling_factor: 3.0,
            inflation_max_penalty: 4.0,
        }
    }
}

impl CostParams {
    /// The mode in force: the one set, else `band`.
    pub fn mode(&self) -> CostMode {
        self.mode.unwrap_or(CostMode::Band)
    }

    /// Checks every value is finite and in range.
    ///
    /// # Errors
    /// [`CostError::Invalid`] naming the first bad field: a negative or non-finite length,
    /// penalty or decay rate, or `band_min_m >= band_max_m`.
    pub fn validate(&self) -> Result<(), CostError> {
        non_negative("cost.band_min_m", self.band_min_m)?;
        non_negative("cost.band_max_m", self.band_max_m)?;
        non_negative("cost.band_penalty_cells", self.band_penalty_cells)?;
        if let Some(r) = self.band_lethal_radius_m {
            non_negative("cost.band_lethal_radius_m", r)?;
        }
        non_negative("cost.robot_radius_m", self.robot_radius_m)?;
        non_negative("cost.inflation_radius_m", self.inflation_radius_m)?;
        non_negative("cost.cost_scaling_factor", self.cost_scaling_factor)?;
        non_negative("cost.inflation_max_penalty", self.inflation_max_penalty)?;
        if self.band_min_m >= self.band_max_m {
            let rule = format!("below `cost.band_max_m` ({})", self.band_max_m);
            return Err(InvalidParam::new("cost.band_min_m", self.band_min_m, rule).into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mode_names_round_trip() {
        for m in [CostMode::Uniform, CostMode::Band, CostMode::Inflation] {
            assert_eq!(m.as_str().parse::<CostMode>(), Ok(m));
            assert_eq!(serde_json::to_string(&m).unwrap(), format!("\"{m}\""));
        }
        let e = "bands".parse::<CostMode>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown cost mode `bands` (expected uniform, band or inflation)"
        );
    }

    #[test]
    fn validation_names_the_field() {
        let p = CostParams { band_min_m: 0.9, ..CostParams::default() };
        assert!(p.validate().unwrap_err().to_string().contains("band_min_m"));
        let p = CostParams { robot_radius_m: f64::NAN, ..CostParams::default() };
        assert!(p.validate().unwrap_err().to_string().contains("robot_radius_m"));
        assert_eq!(CostParams::default().validate(), Ok(()));
    }
}
