//! The stop test that sizes the scan stop: on the built-in floor's south hallway a wall is
//! dropped across the way of the moving robot just beyond the distance its safety rule watches
//! (its stopping-distance model at its true speed), for every controller, under the `all` plant
//! with its payload on from the start (the heaviest robot the scenarios have) and at two cruise
//! speeds (the controllers drive up to 0.6 m/s when they catch up with their reference). The
//! rule must stop it short of the wall every time, and the model must bound the stopping
//! distance measured. The slowest deceleration measured here, about 0.235 m/s^2 (tsk from
//! 0.59 m/s: 0.91 m after the stop decision), sizes `[mission] braking_decel_mps2`. True pose and speed are the
//! test's, to place the world's wall; the robot learns of the wall only through its scans.

use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::mission::{Event, MissionBuilder, Shape, Site, StopReason};
use wmr_nav::sim::Scenario;

/// The floor's cells are 0.4 m; the south hallway's free rows span y = 3.2 to 5.2 m.
const CELL: f64 = 0.4;
const SOUTH_HALL_Y: (f64, f64) = (3.2, 5.2);

/// What one stop test measured.
#[derive(Debug)]
struct StopTest {
    /// Gap between the disc and the wall's cell column when it was dropped, m (the wall's face
    /// is 5 cm beyond).
    gap: f64,
    /// True distance from the pose where the wall was dropped to the farthest point reached, m.
    from_drop: f64,
    /// True distance from the pose of the scan stop to the farthest point before rest, m.
    stop_distance: f64,
    /// True speed at the scan stop, m/s.
    v_stop: f64,
    /// Time of the scan stop, if one came.
    scan_stop: Option<f64>,
    collisions: u32,
}

/// The robot's model of its stopping distance at speed `v`, from the configuration (the model
/// of `mission::braking` before it has learnt anything).
fn watched(config: &Config, v: f64, scan_period_s: f64) -> f64 {
    let q = &config.mission;
    v * (q.collision_lookahead_s + scan_period_s) + v * v / (2.0 * q.braking_decel_mps2)
}

fn stop_test(controller: ControllerKind, speed: f64) -> StopTest {
    let mut config = Config::default();
    config.mission.safety_resumes = 0;
    config.mission.controller = controller;
    config.mission.scenario = Scenario::All;
    config.scenario.payload_at = 0.0;
    config.trajectory.speed_mps = Some(speed);
    let radius = config.robot.radius_m;
    let period = 1.0 / config.sensor.rate_hz;
    let m = MissionBuilder::new(&config, Site::floor()).build().unwrap();
    let mut run = m.start().unwrap();
    let mut dropped: Option<([f64; 2], f64)> = None;
    let mut from_drop = 0.0_f64;
    let mut scan_stop = None;
    let mut stop_at: Option<[f64; 2]> = None;
    let mut stop_distance = 0.0_f64;
    let mut v_stop = 0.0;
    while !run.is_finished() {
        if let Some(r) = run.log().records.last() {
            let (x, y, v) = (r.pose.x, r.pose.y, r.vel[0]);
            if dropped.is_none() {
                let eastward = r.pose.theta.cos() > 0.99 && v > 0.8 * speed;
                let in_hall = y > SOUTH_HALL_Y.0 && y < SOUTH_HALL_Y.1 && x > 10.0 && x < 18.0;
                let w = watched(&config, v, period);
                let edge = ((x + radius + w) / CELL).ceil() * CELL;
                let g = edge - (x + radius);
                if eastward && in_hall && (w..w + 0.02).contains(&g) {
                    let (y0, y1) = (SOUTH_HALL_Y.0 - 0.3, SOUTH_HALL_Y.1 + 0.3);
                    let wall = Shape::Rect { x0: edge + 0.05, y0, x1: edge + 0.35, y1 };
                    assert!(run.add_obstacle(wall).unwrap() > 0);
                    dropped = Some(([x, y], g));
                }
            }
            if let Some((d, _)) = dropped {
                from_drop = from_drop.max(((x - d[0]).powi(2) + (y - d[1]).powi(2)).sqrt());
            }
            if let Some(s) = stop_at {
                stop_distance = stop_distance.max(((x - s[0]).powi(2) + (y - s[1]).powi(2)).sqrt());
            }
        }
        for e in run.step().unwrap() {
            if let Event::SafetyStop { t, reason: StopReason::CollisionImminent { .. } } = e {
                scan_stop.get_or_insert(t);
                let r = run.log().records.last().unwrap();
                stop_at.get_or_insert([r.pose.x, r.pose.y]);
                v_stop = r.vel[0];
            }
        }
    }
    let (_, gap) = dropped.expect("the robot drove east along the south hallway");
    let r = run.into_result().unwrap();
    StopTest { gap, from_drop, stop_distance, v_stop, scan_stop, collisions: r.collisions }
}

#[test]
fn the_loaded_robot_stops_short_of_a_wall_at_the_edge_of_what_it_watches() {
    let mut failed = Vec::new();
    for speed in [0.3, 0.45, 0.6] {
        for c in ControllerKind::ALL {
            let s = stop_test(c, speed);
            println!("{c:?} at {speed} m/s: {s:?}");
            // The model bounds the stop it makes: the reaction travel and the braking at the
            // assumed deceleration from the speed at the stop (the scan period is detection
            // time, before the stop).
            let q = &Config::default().mission;
            let model = s.v_stop * q.collision_lookahead_s
                + s.v_stop * s.v_stop / (2.0 * q.braking_decel_mps2);
            let short = s.from_drop < s.gap + 0.05;
            if s.scan_stop.is_none() || s.collisions > 0 || !short || s.stop_distance > model {
                failed.push(format!("{c:?} at {speed} m/s: {s:?}"));
            }
        }
    }
    assert!(failed.is_empty(), "{failed:#?}");
}
