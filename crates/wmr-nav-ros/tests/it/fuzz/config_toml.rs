// The fuzz target `config_toml` (fuzz/fuzz_targets/config_toml.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav::config::Config;

/// TOML configuration files: [`Config::from_toml_str`] and [`Config::validate`] return a config
/// or a one-line error and never panic; a valid config printed by [`Config::annotated`] (what
/// `wmr-nav config` prints) reads back as the same config.
pub fn check(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let config = match Config::from_toml_str(text) {
        Ok(c) => c,
        Err(e) => {
            assert!(!e.to_string().contains('\n'), "{e}");
            return;
        }
    };
    if let Err(e) = config.validate() {
        assert!(!e.to_string().contains('\n'), "{e}");
        return;
    }
    let printed = config.annotated();
    let back = Config::from_toml_str(&printed)
        .unwrap_or_else(|e| panic!("the printed config does not read back: {e}\n{printed}"));
    // Compared as JSON, where NaN fields (which `validate` may leave alone) compare equal.
    let json = |c: &Config| serde_json::to_value(c).unwrap();
    assert_eq!(json(&back), json(&config), "{printed}");
}
