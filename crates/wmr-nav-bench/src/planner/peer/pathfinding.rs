//! The `pathfinding` crate's A* on our planner graph: the first-plan baseline.

use wmr_nav::cost::{CostMap, MOVES};

/// f64 cost with the total order, as `pathfinding` needs.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OrdCost(f64);
impl Eq for OrdCost {}
impl PartialOrd for OrdCost {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OrdCost {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
impl std::ops::Add for OrdCost {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        OrdCost(self.0 + o.0)
    }
}
impl pathfinding::num_traits::Zero for OrdCost {
    fn zero() -> Self {
        OrdCost(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

/// The successors of `u`, computed as a user of the crate would with our cost map: the map's
/// byte of allowed moves (the same one D* Lite reads), fixed index offsets, no allocation.
fn successors(costs: &CostMap, u: usize) -> impl Iterator<Item = (usize, OrdCost)> + '_ {
    let mut out = [(0usize, OrdCost(0.0)); 8];
    let mut n = 0;
    let w = costs.width();
    let mut mask = costs.moves(u);
    while mask != 0 {
        let k = mask.trailing_zeros() as usize;
        mask &= mask - 1;
        let (dc, dr, step) = MOVES[k];
        let j = (u as isize + dr as isize * w as isize + dc as isize) as usize;
        out[n] = (j, OrdCost(step + costs.penalty(j)));
        n += 1;
    }
    out.into_iter().take(n)
}

/// `pathfinding`'s A* from `s` to `g`: the cost (`None`: no path) and the expansions (calls of
/// the successor function).
pub(crate) fn astar(costs: &CostMap, s: usize, g: usize) -> (Option<f64>, u64) {
    let mut calls = 0u64;
    let r = pathfinding::directed::astar::astar(
        &s,
        |&u| {
            calls += 1;
            successors(costs, u)
        },
        |&u| OrdCost(costs.octile(u, g)),
        |&u| u == g,
    );
    (r.map(|(_, c)| c.0), calls)
}
