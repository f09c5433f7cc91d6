//! Outputs of wmr-nav: CSV logs, SVG/PNG figures and self-contained HTML reports.
//!
//! This crate knows nothing about planners or controllers: it draws and writes plain data (time
//! series, point lists, occupancy rasters), so the library crate stays free of drawing
//! dependencies.
//!
//! | module | offers | paper |
//! | --- | --- | --- |
//! | [`atomic`] | [`write_atomic`], [`create_out_dir`]: temp file + fsync + rename | - |
//! | [`csv`] | [`write_csv`], [`Table`]: the one CSV writer; numbers round-trip `f64`, NaN is `NaN` | - |
//! | [`plot`] | [`TimePlot`], [`StackedTimePlot`], [`XyPlot`], [`MapPlot`] ([`Figure`]): the crate's own SVG writer, PNG via `resvg` | Figs. 7, 9-10, 14-17 |
//! | [`html`] | [`Report`]: one self-contained HTML page (inline CSS and SVG) | - |
//! | [`style`] | colours ([`palette`]), [`LineStyle`], [`Marker`], [`LegendPos`], [`Size`] | - |
//!
//! Every file is written atomically ([`write_atomic`]), so an interrupted run never leaves a
//! half-written output.

#![deny(missing_docs)]

pub mod atomic;
pub mod csv;
mod error;
pub mod html;
pub mod plot;
pub mod style;

pub use atomic::{create_out_dir, write_atomic, write_file};
pub use csv::{format_f64, write_csv, Table};
pub use error::{ReportError, Result};
pub use html::{Block, MetricsTable, Report, Section};
pub use plot::{
    colormap_rgb, CellShade, Colormap, Figure, MapPath, MapPlot, MapRaster, Obstacle, Panel,
    PointMark, ScalarField, Series, StackedTimePlot, TimePlot, XyPlot,
};
pub use style::{palette, Dash, LegendPos, LineStyle, Marker, MarkerShape, Rgb, Size};
