//! A mesh file as the layer above gives it for a scene: which version of the file it is,
//! and its bytes, read when they are needed.

use std::fmt;

/// Gives a mesh file named in a scene (its `file`, as written), or why not.
pub type MeshFiles<'a> = &'a dyn Fn(&str) -> Result<MeshFile, String>;

/// A mesh file as given for a scene: which version of the file it is, and its bytes,
/// given or read the first time they are asked for. A mesh kept from the reading
/// before, of a file of the same version, needs none: the inspector's edits of a scene
/// with a large mesh do not read its file again for each step.
pub struct MeshFile {
    /// Which version of the file it is, as the reader tells versions apart.
    pub version: FileVersion,
    bytes: Option<Vec<u8>>,
    read: Option<Reading>,
}

/// How a mesh file's bytes are read, when they are.
type Reading = Box<dyn FnOnce() -> Result<Vec<u8>, String>>;

impl MeshFile {
    /// A file of a known `version`, whose bytes `read` gives when they are needed.
    pub fn later(
        version: FileVersion,
        read: impl FnOnce() -> Result<Vec<u8>, String> + 'static,
    ) -> MeshFile {
        MeshFile {
            version,
            bytes: None,
            read: Some(Box::new(read)),
        }
    }

    /// Its bytes, read now if they were not (or why they cannot be).
    pub fn bytes(&mut self) -> Result<&[u8], String> {
        if let Some(read) = self.read.take() {
            self.bytes = Some(read()?);
        }
        self.bytes
            .as_deref()
            .ok_or_else(|| "it could not be read".to_string())
    }
}

impl From<Vec<u8>> for MeshFile {
    /// The bytes of a file whose versions are not told apart (given from memory).
    fn from(bytes: Vec<u8>) -> MeshFile {
        MeshFile {
            version: FileVersion::default(),
            bytes: Some(bytes),
            read: None,
        }
    }
}

impl fmt::Debug for MeshFile {
    // The version and how many bytes are read, not the bytes.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("MeshFile")
            .field("version", &self.version)
            .field("bytes", &self.bytes.as_ref().map(Vec::len))
            .finish()
    }
}

/// Which version of its file a mesh was read from, as the layer that read the file
/// tells versions apart (by its stamp on disk), or none for bytes given from memory:
/// the core reads no file and only keeps it, so that the lines of the file a triangle
/// comes from are looked up only in the version it was read from. It says nothing about
/// what the mesh is: meshes read alike are equal whatever versions of their files they
/// came from (compare versions with [`FileVersion::other_than`]).
#[derive(Clone, Copy, Debug, Default, Eq)]
pub struct FileVersion(pub Option<u64>);

impl FileVersion {
    /// Whether both versions are known and differ: the file is not the one read.
    pub fn other_than(self, read: FileVersion) -> bool {
        matches!((self.0, read.0), (Some(a), Some(b)) if a != b)
    }
}

impl PartialEq for FileVersion {
    fn eq(&self, _: &FileVersion) -> bool {
        true
    }
}
