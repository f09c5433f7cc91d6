//! Legends and point markers, drawn in pixel coordinates.

use super::axes::{text_size, PixelMap, LEGEND_PX};
use super::svg::{HAlign, Paint, Rect, Stroke, Svg, TextStyle, VAlign};
use crate::style::{palette, LegendPos, LineStyle, Marker, MarkerShape, Rgb};

/// What the key of a legend entry shows.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Key {
    /// A short line in the series' stroke.
    Line(LineStyle),
    /// A point marker.
    Marker(Marker),
    /// A filled swatch with an edge (obstacles, areas).
    Patch { fill: Rgb, edge: Rgb },
}

/// One legend row.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    pub label: String,
    pub key: Key,
}

const PAD: f64 = 8.0;
const KEY_W: f64 = 30.0;
const GAP: f64 = 8.0;
const ROW_H: f64 = 22.0;
/// Space between the entries of a legend row, px.
const ROW_GAP: f64 = 28.0;

/// Size of the legend box, px.
pub(crate) fn box_size(entries: &[Entry]) -> (f64, f64) {
    let text_w = entries.iter().map(|e| text_size(&e.label, LEGEND_PX)).fold(0.0, f64::max);
    let w = 2.0 * PAD + KEY_W + GAP + text_w.ceil();
    let h = 2.0 * PAD - 4.0 + ROW_H * entries.len() as f64;
    (w, h)
}

/// The fewest of `points` that any inside corner's legend box would cover.
pub(crate) fn fewest_covered(map: &PixelMap, size: (f64, f64), points: &[(f64, f64)]) -> usize {
    let at = inside_corner(LegendPos::Auto, map, size, points);
    covered(at, size, points)
}

fn covered(c: (f64, f64), size: (f64, f64), points: &[(f64, f64)]) -> usize {
    let (x0, y0) = (c.0 - 6.0, c.1 - 6.0);
    let (x1, y1) = (c.0 + size.0 + 6.0, c.1 + size.1 + 6.0);
    points.iter().filter(|p| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1).count()
}

/// Top-left corner for an inside legend: the requested corner, or for `Auto` the corner whose
/// box covers the fewest of `points` (pixel coordinates).
pub(crate) fn inside_corner(
    pos: LegendPos,
    map: &PixelMap,
    size: (f64, f64),
    points: &[(f64, f64)],
) -> (f64, f64) {
    let r = map.rect();
    let (w, h) = size;
    let m = 10.0;
    let ul = (r.x + m, r.y + m);
    let ur = (r.right() - m - w, r.y + m);
    let ll = (r.x + m, r.bottom() - m - h);
    let lr = (r.right() - m - w, r.bottom() - m - h);
    match pos {
        LegendPos::UpperLeft => ul,
        LegendPos::LowerLeft => ll,
        LegendPos::LowerRight => lr,
        LegendPos::UpperRight | LegendPos::Right | LegendPos::Hidden => ur,
        LegendPos::Auto => {
            let count = |c: (f64, f64)| covered(c, size, points);
            // Ties go to the first candidate: upper right, upper left, lower right, lower left.
            let mut best = ur;
            let mut best_n = count(ur);
            for c in [ul, lr, ll] {
                let n = count(c);
                if n < best_n {
                    best = c;
                    best_n = n;
                }
            }
            best
        }
    }
}

/// Draws a legend box with its top-left corner at `at` (absolute pixels).
pub(crate) fn draw(svg: &mut Svg, entries: &[Entry], at: (f64, f64), framed: bool) {
    if entries.is_empty() {
        return;
    }
    let (w, h) = box_size(entries);
    let (x, y) = (at.0.round(), at.1.round());
    if framed {
        let paint =
            Paint::fill(palette::WHITE).with_opacity(0.88).with_edge(Rgb(190, 190, 190), 1.0);
        svg.rect(Rect::new(x + 0.5, y + 0.5, w, h), paint);
    }
    for (i, e) in entries.iter().enumerate() {
        let cy = y + PAD - 2.0 + ROW_H * i as f64 + ROW_H / 2.0;
        draw_entry(svg, e, x + PAD, cy);
    }
}

/// The height a legend row takes, px.
pub(crate) const ROW_BAND_H: u32 = ROW_H as u32 + 6;

/// Draws a legend as one unframed row of entries centred on `top_center` (absolute pixels); it
/// takes [`ROW_BAND_H`].
pub(crate) fn draw_row(svg: &mut Svg, entries: &[Entry], top_center: (f64, f64)) {
    let widths: Vec<f64> =
        entries.iter().map(|e| KEY_W + GAP + text_size(&e.label, LEGEND_PX)).collect();
    let total = widths.iter().sum::<f64>() + ROW_GAP * entries.len().saturating_sub(1) as f64;
    let mut x = (top_center.0 - total / 2.0).round();
    let cy = top_center.1 + ROW_H / 2.0;
    for (e, w) in entries.iter().zip(&widths) {
        draw_entry(svg, e, x, cy);
        x += w + ROW_GAP;
    }
}

fn draw_entry(svg: &mut Svg, e: &Entry, kx: f64, cy: f64) {
    match &e.key {
        Key::Line(style) => svg.lines(&[vec![(kx, cy), (kx + KEY_W, cy)]], style),
        Key::Marker(m) => draw_marker(svg, (kx + KEY_W / 2.0, cy), m),
        Key::Patch { fill, edge } => {
            let r = Rect::new(kx + 4.5, cy - 6.5, KEY_W - 8.0, 14.0);
            svg.rect(r, Paint::fill(*fill).with_edge(*edge, 1.0));
        }
    }
    let st = TextStyle::new(LEGEND_PX, HAlign::Left, VAlign::Center);
    svg.text((kx + KEY_W + GAP, cy), &e.label, st);
}

/// Draws a point marker centred at `c` (absolute pixels); filled shapes get a white edge.
pub(crate) fn draw_marker(svg: &mut Svg, c: (f64, f64), m: &Marker) {
    let s = f64::from(m.size);
    let fill = Paint::fill(m.color).with_edge(palette::WHITE, 1.0);
    let (x, y) = c;
    match m.shape {
        MarkerShape::Circle => {
            svg.circle(c, s + 1.0, Paint::fill(palette::WHITE));
            svg.circle(c, s, Paint::fill(m.color));
        }
        MarkerShape::Square => svg.rect(Rect::new(x - s, y - s, 2.0 * s, 2.0 * s), fill),
        MarkerShape::Triangle => {
            svg.polygon(&[(x, y - s - 2.0), (x + s + 1.0, y + s), (x - s - 1.0, y + s)], fill);
        }
        MarkerShape::Diamond => {
            let d = s + 2.0;
            svg.polygon(&[(x, y - d), (x + d, y), (x, y + d), (x - d, y)], fill);
        }
        MarkerShape::Cross => {
            for st in [Stroke::new(palette::WHITE, 5.0), Stroke::new(m.color, 3.0)] {
                svg.line((x - s, y - s), (x + s, y + s), st);
                svg.line((x - s, y + s), (x + s, y - s), st);
            }
        }
    }
}
