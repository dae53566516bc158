//! Work off the UI thread: the full-resolution render and the watch on the scene file.
//! Each runs on a thread of its own and reports to the event loop as a [`Msg`].

use super::message::{Effect, Msg};
use super::watch::FileWatch;
use crate::app::render::render_to_png;
use crate::app::source::SceneSource;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::mpsc::Sender;
use std::thread::JoinHandle;
use std::time::Duration;

/// How often the watched file is looked at.
const FILE_POLL: Duration = Duration::from_millis(300);

/// A thread that stops when its flag is set.
struct Job {
    stop: Arc<AtomicBool>,
    handle: JoinHandle<()>,
}

/// The inspector's background threads.
pub struct Background {
    tx: Sender<Msg>,
    watch: Option<Job>,
    render: Option<Job>,
}

impl Background {
    /// Start watching `source`; results go to `tx`.
    pub fn start(tx: Sender<Msg>, source: &SceneSource) -> Background {
        let mut background = Background {
            tx,
            watch: None,
            render: None,
        };
        background.watch(source.clone());
        background
    }

    /// Do what the app asked (all but quitting, which is the event loop's).
    pub fn perform(&mut self, effect: Effect) {
        match effect {
            Effect::Watch(source) => self.watch(source),
            Effect::Render { scene, output } => {
                if self
                    .render
                    .as_ref()
                    .is_some_and(|j| !j.handle.is_finished())
                {
                    return;
                }
                let tx = self.tx.clone();
                self.render = Some(spawn(move |stop| {
                    let rows = scene.camera.height;
                    let done = AtomicU32::new(0);
                    // About a hundred progress reports, whatever the image's height.
                    let every = (rows / 100).max(1);
                    let row_done = || {
                        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                        if n.is_multiple_of(every) {
                            let _ = tx.send(Msg::RenderProgress(f64::from(n) / f64::from(rows)));
                        }
                    };
                    let result = render_to_png(&scene, &output, &row_done, stop)
                        .map(|_| output.path().to_path_buf())
                        .map_err(|e| e.to_string());
                    let _ = tx.send(Msg::Rendered(result));
                }));
            }
            Effect::Quit => {}
        }
    }

    /// Watch `source` from now on, and no other.
    fn watch(&mut self, source: SceneSource) {
        if let Some(old) = self.watch.take() {
            // Not joined: a look at the file may be blocked on a slow file system, and
            // the old thread's last report is ignored by the app (it names its source).
            old.stop.store(true, Ordering::Relaxed);
        }
        let tx = self.tx.clone();
        self.watch = Some(spawn(move |stop| {
            let mut watch = FileWatch::new(source.clone());
            while !stop.load(Ordering::Relaxed) {
                std::thread::sleep(FILE_POLL);
                if let Some(result) = watch.poll() {
                    let reloaded = Msg::Reloaded {
                        source: source.clone(),
                        result,
                    };
                    if tx.send(reloaded).is_err() {
                        return;
                    }
                }
            }
        }));
    }

    /// Stop the threads; wait for a running render, so that it leaves no temporary file.
    pub fn stop(&mut self) {
        if let Some(watch) = self.watch.take() {
            watch.stop.store(true, Ordering::Relaxed);
        }
        if let Some(render) = self.render.take() {
            render.stop.store(true, Ordering::Relaxed);
            let _ = render.handle.join();
        }
    }
}

fn spawn(work: impl FnOnce(&AtomicBool) + Send + 'static) -> Job {
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    Job {
        stop,
        handle: std::thread::spawn(move || work(&flag)),
    }
}
