//! A replanning run: the robot moves one cell at a time along D* Lite's current path and senses
//! the true map within [`SENSE_RADIUS`] cells; after every sensed change D* Lite replans
//! incrementally (`move_start`, `update_cells`, `compute` and the new path) and, if asked, A*
//! replans from scratch on the same knowledge as the oracle. The run's events (where the robot
//! was, what it found blocked) are what the external peer replays.

use crate::stats::same_cost;
use std::time::Instant;
use wmr_nav::cost::{CostMap, LETHAL};
use wmr_nav::plan::{astar, DStarLite};

/// Sensor range, cells (Euclidean).
pub(crate) const SENSE_RADIUS: i64 = 10;

/// A replan event: the robot's cell and the cells newly found blocked there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Event {
    pub(crate) robot: usize,
    pub(crate) blocked: Vec<usize>,
}

/// What a run did.
#[derive(Debug, Default, Clone)]
pub(crate) struct Replay {
    pub(crate) steps: usize,
    pub(crate) replans: usize,
    pub(crate) reached: bool,
    pub(crate) dstar_s: f64,
    /// D* Lite's `compute` alone (no `move_start` or `update_cells`) of the plans after the
    /// first (the replans proper), and their expansions.
    pub(crate) replan_compute_s: f64,
    pub(crate) replan_exp: u64,
    /// D* Lite's time of each replan (`move_start`, `update_cells`, `compute` and the new path;
    /// the first plan excluded), ms.
    pub(crate) dstar_replan_ms: Vec<f64>,
    /// Repeated A*'s time of each replan (the first plan excluded), ms; empty without A*.
    pub(crate) astar_replan_ms: Vec<f64>,
    /// D* Lite's and repeated A*'s expansions of each replan (the first plan excluded; A*'s
    /// empty without A*): the work behind the times, the same on every machine.
    pub(crate) dstar_replan_exp: Vec<f64>,
    pub(crate) astar_replan_exp: Vec<f64>,
    pub(crate) astar_s: f64,
    pub(crate) dstar_exp: u64,
    pub(crate) astar_exp: u64,
    /// Plans where D* Lite's and A*'s costs disagree.
    pub(crate) disagreements: usize,
    /// One per plan.
    pub(crate) events: Vec<Event>,
    /// D* Lite's cost of each plan, `None` where it found no path.
    pub(crate) costs: Vec<Option<f64>>,
}

/// The cells within [`SENSE_RADIUS`] of the robot where the truth differs from the knowledge.
pub(crate) fn sense(
    truth: &CostMap,
    known: &CostMap,
    robot: usize,
    offsets: &[(i64, i64)],
) -> Vec<usize> {
    let (x, y) = truth.coords(robot);
    let (w, h) = (truth.width() as i64, truth.height() as i64);
    let mut out = Vec::new();
    for &(dx, dy) in offsets {
        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
        if nx >= 0 && ny >= 0 && nx < w && ny < h {
            let i = truth.index(nx as usize, ny as usize);
            if truth.level(i) != known.level(i) {
                out.push(i);
            }
        }
    }
    out
}

pub(crate) fn sense_offsets() -> Vec<(i64, i64)> {
    let r = SENSE_RADIUS;
    let mut v = Vec::new();
    for dy in -r..=r {
        for dx in -r..=r {
            if dx * dx + dy * dy <= r * r {
                v.push((dx, dy));
            }
        }
    }
    v
}

/// One run from `s` to `g` on `truth`, starting from the knowledge `known`: D* Lite drives; with
/// `with_astar`, A* replans from scratch on the same knowledge after every change.
pub(crate) fn replay(
    truth: &CostMap,
    known: CostMap,
    s: usize,
    g: usize,
    with_astar: bool,
) -> Replay {
    let offsets = sense_offsets();
    let mut res = Replay::default();
    let mut planner = DStarLite::new(known, s, g).expect("scenario on the map");
    let mut robot = s;
    let limit = 20 * truth.len() + 100;
    let mut path: Vec<usize> = Vec::new();
    let mut at = 0usize;
    loop {
        let blocked = sense(truth, planner.costs(), robot, &offsets);
        if res.events.is_empty() || !blocked.is_empty() {
            let changes: Vec<(usize, u8)> = blocked.iter().map(|&i| (i, truth.level(i))).collect();
            match replan(&mut planner, &mut res, robot, g, &changes, with_astar) {
                Some(p) => {
                    path = p;
                    at = 0;
                }
                None => break,
            }
        }
        if robot == g || res.steps >= limit {
            break;
        }
        at += 1;
        robot = path[at];
        res.steps += 1;
    }
    res.reached = robot == g;
    res
}

/// One plan of a run: D* Lite's incremental replan up to its new path (timed, as A*'s search
/// and path are), the A* oracle (timed), the event; D* Lite's path, `None` if it found none.
fn replan(
    planner: &mut DStarLite,
    res: &mut Replay,
    robot: usize,
    g: usize,
    changes: &[(usize, u8)],
    with_astar: bool,
) -> Option<Vec<usize>> {
    let before = *planner.stats();
    let t = Instant::now();
    planner.move_start(robot).expect("on the map");
    planner.update_cells(changes).expect("on the map");
    let plan = planner.plan();
    let dt = t.elapsed().as_secs_f64();
    res.dstar_s += dt;
    let exp = planner.stats().expansions - before.expansions;
    res.dstar_exp += exp;
    if res.replans > 0 {
        res.dstar_replan_ms.push(dt * 1e3);
        res.dstar_replan_exp.push(exp as f64);
        res.replan_exp += exp;
        res.replan_compute_s +=
            (planner.stats().total_compute - before.total_compute).as_secs_f64();
    }
    res.replans += 1;
    let d_cost = plan.as_ref().map(|q| q.cost);
    if with_astar {
        let t = Instant::now();
        let a = astar(planner.costs(), robot, g).expect("on the map");
        let dt = t.elapsed().as_secs_f64();
        res.astar_s += dt;
        if res.replans > 1 {
            res.astar_replan_ms.push(dt * 1e3);
            res.astar_replan_exp.push(a.expansions as f64);
        }
        res.astar_exp += a.expansions;
        if !same_cost(d_cost, a.found.as_ref().map(|(_, c)| *c)) {
            res.disagreements += 1;
        }
    }
    res.costs.push(d_cost);
    res.events.push(Event {
        robot,
        blocked: changes.iter().filter(|c| c.1 == LETHAL).map(|c| c.0).collect(),
    });
    plan.map(|q| q.cells)
}
