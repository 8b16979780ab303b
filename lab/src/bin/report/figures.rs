//! The seed's point figures, as SVG, plus the same layouts for the low-distortion map
//! and for base-4 Owen-scrambled points.

use crate::methods::{self, Gen, Rand, Scratch};
use crate::svg;
use std::path::Path;

/// What a figure shows.
enum Source {
    /// 2-D samples of a generator in the unit square.
    Square(&'static str),
    /// A generator's samples through a mapping.
    Triangle(&'static str, &'static str),
}

const FIGURES: &[(&str, &str, Source)] = &[
    (
        "fig1_pmj02bn_square",
        "64 pmj02bn points",
        Source::Square("pmj02bn"),
    ),
    (
        "fig2_pmj02bn_traditional",
        "64 pmj02bn points, traditional mapping",
        Source::Triangle("traditional", "pmj02bn"),
    ),
    (
        "fig3_vdc4_basu_owen",
        "64 base-4 van der Corput points, Basu-Owen",
        Source::Triangle("basu-owen", "vdc4"),
    ),
    (
        "fig4_stratified_basu_owen",
        "64 stratified 1-D samples, Basu-Owen",
        Source::Triangle("basu-owen", "stratified"),
    ),
    (
        "fig5_grid_traditional",
        "regular 8x8 grid, traditional mapping",
        Source::Triangle("traditional", "grid"),
    ),
    (
        "fig6_pmj02bn_low_distortion",
        "64 pmj02bn points, low-distortion map",
        Source::Triangle("low-distortion", "pmj02bn"),
    ),
    (
        "fig7_grid_low_distortion",
        "regular 8x8 grid, low-distortion map",
        Source::Triangle("low-distortion", "grid"),
    ),
    (
        "fig8_owen4_basu_owen",
        "64 base-4 Owen-scrambled van der Corput points, Basu-Owen",
        Source::Triangle("basu-owen", "vdc4+owen4"),
    ),
    (
        "fig9_random_basu_owen",
        "64 independent random points (for comparison)",
        Source::Triangle("basu-owen", "random"),
    ),
];

/// A written figure, or why it is missing.
pub struct Figure {
    pub file: String,
    pub title: &'static str,
    /// `Some(reason)` when a library piece it needs is not in the tables.
    pub missing: Option<String>,
}

pub fn run(out: &Path) -> std::io::Result<Vec<Figure>> {
    let r = Rand::replicate(0xf160, 0);
    let n = 64;
    let mut figures = Vec::new();
    for (stem, title, source) in FIGURES {
        let file = format!("{stem}.svg");
        let svg = match source {
            Source::Square(g) => match methods::generator(g).map(|g| g.gen_fn) {
                Some(Gen::Two(f)) => {
                    let mut v = Vec::new();
                    f(r, n, &mut v);
                    let pts: Vec<[f64; 2]> = v
                        .iter()
                        .map(|u| u.map(|x| f64::from(x) / 4_294_967_296.0))
                        .collect();
                    Ok(svg::square_points(title, &pts))
                }
                _ => Err(format!("generator `{g}` (2-D) not in the library tables")),
            },
            Source::Triangle(m, g) => match methods::find(m, g) {
                Some(method) => {
                    let mut pts = Vec::new();
                    method.points(r, n, &mut Scratch::default(), &mut pts);
                    let pts: Vec<[f64; 3]> = pts.into_iter().map(methods::to_f64).collect();
                    Ok(svg::triangle_points(title, &pts, 3))
                }
                None => Err(format!("`{m} / {g}` not in the library tables")),
            },
        };
        match svg {
            Ok(text) => {
                std::fs::write(out.join(&file), text)?;
                figures.push(Figure {
                    file,
                    title,
                    missing: None,
                });
            }
            Err(why) => figures.push(Figure {
                file,
                title,
                missing: Some(why),
            }),
        }
    }
    Ok(figures)
}
