//! Safety in a mission: counting collisions with the world, and stopping when a collision is
//! imminent or the tracking error is too large.

use super::collision::{clearance, disc_collides};
use super::events::{Event, StopReason};
use super::state::{MissionRun, Stop};
use crate::geom::Pose;

impl MissionRun {
    /// Counts a collision when the robot's disc starts to overlap an obstacle; stops the robot
    /// (holding its estimated pose) when its disc, moved ahead along its heading, would overlap
    /// one, or when the tracking error `err` exceeds the limit. `t` is the sample's start time.
    pub(super) fn check_safety(&mut self, t: f64, truth: Pose, err: f64, events: &mut Vec<Event>) {
        let radius = self.m.track.robot.radius_m;
        let pos = truth.position();
        let touching = disc_collides(&self.world, pos, radius);
        if touching && !self.in_contact {
            self.tally.collisions += 1;
            events.push(Event::Collision { t, at: pos });
        }
        self.in_contact = touching;
        let v = self.sim.true_state().v;
        let p = &self.m.params;
        if self.stopped.is_none() && v > 0.0 && !touching {
            let ahead = [
                pos[0] + truth.theta.cos() * v * p.collision_lookahead_s,
                pos[1] + truth.theta.sin() * v * p.collision_lookahead_s,
            ];
            if clearance(&self.world, ahead, radius) < radius {
                self.stop(StopReason::CollisionImminent { t }, t, events);
            }
        }
        let limit_m = self.m.params.max_tracking_error_m;
        if self.stopped.is_none() && err > limit_m {
            self.stop(StopReason::TrackingError { t, error_m: err, limit_m }, t, events);
        }
    }

    /// Stops the robot at its current estimate.
    fn stop(&mut self, reason: StopReason, t: f64, events: &mut Vec<Event>) {
        self.stopped = Some(Stop { reason, t, hold: self.sim.estimate() });
        events.push(Event::SafetyStop { t, reason });
    }
}
