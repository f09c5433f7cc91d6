//! `tf2_msgs`: [`TfMessage`], what `/tf` and `/tf_static` carry.

use super::{cdr_struct, geometry::TransformStamped, RosMessage};

/// `tf2_msgs/msg/TFMessage`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TfMessage {
    /// The transforms.
    pub transforms: Vec<TransformStamped>,
}
cdr_struct!(TfMessage { transforms });
impl RosMessage for TfMessage {
    const TYPE: &'static str = "tf2_msgs/msg/TFMessage";
}
