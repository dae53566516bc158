//! The inspector: a terminal UI to pick a pixel and step through its ray tree.

mod app;
mod diagram_panel;
mod help;
mod input;
mod theme;
mod tree_view;
mod view;

pub use app::{App, Focus, Notes};
pub use diagram_panel::{DiagramLayout, DiagramView};
pub use tree_view::{Row, TreeView};
pub use view::{MIN_HEIGHT, MIN_WIDTH, Panels, inner};

use ratatui::crossterm::event::{self, DisableMouseCapture, EnableMouseCapture, Event};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use std::io::{IsTerminal, Stdout};
use std::time::{Duration, Instant};

type Terminal = ratatui::Terminal<ratatui::backend::CrosstermBackend<Stdout>>;

/// Why the inspector could not run.
#[derive(Debug, thiserror::Error)]
pub enum InspectError {
    #[error(
        "the inspector needs a terminal, and standard input or output is not one.\n\
         For piped output use `raytree tree SCENE --pixel X,Y` (one pixel's ray tree) \
         or `raytree preview SCENE` (the picture)"
    )]
    NotATerminal,
    #[error("terminal: {0}")]
    Terminal(#[from] std::io::Error),
}

/// How often the scene file is checked for changes.
const FILE_POLL: Duration = Duration::from_millis(300);
/// How long to wait for input before looking at files and jobs again.
const TICK: Duration = Duration::from_millis(50);

/// Run the inspector until the user quits. The terminal is restored on every exit,
/// including a panic.
pub fn run(mut app: App) -> Result<(), InspectError> {
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err(InspectError::NotATerminal);
    }
    let mut terminal = enter()?;
    let result = event_loop(&mut terminal, &mut app);
    leave();
    app.stop_render();
    result
}

/// A test-only switch: set, the inspector panics after its first frame, so that a test
/// can check that the terminal is restored (tests/terminal.rs).
const TEST_PANIC: &str = "RAYTREE_TEST_PANIC";

fn event_loop(terminal: &mut Terminal, app: &mut App) -> Result<(), InspectError> {
    let mut last_poll = Instant::now();
    let test_panic = std::env::var_os(TEST_PANIC).is_some();
    while !app.quit {
        terminal.draw(|frame| app.draw(frame))?;
        if test_panic {
            panic!("{TEST_PANIC} is set: the inspector panics on purpose after its first frame");
        }
        if event::poll(TICK)? {
            match event::read()? {
                Event::Key(key) => app.on_key(key),
                Event::Mouse(mouse) => {
                    let size = terminal.size()?;
                    if let Some(panels) = Panels::of(size.into()) {
                        app.on_mouse(mouse, inner(panels.preview));
                    }
                }
                // The next draw traces the preview for the new panel size.
                Event::Resize(..) => {}
                _ => {}
            }
        }
        if last_poll.elapsed() >= FILE_POLL {
            app.poll_file();
            last_poll = Instant::now();
        }
        app.poll_render();
    }
    Ok(())
}

fn enter() -> Result<Terminal, InspectError> {
    install_panic_hook();
    enable_raw_mode()?;
    let mut stdout = std::io::stdout();
    if let Err(e) = execute!(stdout, EnterAlternateScreen, EnableMouseCapture) {
        leave();
        return Err(e.into());
    }
    let terminal = ratatui::Terminal::new(ratatui::backend::CrosstermBackend::new(stdout));
    terminal.map_err(|e| {
        leave();
        e.into()
    })
}

/// Give the terminal back as it was: mouse capture off, main screen, cooked mode, cursor shown.
fn leave() {
    let _ = execute!(
        std::io::stdout(),
        DisableMouseCapture,
        LeaveAlternateScreen,
        ratatui::crossterm::cursor::Show
    );
    let _ = disable_raw_mode();
}

/// Restore the terminal before the panic message is printed, so that it is readable.
fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        leave();
        previous(info);
    }));
}
