//! [`CdrReader`]: little-endian XCDR1 deserialisation, and [`CdrError`].

use super::CDR_LE_HEADER;
use thiserror::Error;

/// Why bytes are not a valid serialised message of the expected type.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum CdrError {
    /// Fewer than the 4 bytes of the encapsulation header.
    #[error("CDR data of {len} bytes has no encapsulation header")]
    NoHeader {
        /// Bytes present.
        len: usize,
    },
    /// An encapsulation other than little-endian XCDR1 (`00 01`).
    #[error("unsupported CDR encapsulation {0:02x} {1:02x} (only little-endian XCDR1, 00 01)")]
    Encapsulation(u8, u8),
    /// The data ends inside a value.
    #[error("CDR data truncated: {need} bytes needed at offset {at}, {len} bytes in all")]
    Truncated {
        /// Offset in the body (after the header).
        at: usize,
        /// Bytes the value needs.
        need: usize,
        /// Body length.
        len: usize,
    },
    /// A string without its terminating NUL, or not UTF-8.
    #[error("bad CDR string at offset {at}")]
    BadString {
        /// Offset of its length in the body.
        at: usize,
    },
    /// A fixed-size field of a message does not have its size.
    #[error("bad CDR value: {0}")]
    BadValue(String),
    /// Bytes left over after the message (more than alignment padding).
    #[error("{extra} bytes left after the message")]
    Trailing {
        /// Bytes left.
        extra: usize,
    },
}

/// Reads the values of one serialised message in order, checking alignment padding and bounds.
///
/// ```
/// use wmr_nav_ros::cdr::CdrReader;
/// let bytes = [0, 1, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xf0, 0x3f];
/// let mut r = CdrReader::new(&bytes).unwrap();
/// assert_eq!(r.u8().unwrap(), 7);
/// assert_eq!(r.f64().unwrap(), 1.0);
/// r.finish().unwrap();
/// ```
#[derive(Debug, Clone)]
pub struct CdrReader<'a> {
    body: &'a [u8],
    pos: usize,
}

impl<'a> CdrReader<'a> {
    /// A reader over a whole serialised message, header included.
    ///
    /// # Errors
    /// [`CdrError::NoHeader`], or [`CdrError::Encapsulation`] for anything but little-endian
    /// XCDR1.
    pub fn new(bytes: &'a [u8]) -> Result<Self, CdrError> {
        if bytes.len() < CDR_LE_HEADER.len() {
            return Err(CdrError::NoHeader { len: bytes.len() });
        }
        if bytes[..2] != CDR_LE_HEADER[..2] {
            return Err(CdrError::Encapsulation(bytes[0], bytes[1]));
        }
        Ok(Self { body: &bytes[CDR_LE_HEADER.len()..], pos: 0 })
    }

    /// Checks that at most alignment padding (under 4 bytes, as some writers pad the end) is
    /// left.
    ///
    /// # Errors
    /// [`CdrError::Trailing`].
    pub fn finish(&self) -> Result<(), CdrError> {
        let extra = self.body.len() - self.pos;
        if extra >= 4 {
            return Err(CdrError::Trailing { extra });
        }
        Ok(())
    }

    fn take(&mut self, align: usize, n: usize) -> Result<&'a [u8], CdrError> {
        let start = self.pos.div_ceil(align) * align;
        let end = start
            .checked_add(n)
            .filter(|&e| e <= self.body.len())
            .ok_or(CdrError::Truncated { at: start, need: n, len: self.body.len() })?;
        self.pos = end;
        Ok(&self.body[start..end])
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], CdrError> {
        let s = self.take(N, N)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }

    /// A `bool` (any non-zero byte is true).
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn bool(&mut self) -> Result<bool, CdrError> {
        Ok(self.u8()? != 0)
    }

    /// A `uint8`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn u8(&mut self) -> Result<u8, CdrError> {
        Ok(self.array::<1>()?[0])
    }

    /// An `int32`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn i32(&mut self) -> Result<i32, CdrError> {
        Ok(i32::from_le_bytes(self.array()?))
    }

    /// A `uint32`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn u32(&mut self) -> Result<u32, CdrError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    /// A `float32`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn f32(&mut self) -> Result<f32, CdrError> {
        Ok(f32::from_le_bytes(self.array()?))
    }

    /// A `float64`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn f64(&mut self) -> Result<f64, CdrError> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// A sequence length, checked against the bytes left (each element takes at least
    /// `min_size` bytes), so a corrupt length cannot make the caller allocate without bound.
    ///
    /// # Errors
    /// [`CdrError::Truncated`] if the bytes left cannot hold that many elements.
    pub fn len(&mut self, min_size: usize) -> Result<usize, CdrError> {
        let n = self.u32()? as usize;
        let left = self.body.len() - self.pos;
        if n.saturating_mul(min_size) > left {
            return Err(CdrError::Truncated {
                at: self.pos,
                need: n.saturating_mul(min_size),
                len: self.body.len(),
            });
        }
        Ok(n)
    }

    /// A `string`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`], or [`CdrError::BadString`] for a zero length, a missing NUL or
    /// bytes that are not UTF-8.
    pub fn string(&mut self) -> Result<String, CdrError> {
        let at = self.pos;
        let n = self.len(1)?;
        let bytes = self.take(1, n)?;
        match bytes.split_last() {
            Some((0, text)) => {
                String::from_utf8(text.to_vec()).map_err(|_| CdrError::BadString { at })
            }
            _ => Err(CdrError::BadString { at }),
        }
    }

    /// A `float64[N]`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn f64_array<const N: usize>(&mut self) -> Result<[f64; N], CdrError> {
        let mut a = [0.0; N];
        for x in &mut a {
            *x = self.f64()?;
        }
        Ok(a)
    }

    /// A `float64[]`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn f64_seq(&mut self) -> Result<Vec<f64>, CdrError> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }

    /// A `float32[]`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn f32_seq(&mut self) -> Result<Vec<f32>, CdrError> {
        let n = self.len(4)?;
        (0..n).map(|_| self.f32()).collect()
    }

    /// An `int8[]`.
    ///
    /// # Errors
    /// [`CdrError::Truncated`].
    pub fn i8_seq(&mut self) -> Result<Vec<i8>, CdrError> {
        let n = self.len(1)?;
        Ok(self.take(1, n)?.iter().map(|b| i8::from_le_bytes([*b])).collect())
    }
}
