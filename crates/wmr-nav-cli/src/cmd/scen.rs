//! `wmr-nav scen MAP SCEN [--algo dstar-lite|astar]`: solves every scenario of a Moving AI `.scen`
//! on MAP with uniform octile costs and no corner cutting, and checks the optimal lengths.
//!
//! A scenario matches if `|found - optimal| <= 1e-4 * max(1, optimal)`; a negative optimal length
//! means "no path exists" and matches only if none is found. Exit 0 only if all match.

use crate::common::GlobalArgs;
use anyhow::{bail, Context};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::cost::CostMap;
use wmr_nav::map::movingai::{self, Scenario};
use wmr_nav::map::{Occupancy, OccupancyGrid};
use wmr_nav::plan::{astar, DStarLite};

/// Which planner solves the scenarios.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Algo {
    /// The improved D* Lite, first plan (a planner per worker thread, reset per scenario).
    DstarLite,
    /// Our one-shot A* (the oracle).
    Astar,
}

/// Arguments of `wmr-nav scen`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The Moving AI `.map` file to solve on.
    pub map: PathBuf,
    /// The `.scen` file.
    pub scen: PathBuf,
    /// The planner.
    #[arg(long, value_enum, default_value = "dstar-lite")]
    pub algo: Algo,
}

/// The match rule of the command-line contract.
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

/// The third-party data folder: `WMR_NAV_DATA`, else `../shared/data` beside the workspace this
/// binary was built from, else the first `shared/data` found walking up from the current
/// directory.
pub fn data_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("WMR_NAV_DATA") {
        return Some(PathBuf::from(d));
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let beside = root.join("../shared/data");
    if beside.is_dir() {
        return Some(beside);
    }
    let cwd = std::env::current_dir().ok()?;
    cwd.ancestors().map(|a| a.join("shared/data")).find(|d| d.is_dir())
}

/// Result of one scenario.
#[derive(Debug, Clone, Copy)]
pub struct Solved {
    /// Cost found, `None` if no path.
    pub found: Option<f64>,
    /// Nodes expanded.
    pub expansions: u64,
}

/// Checks that every scenario's start and goal lie on the map.
///
/// # Errors
/// A start or goal off the map.
pub fn check_scenarios(grid: &OccupancyGrid, scens: &[Scenario]) -> anyhow::Result<()> {
    for s in scens {
        for (what, (x, y)) in [("start", s.start), ("goal", s.goal)] {
            if x >= grid.width() || y >= grid.height() {
                bail!(
                    "scenario line {}: {what} ({x}, {y}) is off the {} x {} map",
                    s.line,
                    grid.width(),
                    grid.height()
                );
            }
        }
    }
    Ok(())
}

/// Solves the scenarios (in parallel) with the chosen planner.
pub fn solve_all(costs: &CostMap, scens: &[Scenario], algo: Algo) -> Vec<Solved> {
    let idx = |(x, y): (usize, usize)| costs.index(x, y);
    match algo {
        Algo::Astar => scens
            .par_iter()
            .map(|s| {
                let r = astar(costs, idx(s.start), idx(s.goal)).expect("checked on the map");
                Solved { found: r.found.map(|(_, c)| c), expansions: r.expansions }
            })
            .collect(),
        Algo::DstarLite => scens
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

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let grid = movingai::load_map(&a.map)
        .with_context(|| format!("cannot load map {}", a.map.display()))?;
    let scens = movingai::load_scen(&a.scen)
        .with_context(|| format!("cannot load scenarios {}", a.scen.display()))?;
    let map_base = a.map.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default();
    if let Some(other) = scens.iter().find(|s| s.map_basename() != map_base) {
        eprintln!(
            "warning: {} names map `{}` (line {}), solving on {} instead",
            a.scen.display(),
            other.map_name,
            other.line,
            a.map.display()
        );
    }
    if let Some(s) = scens.iter().find(|s| (s.width, s.height) != (grid.width(), grid.height())) {
        eprintln!(
            "warning: scenario line {} was made for a {} x {} map, {} is {} x {}",
            s.line,
            s.width,
            s.height,
            a.map.display(),
            grid.width(),
            grid.height()
        );
    }
    check_scenarios(&grid, &scens)?;
    let costs = uniform_costs(&grid);
    let t0 = Instant::now();
    let solved = solve_all(&costs, &scens, a.algo);
    let total_ms = t0.elapsed().as_secs_f64() * 1e3;
    let mismatched: Vec<(&Scenario, &Solved)> =
        scens.iter().zip(&solved).filter(|(s, r)| !matches(s.optimal, r.found)).collect();
    let matched = scens.len() - mismatched.len();
    let expansions: u64 = solved.iter().map(|r| r.expansions).sum();
    if g.json {
        let list: Vec<serde_json::Value> = mismatched
            .iter()
            .map(|(s, r)| {
                serde_json::json!({
                    "line": s.line,
                    "start": [s.start.0, s.start.1],
                    "goal": [s.goal.0, s.goal.1],
                    "expected": s.optimal,
                    "found": r.found.unwrap_or(-1.0),
                })
            })
            .collect();
        let out = serde_json::json!({
            "map": a.map.display().to_string(),
            "scen": a.scen.display().to_string(),
            "algo": match a.algo { Algo::DstarLite => "dstar-lite", Algo::Astar => "astar" },
            "scenarios": scens.len(),
            "matched": matched,
            "mismatched": list,
            "expansions": expansions,
            "total_ms": total_ms,
        });
        outln!("{out}");
    } else {
        outln!(
            "{}: {} scenarios, {} matched, {} mismatched ({:.1} ms, {} expansions)",
            a.scen.display(),
            scens.len(),
            matched,
            mismatched.len(),
            total_ms,
            expansions
        );
        for (s, r) in mismatched.iter().take(20) {
            let found = r.found.map_or("no path".to_string(), |c| format!("{c:.8}"));
            outln!(
                "  line {}: ({}, {}) -> ({}, {}): expected {}, found {}",
                s.line,
                s.start.0,
                s.start.1,
                s.goal.0,
                s.goal.1,
                s.optimal,
                found
            );
        }
        if mismatched.len() > 20 {
            outln!("  ... and {} more", mismatched.len() - 20);
        }
    }
    Ok(if mismatched.is_empty() { ExitCode::SUCCESS } else { ExitCode::from(1) })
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
