//! Position fixes, simulated on the world's side: the odometry is reset to the true pose when the
//! robot comes near a known point (Example 2: a marker there lets the robot know where it is),
//! or, where no known points are given, every so many metres travelled.

use super::params::LocalizationParams;
use crate::geom::distance;

/// Which known points can give a fix, and the periodic fixes so far.
#[derive(Debug, Clone)]
pub(super) struct FixSource {
    known_points: Vec<[f64; 2]>,
    /// A point gives one fix, then another only after the robot has been far from it.
    armed: Vec<bool>,
    /// Spacing of the periodic fixes, m, when there are no known points.
    periodic: Option<f64>,
    travelled_at_fix: f64,
    fixes: Vec<[f64; 2]>,
    radius: f64,
    rearm_radius: f64,
}

impl FixSource {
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

    /// Where a fix is taken now, if one is: the robot (true position `pos`, `travelled` metres
    /// so far) is within the correction radius of an armed known point (the point is returned),
    /// or has travelled the periodic spacing since the last fix (its position is returned).
    pub(super) fn due(&mut self, pos: [f64; 2], travelled: f64) -> Option<[f64; 2]> {
        let mut at = None;
        for (kp, armed) in self.known_points.iter().zip(&mut self.armed) {
            let d = distance(pos, *kp);
            if *armed && d < self.radius && at.is_none() {
                at = Some(*kp);
                *armed = false;
            } else if d > self.rearm_radius {
                *armed = true;
            }
        }
        if let Some(spacing) = self.periodic {
            if travelled - self.travelled_at_fix >= spacing {
                self.fixes.push(pos);
                self.travelled_at_fix = travelled;
                at = at.or(Some(pos));
            }
        }
        at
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
