//! `metadata.yaml` of a rosbag2 bag: written in version 9 (the layout of rosbag2 in Jazzy and
//! Kilted: `offered_qos_profiles` as a YAML list, `type_description_hash` per topic, `ros_distro`,
//! `custom_data`), read in versions 4 to 9 (only the storage, files and topics are needed).

use super::qos::Qos;
use crate::error::BagError;
use std::path::Path;
use yaml_rust2::{Yaml, YamlLoader};

/// The metadata version written.
pub const VERSION: u32 = 9;

/// A topic as the writer records it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TopicEntry {
    pub(crate) name: String,
    pub(crate) ty: String,
    pub(crate) qos: Qos,
    pub(crate) count: u64,
}

/// A storage file as the writer records it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FileEntry {
    pub(crate) path: String,
    pub(crate) start_ns: u64,
    pub(crate) duration_ns: u64,
    pub(crate) messages: u64,
}

/// What the reader needs from `metadata.yaml`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Metadata {
    /// The metadata version.
    pub version: u32,
    /// `mcap` or `sqlite3`.
    pub storage: String,
    /// The storage files, relative to the bag folder.
    pub files: Vec<String>,
    /// `(name, type, serialization_format, message_count)` of each topic.
    pub topics: Vec<(String, String, String, u64)>,
}

/// The text of `metadata.yaml` for a bag of `files` in `storage`.
pub(crate) fn write_metadata(storage: &str, topics: &[TopicEntry], files: &[FileEntry]) -> String {
    let start = files.iter().map(|f| f.start_ns).min().unwrap_or(0);
    let end = files.iter().map(|f| f.start_ns + f.duration_ns).max().unwrap_or(0);
    let count: u64 = topics.iter().map(|t| t.count).sum();
    let mut s = String::from("rosbag2_bagfile_information:\n");
    s += &format!("  version: {VERSION}\n  storage_identifier: {storage}\n");
    s += &format!("  duration:\n    nanoseconds: {}\n", end - start);
    s += &format!("  starting_time:\n    nanoseconds_since_epoch: {start}\n");
    s += &format!("  message_count: {count}\n  topics_with_message_count:\n");
    for t in topics {
        s += &format!("    - topic_metadata:\n        name: {}\n        type: {}\n", t.name, t.ty);
        s += "        serialization_format: cdr\n        offered_qos_profiles:\n";
        s += &format!("          - {}\n", t.qos.to_yaml());
        s += &format!("        type_description_hash: \"\"\n      message_count: {}\n", t.count);
    }
    s += "  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n";
    for f in files {
        s += &format!("    - {}\n", f.path);
    }
    s += "  files:\n";
    for f in files {
        s += &format!("    - path: {}\n      starting_time:\n", f.path);
        s += &format!("        nanoseconds_since_epoch: {}\n      duration:\n", f.start_ns);
        s += &format!(
            "        nanoseconds: {}\n      message_count: {}\n",
            f.duration_ns, f.messages
        );
    }
    s += "  custom_data:\n    generator: wmr-nav\n  ros_distro: \"\"\n";
    s
}

/// The bag's metadata as the MCAP file embeds it (a Metadata record `rosbag2`, key
/// `serialized_metadata`): the mapping under `rosbag2_bagfile_information`, unindented.
pub(crate) fn serialized_metadata(yaml: &str) -> String {
    yaml.lines().skip(1).map(|l| l.strip_prefix("  ").unwrap_or(l)).collect::<Vec<_>>().join("\n")
}

/// Parses `metadata.yaml` at `path`.
///
/// # Errors
/// [`BagError::Metadata`] for text that is not rosbag2 metadata of version 4 to 9.
pub fn parse_metadata(path: &Path, text: &str) -> Result<Metadata, BagError> {
    let bad = |reason: &str| BagError::Metadata { path: path.to_path_buf(), reason: reason.into() };
    let docs = YamlLoader::load_from_str(text).map_err(|e| bad(&format!("not YAML: {e}")))?;
    let info = docs.first().map(|d| &d["rosbag2_bagfile_information"]);
    let info = info
        .filter(|i| i.as_hash().is_some())
        .ok_or_else(|| bad("no rosbag2_bagfile_information"))?;
    let version = info["version"].as_i64().ok_or_else(|| bad("no version"))?;
    if !(4..=9).contains(&version) {
        return Err(bad(&format!("version {version} (4 to 9 are read)")));
    }
    let storage =
        string(&info["storage_identifier"]).ok_or_else(|| bad("no storage_identifier"))?;
    let files =
        info["relative_file_paths"].as_vec().ok_or_else(|| bad("no relative_file_paths"))?;
    let files = files
        .iter()
        .map(string)
        .collect::<Option<Vec<_>>>()
        .ok_or_else(|| bad("a file path is not a string"))?;
    let list = info["topics_with_message_count"]
        .as_vec()
        .ok_or_else(|| bad("no topics_with_message_count"))?;
    let mut topics = Vec::with_capacity(list.len());
    for t in list {
        let m = &t["topic_metadata"];
        let field = |k: &str| string(&m[k]).ok_or_else(|| bad(&format!("a topic without {k}")));
        let count = t["message_count"].as_i64().and_then(|c| u64::try_from(c).ok());
        let count = count.ok_or_else(|| bad("a topic without message_count"))?;
        topics.push((field("name")?, field("type")?, field("serialization_format")?, count));
    }
    Ok(Metadata { version: version as u32, storage, files, topics })
}

fn string(y: &Yaml) -> Option<String> {
    y.as_str().map(str::to_string)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_metadata_parses_back() {
        let topics = [
            TopicEntry {
                name: "/map".into(),
                ty: "nav_msgs/msg/OccupancyGrid".into(),
                qos: Qos::latched(),
                count: 2,
            },
            TopicEntry {
                name: "/odom".into(),
                ty: "nav_msgs/msg/Odometry".into(),
                qos: Qos::default(),
                count: 5,
            },
        ];
        let files =
            [FileEntry { path: "b_0.mcap".into(), start_ns: 10, duration_ns: 90, messages: 7 }];
        let text = write_metadata("mcap", &topics, &files);
        let m = parse_metadata(Path::new("metadata.yaml"), &text).unwrap();
        assert_eq!(m.version, 9);
        assert_eq!(m.storage, "mcap");
        assert_eq!(m.files, ["b_0.mcap"]);
        assert_eq!(m.topics[1], ("/odom".into(), "nav_msgs/msg/Odometry".into(), "cdr".into(), 5));
        let doc = &YamlLoader::load_from_str(&text).unwrap()[0]["rosbag2_bagfile_information"];
        let qos = &doc["topics_with_message_count"][0]["topic_metadata"]["offered_qos_profiles"][0];
        assert_eq!(qos["durability"].as_str(), Some("transient_local"));
        assert_eq!(qos["deadline"]["nsec"].as_i64(), Some(854_775_807));
        assert_eq!(doc["duration"]["nanoseconds"].as_i64(), Some(90));
    }

    #[test]
    fn foreign_or_broken_metadata_is_refused() {
        let p = Path::new("m.yaml");
        for text in ["a: [", "other: 1", "rosbag2_bagfile_information:\n  version: 3\n"] {
            assert!(matches!(parse_metadata(p, text), Err(BagError::Metadata { .. })), "{text}");
        }
    }
}
