//! Figures and output files the commands write (drawing comes from `wmr-nav-report`): the map
//! with paths (Figs. 14-15), reference vs actual path (Fig. 7), errors (Figs. 9, 16), velocities
//! (Figs. 10, 17), commands and adaptive parameters.

use anyhow::Context;
use std::path::Path;
use wmr_nav::cost::CostLayer;
use wmr_nav::map::{Cell, Occupancy, OccupancyGrid};
use wmr_nav::mission::{Mission, MissionResult, Shape};
use wmr_nav::sim::Log;
use wmr_nav_bench::planner::ScalingRow;
use wmr_nav_report::{
    palette, CellShade, Colormap, Figure, LineStyle, MapPath, MapPlot, MapRaster, Marker,
    MarkerShape, Obstacle, Panel, PointMark, ScalarField, Series, StackedTimePlot, XyPlot,
};

/// The grid as a raster to draw.
pub fn raster(grid: &OccupancyGrid) -> anyhow::Result<MapRaster> {
    let cells = grid
        .cells()
        .iter()
        .map(|o| match o {
            Occupancy::Free => CellShade::Free,
            Occupancy::Occupied => CellShade::Occupied,
            Occupancy::Unknown => CellShade::Unknown,
        })
        .collect();
    Ok(MapRaster::new(grid.width(), grid.height(), grid.resolution(), grid.origin(), cells)?)
}

/// The part of the map worth drawing: the bounding box of its known (free or occupied) cells,
/// with a margin of 1 m; `None` if that is the whole map anyway.
pub fn known_view(grid: &OccupancyGrid) -> Option<([f64; 2], [f64; 2])> {
    let (mut c0, mut c1, mut r0, mut r1) = (usize::MAX, 0, usize::MAX, 0);
    for (i, o) in grid.cells().iter().enumerate() {
        if *o != Occupancy::Unknown {
            let (c, r) = (i % grid.width(), i / grid.width());
            (c0, c1, r0, r1) = (c0.min(c), c1.max(c), r0.min(r), r1.max(r));
        }
    }
    if c0 == usize::MAX {
        return None;
    }
    let lo = grid.cell_to_world(Cell::new(c0 as u32, r1 as u32));
    let hi = grid.cell_to_world(Cell::new(c1 as u32, r0 as u32));
    let o = grid.origin();
    let e = grid.extent();
    let lo = [(lo[0] - 1.0).max(o[0]), (lo[1] - 1.0).max(o[1])];
    let hi = [(hi[0] + 1.0).min(o[0] + e[0]), (hi[1] + 1.0).min(o[1] + e[1])];
    let area = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    (area < 0.8 * e[0] * e[1]).then_some((lo, hi))
}

/// Saves a figure as `<stem>.svg` and `<stem>.png` in `dir`.
pub fn save(fig: &dyn Figure, dir: &Path, stem: &str) -> anyhow::Result<()> {
    fig.save(dir, stem).with_context(|| format!("figure {stem}"))?;
    Ok(())
}

/// The map with a path, and the cost layer, of `wmr-nav plan --out`.
pub fn plan_figures(
    dir: &Path,
    grid: &OccupancyGrid,
    layer: &CostLayer,
    cells: &[Cell],
) -> anyhow::Result<()> {
    let pts: Vec<[f64; 2]> = cells.iter().map(|&c| grid.cell_to_world(c)).collect();
    let mut map = MapPlot::new("Planned path", raster(grid)?).with_path(MapPath::new(
        "path",
        pts.clone(),
        LineStyle::solid(palette::VERMILION).width(2),
    ));
    if let (Some(s), Some(g)) = (pts.first(), pts.last()) {
        map = map.with_point(PointMark::new("start", *s, Marker::start())).with_point(
            PointMark::new("goal", *g, Marker::new(MarkerShape::Cross, palette::BLACK)),
        );
    }
    map.view = known_view(grid);
    save(&map, dir, "map")?;
    let cm = layer.costmap();
    let values: Vec<f64> =
        (0..cm.len()).map(|i| if cm.is_blocked(i) { f64::NAN } else { cm.penalty(i) }).collect();
    let field = ScalarField {
        colormap: Colormap::YlOrRd,
        ..ScalarField::new("entry penalty [cells]", values)
    };
    let mut costs = MapPlot::new(
        format!("Cost layer ({}) and path", layer.params().mode()),
        raster(grid)?.with_scalar(field),
    )
    .with_path(MapPath::new("path", pts, LineStyle::solid(palette::BLUE).width(2)));
    costs.view = known_view(grid);
    save(&costs, dir, "costs")
}

fn col(log: &Log, name: &str) -> Vec<f64> {
    log.column(name).unwrap_or_default()
}

/// Reference vs actual path (Fig. 7), several runs over one reference.
pub fn paths_figure(title: &str, runs: &[(&str, &Log)]) -> XyPlot {
    let mut p = XyPlot::new(title);
    if let Some((_, log)) = runs.first() {
        let r: Vec<[f64; 2]> = log.records.iter().map(|r| r.ref_pose.position()).collect();
        p = p.with_series(
            Series::from_points("reference", &r).style(LineStyle::dashed(palette::BLACK)),
        );
        if let Some(s) = r.first() {
            p = p.with_point(PointMark::new("start", *s, Marker::start()));
        }
    }
    for (i, (name, log)) in runs.iter().enumerate() {
        let a: Vec<[f64; 2]> = log.records.iter().map(|r| r.pose.position()).collect();
        p = p
            .with_series(Series::from_points(*name, &a).style(LineStyle::solid(palette::color(i))));
    }
    p
}

/// e_x, e_y, e_theta over time (Figs. 9, 16), one series per run.
pub fn errors_figure(title: &str, runs: &[(&str, &Log)]) -> StackedTimePlot {
    let mut panels = [Panel::new("e_x [m]"), Panel::new("e_y [m]"), Panel::new("e_θ [rad]")];
    for (i, (name, log)) in runs.iter().enumerate() {
        let t = col(log, "t");
        for (k, c) in ["e_x", "e_y", "e_theta"].iter().enumerate() {
            let s = Series::new(*name, t.clone(), col(log, c))
                .style(LineStyle::solid(palette::color(i)));
            panels[k] = std::mem::replace(&mut panels[k], Panel::new("")).with_series(s);
        }
    }
    panels
        .into_iter()
        .fold(StackedTimePlot::new(title).with_shared_legend(), |p, panel| p.with_panel(panel))
}

/// v and w against their references (Figs. 10, 17), one series per run.
pub fn velocities_figure(title: &str, runs: &[(&str, &Log)]) -> StackedTimePlot {
    let mut v = Panel::new("v [m/s]");
    let mut w = Panel::new("ω [rad/s]");
    if let Some((_, log)) = runs.first() {
        let t = col(log, "t");
        v = v.with_series(
            Series::new("reference", t.clone(), col(log, "v_ref"))
                .style(LineStyle::dashed(palette::BLACK)),
        );
        w = w.with_series(
            Series::new("reference", t, col(log, "omega_ref"))
                .style(LineStyle::dashed(palette::BLACK)),
        );
    }
    for (i, (name, log)) in runs.iter().enumerate() {
        let t = col(log, "t");
        v = v.with_series(
            Series::new(*name, t.clone(), col(log, "v")).style(LineStyle::solid(palette::color(i))),
        );
        w = w.with_series(
            Series::new(*name, t, col(log, "omega")).style(LineStyle::solid(palette::color(i))),
        );
    }
    StackedTimePlot::new(title).with_shared_legend().with_panel(v).with_panel(w)
}

/// The kinematic command V_c and the dynamic controller's V_d of one run.
pub fn commands_figure(title: &str, log: &Log) -> StackedTimePlot {
    let t = col(log, "t");
    let pair = |label: &str, c: &str, d: &str| {
        Panel::new(label)
            .with_series(
                Series::new("kinematic command V_c", t.clone(), col(log, c))
                    .style(LineStyle::dashed(palette::GREY)),
            )
            .with_series(
                Series::new("sent to the robot V_d", t.clone(), col(log, d))
                    .style(LineStyle::solid(palette::VERMILION)),
            )
    };
    StackedTimePlot::new(title)
        .with_shared_legend()
        .with_panel(pair("v [m/s]", "v_c", "v_d"))
        .with_panel(pair("ω [rad/s]", "omega_c", "omega_d"))
}

/// The blended estimates A-hat and B-hat of the TSK controller over time (`None` for a
/// non-adaptive run).
pub fn adaptive_figure(title: &str, log: &Log) -> Option<StackedTimePlot> {
    log.records.iter().find(|r| r.adaptive.is_some())?;
    let t = col(log, "t");
    let panel = |label: &str, names: [&str; 4]| {
        names.iter().enumerate().fold(Panel::new(label), |p, (i, n)| {
            p.with_series(
                Series::new(*n, t.clone(), col(log, n)).style(LineStyle::solid(palette::color(i))),
            )
        })
    };
    Some(
        StackedTimePlot::new(title)
            .with_panel(panel("A-hat [1/s]", ["a11", "a12", "a21", "a22"]))
            .with_panel(panel("B-hat [1/s]", ["b11", "b12", "b21", "b22"])),
    )
}

/// The map of a mission (Figs. 14-15): the world, the obstacles the map did not show, the first
/// plan, the replanned paths, the actual trajectory, start, goal and the correction points.
pub fn mission_map(m: &Mission, r: &MissionResult, title: &str) -> anyhow::Result<MapPlot> {
    let mut plot = MapPlot::new(title, raster(&m.map)?);
    for s in &m.params.obstacles {
        plot = plot.with_obstacle(match *s {
            Shape::Rect { x0, y0, x1, y1 } => Obstacle::Rect { min: [x0, y0], max: [x1, y1] },
            Shape::Circle { x, y, r } => Obstacle::Circle { center: [x, y], radius: r },
        });
    }
    for (i, p) in r.paths.iter().enumerate() {
        let (label, style) = if i == 0 {
            ("first plan".to_string(), LineStyle::dashed(palette::VERMILION).width(2))
        } else {
            ("replanned paths".to_string(), LineStyle::dashed(palette::PURPLE).width(2))
        };
        plot = plot.with_path(MapPath::new(label, p.points.clone(), style));
    }
    let actual: Vec<[f64; 2]> = r.log.records.iter().map(|x| x.pose.position()).collect();
    plot = plot
        .with_path(MapPath::new(
            "actual trajectory",
            actual,
            LineStyle::solid(palette::BLUE).width(2),
        ))
        .with_point(PointMark::new("start", m.start, Marker::start()))
        .with_point(PointMark::new(
            "goal",
            m.goal,
            Marker::new(MarkerShape::Cross, palette::BLACK),
        ));
    for kp in &r.known_points {
        plot = plot.with_point(PointMark::new(
            "known point (position correction)",
            *kp,
            Marker::new(MarkerShape::Triangle, palette::GREEN),
        ));
    }
    Ok(plot)
}

/// `log.csv`, `summary.json` and the figures of a mission.
pub fn mission_outputs(
    dir: &Path,
    m: &Mission,
    r: &MissionResult,
    summary: &wmr_nav::mission::MissionSummary,
) -> anyhow::Result<()> {
    crate::common::write_log(&dir.join("log.csv"), &r.log)?;
    let json = serde_json::to_string_pretty(summary)?;
    crate::common::write_atomic(&dir.join("summary.json"), json.as_bytes())?;
    let runs = [(r.log.controller.as_str(), &r.log)];
    save(&mission_map(m, r, "Navigation: planned, replanned and actual paths")?, dir, "map")?;
    save(&errors_figure("Tracking errors (reference - actual)", &runs), dir, "errors")?;
    save(&velocities_figure("Linear and angular velocity", &runs), dir, "velocities")?;
    save(&commands_figure("Commands", &r.log), dir, "commands")?;
    if let Some(f) = adaptive_figure("Adaptive parameters (blended)", &r.log) {
        save(&f, dir, "adaptive")?;
    }
    Ok(())
}

/// The planner's scaling run (`wmr-nav bench planner --scaling --figure DIR`): time per first plan
/// against map cells, both on log10 scales, for D* Lite, our A* and `pathfinding`'s A*.
pub fn scaling_figure(rows: &[ScalingRow]) -> XyPlot {
    let mut p = XyPlot::new("First plan: time against map size");
    p.x_label = "log10 map cells".into();
    p.y_label = "log10 time per first plan [ms]".into();
    p.equal_aspect = false;
    p.size = Some(wmr_nav_report::Size::new(820, 560));
    let times =
        |f: fn(&ScalingRow) -> f64| rows.iter().map(|r| (r.cells, f(r))).collect::<Vec<_>>();
    let planners = [
        ("D* Lite (new + compute)", times(|r| r.dstar_ms), palette::BLUE, MarkerShape::Circle),
        ("our A*", times(|r| r.astar_ms), palette::GREEN, MarkerShape::Triangle),
        ("pathfinding A*", times(|r| r.pathfinding_ms), palette::VERMILION, MarkerShape::Square),
    ];
    for (label, time, color, shape) in planners {
        let pts: Vec<[f64; 2]> = time
            .iter()
            .filter(|(_, ms)| *ms > 0.0)
            .map(|&(cells, ms)| [(cells as f64).log10(), ms.log10()])
            .collect();
        for &pt in &pts {
            p = p.with_point(PointMark::new("", pt, Marker::new(shape, color).size(4)));
        }
        p = p.with_series(Series::from_points(label, &pts).style(LineStyle::solid(color)));
    }
    p
}
