//! From a figure to SVG text (drawn with [`Svg`]) and to PNG bytes (that SVG rasterised).

use std::sync::{Arc, OnceLock};

use super::raster::encode_png;
use super::svg::{Rect, Svg};
use crate::error::{ReportError, Result};
use crate::style::Size;

/// Smallest and largest accepted figure side, px.
const MIN_SIDE: u32 = 64;
const MAX_SIDE: u32 = 8192;

/// What every figure implements: its size and one drawing routine.
pub(crate) trait Render {
    /// The size to render at.
    fn fig_size(&self) -> Size;
    /// Draws the figure into `area` (the whole figure, already white).
    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()>;
}

fn check_size(s: Size) -> Result<()> {
    let ok = |v: u32| (MIN_SIDE..=MAX_SIDE).contains(&v);
    if ok(s.width) && ok(s.height) {
        Ok(())
    } else {
        Err(ReportError::InvalidInput(format!(
            "figure size {}x{} px is outside {MIN_SIDE}..={MAX_SIDE} px",
            s.width, s.height
        )))
    }
}

/// Renders a figure to an SVG document.
pub(crate) fn to_svg<F: Render>(fig: &F) -> Result<String> {
    let size = fig.fig_size();
    check_size(size)?;
    let mut svg = Svg::new(size.width, size.height);
    fig.render(&mut svg, Rect::new(0.0, 0.0, f64::from(size.width), f64::from(size.height)))?;
    Ok(svg.finish())
}

/// Renders a figure to PNG bytes: the SVG, rasterised with the embedded font.
pub(crate) fn to_png<F: Render>(fig: &F) -> Result<Vec<u8>> {
    svg_to_png(&to_svg(fig)?)
}

/// Parsing options with the embedded DejaVu Sans as the only font (and as `sans-serif`).
fn svg_options() -> &'static resvg::usvg::Options<'static> {
    static OPTS: OnceLock<resvg::usvg::Options<'static>> = OnceLock::new();
    OPTS.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_font_data(dejavu::sans::regular().to_vec());
        db.load_font_data(dejavu::sans::bold().to_vec());
        db.set_sans_serif_family("DejaVu Sans");
        resvg::usvg::Options {
            font_family: "DejaVu Sans".into(),
            fontdb: Arc::new(db),
            ..Default::default()
        }
    })
}

/// Rasterises an SVG document to an RGB PNG of the document's size, on white.
pub(crate) fn svg_to_png(svg: &str) -> Result<Vec<u8>> {
    let tree = resvg::usvg::Tree::from_str(svg, svg_options())
        .map_err(|e| ReportError::Draw(format!("SVG not readable: {e}")))?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| ReportError::Draw("empty figure".into()))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(&tree, resvg::tiny_skia::Transform::default(), &mut pixmap.as_mut());
    // Opaque white background: premultiplied RGBA is plain RGBA here, drop the alpha.
    let rgb: Vec<u8> = pixmap.data().chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
    encode_png(&rgb, size.width(), size.height())
}
