//! [`CdrWriter`]: little-endian XCDR1 serialisation, header included.

use super::CDR_LE_HEADER;

/// Builds one serialised message: the encapsulation header, then each value written, aligned to
/// its size from the end of the header.
///
/// ```
/// use wmr_nav_ros::cdr::CdrWriter;
/// let mut w = CdrWriter::new();
/// w.u8(7);
/// w.f64(1.0);
/// assert_eq!(w.into_bytes(), [0, 1, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xf0, 0x3f]);
/// ```
#[derive(Debug, Clone)]
pub struct CdrWriter {
    buf: Vec<u8>,
}

impl Default for CdrWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl CdrWriter {
    /// An empty message (the header only).
    pub fn new() -> Self {
        Self { buf: CDR_LE_HEADER.to_vec() }
    }

    /// The serialised message.
    pub fn into_bytes(self) -> Vec<u8> {
        self.buf
    }

    /// Pads with zeros up to a multiple of `n` bytes from the end of the header.
    fn align(&mut self, n: usize) {
        let body = self.buf.len() - CDR_LE_HEADER.len();
        let pad = (n - body % n) % n;
        self.buf.resize(self.buf.len() + pad, 0);
    }

    /// A `bool` (one byte, 0 or 1).
    pub fn bool(&mut self, v: bool) {
        self.buf.push(u8::from(v));
    }

    /// A `uint8` / `byte` / `char`.
    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }

    /// An `int8`.
    pub fn i8(&mut self, v: i8) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// An `int32`.
    pub fn i32(&mut self, v: i32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `uint32`.
    pub fn u32(&mut self, v: u32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `float32`.
    pub fn f32(&mut self, v: f32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A `float64`.
    pub fn f64(&mut self, v: f64) {
        self.align(8);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    /// A sequence or string length.
    ///
    /// # Panics
    /// If `n` does not fit in a `u32` (no ROS message can hold that many elements).
    pub fn len(&mut self, n: usize) {
        self.u32(u32::try_from(n).expect("CDR lengths are 32-bit"));
    }

    /// A `string`: length with the NUL, bytes, NUL.
    pub fn string(&mut self, s: &str) {
        self.len(s.len() + 1);
        self.buf.extend_from_slice(s.as_bytes());
        self.buf.push(0);
    }

    /// A `float64[N]` (fixed size: no length).
    pub fn f64_array(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.f64(*x));
    }

    /// A `float64[]`.
    pub fn f64_seq(&mut self, v: &[f64]) {
        self.len(v.len());
        self.f64_array(v);
    }

    /// A `float32[]`.
    pub fn f32_seq(&mut self, v: &[f32]) {
        self.len(v.len());
        v.iter().for_each(|x| self.f32(*x));
    }

    /// An `int8[]`.
    pub fn i8_seq(&mut self, v: &[i8]) {
        self.len(v.len());
        self.buf.extend(v.iter().map(|x| x.to_le_bytes()[0]));
    }
}
