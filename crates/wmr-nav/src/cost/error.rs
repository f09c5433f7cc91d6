//! [`CostError`]: bad cost parameters or a grid that does not fit the layer.

use crate::param::InvalidParam;
use thiserror::Error;

/// Error while building or updating a cost layer.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CostError {
    /// A cost parameter is out of range.
    #[error(transparent)]
    Invalid(#[from] InvalidParam),
    /// An unknown cost mode name.
    #[error("unknown cost mode `{given}` (expected uniform, band or inflation)")]
    UnknownMode {
        /// The name given.
        given: String,
    },
    /// The grid is too large for the distance transform.
    #[error("grid of {width} x {height} cells is too large for the cost layer")]
    TooLarge {
        /// Columns.
        width: usize,
        /// Rows.
        height: usize,
    },
    /// An update names a grid or cell that does not match the layer.
    #[error("cost layer update: {msg}")]
    Mismatch {
        /// What does not match.
        msg: String,
    },
}
