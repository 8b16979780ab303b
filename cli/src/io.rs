//! Line-oriented input and exact decimal input/output shared by the subcommands.

use crate::args::shown;
use std::io::{BufRead, BufWriter, Write};

/// Why a command failed after its command line was accepted.
#[derive(Debug)]
pub enum Failure {
    /// A bad input (a stdin line, the OBJ file, ...): the message names it; status 1.
    Input(String),
    /// Writing standard output failed: quiet status 0 for a closed pipe (the reader
    /// has gone, as for `yes | head`), one line naming the output and status 1 otherwise.
    Output(std::io::Error),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Output(e)
    }
}

/// A failure of one input line: its problem, or a failed write of its output.
#[derive(Debug)]
pub enum LineFail {
    Bad(String),
    Write(std::io::Error),
}

impl From<String> for LineFail {
    fn from(message: String) -> Self {
        LineFail::Bad(message)
    }
}

impl From<std::io::Error> for LineFail {
    fn from(e: std::io::Error) -> Self {
        LineFail::Write(e)
    }
}

/// Buffered standard output. Nothing in the tool writes to stdout any other way (no
/// `print!`, which panics when the write fails).
pub fn stdout() -> BufWriter<std::io::StdoutLock<'static>> {
    BufWriter::with_capacity(1 << 16, std::io::stdout().lock())
}

/// Writes `text` and a newline to stdout (the usage texts).
pub fn print_text(text: &str) -> Result<(), Failure> {
    let mut out = stdout();
    writeln!(out, "{text}")?;
    out.flush()?;
    Ok(())
}

/// An io error's description without Rust's ` (os error N)` suffix:
/// `No space left on device`.
pub fn describe(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" (os error ") {
        Some(at) if text.ends_with(')') => text[..at].to_string(),
        _ => text,
    }
}

/// Writes one line to stderr; a failure to do so is ignored (there is nowhere left to
/// report it), so this never panics as `eprintln!` would.
pub fn eprint_line(message: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{message}");
}

/// How the tool names its standard input in an error: `trisample: <stdin>: line N: ...`.
pub const STDIN: &str = "<stdin>";

/// Run `per_line` over every stdin line (1-based numbers), writing its output to stdout.
/// Stops at the first error. A bad line is reported as `<stdin>: line N: problem`, after
/// the output of the lines before it has been written; a failed write is an output
/// failure, which names no line.
pub fn for_each_line(
    mut per_line: impl FnMut(&str, &mut dyn Write) -> Result<(), LineFail>,
) -> Result<(), Failure> {
    let stdin = std::io::stdin().lock();
    let mut out = stdout();
    for (i, line) in stdin.lines().enumerate() {
        let result = match line {
            Ok(line) => per_line(line.trim(), &mut out),
            Err(e) => Err(LineFail::Bad(format!(
                "cannot read input: {}",
                describe(&e)
            ))),
        };
        match result {
            Ok(()) => {}
            Err(LineFail::Write(e)) => return Err(Failure::Output(e)),
            Err(LineFail::Bad(message)) => {
                // Had the earlier output not been buffered, its failure would have come
                // first: deliver it before the input error.
                out.flush()?;
                return Err(Failure::Input(format!(
                    "{STDIN}: line {}: {message}",
                    i + 1
                )));
            }
        }
    }
    out.flush()?;
    Ok(())
}

/// The `n` values of an input line: the line is those `n` whitespace-separated fields,
/// or `set index` (two integers) and them, as `trisample points` prints its points (so
/// its output pipes into `map`: the values are the line's last `n` fields).
pub fn fields(line: &str, n: usize) -> Result<Vec<&str>, String> {
    let f: Vec<&str> = line.split_whitespace().collect();
    if f.len() == n {
        Ok(f)
    } else if f.len() == n + 2 {
        crate::args::parse_u32(f[0], "a set number")?;
        crate::args::parse_u32(f[1], "an index")?;
        Ok(f[2..].to_vec())
    } else if f.is_empty() {
        Err(format!("empty line, expected {n} value(s)"))
    } else {
        Err(format!(
            "expected {n} value(s), or `set index` and {n} (as `trisample points` prints), \
             found {} fields",
            f.len()
        ))
    }
}

/// The exact decimal expansion of `raw / 2^32` (at most 32 fractional digits, trailing
/// zeros removed; `0` for zero).
pub fn exact_decimal_u0f32(raw: u32) -> String {
    // raw / 2^32 = raw · 5^32 / 10^32, an integer numerator below 10^32.
    let numerator = u128::from(raw) * 5u128.pow(32);
    if numerator == 0 {
        return "0".into();
    }
    let digits = format!("{numerator:032}");
    format!("0.{}", digits.trim_end_matches('0'))
}

/// Maximum fractional digits accepted by [`parse_unit_decimal`]: an exact 0.32 value has
/// at most 32, and `10^32 · 2^16` still fits the u128 arithmetic of [`round_to_u0f32`].
pub const MAX_FRACTION_DIGITS: usize = 32;

/// A decimal in `[0, 1]` as an exact fraction `numerator / 10^MAX_FRACTION_DIGITS`.
pub fn parse_unit_decimal(field: &str) -> Result<u128, String> {
    let bad = || format!("{} is not a decimal number in [0, 1]", shown(field));
    let (int, frac) = field.split_once('.').unwrap_or((field, ""));
    if int.is_empty() && frac.is_empty()
        || !int.bytes().all(|b| b.is_ascii_digit())
        || !frac.bytes().all(|b| b.is_ascii_digit())
    {
        return Err(bad());
    }
    if frac.len() > MAX_FRACTION_DIGITS {
        return Err(format!(
            "{} has more than {MAX_FRACTION_DIGITS} fractional digits",
            shown(field)
        ));
    }
    let int_digits = int.trim_start_matches('0');
    let int: u128 = if int_digits.is_empty() {
        0
    } else {
        int_digits.parse().unwrap_or(u128::MAX)
    };
    let scale = 10u128.pow(MAX_FRACTION_DIGITS as u32);
    let frac_value: u128 = if frac.is_empty() {
        0
    } else {
        frac.parse::<u128>().map_err(|_| bad())?
            * 10u128.pow((MAX_FRACTION_DIGITS - frac.len()) as u32)
    };
    if int > 1 || (int == 1 && frac_value > 0) {
        return Err(format!("{} is greater than 1", shown(field)));
    }
    Ok(int * scale + frac_value)
}

/// An exact fraction `numerator / 10^MAX_FRACTION_DIGITS` in `[0, 1)` rounded to the
/// nearest 0.32 raw value (ties to even); `None` if it rounds to 1.
pub fn round_to_u0f32(numerator: u128) -> Option<u32> {
    let scale = 10u128.pow(MAX_FRACTION_DIGITS as u32);
    // numerator · 2^32 / scale without overflow: split off the integer part first.
    let (q, r) = (numerator / scale, numerator % scale);
    let high = q << 32;
    // r < 10^32 < 2^107: r · 2^32 would overflow u128, so do it in two 16-bit steps.
    let r16 = r * (1 << 16);
    let (q1, r1) = (r16 / scale, r16 % scale);
    let r32 = r1 * (1 << 16);
    let (q2, rem) = (r32 / scale, r32 % scale);
    let mut value = high + (q1 << 16) + q2;
    if rem * 2 > scale || (rem * 2 == scale && value & 1 == 1) {
        value += 1;
    }
    u32::try_from(value).ok()
}

/// A line `b0 b1 b2` of decimals to a [`trisample::Barycentric`].
///
/// The three decimals must add up to exactly 1 (checked exactly, in decimal). `b0` and
/// `b1` are rounded to the nearest 0.32 value and `b2` is `1 - b0 - b1` in fixed point,
/// so the point sums to one exactly.
pub fn parse_barycentric_line(line: &str) -> Result<trisample::Barycentric, String> {
    let f = fields(line, 3)?;
    let b: Vec<u128> = f
        .iter()
        .map(|s| parse_unit_decimal(s))
        .collect::<Result<_, _>>()?;
    let one = 10u128.pow(MAX_FRACTION_DIGITS as u32);
    if b[0] + b[1] + b[2] != one {
        return Err("b0 + b1 + b2 is not exactly 1".into());
    }
    let vertex = || {
        "the point is a vertex of the triangle (a coordinate is 1), which 0.32 fixed point cannot hold".to_string()
    };
    let b0 = round_to_u0f32(b[0]).ok_or_else(vertex)?;
    let b1 = round_to_u0f32(b[1]).ok_or_else(vertex)?;
    let b2 = (u64::from(b0) + u64::from(b1)).wrapping_neg() as u32;
    trisample::Barycentric::from_bits(b0, b1, b2).ok_or_else(|| {
        "after rounding to 0.32 fixed point the point is a vertex or outside the triangle"
            .to_string()
    })
}
