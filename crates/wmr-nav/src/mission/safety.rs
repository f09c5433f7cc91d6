//! Safety on the robot's side: it stops (braking to rest where it is) when its bumper is
//! pressed, when its latest scan shows an obstacle in the area its disc sweeps before it can stop
//! (along the arcs from its measured to its commanded curvature, forwards or backwards, for the
//! distance of its braking model, `mission::braking`; backwards also its map, where a
//! forward-looking scanner is blind), or when its estimate strays too far from the reference. After a scan stop
//! it sets out again once at rest, on a new plan from its estimate (a bounded number of times:
//! `[mission] safety_resumes`).

use super::collision::disc_collides;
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
        let [v, omega] = p.velocity;
        if let Some(stop) = &self.stopped {
            // A touch while braking for a scan stop makes it a bumper stop, which ends the
            // mission: the robot does not resume from a contact.
            if stop.is_scan_stop() && p.bumper {
                self.stop(p, StopReason::Bumper { t }, events);
            } else {
                self.braking.observe(p.estimate, self.at_rest(p));
            }
            return;
        }
        if p.bumper {
            return self.stop(p, StopReason::Bumper { t }, events);
        }
        // The distance it covers before it can stop, along the arc of its measured motion,
        // forwards or backwards: from its measured speed, or from the speed it last commanded
        // where that is higher (its speed is still rising towards it).
        let [cmd, cmd_omega] = p.command;
        let speed = if cmd * v >= 0.0 { v.abs().max(cmd.abs()) } else { v.abs() };
        let ahead = self.braking.distance(speed);
        if v != 0.0 {
            // Its turn rate lags the command as its speed does: the arcs from the measured
            // curvature to the commanded one (five of them; one where the two agree) bound
            // where it goes.
            let measured = omega / v;
            let commanded =
                if cmd * v > 0.0 && cmd.abs() > 1e-3 { cmd_omega / cmd } else { measured };
            let arcs = if commanded == measured { 1 } else { 5 };
            let hit = (0..arcs).any(|i| {
                let f = if arcs == 1 { 0.0 } else { f64::from(i) / f64::from(arcs - 1) };
                let kappa = measured + (commanded - measured) * f;
                self.obstacle_on_arc(p, kappa, ahead, v < 0.0)
            });
            if hit {
                self.braking.stop_started(p.estimate, speed);
                return self.stop(p, StopReason::CollisionImminent { t }, events);
            }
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
        let (at_rest, scan_stop) = (self.at_rest(p), stop.is_scan_stop());
        // At the goal the mission ends instead (see `end`).
        let at_goal = self.goal_distance_m(p) <= q.goal_tolerance_m;
        if self.since_resume_m >= q.resume_progress_m {
            self.resumes_in_row = 0;
        }
        if !(scan_stop && at_rest && !at_goal && self.resumes_in_row < q.safety_resumes) {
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
        self.resumes_in_row += 1;
        self.since_resume_m = 0.0;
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

    /// True if an obstacle lies inside the area the robot's disc sweeps as its centre drives
    /// `ahead` metres along the arc of curvature `kappa` (robot frame: from (0, 0) heading along
    /// +x, or along -x when `backwards`, with `kappa = omega / v` either way): a return of the
    /// latest scan, or, backwards, where a forward-looking scanner may not see, an occupied or
    /// unknown cell of the robot's map drawn through its estimate (unless its disc already
    /// overlaps one where it stands, which its map cannot then tell from drift).
    fn obstacle_on_arc(&self, p: &Perception, kappa: f64, ahead: f64, backwards: bool) -> bool {
        let max = self.sensor.params().range_m;
        let r = self.brief.radius_m;
        let sign = if backwards { -1.0 } else { 1.0 };
        let in_scan = self.last_scan.iter().filter(|b| b.range < max * (1.0 - 1e-9)).any(|b| {
            let (s, c) = b.bearing.sin_cos();
            let q = [sign * b.range * c, b.range * s];
            b.range < ahead + r && distance_to_arc(q, kappa, ahead) < r
        });
        if in_scan || !backwards {
            return in_scan;
        }
        let e = p.estimate;
        let on_map = |s: f64| {
            // The arc's point at length s (mirrored for backwards), in the world.
            let (x, y) = if kappa.abs() < 1e-9 {
                (s, 0.0)
            } else {
                ((kappa * s).sin() / kappa, (1.0 - (kappa * s).cos()) / kappa)
            };
            let (sn, cs) = e.theta.sin_cos();
            let (x, y) = (-x, y);
            disc_collides(&self.belief, [e.x + cs * x - sn * y, e.y + sn * x + cs * y], r)
        };
        if on_map(0.0) {
            return false;
        }
        let step = 0.5 * self.belief.resolution();
        let n = (ahead / step).ceil().max(1.0) as usize;
        (1..=n).any(|i| on_map(ahead * i as f64 / n as f64))
    }

    /// Stops the robot: it brakes to rest where it is.
    pub(super) fn stop(&mut self, p: &Perception, reason: StopReason, events: &mut Vec<Event>) {
        self.stopped = Some(Stop { reason, t: p.t });
        events.push(Event::SafetyStop { t: p.t, reason });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;
    use crate::geom::Pose;
    use crate::mission::{MissionBuilder, Site};
    use crate::sense::Reading;

    /// The built-in floor's south hallway: free rows from y = 3.2 to 5.2 m, walls of the map
    /// below and above.
    fn floor_run() -> super::super::MissionRun {
        let m = MissionBuilder::new(&Config::default(), Site::floor()).build().unwrap();
        m.start().unwrap()
    }

    /// A perception at `estimate` moving at `velocity` (also commanded), with `scan`.
    fn at(estimate: Pose, velocity: [f64; 2], scan: Vec<Reading>) -> Perception {
        Perception {
            t: 1.0,
            estimate,
            velocity,
            command: velocity,
            scan: Some(scan),
            bumper: false,
            fixed: false,
        }
    }

    fn decide_safety(nav: &mut Navigator, p: &Perception) -> Vec<Event> {
        nav.last_scan.clone_from(p.scan.as_ref().unwrap());
        let reference = RefState { t: p.t, x: p.estimate.x, y: p.estimate.y, ..Default::default() };
        let mut events = Vec::new();
        nav.check_safety(p, &reference, &mut events);
        events
    }

    fn scan_stopped(events: &[Event]) -> bool {
        events.iter().any(|e| {
            matches!(e, Event::SafetyStop { reason: StopReason::CollisionImminent { .. }, .. })
        })
    }

    /// Facing north 0.1 m from the hallway's south wall, with nothing in the (forward) scan.
    const NEAR_SOUTH_WALL: Pose = Pose { x: 14.0, y: 3.55, theta: std::f64::consts::FRAC_PI_2 };

    #[test]
    fn reversing_towards_a_wall_of_its_map_stops_the_robot() {
        let mut run = floor_run();
        let nav = run.navigator_mut();
        // 0.2 m/s backwards: 0.2 (0.3 + 0.1) + 0.04 / 0.4 = 0.18 m to stop, the wall 0.1 m away.
        let events = decide_safety(nav, &at(NEAR_SOUTH_WALL, [-0.2, 0.0], Vec::new()));
        assert!(scan_stopped(&events), "{events:?}");
    }

    #[test]
    fn driving_away_from_the_wall_or_reversing_with_room_does_not() {
        let mut run = floor_run();
        let nav = run.navigator_mut();
        assert!(decide_safety(nav, &at(NEAR_SOUTH_WALL, [0.2, 0.0], Vec::new())).is_empty());
        // 0.75 m of clearance behind it.
        let roomy = Pose { y: 4.2, ..NEAR_SOUTH_WALL };
        assert!(decide_safety(nav, &at(roomy, [-0.2, 0.0], Vec::new())).is_empty());
    }

    #[test]
    fn the_stop_watches_the_commanded_speed_while_the_robot_is_still_speeding_up() {
        let mut run = floor_run();
        let nav = run.navigator_mut();
        // A return 0.6 m ahead: at the measured 0.2 m/s the robot stops within 0.18 m (disc edge
        // at 0.43 m); at the commanded 0.45 m/s it needs 0.18 + 0.51 = 0.69 m.
        let wall_ahead = vec![Reading { bearing: 0.0, range: 0.6 }];
        let mid = Pose { y: 4.2, ..NEAR_SOUTH_WALL };
        let slow = at(mid, [0.2, 0.0], wall_ahead.clone());
        assert!(decide_safety(nav, &slow).is_empty());
        let rising = Perception { command: [0.45, 0.0], ..slow };
        assert!(scan_stopped(&decide_safety(nav, &rising)));
    }

    #[test]
    fn a_touch_while_braking_for_a_scan_stop_makes_it_a_bumper_stop() {
        let mut run = floor_run();
        let nav = run.navigator_mut();
        let mid = Pose { y: 4.2, ..NEAR_SOUTH_WALL };
        let p = at(mid, [0.3, 0.0], vec![Reading { bearing: 0.0, range: 0.5 }]);
        assert!(scan_stopped(&decide_safety(nav, &p)));
        let touch = Perception { bumper: true, velocity: [0.1, 0.0], ..p };
        let events = decide_safety(nav, &touch);
        let bumper =
            |e: &Event| matches!(e, Event::SafetyStop { reason: StopReason::Bumper { .. }, .. });
        assert!(events.iter().any(bumper), "{events:?}");
        assert!(matches!(nav.stopped.as_ref().unwrap().reason, StopReason::Bumper { .. }));
        // A bumper stop ends the mission once at rest: no resume.
        let rest = Perception { bumper: false, velocity: [0.0; 2], command: [0.0; 2], ..touch };
        let mut events = Vec::new();
        nav.resume_after_stop(&rest, &mut events).unwrap();
        assert!(events.is_empty(), "{events:?}");
        assert!(matches!(nav.end_condition(&rest), Some(StopReason::Bumper { .. })));
    }

    #[test]
    fn a_scan_stop_at_the_goal_ends_the_mission_there() {
        let mut run = floor_run();
        let nav = run.navigator_mut();
        let [gx, gy] = crate::map::floor::FLOOR_GOAL;
        let near_goal = Pose { x: gx - 0.1, y: gy, theta: 0.0 };
        let p = at(near_goal, [0.2, 0.0], vec![Reading { bearing: 0.0, range: 0.4 }]);
        assert!(scan_stopped(&decide_safety(nav, &p)));
        let rest = Perception { velocity: [0.0; 2], command: [0.0; 2], ..p };
        let mut events = Vec::new();
        nav.resume_after_stop(&rest, &mut events).unwrap();
        assert!(events.is_empty(), "no resume at the goal: {events:?}");
        assert_eq!(nav.end_condition(&rest), Some(StopReason::ReachedGoal));
        // Away from the goal the same stop is a scan stop the robot resumes from.
        let mut run = floor_run();
        let nav = run.navigator_mut();
        let mid = Pose { y: 4.2, ..NEAR_SOUTH_WALL };
        let p = at(mid, [0.2, 0.0], vec![Reading { bearing: 0.0, range: 0.4 }]);
        assert!(scan_stopped(&decide_safety(nav, &p)));
        let rest = Perception { velocity: [0.0; 2], command: [0.0; 2], ..p };
        let mut events = Vec::new();
        nav.resume_after_stop(&rest, &mut events).unwrap();
        assert!(events.iter().any(|e| matches!(e, Event::Resumed { .. })), "{events:?}");
    }
}
