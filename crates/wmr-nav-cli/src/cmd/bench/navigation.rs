//! `wmr-nav bench navigation`: Example 2 on the built-in floor and on the real building maps of
//! the data folder, each with an obstacle closing a corridor of the first plan: goal reached,
//! collisions, replans, distance, time and planning cost per map and controller.

use crate::common::GlobalArgs;
use crate::mission_spec::MissionSpec;
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::mission::Mission;

/// Options of `wmr-nav bench navigation`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct Args {}

/// The maps and the loading flags each needs.
fn maps() -> Vec<(String, crate::common::MapArgs)> {
    let mut out =
        vec![(wmr_nav::map::floor::FLOOR_SPEC.to_string(), crate::common::MapArgs::default())];
    if let Some(d) = crate::cmd::scen::data_dir().filter(|d| d.join("ros-maps").is_dir()) {
        let ros = d.join("ros-maps");
        for name in ["willow-2010-02-18-0.10.yaml", "willow-full.yaml", "basement_hallways_5cm.yml"]
        {
            out.push((ros.join(name).display().to_string(), crate::common::MapArgs::default()));
        }
        // Levine's exterior is free under its own thresholds: free only where the pixel is >= 250.
        let lev = crate::common::MapArgs {
            free_thresh: Some(0.02),
            cell_size: Some(0.1),
            ..Default::default()
        };
        out.push((ros.join("levine.yaml").display().to_string(), lev));
    } else {
        eprintln!("bench navigation: no data folder (WMR_NAV_DATA); only the built-in floor");
    }
    out
}

/// The benchmark's missions, the built-in floor first: (map file name, mission, setup time in
/// ms). Each has an obstacle closing a corridor of its first plan.
///
/// # Errors
/// A map that does not load or has no two far-apart free places.
pub fn missions(config: &Config) -> anyhow::Result<Vec<(String, Mission, f64)>> {
    let mut out = Vec::new();
    for (spec, map_args) in maps() {
        let mut config = config.clone();
        map_args.merge_into(&mut config.map);
        let t0 = Instant::now();
        let ms = MissionSpec { map: &spec, example2: true, ..MissionSpec::default() };
        let mission = crate::mission_spec::build(&ms, &config)?;
        let setup_ms = t0.elapsed().as_secs_f64() * 1e3;
        let name = std::path::Path::new(&spec)
            .file_name()
            .map_or(spec.clone(), |n| n.to_string_lossy().to_string());
        out.push((name, mission, setup_ms));
    }
    Ok(out)
}

/// Runs the benchmark.
pub fn run(g: &GlobalArgs, _a: Args) -> anyhow::Result<ExitCode> {
    let config = crate::common::load_config(g)?;
    let mut rows = Vec::new();
    let mut all_ok = true;
    if !g.json {
        println!(
            "{:<30} {:<17} {:>7} {:>10} {:>8} {:>9} {:>7} {:>10} {:>10}  reason",
            "map",
            "controller",
            "reached",
            "collisions",
            "replans",
            "distance",
            "time",
            "RMS err",
            "plan ms"
        );
    }
    for (name, mission, setup_ms) in missions(&config)? {
        for kind in ControllerKind::ALL {
            let mut m = mission.clone();
            m.params.controller = kind;
            eprintln!("bench navigation: {name} / {}", kind.name());
            let t = Instant::now();
            let r = wmr_nav::mission::run(&m, |_| {})?;
            let wall = t.elapsed().as_secs_f64();
            let ok = r.reached_goal
                && r.collisions == 0
                && r.replans >= 1
                && r.final_goal_distance_m <= 0.2;
            if kind == ControllerKind::Tsk {
                all_ok &= ok;
            }
            let plan_ms = r.planning_ms.iter().sum::<f64>();
            if !g.json {
                println!(
                    "{:<30} {:<17} {:>7} {:>10} {:>8} {:>7.1} m {:>5.0} s {:>8.3} m {:>10.1}  {}",
                    name,
                    kind.name(),
                    if r.reached_goal { "yes" } else { "no" },
                    r.collisions,
                    r.replans,
                    r.distance_m,
                    r.time_s,
                    r.metrics.rms_position_error_m,
                    plan_ms,
                    r.reason
                );
            }
            rows.push(serde_json::json!({
                "map": name, "controller": kind.name(), "reached_goal": r.reached_goal,
                "collisions": r.collisions, "replans": r.replans, "distance_m": r.distance_m,
                "time_s": r.time_s, "final_goal_distance_m": r.final_goal_distance_m,
                "rms_position_error_m": r.metrics.rms_position_error_m,
                "planning_ms_total": plan_ms, "planning_ms_max": r.planning_ms.iter().cloned().fold(0.0, f64::max),
                "setup_ms": setup_ms, "wall_s": wall, "sim_speedup": r.time_s / wall.max(1e-9),
                "meets_goal": ok,
            }));
        }
    }
    if g.json {
        println!("{}", serde_json::json!({ "rows": rows, "all_tsk_runs_meet_goal": all_ok }));
    } else {
        println!(
            "\ngoal (TSK): reached within 0.2 m, no collision, at least one replan: {}",
            if all_ok { "met on every map" } else { "NOT met on every map" }
        );
    }
    Ok(if all_ok { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
