//! What identifies a version of a file cheaply: its stamp, read from its metadata
//! without reading the file.

use crate::scene::FileVersion;
use std::hash::{DefaultHasher, Hash, Hasher};
use std::time::SystemTime;

/// A file's length, time of modification and, on Unix, change time and inode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Stamp {
    len: u64,
    modified: Option<SystemTime>,
    /// (change time: seconds and nanoseconds, inode): the change time moves on every
    /// write and every change of the modification time, and cannot be set back.
    #[cfg(unix)]
    changed: (i64, i64, u64),
}

impl Stamp {
    /// The stamp of the file `meta` describes.
    pub fn of(meta: &std::fs::Metadata) -> Stamp {
        #[cfg(unix)]
        use std::os::unix::fs::MetadataExt;
        Stamp {
            len: meta.len(),
            modified: meta.modified().ok(),
            #[cfg(unix)]
            changed: (meta.ctime(), meta.ctime_nsec(), meta.ino()),
        }
    }

    /// The version of a mesh file this stamp tells.
    pub fn version(&self) -> FileVersion {
        let mut hash = DefaultHasher::new();
        self.hash(&mut hash);
        FileVersion(Some(hash.finish()))
    }
}
