//! Moving AI scenarios on our planner graph: uniform octile costs, the check that a scenario lies
//! on its map, the rule by which a found cost matches a scenario's optimal length, and a parallel
//! solver. Shared by the planner benchmark and `wmr-nav scen`.

use crate::BenchError;
use rayon::prelude::*;
use wmr_nav::cost::CostMap;
use wmr_nav::map::movingai::Scenario;
use wmr_nav::map::{Occupancy, OccupancyGrid};
use wmr_nav::plan::{astar, DStarLite};

/// Which planner solves the scenarios.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// The improved D* Lite, first plan (a planner per worker thread, reset per scenario).
    DStarLite,
    /// The one-shot A* (the oracle).
    AStar,
}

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

/// Result of one scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solved {
    /// Cost found, `None` if no path.
    pub found: Option<f64>,
    /// Nodes expanded.
    pub expansions: u64,
}

/// Solves the scenarios (in parallel) with the chosen planner.
///
/// The scenarios must lie on the map ([`check_scenarios`]).
pub fn solve_all(costs: &CostMap, scens: &[Scenario], solver: Solver) -> Vec<Solved> {
    let idx = |(x, y): (usize, usize)| costs.index(x, y);
    match solver {
        Solver::AStar => scens
            .par_iter()
            .map(|s| {
                let r = astar(costs, idx(s.start), idx(s.goal)).expect("checked on the map");
                Solved { found: r.found.map(|(_, c)| c), expansions: r.expansions }
            })
            .collect(),
        Solver::DStarLite => scens
            .par_iter()
            .map_init(
                || None::<DStarLite>,
                |slot, s| {
                    let (st, gl) = (idx(s.start), idx(s.goal));
                    let p = match slot {
                        Some(p) => {
                            p.reset(st, gl).expect("checked on the map");
                            p
                        }
                        None => slot.insert(
                            DStarLite::new(costs.clone(), st, gl).expect("checked on the map"),
                        ),
                    };
                    let before = p.stats().expansions;
                    let found = p.compute().then(|| p.cost());
                    Solved { found, expansions: p.stats().expansions - before }
                },
            )
            .collect(),
    }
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
