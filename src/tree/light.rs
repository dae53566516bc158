//! A light's lines of a ray's details: N·L, what its shadow rays let through, and the
//! diffuse and specular terms they scale.

use super::format::{number, vector};
use super::shadow::sampled;
use super::{RayNode, RayTree};
use crate::scene::ShadowPolicy;
use crate::trace::LightTerm;

pub(super) fn light_lines(tree: &RayTree, node: &RayNode, term: &LightTerm) -> Vec<String> {
    let name = tree.light_name(term.light);
    // The flat face on the other side of the light than the smooth normal: why a
    // smooth mesh darkens (or lights) where its faces would not.
    let face = term
        .face_n_dot_l
        .filter(|&f| (f > 0.0) != (term.n_dot_l > 0.0))
        .map(|f| {
            let (sign, what) = if f > 0.0 {
                ("> 0", "the light faces the flat face, but the smooth normal turns away from it")
            } else if tree.shadows == ShadowPolicy::Off {
                ("≤ 0", "the light is behind the flat face, yet the smooth normal takes its light")
            } else {
                ("≤ 0", "the light is behind the flat face, so its shadow ray sets off into the surface, where a neighbouring face may block it: smooth shading's shadow terminator")
            };
            format!("  (the face's own N·L = {} {sign}: {what})", number(f))
        });
    if term.n_dot_l <= 0.0 {
        let mut lines = vec![format!(
            "light {name}: N·L = {} ≤ 0 → faces away, no shadow ray, no diffuse or specular",
            number(term.n_dot_l)
        )];
        lines.extend(face);
        return lines;
    }
    let visibility = if tree.shadows == ShadowPolicy::Off {
        "shadows off: visibility 1".to_string()
    } else if term.samples > 1 {
        format!(
            "visibility {} ({})",
            number(term.visibility),
            sampled(node, term)
        )
    } else {
        format!("visibility {}", number(term.visibility))
    };
    let mut lines = vec![format!(
        "light {name}: N·L = {} > 0, {visibility}",
        number(term.n_dot_l)
    )];
    lines.extend(face);
    lines.extend([
        format!(
            "  diffuse = kd (N·L) vis · colour · light = {}",
            vector(term.diffuse)
        ),
        format!(
            "  specular = ks (R·V)^n vis · light, R·V = {} → {}",
            number(term.r_dot_v),
            vector(term.specular)
        ),
    ]);
    lines
}
