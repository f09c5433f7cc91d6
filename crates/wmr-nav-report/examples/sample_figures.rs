//! Renders sample figures (synthetic data shaped like the paper's Figs. 7-10 and 14-17) into a
//! folder, to look at them: `cargo run -p wmr-nav-report --example sample_figures -- OUT_DIR`
//! (default: `wmr-nav-report-samples` in the system's temporary folder).

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use wmr_nav_report::html::{Better, MetricRow};
use wmr_nav_report::{
    create_out_dir, palette, CellShade, Colormap, Figure, LineStyle, MapPath, MapPlot, MapRaster,
    Marker, MarkerShape, MetricsTable, Obstacle, Panel, PointMark, Report, ScalarField, Section,
    Series, StackedTimePlot, TimePlot, XyPlot,
};

/// The eight of eqs. (35)-(36): x = 0.775 sin(pi t / 60), two circles of radius 0.775 m.
fn eight(t: f64) -> [f64; 2] {
    let a = PI * t / 60.0;
    let tt = t.rem_euclid(240.0);
    let y =
        if (60.0..180.0).contains(&tt) { 0.775 * (3.0 + a.cos()) } else { 0.775 * (1.0 - a.cos()) };
    [0.775 * a.sin(), y]
}

/// Example 1 figures: returns the reference, the actual path and the errors and velocities stacks.
fn example1(out: &Path) -> Result<Ex1, Box<dyn std::error::Error>> {
    // Example 1: a reference and an "actual" path with a decaying initial offset and ripple.
    let dt = 0.1;
    let t: Vec<f64> = (0..2400).map(|k| k as f64 * dt).collect();
    let reference: Vec<[f64; 2]> = t.iter().map(|&t| eight(t)).collect();
    let ex: Vec<f64> =
        t.iter().map(|&t| 0.04 * (-t / 15.0).exp() + 0.0015 * (t / 7.0).sin()).collect();
    let ey: Vec<f64> =
        t.iter().map(|&t| -0.03 * (-t / 25.0).exp() + 0.001 * (t / 5.0).cos()).collect();
    let eth: Vec<f64> = t
        .iter()
        .map(|&t| 0.08 * (-t / 10.0).exp() * (t / 3.0).cos() + 0.004 * (t / 11.0).sin())
        .collect();
    let actual: Vec<[f64; 2]> =
        reference.iter().zip(ex.iter().zip(&ey)).map(|(r, (a, b))| [r[0] - a, r[1] - b]).collect();
    XyPlot::reference_vs_actual("Reference and actual trajectory (Example 1)", &reference, &actual)
        .save(out, "xy")?;

    let stack = StackedTimePlot::new("Tracking errors")
        .with_panel(Panel::new("e_x [m]").with_series(Series::new("TSK", t.clone(), ex.clone())))
        .with_panel(Panel::new("e_y [m]").with_series(Series::new("TSK", t.clone(), ey.clone())))
        .with_panel(Panel::new("e_θ [rad]").with_series(Series::new(
            "TSK",
            t.clone(),
            eth.clone(),
        )));
    stack.save(out, "errors")?;

    // Several controllers in one stack (comparison figure).
    let scale = |v: &[f64], k: f64| v.iter().map(|x| x * k).collect::<Vec<f64>>();
    let mut cmp = StackedTimePlot::new("Position error, three controllers");
    for (lab, unit, v) in [("e_x [m]", 0, &ex), ("e_y [m]", 1, &ey)] {
        let _ = unit;
        cmp = cmp.with_panel(
            Panel::new(lab)
                .with_series(Series::new("kinematic", t.clone(), scale(v, 3.0)))
                .with_series(Series::new("inverse-dynamics", t.clone(), scale(v, 1.8)))
                .with_series(Series::new("tsk", t.clone(), v.clone())),
        );
    }
    cmp.save(out, "errors_compare")?;

    let vr = 0.775 * PI / 60.0;
    let wr: Vec<f64> = t
        .iter()
        .map(|&t| if (60.0..180.0).contains(&t) { -vr / 0.775 } else { vr / 0.775 })
        .collect();
    let v: Vec<f64> =
        t.iter().map(|&t| vr * (1.0 - (-t / 0.8).exp()) + 0.0008 * (t * 1.3).sin()).collect();
    let w: Vec<f64> = t
        .iter()
        .zip(&wr)
        .map(|(&t, &w)| {
            w * (1.0 - (-(t % 60.0) / 0.9).exp() * if t < 60.0 { 1.0 } else { 2.0 })
                + 0.002 * (t * 0.9).sin()
        })
        .collect();
    let vel = StackedTimePlot::new("Linear and angular velocity")
        .with_panel(
            Panel::new("v [m/s]")
                .with_series(
                    Series::new("v_r", t.clone(), vec![vr; t.len()])
                        .style(LineStyle::dashed(palette::VERMILION)),
                )
                .with_series(
                    Series::new("v", t.clone(), v.clone()).style(LineStyle::solid(palette::BLUE)),
                ),
        )
        .with_panel(
            Panel::new("ω [rad/s]")
                .with_series(
                    Series::new("ω_r", t.clone(), wr.clone())
                        .style(LineStyle::dashed(palette::VERMILION)),
                )
                .with_series(
                    Series::new("ω", t.clone(), w.clone()).style(LineStyle::solid(palette::BLUE)),
                ),
        );
    vel.save(out, "velocities")?;
    TimePlot::new("Linear velocity", "v [m/s]")
        .with_series(Series::new("v", t.clone(), v))
        .with_series(
            Series::new("v_r", t.clone(), vec![vr; t.len()])
                .style(LineStyle::dashed(palette::BLACK)),
        )
        .save(out, "v")?;

    Ok(Ex1 { reference, actual, stack, vel })
}

/// The figures of Example 1 the report embeds.
struct Ex1 {
    reference: Vec<[f64; 2]>,
    actual: Vec<[f64; 2]>,
    stack: StackedTimePlot,
    vel: StackedTimePlot,
}

/// Example 2 figures on a synthetic floor; returns the navigation map.
fn example2(out: &Path) -> Result<MapPlot, Box<dyn std::error::Error>> {
    // Example 2: a synthetic floor, 60 m x 30 m at 0.1 m per cell.
    let (wc, hc, res) = (600usize, 300usize, 0.1);
    let floor = MapRaster::from_fn(wc, hc, res, [0.0, 0.0], |c, r| {
        let (x, y) = ((c as f64 + 0.5) * res, (hc as f64 - r as f64 - 0.5) * res);
        let within = |a: f64, b: f64, v: f64| v >= a && v < b;
        if !(within(2.0, 58.0, x) && within(2.0, 26.0, y)) {
            return CellShade::Unknown;
        }
        // Hallways 2 m and 1.6 m wide, three cross hallways, rooms behind 0.2 m walls.
        let hall = within(4.0, 6.0, y) && within(3.0, 57.0, x)
            || within(22.0, 23.6, y) && within(3.0, 57.0, x)
            || within(3.0, 5.0, x) && within(4.0, 23.6, y)
            || within(55.0, 57.0, x) && within(4.0, 23.6, y)
            || within(29.0, 31.0, x) && within(4.0, 23.6, y);
        let room = within(6.2, 21.8, y)
            && (within(5.2, 16.9, x)
                || within(17.1, 28.8, x)
                || within(31.2, 42.9, x)
                || within(43.1, 54.8, x));
        let door = within(5.9, 6.3, y)
            && (within(10.0, 11.0, x)
                || within(22.0, 23.0, x)
                || within(36.0, 37.0, x)
                || within(48.0, 49.0, x));
        if hall || room || door {
            CellShade::Free
        } else {
            CellShade::Occupied
        }
    })?;
    let planned = vec![[4.0, 5.0], [30.0, 5.0], [30.0, 22.8], [56.0, 22.8]];
    let replanned = vec![[26.0, 5.0], [56.0, 5.0], [56.0, 22.8]];
    let mut driven: Vec<[f64; 2]> = Vec::new();
    for seg in [[[4.0, 5.0], [26.0, 5.0]], [[26.0, 5.0], [56.0, 5.0]], [[56.0, 5.0], [56.0, 22.8]]]
    {
        for k in 0..200 {
            let s = k as f64 / 200.0;
            let p =
                [seg[0][0] + s * (seg[1][0] - seg[0][0]), seg[0][1] + s * (seg[1][1] - seg[0][1])];
            driven.push([p[0] + 0.06 * (s * 9.0).sin(), p[1] + 0.05 * (s * 7.0).cos()]);
        }
    }
    let map = MapPlot::new("Navigation on the floor (Example 2)", floor.clone())
        .with_obstacle(Obstacle::Rect { min: [28.9, 12.0], max: [31.1, 12.6] })
        .with_obstacle(Obstacle::Circle { center: [45.0, 5.3], radius: 0.3 })
        .with_path(MapPath::new("planned path", planned, LineStyle::dashed(palette::VERMILION)))
        .with_path(MapPath::new("replanned path", replanned, LineStyle::dashed(palette::PURPLE)))
        .with_path(MapPath::new(
            "actual trajectory",
            driven.clone(),
            LineStyle::solid(palette::BLUE),
        ))
        .with_point(PointMark::new("start", [4.0, 5.0], Marker::start()))
        .with_point(PointMark::new(
            "goal",
            [56.0, 22.8],
            Marker::new(MarkerShape::Cross, palette::BLACK),
        ))
        .with_point(PointMark::new(
            "position correction",
            [15.0, 5.0],
            Marker::new(MarkerShape::Triangle, palette::GREEN),
        ))
        .with_point(PointMark::new(
            "position correction",
            [40.0, 5.0],
            Marker::new(MarkerShape::Triangle, palette::GREEN),
        ));
    map.save(out, "map")?;
    map.clone().with_view_around_paths(2.0).save(out, "map_zoom")?;

    // The same floor with a clearance-like scalar field.
    let clearance: Vec<f64> = floor
        .cells
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let (col, row) = (i % wc, i / wc);
            if *c != CellShade::Free {
                return f64::NAN;
            }
            // Distance to the nearest blocked cell in the row or the column (a cheap stand-in).
            let mut d = 0usize;
            while d < 40 {
                let near = |cc: isize, rr: isize| {
                    cc < 0
                        || rr < 0
                        || cc >= wc as isize
                        || rr >= hc as isize
                        || floor.cells[rr as usize * wc + cc as usize] != CellShade::Free
                };
                let (c0, r0, dd) = (col as isize, row as isize, d as isize + 1);
                if near(c0 - dd, r0) || near(c0 + dd, r0) || near(c0, r0 - dd) || near(c0, r0 + dd)
                {
                    break;
                }
                d += 1;
            }
            d as f64 * res
        })
        .collect();
    let mut cost_map = MapPlot::new(
        "Clearance to the walls",
        floor.with_scalar(ScalarField {
            colormap: Colormap::YlOrRd,
            ..ScalarField::new("clearance [m]", clearance)
        }),
    );
    cost_map.paths.push(MapPath::new("planned path", driven, LineStyle::solid(palette::BLUE)));
    cost_map.save(out, "map_scalar")?;
    let _ = &cost_map;

    Ok(map)
}

/// A large raster, timed.
fn big_map(out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    // A large 2000 x 2000 raster (5 cm cells, 100 m): maze-like walls.
    let big = MapRaster::from_fn(2000, 2000, 0.05, [-50.0, -50.0], |c, r| {
        if c % 200 < 3 && r % 400 > 40 || r % 200 < 3 && c % 300 > 40 {
            CellShade::Occupied
        } else if c > 1600 && r > 1600 {
            CellShade::Unknown
        } else {
            CellShade::Free
        }
    })?;
    let t0 = std::time::Instant::now();
    MapPlot::new("Large map, 2000 x 2000 cells", big)
        .with_path(MapPath::new(
            "path",
            vec![[-45.0, -45.0], [0.0, 0.0], [40.0, -20.0]],
            LineStyle::solid(palette::BLUE),
        ))
        .save(out, "map_big")?;
    eprintln!("large map: {:.2} s (SVG + PNG)", t0.elapsed().as_secs_f64());

    Ok(())
}

/// A report with the figures, a metrics table and the configuration.
fn report(out: &Path, e1: Ex1, map: &MapPlot) -> Result<(), Box<dyn std::error::Error>> {
    let Ex1 { reference, actual, stack, vel } = e1;
    // A report with the figures, a metrics table and the configuration.
    let cols: Vec<String> =
        ["kinematic", "inverse-dynamics", "tsk"].iter().map(|s| s.to_string()).collect();
    let mut table = MetricsTable::new("Example 1, figure8 / nominal", cols)
        .with_row(MetricRow::from_values("RMS position error", "m", &[0.0123, 0.0061, 0.00081]))
        .with_row(MetricRow::from_values("max position error", "m", &[0.052, 0.049, 0.047]))
        .with_row(MetricRow::from_values("RMS heading error", "rad", &[0.011, 0.0072, 0.0049]))
        .with_row(MetricRow::from_values("control effort", "", &[3.2, 3.3, 3.4]))
        .with_row(
            MetricRow::from_values("simulation speed-up", "x", &[5200.0, 4800.0, 2100.0])
                .better(Better::Higher),
        );
    table.highlight_column = Some(2);
    let report = Report::new("wmr-nav demo report")
        .subtitle("Improved D* Lite, backstepping and adaptive TSK fuzzy control of a Pioneer 3-DX (sample data)")
        .summary("goal reached", "yes")
        .summary("replans", "2")
        .summary("distance", "78.4 m")
        .summary("RMS error (tsk)", "0.81 mm")
        .section(
            Section::new("Example 1: eight-shaped trajectory")
                .paragraph("The robot tracks the eight of eqs. (35)-(36) with each dynamic controller. Errors are measured against ground truth.")
                .metrics(table)
                .figure(&XyPlot::reference_vs_actual("Reference and actual path", &reference, &actual), "Reference (dashed) and actual path, as in Fig. 7.")?
                .figure(&stack, "Tracking errors e_x, e_y and e_θ, as in Fig. 9.")?
                .figure(&vel, "Linear and angular velocity, as in Fig. 10.")?,
        )
        .section(
            Section::new("Example 2: navigation on the floor")
                .key_values([("map", "builtin:floor"), ("start", "(4.0, 5.0) m"), ("goal", "(56.0, 22.8) m"), ("obstacles not on the map", "2")])
                .figure(map, "Planned, replanned and driven paths, as in Figs. 14-15.")?,
        )
        .section(Section::new("Configuration").code("Configuration (TOML)", "[track]\ncontroller = \"tsk\"\nsample_time = 0.1 # s\n\n[plan]\ncost = \"band\"\n"))
        .footer("Generated by wmr-nav.");
    report.write(out.join("report.html"))?;
    eprintln!("wrote figures to {}", out.display());
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("wmr-nav-report-samples"));
    let out = create_out_dir(out)?;

    let e1 = example1(&out)?;
    let map = example2(&out)?;
    big_map(&out)?;
    report(&out, e1, &map)
}
