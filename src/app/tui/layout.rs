//! Where each panel of the inspector goes on the screen.
//!
//! A large screen (at least 90 × 26) puts the preview top left at the image's aspect, as
//! wide as three fifths of the screen, with the tabbed panel (steps, lesson, comparison)
//! under it; the tree and the selected ray's details share the right. The comparison,
//! when it shows, takes the full width under them. A small screen gives the preview the
//! whole left, and the details become a tab beside the tree. `z` gives one panel all of it.

use super::focus::{Focus, Tab};
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::Block;

/// The smallest terminal the layout fits in.
pub const MIN_WIDTH: u16 = 60;
/// The smallest terminal the layout fits in.
pub const MIN_HEIGHT: u16 = 16;

/// The smallest large screen.
const LARGE: (u16, u16) = (90, 26);
/// The fewest rows the tabbed panel has on a large screen, where it has a third of the
/// rows at least: the lesson's text and the steps are read there, and a preview a few
/// rows shorter shows the scene as well.
const TABS_ROWS: u16 = 9;
/// The fewest rows the tree panel has on a large screen, when the right has room for
/// them: the primary ray and the first of its children show before any is chosen.
const TREE_ROWS: u16 = 8;
/// The most rows the status line wraps to, on a screen of fewer than 4 × as many rows
/// (a quarter of the panels' rows on a taller one): a quiz question or a probe's note
/// is read whole.
const STATUS_ROWS: u16 = 5;

/// The panels' areas. A panel that is not on screen has an empty area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Areas {
    /// The preview or the ray diagram.
    pub preview: Rect,
    /// The ray tree.
    pub tree: Rect,
    /// The selected ray's numbers; empty on a small screen, where they are a tab.
    pub details: Rect,
    /// The tabbed panel.
    pub tabs: Rect,
    /// The status line.
    pub status: Rect,
    /// The key bar.
    pub keys: Rect,
}

/// What the layout depends on besides the screen's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrangement {
    /// The image's width over its height.
    pub aspect: f64,
    /// The tab the tabbed panel shows (the comparison takes the full width).
    pub tab: Tab,
    /// The panel zoomed to the whole screen, if any.
    pub zoomed: Option<Focus>,
    /// Rows the status line needs (a long message wraps, over the panels' bottom rows).
    pub status_rows: u16,
    /// Rows the comparison needs, when it shows.
    pub compare_rows: u16,
    /// Rows the tree panel needs (its rays, its border and what it says beside them).
    pub tree_rows: u16,
}

impl Areas {
    /// None when the terminal is too small for a usable layout.
    pub fn of(area: Rect, arrangement: Arrangement) -> Option<Areas> {
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            return None;
        }
        // The panels keep their places whatever the status line says: a long message
        // wraps upward over the bottom of the panels while it shows, and the panels of
        // text there end above it (the preview stays as it is, so that the picture is
        // not traced again for a message).
        let [body, _, keys] = Layout::vertical([
            Constraint::Fill(1),
            Constraint::Length(1),
            Constraint::Length(1),
        ])
        .areas(area);
        let most = STATUS_ROWS.max(body.height / 4);
        let status_rows = arrangement.status_rows.clamp(1, most).min(body.height);
        let status = Rect {
            y: keys.y - status_rows,
            height: status_rows,
            ..keys
        };
        let mut areas = if body.width >= LARGE.0 && body.height + 2 >= LARGE.1 {
            large(body, arrangement)
        } else {
            small(body)
        };
        if let Some(zoomed) = arrangement.zoomed {
            let only = |_: Rect, is: bool| if is { body } else { Rect::ZERO };
            let details_apart = !areas.details.is_empty();
            areas = Areas {
                preview: only(areas.preview, zoomed == Focus::Preview),
                tree: only(areas.tree, zoomed == Focus::Tree),
                details: only(areas.details, zoomed == Focus::Details && details_apart),
                tabs: only(
                    areas.tabs,
                    zoomed == Focus::Tabs || (zoomed == Focus::Details && !details_apart),
                ),
                ..areas
            };
        }
        let above = |panel: Rect| above_status(panel, status);
        Some(Areas {
            tree: above(areas.tree),
            details: above(areas.details),
            tabs: above(areas.tabs),
            status,
            keys,
            ..areas
        })
    }

    /// Whether the details have a panel of their own (else they are a tab).
    pub fn details_apart(&self) -> bool {
        !self.details.is_empty()
    }
}

fn large(body: Rect, arrangement: Arrangement) -> Areas {
    // The preview as tall as the image's aspect asks (a cell is two pixels high), leaving
    // the tabbed panel its rows; no wider than the image is then, the rest going right.
    let widest = body.width * 3 / 5;
    let inner_width = f64::from(widest.saturating_sub(2));
    let image_rows = (inner_width / arrangement.aspect / 2.0).ceil() as u16 + 2;
    // The comparison, two trees side by side over the full width, takes the rows it
    // needs, up to half the height.
    let wide_tabs = arrangement.tab == Tab::Compare;
    let fewest = TABS_ROWS.max(body.height / 3);
    let tabs_rows = if wide_tabs {
        arrangement
            .compare_rows
            .clamp(fewest, fewest.max(body.height / 2))
    } else {
        fewest
    };
    let preview_rows = image_rows.min(body.height.saturating_sub(tabs_rows));
    let image_columns =
        (f64::from(preview_rows.saturating_sub(2)) * 2.0 * arrangement.aspect).ceil() as u16;
    let left_width = widest.min(image_columns + 2);
    let [top, bottom] =
        Layout::vertical([Constraint::Length(preview_rows), Constraint::Fill(1)]).areas(body);
    let [preview, _] =
        Layout::horizontal([Constraint::Length(left_width), Constraint::Fill(1)]).areas(top);
    let (right, tabs) = if wide_tabs {
        let [_, right] =
            Layout::horizontal([Constraint::Length(left_width), Constraint::Fill(1)]).areas(top);
        (right, bottom)
    } else {
        let [left, right] =
            Layout::horizontal([Constraint::Length(left_width), Constraint::Fill(1)]).areas(body);
        let [_, tabs] =
            Layout::vertical([Constraint::Length(preview_rows), Constraint::Fill(1)]).areas(left);
        (right, tabs)
    };
    // The tree the rows its rays need, up to 45% of the right, and the details of the
    // ray chosen the rest: a small tree's empty rows would cut the numbers read there.
    let most = (u32::from(right.height) * 45 / 100) as u16;
    let tree_rows = arrangement.tree_rows.clamp(TREE_ROWS.min(most), most);
    let [tree, details] =
        Layout::vertical([Constraint::Length(tree_rows), Constraint::Fill(1)]).areas(right);
    Areas {
        preview,
        tree,
        details,
        tabs,
        status: Rect::ZERO,
        keys: Rect::ZERO,
    }
}

fn small(body: Rect) -> Areas {
    let [preview, right] =
        Layout::horizontal([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(body);
    let [tree, tabs] =
        Layout::vertical([Constraint::Percentage(45), Constraint::Percentage(55)]).areas(right);
    Areas {
        preview,
        tree,
        details: Rect::ZERO,
        tabs,
        status: Rect::ZERO,
        keys: Rect::ZERO,
    }
}

/// A panel of text that reaches under the status line ends above it, so that no line
/// of it is hidden (the steps' own text is at a panel's bottom), when enough of it is
/// left to show a line.
fn above_status(panel: Rect, status: Rect) -> Rect {
    let height = status.y.saturating_sub(panel.y);
    if panel.bottom() <= status.y || height < 3 {
        return panel;
    }
    Rect { height, ..panel }
}

/// The inside of a bordered panel.
pub fn inner(area: Rect) -> Rect {
    Block::bordered().inner(area)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn areas(width: u16, height: u16, status_rows: u16) -> Areas {
        let arrangement = Arrangement {
            aspect: 4.0 / 3.0,
            tab: Tab::Steps,
            zoomed: None,
            status_rows,
            compare_rows: 0,
            tree_rows: u16::MAX,
        };
        Areas::of(Rect::new(0, 0, width, height), arrangement).unwrap()
    }

    #[test]
    fn the_panels_of_text_end_above_a_wrapped_status_line_and_the_preview_stays() {
        for (width, height) in [(80, 24), (120, 40)] {
            let one = areas(width, height, 1);
            let wrapped = areas(width, height, 5);
            assert_eq!(wrapped.status.height, 5);
            assert_eq!(wrapped.status.bottom(), one.keys.y);
            for panel in [wrapped.tree, wrapped.details, wrapped.tabs] {
                assert!(panel.bottom() <= wrapped.status.y, "{panel:?} {wrapped:?}");
            }
            // Only the bottom panels shrink, by the rows the status line took.
            assert_eq!(wrapped.tabs.height, one.tabs.height - 4);
            assert_eq!(wrapped.tree, one.tree);
            assert_eq!(wrapped.preview, one.preview);
        }
        // A tall screen lets it wrap to a quarter of the panels' rows; a short one to 5.
        assert_eq!(areas(120, 40, 30).status.height, 9);
        assert_eq!(areas(80, 24, 30).status.height, 5);
    }

    #[test]
    fn the_tree_takes_the_rows_its_rays_need_and_the_details_the_rest() {
        let with = |tree_rows| {
            let arrangement = Arrangement {
                aspect: 4.0 / 3.0,
                tab: Tab::Steps,
                zoomed: None,
                status_rows: 1,
                compare_rows: 0,
                tree_rows,
            };
            Areas::of(Rect::new(0, 0, 120, 40), arrangement).unwrap()
        };
        let (small, fewest, large) = (with(3), with(11), with(u16::MAX));
        // 45% of the right's 38 rows at most, 8 at least.
        assert_eq!(
            (small.tree.height, fewest.tree.height, large.tree.height),
            (8, 11, 17)
        );
        for areas in [small, fewest, large] {
            assert_eq!(areas.details.y, areas.tree.bottom());
            assert_eq!(areas.details.bottom(), large.details.bottom());
        }
    }
}
