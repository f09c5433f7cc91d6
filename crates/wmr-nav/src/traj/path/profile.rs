//! Velocity profiles: the forward-backward pass along a path and the turn in place.
//!
//! Along a path discretized at arc lengths `s_k`, each node gets a speed cap from the curvature
//! `kappa` and its rate `kappa' = d kappa / ds`:
//!
//! - `v <= v_max`, `|w| = |kappa| v <= w_max`, `kappa v^2 <= a_lat`;
//! - `dw/dt = kappa' v^2 + kappa dv/dt`: 70 % of `alpha_max` goes to the first term
//!   (`v <= sqrt(0.7 alpha_max / |kappa'|)`), 30 % to the second (`|dv/dt| <= 0.3 alpha_max /
//!   |kappa|`), so `|dw/dt| <= alpha_max`.
//!
//! The forward pass raises `v^2` by at most `2 a ds` per step from the start speed, the backward
//! pass lowers it from the end speed: the result is the fastest profile under the caps with
//! constant acceleration between nodes, so `v` is continuous and piecewise `sqrt`-shaped in `s`.

use super::geometry::{advance, Piece};

/// A node of the discretized path: arc length, pose, curvature and the curvature rate on the
/// interval to the next node.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Node {
    pub s: f64,
    pub pose: [f64; 3],
    pub k: f64,
    pub dk: f64,
}

/// The limits a reference may use (already scaled by the headroom fraction).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ProfileLimits {
    pub v: f64,
    pub w: f64,
    pub a: f64,
    pub alpha: f64,
    pub lat: f64,
}

/// Share of `alpha_max` given to the `kappa' v^2` term.
const ALPHA_CURVATURE_SHARE: f64 = 0.7;

/// Nodes every `ds` or less along the pieces (at least two intervals in all), each piece's start
/// and the last piece's end included.
pub(crate) fn discretize(pieces: &[Piece], ds: f64) -> Vec<Node> {
    let total: f64 = pieces.iter().map(|p| p.len).sum();
    let ds = ds.min(total / 2.0);
    let mut nodes = Vec::with_capacity((total / ds) as usize + pieces.len() + 2);
    let mut s0 = 0.0;
    for p in pieces {
        let n = ((p.len / ds).ceil() as usize).max(1);
        let h = p.len / n as f64;
        let mut pose = [p.x, p.y, p.theta];
        for i in 0..n {
            let k = p.curvature(i as f64 * h);
            nodes.push(Node { s: s0 + i as f64 * h, pose, k, dk: p.dk });
            pose = advance(pose, k, p.dk, h);
        }
        s0 += p.len;
    }
    if let Some(p) = pieces.last() {
        let end = p.end();
        nodes.push(Node { s: s0, pose: end, k: p.curvature(p.len), dk: 0.0 });
    }
    nodes
}

/// Speed caps at the nodes and acceleration limits on the intervals.
pub(crate) fn caps_and_accels(nodes: &[Node], lim: &ProfileLimits) -> (Vec<f64>, Vec<f64>) {
    let (caps, accels) = interval_caps_and_accels(nodes, lim);
    (node_caps(&caps, lim.v), accels)
}

/// Speed caps and acceleration limits on the intervals between nodes.
pub(crate) fn interval_caps_and_accels(
    nodes: &[Node],
    lim: &ProfileLimits,
) -> (Vec<f64>, Vec<f64>) {
    let n = nodes.len().saturating_sub(1);
    let mut caps = Vec::with_capacity(n);
    let mut accels = Vec::with_capacity(n);
    for w in nodes.windows(2) {
        let kmax = w[0].k.abs().max(w[1].k.abs());
        let mut cap = lim.v;
        if kmax > 0.0 {
            cap = cap.min(lim.w / kmax).min((lim.lat / kmax).sqrt());
        }
        let kp = w[0].dk.abs();
        if kp > 0.0 {
            cap = cap.min((ALPHA_CURVATURE_SHARE * lim.alpha / kp).sqrt());
        }
        caps.push(cap);
        let mut a = lim.a;
        if kmax > 0.0 {
            a = a.min((1.0 - ALPHA_CURVATURE_SHARE) * lim.alpha / kmax);
        }
        accels.push(a);
    }
    (caps, accels)
}

/// Node caps from interval caps: each node takes the smaller cap of its (one or two) intervals,
/// so the speed holds every interval's cap at both of its ends; `v` where there is no interval.
pub(crate) fn node_caps(interval_caps: &[f64], v: f64) -> Vec<f64> {
    let mut caps = vec![v; interval_caps.len() + 1];
    for (k, &c) in interval_caps.iter().enumerate() {
        caps[k] = caps[k].min(c);
        caps[k + 1] = caps[k + 1].min(c);
    }
    caps
}

/// The forward-backward pass: node speeds under `caps`, accelerating or braking at most
/// `accels[k]` on interval `k`, starting at `min(v_start, caps[0])` and ending at `v_end`.
pub(crate) fn forward_backward(
    nodes: &[Node],
    caps: &[f64],
    accels: &[f64],
    v_start: f64,
    v_end: f64,
) -> Vec<f64> {
    let n = nodes.len();
    let mut v = caps.to_vec();
    v[0] = v[0].min(v_start);
    for k in 0..n - 1 {
        let ds = nodes[k + 1].s - nodes[k].s;
        v[k + 1] = v[k + 1].min((v[k] * v[k] + 2.0 * accels[k] * ds).sqrt());
    }
    v[n - 1] = v[n - 1].min(v_end);
    for k in (0..n - 1).rev() {
        let ds = nodes[k + 1].s - nodes[k].s;
        v[k] = v[k].min((v[k + 1] * v[k + 1] + 2.0 * accels[k] * ds).sqrt());
    }
    v
}

/// Motion along a discretized path with a speed profile: node times and constant accelerations
/// between nodes.
#[derive(Debug, Clone)]
pub(crate) struct Motion {
    nodes: Vec<Node>,
    v: Vec<f64>,
    t: Vec<f64>,
    acc: Vec<f64>,
}

/// One evaluated instant: pose (unwrapped heading), v, w, dv/dt, dw/dt.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Instant {
    pub pose: [f64; 3],
    pub v: f64,
    pub w: f64,
    pub dv: f64,
    pub dw: f64,
}

impl Motion {
    /// The motion for node speeds `v` (no two consecutive zeros).
    pub(crate) fn new(nodes: Vec<Node>, v: Vec<f64>) -> Self {
        let n = nodes.len();
        let mut t = Vec::with_capacity(n);
        let mut acc = Vec::with_capacity(n.saturating_sub(1));
        t.push(0.0);
        for k in 0..n - 1 {
            let ds = nodes[k + 1].s - nodes[k].s;
            let vs = (v[k] + v[k + 1]).max(1e-12);
            t.push(t[k] + 2.0 * ds / vs);
            acc.push(if ds > 0.0 { (v[k + 1] * v[k + 1] - v[k] * v[k]) / (2.0 * ds) } else { 0.0 });
        }
        Self { nodes, v, t, acc }
    }

    /// Duration, s.
    pub(crate) fn duration(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// The instant at time `tau` from the start; `cursor` is a search hint (interval index) kept
    /// between calls with increasing times.
    pub(crate) fn eval(&self, tau: f64, cursor: &mut usize) -> Instant {
        let last = self.t.len() - 2;
        let mut k = (*cursor).min(last);
        while k < last && self.t[k + 1] <= tau {
            k += 1;
        }
        while k > 0 && self.t[k] > tau {
            k -= 1;
        }
        *cursor = k;
        let node = self.nodes[k];
        let ds_max = self.nodes[k + 1].s - node.s;
        let dt = (tau - self.t[k]).clamp(0.0, self.t[k + 1] - self.t[k]);
        let a = self.acc[k];
        let v = (self.v[k] + a * dt).max(0.0);
        let ds = (self.v[k] * dt + 0.5 * a * dt * dt).clamp(0.0, ds_max);
        let kappa = node.k + node.dk * ds;
        Instant {
            pose: advance(node.pose, node.k, node.dk, ds),
            v,
            w: kappa * v,
            dv: a,
            dw: node.dk * v * v + kappa * a,
        }
    }

    /// Pose at the end (unwrapped heading).
    pub(crate) fn end_pose(&self) -> [f64; 3] {
        self.nodes[self.nodes.len() - 1].pose
    }
}

/// A turn in place by `displacement` rad starting at angular speed `w0`: piecewise-constant
/// angular acceleration, ending at rest.
#[derive(Debug, Clone)]
pub(crate) struct Rotation {
    theta0: f64,
    w0: f64,
    segments: Vec<(f64, f64)>,
}

impl Rotation {
    /// The fastest such turn (braking first when `w0` turns the wrong way or would overshoot)
    /// under `|w| <= w_max`, `|dw/dt| <= alpha_max`.
    pub(crate) fn new(theta0: f64, displacement: f64, w0: f64, w_max: f64, alpha_max: f64) -> Self {
        let mut segments = Vec::new();
        let mut w = w0;
        let mut rem = displacement;
        let stop = w * w.abs() / (2.0 * alpha_max);
        let wrong_way = w != 0.0 && (w.signum() != rem.signum() || stop.abs() > rem.abs());
        if wrong_way {
            segments.push((w.abs() / alpha_max, -w.signum() * alpha_max));
            rem -= stop;
            w = 0.0;
        }
        let d = rem.abs();
        if d > 1e-12 {
            let sg = rem.signum();
            let wa = w.abs();
            let peak = w_max.min(((2.0 * alpha_max * d + wa * wa) / 2.0).sqrt());
            let peak = if wa > w_max { w_max } else { peak };
            let d1 = (peak * peak - wa * wa).abs() / (2.0 * alpha_max);
            let d3 = peak * peak / (2.0 * alpha_max);
            segments.push(((peak - wa).abs() / alpha_max, sg * alpha_max * (peak - wa).signum()));
            let cruise = (d - d1 - d3).max(0.0) / peak;
            if cruise > 0.0 {
                segments.push((cruise, 0.0));
            }
            segments.push((peak / alpha_max, -sg * alpha_max));
        } else if w != 0.0 {
            segments.push((w.abs() / alpha_max, -w.signum() * alpha_max));
        }
        segments.retain(|s| s.0 > 0.0);
        Self { theta0, w0, segments }
    }

    /// Duration, s.
    pub(crate) fn duration(&self) -> f64 {
        self.segments.iter().map(|s| s.0).sum()
    }

    /// Heading (unwrapped), angular speed and angular acceleration at time `tau`.
    pub(crate) fn eval(&self, tau: f64) -> (f64, f64, f64) {
        let (mut th, mut w, mut t) = (self.theta0, self.w0, 0.0);
        for &(dur, alpha) in &self.segments {
            if tau <= t + dur {
                let u = (tau - t).max(0.0);
                return (th + w * u + 0.5 * alpha * u * u, w + alpha * u, alpha);
            }
            th += w * dur + 0.5 * alpha * dur * dur;
            w += alpha * dur;
            t += dur;
        }
        (th, 0.0, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rotation_reaches_the_target_at_rest() {
        for (d, w0) in [(3.0, 0.0), (-1.0, 0.0), (0.01, 0.0), (2.0, 0.8), (0.1, 1.5), (1.0, -1.0)] {
            let r = Rotation::new(0.5, d, w0, 1.5, 1.2);
            let (th, w, _) = r.eval(r.duration() + 1.0);
            assert_relative_eq!(th, 0.5 + d, epsilon = 1e-9);
            assert_eq!(w, 0.0);
            let (th_end, w_end, _) = r.eval(r.duration());
            assert_relative_eq!(th_end, 0.5 + d, epsilon = 1e-9);
            assert!(w_end.abs() < 1e-9);
            let mut t = 0.0;
            while t < r.duration() {
                let (_, w, a) = r.eval(t);
                assert!(w.abs() <= 1.5 + 1e-9 && a.abs() <= 1.2 + 1e-12);
                t += 0.01;
            }
        }
        // Triangle profile: d = 3, w_max 10, alpha 1.2 -> t = 2 sqrt(d / alpha).
        let r = Rotation::new(0.0, 3.0, 0.0, 10.0, 1.2);
        assert_relative_eq!(r.duration(), 2.0 * (3.0f64 / 1.2).sqrt(), epsilon = 1e-12);
    }

    #[test]
    fn node_caps_take_the_smaller_cap_of_both_intervals() {
        assert_eq!(node_caps(&[0.3, 0.1, 0.2], 0.5), vec![0.3, 0.1, 0.1, 0.2]);
        assert_eq!(node_caps(&[], 0.5), vec![0.5]);
        assert_eq!(node_caps(&[0.7], 0.5), vec![0.5, 0.5]);
    }

    #[test]
    fn profile_on_a_straight_line_is_trapezoidal() {
        let line = Piece::line([0.0, 0.0], [2.0, 0.0]);
        let nodes = discretize(&[line], 0.01);
        let lim = ProfileLimits { v: 0.5, w: 1.0, a: 0.25, alpha: 1.0, lat: 1.0 };
        let (caps, acc) = caps_and_accels(&nodes, &lim);
        let v = forward_backward(&nodes, &caps, &acc, 0.0, 0.0);
        let m = Motion::new(nodes, v);
        // Accelerate 2 s over 0.5 m, cruise 1 m (2 s), brake 2 s: 6 s.
        assert_relative_eq!(m.duration(), 6.0, epsilon = 1e-9);
        let mut c = 0;
        let mid = m.eval(3.0, &mut c);
        assert_relative_eq!(mid.pose[0], 1.0, epsilon = 1e-9);
        assert_relative_eq!(mid.v, 0.5, epsilon = 1e-9);
        let early = m.eval(1.0, &mut c);
        assert_relative_eq!(early.v, 0.25, epsilon = 1e-9);
        assert_relative_eq!(early.pose[0], 0.125, epsilon = 1e-9);
    }
}
