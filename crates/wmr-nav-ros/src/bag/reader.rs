//! [`Bag`]: a rosbag2 folder opened for reading, in MCAP or sqlite3 storage, its topics and
//! their messages in time order.

use super::metadata::{parse_metadata, Metadata};
use super::{mcap_storage, sqlite_storage};
use crate::error::BagError;
use crate::msg::{decode, RosMessage};
use std::path::{Path, PathBuf};

/// A topic of a bag.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicInfo {
    /// Its name.
    pub name: String,
    /// Its message type, `pkg/msg/Type`.
    pub ty: String,
    /// Its serialisation (`cdr`).
    pub serialization: String,
    /// Messages on it, as the metadata says.
    pub count: u64,
}

/// One serialised message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawMessage {
    /// When the bag received it, ns.
    pub t_ns: u64,
    /// Its CDR bytes.
    pub data: Vec<u8>,
}

/// An open bag.
#[derive(Debug, Clone)]
pub struct Bag {
    dir: PathBuf,
    meta: Metadata,
    topics: Vec<TopicInfo>,
}

impl Bag {
    /// Opens the bag folder `dir` (reads its `metadata.yaml`).
    ///
    /// # Errors
    /// [`BagError::NotABag`] without `metadata.yaml`; [`BagError::Metadata`] for metadata that is
    /// not rosbag2's; [`BagError::Unsupported`] for storage other than `mcap` and `sqlite3` or
    /// files compressed whole.
    pub fn open(dir: impl AsRef<Path>) -> Result<Self, BagError> {
        let dir = dir.as_ref().to_path_buf();
        let path = dir.join("metadata.yaml");
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(BagError::NotABag { path: dir });
            }
            Err(e) => return Err(BagError::io(&path)(e)),
        };
        let meta = parse_metadata(&path, &text)?;
        let unsupported = |what, value: &str| BagError::Unsupported {
            path: dir.clone(),
            what,
            value: value.into(),
        };
        if !matches!(meta.storage.as_str(), "mcap" | "sqlite3") {
            return Err(unsupported("storage", &meta.storage));
        }
        if let Some(f) = meta.files.iter().find(|f| f.ends_with(".zstd")) {
            return Err(unsupported("file compression of", f));
        }
        let topics = meta
            .topics
            .iter()
            .map(|(name, ty, ser, count)| TopicInfo {
                name: name.clone(),
                ty: ty.clone(),
                serialization: ser.clone(),
                count: *count,
            })
            .collect();
        Ok(Self { dir, meta, topics })
    }

    /// The bag folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// The storage: `mcap` or `sqlite3`.
    pub fn storage(&self) -> &str {
        &self.meta.storage
    }

    /// The topics, as the metadata lists them.
    pub fn topics(&self) -> &[TopicInfo] {
        &self.topics
    }

    /// The topic `name`.
    ///
    /// # Errors
    /// [`BagError::MissingTopic`] naming the topics there are.
    pub fn topic(&self, name: &str) -> Result<&TopicInfo, BagError> {
        self.topics.iter().find(|t| t.name == name).ok_or_else(|| BagError::MissingTopic {
            path: self.dir.clone(),
            topic: name.into(),
            available: self.topics.iter().map(|t| t.name.as_str()).collect::<Vec<_>>().join(", "),
        })
    }

    /// The messages of `topic` in time order (ties in storage order), read from every storage
    /// file.
    ///
    /// # Errors
    /// [`BagError::MissingTopic`]; [`BagError::Unsupported`] for a serialisation other than
    /// CDR; [`BagError::Mcap`], [`BagError::Sqlite`] or [`BagError::Io`] for storage that cannot
    /// be read.
    pub fn raw(&self, topic: &str) -> Result<Vec<RawMessage>, BagError> {
        let info = self.topic(topic)?;
        if info.serialization != "cdr" {
            let value = info.serialization.clone();
            return Err(BagError::Unsupported {
                path: self.dir.clone(),
                what: "serialization",
                value,
            });
        }
        let mut out = Vec::new();
        for f in &self.meta.files {
            let path = self.dir.join(f);
            match self.meta.storage.as_str() {
                "mcap" => mcap_storage::read_topic(&path, topic, &mut out)?,
                _ => sqlite_storage::read_topic(&path, topic, &mut out)?,
            }
        }
        out.sort_by_key(|m| m.t_ns);
        Ok(out)
    }

    /// The messages of `topic`, deserialised as `T`, with their receive times, ns.
    ///
    /// # Errors
    /// [`BagError::WrongType`] if the topic holds another type; [`BagError::Message`] for a
    /// message that is not a valid `T`; those of [`Bag::raw`].
    pub fn read<T: RosMessage>(&self, topic: &str) -> Result<Vec<(u64, T)>, BagError> {
        self.expect_type(topic, &[T::TYPE])?;
        self.decode_all(topic)
    }

    /// Checks that `topic` holds one of `types`, and returns which.
    ///
    /// # Errors
    /// [`BagError::MissingTopic`], [`BagError::WrongType`].
    pub fn expect_type(&self, topic: &str, types: &[&str]) -> Result<&str, BagError> {
        let info = self.topic(topic)?;
        if types.contains(&info.ty.as_str()) {
            return Ok(&info.ty);
        }
        Err(BagError::WrongType {
            path: self.dir.clone(),
            topic: topic.into(),
            found: info.ty.clone(),
            expected: types.join(" or "),
        })
    }

    /// The messages of `topic` deserialised as `T`, without checking the topic's type name.
    fn decode_all<T: RosMessage>(&self, topic: &str) -> Result<Vec<(u64, T)>, BagError> {
        self.raw(topic)?
            .into_iter()
            .enumerate()
            .map(|(index, m)| {
                decode::<T>(&m.data).map(|msg| (m.t_ns, msg)).map_err(|source| BagError::Message {
                    path: self.dir.clone(),
                    topic: topic.into(),
                    ty: T::TYPE.into(),
                    index,
                    source,
                })
            })
            .collect()
    }
}
