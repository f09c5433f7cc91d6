// The fuzz target `movingai_scen` (fuzz/fuzz_targets/movingai_scen.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::map::movingai::parse_scen;

/// Moving AI `.scen` files: [`parse_scen`] returns scenarios whose start and goal lie inside
/// their map, or a one-line error, and never panics.
pub fn check(data: &[u8]) {
    match parse_scen(data) {
        Ok(scens) => {
            for s in scens {
                assert!(s.start.0 < s.width && s.start.1 < s.height, "{s:?}");
                assert!(s.goal.0 < s.width && s.goal.1 < s.height, "{s:?}");
                assert!(s.optimal.is_finite() && s.printed_tolerance() > 0.0, "{s:?}");
                let _ = s.map_basename();
            }
        }
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
