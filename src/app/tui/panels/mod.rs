//! The inspector's panels, one component each, and the overlays and bars around them.

pub mod compare;
pub mod details;
pub mod diagram;
pub mod help;
pub mod lesson;
pub mod preview;
pub mod scroll;
pub mod status;
pub mod steps;
pub mod tree;

/// The panels, each with its own view state.
#[derive(Default)]
pub struct Panels {
    /// The preview.
    pub preview: preview::PreviewPanel,
    /// The ray diagram, in the preview's place when shown.
    pub diagram: diagram::DiagramPanel,
    /// The ray tree.
    pub tree: tree::TreePanel,
    /// The selected ray's numbers.
    pub details: details::DetailsPanel,
    /// The lesson.
    pub lesson: lesson::LessonPanel,
    /// The pinned tree against the current one.
    pub compare: compare::ComparePanel,
    /// The step-through.
    pub steps: steps::StepsPanel,
}
