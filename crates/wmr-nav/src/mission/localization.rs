//! Localization in a mission: the odometry is corrected at known points (Example 2), or, where
//! none are given, every so many metres travelled.

use super::events::Event;
use super::params::LocalizationParams;
use super::state::MissionRun;
use crate::geom::{distance, Pose};

/// Which known points can correct the odometry, and the periodic fixes so far.
#[derive(Debug, Clone)]
pub(super) struct Localization {
    known_points: Vec<[f64; 2]>,
    /// A point corrects once, then again only after the robot has been far from it.
    armed: Vec<bool>,
    /// Spacing of the periodic fixes, m, when there are no known points.
    periodic: Option<f64>,
    travelled_at_fix: f64,
    fixes: Vec<[f64; 2]>,
    radius: f64,
    rearm_radius: f64,
}

impl Localization {
    pub(super) fn new(p: &LocalizationParams) -> Self {
        let known_points = p.known_points.clone().unwrap_or_default();
        let periodic =
            (known_points.is_empty() && p.auto_spacing_m > 0.0).then_some(p.auto_spacing_m);
        Self {
            armed: vec![true; known_points.len()],
            known_points,
            periodic,
            travelled_at_fix: 0.0,
            fixes: Vec::new(),
            radius: p.correction_radius_m,
            rearm_radius: p.rearm_factor * p.correction_radius_m,
        }
    }

    /// The known points in force, or where the periodic fixes happened.
    pub(super) fn points_in_force(&self) -> Vec<[f64; 2]> {
        if self.periodic.is_some() {
            self.fixes.clone()
        } else {
            self.known_points.clone()
        }
    }
}

impl MissionRun {
    /// Corrects the odometry when the robot (true position `pos`) comes near a known point, or
    /// has travelled the periodic spacing since the last fix. The estimate was last updated at
    /// the start of this sample, from the encoders read then; the next read adds the motion
    /// since, so the correction is the true pose of that moment.
    pub(super) fn localize(&mut self, pos: [f64; 2], events: &mut Vec<Event>) {
        let fix_pose = self.log.records.last().map_or_else(|| self.sim.true_pose(), |r| r.pose);
        for i in 0..self.loc.known_points.len() {
            let kp = self.loc.known_points[i];
            let d = distance(pos, kp);
            if self.loc.armed[i] && d < self.loc.radius {
                self.correct(fix_pose, kp, events);
                self.loc.armed[i] = false;
            } else if d > self.loc.rearm_radius {
                self.loc.armed[i] = true;
            }
        }
        if let Some(spacing) = self.loc.periodic {
            if self.tally.distance_m - self.loc.travelled_at_fix >= spacing {
                self.correct(fix_pose, pos, events);
                self.loc.fixes.push(pos);
                self.loc.travelled_at_fix = self.tally.distance_m;
            }
        }
    }

    /// Resets the odometry to `pose`, a fix taken at `at`.
    fn correct(&mut self, pose: Pose, at: [f64; 2], events: &mut Vec<Event>) {
        let before = self.sim.estimate();
        self.sim.odometry_mut().correct(pose);
        let t = self.sim.time();
        self.tally.corrections.push((t, at));
        events.push(Event::OdometryCorrected { t, at, before, after: self.sim.estimate() });
    }
}
