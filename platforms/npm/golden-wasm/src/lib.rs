//! Test only, not part of the npm package: the golden-vector generator
//! (`platforms/golden`) compiled to wasm32, so that every family of
//! `tests/golden/vectors.txt` is computed on wasm, including those the package has no
//! function for (mesh, hashes). `platforms/npm/test.sh` builds it and
//! `platforms/npm/test/golden.test.mjs` compares its text with the file, bit for bit.
//!
//! The module has no allocator and uses no memory above its exported `__heap_base`:
//! the caller puts the output buffer there (growing the memory as needed).
#![no_std]
#![deny(missing_docs)]

/// Writes the golden vectors (the text of `tests/golden/vectors.txt`) as UTF-8 at
/// `out`; returns the length, or `u32::MAX` when `capacity` bytes are not enough.
///
/// # Safety
/// `out` must point to `capacity` writable bytes in linear memory.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn golden(out: *mut u8, capacity: u32) -> u32 {
    struct Sink {
        out: *mut u8,
        len: usize,
        capacity: usize,
    }
    impl core::fmt::Write for Sink {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            if self.len + s.len() > self.capacity {
                return Err(core::fmt::Error);
            }
            for (i, &b) in s.as_bytes().iter().enumerate() {
                // SAFETY: bounded by `capacity` above, which the caller guarantees.
                unsafe { self.out.add(self.len + i).write(b) };
            }
            self.len += s.len();
            Ok(())
        }
    }
    let mut sink = Sink {
        out,
        len: 0,
        capacity: capacity as usize,
    };
    match trisample_golden::write_lines(&mut sink) {
        Ok(()) => sink.len as u32,
        Err(_) => u32::MAX,
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    core::arch::wasm32::unreachable()
}
