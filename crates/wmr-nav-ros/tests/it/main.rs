//! The bag crate's integration tests, one module per concern, built as one test binary. Run one
//! with `cargo test -p wmr-nav-ros --test it MODULE`, e.g. `rosbags`.

mod align;
mod bad_bags;
mod cdr_props;
mod fuzz;
mod recorder;
mod rosbags;
