//! (d) Scaling: the first plan's time against the map's size, from about 10^3 to 10^7 cells: a
//! 32 x 32 crop, every Moving AI map (uniform costs), and building maps with the paper's band
//! costs: the built-in floor, Willow Garage at 0.1 m and refined to 5 cm and 2.5 cm, the two
//! 5 cm SLAM maps (basement hallways, Levine) and Levine refined to 2.5 cm. On each map D* Lite
//! (construction, first compute and path), our A* and `pathfinding`'s A* plan the same seeded
//! pairs (on a refined map: the pairs of its coarse map, moved to the refined cells), and all
//! three costs must agree.

use super::cases::{self, fxhash, Coords, MapCase};
use super::first_plan::first_plan;
use super::refine::{refine, refined_cell};
use super::{Options, Progress};
use crate::stats::ratio;
use crate::BenchError;
use serde::Serialize;
use std::path::{Path, PathBuf};
use wmr_nav::cost::CostParams;
use wmr_nav::map::movingai::Scenario;
use wmr_nav::map::{MapParams, OccupancyGrid};
use wmr_nav::plan::astar;

/// Seeded pairs per building map (the longest of the Moving AI scenarios and of these is added).
const PAIRS: usize = 3;
/// Maps above this many cells are timed once, whatever `reps` says.
const ONE_REP_CELLS: usize = 2_000_000;

/// One map of the scaling run. Times are means per plan, ms.
#[derive(Debug, Clone, Serialize)]
pub struct ScalingRow {
    /// Map name.
    pub map: String,
    /// Cell edge, m (`None` for Moving AI maps, which have none).
    pub resolution_m: Option<f64>,
    /// Cells.
    pub cells: usize,
    /// Plans timed (each planner).
    pub plans: usize,
    /// D* Lite, construction, first compute and path.
    pub dstar_ms: f64,
    /// Our A*.
    pub astar_ms: f64,
    /// `pathfinding`'s A*.
    pub pathfinding_ms: f64,
    /// D* Lite's expansions per plan.
    pub dstar_expansions: f64,
    /// D* Lite's compute time per expansion, ns.
    pub ns_per_expansion: f64,
    /// `dstar_ms / pathfinding_ms`.
    pub first_plan_ratio_vs_pathfinding: f64,
    /// Peak bytes per cell of D* Lite's construction and first plan (cost map included).
    pub bytes_per_cell: f64,
    /// Plans whose costs disagree between the three planners or miss the known optimum.
    pub cost_disagreements: usize,
}

/// A building map to load: its spec, name, map parameters and refinement factor.
struct BuildingSpec {
    path: PathBuf,
    name: &'static str,
    params: MapParams,
    refine: usize,
}

/// The scaling run over the data folder's Moving AI maps (`movingai_dir`) and building maps
/// (`../ros-maps` beside it), smallest map first.
///
/// # Errors
/// A map or scenario file that does not load.
pub fn scaling(
    movingai_dir: &Path,
    opts: &Options,
    progress: &mut dyn FnMut(Progress<'_>),
) -> Result<Vec<ScalingRow>, BenchError> {
    let movingai = cases::load_cases(movingai_dir, &opts.maps, progress)?;
    let mut rows = Vec::new();
    if let Some((crop, s, g)) = movingai.first().and_then(|c| cases::crop_case(c, 32)) {
        rows.push(row(&with_pair(crop, s, g), None, opts, progress));
    }
    for case in &movingai {
        let (picks, _) = cases::sample(case, PAIRS, opts.seed);
        let mut sub = case.clone();
        sub.scens = picks.iter().map(|&i| case.scens[i].clone()).collect();
        rows.push(row(&sub, None, opts, progress));
    }
    let floor = cases::building_case("builtin:floor", "floor-band", PAIRS, opts.seed)?;
    rows.push(row(&floor, Some(0.2), opts, progress));
    let ros = movingai_dir.parent().map(|d| d.join("ros-maps")).unwrap_or_default();
    for spec in building_specs(&ros) {
        if spec.path.is_file() && cases::selected(&opts.maps, spec.name) {
            let (case, res) = refined_case(&spec, opts.seed)?;
            rows.push(row(&case, Some(res), opts, progress));
        }
    }
    rows.sort_by_key(|r| r.cells);
    Ok(rows)
}

fn building_specs(ros: &Path) -> Vec<BuildingSpec> {
    let willow = ros.join("willow-2010-02-18-0.10.yaml");
    let levine = ros.join("levine.yaml");
    // Levine's exterior is free at the YAML's thresholds; this closes it (see `MapParams`).
    let closed = MapParams { free_thresh: Some(0.02), ..MapParams::default() };
    let spec = |path: &PathBuf, name, params: &MapParams, refine| BuildingSpec {
        path: path.clone(),
        name,
        params: params.clone(),
        refine,
    };
    let plain = MapParams::default();
    vec![
        spec(&willow, "willow-0.10-band", &plain, 1),
        spec(&willow, "willow-0.05-refined-band", &plain, 2),
        spec(&ros.join("basement_hallways_5cm.yml"), "basement-0.05-band", &plain, 1),
        spec(&levine, "levine-0.05-band", &closed, 1),
        spec(&willow, "willow-0.025-refined-band", &plain, 4),
        spec(&levine, "levine-0.025-refined-band", &closed, 2),
    ]
}

/// A map case with the one scenario `s` to `g` (its optimum from our A*).
fn with_pair(mut case: MapCase, s: usize, g: usize) -> MapCase {
    case.scens = pairs_to_scens(&case, &[(case.costs.coords(s), case.costs.coords(g))]);
    case
}

/// Scenarios for pairs of cells, their optima from our A* (pairs without a path are dropped).
fn pairs_to_scens(case: &MapCase, pairs: &[(Coords, Coords)]) -> Vec<Scenario> {
    let m = &case.costs;
    pairs
        .iter()
        .filter_map(|&(s, g)| {
            let (si, gi) = (m.index(s.0, s.1), m.index(g.0, g.1));
            let (_, c) = astar(m, si, gi).ok()?.found?;
            Some(Scenario {
                line: 0,
                bucket: 0,
                map_name: case.name.clone(),
                width: m.width(),
                height: m.height(),
                start: s,
                goal: g,
                optimal: c,
                optimal_decimals: 16,
            })
        })
        .enumerate()
        .map(|(i, sc)| Scenario { line: i + 1, ..sc })
        .collect()
}

fn load(spec: &BuildingSpec) -> Result<OccupancyGrid, BenchError> {
    let s = spec.path.display().to_string();
    wmr_nav::map::load(&s, &spec.params).map_err(|source| BenchError::Map { spec: s, source })
}

/// A building map with band costs, refined `spec.refine` times, with the seeded pairs of the
/// coarse map; and its resolution.
fn refined_case(spec: &BuildingSpec, seed: u64) -> Result<(MapCase, f64), BenchError> {
    let coarse = load(spec)?;
    let band = |grid: &OccupancyGrid| {
        wmr_nav::cost::build(grid, &CostParams::default(), spec.params.unknown_blocked)
            .map(|l| l.into_costmap())
            .map_err(|source| BenchError::Cost { spec: spec.name.to_string(), source })
    };
    let coarse_case = MapCase {
        name: spec.name.to_string(),
        path: spec.path.clone(),
        costs: band(&coarse)?,
        scens: Vec::new(),
    };
    let pairs = cases::seeded_pairs(&coarse_case.costs, PAIRS + 1, seed ^ fxhash(spec.name));
    let fine = refine(&coarse, spec.refine);
    let k = spec.refine;
    let mut case = MapCase { costs: band(&fine)?, ..coarse_case };
    let moved: Vec<_> =
        pairs.iter().map(|&(s, g, _)| (refined_cell(s, k), refined_cell(g, k))).collect();
    case.scens = pairs_to_scens(&case, &moved);
    Ok((case, fine.resolution()))
}

/// Times the first plans of every scenario of `case`.
fn row(
    case: &MapCase,
    resolution_m: Option<f64>,
    opts: &Options,
    progress: &mut dyn FnMut(Progress<'_>),
) -> ScalingRow {
    let picks: Vec<usize> = (0..case.scens.len()).collect();
    let longest = (0..case.scens.len())
        .max_by(|&a, &b| case.scens[a].optimal.total_cmp(&case.scens[b].optimal))
        .unwrap_or(0);
    let cells = case.costs.len();
    progress(Progress::FirstPlans { map: &case.name, cells, scenarios: picks.len() });
    let reps = if opts.quick || cells > ONE_REP_CELLS { 1 } else { opts.reps };
    let fp = first_plan(case, &picks, longest, reps, progress);
    let n = picks.len().max(1) as f64;
    ScalingRow {
        map: case.name.clone(),
        resolution_m,
        cells,
        plans: picks.len(),
        dstar_ms: fp.dstar_s * 1e3 / n,
        astar_ms: fp.astar_s * 1e3 / n,
        pathfinding_ms: fp.pf_s * 1e3 / n,
        dstar_expansions: fp.dstar_exp as f64 / n,
        ns_per_expansion: ratio(fp.dstar_compute_s * 1e9, fp.dstar_exp as f64),
        first_plan_ratio_vs_pathfinding: ratio(fp.dstar_s, fp.pf_s),
        bytes_per_cell: fp.bytes_per_cell,
        cost_disagreements: fp.disagreements + fp.mismatched_optimal,
    }
}
