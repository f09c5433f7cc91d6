//! The planner benchmark, side by side with the baselines.
//!
//! (a) **First plan**: our D* Lite (construction, first `compute` and the path with its cost) and
//! our A*, each against `pathfinding::directed::astar::astar` on the same grid and costs (all
//! three give the path and its cost), over a seeded sample of scenarios of every Moving AI map
//! found (plus each map's longest scenario), the built-in floor and a real building map (band
//! costs, seeded pairs); all three costs must agree (and match the `.scen` optimal length).
//!
//! (b) **Navigation with replanning**: the robot moves one cell at a time
//! along its current path and senses the true map within 10 cells. (b1) freespace assumption: it
//! starts knowing nothing (all free); (b2) it knows the map, and seeded random blobs of obstacles
//! that are not on it are sensed. After every sensed change, D* Lite replans incrementally and A*
//! replans from scratch on the same knowledge; both must give the same cost. The external
//! incremental peer, `rust_robotics_planning::d_star_lite::DStarLite`, replays the same runs on
//! the centre of the smallest map in a child process with a time budget (see [`PeerCommand`]).
//!
//! (c) **Memory**: all bytes allocated by D* Lite (its cost map included) during construction and
//! the first plan, at the peak, per cell, through [`crate::alloc`]; ns per expansion, for first
//! plans and for replanning separately.
//!
//! (d) **Scaling** ([`scaling()`], a run of its own): the first plan's time against the map's size,
//! 10^3 to 10^7 cells, building maps refined to 5 cm and 2.5 cm included.
//!
//! [`run`] returns a [`PlannerReport`]; its `cost_disagreements` is the benchmark's verdict.

mod cases;
mod first_plan;
mod peer;
mod refine;
mod replay;
mod result;
mod scaling;
mod world;

#[cfg(test)]
mod tests;

pub use peer::PeerCommand;
pub use result::{LongestScenario, MapRow, PeerRow, PlannerReport, ReplanningRun, Spread};
pub use scaling::{scaling, ScalingRow};
pub use world::Setup;

use crate::stats::{median, ratio};
use crate::BenchError;
use cases::MapCase;
use first_plan::FirstPlan;
use std::path::Path;

/// Side of the crop of the smallest map the external peer runs on (cells).
pub const PEER_CROP: usize = 24;
/// Maps on which the replanning runs go in a quick run (cells).
const QUICK_NAV_MAX_CELLS: usize = 70_000;
/// The replanning runs skip maps larger than this unless maps are chosen (cells): repeated A* on
/// them is slow.
const NAV_MAX_CELLS: usize = 300_000;
/// The peer's name in the results.
const PEER_CRATE: &str = "rust_robotics_planning 0.1 d_star_lite::DStarLite";

/// What to run.
#[derive(Debug, Clone)]
pub struct Options {
    /// Only the maps whose name contains one of these (empty: every map).
    pub maps: Vec<String>,
    /// Quick run: 3 sampled scenarios per map, one timing repetition, replanning runs on the
    /// small maps only.
    pub quick: bool,
    /// Scenarios sampled per map for the first-plan comparison (the longest is added).
    pub samples: usize,
    /// Timing repetitions of each first plan (the fastest is kept).
    pub reps: usize,
    /// Skip the replanning runs (b) and the external peer.
    pub first_plan_only: bool,
    /// Wall-clock budget of the external peer per replanning run, s (0: no peer).
    pub peer_budget_s: f64,
    /// How to start the external peer's child process (`None`: no peer).
    pub peer: Option<PeerCommand>,
    /// Seed of every random choice.
    pub seed: u64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            maps: Vec::new(),
            quick: false,
            samples: 8,
            reps: 3,
            first_plan_only: false,
            peer_budget_s: 30.0,
            peer: None,
            seed: 1,
        }
    }
}

/// What the benchmark is doing, for a progress display.
#[derive(Debug)]
#[non_exhaustive]
pub enum Progress<'a> {
    /// A `.scen` file whose map is missing is skipped.
    SkippedScen {
        /// The `.scen` file.
        scen: &'a Path,
        /// The map it names.
        map: &'a Path,
    },
    /// The first plans of a map start.
    FirstPlans {
        /// The map.
        map: &'a str,
        /// Its cells.
        cells: usize,
        /// Scenarios to plan.
        scenarios: usize,
    },
    /// The planners disagree on a scenario's cost.
    CostDisagreement {
        /// The map.
        map: &'a str,
        /// The scenario's line.
        line: usize,
        /// D* Lite's cost.
        dstar: Option<f64>,
        /// Our A*'s cost.
        astar: Option<f64>,
        /// `pathfinding`'s cost.
        pathfinding: Option<f64>,
    },
    /// A replanning run starts.
    Replanning {
        /// The map.
        map: &'a str,
        /// The set-up.
        setup: Setup,
        /// The scenario's line.
        line: usize,
    },
    /// A map is done.
    MapDone(&'a MapRow),
    /// The external peer starts on a run.
    Peer {
        /// The map (the crop).
        map: &'a str,
        /// The set-up.
        setup: Setup,
        /// Its budget, s.
        budget_s: f64,
    },
    /// The external peer could not run (the benchmark goes on without it).
    PeerFailed(&'a BenchError),
}

/// Runs the benchmark on the Moving AI maps of `movingai_dir` (the `movingai` folder of the data
/// folder; `../ros-maps` beside it gives the real building map) and the built-in floor.
///
/// # Errors
/// A map or scenario file that does not load, a scenario off its map, or no map selected.
pub fn run(
    movingai_dir: &Path,
    opts: &Options,
    progress: &mut dyn FnMut(Progress<'_>),
) -> Result<PlannerReport, BenchError> {
    let movingai_cases = cases::load_cases(movingai_dir, &opts.maps, progress)?;
    let peer_case = movingai_cases.first().and_then(|c| cases::crop_case(c, PEER_CROP));
    let mut cases = movingai_cases;
    cases.extend(building_cases(movingai_dir, opts)?);
    cases.sort_by_key(|c| c.costs.len());
    if cases.is_empty() {
        return Err(BenchError::NoMap(movingai_dir.to_path_buf()));
    }
    let mut totals = Totals::default();
    let mut maps = Vec::new();
    for case in &cases {
        let row = bench_map(case, opts, &mut totals, progress);
        progress(Progress::MapDone(&row));
        maps.push(row);
    }
    let mut peer = Vec::new();
    if let (Some(cmd), Some((case, s, g))) = (&opts.peer, &peer_case) {
        if !opts.first_plan_only && opts.peer_budget_s > 0.0 {
            peer = peer_rows(cmd, case, *s, *g, opts, &mut totals, progress);
        }
    }
    Ok(totals.report(peer, maps, cases.last().map(|c| c.name.clone())))
}

/// The child side of the external peer: rebuilds the run of `spec` (given by the parent as the
/// last argument of [`PeerCommand`]), replays it with the peer and writes one JSON line per plan
/// to `out`.
///
/// # Errors
/// A bad spec, a map that does not load, or output that cannot be written.
pub fn peer_child(spec: &str, out: &mut dyn std::io::Write) -> Result<(), BenchError> {
    peer::protocol::child(spec, out)
}

/// The built-in floor and, if the data folder has it, the Willow Garage map, with the paper's
/// band costs (if they pass the map filter).
fn building_cases(movingai_dir: &Path, opts: &Options) -> Result<Vec<MapCase>, BenchError> {
    let ros = movingai_dir.parent().map(|d| d.join("ros-maps/willow-2010-02-18-0.10.yaml"));
    let mut specs = vec![("builtin:floor".to_string(), "floor-band")];
    if let Some(r) = ros.filter(|r| r.is_file()) {
        specs.push((r.display().to_string(), "willow-0.10-band"));
    }
    specs
        .into_iter()
        .filter(|(_, name)| cases::selected(&opts.maps, name))
        .map(|(spec, name)| cases::building_case(&spec, name, opts.samples.max(3), opts.seed))
        .collect()
}

/// Sums over the maps for the summary.
#[derive(Debug, Default)]
struct Totals {
    disagreements: usize,
    d_ratios: Vec<(f64, String)>,
    a_ratios: Vec<f64>,
    dstar_compute_s: f64,
    dstar_exp: u64,
    /// D* Lite's compute time and expansions over all replanning runs.
    replan_compute_s: f64,
    replan_exp: u64,
    bytes_per_cell: f64,
    berlin_longest_ms: Option<f64>,
    /// Per set-up: D* Lite s, A* s, D* Lite expansions, A* expansions.
    replanning: [(f64, f64, u64, u64); 2],
}

impl Totals {
    fn add_first_plan(&mut self, name: &str, fp: &FirstPlan) {
        self.disagreements += fp.disagreements + fp.mismatched_optimal;
        self.d_ratios.push((ratio(fp.dstar_s, fp.pf_s), name.to_string()));
        self.a_ratios.push(ratio(fp.astar_s, fp.pf_s));
        self.dstar_compute_s += fp.dstar_compute_s;
        self.dstar_exp += fp.dstar_exp;
        self.bytes_per_cell = fp.bytes_per_cell; // maps go smallest first: the largest map's value
        if name == "Berlin_0_1024" {
            self.berlin_longest_ms = fp.longest.as_ref().map(|l| l.dstar_ms);
        }
    }

    fn add_replanning(&mut self, setup: Setup, r: &replay::Replay) {
        self.disagreements += r.disagreements;
        self.replan_compute_s += r.replan_compute_s;
        self.replan_exp += r.replan_exp;
        let t = &mut self.replanning[setup as usize];
        t.0 += r.dstar_s;
        t.1 += r.astar_s;
        t.2 += r.dstar_exp;
        t.3 += r.astar_exp;
    }

    fn report(
        self,
        peer: Vec<PeerRow>,
        maps: Vec<MapRow>,
        largest: Option<String>,
    ) -> PlannerReport {
        let [b1, b2] = self.replanning;
        let worst = self
            .d_ratios
            .iter()
            .filter(|r| r.0.is_finite())
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .cloned();
        PlannerReport {
            peer,
            first_plan_ratio_vs_pathfinding: median(self.d_ratios.iter().map(|r| r.0).collect()),
            first_plan_ratio_vs_pathfinding_max: worst.as_ref().map_or(f64::NAN, |w| w.0),
            first_plan_ratio_vs_pathfinding_max_map: worst.map(|w| w.1),
            astar_ratio_vs_pathfinding: median(self.a_ratios),
            replan_time_ratio_vs_repeated_astar: ratio(b1.0, b1.1),
            replan_expansion_ratio_vs_repeated_astar: ratio(b1.2 as f64, b1.3 as f64),
            replan_time_ratio_vs_repeated_astar_known_map: ratio(b2.0, b2.1),
            replan_expansion_ratio_vs_repeated_astar_known_map: ratio(b2.2 as f64, b2.3 as f64),
            ns_per_expansion: self.dstar_compute_s * 1e9 / self.dstar_exp.max(1) as f64,
            ns_per_expansion_replanning: ratio(self.replan_compute_s * 1e9, self.replan_exp as f64),
            bytes_per_cell: self.bytes_per_cell,
            bytes_per_cell_map: largest,
            berlin_0_1024_longest_ms: self.berlin_longest_ms,
            cost_disagreements: self.disagreements,
            maps,
        }
    }
}

/// One map: first plans, memory and, if the map is small enough, both replanning runs.
fn bench_map(
    case: &MapCase,
    opts: &Options,
    totals: &mut Totals,
    progress: &mut dyn FnMut(Progress<'_>),
) -> MapRow {
    let (samples, reps) = if opts.quick { (3, 1) } else { (opts.samples, opts.reps) };
    let (picks, longest) = cases::sample(case, samples, opts.seed);
    progress(Progress::FirstPlans {
        map: &case.name,
        cells: case.costs.len(),
        scenarios: picks.len(),
    });
    let fp = first_plan::first_plan(case, &picks, longest, reps, progress);
    totals.add_first_plan(&case.name, &fp);
    let mut row = MapRow {
        map: case.name.clone(),
        width: case.costs.width(),
        height: case.costs.height(),
        cells: case.costs.len(),
        first_plan_scenarios: picks.len(),
        dstar_ms: fp.dstar_s * 1e3,
        astar_ms: fp.astar_s * 1e3,
        pathfinding_ms: fp.pf_s * 1e3,
        dstar_expansions: fp.dstar_exp,
        astar_expansions: fp.astar_exp,
        pathfinding_expansions: fp.pf_exp,
        ns_per_expansion: ratio(fp.dstar_compute_s * 1e9, fp.dstar_exp as f64),
        first_plan_ratio_vs_pathfinding: ratio(fp.dstar_s, fp.pf_s),
        astar_ratio_vs_pathfinding: ratio(fp.astar_s, fp.pf_s),
        cost_disagreements: fp.disagreements,
        optimal_mismatches: fp.mismatched_optimal,
        bytes_per_cell: fp.bytes_per_cell,
        longest: fp.longest,
        navigation_freespace: None,
        navigation_known_map: None,
    };
    let replanning = if opts.first_plan_only {
        false
    } else if opts.quick {
        case.costs.len() <= QUICK_NAV_MAX_CELLS
    } else {
        case.costs.len() <= NAV_MAX_CELLS || !opts.maps.is_empty()
    };
    if replanning {
        let sc = &case.scens[longest];
        let (s, g) =
            (case.costs.index(sc.start.0, sc.start.1), case.costs.index(sc.goal.0, sc.goal.1));
        for setup in Setup::ALL {
            progress(Progress::Replanning { map: &case.name, setup, line: sc.line });
            let (truth, known) = world::worlds(case, setup, s, g, opts.seed);
            let r = replay::replay(&truth, known, s, g, true);
            totals.add_replanning(setup, &r);
            let run = Some(replanning_run(sc.line, &r));
            match setup {
                Setup::Freespace => row.navigation_freespace = run,
                Setup::KnownMap => row.navigation_known_map = run,
            }
        }
    }
    row
}

fn replanning_run(line: usize, r: &replay::Replay) -> ReplanningRun {
    ReplanningRun {
        scenario_line: line,
        steps: r.steps,
        replans: r.replans,
        reached_goal: r.reached,
        dstar_ms: r.dstar_s * 1e3,
        astar_ms: r.astar_s * 1e3,
        ns_per_expansion: ratio(r.replan_compute_s * 1e9, r.replan_exp as f64),
        dstar_expansions: r.dstar_exp,
        astar_expansions: r.astar_exp,
        dstar_replan_ms: Spread::of(&r.dstar_replan_ms),
        astar_replan_ms: Spread::of(&r.astar_replan_ms),
        dstar_replan_expansions: Spread::of(&r.dstar_replan_exp),
        astar_replan_expansions: Spread::of(&r.astar_replan_exp),
        time_ratio: ratio(r.dstar_s, r.astar_s),
        expansion_ratio: ratio(r.dstar_exp as f64, r.astar_exp as f64),
        cost_disagreements: r.disagreements,
    }
}

/// The external peer on both replanning runs of the crop `case` (start `s`, goal `g`).
fn peer_rows(
    cmd: &PeerCommand,
    case: &MapCase,
    s: usize,
    g: usize,
    opts: &Options,
    totals: &mut Totals,
    progress: &mut dyn FnMut(Progress<'_>),
) -> Vec<PeerRow> {
    let mut rows = Vec::new();
    for setup in Setup::ALL {
        progress(Progress::Peer { map: &case.name, setup, budget_s: opts.peer_budget_s });
        let (truth, known) = world::worlds(case, setup, s, g, opts.seed);
        let r = replay::replay(&truth, known, s, g, true);
        totals.disagreements += r.disagreements;
        let spec = peer::protocol::PeerSpec {
            map_path: case.path.clone(),
            setup,
            crop: PEER_CROP,
            seed: opts.seed,
        };
        match peer::protocol::run(cmd, &spec, &r.costs, opts.peer_budget_s) {
            Ok(p) => rows.push(PeerRow {
                map: case.name.clone(),
                setup,
                cells: case.costs.len(),
                peer_crate: PEER_CRATE,
                replans: r.replans,
                dstar_ms: r.dstar_s * 1e3,
                astar_ms: r.astar_s * 1e3,
                peer_replans_done: p.events_done,
                peer_finished: p.finished,
                peer_ms: p.seconds * 1e3,
                peer_first_plan_ms: p.first_plan_s.map(|x| x * 1e3),
                peer_time_ratio_vs_ours: ratio(p.seconds, r.dstar_s),
                peer_replans_cost_above_ours: p.cost_above_ours,
                peer_replans_no_path: p.no_path,
            }),
            Err(e) => progress(Progress::PeerFailed(&e)),
        }
    }
    rows
}
