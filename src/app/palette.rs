//! Colours for terminals that have fewer than 24 bits of them: the nearest entry of the
//! xterm 256-colour palette in a perceptual colour space, and a brightness ramp of
//! characters for a terminal with no colour at all.
//!
//! The palette's 6×6×6 cube is coarse (its levels are 0, 95, 135, 175, 215, 255), so
//! nearest-by-RGB-distance puts colours a student must tell apart, such as a sky and a
//! mirror that reflects it a little darker, on one entry. Distance in Oklab follows
//! what the eye sees: lightness differences count as they look, and the grey ramp
//! competes fairly with the cube.

use std::sync::OnceLock;

/// The cube's levels, per channel.
const LEVELS: [u8; 6] = [0, 95, 135, 175, 215, 255];

/// The index of the first grey of the ramp (232–255: 8, 18, …, 238).
const GREYS: u8 = 232;

/// The nearest entry of the xterm palette to `rgb`, by distance in Oklab, among the
/// 6×6×6 cube (16–231) and the grey ramp (232–255). The 16 system colours are left out:
/// each terminal's theme paints them differently.
pub fn palette_index(rgb: [u8; 3]) -> u8 {
    let lab = oklab(rgb);
    let table = table();
    // The perceptually nearest cube entry lies within a level of the per-channel
    // nearest one (the test below checks this against every entry); the greys are few.
    let near = rgb.map(nearest_level);
    let around = |level: usize| level.saturating_sub(1)..=(level + 1).min(5);
    let cube = around(near[0]).flat_map(move |r| {
        around(near[1]).flat_map(move |g| around(near[2]).map(move |b| 36 * r + 6 * g + b))
    });
    let greys = 216..240;
    cube.chain(greys)
        .min_by(|&i, &j| distance(lab, table[i]).total_cmp(&distance(lab, table[j])))
        .map_or(16, |i| 16 + i as u8)
}

/// The palette entry for pixel (x, y) of an image of colour `rgb`, with ordered (Bayer)
/// dithering between two entries: the nearest, and the nearest on the other side of
/// `rgb`, in the proportion that mixes to `rgb`. A sky and a mirror that reflects it a
/// little darker fall on one nearest entry; dithered, they mix different ones and stay
/// apart. A colour of the palette comes out as itself.
pub fn dithered_index(rgb: [u8; 3], x: u32, y: u32) -> u8 {
    const BAYER: [[u8; 4]; 4] = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]];
    let first = palette_index(rgb);
    let near = palette_rgb(first);
    let error: [f64; 3] = std::array::from_fn(|i| f64::from(rgb[i]) - f64::from(near[i]));
    // Past `rgb` from the nearest entry, as far as it takes to reach another entry.
    let Some(second) = [1.0, 2.0, 4.0, 8.0].into_iter().find_map(|k: f64| {
        let past: [u8; 3] = std::array::from_fn(|i| {
            (f64::from(rgb[i]) + k * error[i]).round().clamp(0.0, 255.0) as u8
        });
        Some(palette_index(past)).filter(|&e| e != first)
    }) else {
        return first;
    };
    let far = palette_rgb(second);
    let span: [f64; 3] = std::array::from_fn(|i| f64::from(far[i]) - f64::from(near[i]));
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    // How far along from the nearest entry to the second `rgb` lies: the share of pixels
    // that take the second.
    let share = (dot(error, span) / dot(span, span)).clamp(0.0, 1.0);
    let threshold = (f64::from(BAYER[y as usize % 4][x as usize % 4]) + 0.5) / 16.0;
    if share > threshold { second } else { first }
}

/// The colour of palette entry `index` (16–255), as the xterm palette defines it.
pub fn palette_rgb(index: u8) -> [u8; 3] {
    match index {
        GREYS.. => [8 + 10 * (index - GREYS); 3],
        16.. => {
            let i = usize::from(index - 16);
            [LEVELS[i / 36], LEVELS[i / 6 % 6], LEVELS[i % 6]]
        }
        // The system colours have no fixed value; these are xterm's defaults.
        _ => [0; 3],
    }
}

/// A character whose ink matches a brightness in [0, 1]: from a space to `@`.
pub fn ramp(brightness: f64) -> char {
    const RAMP: &[u8] = b" .:-=+*#%@";
    let top = (RAMP.len() - 1) as f64;
    RAMP[(brightness.clamp(0.0, 1.0) * top).round() as usize] as char
}

/// The brightness of `rgb` in [0, 1]: its luma, as a brightness ramp shows it.
pub fn brightness([r, g, b]: [u8; 3]) -> f64 {
    (0.2126 * f64::from(r) + 0.7152 * f64::from(g) + 0.0722 * f64::from(b)) / 255.0
}

fn nearest_level(c: u8) -> usize {
    (0..6).min_by_key(|&i| LEVELS[i].abs_diff(c)).unwrap_or(0)
}

/// The palette's 240 entries from 16 on, in Oklab, computed once.
fn table() -> &'static [[f64; 3]; 240] {
    static TABLE: OnceLock<[[f64; 3]; 240]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|i| oklab(palette_rgb(16 + i as u8))))
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

/// sRGB to Oklab (Björn Ottosson's matrices, 2020): L, a, b.
fn oklab(rgb: [u8; 3]) -> [f64; 3] {
    let [r, g, b] = rgb.map(|c| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    });
    let l = (0.412_221_470_8 * r + 0.536_332_536_3 * g + 0.051_445_992_9 * b).cbrt();
    let m = (0.211_903_498_2 * r + 0.680_699_545_1 * g + 0.107_396_956_6 * b).cbrt();
    let s = (0.088_302_461_9 * r + 0.281_718_837_6 * g + 0.629_978_700_5 * b).cbrt();
    [
        0.210_454_255_3 * l + 0.793_617_785_0 * m - 0.004_072_046_8 * s,
        1.977_998_495_1 * l - 2.428_592_205_0 * m + 0.450_593_709_9 * s,
        0.025_904_037_1 * l + 0.782_771_766_2 * m - 0.808_675_766_0 * s,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The nearest of all 240 entries, without the neighbourhood shortcut.
    fn nearest_of_all(rgb: [u8; 3]) -> u8 {
        let lab = oklab(rgb);
        (0..240)
            .min_by(|&i, &j| distance(lab, table()[i]).total_cmp(&distance(lab, table()[j])))
            .map(|i| 16 + i as u8)
            .unwrap()
    }

    #[test]
    fn the_neighbourhood_holds_the_nearest_entry() {
        let values = (0..=255).step_by(15).chain([1, 47, 94, 96, 254]);
        let values: Vec<u8> = values.collect();
        for &r in &values {
            for &g in &values {
                for &b in &values {
                    assert_eq!(
                        palette_index([r, g, b]),
                        nearest_of_all([r, g, b]),
                        "{r},{g},{b}"
                    );
                }
            }
        }
    }

    #[test]
    fn entries_are_their_own_nearest() {
        for index in 16..=255 {
            let rgb = palette_rgb(index);
            assert_eq!(palette_rgb(palette_index(rgb)), rgb, "entry {index}");
        }
        assert_eq!(palette_index([255, 0, 0]), 196);
        assert_eq!(palette_index([0, 0, 0]), 16);
        assert_eq!(palette_index([255, 255, 255]), 231);
    }

    #[test]
    fn a_dark_grey_goes_to_the_grey_ramp() {
        // The cube's nearest greys are black and (95, 95, 95); the ramp has 58.
        let index = palette_index([60, 60, 60]);
        assert!(index >= GREYS, "{index}");
        assert_eq!(palette_rgb(index), [58; 3]);
    }

    /// A 4×4 tile of `rgb`, dithered: its entries and their mean colour.
    fn tile(rgb: [u8; 3]) -> (Vec<u8>, [f64; 3]) {
        let entries: Vec<u8> = (0..16).map(|i| dithered_index(rgb, i % 4, i / 4)).collect();
        let mut mean = [0.0; 3];
        for &e in &entries {
            for (m, c) in mean.iter_mut().zip(palette_rgb(e)) {
                *m += f64::from(c) / 16.0;
            }
        }
        (entries, mean)
    }

    #[test]
    fn the_whitted_mirror_stays_apart_from_the_sky() {
        use crate::tree::RayTree;
        let scene = crate::lesson::find(20).unwrap().scene().unwrap();
        let tone = scene.settings.tone;
        let colour = |x, y| tone.to_rgb8(RayTree::of_pixel(&scene, x, y).root.color);
        // Above the mirror, and the top of the mirror, which reflects that sky.
        let (sky, mirror) = (colour(130, 20), colour(130, 90));
        assert_eq!(
            palette_index(sky),
            palette_index(mirror),
            "the nearest entry alone cannot tell them apart"
        );
        let ((sky_tile, sky_mean), (mirror_tile, mirror_mean)) = (tile(sky), tile(mirror));
        assert_ne!(sky_tile, mirror_tile);
        // Each tile's mean is nearer its own colour than the other's.
        let gap = |mean: [f64; 3], rgb: [u8; 3]| -> f64 {
            mean.iter()
                .zip(rgb)
                .map(|(m, c)| (m - f64::from(c)).powi(2))
                .sum()
        };
        assert!(gap(sky_mean, sky) < gap(sky_mean, mirror), "{sky_mean:?}");
        assert!(
            gap(mirror_mean, mirror) < gap(mirror_mean, sky),
            "{mirror_mean:?}"
        );
    }

    #[test]
    fn dithering_keeps_palette_colours_as_they_are() {
        for rgb in [[0, 0, 0], [255, 255, 255], [95, 135, 215], [255, 0, 0]] {
            let (entries, _) = tile(rgb);
            assert!(
                entries.iter().all(|&e| palette_rgb(e) == rgb),
                "{rgb:?}: {entries:?}"
            );
        }
    }

    #[test]
    fn the_ramp_runs_from_space_to_at() {
        assert_eq!(ramp(0.0), ' ');
        assert_eq!(ramp(1.0), '@');
        assert_eq!(ramp(0.45), '=');
        assert_eq!(ramp(brightness([128, 128, 128])), '+');
        assert_eq!(ramp(7.0), '@', "clamped");
    }
}
