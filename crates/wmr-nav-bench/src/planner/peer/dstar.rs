//! `rust_robotics_planning`'s D* Lite replaying one of our replanning runs.

use super::super::replay::Event;
use std::time::Instant;
use wmr_nav::cost::CostMap;

/// Replays `events` (a run towards `g` that started from the knowledge `known`) with the peer:
/// for each plan, the obstacles found there are added and the peer plans from the robot's cell;
/// `emit` gets the plan's index, its time in s and the cost of the peer's path (Euclidean steps;
/// `None`: no path). Stops at the first error of `emit`.
pub(crate) fn replay<E>(
    known: &CostMap,
    g: usize,
    events: &[Event],
    mut emit: impl FnMut(usize, f64, Option<f64>) -> Result<(), E>,
) -> Result<(), E> {
    // Obstacles are given as coordinates; a wall around the map fixes its extent.
    let (w, h) = (known.width() as i32, known.height() as i32);
    let (mut ox, mut oy) = (Vec::new(), Vec::new());
    for x in -1..=w {
        for y in [-1, h] {
            ox.push(x);
            oy.push(y);
        }
    }
    for y in 0..h {
        for x in [-1, w] {
            ox.push(x);
            oy.push(y);
        }
    }
    for i in (0..known.len()).filter(|&i| known.is_blocked(i)) {
        let (x, y) = known.coords(i);
        ox.push(x as i32);
        oy.push(y as i32);
    }
    let mut peer = rust_robotics_planning::d_star_lite::DStarLite::new(&ox, &oy);
    let (gx, gy) = known.coords(g);
    for (i, ev) in events.iter().enumerate() {
        let t = Instant::now();
        for &b in &ev.blocked {
            let (x, y) = known.coords(b);
            peer.add_obstacle(x as i32, y as i32);
        }
        let (rx, ry) = known.coords(ev.robot);
        let p = peer.plan_xy(rx as i32, ry as i32, gx as i32, gy as i32);
        let dt = t.elapsed().as_secs_f64();
        let cost = p.map(|p| {
            p.windows(2)
                .map(|w| (((w[0].0 - w[1].0).pow(2) + (w[0].1 - w[1].1).pow(2)) as f64).sqrt())
                .sum::<f64>()
        });
        emit(i, dt, cost)?;
    }
    Ok(())
}
