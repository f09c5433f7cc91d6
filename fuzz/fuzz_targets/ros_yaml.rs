//! Fuzz target `ros_yaml`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/ros_yaml.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/ros_yaml.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
