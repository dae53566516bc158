//! Which panel has the keys.

/// The panel that has the keys, in the order Tab visits them (reading order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    /// The preview, or the diagram in its place.
    Preview,
    /// The ray tree.
    Tree,
    /// The lesson, the details or the comparison.
    Notes,
    /// The step-through.
    Steps,
}

impl Focus {
    const ORDER: [Focus; 4] = [Focus::Preview, Focus::Tree, Focus::Notes, Focus::Steps];

    /// The panel `by` places on in Tab's order (negative: back).
    pub fn next(self, by: isize) -> Focus {
        let at = Focus::ORDER.iter().position(|&f| f == self).unwrap_or(0);
        Focus::ORDER[(at as isize + by).rem_euclid(4) as usize]
    }
}
