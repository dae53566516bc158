//! Every number of one ray with the formula it came from: the details panel, the text
//! tree, the step-through and the comparison of trees all read them from here.

use super::format::{number, vector};
use super::light::light_lines;
use super::shadow::shadow_lines;
use super::{Outcome, RayNode, RayTree};
use crate::geometry::{
    DiscTest, PlaneTest, QuadTest, Roots, ShapeTest, SphereTest, TriangleMiss, TriangleTest,
};
use crate::trace::{RayKind, Refraction, schlick};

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
            number(node.weight)
        ));
    }
    let shadow = node.kind == RayKind::Shadow;
    if let Some(boxes) = node.boxes {
        let count =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        let planes = node
            .tests
            .iter()
            .filter(|t| matches!(t.test, ShapeTest::Plane(_)))
            .count();
        let unboxed = match planes {
            0 => String::new(),
            n => format!(
                "; {} tested first (no box holds a plane)",
                count(n, "plane", "planes")
            ),
        };
        out.push(format!(
            "bounding volume hierarchy: {} tested, {} in them{unboxed}",
            count(boxes as usize, "box", "boxes"),
            count(node.tests.len() - planes, "object", "objects")
        ));
    }
    for test in &node.tests {
        out.push(format!(
            "test {} {}",
            test.test.kind(),
            tree.part_name(test.object, test.triangle)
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
        let tangent = node.tests.iter().any(|t| {
            t.object == hit.object
                && matches!(t.test, ShapeTest::Sphere(s) if s.outcome == Roots::Tangent && s.kept.is_some())
        });
        out.push(format!(
            "nearest: {} at t = {}, {}",
            tree.part_name(hit.object, hit.triangle),
            number(hit.t),
            if tangent {
                "touching (tangent: the ray grazes the outside, normal outward)"
            } else if hit.entering {
                "entering (front side)"
            } else {
                "leaving (back side)"
            }
        ));
        out.extend(tie(tree, node).map(|tie| format!("  ({tie})")));
        out.push(format!(
            "  point {}  normal {}",
            vector(hit.point),
            vector(hit.normal)
        ));
        if let Some(face) = hit.face_normal {
            out.push(format!(
                "  (smooth: the vertex normals (1 − u − v)·na + u·nb + v·nc, normalised; the face's own is {})",
                vector(face)
            ));
            if let Some([na, nb, nc]) = node.corner_normals {
                out.push(format!(
                    "  na = {}  nb = {}  nc = {}",
                    vector(na),
                    vector(nb),
                    vector(nc)
                ));
                // From the back, where every normal is turned to the ray, normals
                // turned round are the ones shown.
                if hit.smooth_turned && hit.entering {
                    out.push(
                        "  (turned round: the weighted normals point to the face's back, against its winding)"
                            .to_string(),
                    );
                }
            }
        } else if node.shaded_flat {
            out.push(
                "  (shaded flat, by the face's own normal, though the mesh is smooth: the file gives no usable normal at some corner of its face)"
                    .to_string(),
            );
        }
    } else if node.outcome == Outcome::Miss {
        out.push("nearest: none → background colour".to_string());
    }
    if let Some(ambient) = node.ambient {
        out.push(format!("ambient {}", vector(ambient)));
    }
    for term in &node.lighting {
        out.extend(light_lines(tree, node, term));
    }
    if let Some(r) = &node.refraction {
        out.push(format!(
            "refraction n1 = {}, n2 = {}, cos θi = {}, sin² θt = (n1/n2)² (1 − cos² θi) = {}",
            number(r.n1),
            number(r.n2),
            number(r.cos_i),
            number(r.sin2_t)
        ));
        out.push(inside_line(tree, &node.inside));
        if r.total_internal_reflection {
            out.push(
                "  sin² θt > 1: total internal reflection, no refracted ray; its share goes to the reflected ray"
                    .to_string(),
            );
        }
        if r.reflectance.is_some() {
            out.push(fresnel_line(r));
        }
    }
    // What the reflected and refracted rays bring, as the steps add it: the leaves up.
    let children = [&node.reflected, &node.refracted].into_iter().flatten();
    for child in children.filter(|c| c.outcome.traced()) {
        out.push(super::step::added(child));
    }
    if node.outcome.traced() {
        out.push(format!("colour returned {}", vector(node.color)));
    }
    out
}

/// What a ray was inside when it met a transparent surface.
fn inside_line(tree: &RayTree, inside: &[usize]) -> String {
    if inside.is_empty() {
        return "  the ray travelled in air (inside no object)".to_string();
    }
    let names: Vec<_> = inside.iter().map(|&o| tree.object_name(o)).collect();
    let order = if names.len() > 1 {
        " (outermost first)"
    } else {
        ""
    };
    format!("  the ray travelled inside {}{order}", names.join(" > "))
}

/// Schlick's reflectance at a Fresnel surface, from the same function the tracer used.
fn fresnel_line(r: &Refraction) -> String {
    let s = schlick(r.n1, r.n2, r.cos_i, r.sin2_t);
    let which = if r.n1 > r.n2 { "cos θt" } else { "cos θi" };
    format!(
        "  Fresnel (Schlick): R0 = ((n1 − n2) / (n1 + n2))² = {}, R = R0 + (1 − R0)(1 − {which})⁵ = {} with {which} = {}: the reflected ray takes R of the transmission, the refracted ray 1 − R = {}",
        number(s.r0),
        number(s.reflectance),
        number(s.cos),
        number(1.0 - s.reflectance)
    )
}

/// The formula lines of one object test. On a shadow ray a kept root is a blocker.
pub(super) fn test_lines(test: &ShapeTest, shadow: bool) -> Vec<String> {
    match test {
        ShapeTest::Sphere(s) => sphere_lines(s, shadow),
        ShapeTest::Plane(p) => vec![plane_line(p, shadow)],
        ShapeTest::Disc(d) => disc_lines(d, shadow),
        ShapeTest::Quad(q) => quad_lines(q, shadow),
        ShapeTest::Triangle(t) => triangle_lines(t, shadow),
    }
}

/// What becomes of a root that is kept, before its t: "blocks at t = …" for a shadow ray.
fn kept_word(shadow: bool) -> &'static str {
    if shadow { "blocks at" } else { "kept" }
}

/// What becomes of a crossing that is kept, after its t ("t = … → blocks").
fn kept_verdict(shadow: bool) -> &'static str {
    if shadow { "blocks" } else { "kept" }
}

fn sphere_lines(s: &SphereTest, shadow: bool) -> Vec<String> {
    let mut out = vec![format!(
        "a = d·d = {}  b = 2 d·(o − c) = {}  c = |o − c|² − r² = {}",
        number(s.a),
        number(s.b),
        number(s.c)
    )];
    let disc = format!("b² − 4ac = {}", number(s.discriminant));
    let Some([t0, t1]) = s.roots else {
        out.push(format!("{disc} < 0 → miss"));
        return out;
    };
    out.push(match s.outcome {
        Roots::Tangent => format!("{disc} = 0 → tangent: t0 = t1 = {}", number(t0)),
        _ => format!(
            "{disc} > 0 → two roots: t0 = {}, t1 = {}",
            number(t0),
            number(t1)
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
            number([t0, t1][i]),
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
            number(p.d_dot_n)
        );
    };
    let verdict = match p.rejected {
        Some(r) => format!("rejected: {}", r.describe()),
        None => kept_verdict(shadow).to_string(),
    };
    format!(
        "d·n = {}  t = (p − o)·n / d·n = {} → {verdict}",
        number(p.d_dot_n),
        number(t)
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
            number(p.t.unwrap_or_default())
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
            number(distance),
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
            number(alpha),
            number(beta),
            bound_verdict(&q.plane, q.inside, shadow)
        ));
    }
    out
}

/// Möller–Trumbore's steps, each line one test, up to the one that turned the ray away.
fn triangle_lines(t: &TriangleTest, shadow: bool) -> Vec<String> {
    let [a, b, c] = t.vertices.map(vector);
    let corners = format!("a = {a}  b = {b}  c = {c}");
    let det = format!(
        "e1 = b − a, e2 = c − a: det = e1·(d × e2) = {}",
        number(t.determinant)
    );
    if t.missed == Some(TriangleMiss::Parallel) {
        return vec![
            corners,
            format!("{det} ≈ 0 → parallel to the triangle, no crossing"),
        ];
    }
    let mut out = vec![corners, det];
    let mut coordinates = Vec::new();
    if let Some(u) = t.u {
        coordinates.push(format!("u = (o − a)·(d × e2) / det = {}", number(u)));
    }
    if let Some(v) = t.v {
        coordinates.push(format!("v = d·((o − a) × e1) / det = {}", number(v)));
    }
    let sum = number(t.u.unwrap_or_default() + t.v.unwrap_or_default());
    let verdict = match t.missed {
        Some(TriangleMiss::SumOutside) => format!("u + v = {sum} > 1 → miss"),
        Some(miss) => format!("{} → miss", miss.describe()),
        None => format!("u ≥ 0 and v ≥ 0 and u + v = {sum} ≤ 1 → inside"),
    };
    out.push(format!("{} → {verdict}", coordinates.join(", ")));
    if let Some(time) = t.t {
        let verdict = match t.rejected {
            Some(r) => format!("rejected: {}", r.describe()),
            None => kept_verdict(shadow).to_string(),
        };
        out.push(format!(
            "t = e2·((o − a) × e1) / det = {} → {verdict}",
            number(time)
        ));
    }
    out
}

/// The objects (or triangles) other than the nearest that kept its very t: a tie, which
/// the one tested first wins, so that rounding picks between them from ray to ray
/// (two faces lying on each other, a face on the floor).
pub(super) fn tie(tree: &RayTree, node: &RayNode) -> Option<String> {
    let hit = node.hit.as_ref()?;
    let others: Vec<_> = (node.tests.iter())
        .filter(|t| (t.object, t.triangle) != (hit.object, hit.triangle))
        .filter(|t| t.test.kept() == Some(hit.t))
        .map(|t| tree.part_name(t.object, t.triangle))
        .collect();
    (!others.is_empty()).then(|| {
        format!(
            "a tie: {} kept the same t, and the one tested first is the nearest; rounding picks between them from ray to ray",
            others.join(", ")
        )
    })
}
