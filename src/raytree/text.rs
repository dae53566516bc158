//! The ray tree as text a person reads: the `tree` command, the inspector's tree, details
//! and step panels, and the snapshot tests all use these functions.

use super::{Outcome, RayNode, RayTree, Step, StepEvent};
use crate::geometry::{DiscTest, PlaneTest, QuadTest, Roots, ShapeTest, SphereTest};
use crate::scene::ShadowPolicy;
use crate::trace::RayKind;
use glam::DVec3;
use std::fmt::Write;

/// Digits after the decimal point: enough to follow the arithmetic, few enough that
/// the text is the same on every machine.
const DECIMALS: usize = 4;

/// A number to the fixed precision, with no "-0.0000".
pub fn fixed(x: f64) -> String {
    let text = format!("{x:.DECIMALS$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// A vector as `(x, y, z)`.
pub fn vector(v: DVec3) -> String {
    format!("({}, {}, {})", fixed(v.x), fixed(v.y), fixed(v.z))
}

/// One line for a ray: its kind, depth, and what became of it.
pub fn node_summary(tree: &RayTree, node: &RayNode) -> String {
    let mut line = format!("{} d{}", node.kind.name(), node.depth);
    if matches!(node.kind, RayKind::Reflected | RayKind::Refracted) {
        let _ = write!(line, " w{}", fixed(node.weight));
    }
    if let Some(light) = node.light {
        let _ = write!(line, " → {}", tree.light_name(light));
    }
    let _ = write!(line, ": {}", node.outcome.describe());
    match node.outcome {
        Outcome::Hit => {
            if let Some(hit) = &node.hit {
                let _ = write!(line, " {} t={}", tree.object_name(hit.object), fixed(hit.t));
            }
        }
        Outcome::Blocked | Outcome::Attenuated => {
            let names: Vec<String> = node
                .blockers
                .iter()
                .map(|b| format!("{} t={}", tree.object_name(b.object), fixed(b.t)))
                .collect();
            let _ = write!(line, " by {}", names.join(", "));
        }
        _ => {}
    }
    if node.refraction.is_some_and(|r| r.total_internal_reflection) {
        line.push_str(" [TIR]");
    }
    line
}

/// Every number of one ray, a line each, as the details panel and `tree` show them.
pub fn node_details(tree: &RayTree, node: &RayNode) -> Vec<String> {
    let mut out = Vec::new();
    match (node.origin, node.direction) {
        (Some(origin), Some(direction)) => {
            out.push(format!(
                "origin {}  direction {}",
                vector(origin),
                vector(direction)
            ));
        }
        _ => out.push(format!(
            "not traced: its parent is at depth {} = max depth",
            node.depth - 1
        )),
    }
    if matches!(node.kind, RayKind::Reflected | RayKind::Refracted) {
        out.push(format!(
            "weight {} (applied by the parent)",
            fixed(node.weight)
        ));
    }
    let shadow = node.kind == RayKind::Shadow;
    if let Some(boxes) = node.boxes {
        out.push(format!(
            "bounding volume hierarchy: {boxes} boxes tested, {} objects in them",
            node.tests.len()
        ));
    }
    for test in &node.tests {
        out.push(format!(
            "test {} {}",
            test.test.kind(),
            tree.object_name(test.object)
        ));
        out.extend(
            test_lines(&test.test, shadow)
                .into_iter()
                .map(|l| format!("  {l}")),
        );
    }
    if shadow {
        out.extend(shadow_lines(tree, node));
    }
    if let Some(hit) = &node.hit {
        out.push(format!(
            "nearest: {} at t = {}, {}",
            tree.object_name(hit.object),
            fixed(hit.t),
            if hit.entering {
                "entering (front side)"
            } else {
                "leaving (back side)"
            }
        ));
        out.push(format!(
            "  point {}  normal {}",
            vector(hit.point),
            vector(hit.normal)
        ));
    } else if node.outcome == Outcome::Miss {
        out.push("nearest: none → background colour".to_string());
    }
    if let Some(ambient) = node.ambient {
        out.push(format!("ambient {}", vector(ambient)));
    }
    for term in &node.lighting {
        out.extend(light_lines(tree, term));
    }
    if let Some(r) = &node.refraction {
        out.push(format!(
            "refraction n1 = {}, n2 = {}, cos θi = {}, sin² θt = (n1/n2)² (1 − cos² θi) = {}",
            fixed(r.n1),
            fixed(r.n2),
            fixed(r.cos_i),
            fixed(r.sin2_t)
        ));
        if r.total_internal_reflection {
            out.push(
                "  sin² θt > 1: total internal reflection, no refracted ray; its share goes to the reflected ray"
                    .to_string(),
            );
        }
    }
    if node.outcome != Outcome::Cut {
        out.push(format!("colour returned {}", vector(node.color)));
    }
    out
}

/// The formula lines of one object test. On a shadow ray a kept root is a blocker.
fn test_lines(test: &ShapeTest, shadow: bool) -> Vec<String> {
    match test {
        ShapeTest::Sphere(s) => sphere_lines(s, shadow),
        ShapeTest::Plane(p) => vec![plane_line(p, shadow)],
        ShapeTest::Disc(d) => disc_lines(d, shadow),
        ShapeTest::Quad(q) => quad_lines(q, shadow),
    }
}

fn kept_word(shadow: bool) -> &'static str {
    if shadow { "blocks at" } else { "kept" }
}

fn sphere_lines(s: &SphereTest, shadow: bool) -> Vec<String> {
    let mut out = vec![format!(
        "a = d·d = {}  b = 2 d·(o − c) = {}  c = |o − c|² − r² = {}",
        fixed(s.a),
        fixed(s.b),
        fixed(s.c)
    )];
    let disc = format!("b² − 4ac = {}", fixed(s.discriminant));
    let Some([t0, t1]) = s.roots else {
        out.push(format!("{disc} < 0 → miss"));
        return out;
    };
    out.push(match s.outcome {
        Roots::Tangent => format!("{disc} = 0 → tangent: t0 = t1 = {}", fixed(t0)),
        _ => format!(
            "{disc} > 0 → two roots: t0 = {}, t1 = {}",
            fixed(t0),
            fixed(t1)
        ),
    });
    let names = ["t0", "t1"];
    let mut verdict: Vec<String> = s
        .rejected
        .iter()
        .zip(names)
        .filter_map(|(r, name)| r.map(|r| format!("{name} rejected: {}", r.describe())))
        .collect();
    match s.kept {
        Some(i) => verdict.push(format!(
            "{} {} = {} ({})",
            kept_word(shadow),
            names[i],
            fixed([t0, t1][i]),
            if i == 0 {
                "nearest root"
            } else {
                "the nearer root t0 was rejected"
            }
        )),
        None => verdict.push("no root kept".to_string()),
    }
    out.push(verdict.join("; "));
    out
}

fn plane_line(p: &PlaneTest, shadow: bool) -> String {
    let Some(t) = p.t else {
        return format!(
            "d·n = {} → parallel to the plane, no crossing",
            fixed(p.d_dot_n)
        );
    };
    let verdict = match p.rejected {
        Some(r) => format!("rejected: {}", r.describe()),
        None => kept_word(shadow).to_string(),
    };
    format!(
        "d·n = {}  t = (p − o)·n / d·n = {} → {verdict}",
        fixed(p.d_dot_n),
        fixed(t)
    )
}

/// The plane crossing of a disc or quad: a crossing is only a candidate until the bounds
/// are checked.
fn bounded_plane_line(p: &PlaneTest) -> String {
    plane_line(p, false).replace(" → kept", " → on the plane")
}

fn bound_verdict(p: &PlaneTest, inside: bool, shadow: bool) -> String {
    if inside {
        format!(
            "inside → {} t = {}",
            kept_word(shadow),
            fixed(p.t.unwrap_or_default())
        )
    } else {
        "outside → miss".to_string()
    }
}

fn disc_lines(d: &DiscTest, shadow: bool) -> Vec<String> {
    let mut out = vec![bounded_plane_line(&d.plane)];
    if let Some(distance) = d.distance {
        out.push(format!(
            "distance from the centre |p − c| = {} → {}",
            fixed(distance),
            bound_verdict(&d.plane, d.inside, shadow)
        ));
    }
    out
}

fn quad_lines(q: &QuadTest, shadow: bool) -> Vec<String> {
    let mut out = vec![bounded_plane_line(&q.plane)];
    if let Some([alpha, beta]) = q.edges {
        out.push(format!(
            "edge coordinates α = {}, β = {} (inside when both in [0, 1]) → {}",
            fixed(alpha),
            fixed(beta),
            bound_verdict(&q.plane, q.inside, shadow)
        ));
    }
    out
}

fn shadow_lines(tree: &RayTree, node: &RayNode) -> Vec<String> {
    let visibility: f64 = node.blockers.iter().map(|b| b.transmission).product();
    let mut out: Vec<String> = node
        .blockers
        .iter()
        .map(|b| {
            format!(
                "blocker {} at t = {} (0 < t < 1: between point and light) lets through {}",
                tree.object_name(b.object),
                fixed(b.t),
                fixed(b.transmission)
            )
        })
        .collect();
    out.push(format!("visibility {}", fixed(visibility)));
    out
}

fn light_lines(tree: &RayTree, term: &crate::trace::LightTerm) -> Vec<String> {
    let name = tree.light_name(term.light);
    if term.n_dot_l <= 0.0 {
        return vec![format!(
            "light {name}: N·L = {} ≤ 0 → faces away, no shadow ray, no diffuse or specular",
            fixed(term.n_dot_l)
        )];
    }
    let visibility = if tree.shadows == ShadowPolicy::Off {
        "shadows off: visibility 1".to_string()
    } else {
        format!("visibility {}", fixed(term.visibility))
    };
    vec![
        format!(
            "light {name}: N·L = {} > 0, {visibility}",
            fixed(term.n_dot_l)
        ),
        format!(
            "  diffuse = kd (N·L) vis · colour · light = {}",
            vector(term.diffuse)
        ),
        format!(
            "  specular = ks (R·V)^n vis · light, R·V = {} → {}",
            fixed(term.r_dot_v),
            vector(term.specular)
        ),
    ]
}

/// What one step of the step-through did, in a line.
pub fn step_text(tree: &RayTree, step: &Step) -> String {
    let Some(node) = tree.node(step.node) else {
        return String::new();
    };
    let shadow = node.kind == RayKind::Shadow;
    match step.event {
        StepEvent::Spawn => format!(
            "{} ray from the hit point, weight {}",
            node.kind.name(),
            fixed(node.weight)
        ),
        StepEvent::Begin => format!(
            "{} ray, depth {}: origin {} direction {}",
            node.kind.name(),
            node.depth,
            vector(node.origin.unwrap_or_default()),
            vector(node.direction.unwrap_or_default())
        ),
        StepEvent::Test(i) => node.tests.get(i).map_or_else(String::new, |t| {
            format!(
                "test {} {}: {}",
                t.test.kind(),
                tree.object_name(t.object),
                test_lines(&t.test, shadow).join("; ")
            )
        }),
        StepEvent::Nearest => match &node.hit {
            Some(hit) => format!(
                "nearest: {} at t = {}, normal {}",
                tree.object_name(hit.object),
                fixed(hit.t),
                vector(hit.normal)
            ),
            None => "no object hit → background".to_string(),
        },
        StepEvent::Ambient => format!("ambient {}", vector(node.ambient.unwrap_or_default())),
        StepEvent::Facing(i) => node.lighting.get(i).map_or_else(String::new, |t| {
            format!(
                "light {}: N·L = {}{}",
                tree.light_name(t.light),
                fixed(t.n_dot_l),
                if t.n_dot_l > 0.0 {
                    " > 0"
                } else {
                    " ≤ 0: skipped"
                }
            )
        }),
        StepEvent::Blocker(i) => node.blockers.get(i).map_or_else(String::new, |b| {
            format!(
                "blocked by {} at t = {}, lets through {}",
                tree.object_name(b.object),
                fixed(b.t),
                fixed(b.transmission)
            )
        }),
        StepEvent::LightTerms(i) => node.lighting.get(i).map_or_else(String::new, |t| {
            let lines: Vec<String> = light_lines(tree, t)
                .iter()
                .map(|l| l.trim().to_string())
                .collect();
            lines.join("; ")
        }),
        StepEvent::Snell => node.refraction.map_or_else(String::new, |r| {
            format!(
                "Snell: n1 = {}, n2 = {}, cos θi = {}, sin² θt = {}{}",
                fixed(r.n1),
                fixed(r.n2),
                fixed(r.cos_i),
                fixed(r.sin2_t),
                if r.total_internal_reflection {
                    " > 1: total internal reflection"
                } else {
                    ""
                }
            )
        }),
        StepEvent::Cut => format!("depth limit: {} ray not traced", node.kind.name()),
        StepEvent::Return => format!("return {}", vector(node.color)),
        StepEvent::Accumulate => format!(
            "color += {} × {} = {}",
            fixed(node.weight),
            vector(node.color),
            vector(node.weight * node.color)
        ),
        StepEvent::Pixel => format!("pixel = {}", vector(node.color)),
    }
}

/// The whole tree, indented by depth in the tree: what `raytree tree` prints.
pub fn to_text(tree: &RayTree) -> String {
    let mut out = format!(
        "pixel {},{} of {}x{} (max depth {}): colour {}\n",
        tree.pixel[0],
        tree.pixel[1],
        tree.image[0],
        tree.image[1],
        tree.max_depth,
        vector(tree.root.color)
    );
    if tree.truncated {
        let _ = writeln!(
            out,
            "(truncated: a tree keeps at most {} rays and {} object tests)",
            super::MAX_NODES,
            super::MAX_TESTS
        );
    }
    write_node(&mut out, tree, &tree.root, 0);
    out
}

fn write_node(out: &mut String, tree: &RayTree, node: &RayNode, level: usize) {
    let pad = "    ".repeat(level);
    let _ = writeln!(out, "{pad}[{}] {}", node.id, node_summary(tree, node));
    for line in node_details(tree, node) {
        let _ = writeln!(out, "{pad}  | {line}");
    }
    for child in node.children() {
        write_node(out, tree, child, level + 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_precision_has_no_negative_zero() {
        assert_eq!(fixed(-0.00001), "0.0000");
        assert_eq!(fixed(-1.5), "-1.5000");
        assert_eq!(fixed(2.0), "2.0000");
    }
}
