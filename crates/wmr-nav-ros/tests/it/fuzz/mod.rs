//! The fuzz targets' checks (one module per parser, each `check(data)` the body of the target of
//! the same name in `fuzz/fuzz_targets/`), replayed here on every input of the committed seed
//! corpus (`fuzz/corpus/TARGET/`) and on every crash input kept in `fuzz/artifacts/TARGET/`. So
//! `cargo test` keeps what the fuzzer has found, without cargo-fuzz or a sanitizer build; the
//! coverage-guided runs themselves are `.ci/fuzz`.

mod bag_metadata;
mod cdr;
mod config_toml;
mod id_csv;
mod mcap;
mod movingai_map;
mod movingai_scen;
mod ros_image;
mod ros_yaml;
mod traj_csv;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// Runs `check` on every file of the target's corpus and artifacts folders; fails naming each
/// input that panicked, and if the corpus holds no input at all.
fn replay(target: &str, check: fn(&[u8])) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    let mut inputs: Vec<PathBuf> = Vec::new();
    for folder in ["corpus", "artifacts"] {
        let dir = root.join(folder).join(target);
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        inputs.extend(entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()));
    }
    inputs.sort();
    assert!(!inputs.is_empty(), "no corpus for the fuzz target {target}");
    let failed: Vec<String> = inputs
        .iter()
        .filter_map(|path| {
            let data = std::fs::read(path).unwrap();
            catch_unwind(AssertUnwindSafe(|| check(&data)))
                .is_err()
                .then(|| path.file_name().unwrap().to_string_lossy().into_owned())
        })
        .collect();
    assert!(
        failed.is_empty(),
        "{target}: {} of {} inputs panic: {failed:?}",
        failed.len(),
        inputs.len()
    );
}

#[test]
fn bag_metadata_corpus() {
    replay("bag_metadata", bag_metadata::check);
}

#[test]
fn cdr_corpus() {
    replay("cdr", cdr::check);
}

#[test]
fn config_toml_corpus() {
    replay("config_toml", config_toml::check);
}

#[test]
fn id_csv_corpus() {
    replay("id_csv", id_csv::check);
}

#[test]
fn mcap_corpus() {
    replay("mcap", mcap::check);
}

#[test]
fn movingai_map_corpus() {
    replay("movingai_map", movingai_map::check);
}

#[test]
fn movingai_scen_corpus() {
    replay("movingai_scen", movingai_scen::check);
}

#[test]
fn ros_image_corpus() {
    replay("ros_image", ros_image::check);
}

#[test]
fn ros_yaml_corpus() {
    replay("ros_yaml", ros_yaml::check);
}

#[test]
fn traj_csv_corpus() {
    replay("traj_csv", traj_csv::check);
}
