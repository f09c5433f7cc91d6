//! Fuzz target `ros_image`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/ros_image.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/ros_image.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
