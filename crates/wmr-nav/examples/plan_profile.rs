//! A profiling workload for the planner: D* Lite first plans (construction + compute + cost) on
//! the last `N` scenarios of a Moving AI `.scen` file, or on seeded pairs of the built-in floor or
//! a ROS map with band costs, with the expansions and the time of each part. For `valgrind --tool=callgrind`
//! or `perf record`.
//!
//! `cargo run --release -p wmr-nav --example plan_profile -- MAP.map SCEN.scen [N]`
//! `cargo run --release -p wmr-nav --example plan_profile -- floor [N]` (or a ROS map's `.yaml`
//! instead of `floor`: band costs, seeded pairs)
//!
//! With `PLAN_PROFILE_REPLAN=1`, replanning instead of first plans: for each pair, the run of
//! `wmr-nav bench planner`'s freespace navigation (the map unknown, every cell free; the robot
//! moves one cell at a time along the current path, senses the true map within 10 cells and
//! replans after every change), the time and expansions of the replans' `compute` only. With
//! `PLAN_PROFILE_ASTAR=1` as well, A* plans from scratch after every replan, as the benchmark's
//! oracle does (its memory traffic between two computes is then that of the benchmark). With
//! `PLAN_PROFILE_WORST=1` as well, every replan is also run from scratch (a clone of the planner,
//! reset to the robot's cell) and A* searches from the robot and from the goal, and the largest
//! replans are printed with those.

use std::time::Instant;
use wmr_nav::cost::{CostMap, CostParams};
use wmr_nav::map::movingai;
use wmr_nav::map::{MapParams, Occupancy};
use wmr_nav::plan::DStarLite;
use wmr_nav::rng::Rng;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let building = args.first().filter(|a| *a == "floor" || a.ends_with(".yaml"));
    let (costs, pairs) = if let Some(spec) = building {
        let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(50);
        let params = MapParams::default();
        let spec = if spec == "floor" { "builtin:floor" } else { spec.as_str() };
        let grid = wmr_nav::map::load(spec, &params).expect("map");
        let layer =
            wmr_nav::cost::build(&grid, &CostParams::default(), params.unknown_blocked).unwrap();
        let costs = layer.costmap().clone();
        let free: Vec<usize> = (0..costs.len()).filter(|&i| !costs.is_blocked(i)).collect();
        let mut rng = Rng::new(7);
        let pairs: Vec<(usize, usize)> =
            (0..n).map(|_| (free[rng.below(free.len())], free[rng.below(free.len())])).collect();
        (costs, pairs)
    } else {
        let grid = movingai::load_map(std::path::Path::new(&args[0])).expect("map");
        let scens = movingai::load_scen(std::path::Path::new(&args[1])).expect("scen");
        let n: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(10);
        let blocked: Vec<bool> = grid.cells().iter().map(|c| *c != Occupancy::Free).collect();
        let costs = CostMap::from_blocked(grid.width(), grid.height(), &blocked);
        let pairs = scens[scens.len().saturating_sub(n)..]
            .iter()
            .map(|s| (costs.index(s.start.0, s.start.1), costs.index(s.goal.0, s.goal.1)))
            .collect();
        (costs, pairs)
    };
    if std::env::var_os("PLAN_PROFILE_REPLAN").is_some() {
        replanning(&costs, &pairs);
        return;
    }
    let (mut t_new, mut t_compute, mut t_cost, mut exp, mut sum) = (0.0, 0.0, 0.0, 0u64, 0.0);
    let (mut a_fwd, mut a_bwd) = (0u64, 0u64);
    let (mut pushes, mut pops, mut updates) = (0u64, 0u64, 0u64);
    for &(s, g) in &pairs {
        let c = costs.clone();
        let t = Instant::now();
        let mut p = DStarLite::new(c, s, g).unwrap();
        t_new += t.elapsed().as_secs_f64();
        let t = Instant::now();
        p.compute();
        t_compute += t.elapsed().as_secs_f64();
        let t = Instant::now();
        let cost = p.cost();
        t_cost += t.elapsed().as_secs_f64();
        if cost.is_finite() {
            sum += cost;
        }
        exp += p.stats().expansions;
        pushes += p.stats().heap_pushes;
        pops += p.stats().heap_pops;
        updates += p.stats().vertex_updates;
        if std::env::var_os("PLAN_PROFILE_ASTAR").is_some() {
            a_fwd += wmr_nav::plan::astar(&costs, s, g).unwrap().expansions;
            a_bwd += wmr_nav::plan::astar(&costs, g, s).unwrap().expansions;
        }
    }
    if a_fwd > 0 {
        println!("A* expansions: start to goal {a_fwd}, goal to start {a_bwd}");
    }
    println!(
        "{} plans, {exp} expansions, cost sum {sum:.9}: new {:.3} ms, compute {:.3} ms ({:.1} ns/expansion), cost {:.3} ms",
        pairs.len(),
        t_new * 1e3,
        t_compute * 1e3,
        t_compute * 1e9 / exp.max(1) as f64,
        t_cost * 1e3
    );
    print_per_expansion(exp, pushes, pops, updates);
}

/// Freespace replanning runs between `pairs` on the true map `truth` (see the module's docs).
fn replanning(truth: &CostMap, pairs: &[(usize, usize)]) {
    const R: i64 = 10;
    let with_astar = std::env::var_os("PLAN_PROFILE_ASTAR").is_some();
    let (w, h) = (truth.width() as i64, truth.height() as i64);
    let (mut t_compute, mut exp, mut replans, mut steps) = (0.0, 0u64, 0u64, 0u64);
    let (mut pushes, mut pops, mut updates) = (0u64, 0u64, 0u64);
    let worst = std::env::var_os("PLAN_PROFILE_WORST").is_some();
    let mut log: Vec<Replan> = Vec::new();
    for &(s, g) in pairs {
        let known = CostMap::from_blocked(truth.width(), truth.height(), &vec![false; truth.len()]);
        let mut p = DStarLite::new(known, s, g).unwrap();
        let mut robot = s;
        let mut first = true;
        let mut path: Vec<usize> = Vec::new();
        let mut at = 0;
        loop {
            let (x, y) = truth.coords(robot);
            let mut changes = Vec::new();
            for dy in -R..=R {
                for dx in -R..=R {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if dx * dx + dy * dy <= R * R && nx >= 0 && ny >= 0 && nx < w && ny < h {
                        let i = truth.index(nx as usize, ny as usize);
                        if truth.level(i) != p.costs().level(i) {
                            changes.push((i, truth.level(i)));
                        }
                    }
                }
            }
            if first || !changes.is_empty() {
                p.move_start(robot).unwrap();
                p.update_cells(&changes).unwrap();
                let before = *p.stats();
                let scratch = worst.then(|| {
                    let mut q = p.clone();
                    q.reset(robot, g).unwrap();
                    q
                });
                p.compute();
                if let Some(mut q) = scratch.filter(|_| !first) {
                    let b = *q.stats();
                    q.compute();
                    let st = p.stats();
                    let t = Instant::now();
                    let fwd = wmr_nav::plan::astar(p.costs(), robot, g).unwrap().expansions;
                    let t_fwd = t.elapsed().as_secs_f64() * 1e3;
                    let bwd = wmr_nav::plan::astar(p.costs(), g, robot).unwrap().expansions;
                    log.push(Replan {
                        ms: (st.total_compute - before.total_compute).as_secs_f64() * 1e3,
                        expansions: st.expansions - before.expansions,
                        updates: st.vertex_updates - before.vertex_updates,
                        scratch_ms: (q.stats().total_compute - b.total_compute).as_secs_f64() * 1e3,
                        scratch_expansions: q.stats().expansions - b.expansions,
                        astar_ms: t_fwd,
                        astar_forward: fwd,
                        astar_backward: bwd,
                    });
                }
                if !first {
                    let st = p.stats();
                    t_compute += (st.total_compute - before.total_compute).as_secs_f64();
                    exp += st.expansions - before.expansions;
                    pushes += st.heap_pushes - before.heap_pushes;
                    pops += st.heap_pops - before.heap_pops;
                    updates += st.vertex_updates - before.vertex_updates;
                    replans += 1;
                }
                first = false;
                if with_astar {
                    std::hint::black_box(wmr_nav::plan::astar(p.costs(), robot, g).unwrap());
                }
                match p.path() {
                    Some(q) => (path, at) = (q, 0),
                    None => break,
                }
            }
            if robot == g {
                break;
            }
            at += 1;
            robot = path[at];
            steps += 1;
        }
    }
    println!(
        "{} runs, {steps} steps, {replans} replans, {exp} expansions: compute {:.3} ms ({:.1} ns/expansion)",
        pairs.len(),
        t_compute * 1e3,
        t_compute * 1e9 / exp.max(1) as f64,
    );
    print_per_expansion(exp, pushes, pops, updates);
    if worst {
        print_worst(&mut log);
    }
}

/// One replan of `PLAN_PROFILE_WORST`: D* Lite's incremental compute, D* Lite from scratch on
/// the same knowledge, and A* on it from the robot (forward, timed) and from the goal.
struct Replan {
    ms: f64,
    expansions: u64,
    updates: u64,
    scratch_ms: f64,
    scratch_expansions: u64,
    astar_ms: f64,
    astar_forward: u64,
    astar_backward: u64,
}

/// The twelve largest replans, and the sums over all of them.
fn print_worst(log: &mut [Replan]) {
    log.sort_by_key(|r| std::cmp::Reverse(r.expansions + r.updates));
    println!("largest replans (by expansions plus rhs updates): D* Lite incremental (ms, expansions, rhs updates) | D* Lite from scratch (ms, expansions) | A* (ms, expansions from the robot; expansions from the goal)");
    for r in log.iter().take(12) {
        println!(
            "{:8.3} {:8} {:8} | {:8.3} {:8} | {:8.3} {:8} {:8}",
            r.ms,
            r.expansions,
            r.updates,
            r.scratch_ms,
            r.scratch_expansions,
            r.astar_ms,
            r.astar_forward,
            r.astar_backward
        );
    }
    let sum = |f: fn(&Replan) -> f64| log.iter().map(f).sum::<f64>();
    println!(
        "{} replans: incremental {:.1} ms, from scratch {:.1} ms, A* {:.1} ms",
        log.len(),
        sum(|r| r.ms),
        sum(|r| r.scratch_ms),
        sum(|r| r.astar_ms)
    );
}

/// The open-list and vertex-update counts per expansion.
fn print_per_expansion(exp: u64, pushes: u64, pops: u64, updates: u64) {
    let per = |x: u64| x as f64 / exp.max(1) as f64;
    println!(
        "per expansion: {:.2} open-list pushes, {:.2} pops acted on, {:.2} vertex updates",
        per(pushes),
        per(pops),
        per(updates)
    );
}
