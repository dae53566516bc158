//! Which rays of a tree are shown, expanded and selected: a tree-list model with no UI.

use crate::tree::{RayNode, RayTree};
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
}

/// The expanded rays and the selected one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TreeView {
    expanded: BTreeSet<usize>,
    /// The selected ray's id.
    pub selected: usize,
}

impl Default for TreeView {
    /// The primary ray expanded, so its shadow, reflected and refracted rays show.
    fn default() -> Self {
        TreeView {
            expanded: BTreeSet::from([0]),
            selected: 0,
        }
    }
}

impl TreeView {
    /// The lines to draw, parents before children.
    pub fn rows(&self, tree: &RayTree) -> Vec<Row> {
        let mut rows = Vec::new();
        self.push_rows(&tree.root, 0, &mut rows);
        rows
    }

    fn push_rows(&self, node: &RayNode, level: usize, rows: &mut Vec<Row>) {
        let has_children = node.children().next().is_some();
        let expanded = has_children && self.expanded.contains(&node.id);
        rows.push(Row {
            id: node.id,
            level,
            has_children,
            expanded,
        });
        if expanded {
            for child in node.children() {
                self.push_rows(child, level + 1, rows);
            }
        }
    }

    /// Whether the ray's children show.
    pub fn is_expanded(&self, id: usize) -> bool {
        self.expanded.contains(&id)
    }

    /// Expand a collapsed ray, collapse an expanded one.
    pub fn toggle(&mut self, id: usize) {
        if !self.expanded.remove(&id) {
            self.expanded.insert(id);
        }
    }

    /// Show the ray's children.
    pub fn expand(&mut self, id: usize) {
        self.expanded.insert(id);
    }

    /// Hide the ray's children.
    pub fn collapse(&mut self, id: usize) {
        self.expanded.remove(&id);
    }

    /// Select `id` and expand its ancestors so that it is visible.
    pub fn reveal(&mut self, tree: &RayTree, id: usize) {
        if let Some(path) = path_to(&tree.root, id) {
            self.expanded.extend(&path[..path.len() - 1]);
            self.selected = id;
        }
    }

    /// Move the selection `delta` visible rows up or down.
    pub fn move_by(&mut self, tree: &RayTree, delta: isize) {
        let rows = self.rows(tree);
        let at = rows.iter().position(|r| r.id == self.selected).unwrap_or(0);
        let to = at
            .saturating_add_signed(delta)
            .min(rows.len().saturating_sub(1));
        self.selected = rows.get(to).map_or(0, |r| r.id);
    }

    /// The parent of the selected ray, for "collapse or go up".
    pub fn parent_of(tree: &RayTree, id: usize) -> Option<usize> {
        let path = path_to(&tree.root, id)?;
        (path.len() >= 2).then(|| path[path.len() - 2])
    }

    /// Keep what still exists after the tree was rebuilt (another pixel, a reload).
    pub fn retain(&mut self, tree: &RayTree) {
        let count = tree.nodes().len();
        self.expanded.retain(|&id| id < count);
        if self.selected >= count {
            self.selected = 0;
        }
    }
}

/// The ids from the root down to `id`.
fn path_to(node: &RayNode, id: usize) -> Option<Vec<usize>> {
    if node.id == id {
        return Some(vec![id]);
    }
    node.children().find_map(|child| {
        let mut path = path_to(child, id)?;
        path.insert(0, node.id);
        Some(path)
    })
}
