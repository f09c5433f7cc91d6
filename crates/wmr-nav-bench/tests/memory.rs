//! The memory measurement with the counting allocator installed, as the `wmr-nav` binary does.

use wmr_nav_bench::alloc::{measure, CountingAlloc, Memory};
use wmr_nav_bench::planner::{self, Options};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

#[test]
fn a_measurement_sees_the_peak_and_what_is_kept() {
    let (kept, m) = measure(|| {
        let scratch = std::hint::black_box(vec![1u8; 100_000]);
        drop(scratch);
        vec![2u8; 10_000]
    });
    let m = m.expect("the counting allocator is installed");
    assert!(m.peak_bytes >= 100_000, "{m:?}");
    assert!(m.net_bytes >= 10_000 && m.net_bytes < 100_000, "{m:?}");
    // Freeing what was allocated before the measurement counts negative.
    let ((), m) = measure(|| drop(kept));
    let m = m.unwrap();
    assert!(m.net_bytes <= -10_000, "{m:?}");
    assert!(m.peak_bytes < 10_000, "{m:?}");
}

#[test]
fn measurements_on_several_threads_do_not_mix() {
    let threads: Vec<_> = (1..=4usize)
        .map(|k| {
            std::thread::spawn(move || {
                let (v, m) = measure(|| std::hint::black_box(vec![0u8; k * 50_000]));
                // Exactly this thread's vector: the other threads' allocations do not count.
                assert_eq!(m.unwrap(), Memory { peak_bytes: v.len(), net_bytes: v.len() as isize });
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
}

#[test]
fn the_planner_benchmark_reports_bytes_per_cell() {
    let dir = std::env::temp_dir().join(format!("wmr-nav-bench-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let opts = Options {
        maps: vec!["floor".into()],
        quick: true,
        first_plan_only: true,
        ..Options::default()
    };
    let report = planner::run(&dir, &opts, &mut |_| {}).unwrap();
    let _ = std::fs::remove_dir(&dir);
    // At least the cost map (one byte per cell) and D* Lite's per-cell state.
    let b = report.maps[0].bytes_per_cell;
    assert!(b.is_finite() && b > 2.0, "{b}");
    assert_eq!(report.bytes_per_cell, b);
}

#[test]
fn an_outer_measurement_includes_an_inner_one() {
    let ((inner, kept), outer) = measure(|| {
        let first = std::hint::black_box(vec![0u8; 30_000]);
        let (v, inner) = measure(|| std::hint::black_box(vec![0u8; 20_000]));
        (inner.unwrap(), (first, v))
    });
    let outer = outer.unwrap();
    assert!(inner.peak_bytes >= 20_000 && inner.peak_bytes < 30_000, "{inner:?}");
    assert!(outer.peak_bytes >= 50_000, "{outer:?}");
    assert!(outer.net_bytes >= 50_000, "{outer:?}");
    drop(kept);
}

#[test]
fn other_threads_do_not_count() {
    let ((), m) = measure(|| {
        std::thread::scope(|s| {
            s.spawn(|| std::hint::black_box(vec![0u8; 1_000_000]));
        });
    });
    assert!(m.unwrap().peak_bytes < 1_000_000);
}
