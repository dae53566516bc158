//! The inspector: a terminal UI to pick a pixel and step through its ray tree.
//!
//! The [`App`] owns the shared state and the panels (each a [`Component`] with its own
//! view state, keys and drawing) and turns messages into state and effects; the
//! background threads render and watch the scene file; the event loop here carries
//! messages between them and draws a frame after each batch.

mod app;
mod background;
mod component;
mod focus;
mod layout;
mod message;
mod panels;
mod screen;
mod state;
mod terminal;
mod theme;
mod tree_list;
mod watch;

pub use app::App;
pub use component::{Action, Component, Context, Handled, Hint};
pub use focus::Focus;
pub use layout::{Areas, MIN_HEIGHT, MIN_WIDTH, inner};
pub use message::{Effect, Msg};
pub use panels::diagram::{DiagramLayout, DiagramPanel};
pub use panels::notes::Notes;
pub use state::State;
pub use tree_list::{Row, TreeView};
pub use watch::FileWatch;

use crate::app::preview::ColorMode;
use crate::app::source::SceneSource;
use crate::scene::Scene;
use background::Background;
use ratatui::crossterm::event;
use std::io::IsTerminal;
use std::sync::mpsc::{Receiver, Sender, channel};

/// Why the inspector could not run.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    /// Standard input or output is a pipe or a file.
    #[error(
        "the inspector needs a terminal, and standard input or output is not one.\n\
         For piped output use `raytree tree SCENE --pixel X,Y` (one pixel's ray tree) \
         or `raytree preview SCENE` (the picture)"
    )]
    NotATerminal,
    /// The terminal could not be used.
    #[error("terminal: {0}")]
    Terminal(#[from] std::io::Error),
}

/// A test-only switch: set, the inspector panics after its first frame, so that a test
/// can check that the terminal is restored (tests/terminal.rs).
const TEST_PANIC: &str = "RAYTREE_TEST_PANIC";

/// Run the inspector on `scene` until the user quits. The terminal is restored on every
/// exit, including a panic.
pub fn run(
    source: SceneSource,
    scene: Scene,
    pixel: Option<(u32, u32)>,
    color_mode: ColorMode,
) -> Result<(), InspectError> {
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err(InspectError::NotATerminal);
    }
    let mut terminal = terminal::enter()?;
    let (tx, rx) = channel();
    let mut background = Background::start(tx.clone(), &source);
    read_input(tx);
    let mut app = App::new(source, scene, pixel, color_mode);
    let result = terminal
        .size()
        .map_err(InspectError::from)
        .and_then(|size| {
            app.resize(size.width, size.height);
            event_loop(&mut terminal, &mut app, &mut background, &rx)
        });
    terminal::leave();
    background.stop();
    result
}

/// Terminal input on a thread of its own, so that the event loop waits on one channel
/// for input and background results alike, and never polls.
fn read_input(tx: Sender<Msg>) {
    std::thread::spawn(move || {
        while let Ok(event) = event::read() {
            if tx.send(Msg::Input(event)).is_err() {
                return;
            }
        }
    });
}

fn event_loop(
    terminal: &mut terminal::Terminal,
    app: &mut App,
    background: &mut Background,
    rx: &Receiver<Msg>,
) -> Result<(), InspectError> {
    let test_panic = std::env::var_os(TEST_PANIC).is_some();
    loop {
        terminal.draw(|frame| app.draw(frame))?;
        if test_panic {
            panic!("{TEST_PANIC} is set: the inspector panics on purpose after its first frame");
        }
        // Wait for something to happen, then take whatever else is waiting before the
        // next frame: a burst of keys or resizes is drawn once.
        let Ok(first) = rx.recv() else {
            return Ok(());
        };
        app.handle(first);
        while let Ok(more) = rx.try_recv() {
            app.handle(more);
        }
        for effect in app.take_effects() {
            match effect {
                Effect::Quit => return Ok(()),
                other => background.perform(other),
            }
        }
    }
}
