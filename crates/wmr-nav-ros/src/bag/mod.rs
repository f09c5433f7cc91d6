//! rosbag2 bags: a folder with `metadata.yaml` and the storage files.
//!
//! - [`writer`]: [`BagWriter`], one MCAP file (CDR messages, `ros2msg` schemas) and the
//!   metadata (version 9, as rosbag2 of Jazzy and Kilted writes it).
//! - [`reader`]: [`Bag`], reading MCAP and sqlite3 storage ([`mcap_storage`],
//!   [`sqlite_storage`]) with the metadata parsed by [`metadata`].
//! - [`qos`]: the offered QoS profiles written to the metadata.

pub mod mcap_storage;
pub mod metadata;
pub mod qos;
pub mod reader;
pub mod sqlite_storage;
pub mod writer;

pub use qos::{Durability, Qos};
pub use reader::{Bag, RawMessage, TopicInfo};
pub use writer::{BagSummary, BagWriter, Topic};
