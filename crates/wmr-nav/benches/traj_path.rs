//! Criterion benchmark of the smooth path-to-trajectory conversion: a jagged cell path up and down
//! a serpentine of 1 m corridors on a 1000 x 1000 map of 5 cm cells, 100 and 1000 points long.

#![allow(missing_docs)] // criterion_group! generates an undocumented public function

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use wmr_nav::map::{Cell, Occupancy, OccupancyGrid};
use wmr_nav::robot::Limits;
use wmr_nav::traj::path::{from_path, PathToTrajectoryParams};

/// The serpentine: walls 0.2 m thick every 2 m, with a gap at alternate ends.
fn serpentine() -> OccupancyGrid {
    let n = 1000;
    let mut g = OccupancyGrid::new(n, n, 0.05, [0.0, 0.0], Occupancy::Free);
    for k in 1..24 {
        let x = f64::from(k) * 2.0;
        for row in 0..n as u32 {
            let y = g.cell_to_world(Cell::new(0, row))[1];
            let gap = if k % 2 == 0 { y < 1.5 } else { y > 48.5 };
            for col in (0..n as u32).filter(|_| !gap) {
                if (g.cell_to_world(Cell::new(col, row))[0] - x).abs() < 0.1 {
                    g.set(Cell::new(col, row), Occupancy::Occupied);
                }
            }
        }
    }
    g
}

/// A jagged path (a small corner at every point) up the first corridor, snapped to cell centres.
fn jagged_path(g: &OccupancyGrid, points: usize) -> Vec<[f64; 2]> {
    (0..points)
        .map(|i| [1.0 + 0.025 * ((i % 3) as f64 - 1.0), 0.75 + 0.05 * i as f64])
        .map(|p| g.cell_to_world(g.world_to_cell(p).unwrap()))
        .collect()
}

fn bench(c: &mut Criterion) {
    let g = serpentine();
    let (limits, params) = (Limits::default(), PathToTrajectoryParams::default());
    let mut group = c.benchmark_group("traj_smooth_serpentine");
    group.sample_size(10);
    for n in [100, 900] {
        let path = jagged_path(&g, n);
        group.bench_function(format!("{n}_points"), |b| {
            b.iter(|| black_box(from_path(&path, &g, 1.57, &limits, &params).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
