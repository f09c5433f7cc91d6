//! Timing of scans on a 1000 x 1000 map (a measurement, not a test: it asserts nothing about
//! time and is ignored by default). Run with
//! `cargo test --release -p wmr-nav --test sense_perf -- --ignored --nocapture`.

use std::time::Instant;
use wmr_nav::geom::Pose;
use wmr_nav::map::{Occupancy, OccupancyGrid};
use wmr_nav::sense::{RangeSensor, SensorKind, SensorParams};

#[test]
#[ignore]
fn scans_on_a_1000_by_1000_map() {
    let mut g = OccupancyGrid::new(1000, 1000, 0.05, [0.0, 0.0], Occupancy::Free);
    for i in (0..g.len()).step_by(97) {
        let c = g.cell_at(i);
        g.set(c, Occupancy::Occupied);
    }
    let kinds = [
        ("laser", SensorParams::default()),
        ("sonar", SensorParams { kind: SensorKind::SonarRing, ..Default::default() }),
    ];
    for (name, p) in kinds {
        let s = RangeSensor::new(p).unwrap();
        let n = 200;
        let t = Instant::now();
        let mut cells = 0;
        for k in 0..n {
            let pose = Pose::new(10.0 + 0.1 * k as f64, 25.0, 0.01 * k as f64);
            let scan = s.scan(&g, pose);
            let obs = s.observed_cells(&g, pose);
            cells += obs.free.len() + obs.occupied.len() + scan.beams.len();
        }
        let per = t.elapsed() / n;
        println!(
            "{name}: scan + observed_cells {per:?} per call ({} cells per call)",
            cells / n as usize
        );
    }
}
