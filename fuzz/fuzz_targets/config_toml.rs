//! Fuzz target `config_toml`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/config_toml.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/config_toml.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
