//! Fuzz target `id_csv`: the check, shared with the corpus replay of `cargo test`, lives in
//! `crates/wmr-nav-ros/tests/it/fuzz/id_csv.rs`.
#![no_main]

include!("../../crates/wmr-nav-ros/tests/it/fuzz/id_csv.rs");

libfuzzer_sys::fuzz_target!(|data: &[u8]| check(data));
