//! Where a command's scene comes from, a file or a lesson, and reading scene files.

use crate::app::stamp::Stamp;
use crate::lesson::{self, NoLesson};
use crate::printable;
use crate::scene::{MeshFile, Override, Reuse, Scene, SceneError};
use std::borrow::Cow;
use std::io::Read;
use std::path::{Path, PathBuf};

/// The largest scene file read, so a mistaken path to a huge file fails at once.
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// The largest mesh file read: room for the 20 million triangles a mesh may have
/// ([`crate::scene::MAX_MESH_TRIANGLES`]) at about 50 bytes of OBJ text each.
pub const MAX_MESH_BYTES: u64 = 1024 * 1024 * 1024;

/// Why a scene could not be had.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be opened or read.
    #[error("{}: cannot read the {what}: {source}", shown(file))]
    Read {
        /// The file.
        file: PathBuf,
        /// What it was read as: "scene", "reference image".
        what: &'static str,
        /// What the system said.
        #[source]
        source: std::io::Error,
    },
    /// The file is not what it should be: a directory, too large, not text, not a PNG.
    #[error("{}: {reason}", shown(file))]
    Unfit {
        /// The file.
        file: PathBuf,
        /// What it is instead.
        reason: String,
    },
    /// The file the inspector shows is no longer there (deleted, or moved away).
    #[error(
        "{}: is not there any more (deleted, or moved away); it is read again when a file is there",
        shown(file)
    )]
    Gone {
        /// The file.
        file: PathBuf,
    },
    /// The text is not a valid scene.
    #[error("{0}")]
    Scene(#[from] SceneError),
    /// `--lesson N` of a lesson there is not.
    #[error("{0}")]
    NoLesson(#[from] NoLesson),
}

/// A path as messages show it: a file name may hold control characters too.
fn shown(path: &Path) -> Cow<'_, str> {
    match path.to_string_lossy() {
        Cow::Borrowed(text) => printable::line(text),
        Cow::Owned(text) => Cow::Owned(printable::line(&text).into_owned()),
    }
}

/// Where a command's scene comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneSource {
    /// A scene file.
    File(PathBuf),
    /// Lesson N: its editable copy in `./lessons/` if there is one, else the embedded text.
    Lesson(u32),
}

/// A scene's text and the name its errors give it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneText {
    /// The file's path, as errors show it.
    pub name: String,
    /// The file's text.
    pub text: Cow<'static, str>,
    /// The folder its mesh files are named from: the scene file's own.
    pub folder: PathBuf,
}

impl SceneText {
    /// The scene, with `--set` settings applied.
    pub fn parse(&self, settings: &[Override]) -> Result<Scene, SceneError> {
        parse_scene(&self.name, &self.text, settings, &self.folder, None)
    }
}

/// Mesh file `file` (as a scene names it) of a scene in `folder`: its bytes, and its
/// version by its stamp when it was opened.
pub fn read_mesh_file(folder: &Path, file: &str) -> Result<MeshFile, LoadError> {
    let path = folder.join(file);
    let (opened, meta) = open_regular_file(&path, MAX_MESH_BYTES, "mesh", MESH_FILE)?;
    // Its version is its stamp when opened; its bytes are read from the file opened
    // then, if they are needed at all.
    let read = move || {
        read_opened(opened, &path, MAX_MESH_BYTES, ("mesh", MESH_FILE)).map_err(mesh_file_fault)
    };
    Ok(MeshFile::later(Stamp::of(&meta).version(), read))
}

/// Why a mesh file cannot be read, said after its name as the scene gives it: where
/// it was looked for, and what the system said or what it is instead.
pub fn mesh_file_fault(error: LoadError) -> String {
    match error {
        LoadError::Read { file, source, .. } => format!("cannot read {}: {source}", shown(&file)),
        e => e.to_string(),
    }
}

/// A mesh file named in a scene opened (its `file` from the scene's `folder`), with its
/// metadata, refused as [`read_mesh_file`] refuses it.
pub fn open_mesh_file(
    folder: &Path,
    file: &str,
) -> Result<(std::fs::File, std::fs::Metadata), LoadError> {
    open_regular_file(&folder.join(file), MAX_MESH_BYTES, "mesh", MESH_FILE)
}

/// What a mesh file should be, for messages.
const MESH_FILE: &str = "a mesh file (.obj)";

/// Parse a scene's text (named `name` in errors), its mesh files read from `folder`;
/// with `reuse`, what the scene read with it before has that comes out the same is taken
/// again.
pub fn parse_scene(
    name: &str,
    text: &str,
    settings: &[Override],
    folder: &Path,
    reuse: Option<&Reuse>,
) -> Result<Scene, SceneError> {
    let read = |file: &str| read_mesh_file(folder, file).map_err(mesh_file_fault);
    match reuse {
        Some(reuse) => Scene::parse_reusing(name, text, settings, &read, reuse),
        None => Scene::parse_with_files(name, text, settings, &read),
    }
}

impl SceneSource {
    /// The folder the scene's mesh files are named from: the scene file's own.
    pub fn folder(&self) -> PathBuf {
        match self.path().parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
            _ => PathBuf::from("."),
        }
    }

    /// The scene's text: the file's, or the lesson's (from its editable copy if there is
    /// one here).
    pub fn read(&self) -> Result<SceneText, LoadError> {
        let path = self.path();
        // A built-in lesson is named as such: its copy's path names no file here.
        let (name, text) = match self {
            SceneSource::File(path) => (None, Cow::Owned(read_scene_file(path)?)),
            SceneSource::Lesson(n) => {
                let lesson = lesson::find(*n)?;
                if path.is_file() {
                    (None, Cow::Owned(read_scene_file(&path)?))
                } else {
                    (
                        Some(format!("lesson {n} (built in)")),
                        Cow::Borrowed(lesson.text),
                    )
                }
            }
        };
        Ok(SceneText {
            name: name.unwrap_or_else(|| path.to_string_lossy().into_owned()),
            text,
            folder: self.folder(),
        })
    }

    /// The scene.
    pub fn load(&self) -> Result<Scene, LoadError> {
        self.load_with(&[])
    }

    /// The scene with `--set` settings applied.
    pub fn load_with(&self, settings: &[Override]) -> Result<Scene, LoadError> {
        Ok(self.read()?.parse(settings)?)
    }

    /// The file to show and to watch for edits (for a lesson, its editable copy).
    pub fn path(&self) -> PathBuf {
        match self {
            SceneSource::File(path) => path.clone(),
            SceneSource::Lesson(n) => lesson::find(*n).map_or_else(
                |_| PathBuf::from(lesson::FOLDER),
                |l| PathBuf::from(l.name()),
            ),
        }
    }

    /// The lesson before or after this one (`step` of -1 or 1), if this is a lesson.
    pub fn neighbour(&self, step: i64) -> Option<SceneSource> {
        let SceneSource::Lesson(n) = self else {
            return None;
        };
        lesson::neighbour(*n, step).map(|l| SceneSource::Lesson(l.number))
    }
}

/// Read a scene file's text, refusing anything but a small regular file of UTF-8 text.
pub fn read_scene_file(path: &Path) -> Result<String, LoadError> {
    let bytes = read_regular_file(path, MAX_FILE_BYTES, "scene", "a scene file (.toml)")
        .map_err(|e| built_in_lesson(path, e))?;
    String::from_utf8(bytes).map_err(|e| LoadError::Unfit {
        file: path.to_path_buf(),
        reason: format!(
            "is not UTF-8 text (invalid byte at offset {}); expected a TOML scene file",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// A lesson's file named where there is none (a lesson's text run outside a copy of the
/// sources): the lesson is built in, which the error says.
fn built_in_lesson(path: &Path, error: LoadError) -> LoadError {
    let missing = matches!(&error, LoadError::Read { source, .. } if source.kind() == std::io::ErrorKind::NotFound);
    let name = path.file_name().and_then(|n| n.to_str());
    match lesson::all()
        .iter()
        .find(|l| missing && name == Some(l.file_name))
    {
        Some(l) => LoadError::Unfit {
            file: path.to_path_buf(),
            reason: format!(
                "no such file here, but lesson {n} is built in: give --lesson {n} instead of the path (raytree lessons --export DIR writes every lesson's file)",
                n = l.number
            ),
        },
        None => error,
    }
}

/// Read a whole regular file of at most `limit` bytes, refusing anything else (a FIFO
/// would block the reader until something writes to it) and larger files. `what` is
/// what it is read as ("scene"), `expected` what it should be ("a scene file (.toml)").
pub fn read_regular_file(
    path: &Path,
    limit: u64,
    what: &'static str,
    expected: &str,
) -> Result<Vec<u8>, LoadError> {
    read_with_metadata(path, limit, what, expected).map(|(bytes, _)| bytes)
}

/// [`read_regular_file`], and the file's metadata when it was opened.
fn read_with_metadata(
    path: &Path,
    limit: u64,
    what: &'static str,
    expected: &str,
) -> Result<(Vec<u8>, std::fs::Metadata), LoadError> {
    let (file, meta) = open_regular_file(path, limit, what, expected)?;
    Ok((read_opened(file, path, limit, (what, expected))?, meta))
}

/// The bytes of `file`, opened from `path` as [`read_regular_file`] opens it.
fn read_opened(
    file: std::fs::File,
    path: &Path,
    limit: u64,
    (what, expected): (&'static str, &str),
) -> Result<Vec<u8>, LoadError> {
    let mut bytes = Vec::new();
    // Read one byte past the limit to tell "at the limit" from "over it", even for
    // files whose size the metadata does not know (/proc).
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|source| LoadError::Read {
            file: path.to_path_buf(),
            what,
            source,
        })?;
    if bytes.len() as u64 > limit {
        return Err(too_large(path, limit, what, expected));
    }
    Ok(bytes)
}

/// A file opened to be read as a `what` (`expected` says what it should be), refused
/// unless it is a regular file of at most `limit` bytes; and its metadata.
fn open_regular_file(
    path: &Path,
    limit: u64,
    what: &'static str,
    expected: &str,
) -> Result<(std::fs::File, std::fs::Metadata), LoadError> {
    let read_error = |source| LoadError::Read {
        file: path.to_path_buf(),
        what,
        source,
    };
    let file = match open_without_blocking(path) {
        Ok(file) => file,
        // A link to nothing says so: "no such file" names a file that is there.
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(match std::fs::read_link(path) {
                Ok(target) => LoadError::Unfit {
                    file: path.to_path_buf(),
                    reason: format!(
                        "is a symbolic link to {}, which does not exist; expected {expected}",
                        shown(&target)
                    ),
                },
                Err(_) => read_error(e),
            });
        }
        Err(e) => return Err(read_error(e)),
    };
    let meta = file.metadata().map_err(read_error)?;
    if !meta.is_file() {
        return Err(LoadError::Unfit {
            file: path.to_path_buf(),
            reason: format!("is {}; expected {expected}", kind_of(&meta)),
        });
    }
    // Refuse a large file before reading any of it.
    if meta.len() > limit {
        return Err(too_large(path, limit, what, expected));
    }
    Ok((file, meta))
}

/// A file over `limit` bytes, refused as a `what`.
fn too_large(path: &Path, limit: u64, what: &str, expected: &str) -> LoadError {
    LoadError::Unfit {
        file: path.to_path_buf(),
        reason: format!(
            "is larger than {} MiB, the most read as a {what}; expected {expected}",
            limit / (1024 * 1024)
        ),
    }
}

/// Open for reading without waiting: a FIFO opens at once (and is then refused as not a
/// regular file) instead of blocking until a writer comes.
fn open_without_blocking(path: &Path) -> std::io::Result<std::fs::File> {
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// What a file that is not a regular one is, for messages: `a directory, not a regular
/// file`.
fn kind_of(meta: &std::fs::Metadata) -> &'static str {
    if meta.is_dir() {
        return "a directory, not a regular file";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let kind = meta.file_type();
        if kind.is_fifo() {
            return "a FIFO (named pipe), not a regular file";
        } else if kind.is_socket() {
            return "a socket, not a regular file";
        } else if kind.is_char_device() || kind.is_block_device() {
            return "a device, not a regular file";
        }
    }
    "not a regular file"
}
