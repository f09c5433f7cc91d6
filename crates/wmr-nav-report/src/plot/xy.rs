//! Paths in the plane with equal axis scales (the paper's Fig. 7).

use super::axes::{
    auto_range, build_axes, draw_frame, draw_title, equal_aspect, pixel_runs, plot_area_px,
    run_points, title_width, usable, y_area_for, AxesSpec, PixelMap, TITLE_H, TITLE_PX, TOL,
};
use super::legend::{self, draw_marker, Entry, Key};
use super::render::Render;
use super::svg::{Rect, Svg};
use super::{auto_colors, impl_figure, PointMark, Series};
use crate::error::Result;
use crate::style::{palette, LegendPos, LineStyle, Marker, Size};

/// Paths in the x-y plane, e.g. the reference and the actual trajectory.
///
/// With `equal_aspect` (the default) one metre has the same length on both axes, so circles look
/// like circles; the figure's height follows the data's aspect ratio unless `size` is set.
///
/// # Examples
/// ```
/// use wmr_nav_report::{Figure, XyPlot};
/// let r: Vec<[f64; 2]> = (0..=100).map(|i| {
///     let a = i as f64 * 0.0628;
///     [a.cos(), a.sin()]
/// }).collect();
/// let a: Vec<[f64; 2]> = r.iter().map(|p| [p[0] * 1.01, p[1] * 0.99]).collect();
/// let plot = XyPlot::reference_vs_actual("Circle", &r, &a);
/// let png = plot.to_png().unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct XyPlot {
    /// Figure title (empty: none).
    pub title: String,
    /// Horizontal axis label (default `x [m]`).
    pub x_label: String,
    /// Vertical axis label (default `y [m]`).
    pub y_label: String,
    /// The paths.
    pub series: Vec<Series>,
    /// Point markers (start, end, ...), drawn above the paths.
    pub points: Vec<PointMark>,
    /// Ranges (default: the data plus 6 %, then widened for equal aspect).
    pub x_range: Option<(f64, f64)>,
    /// See `x_range`.
    pub y_range: Option<(f64, f64)>,
    /// Same scale on both axes (default true).
    pub equal_aspect: bool,
    /// Legend placement (default: the emptiest inside corner).
    pub legend: LegendPos,
    /// Figure size (default: 680 px high, width from the data's aspect ratio, 520 to 1000 px).
    pub size: Option<Size>,
}

impl XyPlot {
    /// An empty plot with a title.
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            series: Vec::new(),
            points: Vec::new(),
            x_range: None,
            y_range: None,
            equal_aspect: true,
            legend: LegendPos::Auto,
            size: None,
        }
    }

    /// The paper's Fig. 7 layout: the actual path solid (blue), the reference dashed (vermilion)
    /// on top of it, a start marker at the reference's first point and an end marker at the
    /// actual path's last point.
    pub fn reference_vs_actual(
        title: impl Into<String>,
        reference: &[[f64; 2]],
        actual: &[[f64; 2]],
    ) -> Self {
        // The dashed reference goes on top, so it stays visible where the paths coincide.
        let mut p = Self::new(title)
            .with_series(
                Series::from_points("actual", actual).style(LineStyle::solid(palette::BLUE)),
            )
            .with_series(
                Series::from_points("reference", reference)
                    .style(LineStyle::dashed(palette::VERMILION)),
            );
        if let Some(s) = reference.first() {
            p.points.push(PointMark::new("start", *s, Marker::start()));
        }
        if let Some(e) = actual.last() {
            p.points.push(PointMark::new("end", *e, Marker::end()));
        }
        p
    }

    /// Adds a series (builder style).
    pub fn with_series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Adds a point marker (builder style).
    pub fn with_point(mut self, p: PointMark) -> Self {
        self.points.push(p);
        self
    }

    fn data_ranges(&self) -> ((f64, f64), (f64, f64)) {
        let xs = self.series.iter().flat_map(|s| s.xs.iter().copied());
        let ys = self.series.iter().flat_map(|s| s.ys.iter().copied());
        let px = self.points.iter().map(|p| p.pos[0]);
        let py = self.points.iter().map(|p| p.pos[1]);
        (
            usable(self.x_range).unwrap_or_else(|| auto_range(xs.chain(px), 0.06)),
            usable(self.y_range).unwrap_or_else(|| auto_range(ys.chain(py), 0.06)),
        )
    }

    fn spec(&self) -> AxesSpec<'_> {
        let (_, y) = self.data_ranges();
        AxesSpec {
            x_label: &self.x_label,
            y_label: &self.y_label,
            x_ticks_n: 8,
            y_area: y_area_for(y, 7, 12),
            ..AxesSpec::default()
        }
    }

    fn legend_entries(&self, styles: &[LineStyle]) -> Vec<Entry> {
        let mut v: Vec<Entry> = self
            .series
            .iter()
            .zip(styles)
            .filter(|(s, _)| !s.label.is_empty())
            .map(|(s, st)| Entry { label: s.label.clone(), key: Key::Line(*st) })
            .collect();
        v.extend(
            self.points
                .iter()
                .filter(|p| !p.label.is_empty())
                .map(|p| Entry { label: p.label.clone(), key: Key::Marker(p.marker) }),
        );
        v
    }

    /// Axis ranges for a `pw x ph` px plot: the data, made equal-aspect, and with head room at
    /// the top when an automatic legend would otherwise cover data in every corner.
    fn ranges(&self, pw: u32, ph: u32, entries: &[Entry]) -> ((f64, f64), (f64, f64)) {
        let fit = |x, y| if self.equal_aspect { equal_aspect(x, y, pw, ph) } else { (x, y) };
        let (dx, dy) = self.data_ranges();
        let (x, y) = fit(dx, dy);
        if self.legend != LegendPos::Auto || entries.is_empty() || self.y_range.is_some() {
            return (x, y);
        }
        let map = PixelMap { x, y, px: (0.0, f64::from(pw)), py: (f64::from(ph), 0.0) };
        let mut pts: Vec<(f64, f64)> = Vec::new();
        for s in &self.series {
            pts.extend(run_points(&pixel_runs(&s.xs, &s.ys, &map, 1.0)));
        }
        pts.extend(self.points.iter().map(|p| map.map(p.pos[0], p.pos[1])));
        let size = legend::box_size(entries);
        if legend::fewest_covered(&map, size, &pts) == 0 {
            return (x, y);
        }
        let extra = (size.1 + 24.0) / f64::from(ph.max(1)) * (y.1 - y.0);
        fit(dx, (dy.0, dy.1.max(y.1) + extra))
    }

    fn right_margin(&self, entries: &[Entry]) -> u32 {
        if self.legend == LegendPos::Right && !entries.is_empty() {
            legend::box_size(entries).0 as u32 + 24
        } else {
            24
        }
    }
}

impl Render for XyPlot {
    fn fig_size(&self) -> Size {
        if let Some(s) = self.size {
            return s;
        }
        let height = 680u32;
        let ((x0, x1), (y0, y1)) = self.data_ranges();
        let spec = AxesSpec {
            right: self.right_margin(&self.legend_entries(&auto_colors(&self.series))),
            ..self.spec()
        };
        let title_h = if self.title.is_empty() { 8 } else { TITLE_H };
        let (_, ph) = plot_area_px(1000, height - title_h, &spec);
        let pw = f64::from(ph) * (x1 - x0) / (y1 - y0);
        let title_w = title_width(&self.title, TITLE_PX) as u32 + 40;
        let width =
            (pw.round() as u32 + spec.y_area + spec.right + 8).max(title_w).clamp(520, 1000);
        Size::new(width, height)
    }

    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()> {
        for s in &self.series {
            s.validate()?;
        }
        let area = draw_title(svg, area, &self.title);
        let styles = auto_colors(&self.series);
        let entries = self.legend_entries(&styles);
        let mut spec = self.spec();
        spec.right = self.right_margin(&entries);
        let (pw, ph) = plot_area_px(area.w as u32, area.h as u32, &spec);
        (spec.x, spec.y) = self.ranges(pw, ph, &entries);
        let map = build_axes(svg, area, &spec);
        let mut all_pts = Vec::new();
        for (s, st) in self.series.iter().zip(&styles) {
            let runs = pixel_runs(&s.xs, &s.ys, &map, TOL);
            svg.lines(&runs, st);
            all_pts.extend(run_points(&runs));
        }
        for p in &self.points {
            if p.pos[0].is_finite() && p.pos[1].is_finite() {
                let c = map.map(p.pos[0], p.pos[1]);
                all_pts.push(c);
                draw_marker(svg, c, &p.marker);
            }
        }
        draw_frame(svg, &map);
        match self.legend {
            LegendPos::Hidden => {}
            LegendPos::Right => {
                let r = map.rect();
                legend::draw(svg, &entries, (r.right() + 12.0, r.y), false);
            }
            pos => {
                let at = legend::inside_corner(pos, &map, legend::box_size(&entries), &all_pts);
                legend::draw(svg, &entries, at, true);
            }
        }
        Ok(())
    }
}

impl_figure!(XyPlot);
