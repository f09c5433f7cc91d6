//! The crate's error type.

use std::io;
use std::path::PathBuf;

/// Everything that can go wrong while writing logs, plots or reports.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The output folder could not be created, is not a folder, or is not writable.
    #[error("cannot use output folder {}: {source}", path.display())]
    OutDir {
        /// The folder asked for.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: io::Error,
    },
    /// A file could not be written (atomically).
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file asked for.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: io::Error,
    },
    /// The data handed to a writer or a plot is inconsistent (lengths differ, sizes are zero, ...).
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// Rasterising a figure's SVG to pixels failed.
    #[error("drawing failed: {0}")]
    Draw(String),
    /// Encoding an image as PNG failed.
    #[error("PNG encoding failed: {0}")]
    Png(String),
    /// Serialising JSON failed.
    #[error("JSON encoding failed: {0}")]
    Json(#[from] serde_json::Error),
    /// Serialising CSV failed.
    #[error("CSV encoding failed: {0}")]
    Csv(String),
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, ReportError>;
