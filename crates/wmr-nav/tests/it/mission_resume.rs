//! A scan stop the robot recovers from: a wall dropped across the hallway just ahead of the
//! moving robot, at the edge of what its scan stop watches, stops it with the
//! scan's "collision imminent"; at rest it replans from its estimate, the other way round the
//! floor's ring of hallways, and sets out again. With `[mission] safety_resumes = 0` the same
//! stop ends the mission, short of the goal and without touching the wall.

use wmr_nav::config::Config;
use wmr_nav::mission::{Event, MissionBuilder, MissionResult, Shape, Site, StopReason};

/// The floor's cells are 0.4 m; the south hallway's free rows span y = 3.2 to 5.2 m.
const CELL: f64 = 0.4;
const SOUTH_HALL_Y: (f64, f64) = (3.2, 5.2);

/// Runs the floor mission and, once the robot drives east along the south hallway at speed,
/// fills the next cell column whose edge lies up to 2 cm beyond the distance the robot's scan stop
/// watches at its true speed (its stopping-distance model before it has learnt anything: the
/// look-ahead plus a scan period of travel, then braking at `braking_decel_mps2`), so that one
/// of the next scans, 0.1 s apart, finds it inside. True pose and speed are the test's: it places
/// the world's obstacle, and the robot learns of it only through its scans. Returns the result,
/// the events and the gap between disc and wall when it was dropped.
fn run_with_wall(resumes: u32) -> (MissionResult, Vec<Event>, f64) {
    let mut config = Config::default();
    config.mission.safety_resumes = resumes;
    let radius = config.robot.radius_m;
    let q = &config.mission;
    let reaction = q.collision_lookahead_s + 1.0 / config.sensor.rate_hz;
    let decel = q.braking_decel_mps2;
    let m = MissionBuilder::new(&config, Site::floor()).build().unwrap();
    let mut run = m.start().unwrap();
    let mut events = Vec::new();
    let mut gap = None;
    while !run.is_finished() {
        if gap.is_none() {
            if let Some(r) = run.log().records.last() {
                let (x, y, heading) = (r.pose.x, r.pose.y, r.pose.theta);
                let eastward = heading.cos() > 0.99 && r.vel[0] > 0.25;
                let in_hall = y > SOUTH_HALL_Y.0 && y < SOUTH_HALL_Y.1 && x > 10.0 && x < 18.0;
                let v = r.vel[0];
                let watched = v * reaction + v * v / (2.0 * decel);
                let edge = ((x + radius + watched) / CELL).ceil() * CELL;
                let g = edge - (x + radius);
                if eastward && in_hall && (watched..watched + 0.02).contains(&g) {
                    let (y0, y1) = (SOUTH_HALL_Y.0 - 0.3, SOUTH_HALL_Y.1 + 0.3);
                    let wall = Shape::Rect { x0: edge + 0.05, y0, x1: edge + 0.35, y1 };
                    assert!(run.add_obstacle(wall).unwrap() > 0);
                    gap = Some(g);
                }
            }
        }
        events.extend(run.step().unwrap());
    }
    let gap = gap.expect("the robot drove east along the south hallway");
    (run.into_result().unwrap(), events, gap)
}

fn scan_stops(events: &[Event]) -> usize {
    let imminent = |r: &StopReason| matches!(r, StopReason::CollisionImminent { .. });
    events
        .iter()
        .filter(|e| matches!(e, Event::SafetyStop { reason, .. } if imminent(reason)))
        .count()
}

#[test]
fn after_a_scan_stop_the_robot_replans_and_reaches_the_goal_the_other_way() {
    let (r, events, gap) = run_with_wall(3);
    assert!(scan_stops(&events) >= 1, "the wall {gap:.2} m ahead stops the robot");
    let resumed = events.iter().filter(|e| matches!(e, Event::Resumed { .. })).count();
    assert!(resumed >= 1, "it sets out again");
    assert!(resumed <= 3, "at most safety_resumes times: {resumed}");
    assert!(r.reached_goal, "{}", r.reason);
    assert_eq!(r.reason, StopReason::ReachedGoal);
    assert_eq!(r.collisions, 0, "it stopped before the wall and went round");
}

#[test]
fn without_resumes_the_scan_stop_ends_the_mission_before_the_wall() {
    let (r, events, gap) = run_with_wall(0);
    assert_eq!(scan_stops(&events), 1, "the wall {gap:.2} m ahead stops the robot");
    assert!(!events.iter().any(|e| matches!(e, Event::Resumed { .. })));
    assert!(matches!(r.reason, StopReason::CollisionImminent { .. }), "{}", r.reason);
    assert_eq!(r.summary().stop_reason, "safety_stop");
    assert!(!r.reached_goal);
    let stop_t = events.iter().find_map(|e| match e {
        Event::SafetyStop { t, .. } => Some(*t),
        _ => None,
    });
    assert_eq!(r.collisions, 0, "the stop at {stop_t:?} comes in time ({gap:.2} m)");
}
