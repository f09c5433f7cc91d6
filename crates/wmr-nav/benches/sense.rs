//! Criterion benchmark of the range sensor: one scan plus the observed cells on a 1000 x 1000
//! map of 5 cm cells with scattered obstacles, for the laser and the sonar ring.

#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wmr_nav::geom::Pose;
use wmr_nav::map::{Occupancy, OccupancyGrid};
use wmr_nav::sense::{RangeSensor, SensorKind, SensorParams};

fn bench(c: &mut Criterion) {
    let mut g = OccupancyGrid::new(1000, 1000, 0.05, [0.0, 0.0], Occupancy::Free);
    for i in (0..g.len()).step_by(97) {
        let cell = g.cell_at(i);
        g.set(cell, Occupancy::Occupied);
    }
    let kinds = [
        ("laser", SensorParams::default()),
        ("sonar", SensorParams { kind: SensorKind::SonarRing, ..Default::default() }),
    ];
    for (name, p) in kinds {
        let s = RangeSensor::new(p).unwrap();
        let mut k = 0u32;
        c.bench_function(&format!("sense_{name}_scan_and_cells_1000x1000"), |b| {
            b.iter(|| {
                k = (k + 1) % 200;
                let pose = Pose::new(10.0 + 0.1 * f64::from(k), 25.0, 0.01 * f64::from(k));
                black_box(s.scan(&g, pose));
                black_box(s.observed_cells(&g, pose))
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
