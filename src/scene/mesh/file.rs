//! A mesh file as the layer above reads it for a scene: its bytes, and which version of
//! the file they are.

/// Gives a mesh file named in a scene (its `file`, as written), or why not.
pub type MeshFiles<'a> = &'a dyn Fn(&str) -> Result<MeshFile, String>;

/// A mesh file as read for a scene.
#[derive(Clone, Debug, Default)]
pub struct MeshFile {
    /// Its bytes.
    pub bytes: Vec<u8>,
    /// Which version of the file they are, as the reader tells versions apart.
    pub version: FileVersion,
}

impl From<Vec<u8>> for MeshFile {
    /// The bytes of a file whose versions are not told apart (given from memory).
    fn from(bytes: Vec<u8>) -> MeshFile {
        MeshFile {
            bytes,
            version: FileVersion::default(),
        }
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
