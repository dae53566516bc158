//! Which rays of a tree are shown, expanded and selected: a tree-list model with no UI.
//!
//! Rays are named by their path from the primary ray (primary → refracted → shadow to the
//! sun), not by their id in one tree: what is open and what is selected stays so when
//! the student moves to the next pixel or saves an edit, wherever those rays still exist.
//!
//! A distributed light's shadow rays show as one row of their own, which opens to them
//! all: a point lit by a 4 × 4 tube has 16 of them.

mod group;

use crate::tree::{Branch, RayNode, RayPath, RayTree};
pub use group::LightGroup;
use group::{Shown, group_path, shown_children};
use std::collections::BTreeSet;

/// One visible line of the tree panel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Row {
    /// What the row is: a ray's path, or a distributed light's group's (its rays' parent's
    /// path and a shadow branch to the light with no sample number).
    pub path: RayPath,
    /// The ray's id; for a group, its first ray's.
    pub id: usize,
    /// Nesting level: 0 for the primary ray.
    pub level: usize,
    /// Whether the row has rows under it to show.
    pub has_children: bool,
    /// Whether they are shown.
    pub expanded: bool,
    /// Whether the row stands for all the shadow rays of a distributed light (its
    /// `LightGroup`), which it opens to.
    pub group: bool,
}

/// The expanded rows and the selected one, by path.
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
        self.push_rows(&tree.root, &mut RayPath::default(), 0, &mut rows);
        rows
    }

    fn push_rows(&self, node: &RayNode, path: &mut RayPath, level: usize, rows: &mut Vec<Row>) {
        let has_children = node.children().next().is_some();
        let expanded = has_children && self.expanded.contains(path);
        rows.push(Row {
            path: path.clone(),
            id: node.id,
            level,
            has_children,
            expanded,
            group: false,
        });
        if !expanded {
            return;
        }
        for shown in shown_children(node) {
            match shown {
                Shown::Ray(child) => {
                    path.0.extend(child.branch());
                    self.push_rows(child, path, level + 1, rows);
                    path.0.pop();
                }
                Shown::Group(group) => {
                    let at = group_path(path, group.light);
                    let open = self.expanded.contains(&at);
                    rows.push(Row {
                        path: at,
                        id: group.rays[0].id,
                        level: level + 1,
                        has_children: true,
                        expanded: open,
                        group: true,
                    });
                    for ray in group.rays.iter().filter(|_| open) {
                        path.0.extend(ray.branch());
                        self.push_rows(ray, path, level + 2, rows);
                        path.0.pop();
                    }
                }
            }
        }
    }

    /// The row selected in `tree`: the selected path if the tree has a ray or a group
    /// there, else the nearest ancestor it has.
    pub fn selected_path(&self, tree: &RayTree) -> RayPath {
        let mut path = self.selected.clone();
        while tree.at_path(&path).is_none() && LightGroup::at(tree, &path).is_none() {
            path.0.pop();
        }
        path
    }

    /// The id of the selected ray in `tree` (of a group, its first ray's).
    pub fn selected(&self, tree: &RayTree) -> usize {
        let path = self.selected_path(tree);
        match LightGroup::at(tree, &path) {
            Some(group) => group.rays[0].id,
            None => tree.at_path(&path).map_or(tree.root.id, |n| n.id),
        }
    }

    /// The distributed light's rays, when their row is the one selected.
    pub fn selected_group<'t>(&self, tree: &'t RayTree) -> Option<LightGroup<'t>> {
        LightGroup::at(tree, &self.selected_path(tree))
    }

    /// Select the row at `path`.
    pub fn select(&mut self, path: RayPath) {
        self.selected = path;
    }

    /// Select the ray `id` of `tree` and expand the rows above it so that it is visible.
    pub fn reveal(&mut self, tree: &RayTree, id: usize) {
        let Some(path) = tree.path_of(id) else { return };
        for len in 0..path.0.len() {
            self.expanded.insert(RayPath(path.0[..len].to_vec()));
        }
        if let Some(Branch::Shadow(light, Some(_))) = path.0.last() {
            let parent = RayPath(path.0[..path.0.len() - 1].to_vec());
            let group = group_path(&parent, *light);
            if LightGroup::at(tree, &group).is_some() {
                self.expanded.insert(group);
            }
        }
        self.selected = path;
    }

    /// Whether the rows under the row at `path` show.
    pub fn is_expanded(&self, path: &RayPath) -> bool {
        self.expanded.contains(path)
    }

    /// Expand a collapsed row, collapse an expanded one.
    pub fn toggle(&mut self, path: &RayPath) {
        if !self.expanded.remove(path) {
            self.expanded.insert(path.clone());
        }
    }

    /// Show the rows under the row at `path`.
    pub fn expand(&mut self, path: &RayPath) {
        self.expanded.insert(path.clone());
    }

    /// Hide the rows under the row at `path`.
    pub fn collapse(&mut self, path: &RayPath) {
        self.expanded.remove(path);
    }

    /// Show every row of `tree`.
    pub fn expand_all(&mut self, tree: &RayTree) {
        fn open(node: &RayNode, path: &mut RayPath, expanded: &mut BTreeSet<RayPath>) {
            if node.children().next().is_some() {
                expanded.insert(path.clone());
            }
            for shown in shown_children(node) {
                let rays = match shown {
                    Shown::Ray(child) => vec![child],
                    Shown::Group(group) => {
                        expanded.insert(group_path(path, group.light));
                        group.rays
                    }
                };
                for ray in rays {
                    path.0.extend(ray.branch());
                    open(ray, path, expanded);
                    path.0.pop();
                }
            }
        }
        open(&tree.root, &mut RayPath::default(), &mut self.expanded);
    }

    /// Show only the primary ray, and select it.
    pub fn collapse_all(&mut self) {
        self.expanded.clear();
        self.selected = RayPath::default();
    }

    /// The row `delta` visible rows up or down from the selected one.
    pub fn moved_by(&self, tree: &RayTree, delta: isize) -> RayPath {
        let mut rows = self.rows(tree);
        let selected = self.selected_path(tree);
        let at = rows.iter().position(|r| r.path == selected).unwrap_or(0);
        let to = at
            .saturating_add_signed(delta)
            .min(rows.len().saturating_sub(1));
        rows.swap_remove(to).path
    }

    /// The first row under the row at `path`, when it is open.
    pub fn first_shown_child(&self, tree: &RayTree, path: &RayPath) -> Option<RayPath> {
        let mut rows = self.rows(tree);
        let at = rows.iter().position(|r| &r.path == path)?;
        let level = rows[at].level;
        (rows.get(at + 1)?.level > level).then(|| rows.swap_remove(at + 1).path)
    }

    /// The row the row at `path` is under, for "collapse or go up": a distributed
    /// light's ray is under its group's row.
    pub fn parent_row(&self, tree: &RayTree, path: &RayPath) -> Option<RayPath> {
        let mut rows = self.rows(tree);
        let at = rows.iter().position(|r| &r.path == path)?;
        let level = rows[at].level;
        let parent = rows[..at].iter().rposition(|r| r.level < level)?;
        Some(rows.swap_remove(parent).path)
    }
}

#[cfg(test)]
mod tests;
