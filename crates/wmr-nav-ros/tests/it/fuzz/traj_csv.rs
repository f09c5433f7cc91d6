// The fuzz target `traj_csv` (fuzz/fuzz_targets/traj_csv.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::traj::{parse_csv, RefState, Trajectory};

fn finite(s: &RefState) -> bool {
    [s.t, s.x, s.y, s.theta, s.v, s.omega, s.dv, s.domega].iter().all(|v| v.is_finite())
}

/// Trajectory CSV files: [`parse_csv`] returns a trajectory whose samples, duration and
/// interpolated states are all finite, or a one-line error, and never panics.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match parse_csv(text) {
        Ok(tr) => {
            assert!(tr.samples().iter().all(finite), "{:?}", tr.samples());
            let d = tr.duration();
            assert!(d.is_finite() && d >= 0.0, "duration {d}");
            for t in [0.0, d * 0.37, d * 0.5, d, d + 1.0] {
                let s = tr.sample(t);
                assert!(finite(&s), "at {t}: {s:?}");
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
