//! [`MapError`]: everything that can go wrong while loading or resampling a map.
//!
//! Every message is one line and names the file (or map spec) and the problem; errors of the
//! libraries underneath (I/O, YAML, PNG decoding) are kept as the source.

use std::path::PathBuf;
use thiserror::Error;

/// Error while loading, parsing or resampling a map.
#[derive(Debug, Error)]
pub enum MapError {
    /// A file could not be opened or read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// A YAML file is not valid YAML.
    #[error("{}: invalid YAML", path.display())]
    Yaml {
        /// The YAML file.
        path: PathBuf,
        /// What the YAML parser said.
        source: yaml_rust2::ScanError,
    },
    /// A text file is not UTF-8.
    #[error("{}: file is not UTF-8 text", path.display())]
    NotText {
        /// The file.
        path: PathBuf,
        /// The decoding error.
        source: std::string::FromUtf8Error,
    },
    /// A YAML map description is not a mapping (key: value pairs).
    #[error("{}: the map description must be a YAML mapping of key: value pairs", path.display())]
    NotMapping {
        /// The YAML file.
        path: PathBuf,
    },
    /// A required field is missing.
    #[error("{}: missing field `{field}`", path.display())]
    MissingField {
        /// The file.
        path: PathBuf,
        /// The missing field.
        field: &'static str,
    },
    /// A field has the wrong type.
    #[error("{}: field `{field}` must be {expected}", path.display())]
    WrongType {
        /// The file.
        path: PathBuf,
        /// The field.
        field: &'static str,
        /// What it must be.
        expected: &'static str,
    },
    /// A field has a value out of range (NaN, non-positive resolution, threshold outside [0, 1], ...).
    #[error("{}: field `{field}`: {msg}", path.display())]
    InvalidValue {
        /// The file.
        path: PathBuf,
        /// The field.
        field: &'static str,
        /// What is wrong with it.
        msg: String,
    },
    /// The `mode` field names a mode map_server does not know.
    #[error("{}: unsupported mode `{mode}` (expected trinary, scale or raw)", path.display())]
    UnsupportedMode {
        /// The YAML file.
        path: PathBuf,
        /// The mode given.
        mode: String,
    },
    /// The map origin has a non-zero yaw (rotated maps are not supported).
    #[error(
        "{}: origin yaw {yaw} rad is not supported (only axis-aligned maps, yaw 0)",
        path.display()
    )]
    NonZeroYaw {
        /// The YAML file.
        path: PathBuf,
        /// The yaw given, rad.
        yaw: f64,
    },
    /// An image (or map file) is malformed or truncated.
    #[error("{}: {msg}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        msg: String,
    },
    /// A PNG image could not be decoded.
    #[error("{}: bad PNG", path.display())]
    Png {
        /// The image file.
        path: PathBuf,
        /// What the decoder said.
        source: image::ImageError,
    },
    /// A map file is malformed at a given line (for line-oriented text formats).
    #[error("{}:{line}: {msg}", path.display())]
    Parse {
        /// The file.
        path: PathBuf,
        /// Line number, 1-based.
        line: usize,
        /// What is wrong.
        msg: String,
    },
    /// An image header claims more pixels than the loader accepts; refused before allocating.
    #[error(
        "{}: image of {width} x {height} pixels is too large (limit {limit} pixels)",
        path.display()
    )]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Width claimed by the header.
        width: u64,
        /// Height claimed by the header.
        height: u64,
        /// The largest pixel count accepted.
        limit: u64,
    },
    /// The map spec has an extension (or `builtin:` name) no loader handles.
    #[error(
        "unknown map `{spec}`: expected builtin:floor, a ROS map (.yaml or .yml) or a Moving AI map (.map)"
    )]
    UnknownFormat {
        /// The spec given.
        spec: String,
    },
    /// A loading parameter is out of range (a threshold override, the cell size, ...).
    #[error(transparent)]
    Invalid(#[from] crate::param::InvalidParam),
    /// A Moving AI `.map` could not be loaded.
    #[error(transparent)]
    MovingAi(#[from] super::movingai::MovingAiError),
}
