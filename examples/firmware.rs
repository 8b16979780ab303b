//! Firmware style: 64 probe positions spread over a triangular pad, in integer
//! fixed-point millimetres, with no allocation and only `core` and `heapless`, as it
//! would run on a Cortex-M. On the host it is a normal example:
//!
//! ```text
//! cargo run --example firmware
//! ```
//!
//! [`plan`] is what the firmware would run: the samples, the points and the report
//! lines all live in fixed arrays, and the report goes out line by line through a
//! `heapless::String` to a sink (a UART on the device, stdout here). The 64 points of
//! an Owen-scrambled base-4 van der Corput sequence land one in each of the pad's 64
//! level-3 sub-triangles, whatever the unit's seed; `tools/check_examples.py` checks
//! that from the printed coordinates alone, with exact rational arithmetic.

use core::fmt::Write;

use trisample::generators::Sequence;
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::scramble::Randomization;
use trisample::{BasuOwen, FixedTriangle};

/// Probe points per unit: `4^3`, one per level-3 sub-triangle.
const PROBES: usize = 64;
/// One millimetre in the Q16.16 fixed-point format of the coordinates.
const MM: i32 = 1 << 16;
/// The pad: a triangle 120 mm wide and 90 mm high.
const PAD: [[i32; 2]; 3] = [[0, 0], [120 * MM, 0], [30 * MM, 90 * MM]];

/// A probe plan: where to touch, in visiting order, and their mean position.
struct Plan {
    samples: [u32; PROBES],
    points: [[i32; 2]; PROBES],
    mean: [i32; 2],
}

/// The firmware's work for one unit: no allocation, no output.
fn plan(seed: u32) -> Result<Plan, trisample::Error> {
    let pad = FixedTriangle::new(PAD); // every i32 vertex is valid: no error
    let mut samples = [0u32; PROBES];
    VanDerCorput4::randomized(Randomization::Owen4(seed)).points_from(0, &mut samples)?;
    // Visit the sub-triangles in a fixed order (the top three base-4 digits of a
    // sample name its level-3 cell), so that the probe head's path is the same for
    // every unit: sort in place, on the stack.
    samples.sort_unstable();
    let mut points = [[0i32; 2]; PROBES];
    pad.sample_slice::<BasuOwen>(&samples, &mut points)?;
    let mut sum = [0i64; 2];
    for p in &points {
        sum[0] += i64::from(p[0]);
        sum[1] += i64::from(p[1]);
    }
    let mean = sum.map(|s| (s / PROBES as i64) as i32);
    Ok(Plan {
        samples,
        points,
        mean,
    })
}

/// The report, one line at a time through a fixed 128-byte buffer.
fn report(seed: u32, plan: &Plan, mut sink: impl FnMut(&str)) -> core::fmt::Result {
    let mut line: heapless::String<128> = heapless::String::new();
    write!(
        line,
        "unit seed {seed:#010x} probes {PROBES} pad {PAD:?} (Q16.16 mm)"
    )?;
    sink(&line);
    for (k, (u, p)) in plan.samples.iter().zip(&plan.points).enumerate() {
        line.clear();
        write!(
            line,
            "probe {k} sample {u:#010x} cell {} x {} y {}",
            u >> 26,
            p[0],
            p[1]
        )?;
        sink(&line);
    }
    line.clear();
    write!(line, "mean x {} y {}", plan.mean[0], plan.mean[1])?;
    sink(&line);
    Ok(())
}

fn main() -> Result<(), trisample::Error> {
    // On the device the seed would come from the unit's serial number.
    let seed = 0x2024_0607;
    let plan = plan(seed)?;
    report(seed, &plan, |line| println!("{line}")).expect("a report line fits 128 bytes");
    Ok(())
}
