//! When a mission ends: at the goal, when the trajectory has ended and the robot has settled
//! elsewhere, after a stop once the robot is at rest, or at the time limit.

use super::events::StopReason;
use super::state::MissionRun;
use crate::geom::distance;
use crate::traj::Trajectory;

impl MissionRun {
    /// Why the mission ends after this sample, if it does (`pos`: the robot's position).
    pub(super) fn end_condition(&mut self, pos: [f64; 2]) -> Option<StopReason> {
        let p = &self.m.params;
        let now = self.sim.time();
        let state = self.sim.true_state();
        let (v, omega) = (state.v, state.omega);
        let goal_distance_m = distance(pos, self.m.goal);
        let ended = self.active.as_ref().is_some_and(|a| now - a.t0 >= a.traj.duration());
        if self.stopped.is_none() && ended {
            if goal_distance_m <= p.goal_tolerance_m && v.abs() < p.goal_speed_mps {
                return Some(StopReason::ReachedGoal);
            }
            let since = *self.settle_since.get_or_insert(now);
            if now - since > p.settle_time_s {
                return Some(StopReason::TrajectoryEnded { goal_distance_m });
            }
        }
        if let Some(stop) = &self.stopped {
            let at_rest = v.abs() < p.rest_speed && omega.abs() < p.rest_speed;
            if at_rest || now - stop.t > p.stop_timeout_s {
                return Some(stop.reason);
            }
        }
        if now > self.max_time {
            return Some(StopReason::TimeLimit { limit_s: self.max_time, goal_distance_m });
        }
        None
    }
}
