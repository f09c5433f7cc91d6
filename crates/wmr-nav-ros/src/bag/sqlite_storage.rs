//! Reading one topic's messages from a rosbag2 sqlite3 storage file (`topics` and `messages`
//! tables), opened read-only.

use super::reader::RawMessage;
use crate::error::BagError;
use rusqlite::{Connection, OpenFlags};
use std::path::Path;

/// Appends the messages of `topic` in the database `path` to `out`, in timestamp order.
///
/// # Errors
/// [`BagError::Io`] for a missing file; [`BagError::Sqlite`] for a file that is not a rosbag2
/// database (not sqlite, corrupt, or without its tables).
pub fn read_topic(path: &Path, topic: &str, out: &mut Vec<RawMessage>) -> Result<(), BagError> {
    std::fs::metadata(path).map_err(BagError::io(path))?;
    let err = |source| BagError::Sqlite { path: path.to_path_buf(), source };
    let db = Connection::open_with_flags(path, OpenFlags::SQLITE_OPEN_READ_ONLY).map_err(err)?;
    let mut q = db
        .prepare(
            "SELECT messages.timestamp, messages.data FROM messages \
             JOIN topics ON messages.topic_id = topics.id \
             WHERE topics.name = ?1 ORDER BY messages.timestamp, messages.id",
        )
        .map_err(err)?;
    let rows = q
        .query_map([topic], |row| {
            let t: i64 = row.get(0)?;
            Ok(RawMessage { t_ns: u64::try_from(t).unwrap_or(0), data: row.get(1)? })
        })
        .map_err(err)?;
    for row in rows {
        out.push(row.map_err(err)?);
    }
    Ok(())
}
