//! The standard ROS 2 messages a bag of a run holds, as Rust types with CDR encoding and decoding
//! ([`RosMessage`]), one file per ROS package. Their `.msg` definitions live in [`crate::schema`].
//!
//! Field names and order follow the ROS 2 interface definitions (packages `builtin_interfaces`,
//! `std_msgs`, `geometry_msgs`, `nav_msgs`, `sensor_msgs`, `tf2_msgs` of ROS 2 Jazzy/Kilted).

pub mod builtin;
pub mod geometry;
pub mod nav;
pub mod sensor;
pub mod std_msgs;
pub mod tf2;

pub use builtin::Time;
pub use geometry::{
    Point, Pose, PoseStamped, PoseWithCovariance, Quaternion, Transform, TransformStamped, Twist,
    TwistStamped, TwistWithCovariance, Vector3, Vector3Stamped,
};
pub use nav::{MapMetaData, OccupancyGrid, Odometry, Path};
pub use sensor::LaserScan;
pub use std_msgs::{Float64MultiArray, Header, MultiArrayDimension, MultiArrayLayout};
pub use tf2::TfMessage;

use crate::cdr::{CdrError, CdrReader, CdrWriter};

/// A part of a message: its fields in CDR, in declaration order.
pub trait CdrField: Sized {
    /// Appends the fields.
    fn write(&self, w: &mut CdrWriter);
    /// Reads the fields.
    ///
    /// # Errors
    /// [`CdrError`] for data that ends early or holds an invalid value.
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError>;
}

/// A ROS 2 message type: a [`CdrField`] with a name (`pkg/msg/Type`) and a `.msg` definition.
pub trait RosMessage: CdrField {
    /// The full type name, e.g. `nav_msgs/msg/Odometry`.
    const TYPE: &'static str;
}

/// A message serialised as CDR, encapsulation header included.
pub fn encode<T: RosMessage>(msg: &T) -> Vec<u8> {
    let mut w = CdrWriter::new();
    msg.write(&mut w);
    w.into_bytes()
}

/// A message from its CDR bytes (header included); at most alignment padding may follow it.
///
/// # Errors
/// [`CdrError`] for bytes that are not a serialised `T`.
pub fn decode<T: RosMessage>(bytes: &[u8]) -> Result<T, CdrError> {
    let mut r = CdrReader::new(bytes)?;
    let msg = T::read(&mut r)?;
    r.finish()?;
    Ok(msg)
}

impl<T: CdrField> CdrField for Vec<T> {
    fn write(&self, w: &mut CdrWriter) {
        w.len(self.len());
        self.iter().for_each(|x| x.write(w));
    }
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        let n = r.len(1)?;
        (0..n).map(|_| T::read(r)).collect()
    }
}

impl CdrField for String {
    fn write(&self, w: &mut CdrWriter) {
        w.string(self);
    }
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        r.string()
    }
}

/// Implements [`CdrField`] for a struct whose fields are all [`CdrField`]s, in order.
macro_rules! cdr_struct {
    ($ty:ty { $($field:ident),+ $(,)? }) => {
        impl $crate::msg::CdrField for $ty {
            fn write(&self, w: &mut $crate::cdr::CdrWriter) {
                $( $crate::msg::CdrField::write(&self.$field, w); )+
            }
            fn read(
                r: &mut $crate::cdr::CdrReader<'_>,
            ) -> Result<Self, $crate::cdr::CdrError> {
                Ok(Self { $( $field: $crate::msg::CdrField::read(r)?, )+ })
            }
        }
    };
}
pub(crate) use cdr_struct;

/// Implements [`CdrField`] for primitive types through the reader's and writer's methods.
macro_rules! cdr_primitive {
    ($($ty:ty => $m:ident),+ $(,)?) => {
        $(impl CdrField for $ty {
            fn write(&self, w: &mut CdrWriter) {
                w.$m(*self);
            }
            fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
                r.$m()
            }
        })+
    };
}
cdr_primitive!(f64 => f64, f32 => f32, u32 => u32, i32 => i32, u8 => u8, bool => bool);

impl<const N: usize> CdrField for [f64; N] {
    fn write(&self, w: &mut CdrWriter) {
        w.f64_array(self);
    }
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        r.f64_array()
    }
}
