//! `std_msgs`: [`Header`] and [`Float64MultiArray`] with its layout.

use super::{builtin::Time, cdr_struct, RosMessage};

/// `std_msgs/msg/Header`: stamp and coordinate frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// When the data was taken.
    pub stamp: Time,
    /// The frame the data is expressed in.
    pub frame_id: String,
}
cdr_struct!(Header { stamp, frame_id });

impl Header {
    /// A header at `stamp` in `frame`.
    pub fn new(stamp: Time, frame: &str) -> Self {
        Self { stamp, frame_id: frame.to_string() }
    }
}

/// `std_msgs/msg/MultiArrayDimension`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MultiArrayDimension {
    /// Name of the dimension.
    pub label: String,
    /// Its size.
    pub size: u32,
    /// Stride of the dimension.
    pub stride: u32,
}
cdr_struct!(MultiArrayDimension { label, size, stride });

/// `std_msgs/msg/MultiArrayLayout`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MultiArrayLayout {
    /// The dimensions.
    pub dim: Vec<MultiArrayDimension>,
    /// Padding elements at the front of `data`.
    pub data_offset: u32,
}
cdr_struct!(MultiArrayLayout { dim, data_offset });

/// `std_msgs/msg/Float64MultiArray` (no header: its time is the bag's receive time).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Float64MultiArray {
    /// The layout.
    pub layout: MultiArrayLayout,
    /// The values.
    pub data: Vec<f64>,
}
cdr_struct!(Float64MultiArray { layout, data });
impl RosMessage for Float64MultiArray {
    const TYPE: &'static str = "std_msgs/msg/Float64MultiArray";
}

impl Float64MultiArray {
    /// A one-dimensional array whose dimension is named `label`.
    pub fn vector(label: &str, data: Vec<f64>) -> Self {
        let n = u32::try_from(data.len()).unwrap_or(u32::MAX);
        let dim = vec![MultiArrayDimension { label: label.to_string(), size: n, stride: n }];
        Self { layout: MultiArrayLayout { dim, data_offset: 0 }, data }
    }
}
