//! The SVG writer every figure draws with.
//!
//! A figure is a list of a few element kinds in absolute pixel coordinates: lines and paths
//! (sub-pixel coordinates, native dashes), rectangles, polygons, circles, text and embedded PNG
//! images. Text is placed with the metrics of the embedded DejaVu Sans ([`super::font`]), the font
//! the PNG is rasterised with. Nothing is post-processed: the document is written in drawing
//! order, so later elements are on top.

use std::fmt::{self, Display, Write};

use base64::Engine as _;

use super::font;
use crate::html::escape;
use crate::style::{palette, Dash, LineStyle, Rgb};

/// The font family written into the SVG (the PNG renderer maps both names to the embedded font).
const FAMILY: &str = "DejaVu Sans, sans-serif";

/// A number for an SVG attribute: rounded to 1/100 px, shortest form, never `-0`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Num(pub f64);

impl Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let r = (self.0 * 100.0).round() / 100.0;
        if r == 0.0 || !r.is_finite() {
            f.write_str("0")
        } else {
            write!(f, "{r}")
        }
    }
}

/// An axis-aligned rectangle in pixels (y grows down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn new(x: f64, y: f64, w: f64, h: f64) -> Self {
        Self { x, y, w: w.max(0.0), h: h.max(0.0) }
    }

    pub fn right(&self) -> f64 {
        self.x + self.w
    }

    pub fn bottom(&self) -> f64 {
        self.y + self.h
    }

    /// The top `h` pixels and the rest below.
    pub fn split_top(&self, h: f64) -> (Rect, Rect) {
        let h = h.clamp(0.0, self.h);
        (Rect::new(self.x, self.y, self.w, h), Rect::new(self.x, self.y + h, self.w, self.h - h))
    }
}

/// A stroke: colour and width, px.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stroke {
    pub color: Rgb,
    pub width: f64,
}

impl Stroke {
    pub fn new(color: Rgb, width: f64) -> Self {
        Self { color, width }
    }
}

/// How a closed shape is painted: an optional fill (with opacity) and an optional edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Paint {
    pub fill: Option<Rgb>,
    pub opacity: f64,
    pub stroke: Option<Stroke>,
}

impl Paint {
    /// An opaque fill without an edge.
    pub fn fill(c: Rgb) -> Self {
        Self { fill: Some(c), opacity: 1.0, stroke: None }
    }

    /// An edge without a fill.
    pub fn edge(c: Rgb, width: f64) -> Self {
        Self { fill: None, opacity: 1.0, stroke: Some(Stroke::new(c, width)) }
    }

    /// The same paint with an edge.
    pub fn with_edge(mut self, c: Rgb, width: f64) -> Self {
        self.stroke = Some(Stroke::new(c, width));
        self
    }

    /// The same paint with a translucent fill.
    pub fn with_opacity(mut self, opacity: f64) -> Self {
        self.opacity = opacity;
        self
    }
}

impl Display for Paint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.fill {
            Some(c) => write!(f, " fill=\"{}\"", c.hex())?,
            None => f.write_str(" fill=\"none\"")?,
        }
        if self.fill.is_some() && self.opacity < 1.0 {
            write!(f, " fill-opacity=\"{}\"", Num(self.opacity))?;
        }
        if let Some(s) = self.stroke {
            write!(f, " stroke=\"{}\" stroke-width=\"{}\"", s.color.hex(), Num(s.width))?;
        }
        Ok(())
    }
}

/// Horizontal alignment of text on its anchor point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum HAlign {
    Left,
    Center,
    Right,
}

/// Vertical alignment of text on its anchor point (of the glyphs' top, cap centre or bottom).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum VAlign {
    Top,
    Center,
    Bottom,
}

/// Size, weight, alignment and direction of a text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TextStyle {
    /// Font size (the em), px.
    pub size: f64,
    pub bold: bool,
    pub h: HAlign,
    pub v: VAlign,
    /// Rotated a quarter turn counter-clockwise (reads bottom to top), aligned in its own frame.
    pub vertical: bool,
}

impl TextStyle {
    pub fn new(size: f64, h: HAlign, v: VAlign) -> Self {
        Self { size, bold: false, h, v, vertical: false }
    }

    pub fn bold(mut self) -> Self {
        self.bold = true;
        self
    }

    pub fn vertical(mut self) -> Self {
        self.vertical = true;
        self
    }
}

/// An SVG document being written.
#[derive(Debug)]
pub(crate) struct Svg {
    out: String,
}

impl Svg {
    /// A `width x height` px document on a white background.
    pub fn new(width: u32, height: u32) -> Self {
        let mut out = String::with_capacity(64 * 1024);
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
             viewBox=\"0 0 {width} {height}\">"
        );
        let _ = writeln!(
            out,
            "<rect x=\"0\" y=\"0\" width=\"{width}\" height=\"{height}\" fill=\"{}\"/>",
            palette::WHITE.hex()
        );
        Self { out }
    }

    /// Closes the document.
    pub fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }

    /// A straight line.
    pub fn line(&mut self, a: (f64, f64), b: (f64, f64), s: Stroke) {
        let _ = writeln!(
            self.out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
            Num(a.0),
            Num(a.1),
            Num(b.0),
            Num(b.1),
            s.color.hex(),
            Num(s.width)
        );
    }

    /// A rectangle.
    pub fn rect(&mut self, r: Rect, paint: Paint) {
        let _ = writeln!(
            self.out,
            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{paint}/>",
            Num(r.x),
            Num(r.y),
            Num(r.w),
            Num(r.h)
        );
    }

    /// A closed polygon.
    pub fn polygon(&mut self, pts: &[(f64, f64)], paint: Paint) {
        if pts.len() < 3 {
            return;
        }
        let mut p = String::with_capacity(pts.len() * 14);
        for (i, q) in pts.iter().enumerate() {
            let _ = write!(p, "{}{},{}", if i == 0 { "" } else { " " }, Num(q.0), Num(q.1));
        }
        let _ = writeln!(self.out, "<polygon points=\"{p}\"{paint} stroke-linejoin=\"round\"/>");
    }

    /// A circle.
    pub fn circle(&mut self, c: (f64, f64), r: f64, paint: Paint) {
        let _ = writeln!(
            self.out,
            "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"{paint}/>",
            Num(c.0),
            Num(c.1),
            Num(r)
        );
    }

    /// Polylines in a line style (native dashes, round joins); a run of one point is a dot.
    pub fn lines(&mut self, runs: &[Vec<(f64, f64)>], style: &LineStyle) {
        let color = style.color.hex();
        let w = style.width;
        let (cap, dash) = match (style.dash, style.dash_pattern()) {
            (Dash::Dotted, _) => ("round", format!(" stroke-dasharray=\"0.1 {}\"", 2 * w + 2)),
            (_, Some((on, off))) => ("butt", format!(" stroke-dasharray=\"{on} {off}\"")),
            _ => ("round", String::new()),
        };
        for run in runs {
            match run.len() {
                0 => {}
                1 => self.circle(run[0], f64::from(w.max(2)), Paint::fill(style.color)),
                _ => {
                    let mut d = String::with_capacity(run.len() * 14);
                    for (i, p) in run.iter().enumerate() {
                        let _ =
                            write!(d, "{}{:.1} {:.1}", if i == 0 { "M" } else { " L" }, p.0, p.1);
                    }
                    let _ = writeln!(
                        self.out,
                        "<path d=\"{d}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"{w}\" \
                         stroke-linejoin=\"round\" stroke-linecap=\"{cap}\"{dash}/>"
                    );
                }
            }
        }
    }

    /// Text anchored at `at` (escaped; drawn in the palette's near-black).
    pub fn text(&mut self, at: (f64, f64), text: &str, st: TextStyle) {
        if text.is_empty() {
            return;
        }
        let anchor = match st.h {
            HAlign::Left => "start",
            HAlign::Center => "middle",
            HAlign::Right => "end",
        };
        // Baseline offset from the anchor in the text's own frame.
        let dy = match st.v {
            VAlign::Top => font::TOP * st.size,
            VAlign::Center => 0.5 * font::cap_height(st.bold) * st.size,
            VAlign::Bottom => -font::descent(st.bold) * st.size,
        };
        let place = if st.vertical {
            format!(
                "x=\"0\" y=\"{}\" transform=\"translate({} {}) rotate(-90)\"",
                Num(dy),
                Num(at.0),
                Num(at.1)
            )
        } else {
            format!("x=\"{}\" y=\"{}\"", Num(at.0), Num(at.1 + dy))
        };
        let weight = if st.bold { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(
            self.out,
            "<text {place} text-anchor=\"{anchor}\" font-family=\"{FAMILY}\" font-size=\"{}\"{weight} \
             fill=\"{}\">{}</text>",
            Num(st.size),
            palette::BLACK.hex(),
            escape(text)
        );
    }

    /// A PNG image stretched over `r` (`pixelated`: scaled up without smoothing).
    pub fn image(&mut self, r: Rect, png: &[u8], pixelated: bool) {
        let rendering = if pixelated { " style=\"image-rendering:pixelated\"" } else { "" };
        let _ = writeln!(
            self.out,
            "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\"{rendering} \
             href=\"data:image/png;base64,{}\"/>",
            Num(r.x),
            Num(r.y),
            Num(r.w),
            Num(r.h),
            base64::engine::general_purpose::STANDARD.encode(png)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_never_negative_zero() {
        assert_eq!(Num(1.0).to_string(), "1");
        assert_eq!(Num(0.1 + 0.2).to_string(), "0.3");
        assert_eq!(Num(-0.001).to_string(), "0");
        assert_eq!(Num(12.345_6).to_string(), "12.35");
        assert_eq!(Num(f64::NAN).to_string(), "0");
    }

    #[test]
    fn elements_are_written_in_order() {
        let mut s = Svg::new(100, 50);
        s.rect(Rect::new(1.0, 2.0, 3.0, 4.0), Paint::fill(Rgb(1, 2, 3)).with_opacity(0.5));
        s.text((10.0, 20.0), "a<b", TextStyle::new(14.5, HAlign::Left, VAlign::Center));
        s.image(Rect::new(5.0, 6.0, 7.0, 8.0), &[1, 2, 3], true);
        let out = s.finish();
        assert!(out.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\""));
        assert!(out.trim_end().ends_with("</svg>"));
        let r = out.find("width=\"3\" height=\"4\" fill=\"#010203\" fill-opacity=\"0.5\"").unwrap();
        let t = out.find(">a&lt;b</text>").unwrap();
        let i = out.find("<image x=\"5\" y=\"6\" width=\"7\" height=\"8\"").unwrap();
        assert!(r < t && t < i, "{out}");
        assert!(out.contains("data:image/png;base64,AQID\""), "{out}");
        assert!(out.contains("image-rendering:pixelated"));
    }

    #[test]
    fn dashed_and_dotted_lines_use_native_dashes() {
        let mut s = Svg::new(10, 10);
        let run = vec![(0.0, 0.0), (5.0, 5.0)];
        s.lines(std::slice::from_ref(&run), &LineStyle::dashed(palette::BLUE));
        s.lines(&[run, vec![(1.0, 1.0)]], &LineStyle::dotted(palette::BLUE));
        let out = s.finish();
        assert!(out.contains("stroke-dasharray=\"7 5\""), "{out}");
        assert!(out.contains("stroke-dasharray=\"0.1 6\""), "{out}");
        assert!(out.contains("<circle cx=\"1\" cy=\"1\" r=\"2\""), "{out}");
    }
}
