//! The third-party data folder (Moving AI maps and scenarios, ROS building maps).

use std::path::{Path, PathBuf};

/// The third-party data folder: `WMR_NAV_DATA`, else `../shared/data` beside the workspace this
/// crate was built from, else the first `shared/data` found walking up from the current
/// directory. `None` if none of them exists (the variable is taken as given).
pub fn data_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("WMR_NAV_DATA") {
        return Some(PathBuf::from(d));
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let beside = root.join("../shared/data");
    if beside.is_dir() {
        return Some(beside);
    }
    let cwd = std::env::current_dir().ok()?;
    cwd.ancestors().map(|a| a.join("shared/data")).find(|d| d.is_dir())
}
