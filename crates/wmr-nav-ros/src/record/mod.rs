//! Recording runs as bags.
//!
//! - [`recorder`]: [`BagRecorder`], a mission fed step by step (its events and its log).
//! - [`log`]: [`record_log`], a tracking run's log (no map, no plan).
//! - [`samples`]: the per-sample topics both write; [`scan`], [`paths`]: scans and paths as
//!   ROS messages.

pub mod log;
pub mod paths;
pub mod recorder;
pub mod samples;
pub mod scan;

pub use log::record_log;
pub use recorder::BagRecorder;

use crate::bag::{BagWriter, Qos, Topic};
use crate::error::BagError;
use crate::frames::{BASE_LINK, LASER};
use crate::msg::{std_msgs::Header, TfMessage, Time, Transform, TransformStamped};

/// Writes `/tf_static` (`base_link -> laser`, identity: the sensor is at the robot's centre) at
/// time zero.
fn write_tf_static(w: &mut BagWriter) -> Result<Topic<TfMessage>, BagError> {
    let topic = w.add_topic::<TfMessage>(crate::topics::TF_STATIC, Qos::latched())?;
    let laser = TransformStamped {
        header: Header::new(Time::default(), BASE_LINK),
        child_frame_id: LASER.into(),
        transform: Transform::default(),
    };
    w.write(topic, 0, &TfMessage { transforms: vec![laser] })?;
    Ok(topic)
}
