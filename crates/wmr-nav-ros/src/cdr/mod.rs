//! CDR, the serialisation of ROS 2 messages: XCDR1 (classic OMG CDR) little-endian, as rmw
//! implementations write it and rosbag2 stores it.
//!
//! A serialised message is a 4-byte encapsulation header (`00 01 00 00`: representation
//! `CDR_LE`, options 0) followed by the fields in declaration order. Each primitive is aligned to
//! its own size (1, 2, 4 or 8 bytes) counted from the end of the header; a string is a `u32`
//! length that includes the terminating NUL, its bytes and the NUL; a sequence (`T[]`) is a `u32`
//! element count and the elements; a fixed array (`T[N]`) is the elements alone.
//!
//! # References
//! OMG, *Common Object Request Broker Architecture*, Part 2, Sect. 9.3 (CDR transfer syntax);
//! OMG, *DDS-XTypes* 1.3, Sect. 7.4.3 (XCDR1 and the encapsulation identifiers).
//!
//! - [`writer`]: [`CdrWriter`]; [`reader`]: [`CdrReader`] and [`CdrError`].

pub mod reader;
pub mod writer;

pub use reader::{CdrError, CdrReader};
pub use writer::CdrWriter;

/// The encapsulation header of little-endian XCDR1 data (`CDR_LE`, no options).
pub const CDR_LE_HEADER: [u8; 4] = [0x00, 0x01, 0x00, 0x00];

#[cfg(test)]
mod tests;
