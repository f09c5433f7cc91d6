//! Fuzz target `movingai_scen`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/movingai_scen.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/movingai_scen.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
