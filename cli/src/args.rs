//! The command line (through `lexopt`) and the one grammar of every number the tool
//! reads, on its command line and on its input lines alike.
//!
//! **Integers** (samples `u`, `u0 u1`; `--count`, `--sets`, `--seed`, `--pixel X,Y`;
//! the `set index` of an input line): either
//! - decimal: ASCII digits only, no sign and no leading zero (`0`, `5`, `4294967295`;
//!   not `+5`, `-0`, `05`, `5.0`, `5e0`): a leading zero is refused because other
//!   tools read `010` as octal 8, and a sign because a sample has none; or
//! - hex: `0x` or `0X` and one or more hex digits, case-insensitive, zero padding
//!   allowed (`0x80000000`, `0XFFFFFFFF`, `0x0000ffff`; not `0x`, `-0x1`, `0x_1`).
//!
//! A sample is at most `4294967295` (`0xffffffff`); each option states its own range.
//!
//! **Floats** (`--tri`, the `x y z` lines of `invert spherical*`): Rust's `f32`
//! syntax (`1`, `-0.5`, `+2.5e-3`); a value must be finite, and a number whose
//! magnitude rounds beyond `f32::MAX` (`1e39`) is reported as out of the `f32` range,
//! not as `inf`.
//!
//! The usage texts state the grammar in `numbers_help.txt`.
//!
//! Every error quotes its token through [`shown`], which cuts it to [`SHOWN_CHARS`]
//! characters, so a 100,000-digit line is never echoed whole.

use crate::io::Failure;
use lexopt::Arg;

/// The most characters of a token an error message repeats.
pub const SHOWN_CHARS: usize = 40;

/// `token` in backticks for an error message: whole when short, else its first
/// [`SHOWN_CHARS`] characters, `…` and its length (`` `1234…` (100000 characters) ``).
pub fn shown(token: &str) -> String {
    match token.char_indices().nth(SHOWN_CHARS) {
        None => format!("`{token}`"),
        Some((cut, _)) => format!(
            "`{}…` ({} characters)",
            &token[..cut],
            token.chars().count()
        ),
    }
}

/// Why a token is not an integer of the grammar.
enum IntProblem {
    Sign,
    LeadingZero,
    OutOfRange,
    NotInteger,
}

fn parse_int(token: &str, max: u64) -> Result<u64, IntProblem> {
    if token.starts_with(['+', '-']) {
        return Err(IntProblem::Sign);
    }
    let (digits, radix) = match token.strip_prefix("0x").or(token.strip_prefix("0X")) {
        Some(hex) => (hex, 16),
        None => (token, 10),
    };
    if digits.is_empty() || !digits.chars().all(|c| c.is_digit(radix)) {
        return Err(IntProblem::NotInteger);
    }
    if radix == 10 && digits.len() > 1 && digits.starts_with('0') {
        return Err(IntProblem::LeadingZero);
    }
    // Digit by digit with overflow checks: a 100,000-digit token stops at the first
    // digit past the range.
    let mut value: u64 = 0;
    for c in digits.chars() {
        let d = u64::from(c.to_digit(radix).unwrap_or(0));
        value = value
            .checked_mul(u64::from(radix))
            .and_then(|v| v.checked_add(d))
            .filter(|&v| v <= max)
            .ok_or(IntProblem::OutOfRange)?;
    }
    Ok(value)
}

/// An integer of the grammar in `0..=max`; the error names `token` and says it is not
/// `what` (`a sample`, `a valid --count`).
pub fn parse_uint(token: &str, max: u64, what: &str) -> Result<u64, String> {
    parse_int(token, max).map_err(|problem| {
        let reason = match problem {
            IntProblem::Sign => "it has a sign".to_string(),
            IntProblem::LeadingZero => format!(
                "it has a leading zero (write {})",
                shown(token.trim_start_matches('0')).replace("``", "`0`")
            ),
            IntProblem::OutOfRange => "out of range".to_string(),
            IntProblem::NotInteger => "not an integer".to_string(),
        };
        format!(
            "{} is not {what}: {reason}; expected decimal 0..={max} or hex 0x0..={max:#x}",
            shown(token)
        )
    })
}

/// A sample (a `u32`: the raw bits of a 0.32 value).
pub fn parse_sample(token: &str) -> Result<u32, String> {
    parse_u32(token, "a sample")
}

/// A `u32` of the grammar; the error says it is not `what`.
pub fn parse_u32(token: &str, what: &str) -> Result<u32, String> {
    parse_uint(token, u64::from(u32::MAX), what).map(|v| v as u32) // at most u32::MAX
}

/// An `f32`: finite and within the `f32` range. The error tells a token that is no
/// number, `nan`/`inf` (not finite) and a number beyond `f32::MAX` apart.
pub fn parse_f32(token: &str) -> Result<f32, String> {
    match token.parse::<f32>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => {
            let word = token.trim_start_matches(['+', '-']);
            if word.chars().all(|c| c.is_ascii_alphabetic()) {
                Err(format!("{} is not finite", shown(token)))
            } else {
                Err(format!(
                    "{} is out of the f32 range (magnitude at most {:e})",
                    shown(token),
                    f32::MAX
                ))
            }
        }
        Err(_) => Err(format!("{} is not a number", shown(token))),
    }
}

/// How a command ended early: `--help`, a bad command line (status 2) or a failed run.
pub enum Error {
    /// `--help`, `-h` or `help`: print the command's usage, status 0.
    Help,
    /// A bad command line: the message (with the command's name), status 2.
    Usage(String),
    /// A bad input or a failed write, after the command line was accepted.
    Run(Failure),
}

impl From<Failure> for Error {
    fn from(f: Failure) -> Self {
        Error::Run(f)
    }
}

/// What `lexopt` refused, in the tool's words (tokens cut by [`shown`]).
pub fn describe(e: lexopt::Error) -> String {
    match e {
        lexopt::Error::MissingValue { option: Some(o) } => format!("{o} needs a value"),
        lexopt::Error::MissingValue { option: None } => "an option needs a value".into(),
        lexopt::Error::UnexpectedOption(o) => format!("unknown option {}", shown(&o)),
        lexopt::Error::UnexpectedArgument(v) => {
            format!("unexpected argument {}", shown(&v.to_string_lossy()))
        }
        lexopt::Error::UnexpectedValue { option, value } => format!(
            "{option} takes no value (got {})",
            shown(&value.to_string_lossy())
        ),
        lexopt::Error::NonUnicodeValue(v) => format!(
            "the argument {} is not valid UTF-8",
            shown(&v.to_string_lossy())
        ),
        other => other.to_string(),
    }
}

/// A command's arguments: `lexopt` with the tool's messages, each prefixed by the
/// command (`points: `).
pub struct Args<'p> {
    pub parser: &'p mut lexopt::Parser,
    pub context: String,
}

/// One argument as the commands match it (owned, so that the parser is free again).
pub enum Next {
    Help,
    /// `--name` or `-c` (other than `--help`/`-h`).
    Flag(String),
    Value(String),
}

impl Args<'_> {
    /// A usage error of this command.
    pub fn error(&self, message: impl std::fmt::Display) -> Error {
        Error::Usage(format!("{}: {message}", self.context))
    }

    /// The next argument; `--help`/`-h` as [`Next::Help`].
    pub fn next(&mut self) -> Result<Option<Next>, Error> {
        let arg = match self.parser.next() {
            Ok(arg) => arg,
            Err(e) => return Err(self.error(describe(e))),
        };
        Ok(match arg {
            None => None,
            Some(Arg::Long("help") | Arg::Short('h')) => Some(Next::Help),
            Some(Arg::Long(name)) => Some(Next::Flag(format!("--{name}"))),
            Some(Arg::Short(c)) => Some(Next::Flag(format!("-{c}"))),
            Some(Arg::Value(v)) => match v.into_string() {
                Ok(v) => Some(Next::Value(v)),
                Err(v) => {
                    return Err(self.error(describe(lexopt::Error::NonUnicodeValue(v))));
                }
            },
        })
    }

    /// The value of `flag` (the next argument, even if it starts with `-`, or the part
    /// after `=`).
    pub fn value(&mut self, flag: &str) -> Result<String, Error> {
        match self.parser.value() {
            Ok(v) => v.into_string().map_err(|v| {
                self.error(format!(
                    "{flag}: the value {} is not valid UTF-8",
                    shown(&v.to_string_lossy())
                ))
            }),
            Err(_) => Err(self.error(format!("{flag} needs a value"))),
        }
    }

    /// The value of `flag` as an integer of the grammar in `0..=max`.
    pub fn number(&mut self, flag: &str, max: u64) -> Result<u64, Error> {
        let v = self.value(flag)?;
        parse_uint(&v, max, &format!("a valid {flag}")).map_err(|e| self.error(e))
    }

    /// The error for an option this command does not take.
    pub fn unknown(&self, flag: &str) -> Error {
        self.error(format!("unknown option {}", shown(flag)))
    }

    /// The error for a positional argument this command does not take.
    pub fn unexpected(&self, value: &str) -> Error {
        self.error(format!("unexpected argument {}", shown(value)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grammar_against_a_spelled_out_table() {
        let max = u64::from(u32::MAX);
        for (token, want) in [
            ("0", Some(0)),
            ("5", Some(5)),
            ("4294967295", Some(max)),
            ("0x0", Some(0)),
            ("0x80000000", Some(1 << 31)),
            ("0XFFFFFFFF", Some(max)),
            ("0xfFfF", Some(0xffff)),
            ("0x0000000000ff", Some(255)),
            ("4294967296", None),
            ("0x100000000", None),
            ("05", None),
            ("00", None),
            ("+5", None),
            ("+0", None),
            ("-0", None),
            ("+0.5", None),
            ("0x", None),
            ("x5", None),
            ("5.0", None),
            ("5e0", None),
            ("", None),
            ("٣", None),
            ("0x_1", None),
            (" 5", None),
        ] {
            assert_eq!(parse_int(token, max).ok(), want, "{token:?}");
        }
    }

    #[test]
    fn shown_cuts_long_tokens_at_a_character_boundary() {
        assert_eq!(shown("abc"), "`abc`");
        let forty = "é".repeat(SHOWN_CHARS);
        assert_eq!(shown(&forty), format!("`{forty}`"));
        let long = "é".repeat(100_000);
        assert_eq!(shown(&long), format!("`{forty}…` (100000 characters)"));
    }
}
