//! [`aligned_rows`]: a robot's odometry and the velocity commands it was sent, on one clock.
//!
//! The two streams are stamped at different instants. Each odometry message gives a row at its
//! stamp; the command of the row is the last one stamped at or before it (a command holds until
//! the next, as a velocity controller applies it). Odometry before the first command is left
//! out. Stamps are the messages' header stamps (`nav_msgs/Odometry`,
//! `geometry_msgs/TwistStamped`), or the bag's receive time for `geometry_msgs/Twist`, which has
//! none.

use crate::bag::Bag;
use crate::error::BagError;
use crate::msg::{Odometry, RosMessage, Twist, TwistStamped};

/// One row of an identification log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlignedRow {
    /// Time since the first odometry message of the bag, s.
    pub t: f64,
    /// Commanded forward speed, m/s.
    pub v_cmd: f64,
    /// Commanded turn rate, rad/s.
    pub omega_cmd: f64,
    /// Measured forward speed (odometry twist, linear x), m/s.
    pub v: f64,
    /// Measured turn rate (odometry twist, angular z), rad/s.
    pub omega: f64,
}

/// The rows `t, v_cmd, omega_cmd, v, omega` from `odom_topic` (`nav_msgs/Odometry`) and
/// `cmd_topic` (`geometry_msgs/Twist` or `TwistStamped`), resampled at the odometry stamps.
///
/// # Errors
/// [`BagError::MissingTopic`], [`BagError::WrongType`], [`BagError::Empty`] when either topic
/// has no messages, and the reading errors of [`Bag::read`].
pub fn aligned_rows(
    bag: &Bag,
    odom_topic: &str,
    cmd_topic: &str,
) -> Result<Vec<AlignedRow>, BagError> {
    let odom: Vec<(u64, [f64; 2])> = bag
        .read::<Odometry>(odom_topic)?
        .into_iter()
        .map(|(_, m)| (m.header.stamp.nanos(), [m.twist.twist.linear.x, m.twist.twist.angular.z]))
        .collect();
    let mut cmds = commands(bag, cmd_topic)?;
    let empty =
        |topic: &str| BagError::Empty { path: bag.dir().to_path_buf(), topic: topic.into() };
    let t0 = odom.iter().map(|o| o.0).min().ok_or_else(|| empty(odom_topic))?;
    if cmds.is_empty() {
        return Err(empty(cmd_topic));
    }
    cmds.sort_by_key(|c| c.0);
    let mut odom = odom;
    odom.sort_by_key(|o| o.0);
    let mut rows = Vec::with_capacity(odom.len());
    let mut next = 0;
    for (t, [v, omega]) in odom {
        while next < cmds.len() && cmds[next].0 <= t {
            next += 1;
        }
        if next == 0 {
            continue;
        }
        let [v_cmd, omega_cmd] = cmds[next - 1].1;
        rows.push(AlignedRow { t: (t - t0) as f64 * 1e-9, v_cmd, omega_cmd, v, omega });
    }
    Ok(rows)
}

/// `(stamp ns, [v, omega])` of every command on `topic`.
fn commands(bag: &Bag, topic: &str) -> Result<Vec<(u64, [f64; 2])>, BagError> {
    let unicycle = |t: &Twist| [t.linear.x, t.angular.z];
    if bag.expect_type(topic, &[TwistStamped::TYPE, Twist::TYPE])? == TwistStamped::TYPE {
        let msgs = bag.read::<TwistStamped>(topic)?;
        Ok(msgs.iter().map(|(_, m)| (m.header.stamp.nanos(), unicycle(&m.twist))).collect())
    } else {
        let msgs = bag.read::<Twist>(topic)?;
        Ok(msgs.iter().map(|(t, m)| (*t, unicycle(m))).collect())
    }
}
