//! A minimal SVG writer: point plots in the triangle and the square, and log-log plots.

use std::fmt::Write as _;

pub struct Svg {
    width: f64,
    height: f64,
    body: String,
}

impl Svg {
    pub fn new(width: f64, height: f64) -> Self {
        let mut s = Self {
            width,
            height,
            body: String::new(),
        };
        s.rect(0.0, 0.0, width, height, "white", "none");
        s
    }

    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: &str, stroke: &str) {
        let _ = writeln!(
            self.body,
            r#"<rect x="{x:.2}" y="{y:.2}" width="{w:.2}" height="{h:.2}" fill="{fill}" stroke="{stroke}"/>"#
        );
    }

    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], stroke: &str, width: f64) {
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="{stroke}" stroke-width="{width}"/>"#,
            a[0], a[1], b[0], b[1]
        );
    }

    pub fn polygon(&mut self, pts: &[[f64; 2]], fill: &str, stroke: &str, width: f64) {
        let mut p = String::new();
        for q in pts {
            let _ = write!(p, "{:.2},{:.2} ", q[0], q[1]);
        }
        let _ = writeln!(
            self.body,
            r#"<polygon points="{p}" fill="{fill}" stroke="{stroke}" stroke-width="{width}"/>"#
        );
    }

    pub fn polyline(&mut self, pts: &[[f64; 2]], stroke: &str, width: f64, dash: Option<&str>) {
        let mut p = String::new();
        for q in pts {
            let _ = write!(p, "{:.2},{:.2} ", q[0], q[1]);
        }
        let dash = dash
            .map(|d| format!(r#" stroke-dasharray="{d}""#))
            .unwrap_or_default();
        let _ = writeln!(
            self.body,
            r#"<polyline points="{p}" fill="none" stroke="{stroke}" stroke-width="{width}"{dash}/>"#
        );
    }

    pub fn circle(&mut self, c: [f64; 2], r: f64, fill: &str) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{r}" fill="{fill}"/>"#,
            c[0], c[1]
        );
    }

    pub fn text(&mut self, at: [f64; 2], size: f64, anchor: &str, text: &str) {
        let text = text
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        let _ = writeln!(
            self.body,
            r#"<text x="{:.2}" y="{:.2}" font-family="sans-serif" font-size="{size}" text-anchor="{anchor}">{text}</text>"#,
            at[0], at[1]
        );
    }

    pub fn finish(self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }
}

/// Where barycentric `(b0, b1, b2)` is drawn: an equilateral triangle with `A` at the
/// bottom right, `B` at the top, `C` at the bottom left, inside a `size`-wide figure.
pub fn triangle_xy(b: [f64; 3], size: f64, margin: f64) -> [f64; 2] {
    let side = size - 2.0 * margin;
    let h = side * 3f64.sqrt() / 2.0;
    let top = margin + (size - 2.0 * margin - h) / 2.0;
    // A = (1, 0), B = (1/2, √3/2), C = (0, 0) in the plane; y grows downwards in SVG.
    let x = b[0] + 0.5 * b[1];
    let y = b[1];
    [margin + x * side, top + h - y * h]
}

/// A figure of points in the triangle, with the level-`grid_level` Basu–Owen cell
/// edges drawn faintly (0 for none).
pub fn triangle_points(title: &str, points: &[[f64; 3]], grid_level: u32) -> String {
    let size = 360.0;
    let margin = 20.0;
    let mut s = Svg::new(size, size + 10.0);
    let corners =
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|b| triangle_xy(b, size, margin));
    if grid_level > 0 {
        // Level-k cells are cut by the lines b_i = j / 2^k.
        let m = 1u32 << grid_level;
        for j in 1..m {
            let t = f64::from(j) / f64::from(m);
            for i in 0..3 {
                let (k1, k2) = ((i + 1) % 3, (i + 2) % 3);
                let mut p = [0.0; 3];
                let mut q = [0.0; 3];
                p[i] = t;
                p[k1] = 1.0 - t;
                q[i] = t;
                q[k2] = 1.0 - t;
                s.line(
                    triangle_xy(p, size, margin),
                    triangle_xy(q, size, margin),
                    "#ddd",
                    0.7,
                );
            }
        }
    }
    s.polygon(&corners, "none", "black", 1.0);
    for p in points {
        s.circle(triangle_xy(*p, size, margin), 3.0, "#c0392b");
    }
    s.text([size / 2.0, size + 4.0], 12.0, "middle", title);
    s.finish()
}

/// A figure of 2-D samples in the unit square (u0 right, u1 up).
pub fn square_points(title: &str, points: &[[f64; 2]]) -> String {
    let size = 360.0;
    let margin = 20.0;
    let side = size - 2.0 * margin;
    let mut s = Svg::new(size, size + 10.0);
    for j in 1..8 {
        let t = margin + side * f64::from(j) / 8.0;
        s.line([t, margin], [t, margin + side], "#eee", 0.7);
        s.line([margin, t], [margin + side, t], "#eee", 0.7);
    }
    s.rect(margin, margin, side, side, "none", "black");
    for p in points {
        s.circle(
            [margin + p[0] * side, margin + (1.0 - p[1]) * side],
            3.0,
            "#2c3e50",
        );
    }
    s.text([size / 2.0, size + 4.0], 12.0, "middle", title);
    s.finish()
}

/// One curve of a log-log plot.
pub struct Series {
    pub name: String,
    pub points: Vec<[f64; 2]>,
}

const PALETTE: &[&str] = &[
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf", "#000000", "#aec7e8",
];
const DASHES: &[Option<&str>] = &[None, Some("6,3"), Some("2,2"), Some("8,3,2,3")];

/// A log-log plot (base-10 axes, decade grid) with a legend on the right.
pub fn loglog(title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> String {
    let (w, h) = (900.0, 520.0);
    let (left, right, top, bottom) = (70.0, 330.0, 30.0, 50.0);
    let pw = w - left - right;
    let ph = h - top - bottom;
    let finite = |v: f64| v.is_finite() && v > 0.0;
    let xs = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p[0]))
        .filter(|&v| finite(v));
    let ys = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p[1]))
        .filter(|&v| finite(v));
    let (xmin, xmax) = bounds(xs);
    let (ymin, ymax) = bounds(ys);
    let (x0, x1) = (
        xmin.log10().floor(),
        xmax.log10().ceil().max(xmin.log10().floor() + 1.0),
    );
    let (y0, y1) = (
        ymin.log10().floor(),
        ymax.log10().ceil().max(ymin.log10().floor() + 1.0),
    );
    let px = |x: f64| left + (x.log10() - x0) / (x1 - x0) * pw;
    let py = |y: f64| top + (y1 - y.log10()) / (y1 - y0) * ph;
    let mut s = Svg::new(w, h);
    s.text([left + pw / 2.0, 18.0], 14.0, "middle", title);
    let mut d = x0;
    while d <= x1 + 1e-9 {
        let x = left + (d - x0) / (x1 - x0) * pw;
        s.line([x, top], [x, top + ph], "#ddd", 1.0);
        s.text([x, top + ph + 16.0], 11.0, "middle", &format!("1e{d}"));
        d += 1.0;
    }
    let mut d = y0;
    while d <= y1 + 1e-9 {
        let y = top + (y1 - d) / (y1 - y0) * ph;
        s.line([left, y], [left + pw, y], "#ddd", 1.0);
        s.text([left - 6.0, y + 4.0], 11.0, "end", &format!("1e{d}"));
        d += 1.0;
    }
    s.rect(left, top, pw, ph, "none", "black");
    s.text([left + pw / 2.0, h - 12.0], 12.0, "middle", xlabel);
    s.text([left, top - 6.0], 12.0, "start", ylabel);
    for (i, ser) in series.iter().enumerate() {
        let color = PALETTE[i % PALETTE.len()];
        let dash = DASHES[(i / PALETTE.len()) % DASHES.len()];
        let pts: Vec<[f64; 2]> = ser
            .points
            .iter()
            .filter(|p| finite(p[0]) && finite(p[1]))
            .map(|p| [px(p[0]), py(p[1])])
            .collect();
        s.polyline(&pts, color, 1.6, dash);
        for p in &pts {
            s.circle(*p, 2.2, color);
        }
        let ly = top + 10.0 + 15.0 * i as f64;
        let lx = left + pw + 12.0;
        s.polyline(&[[lx, ly - 4.0], [lx + 24.0, ly - 4.0]], color, 2.0, dash);
        s.text([lx + 30.0, ly], 11.0, "start", &ser.name);
    }
    s.finish()
}

fn bounds(v: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = v.fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    if lo.is_finite() && hi > 0.0 {
        (lo, hi)
    } else {
        (1.0, 10.0)
    }
}
