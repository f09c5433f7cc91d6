//! `wmr-nav bench planner [--json]`: the planner benchmark of `wmr_nav_bench::planner` (first
//! plans against `pathfinding`, replanning runs against repeated A*, memory, the external
//! incremental peer), printed as a table; with `--scaling`, the scaling run instead (time per first
//! plan against map cells, 10^3 to 10^7, optionally drawn with `--figure DIR`). Exit 1 if any cost
//! disagreement is found.

use crate::common::GlobalArgs;
use anyhow::Context;
use std::process::ExitCode;
use wmr_nav_bench::planner::{
    self, MapRow, Options, PeerCommand, PlannerReport, Progress, ScalingRow, Setup,
};
use wmr_nav_report::{palette, Marker, MarkerShape, PointMark, Size, XyPlot};

/// Options of `wmr-nav bench planner`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Only the maps whose file name contains one of these (comma-separated).
    #[arg(long, value_delimiter = ',', value_name = "NAME,...")]
    pub maps: Vec<String>,
    /// Quick run: 3 sampled scenarios per map, one timing repetition, navigation runs on the small
    /// maps only.
    #[arg(long)]
    pub quick: bool,
    /// Scenarios sampled per map for the first-plan comparison (the longest is added).
    #[arg(long, default_value_t = 8, value_name = "N")]
    pub samples: usize,
    /// Timing repetitions of each first plan (the fastest is kept).
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub reps: usize,
    /// Skip the navigation runs (b) and the external peer.
    #[arg(long)]
    pub first_plan_only: bool,
    /// Wall-clock budget of the external D* Lite peer per navigation run, seconds.
    #[arg(long, default_value_t = 30.0, value_name = "S")]
    pub peer_budget: f64,
    /// Run the scaling benchmark instead: first plans on maps of 10^3 to 10^7 cells (building maps
    /// refined to 5 cm and 2.5 cm included).
    #[arg(long)]
    pub scaling: bool,
    /// With `--scaling`: write the figure `planner-scaling.svg` / `.png` into this folder.
    #[arg(long, value_name = "DIR", requires = "scaling")]
    pub figure: Option<std::path::PathBuf>,
    /// Internal: replay one navigation run with the external peer (child process).
    #[arg(long, hide = true, value_name = "SPEC")]
    pub peer_run: Option<String>,
}

/// Runs the benchmark.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    if let Some(spec) = &a.peer_run {
        planner::peer_child(spec, &mut std::io::stdout().lock())?;
        return Ok(ExitCode::SUCCESS);
    }
    let dir = wmr_nav_bench::data_dir()
        .map(|d| d.join("movingai"))
        .filter(|d| d.is_dir())
        .context("no Moving AI data: set WMR_NAV_DATA to the folder holding movingai/")?;
    eprintln!("bench planner: data in {}", dir.display());
    // The peer runs in a child process of this executable (`--peer-run SPEC`).
    let peer = match std::env::current_exe() {
        Ok(program) => Some(PeerCommand {
            program,
            args: ["bench", "planner", "--peer-run"].map(String::from).to_vec(),
        }),
        Err(e) => {
            eprintln!("  peer failed: cannot find the wmr-nav executable: {e}");
            None
        }
    };
    let opts = Options {
        maps: a.maps,
        quick: a.quick,
        samples: a.samples,
        reps: a.reps,
        first_plan_only: a.first_plan_only,
        peer_budget_s: a.peer_budget,
        peer,
        seed: g.seed.unwrap_or(1),
    };
    if a.scaling {
        return run_scaling(g, &dir, &opts, a.figure.as_deref());
    }
    if !g.json {
        print_header(if opts.quick { 1 } else { opts.reps })?;
    }
    let report = planner::run(&dir, &opts, &mut |p| progress(&p, g.json))?;
    if g.json {
        outln!("{}", serde_json::to_string(&report)?);
    } else {
        print_summary(&report)?;
    }
    Ok(if report.cost_disagreements == 0 { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

/// The scaling run: a table (or JSON) and, if asked, the figure.
fn run_scaling(
    g: &GlobalArgs,
    dir: &std::path::Path,
    opts: &Options,
    figure: Option<&std::path::Path>,
) -> anyhow::Result<ExitCode> {
    let rows = planner::scaling(dir, opts, &mut |p| progress(&p, true))?;
    if g.json {
        outln!("{}", serde_json::to_string(&rows)?);
    } else {
        outln!(
            "{:<30} {:>10} {:>7} {:>10} {:>10} {:>10} {:>6} {:>8} {:>6}",
            "map",
            "cells",
            "res m",
            "D*L ms",
            "A* ms",
            "pf ms",
            "D*/pf",
            "ns/exp",
            "B/cell"
        );
        for r in &rows {
            outln!("{}", scaling_line(r));
        }
        outln!("times: means per first plan (D* Lite: construction, compute and the path)");
    }
    if let Some(dir) = figure {
        wmr_nav_report::create_out_dir(dir)?;
        wmr_nav_report::figures::save(&scaling_figure(&rows), dir, "planner-scaling")?;
    }
    let bad: usize = rows.iter().map(|r| r.cost_disagreements).sum();
    Ok(if bad == 0 { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

fn scaling_line(r: &ScalingRow) -> String {
    format!(
        "{:<30} {:>10} {:>7} {:>10.3} {:>10.3} {:>10.3} {:>6.2} {:>8.1} {:>6.1}",
        r.map,
        r.cells,
        r.resolution_m.map_or("-".to_string(), |x| format!("{x:.3}")),
        r.dstar_ms,
        r.astar_ms,
        r.pathfinding_ms,
        r.first_plan_ratio_vs_pathfinding,
        r.ns_per_expansion,
        r.bytes_per_cell
    )
}

/// Progress on stderr; in a table run, each map's line on stdout when it is done.
fn progress(p: &Progress<'_>, json: bool) {
    match p {
        Progress::SkippedScen { scen, map } => {
            eprintln!("skipping {}: map {} not found", scen.display(), map.display());
        }
        Progress::FirstPlans { map, cells, scenarios } => {
            eprintln!("[{map}] {cells} cells: first plans of {scenarios} scenarios");
        }
        Progress::CostDisagreement { map, line, dstar, astar, pathfinding } => eprintln!(
            "  COST DISAGREEMENT {map} line {line}: D* Lite {dstar:?}, A* {astar:?}, pathfinding {pathfinding:?}"
        ),
        Progress::Replanning { map, setup, line } => {
            eprintln!("[{map}] navigation ({setup}) on scenario line {line}");
        }
        Progress::MapDone(row) if !json => progress_ln!("{}", map_line(row)),
        Progress::Peer { map, setup, budget_s } => {
            eprintln!("[{map}] external peer ({setup}), budget {budget_s} s");
        }
        Progress::PeerFailed(e) => eprintln!("  peer failed: {}", error_chain(e)),
        _ => {}
    }
}

/// An error and its sources, ": "-separated.
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        s.push_str(&format!(": {c}"));
        cause = c.source();
    }
    s
}

fn print_header(reps: usize) -> anyhow::Result<()> {
    outln!(
        "first plan: D* Lite (new + compute + path), our A*, pathfinding::astar; sums over the sampled scenarios (best of {reps})\n\
         navigation: replans, D* Lite / repeated A* time and expansions, goal reached\n"
    );
    outln!(
        "{:<34} {:>8} {:>9} {:>9} {:>9} {:>6} {:>6} {:>6} {:>6} | {:^23} | {:^23}",
        "map",
        "cells",
        "D*L ms",
        "A* ms",
        "pf ms",
        "D*/pf",
        "A*/pf",
        "B/cell",
        "ns/exp",
        "freespace (b1)",
        "known map (b2)"
    );
    Ok(())
}

fn map_line(row: &MapRow) -> String {
    let mut line = format!(
        "{:<34} {:>8} {:>9.1} {:>9.1} {:>9.1} {:>6.2} {:>6.2} {:>6.1} {:>6.0}",
        row.map,
        row.cells,
        row.dstar_ms,
        row.astar_ms,
        row.pathfinding_ms,
        row.first_plan_ratio_vs_pathfinding,
        row.astar_ratio_vs_pathfinding,
        row.bytes_per_cell,
        row.ns_per_expansion
    );
    for setup in Setup::ALL {
        match row.replanning(setup) {
            None => line.push_str(&format!(" {:>23}", "-")),
            Some(r) => line.push_str(&format!(
                " {:>5} {:>5.3} {:>5.3} {:>5}",
                r.replans,
                r.time_ratio,
                r.expansion_ratio,
                if r.reached_goal { "yes" } else { "no" }
            )),
        }
    }
    line
}

fn print_summary(r: &PlannerReport) -> anyhow::Result<()> {
    if !r.peer.is_empty() {
        outln!("\nexternal incremental peer, same runs (navigation b1/b2):");
    }
    for p in &r.peer {
        outln!(
            "  {} ({}, {} cells): ours {} replans in {:.2} ms (A* {:.2} ms); peer {}/{} in {:.1} ms (first plan {}; {}); peer cost above ours (despite corner cutting) in {}, no path in {}",
            p.map, p.setup, p.cells, p.replans, p.dstar_ms, p.astar_ms,
            p.peer_replans_done, p.replans, p.peer_ms,
            p.peer_first_plan_ms.map_or("not finished".into(), |x| format!("{x:.1} ms")),
            if p.peer_finished { "finished" } else { "stopped: budget, or stuck cycling in its path extraction" },
            p.peer_replans_cost_above_ours, p.peer_replans_no_path
        );
    }
    outln!(
        "\nfirst plan, median over maps: D* Lite / pathfinding {:.3}, our A* / pathfinding {:.3}; largest D* Lite / pathfinding {:.3} ({})",
        r.first_plan_ratio_vs_pathfinding,
        r.astar_ratio_vs_pathfinding,
        r.first_plan_ratio_vs_pathfinding_max,
        r.first_plan_ratio_vs_pathfinding_max_map.as_deref().unwrap_or("-")
    );
    outln!(
        "replanning, whole runs summed: freespace time {:.4} expansions {:.4}; known map time {:.4} expansions {:.4} (D* Lite / repeated A*)",
        r.replan_time_ratio_vs_repeated_astar,
        r.replan_expansion_ratio_vs_repeated_astar,
        r.replan_time_ratio_vs_repeated_astar_known_map,
        r.replan_expansion_ratio_vs_repeated_astar_known_map
    );
    outln!(
        "D* Lite: {:.1} ns per expansion in first plans, {:.1} in replanning (compute only; each run's first plan excluded), {:.2} bytes per cell on the largest map (peak of all allocations, cost map included)",
        r.ns_per_expansion, r.ns_per_expansion_replanning, r.bytes_per_cell
    );
    for setup in Setup::ALL {
        // The run whose replans took longest at the 95th percentile.
        let worst = r
            .maps
            .iter()
            .filter_map(|m| m.replanning(setup).map(|run| (m, run)))
            .max_by(|a, b| a.1.dstar_replan_ms.p95.total_cmp(&b.1.dstar_replan_ms.p95));
        if let Some((m, run)) = worst {
            let (d, a) = (run.dstar_replan_ms, run.astar_replan_ms);
            let (de, ae) = (run.dstar_replan_expansions.max, run.astar_replan_expansions.max);
            outln!(
                "time per replan ({setup}), slowest run ({}, {} replans): D* Lite median {:.3} ms, p95 {:.3}, max {:.3}; repeated A* median {:.3}, p95 {:.3}, max {:.3}; largest replan: D* Lite {de:.0} expansions, A* {ae:.0}",
                m.map, run.replans.saturating_sub(1), d.median, d.p95, d.max, a.median, a.p95, a.max
            );
        }
    }
    if let Some(ms) = r.berlin_0_1024_longest_ms {
        outln!("longest scenario of Berlin_0_1024: {ms:.1} ms");
    }
    let n = planner::PEER_CROP;
    outln!(
        "peer notes: rust_robotics_planning's D* Lite allows corner cutting, costs Euclidean steps, has no km/move_start,\n\
         \x20 rebuilds its open list on every vertex update and runs each search until its open list is empty; it is run\n\
         \x20 in a child process on the centre {n} x {n} cells of the smallest map and killed at the budget."
    );
    outln!("cost disagreements: {}", r.cost_disagreements);
    Ok(())
}

/// The planner's scaling run (`wmr-nav bench planner --scaling --figure DIR`): time per first plan
/// against map cells, both on log10 scales, for D* Lite, our A* and `pathfinding`'s A*.
fn scaling_figure(rows: &[ScalingRow]) -> XyPlot {
    let mut p = XyPlot::new("First plan: time against map size");
    p.x_label = "log10 map cells".into();
    p.y_label = "log10 time per first plan [ms]".into();
    p.equal_aspect = false;
    p.size = Some(Size::new(820, 560));
    let times =
        |f: fn(&ScalingRow) -> f64| rows.iter().map(|r| (r.cells, f(r))).collect::<Vec<_>>();
    let planners = [
        ("D* Lite (new, compute, path)", times(|r| r.dstar_ms), palette::BLUE, MarkerShape::Circle),
        ("our A*", times(|r| r.astar_ms), palette::GREEN, MarkerShape::Triangle),
        ("pathfinding A*", times(|r| r.pathfinding_ms), palette::VERMILION, MarkerShape::Square),
    ];
    for (label, time, color, shape) in planners {
        let pts: Vec<[f64; 2]> = time
            .iter()
            .filter(|(_, ms)| *ms > 0.0)
            .map(|&(cells, ms)| [(cells as f64).log10(), ms.log10()])
            .collect();
        // One marker per map, no lines: maps of one size differ in their paths, so joining
        // them would draw a curve that is not there.
        for (i, &pt) in pts.iter().enumerate() {
            let name = if i == 0 { label } else { "" };
            p = p.with_point(PointMark::new(name, pt, Marker::new(shape, color).size(4)));
        }
    }
    p
}
