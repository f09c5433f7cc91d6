//! The maps the planner benchmark runs on and the scenarios it samples from them.

use super::Progress;
use crate::movingai::{check_scenarios, uniform_costs};
use crate::BenchError;
use std::path::{Path, PathBuf};
use wmr_nav::cost::{CostMap, CostParams};
use wmr_nav::map::movingai::{self, Scenario};
use wmr_nav::map::MapParams;
use wmr_nav::plan::astar;
use wmr_nav::rng::Rng;

/// A map and its scenarios.
#[derive(Debug, Clone)]
pub(crate) struct MapCase {
    pub(crate) name: String,
    pub(crate) path: PathBuf,
    pub(crate) costs: CostMap,
    pub(crate) scens: Vec<Scenario>,
}

/// Whether `name` passes the map filter (empty: every map).
pub(crate) fn selected(filter: &[String], name: &str) -> bool {
    filter.is_empty() || filter.iter().any(|f| name.contains(f.as_str()))
}

/// The Moving AI maps of `dir` that have a `.scen` file and pass the filter, with uniform costs,
/// smallest first.
pub(crate) fn load_cases(
    dir: &Path,
    filter: &[String],
    progress: &mut dyn FnMut(Progress<'_>),
) -> Result<Vec<MapCase>, BenchError> {
    let mut scen_files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| BenchError::io(format!("cannot list {}", dir.display()), e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "scen"))
        .collect();
    scen_files.sort();
    let mut out = Vec::new();
    for sf in scen_files {
        let scens = movingai::load_scen(&sf)?;
        let Some(first) = scens.first() else { continue };
        let map_path = dir.join(first.map_basename());
        let name = first.map_basename().trim_end_matches(".map").to_string();
        if !selected(filter, &name) {
            continue;
        }
        if !map_path.is_file() {
            progress(Progress::SkippedScen { scen: &sf, map: &map_path });
            continue;
        }
        let grid = movingai::load_map(&map_path)?;
        check_scenarios(&grid, &scens)?;
        out.push(MapCase { name, path: map_path, costs: uniform_costs(&grid), scens });
    }
    out.sort_by_key(|c| c.costs.len());
    Ok(out)
}

/// A map without scenarios (a ROS map or the built-in floor) with band costs: seeded random pairs
/// of free cells joined by a path, their "optimal" lengths from our A*.
pub(crate) fn building_case(
    spec: &str,
    name: &str,
    pairs: usize,
    seed: u64,
) -> Result<MapCase, BenchError> {
    let params = MapParams::default();
    let grid = wmr_nav::map::load(spec, &params)
        .map_err(|source| BenchError::Map { spec: spec.to_string(), source })?;
    let layer = wmr_nav::cost::build(&grid, &CostParams::default(), params.unknown_blocked)
        .map_err(|source| BenchError::Cost { spec: spec.to_string(), source })?;
    let costs = layer.costmap().clone();
    let scens = seeded_pairs(&costs, pairs + 1, seed ^ fxhash(name))
        .into_iter()
        .enumerate()
        .map(|(k, (start, goal, optimal))| Scenario {
            line: k + 1,
            bucket: 0,
            map_name: name.to_string(),
            width: costs.width(),
            height: costs.height(),
            start,
            goal,
            optimal,
            optimal_decimals: 16,
        })
        .collect();
    Ok(MapCase { name: name.to_string(), path: PathBuf::from(spec), costs, scens })
}

/// A cell as (column, row).
pub(crate) type Coords = (usize, usize);

/// Up to `n` seeded random pairs of free cells joined by a path: `(start, goal, cost)`, the cost
/// from our A* (at most `50 n` pairs are tried).
pub(crate) fn seeded_pairs(costs: &CostMap, n: usize, seed: u64) -> Vec<(Coords, Coords, f64)> {
    let free: Vec<usize> = (0..costs.len()).filter(|&i| !costs.is_blocked(i)).collect();
    let mut rng = Rng::new(seed);
    let mut out = Vec::new();
    let mut tries = 0;
    while out.len() < n && tries < 50 * n && !free.is_empty() {
        tries += 1;
        let (s, g) = (free[rng.below(free.len())], free[rng.below(free.len())]);
        if let Some((_, c)) = astar(costs, s, g).ok().and_then(|r| r.found) {
            out.push((costs.coords(s), costs.coords(g), c));
        }
    }
    out
}

/// The seeded sample of `k` scenario indices (among those with a path), plus the longest; and
/// the longest.
pub(crate) fn sample(case: &MapCase, k: usize, seed: u64) -> (Vec<usize>, usize) {
    let with_path: Vec<usize> =
        (0..case.scens.len()).filter(|&i| case.scens[i].optimal >= 0.0).collect();
    let longest = *with_path
        .iter()
        .max_by(|&&a, &&b| case.scens[a].optimal.total_cmp(&case.scens[b].optimal))
        .unwrap_or(&0);
    let mut rng = Rng::new(seed ^ fxhash(&case.name));
    let mut picked: Vec<usize> = Vec::new();
    while picked.len() < k.min(with_path.len()) {
        let i = with_path[rng.below(with_path.len())];
        if !picked.contains(&i) && i != longest {
            picked.push(i);
        }
        if picked.len() + 1 >= with_path.len() {
            break;
        }
    }
    picked.push(longest);
    (picked, longest)
}

/// FNV-1a of a name: the per-map part of the seeds.
pub(crate) fn fxhash(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x1000_0000_01b3))
}

/// The centre `n x n` of a map, as a map of its own with one scenario: from the free cell nearest
/// its top-left corner to the reachable cell farthest from it (the external peer is quadratic in
/// the number of cells, so it only runs on such a crop). `None` if the crop has no free cell.
pub(crate) fn crop_case(case: &MapCase, n: usize) -> Option<(MapCase, usize, usize)> {
    let m = &case.costs;
    let (w, h) = (n.min(m.width()), n.min(m.height()));
    let (x0, y0) = ((m.width() - w) / 2, (m.height() - h) / 2);
    let levels: Vec<u8> = (0..w * h).map(|i| m.level(m.index(x0 + i % w, y0 + i / w))).collect();
    let costs = CostMap::from_levels(w, h, levels, *m.table());
    let s = (0..w * h).filter(|&i| !costs.is_blocked(i)).min_by_key(|&i| (i % w) + (i / w))?;
    let g = (0..w * h)
        .filter_map(|i| astar(&costs, s, i).ok()?.found.map(|(_, c)| (i, c)))
        .max_by(|a, b| a.1.total_cmp(&b.1))?
        .0;
    let name = format!("{}-centre{n}", case.name);
    Some((MapCase { name, path: case.path.clone(), costs, scens: Vec::new() }, s, g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sample_is_seeded_and_ends_with_the_longest() {
        let case = building_case("builtin:floor", "floor-band", 10, 1).unwrap();
        assert_eq!(case.scens.len(), 11);
        let (picks, longest) = sample(&case, 4, 1);
        assert_eq!(picks.len(), 5);
        assert_eq!(picks.last(), Some(&longest));
        assert_eq!(sample(&case, 4, 1), (picks.clone(), longest));
        let top = case.scens.iter().map(|s| s.optimal).fold(f64::MIN, f64::max);
        assert_eq!(case.scens[longest].optimal, top);
        assert_eq!(building_case("builtin:floor", "floor-band", 10, 1).unwrap().scens, case.scens);
    }

    #[test]
    fn a_crop_joins_a_free_start_to_a_reachable_goal() {
        let case = building_case("builtin:floor", "floor-band", 1, 1).unwrap();
        let (crop, s, g) = crop_case(&case, 24).unwrap();
        assert_eq!((crop.costs.width(), crop.costs.height()), (24, 24));
        assert!(!crop.costs.is_blocked(s) && s != g);
        assert!(astar(&crop.costs, s, g).unwrap().found.is_some());
    }
}
