//! Signals over time: one panel ([`TimePlot`]) or several sharing the time axis
//! ([`StackedTimePlot`]).

use super::axes::{
    auto_range, build_axes, draw_frame, draw_title, pixel_runs, run_points, usable, y_area_for,
    AxesSpec, TITLE_H, TOL,
};
use super::legend::{self, Entry, Key};
use super::render::Render;
use super::svg::{Rect, Svg};
use super::{auto_colors, impl_figure, Series};
use crate::error::{ReportError, Result};
use crate::style::{LegendPos, LineStyle, Size};

/// Default label of the time axis.
const TIME_LABEL: &str = "time t [s]";

/// A single panel of signals over time, e.g. v and v_r (the paper's Fig. 10a).
///
/// # Examples
/// ```
/// use wmr_nav_report::{Figure, Series, TimePlot};
/// let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
/// let v: Vec<f64> = t.iter().map(|t| 0.04 * (1.0 - (-t).exp())).collect();
/// let plot = TimePlot::new("Linear velocity", "v [m/s]").with_series(Series::new("v", t, v));
/// let svg = plot.to_svg().unwrap();
/// assert!(svg.starts_with("<svg") && svg.contains("Linear velocity"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TimePlot {
    /// Figure title (empty: none).
    pub title: String,
    /// Label of the time axis with unit (default `time t [s]`).
    pub x_label: String,
    /// Label of the value axis with unit, e.g. `v [m/s]`.
    pub y_label: String,
    /// The lines; series with the default style get palette colours in order.
    pub series: Vec<Series>,
    /// Time range (default: tight around the data).
    pub x_range: Option<(f64, f64)>,
    /// Value range (default: the data plus 8 % on each side).
    pub y_range: Option<(f64, f64)>,
    /// Horizontal reference lines, e.g. speed limits (value, stroke).
    pub hlines: Vec<(f64, LineStyle)>,
    /// Legend placement (default: the emptiest inside corner).
    pub legend: LegendPos,
    /// Figure size (default 900 x 500 px).
    pub size: Size,
}

impl TimePlot {
    /// An empty plot with a title and a value-axis label.
    pub fn new(title: impl Into<String>, y_label: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_label: TIME_LABEL.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            x_range: None,
            y_range: None,
            hlines: Vec::new(),
            legend: LegendPos::Auto,
            size: Size::default(),
        }
    }

    /// Adds a series (builder style).
    pub fn with_series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Sets the figure size (builder style).
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.size = Size::new(width, height);
        self
    }
}

/// One panel of a [`StackedTimePlot`].
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Label of the value axis with unit, e.g. `e_x [m]`.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Value range (default: the data plus 8 % on each side).
    pub y_range: Option<(f64, f64)>,
    /// Horizontal reference lines (value, stroke), e.g. zero.
    pub hlines: Vec<(f64, LineStyle)>,
    /// Legend placement (default: the emptiest inside corner; `Hidden` for none).
    pub legend: LegendPos,
}

impl Panel {
    /// An empty panel with a value-axis label.
    pub fn new(y_label: impl Into<String>) -> Self {
        Self {
            y_label: y_label.into(),
            series: Vec::new(),
            y_range: None,
            hlines: Vec::new(),
            legend: LegendPos::Auto,
        }
    }

    /// Adds a series (builder style).
    pub fn with_series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }
}

/// Panels stacked vertically over one shared time axis, e.g. e_x, e_y and e_theta (the paper's
/// Fig. 9 / 16). Only the bottom panel shows the time ticks and label.
#[derive(Debug, Clone, PartialEq)]
pub struct StackedTimePlot {
    /// Figure title (empty: none).
    pub title: String,
    /// Label of the shared time axis (default `time t [s]`).
    pub x_label: String,
    /// The panels, top to bottom.
    pub panels: Vec<Panel>,
    /// Time range (default: tight around all panels' data).
    pub x_range: Option<(f64, f64)>,
    /// Figure size (default: 900 px wide, about 210 px per panel).
    pub size: Option<Size>,
    /// One legend for the whole stack, in a row under the title, instead of one per panel (for
    /// panels that show the same series). Entries are the distinct labels in order of first use.
    pub shared_legend: bool,
}

impl StackedTimePlot {
    /// An empty stack with a title.
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            x_label: TIME_LABEL.into(),
            panels: Vec::new(),
            x_range: None,
            size: None,
            shared_legend: false,
        }
    }

    /// One legend row for the whole stack (builder style); see [`StackedTimePlot::shared_legend`].
    pub fn with_shared_legend(mut self) -> Self {
        self.shared_legend = true;
        self
    }

    /// Adds a panel at the bottom (builder style).
    pub fn with_panel(mut self, p: Panel) -> Self {
        self.panels.push(p);
        self
    }
}

const X_AREA: u32 = 56;

/// Draws one panel into `area`.
fn draw_panel(svg: &mut Svg, area: Rect, p: PanelRef<'_>, x: (f64, f64), x_ticks: bool) {
    let y = panel_y_range(&p, x);
    let styles = auto_colors(p.series);
    let entries: Vec<Entry> = p
        .series
        .iter()
        .zip(&styles)
        .filter(|(s, _)| !s.label.is_empty())
        .map(|(s, st)| Entry { label: s.label.clone(), key: Key::Line(*st) })
        .collect();
    let lbox = legend::box_size(&entries);
    let right =
        if p.legend == LegendPos::Right && !entries.is_empty() { lbox.0 as u32 + 24 } else { 24 };
    let spec = AxesSpec {
        x_label: p.x_label,
        y_label: p.y_label,
        x,
        y,
        x_ticks,
        x_area: X_AREA,
        y_area: p.y_area,
        right,
        ..AxesSpec::default()
    };
    let map = build_axes(svg, area, &spec);
    for (v, st) in p.hlines {
        svg.lines(&pixel_runs(&[x.0, x.1], &[*v, *v], &map, TOL), st);
    }
    let mut all_pts = Vec::new();
    for (s, st) in p.series.iter().zip(&styles) {
        let runs = pixel_runs(&s.xs, &s.ys, &map, TOL);
        svg.lines(&runs, st);
        if p.legend == LegendPos::Auto {
            all_pts.extend(run_points(&runs));
        }
    }
    draw_frame(svg, &map);
    match p.legend {
        LegendPos::Hidden => {}
        LegendPos::Right => {
            let r = map.rect();
            legend::draw(svg, &entries, (r.right() + 12.0, r.y), false);
        }
        pos => {
            let at = legend::inside_corner(pos, &map, lbox, &all_pts);
            legend::draw(svg, &entries, at, true);
        }
    }
}

/// The value range of a panel: as given, or the data within the time range plus 8 %.
fn panel_y_range(p: &PanelRef<'_>, x: (f64, f64)) -> (f64, f64) {
    usable(p.y_range).unwrap_or_else(|| {
        let vals = p.series.iter().flat_map(|s| {
            s.xs.iter().zip(&s.ys).filter(move |(t, _)| **t >= x.0 && **t <= x.1).map(|(_, y)| *y)
        });
        auto_range(vals.chain(p.hlines.iter().map(|h| h.0)), 0.08)
    })
}

/// The parts of a panel the drawing needs (shared by both plot types).
#[derive(Clone, Copy)]
struct PanelRef<'a> {
    y_area: u32,
    x_label: &'a str,
    y_label: &'a str,
    series: &'a [Series],
    y_range: Option<(f64, f64)>,
    hlines: &'a [(f64, LineStyle)],
    legend: LegendPos,
}

fn time_range<'a>(
    series: impl Iterator<Item = &'a Series>,
    given: Option<(f64, f64)>,
) -> (f64, f64) {
    usable(given).unwrap_or_else(|| auto_range(series.flat_map(|s| s.xs.iter().copied()), 0.0))
}

impl Render for TimePlot {
    fn fig_size(&self) -> Size {
        self.size
    }

    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()> {
        for s in &self.series {
            s.validate()?;
        }
        let area = draw_title(svg, area, &self.title);
        let x = time_range(self.series.iter(), self.x_range);
        let mut p = PanelRef {
            y_area: 0,
            x_label: &self.x_label,
            y_label: &self.y_label,
            series: &self.series,
            y_range: self.y_range,
            hlines: &self.hlines,
            legend: self.legend,
        };
        p.y_area = y_area_for(panel_y_range(&p, x), 7, 0);
        draw_panel(svg, area, p, x, true);
        Ok(())
    }
}

impl StackedTimePlot {
    /// The distinct series labels of all panels, in order of first use, with their strokes.
    fn shared_entries(&self) -> Vec<Entry> {
        let mut entries: Vec<Entry> = Vec::new();
        for p in &self.panels {
            for (s, st) in p.series.iter().zip(auto_colors(&p.series)) {
                if !s.label.is_empty() && !entries.iter().any(|e| e.label == s.label) {
                    entries.push(Entry { label: s.label.clone(), key: Key::Line(st) });
                }
            }
        }
        entries
    }
}

impl Render for StackedTimePlot {
    fn fig_size(&self) -> Size {
        self.size.unwrap_or_else(|| {
            let n = self.panels.len().max(1) as u32;
            let legend_h = if self.shared_legend { legend::ROW_BAND_H } else { 0 };
            Size::new(
                900,
                (if self.title.is_empty() { 8 } else { TITLE_H })
                    + legend_h
                    + X_AREA
                    + 12
                    + 190 * n,
            )
        })
    }

    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()> {
        if self.panels.is_empty() {
            return Err(ReportError::InvalidInput("stacked plot has no panels".into()));
        }
        for s in self.panels.iter().flat_map(|p| p.series.iter()) {
            s.validate()?;
        }
        let mut area = draw_title(svg, area, &self.title);
        if self.shared_legend {
            let entries = self.shared_entries();
            if !entries.is_empty() {
                legend::draw_row(svg, &entries, (area.x + area.w / 2.0, area.y));
                area = area.split_top(f64::from(legend::ROW_BAND_H)).1;
            }
        }
        let x = time_range(self.panels.iter().flat_map(|p| p.series.iter()), self.x_range);
        let refs: Vec<PanelRef<'_>> = self
            .panels
            .iter()
            .map(|p| PanelRef {
                y_area: 0,
                x_label: &self.x_label,
                y_label: &p.y_label,
                series: &p.series,
                y_range: p.y_range,
                hlines: &p.hlines,
                legend: if self.shared_legend { LegendPos::Hidden } else { p.legend },
            })
            .collect();
        // One label width for all panels keeps their axes aligned.
        let y_area = refs.iter().map(|p| y_area_for(panel_y_range(p, x), 7, 0)).max().unwrap_or(60);
        let n = self.panels.len() as u32;
        // Every panel gets the same plot height; the bottom one also holds the time axis.
        let each = (area.h as u32).saturating_sub(X_AREA + 12 + 12 * (n - 1)) / n;
        let mut rest = area;
        for (i, p) in refs.iter().enumerate() {
            let last = i + 1 == refs.len();
            let (this, below) =
                if last { (rest, rest) } else { rest.split_top(f64::from(each + 12)) };
            draw_panel(svg, this, PanelRef { y_area, ..*p }, x, last);
            rest = below;
        }
        Ok(())
    }
}

impl_figure!(TimePlot);
impl_figure!(StackedTimePlot);
