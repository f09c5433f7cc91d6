//! Text metrics of the embedded DejaVu Sans, the font every PNG is rendered with, so layout
//! (legend boxes, label areas) measures the text that is drawn.

use std::sync::OnceLock;

use ttf_parser::{Face, GlyphId};

/// Baseline below the top of a text line, in em (room for capitals, accents and brackets).
pub(crate) const TOP: f64 = 0.76;

/// What layout needs of one face, in em.
#[derive(Debug)]
struct Metrics {
    face: Option<Face<'static>>,
    upem: f64,
    cap: f64,
    descent: f64,
}

impl Metrics {
    fn of(data: &'static [u8]) -> Self {
        match Face::parse(data, 0) {
            Ok(face) => {
                let upem = f64::from(face.units_per_em().max(1));
                // The height of `H` (DejaVu's OS/2 table predates the cap-height field).
                let cap = face
                    .glyph_index('H')
                    .and_then(|g| face.glyph_bounding_box(g))
                    .map_or(0.73, |b| f64::from(b.y_max) / upem);
                let descent = -f64::from(face.descender()) / upem;
                Self { face: Some(face), upem, cap, descent }
            }
            // The bytes are a known-good font; should parsing fail anyway, estimate.
            Err(_) => Self { face: None, upem: 1.0, cap: 0.73, descent: 0.24 },
        }
    }

    /// Advance width of `text`, em (no kerning: a little generous, never short).
    fn width(&self, text: &str) -> f64 {
        match &self.face {
            Some(face) => {
                let units: u32 = text
                    .chars()
                    .map(|c| {
                        let g = face.glyph_index(c).unwrap_or(GlyphId(0));
                        face.glyph_hor_advance(g).map_or(0, u32::from)
                    })
                    .sum();
                f64::from(units) / self.upem
            }
            None => 0.62 * text.chars().count() as f64,
        }
    }
}

fn metrics(bold: bool) -> &'static Metrics {
    static REGULAR: OnceLock<Metrics> = OnceLock::new();
    static BOLD: OnceLock<Metrics> = OnceLock::new();
    if bold {
        BOLD.get_or_init(|| Metrics::of(dejavu::sans::bold()))
    } else {
        REGULAR.get_or_init(|| Metrics::of(dejavu::sans::regular()))
    }
}

/// Width of `text` set at `size` px, px.
pub(crate) fn text_width(text: &str, size: f64, bold: bool) -> f64 {
    metrics(bold).width(text) * size
}

/// Height of the capitals, em.
pub(crate) fn cap_height(bold: bool) -> f64 {
    metrics(bold).cap
}

/// Depth of the descenders below the baseline, em.
pub(crate) fn descent(bold: bool) -> f64 {
    metrics(bold).descent
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dejavu_metrics() {
        // DejaVu Sans: 2048 units per em, digits 1303 units wide, capitals 1493 units high.
        assert!((text_width("10", 20.48, false) - 26.06).abs() < 1e-9);
        assert!(text_width("time t [s]", 14.5, true) > text_width("time t [s]", 14.5, false));
        assert!((cap_height(false) - 1493.0 / 2048.0).abs() < 1e-9);
        assert!(descent(false) > 0.2 && descent(false) < 0.3);
        assert_eq!(text_width("", 14.0, false), 0.0);
    }
}
