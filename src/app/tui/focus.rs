//! Which panel has the keys, and which of the tabbed panels shows.

/// The panel that has the keys, in the order Tab visits them (reading order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    /// The preview, or the diagram in its place.
    Preview,
    /// The ray tree.
    Tree,
    /// The selected ray's numbers (a tab on small screens).
    Details,
    /// The tabbed panel: the step-through, the lesson, the comparison.
    Tabs,
}

impl Focus {
    const ORDER: [Focus; 4] = [Focus::Preview, Focus::Tree, Focus::Details, Focus::Tabs];

    /// The panel `by` places on in Tab's order (negative: back), skipping the details
    /// when they are a tab.
    pub fn next(self, by: isize, details_apart: bool) -> Focus {
        let order: Vec<Focus> = Focus::ORDER
            .into_iter()
            .filter(|&f| details_apart || f != Focus::Details)
            .collect();
        let at = order.iter().position(|&f| f == self).unwrap_or(0);
        order[(at as isize + by).rem_euclid(order.len() as isize) as usize]
    }
}

/// What the tabbed panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tab {
    /// The step-through of the paper's pseudo-code.
    Steps,
    /// The lesson's text, probes and exercises.
    Lesson,
    /// The pinned tree against the current one.
    Compare,
    /// The selected ray's numbers, when the screen has no room for them apart.
    Details,
    /// The values of what the picked pixel shows, of the lights and the settings.
    Edit,
}

impl Tab {
    /// The tab's name in the tab bar.
    pub fn name(self) -> &'static str {
        match self {
            Tab::Steps => "steps",
            Tab::Lesson => "lesson",
            Tab::Compare => "compare",
            Tab::Details => "details",
            Tab::Edit => "edit",
        }
    }
}
