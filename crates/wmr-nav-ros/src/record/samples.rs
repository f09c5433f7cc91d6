//! The topics written once per controller sample, from the log's [`SampleRecord`]: the
//! odometry estimate, the ground truth, the command, the transforms, the reference pose, the
//! tracking error and the adaptive parameters.

use crate::bag::{BagWriter, Qos, Topic};
use crate::error::BagError;
use crate::frames::{OdomFrame, BASE_LINK, MAP, ODOM};
use crate::msg::builtin::{nanos_of_seconds, Time};
use crate::msg::*;
use crate::topics;
use wmr_nav::sim::SampleRecord;

/// Labels of the adaptive parameters, in the order of [`SampleRecord::adaptive`].
pub const ADAPTIVE_LABEL: &str = "a11,a12,a21,a22,b11,b12,b21,b22";

/// The per-sample topics of a bag.
#[derive(Debug, Clone, Copy)]
pub struct SampleTopics {
    odom: Topic<Odometry>,
    truth: Topic<Odometry>,
    cmd: Topic<TwistStamped>,
    tf: Topic<TfMessage>,
    reference: Topic<PoseStamped>,
    error: Topic<Vector3Stamped>,
    adaptive: Topic<Float64MultiArray>,
}

impl SampleTopics {
    /// Adds the topics to `w`.
    ///
    /// # Errors
    /// Those of [`BagWriter::add_topic`].
    pub fn add(w: &mut BagWriter) -> Result<Self, BagError> {
        let q = Qos::default();
        Ok(Self {
            odom: w.add_topic(topics::ODOM, q)?,
            truth: w.add_topic(topics::GROUND_TRUTH, q)?,
            cmd: w.add_topic(topics::CMD_VEL, q)?,
            tf: w.add_topic(topics::TF, Qos { depth: 100, ..q })?,
            reference: w.add_topic(topics::REFERENCE_POSE, q)?,
            error: w.add_topic(topics::TRACKING_ERROR, q)?,
            adaptive: w.add_topic(topics::ADAPTIVE_PARAMS, q)?,
        })
    }

    /// Writes the messages of one sample, stamped with its time.
    ///
    /// # Errors
    /// Those of [`BagWriter::write`].
    pub fn write(
        &self,
        w: &mut BagWriter,
        r: &SampleRecord,
        frames: &OdomFrame,
    ) -> Result<(), BagError> {
        let ns = nanos_of_seconds(r.t);
        let stamp = Time::from_nanos(ns);
        w.write(self.odom, ns, &odometry(stamp, r.est_pose, r.meas_vel))?;
        w.write(self.truth, ns, &odometry(stamp, r.pose, r.vel))?;
        let twist = Twist::unicycle(r.v_d[0], r.v_d[1]);
        w.write(self.cmd, ns, &TwistStamped { header: Header::new(stamp, BASE_LINK), twist })?;
        let tf = |parent: &str, child: &str, p| TransformStamped {
            header: Header::new(stamp, parent),
            child_frame_id: child.into(),
            transform: Transform::planar(p),
        };
        let transforms = vec![
            tf(MAP, ODOM, frames.map_to_odom()),
            tf(ODOM, BASE_LINK, frames.odom_pose(r.est_pose)),
        ];
        w.write(self.tf, ns, &TfMessage { transforms })?;
        let pose = Pose::planar(r.ref_pose);
        w.write(self.reference, ns, &PoseStamped { header: Header::new(stamp, MAP), pose })?;
        let [x, y, z] = r.posture_error;
        let vector = Vector3 { x, y, z };
        w.write(self.error, ns, &Vector3Stamped { header: Header::new(stamp, BASE_LINK), vector })?;
        if let Some(a) = r.adaptive {
            w.write(self.adaptive, ns, &Float64MultiArray::vector(ADAPTIVE_LABEL, a.to_vec()))?;
        }
        Ok(())
    }
}

/// An odometry message: `pose` in `map`, velocities `[v, omega]` in `base_link`.
pub fn odometry(stamp: Time, pose: wmr_nav::geom::Pose, vel: [f64; 2]) -> Odometry {
    Odometry {
        header: Header::new(stamp, MAP),
        child_frame_id: BASE_LINK.into(),
        pose: PoseWithCovariance { pose: Pose::planar(pose), covariance: [0.0; 36] },
        twist: TwistWithCovariance {
            twist: Twist::unicycle(vel[0], vel[1]),
            covariance: [0.0; 36],
        },
    }
}
