//! Which primary rays make a pixel, and how their colours add up to it: one ray through
//! the centre (the paper's loop), an N × N grid, or Whitted's adaptive subdivision.

use crate::geometry::Ray;
use crate::scene::{Antialias, Scene};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// A primary ray's place in its pixel and what it counts for there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SubPixel {
    /// Where the ray crosses the pixel: [0, 0] its top left corner, [1, 1] its bottom
    /// right, [0.5, 0.5] its centre.
    pub position: [f64; 2],
    /// Its share of the pixel's colour; a pixel's shares sum to 1.
    pub weight: f64,
}

/// The colour of pixel (x, y), each of its primary rays traced by `trace` in order.
///
/// `corners`, for adaptive anti-aliasing, are the colours of the pixel's four corners
/// (top left, top right, bottom left, bottom right) already traced by the caller (the
/// renderer shares them between neighbouring pixels); without them they are traced
/// here. `rays`, when given, receives each traced ray's place and weight, in the order
/// traced.
pub fn sample_pixel(
    scene: &Scene,
    (x, y): (u32, u32),
    corners: Option<[DVec3; 4]>,
    rays: Option<&mut Vec<SubPixel>>,
    mut trace: impl FnMut(&Ray) -> DVec3,
) -> DVec3 {
    let camera = &scene.camera;
    let (x, y) = (f64::from(x), f64::from(y));
    match scene.settings.antialias {
        Antialias::Single => {
            if let Some(rays) = rays {
                rays.push(SubPixel {
                    position: [0.5, 0.5],
                    weight: 1.0,
                });
            }
            trace(&camera.primary_ray_at(x + 0.5, y + 0.5))
        }
        Antialias::Grid { samples } => {
            let n = f64::from(samples);
            let mut rays = rays;
            let mut sum = DVec3::ZERO;
            for j in 0..samples {
                for i in 0..samples {
                    let (u, v) = ((f64::from(i) + 0.5) / n, (f64::from(j) + 0.5) / n);
                    if let Some(rays) = rays.as_deref_mut() {
                        rays.push(SubPixel {
                            position: [u, v],
                            weight: 1.0 / (n * n),
                        });
                    }
                    sum += trace(&camera.primary_ray_at(x + u, y + v));
                }
            }
            sum / (n * n)
        }
        Antialias::Adaptive {
            threshold,
            max_level,
        } => {
            // The renderer's usual case, at the cost of a comparison: corners that agree.
            if let Some(c) = corners
                && !differ(&c, threshold)
            {
                return (c[0] + c[1] + c[2] + c[3]) / 4.0;
            }
            let cells = 1u32 << max_level;
            let mut square = Subdivision {
                scene,
                pixel: (x, y),
                threshold,
                cells,
                traced: Points::default(),
                rays,
                trace,
            };
            let corners = match corners {
                Some(corners) => corners,
                None => {
                    [(0, 0), (cells, 0), (0, cells), (cells, cells)].map(|(i, j)| square.at(i, j))
                }
            };
            square.colour(0, 0, cells, corners)
        }
    }
}

/// Whitted's adaptive subdivision of one pixel, on a grid of `cells` × `cells` squares
/// (2^max_level).
struct Subdivision<'a, F> {
    scene: &'a Scene,
    pixel: (f64, f64),
    threshold: f64,
    cells: u32,
    /// The grid points traced here, each once.
    traced: Points,
    rays: Option<&'a mut Vec<SubPixel>>,
    trace: F,
}

impl<F: FnMut(&Ray) -> DVec3> Subdivision<'_, F> {
    /// The colour at grid point (i, j), traced the first time it is asked for.
    fn at(&mut self, i: u32, j: u32) -> DVec3 {
        if let Some((colour, _)) = self.traced.find((i, j)) {
            return colour;
        }
        let cells = f64::from(self.cells);
        let (u, v) = (f64::from(i) / cells, f64::from(j) / cells);
        let order = self.rays.as_deref_mut().map_or(0, |rays| {
            rays.push(SubPixel {
                position: [u, v],
                weight: 0.0,
            });
            rays.len() - 1
        });
        let (x, y) = self.pixel;
        let ray = self.scene.camera.primary_ray_at(x + u, y + v);
        let colour = (self.trace)(&ray);
        self.traced.push(((i, j), colour, order));
        colour
    }

    /// The colour of the square with top left corner (i, j), side `size` (in grid steps)
    /// and colours `c` at its corners (top left, top right, bottom left, bottom right):
    /// their mean, or where they differ by more than the threshold in some channel, the
    /// mean of its four quarters, for which the midpoints of its sides and its centre
    /// are traced.
    fn colour(&mut self, i: u32, j: u32, size: u32, c: [DVec3; 4]) -> DVec3 {
        if size > 1 && differ(&c, self.threshold) {
            let h = size / 2;
            let top = self.at(i + h, j);
            let left = self.at(i, j + h);
            let centre = self.at(i + h, j + h);
            let right = self.at(i + size, j + h);
            let bottom = self.at(i + h, j + size);
            return (self.colour(i, j, h, [c[0], top, left, centre])
                + self.colour(i + h, j, h, [top, c[1], centre, right])
                + self.colour(i, j + h, h, [left, centre, c[2], bottom])
                + self.colour(i + h, j + h, h, [centre, right, bottom, c[3]]))
                / 4.0;
        }
        if let Some(rays) = self.rays.as_deref_mut() {
            // The square's area, shared by its four corners.
            let share = (f64::from(size) / f64::from(self.cells)).powi(2) / 4.0;
            for corner in [(i, j), (i + size, j), (i, j + size), (i + size, j + size)] {
                if let Some((_, order)) = self.traced.find(corner) {
                    rays[order].weight += share;
                }
            }
        }
        (c[0] + c[1] + c[2] + c[3]) / 4.0
    }
}

/// Whether a square's corner colours differ by more than `threshold` in some channel.
fn differ(c: &[DVec3; 4], threshold: f64) -> bool {
    let low = c.iter().fold(DVec3::INFINITY, |m, &c| m.min(c));
    let high = c.iter().fold(DVec3::NEG_INFINITY, |m, &c| m.max(c));
    (high - low).max_element() > threshold
}

/// A grid point traced: where, its colour, its place in the rays reported.
type Point = ((u32, u32), DVec3, usize);

/// The points a pixel's subdivision traced. The 25 of two cuts are kept in place, so
/// that tracing allocates nothing; deeper cuts spill over into a vector.
struct Points {
    inline: [Point; 25],
    len: usize,
    spill: Vec<Point>,
}

impl Default for Points {
    fn default() -> Self {
        Points {
            inline: [((0, 0), DVec3::ZERO, 0); 25],
            len: 0,
            spill: Vec::new(),
        }
    }
}

impl Points {
    fn find(&self, at: (u32, u32)) -> Option<(DVec3, usize)> {
        self.inline[..self.len]
            .iter()
            .chain(&self.spill)
            .find(|p| p.0 == at)
            .map(|&(_, colour, order)| (colour, order))
    }

    fn push(&mut self, point: Point) {
        if self.len < self.inline.len() {
            self.inline[self.len] = point;
            self.len += 1;
        } else {
            self.spill.push(point);
        }
    }
}
