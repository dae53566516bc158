//! A renderer's author's own image of a scene against raytree's: where the two differ,
//! pixel by pixel and by how much, so that the tree of the pixel that differs most is one
//! key away in the inspector.

use super::render::Rendered;
use super::source::{LoadError, read_regular_file};
use super::view::heat;
use crate::printable;
use std::path::{Path, PathBuf};

/// The largest reference image file read: a 16384 × 16384 PNG of noise is about this.
pub const MAX_REFERENCE_BYTES: u64 = 1024 * 1024 * 1024;

/// A difference of this much (of 255, in the channel that differs most) is painted
/// white; less is darker, and none is black.
const WHITE_AT: u8 = 64;

/// Another renderer's image of the scene.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferenceImage {
    /// Its file.
    pub path: PathBuf,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Three bytes a pixel, row after row.
    pub rgb: Vec<u8>,
}

impl ReferenceImage {
    /// Read a PNG file (any colour type: it is converted to 8-bit RGB).
    pub fn load(path: &Path) -> Result<ReferenceImage, LoadError> {
        let bytes = read_regular_file(path, MAX_REFERENCE_BYTES, "reference image", "a PNG image")?;
        let image = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
            .map_err(|e| LoadError::Unfit {
                file: path.to_path_buf(),
                reason: format!("is not a PNG image raytree can read ({e})"),
            })?
            .into_rgb8();
        Ok(ReferenceImage {
            path: path.to_path_buf(),
            width: image.width(),
            height: image.height(),
            rgb: image.into_raw(),
        })
    }

    /// Why this image cannot be compared with a scene that renders `width` × `height`,
    /// if it cannot.
    pub fn mismatch(&self, width: u32, height: u32) -> Option<String> {
        ((self.width, self.height) != (width, height)).then(|| {
            format!(
                "{} is {}x{} but the scene renders {width}x{height}: a reference must be the size of the scene's image ([camera] width and height)",
                // As given, as the other errors name their files; the legend, which
                // has less room, names it alone.
                printable::line(&self.path.to_string_lossy()),
                self.width,
                self.height
            )
        })
    }

    /// Where raytree's image `ours` differs from this one.
    pub fn compare(&self, ours: &Rendered) -> Result<Difference, String> {
        if let Some(why) = self.mismatch(ours.width, ours.height) {
            return Err(why);
        }
        let diff: Vec<u8> = ours
            .rgb
            .chunks_exact(3)
            .zip(self.rgb.chunks_exact(3))
            .map(|(a, b)| (0..3).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0))
            .collect();
        let pixel = |rgb: &[u8], i: usize| [rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]];
        let worst = diff
            .iter()
            .enumerate()
            .max_by_key(|&(i, &d)| (d, std::cmp::Reverse(i)))
            .filter(|&(_, &d)| d > 0)
            .map(|(i, &d)| Worst {
                at: ((i as u32) % ours.width, (i as u32) / ours.width),
                by: d,
                ours: pixel(&ours.rgb, i),
                theirs: pixel(&self.rgb, i),
            });
        Ok(Difference {
            name: self.shown(),
            width: ours.width,
            height: ours.height,
            differing: diff.iter().filter(|&&d| d > 0).count(),
            worst,
            diff,
        })
    }

    fn shown(&self) -> String {
        let name = self.path.file_name().unwrap_or(self.path.as_os_str());
        printable::line(&name.to_string_lossy()).into_owned()
    }
}

/// How raytree's image differs from a reference, pixel by pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// The reference's file name, safe to print.
    pub name: String,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Each pixel's difference: the most any channel differs, of 255.
    pub diff: Vec<u8>,
    /// How many pixels differ at all.
    pub differing: usize,
    /// The pixel that differs most (the first, in reading order, of those that do); None
    /// when the images are the same.
    pub worst: Option<Worst>,
}

/// The pixel where two images differ most.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Worst {
    /// The pixel.
    pub at: (u32, u32),
    /// By how much, of 255, in the channel that differs most.
    pub by: u8,
    /// raytree's colour there.
    pub ours: [u8; 3],
    /// The reference's colour there.
    pub theirs: [u8; 3],
}

impl Difference {
    /// The difference at `width` × `height`, painted: each small pixel shows the largest
    /// difference of the image's pixels it stands for, so that one differing pixel shows.
    pub fn shrunk(&self, width: u32, height: u32) -> Vec<[u8; 3]> {
        let span = |v: u32, small: u32, full: u32| {
            let start = (u64::from(v) * u64::from(full) / u64::from(small)) as u32;
            let end = (u64::from(v + 1) * u64::from(full)).div_ceil(u64::from(small)) as u32;
            start..end.clamp(start + 1, full)
        };
        let mut out = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            let rows = span(y, height, self.height);
            for x in 0..width {
                let columns = span(x, width, self.width);
                let most = rows
                    .clone()
                    .flat_map(|fy| {
                        let row = fy as usize * self.width as usize;
                        columns.clone().map(move |fx| row + fx as usize)
                    })
                    .map(|i| self.diff[i])
                    .max()
                    .unwrap_or(0);
                out.push(paint(most));
            }
        }
        out
    }

    /// What the colours mean, and where to look.
    pub fn legend(&self) -> String {
        let scale = format!(
            "difference from {}: black none, dark red 1 … white {WHITE_AT}+ of 255",
            self.name
        );
        match self.worst {
            None => format!("{scale}; the images are the same"),
            Some(Worst { at: (x, y), by, .. }) => format!(
                "{scale}; {} pixels differ, most at {x},{y} by {by} (w goes there)",
                self.differing
            ),
        }
    }
}

/// A difference of `d` of 255 as a colour: none black, the least visible, white from
/// [`WHITE_AT`] on.
fn paint(d: u8) -> [u8; 3] {
    if d == 0 {
        return [0; 3];
    }
    heat(0.2 + 0.8 * (f64::from(d.min(WHITE_AT)) / f64::from(WHITE_AT)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::RayCounter;

    fn image(width: u32, height: u32, rgb: Vec<u8>) -> Rendered {
        Rendered {
            width,
            height,
            rgb,
            rays: RayCounter::default(),
        }
    }

    fn reference(width: u32, height: u32, rgb: Vec<u8>) -> ReferenceImage {
        ReferenceImage {
            path: PathBuf::from("work/theirs.png"),
            width,
            height,
            rgb,
        }
    }

    #[test]
    fn the_pixel_that_differs_most_is_found() {
        let ours = image(3, 2, vec![10; 18]);
        let mut theirs = vec![10; 18];
        theirs[4 * 3 + 1] = 40; // pixel (1, 1), green, by 30
        theirs[2 * 3] = 15; // pixel (2, 0), red, by 5
        let difference = reference(3, 2, theirs).compare(&ours).unwrap();
        assert_eq!(difference.diff, [0, 0, 5, 0, 30, 0]);
        assert_eq!(difference.differing, 2);
        let worst = difference.worst.unwrap();
        assert_eq!((worst.at, worst.by), ((1, 1), 30));
        assert_eq!((worst.ours, worst.theirs), ([10; 3], [10, 40, 10]));
        let legend = difference.legend();
        // The legend names the file alone: the border it goes on has little room.
        assert!(
            legend.starts_with("difference from theirs.png: "),
            "{legend}"
        );
        assert!(legend.contains("2 pixels differ, most at 1,1 by 30"));
        let same = reference(3, 2, vec![10; 18]).compare(&ours).unwrap();
        assert_eq!(same.worst, None);
        assert!(same.legend().ends_with("the images are the same"));
    }

    #[test]
    fn images_of_different_sizes_are_not_compared() {
        let why = reference(4, 2, vec![0; 24]).compare(&image(3, 2, vec![0; 18]));
        assert_eq!(
            why.unwrap_err(),
            "work/theirs.png is 4x2 but the scene renders 3x2: a reference must be the size of the scene's image ([camera] width and height)"
        );
    }

    #[test]
    fn one_differing_pixel_shows_in_a_small_picture() {
        let mut ours = vec![0; 40 * 30 * 3];
        ours[(17 * 40 + 33) * 3] = 200;
        let difference = reference(40, 30, vec![0; 40 * 30 * 3])
            .compare(&image(40, 30, ours))
            .unwrap();
        let small = difference.shrunk(4, 3);
        let lit: Vec<usize> = (0..12).filter(|&i| small[i] != [0; 3]).collect();
        assert_eq!(lit, [7], "the small pixel (3, 1), holding (33, 17)");
        assert_eq!(small[7], [255; 3], "a difference of 200 is white");
    }
}
