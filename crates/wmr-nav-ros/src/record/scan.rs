//! A range scan as a `sensor_msgs/LaserScan`, which needs evenly spaced bearings.
//!
//! A laser's beams already are (sorted counter-clockwise). Other layouts (the Pioneer's sonar
//! ring) are put on a one-degree grid over the full circle: each beam goes to the bin of its
//! bearing (the nearest range if two share one) and empty bins are NaN, "no measurement".
//! Readings at the maximum range (no return) are +inf (REP 117).

use crate::msg::{std_msgs::Header, LaserScan};
use wmr_nav::sense::Reading;

/// Bins of the fallback grid (one degree).
const BINS: usize = 360;

/// The readings of a scan (robot frame) as a LaserScan in `header`'s frame, with the sensor's
/// maximum range (m) and period (s).
pub fn laser_scan(
    readings: &[Reading],
    header: Header,
    range_max: f64,
    period_s: f64,
) -> LaserScan {
    let mut beams: Vec<(f64, f32)> = readings
        .iter()
        .map(|b| (b.bearing, if b.range >= range_max { f32::INFINITY } else { b.range as f32 }))
        .collect();
    beams.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (angle_min, increment, ranges) = match uniform_step(&beams) {
        Some(step) => (beams[0].0, step, beams.iter().map(|b| b.1).collect()),
        None => binned(&beams),
    };
    let n = ranges.len();
    LaserScan {
        header,
        angle_min: angle_min as f32,
        angle_max: (angle_min + increment * n.saturating_sub(1) as f64) as f32,
        angle_increment: increment as f32,
        time_increment: 0.0,
        scan_time: period_s as f32,
        range_min: 0.0,
        range_max: range_max as f32,
        ranges,
        intensities: Vec::new(),
    }
}

/// The common step of sorted bearings, if they are evenly spaced (a single beam: step 0).
fn uniform_step(beams: &[(f64, f32)]) -> Option<f64> {
    match beams {
        [] => None,
        [_] => Some(0.0),
        [a, b, ..] => {
            let step = b.0 - a.0;
            let even = beams.windows(2).all(|w| ((w[1].0 - w[0].0) - step).abs() < 1e-9);
            (step > 0.0 && even).then_some(step)
        }
    }
}

/// The beams on the one-degree grid from -pi.
fn binned(beams: &[(f64, f32)]) -> (f64, f64, Vec<f32>) {
    use std::f64::consts::{PI, TAU};
    let step = TAU / BINS as f64;
    let mut ranges = vec![f32::NAN; BINS];
    for &(bearing, r) in beams {
        let i = (((bearing + PI) / step).round() as usize) % BINS;
        if ranges[i].is_nan() || r < ranges[i] {
            ranges[i] = r;
        }
    }
    (-PI, step, ranges)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scan(bearings: &[f64]) -> Vec<Reading> {
        bearings
            .iter()
            .enumerate()
            .map(|(i, &bearing)| Reading { bearing, range: 1.0 + i as f64 })
            .collect()
    }

    #[test]
    fn even_bearings_map_one_to_one_sorted() {
        let s = laser_scan(&scan(&[0.5, -0.5, 0.0]), Header::default(), 5.0, 0.1);
        assert_eq!(s.ranges, [2.0, 3.0, 1.0]);
        assert_eq!((s.angle_min, s.angle_max, s.angle_increment), (-0.5, 0.5, 0.5));
    }

    #[test]
    fn uneven_bearings_go_to_degree_bins() {
        let d = |x: f64| x.to_radians();
        let mut sc = scan(&[d(10.0), d(30.0), d(90.0), d(90.0)]);
        sc[1].range = 5.0;
        let s = laser_scan(&sc, Header::default(), 5.0, 0.1);
        assert_eq!(s.ranges.len(), 360);
        assert_eq!(s.ranges[190], 1.0);
        assert_eq!(s.ranges[210], f32::INFINITY);
        assert_eq!(s.ranges[270], 3.0); // the nearer of the two at 90 degrees
        assert!(s.ranges[0].is_nan());
        assert!((f64::from(s.angle_min) + std::f64::consts::PI).abs() < 1e-6);
    }
}
