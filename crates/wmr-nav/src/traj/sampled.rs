//! A trajectory given by samples `t, x, y, theta, v, omega`, interpolated linearly between them
//! (heading along the shorter arc).

use super::{RefState, Trajectory};
use crate::geom::wrap_angle;

/// A sampled trajectory. Times strictly increase; all values finite.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SampledTrajectory {
    samples: Vec<RefState>,
}

impl SampledTrajectory {
    /// A trajectory from samples. Returns `None` if there are none, a value is not finite or the
    /// times do not strictly increase. Accelerations are filled in by finite differences where all
    /// given ones are zero.
    pub fn new(mut samples: Vec<RefState>) -> Option<Self> {
        if samples.is_empty() {
            return None;
        }
        let finite = samples.iter().all(|s| {
            [s.t, s.x, s.y, s.theta, s.v, s.omega, s.dv, s.domega].iter().all(|v| v.is_finite())
        });
        if !finite || samples.windows(2).any(|w| w[1].t <= w[0].t) {
            return None;
        }
        if samples.iter().all(|s| s.dv == 0.0 && s.domega == 0.0) && samples.len() > 1 {
            for i in 0..samples.len() {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(samples.len() - 1));
                let dt = samples[b].t - samples[a].t;
                samples[i].dv = (samples[b].v - samples[a].v) / dt;
                samples[i].domega = (samples[b].omega - samples[a].omega) / dt;
            }
        }
        for s in &mut samples {
            s.theta = wrap_angle(s.theta);
        }
        Some(Self { samples })
    }

    /// The samples.
    pub fn samples(&self) -> &[RefState] {
        &self.samples
    }

    /// Start time of the trajectory (the first sample's time).
    pub fn start_time(&self) -> f64 {
        self.samples[0].t
    }
}

impl Trajectory for SampledTrajectory {
    fn sample(&self, t: f64) -> RefState {
        let s = &self.samples;
        let t = t + s[0].t;
        if t <= s[0].t {
            return RefState { t: 0.0, ..s[0] };
        }
        let last = s[s.len() - 1];
        if t >= last.t {
            return RefState { t: t - s[0].t, ..last };
        }
        let k = s.partition_point(|p| p.t <= t) - 1;
        let (a, b) = (s[k], s[k + 1]);
        let u = (t - a.t) / (b.t - a.t);
        let lerp = |x: f64, y: f64| x + (y - x) * u;
        RefState {
            t: t - s[0].t,
            x: lerp(a.x, b.x),
            y: lerp(a.y, b.y),
            theta: wrap_angle(a.theta + wrap_angle(b.theta - a.theta) * u),
            v: lerp(a.v, b.v),
            omega: lerp(a.omega, b.omega),
            dv: lerp(a.dv, b.dv),
            domega: lerp(a.domega, b.domega),
        }
    }

    fn duration(&self) -> f64 {
        self.samples[self.samples.len() - 1].t - self.samples[0].t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn st(t: f64, x: f64, theta: f64) -> RefState {
        RefState { t, x, theta, v: 1.0, ..Default::default() }
    }

    #[test]
    fn interpolates_heading_across_the_wrap() {
        let tr = SampledTrajectory::new(vec![st(0.0, 0.0, 3.0), st(1.0, 1.0, -3.0)]).unwrap();
        let m = tr.sample(0.5);
        assert_relative_eq!(m.x, 0.5);
        assert!(m.theta.abs() > 3.1, "heading should pass through pi, got {}", m.theta);
        assert_relative_eq!(tr.duration(), 1.0);
    }

    #[test]
    fn rejects_bad_samples() {
        assert!(SampledTrajectory::new(vec![]).is_none());
        assert!(SampledTrajectory::new(vec![st(0.0, 0.0, 0.0), st(0.0, 1.0, 0.0)]).is_none());
        assert!(SampledTrajectory::new(vec![st(0.0, f64::NAN, 0.0)]).is_none());
    }
}
