use super::*;
use crate::tree::Recording;

fn tree_of(file: &str, pixel: (u32, u32)) -> RayTree {
    let scene = crate::app::source::SceneSource::File(file.into())
        .load()
        .unwrap();
    Recording::of_pixel(&scene, pixel.0, pixel.1).tree
}

fn tree(pixel: (u32, u32)) -> RayTree {
    tree_of("tests/scenes/whitted.toml", pixel)
}

/// A floor point under the ball of the soft-shadow scene: 16 rays to the tube, 9 to
/// the lamp.
fn soft() -> RayTree {
    let t = tree_of("tests/scenes/soft-shadow.toml", (80, 100));
    let to = |light| {
        t.root
            .shadows
            .iter()
            .filter(|s| s.light == Some(light))
            .count()
    };
    assert_eq!((to(0), to(1)), (16, 9));
    t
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

#[test]
fn a_distributed_lights_rays_open_from_a_row_of_their_own() {
    let t = soft();
    let mut view = TreeView::default();
    let rows = view.rows(&t);
    let groups: Vec<&Row> = rows.iter().filter(|r| r.group).collect();
    assert_eq!(groups.len(), 2, "{rows:?}");
    // Closed, a group's row has its first ray's id and a path no ray has.
    let tube = groups[0].path.clone();
    assert_eq!(tube, RayPath(vec![Branch::Shadow(0, None)]));
    assert!(t.at_path(&tube).is_none());
    let first = &t.root.shadows[0];
    assert_eq!((groups[0].id, first.sample), (first.id, Some(0)));
    assert!(groups[0].has_children && !groups[0].expanded);
    // Opened, it lists every ray, the first too, one level deeper.
    view.expand(&tube);
    let rows = view.rows(&t);
    let at = rows.iter().position(|r| r.path == tube).unwrap();
    let under: Vec<&Row> = rows[at + 1..].iter().take_while(|r| r.level == 2).collect();
    let samples: Vec<Option<u32>> = under.iter().map(|r| t.node(r.id).unwrap().sample).collect();
    assert_eq!(samples, (0..16).map(Some).collect::<Vec<_>>());
    assert_eq!(under[0].path, RayPath(vec![Branch::Shadow(0, Some(0))]));
    assert!(under.iter().all(|r| !r.group));
    // Its ids, as the row shows them, are those of its rays, traced one after another.
    let group = LightGroup::at(&t, &tube).unwrap();
    assert_eq!(group.ids(), format!("[{}–{}]", first.id, first.id + 15));
    assert!(group.rays.windows(2).all(|w| w[1].id == w[0].id + 1));
    // Everything open: every ray shows once, and each group's row besides (a ray
    // reflected off the floor has its own two).
    view.expand_all(&t);
    let groups = t.nodes().iter().filter(|n| n.sample == Some(0)).count();
    assert!(groups > 2);
    let rows = view.rows(&t);
    assert_eq!(rows.len(), t.nodes().len() + groups);
    assert_eq!(rows.iter().filter(|r| r.group).count(), groups);
}

#[test]
fn a_groups_row_is_selected_entered_and_left_like_a_rays() {
    let t = soft();
    let mut view = TreeView::default();
    let tube = RayPath(vec![Branch::Shadow(0, None)]);
    // Down from the primary ray: the tube's row, which selects its first ray's steps.
    view.select(view.moved_by(&t, 1));
    assert_eq!(view.selected_path(&t), tube);
    assert_eq!(view.selected(&t), t.root.shadows[0].id);
    assert_eq!(view.selected_group(&t).map(|g| g.rays.len()), Some(16));
    // Opened, its first row is the first ray's, which is no group.
    view.expand(&tube);
    let first = view.first_shown_child(&t, &tube).unwrap();
    assert_eq!(first, RayPath(vec![Branch::Shadow(0, Some(0))]));
    view.select(first.clone());
    assert!(view.selected_group(&t).is_none());
    // Up from a ray of the group is its row; up from that, the primary ray.
    assert_eq!(view.parent_row(&t, &first), Some(tube.clone()));
    assert_eq!(view.parent_row(&t, &tube), Some(RayPath::default()));
    // A ray of the group revealed (a step of it shown) opens its row.
    let mut fresh = TreeView::default();
    let third = t.root.shadows[2].id;
    fresh.reveal(&t, third);
    assert_eq!(fresh.selected(&t), third);
    assert!(fresh.is_expanded(&tube));
    assert!(fresh.rows(&t).iter().any(|r| r.id == third && r.level == 2));
    // The group is kept by path on another pixel that has it.
    view.select(tube.clone());
    let next = tree_of("tests/scenes/soft-shadow.toml", (81, 100));
    assert_eq!(view.selected_path(&next), tube);
}
