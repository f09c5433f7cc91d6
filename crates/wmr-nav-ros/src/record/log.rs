//! [`record_log`]: a tracking run (`wmr-nav track`) as a bag.

use super::{paths::path, samples::SampleTopics, write_tf_static};
use crate::bag::{BagSummary, BagWriter, Qos};
use crate::error::BagError;
use crate::frames::OdomFrame;
use crate::msg::{builtin::Time, Path};
use crate::topics;
use std::path::Path as FsPath;
use wmr_nav::geom::distance;
use wmr_nav::sim::Log;

/// Reference points closer than this to the last one kept are left out of `/reference`, m.
const REFERENCE_SPACING_M: f64 = 0.05;

/// Writes the bag `dir` of a tracking run: `/reference` (the reference positions of the whole
/// log, once, at time zero), `/tf_static`, and per sample `/odom`, `/ground_truth`, `/cmd_vel`,
/// `/tf`, `/reference_pose`, `/tracking_error` and `/adaptive_params` (TSK only). A tracking run
/// has no corrections: `map -> odom` stays the identity.
///
/// # Errors
/// Those of [`BagWriter`].
pub fn record_log(dir: impl AsRef<FsPath>, log: &Log) -> Result<BagSummary, BagError> {
    let mut w = BagWriter::create(dir)?;
    write_tf_static(&mut w)?;
    let reference = w.add_topic::<Path>(topics::REFERENCE, Qos::latched())?;
    let mut points: Vec<[f64; 2]> = Vec::new();
    for r in &log.records {
        let p = r.ref_pose.position();
        if points.last().is_none_or(|l| distance(*l, p) >= REFERENCE_SPACING_M) {
            points.push(p);
        }
    }
    w.write(reference, 0, &path(&points, Time::default()))?;
    let samples = SampleTopics::add(&mut w)?;
    let frames = OdomFrame::default();
    for r in &log.records {
        samples.write(&mut w, r, &frames)?;
    }
    w.finish()
}
