//! Executed-instruction cost of the spherical sampler on Cortex-M, under QEMU.
//!
//! QEMU does not model cycles; with `-icount shift=0` its virtual clock advances one
//! nanosecond per executed instruction, and SysTick counts that clock. This binary
//! calibrates ticks per instruction on a branch-free loop of known length (the
//! `basu_owen::sample` loop below, whose instructions are counted from its disassembly by
//! `platforms/cortex-m-cost.sh`), then prints the ticks for N calls of each measured
//! function. Run by `bash platforms/cortex-m-cost.sh`; not part of CI's golden check.
#![no_std]
#![no_main]

use core::fmt::Write;
use core::hint::black_box;
use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use trisample::spherical::SphericalTriangle;

const N: u32 = 256;

/// The 2-D sample of call `u` (24 bits per coordinate).
fn square(u: u32) -> [f32; 2] {
    [
        (u >> 8) as f32 / 16_777_216.0,
        (u & 0xff_ffff) as f32 / 16_777_216.0,
    ]
}

/// A direction in the octant for call `u`, to invert.
fn direction(u: u32) -> [f32; 3] {
    [
        1.0,
        (u >> 16) as f32 / 65536.0,
        (u & 0xffff) as f32 / 65536.0,
    ]
}

fn ticks(syst: &SYST, f: &mut dyn FnMut(u32)) -> u32 {
    let start = SYST::get_current();
    for i in 0..N {
        f(black_box(i.wrapping_mul(0x9e37_79b9)));
    }
    let end = SYST::get_current();
    let _ = syst;
    // SysTick counts down, 24 bits.
    start.wrapping_sub(end) & 0x00ff_ffff
}

#[entry]
fn main() -> ! {
    let mut p = cortex_m::Peripherals::take().unwrap();
    p.SYST.set_clock_source(SystClkSource::Core);
    p.SYST.set_reload(0x00ff_ffff);
    p.SYST.clear_current();
    p.SYST.enable_counter();
    let mut out = hio::hstdout().ok();
    let mut line = heapless::String::<128>::new();
    let mut report = |name: &str, t: u32| {
        line.clear();
        let _ = writeln!(line, "{name} {N} {t}");
        if let Some(o) = out.as_mut() {
            let _ = o.write_str(&line);
        }
    };
    let empty = ticks(&p.SYST, &mut |u| {
        black_box(u);
    });
    report("empty", empty);
    let t = ticks(&p.SYST, &mut |u| {
        black_box(trisample::basu_owen::sample(u));
    });
    report("basu_owen_sample", t);
    let octant =
        SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    let t = ticks(&p.SYST, &mut |u| {
        black_box(octant.sample_f32(square(u)));
    });
    report("spherical_sample_octant", t);
    let t = ticks(&p.SYST, &mut |u| {
        black_box(octant.sample_basu_owen(u));
    });
    report("spherical_sample_basu_owen_octant", t);
    let t = ticks(&p.SYST, &mut |u| {
        black_box(octant.invert_f32(direction(u)));
    });
    report("spherical_invert_octant", t);
    // The same octant on the f64 path (`new_precise`): what `new` gave before the fast
    // path, and the cheaper inverse (the fast path's inverse rebuilds this setup).
    let precise =
        SphericalTriangle::new_precise([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
            .unwrap();
    let t = ticks(&p.SYST, &mut |u| {
        black_box(precise.sample_f32(square(u)));
    });
    report("spherical_sample_octant_precise", t);
    let t = ticks(&p.SYST, &mut |u| {
        black_box(precise.invert_f32(direction(u)));
    });
    report("spherical_invert_octant_precise", t);
    // Issue 16's near-hemisphere finding (2π - Ω = 1.6e-7: Arvo's map in f64).
    let near = SphericalTriangle::new([
        [33.0, 112.0, -4.0],
        [-78.0, 48.0, 72.0],
        [73.0, -73.0, -73.0],
    ])
    .unwrap();
    let t = ticks(&p.SYST, &mut |u| {
        black_box(near.sample_f32(square(u)));
    });
    report("spherical_sample_near_hemisphere", t);
    let t = ticks(&p.SYST, &mut |u| {
        let v = [u as f32, (u >> 3) as f32, 1.0];
        black_box(SphericalTriangle::new([v, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).ok());
    });
    report("spherical_new", t);
    debug::exit(debug::EXIT_SUCCESS);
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
