//! The golden vectors on a Cortex-M under QEMU.
//!
//! Runs the shared generator (`trisample-golden`), prints every record (plain
//! semihosting text, or `defmt` frames with the `defmt` feature), compares its own text
//! with the golden file embedded at build time, and exits through semihosting with
//! success only when they match. The host script also compares what was printed.
//!
//! The `probe_*` functions are the mappings compiled on their own (not inlined), for
//! `platforms/size-report.sh`.
#![no_std]
#![no_main]

use core::fmt::Write;
use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use trisample_golden::{Compare, for_each_record};

// The global defmt logger: frames go to the host over semihosting.
#[cfg(feature = "defmt")]
use defmt_semihosting as _;

const GOLDEN: &str = include_str!("../../../tests/golden/vectors.txt");

/// The mappings as stand-alone symbols: one line per function measured by the size
/// report (`probe_<module>_<function>`).
mod probes {
    use trisample::{Barycentric, Barycentric64, basu_owen};
    use trisample::{low_distortion, square_root};

    macro_rules! probes {
        ($($name:ident: $f:path, $in:ty = $example:expr => $out:ty;)*) => {
            $(
                #[unsafe(no_mangle)]
                #[inline(never)]
                pub fn $name(x: $in) -> $out {
                    $f(x)
                }
            )*
            /// Calls every probe once so that the linker keeps them.
            pub fn keep() {
                $( core::hint::black_box($name(core::hint::black_box($example))); )*
            }
        };
    }

    probes! {
        probe_basu_owen_sample: basu_owen::sample, u32 = 1 => Barycentric;
        probe_basu_owen_invert: basu_owen::invert, Barycentric = basu_owen::sample(1) => u32;
        probe_basu_owen_sample_64: basu_owen::sample_64, u64 = 1 => Barycentric64;
        probe_basu_owen_invert_64: basu_owen::invert_64, Barycentric64 = basu_owen::sample_64(1) => u64;
        probe_basu_owen_sample_f32: basu_owen::sample_f32, f32 = 0.5 => [f32; 3];
        probe_square_root_sample: square_root::sample, [u32; 2] = [1, 2] => Barycentric;
        probe_square_root_invert: square_root::invert, Barycentric = basu_owen::sample(1) => [u32; 2];
        probe_low_distortion_sample: low_distortion::sample, [u32; 2] = [1, 2] => Barycentric;
        probe_low_distortion_invert: low_distortion::invert, Barycentric = basu_owen::sample(1) => [u32; 2];
    }
}

#[cfg(not(feature = "defmt"))]
fn print_records(compare: &mut Compare<'_>) {
    let mut out = cortex_m_semihosting::hio::hstdout().ok();
    for_each_record(&mut |r| {
        // One semihosting call per line.
        let mut line = heapless::String::<256>::new();
        let _ = writeln!(line, "{r}");
        if let Some(out) = out.as_mut() {
            let _ = out.write_str(&line);
        }
        let _ = compare.write_str(&line);
    });
}

#[cfg(feature = "defmt")]
fn print_records(compare: &mut Compare<'_>) {
    for_each_record(&mut |r| {
        // The same line as the text form: see trisample_golden's docs.
        defmt::println!("{=str} {=[?]:08x} -> {=[?]:08x}", r.name, r.input, r.output);
        let _ = writeln!(compare, "{r}");
    });
}

#[entry]
fn main() -> ! {
    probes::keep();
    let mut compare = Compare::new(black_box(GOLDEN));
    print_records(&mut compare);
    debug::exit(if compare.matches() {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
