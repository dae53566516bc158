//! The inspector's panels, one component each, and the overlays and bars around them.

pub mod diagram;
pub mod edit;
pub mod help;
pub mod notes;
pub mod overlay;
pub mod preview;
pub mod scroll;
pub mod status;
pub mod steps;
pub mod tree;

use super::state::State;
use crate::tree::RayPath;

/// The panels, each with its own view state.
pub struct Panels {
    /// The preview.
    pub preview: preview::PreviewPanel,
    /// The ray diagram, in the preview's place when shown.
    pub diagram: diagram::DiagramPanel,
    /// The ray tree.
    pub tree: tree::TreePanel,
    /// The selected ray's numbers.
    pub details: notes::NotesPanel,
    /// The lesson's text, probes and exercises.
    pub lesson: notes::NotesPanel,
    /// The pinned tree against the current one.
    pub compare: notes::NotesPanel,
    /// The step-through.
    pub steps: steps::StepsPanel,
    /// The values of what is edited.
    pub edit: edit::EditPanel,
}

impl Panels {
    /// The ray selected in the tree panel, in the tree on screen (0 before there is one).
    pub fn selected(&self, state: &State) -> usize {
        state
            .recording
            .as_ref()
            .map_or(0, |r| self.tree.view.selected(&r.tree))
    }

    /// The row selected in the tree panel, in the tree on screen.
    pub fn selected_row(&self, state: &State) -> RayPath {
        state
            .recording
            .as_ref()
            .map(|r| self.tree.view.selected_path(&r.tree))
            .unwrap_or_default()
    }
}
