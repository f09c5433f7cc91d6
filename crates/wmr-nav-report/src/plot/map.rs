//! A building map in world metres with paths, obstacles and markers (the paper's Figs. 14-15).
//!
//! The occupancy grid is drawn as one image, never as per-cell rectangles: it is resampled to at
//! most 1.5 times the displayed pixels and embedded in the SVG as a base64 PNG `<image>` (the PNG
//! output is that SVG rasterised). A 2000 x 2000-cell map therefore costs about as much as a
//! small one.

use super::axes::{
    build_axes, draw_frame, draw_title, equal_aspect, fmt_tick, pixel_runs, plot_area_px,
    text_size, usable, y_area_for, AxesSpec, PixelMap, AXIS_COLOR, AXIS_LINE_H, AXIS_PX, TICK_PX,
    TITLE_H, TOL,
};
use super::legend::{self, draw_marker, Entry, Key};
use super::raster::{colormap_rgb, encode_png, resample, Window};
use super::render::Render;
use super::svg::{HAlign, Paint, Rect, Stroke, Svg, TextStyle, VAlign};
use super::{impl_figure, PointMark};
use crate::error::{ReportError, Result};
use crate::style::{palette, LegendPos, LineStyle, Rgb, Size};

/// What one map cell shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum CellShade {
    /// Known free space (white, or the scalar field's colour).
    #[default]
    Free,
    /// Known obstacle (dark grey).
    Occupied,
    /// Not observed (light grey).
    Unknown,
}

/// Colour maps for a scalar field over the free cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Colormap {
    /// Perceptually uniform, dark blue to yellow (default).
    #[default]
    Viridis,
    /// Light yellow to dark red; good for costs (paths stay visible on the light end).
    YlOrRd,
    /// White to dark blue; good for clearance.
    Blues,
}

/// A scalar per cell (cost, clearance, ...) drawn as a colour map over the free cells, with a
/// colour bar.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarField {
    /// One value per cell, row-major like the cells; non-finite values leave the cell's shade.
    pub values: Vec<f64>,
    /// Colour-bar label with unit, e.g. `clearance [m]`.
    pub label: String,
    /// Colour map (default viridis).
    pub colormap: Colormap,
    /// Value range mapped onto the colour map (default: the finite values' min and max).
    pub range: Option<(f64, f64)>,
    /// Opacity of the colour over white, 0 to 1 (default 0.85, so lines drawn on top stay
    /// readable).
    pub alpha: f64,
}

impl ScalarField {
    /// A field with the default colour map, range and opacity.
    pub fn new(label: impl Into<String>, values: Vec<f64>) -> Self {
        Self { values, label: label.into(), colormap: Colormap::Viridis, range: None, alpha: 0.85 }
    }

    fn value_range(&self) -> (f64, f64) {
        if let Some(r) = usable(self.range) {
            return r;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in self.values.iter().filter(|v| v.is_finite()) {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi > lo {
            (lo, hi)
        } else {
            (lo, lo + 1.0)
        }
    }
}

/// An occupancy grid to draw: `width x height` cells of `resolution` metres, row 0 at the top,
/// `origin` the world position (m) of the lower-left corner of the lower-left cell (the ROS
/// convention; world y points up).
#[derive(Debug, Clone, PartialEq)]
pub struct MapRaster {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Cell edge, m.
    pub resolution: f64,
    /// World position of the map's lower-left corner, m.
    pub origin: [f64; 2],
    /// Row-major cells, row 0 first (the top row).
    pub cells: Vec<CellShade>,
    /// Optional colour-mapped scalar over the free cells.
    pub scalar: Option<ScalarField>,
}

impl MapRaster {
    /// A raster from row-major cells (row 0 = top row).
    ///
    /// # Errors
    /// [`ReportError::InvalidInput`] if the sizes disagree or the resolution or origin is not
    /// finite and (for the resolution) positive.
    pub fn new(
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        cells: Vec<CellShade>,
    ) -> Result<Self> {
        let r = Self { width, height, resolution, origin, cells, scalar: None };
        r.validate()?;
        Ok(r)
    }

    /// A raster whose cell `(col, row)` is `f(col, row)`.
    ///
    /// # Errors
    /// As [`MapRaster::new`].
    pub fn from_fn(
        width: usize,
        height: usize,
        resolution: f64,
        origin: [f64; 2],
        f: impl Fn(usize, usize) -> CellShade,
    ) -> Result<Self> {
        let cells = (0..height).flat_map(|r| (0..width).map(move |c| (c, r))).map(|(c, r)| f(c, r));
        Self::new(width, height, resolution, origin, cells.collect())
    }

    /// The same raster with a scalar field (builder style; checked when drawn).
    pub fn with_scalar(mut self, field: ScalarField) -> Self {
        self.scalar = Some(field);
        self
    }

    /// Checks sizes, resolution and origin.
    ///
    /// # Errors
    /// [`ReportError::InvalidInput`] naming the problem.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(ReportError::InvalidInput(m));
        if self.width == 0 || self.height == 0 {
            return bad(format!("map raster is {}x{} cells", self.width, self.height));
        }
        if self.cells.len() != self.width * self.height {
            return bad(format!(
                "map raster has {} cells, {}x{} needs {}",
                self.cells.len(),
                self.width,
                self.height,
                self.width * self.height
            ));
        }
        if !(self.resolution.is_finite() && self.resolution > 0.0) {
            return bad(format!("map resolution {} m is not positive", self.resolution));
        }
        if !(self.origin[0].is_finite() && self.origin[1].is_finite()) {
            return bad("map origin is not finite".into());
        }
        if let Some(s) = &self.scalar {
            if s.values.len() != self.cells.len() {
                return bad(format!(
                    "scalar field has {} values for {} cells",
                    s.values.len(),
                    self.cells.len()
                ));
            }
        }
        Ok(())
    }

    /// World extent: `([x_min, y_min], [x_max, y_max])`, m.
    pub fn extent(&self) -> ([f64; 2], [f64; 2]) {
        let [ox, oy] = self.origin;
        (
            [ox, oy],
            [ox + self.width as f64 * self.resolution, oy + self.height as f64 * self.resolution],
        )
    }

    fn colors(&self) -> Vec<Rgb> {
        let (lo, hi) = self.scalar.as_ref().map_or((0.0, 1.0), ScalarField::value_range);
        self.cells
            .iter()
            .enumerate()
            .map(|(i, c)| match c {
                CellShade::Occupied => OCCUPIED,
                CellShade::Unknown => UNKNOWN,
                CellShade::Free => match &self.scalar {
                    Some(s) if s.values[i].is_finite() => {
                        let c = colormap_rgb(s.colormap, (s.values[i] - lo) / (hi - lo));
                        palette::WHITE.mix(c, s.alpha)
                    }
                    _ => palette::WHITE,
                },
            })
            .collect()
    }
}

const OCCUPIED: Rgb = Rgb(64, 64, 64);
const UNKNOWN: Rgb = Rgb(206, 206, 206);

/// An obstacle shape in world metres (e.g. obstacles the map does not show).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Obstacle {
    /// Axis-aligned rectangle between two corners.
    Rect {
        /// Lower-left corner, m.
        min: [f64; 2],
        /// Upper-right corner, m.
        max: [f64; 2],
    },
    /// Disc.
    Circle {
        /// Centre, m.
        center: [f64; 2],
        /// Radius, m.
        radius: f64,
    },
}

impl Obstacle {
    fn polygon(&self) -> Vec<(f64, f64)> {
        match *self {
            Obstacle::Rect { min, max } => {
                vec![(min[0], min[1]), (max[0], min[1]), (max[0], max[1]), (min[0], max[1])]
            }
            Obstacle::Circle { center, radius } => (0..72)
                .map(|k| {
                    let a = f64::from(k) * std::f64::consts::TAU / 72.0;
                    (center[0] + radius * a.cos(), center[1] + radius * a.sin())
                })
                .collect(),
        }
    }
}

/// A path drawn over the map, in world metres.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPath {
    /// Legend text (empty: not in the legend; repeated labels appear once).
    pub label: String,
    /// Points `[x, y]`, m.
    pub points: Vec<[f64; 2]>,
    /// Stroke.
    pub style: LineStyle,
}

impl MapPath {
    /// A path with a label and a stroke.
    pub fn new(label: impl Into<String>, points: Vec<[f64; 2]>, style: LineStyle) -> Self {
        Self { label: label.into(), points, style }
    }
}

/// An occupancy map with planned / replanned paths, the driven trajectory, obstacles and markers,
/// in world metres with equal axis scales.
///
/// # Examples
/// ```
/// use wmr_nav_report::{palette, CellShade, Figure, LineStyle, MapPath, MapPlot, MapRaster};
/// let raster = MapRaster::from_fn(50, 30, 0.1, [0.0, 0.0], |c, r| {
///     if r == 0 || r == 29 || c == 0 || c == 49 { CellShade::Occupied } else { CellShade::Free }
/// })
/// .unwrap();
/// let plot = MapPlot::new("Floor", raster).with_path(MapPath::new(
///     "planned",
///     vec![[0.5, 0.5], [4.5, 2.5]],
///     LineStyle::dashed(palette::VERMILION),
/// ));
/// let svg = plot.to_svg().unwrap();
/// assert!(svg.contains("data:image/png;base64,"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MapPlot {
    /// Figure title (empty: none).
    pub title: String,
    /// Horizontal axis label (default `x [m]`).
    pub x_label: String,
    /// Vertical axis label (default `y [m]`).
    pub y_label: String,
    /// The map.
    pub raster: MapRaster,
    /// Paths, drawn in order (put the driven trajectory last so it is on top).
    pub paths: Vec<MapPath>,
    /// Markers (start, goal, correction points, ...), drawn above the paths.
    pub points: Vec<PointMark>,
    /// Obstacle shapes, drawn above the map and below the paths.
    pub obstacles: Vec<Obstacle>,
    /// Legend text for the obstacles (default `obstacle not on the map`).
    pub obstacle_label: String,
    /// Obstacle colour (default orange).
    pub obstacle_color: Rgb,
    /// The world window to show, `([x_min, y_min], [x_max, y_max])` m (default: the whole map).
    pub view: Option<([f64; 2], [f64; 2])>,
    /// Legend placement (default: in a column right of the map).
    pub legend: LegendPos,
    /// Figure size (default: 1000 px wide, height from the map's aspect ratio).
    pub size: Option<Size>,
}

impl MapPlot {
    /// A map with nothing drawn over it yet.
    pub fn new(title: impl Into<String>, raster: MapRaster) -> Self {
        Self {
            title: title.into(),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            raster,
            paths: Vec::new(),
            points: Vec::new(),
            obstacles: Vec::new(),
            obstacle_label: "obstacle not on the map".into(),
            obstacle_color: palette::ORANGE,
            view: None,
            legend: LegendPos::Right,
            size: None,
        }
    }

    /// Adds a path (builder style).
    pub fn with_path(mut self, p: MapPath) -> Self {
        self.paths.push(p);
        self
    }

    /// Adds a marker (builder style).
    pub fn with_point(mut self, p: PointMark) -> Self {
        self.points.push(p);
        self
    }

    /// Adds an obstacle (builder style).
    pub fn with_obstacle(mut self, o: Obstacle) -> Self {
        self.obstacles.push(o);
        self
    }

    /// Zooms onto the bounding box of all paths and markers plus `margin` metres, within the
    /// map (builder style). Without paths or markers the whole map stays in view.
    pub fn with_view_around_paths(mut self, margin: f64) -> Self {
        let pts = self
            .paths
            .iter()
            .flat_map(|p| p.points.iter())
            .chain(self.points.iter().map(|p| &p.pos));
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in pts.filter(|p| p[0].is_finite() && p[1].is_finite()) {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if lo[0].is_finite() {
            let (emin, emax) = self.raster.extent();
            let m = margin.max(0.0);
            let lo = [(lo[0] - m).max(emin[0]), (lo[1] - m).max(emin[1])];
            let hi = [(hi[0] + m).min(emax[0]), (hi[1] + m).min(emax[1])];
            if hi[0] > lo[0] && hi[1] > lo[1] {
                self.view = Some((lo, hi));
            }
        }
        self
    }

    fn view_ranges(&self) -> ((f64, f64), (f64, f64)) {
        let (lo, hi) = match self.view {
            Some((lo, hi))
                if hi[0] > lo[0]
                    && hi[1] > lo[1]
                    && lo.iter().chain(&hi).all(|v| v.is_finite()) =>
            {
                (lo, hi)
            }
            _ => self.raster.extent(),
        };
        ((lo[0], hi[0]), (lo[1], hi[1]))
    }

    fn entries(&self) -> Vec<Entry> {
        let mut v: Vec<Entry> = Vec::new();
        let mut push = |e: Entry| {
            if !e.label.is_empty() && !v.iter().any(|o| o.label == e.label) {
                v.push(e);
            }
        };
        for p in &self.paths {
            push(Entry { label: p.label.clone(), key: Key::Line(p.style) });
        }
        if !self.obstacles.is_empty() {
            push(Entry {
                label: self.obstacle_label.clone(),
                key: Key::Patch {
                    fill: obstacle_fill(self.obstacle_color),
                    edge: self.obstacle_color,
                },
            });
        }
        for p in &self.points {
            push(Entry { label: p.label.clone(), key: Key::Marker(p.marker) });
        }
        v
    }

    /// Width of the colour-bar column, px (0 without a scalar field).
    fn colorbar_w(&self) -> u32 {
        match &self.raster.scalar {
            Some(s) => {
                let (lo, hi) = s.value_range();
                let tw = colorbar_ticks(lo, hi)
                    .iter()
                    .map(|v| text_size(&fmt_tick(*v, hi - lo), TICK_PX))
                    .fold(0.0, f64::max);
                (20.0 + 16.0 + 6.0 + tw.ceil() + 8.0 + AXIS_LINE_H + 8.0) as u32
            }
            None => 0,
        }
    }

    fn spec(&self) -> AxesSpec<'_> {
        let entries = self.entries();
        let legend_w = if self.legend == LegendPos::Right && !entries.is_empty() {
            legend::box_size(&entries).0 as u32 + 16
        } else {
            0
        };
        let (_, y) = self.view_ranges();
        AxesSpec {
            x_label: &self.x_label,
            y_label: &self.y_label,
            y_area: y_area_for(y, 8, 12),
            right: 20 + self.colorbar_w() + legend_w,
            x_ticks_n: 10,
            y_ticks_n: 8,
            ..AxesSpec::default()
        }
    }
}

fn obstacle_fill(c: Rgb) -> Rgb {
    palette::WHITE.mix(c, 0.55)
}

/// Sutherland-Hodgman clipping of a polygon (pixel coordinates) to the plot rectangle.
fn clip_polygon(poly: &[(f64, f64)], rect: (f64, f64, f64, f64)) -> Vec<(f64, f64)> {
    let (l, t, r, b) = rect;
    type Inside = fn((f64, f64), f64) -> bool;
    let edges: [(Inside, f64, bool); 4] = [
        (|p, v| p.0 >= v, l, true),
        (|p, v| p.0 <= v, r, true),
        (|p, v| p.1 >= v, t, false),
        (|p, v| p.1 <= v, b, false),
    ];
    let mut out = poly.to_vec();
    for (inside, v, vertical) in edges {
        let input = std::mem::take(&mut out);
        if input.is_empty() {
            break;
        }
        let cross = |a: (f64, f64), c: (f64, f64)| {
            if vertical {
                let s = (v - a.0) / (c.0 - a.0);
                (v, a.1 + s * (c.1 - a.1))
            } else {
                let s = (v - a.1) / (c.1 - a.1);
                (a.0 + s * (c.0 - a.0), v)
            }
        };
        for i in 0..input.len() {
            let cur = input[i];
            let prev = input[(i + input.len() - 1) % input.len()];
            match (inside(cur, v), inside(prev, v)) {
                (true, true) => out.push(cur),
                (true, false) => {
                    out.push(cross(prev, cur));
                    out.push(cur);
                }
                (false, true) => out.push(cross(prev, cur)),
                (false, false) => {}
            }
        }
    }
    out
}

/// The values the colour bar labels: its ends and quarters.
fn colorbar_ticks(lo: f64, hi: f64) -> [f64; 5] {
    [0.0, 0.25, 0.5, 0.75, 1.0].map(|f| lo + f * (hi - lo))
}

impl MapPlot {
    /// Draws the part of the raster inside the view as one embedded PNG image, stretched over
    /// exactly the world rectangle it shows.
    fn draw_raster(&self, svg: &mut Svg, map: &PixelMap) -> Result<()> {
        let r = &self.raster;
        let (emin, emax) = r.extent();
        let x0 = map.x.0.max(emin[0]);
        let x1 = map.x.1.min(emax[0]);
        let y0 = map.y.0.max(emin[1]);
        let y1 = map.y.1.min(emax[1]);
        if x1 <= x0 || y1 <= y0 {
            return Ok(());
        }
        let win = Window {
            c0: (x0 - emin[0]) / r.resolution,
            c1: (x1 - emin[0]) / r.resolution,
            r0: (emax[1] - y1) / r.resolution,
            r1: (emax[1] - y0) / r.resolution,
        };
        let (pl, pt) = map.map(x0, y1);
        let (pr, pb) = map.map(x1, y0);
        let w = (pr - pl).round().max(1.0) as u32;
        let h = (pb - pt).round().max(1.0) as u32;
        // Embed at the map's own resolution when that is not much finer than the figure;
        // otherwise at 1.5x the displayed size (sharp on high-DPI screens, still small).
        let nat_w = (win.c1 - win.c0).ceil().max(1.0) as u32;
        let nat_h = (win.r1 - win.r0).ceil().max(1.0) as u32;
        let (iw, ih, pixelated) = if nat_w <= w * 3 / 2 && nat_h <= h * 3 / 2 {
            (nat_w, nat_h, nat_w < w)
        } else {
            (w * 3 / 2, h * 3 / 2, false)
        };
        let buf = resample(&r.colors(), r.width, r.height, win, iw, ih);
        let png = encode_png(&buf, iw, ih)?;
        svg.image(Rect::new(pl, pt, pr - pl, pb - pt), &png, pixelated);
        Ok(())
    }

    fn draw_obstacles(&self, svg: &mut Svg, map: &PixelMap) {
        let r = map.rect();
        let rect = (r.x, r.y, r.right(), r.bottom());
        let paint =
            Paint::fill(obstacle_fill(self.obstacle_color)).with_edge(self.obstacle_color, 2.0);
        for o in &self.obstacles {
            let px: Vec<(f64, f64)> = o.polygon().into_iter().map(|(x, y)| map.map(x, y)).collect();
            if px.iter().any(|p| !(p.0.is_finite() && p.1.is_finite())) {
                continue;
            }
            svg.polygon(&clip_polygon(&px, rect), paint);
        }
    }

    /// The colour bar right of the map: the colour map as a one-pixel-wide image, ticks at the
    /// ends and quarters, and the field's label.
    fn draw_colorbar(&self, svg: &mut Svg, map: &PixelMap) -> Result<()> {
        let Some(s) = &self.raster.scalar else { return Ok(()) };
        let (lo, hi) = s.value_range();
        let plot = map.rect();
        let x = plot.right() + 20.0;
        let bar_h = plot.h.clamp(40.0, 420.0).round();
        let top = (plot.y + (plot.h - bar_h) / 2.0).round();
        let rows = bar_h as u32;
        let mut ramp = Vec::with_capacity(3 * rows as usize);
        for k in 0..rows {
            let v = 1.0 - (f64::from(k) + 0.5) / f64::from(rows);
            let c = palette::WHITE.mix(colormap_rgb(s.colormap, v), s.alpha);
            ramp.extend([c.0, c.1, c.2]);
        }
        svg.image(Rect::new(x, top, 16.0, bar_h), &encode_png(&ramp, 1, rows)?, false);
        svg.rect(Rect::new(x + 0.5, top + 0.5, 15.0, bar_h - 1.0), Paint::edge(AXIS_COLOR, 1.0));
        let label = TextStyle::new(TICK_PX, HAlign::Left, VAlign::Center);
        let mut tw: f64 = 0.0;
        for (k, v) in colorbar_ticks(lo, hi).into_iter().enumerate() {
            let y = top + bar_h - 0.5 - (k as f64 / 4.0 * (bar_h - 1.0)).round();
            svg.line((x + 16.0, y), (x + 20.0, y), Stroke::new(AXIS_COLOR, 1.0));
            let text = fmt_tick(v, hi - lo);
            tw = tw.max(text_size(&text, TICK_PX));
            svg.text((x + 23.0, y), &text, label);
        }
        let axis = TextStyle::new(AXIS_PX, HAlign::Center, VAlign::Top).vertical();
        svg.text((x + 23.0 + tw.ceil() + 8.0, top + bar_h / 2.0), &s.label, axis);
        Ok(())
    }
}

impl Render for MapPlot {
    fn fig_size(&self) -> Size {
        if let Some(s) = self.size {
            return s;
        }
        let width = 1000u32;
        let ((x0, x1), (y0, y1)) = self.view_ranges();
        let spec = self.spec();
        let title_h = if self.title.is_empty() { 8 } else { TITLE_H };
        let (pw, _) = plot_area_px(width, 1000, &spec);
        let ph = f64::from(pw) * (y1 - y0) / (x1 - x0);
        let height = (ph.round() as u32 + title_h + spec.x_area + 6).clamp(360, 1200);
        Size::new(width, height)
    }

    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()> {
        self.raster.validate()?;
        let area = draw_title(svg, area, &self.title);
        let mut spec = self.spec();
        let (pw, ph) = plot_area_px(area.w as u32, area.h as u32, &spec);
        let (x, y) = self.view_ranges();
        (spec.x, spec.y) = equal_aspect(x, y, pw, ph);
        let map = build_axes(svg, area, &spec);
        self.draw_raster(svg, &map)?;
        self.draw_obstacles(svg, &map);
        for p in &self.paths {
            let xs: Vec<f64> = p.points.iter().map(|q| q[0]).collect();
            let ys: Vec<f64> = p.points.iter().map(|q| q[1]).collect();
            svg.lines(&pixel_runs(&xs, &ys, &map, TOL), &p.style);
        }
        for p in &self.points {
            let inside = p.pos[0] >= spec.x.0
                && p.pos[0] <= spec.x.1
                && p.pos[1] >= spec.y.0
                && p.pos[1] <= spec.y.1;
            if inside {
                draw_marker(svg, map.map(p.pos[0], p.pos[1]), &p.marker);
            }
        }
        draw_frame(svg, &map);
        self.draw_colorbar(svg, &map)?;
        let entries = self.entries();
        match self.legend {
            LegendPos::Hidden => {}
            LegendPos::Right => {
                let r = map.rect();
                let cb = f64::from(self.colorbar_w());
                legend::draw(svg, &entries, (r.right() + 12.0 + cb, r.y), false);
            }
            pos => {
                let at = legend::inside_corner(pos, &map, legend::box_size(&entries), &[]);
                legend::draw(svg, &entries, at, true);
            }
        }
        Ok(())
    }
}

impl_figure!(MapPlot);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raster_validation_names_the_problem() {
        let e = MapRaster::new(3, 2, 0.1, [0.0, 0.0], vec![CellShade::Free; 5]).unwrap_err();
        assert!(e.to_string().contains("has 5 cells"), "{e}");
        assert!(MapRaster::new(0, 2, 0.1, [0.0, 0.0], vec![]).is_err());
        assert!(MapRaster::new(1, 1, 0.0, [0.0, 0.0], vec![CellShade::Free]).is_err());
        assert!(MapRaster::new(1, 1, 0.1, [f64::NAN, 0.0], vec![CellShade::Free]).is_err());
        let r = MapRaster::new(1, 1, 0.1, [0.0, 0.0], vec![CellShade::Free])
            .unwrap()
            .with_scalar(ScalarField::new("c", vec![1.0, 2.0]));
        assert!(r.validate().is_err());
    }

    #[test]
    fn extent_uses_the_lower_left_origin() {
        let r = MapRaster::new(4, 2, 0.5, [-1.0, 3.0], vec![CellShade::Free; 8]).unwrap();
        assert_eq!(r.extent(), ([-1.0, 3.0], [1.0, 4.0]));
    }

    #[test]
    fn polygon_clipping_to_the_rectangle() {
        let sq = [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)];
        let c = clip_polygon(&sq, (0.0, 0.0, 10.0, 10.0));
        let area: f64 = (0..c.len())
            .map(|i| {
                let (a, b) = (c[i], c[(i + 1) % c.len()]);
                a.0 * b.1 - b.0 * a.1
            })
            .sum::<f64>()
            .abs()
            / 2.0;
        assert!((area - 25.0).abs() < 1e-9, "{c:?}");
        assert!(clip_polygon(&sq, (20.0, 20.0, 30.0, 30.0)).is_empty());
    }

    #[test]
    fn view_around_paths_stays_inside_the_map() {
        let r = MapRaster::new(100, 100, 0.1, [0.0, 0.0], vec![CellShade::Free; 10_000]).unwrap();
        let p = MapPlot::new("", r)
            .with_path(MapPath::new("a", vec![[2.0, 3.0], [4.0, 5.0]], LineStyle::default()))
            .with_view_around_paths(1.0);
        assert_eq!(p.view, Some(([1.0, 2.0], [5.0, 6.0])));
        let p = p
            .with_path(MapPath::new("b", vec![[9.9, 9.9]], LineStyle::default()))
            .with_view_around_paths(1.0);
        assert_eq!(p.view, Some(([1.0, 2.0], [10.0, 10.0])));
    }
}
