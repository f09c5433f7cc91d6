//! `wmr-nav plan`: one path on a map with the improved D* Lite (or A*), as JSON, CSV and figures.

use crate::common::{self, GlobalArgs, MapArgs};
use anyhow::{bail, Context};
use serde_json::json;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::cost::{CostMode, CostParams};
use wmr_nav::map::{Cell, OccupancyGrid};
use wmr_nav::plan::{astar, DStarLite};

/// Frame of `--start`, `--goal` and the output path.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Frame {
    /// Column and row (row 0 = first map line / top image row).
    Cell,
    /// World metres (ROS convention, y up).
    World,
}

/// Which planner.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Algo {
    /// The improved D* Lite's first plan.
    #[default]
    DstarLite,
    /// The one-shot A* oracle.
    Astar,
}

/// Arguments of `wmr-nav plan`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The map: a ROS YAML, a Moving AI .map, or builtin:floor (or `--map-bag`).
    #[arg(long, value_name = "FILE|builtin:floor", required_unless_present = "map_bag")]
    pub map: Option<String>,
    /// Start, `X,Y` in the chosen frame.
    #[arg(long, allow_hyphen_values = true)]
    pub start: String,
    /// Goal, `X,Y` in the chosen frame.
    #[arg(long, allow_hyphen_values = true)]
    pub goal: String,
    /// Frame of start, goal and output path; default cell for .map files, world otherwise.
    #[arg(long)]
    pub frame: Option<Frame>,
    /// Cost layer; default uniform for .map files, band otherwise.
    #[arg(long)]
    pub cost: Option<CostMode>,
    /// Robot radius for the inflation layer, m (default 0.25).
    #[arg(long, value_name = "M")]
    pub robot_radius: Option<f64>,
    /// Planner.
    #[arg(long, default_value = "dstar-lite")]
    pub algo: Algo,
    /// Folder for the figures (SVG, PNG) and the path as CSV.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub map_args: MapArgs,
    #[command(flatten)]
    pub map_bag: crate::bags::MapBagArgs,
}

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let mut config = common::load_config(g)?;
    a.map_args.merge_into(&mut config.map);
    let map_params = config.map.clone();
    let from_bag = a.map_bag.load(&map_params)?;
    let bag_name = a.map_bag.map_bag.as_ref().map(|d| d.display().to_string());
    let spec = a.map.clone().or(bag_name).unwrap_or_default();
    let cost_params = CostParams {
        mode: Some(common::plan_cost_mode(a.cost, config.cost.mode, &spec)),
        robot_radius_m: a.robot_radius.unwrap_or(config.cost.robot_radius_m),
        ..config.cost.clone()
    };
    let grid = match from_bag {
        Some(grid) => grid,
        None => common::load_map(&spec, &map_params)?,
    };
    let frame =
        a.frame.unwrap_or(if common::is_movingai(&spec) { Frame::Cell } else { Frame::World });
    let start = locate(&grid, &a.start, "start", frame)?;
    let goal = locate(&grid, &a.goal, "goal", frame)?;
    let layer = common::build_costs(&grid, &cost_params, map_params.unknown_blocked)?;
    for (name, c, text) in [("start", start, &a.start), ("goal", goal, &a.goal)] {
        if layer.costmap().is_blocked(grid.index(c)) {
            bail!("{name} {text} is inside an obstacle (cell {}, {})", c.col, c.row);
        }
    }
    let (s, t) = (grid.index(start), grid.index(goal));
    let t0 = Instant::now();
    let (path, cost, expansions) = match a.algo {
        Algo::DstarLite => {
            let mut p = DStarLite::new(layer.costmap().clone(), s, t)?;
            match p.plan() {
                Some(plan) => (Some(plan.cells), plan.cost, plan.expansions),
                None => (None, f64::INFINITY, p.stats().expansions),
            }
        }
        Algo::Astar => {
            let r = astar(layer.costmap(), s, t)?;
            let cost = r.cost();
            (r.found.map(|(p, _)| p), cost, r.expansions)
        }
    };
    let planning_ms = t0.elapsed().as_secs_f64() * 1e3;
    let found = path.is_some();
    let path = path.unwrap_or_default();
    let cells: Vec<Cell> = path.iter().map(|&i| grid.cell_at(i)).collect();
    let length_m = cells
        .windows(2)
        .map(|w| {
            let (a, b) = (grid.cell_to_world(w[0]), grid.cell_to_world(w[1]));
            (a[0] - b[0]).hypot(a[1] - b[1])
        })
        .sum::<f64>();
    let pts: Vec<[f64; 2]> = cells.iter().map(|&c| frame_point(&grid, c, frame)).collect();
    if let Some(dir) = &a.out {
        write_outputs(dir, &grid, &layer, &cells, &pts, frame)?;
    }
    let out = json!({
        "found": found,
        "cost": if found { json!(cost) } else { json!(null) },
        "length_m": length_m,
        "cells": cells.len(),
        "path": pts,
        "frame": match frame { Frame::Cell => "cell", Frame::World => "world" },
        "expansions": expansions,
        "planning_ms": planning_ms,
        "algo": match a.algo { Algo::DstarLite => "dstar-lite", Algo::Astar => "astar" },
        "cost_mode": cost_params.mode().as_str(),
        "map": { "width": grid.width(), "height": grid.height(), "resolution": grid.resolution(), "origin": grid.origin() },
    });
    if g.json {
        outln!("{out}");
    } else if found {
        outln!(
            "path found: {} cells, cost {:.4} cell lengths, {:.2} m, {} expansions, {:.2} ms",
            cells.len(),
            cost,
            length_m,
            expansions,
            planning_ms
        );
    } else {
        outln!("no path from {} to {} ({} expansions)", a.start, a.goal, expansions);
    }
    Ok(if found { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

fn locate(grid: &OccupancyGrid, text: &str, what: &str, frame: Frame) -> anyhow::Result<Cell> {
    let v = common::parse_point(text, what, false)?;
    match frame {
        Frame::World => grid.world_to_cell([v[0], v[1]]).with_context(|| {
            let o = grid.origin();
            let e = grid.extent();
            format!(
                "{what} {text} is off the map (x in [{}, {}), y in [{}, {}) m)",
                o[0],
                o[0] + e[0],
                o[1],
                o[1] + e[1]
            )
        }),
        Frame::Cell => {
            let (c, r) = (v[0], v[1]);
            if c.fract() != 0.0 || r.fract() != 0.0 {
                bail!("{what} {text}: cell coordinates must be integers (column,row)");
            }
            if !grid.contains(c as i64, r as i64) {
                bail!(
                    "{what} {text} is off the map ({} columns x {} rows)",
                    grid.width(),
                    grid.height()
                );
            }
            Ok(Cell::new(c as u32, r as u32))
        }
    }
}

fn frame_point(grid: &OccupancyGrid, c: Cell, frame: Frame) -> [f64; 2] {
    match frame {
        Frame::Cell => [f64::from(c.col), f64::from(c.row)],
        Frame::World => grid.cell_to_world(c),
    }
}

fn write_outputs(
    dir: &std::path::Path,
    grid: &OccupancyGrid,
    layer: &wmr_nav::cost::CostLayer,
    cells: &[Cell],
    pts: &[[f64; 2]],
    frame: Frame,
) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create output folder {}", dir.display()))?;
    let header = match frame {
        Frame::Cell => ["col", "row", "x", "y"],
        Frame::World => ["x", "y", "col", "row"],
    };
    let rows = cells.iter().zip(pts).map(|(c, p)| {
        let (col, row) = (f64::from(c.col), f64::from(c.row));
        let w = grid.cell_to_world(*c);
        match frame {
            Frame::Cell => [col, row, w[0], w[1]],
            Frame::World => [p[0], p[1], col, row],
        }
    });
    wmr_nav_report::write_csv(dir.join("path.csv"), &header, rows)?;
    Ok(wmr_nav_report::figures::plan_figures(dir, grid, layer, cells)?)
}
