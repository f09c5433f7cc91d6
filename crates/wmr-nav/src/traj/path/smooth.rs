//! The smooth path-to-trajectory method: shortcut, round, profile, sample.
//!
//! 1. **Polyline.** The start point, then the path; consecutive duplicates and collinear vertices
//!    removed.
//! 2. **Shortcut** (line of sight, greedy): from each kept vertex, go to a far later vertex
//!    (galloping search) whose straight segment keeps the robot's disc clear by `robot_radius_m +
//!    shortcut_margin_m`. A segment that the raw path itself cannot keep that clear (a narrow
//!    door in a coarse grid) is accepted if it is no worse than the raw path it replaces, but
//!    never one through a blocked cell.
//! 3. **Corners** are rounded by symmetric clothoid pairs (curvature continuous), tangent to the
//!    legs at distance `d <= corner_tangent_max_m` (and at most half of an inner leg). The
//!    largest `d` whose curve keeps `robot_radius_m` (or the raw legs' clearance, if smaller) is
//!    taken, shrinking `d` by 30 % per try. A corner sharper than 170 degrees, or one no curve
//!    fits, becomes a stop: brake to rest at the vertex, turn in place, go on.
//! 4. **Velocity profile** by the forward-backward pass of [`super::profile`] under the robot's
//!    limits (times `limit_fraction`) and `lateral_accel_max_mps2`, from the start speed to rest.
//! 5. **Start.** At rest: turn in place (trapezoidal w_r under w_max, alpha_max) to the first
//!    piece's heading. Moving at `v0 > 0` with `w0`: a clothoid relaxes the curvature `w0 / v0` to
//!    zero, then a straight lead of length `d0` and a rounded corner join the shortcut path; the
//!    shortest `d0` (from a fixed list) whose lead is clear and whose profile can start at `v0` is
//!    used. If none can, the robot brakes along its current arc (the only motion with no jump in
//!    the reference) and starts again from rest where it stops.
//!
//! Checks are made at points spaced [`Clearance::step`] apart with half a step of margin, so the
//! reference position keeps `robot_radius_m` from every blocked cell wherever the raw path did.

use super::clearance::Clearance;
use super::geometry::{clothoid_corner, Piece};
use super::profile::{
    caps_and_accels, discretize, forward_backward, interval_caps_and_accels, node_caps, Motion,
    ProfileLimits, Rotation,
};
use super::{sample_times, PathError, PathToTrajectoryParams, StartState};
use crate::geom::{distance as dist, wrap_angle, Pose};
use crate::map::OccupancyGrid;
use crate::robot::Limits;
use crate::traj::RefState;

/// Corners sharper than this (rad) stop and turn in place.
const MAX_ROUNDED_DEFLECTION: f64 = 170.0 * std::f64::consts::PI / 180.0;
/// Below this speed (m/s) a start counts as at rest.
const REST_SPEED: f64 = 1e-3;
/// Lead lengths (m) tried from a moving start, shortest first.
const LEAD_LENGTHS: [f64; 9] = [0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.5];
/// Smallest tangent length (m) of a rounded corner.
const MIN_TANGENT: f64 = 1e-3;
/// Smallest clearance (m) any check point of a shortcut, lead or rounded corner must keep: a
/// curve or segment is never accepted through a blocked cell, even where the raw path it
/// replaces starts in one (a robot that strayed into the planner's lethal band, or stopped
/// close to an obstacle it sensed, has no clearance where it stands).
const MIN_CLEARANCE: f64 = 1e-6;

/// Everything the stages share.
struct Ctx<'a> {
    clr: Clearance<'a>,
    params: &'a PathToTrajectoryParams,
    lim: ProfileLimits,
    /// Clearance required of curves at check points.
    c_round: f64,
    /// Clearance required of shortcuts at check points.
    c_short: f64,
}

/// One phase of the trajectory.
enum Phase {
    Move(Motion),
    Turn { x: f64, y: f64, rot: Rotation },
}

impl Phase {
    fn duration(&self) -> f64 {
        match self {
            Phase::Move(m) => m.duration(),
            Phase::Turn { rot, .. } => rot.duration(),
        }
    }
}

/// How a polyline vertex is passed.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Corner {
    Straight,
    Round(f64),
    Stop,
}

/// The smooth method's samples.
pub(crate) fn samples(
    path: &[[f64; 2]],
    grid: &OccupancyGrid,
    start: &StartState,
    limits: &Limits,
    params: &PathToTrajectoryParams,
) -> Result<Vec<RefState>, PathError> {
    let f = params.limit_fraction;
    let clr = Clearance::new(grid);
    let half = 0.5 * clr.step();
    let ctx = Ctx {
        clr,
        params,
        lim: ProfileLimits {
            v: params.speed().min(f * limits.v_max),
            w: f * limits.omega_max,
            a: f * limits.a_max,
            alpha: f * limits.alpha_max,
            lat: params.lateral_accel_max_mps2,
        },
        c_round: params.robot_radius_m + half,
        c_short: params.robot_radius_m + params.shortcut_margin() + half,
    };
    let phases = if start.v > REST_SPEED {
        plan_moving(&ctx, start, path)
    } else {
        let p = start.pose;
        plan_from_rest(&ctx, p.position(), p.theta, start.omega, path)
    };
    sample_phases(&phases, start, params.sample_dt_s)
}

/// Phases from rest at `p0` with heading `theta0` and angular speed `w0`.
fn plan_from_rest(ctx: &Ctx, p0: [f64; 2], theta0: f64, w0: f64, path: &[[f64; 2]]) -> Vec<Phase> {
    let mut raw = vec![p0];
    raw.extend_from_slice(path);
    let raw = simplify(&raw);
    let mut phases = Vec::new();
    if raw.len() < 2 {
        if w0 != 0.0 {
            let rot = Rotation::new(theta0, 0.0, w0, ctx.lim.w.max(w0.abs()), ctx.lim.alpha);
            phases.push(Phase::Turn { x: p0[0], y: p0[1], rot });
        }
        return phases;
    }
    let q = shortcut(ctx, &raw);
    let corners = choose_corners(ctx, &q);
    let runs = build_runs(&q, &corners);
    let mut heading = theta0;
    let mut w = w0;
    let mut at = p0;
    for run in runs {
        let target = run[0].theta;
        let disp = wrap_angle(target - heading);
        if disp.abs() > 1e-12 || w != 0.0 {
            let rot = Rotation::new(heading, disp, w, ctx.lim.w.max(w.abs()), ctx.lim.alpha);
            phases.push(Phase::Turn { x: at[0], y: at[1], rot });
        }
        let motion = profile(ctx, run, 0.0, 0.0);
        let end = motion.end_pose();
        heading = end[2];
        at = [end[0], end[1]];
        w = 0.0;
        phases.push(Phase::Move(motion));
    }
    phases
}

/// Phases from a moving start (`start.v > 0`).
fn plan_moving(ctx: &Ctx, start: &StartState, path: &[[f64; 2]]) -> Vec<Phase> {
    let v0 = start.v;
    let k0 = start.omega / v0;
    let mut prefix = Vec::new();
    let mut e = start.pose.to_array();
    if k0.abs() > 1e-9 {
        // Curvature rate that uses the alpha share of the profile at v0.
        let sigma = 0.7 * ctx.lim.alpha / (v0 * v0);
        let len = k0.abs() / sigma;
        let p = Piece { x: e[0], y: e[1], theta: e[2], len, k0, dk: -k0 / len };
        e = p.end();
        prefix.push(p);
    }
    let ep = [e[0], e[1]];
    let (sn, cs) = e[2].sin_cos();
    let c_e = ctx.clr.at(ep, ctx.c_round).min(ctx.c_round).max(MIN_CLEARANCE);
    for d0 in LEAD_LENGTHS {
        let v = [ep[0] + d0 * cs, ep[1] + d0 * sn];
        if !ctx.clr.segment_clear(ep, v, c_e) {
            continue;
        }
        let mut raw = vec![v];
        raw.extend_from_slice(path);
        let raw = simplify(&raw);
        if raw.len() < 2 {
            continue;
        }
        let mut q = vec![ep];
        q.extend(shortcut(ctx, &raw));
        let corners = choose_corners(ctx, &q);
        if corners[0] == Corner::Stop {
            continue;
        }
        let mut runs = build_runs(&q, &corners);
        let mut first = prefix.clone();
        first.append(&mut runs[0]);
        let prefix_len: f64 = prefix.iter().map(|p| p.len).sum();
        let Some(motion) = profile_from(ctx, first, v0, prefix_len) else {
            continue;
        };
        let end = motion.end_pose();
        let mut phases = vec![Phase::Move(motion)];
        if runs.len() > 1 {
            // Continue from rest at the first stop with the rest of the polyline.
            let rest: Vec<[f64; 2]> = q[stop_index(&corners, 0) + 1..].to_vec();
            phases.extend(plan_from_rest(ctx, [end[0], end[1]], end[2], 0.0, &rest));
        }
        return phases;
    }
    // Brake along the current arc, then start again from rest.
    let a = ctx.lim.a.min(if k0 != 0.0 { ctx.lim.alpha / k0.abs() } else { f64::INFINITY });
    let len = v0 * v0 / (2.0 * a);
    let Pose { x, y, theta } = start.pose;
    let arc = Piece { x, y, theta, len, k0, dk: 0.0 };
    let nodes = discretize(&[arc], ctx.params.profile_ds_m);
    let caps = vec![v0; nodes.len()];
    let accels = vec![a; nodes.len() - 1];
    let mut v = forward_backward(&nodes, &caps, &accels, v0, 0.0);
    v[0] = v0;
    let motion = Motion::new(nodes, v);
    let end = motion.end_pose();
    let mut phases = vec![Phase::Move(motion)];
    phases.extend(plan_from_rest(ctx, [end[0], end[1]], end[2], 0.0, path));
    phases
}

/// Index in the polyline of the first stop vertex after corner index `from` (corner `i` is
/// vertex `i + 1`).
fn stop_index(corners: &[Corner], from: usize) -> usize {
    corners[from..].iter().position(|c| *c == Corner::Stop).map_or(corners.len(), |i| i + from + 1)
}

/// Drops consecutive duplicates and collinear interior vertices (same direction).
fn simplify(pts: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(pts.len());
    for &p in pts {
        if let Some(l) = out.last() {
            if dist(*l, p) < 1e-9 {
                continue;
            }
        }
        if out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
            let (wx, wy) = (p[0] - b[0], p[1] - b[1]);
            let cross = ux * wy - uy * wx;
            let dot = ux * wx + uy * wy;
            if cross.abs() <= 1e-9 * ux.hypot(uy) * wx.hypot(wy) && dot > 0.0 {
                out.pop();
            }
        }
        out.push(p);
    }
    out
}

/// Greedy line-of-sight shortcut of a simplified polyline: from each kept vertex, the next one
/// is found by galloping (1, 2, 4, ... vertices ahead) and then bisecting between the last
/// visible and the first hidden candidate, so a run of `k` vertices costs O(log k) segment checks.
fn shortcut(ctx: &Ctx, raw: &[[f64; 2]]) -> Vec<[f64; 2]> {
    if !ctx.params.shortcut || raw.len() < 3 {
        return raw.to_vec();
    }
    let c = ctx.c_short;
    let seg_min: Vec<f64> = raw.windows(2).map(|w| ctx.clr.segment_min(w[0], w[1], c)).collect();
    let last = raw.len() - 1;
    let visible = |i: usize, j: usize| {
        let raw_min = seg_min[i..j].iter().fold(c, |m, v| m.min(*v)).max(MIN_CLEARANCE);
        ctx.clr.segment_clear(raw[i], raw[j], raw_min)
    };
    let mut out = vec![raw[0]];
    let mut i = 0;
    while i < last {
        let mut ok = i + 1;
        let mut step = 1;
        let mut bad = None;
        while ok < last {
            let j = (ok + step).min(last);
            if visible(i, j) {
                ok = j;
                step *= 2;
            } else {
                bad = Some(j);
                break;
            }
        }
        if let Some(mut hi) = bad {
            while hi - ok > 1 {
                let mid = ok + (hi - ok) / 2;
                if visible(i, mid) {
                    ok = mid;
                } else {
                    hi = mid;
                }
            }
        }
        out.push(raw[ok]);
        i = ok;
    }
    simplify(&out)
}

fn heading_of(a: [f64; 2], b: [f64; 2]) -> f64 {
    (b[1] - a[1]).atan2(b[0] - a[0])
}

/// How each interior vertex of `q` is passed (entry `i` for vertex `i + 1`).
fn choose_corners(ctx: &Ctx, q: &[[f64; 2]]) -> Vec<Corner> {
    let m = q.len() - 1;
    (1..m)
        .map(|i| {
            let h_in = heading_of(q[i - 1], q[i]);
            let h_out = heading_of(q[i], q[i + 1]);
            let delta = wrap_angle(h_out - h_in);
            if delta.abs() < 1e-9 {
                return Corner::Straight;
            }
            if delta.abs() > MAX_ROUNDED_DEFLECTION {
                return Corner::Stop;
            }
            let (l_in, l_out) = (dist(q[i - 1], q[i]), dist(q[i], q[i + 1]));
            let avail_in = if i == 1 { l_in } else { 0.5 * l_in };
            let avail_out = if i + 1 == m { l_out } else { 0.5 * l_out };
            let mut d = ctx.params.corner_tangent_max_m.min(avail_in).min(avail_out);
            while d >= MIN_TANGENT {
                if corner_clear(ctx, q[i], h_in, h_out, delta, d) {
                    return Corner::Round(d);
                }
                d *= 0.7;
            }
            Corner::Stop
        })
        .collect()
}

/// True if the clothoid pair of tangent length `d` at `v` keeps the required clearance: the
/// robot radius, or the clearance of the two legs it replaces if smaller.
fn corner_clear(ctx: &Ctx, v: [f64; 2], h_in: f64, h_out: f64, delta: f64, d: f64) -> bool {
    let c = ctx.c_round;
    let a = [v[0] - d * h_in.cos(), v[1] - d * h_in.sin()];
    let b = [v[0] + d * h_out.cos(), v[1] + d * h_out.sin()];
    let legs = ctx.clr.segment_min(a, v, c).min(ctx.clr.segment_min(v, b, c));
    let req = legs.min(c).max(MIN_CLEARANCE);
    let step = ctx.clr.step();
    clothoid_corner(v, h_in, delta, d).iter().all(|p| {
        let n = ((p.len / step).ceil() as usize).max(1);
        (0..=n).all(|k| {
            let q = p.pose_at(p.len * k as f64 / n as f64);
            ctx.clr.at([q[0], q[1]], req) >= req - 1e-12
        })
    })
}

/// The pieces of each run between stops.
fn build_runs(q: &[[f64; 2]], corners: &[Corner]) -> Vec<Vec<Piece>> {
    let m = q.len() - 1;
    let mut runs = Vec::new();
    let mut cur = Vec::new();
    let mut p = q[0];
    let push_line = |cur: &mut Vec<Piece>, a: [f64; 2], b: [f64; 2]| {
        if dist(a, b) > 1e-9 {
            cur.push(Piece::line(a, b));
        }
    };
    for i in 1..m {
        let h_in = heading_of(q[i - 1], q[i]);
        let h_out = heading_of(q[i], q[i + 1]);
        match corners[i - 1] {
            Corner::Straight => {}
            Corner::Round(d) => {
                let entry = [q[i][0] - d * h_in.cos(), q[i][1] - d * h_in.sin()];
                push_line(&mut cur, p, entry);
                let delta = wrap_angle(h_out - h_in);
                cur.extend(clothoid_corner(q[i], h_in, delta, d));
                p = [q[i][0] + d * h_out.cos(), q[i][1] + d * h_out.sin()];
            }
            Corner::Stop => {
                push_line(&mut cur, p, q[i]);
                runs.push(std::mem::take(&mut cur));
                p = q[i];
            }
        }
    }
    push_line(&mut cur, p, q[m]);
    runs.push(cur);
    runs.retain(|r| !r.is_empty());
    runs
}

/// The motion along a run from rest to rest.
fn profile(ctx: &Ctx, run: Vec<Piece>, v_start: f64, v_end: f64) -> Motion {
    let nodes = discretize(&run, ctx.params.profile_ds_m);
    let (mut caps, accels) = caps_and_accels(&nodes, &ctx.lim);
    caps[0] = caps[0].min(v_start);
    let v = forward_backward(&nodes, &caps, &accels, v_start, v_end);
    Motion::new(nodes, v)
}

/// The motion along a run starting at speed `v0 > 0`, the intervals of the first `relaxed`
/// metres (the robot's own curvature relaxing) capped at no less than `v0`; `None` if the run
/// cannot start at `v0`.
///
/// Only the relaxation's own intervals are raised: the node where it ends also starts the next
/// piece (possibly a corner's clothoid) and keeps that piece's cap.
fn profile_from(ctx: &Ctx, run: Vec<Piece>, v0: f64, relaxed: f64) -> Option<Motion> {
    let nodes = discretize(&run, ctx.params.profile_ds_m);
    let (mut interval_caps, accels) = interval_caps_and_accels(&nodes, &ctx.lim);
    for (c, w) in interval_caps.iter_mut().zip(nodes.windows(2)) {
        if w[1].s <= relaxed + 1e-12 {
            *c = c.max(v0);
        }
    }
    let mut caps = node_caps(&interval_caps, ctx.lim.v);
    // A first interval whose curvature caps are below v0 (a corner starting at the robot) cannot
    // be entered at v0; a start above the cruise speed alone is fine (the profile slows down).
    if caps[0] < v0.min(ctx.lim.v) * (1.0 - 1e-9) - 1e-12 {
        return None;
    }
    caps[0] = v0;
    let mut v = forward_backward(&nodes, &caps, &accels, v0, 0.0);
    if v[0] < v0 * (1.0 - 1e-9) - 1e-12 {
        return None;
    }
    v[0] = v0;
    Some(Motion::new(nodes, v))
}

/// Samples every `dt` (and at the end) across the phases.
fn sample_phases(
    phases: &[Phase],
    start: &StartState,
    dt: f64,
) -> Result<Vec<RefState>, PathError> {
    let total: f64 = phases.iter().map(Phase::duration).sum();
    let times = sample_times(total, dt)?;
    let mut out = Vec::with_capacity(times.len());
    if phases.is_empty() {
        let p = start.pose;
        out.push(RefState { x: p.x, y: p.y, theta: wrap_angle(p.theta), ..Default::default() });
        return Ok(out);
    }
    let mut k = 0;
    let mut t0 = 0.0;
    let mut cursor = 0;
    for &t in &times {
        while k + 1 < phases.len() && t > t0 + phases[k].duration() {
            t0 += phases[k].duration();
            k += 1;
            cursor = 0;
        }
        let tau = t - t0;
        let s = match &phases[k] {
            Phase::Move(m) => {
                let i = m.eval(tau, &mut cursor);
                RefState {
                    t,
                    x: i.pose[0],
                    y: i.pose[1],
                    theta: wrap_angle(i.pose[2]),
                    v: i.v,
                    omega: i.w,
                    dv: i.dv,
                    domega: i.dw,
                }
            }
            Phase::Turn { x, y, rot } => {
                let (th, w, a) = rot.eval(tau);
                RefState {
                    t,
                    x: *x,
                    y: *y,
                    theta: wrap_angle(th),
                    omega: w,
                    domega: a,
                    ..Default::default()
                }
            }
        };
        out.push(s);
    }
    // The reference ends at rest.
    if let Some(last) = out.last_mut() {
        last.v = 0.0;
        last.omega = 0.0;
        last.dv = 0.0;
        last.domega = 0.0;
    }
    Ok(out)
}
