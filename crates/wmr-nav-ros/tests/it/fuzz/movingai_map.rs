// The fuzz target `movingai_map` (fuzz/fuzz_targets/movingai_map.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::map::movingai::parse_map;

/// Moving AI `.map` files: [`parse_map`] returns a grid of the declared size or a one-line
/// error, and never panics.
pub fn check(data: &[u8]) {
    match parse_map(data, 1.0) {
        Ok(g) => assert_eq!(g.cells().len(), g.width() * g.height()),
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
