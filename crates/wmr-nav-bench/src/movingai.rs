//! Moving AI scenarios on our planner graph: uniform octile costs, the check that a scenario lies
//! on its map, and the rule by which a found cost matches a scenario's optimal length. Shared by
//! the planner benchmark and `wmr-nav scen`.

use crate::BenchError;
use wmr_nav::cost::CostMap;
use wmr_nav::map::movingai::Scenario;
use wmr_nav::map::{Occupancy, OccupancyGrid};

/// Whether a found cost matches a scenario's optimal length: `|found - optimal| <= 1e-4 *
/// max(1, optimal)`; a negative optimal length means "no path exists" and matches only if none
/// was found.
pub fn matches(optimal: f64, found: Option<f64>) -> bool {
    match found {
        None => optimal < 0.0,
        Some(c) => optimal >= 0.0 && (c - optimal).abs() <= 1e-4 * optimal.max(1.0),
    }
}

/// Uniform octile costs on a grid: every cell that is not free is blocked.
pub fn uniform_costs(grid: &OccupancyGrid) -> CostMap {
    let blocked: Vec<bool> = grid.cells().iter().map(|c| *c != Occupancy::Free).collect();
    CostMap::from_blocked(grid.width(), grid.height(), &blocked)
}

/// Checks that every scenario's start and goal lie on the map.
///
/// # Errors
/// [`BenchError::OffMap`] for the first start or goal off the map.
pub fn check_scenarios(grid: &OccupancyGrid, scens: &[Scenario]) -> Result<(), BenchError> {
    for s in scens {
        for (what, (x, y)) in [("start", s.start), ("goal", s.goal)] {
            if x >= grid.width() || y >= grid.height() {
                return Err(BenchError::OffMap {
                    line: s.line,
                    what,
                    x,
                    y,
                    width: grid.width(),
                    height: grid.height(),
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn match_rule() {
        assert!(matches(-1.0, None));
        assert!(!matches(-1.0, Some(3.0)));
        assert!(!matches(3.0, None));
        assert!(matches(1000.0, Some(1000.05)));
        assert!(!matches(1000.0, Some(1000.2)));
        assert!(matches(0.5, Some(0.5 + 0.9e-4)));
    }
}
