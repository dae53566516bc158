//! Writing output files (PNG images, SVG figures) so that a failure never leaves a
//! half-written or clobbered file.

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
}

/// An output file name that has been checked, once, before any work is done for it: it
/// ends in the format's extension, is not a directory, and its folder exists and takes
/// new files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutputPath {
    path: PathBuf,
    extension: &'static str,
}

impl OutputPath {
    /// Check `path`, meant to end in `.extension`.
    pub fn new(path: &Path, extension: &'static str) -> Result<OutputPath, OutputError> {
        if path.is_dir() {
            return Err(OutputError::IsDirectory(path.to_path_buf(), extension));
        }
        let fits = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(extension));
        if !fits {
            return Err(OutputError::WrongExtension(path.to_path_buf(), extension));
        }
        let output = OutputPath {
            path: path.to_path_buf(),
            extension,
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

    fn folder(&self) -> &Path {
        match self.path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        }
    }

    /// A new temporary file beside the output, removed when dropped.
    fn temporary(&self) -> Result<tempfile::NamedTempFile, OutputError> {
        tempfile::Builder::new()
            .prefix(".raytree-")
            .suffix(&format!(".{}.part", self.extension))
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
        // A temporary file is private (0600); the output is an ordinary file.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let readable = std::fs::Permissions::from_mode(0o644);
            temp.as_file()
                .set_permissions(readable)
                .map_err(|e| self.write_error(e))?;
        }
        temp.as_file().sync_all().map_err(|e| self.write_error(e))?;
        if stop.load(Ordering::Relaxed) {
            // Dropping `temp` deletes it.
            return Err(OutputError::Interrupted(self.path.clone()));
        }
        temp.persist(&self.path)
            .map_err(|e| self.write_error(e.error))?;
        Ok(())
    }
}
