//! Colours, line styles and markers shared by every plot.
//!
//! The palette is the colour-blind-safe one of Okabe & Ito (2008), reordered so that the first
//! colours stay distinct in greyscale print as well.

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rgb(pub u8, pub u8, pub u8);

impl Rgb {
    /// The colour as `#rrggbb`.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }

    /// Linear blend: `t = 0` gives `self`, `t = 1` gives `other`.
    pub fn mix(self, other: Rgb, t: f64) -> Rgb {
        let t = t.clamp(0.0, 1.0);
        let m = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
        Rgb(m(self.0, other.0), m(self.1, other.1), m(self.2, other.2))
    }
}

/// Named colours and the series palette.
pub mod palette {
    use super::Rgb;

    /// Blue (Okabe-Ito), the default "actual" trajectory colour.
    pub const BLUE: Rgb = Rgb(0, 114, 178);
    /// Vermilion (Okabe-Ito), the default "reference" colour.
    pub const VERMILION: Rgb = Rgb(213, 94, 0);
    /// Bluish green (Okabe-Ito).
    pub const GREEN: Rgb = Rgb(0, 158, 115);
    /// Reddish purple (Okabe-Ito).
    pub const PURPLE: Rgb = Rgb(204, 121, 167);
    /// Orange (Okabe-Ito).
    pub const ORANGE: Rgb = Rgb(230, 159, 0);
    /// Sky blue (Okabe-Ito).
    pub const SKY: Rgb = Rgb(86, 180, 233);
    /// Yellow (Okabe-Ito); light, use for fills rather than thin lines.
    pub const YELLOW: Rgb = Rgb(240, 228, 66);
    /// Near-black for text and reference lines.
    pub const BLACK: Rgb = Rgb(30, 30, 30);
    /// Mid grey.
    pub const GREY: Rgb = Rgb(120, 120, 120);
    /// Light grey for grid lines.
    pub const GRID: Rgb = Rgb(225, 225, 225);
    /// White.
    pub const WHITE: Rgb = Rgb(255, 255, 255);

    /// Series colours in the order they are handed out by [`color`].
    pub const SERIES: [Rgb; 7] = [BLUE, VERMILION, GREEN, PURPLE, ORANGE, SKY, BLACK];

    /// The `i`-th series colour (cycles).
    pub fn color(i: usize) -> Rgb {
        SERIES[i % SERIES.len()]
    }
}

/// How a line is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Dash {
    /// Continuous line.
    #[default]
    Solid,
    /// Long dashes (about 3 line widths on, 2 off, at least 6 px / 4 px).
    Dashed,
    /// Short dashes, almost dots.
    Dotted,
}

/// Stroke of a series: colour, width and dash pattern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineStyle {
    /// Stroke colour.
    pub color: Rgb,
    /// Stroke width in pixels (default 2).
    pub width: u32,
    /// Dash pattern (default solid).
    pub dash: Dash,
}

impl Default for LineStyle {
    fn default() -> Self {
        Self { color: palette::BLUE, width: 2, dash: Dash::Solid }
    }
}

impl LineStyle {
    /// A solid 2 px line.
    pub fn solid(color: Rgb) -> Self {
        Self { color, width: 2, dash: Dash::Solid }
    }

    /// A dashed 2 px line.
    pub fn dashed(color: Rgb) -> Self {
        Self { color, width: 2, dash: Dash::Dashed }
    }

    /// A dotted 2 px line.
    pub fn dotted(color: Rgb) -> Self {
        Self { color, width: 2, dash: Dash::Dotted }
    }

    /// The same style with another width (px).
    pub fn width(mut self, width: u32) -> Self {
        self.width = width.max(1);
        self
    }

    /// The dash and gap lengths in pixels, if dashed.
    pub(crate) fn dash_pattern(&self) -> Option<(u32, u32)> {
        match self.dash {
            Dash::Solid => None,
            Dash::Dashed => Some(((3 * self.width).max(7), (2 * self.width).max(5))),
            Dash::Dotted => Some((self.width.max(2), (2 * self.width).max(4))),
        }
    }
}

/// Shape of a point marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum MarkerShape {
    /// Filled circle (default; e.g. the start).
    #[default]
    Circle,
    /// Filled square (e.g. the end).
    Square,
    /// Filled triangle pointing up (e.g. a position-correction point).
    Triangle,
    /// Filled diamond.
    Diamond,
    /// An x-shaped cross (e.g. the goal, a collision).
    Cross,
}

/// A point marker: shape, fill colour and size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Marker {
    /// Shape.
    pub shape: MarkerShape,
    /// Fill colour (filled shapes get a thin white edge so they stand out on lines and maps).
    pub color: Rgb,
    /// Half-size in pixels (default 6).
    pub size: u32,
}

impl Default for Marker {
    fn default() -> Self {
        Self { shape: MarkerShape::Circle, color: palette::GREEN, size: 6 }
    }
}

impl Marker {
    /// A marker of the given shape and colour, default size.
    pub fn new(shape: MarkerShape, color: Rgb) -> Self {
        Self { shape, color, size: 6 }
    }

    /// The usual start marker: a green circle.
    pub fn start() -> Self {
        Self::new(MarkerShape::Circle, palette::GREEN)
    }

    /// The usual end / goal marker: a dark square.
    pub fn end() -> Self {
        Self::new(MarkerShape::Square, palette::BLACK)
    }

    /// The same marker with another half-size (px).
    pub fn size(mut self, size: u32) -> Self {
        self.size = size.max(2);
        self
    }
}

/// Where a legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LegendPos {
    /// Inside the plot, in the corner that hides the fewest data points (default).
    #[default]
    Auto,
    /// Inside, upper left.
    UpperLeft,
    /// Inside, upper right.
    UpperRight,
    /// Inside, lower left.
    LowerLeft,
    /// Inside, lower right.
    LowerRight,
    /// Outside the plot, in a column to its right.
    Right,
    /// No legend.
    Hidden,
}

/// A figure's size in pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Size {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
}

impl Size {
    /// A size of `width x height` pixels.
    pub const fn new(width: u32, height: u32) -> Self {
        Self { width, height }
    }
}

impl Default for Size {
    /// 900 x 500 px, a good width for a report page.
    fn default() -> Self {
        Self::new(900, 500)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_and_mix() {
        assert_eq!(Rgb(0, 114, 178).hex(), "#0072b2");
        assert_eq!(Rgb(0, 0, 0).mix(Rgb(255, 255, 255), 0.5), Rgb(128, 128, 128));
        assert_eq!(Rgb(10, 20, 30).mix(Rgb(255, 255, 255), 0.0), Rgb(10, 20, 30));
    }

    #[test]
    fn palette_cycles() {
        assert_eq!(palette::color(0), palette::BLUE);
        assert_eq!(palette::color(palette::SERIES.len()), palette::BLUE);
    }
}
