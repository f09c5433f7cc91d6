//! Behaviour of the public outputs: figures (SVG, PNG), the HTML report, CSV and atomic writes.

use std::collections::HashSet;
use std::fs;
use std::path::Path;

use base64::Engine as _;

use wmr_nav_report::html::MetricRow;
use wmr_nav_report::{
    palette, write_atomic, write_csv, CellShade, Figure, LegendPos, LineStyle, MapPath, MapPlot,
    MapRaster, Marker, MetricsTable, Obstacle, Panel, PointMark, Report, ReportError, ScalarField,
    Section, Series, Size, StackedTimePlot, Table, TimePlot, XyPlot,
};

fn ramp(n: usize) -> (Vec<f64>, Vec<f64>) {
    let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
    let y = t.iter().map(|t| (t * 0.5).sin()).collect();
    (t, y)
}

/// Decodes a PNG and returns (width, height, number of distinct colours).
fn png_stats(png: &[u8]) -> (u32, u32, usize) {
    let img = image::load_from_memory_with_format(png, image::ImageFormat::Png).unwrap().to_rgb8();
    let colours: HashSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    (img.width(), img.height(), colours.len())
}

fn assert_svg_doc(svg: &str, must_contain: &[&str]) {
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    assert!(svg.trim_end().ends_with("</svg>"));
    for s in must_contain {
        assert!(svg.contains(s), "SVG lacks {s:?}");
    }
    // Every element opened is closed: count tags roughly.
    assert_eq!(svg.matches("<text").count(), svg.matches("</text>").count());
    assert!(!strip_data_uris(svg).contains("NaN"), "SVG contains NaN coordinates");
}

/// The SVG without the base64 payloads (which may contain any letters).
fn strip_data_uris(svg: &str) -> String {
    let mut out = String::new();
    let mut rest = svg;
    while let Some(i) = rest.find("base64,") {
        out.push_str(&rest[..i]);
        let tail = &rest[i..];
        rest = &tail[tail.find('"').unwrap_or(tail.len())..];
    }
    out.push_str(rest);
    out
}

fn floor_raster(w: usize, h: usize, res: f64) -> MapRaster {
    MapRaster::from_fn(w, h, res, [-1.0, -2.0], |c, r| {
        if c == 0 || r == 0 || c == w - 1 || r == h - 1 || (c == w / 2 && r > h / 3) {
            CellShade::Occupied
        } else if c > w * 3 / 4 && r < h / 4 {
            CellShade::Unknown
        } else {
            CellShade::Free
        }
    })
    .unwrap()
}

#[test]
fn time_plot_svg_has_labels_and_png_has_requested_size() {
    let (t, y) = ramp(500);
    let plot = TimePlot::new("Linear velocity", "v [m/s]")
        .with_series(Series::new("v measured", t.clone(), y.clone()))
        .with_series(
            Series::new("v_r", t, y.iter().map(|v| v * 0.9).collect())
                .style(LineStyle::dashed(palette::BLACK)),
        )
        .with_size(640, 360);
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(
        &svg,
        &["Linear velocity", "v [m/s]", "time t [s]", "v measured", "v_r", "stroke-dasharray"],
    );
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (640, 360));
    assert!(colours > 10, "PNG looks uniform ({colours} colours)");
}

#[test]
fn stacked_plot_has_every_panel_label_and_one_time_label() {
    let (t, y) = ramp(300);
    let plot = StackedTimePlot::new("Tracking errors")
        .with_panel(Panel::new("e_x [m]").with_series(Series::new("tsk", t.clone(), y.clone())))
        .with_panel(Panel::new("e_y [m]").with_series(Series::new("tsk", t.clone(), y.clone())))
        .with_panel(Panel::new("e_θ [rad]").with_series(Series::new("tsk", t, y)));
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["e_x [m]", "e_y [m]", "e_θ [rad]"]);
    assert_eq!(svg.matches("time t [s]").count(), 1);
    let size = plot.size();
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (size.width, size.height));
    assert!(colours > 10);
}

#[test]
fn shared_legend_lists_each_series_once() {
    let (t, y) = ramp(300);
    let panel = |label: &str| {
        Panel::new(label)
            .with_series(Series::new("kinematic", t.clone(), y.clone()))
            .with_series(Series::new("tsk-adaptive", t.clone(), y.iter().map(|v| -v).collect()))
    };
    let stack = || StackedTimePlot::new("errors").with_panel(panel("e_x")).with_panel(panel("e_y"));
    let per_panel = stack().to_svg().unwrap();
    assert_eq!(per_panel.matches("tsk-adaptive").count(), 2);
    let plot = stack().with_shared_legend();
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["e_x", "e_y", "kinematic"]);
    assert_eq!(svg.matches("tsk-adaptive").count(), 1);
    assert_eq!(svg.matches("kinematic").count(), 1);
    let (w, h, _) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (plot.size().width, plot.size().height));
}

#[test]
fn xy_plot_marks_start_and_end() {
    let r: Vec<[f64; 2]> = (0..400)
        .map(|i| {
            let a = i as f64 * 0.0157;
            [0.775 * a.sin(), 0.775 * (1.0 - a.cos())]
        })
        .collect();
    let a: Vec<[f64; 2]> = r.iter().map(|p| [p[0] + 0.01, p[1] - 0.01]).collect();
    let plot = XyPlot::reference_vs_actual("Example 1", &r, &a);
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["reference", "actual", "start", "end", "x [m]", "y [m]"]);
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (plot.size().width, plot.size().height));
    assert!(colours > 10);
}

#[test]
fn gaps_and_out_of_range_values_do_not_break_drawing() {
    let t: Vec<f64> = (0..100).map(f64::from).collect();
    let mut y: Vec<f64> = t.iter().map(|t| t * 0.01).collect();
    y[10] = f64::NAN;
    y[20] = f64::INFINITY;
    y[30] = 1e6;
    let mut plot = TimePlot::new("gaps", "y [-]").with_series(Series::new("y", t, y));
    plot.y_range = Some((0.0, 1.0));
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["gaps"]);
    // Empty plots still render axes.
    let empty = TimePlot::new("empty", "y [-]");
    assert!(empty.to_png().is_ok());
}

#[test]
fn mismatched_lengths_and_bad_sizes_are_input_errors() {
    let plot = TimePlot::new("t", "y").with_series(Series::new("s", vec![0.0, 1.0], vec![0.0]));
    assert!(matches!(plot.to_svg(), Err(ReportError::InvalidInput(_))));
    let plot = TimePlot::new("t", "y").with_size(0, 100);
    assert!(matches!(plot.to_png(), Err(ReportError::InvalidInput(_))));
    let stack = StackedTimePlot::new("none");
    assert!(matches!(stack.to_svg(), Err(ReportError::InvalidInput(_))));
}

#[test]
fn map_plot_embeds_the_raster_as_one_image() {
    let raster = floor_raster(120, 60, 0.1);
    let plot = MapPlot::new("Floor", raster)
        .with_obstacle(Obstacle::Rect { min: [3.0, 0.0], max: [4.0, 1.0] })
        .with_obstacle(Obstacle::Circle { center: [8.0, 1.0], radius: 0.3 })
        .with_path(MapPath::new(
            "planned path",
            vec![[0.0, 0.0], [5.0, 1.0], [9.0, 2.0]],
            LineStyle::dashed(palette::VERMILION),
        ))
        .with_path(MapPath::new(
            "actual trajectory",
            vec![[0.0, 0.1], [5.0, 1.1], [9.0, 2.1]],
            LineStyle::solid(palette::BLUE),
        ))
        .with_point(PointMark::new("start", [0.0, 0.0], Marker::start()))
        .with_point(PointMark::new("goal", [9.0, 2.0], Marker::end()));
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(
        &svg,
        &["Floor", "planned path", "actual trajectory", "obstacle not on the map", "goal"],
    );
    assert_eq!(svg.matches("<image").count(), 1);
    assert!(svg.contains("href=\"data:image/png;base64,"));
    // Not one rectangle per cell.
    assert!(svg.matches("<rect").count() < 200, "{} rects", svg.matches("<rect").count());
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (plot.size().width, plot.size().height));
    assert!(colours > 10);
}

#[test]
fn embedded_raster_decodes_and_shows_walls() {
    let raster = floor_raster(40, 20, 0.2);
    let mut plot = MapPlot::new("", raster);
    plot.legend = LegendPos::Hidden;
    let svg = plot.to_svg().unwrap();
    let start = svg.find("base64,").unwrap() + 7;
    let end = start + svg[start..].find('"').unwrap();
    let b64 = &svg[start..end];
    let png = base64::engine::general_purpose::STANDARD.decode(b64).unwrap();
    let img = image::load_from_memory_with_format(&png, image::ImageFormat::Png).unwrap().to_rgb8();
    // Small maps are embedded cell for cell: the border cells are walls, the inside is free.
    assert_eq!((img.width(), img.height()), (40, 20));
    assert!(img.get_pixel(0, 0).0[0] < 100);
    assert_eq!(img.get_pixel(5, 10).0, [255, 255, 255]);
}

/// The value of attribute `name` of an element (`<tag ... name="v" ...>`), as a number.
fn attr(elem: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let i = elem.find(&key)? + key.len();
    elem[i..].split('"').next()?.parse().ok()
}

/// Every `<tag ...>` element of an SVG, with the text up to its closing tag (for `<text>`).
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<(&'a str, &'a str)> {
    let open = format!("<{tag} ");
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        let e = &rest[i..];
        let end = e.find('>').unwrap();
        let body = e[end + 1..].split('<').next().unwrap_or("");
        out.push((&e[..end], body));
        rest = &e[end..];
    }
    out
}

/// A linear map fitted to two (value, pixel) pairs.
fn fit(a: (f64, f64), b: (f64, f64)) -> impl Fn(f64) -> f64 {
    let s = (b.1 - a.1) / (b.0 - a.0);
    move |v| a.1 + s * (v - a.0)
}

/// The data-to-pixel map of a plot's axes, read from what the SVG draws: the x tick labels
/// (centred on their ticks) and the horizontal grid lines (at the y ticks, in label order).
fn axes_of(svg: &str) -> (impl Fn(f64) -> f64, impl Fn(f64) -> f64) {
    let labels = elements(svg, "text");
    let ticks = |anchor: &str| -> Vec<(f64, &str)> {
        labels
            .iter()
            .filter(|(e, b)| {
                e.contains(&format!("text-anchor=\"{anchor}\"")) && b.parse::<f64>().is_ok()
            })
            .filter(|(e, _)| e.contains("font-size=\"14.52\""))
            .map(|(e, b)| (attr(e, if anchor == "middle" { "x" } else { "y" }).unwrap(), *b))
            .collect()
    };
    let xt = ticks("middle");
    let mut yt = ticks("end");
    yt.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut rows: Vec<f64> = elements(svg, "line")
        .iter()
        .filter(|(e, _)| e.contains("#e1e1e1") && attr(e, "y1") == attr(e, "y2"))
        .map(|(e, _)| attr(e, "y1").unwrap())
        .collect();
    rows.sort_by(f64::total_cmp);
    assert!(xt.len() >= 2 && yt.len() >= 2 && rows.len() == yt.len(), "{xt:?} {yt:?} {rows:?}");
    let v = |s: &str| s.parse::<f64>().unwrap();
    let (x0, x1) = (xt[0], xt[xt.len() - 1]);
    let n = yt.len() - 1;
    (fit((v(x0.1), x0.0), (v(x1.1), x1.0)), fit((v(yt[0].1), rows[0]), (v(yt[n].1), rows[n])))
}

#[test]
fn map_raster_image_covers_the_map_extent_on_the_axes() {
    // 12 m x 6 m, lower-left corner at (-1, -2): the map spans x -1..11, y -2..4.
    let plot = MapPlot::new("Floor", floor_raster(120, 60, 0.1)).with_path(MapPath::new(
        "path",
        vec![[0.0, 0.0], [9.0, 2.0]],
        LineStyle::solid(palette::BLUE),
    ));
    let svg = plot.to_svg().unwrap();
    let (px, py) = axes_of(&svg);
    let images = elements(&svg, "image");
    assert_eq!(images.len(), 1);
    let img = images[0].0;
    let (x, y) = (attr(img, "x").unwrap(), attr(img, "y").unwrap());
    let (w, h) = (attr(img, "width").unwrap(), attr(img, "height").unwrap());
    // Grid lines sit on pixel centres: up to a pixel of slack.
    let close = |a: f64, b: f64| (a - b).abs() <= 1.0;
    assert!(
        close(x, px(-1.0)) && close(x + w, px(11.0)),
        "x {x}..{} vs {}..{}",
        x + w,
        px(-1.0),
        px(11.0)
    );
    assert!(
        close(y, py(4.0)) && close(y + h, py(-2.0)),
        "y {y}..{} vs {}..{}",
        y + h,
        py(4.0),
        py(-2.0)
    );
    // The raster is drawn below the path: the image comes first in the document.
    assert!(svg.find("<image").unwrap() < svg.find("<path").unwrap());
    // In the PNG, the wall at column 60 (x 5.0..5.1 m, rows below the top third) is dark and the
    // free space beside it white.
    let png = plot.to_png().unwrap();
    let img = image::load_from_memory_with_format(&png, image::ImageFormat::Png).unwrap().to_rgb8();
    let at = |wx: f64, wy: f64| img.get_pixel(px(wx) as u32, py(wy) as u32).0;
    assert!(at(5.05, 0.5)[0] < 100, "{:?}", at(5.05, 0.5));
    assert_eq!(at(4.5, 0.5), [255, 255, 255]);
    assert!(at(-0.95, 0.5)[0] < 100, "left border wall {:?}", at(-0.95, 0.5));
}

#[test]
fn colour_bar_is_an_image_with_labelled_ends() {
    let raster = floor_raster(40, 20, 0.2);
    let values: Vec<f64> = (0..800).map(|i| f64::from(i % 40) * 0.05).collect();
    let plot = MapPlot::new("", raster.with_scalar(ScalarField::new("clearance [m]", values)));
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["clearance [m]", ">0</text>", ">1.95</text>"]);
    let images = elements(&svg, "image");
    assert_eq!(images.len(), 2, "map and colour bar");
    assert_eq!(attr(images[1].0, "width"), Some(16.0));
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (plot.size().width, plot.size().height));
    assert!(colours > 50);
}

#[test]
fn large_map_renders() {
    let n = 2000;
    let raster = MapRaster::from_fn(n, n, 0.05, [0.0, 0.0], |c, r| {
        if c % 100 < 2 || r % 150 < 2 {
            CellShade::Occupied
        } else {
            CellShade::Free
        }
    })
    .unwrap();
    let values: Vec<f64> = (0..n * n).map(|i| (i % n) as f64 * 0.05).collect();
    let raster = raster.with_scalar(ScalarField::new("clearance [m]", values));
    let plot = MapPlot::new("2000 x 2000", raster).with_path(MapPath::new(
        "path",
        vec![[1.0, 1.0], [90.0, 90.0]],
        LineStyle::solid(palette::BLUE),
    ));
    let svg = plot.to_svg().unwrap();
    assert_svg_doc(&svg, &["clearance [m]"]);
    // One image for the map, one for the colour bar; the map's is resampled to at most 1.5 times
    // its displayed size, not 2000 x 2000.
    assert_eq!(svg.matches("<image").count(), 2);
    assert!(svg.len() < 1_000_000, "{} bytes", svg.len());
    let (w, h, colours) = png_stats(&plot.to_png().unwrap());
    assert_eq!((w, h), (plot.size().width, plot.size().height));
    assert!(colours > 50);
}

#[test]
fn map_raster_size_mismatch_is_an_input_error() {
    let mut r = floor_raster(10, 10, 0.1);
    r.cells.pop();
    assert!(matches!(MapPlot::new("x", r).to_svg(), Err(ReportError::InvalidInput(_))));
}

#[test]
fn figures_save_as_svg_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let (t, y) = ramp(50);
    let plot =
        TimePlot::new("w", "ω [rad/s]").with_series(Series::new("ω", t, y)).with_size(400, 300);
    let (svg, png) = plot.save(dir.path(), "omega").unwrap();
    assert!(fs::read_to_string(svg).unwrap().starts_with("<svg"));
    assert_eq!(png_stats(&fs::read(png).unwrap()).0, 400);
    let names = entries(dir.path());
    assert_eq!(names, vec!["omega.png".to_string(), "omega.svg".to_string()]);
}

#[test]
fn report_escapes_text_and_inlines_figures() {
    let (t, y) = ramp(50);
    let fig =
        TimePlot::new("v <fig>", "v [m/s]").with_series(Series::new("v", t, y)).with_size(500, 300);
    let table = MetricsTable::new("Errors & <more>", vec!["kinematic".into(), "tsk".into()])
        .with_row(MetricRow::from_values("RMS <b>position</b>", "m", &[0.004, 0.0008]));
    let html = Report::new("Run <script>alert(1)</script>")
        .subtitle("a & b")
        .summary("reached", "<yes>")
        .section(
            Section::new("Tracking")
                .paragraph("x < y && \"quoted\"")
                .key_values([("key<", "value>")])
                .metrics(table)
                .figure(&fig, "caption <i>")
                .unwrap()
                .code("Configuration (TOML)", "[plan]\nname = \"<script>\"\n"),
        )
        .to_html()
        .unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(!html.contains("<script"), "unescaped script tag");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
    assert!(html.contains("x &lt; y &amp;&amp; &quot;quoted&quot;"));
    assert!(html.contains("Errors &amp; &lt;more&gt;"));
    assert!(html.contains("name = &quot;&lt;script&gt;&quot;"));
    assert!(html.contains("<svg") && html.contains("v &lt;fig&gt;"));
    assert!(html.contains("class=\"num best\">0.000800</td>"));
    assert!(
        !html.contains("http://")
            || html.matches("http://").count()
                == html.matches("http://www.w3.org/2000/svg").count()
    );
    assert!(!html.contains("https://"));
}

#[test]
fn report_rejects_svg_with_script() {
    let html = Report::new("x")
        .section(Section::new("s").svg("<svg><script>alert(1)</script></svg>".into(), "bad"))
        .to_html();
    assert!(matches!(html, Err(ReportError::InvalidInput(_))));
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn atomic_write_leaves_no_temp_file_and_keeps_the_old_file_on_error() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("log.csv");
    write_atomic(&p, b"old").unwrap();
    // A row of the wrong length fails before anything is written: the old file stays.
    let e = write_csv(&p, &["t", "x"], vec![vec![0.0, 1.0], vec![2.0]]);
    assert!(matches!(e, Err(ReportError::InvalidInput(_))));
    assert_eq!(fs::read(&p).unwrap(), b"old");
    // A failed rename (target is a non-empty folder) removes the temporary file.
    let sub = dir.path().join("report.html");
    fs::create_dir(&sub).unwrap();
    fs::write(sub.join("x"), b"x").unwrap();
    assert!(Report::new("r").write(&sub).is_err());
    assert_eq!(entries(dir.path()), vec!["log.csv".to_string(), "report.html".to_string()]);
}

#[test]
fn csv_round_trips_through_the_csv_reader() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("log.csv");
    let t = Table::new()
        .with_column("t", vec![0.0, 0.1, 0.2])
        .with_column("x", vec![1.0 / 3.0, -2.5e-9, f64::NAN]);
    t.write(&p).unwrap();
    let mut rd = csv::Reader::from_path(&p).unwrap();
    assert_eq!(rd.headers().unwrap().iter().collect::<Vec<_>>(), vec!["t", "x"]);
    let rows: Vec<Vec<f64>> =
        rd.records().map(|r| r.unwrap().iter().map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows[0][1].to_bits(), (1.0f64 / 3.0).to_bits());
    assert_eq!(rows[1][1], -2.5e-9);
    assert!(rows[2][1].is_nan());
    assert_eq!(entries(dir.path()), vec!["log.csv".to_string()]);
    let _ = Size::default();
}
