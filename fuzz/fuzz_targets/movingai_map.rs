//! Fuzz target `movingai_map`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/movingai_map.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/movingai_map.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
