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
//! oracle does (its memory traffic between two computes is then that of the benchmark).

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
                p.compute();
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
