//! Legends and point markers, drawn in pixel coordinates.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{font, svg_lines, text_size, PixelMap, LEGEND_PX};
use super::render::Injector;
use crate::error::{draw_err, Result};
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

const PAD: i32 = 8;
const KEY_W: i32 = 30;
const GAP: i32 = 8;
const ROW_H: i32 = 22;
/// Space between the entries of a legend row, px.
const ROW_GAP: i32 = 28;

/// Size of the legend box, px.
pub(crate) fn box_size(entries: &[Entry]) -> (u32, u32) {
    let text_w = entries.iter().map(|e| text_size(&e.label, LEGEND_PX).0).max().unwrap_or(0);
    let w = 2 * PAD + KEY_W + GAP + text_w as i32;
    let h = 2 * PAD - 4 + ROW_H * entries.len() as i32;
    (w.max(0) as u32, h.max(0) as u32)
}

/// The fewest of `points` that any inside corner's legend box would cover.
pub(crate) fn fewest_covered(map: &PixelMap, size: (u32, u32), points: &[(f64, f64)]) -> usize {
    let at = inside_corner(LegendPos::Auto, map, size, points);
    covered(at, size, points)
}

fn covered(c: (i32, i32), size: (u32, u32), points: &[(f64, f64)]) -> usize {
    let (w, h) = (size.0 as i32, size.1 as i32);
    let (x0, y0) = (f64::from(c.0 - 6), f64::from(c.1 - 6));
    let (x1, y1) = (f64::from(c.0 + w + 6), f64::from(c.1 + h + 6));
    points.iter().filter(|p| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1).count()
}

/// Top-left corner for an inside legend: the requested corner, or for `Auto` the corner whose
/// box covers the fewest of `points` (pixel coordinates).
pub(crate) fn inside_corner(
    pos: LegendPos,
    map: &PixelMap,
    size: (u32, u32),
    points: &[(f64, f64)],
) -> (i32, i32) {
    let (l, t, r, b) = map.rect();
    let (w, h) = (size.0 as i32, size.1 as i32);
    let m = 10;
    let ul = (l + m, t + m);
    let ur = (r - m - w, t + m);
    let ll = (l + m, b - m - h);
    let lr = (r - m - w, b - m - h);
    match pos {
        LegendPos::UpperLeft => ul,
        LegendPos::LowerLeft => ll,
        LegendPos::LowerRight => lr,
        LegendPos::UpperRight | LegendPos::Right | LegendPos::Hidden => ur,
        LegendPos::Auto => {
            let count = |c: (i32, i32)| covered(c, size, points);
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
pub(crate) fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    inj: &mut Injector,
    entries: &[Entry],
    at: (i32, i32),
    framed: bool,
) -> Result<()> {
    if entries.is_empty() {
        return Ok(());
    }
    let (w, h) = box_size(entries);
    let (x, y) = at;
    if framed {
        root.draw(&Rectangle::new(
            [(x, y), (x + w as i32, y + h as i32)],
            palette::WHITE.to_plotters().mix(0.88).filled(),
        ))
        .map_err(draw_err)?;
        root.draw(&Rectangle::new(
            [(x, y), (x + w as i32, y + h as i32)],
            Rgb(190, 190, 190).to_plotters().stroke_width(1),
        ))
        .map_err(draw_err)?;
    }
    for (i, e) in entries.iter().enumerate() {
        let cy = y + PAD - 2 + ROW_H * i as i32 + ROW_H / 2;
        draw_entry(root, inj, e, x + PAD, cy)?;
    }
    Ok(())
}

/// The height a legend row takes, px.
pub(crate) const ROW_BAND_H: u32 = ROW_H as u32 + 6;

/// Draws a legend as one unframed row of entries centred on `top_center` (absolute pixels); it
/// takes [`ROW_BAND_H`].
pub(crate) fn draw_row<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    inj: &mut Injector,
    entries: &[Entry],
    top_center: (i32, i32),
) -> Result<()> {
    let widths: Vec<i32> =
        entries.iter().map(|e| KEY_W + GAP + text_size(&e.label, LEGEND_PX).0 as i32).collect();
    let total = widths.iter().sum::<i32>() + ROW_GAP * (entries.len() as i32 - 1).max(0);
    let mut x = top_center.0 - total / 2;
    let cy = top_center.1 + ROW_H / 2;
    for (e, w) in entries.iter().zip(&widths) {
        draw_entry(root, inj, e, x, cy)?;
        x += w + ROW_GAP;
    }
    Ok(())
}

fn draw_entry<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    inj: &mut Injector,
    e: &Entry,
    kx: i32,
    cy: i32,
) -> Result<()> {
    let text_style = font(LEGEND_PX).pos(plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Left,
        plotters::style::text_anchor::VPos::Center,
    ));
    match &e.key {
        Key::Line(style) => {
            let run = vec![(f64::from(kx), f64::from(cy)), (f64::from(kx + KEY_W), f64::from(cy))];
            inj.place(root, svg_lines(&[run], style))?;
        }
        Key::Marker(m) => draw_marker(root, (kx + KEY_W / 2, cy), m)?,
        Key::Patch { fill, edge } => {
            let r = [(kx + 4, cy - 7), (kx + KEY_W - 4, cy + 7)];
            root.draw(&Rectangle::new(r, fill.to_plotters().filled())).map_err(draw_err)?;
            root.draw(&Rectangle::new(r, edge.to_plotters().stroke_width(1))).map_err(draw_err)?;
        }
    }
    root.draw_text(&e.label, &text_style, (kx + KEY_W + GAP, cy)).map_err(draw_err)?;
    Ok(())
}

/// Draws a point marker centred at `c` (absolute pixels); filled shapes get a white edge.
pub(crate) fn draw_marker<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: (i32, i32),
    m: &Marker,
) -> Result<()> {
    let s = m.size as i32;
    let fill = m.color.to_plotters().filled();
    let edge = palette::WHITE.to_plotters().stroke_width(2);
    let (x, y) = c;
    match m.shape {
        MarkerShape::Circle => {
            root.draw(&Circle::new(c, s + 1, palette::WHITE.to_plotters().filled()))
                .map_err(draw_err)?;
            root.draw(&Circle::new(c, s, fill)).map_err(draw_err)?;
        }
        MarkerShape::Square => {
            let r = [(x - s, y - s), (x + s, y + s)];
            root.draw(&Rectangle::new(r, fill)).map_err(draw_err)?;
            root.draw(&Rectangle::new(r, edge.stroke_width(1))).map_err(draw_err)?;
        }
        MarkerShape::Triangle => {
            let pts = vec![(x, y - s - 2), (x + s + 1, y + s), (x - s - 1, y + s)];
            root.draw(&Polygon::new(pts.clone(), fill)).map_err(draw_err)?;
            let mut closed = pts;
            closed.push(closed[0]);
            root.draw(&PathElement::new(closed, edge.stroke_width(1))).map_err(draw_err)?;
        }
        MarkerShape::Diamond => {
            let d = s + 2;
            let pts = vec![(x, y - d), (x + d, y), (x, y + d), (x - d, y)];
            root.draw(&Polygon::new(pts.clone(), fill)).map_err(draw_err)?;
            let mut closed = pts;
            closed.push(closed[0]);
            root.draw(&PathElement::new(closed, edge.stroke_width(1))).map_err(draw_err)?;
        }
        MarkerShape::Cross => {
            let halo = palette::WHITE.to_plotters().stroke_width(5);
            let line = m.color.to_plotters().stroke_width(3);
            for st in [halo, line] {
                root.draw(&PathElement::new(vec![(x - s, y - s), (x + s, y + s)], st))
                    .map_err(draw_err)?;
                root.draw(&PathElement::new(vec![(x - s, y + s), (x + s, y - s)], st))
                    .map_err(draw_err)?;
            }
        }
    }
    Ok(())
}
