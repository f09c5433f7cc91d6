//! Fuzz target `bag_metadata`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/bag_metadata.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/bag_metadata.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
