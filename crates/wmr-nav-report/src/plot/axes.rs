//! Axes shared by all plots: ranges, ticks, grid, the data-to-pixel map, clipping and line
//! simplification.

use super::font::text_width;
use super::svg::{HAlign, Paint, Rect, Stroke, Svg, TextStyle, VAlign};
use crate::style::{palette, Rgb};

/// Font sizes (the em), px.
pub(crate) const TITLE_PX: f64 = 20.16;
pub(crate) const AXIS_PX: f64 = 16.13;
pub(crate) const TICK_PX: f64 = 14.52;
pub(crate) const LEGEND_PX: f64 = 14.52;

/// Room a rotated axis label takes across its line, px.
pub(crate) const AXIS_LINE_H: f64 = 20.0;

/// Line simplification tolerance, px: far below what the eye (or anti-aliasing) resolves.
pub(crate) const TOL: f64 = 0.1;

/// Height reserved above the axes for a figure title, px.
pub(crate) const TITLE_H: u32 = 38;

/// Colour of the frame, ticks and colour-bar edge.
pub(crate) const AXIS_COLOR: Rgb = Rgb(90, 90, 90);

/// Length of a tick mark, px; tick labels keep twice that from the axis.
const TICK_LEN: f64 = 4.0;

/// Width of `text` at `size` px in the regular font, px.
pub(crate) fn text_size(text: &str, size: f64) -> f64 {
    text_width(text, size, false)
}

/// Width of `text` in the bold title font at `size`, px (with a little slack).
pub(crate) fn title_width(text: &str, size: f64) -> f64 {
    text_width(text, size, true) * 1.06
}

/// Draws a centred figure title at the top of `area` and returns the rest of the area.
pub(crate) fn draw_title(svg: &mut Svg, area: Rect, title: &str) -> Rect {
    if title.is_empty() {
        return area.split_top(8.0).1;
    }
    // Shrink a title that would not fit, down to the tick size.
    let mut size = TITLE_PX;
    while size > TICK_PX && title_width(title, size) + 24.0 > area.w {
        size -= 0.5;
    }
    let st = TextStyle::new(size, HAlign::Center, VAlign::Center).bold();
    svg.text((area.x + area.w / 2.0, area.y + f64::from(TITLE_H) / 2.0 + 2.0), title, st);
    area.split_top(f64::from(TITLE_H)).1
}

/// A data range `lo..hi` covering `values` (finite ones only) with `pad` of the span added on
/// each side; a constant or empty set gets a small symmetric span.
pub(crate) fn auto_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= f64::EPSILON * lo.abs().max(hi.abs()).max(1e-300) {
        let d = (lo.abs() * 0.1).max(1e-9);
        return (lo - d, hi + d);
    }
    (lo - pad * span, hi + pad * span)
}

/// Checks a user range and returns it, or `None` if it is unusable (then auto ranging applies).
pub(crate) fn usable(r: Option<(f64, f64)>) -> Option<(f64, f64)> {
    r.filter(|(a, b)| a.is_finite() && b.is_finite() && b > a)
}

/// Widens the smaller of two ranges so that one data unit has the same length in pixels on both
/// axes of a `px_w x px_h` plot area.
pub(crate) fn equal_aspect(
    x: (f64, f64),
    y: (f64, f64),
    px_w: u32,
    px_h: u32,
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (f64::from(px_w.max(1)), f64::from(px_h.max(1)));
    let upp = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let grow = |r: (f64, f64), px: f64| {
        let c = 0.5 * (r.0 + r.1);
        let half = 0.5 * upp * px;
        (c - half, c + half)
    };
    (grow(x, w), grow(y, h))
}

/// Tick values for `range`: the finest step of 1, 2 or 5 times a power of ten that gives at most
/// `max_n` ticks inside the range.
pub(crate) fn ticks(range: (f64, f64), max_n: usize) -> Vec<f64> {
    let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
    let span = hi - lo;
    if max_n == 0 || !(span.is_finite() && span > 0.0) {
        return Vec::new();
    }
    // Indices of the first and last multiple of `step` in the range (a hair of slack keeps the
    // range's own ends, which float noise may put just outside).
    let bounds = |step: f64| ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor());
    let count = |step: f64| {
        let (a, b) = bounds(step);
        b - a + 1.0
    };
    let mut step = 10f64.powf(span.log10().floor() + 1.0);
    'refine: for _ in 0..40 {
        let decade = step;
        for finer in [decade / 2.0, decade / 5.0, decade / 10.0] {
            if count(finer) > max_n as f64 {
                break 'refine;
            }
            step = finer;
        }
    }
    let (a, b) = bounds(step);
    (0..=((b - a).max(-1.0) as i64)).map(|k| (a + k as f64) * step).collect()
}

/// Formats a tick value: rounds away float noise at a millionth of the axis span, then prints
/// the shortest decimal (`0.3`, not `0.30000000000000004`; never `-0`).
pub(crate) fn fmt_tick(v: f64, span: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    let k = 6 - span.abs().max(1e-300).log10().floor() as i32;
    let r = if k >= 0 {
        let s = 10f64.powi(k.min(300));
        (v * s).round() / s
    } else {
        let s = 10f64.powi((-k).min(300));
        (v / s).round() * s
    };
    let r = if r == 0.0 { 0.0 } else { r };
    let a = r.abs();
    if a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{r:e}")
    } else {
        format!("{r}")
    }
}

/// Pixels needed left of the axes for the y tick labels of range `y` (at most `n` ticks) and the
/// rotated y label; `extra` widens it (for ranges that may still grow).
pub(crate) fn y_area_for(y: (f64, f64), n: usize, extra: u32) -> u32 {
    let span = y.1 - y.0;
    let w = ticks(y, n).iter().map(|v| text_size(&fmt_tick(*v, span), TICK_PX)).fold(0.0, f64::max);
    ((w.ceil() + f64::from(extra) + 18.0 + AXIS_LINE_H) as u32).max(48)
}

/// Options for [`build_axes`].
pub(crate) struct AxesSpec<'a> {
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// Draw the x tick labels and the x label (false for upper panels of a stack).
    pub x_ticks: bool,
    /// Pixels reserved left of the axes for y ticks and label.
    pub y_area: u32,
    /// Pixels reserved below the axes for x ticks and label (when `x_ticks`).
    pub x_area: u32,
    /// Pixels of free margin right of the axes.
    pub right: u32,
    /// Most ticks per axis.
    pub x_ticks_n: usize,
    pub y_ticks_n: usize,
}

impl Default for AxesSpec<'_> {
    fn default() -> Self {
        Self {
            x_label: "",
            y_label: "",
            x: (0.0, 1.0),
            y: (0.0, 1.0),
            x_ticks: true,
            y_area: 92,
            x_area: 58,
            right: 24,
            x_ticks_n: 10,
            y_ticks_n: 7,
        }
    }
}

/// A linear map from data to absolute pixel coordinates, matching the drawn axes.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PixelMap {
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// Pixel x of `x.0` and `x.1`.
    pub px: (f64, f64),
    /// Pixel y of `y.0` and `y.1` (the first is the larger: y grows down on screen).
    pub py: (f64, f64),
}

impl PixelMap {
    pub fn map(&self, x: f64, y: f64) -> (f64, f64) {
        (
            self.px.0 + (x - self.x.0) / (self.x.1 - self.x.0) * (self.px.1 - self.px.0),
            self.py.0 + (y - self.y.0) / (self.y.1 - self.y.0) * (self.py.1 - self.py.0),
        )
    }

    /// The plot rectangle in pixels.
    pub fn rect(&self) -> Rect {
        let (l, r) = (self.px.0.min(self.px.1), self.px.0.max(self.px.1));
        let (t, b) = (self.py.0.min(self.py.1), self.py.0.max(self.py.1));
        Rect::new(l, t, r - l, b - t)
    }
}

/// Free margin above the axes, left of the y label and below the x label, px (keeps glyphs off
/// the edge).
const TOP: u32 = 6;
const LEFT: u32 = 8;
const BOTTOM: u32 = 6;

/// Pixel width and height of the plot rectangle the axes will get inside an area.
pub(crate) fn plot_area_px(area_w: u32, area_h: u32, spec: &AxesSpec<'_>) -> (u32, u32) {
    let x_area = if spec.x_ticks { spec.x_area + BOTTOM } else { 6 };
    (
        area_w.saturating_sub(LEFT + spec.y_area + spec.right).max(1),
        area_h.saturating_sub(x_area + TOP).max(1),
    )
}

/// The middle of the pixel row or column at `v`: 1 px lines drawn there are crisp.
fn crisp(v: f64) -> f64 {
    v.floor() + 0.5
}

/// Draws the grid, tick marks, tick labels and axis labels in `area` and returns the pixel map
/// of the plot rectangle (whole pixels; the frame comes later, above the data: [`draw_frame`]).
pub(crate) fn build_axes(svg: &mut Svg, area: Rect, spec: &AxesSpec<'_>) -> PixelMap {
    let (pw, ph) = plot_area_px(area.w as u32, area.h as u32, spec);
    let l = (area.x + f64::from(LEFT + spec.y_area)).round();
    let t = (area.y + f64::from(TOP)).round();
    let (r, b) = (l + f64::from(pw), t + f64::from(ph));
    let map = PixelMap { x: spec.x, y: spec.y, px: (l, r), py: (b, t) };
    let grid = Stroke::new(palette::GRID, 1.0);
    let tick = Stroke::new(AXIS_COLOR, 1.0);
    let xt = ticks(spec.x, spec.x_ticks_n);
    let yt = ticks(spec.y, spec.y_ticks_n);
    for &v in &xt {
        let x = crisp(map.map(v, spec.y.0).0.min(r - 1.0));
        svg.line((x, t), (x, b), grid);
        svg.line((x, b), (x, b + TICK_LEN), tick);
    }
    for &v in &yt {
        let y = crisp(map.map(spec.x.0, v).1.min(b - 1.0));
        svg.line((l, y), (r, y), grid);
        svg.line((l - TICK_LEN, y), (l, y), tick);
    }
    let label = TextStyle::new(TICK_PX, HAlign::Right, VAlign::Center);
    let span = spec.y.1 - spec.y.0;
    for &v in &yt {
        svg.text((l - 2.0 * TICK_LEN, map.map(spec.x.0, v).1), &fmt_tick(v, span), label);
    }
    let axis = TextStyle::new(AXIS_PX, HAlign::Center, VAlign::Top).vertical();
    svg.text((area.x + f64::from(LEFT), (t + b) / 2.0), spec.y_label, axis);
    if spec.x_ticks {
        let label = TextStyle::new(TICK_PX, HAlign::Center, VAlign::Top);
        let span = spec.x.1 - spec.x.0;
        for &v in &xt {
            svg.text((map.map(v, spec.y.0).0, b + 2.0 * TICK_LEN), &fmt_tick(v, span), label);
        }
        let axis = TextStyle::new(AXIS_PX, HAlign::Center, VAlign::Bottom);
        svg.text(((l + r) / 2.0, b + f64::from(spec.x_area)), spec.x_label, axis);
    }
    map
}

/// Draws the thin frame around the plot rectangle (after the data, so lines do not cover it).
pub(crate) fn draw_frame(svg: &mut Svg, map: &PixelMap) {
    let r = map.rect();
    svg.rect(Rect::new(r.x + 0.5, r.y + 0.5, r.w - 1.0, r.h - 1.0), Paint::edge(AXIS_COLOR, 1.0));
}

/// Liang-Barsky: the part of segment `a -> b` inside the rectangle, if any.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - x.0), (dx, x.1 - a.0), (-dy, a.1 - y.0), (dy, y.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}
/// Splits a polyline at non-finite samples and clips it to the map's ranges; returns runs in
/// pixel coordinates, each simplified to `tol` px.
pub(crate) fn pixel_runs(xs: &[f64], ys: &[f64], map: &PixelMap, tol: f64) -> Vec<Vec<(f64, f64)>> {
    let (xr, yr) = ordered(map.x, map.y);
    let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    let flush = |cur: &mut Vec<(f64, f64)>, runs: &mut Vec<Vec<(f64, f64)>>| {
        if !cur.is_empty() {
            runs.push(std::mem::take(cur));
        }
    };
    for (&x, &y) in xs.iter().zip(ys) {
        if !(x.is_finite() && y.is_finite()) {
            flush(&mut cur, &mut runs);
            prev = None;
            continue;
        }
        let p = (x, y);
        match prev {
            None => {
                if inside(p, xr, yr) {
                    cur.push(p);
                }
            }
            Some(a) => match clip_segment(a, p, xr, yr) {
                Some((c0, c1)) => {
                    if cur.is_empty() || cur.last() != Some(&c0) {
                        flush(&mut cur, &mut runs);
                        cur.push(c0);
                    }
                    cur.push(c1);
                    if c1 != p {
                        flush(&mut cur, &mut runs);
                    }
                }
                None => flush(&mut cur, &mut runs),
            },
        }
        prev = Some(p);
    }
    flush(&mut cur, &mut runs);
    runs.into_iter()
        .map(|r| {
            let px: Vec<(f64, f64)> = r.into_iter().map(|(x, y)| map.map(x, y)).collect();
            simplify(&px, tol)
        })
        .collect()
}

fn ordered(x: (f64, f64), y: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    ((x.0.min(x.1), x.0.max(x.1)), (y.0.min(y.1), y.0.max(y.1)))
}

fn inside(p: (f64, f64), x: (f64, f64), y: (f64, f64)) -> bool {
    p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1
}

/// Ramer-Douglas-Peucker simplification of a pixel polyline (iterative, tolerance in px).
pub(crate) fn simplify(pts: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    if pts.len() < 3 {
        return pts.to_vec();
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    let mut stack = vec![(0usize, pts.len() - 1)];
    while let Some((s, e)) = stack.pop() {
        if e <= s + 1 {
            continue;
        }
        let (a, b) = (pts[s], pts[e]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        let (mut best, mut best_d) = (s, -1.0);
        for (i, p) in pts.iter().enumerate().take(e).skip(s + 1) {
            let d = if len > 1e-12 {
                ((p.0 - a.0) * dy - (p.1 - a.1) * dx).abs() / len
            } else {
                (p.0 - a.0).hypot(p.1 - a.1)
            };
            if d > best_d {
                best_d = d;
                best = i;
            }
        }
        if best_d > tol {
            keep[best] = true;
            stack.push((s, best));
            stack.push((best, e));
        }
    }
    pts.iter().zip(keep).filter(|(_, k)| *k).map(|(p, _)| *p).collect()
}

/// Integer pixel points of all runs (for choosing a free legend corner).
pub(crate) fn run_points(runs: &[Vec<(f64, f64)>]) -> impl Iterator<Item = (f64, f64)> + '_ {
    runs.iter().flat_map(|r| {
        // Include midpoints so long straight segments also count as occupying space.
        r.windows(2)
            .flat_map(|w| {
                let n = (((w[1].0 - w[0].0).hypot(w[1].1 - w[0].1)) / 8.0).ceil().max(1.0) as usize;
                (0..n).map(move |k| {
                    let t = k as f64 / n as f64;
                    (w[0].0 + t * (w[1].0 - w[0].0), w[0].1 + t * (w[1].1 - w[0].1))
                })
            })
            .chain(r.last().copied())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_clean() {
        assert_eq!(fmt_tick(0.300_000_000_000_000_04, 1.0), "0.3");
        assert_eq!(fmt_tick(-1e-17, 1.0), "0");
        assert_eq!(fmt_tick(240.0, 240.0), "240");
        assert_eq!(fmt_tick(0.0005, 0.002), "0.0005");
        assert_eq!(fmt_tick(2e-5, 1e-4), "2e-5");
        assert_eq!(fmt_tick(1.5e7, 1e8), "1.5e7");
    }

    #[test]
    fn ticks_use_steps_of_one_two_five() {
        assert_eq!(ticks((0.0, 240.0), 10), vec![0.0, 50.0, 100.0, 150.0, 200.0]);
        assert_eq!(ticks((0.0, 1.0), 7), vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]);
        assert_eq!(ticks((-0.03, 0.045), 7).len(), 4);
        assert_eq!(ticks((3.0, 3.0), 7), Vec::<f64>::new());
        for (lo, hi, n) in
            [(0.0, 81.0, 10), (-1.2e-4, 3.3e-4, 7), (1e6, 1e6 + 3.0, 8), (-5.0, 5.0, 2)]
        {
            let t = ticks((lo, hi), n);
            assert!(!t.is_empty() && t.len() <= n, "{lo}..{hi}: {t:?}");
            assert!(t.iter().all(|v| *v >= lo - 1e-9 * (hi - lo) && *v <= hi + 1e-9 * (hi - lo)));
        }
    }

    #[test]
    fn auto_range_pads_and_handles_degenerate_input() {
        let (a, b) = auto_range([0.0, 10.0].into_iter(), 0.1);
        assert!((a + 1.0).abs() < 1e-12 && (b - 11.0).abs() < 1e-12);
        let (a, b) = auto_range([5.0, 5.0, f64::NAN].into_iter(), 0.1);
        assert!(a < 5.0 && b > 5.0);
        assert_eq!(auto_range(std::iter::empty(), 0.1), (0.0, 1.0));
        let (a, b) = auto_range([0.0].into_iter(), 0.1);
        assert!(a < 0.0 && b > 0.0);
    }

    #[test]
    fn equal_aspect_gives_same_units_per_pixel() {
        let (x, y) = equal_aspect((0.0, 1.0), (0.0, 3.0), 600, 300);
        let ux = (x.1 - x.0) / 600.0;
        let uy = (y.1 - y.0) / 300.0;
        assert!((ux - uy).abs() < 1e-12);
        assert!((y.1 - y.0 - 3.0).abs() < 1e-12);
        assert!((x.0 + x.1 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn clipping_cuts_at_the_border() {
        let (a, b) = clip_segment((-1.0, 0.5), (2.0, 0.5), (0.0, 1.0), (0.0, 1.0)).unwrap();
        assert_eq!(a, (0.0, 0.5));
        assert_eq!(b, (1.0, 0.5));
        assert!(clip_segment((-1.0, 2.0), (2.0, 2.0), (0.0, 1.0), (0.0, 1.0)).is_none());
    }

    #[test]
    fn runs_split_at_nan_and_outside() {
        let map = PixelMap { x: (0.0, 10.0), y: (0.0, 10.0), px: (0.0, 100.0), py: (100.0, 0.0) };
        let xs = [1.0, 2.0, f64::NAN, 4.0, 5.0, 20.0, 6.0, 7.0];
        let ys = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
        let runs = pixel_runs(&xs, &ys, &map, 0.0);
        assert_eq!(runs.len(), 3, "{runs:?}");
        assert_eq!(runs[0], vec![(10.0, 90.0), (20.0, 90.0)]);
        assert_eq!(runs[1].last(), Some(&(100.0, 90.0)));
        assert_eq!(runs[2][0], (100.0, 90.0));
    }

    #[test]
    fn simplify_keeps_corners_and_drops_collinear_points() {
        let pts: Vec<(f64, f64)> =
            (0..=10).map(|i| (f64::from(i), 0.0)).chain([(10.0, 5.0)]).collect();
        let s = simplify(&pts, 0.25);
        assert_eq!(s, vec![(0.0, 0.0), (10.0, 0.0), (10.0, 5.0)]);
    }
}
