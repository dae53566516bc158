//! The whole-image debug views: the image as traced, or one number of every pixel's
//! computation painted as a colour, to find the pixel worth picking. The numbers come
//! from the tracer itself, through its counting recorder ([`Survey`]).

use crate::trace::Survey;
use glam::DVec3;

/// What an image shows of each pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum View {
    /// The image as traced.
    Shaded,
    /// The primary hit's normal, x y z as red green blue.
    Normals,
    /// The primary hit's t: near is light, far is dark.
    Depth,
    /// The rays in the pixel's tree, shadow rays included, as a heat map.
    Rays,
    /// How many lights reach the primary hit.
    Shadows,
}

impl View {
    /// Every view, in the order `v` visits them.
    pub const ALL: [View; 5] = [
        View::Shaded,
        View::Normals,
        View::Depth,
        View::Rays,
        View::Shadows,
    ];

    /// The view's name, as `--view` takes it.
    pub fn name(self) -> &'static str {
        match self {
            View::Shaded => "shaded",
            View::Normals => "normals",
            View::Depth => "depth",
            View::Rays => "rays",
            View::Shadows => "shadows",
        }
    }

    /// The number this view paints, for a view scaled to the image's range (None: the
    /// pixel has none, as a depth where the primary ray missed).
    pub fn reading(self, facts: &Facts) -> Option<f64> {
        let per_hit = |sum: f64| (facts.hits > 0).then(|| sum / f64::from(facts.hits));
        match self {
            View::Shaded | View::Normals => None,
            View::Depth => per_hit(facts.depth),
            View::Rays => Some(facts.rays as f64 / f64::from(facts.samples.max(1))),
            View::Shadows => per_hit(f64::from(facts.reaching)),
        }
    }

    /// The range a scaled view paints over: the readings' own, but for shadows 0 to the
    /// scene's number of lights.
    pub fn scale(self, readings: impl Iterator<Item = f64>, lights: usize) -> Scale {
        if self == View::Shadows {
            return Scale {
                low: 0.0,
                high: lights as f64,
            };
        }
        let (low, high) = readings.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
            (lo.min(r), hi.max(r))
        });
        if low > high {
            Scale {
                low: 0.0,
                high: 0.0,
            }
        } else {
            Scale { low, high }
        }
    }

    /// The colour of a pixel whose facts are `facts` and whose traced colour is `shaded`.
    pub fn color(self, facts: &Facts, shaded: [u8; 3], scale: Scale) -> [u8; 3] {
        match self {
            View::Shaded => shaded,
            View::Normals => normal_color(facts),
            _ => self.scaled_color(self.reading(facts), scale),
        }
    }

    /// The colour of a reading on `scale`; black for none.
    pub fn scaled_color(self, reading: Option<f64>, scale: Scale) -> [u8; 3] {
        let Some(reading) = reading else {
            return [0; 3];
        };
        let share = scale.share(reading);
        match self {
            // Near is light; the farthest hit stays visible against a miss's black. On a
            // log scale: a floor to the horizon (t from 3 to 12,000) would paint all but
            // its last rows white.
            View::Depth => [(255.0 * (1.0 - 0.8 * scale.log_share(reading))).round() as u8; 3],
            View::Shadows => mix([40, 60, 190], [255, 235, 130], share),
            _ => heat(share),
        }
    }

    /// What the colours mean, with the numbers of this image's scale.
    pub fn legend(self, scale: Scale) -> String {
        let (low, high) = (number(scale.low), number(scale.high));
        // One reading all over (lesson 2's one ray a pixel, no lights) is said as such,
        // not as a range from it to itself.
        let even = scale.low == scale.high;
        match self {
            // With no hit at all, the scale is of nothing.
            View::Depth if even && scale.high == 0.0 => {
                "depth: no primary ray hits anything (black)".to_string()
            }
            View::Depth if even => {
                format!("depth: t of the primary hit, {low} at every hit; black: no hit")
            }
            View::Rays if even => {
                format!("rays per pixel, shadow rays included: {low} at every pixel")
            }
            View::Shadows if scale.high == 0.0 => {
                "lights reaching the primary hit: none reaches any (blue); black: no hit"
                    .to_string()
            }
            View::Shaded => "shaded: the image as traced".to_string(),
            View::Normals => {
                "normals: the primary hit's normal, x y z as red green blue (n/2 + 1/2); black: no hit"
                    .to_string()
            }
            View::Depth => format!(
                "depth: t of the primary hit, white t = {low} … grey t = {high} (log scale); black: no hit"
            ),
            View::Rays => format!(
                "rays per pixel, shadow rays included: {low} black … red … yellow … {high} white"
            ),
            View::Shadows => format!(
                "lights reaching the primary hit: 0 blue … {high} yellow; black: no hit"
            ),
        }
    }
}

/// A pixel's survey, summed over the samples it averages (a preview pixel stands for
/// several of the image's).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Facts {
    /// The surveys summed.
    pub samples: u32,
    /// Of those, the ones whose primary ray hit.
    pub hits: u32,
    /// Their rays.
    pub rays: u64,
    /// The sum of the hits' t.
    pub depth: f64,
    /// The sum of the hits' normals.
    pub normal: DVec3,
    /// The sum of the lights reaching each hit.
    pub reaching: u32,
}

impl Facts {
    /// Add one sample's survey.
    pub fn add(&mut self, survey: &Survey) {
        self.samples += 1;
        self.rays += survey.rays.total();
        if let Some((t, normal)) = survey.hit {
            self.hits += 1;
            self.depth += t;
            self.normal += normal;
            self.reaching += survey.lights_reaching;
        }
    }
}

/// The range of readings a scaled view paints from its first colour to its last (the
/// default, empty, for the views that are not scaled).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Scale {
    /// The reading painted first.
    pub low: f64,
    /// The reading painted last.
    pub high: f64,
}

impl Scale {
    /// Where `reading` lies from low (0) to high (1).
    fn share(self, reading: f64) -> f64 {
        if self.high > self.low {
            ((reading - self.low) / (self.high - self.low)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// [`Scale::share`] of the logarithms, for readings above 0 (depths): each doubling
    /// of the reading as far along as the next.
    fn log_share(self, reading: f64) -> f64 {
        if self.low > 0.0 && reading > 0.0 {
            Scale {
                low: self.low.ln(),
                high: self.high.ln(),
            }
            .share(reading.ln())
        } else {
            self.share(reading)
        }
    }
}

/// The mean normal of the hits, as a colour; black for none.
fn normal_color(facts: &Facts) -> [u8; 3] {
    match facts.normal.try_normalize() {
        Some(n) if facts.hits > 0 => {
            let c = (n * 0.5 + 0.5) * 255.0;
            [c.x, c.y, c.z].map(|v| v.round().clamp(0.0, 255.0) as u8)
        }
        _ => [0; 3],
    }
}

/// A heat map from black through red and yellow to white, for a share in [0, 1].
pub fn heat(share: f64) -> [u8; 3] {
    const STOPS: [[u8; 3]; 4] = [[0, 0, 0], [200, 30, 20], [255, 210, 0], [255, 255, 255]];
    let at = share.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (at.floor() as usize).min(STOPS.len() - 2);
    mix(STOPS[i], STOPS[i + 1], at - i as f64)
}

fn mix(a: [u8; 3], b: [u8; 3], share: f64) -> [u8; 3] {
    std::array::from_fn(|i| {
        (f64::from(a[i]) + (f64::from(b[i]) - f64::from(a[i])) * share).round() as u8
    })
}

/// A reading in the legend: whole numbers as they are, others to four digits.
fn number(value: f64) -> String {
    if value.fract() == 0.0 && value.abs() < 1e9 {
        format!("{value:.0}")
    } else {
        crate::tree::number(value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn facts(surveys: &[Survey]) -> Facts {
        let mut facts = Facts::default();
        for s in surveys {
            facts.add(s);
        }
        facts
    }

    fn survey(rays: u64, hit: Option<(f64, DVec3)>, reaching: u32) -> Survey {
        let mut survey = Survey::default();
        survey.rays.counts[0] = rays;
        survey.hit = hit;
        survey.lights_facing = reaching;
        survey.lights_reaching = reaching;
        survey
    }

    fn hit(t: f64, normal: DVec3, rays: u64, reaching: u32) -> Survey {
        survey(rays, Some((t, normal)), reaching)
    }

    #[test]
    fn readings_average_the_hits_and_a_miss_has_no_depth() {
        let miss = survey(1, None, 0);
        let f = facts(&[hit(2.0, DVec3::Y, 5, 2), hit(4.0, DVec3::Y, 3, 0), miss]);
        assert_eq!(View::Depth.reading(&f), Some(3.0));
        assert_eq!(View::Rays.reading(&f), Some(3.0));
        assert_eq!(View::Shadows.reading(&f), Some(1.0));
        assert_eq!(View::Depth.reading(&facts(&[miss])), None);
        assert_eq!(
            View::Depth.scaled_color(
                None,
                Scale {
                    low: 0.0,
                    high: 1.0
                }
            ),
            [0; 3]
        );
    }

    #[test]
    fn normals_paint_x_y_z_as_red_green_blue() {
        let up = facts(&[hit(1.0, DVec3::Y, 1, 0)]);
        let scale = Scale {
            low: 0.0,
            high: 0.0,
        };
        assert_eq!(View::Normals.color(&up, [9; 3], scale), [128, 255, 128]);
        let toward = facts(&[hit(1.0, DVec3::Z, 1, 0)]);
        assert_eq!(View::Normals.color(&toward, [9; 3], scale), [128, 128, 255]);
        assert_eq!(View::Shaded.color(&up, [9; 3], scale), [9; 3]);
    }

    #[test]
    fn scales_span_the_readings_and_shadows_the_lights() {
        let scale = View::Depth.scale([3.0, 1.0, 2.0].into_iter(), 7);
        assert_eq!(
            scale,
            Scale {
                low: 1.0,
                high: 3.0
            }
        );
        assert_eq!(
            View::Depth.scaled_color(Some(1.0), scale),
            [255; 3],
            "near: white"
        );
        assert_eq!(
            View::Depth.scaled_color(Some(3.0), scale),
            [51; 3],
            "far: grey"
        );
        // Depths on a log scale: halfway in grey is the readings' geometric mean.
        let horizon = View::Depth.scale([3.0, 3.0 * 4096.0].into_iter(), 1);
        assert_eq!(
            View::Depth.scaled_color(Some(3.0 * 64.0), horizon),
            [153; 3]
        );
        let lights = View::Shadows.scale([1.0].into_iter(), 2);
        assert_eq!(
            lights,
            Scale {
                low: 0.0,
                high: 2.0
            }
        );
        assert_eq!(View::Shadows.scaled_color(Some(0.0), lights), [40, 60, 190]);
        assert_eq!(
            View::Rays.scaled_color(
                Some(5.0),
                Scale {
                    low: 1.0,
                    high: 5.0
                }
            ),
            [255; 3]
        );
        assert_eq!(heat(0.0), [0; 3]);
        assert!(
            View::Rays
                .legend(Scale {
                    low: 1.0,
                    high: 37.0
                })
                .contains("1 black")
        );
        let even = Scale {
            low: 1.0,
            high: 1.0,
        };
        assert_eq!(
            View::Rays.legend(even),
            "rays per pixel, shadow rays included: 1 at every pixel"
        );
        let none = Scale {
            low: 0.0,
            high: 0.0,
        };
        assert!(View::Shadows.legend(none).contains("none reaches any"));
    }
}
