//! `builtin_interfaces`: [`Time`].

use super::cdr_struct;

/// `builtin_interfaces/msg/Time`: seconds and nanoseconds (simulated time here).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Time {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds, 0..1e9.
    pub nanosec: u32,
}
cdr_struct!(Time { sec, nanosec });

impl Time {
    /// The time `ns` nanoseconds after zero.
    ///
    /// # Panics
    /// Past year 2038 (seconds beyond `i32`), as ROS's own type cannot hold it.
    pub fn from_nanos(ns: u64) -> Self {
        let sec = i32::try_from(ns / 1_000_000_000).expect("time within builtin_interfaces/Time");
        Self { sec, nanosec: (ns % 1_000_000_000) as u32 }
    }

    /// Nanoseconds since zero (negative times clamp to zero).
    pub fn nanos(&self) -> u64 {
        u64::try_from(self.sec).map_or(0, |s| s * 1_000_000_000 + u64::from(self.nanosec))
    }
}

/// Nanoseconds of a time in seconds (rounded; negative and non-finite times clamp to zero).
pub fn nanos_of_seconds(t: f64) -> u64 {
    if t.is_finite() && t > 0.0 {
        (t * 1e9).round() as u64
    } else {
        0
    }
}
