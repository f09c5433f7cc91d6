// The fuzz target `cdr` (fuzz/fuzz_targets/cdr.rs includes this file) and its corpus
// replay in `cargo test` (./mod.rs). No inner attributes or `//!` here: `include!` forbids them.

use wmr_nav_ros::msg::{
    decode, encode, Float64MultiArray, LaserScan, OccupancyGrid, Odometry, Path, PoseStamped,
    RosMessage, TfMessage, Twist, TwistStamped, Vector3Stamped,
};

fn check_as<T: RosMessage>(bytes: &[u8]) {
    match decode::<T>(bytes) {
        Ok(msg) => {
            let once = encode(&msg);
            let again = decode::<T>(&once)
                .unwrap_or_else(|e| panic!("{}: re-encoded message does not decode: {e}", T::TYPE));
            assert_eq!(encode(&again), once, "{}", T::TYPE);
        }
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
}

/// CDR decoding of every message type of the crate: the first byte picks the type, the rest is
/// the serialised message. Decoding returns the message or a one-line error and never panics; a
/// decoded message encodes to bytes that decode to a message encoding to the same bytes.
pub fn check(data: &[u8]) {
    let Some((&pick, bytes)) = data.split_first() else { return };
    match pick % 10 {
        0 => check_as::<OccupancyGrid>(bytes),
        1 => check_as::<Path>(bytes),
        2 => check_as::<Odometry>(bytes),
        3 => check_as::<PoseStamped>(bytes),
        4 => check_as::<Twist>(bytes),
        5 => check_as::<TwistStamped>(bytes),
        6 => check_as::<Vector3Stamped>(bytes),
        7 => check_as::<LaserScan>(bytes),
        8 => check_as::<TfMessage>(bytes),
        _ => check_as::<Float64MultiArray>(bytes),
    }
}
