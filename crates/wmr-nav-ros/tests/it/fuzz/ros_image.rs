// The fuzz target `ros_image` (fuzz/fuzz_targets/ros_image.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::map::ros::{decode_image, RosMapYaml, RosMode};

/// ROS map images (PGM, PPM, PNG): [`decode_image`] returns a grid of the image's size or a
/// one-line error, and never panics. The first byte picks `negate` and `mode`; the rest is the
/// image file.
pub fn check(data: &[u8]) {
    let Some((&pick, image)) = data.split_first() else { return };
    let mode = [RosMode::Trinary, RosMode::Scale, RosMode::Raw][usize::from(pick >> 1) % 3];
    let meta = RosMapYaml {
        image: "map.pgm".into(),
        resolution: 0.05,
        origin: [-1.0, 2.0, 0.0],
        negate: pick & 1 == 1,
        occupied_thresh: 0.65,
        free_thresh: 0.196,
        mode,
    };
    match decode_image(&meta, image) {
        Ok(g) => assert_eq!(g.cells().len(), g.width() * g.height()),
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}
