//! The summary tables (Markdown, printed and written to `summary.md`), the full tables
//! (`report.md`, CSV) and an `index.html` that shows everything together.

use crate::convergence::{self, Integrand};
use crate::discrepancy;
use crate::figures::Figure;
use crate::render;
use std::fmt::Write as _;
use std::path::Path;

pub struct All<'a> {
    pub quick: bool,
    pub threads: usize,
    pub figures: &'a [Figure],
    pub render: &'a render::Results,
    pub convergence: &'a convergence::Table,
    pub integrands: &'a [Integrand],
    pub discrepancy: &'a discrepancy::Table,
    pub spherical: Option<&'a convergence::Table>,
    /// The seed's conditions section (HTML) and its Markdown (tables and the map).
    pub seed_html: &'a str,
    pub seed_md: &'a str,
    pub seconds: f64,
}

fn e(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2e}")
    } else {
        "—".into()
    }
}

/// The summary as Markdown.
pub fn summary(a: &All) -> String {
    let mut s = String::new();
    let r = a.render;
    let _ = writeln!(
        s,
        "### Render: MSE against the exact reference ({}x{} px, mean of {} repetition{}; in brackets MSE(a)/MSE(x), above 1 = less error than (a))\n",
        r.width,
        r.height,
        r.reps,
        if r.reps == 1 { "" } else { "s" }
    );
    let mut head = "| light | spp |".to_string();
    let mut rule = "|---|---:|".to_string();
    for m in &r.methods {
        let _ = write!(head, " ({}) {} |", m.key, m.label);
        rule.push_str("---:|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    let baseline = r
        .methods
        .iter()
        .find(|m| m.key == "a")
        .and_then(|m| m.cells.as_ref());
    for (li, light) in r.lights.iter().enumerate() {
        for (si, spp) in r.spps.iter().enumerate() {
            let base = baseline.map(|c| c[li][si].mean());
            let _ = write!(s, "| {light} | {spp} |");
            for m in &r.methods {
                match &m.cells {
                    Some(c) => {
                        let v = c[li][si].mean();
                        let ratio = base.map_or("—".to_string(), |b| format!("{:.2}", b / v));
                        let _ = write!(s, " {} ({ratio}) |", e(v));
                    }
                    None => s.push_str(" not in library |"),
                }
            }
            s.push('\n');
        }
    }
    for (li, light) in r.lights.iter().enumerate() {
        if let Some((check, se)) = r.reference_check[li] {
            let _ = writeln!(
                s,
                "\nReference check ({light} light): independent random sampling's squared error at {} spp is {check:.3} ± {se:.3} times what its own per-pixel variance predicts (1 when the reference is exact).",
                r.spps.last().copied().unwrap_or(0)
            );
        }
    }

    // Where the error is: the same MSE split by region, at 16 spp (or the nearest).
    let si = r.spps.iter().position(|&n| n == 16).unwrap_or(0);
    let _ = writeln!(
        s,
        "\n### Render by region at {} spp: MSE over the region's pixels (in brackets MSE(a)/MSE(x))\n",
        r.spps[si]
    );
    let mut head = "| light | region (pixels) |".to_string();
    let mut rule = "|---|---|".to_string();
    for m in r.methods.iter().filter(|m| m.cells.is_some()) {
        let _ = write!(head, " ({}) |", m.key);
        rule.push_str("---:|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    for (li, light) in r.lights.iter().enumerate() {
        for (g, region) in render::REGIONS.iter().enumerate() {
            let count = r.region_pixels[li][g];
            if count == 0 || *region == "umbra" {
                continue;
            }
            let base = baseline.map(|c| c[li][si].region_mean(g));
            let _ = write!(s, "| {light} | {region} ({count}) |");
            for m in &r.methods {
                if let Some(c) = &m.cells {
                    let v = c[li][si].region_mean(g);
                    let ratio = base.map_or("—".to_string(), |b| format!("{:.2}", b / v));
                    let _ = write!(s, " {} ({ratio}) |", e(v));
                }
            }
            s.push('\n');
        }
    }

    let c = a.convergence;
    let nmax = c.ns.last().copied().unwrap_or(0);
    let pick = if c.ns.contains(&16) { 16 } else { c.ns[0] };
    let jpick = c.ns.iter().position(|&n| n == pick).unwrap_or(0);
    let _ = writeln!(
        s,
        "\n### Convergence: RMSE over {} randomizations, `N={pick} · N={nmax} · slope` (least squares over N = {}..{nmax})\n",
        c.reps, c.ns[0]
    );
    let mut head = "| mapping / generator |".to_string();
    let mut rule = "|---|".to_string();
    for name in &c.integrals {
        let _ = write!(head, " {name} |");
        rule.push_str("---:|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    for (ei, label) in c.labels.iter().enumerate() {
        let _ = write!(s, "| {label} |");
        for k in 0..c.integrals.len() {
            let row = &c.rmse[ei][k];
            let _ = write!(
                s,
                " {} · {} · {:+.2} |",
                e(row[jpick]),
                e(*row.last().unwrap_or(&f64::NAN)),
                c.slope(ei, k)
            );
        }
        s.push('\n');
    }

    let d = a.discrepancy;
    let _ = writeln!(
        s,
        "\n### Discrepancy: max over anchored parallelograms (K = {}), mean of {} randomizations\n",
        discrepancy::K,
        d.reps
    );
    let mut head = "| mapping / generator |".to_string();
    let mut rule = "|---|".to_string();
    for n in &d.ns {
        let _ = write!(head, " N={n} |");
        rule.push_str("---:|");
    }
    let _ = writeln!(s, "{head} slope |\n{rule}---:|");
    for (label, row) in d.labels.iter().zip(&d.mean) {
        let _ = write!(s, "| {label} |");
        for v in row {
            let _ = write!(s, " {v:.4} |");
        }
        let _ = writeln!(s, " {:+.2} |", convergence::fit_slope(&d.ns, row));
    }

    let _ = writeln!(
        s,
        "\n### Spherical triangle: `∫ cos θ dω` over the light seen from the receiver, RMSE `N={pick} · N={nmax} · slope`\n"
    );
    let _ = writeln!(s, "| sampler | light | shadowed |\n|---|---:|---:|");
    if let Some(t) = a.spherical {
        for (ei, label) in t.labels.iter().enumerate() {
            let _ = write!(s, "| solid angle: {label} |");
            for k in 0..2 {
                let row = &t.rmse[ei][k];
                let _ = write!(
                    s,
                    " {} · {} · {:+.2} |",
                    e(row[jpick]),
                    e(*row.last().unwrap_or(&f64::NAN)),
                    t.slope(ei, k)
                );
            }
            s.push('\n');
        }
    } else {
        let _ = writeln!(
            s,
            "| solid angle: (no spherical sampler in the library yet) | — | — |"
        );
    }
    // The same two integrals by area sampling (the render's methods), from the
    // convergence study.
    let in_render = |label: &str| {
        render::RENDER_METHODS
            .iter()
            .any(|(_, m, g)| label == format!("{m} / {g}"))
    };
    let kl = c.integrals.iter().position(|n| *n == "light");
    let ks = c.integrals.iter().position(|n| *n == "shadowed");
    if let (Some(kl), Some(ks)) = (kl, ks) {
        for (ei, label) in c.labels.iter().enumerate().filter(|(_, l)| in_render(l)) {
            let _ = write!(s, "| area: {label} |");
            for k in [kl, ks] {
                let row = &c.rmse[ei][k];
                let _ = write!(
                    s,
                    " {} · {} · {:+.2} |",
                    e(row[jpick]),
                    e(*row.last().unwrap_or(&f64::NAN)),
                    c.slope(ei, k)
                );
            }
            s.push('\n');
        }
    }
    let _ = writeln!(
        s,
        "\nTimes: render {:.1} s, convergence {:.1} s, discrepancy {:.1} s, spherical {:.1} s; total {:.1} s on {} threads{}.",
        r.seconds,
        c.seconds,
        d.seconds,
        a.spherical.map_or(0.0, |t| t.seconds),
        a.seconds,
        a.threads,
        if a.quick { " (--quick)" } else { "" }
    );
    s
}

/// Exact values of the integrands and how they were obtained.
pub fn exact_values(integrands: &[Integrand]) -> String {
    let mut s = String::from(
        "| integrand | definition | exact mean | how | quadrature check |\n|---|---|---:|---|---:|\n",
    );
    for i in integrands {
        let check = i.check.map_or("—".to_string(), |q| {
            format!("{q:.15} (diff {:.1e})", q - i.exact)
        });
        let _ = writeln!(
            s,
            "| {} | {} | {:.15} | {} | {check} |",
            i.name, i.about, i.exact, i.exact_how
        );
    }
    s
}

/// Every number of every table, for the record.
pub fn write_all(a: &All, out: &Path, summary_md: &str) -> std::io::Result<()> {
    std::fs::write(out.join("summary.md"), summary_md)?;
    let mut full = String::from("# trisample report: full tables\n\n");
    let _ = writeln!(
        full,
        "## What is compared\n\n{}",
        crate::methods::describe()
    );
    let _ = writeln!(full, "## Exact values\n\n{}", exact_values(a.integrands));
    for (t, title) in [
        (Some(a.convergence), "Convergence (RMSE)"),
        (a.spherical, "Spherical (RMSE)"),
    ] {
        let Some(t) = t else { continue };
        let _ = writeln!(full, "## {title}, {} randomizations\n", t.reps);
        for (k, name) in t.integrals.iter().enumerate() {
            let _ = writeln!(full, "### {name}\n");
            let mut head = "| method |".to_string();
            let mut rule = "|---|".to_string();
            for n in &t.ns {
                let _ = write!(head, " {n} |");
                rule.push_str("---:|");
            }
            let _ = writeln!(full, "{head} slope |\n{rule}---:|");
            for (ei, label) in t.labels.iter().enumerate() {
                let _ = write!(full, "| {label} |");
                for v in &t.rmse[ei][k] {
                    let _ = write!(full, " {} |", e(*v));
                }
                let _ = writeln!(full, " {:+.3} |", t.slope(ei, k));
            }
            full.push('\n');
        }
    }
    let r = a.render;
    let _ = writeln!(
        full,
        "## Render, every repetition (MSE)\n\n| method | light | spp | MSE per repetition | mean |\n|---|---|---:|---|---:|"
    );
    for m in &r.methods {
        let Some(cells) = &m.cells else { continue };
        for (li, light) in r.lights.iter().enumerate() {
            for (si, spp) in r.spps.iter().enumerate() {
                let reps: Vec<String> = cells[li][si].mse.iter().map(|v| e(*v)).collect();
                let _ = writeln!(
                    full,
                    "| ({}) {} | {light} | {spp} | {} | {} |",
                    m.key,
                    m.label,
                    reps.join(", "),
                    e(cells[li][si].mean())
                );
            }
        }
    }
    let _ = writeln!(full, "\n## The seed's conditions\n\n{}", a.seed_md);
    let _ = writeln!(full, "\n## Summary\n\n{summary_md}");
    let missing: Vec<String> = a
        .figures
        .iter()
        .filter_map(|f| f.missing.as_ref().map(|m| format!("- {}: {m}", f.file)))
        .collect();
    if !missing.is_empty() {
        let _ = writeln!(full, "## Figures not drawn\n\n{}\n", missing.join("\n"));
    }
    std::fs::write(out.join("report.md"), &full)?;

    let mut csv = String::from("study,method,integral,n,rmse\n");
    for (t, study) in [
        (Some(a.convergence), "convergence"),
        (a.spherical, "spherical"),
    ] {
        let Some(t) = t else { continue };
        for (ei, label) in t.labels.iter().enumerate() {
            for (k, name) in t.integrals.iter().enumerate() {
                for (j, n) in t.ns.iter().enumerate() {
                    let _ = writeln!(csv, "{study},{label},{name},{n},{:e}", t.rmse[ei][k][j]);
                }
            }
        }
    }
    for (label, row) in a.discrepancy.labels.iter().zip(&a.discrepancy.mean) {
        for (n, v) in a.discrepancy.ns.iter().zip(row) {
            let _ = writeln!(csv, "discrepancy,{label},parallelograms,{n},{v:e}");
        }
    }
    std::fs::write(out.join("tables.csv"), csv)?;

    let mut html = String::from(
        "<!doctype html><meta charset=\"utf-8\"><title>trisample report</title>\n<style>body{font-family:sans-serif;max-width:1400px;margin:auto}img{image-rendering:pixelated;margin:2px}figure{display:inline-block;margin:4px}pre{font-size:12px}",
    );
    html.push_str(crate::md_html::STYLE);
    html.push_str("</style>\n<h1>trisample report</h1>\n");
    html.push_str(crate::seed_output::HTML_SCRIPT);
    html.push_str(a.seed_html);
    html.push_str("<h2>Figures</h2>\n");
    for f in a.figures {
        match &f.missing {
            None => {
                let _ = writeln!(
                    html,
                    "<figure><img src=\"{}\" width=\"300\"></figure>",
                    f.file
                );
            }
            Some(why) => {
                let _ = writeln!(
                    html,
                    "<p>{}: not drawn ({})</p>",
                    f.title,
                    why.replace('<', "&lt;")
                );
            }
        }
    }
    let r = a.render;
    for light in &r.lights {
        let _ = writeln!(html, "<h2>Render, {light} light</h2>");
        let _ = writeln!(
            html,
            "<figure><img src=\"render_{light}_reference.png\" width=\"{}\"><figcaption>exact reference</figcaption></figure>",
            r.width * 2
        );
        for spp in &r.spps {
            html.push_str("<div>");
            for m in r.methods.iter().filter(|m| m.cells.is_some()) {
                let stem = format!("render_{light}_{spp}spp_{}", m.key);
                let _ = writeln!(
                    html,
                    "<figure><img src=\"{stem}.png\" width=\"{w}\"><img src=\"{stem}_error.png\" width=\"{w}\"><figcaption>({}) {} {spp} spp, image and |error|</figcaption></figure>",
                    m.key,
                    m.label,
                    w = r.width
                );
            }
            html.push_str("</div>\n");
        }
    }
    html.push_str("<h2>Plots</h2>\n");
    for name in &a.convergence.integrals {
        let _ = writeln!(html, "<img src=\"convergence_{name}.svg\" width=\"900\">");
    }
    if let Some(t) = a.spherical {
        for name in &t.integrals {
            let _ = writeln!(html, "<img src=\"spherical_{name}.svg\" width=\"900\">");
        }
    }
    html.push_str("<img src=\"discrepancy.svg\" width=\"900\">\n<h2>Tables</h2>\n");
    html.push_str(&crate::md_html::to_html(&full));
    std::fs::write(out.join("index.html"), html)
}
