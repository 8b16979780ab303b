//! The report's PNG writers: linear radiance as 8-bit grey, signed errors in a
//! blue–white–red scale, and the encoder under both.

use std::path::Path;

/// Linear radiance to an 8-bit grey PNG (exposure, clamp, sRGB-like 1/2.2 gamma).
pub fn write_png(
    path: &Path,
    w: usize,
    h: usize,
    values: &[f64],
    exposure: f64,
) -> std::io::Result<()> {
    let data: Vec<u8> = values
        .iter()
        .map(|&v| ((v * exposure).clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0 + 0.5) as u8)
        .collect();
    encode_png(path, w, h, png::ColorType::Grayscale, &data)
}

/// A method's render as `{stem}.png` and its signed error against `reference` as
/// `{stem}_error.png` (both experiments' image switchers show the pair).
pub fn write_render_and_error(
    dir: &Path,
    stem: &str,
    (w, h): (usize, usize),
    (img, reference): (&[f64], &[f64]),
    (exposure, scale): (f64, f64),
) -> std::io::Result<()> {
    write_png(&dir.join(format!("{stem}.png")), w, h, img, exposure)?;
    let err: Vec<f64> = img.iter().zip(reference).map(|(a, b)| a - b).collect();
    write_signed_png(&dir.join(format!("{stem}_error.png")), w, h, &err, scale)
}

/// Signed values to RGB: blue below zero, white at zero, red above, saturating at
/// `±scale`.
pub fn write_signed_png(
    path: &Path,
    w: usize,
    h: usize,
    values: &[f64],
    scale: f64,
) -> std::io::Result<()> {
    let data: Vec<u8> = values
        .iter()
        .flat_map(|&v| {
            let t = (v / scale).clamp(-1.0, 1.0);
            let fade = (255.0 * (1.0 - t.abs())) as u8;
            if t >= 0.0 {
                [255, fade, fade]
            } else {
                [fade, fade, 255]
            }
        })
        .collect();
    encode_png(path, w, h, png::ColorType::Rgb, &data)
}

/// 8-bit pixels (`color`'s channels, row by row) to a PNG file.
fn encode_png(
    path: &Path,
    w: usize,
    h: usize,
    color: png::ColorType,
    data: &[u8],
) -> std::io::Result<()> {
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut enc = png::Encoder::new(file, w as u32, h as u32);
    enc.set_color(color);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().map_err(std::io::Error::other)?;
    writer
        .write_image_data(data)
        .map_err(std::io::Error::other)?;
    writer.finish().map_err(std::io::Error::other)
}
