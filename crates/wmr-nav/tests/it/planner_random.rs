//! Seeded random tests of D* Lite against the A* oracle: random grids (densities, one-cell-thick
//! walls, penalty levels), random sequences of cell changes (block, free, change level, including
//! the start, the goal and the cells beside the path's diagonal steps) and start moves along the
//! current path. After every replan D* Lite's cost equals A*'s from the current start on the current
//! map, and its path is connected, collision-free, never cuts a corner and costs what it reports.

use wmr_nav::cost::{CostMap, LETHAL, MOVES};
use wmr_nav::plan::{astar, DStarLite};
use wmr_nav::rng::Rng;

fn table() -> [f64; 256] {
    let mut t = CostMap::default_table();
    t[1] = 0.5;
    t[2] = 1.0;
    t[3] = 2.5;
    t[4] = 0.25;
    t[5] = 7.0;
    t
}

fn random_level(rng: &mut Rng) -> u8 {
    match rng.below(10) {
        0..=3 => LETHAL,
        4..=5 => 1 + rng.below(5) as u8,
        _ => 0,
    }
}

fn random_map(rng: &mut Rng) -> CostMap {
    let w = 3 + rng.below(38);
    let h = 3 + rng.below(38);
    random_map_of(rng, w, h)
}

fn random_map_of(rng: &mut Rng, w: usize, h: usize) -> CostMap {
    let density = [0.0, 0.05, 0.15, 0.3, 0.45][rng.below(5)];
    let penalised = [0.0, 0.0, 0.2, 0.6][rng.below(4)];
    let mut levels: Vec<u8> = (0..w * h)
        .map(|_| {
            if rng.chance(density) {
                LETHAL
            } else if rng.chance(penalised) {
                1 + rng.below(5) as u8
            } else {
                0
            }
        })
        .collect();
    // One-cell-thick walls: straight lines with a few gaps, and diagonal staircases.
    for _ in 0..rng.below(4) {
        let vertical = rng.chance(0.5);
        let at = rng.below(if vertical { w } else { h });
        let len = if vertical { h } else { w };
        for k in 0..len {
            if rng.chance(0.85) {
                let i = if vertical { k * w + at } else { at * w + k };
                levels[i] = LETHAL;
            }
        }
    }
    if rng.chance(0.3) {
        let (c0, r0) = (rng.below(w), rng.below(h));
        for k in 0..w.min(h) {
            let (c, r) = (c0 + k, r0 + k);
            if c < w && r < h && rng.chance(0.9) {
                levels[r * w + c] = LETHAL;
            }
        }
    }
    CostMap::from_levels(w, h, levels, table())
}

/// Checks the planner against A* after a compute; returns the planner's path.
fn check(p: &mut DStarLite, ctx: &str) -> Option<Vec<usize>> {
    let found = p.compute();
    let costs = p.costs();
    let oracle = astar(costs, p.start(), p.goal()).unwrap();
    match &oracle.found {
        None => {
            assert!(!found, "{ctx}: D* Lite found a path where A* found none");
            assert!(p.cost().is_infinite());
            assert_eq!(p.path(), None);
            assert_eq!(p.clone().plan(), None, "{ctx}");
            None
        }
        Some((_, a_cost)) => {
            assert!(found, "{ctx}: D* Lite found no path, A* cost {a_cost}");
            let cost = p.cost();
            assert!(
                (cost - a_cost).abs() <= 1e-9 * a_cost.max(1.0),
                "{ctx}: D* Lite cost {cost} vs A* {a_cost}"
            );
            let path = p.path().unwrap_or_else(|| panic!("{ctx}: no path extracted"));
            assert_eq!(path[0], p.start(), "{ctx}");
            assert_eq!(*path.last().unwrap(), p.goal(), "{ctx}");
            for &c in &path {
                assert!(!costs.is_blocked(c), "{ctx}: path through a blocked cell");
            }
            for w in path.windows(2) {
                let (a, b) = (costs.coords(w[0]), costs.coords(w[1]));
                assert!(a.0.abs_diff(b.0) <= 1 && a.1.abs_diff(b.1) <= 1 && w[0] != w[1]);
                if a.0 != b.0 && a.1 != b.1 {
                    let side1 = costs.index(b.0, a.1);
                    let side2 = costs.index(a.0, b.1);
                    assert!(
                        !costs.is_blocked(side1) && !costs.is_blocked(side2),
                        "{ctx}: corner cut"
                    );
                }
            }
            let pc = costs.path_cost(&path).unwrap_or_else(|| panic!("{ctx}: invalid edge"));
            assert!((pc - cost).abs() <= 1e-9 * cost.max(1.0), "{ctx}: path cost {pc} vs {cost}");
            // One call gives the same plan; with nothing pending it expands nothing.
            let plan = p.clone().plan().unwrap_or_else(|| panic!("{ctx}: plan() found none"));
            assert_eq!((&plan.cells, plan.cost, plan.expansions), (&path, cost, 0), "{ctx}");
            Some(path)
        }
    }
}

/// Cells beside the diagonal steps of a path (the corner rule's cells).
fn diagonal_sides(costs: &CostMap, path: &[usize]) -> Vec<usize> {
    let mut out = Vec::new();
    for w in path.windows(2) {
        let (a, b) = (costs.coords(w[0]), costs.coords(w[1]));
        if a.0 != b.0 && a.1 != b.1 {
            out.push(costs.index(b.0, a.1));
            out.push(costs.index(a.0, b.1));
        }
    }
    out
}

fn run_case(seed: u64, steps: usize, restart_floor: Option<u64>) -> u64 {
    let mut rng = Rng::new(seed);
    let map = random_map(&mut rng);
    run_on(map, rng, seed, steps, restart_floor)
}

/// One seeded sequence of changes and moves on `map`, with the planner's restart floor if given
/// (see `DStarLite::set_restart_floor`); the planner's restarts.
fn run_on(map: CostMap, mut rng: Rng, seed: u64, steps: usize, restart_floor: Option<u64>) -> u64 {
    let n = map.len();
    let mut start = rng.below(n);
    let goal = rng.below(n);
    // Mostly free start and goal, sometimes blocked.
    let mut map = map;
    if !rng.chance(0.1) {
        map.set_level(start, 0);
    }
    if !rng.chance(0.1) {
        map.set_level(goal, 0);
    }
    let mut p = DStarLite::new(map, start, goal).unwrap();
    if let Some(floor) = restart_floor {
        p.set_restart_floor(floor);
    }
    let mut path = check(&mut p, &format!("seed {seed} initial"));
    for step in 0..steps {
        let ctx = format!("seed {seed} step {step}");
        match rng.below(10) {
            // Move the start along the current path.
            0..=2 => {
                if let Some(pa) = &path {
                    if pa.len() > 1 {
                        let k = 1 + rng.below(3.min(pa.len() - 1));
                        start = pa[k];
                        p.move_start(start).unwrap();
                    }
                }
            }
            // Change cells beside the diagonal steps of the path.
            3 => {
                if let Some(pa) = &path {
                    let sides = diagonal_sides(p.costs(), pa);
                    if !sides.is_empty() {
                        let c = sides[rng.below(sides.len())];
                        let lvl = random_level(&mut rng);
                        p.update_cells(&[(c, lvl)]).unwrap();
                    }
                }
            }
            // Change cells on the path.
            4 => {
                if let Some(pa) = &path {
                    let c = pa[rng.below(pa.len())];
                    let lvl = random_level(&mut rng);
                    p.update_cells(&[(c, lvl)]).unwrap();
                }
            }
            // The start or the goal.
            5 => {
                let c = if rng.chance(0.5) { p.start() } else { p.goal() };
                let lvl = if p.costs().is_blocked(c) { rng.below(3) as u8 } else { LETHAL };
                p.update_cells(&[(c, lvl)]).unwrap();
            }
            // A batch of random cells, some repeated, some unchanged.
            _ => {
                let k = 1 + rng.below(12);
                let changes: Vec<(usize, u8)> =
                    (0..k).map(|_| (rng.below(n), random_level(&mut rng))).collect();
                p.update_cells(&changes).unwrap();
            }
        }
        // Sometimes move several times before replanning.
        if rng.chance(0.2) {
            continue;
        }
        path = check(&mut p, &ctx);
    }
    check(&mut p, &format!("seed {seed} final"));
    p.stats().restarts
}

#[test]
fn dstar_lite_matches_astar_after_random_changes() {
    for seed in 0..400 {
        run_case(seed, 40, None);
    }
}

/// The same sequences with no floor to the restarts from scratch (an incremental compute that
/// raises more than a quarter of the settled cells starts again), so that they happen on these
/// small maps too: restarted or not, every replan matches A*.
#[test]
fn dstar_lite_matches_astar_after_random_changes_with_restarts() {
    let restarts: u64 = (0..400).map(|seed| run_case(seed, 40, Some(0))).sum();
    assert!(restarts > 0, "no compute restarted: the test tests nothing");
}

/// The same on maps wide enough for the planner's strip layout (2048 cells and more; see
/// `plan::layout`), whose strips' edge columns, padded last strip and moves across strips the
/// narrow maps above never reach. The walls and the changes are the narrow maps' ones.
#[test]
fn dstar_lite_matches_astar_after_random_changes_on_wide_maps() {
    for seed in 0..60 {
        let mut rng = Rng::new(1000 + seed);
        let (w, h) = (2048 + rng.below(150), 3 + rng.below(10));
        let map = random_map_of(&mut rng, w, h);
        run_on(map, rng, seed, 40, None);
    }
}

#[test]
fn dstar_lite_matches_astar_on_fresh_random_maps() {
    let mut rng = Rng::new(2024);
    for case in 0..300 {
        let map = random_map(&mut rng);
        let n = map.len();
        for _ in 0..3 {
            let (s, g) = (rng.below(n), rng.below(n));
            let mut p = DStarLite::new(map.clone(), s, g).unwrap();
            check(&mut p, &format!("case {case}"));
        }
    }
}

#[test]
fn moves_order_is_the_tie_breaking_order() {
    // On an open 3x3 map the path from the centre's west neighbour to the east neighbour goes
    // straight through the centre (the first of the equal-cost options in MOVES order).
    let m = CostMap::from_blocked(3, 3, &[false; 9]);
    let mut p = DStarLite::new(m, 3, 5).unwrap();
    assert!(p.compute());
    assert_eq!(p.path(), Some(vec![3, 4, 5]));
    assert_eq!(MOVES[0], (1, 0, 1.0));
}
