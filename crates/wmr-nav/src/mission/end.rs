//! When a mission ends, decided on the robot's estimate: at the goal (the estimate within the
//! goal tolerance, at rest, also after a scan stop), when the trajectory has ended and the robot
//! has settled elsewhere, after a stop once the robot is at rest, or at the time limit.

use super::events::StopReason;
use super::navigator::Navigator;
use super::perception::Perception;
use crate::traj::Trajectory;

impl Navigator {
    /// Why the mission ends at `p`, if it does.
    pub(super) fn end_condition(&mut self, p: &Perception) -> Option<StopReason> {
        let q = &self.brief.params;
        let now = p.t;
        let v = p.velocity[0];
        let goal_distance_m = self.goal_distance_m(p);
        let ended = self.active.as_ref().is_some_and(|a| now - a.t0 >= a.traj.duration());
        if self.stopped.is_none() && ended {
            if goal_distance_m <= q.goal_tolerance_m && v.abs() < q.goal_speed_mps {
                return Some(StopReason::ReachedGoal);
            }
            let since = *self.settle_since.get_or_insert(now);
            if now - since > q.settle_time_s {
                return Some(StopReason::TrajectoryEnded { goal_distance_m });
            }
        }
        if let Some(stop) = &self.stopped {
            let at_rest = self.at_rest(p);
            // A scan stop at the goal: what the scan saw lies beyond it.
            if stop.is_scan_stop() && at_rest && goal_distance_m <= q.goal_tolerance_m {
                return Some(StopReason::ReachedGoal);
            }
            if at_rest || now - stop.t > q.stop_timeout_s {
                return Some(stop.reason);
            }
        }
        if now > self.max_time {
            return Some(StopReason::TimeLimit { limit_s: self.max_time, goal_distance_m });
        }
        None
    }
}
