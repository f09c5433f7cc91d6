//! `wmr-nav scen MAP SCEN [--algo dstar-lite|astar]`: solves every scenario of a Moving AI `.scen`
//! on MAP with uniform octile costs and no corner cutting, and checks the optimal lengths.
//!
//! A scenario matches if `|found - optimal| <= 1e-4 * max(1, optimal)`; a negative optimal length
//! means "no path exists" and matches only if none is found. Exit 0 only if all match.

use crate::common::GlobalArgs;
use anyhow::Context;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::map::movingai::{self, Scenario};
// The match rule, uniform costs, the on-map check and the solver are shared with the planner
// benchmark.
use wmr_nav_bench::movingai::{check_scenarios, matches, solve_all, uniform_costs, Solved, Solver};

/// Which planner solves the scenarios.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Algo {
    /// The improved D* Lite, first plan (a planner per worker thread, reset per scenario).
    DstarLite,
    /// Our one-shot A* (the oracle).
    Astar,
}

impl From<Algo> for Solver {
    fn from(a: Algo) -> Solver {
        match a {
            Algo::DstarLite => Solver::DStarLite,
            Algo::Astar => Solver::AStar,
        }
    }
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
    let solved = solve_all(&costs, &scens, a.algo.into());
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
