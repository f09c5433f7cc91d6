//! The one shape of a parameter error: which parameter, the value it had, and the rule it broke.
//!
//! Every `validate()` of the library (maps, cost layers, robot, controllers, simulator and
//! scenarios, sensor, trajectories, mission) reports an out-of-range parameter as an
//! [`InvalidParam`]; each area's error enum wraps it transparently in its `Invalid` variant, so
//! the message is the same wherever it surfaces:
//!
//! ```
//! use wmr_nav::param::InvalidParam;
//! use wmr_nav::sim::SimParams;
//!
//! let e = SimParams { dt_plant: -1.0, ..SimParams::default() }.substeps().unwrap_err();
//! assert_eq!(e.to_string(), "`sim.dt_plant` = -1: must be finite and > 0");
//! let p = InvalidParam::new("sim.dt_plant", -1.0, "finite and > 0");
//! assert_eq!(e, wmr_nav::sim::SimError::Invalid(p));
//! ```
//!
//! Names are written as in the configuration file (`table.field`), except where a value is not
//! read from one (the dynamics K are `k1`..`k6`, as in eq. (6)).

use std::borrow::Cow;
use std::fmt::Display;

/// The rule "finite and > 0".
pub const POSITIVE: &str = "finite and > 0";
/// The rule "finite and >= 0".
pub const NON_NEGATIVE: &str = "finite and >= 0";
/// The rule "finite".
pub const FINITE: &str = "finite";

/// A parameter whose value breaks its rule. Displayed as ``"`name` = value: must be rule"``.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{name}` = {value}: must be {rule}")]
pub struct InvalidParam {
    /// The parameter, as written in the configuration (`table.field`).
    pub name: &'static str,
    /// Its value, as displayed.
    pub value: String,
    /// What it must be: the text after "must be".
    pub rule: Cow<'static, str>,
}

impl InvalidParam {
    /// The parameter `name` with `value` breaks `rule` (the text after "must be").
    pub fn new(
        name: &'static str,
        value: impl Display,
        rule: impl Into<Cow<'static, str>>,
    ) -> Self {
        Self { name, value: value.to_string(), rule: rule.into() }
    }
}

/// `Ok` if `ok`, else the parameter `name` with `value` breaks `rule`.
///
/// # Errors
/// [`InvalidParam`] when `ok` is false.
#[inline]
pub fn require(
    ok: bool,
    name: &'static str,
    value: impl Display,
    rule: &'static str,
) -> Result<(), InvalidParam> {
    if ok {
        Ok(())
    } else {
        Err(InvalidParam::new(name, value, rule))
    }
}

/// True if `v` is finite and > 0 (the rule [`POSITIVE`]).
#[inline]
pub fn is_positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

/// True if `v` is finite and >= 0 (the rule [`NON_NEGATIVE`]).
#[inline]
pub fn is_non_negative(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// Checks `v` is finite and > 0 ([`POSITIVE`]).
///
/// # Errors
/// [`InvalidParam`] naming `name` otherwise.
#[inline]
pub fn positive(name: &'static str, v: f64) -> Result<(), InvalidParam> {
    require(is_positive(v), name, v, POSITIVE)
}

/// Checks `v` is finite and >= 0 ([`NON_NEGATIVE`]).
///
/// # Errors
/// [`InvalidParam`] naming `name` otherwise.
#[inline]
pub fn non_negative(name: &'static str, v: f64) -> Result<(), InvalidParam> {
    require(is_non_negative(v), name, v, NON_NEGATIVE)
}

/// Checks `v` is finite ([`FINITE`]).
///
/// # Errors
/// [`InvalidParam`] naming `name` otherwise.
#[inline]
pub fn finite(name: &'static str, v: f64) -> Result<(), InvalidParam> {
    require(v.is_finite(), name, v, FINITE)
}

/// Checks every element of `v` with `ok` (e.g. [`is_positive`] for [`POSITIVE`]); the error
/// shows the whole array and `rule` with ", each" appended.
///
/// # Errors
/// [`InvalidParam`] naming `name` if an element fails.
pub fn each<const N: usize>(
    name: &'static str,
    v: &[f64; N],
    ok: impl Fn(f64) -> bool,
    rule: &'static str,
) -> Result<(), InvalidParam> {
    if v.iter().all(|&x| ok(x)) {
        Ok(())
    } else {
        Err(InvalidParam::new(name, format!("{v:?}"), format!("{rule}, each")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_state_name_value_and_rule() {
        assert_eq!(positive("a.b", 1.0), Ok(()));
        let e = positive("a.b", f64::NAN).unwrap_err();
        assert_eq!(e.to_string(), "`a.b` = NaN: must be finite and > 0");
        assert_eq!(
            non_negative("x", -0.5).unwrap_err().to_string(),
            "`x` = -0.5: must be finite and >= 0"
        );
        assert!(non_negative("x", 0.0).is_ok() && finite("x", -3.0).is_ok());
        assert_eq!(finite("x", f64::INFINITY).unwrap_err().value, "inf");
        let e = each("k", &[1.0, 0.0], is_positive, POSITIVE).unwrap_err();
        assert_eq!(e.to_string(), "`k` = [1.0, 0.0]: must be finite and > 0, each");
        assert!(each("k", &[1.0, 2.0], is_positive, POSITIVE).is_ok());
        assert!(each("k", &[1.0, f64::INFINITY], is_positive, POSITIVE).is_err());
    }
}
