//! The floor missions give the numbers recorded before the mission moved into the library (and
//! became a stepped state machine): `navigate --map builtin:floor` and the three Example 2 runs of
//! `demo`, recorded by the command line of that version (timings left out).

use serde_json::Value;
use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::mission::{self, MissionBuilder, Site};

fn recorded() -> Value {
    serde_json::from_str(include_str!("data/floor_missions.json")).unwrap()
}

/// Every recorded field of `want` is in `got` with the same value (numbers to 1e-12 relative,
/// the JSON text's precision).
fn assert_same(name: &str, want: &Value, got: &Value) {
    match (want, got) {
        (Value::Object(w), Value::Object(g)) => {
            for (k, wv) in w {
                let gv = g.get(k).unwrap_or_else(|| panic!("{name}: no field `{k}`"));
                assert_same(&format!("{name}.{k}"), wv, gv);
            }
        }
        (Value::Array(w), Value::Array(g)) => {
            assert_eq!(w.len(), g.len(), "{name}: length");
            for (i, (wv, gv)) in w.iter().zip(g).enumerate() {
                assert_same(&format!("{name}[{i}]"), wv, gv);
            }
        }
        (Value::Number(w), Value::Number(g)) => {
            let (w, g) = (w.as_f64().unwrap(), g.as_f64().unwrap());
            assert!((w - g).abs() <= 1e-12 * w.abs().max(1.0), "{name}: recorded {w}, got {g}");
        }
        _ => assert_eq!(want, got, "{name}"),
    }
}

fn summary(config: &Config, example2: bool) -> Value {
    let mut b = MissionBuilder::new(config, Site::floor());
    if example2 {
        b = b.example2();
    }
    let r = mission::run(&b.build().unwrap(), |_| {}).unwrap();
    serde_json::to_value(r.summary()).unwrap()
}

#[test]
fn navigate_on_the_floor_matches_the_recording() {
    let want = &recorded()["navigate_floor_tsk"];
    assert_same("navigate", want, &summary(&Config::default(), false));
}

#[test]
fn example2_on_the_floor_matches_the_recording_for_every_controller() {
    for k in ControllerKind::ALL {
        let mut config = Config::default();
        config.mission.controller = k;
        let want = &recorded()[format!("example2_floor_{}", k.name())];
        assert_same(&format!("example2 {}", k.name()), want, &summary(&config, true));
    }
}
