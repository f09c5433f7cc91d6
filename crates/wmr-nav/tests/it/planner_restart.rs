//! D* Lite's restart from scratch: an incremental compute that raises more than a quarter of the
//! cells whose g is finite (and at least the planner's floor) starts again from the robot. It
//! finds A*'s cost, and the repair it abandons would have found the same. (The random change
//! sequences of `planner_random` run with restarts too.)

use wmr_nav::cost::{CostMap, LETHAL};
use wmr_nav::plan::{astar, DStarLite};

/// A wall with two gaps between the start and the goal; the planner goes through the near gap,
/// which then closes, so that every cell it settled on the start's side is raised: past the
/// floor, the compute starts again from scratch and finds the way through the far gap, at A*'s
/// cost; with no floor it repairs to the same cost.
#[test]
fn a_closed_gap_restarts_the_search_at_astars_cost() {
    let (w, h) = (40, 20);
    let mut blocked = vec![false; w * h];
    for y in 0..h {
        if y != 10 && y != 1 {
            blocked[y * w + 30] = true;
        }
    }
    let map = CostMap::from_blocked(w, h, &blocked);
    let (s, g) = (map.index(2, 10), map.index(37, 10));
    let mut costs = Vec::new();
    for floor in [0, u64::MAX] {
        let mut p = DStarLite::new(map.clone(), s, g).unwrap();
        p.set_restart_floor(floor);
        assert!(p.compute());
        let gap = p.costs().index(30, 10);
        p.update_cells(&[(gap, LETHAL)]).unwrap();
        let plan = p.plan().expect("the far gap");
        let oracle = astar(p.costs(), s, g).unwrap().found.unwrap().1;
        assert!((plan.cost - oracle).abs() < 1e-9, "floor {floor}: {} against {oracle}", plan.cost);
        assert!(p.costs().path_cost(&plan.cells).is_some());
        assert_eq!(p.stats().restarts, u64::from(floor == 0), "floor {floor}");
        costs.push(plan.cost);
    }
    assert_eq!(costs[0], costs[1]);
}
