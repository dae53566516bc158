//! What every panel of the inspector is: a component that draws itself from the shared
//! state it is given, lists the keys it takes, and handles the events routed to it.

use super::fit;
use super::state::State;
use super::theme;
use ratatui::buffer::Buffer;
use ratatui::crossterm::event::KeyEvent;
use ratatui::layout::{Position, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, BorderType};

/// What a component is given to draw and to handle an event.
pub struct Context<'a> {
    /// The scene, the picked pixel, its recording and the rest of the shared state.
    pub state: &'a State,
    /// The ray selected in the tree, which the details and the diagram show (of a
    /// distributed light's row, its first ray).
    pub selected: usize,
    /// The row selected in the tree: the ray's path, or a distributed light's group's.
    pub selected_row: crate::tree::RayPath,
    /// Whether this component has the keys.
    pub focused: bool,
    /// The number key that focuses it, shown in its title (a tab's is in the tab bar).
    pub number: Option<char>,
}

/// What a component did with an event.
#[derive(Clone, Debug, PartialEq)]
pub enum Handled {
    /// Not its event: the next in line may take it.
    No,
    /// Taken; the component changed only its own view state.
    Yes,
    /// Taken, and the app is asked to act on it.
    Do(Action),
}

/// What a component asks of the app, which owns the shared state.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// Pick this full-resolution pixel and trace its tree.
    Pick(u32, u32),
    /// Select this ray of the tree (and show its ancestors).
    SelectRay(usize),
    /// Select this row of the tree panel (a ray's or a distributed light's group's).
    SelectRow(crate::tree::RayPath),
    /// Show this step of the computation, and select its ray.
    GoToStep(usize),
    /// Change the scene.
    Edit(crate::app::edit::Edit),
    /// Open the command line holding this text.
    Prompt(String),
    /// Give this panel the keys.
    Focus(crate::app::tui::focus::Focus),
}

/// A key and what it does: a word or two for the key bar, a phrase for the help.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hint {
    /// The keys, as the user presses them.
    pub keys: &'static str,
    /// What they do, for the key bar.
    pub short: &'static str,
    /// What they do, for the help.
    pub long: &'static str,
}

impl Hint {
    /// A hint.
    pub const fn new(keys: &'static str, short: &'static str, long: &'static str) -> Hint {
        Hint { keys, short, long }
    }
}

/// A panel of the inspector.
pub trait Component {
    /// Draw into `area`. Drawing computes nothing: what it shows was computed when an
    /// event asked for it.
    fn draw(&self, ctx: &Context, area: Rect, buf: &mut Buffer);

    /// The keys this component takes while it has the focus.
    fn hints(&self) -> &'static [Hint];

    /// A key, while this component has the focus.
    fn on_key(&mut self, key: KeyEvent, ctx: &Context) -> Handled;

    /// A click at `at`, inside the component's `area`.
    fn on_click(&mut self, _at: Position, _area: Rect, _ctx: &Context) -> Handled {
        Handled::No
    }
}

/// A component's frame in `area`: its title after the number key that focuses it, cut
/// with an ellipsis if the border has no room for all of it.
pub fn panel<'a>(title: &str, ctx: &Context, area: Rect) -> Block<'a> {
    let title = match ctx.number {
        Some(number) => format!(" [{number}]{title}"),
        None => title.to_string(),
    };
    // The corners and the focus marker take three cells of the border.
    let room = usize::from(area.width.saturating_sub(3));
    let mut title = fit::clip(&title, room).into_owned();
    if title.ends_with('…') {
        title.push(' ');
    }
    frame(title, ctx.focused)
}

/// A frame. The focused one is unmistakable with or without colour: a thick yellow
/// border and a title in reverse video behind a `▶` marker.
pub fn frame<'a>(title: impl Into<Line<'a>>, focused: bool) -> Block<'a> {
    let title: Line<'a> = title.into();
    if focused {
        // Titles begin and end with a space, so the marker sits in the border's line.
        let mut marked = Line::from(Span::raw("▶"));
        marked.spans.extend(title.spans);
        Block::bordered()
            .border_type(BorderType::Thick)
            .title(marked.style(theme::FOCUSED_TITLE))
            .border_style(theme::FOCUSED_BORDER)
    } else {
        Block::bordered()
            .title(title.style(theme::TITLE))
            .border_style(theme::BORDER)
    }
}
