//! Box plots: one box per labelled sample, side by side (the Monte Carlo sweep's figures).

use super::axes::{
    auto_range, build_axes, draw_frame, draw_title, text_size, title_width, usable, y_area_for,
    AxesSpec, TICK_PX,
};
use super::impl_figure;
use super::render::Render;
use super::svg::{HAlign, Paint, Rect, Stroke, Svg, TextStyle, VAlign};
use crate::error::{ReportError, Result};
use crate::style::{palette, LineStyle, Size};

/// One box: a label and its sample (non-finite values are left out).
#[derive(Debug, Clone, PartialEq)]
pub struct BoxGroup {
    /// The label under the box.
    pub label: String,
    /// The sample.
    pub values: Vec<f64>,
}

/// The five numbers a box shows, Tukey's convention: quartiles by linear interpolation between
/// order statistics (position p (n - 1) in the sorted sample), whiskers at the most extreme
/// values within 1.5 interquartile ranges of the box, everything beyond them an outlier.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxStats {
    /// Lower whisker end.
    pub whisker_lo: f64,
    /// First quartile.
    pub q1: f64,
    /// Median.
    pub median: f64,
    /// Third quartile.
    pub q3: f64,
    /// Upper whisker end.
    pub whisker_hi: f64,
    /// Values beyond the whiskers.
    pub outliers: Vec<f64>,
}

impl BoxStats {
    /// The box of `values` (finite ones); `None` if there are none.
    pub fn of(values: &[f64]) -> Option<Self> {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let q = |p: f64| {
            let pos = p * (v.len() - 1) as f64;
            let (i, f) = (pos.floor() as usize, pos - pos.floor());
            if i + 1 < v.len() {
                v[i] + f * (v[i + 1] - v[i])
            } else {
                v[i]
            }
        };
        let (q1, median, q3) = (q(0.25), q(0.5), q(0.75));
        let (lo, hi) = (q1 - 1.5 * (q3 - q1), q3 + 1.5 * (q3 - q1));
        let inside = v.iter().copied().filter(|x| (lo..=hi).contains(x));
        let whisker_lo = inside.clone().fold(f64::INFINITY, f64::min);
        let whisker_hi = inside.fold(f64::NEG_INFINITY, f64::max);
        let outliers = v.iter().copied().filter(|x| !(lo..=hi).contains(x)).collect();
        Some(Self { whisker_lo, q1, median, q3, whisker_hi, outliers })
    }
}

/// Box plots side by side, with an optional horizontal reference line (e.g. a ratio of 1).
///
/// # Examples
/// ```
/// use wmr_nav_report::{BoxGroup, BoxPlot, Figure};
/// let plot = BoxPlot::new("RMS error", "RMS [mm]")
///     .with_group(BoxGroup { label: "tsk".into(), values: vec![3.0, 3.5, 4.0, 9.0] })
///     .with_group(BoxGroup { label: "kinematic".into(), values: vec![8.0, 9.0, 9.5] });
/// assert!(plot.to_svg().unwrap().starts_with("<svg"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BoxPlot {
    /// Figure title (empty: none).
    pub title: String,
    /// Vertical axis label.
    pub y_label: String,
    /// The boxes, left to right.
    pub groups: Vec<BoxGroup>,
    /// A dashed horizontal line at this value.
    pub reference: Option<f64>,
    /// The vertical range (default: the data, the reference line and 6 %).
    pub y_range: Option<(f64, f64)>,
}

impl BoxPlot {
    /// An empty plot.
    pub fn new(title: impl Into<String>, y_label: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            y_label: y_label.into(),
            groups: Vec::new(),
            reference: None,
            y_range: None,
        }
    }

    /// Adds a box (builder style).
    pub fn with_group(mut self, g: BoxGroup) -> Self {
        self.groups.push(g);
        self
    }

    /// Sets the reference line (builder style).
    pub fn with_reference(mut self, y: f64) -> Self {
        self.reference = Some(y);
        self
    }

    fn y_data(&self) -> (f64, f64) {
        let vals = self.groups.iter().flat_map(|g| g.values.iter().copied());
        usable(self.y_range).unwrap_or_else(|| auto_range(vals.chain(self.reference), 0.06))
    }
}

const BOX_COLOR: crate::style::Rgb = palette::BLUE;

fn draw_box(svg: &mut Svg, b: &BoxStats, x: f64, half: f64, ymap: &dyn Fn(f64) -> f64) {
    let edge = Stroke::new(palette::BLACK, 1.2);
    let (t, m, bo) = (ymap(b.q3), ymap(b.median), ymap(b.q1));
    svg.line((x, ymap(b.whisker_hi)), (x, t), edge);
    svg.line((x, bo), (x, ymap(b.whisker_lo)), edge);
    for w in [b.whisker_lo, b.whisker_hi] {
        svg.line((x - half / 2.0, ymap(w)), (x + half / 2.0, ymap(w)), edge);
    }
    let fill = palette::WHITE.mix(BOX_COLOR, 0.35);
    let rect = Rect::new(x - half, t, 2.0 * half, (bo - t).max(1.0));
    svg.rect(rect, Paint::fill(fill).with_edge(palette::BLACK, 1.2));
    svg.line((x - half, m), (x + half, m), Stroke::new(palette::VERMILION, 2.5));
    for &o in &b.outliers {
        svg.circle((x, ymap(o)), 3.0, Paint::edge(palette::BLACK, 1.0));
    }
}

impl Render for BoxPlot {
    fn fig_size(&self) -> Size {
        let widest = self.groups.iter().map(|g| text_size(&g.label, TICK_PX)).fold(0.0, f64::max);
        let per_box = (widest + 24.0).max(90.0);
        // Wide enough for the title at the smallest size it shrinks to.
        let title =
            if self.title.is_empty() { 0.0 } else { title_width(&self.title, TICK_PX) + 24.0 };
        let w = (160.0 + per_box * self.groups.len() as f64).max(title).clamp(360.0, 1400.0);
        Size::new(w.round() as u32, 480)
    }

    fn render(&self, svg: &mut Svg, area: Rect) -> Result<()> {
        if self.groups.is_empty() {
            return Err(ReportError::InvalidInput("a box plot needs at least one group".into()));
        }
        let area = draw_title(svg, area, &self.title);
        let n = self.groups.len() as f64;
        let y = self.y_data();
        let spec = AxesSpec {
            x_label: "",
            y_label: &self.y_label,
            x: (0.5, n + 0.5),
            y,
            x_ticks_n: 0,
            y_area: y_area_for(y, 7, 12),
            x_area: 40,
            ..AxesSpec::default()
        };
        let map = build_axes(svg, area, &spec);
        let ymap = |v: f64| map.map(0.0, v).1;
        if let Some(r) = self.reference {
            let (a, b) = (map.map(0.5, r), map.map(n + 0.5, r));
            svg.lines(&[vec![a, b]], &LineStyle::dashed(palette::GREY));
        }
        let half = 0.3 * (map.map(1.0, 0.0).0 - map.map(0.0, 0.0).0);
        let label = TextStyle::new(TICK_PX, HAlign::Center, VAlign::Top);
        let bottom = map.rect().bottom();
        for (i, g) in self.groups.iter().enumerate() {
            let x = map.map(i as f64 + 1.0, 0.0).0;
            if let Some(b) = BoxStats::of(&g.values) {
                draw_box(svg, &b, x, half, &ymap);
            }
            svg.text((x, bottom + 10.0), &g.label, label);
        }
        draw_frame(svg, &map);
        Ok(())
    }
}

impl_figure!(BoxPlot);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::Figure;

    /// A single box under a long title (a sweep's ratio figure of two controllers) gets a figure
    /// wide enough for the title at its smallest size; a short title keeps the narrow figure.
    #[test]
    fn the_figure_is_as_wide_as_its_title() {
        let one = |title: &str| {
            BoxPlot::new(title, "RMS_a / RMS_b")
                .with_group(BoxGroup { label: "tsk / kinematic".into(), values: vec![0.8, 0.9] })
        };
        let long = "Paired RMS ratios, willow-2010-02-18-0.10.yaml / all / velocity-model";
        let w = f64::from(one(long).fig_size().width);
        assert!(w >= title_width(long, TICK_PX) + 24.0, "{w}");
        assert_eq!(one("short").fig_size().width, 360);
    }

    /// Hand-worked: 1..=9 has quartiles 3 and 7 (positions 2 and 6), median 5, fences -3 and
    /// 13, so no outliers and whiskers at 1 and 9; adding 30 moves the quartiles to positions
    /// 2.25 and 6.75 (3.25, 7.75) and makes 30 an outlier (fence 14.5).
    #[test]
    fn box_numbers_by_hand() {
        let v: Vec<f64> = (1..=9).map(f64::from).collect();
        let b = BoxStats::of(&v).unwrap();
        assert_eq!((b.whisker_lo, b.q1, b.median, b.q3, b.whisker_hi), (1.0, 3.0, 5.0, 7.0, 9.0));
        assert!(b.outliers.is_empty());
        let mut w = v.clone();
        w.push(30.0);
        w.push(f64::NAN);
        let b = BoxStats::of(&w).unwrap();
        assert_eq!((b.q1, b.median, b.q3), (3.25, 5.5, 7.75));
        assert_eq!((b.whisker_hi, b.outliers.clone()), (9.0, vec![30.0]));
        assert!(BoxStats::of(&[f64::NAN]).is_none());
    }

    #[test]
    fn renders_labels_and_rejects_an_empty_plot() {
        let p = BoxPlot::new("t", "y")
            .with_group(BoxGroup { label: "alpha".into(), values: vec![1.0, 2.0, 3.0] })
            .with_group(BoxGroup { label: "beta".into(), values: vec![] })
            .with_reference(1.0);
        let svg = p.to_svg().unwrap();
        assert!(svg.contains("alpha") && svg.contains("beta"));
        assert!(BoxPlot::new("t", "y").to_svg().is_err());
    }
}
