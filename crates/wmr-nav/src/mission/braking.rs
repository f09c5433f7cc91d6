//! `Braking`: the robot's own model of how far it travels once it decides to stop, which sizes
//! the area its scan stop watches (as a safety laser's protective field is sized from the
//! machine's measured stopping distance). The distance is the travel during the reaction time
//! (the look-ahead plus one scan period, since an obstacle may come into view just after a scan)
//! plus braking at a constant deceleration: `v (t_look + t_scan) + v^2 / (2 a)`.
//!
//! `a` starts at `[mission] braking_decel_mps2` and learns from the robot's own stops: after
//! each scan stop, once at rest, the robot knows from its odometry how far it went
//! beyond the pose where it decided to stop, and so which deceleration it really achieved
//! (`v0^2 / (2 (d - v0 t_look))`). A slower one replaces the model's, never below a quarter of
//! the prior (a bound against a stop spoilt by a collision or a wrong estimate). Everything here
//! is measured by the robot (encoder speeds, the odometry estimate).

use crate::geom::Pose;

/// The stopping-distance model and the stop it is measuring.
#[derive(Debug, Clone)]
pub(super) struct Braking {
    /// Deceleration the model assumes, m/s^2.
    decel: f64,
    /// The lowest deceleration it learns, m/s^2.
    floor: f64,
    /// Reaction time before braking starts, s (the look-ahead).
    reaction_s: f64,
    /// The scan period, s.
    scan_period_s: f64,
    /// The stop being measured: where the robot decided it, its speed then, and the farthest
    /// it has got from there since.
    measuring: Option<(Pose, f64, f64)>,
}

impl Braking {
    /// A model assuming `decel` (m/s^2), `reaction_s` of reaction and a scan every
    /// `scan_period_s`.
    pub(super) fn new(decel: f64, reaction_s: f64, scan_period_s: f64) -> Self {
        Self { decel, floor: decel / 4.0, reaction_s, scan_period_s, measuring: None }
    }

    /// Distance the robot covers from a decision to stop at speed `v` (m/s) to rest, m.
    pub(super) fn distance(&self, v: f64) -> f64 {
        let v = v.abs();
        v * (self.reaction_s + self.scan_period_s) + v * v / (2.0 * self.decel)
    }

    /// The deceleration the model assumes now, m/s^2.
    #[cfg(test)]
    pub(super) fn decel(&self) -> f64 {
        self.decel
    }

    /// The robot decided to stop at `pose` (its estimate) moving at `v` (measured).
    pub(super) fn stop_started(&mut self, pose: Pose, v: f64) {
        self.measuring = Some((pose, v.abs(), 0.0));
    }

    /// A sample during the stop: the estimate `pose`, and whether the robot is now at rest (which
    /// ends the measurement and updates the model).
    pub(super) fn observe(&mut self, pose: Pose, at_rest: bool) {
        let Some((from, v0, far)) = &mut self.measuring else { return };
        *far = far.max(crate::geom::distance(from.position(), pose.position()));
        if !at_rest {
            return;
        }
        let (v0, far) = (*v0, *far);
        self.measuring = None;
        let braking = far - v0 * self.reaction_s;
        if v0 > 0.05 && braking > 1e-3 {
            let achieved = v0 * v0 / (2.0 * braking);
            self.decel = self.decel.min(achieved.max(self.floor));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64) -> Pose {
        Pose { x, y: 0.0, theta: 0.0 }
    }

    #[test]
    fn distance_is_reaction_travel_plus_braking() {
        let b = Braking::new(0.2, 0.3, 0.1);
        // 0.4 m/s: 0.4 * 0.4 + 0.16 / 0.4 = 0.16 + 0.4.
        assert!((b.distance(0.4) - 0.56).abs() < 1e-12);
        assert!((b.distance(-0.4) - 0.56).abs() < 1e-12, "reversing brakes alike");
        assert_eq!(b.distance(0.0), 0.0);
    }

    #[test]
    fn a_longer_stop_than_modelled_lowers_the_deceleration() {
        let mut b = Braking::new(0.3, 0.3, 0.1);
        b.stop_started(at(1.0), 0.5);
        // 0.15 m of reaction, then 0.5^2 / (2 * 0.25) = 0.5 m of braking at 0.25 m/s^2.
        for x in [1.2, 1.5, 1.65, 1.64] {
            b.observe(at(x), false);
        }
        b.observe(at(1.6), true);
        assert!((b.decel() - 0.25).abs() < 1e-9, "{}", b.decel());
        // A shorter stop than modelled keeps the model: it only grows more cautious.
        b.stop_started(at(0.0), 0.5);
        b.observe(at(0.2), true);
        assert!((b.decel() - 0.25).abs() < 1e-9);
    }

    #[test]
    fn learning_stops_at_a_quarter_of_the_prior() {
        let mut b = Braking::new(0.4, 0.3, 0.1);
        b.stop_started(at(0.0), 0.5);
        b.observe(at(30.0), true);
        assert!((b.decel() - 0.1).abs() < 1e-12);
        // Slow stops and samples without a stop teach nothing.
        let mut c = Braking::new(0.4, 0.3, 0.1);
        c.observe(at(5.0), true);
        c.stop_started(at(0.0), 0.01);
        c.observe(at(1.0), true);
        assert_eq!(c.decel(), 0.4);
    }
}
