//! Writing output files (PNG images, SVG figures) so that a failure never leaves a
//! half-written or clobbered file, and a file that was there keeps what the user gave it:
//! its mode, and the link that led to it.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Why an output file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The name does not end in the format's extension.
    #[error("{}: expected an output file name ending in .{}", .0.display(), .1)]
    WrongExtension(PathBuf, &'static str),
    /// The name is a directory's.
    #[error("{}: is a directory; expected a .{} file name", .0.display(), .1)]
    IsDirectory(PathBuf, &'static str),
    /// The folder it would go in does not exist.
    #[error("{}: the folder {} does not exist", .0.display(), .1.display())]
    NoFolder(PathBuf, PathBuf),
    /// Writing failed.
    #[error("{}: cannot write: {}", .0.display(), .1)]
    Write(PathBuf, std::io::Error),
    /// The image could not be encoded.
    #[error("{}: cannot encode the image: {}", .0.display(), .1)]
    Encode(PathBuf, String),
    /// The work was stopped before the file was put in place.
    #[error("interrupted: nothing was written, {} is as it was", .0.display())]
    Interrupted(PathBuf),
    /// A file that must not be replaced is there.
    #[error("{}: exists already, and is not replaced", .0.display())]
    Exists(PathBuf),
}

/// An output file name that has been checked, once, before any work is done for it: it
/// ends in the format's extension, is not a directory, and its folder exists and takes
/// new files.
///
/// A symbolic link at the name is followed: the file it leads to is replaced and the
/// link kept. A file with other hard links is replaced by a new file (the other names
/// keep the old contents), as a rename does. The new file keeps an existing file's mode;
/// a file that was not there gets 0666 less the umask, as any new file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputPath {
    /// The name as given, for messages.
    path: PathBuf,
    /// Where the bytes go: the name with its symbolic links followed.
    target: PathBuf,
    extension: &'static str,
    /// Whether a file there may be replaced.
    replace: bool,
}

/// The most symbolic links followed from an output name.
const MAX_LINKS: usize = 40;

impl OutputPath {
    /// Check `path`, meant to end in `.extension`; a file there will be replaced.
    pub fn new(path: &Path, extension: &'static str) -> Result<OutputPath, OutputError> {
        OutputPath::checked(path, extension, true)
    }

    /// Check `path` like [`OutputPath::new`], for a file that must not be there: writing
    /// it fails rather than replace a file (even one made meanwhile).
    pub fn new_file(path: &Path, extension: &'static str) -> Result<OutputPath, OutputError> {
        OutputPath::checked(path, extension, false)
    }

    fn checked(
        path: &Path,
        extension: &'static str,
        replace: bool,
    ) -> Result<OutputPath, OutputError> {
        let target = follow_links(path);
        if target.is_dir() {
            return Err(OutputError::IsDirectory(path.to_path_buf(), extension));
        }
        let fits = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(extension));
        if !fits {
            return Err(OutputError::WrongExtension(path.to_path_buf(), extension));
        }
        if !replace && std::fs::symlink_metadata(&target).is_ok() {
            return Err(OutputError::Exists(path.to_path_buf()));
        }
        let output = OutputPath {
            path: path.to_path_buf(),
            target,
            extension,
            replace,
        };
        let folder = output.folder();
        if !folder.is_dir() {
            return Err(OutputError::NoFolder(
                path.to_path_buf(),
                folder.to_path_buf(),
            ));
        }
        // Creating (and at once removing) a file there is the one sure test that the folder
        // can be written, before a long render is spent.
        output.temporary()?;
        Ok(output)
    }

    /// The file's name as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The folder the bytes go to: the target's, so that the rename stays on its file
    /// system.
    fn folder(&self) -> &Path {
        match self.target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        }
    }

    /// A new temporary file beside the output, removed when dropped. It is made with mode
    /// 0666 less the umask, like any new file (not the private 0600 of temporary files).
    fn temporary(&self) -> Result<tempfile::NamedTempFile, OutputError> {
        let suffix = format!(".{}.part", self.extension);
        let mut builder = tempfile::Builder::new();
        builder.prefix(".raytree-").suffix(&suffix);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(std::fs::Permissions::from_mode(0o666));
        }
        builder
            .tempfile_in(self.folder())
            .map_err(|e| self.write_error(e))
    }

    fn write_error(&self, e: std::io::Error) -> OutputError {
        OutputError::Write(self.path.clone(), e)
    }

    /// Put `bytes` at the path atomically: they go to a temporary file beside it, renamed
    /// over the path only once complete. On any error, or if `stop` is set before the
    /// rename, the temporary file is removed and an existing file is left as it was.
    pub fn write(&self, bytes: &[u8], stop: &AtomicBool) -> Result<(), OutputError> {
        let mut temp = self.temporary()?;
        temp.write_all(bytes).map_err(|e| self.write_error(e))?;
        // The file it replaces keeps its mode.
        if let Ok(existing) = std::fs::metadata(&self.target) {
            temp.as_file()
                .set_permissions(existing.permissions())
                .map_err(|e| self.write_error(e))?;
        }
        temp.as_file().sync_all().map_err(|e| self.write_error(e))?;
        if stop.load(Ordering::Relaxed) {
            // Dropping `temp` deletes it.
            return Err(OutputError::Interrupted(self.path.clone()));
        }
        if self.replace {
            temp.persist(&self.target)
                .map_err(|e| self.write_error(e.error))?;
        } else {
            temp.persist_noclobber(&self.target).map_err(|e| {
                if e.error.kind() == std::io::ErrorKind::AlreadyExists {
                    OutputError::Exists(self.path.clone())
                } else {
                    self.write_error(e.error)
                }
            })?;
        }
        Ok(())
    }
}

/// The file a name leads to, its symbolic links followed (a dangling link leads to the
/// file it names, which writing creates).
fn follow_links(path: &Path) -> PathBuf {
    let mut at = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        let is_link = std::fs::symlink_metadata(&at).is_ok_and(|m| m.file_type().is_symlink());
        let Some(link) = is_link.then(|| std::fs::read_link(&at).ok()).flatten() else {
            return at;
        };
        at = match at.parent() {
            Some(folder) if link.is_relative() => folder.join(link),
            _ => link,
        };
    }
    at
}

/// A name for a new file in `folder`: `STEM.EXT`, or the first free of `STEM-2.EXT`,
/// `STEM-3.EXT`, ...
pub fn free_name(folder: &Path, stem: &str, extension: &str) -> PathBuf {
    (1..)
        .map(|n| match n {
            1 => folder.join(format!("{stem}.{extension}")),
            n => folder.join(format!("{stem}-{n}.{extension}")),
        })
        .find(|p| std::fs::symlink_metadata(p).is_err())
        .expect("some number is free")
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicBool;

    #[test]
    fn a_free_name_takes_the_next_number() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(free_name(dir.path(), "s", "png"), dir.path().join("s.png"));
        std::fs::write(dir.path().join("s.png"), b"").unwrap();
        std::fs::write(dir.path().join("s-2.png"), b"").unwrap();
        assert_eq!(
            free_name(dir.path(), "s", "png"),
            dir.path().join("s-3.png")
        );
    }

    #[test]
    fn a_new_file_is_never_written_over_one_that_appeared() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.png");
        let output = OutputPath::new_file(&path, "png").unwrap();
        std::fs::write(&path, b"someone else's").unwrap();
        let err = output.write(b"ours", &AtomicBool::new(false)).unwrap_err();
        assert!(matches!(err, OutputError::Exists(_)), "{err}");
        assert_eq!(std::fs::read(&path).unwrap(), b"someone else's");
        assert!(matches!(
            OutputPath::new_file(&path, "png"),
            Err(OutputError::Exists(_))
        ));
    }

    #[cfg(unix)]
    #[test]
    fn a_replaced_file_keeps_its_mode_and_a_link_keeps_leading_to_it() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.png");
        std::fs::write(&real, b"old").unwrap();
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o600)).unwrap();
        let link = dir.path().join("link.png");
        std::os::unix::fs::symlink("real.png", &link).unwrap();
        let output = OutputPath::new(&link, "png").unwrap();
        output.write(b"new", &AtomicBool::new(false)).unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
        let mode = std::fs::metadata(&real).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600, "the mode was kept");
    }
}
