//! Noticing that the scene file changed, by its content.
//!
//! A look at the file's stamp (size, times, inode) is cheap; the content is read only
//! when the stamp changed, or when the last read was so soon after the file's
//! modification that an edit within the same timestamp tick could have kept the stamp
//! (the "racy" case). A change is what changes the content: an edit that keeps the size
//! and sets the modification time back is seen (the change time moves), and a save that
//! changes nothing is not a reload. The mesh files the scene names are watched by their
//! stamps too: a mesh exported again reloads the scene.

use crate::app::source::{LoadError, SceneSource, SceneText};
use crate::app::stamp::Stamp;
use crate::scene::{FileVersion, Scene, SceneDocument};
use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::PathBuf;
use std::time::{Duration, SystemTime};

/// Within this of its modification a file may still change without its stamp changing.
const RACY: Duration = Duration::from_secs(2);

/// The watch on one scene source's file.
pub struct FileWatch {
    source: SceneSource,
    path: PathBuf,
    stamp: Option<Stamp>,
    /// The digest of the text last loaded.
    digest: Option<u64>,
    /// The last read came so soon after the file's modification that the next look must
    /// read it again.
    racy: bool,
    /// How many looks in a row found no file.
    missing: u8,
    /// The mesh files the text names, with their stamps when last looked at.
    meshes: Vec<(PathBuf, Option<Stamp>)>,
    /// The mesh files the scene shown read (an edit may name one the text does not),
    /// with the versions it read, or the version last looked at.
    shown: Vec<(PathBuf, Option<FileVersion>)>,
}

/// The mesh files a scene's text names (`meshes.N.file`, from its folder), read from
/// the text alone: the meshes themselves are not loaded to learn which files to watch.
fn mesh_files(text: &SceneText) -> Vec<(PathBuf, Option<Stamp>)> {
    let Ok(doc) = SceneDocument::parse(&text.text) else {
        return Vec::new();
    };
    (0..)
        .map_while(|i| doc.get(&format!("meshes.{i}.file")))
        .filter_map(|value| {
            let file = value.parse::<toml_edit::Value>().ok()?;
            let path = text.folder.join(file.as_str()?);
            let stamp = std::fs::metadata(&path).ok().map(|m| Stamp::of(&m));
            Some((path, stamp))
        })
        .collect()
}

impl FileWatch {
    /// Watch `source` from its file as it is now (the scene the inspector has).
    pub fn new(source: SceneSource) -> FileWatch {
        let mut watch = FileWatch {
            path: source.path(),
            source,
            stamp: None,
            digest: None,
            racy: false,
            missing: 0,
            meshes: Vec::new(),
            shown: Vec::new(),
        };
        watch.look();
        watch
    }

    /// Watch the mesh files the scene shown read too, against the versions it read.
    pub fn also_watch(&mut self, files: Vec<(PathBuf, FileVersion)>) {
        self.shown = files.into_iter().map(|(f, v)| (f, Some(v))).collect();
    }

    /// The file's new scene (or why it does not load) if its content changed since the
    /// last look.
    pub fn poll(&mut self) -> Option<Result<Box<Scene>, LoadError>> {
        self.poll_with(|| {})
    }

    /// [`FileWatch::poll`], calling `reading` when a change is seen, before the scene
    /// is read (which takes a second or more for a large mesh).
    pub fn poll_with(&mut self, reading: impl FnOnce()) -> Option<Result<Box<Scene>, LoadError>> {
        let text = self.look()?;
        reading();
        Some(text.and_then(|t| Ok(Box::new(t.parse(&[])?))))
    }

    /// Look at the file; the text, when it changed.
    fn look(&mut self) -> Option<Result<crate::app::source::SceneText, LoadError>> {
        // A file gone for one look may be an editor saving by renaming; gone for two,
        // it was deleted or moved, which is said once (a lesson's copy never made is
        // not gone). The last good scene stays until a file is there again, which is
        // then read whatever it holds. A symbolic link to nothing is there, though:
        // that is said, once, at the first look.
        let Ok(meta) = std::fs::metadata(&self.path) else {
            let link = std::fs::symlink_metadata(&self.path).is_ok();
            if link && self.stamp.take().is_some() {
                self.digest = None;
                return Some(self.source.read());
            }
            self.missing = self.missing.saturating_add(1);
            if !link && self.missing == 2 && self.stamp.take().is_some() {
                self.digest = None;
                let file = self.path.clone();
                return Some(Err(LoadError::Gone { file }));
            }
            return None;
        };
        self.missing = 0;
        let stamp = Stamp::of(&meta);
        let mut meshes_changed = false;
        for (path, last) in &mut self.meshes {
            let now = std::fs::metadata(path).ok().map(|m| Stamp::of(&m));
            meshes_changed |= now != *last;
            *last = now;
        }
        for (path, last) in &mut self.shown {
            let now = std::fs::metadata(path)
                .ok()
                .map(|m| Stamp::of(&m).version());
            // A version is compared by `other_than` (its `==` says nothing).
            let changed = match (now, *last) {
                (Some(now), Some(last)) => now.other_than(last),
                (now, last) => now.is_some() != last.is_some(),
            };
            meshes_changed |= changed;
            *last = now;
        }
        if Some(stamp) == self.stamp && !self.racy && !meshes_changed {
            return None;
        }
        self.stamp = Some(stamp);
        self.racy = meta
            .modified()
            .ok()
            .and_then(|m| SystemTime::now().duration_since(m).ok())
            .is_none_or(|age| age < RACY);
        let text = match self.source.read() {
            Ok(text) => text,
            Err(e) => {
                // Report a read error once, not on every look.
                self.digest = None;
                return Some(Err(e));
            }
        };
        let mut hasher = DefaultHasher::new();
        text.text.hash(&mut hasher);
        let digest = hasher.finish();
        if Some(digest) == self.digest && !meshes_changed {
            return None;
        }
        self.digest = Some(digest);
        self.meshes = mesh_files(&text);
        Some(Ok(text))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[[spheres]]\ncenter = [0, 0, 0]\nradius = 1.5\n";

    /// A folder of its own holding the scene `SCENE` as s.toml, and a watch on it.
    fn watched() -> (tempfile::TempDir, PathBuf, FileWatch) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.toml");
        std::fs::write(&path, SCENE).unwrap();
        let watch = FileWatch::new(SceneSource::File(path.clone()));
        (dir, path, watch)
    }

    fn radius(result: Option<Result<Box<Scene>, LoadError>>) -> Option<f64> {
        let scene = result?.expect("the scene loads");
        match scene.objects[0].shape {
            crate::geometry::Shape::Sphere(s) => Some(s.radius),
            _ => None,
        }
    }

    #[test]
    fn a_same_length_edit_with_the_old_modification_time_is_seen() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.toml");
        // An hour old, so that the watch has no reason to read it again but its stamp.
        let old = SystemTime::now() - Duration::from_secs(3600);
        let set_modified = |time| {
            let file = std::fs::File::options().write(true).open(&path).unwrap();
            file.set_modified(time).unwrap();
        };
        std::fs::write(&path, SCENE).unwrap();
        set_modified(old);
        let mut watch = FileWatch::new(SceneSource::File(path.clone()));
        assert!(!watch.racy);
        assert_eq!(radius(watch.poll()), None, "nothing changed yet");
        // 1.5 → 1.3: the same length; then the old modification time put back.
        std::fs::write(&path, SCENE.replace("1.5", "1.3")).unwrap();
        set_modified(old);
        assert_eq!(std::fs::metadata(&path).unwrap().modified().unwrap(), old);
        assert_eq!(radius(watch.poll()), Some(1.3));
        assert_eq!(radius(watch.poll()), None, "seen once");
    }

    #[test]
    fn a_save_that_changes_nothing_is_not_a_reload() {
        let (_dir, path, mut watch) = watched();
        std::fs::write(&path, SCENE).unwrap();
        assert_eq!(radius(watch.poll()), None);
        std::fs::write(&path, SCENE.replace("1.5", "2.5")).unwrap();
        assert_eq!(radius(watch.poll()), Some(2.5));
    }

    #[test]
    fn a_scene_replaced_by_a_fifo_is_refused_without_blocking() {
        let (_dir, path, mut watch) = watched();
        std::fs::remove_file(&path).unwrap();
        let made = std::process::Command::new("mkfifo").arg(&path).status();
        assert!(made.unwrap().success());
        // Nothing writes to it: a plain open would wait for ever.
        let error = watch.poll().unwrap().unwrap_err().to_string();
        assert!(error.contains("is a FIFO (named pipe)"), "{error}");
    }

    #[test]
    fn a_scene_that_becomes_a_link_to_nothing_is_said_once() {
        let (dir, path, mut watch) = watched();
        // Gone: nothing to say (an editor may be saving by renaming).
        std::fs::remove_file(&path).unwrap();
        assert!(watch.poll().is_none());
        std::os::unix::fs::symlink("gone.toml", &path).unwrap();
        let error = watch.poll().unwrap().unwrap_err().to_string();
        assert!(
            error.contains("is a symbolic link to gone.toml, which does not exist"),
            "{error}"
        );
        assert!(watch.poll().is_none(), "said once");
        // The file it names comes: the scene loads.
        std::fs::write(dir.path().join("gone.toml"), SCENE.replace("1.5", "0.5")).unwrap();
        assert_eq!(radius(watch.poll()), Some(0.5));
    }

    #[test]
    fn a_mesh_file_the_scene_shown_read_is_watched_too() {
        // An edit made the scene shown read m.obj, which its file does not name.
        let (dir, _, mut watch) = watched();
        let mesh = dir.path().join("m.obj");
        std::fs::write(&mesh, "v 0 0 0\n").unwrap();
        let version = Stamp::of(&std::fs::metadata(&mesh).unwrap()).version();
        watch.also_watch(vec![(mesh.clone(), version)]);
        assert!(watch.poll().is_none(), "the version read");
        std::fs::write(&mesh, "v 0 0 0\nv 1 0 0\n").unwrap();
        assert_eq!(
            radius(watch.poll()),
            Some(1.5),
            "the scene file's text, read again"
        );
        assert!(watch.poll().is_none(), "seen once");
    }

    #[test]
    fn a_mesh_exported_again_reloads_the_scene() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.toml");
        let mesh = dir.path().join("m.obj");
        let triangle = |x: f64| format!("v 0 0 0\nv {x} 0 0\nv 0 1 0\nf 1 2 3\n");
        std::fs::write(&mesh, triangle(1.0)).unwrap();
        let scene =
            "[camera]\neye = [0, 0, 5]\nlook_at = [0, 0, 0]\n[[meshes]]\nfile = \"m.obj\"\n";
        std::fs::write(&path, scene).unwrap();
        let mut watch = FileWatch::new(SceneSource::File(path.clone()));
        assert!(watch.poll().is_none(), "nothing changed yet");
        std::fs::write(&mesh, triangle(2.0)).unwrap();
        let scene = watch.poll().expect("the mesh changed").expect("it loads");
        match &scene.primitives[0].shape {
            crate::geometry::Shape::Triangle(t) => assert_eq!(t.vertices[1].x, 2.0),
            other => panic!("{other:?}"),
        }
        assert!(watch.poll().is_none(), "seen once");
    }

    #[test]
    fn a_broken_edit_is_reported_and_a_deleted_file_is_said_once() {
        let (_dir, path, mut watch) = watched();
        std::fs::write(&path, SCENE.replace("1.5", "-1.5")).unwrap();
        let error = watch.poll().unwrap().unwrap_err().to_string();
        assert!(
            error.contains("expected a number > 0, found -1.5"),
            "{error}"
        );
        std::fs::remove_file(&path).unwrap();
        assert!(watch.poll().is_none(), "gone for one look: perhaps a save");
        let error = watch.poll().expect("gone for two").unwrap_err().to_string();
        assert!(
            error.ends_with("s.toml: is not there any more (deleted, or moved away); it is read again when a file is there"),
            "{error}"
        );
        assert!(watch.poll().is_none(), "said once");
        // Back as it was before the broken edit: read, though its text was seen before.
        std::fs::write(&path, SCENE).unwrap();
        assert_eq!(radius(watch.poll()), Some(1.5), "back again");
    }

    #[test]
    fn a_file_never_there_is_not_said_to_be_gone() {
        let dir = tempfile::tempdir().unwrap();
        let mut watch = FileWatch::new(SceneSource::File(dir.path().join("s.toml")));
        assert!((0..3).all(|_| watch.poll().is_none()));
    }

    #[test]
    fn a_save_by_renaming_is_not_taken_for_a_deletion() {
        let (dir, path, mut watch) = watched();
        let saved = dir.path().join("s.toml.new");
        std::fs::remove_file(&path).unwrap();
        assert!(watch.poll().is_none());
        std::fs::write(&saved, SCENE.replace("1.5", "2.5")).unwrap();
        std::fs::rename(&saved, &path).unwrap();
        assert_eq!(radius(watch.poll()), Some(2.5));
        // Gone again for one look, and back the same: nothing to say.
        std::fs::remove_file(&path).unwrap();
        assert!(watch.poll().is_none());
        std::fs::write(&path, SCENE.replace("1.5", "2.5")).unwrap();
        assert!(watch.poll().is_none());
    }
}
