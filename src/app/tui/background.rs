//! Work off the UI thread: the pixel's tree, the preview, the comparison with a
//! reference image, the full-resolution render and the watch on the scene file. Each
//! runs on a thread of its own and reports to the event loop as a [`Msg`]; the UI thread
//! only ever waits for messages and draws.

use super::jobs::{DifferenceJob, PreviewJob, Progress, TreeJob};
use super::message::{Effect, Msg};
use super::watch::FileWatch;
use crate::app::output::OutputPath;
use crate::app::render::{render_in, write_png};
use crate::app::source::SceneSource;
use crate::app::view::View;
use crate::scene::{FileVersion, Scene};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::mpsc::Sender;
use std::sync::{Arc, Condvar, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

/// How often the watched file is looked at.
const FILE_POLL: Duration = Duration::from_millis(300);
/// How often a running job's progress is reported.
const PROGRESS_EVERY: Duration = Duration::from_millis(100);

/// The inspector's background threads.
pub struct Background {
    tx: Sender<Msg>,
    trees: Worker<TreeJob>,
    previews: Worker<PreviewJob>,
    differences: Worker<DifferenceJob>,
    /// The watch's thread: its stop switch, and the mesh files of the scene shown it is
    /// to watch too (taken at its next look).
    watch: Option<(Arc<AtomicBool>, ShownMeshes)>,
    render: Option<RenderJob>,
}

/// Mesh files handed to the watch's thread, each with the version the scene shown read.
type ShownMeshes = Arc<Mutex<Option<Vec<(PathBuf, FileVersion)>>>>;

impl Background {
    /// Start the workers and the watch on `source`; results go to `tx`.
    pub fn start(tx: Sender<Msg>, source: &SceneSource) -> Background {
        let trees = Worker::start(tx.clone(), |job: &TreeJob, progress, tx| {
            report_while(
                progress,
                tx,
                |p| Msg::TreeProgress(p.rays.load(Ordering::Relaxed)),
                || Msg::tree(job, job.run(progress)),
            )
        });
        let previews = Worker::start(tx.clone(), |job: &PreviewJob, progress, tx| {
            let rows = f64::from(job.height.max(1));
            report_while(
                progress,
                tx,
                |p| Msg::PreviewProgress(f64::from(p.rows.load(Ordering::Relaxed)) / rows),
                || Msg::preview(job, job.run(progress)),
            )
        });
        let differences = Worker::start(tx.clone(), |job: &DifferenceJob, progress, _| {
            // Called off, it answers nothing the app would take.
            let result = job.run(progress).unwrap_or_else(|| Err(String::new()));
            Msg::Compared {
                id: job.id,
                result: Box::new(result),
            }
        });
        let mut background = Background {
            tx,
            trees,
            previews,
            differences,
            watch: None,
            render: None,
        };
        background.watch(source.clone());
        background
    }

    /// Do what the app asked (all but quitting, which is the event loop's).
    pub fn perform(&mut self, effect: Effect) {
        match effect {
            Effect::Tree(job) => self.trees.submit(job),
            Effect::Preview(job) => self.previews.submit(job),
            Effect::Compare(job) => self.differences.submit(job),
            Effect::Watch(source) => self.watch(source),
            Effect::WatchMeshes(files) => {
                if let Some((_, shown)) = &self.watch
                    && let Ok(mut shown) = shown.lock()
                {
                    *shown = Some(files);
                }
            }
            Effect::Open(source) => {
                let tx = self.tx.clone();
                std::thread::spawn(move || {
                    let result = source.load().map(Box::new);
                    let _ = tx.send(Msg::Opened { source, result });
                });
            }
            Effect::Render {
                scene,
                view,
                output,
            } => {
                if self
                    .render
                    .as_ref()
                    .is_some_and(|r| !r.handle.is_finished())
                {
                    return;
                }
                self.render = Some(RenderJob::start(scene, view, output, self.tx.clone()));
            }
            Effect::Quit => {}
        }
    }

    /// Watch `source` from now on, and no other.
    fn watch(&mut self, source: SceneSource) {
        if let Some((old, _)) = self.watch.take() {
            // Not joined: a look at the file may be slow, and the old thread's last report
            // is ignored by the app (it names its source).
            old.store(true, Ordering::Relaxed);
        }
        let stop = Arc::new(AtomicBool::new(false));
        let stopped = Arc::clone(&stop);
        let shown: ShownMeshes = Arc::default();
        let meshes = Arc::clone(&shown);
        let tx = self.tx.clone();
        std::thread::spawn(move || {
            let mut watch = FileWatch::new(source.clone());
            while !stopped.load(Ordering::Relaxed) {
                std::thread::sleep(FILE_POLL);
                if let Some(files) = meshes.lock().ok().and_then(|mut m| m.take()) {
                    watch.also_watch(files);
                }
                let reading = || {
                    let _ = tx.send(Msg::Rereading {
                        source: source.clone(),
                    });
                };
                if let Some(result) = watch.poll_with(reading) {
                    let reloaded = Msg::Reloaded {
                        source: source.clone(),
                        result,
                    };
                    if tx.send(reloaded).is_err() {
                        return;
                    }
                }
            }
        });
        self.watch = Some((stop, shown));
    }

    /// Stop every thread. A render still tracing is left to end with the process (it
    /// has written nothing yet); one writing its file is waited for, so that no
    /// temporary file is left behind.
    pub fn stop(&mut self) {
        if let Some((watch, _)) = self.watch.take() {
            watch.store(true, Ordering::Relaxed);
        }
        self.trees.stop();
        self.previews.stop();
        self.differences.stop();
        if let Some(render) = self.render.take() {
            render.stop();
        }
    }
}

/// Run `work`, reporting `progress` every [`PROGRESS_EVERY`] until it is done.
fn report_while(
    progress: &Progress,
    tx: &Sender<Msg>,
    report: impl Fn(&Progress) -> Msg + Sync,
    work: impl FnOnce() -> Msg,
) -> Msg {
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        let reporter = scope.spawn(|| {
            // Short jobs end before the first report.
            loop {
                std::thread::park_timeout(PROGRESS_EVERY);
                if done.load(Ordering::Relaxed) || progress.cancel.load(Ordering::Relaxed) {
                    return;
                }
                let _ = tx.send(report(progress));
            }
        });
        let answer = work();
        done.store(true, Ordering::Relaxed);
        reporter.thread().unpark();
        answer
    })
}

/// A thread that runs the newest job of one kind: a job submitted while another runs
/// calls that one off, and a job waiting is replaced by a newer one.
struct Worker<J> {
    shared: Arc<Slot<J>>,
    handle: Option<JoinHandle<()>>,
}

struct Slot<J> {
    /// The job waiting to run, and whether the worker should end.
    next: Mutex<(Option<J>, bool)>,
    wake: Condvar,
    /// The running job's progress, through which it is called off.
    running: Mutex<Option<Arc<Progress>>>,
}

impl<J: Send + 'static> Worker<J> {
    fn start(
        tx: Sender<Msg>,
        run: impl Fn(&J, &Progress, &Sender<Msg>) -> Msg + Send + 'static,
    ) -> Worker<J> {
        let shared = Arc::new(Slot {
            next: Mutex::new((None, false)),
            wake: Condvar::new(),
            running: Mutex::new(None),
        });
        let slot = Arc::clone(&shared);
        let handle = std::thread::spawn(move || {
            loop {
                let job = {
                    let mut next = lock(&slot.next);
                    loop {
                        if next.1 {
                            return;
                        }
                        if let Some(job) = next.0.take() {
                            break job;
                        }
                        next = slot.wake.wait(next).unwrap_or_else(|e| e.into_inner());
                    }
                };
                let progress = Arc::new(Progress::default());
                *lock(&slot.running) = Some(Arc::clone(&progress));
                let answer = run(&job, &progress, &tx);
                *lock(&slot.running) = None;
                // A job called off has a newer one behind it: its answer is of no use.
                if !progress.cancel.load(Ordering::Relaxed) && tx.send(answer).is_err() {
                    return;
                }
            }
        });
        Worker {
            shared,
            handle: Some(handle),
        }
    }

    /// Run `job` next, calling off the job that runs and replacing one that waits.
    fn submit(&self, job: J) {
        if let Some(running) = lock(&self.shared.running).as_ref() {
            running.cancel.store(true, Ordering::Relaxed);
        }
        lock(&self.shared.next).0 = Some(job);
        self.shared.wake.notify_one();
    }

    /// Call off the running job and end the thread (not waited for: a job between two
    /// of its checks may take a moment, and nothing of it needs cleaning up).
    fn stop(&mut self) {
        if let Some(running) = lock(&self.shared.running).as_ref() {
            running.cancel.store(true, Ordering::Relaxed);
        }
        lock(&self.shared.next).1 = true;
        self.shared.wake.notify_one();
        self.handle.take();
    }
}

/// A lock, whether or not a thread panicked while holding it.
fn lock<T>(mutex: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    mutex.lock().unwrap_or_else(|e| e.into_inner())
}

/// Where a background render is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Tracing,
    /// Its temporary file may exist: it must be let finish (or remove it).
    Writing,
    /// Called off while tracing: it will write nothing.
    Stopped,
}

/// A full-resolution render on its own thread.
struct RenderJob {
    stop: Arc<AtomicBool>,
    phase: Arc<Mutex<Phase>>,
    handle: JoinHandle<()>,
}

impl RenderJob {
    fn start(scene: Arc<Scene>, view: View, output: OutputPath, tx: Sender<Msg>) -> RenderJob {
        let stop = Arc::new(AtomicBool::new(false));
        let phase = Arc::new(Mutex::new(Phase::Tracing));
        let (stopped, writing) = (Arc::clone(&stop), Arc::clone(&phase));
        let handle = std::thread::spawn(move || {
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
            let Some((image, _)) = render_in(&scene, view, &row_done, &stopped) else {
                return;
            };
            {
                let mut phase = lock(&writing);
                if *phase == Phase::Stopped {
                    return;
                }
                *phase = Phase::Writing;
            }
            let result = write_png(&image, &output)
                .map(|()| output.path().to_path_buf())
                .map_err(|e| e.to_string());
            let _ = tx.send(Msg::Rendered(result));
        });
        RenderJob {
            stop,
            phase,
            handle,
        }
    }

    /// Stop the render: one still tracing writes nothing; one writing is waited for.
    fn stop(self) {
        self.stop.store(true, Ordering::Relaxed);
        let writing = {
            let mut phase = lock(&self.phase);
            if *phase == Phase::Tracing {
                *phase = Phase::Stopped;
            }
            *phase == Phase::Writing
        };
        if writing {
            let _ = self.handle.join();
        }
    }
}
