//! [`BagWriter`]: a rosbag2 folder with one MCAP file (profile `ros2`, CDR messages, `ros2msg`
//! schemas, zstd-compressed chunks) and `metadata.yaml`, written when the bag is finished.

use super::metadata::{serialized_metadata, write_metadata, FileEntry, TopicEntry};
use super::qos::Qos;
use crate::error::BagError;
use crate::msg::{encode, RosMessage};
use crate::schema::ros2msg;
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

/// A topic of a [`BagWriter`], typed by its message: only a `T` can be written to it.
#[derive(Debug)]
pub struct Topic<T> {
    index: usize,
    _type: PhantomData<fn(T)>,
}

impl<T> Clone for Topic<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Topic<T> {}

/// What a finished bag holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagSummary {
    /// The bag folder.
    pub dir: PathBuf,
    /// `(topic, type, messages)` in the order the topics were added.
    pub topics: Vec<(String, String, u64)>,
    /// Messages in all.
    pub messages: u64,
}

impl BagSummary {
    /// Messages on `topic` (0 if there is no such topic).
    pub fn count(&self, topic: &str) -> u64 {
        self.topics.iter().find(|t| t.0 == topic).map_or(0, |t| t.2)
    }
}

/// Writes a rosbag2 bag. Create it, add topics, write messages (with their receive times, ns),
/// then [`BagWriter::finish`] it; a bag dropped unfinished has no `metadata.yaml`.
///
/// ```
/// use wmr_nav_ros::bag::{Bag, BagWriter, Qos};
/// use wmr_nav_ros::msg::Twist;
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("run");
/// let mut bag = BagWriter::create(&path).unwrap();
/// let cmd = bag.add_topic::<Twist>("/cmd_vel", Qos::default()).unwrap();
/// bag.write(cmd, 1_000, &Twist::unicycle(0.5, 0.1)).unwrap();
/// assert_eq!(bag.finish().unwrap().count("/cmd_vel"), 1);
/// let back = Bag::open(&path).unwrap().read::<Twist>("/cmd_vel").unwrap();
/// assert_eq!(back, vec![(1_000, Twist::unicycle(0.5, 0.1))]);
/// ```
pub struct BagWriter {
    dir: PathBuf,
    file: PathBuf,
    mcap: mcap::Writer<BufWriter<File>>,
    topics: Vec<TopicEntry>,
    channels: Vec<u16>,
    first_ns: Option<u64>,
    last_ns: u64,
}

impl std::fmt::Debug for BagWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagWriter").field("dir", &self.dir).finish_non_exhaustive()
    }
}

impl BagWriter {
    /// Creates the bag folder `dir` (it must not exist, or be empty) and its MCAP file
    /// `<name>_0.mcap`, as `ros2 bag record` names it.
    ///
    /// # Errors
    /// [`BagError::Exists`] for a folder with files in it; [`BagError::Io`], [`BagError::Mcap`].
    pub fn create(dir: impl AsRef<Path>) -> Result<Self, BagError> {
        let dir = dir.as_ref().to_path_buf();
        if std::fs::read_dir(&dir).is_ok_and(|mut d| d.next().is_some()) {
            return Err(BagError::Exists { path: dir });
        }
        std::fs::create_dir_all(&dir).map_err(BagError::io(&dir))?;
        let name = dir.file_name().and_then(|n| n.to_str()).unwrap_or("bag");
        let file = dir.join(format!("{name}_0.mcap"));
        let out = BufWriter::new(File::create(&file).map_err(BagError::io(&file))?);
        let mcap = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("wmr-nav-ros ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .compression_threads(1)
            .create(out)
            .map_err(|source| BagError::Mcap { path: file.clone(), source })?;
        Ok(Self {
            dir,
            file,
            mcap,
            topics: Vec::new(),
            channels: Vec::new(),
            first_ns: None,
            last_ns: 0,
        })
    }

    /// Adds a topic of message type `T` with its offered QoS.
    ///
    /// # Errors
    /// [`BagError::UnknownType`] if `T` has no schema; [`BagError::Mcap`].
    pub fn add_topic<T: RosMessage>(&mut self, name: &str, qos: Qos) -> Result<Topic<T>, BagError> {
        let schema = ros2msg(T::TYPE).ok_or_else(|| BagError::UnknownType(T::TYPE.into()))?;
        let map_err = |source| BagError::Mcap { path: self.file.clone(), source };
        let schema_id =
            self.mcap.add_schema(T::TYPE, "ros2msg", schema.as_bytes()).map_err(map_err)?;
        let meta =
            BTreeMap::from([("offered_qos_profiles".to_string(), format!("- {}", qos.to_yaml()))]);
        let map_err = |source| BagError::Mcap { path: self.file.clone(), source };
        let channel = self.mcap.add_channel(schema_id, name, "cdr", &meta).map_err(map_err)?;
        self.channels.push(channel);
        self.topics.push(TopicEntry { name: name.into(), ty: T::TYPE.into(), qos, count: 0 });
        Ok(Topic { index: self.topics.len() - 1, _type: PhantomData })
    }

    /// Writes `msg` on `topic`, received at `t_ns` (the bag's clock: simulated time here).
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the file cannot be written.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: Topic<T>,
        t_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        let entry = &mut self.topics[topic.index];
        let header = mcap::records::MessageHeader {
            channel_id: self.channels[topic.index],
            sequence: u32::try_from(entry.count).unwrap_or(u32::MAX),
            log_time: t_ns,
            publish_time: t_ns,
        };
        entry.count += 1;
        self.first_ns = Some(self.first_ns.map_or(t_ns, |f| f.min(t_ns)));
        self.last_ns = self.last_ns.max(t_ns);
        let bytes = encode(msg);
        self.mcap
            .write_to_known_channel(&header, &bytes)
            .map_err(|source| BagError::Mcap { path: self.file.clone(), source })
    }

    /// Closes the MCAP file, with the bag's metadata in a Metadata record `rosbag2` (as rosbag2
    /// embeds it, so that the file alone is a bag), and writes `metadata.yaml`.
    ///
    /// # Errors
    /// [`BagError::Mcap`], [`BagError::Io`].
    pub fn finish(mut self) -> Result<BagSummary, BagError> {
        let start = self.first_ns.unwrap_or(0);
        let file_name = self.file.file_name().and_then(|n| n.to_str()).unwrap_or_default();
        let messages = self.topics.iter().map(|t| t.count).sum();
        let entry = FileEntry {
            path: file_name.to_string(),
            start_ns: start,
            duration_ns: self.last_ns.saturating_sub(start),
            messages,
        };
        let text = write_metadata("mcap", &self.topics, &[entry]);
        let record = mcap::records::Metadata {
            name: "rosbag2".into(),
            metadata: BTreeMap::from([("serialized_metadata".into(), serialized_metadata(&text))]),
        };
        let mcap_err = |source| BagError::Mcap { path: self.file.clone(), source };
        self.mcap.write_metadata(&record).map_err(mcap_err)?;
        let mcap_err = |source| BagError::Mcap { path: self.file.clone(), source };
        self.mcap.finish().map_err(mcap_err)?;
        let meta = self.dir.join("metadata.yaml");
        std::fs::write(&meta, text).map_err(BagError::io(&meta))?;
        let topics = self.topics.iter().map(|t| (t.name.clone(), t.ty.clone(), t.count)).collect();
        Ok(BagSummary { dir: self.dir, topics, messages })
    }
}
