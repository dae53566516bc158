//! Two trees of the same pixel side by side, with the first difference marked: what an
//! edit of the scene changed in the computation.
//!
//! Rays are paired by their path from the primary ray (primary → refracted → shadow to
//! the sun …), so that a ray one tree has and the other has not shows as such and leaves
//! the pairs after it alone.

use super::path::{Branch, RayPath};
use super::{PSEUDO_CODE, RayNode, RayTree, Recording, StepEvent, node_summary, step_text, vector};
use crate::printable;
use crate::trace::{Blocker, Hit, LightTerm};
use std::fmt::Write;

/// The comparison of two trees, as text.
pub struct TreeDiff {
    /// The first step of the computation that differs, and the ray it concerns (its id
    /// in A, or in B where A has no such step).
    pub first: Option<(usize, usize)>,
    /// The two trees' labels (`A: scene.toml`), first.
    labels: String,
    /// The pixels' colours (and which primary ray of them), above the rows.
    head: String,
    /// The rays side by side, when the trees differ.
    rows: Vec<SideBySide>,
    /// The legend and the first difference under the rows, or that the trees are the
    /// same.
    tail: String,
}

/// A row of the two trees side by side: a ray of A, how it compares, the ray of B.
#[derive(Clone, Debug, PartialEq)]
struct SideBySide {
    /// The row of the first difference.
    first: bool,
    a: String,
    sign: char,
    b: String,
}

/// The widest A's column is in `raytree diff`'s text.
const A_COLUMN: usize = 72;

/// Below this many columns B's ray goes under A's rather than beside it: two columns
/// of 30 would show little of either.
pub const SIDE_BY_SIDE: usize = 66;

impl TreeDiff {
    /// The comparison, as `raytree diff` prints it (A's column at most 72 wide).
    pub fn text(&self) -> String {
        self.text_within(usize::MAX)
    }

    /// The lines of the comparison side by side (in at least [`SIDE_BY_SIDE`] columns).
    pub fn line_count(&self) -> usize {
        let side_by_side = if self.rows.is_empty() {
            0
        } else {
            self.rows.len() + 2
        };
        [&self.labels, &self.head, &self.tail]
            .iter()
            .map(|t| t.lines().count())
            .sum::<usize>()
            + side_by_side
    }

    /// The comparison for `columns` of room: A's column takes at most half of it (and
    /// at most 72), so that B's rays show beside it.
    pub fn text_within(&self, columns: usize) -> String {
        self.labels.clone() + &self.unlabelled(columns)
    }

    /// [`TreeDiff::text_within`] without the labels, for a comparison of several
    /// primary rays of a pixel under one pair of labels.
    pub fn unlabelled(&self, columns: usize) -> String {
        let mut text = self.head.clone();
        if self.rows.is_empty() {
            return text + &self.tail;
        }
        if columns < SIDE_BY_SIDE {
            // A's ray, then B's under it where it differs: each line is whole.
            text.push('\n');
            for row in &self.rows {
                let pointer = if row.first { '▶' } else { ' ' };
                let (a, b) = (&row.a, &row.b);
                let (label, first) = if a.is_empty() { ("B", b) } else { ("A", a) };
                let _ = writeln!(text, "{pointer} {} {label} {first}", row.sign);
                if !a.is_empty() && !b.is_empty() && a != b {
                    let _ = writeln!(text, "    B {b}");
                }
            }
            return text + &self.tail;
        }
        let longest = self.rows.iter().map(|r| r.a.chars().count()).max();
        let width = longest
            .unwrap_or(0)
            .min(A_COLUMN)
            .min(columns.saturating_sub(6) / 2);
        let _ = writeln!(text, "\n  {:width$}     B", "A");
        for row in &self.rows {
            let pointer = if row.first { '▶' } else { ' ' };
            let a = if row.a.chars().count() > width {
                let kept: String = row.a.chars().take(width.saturating_sub(1)).collect();
                kept + "…"
            } else {
                row.a.clone()
            };
            let _ = writeln!(text, "{pointer} {a:width$}  {}  {}", row.sign, row.b);
        }
        text + &self.tail
    }
}

/// How a pair of rays compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    /// The ray and every ray below it are the same.
    Same,
    /// The ray's own numbers agree; a ray below it differs.
    Below,
    /// The ray's own numbers differ.
    Differs,
    /// Only tree A has this ray.
    OnlyA,
    /// Only tree B has this ray.
    OnlyB,
}

impl Mark {
    fn sign(self) -> char {
        match self {
            Mark::Same => '│',
            Mark::Below => '↓',
            Mark::Differs => '≠',
            Mark::OnlyA => '<',
            Mark::OnlyB => '>',
        }
    }
}

/// What the marks mean, under the table.
const LEGEND: &str = "│ same   ↓ same ray, a ray below it differs   ≠ differs   ≈ reads the same, its other numbers differ   < only in A   > only in B";

/// One row of the comparison: a path, the ray at it in each tree, and the mark.
pub struct PairedRay<'a> {
    /// Where the rays sit.
    pub path: RayPath,
    /// The ray of tree A there.
    pub a: Option<&'a RayNode>,
    /// The ray of tree B there.
    pub b: Option<&'a RayNode>,
    /// How they compare.
    pub mark: Mark,
}

/// The rays of two trees paired by path, parents before children, each ray's children
/// in the order shadow rays (by light), reflected, refracted.
pub fn pair_rays<'a>(a: &'a RayTree, b: &'a RayTree) -> Vec<PairedRay<'a>> {
    let mut rows = Vec::new();
    pair(
        a,
        b,
        Some(&a.root),
        Some(&b.root),
        RayPath::default(),
        &mut rows,
    );
    rows
}

/// Pair the rays at `path` and below; returns whether everything there is the same.
fn pair<'a>(
    ta: &'a RayTree,
    tb: &'a RayTree,
    a: Option<&'a RayNode>,
    b: Option<&'a RayNode>,
    path: RayPath,
    rows: &mut Vec<PairedRay<'a>>,
) -> bool {
    let at = rows.len();
    rows.push(PairedRay {
        path: path.clone(),
        a,
        b,
        mark: Mark::Same,
    });
    let mut branches: Vec<Branch> = a
        .into_iter()
        .chain(b)
        .flat_map(|n| n.children().filter_map(RayNode::branch))
        .collect();
    branches.sort();
    branches.dedup();
    let mut below_same = true;
    for branch in branches {
        let mut child_path = path.clone();
        child_path.0.push(branch);
        let (ca, cb) = (
            a.and_then(|n| n.child(branch)),
            b.and_then(|n| n.child(branch)),
        );
        below_same &= pair(ta, tb, ca, cb, child_path, rows);
    }
    let mark = match (a, b) {
        (Some(x), Some(y)) if !same_numbers(ta, x, tb, y) => Mark::Differs,
        (Some(_), Some(_)) if below_same => Mark::Same,
        (Some(_), Some(_)) => Mark::Below,
        (Some(_), None) => Mark::OnlyA,
        _ => Mark::OnlyB,
    };
    rows[at].mark = mark;
    mark == Mark::Same
}

/// Whether two rays computed the same numbers themselves, the objects and lights they
/// name compared by name. The colour a ray returns is left out: it sums the ray's own
/// terms, which are compared, and its children's colours, which are theirs.
fn same_numbers(ta: &RayTree, a: &RayNode, tb: &RayTree, b: &RayNode) -> bool {
    let object = |t: &RayTree, i: usize| t.object_name(i).to_string();
    let light = |t: &RayTree, i: usize| t.light_name(i).to_string();
    let hit =
        |t: &RayTree, h: &Option<Hit>| h.map(|h| (object(t, h.object), Hit { object: 0, ..h }));
    let tests = |t: &RayTree, n: &RayNode| {
        n.tests
            .iter()
            .map(|x| (object(t, x.object), x.test))
            .collect::<Vec<_>>()
    };
    let lighting = |t: &RayTree, n: &RayNode| {
        n.lighting
            .iter()
            .map(|l| (light(t, l.light), LightTerm { light: 0, ..*l }))
            .collect::<Vec<_>>()
    };
    let blockers = |t: &RayTree, n: &RayNode| {
        n.blockers
            .iter()
            .map(|x| (object(t, x.object), Blocker { object: 0, ..*x }))
            .collect::<Vec<_>>()
    };
    (a.kind, a.depth, a.weight, a.origin, a.direction)
        == (b.kind, b.depth, b.weight, b.origin, b.direction)
        && a.light.map(|l| light(ta, l)) == b.light.map(|l| light(tb, l))
        && (a.outcome, a.boxes, a.ambient, a.refraction)
            == (b.outcome, b.boxes, b.ambient, b.refraction)
        && hit(ta, &a.hit) == hit(tb, &b.hit)
        && tests(ta, a) == tests(tb, b)
        && lighting(ta, a) == lighting(tb, b)
        && blockers(ta, a) == blockers(tb, b)
}

/// Compare two recordings of a pixel: both trees' rays side by side, paired by their
/// path from the primary ray and marked; then the first step of the computation, in the
/// order the tracer did it, where the two part ways.
pub fn diff_recordings(a: &Recording, a_label: &str, b: &Recording, b_label: &str) -> TreeDiff {
    let (ta, tb) = (&a.tree, &b.tree);
    // A step as the comparison sees it: its line of code, the ray's path and what it did.
    let step = |r: &Recording, k: usize| {
        r.steps
            .get(k)
            .map(|s| (s.line, r.tree.path_of(s.node), step_text(&r.tree, s)))
    };
    // Compared as shown, but for the last step of one of a pixel's several rays, which
    // also says their sum: a difference in another ray is not this ray's.
    let compared = |r: &Recording, k: usize| {
        step(r, k).map(|(line, path, text)| match r.steps[k].event {
            StepEvent::Pixel if r.tree.sample.is_some() => (line, path, vector(r.tree.root.color)),
            _ => (line, path, text),
        })
    };
    let first = (0..a.steps.len().max(b.steps.len()))
        .find(|&k| compared(a, k) != compared(b, k))
        .map(|k| {
            let node = a.steps.get(k).or(b.steps.get(k)).map_or(0, |s| s.node);
            (k, node)
        });

    let labels = format!(
        "A: {}\nB: {}\n",
        printable::line(a_label),
        printable::line(b_label)
    );
    let mut head = String::new();
    // A pixel of several primary rays: its colour is theirs together, and the trees
    // compared are of the ray each recording holds.
    let colour = |t: &RayTree| vector(t.sample.map_or(t.root.color, |s| s.pixel_color));
    let ([ax, ay], [bx, by]) = (ta.pixel, tb.pixel);
    let (ca, cb) = (colour(ta), colour(tb));
    let _ = if ta.pixel == tb.pixel {
        writeln!(head, "pixel {ax},{ay}: A colour {ca}, B colour {cb}")
    } else {
        writeln!(
            head,
            "A: pixel {ax},{ay} colour {ca}; B: pixel {bx},{by} colour {cb}"
        )
    };
    let sample = ta.sample.or(tb.sample);
    if let Some(s) = sample {
        let _ = writeln!(
            head,
            "the trees are of its primary ray {} of {} (--sample {}; the colours are the whole pixel's)",
            s.index + 1,
            s.count,
            s.index
        );
    }
    let Some((k, node)) = first else {
        let same = match sample {
            Some(_) => "this ray's trees are the same",
            None => "the trees are the same",
        };
        return TreeDiff {
            first,
            labels,
            head,
            rows: Vec::new(),
            tail: format!("{same}\n"),
        };
    };
    // The ray of the first difference, in whichever tree holds the step.
    let first_path = match a.steps.get(k) {
        Some(s) => ta.path_of(s.node),
        None => b.steps.get(k).and_then(|s| tb.path_of(s.node)),
    };
    let cell = |tree: &RayTree, node: Option<&RayNode>, path: &RayPath| {
        node.map(|n| {
            format!(
                "{}[{}] {}",
                "  ".repeat(path.0.len()),
                n.id,
                node_summary(tree, n)
            )
        })
        .unwrap_or_default()
    };
    let rows: Vec<SideBySide> = pair_rays(ta, tb)
        .iter()
        .map(|row| {
            let (a, b) = (cell(ta, row.a, &row.path), cell(tb, row.b, &row.path));
            // A ray whose line reads the same in both: what differs is in its details.
            let sign = if row.mark == Mark::Differs && a == b {
                '≈'
            } else {
                row.mark.sign()
            };
            SideBySide {
                first: Some(&row.path) == first_path.as_ref(),
                a,
                sign,
                b,
            }
        })
        .collect();
    let mut tail = format!("  {LEGEND}\n");
    let ray = first_path.map_or_else(String::new, |p| {
        let tree = if a.steps.get(k).is_some() { ta } else { tb };
        format!(": {}", p.describe(tree))
    });
    let _ = writeln!(
        tail,
        "\nfirst difference: step {} of the computation, in ray [{node}]{ray}",
        k + 1
    );
    for (label, r) in [("A", a), ("B", b)] {
        match step(r, k) {
            Some((line, _, what)) => {
                let code = PSEUDO_CODE.get(line).map_or("", |c| c.trim());
                let _ = writeln!(
                    tail,
                    "  {label} | line {}: {code}\n  {label} |   {what}",
                    line + 1
                );
            }
            None => {
                let _ = writeln!(tail, "  {label} | (the computation has already ended)");
            }
        }
    }
    TreeDiff {
        first,
        labels,
        head,
        rows,
        tail,
    }
}
