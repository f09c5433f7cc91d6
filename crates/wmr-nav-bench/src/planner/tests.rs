//! The planner benchmark's parts that do not depend on timing.

use super::cases::{building_case, sample, MapCase};
use super::replay::{replay, sense, sense_offsets};
use super::world::{blobs, worlds, Setup, BLOB_FRACTION};
use super::*;
use wmr_nav::cost::{CostMap, LETHAL};
use wmr_nav::plan::DStarLite;

/// The built-in floor with band costs and seeded pairs, and its longest pair.
fn floor() -> (MapCase, usize, usize) {
    let case = building_case("builtin:floor", "floor-band", 8, 1).unwrap();
    let (_, longest) = sample(&case, 8, 1);
    let sc = &case.scens[longest];
    let (s, g) = (case.costs.index(sc.start.0, sc.start.1), case.costs.index(sc.goal.0, sc.goal.1));
    (case, s, g)
}

/// A 64 x 64 map with 20 % seeded random obstacles (uniform costs), corners kept free.
fn random_map() -> MapCase {
    let (w, h) = (64, 64);
    let mut rng = wmr_nav::rng::Rng::new(42);
    let blocked: Vec<bool> = (0..w * h).map(|_| rng.chance(0.2)).collect();
    let mut costs = CostMap::from_blocked(w, h, &blocked);
    for i in [0, w * h - 1] {
        costs.set_level(i, 0);
    }
    MapCase { name: "random64".into(), path: "random64.map".into(), costs, scens: Vec::new() }
}

#[test]
fn the_change_sequence_is_the_same_for_the_same_seed() {
    let (case, s, g) = floor();
    for setup in Setup::ALL {
        let (t1, k1) = worlds(&case, setup, s, g, 1);
        let (t2, k2) = worlds(&case, setup, s, g, 1);
        assert_eq!((t1.levels(), k1.levels()), (t2.levels(), k2.levels()));
        let r1 = replay(&t1, k1, s, g, false);
        let r2 = replay(&t2, k2, s, g, false);
        assert_eq!(r1.events, r2.events, "{setup}");
        assert_eq!(r1.costs, r2.costs, "{setup}");
        assert!(r1.replans > 1, "{setup}: the robot should find something to replan for");
    }
}

#[test]
fn other_seeds_give_other_blobs_never_on_the_start_or_the_goal() {
    let (case, s, g) = floor();
    let a = blobs(&case, s, g, 1);
    let b = blobs(&case, s, g, 2);
    assert_ne!(a.levels(), b.levels());
    let free = (0..case.costs.len()).filter(|&i| !case.costs.is_blocked(i)).count();
    for t in [&a, &b] {
        assert!(!t.is_blocked(s) && !t.is_blocked(g));
        let added = (0..t.len()).filter(|&i| t.is_blocked(i) && !case.costs.is_blocked(i)).count();
        let target = (free as f64 * BLOB_FRACTION) as usize;
        assert!(added >= target && added < target + 40, "{added} blob cells for {target}");
        // Blobs only add obstacles.
        assert!((0..t.len()).all(|i| !case.costs.is_blocked(i) || t.level(i) == LETHAL));
    }
}

#[test]
fn the_known_map_world_keeps_the_goal_reachable() {
    let case = random_map();
    let (s, g) = (0, case.costs.len() - 1);
    for seed in 1..6 {
        let (truth, known) = worlds(&case, Setup::KnownMap, s, g, seed);
        assert_eq!(known.levels(), case.costs.levels());
        let reachable = wmr_nav::plan::astar(&case.costs, s, g).unwrap().found.is_some();
        let r = replay(&truth, known, s, g, true);
        assert_eq!(r.reached, reachable, "seed {seed}");
    }
}

#[test]
fn replay_agrees_with_the_astar_oracle() {
    let (case, s, g) = floor();
    let random = random_map();
    let (rs, rg) = (0, random.costs.len() - 1);
    for setup in Setup::ALL {
        for (case, s, g) in [(&case, s, g), (&random, rs, rg)] {
            let (truth, known) = worlds(case, setup, s, g, 3);
            let r = replay(&truth, known, s, g, true);
            assert_eq!(r.disagreements, 0, "{} {setup}", case.name);
            assert_eq!(r.events.len(), r.replans);
            assert_eq!(r.costs.len(), r.replans);
            assert!(r.astar_exp > 0);
            // The replans' counts leave out the first plan: a planner of its own on the same
            // knowledge (the map as known, and what the robot senses at the start) expands what
            // the run's first plan did.
            let (truth, known) = worlds(case, setup, s, g, 3);
            let seen = sense(&truth, &known, s, &sense_offsets());
            let mut first = DStarLite::new(known, s, g).unwrap();
            let changes: Vec<(usize, u8)> = seen.iter().map(|&i| (i, truth.level(i))).collect();
            first.update_cells(&changes).unwrap();
            first.compute();
            assert_eq!(
                r.replan_exp,
                r.dstar_exp - first.stats().expansions,
                "{} {setup}",
                case.name
            );
            assert!(r.replan_exp > 0 || r.replans == 1, "{} {setup}", case.name);
        }
    }
}

/// A quick run on the built-in floor alone (the data folder is an empty folder).
fn quick_floor_report(tag: &str, opts: Options) -> PlannerReport {
    let dir = std::env::temp_dir().join(format!("wmr-nav-bench-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let report =
        run(&dir, &Options { maps: vec!["floor".into()], quick: true, ..opts }, &mut |_| {});
    let _ = std::fs::remove_dir(&dir);
    report.unwrap()
}

fn keys(v: &serde_json::Value) -> Vec<String> {
    let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
    k.sort();
    k
}

#[test]
fn a_quick_run_on_the_floor_agrees_with_the_oracles() {
    let dir = std::env::temp_dir().join(format!("wmr-nav-bench-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let opts = Options { maps: vec!["floor".into()], quick: true, ..Options::default() };
    let mut started = Vec::new();
    let report = run(&dir, &opts, &mut |p| {
        if let Progress::FirstPlans { map, .. } = p {
            started.push(map.to_string());
        }
    })
    .unwrap();
    let _ = std::fs::remove_dir(&dir);
    assert_eq!(started, ["floor-band"]);
    assert_eq!(report.cost_disagreements, 0);
    assert_eq!(report.maps.len(), 1);
    let row = &report.maps[0];
    assert_eq!(row.first_plan_scenarios, 4);
    assert_eq!(row.optimal_mismatches, 0);
    assert!(row.replanning(Setup::Freespace).is_some_and(|r| r.reached_goal));
    assert!(row.replanning(Setup::KnownMap).is_some_and(|r| r.reached_goal));
    // Without the counting allocator as the global allocator there is no memory figure.
    assert!(row.bytes_per_cell.is_nan());
}

#[test]
fn the_report_serialises_with_the_fields_of_the_json_output() {
    let report = quick_floor_report("json", Options::default());
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(
        keys(&v),
        [
            "astar_ratio_vs_pathfinding",
            "berlin_0_1024_longest_ms",
            "bytes_per_cell",
            "bytes_per_cell_map",
            "cost_disagreements",
            "first_plan_ratio_vs_pathfinding",
            "first_plan_ratio_vs_pathfinding_max",
            "first_plan_ratio_vs_pathfinding_max_map",
            "maps",
            "ns_per_expansion",
            "ns_per_expansion_replanning",
            "peer",
            "replan_expansion_ratio_vs_repeated_astar",
            "replan_expansion_ratio_vs_repeated_astar_known_map",
            "replan_time_ratio_vs_repeated_astar",
            "replan_time_ratio_vs_repeated_astar_known_map",
        ]
    );
    assert_eq!(v["bytes_per_cell_map"], "floor-band");
    assert_eq!(v["first_plan_ratio_vs_pathfinding_max_map"], "floor-band");
    assert_eq!(v["first_plan_ratio_vs_pathfinding_max"], v["first_plan_ratio_vs_pathfinding"]);
    assert!(report.ns_per_expansion_replanning > 0.0, "replanning expanded something");
    assert!(v["bytes_per_cell"].is_null());
    assert_eq!(
        keys(&v["maps"][0]),
        [
            "astar_expansions",
            "astar_ms",
            "astar_ratio_vs_pathfinding",
            "bytes_per_cell",
            "cells",
            "cost_disagreements",
            "dstar_expansions",
            "dstar_ms",
            "first_plan_ratio_vs_pathfinding",
            "first_plan_scenarios",
            "height",
            "longest",
            "map",
            "navigation_freespace",
            "navigation_known_map",
            "ns_per_expansion",
            "optimal_mismatches",
            "pathfinding_expansions",
            "pathfinding_ms",
            "width",
        ]
    );
    assert_eq!(
        keys(&v["maps"][0]["navigation_known_map"]),
        [
            "astar_expansions",
            "astar_ms",
            "astar_replan_expansions",
            "astar_replan_ms",
            "cost_disagreements",
            "dstar_expansions",
            "dstar_ms",
            "dstar_replan_expansions",
            "dstar_replan_ms",
            "expansion_ratio",
            "ns_per_expansion",
            "reached_goal",
            "replans",
            "scenario_line",
            "steps",
            "time_ratio",
        ]
    );
    assert_eq!(
        keys(&v["maps"][0]["navigation_known_map"]["dstar_replan_ms"]),
        ["max", "median", "p95"]
    );
    // The times of the replans: ordered, and within the run's total.
    for run in [&report.maps[0].navigation_freespace, &report.maps[0].navigation_known_map] {
        let run = run.as_ref().expect("the floor's replanning runs ran");
        for (lat, total) in
            [(run.dstar_replan_ms, run.dstar_ms), (run.astar_replan_ms, run.astar_ms)]
        {
            assert!(lat.median <= lat.p95 && lat.p95 <= lat.max && lat.max <= total, "{lat:?}");
        }
        // Their expansions: ordered, whole numbers, and within the run's total.
        for (exp, total) in [
            (run.dstar_replan_expansions, run.dstar_expansions),
            (run.astar_replan_expansions, run.astar_expansions),
        ] {
            assert!(exp.median <= exp.p95 && exp.p95 <= exp.max, "{exp:?}");
            assert!(exp.max.fract() == 0.0 && exp.max <= total as f64, "{exp:?} of {total}");
        }
    }
    assert_eq!(
        keys(&v["maps"][0]["navigation_known_map"]["dstar_replan_expansions"]),
        ["max", "median", "p95"]
    );
    assert_eq!(
        keys(&v["maps"][0]["longest"]),
        [
            "astar_expansions",
            "astar_ms",
            "dstar_expansions",
            "dstar_ms",
            "line",
            "optimal",
            "pathfinding_expansions",
            "pathfinding_ms",
        ]
    );
}

#[test]
fn first_plan_only_leaves_out_the_replanning_runs() {
    let report = quick_floor_report("fp", Options { first_plan_only: true, ..Options::default() });
    let v = serde_json::to_value(&report.maps[0]).unwrap();
    assert!(v.get("navigation_freespace").is_none() && v.get("navigation_known_map").is_none());
    assert!(report.replan_time_ratio_vs_repeated_astar.is_nan());
}

#[test]
fn no_map_or_no_folder_is_an_error() {
    let dir = std::env::temp_dir().join(format!("wmr-nav-bench-none-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let opts = Options { maps: vec!["no such map".into()], ..Options::default() };
    assert!(matches!(run(&dir, &opts, &mut |_| {}), Err(BenchError::NoMap(_))));
    let _ = std::fs::remove_dir(&dir);
    assert!(matches!(run(&dir, &opts, &mut |_| {}), Err(BenchError::Io { .. })));
}

#[test]
fn peer_rows_serialise_with_their_fields() {
    let row = PeerRow {
        map: "arena-centre24".into(),
        setup: Setup::KnownMap,
        cells: 576,
        peer_crate: PEER_CRATE,
        replans: 10,
        dstar_ms: 0.1,
        astar_ms: 0.2,
        peer_replans_done: 4,
        peer_finished: false,
        peer_ms: 900.0,
        peer_first_plan_ms: None,
        peer_time_ratio_vs_ours: 9000.0,
        peer_replans_cost_above_ours: 1,
        peer_replans_no_path: 0,
    };
    let v = serde_json::to_value(&row).unwrap();
    assert_eq!(v["setup"], "known-map");
    assert_eq!(v["crate"], PEER_CRATE);
    assert!(v["peer_first_plan_ms"].is_null());
    assert_eq!(v.as_object().unwrap().len(), 14);
}

#[test]
fn the_scaling_run_without_data_plans_the_floor_and_agrees() {
    let dir = std::env::temp_dir().join(format!("wmr-nav-bench-scaling-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let opts = Options { quick: true, ..Options::default() };
    let rows = super::scaling(&dir, &opts, &mut |_| {}).unwrap();
    let _ = std::fs::remove_dir(&dir);
    assert_eq!(rows.len(), 1);
    let r = &rows[0];
    assert_eq!((r.map.as_str(), r.cells, r.plans), ("floor-band", 6300, 4));
    assert_eq!(r.cost_disagreements, 0);
    assert!(r.dstar_expansions > 0.0 && r.dstar_ms > 0.0 && r.pathfinding_ms > 0.0);
}
