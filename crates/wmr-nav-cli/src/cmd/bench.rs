//! `wmr-nav bench planner|tracking|navigation`: the benchmarks of the `wmr-nav-bench` crate, side
//! by side with the baselines; this module parses their flags and prints their results.

use crate::common::GlobalArgs;
use std::process::ExitCode;

pub mod navigation;
pub mod planner;
pub mod tracking;

/// Arguments of `wmr-nav bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The benchmark.
    #[command(subcommand)]
    pub which: Which,
}

/// Which benchmark to run, with its own flags.
#[derive(Debug, clap::Subcommand)]
pub enum Which {
    /// Planner: first plan, replanning runs, memory (vs `pathfinding`, repeated A*, peers).
    Planner(planner::Args),
    /// Tracking: every controller x scenario x trajectory, and the kinematic gain sweep.
    Tracking(tracking::Args),
    /// Navigation: Example 2 on the built-in floor and the real building maps.
    Navigation(navigation::Args),
}

/// Runs the chosen benchmark.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    match a.which {
        Which::Planner(a) => planner::run(g, a),
        Which::Tracking(a) => tracking::run(g, a),
        Which::Navigation(a) => navigation::run(g, a),
    }
}
