//! The `pathfinding` crate's A* on our planner graph: the first-plan baseline.

use wmr_nav::cost::{CostMap, LETHAL, SQRT2};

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

/// The successors of `u`, computed as a user of the crate would: coordinates once, bounds and
/// corner checks inline, no allocation.
fn successors(costs: &CostMap, u: usize) -> impl Iterator<Item = (usize, OrdCost)> + '_ {
    let mut out = [(0usize, OrdCost(0.0)); 8];
    let mut n = 0;
    let lv = costs.levels();
    if lv[u] != LETHAL {
        let w = costs.width();
        let (c, r) = (u % w, u / w);
        let free = |i: usize| lv[i] != LETHAL;
        let fe = c + 1 < w && free(u + 1);
        let fw = c > 0 && free(u - 1);
        let fs = r + 1 < costs.height() && free(u + w);
        let fn_ = r > 0 && free(u - w);
        let cand = [
            (fe, u + 1, 1.0),
            (fs, u + w, 1.0),
            (fw, u.wrapping_sub(1), 1.0),
            (fn_, u.wrapping_sub(w), 1.0),
            (fe && fs, u + w + 1, SQRT2),
            (fw && fs, (u + w).wrapping_sub(1), SQRT2),
            (fw && fn_, u.wrapping_sub(w + 1), SQRT2),
            (fe && fn_, u.wrapping_sub(w).wrapping_add(1), SQRT2),
        ];
        for (ok, j, step) in cand {
            if ok && (step == 1.0 || free(j)) {
                out[n] = (j, OrdCost(step + costs.penalty(j)));
                n += 1;
            }
        }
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
