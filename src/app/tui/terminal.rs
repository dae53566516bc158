//! Taking the terminal for the inspector and giving it back as it was, on every exit.

use ratatui::crossterm::event::{DisableMouseCapture, EnableMouseCapture};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use std::io::Stdout;

/// The inspector's terminal.
pub type Terminal = ratatui::Terminal<ratatui::backend::CrosstermBackend<Stdout>>;

/// Raw mode, the alternate screen and mouse capture; the terminal is restored before a
/// panic's message is printed.
pub fn enter() -> std::io::Result<Terminal> {
    install_panic_hook();
    enable_raw_mode()?;
    let mut stdout = std::io::stdout();
    if let Err(e) = execute!(stdout, EnterAlternateScreen, EnableMouseCapture) {
        leave();
        return Err(e);
    }
    ratatui::Terminal::new(ratatui::backend::CrosstermBackend::new(stdout)).inspect_err(|_| leave())
}

/// Give the terminal back as it was: mouse capture off, main screen, cooked mode, cursor shown.
pub fn leave() {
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
