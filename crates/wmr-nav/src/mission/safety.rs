//! Safety on the robot's side: it stops (holding its estimated pose) when its bumper is pressed,
//! when its latest scan shows an obstacle in the area its disc sweeps before it can stop (along
//! the arc of its measured speed and turn rate, for the look-ahead plus its braking distance at
//! its acceleration limit), or when its estimate strays too far from the reference. After a scan
//! stop it sets out again once at rest, on a new plan from its estimate (a bounded number of
//! times: `[mission] safety_resumes`).

use super::events::{Event, StopReason};
use super::navigator::{Navigator, Stop};
use super::perception::Perception;
use super::result::PlannedPath;
use super::MissionError;
use crate::geom::{distance, distance_to_arc};
use crate::traj::RefState;

impl Navigator {
    /// Stops the robot if `p` calls for it (see the module docs); `reference` is the reference at
    /// `p.t`.
    pub(super) fn check_safety(
        &mut self,
        p: &Perception,
        reference: &RefState,
        events: &mut Vec<Event>,
    ) {
        let t = p.t;
        if let Some(stop) = &self.stopped {
            // A touch while braking for a scan stop makes it a bumper stop, which ends the
            // mission: the robot does not resume from a contact.
            let scan_stop = matches!(stop.reason, StopReason::CollisionImminent { .. });
            if scan_stop && p.bumper {
                self.stop(p, StopReason::Bumper { t }, events);
            }
            return;
        }
        if p.bumper {
            return self.stop(p, StopReason::Bumper { t }, events);
        }
        let [v, omega] = p.velocity;
        let lookahead = self.brief.params.collision_lookahead_s;
        // The distance it covers before the stop takes effect, plus the distance it needs to
        // brake at its own acceleration limit, along the arc of its measured motion.
        let ahead = v * lookahead + v * v / (2.0 * self.brief.limits.a_max);
        if v > 0.0 && self.scan_shows_obstacle_on(omega / v, ahead) {
            return self.stop(p, StopReason::CollisionImminent { t }, events);
        }
        let err = distance(reference.pose().position(), p.estimate.position());
        let limit_m = self.brief.params.max_tracking_error_m;
        if err > limit_m {
            self.stop(p, StopReason::TrackingError { t, error_m: err, limit_m }, events);
        }
    }

    /// After a scan stop, once the robot is at rest: draws the latest scan into its map, replans
    /// from its estimated cell and makes the trajectory from its estimate, at rest, the reference.
    /// Bumper and tracking-error stops, and scan stops beyond `safety_resumes`, end the mission
    /// (see [`super::end`]).
    ///
    /// # Errors
    /// A cost-layer, planner or trajectory error while replanning.
    pub(super) fn resume_after_stop(
        &mut self,
        p: &Perception,
        events: &mut Vec<Event>,
    ) -> Result<(), MissionError> {
        let q = &self.brief.params;
        let Some(stop) = &self.stopped else { return Ok(()) };
        let [v, omega] = p.velocity;
        let at_rest = v.abs() < q.rest_speed && omega.abs() < q.rest_speed;
        let scan_stop = matches!(stop.reason, StopReason::CollisionImminent { .. });
        if !(scan_stop && at_rest && self.resumes < q.safety_resumes) {
            return Ok(());
        }
        self.stopped = None;
        let t = p.t;
        let scan = Perception { scan: Some(self.last_scan.clone()), ..p.clone() };
        let exp0 = self.planner.stats().expansions;
        let t_up = std::time::Instant::now();
        self.register_scan(&scan, events)?;
        let ok = self.replan_from(p.estimate)?;
        let ms = t_up.elapsed().as_secs_f64() * 1e3;
        self.planning_ms.push(ms);
        let Some(path) = self.planner.path().filter(|_| ok) else {
            self.stop(p, StopReason::GoalUnreachable { t }, events);
            return Ok(());
        };
        self.resumes += 1;
        self.replans += 1;
        let planned = PlannedPath {
            t,
            points: super::replan::cell_centres(&self.brief.map, &path),
            cost: self.planner.cost(),
            planning_ms: ms,
            expansions: self.planner.stats().expansions - exp0,
        };
        self.paths.push(planned.clone());
        events.push(Event::Replanned { t, path: planned });
        events.push(Event::Resumed { t, count: self.resumes });
        // At rest by the mission's measure (below `rest_speed`): the trajectory starts from rest,
        // with a turn in place to the new path's heading, not from the residual creep, whose
        // moving start would carry the robot on along its old heading.
        self.set_active(path, t, p.estimate, [0.0, 0.0], events)
    }

    /// True if a return of the latest scan lies inside the area the robot's disc sweeps as its
    /// centre drives `ahead` metres along the arc of curvature `kappa` (robot frame: from (0, 0)
    /// heading along +x).
    fn scan_shows_obstacle_on(&self, kappa: f64, ahead: f64) -> bool {
        let max = self.sensor.params().range_m;
        let r = self.brief.radius_m;
        self.last_scan.iter().filter(|b| b.range < max * (1.0 - 1e-9)).any(|b| {
            let (s, c) = b.bearing.sin_cos();
            b.range < ahead + r && distance_to_arc([b.range * c, b.range * s], kappa, ahead) < r
        })
    }

    /// Stops the robot at its estimate.
    pub(super) fn stop(&mut self, p: &Perception, reason: StopReason, events: &mut Vec<Event>) {
        self.stopped = Some(Stop { reason, t: p.t, hold: p.estimate });
        events.push(Event::SafetyStop { t: p.t, reason });
    }
}
