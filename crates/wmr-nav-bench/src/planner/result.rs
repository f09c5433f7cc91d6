//! The planner benchmark's results. The field names are those of `wmr-nav bench planner --json`.
//! Times are in ms; a ratio that has no value (a zero denominator) is NaN, serialised as `null`.

use super::world::Setup;
use serde::Serialize;

/// The whole benchmark.
#[derive(Debug, Clone, Serialize)]
pub struct PlannerReport {
    /// The external incremental peer's runs.
    pub peer: Vec<PeerRow>,
    /// First plan, median over the maps of D* Lite's time / `pathfinding`'s.
    pub first_plan_ratio_vs_pathfinding: f64,
    /// First plan, the largest over the maps of D* Lite's time / `pathfinding`'s.
    pub first_plan_ratio_vs_pathfinding_max: f64,
    /// The map of that largest ratio.
    pub first_plan_ratio_vs_pathfinding_max_map: Option<String>,
    /// First plan, median over the maps of our A*'s time / `pathfinding`'s.
    pub astar_ratio_vs_pathfinding: f64,
    /// Replanning (b1, freespace), whole runs summed: D* Lite time / repeated A* time.
    pub replan_time_ratio_vs_repeated_astar: f64,
    /// Replanning (b1), whole runs summed: D* Lite expansions / repeated A* expansions.
    pub replan_expansion_ratio_vs_repeated_astar: f64,
    /// Replanning (b2, known map), whole runs summed: D* Lite time / repeated A* time.
    pub replan_time_ratio_vs_repeated_astar_known_map: f64,
    /// Replanning (b2), whole runs summed: D* Lite expansions / repeated A* expansions.
    pub replan_expansion_ratio_vs_repeated_astar_known_map: f64,
    /// D* Lite's first plans, compute only: ns per expansion.
    pub ns_per_expansion: f64,
    /// D* Lite's replans over all replanning runs (each run's first plan excluded), compute only
    /// (no `update_cells`): ns per expansion.
    pub ns_per_expansion_replanning: f64,
    /// Bytes per cell on the largest map (see [`MapRow::bytes_per_cell`]).
    pub bytes_per_cell: f64,
    /// The largest map.
    pub bytes_per_cell_map: Option<String>,
    /// D* Lite's first plan of the longest scenario of Berlin_0_1024, if that map ran.
    pub berlin_0_1024_longest_ms: Option<f64>,
    /// Cost disagreements between the planners, and first plans that miss the scenario's optimal
    /// length, over the whole benchmark.
    pub cost_disagreements: usize,
    /// One row per map, smallest first.
    pub maps: Vec<MapRow>,
}

/// One map: first plans (a), replanning runs (b) and memory (c).
#[derive(Debug, Clone, Serialize)]
pub struct MapRow {
    /// Map name.
    pub map: String,
    /// Width, cells.
    pub width: usize,
    /// Height, cells.
    pub height: usize,
    /// Cells.
    pub cells: usize,
    /// Scenarios of the first-plan comparison (the sample and the longest).
    pub first_plan_scenarios: usize,
    /// D* Lite, construction, first compute and path, summed over the scenarios (best of the
    /// repetitions each).
    pub dstar_ms: f64,
    /// Our A*, summed likewise.
    pub astar_ms: f64,
    /// `pathfinding`'s A*, summed likewise.
    pub pathfinding_ms: f64,
    /// D* Lite's expansions, summed.
    pub dstar_expansions: u64,
    /// Our A*'s expansions, summed.
    pub astar_expansions: u64,
    /// `pathfinding`'s expansions (calls of the successor function), summed.
    pub pathfinding_expansions: u64,
    /// D* Lite's `compute` alone (the last repetition of each scenario) per expansion, ns.
    pub ns_per_expansion: f64,
    /// `dstar_ms / pathfinding_ms`.
    pub first_plan_ratio_vs_pathfinding: f64,
    /// `astar_ms / pathfinding_ms`.
    pub astar_ratio_vs_pathfinding: f64,
    /// Scenarios where the three planners' costs disagree.
    pub cost_disagreements: usize,
    /// Scenarios where D* Lite's cost misses the optimal length of the `.scen` file.
    pub optimal_mismatches: usize,
    /// Peak of all bytes D* Lite allocates (its cost map included) during construction and the
    /// first plan of the longest scenario, per cell; NaN if the counting allocator is not the
    /// global allocator.
    pub bytes_per_cell: f64,
    /// The longest scenario on its own.
    pub longest: Option<LongestScenario>,
    /// Replanning run (b1), if it ran on this map.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub navigation_freespace: Option<ReplanningRun>,
    /// Replanning run (b2), if it ran on this map.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub navigation_known_map: Option<ReplanningRun>,
}

impl MapRow {
    /// The replanning run of a set-up, if it ran.
    pub fn replanning(&self, setup: Setup) -> Option<&ReplanningRun> {
        match setup {
            Setup::Freespace => self.navigation_freespace.as_ref(),
            Setup::KnownMap => self.navigation_known_map.as_ref(),
        }
    }
}

/// The first plans of a map's longest scenario.
#[derive(Debug, Clone, Serialize)]
pub struct LongestScenario {
    /// Line in the `.scen` file.
    pub line: usize,
    /// Optimal length from the `.scen` file.
    pub optimal: f64,
    /// D* Lite, construction, first compute and path.
    pub dstar_ms: f64,
    /// Our A*.
    pub astar_ms: f64,
    /// `pathfinding`'s A*.
    pub pathfinding_ms: f64,
    /// D* Lite's expansions.
    pub dstar_expansions: u64,
    /// Our A*'s expansions.
    pub astar_expansions: u64,
    /// `pathfinding`'s expansions.
    pub pathfinding_expansions: u64,
}

/// One replanning run on the longest scenario: D* Lite drives and replans incrementally, A*
/// replans from scratch on the same knowledge.
#[derive(Debug, Clone, Serialize)]
pub struct ReplanningRun {
    /// Line of the scenario in the `.scen` file.
    pub scenario_line: usize,
    /// Cells moved.
    pub steps: usize,
    /// Plans (the first one included).
    pub replans: usize,
    /// Whether the robot reached the goal.
    pub reached_goal: bool,
    /// D* Lite's time, summed over the plans.
    pub dstar_ms: f64,
    /// Repeated A*'s time, summed.
    pub astar_ms: f64,
    /// D* Lite's `compute` alone per expansion over the replans (the first plan excluded), ns.
    pub ns_per_expansion: f64,
    /// D* Lite's expansions, summed.
    pub dstar_expansions: u64,
    /// Repeated A*'s expansions, summed.
    pub astar_expansions: u64,
    /// D* Lite's time per replan (`move_start`, `update_cells`, `compute` and the new path; the
    /// first plan excluded): what a robot waits for a new path after it sensed a change.
    pub dstar_replan_ms: Spread,
    /// Repeated A*'s time per replan (the first plan excluded).
    pub astar_replan_ms: Spread,
    /// D* Lite's expansions per replan (the first plan excluded): the work behind
    /// `dstar_replan_ms`, which does not depend on the machine.
    pub dstar_replan_expansions: Spread,
    /// Repeated A*'s expansions per replan (the first plan excluded).
    pub astar_replan_expansions: Spread,
    /// `dstar_ms / astar_ms`.
    pub time_ratio: f64,
    /// `dstar_expansions / astar_expansions`.
    pub expansion_ratio: f64,
    /// Plans where D* Lite's and A*'s costs disagree.
    pub cost_disagreements: usize,
}

/// The distribution of one quantity over a run's replans: their times (ms) or their expansions
/// (NaN when there was no replan).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Spread {
    /// Median.
    pub median: f64,
    /// 95th percentile (nearest rank: the smallest value with at least 95 % of the replans at or
    /// below it).
    pub p95: f64,
    /// The largest.
    pub max: f64,
}

impl Spread {
    /// The distribution of `values`.
    pub(crate) fn of(values: &[f64]) -> Self {
        Self {
            median: crate::sweep::stats::median(values),
            p95: crate::sweep::stats::p95(values),
            max: values.iter().copied().fold(f64::NAN, f64::max),
        }
    }
}

/// The external incremental peer on one replanning run.
#[derive(Debug, Clone, Serialize)]
pub struct PeerRow {
    /// The map (the crop of the smallest map).
    pub map: String,
    /// The set-up.
    pub setup: Setup,
    /// Cells of the crop.
    pub cells: usize,
    /// The peer.
    #[serde(rename = "crate")]
    pub peer_crate: &'static str,
    /// Our plans in the run; the peer replays the same ones.
    pub replans: usize,
    /// Our D* Lite's time over the run.
    pub dstar_ms: f64,
    /// Repeated A*'s time over the run.
    pub astar_ms: f64,
    /// Plans the peer finished within its budget.
    pub peer_replans_done: usize,
    /// Whether the peer finished the run.
    pub peer_finished: bool,
    /// The peer's time over the plans it finished.
    pub peer_ms: f64,
    /// The peer's first plan, if it finished it.
    pub peer_first_plan_ms: Option<f64>,
    /// `peer_ms / dstar_ms`.
    pub peer_time_ratio_vs_ours: f64,
    /// Plans where the peer's path costs more than ours.
    pub peer_replans_cost_above_ours: usize,
    /// Plans where the peer found no path and we did.
    pub peer_replans_no_path: usize,
}

#[cfg(test)]
mod tests {
    use super::Spread;

    #[test]
    fn spread_by_hand() {
        let l = Spread::of(&[3.0, 1.0, 2.0, 10.0]);
        assert_eq!((l.median, l.p95, l.max), (2.5, 10.0, 10.0));
        let l = Spread::of(&(1..=100).map(f64::from).collect::<Vec<_>>());
        assert_eq!((l.median, l.p95, l.max), (50.5, 95.0, 100.0));
        let l = Spread::of(&[]);
        assert!(l.median.is_nan() && l.p95.is_nan() && l.max.is_nan());
    }
}
