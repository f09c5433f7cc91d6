//! (a) First plans: our D* Lite (construction, first `compute`, the path and its cost) and our
//! A*, each against `pathfinding`'s A* on the same grid and costs, over the sampled scenarios of
//! a map; and (c) the memory D* Lite allocates for the longest of them.

use super::cases::MapCase;
use super::peer;
use super::result::LongestScenario;
use super::Progress;
use crate::movingai::matches;
use crate::stats::same_cost;
use std::time::Instant;
use wmr_nav::cost::CostMap;
use wmr_nav::plan::{astar, DStarLite};

/// Sums over a map's sampled scenarios.
#[derive(Debug, Default, Clone)]
pub(crate) struct FirstPlan {
    pub(crate) dstar_s: f64,
    /// D* Lite's `compute` alone (no construction).
    pub(crate) dstar_compute_s: f64,
    pub(crate) astar_s: f64,
    pub(crate) pf_s: f64,
    pub(crate) dstar_exp: u64,
    pub(crate) astar_exp: u64,
    pub(crate) pf_exp: u64,
    pub(crate) disagreements: usize,
    pub(crate) mismatched_optimal: usize,
    pub(crate) longest: Option<LongestScenario>,
    pub(crate) bytes_per_cell: f64,
}

/// The fastest of `reps` (at least one) runs of `f`: its result and its time, s. (D* Lite's
/// result carries the time of its compute, so that the compute time per expansion is that of the
/// same fastest run as the first plan's total, not of whichever run came last.)
fn time_min<T>(reps: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        let r = f();
        let dt = t.elapsed().as_secs_f64();
        if dt < best {
            best = dt;
            out = Some(r);
        }
    }
    (out.expect("at least one repetition"), best)
}

/// The first plans of the scenarios `picks` of a map, each timed `reps` times.
pub(crate) fn first_plan(
    case: &MapCase,
    picks: &[usize],
    longest: usize,
    reps: usize,
    progress: &mut dyn FnMut(Progress<'_>),
) -> FirstPlan {
    let mut fp = FirstPlan::default();
    let costs = &case.costs;
    for &i in picks {
        let sc = &case.scens[i];
        let (s, g) = (costs.index(sc.start.0, sc.start.1), costs.index(sc.goal.0, sc.goal.1));
        // D* Lite: construction (the cost map is moved in; cloned outside the timing), compute
        // and the path with its cost, as A* and `pathfinding` give theirs.
        let mut clones: Vec<CostMap> = (0..reps.max(1)).map(|_| costs.clone()).collect();
        let ((d_cost, d_exp, d_compute), d_t) = time_min(reps, || {
            let mut p = DStarLite::new(clones.pop().expect("one clone per rep"), s, g)
                .expect("scenario on the map");
            let plan = p.plan();
            (plan.map(|q| q.cost), p.stats().expansions, p.stats().last_compute)
        });
        fp.dstar_compute_s += d_compute.as_secs_f64();
        let (a, a_t) = time_min(reps, || astar(costs, s, g).expect("scenario on the map"));
        let ((p_cost, p_exp), p_t) = time_min(reps, || peer::pathfinding::astar(costs, s, g));
        let a_cost = a.found.as_ref().map(|(_, c)| *c);
        if !same_cost(d_cost, a_cost) || !same_cost(d_cost, p_cost) {
            fp.disagreements += 1;
            progress(Progress::CostDisagreement {
                map: &case.name,
                line: sc.line,
                dstar: d_cost,
                astar: a_cost,
                pathfinding: p_cost,
            });
        }
        if !matches(sc.optimal, d_cost) {
            fp.mismatched_optimal += 1;
        }
        fp.dstar_s += d_t;
        fp.astar_s += a_t;
        fp.pf_s += p_t;
        fp.dstar_exp += d_exp;
        fp.astar_exp += a.expansions;
        fp.pf_exp += p_exp;
        if i == longest {
            fp.longest = Some(LongestScenario {
                line: sc.line,
                optimal: sc.optimal,
                dstar_ms: d_t * 1e3,
                astar_ms: a_t * 1e3,
                pathfinding_ms: p_t * 1e3,
                dstar_expansions: d_exp,
                astar_expansions: a.expansions,
                pathfinding_expansions: p_exp,
            });
            fp.bytes_per_cell = bytes_per_cell(costs, s, g);
        }
    }
    fp
}

/// (c) The peak of all bytes D* Lite allocates during construction and the first plan from `s`
/// to `g`, its cost map included, per cell; NaN without the counting allocator.
fn bytes_per_cell(costs: &CostMap, s: usize, g: usize) -> f64 {
    // The clone is made before the measurement starts and moved in: the cost map it carries is
    // added below.
    let c = costs.clone();
    let ((), memory) = crate::alloc::measure(|| {
        let mut p = DStarLite::new(c, s, g).expect("scenario on the map");
        p.compute();
        std::hint::black_box(p.memory_bytes());
    });
    match memory {
        Some(m) => (m.peak_bytes + costs.heap_bytes()) as f64 / costs.len() as f64,
        None => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::time_min;
    use std::time::Duration;

    /// The result given is the fastest run's, not the last one's: of three runs, the second
    /// sleeps for none of the 50 ms the others sleep for.
    #[test]
    fn the_fastest_run_gives_the_result() {
        let mut run = 0;
        let (r, _) = time_min(3, || {
            run += 1;
            if run != 2 {
                std::thread::sleep(Duration::from_millis(50));
            }
            run
        });
        assert_eq!(r, 2);
        assert_eq!(run, 3);
    }
}
