//! Which rays of a tree are shown, expanded and selected: a tree-list model with no UI.
//!
//! Rays are named by their path from the primary ray (primary → refracted → shadow to the
//! sun), not by their id in one tree: what is open and what is selected stays so when
//! the student moves to the next pixel or saves an edit, wherever those rays still exist.
//!
//! A distributed light's shadow rays show as one row, their first ray's, which opens to
//! the others: a point lit by a 4 × 4 tube has 16 of them.

use crate::tree::{RayNode, RayPath, RayTree};
use std::collections::BTreeSet;

/// One visible line of the tree panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Row {
    /// The ray's id.
    pub id: usize,
    /// Nesting level: 0 for the primary ray.
    pub level: usize,
    /// Whether the ray has children to show.
    pub has_children: bool,
    /// Whether they are shown.
    pub expanded: bool,
    /// For the first shadow ray of a distributed light: the row stands for all of the
    /// light's rays, and opens to the others (its `LightGroup`).
    pub group: bool,
}

/// A ray's children as the panel shows them: each with the rays its row stands for
/// besides itself (a distributed light's other shadow rays).
fn shown_children(node: &RayNode) -> Vec<(&RayNode, Vec<&RayNode>)> {
    let mut out = Vec::new();
    for child in node.children() {
        match child.sample {
            Some(0) => {
                let rest = node
                    .shadows
                    .iter()
                    .filter(|s| s.light == child.light && s.sample.is_some_and(|n| n > 0))
                    .collect();
                out.push((child, rest));
            }
            Some(_) => {}
            None => out.push((child, Vec::new())),
        }
    }
    out
}

/// Whether the row of `node` (a child of `parent`, if any) opens to more rows.
fn opens(parent: Option<&RayNode>, node: &RayNode) -> bool {
    node.children().next().is_some()
        || (node.sample == Some(0)
            && parent.is_some_and(|p| {
                shown_children(p)
                    .iter()
                    .any(|(head, rest)| head.id == node.id && !rest.is_empty())
            }))
}

/// The expanded rays and the selected one, by path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TreeView {
    expanded: BTreeSet<RayPath>,
    selected: RayPath,
}

impl Default for TreeView {
    /// The primary ray expanded, so its shadow, reflected and refracted rays show.
    fn default() -> Self {
        TreeView {
            expanded: BTreeSet::from([RayPath::default()]),
            selected: RayPath::default(),
        }
    }
}

impl TreeView {
    /// The lines to draw, parents before children.
    pub fn rows(&self, tree: &RayTree) -> Vec<Row> {
        let mut rows = Vec::new();
        self.push_rows(&tree.root, &mut RayPath::default(), &mut rows);
        rows
    }

    fn push_rows(&self, node: &RayNode, path: &mut RayPath, rows: &mut Vec<Row>) {
        let has_children = node.children().next().is_some();
        let expanded = has_children && self.expanded.contains(path);
        rows.push(Row {
            id: node.id,
            level: path.0.len(),
            has_children,
            expanded,
            group: false,
        });
        if !expanded {
            return;
        }
        for (child, rest) in shown_children(node) {
            path.0.extend(child.branch());
            if rest.is_empty() {
                self.push_rows(child, path, rows);
            } else {
                let open = self.expanded.contains(path);
                rows.push(Row {
                    id: child.id,
                    level: path.0.len(),
                    has_children: true,
                    expanded: open,
                    group: true,
                });
                if open {
                    rows.extend(rest.iter().map(|r| Row {
                        id: r.id,
                        level: path.0.len() + 1,
                        has_children: false,
                        expanded: false,
                        group: false,
                    }));
                }
            }
            path.0.pop();
        }
    }

    /// The first row under ray `id`'s, when it is open.
    pub fn first_shown_child(&self, tree: &RayTree, id: usize) -> Option<usize> {
        let rows = self.rows(tree);
        let at = rows.iter().position(|r| r.id == id)?;
        let next = rows.get(at + 1)?;
        (next.level > rows[at].level).then_some(next.id)
    }

    /// The id of the selected ray in `tree`: the ray at the selected path, or the
    /// nearest ancestor this tree has.
    pub fn selected(&self, tree: &RayTree) -> usize {
        let mut path = self.selected.clone();
        loop {
            if let Some(node) = tree.at_path(&path) {
                return node.id;
            }
            if path.0.pop().is_none() {
                return tree.root.id;
            }
        }
    }

    /// Select the ray `id` of `tree` and expand its ancestors so that it is visible.
    pub fn reveal(&mut self, tree: &RayTree, id: usize) {
        let Some(path) = tree.path_of(id) else { return };
        for len in 0..path.0.len() {
            self.expanded.insert(RayPath(path.0[..len].to_vec()));
        }
        self.selected = path;
    }

    /// Whether the ray `id`'s children show.
    pub fn is_expanded(&self, tree: &RayTree, id: usize) -> bool {
        tree.path_of(id).is_some_and(|p| self.expanded.contains(&p))
    }

    /// Expand a collapsed ray, collapse an expanded one.
    pub fn toggle(&mut self, tree: &RayTree, id: usize) {
        if let Some(path) = tree.path_of(id)
            && !self.expanded.remove(&path)
        {
            self.expanded.insert(path);
        }
    }

    /// Show the ray's children.
    pub fn expand(&mut self, tree: &RayTree, id: usize) {
        self.expanded.extend(tree.path_of(id));
    }

    /// Hide the ray's children.
    pub fn collapse(&mut self, tree: &RayTree, id: usize) {
        if let Some(path) = tree.path_of(id) {
            self.expanded.remove(&path);
        }
    }

    /// Show every ray of `tree`.
    pub fn expand_all(&mut self, tree: &RayTree) {
        for node in tree.nodes() {
            let parent = Self::parent_of(tree, node.id).and_then(|p| tree.node(p));
            if opens(parent, node) {
                self.expanded.extend(tree.path_of(node.id));
            }
        }
    }

    /// Show only the primary ray, and select it.
    pub fn collapse_all(&mut self) {
        self.expanded.clear();
        self.selected = RayPath::default();
    }

    /// The ray `delta` visible rows up or down from the selected one.
    pub fn moved_by(&self, tree: &RayTree, delta: isize) -> usize {
        let rows = self.rows(tree);
        let selected = self.selected(tree);
        let at = rows.iter().position(|r| r.id == selected).unwrap_or(0);
        let to = at
            .saturating_add_signed(delta)
            .min(rows.len().saturating_sub(1));
        rows.get(to).map_or(0, |r| r.id)
    }

    /// The parent of ray `id`, for "collapse or go up".
    pub fn parent_of(tree: &RayTree, id: usize) -> Option<usize> {
        let mut path = tree.path_of(id)?;
        path.0.pop()?;
        tree.at_path(&path).map(|n| n.id)
    }
}

/// The shadow rays a distributed light's row stands for: from `parent`'s hit to `light`.
pub struct LightGroup<'t> {
    /// The ray whose hit they start from.
    pub parent: &'t RayNode,
    /// The light.
    pub light: usize,
    /// All of them, the first (whose row it is) first.
    pub rays: Vec<&'t RayNode>,
}

impl<'t> LightGroup<'t> {
    /// The group whose row is ray `id`'s, if its row stands for more rays than its own.
    pub fn of(tree: &'t RayTree, id: usize) -> Option<LightGroup<'t>> {
        let parent = tree.node(TreeView::parent_of(tree, id)?)?;
        let (first, rest) = shown_children(parent)
            .into_iter()
            .find(|(head, rest)| head.id == id && !rest.is_empty())?;
        Some(LightGroup {
            parent,
            light: first.light?,
            rays: std::iter::once(first).chain(rest).collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::Recording;

    fn tree(pixel: (u32, u32)) -> RayTree {
        let scene = crate::app::source::SceneSource::File("tests/scenes/whitted.toml".into())
            .load()
            .unwrap();
        Recording::of_pixel(&scene, pixel.0, pixel.1).tree
    }

    #[test]
    fn expansion_and_selection_follow_paths_from_pixel_to_pixel() {
        // Two neighbouring pixels of the glass sphere: the same rays, other ids maybe.
        let (a, b) = (tree((250, 180)), tree((251, 180)));
        let mut view = TreeView::default();
        let refracted = a.root.refracted.as_deref().unwrap();
        let deep = refracted.refracted.as_deref().unwrap();
        view.reveal(&a, deep.id);
        assert_eq!(view.selected(&a), deep.id);
        // On the next pixel the same ray is selected and its ancestors are open.
        let same = b.at_path(&a.path_of(deep.id).unwrap()).unwrap();
        assert_eq!(view.selected(&b), same.id);
        let shown: Vec<usize> = view.rows(&b).iter().map(|r| r.id).collect();
        assert!(shown.contains(&same.id), "{shown:?}");
        // Where the path ends early, the nearest ancestor is selected.
        let sky = tree((5, 5));
        assert_eq!(view.selected(&sky), sky.root.id);
    }

    #[test]
    fn everything_expands_and_collapses_to_the_root() {
        let t = tree((250, 180));
        let mut view = TreeView::default();
        view.expand_all(&t);
        assert_eq!(view.rows(&t).len(), t.nodes().len(), "every ray shows");
        view.collapse_all();
        assert_eq!(view.rows(&t).len(), 1, "only the primary ray");
        assert_eq!(view.selected(&t), 0);
    }
}
