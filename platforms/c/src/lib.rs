//! The C library of trisample: `extern "C"` functions named `trisample_<family>_<function>`
//! over the library's free functions, declared in `include/trisample.h` (generated from
//! this crate by cbindgen; see `platforms/c/build.sh` and `docs/c.md`).
//!
//! The conventions, which the header repeats:
//! - Nothing allocates. Buffers are the caller's; lengths are element counts.
//! - Batch functions take one count `n` for all their buffers (each buffer's length in
//!   values is `n` times the values per element, stated per function).
//! - Every function that returns a status checks its arguments in one order, each step
//!   over all of its arguments before the next (`checks` runs steps 1 to 4 first in
//!   every function), and returns the first error; on any error nothing is written:
//!   1. NULL: `TRISAMPLE_ERROR_NULL` (even with a count of 0);
//!   2. alignment for the pointer's type: `TRISAMPLE_ERROR_ALIGNMENT`;
//!   3. a count whose byte size overflows: `TRISAMPLE_ERROR_LENGTH`;
//!   4. batch buffers that share a byte (input and output, output and scratch, output
//!      and generator state): `TRISAMPLE_ERROR_OVERLAP`;
//!   5. the values, in argument order (not a point, NaN, zero vertex, unknown kind,
//!      index overflow, unsupported count, scratch too small).
//!
//!   The two fixed-signature Basu–Owen functions that cannot return a status say what
//!   they do instead.
//! - Points of the reference triangle are three `uint32_t` (or `uint64_t`) raw 0.32
//!   (0.64) fixed-point weights `b0, b1, b2` that add up to exactly `2^32` (`2^64`); a
//!   triple that does not is `TRISAMPLE_ERROR_NOT_A_POINT`.
//!
//! Safety contract (every function): a non-NULL pointer points to as many readable (or,
//! for outputs, writable) values as the function's docs say; NULL, misalignment,
//! oversized counts and overlapping buffers are detected and refused.
//!
//! This crate holds the only `unsafe` code (the FFI glue: reading and writing the
//! caller's pointers after the checks above); the library itself forbids it.
#![no_std]
#![allow(non_camel_case_types)] // the C types are named the C way
#![deny(missing_docs)]
// One safety contract covers every exported function, so it is stated once (here and
// in the header's preamble) rather than in each function's docs, which become the
// header's comments: pointers are NULL or valid for the stated number of values.
#![allow(clippy::missing_safety_doc)]

pub mod generators;
pub mod planar;
pub mod spherical;
pub mod world;

use core::ffi::c_int;

/// The status every checked function returns: `TRISAMPLE_OK` (0) or a negative error
/// code. The functions return it as `int`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum trisample_status {
    /// Success.
    TRISAMPLE_OK = 0,
    /// A pointer argument is NULL.
    TRISAMPLE_ERROR_NULL = -1,
    /// A pointer argument is not aligned for its type.
    TRISAMPLE_ERROR_ALIGNMENT = -2,
    /// A count is too large: its buffers' size in bytes overflows.
    TRISAMPLE_ERROR_LENGTH = -3,
    /// An input buffer and an output buffer overlap.
    TRISAMPLE_ERROR_OVERLAP = -4,
    /// Barycentric words that do not add up to exactly `2^32` (`2^64`).
    TRISAMPLE_ERROR_NOT_A_POINT = -5,
    /// A vertex coordinate is NaN or infinite.
    TRISAMPLE_ERROR_NON_FINITE = -6,
    /// A spherical triangle's vertex is the zero vector.
    TRISAMPLE_ERROR_ZERO_LENGTH = -7,
    /// A sequence range runs past index `2^32 - 1`.
    TRISAMPLE_ERROR_INDEX_OVERFLOW = -8,
    /// A pmj02 count that is not a power of two in `1..=65536`.
    TRISAMPLE_ERROR_UNSUPPORTED_COUNT = -9,
    /// A pmj02 scratch buffer shorter than `trisample_pmj_scratch_words`.
    TRISAMPLE_ERROR_SCRATCH_TOO_SMALL = -10,
    /// pmj02 found no valid stratum for a point (never seen; reported, not a crash).
    TRISAMPLE_ERROR_NO_VALID_STRATUM = -11,
    /// An enumeration argument (randomization kind, pmj variant) out of range.
    TRISAMPLE_ERROR_INVALID_ARGUMENT = -12,
}

use trisample_status::{
    TRISAMPLE_ERROR_ALIGNMENT, TRISAMPLE_ERROR_LENGTH, TRISAMPLE_ERROR_NULL,
    TRISAMPLE_ERROR_OVERLAP,
};

/// The result of a checked function before it becomes the C `int`.
pub(crate) type Status = Result<(), trisample_status>;

/// `0` or the negative code.
pub(crate) fn status(r: Status) -> c_int {
    match r {
        Ok(()) => 0,
        Err(e) => e as c_int,
    }
}

/// A pointer argument as the argument checks see it: its address, whether it is aligned
/// for its type, and the byte size of its values (`None` when that overflows).
#[derive(Clone, Copy)]
pub(crate) struct Arg {
    addr: usize,
    aligned: bool,
    bytes: Option<usize>,
}

impl Arg {
    /// A pointer to one `T`.
    pub(crate) fn one<T>(p: *const T) -> Arg {
        Arg::n(p, 1)
    }

    /// A pointer to `n` values of `T`.
    pub(crate) fn n<T>(p: *const T, n: usize) -> Arg {
        Arg {
            addr: p.addr(),
            aligned: p.is_aligned(),
            bytes: bytes::<T>(n).ok(),
        }
    }
}

/// The pointer checks of one call, in the documented order, each kind over every
/// argument before the next kind: any pointer NULL gives [`TRISAMPLE_ERROR_NULL`], then
/// any misaligned [`TRISAMPLE_ERROR_ALIGNMENT`], then any byte size that overflows
/// [`TRISAMPLE_ERROR_LENGTH`], then any pair in `disjoint` (indices into `args`) that
/// shares a byte [`TRISAMPLE_ERROR_OVERLAP`]. Every function runs this first, so its
/// value checks (not a point, NaN, unknown kind, ...) come after all of these.
pub(crate) fn checks(args: &[Arg], disjoint: &[(usize, usize)]) -> Status {
    // Plain loops and `get`: no closure and no bounds check, so no panic path.
    for a in args {
        if a.addr == 0 {
            return Err(TRISAMPLE_ERROR_NULL);
        }
    }
    for a in args {
        if !a.aligned {
            return Err(TRISAMPLE_ERROR_ALIGNMENT);
        }
    }
    for a in args {
        if a.bytes.is_none() {
            return Err(TRISAMPLE_ERROR_LENGTH);
        }
    }
    for &(i, j) in disjoint {
        if let (Some(a), Some(b)) = (args.get(i), args.get(j)) {
            let (n, m) = (a.bytes.unwrap_or(0), b.bytes.unwrap_or(0));
            if n > 0
                && m > 0
                && a.addr < b.addr.saturating_add(m)
                && b.addr < a.addr.saturating_add(n)
            {
                return Err(TRISAMPLE_ERROR_OVERLAP);
            }
        }
    }
    Ok(())
}

/// [`checks`] for pointers to one value each, none of which needs to be disjoint from
/// another (each is read or written whole, by value): `pointers!(a, b, out)?`.
macro_rules! pointers {
    ($($p:expr),+ $(,)?) => {
        $crate::checks(&[$($crate::Arg::one($p)),+], &[])
    };
}
pub(crate) use pointers;

/// Checks a pointer the C caller passed: not NULL and aligned for `T`.
fn check<T>(p: *const T) -> Status {
    if p.is_null() {
        Err(TRISAMPLE_ERROR_NULL)
    } else if !p.is_aligned() {
        Err(TRISAMPLE_ERROR_ALIGNMENT)
    } else {
        Ok(())
    }
}

/// Reads `*p` after [`check`].
///
/// # Safety
/// `p` is NULL or points to a readable `T` (the C caller's promise).
pub(crate) unsafe fn get<T: Copy>(p: *const T) -> Result<T, trisample_status> {
    check(p)?;
    // SAFETY: non-NULL and aligned; readable by the caller's contract.
    Ok(unsafe { p.read() })
}

/// Writes `*p = v` after [`check`].
///
/// # Safety
/// `p` is NULL or points to a writable `T` (the C caller's promise).
pub(crate) unsafe fn put<T>(p: *mut T, v: T) -> Status {
    check(p)?;
    // SAFETY: non-NULL and aligned; writable by the caller's contract.
    unsafe { p.write(v) };
    Ok(())
}

/// The byte size of `n` values of `T`, or [`TRISAMPLE_ERROR_LENGTH`] past `isize::MAX`.
fn bytes<T>(n: usize) -> Result<usize, trisample_status> {
    n.checked_mul(size_of::<T>())
        .filter(|&b| isize::try_from(b).is_ok())
        .ok_or(TRISAMPLE_ERROR_LENGTH)
}

/// `n` values of `T` at `p`, after [`check`] and the size check.
///
/// # Safety
/// `p` is NULL or points to `n` readable `T` that nothing writes while the slice lives.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], trisample_status> {
    check(p)?;
    bytes::<T>(n)?;
    // SAFETY: checked above; readable by the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts(p, n) })
}

/// [`TRISAMPLE_ERROR_OVERLAP`] when `n` values of `A` at `a` and `m` values of `B` at
/// `b` share a byte (only addresses are compared; sizes are checked by the caller).
pub(crate) fn disjoint<A, B>(a: *const A, n: usize, b: *const B, m: usize) -> Status {
    let (a, b) = (a as usize, b as usize);
    let (n, m) = (
        n.saturating_mul(size_of::<A>()),
        m.saturating_mul(size_of::<B>()),
    );
    if n > 0 && m > 0 && a < b.saturating_add(m) && b < a.saturating_add(n) {
        Err(TRISAMPLE_ERROR_OVERLAP)
    } else {
        Ok(())
    }
}

/// `n` values of `T` at `p` to write, after [`check`], the size check, and a check that
/// they do not overlap `input` (so the two slices never alias).
///
/// # Safety
/// `p` is NULL or points to `n` writable `T` that nothing else accesses while the slice
/// lives, apart from `input`, which is checked here.
pub(crate) unsafe fn slice_mut<'a, T, I>(
    p: *mut T,
    n: usize,
    input: &[I],
) -> Result<&'a mut [T], trisample_status> {
    check(p)?;
    bytes::<T>(n)?;
    disjoint(p, n, input.as_ptr(), input.len())?;
    // SAFETY: checked above; writable and unaliased by the caller's contract.
    Ok(unsafe { core::slice::from_raw_parts_mut(p, n) })
}

/// `out[i] = f(input[i])` over two C buffers of `n` elements each.
///
/// # Safety
/// As [`slice`] for `input` and [`slice_mut`] for `out`.
pub(crate) unsafe fn map<I: Copy, O>(
    input: *const I,
    n: usize,
    out: *mut O,
    mut f: impl FnMut(I) -> O,
) -> Status {
    checks(&[Arg::n(input, n), Arg::n(out, n)], &[(0, 1)])?;
    // SAFETY: the caller's contract.
    let input = unsafe { slice(input, n) }?;
    // SAFETY: the caller's contract; overlap with `input` is refused.
    let out = unsafe { slice_mut(out, n, input) }?;
    for (o, &i) in out.iter_mut().zip(input) {
        *o = f(i);
    }
    Ok(())
}

#[cfg(not(test))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // No input reaches a panic (docs/c.md, "Panics"); on bare metal this spins.
    #[cfg(target_os = "none")]
    loop {
        core::hint::spin_loop();
    }
    #[cfg(not(target_os = "none"))]
    {
        unsafe extern "C" {
            fn abort() -> !;
        }
        // SAFETY: the C library's abort; the host program links it.
        unsafe { abort() }
    }
}
