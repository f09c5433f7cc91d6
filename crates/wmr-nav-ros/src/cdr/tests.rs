//! CDR against byte sequences worked out by hand from the rules in [`super`], and round trips of
//! every message type.

use super::*;
use crate::msg::*;

const H: [u8; 4] = CDR_LE_HEADER;

fn with_header(body: &[u8]) -> Vec<u8> {
    [&H[..], body].concat()
}

#[test]
fn time_is_two_aligned_words() {
    let t = Time { sec: 1, nanosec: 5 };
    assert_eq!(encode_part(&t), with_header(&[1, 0, 0, 0, 5, 0, 0, 0]));
}

fn encode_part<T: CdrField>(v: &T) -> Vec<u8> {
    let mut w = CdrWriter::new();
    v.write(&mut w);
    w.into_bytes()
}

#[test]
fn strings_count_their_nul_and_an_empty_string_is_one_byte() {
    let h = Header::new(Time { sec: 2, nanosec: 0 }, "map");
    assert_eq!(
        encode_part(&h),
        with_header(&[2, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0, b'm', b'a', b'p', 0])
    );
    let mut w = CdrWriter::new();
    w.string("");
    assert_eq!(w.into_bytes(), with_header(&[1, 0, 0, 0, 0]));
}

#[test]
fn a_double_after_an_odd_string_is_padded_to_eight() {
    // Header with "odom" ends at body offset 17; position.x starts at 24.
    let p = PoseStamped {
        header: Header::new(Time { sec: 0, nanosec: 0 }, "odom"),
        pose: Pose {
            position: Point { x: 1.0, y: 0.0, z: 0.0 },
            orientation: Quaternion::default(),
        },
    };
    let bytes = encode(&p);
    let body = &bytes[4..];
    assert_eq!(&body[8..17], &[5, 0, 0, 0, b'o', b'd', b'o', b'm', 0]);
    assert_eq!(&body[17..24], &[0; 7]);
    assert_eq!(&body[24..32], &1.0f64.to_le_bytes());
    assert_eq!(body.len(), 24 + 7 * 8);
    assert_eq!(&body[24 + 6 * 8..], &1.0f64.to_le_bytes()); // w of the identity
}

#[test]
fn a_word_after_a_byte_is_padded_to_four_and_sequences_carry_counts() {
    let mut w = CdrWriter::new();
    w.u8(9);
    w.u32(0x0102_0304);
    w.i8_seq(&[-1, 100]);
    w.f32_seq(&[1.5]);
    let want = [9, 0, 0, 0, 4, 3, 2, 1, 2, 0, 0, 0, 0xff, 100, 0, 0, 1, 0, 0, 0, 0, 0, 0xc0, 0x3f];
    assert_eq!(w.into_bytes(), with_header(&want));
}

#[test]
fn a_float_sequence_after_a_count_is_padded_to_eight() {
    let a = Float64MultiArray::vector("", vec![2.0]);
    // dim count 1 | label len 1, NUL | pad 3 | size 1 | stride 1 | data_offset 0 | count 1 | pad 4 | 2.0
    let mut want =
        vec![1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0];
    want.extend([0; 4]);
    want.extend(2.0f64.to_le_bytes());
    assert_eq!(encode(&a), with_header(&want));
    assert_eq!(decode::<Float64MultiArray>(&with_header(&want)).unwrap(), a);
}

#[test]
fn bad_data_gives_typed_errors() {
    assert_eq!(CdrReader::new(&[0, 1]).unwrap_err(), CdrError::NoHeader { len: 2 });
    assert_eq!(CdrReader::new(&[0, 0, 0, 0]).unwrap_err(), CdrError::Encapsulation(0, 0));
    let t = with_header(&[1, 0, 0, 0, 5, 0]);
    assert!(matches!(decode::<TwistStamped>(&t), Err(CdrError::Truncated { .. })));
    // A string whose last byte is not NUL.
    let s = with_header(&[0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, b'a', b'b']);
    let mut r = CdrReader::new(&s).unwrap();
    r.u32().unwrap();
    r.u32().unwrap();
    assert_eq!(r.string().unwrap_err(), CdrError::BadString { at: 8 });
    // A sequence claiming 2^32 - 1 elements fails before allocating.
    let huge = with_header(&[0xff, 0xff, 0xff, 0xff]);
    assert!(matches!(CdrReader::new(&huge).unwrap().f64_seq(), Err(CdrError::Truncated { .. })));
    // Padding after a message is accepted, more is not.
    let mut ok = encode(&Time::default().wrap());
    ok.extend([0; 3]);
    assert!(decode::<Wrapped>(&ok).is_ok());
    ok.push(0);
    assert_eq!(decode::<Wrapped>(&ok).unwrap_err(), CdrError::Trailing { extra: 4 });
}

/// A Time as a message, for the padding test.
#[derive(Debug, PartialEq)]
struct Wrapped(Time);
impl CdrField for Wrapped {
    fn write(&self, w: &mut CdrWriter) {
        self.0.write(w);
    }
    fn read(r: &mut CdrReader<'_>) -> Result<Self, CdrError> {
        Ok(Self(Time::read(r)?))
    }
}
impl RosMessage for Wrapped {
    const TYPE: &'static str = "test/msg/Wrapped";
}
trait Wrap {
    fn wrap(self) -> Wrapped;
}
impl Wrap for Time {
    fn wrap(self) -> Wrapped {
        Wrapped(self)
    }
}

fn round_trip<T: RosMessage + PartialEq + std::fmt::Debug>(m: T) {
    let bytes = encode(&m);
    assert_eq!(decode::<T>(&bytes).unwrap(), m, "{}", T::TYPE);
    // Every prefix is an error, never a panic or a wrong message.
    for n in 0..bytes.len() {
        assert!(decode::<T>(&bytes[..n]).is_err(), "{} cut at {n}", T::TYPE);
    }
}

#[test]
fn every_message_type_round_trips() {
    let stamp = Time { sec: 12, nanosec: 345 };
    let h = Header::new(stamp, "base_link");
    let pose = Pose::planar(wmr_nav::geom::Pose::new(1.0, -2.0, 0.3));
    let twist = Twist::unicycle(0.4, -0.2);
    let mut cov = [0.0; 36];
    cov[35] = 0.5;
    round_trip(Odometry {
        header: h.clone(),
        child_frame_id: "x".into(),
        pose: PoseWithCovariance { pose, covariance: cov },
        twist: TwistWithCovariance { twist, covariance: cov },
    });
    round_trip(TwistStamped { header: h.clone(), twist });
    round_trip(twist);
    round_trip(Vector3Stamped { header: h.clone(), vector: Vector3 { x: 1.0, y: 2.0, z: 3.0 } });
    round_trip(Path { header: h.clone(), poses: vec![PoseStamped { header: h.clone(), pose }; 3] });
    let tf = TransformStamped {
        header: h.clone(),
        child_frame_id: "odom".into(),
        transform: Transform::planar(wmr_nav::geom::Pose::new(0.1, 0.2, -1.0)),
    };
    round_trip(TfMessage { transforms: vec![tf.clone(), tf] });
    round_trip(LaserScan {
        header: h.clone(),
        angle_min: -1.0,
        angle_max: 1.0,
        angle_increment: 0.5,
        range_max: 5.0,
        ranges: vec![1.0, f32::INFINITY, 2.5, 3.0, 0.1],
        ..LaserScan::default()
    });
    let info =
        MapMetaData { map_load_time: stamp, resolution: 0.05, width: 3, height: 1, origin: pose };
    round_trip(OccupancyGrid { header: h, info, data: vec![-1, 0, 100] });
    round_trip(Float64MultiArray::vector("a", vec![1.0, 2.0]));
}

#[test]
fn yaw_survives_the_quaternion() {
    for yaw in [-3.0, -1.0, 0.0, 0.5, 3.1] {
        assert!((Quaternion::from_yaw(yaw).yaw() - yaw).abs() < 1e-12);
    }
}
