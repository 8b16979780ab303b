//! The outputs of the seed's experiment ([`seed_conditions`](crate::seed_conditions)):
//! its images (`seed_*.png`), `seed_conditions.csv`, the Markdown tables
//! (`seed_conditions.md`) and its section of `index.html` with the page's script.

use crate::images;
use crate::render;
use crate::seed_conditions::{BASELINES, METHODS, MIS, REGIONS, Results};
use std::fmt::Write as _;
use std::path::Path;

/// The exact references, `seed_{light}_reference.png`.
pub fn write_references(
    out: &Path,
    res: &Results,
    refs: &[Vec<(f64, usize)>],
) -> std::io::Result<()> {
    for (li, light) in res.lights.iter().enumerate() {
        let reference: Vec<f64> = refs[li].iter().map(|r| r.0).collect();
        images::write_png(
            &out.join(format!("seed_{light}_reference.png")),
            res.width,
            res.height,
            &reference,
            exposure(&reference),
        )?;
    }
    Ok(())
}

fn exposure(reference: &[f64]) -> f64 {
    0.85 / render::percentile(reference, 0.99).max(1e-12)
}

/// Images of one job: `seed_{light}_{baseline}_mis-{on|off}_{method}.png` and the
/// signed error in a blue–white–red scale shared by the light and baseline.
pub fn write_images(
    out: &Path,
    res: &Results,
    refs: &[Vec<(f64, usize)>],
    baseline: usize,
    job_images: &[[[Vec<f64>; 3]; 2]],
) -> std::io::Result<Vec<f64>> {
    let (w, h) = (res.width, res.height);
    let mut scales = Vec::new();
    for (li, light) in res.lights.iter().enumerate() {
        let reference: Vec<f64> = refs[li].iter().map(|r| r.0).collect();
        let ex = exposure(&reference);
        let scale = error_scale_from_images(&job_images[li], &reference);
        for mis in 0..2 {
            for m in 0..3 {
                let stem = format!(
                    "seed_{light}_{}_mis-{}_{}",
                    BASELINES[baseline], MIS[mis], METHODS[m]
                );
                images::write_render_and_error(
                    out,
                    &stem,
                    (w, h),
                    (&job_images[li][mis][m], &reference),
                    (ex, scale),
                )?;
            }
        }
        scales.push(scale);
    }
    Ok(scales)
}

/// One scale per light and baseline: the 99th percentile of |error| over its images.
fn error_scale_from_images(images: &[[Vec<f64>; 3]; 2], reference: &[f64]) -> f64 {
    let mut all: Vec<f64> = images
        .iter()
        .flatten()
        .flat_map(|img| img.iter().zip(reference).map(|(a, b)| (a - b).abs()))
        .collect();
    all.sort_by(f64::total_cmp);
    all.get(all.len() * 99 / 100)
        .copied()
        .unwrap_or(1.0)
        .max(1e-12)
}

/// `light,spp,baseline,mis,region,ratio,ratio_stderr`: Basu–Owen rows under both
/// baselines, then the hybrid rows (`pbrt-style+hybrid`, `fresh+hybrid`).
pub fn csv(res: &Results) -> String {
    let mut s = String::from("light,spp,baseline,mis,region,ratio,ratio_stderr\n");
    for (method, suffix) in [(1, ""), (2, "+hybrid")] {
        for (li, light) in res.lights.iter().enumerate() {
            for (si, spp) in res.spps.iter().enumerate() {
                for (b, baseline) in BASELINES.iter().enumerate() {
                    for (mi, mis) in MIS.iter().enumerate() {
                        for (g, region) in REGIONS.iter().enumerate() {
                            let (r, se) = res.ratio(li, si, b, mi, method, g);
                            let _ = writeln!(
                                s,
                                "{light},{spp},{baseline}{suffix},{mis},{region},{r:.4},{se:.4}"
                            );
                        }
                    }
                }
            }
        }
    }
    s
}

/// The Markdown tables: per light and spp, the image-wide ratios of Basu–Owen and the
/// hybrid under both baselines with MIS on and off, then the regions at 16 spp.
pub fn markdown(res: &Results) -> String {
    let mut s = String::new();
    let f = |(r, se): (f64, f64)| {
        if se.is_finite() {
            format!("{r:.2} ± {se:.2}")
        } else {
            format!("{r:.2}")
        }
    };
    let _ = writeln!(
        s,
        "Ratios MSE(traditional) / MSE(x) on the same baseline's points, mean over {} repetitions ± standard error; above 1 = less error than the traditional map. {}x{} px, box pixel filter, exact box-filtered reference.\n",
        res.reps, res.width, res.height
    );
    let _ = writeln!(
        s,
        "| light | spp | MIS | pbrt-style: Basu–Owen | pbrt-style: hybrid | fresh: Basu–Owen | fresh: hybrid |\n|---|---:|---|---:|---:|---:|---:|"
    );
    for (li, light) in res.lights.iter().enumerate() {
        for (si, spp) in res.spps.iter().enumerate() {
            for (mi, mis) in MIS.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "| {light} | {spp} | {mis} | {} | {} | {} | {} |",
                    f(res.ratio(li, si, 0, mi, 1, 0)),
                    f(res.ratio(li, si, 0, mi, 2, 0)),
                    f(res.ratio(li, si, 1, mi, 1, 0)),
                    f(res.ratio(li, si, 1, mi, 2, 0)),
                );
            }
        }
    }
    if let Some(si) = res.spps.iter().position(|&n| n == 16) {
        let _ = writeln!(
            s,
            "\nBy region at 16 spp (Basu–Owen / hybrid):\n\n| light | MIS | baseline | box | lit ground | penumbra |\n|---|---|---|---:|---:|---:|"
        );
        for (li, light) in res.lights.iter().enumerate() {
            for (mi, mis) in MIS.iter().enumerate() {
                for (b, baseline) in BASELINES.iter().enumerate() {
                    let cells: Vec<String> = (1..4)
                        .map(|g| {
                            format!(
                                "{} / {}",
                                f(res.ratio(li, si, b, mi, 1, g)),
                                f(res.ratio(li, si, b, mi, 2, g))
                            )
                        })
                        .collect();
                    let _ = writeln!(
                        s,
                        "| {light} | {mis} | {baseline} | {} |",
                        cells.join(" | ")
                    );
                }
            }
        }
    }
    let _ = writeln!(
        s,
        "\nShare of shading points where the hybrid took Basu–Owen (image, box, lit ground, penumbra pixels):\n"
    );
    for (li, light) in res.lights.iter().enumerate() {
        for (b, baseline) in BASELINES.iter().enumerate() {
            let p: Vec<String> = res.hybrid_share[li][b]
                .iter()
                .map(|v| format!("{:.0}%", 100.0 * v))
                .collect();
            let _ = writeln!(s, "- {light}, {baseline}: {}", p.join(", "));
        }
    }
    let last = res.spps.len() - 1;
    let _ = writeln!(
        s,
        "\nSelf-checks, per light: the traditional map's mean signed error over the image at {} spp (bias; 0 within its standard error over repetitions if the estimators and the reference agree), against the mean radiance; and the reference's own mean squared error against a finer rule (every 7th pixel) next to the smallest MSE above.\n",
        res.spps[last]
    );
    for (li, light) in res.lights.iter().enumerate() {
        let mut parts = Vec::new();
        for (b, baseline) in BASELINES.iter().enumerate() {
            for (mi, mis) in MIS.iter().enumerate() {
                let v = &res.bias[li][b][mi];
                let m = v.len() as f64;
                let mean = v.iter().sum::<f64>() / m;
                let se = if v.len() > 1 {
                    (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (m - 1.0) / m).sqrt()
                } else {
                    f64::NAN
                };
                parts.push(format!("{baseline} MIS {mis}: {mean:.2e} ± {se:.2e}"));
            }
        }
        let smallest = (0..2)
            .flat_map(|b| (0..2).flat_map(move |mi| (0..3).map(move |m| (b, mi, m))))
            .map(|(b, mi, m)| {
                let v = &res.mse[res.index(li, last, b, mi, m, 0)];
                v.iter().sum::<f64>() / v.len() as f64
            })
            .fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "- {light}: bias {} (mean radiance {:.3e}); reference MSE {:.1e} vs smallest MSE {:.1e}",
            parts.join(", "),
            res.mean_reference[li],
            res.reference_error[li],
            smallest
        );
    }
    let _ = writeln!(
        s,
        "\nWall time: reference {:.1} s, renders {:.1} s.",
        res.reference_seconds,
        res.seconds - res.reference_seconds
    );
    s
}

/// The report page's section: per light, the render at the image spp shown large
/// (nearest-neighbour upscaled) with switches for baseline, MIS and method, its signed
/// error with the colour scale, then the tables and the geometry map.
pub fn html(res: &Results, image_spp: usize, tables_md: &str) -> String {
    let mut s = String::from("<h2>The seed's experiment under the seed's conditions</h2>\n");
    let _ = writeln!(
        s,
        "<p>{} spp, box pixel filter, repetition 1 of {}. Switch the sampler's baseline, MIS and the light-sampling method; the error image (signed, blue below and red above the exact box-filtered reference) shares its scale across methods.</p>",
        image_spp, res.reps
    );
    let (w2, h2) = (res.width * 5, res.height * 5);
    for (li, light) in res.lights.iter().enumerate() {
        let _ = writeln!(
            s,
            "<h3>{light} light</h3>\n<form id=\"f-{light}\" onchange=\"seedShow('{light}')\">"
        );
        for (name, options) in [
            ("baseline", &BASELINES[..]),
            ("mis", &MIS[..]),
            ("method", &METHODS[..]),
        ] {
            let _ = write!(
                s,
                "<fieldset style=\"display:inline\"><legend>{name}</legend>"
            );
            for (k, o) in options.iter().enumerate() {
                let checked = if (name == "mis" && *o == "on") || (name != "mis" && k == 0) {
                    " checked"
                } else {
                    ""
                };
                let _ = write!(
                    s,
                    "<label><input type=\"radio\" name=\"{name}\" value=\"{o}\"{checked}>{o}</label> "
                );
            }
            s.push_str("</fieldset>\n");
        }
        let _ = writeln!(
            s,
            "<label><input type=\"checkbox\" name=\"reference\">show the exact reference</label></form>"
        );
        let _ = writeln!(
            s,
            "<figure><img id=\"img-{light}\" src=\"seed_{light}_pbrt-style_mis-on_traditional.png\" width=\"{w2}\" height=\"{h2}\"><figcaption id=\"cap-{light}\"></figcaption></figure>\n<figure><img id=\"err-{light}\" src=\"seed_{light}_pbrt-style_mis-on_traditional_error.png\" width=\"{w2}\" height=\"{h2}\"><figcaption>signed error, scale <span id=\"scale-{light}\"></span></figcaption></figure>"
        );
        let _ = writeln!(
            s,
            "<svg width=\"320\" height=\"44\"><defs><linearGradient id=\"g-{light}\"><stop offset=\"0\" stop-color=\"#0000ff\"/><stop offset=\"0.5\" stop-color=\"#ffffff\"/><stop offset=\"1\" stop-color=\"#ff0000\"/></linearGradient></defs><rect x=\"10\" width=\"300\" height=\"14\" fill=\"url(#g-{light})\" stroke=\"#888\"/><text x=\"10\" y=\"28\" font-size=\"11\">−s</text><text x=\"160\" y=\"28\" font-size=\"11\" text-anchor=\"middle\">0</text><text x=\"310\" y=\"28\" font-size=\"11\" text-anchor=\"end\">+s</text><text x=\"10\" y=\"42\" font-size=\"11\">s = {a:.2e} (pbrt-style), {b:.2e} (fresh)</text></svg>",
            a = res.error_scale[li][0],
            b = res.error_scale[li][1]
        );
        let _ = writeln!(
            s,
            "<script>seedScales['{light}'] = {{'pbrt-style': '{:.2e}', 'fresh': '{:.2e}'}}; seedShow('{light}');</script>",
            res.error_scale[li][0], res.error_scale[li][1]
        );
    }
    s.push_str("<h3>Tables</h3>\n");
    s.push_str(&crate::md_html::to_html(tables_md));
    s.push_str("<h3>Where Basu–Owen wins: the geometry map</h3>\n<img src=\"geometry_map.svg\">\n");
    s
}

/// The page's script for [`html`]'s switches (before the sections that call it).
pub const HTML_SCRIPT: &str = r#"<script>
const seedScales = {};
function seedShow(light) {
  const f = document.getElementById('f-' + light);
  const v = n => f.querySelector('input[name="' + n + '"]:checked').value;
  const stem = 'seed_' + light + '_' + v('baseline') + '_mis-' + v('mis') + '_' + v('method');
  const ref = f.querySelector('input[name="reference"]').checked;
  document.getElementById('img-' + light).src = ref ? 'seed_' + light + '_reference.png' : stem + '.png';
  document.getElementById('cap-' + light).textContent = ref ? 'exact reference (box-filtered)' : v('method') + ', ' + v('baseline') + ', MIS ' + v('mis');
  document.getElementById('err-' + light).src = stem + '_error.png';
  const s = document.getElementById('scale-' + light);
  if (seedScales[light]) s.textContent = '±' + seedScales[light][v('baseline')];
}
</script>
"#;
