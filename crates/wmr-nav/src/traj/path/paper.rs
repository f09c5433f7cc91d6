//! The paper's path-to-trajectory method (Sect. 4, Fig. 5): cell centres joined by straight
//! segments traversed at a constant desired speed, heading from the segment.
//!
//! Segment `k` from `p_k` to `p_{k+1}` starts at `t_k = (length of the path up to p_k) / speed`,
//! so a diagonal step takes sqrt(2) times as long as a straight one. Samples fall every
//! `sample_dt_s` and at every vertex (where the heading switches to the next segment's); `w_r`
//! and `dw_r/dt` are 0 throughout, `v_r` is the speed, and the last sample is at rest.
//!
//! # References
//! Li et al. 2016, Sect. 4, Fig. 5.

use super::{sample_times, PathError, PathToTrajectoryParams};
use crate::robot::Limits;
use crate::traj::RefState;

/// The paper method's samples for a non-empty, finite path.
pub(crate) fn samples(
    path: &[[f64; 2]],
    limits: &Limits,
    params: &PathToTrajectoryParams,
) -> Result<Vec<RefState>, PathError> {
    let mut pts: Vec<[f64; 2]> = Vec::with_capacity(path.len());
    for p in path {
        if pts.last().is_none_or(|q: &[f64; 2]| q != p) {
            pts.push(*p);
        }
    }
    let speed = params.speed().min(limits.v_max);
    if pts.len() == 1 {
        let p = pts[0];
        return Ok(vec![RefState { x: p[0], y: p[1], ..Default::default() }]);
    }
    // Vertex times and segment headings.
    let mut tv = vec![0.0];
    let mut heading = Vec::with_capacity(pts.len() - 1);
    for w in pts.windows(2) {
        let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
        tv.push(tv[tv.len() - 1] + dx.hypot(dy) / speed);
        heading.push(dy.atan2(dx));
    }
    let total = tv[tv.len() - 1];
    let mut times = sample_times(total, params.sample_dt_s)?;
    times.extend_from_slice(&tv);
    times.sort_by(f64::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut out = Vec::with_capacity(times.len());
    let mut k = 0;
    for &t in &times {
        while k + 1 < heading.len() && tv[k + 1] <= t + 1e-9 {
            k += 1;
        }
        let u = ((t - tv[k]) / (tv[k + 1] - tv[k])).clamp(0.0, 1.0);
        let (a, b) = (pts[k], pts[k + 1]);
        out.push(RefState {
            t,
            x: a[0] + (b[0] - a[0]) * u,
            y: a[1] + (b[1] - a[1]) * u,
            theta: heading[k],
            v: speed,
            ..Default::default()
        });
    }
    if let Some(last) = out.last_mut() {
        last.t = total;
        last.v = 0.0;
    }
    Ok(out)
}
