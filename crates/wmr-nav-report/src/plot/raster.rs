//! Pixel work: colour maps, resampling a grid of cell colours to an image, PNG encoding.

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder};

use crate::error::{ReportError, Result};
use crate::style::Rgb;

/// Encodes an RGB8 buffer as PNG.
pub(crate) fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    PngEncoder::new_with_quality(&mut out, CompressionType::Default, FilterType::Adaptive)
        .write_image(rgb, width, height, ExtendedColorType::Rgb8)
        .map_err(|e| ReportError::Png(e.to_string()))?;
    Ok(out)
}

/// Control points of the colour maps, evenly spaced on [0, 1].
const VIRIDIS: [Rgb; 9] = [
    Rgb(68, 1, 84),
    Rgb(71, 44, 122),
    Rgb(59, 81, 139),
    Rgb(44, 113, 142),
    Rgb(33, 144, 141),
    Rgb(39, 173, 129),
    Rgb(92, 200, 99),
    Rgb(170, 220, 50),
    Rgb(253, 231, 37),
];
const YL_OR_RD: [Rgb; 9] = [
    Rgb(255, 255, 204),
    Rgb(255, 237, 160),
    Rgb(254, 217, 118),
    Rgb(254, 178, 76),
    Rgb(253, 141, 60),
    Rgb(252, 78, 42),
    Rgb(227, 26, 28),
    Rgb(189, 0, 38),
    Rgb(128, 0, 38),
];
const BLUES: [Rgb; 9] = [
    Rgb(247, 251, 255),
    Rgb(222, 235, 247),
    Rgb(198, 219, 239),
    Rgb(158, 202, 225),
    Rgb(107, 174, 214),
    Rgb(66, 146, 198),
    Rgb(33, 113, 181),
    Rgb(8, 81, 156),
    Rgb(8, 48, 107),
];

/// The colour of `t` in [0, 1] (clamped) on the given map, linear between control points.
///
/// # Examples
/// ```
/// use wmr_nav_report::{colormap_rgb, Colormap, Rgb};
/// assert_eq!(colormap_rgb(Colormap::Viridis, 0.0), Rgb(68, 1, 84));
/// assert_eq!(colormap_rgb(Colormap::Viridis, 1.0), Rgb(253, 231, 37));
/// ```
pub fn colormap_rgb(map: super::Colormap, t: f64) -> Rgb {
    let pts: &[Rgb] = match map {
        super::Colormap::Viridis => &VIRIDIS,
        super::Colormap::YlOrRd => &YL_OR_RD,
        super::Colormap::Blues => &BLUES,
    };
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let f = t * (pts.len() - 1) as f64;
    let i = (f.floor() as usize).min(pts.len() - 2);
    pts[i].mix(pts[i + 1], f - i as f64)
}

/// A rectangular window onto a grid of cell colours, in fractional cell units: column `c0..c1`
/// from the left, row `r0..r1` from the top.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Window {
    pub c0: f64,
    pub c1: f64,
    pub r0: f64,
    pub r1: f64,
}

/// Resamples `colors` (row-major, `width` columns, row 0 at the top) over `win` into an image of
/// `out_w x out_h` RGB pixels: nearest cell when a pixel is smaller than a cell, otherwise the
/// mean colour of the cells under the pixel (so thin walls turn grey instead of vanishing).
pub(crate) fn resample(
    colors: &[Rgb],
    width: usize,
    height: usize,
    win: Window,
    out_w: u32,
    out_h: u32,
) -> Vec<u8> {
    let (ow, oh) = (out_w as usize, out_h as usize);
    let mut out = vec![255u8; ow * oh * 3];
    if width == 0 || height == 0 || ow == 0 || oh == 0 {
        return out;
    }
    let sx = (win.c1 - win.c0) / ow as f64;
    let sy = (win.r1 - win.r0) / oh as f64;
    let span = |lo: f64, step: f64, i: usize, n: usize| -> (usize, usize) {
        let a = lo + step * i as f64;
        let b = a + step;
        if step <= 1.0 {
            let c = ((a + b) * 0.5).floor().clamp(0.0, (n - 1) as f64) as usize;
            (c, c + 1)
        } else {
            let s = a.floor().clamp(0.0, (n - 1) as f64) as usize;
            let e = (b.ceil().clamp(1.0, n as f64) as usize).max(s + 1);
            (s, e)
        }
    };
    let cols: Vec<(usize, usize)> = (0..ow).map(|i| span(win.c0, sx, i, width)).collect();
    for j in 0..oh {
        let (rs, re) = span(win.r0, sy, j, height);
        for (i, &(cs, ce)) in cols.iter().enumerate() {
            let px = if re - rs == 1 && ce - cs == 1 {
                colors[rs * width + cs]
            } else {
                let (mut r, mut g, mut b) = (0u64, 0u64, 0u64);
                for row in rs..re {
                    for c in &colors[row * width + cs..row * width + ce] {
                        r += u64::from(c.0);
                        g += u64::from(c.1);
                        b += u64::from(c.2);
                    }
                }
                let n = ((re - rs) * (ce - cs)) as u64;
                Rgb(((r + n / 2) / n) as u8, ((g + n / 2) / n) as u8, ((b + n / 2) / n) as u8)
            };
            let k = (j * ow + i) * 3;
            out[k] = px.0;
            out[k + 1] = px.1;
            out[k + 2] = px.2;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colormap_interpolates_between_control_points() {
        use super::super::Colormap;
        assert_eq!(colormap_rgb(Colormap::YlOrRd, 0.0), Rgb(255, 255, 204));
        assert_eq!(colormap_rgb(Colormap::Blues, 1.0), Rgb(8, 48, 107));
        // Half-way between the first two viridis points.
        assert_eq!(colormap_rgb(Colormap::Viridis, 0.0625), Rgb(70, 23, 103));
        assert_eq!(colormap_rgb(Colormap::Viridis, f64::NAN), Rgb(68, 1, 84));
    }

    #[test]
    fn downsampling_averages_and_upsampling_repeats() {
        let w = Rgb(255, 255, 255);
        let k = Rgb(0, 0, 0);
        // 4x2 cells: left half white, right half black.
        let cells = vec![w, w, k, k, w, w, k, k];
        let win = Window { c0: 0.0, c1: 4.0, r0: 0.0, r1: 2.0 };
        let img = resample(&cells, 4, 2, win, 2, 1);
        assert_eq!(img, vec![255, 255, 255, 0, 0, 0]);
        let img = resample(&cells, 4, 2, win, 1, 1);
        assert_eq!(img, vec![128, 128, 128]);
        let img = resample(&cells, 4, 2, win, 8, 4);
        assert_eq!(img.len(), 8 * 4 * 3);
        assert_eq!(&img[0..3], &[255, 255, 255]);
        assert_eq!(&img[(8 * 4 - 1) * 3..], &[0, 0, 0]);
    }
}
