//! Every integer function of trisample.wgsl against the crate, through wgpu, on 2^24
//! inputs each (every 24-bit prefix of the sample once where the function reads a
//! sample, with random low bits, plus the edges), and the f32 conveniences' measured
//! error. The golden vectors and the translations: tests/translations.rs.
//!
//! `cargo test --release -p trisample-gpu-check --test kernels -- --nocapture` prints
//! the adapter, each function's count and time, and the f32 figures of docs/gpu.md.

use std::sync::OnceLock;
use std::time::Instant;
use trisample::generators::{radical_inverse, random, scramble, sobol};
use trisample::{Barycentric, Triangle, basu_owen, low_distortion, square_root};
use trisample_gpu_check::{Gpu, Inputs, Layout, kernel, random_point, spread};

const N: usize = 1 << 24;

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let g = Gpu::new();
        println!("adapter: {}", g.describe());
        g
    })
}

/// Runs `body` on `inputs` and compares every item with `reference`.
fn check<const I: usize, const O: usize>(
    name: &str,
    body: &str,
    inputs: &[[u32; I]],
    reference: impl Fn([u32; I]) -> [u32; O],
) {
    let gpu = gpu();
    let layout = Layout {
        in_words: I,
        out_words: O,
        workgroup: 256,
    };
    let pipeline = gpu.wgsl(&kernel(body, 256), "main");
    let flat: Vec<u32> = inputs.iter().flatten().copied().collect();
    let t = Instant::now();
    let (got, busy) = gpu.run_timed(&pipeline, layout, &flat);
    let total = t.elapsed();
    let mut bad = Vec::new();
    for (x, g) in inputs.iter().zip(got.chunks_exact(O)) {
        let want = reference(*x);
        if g != want && bad.len() < 8 {
            bad.push(format!("  input {x:08x?}: gpu {g:08x?}, crate {want:08x?}"));
        }
    }
    assert!(
        bad.is_empty(),
        "{name}: the GPU differs from the crate on {} of {} inputs, first:\n{}",
        inputs
            .iter()
            .zip(got.chunks_exact(O))
            .filter(|(x, g)| *g != reference(**x))
            .count(),
        inputs.len(),
        bad.join("\n")
    );
    println!(
        "{name}: {} inputs equal to the crate (dispatch {:.0} ms, with transfers {:.0} ms)",
        inputs.len(),
        busy.as_secs_f64() * 1e3,
        total.as_secs_f64() * 1e3
    );
}

fn samples(seed: u64) -> Vec<[u32; 1]> {
    spread(N, seed).into_iter().map(|u| [u]).collect()
}

fn pairs(seed: u64) -> Vec<[u32; 2]> {
    let mut rng = Inputs::new(seed ^ 0x5eed);
    spread(N, seed)
        .into_iter()
        .map(|u| [u, rng.next_u32()])
        .collect()
}

fn indices() -> Vec<[u32; 1]> {
    (0..N as u32)
        .chain(spread(1 << 16, 9))
        .map(|i| [i])
        .collect()
}

fn points(seed: u64) -> Vec<[u32; 3]> {
    let mut rng = Inputs::new(seed);
    (0..N).map(|_| random_point(&mut rng)).collect()
}

const OUT1: &str = "    output[i] = r;";
const OUT2: &str = "    output[2u * i] = r.x;\n    output[2u * i + 1u] = r.y;";
const OUT3: &str =
    "    output[3u * i] = r.x;\n    output[3u * i + 1u] = r.y;\n    output[3u * i + 2u] = r.z;";
const IN2: &str = "vec2<u32>(input[2u * i], input[2u * i + 1u])";
const IN3: &str = "vec3<u32>(input[3u * i], input[3u * i + 1u], input[3u * i + 2u])";

fn body(call: &str, out: &str) -> String {
    format!("    let r = {call};\n{out}")
}

fn point(b: [u32; 3]) -> Barycentric {
    Barycentric::from_bits(b[0], b[1], b[2]).expect("a point")
}

#[test]
fn basu_owen_sample() {
    check(
        "basu_owen_sample",
        &body("trisample_basu_owen_sample(input[i])", OUT3),
        &samples(1),
        |[u]| basu_owen::sample(u).to_bits(),
    );
}

#[test]
fn basu_owen_invert() {
    // Half forward images (every 23-bit prefix), half other points.
    let mut p: Vec<[u32; 3]> = spread(N / 2, 2)
        .into_iter()
        .map(|u| basu_owen::sample(u).to_bits())
        .collect();
    p.extend(points(3).into_iter().take(N / 2));
    check(
        "basu_owen_invert",
        &body(&format!("trisample_basu_owen_invert({IN3})"), OUT1),
        &p,
        |b| [basu_owen::invert(point(b))],
    );
}

#[test]
fn is_point() {
    let mut rng = Inputs::new(4);
    let mut p: Vec<[u32; 3]> = (0..N / 4)
        .map(|_| [rng.next_u32(), rng.next_u32(), rng.next_u32()])
        .collect();
    for b in points(5).into_iter().take(3 * N / 4) {
        // A third as they are, the others one word off by one.
        let mut b = b;
        let k = (rng.next_u32() % 9) as usize;
        if k < 6 {
            b[k / 2] = if k.is_multiple_of(2) {
                b[k / 2].wrapping_add(1)
            } else {
                b[k / 2].wrapping_sub(1)
            };
        }
        p.push(b);
    }
    p.extend([
        [0, 0, 0],
        [u32::MAX, 0, 0],
        [u32::MAX, 1, 0],
        [u32::MAX, u32::MAX, 2],
        [u32::MAX; 3],
    ]);
    check(
        "is_point",
        &body(&format!("u32(trisample_is_point({IN3}))"), OUT1),
        &p,
        |[a, b, c]| [u32::from(Barycentric::from_bits(a, b, c).is_some())],
    );
}

#[test]
fn square_root_sample() {
    let mut u = pairs(6);
    // Every u0 of the first and last 2^16, where s is smallest and where it saturates.
    let mut rng = Inputs::new(7);
    u.extend((0..1 << 16).map(|k| [k, rng.next_u32()]));
    u.extend((0..1 << 16).map(|k| [u32::MAX - k, rng.next_u32()]));
    u.extend([[0, 0], [0, u32::MAX], [u32::MAX, 0], [u32::MAX, u32::MAX]]);
    check(
        "square_root_sample",
        &body(&format!("trisample_square_root_sample({IN2})"), OUT3),
        &u,
        |[a, b]| square_root::sample([a, b]).to_bits(),
    );
}

#[test]
fn square_root_invert() {
    let mut p = points(8);
    p.extend(
        [
            [1, u32::MAX, 0],
            [u32::MAX, 0, 1],
            [0, 1 << 31, 1 << 31],
            [0, 0, 0],
        ]
        .into_iter()
        .filter(|b| Barycentric::from_bits(b[0], b[1], b[2]).is_some()),
    );
    check(
        "square_root_invert",
        &body(&format!("trisample_square_root_invert({IN3})"), OUT2),
        &p,
        |b| square_root::invert(point(b)),
    );
}

#[test]
fn low_distortion_sample() {
    let mut u = pairs(9);
    // The diagonal and its neighbours, and the vertex rule at [0, 0].
    let mut rng = Inputs::new(10);
    for _ in 0..1 << 18 {
        let a = rng.next_u32();
        u.extend([[a, a], [a, a.wrapping_add(1)], [a.wrapping_add(1), a]]);
    }
    u.extend([
        [0, 0],
        [1, 0],
        [0, 1],
        [u32::MAX, u32::MAX],
        [0, u32::MAX],
        [u32::MAX, 0],
    ]);
    check(
        "low_distortion_sample",
        &body(&format!("trisample_low_distortion_sample({IN2})"), OUT3),
        &u,
        |[a, b]| low_distortion::sample([a, b]).to_bits(),
    );
}

#[test]
fn low_distortion_invert() {
    let mut p = points(11);
    p.extend([[1 << 31, 1 << 31, 0], [u32::MAX, 1, 0], [1, u32::MAX, 0]]);
    check(
        "low_distortion_invert",
        &body(&format!("trisample_low_distortion_invert({IN3})"), OUT2),
        &p,
        |b| low_distortion::invert(point(b)),
    );
}

#[test]
fn radical_inverses_and_sobol() {
    let i = indices();
    check(
        "van_der_corput_base4",
        &body("trisample_van_der_corput_base4(input[i])", OUT1),
        &i,
        |[i]| [radical_inverse::van_der_corput_base4(i)],
    );
    check(
        "van_der_corput_base2",
        &body("trisample_van_der_corput_base2(input[i])", OUT1),
        &i,
        |[i]| [radical_inverse::van_der_corput_base2(i)],
    );
    check(
        "sobol02",
        &body("trisample_sobol02(input[i])", OUT2),
        &i,
        |[i]| sobol::sobol02(i),
    );
    check(
        "hash32",
        &body("trisample_hash32(input[i])", OUT1),
        &samples(12),
        |[x]| [random::hash32(x)],
    );
}

#[test]
fn owen_base4() {
    check(
        "owen_base4",
        &body(
            "trisample_owen_base4(input[2u * i], input[2u * i + 1u])",
            OUT1,
        ),
        &pairs(13),
        |[u, s]| [scramble::owen_base4(u, s)],
    );
}

#[test]
fn owen_base2_and_the_rest() {
    let p = pairs(14);
    check(
        "owen_base2",
        &body(
            "trisample_owen_base2(input[2u * i], input[2u * i + 1u])",
            OUT1,
        ),
        &p,
        |[u, s]| [scramble::owen_base2(u, s)],
    );
    check(
        "cranley_patterson",
        &body(
            "trisample_cranley_patterson(input[2u * i], input[2u * i + 1u])",
            OUT1,
        ),
        &p,
        |[u, s]| [scramble::cranley_patterson(u, s)],
    );
    check(
        "digit_xor",
        &body(
            "trisample_digit_xor(input[2u * i], input[2u * i + 1u])",
            OUT1,
        ),
        &p,
        |[u, s]| [scramble::digit_xor(u, s)],
    );
    check(
        "hash32_pair",
        &body(
            "trisample_hash32_pair(input[2u * i], input[2u * i + 1u])",
            OUT1,
        ),
        &p,
        |[a, b]| [random::hash32_pair(a, b)],
    );
}

/// The f32 conveniences: `trisample_barycentric_to_f32` against the crate's correctly
/// rounded `Barycentric::to_f32`, and `trisample_point_f32` against `Triangle::point`
/// (f64 inside, one rounding), in units of the f32 ulp. Asserts the bounds docs/gpu.md
/// states and prints what was measured.
#[test]
fn f32_conveniences() {
    let gpu = gpu();
    let p = points(15);
    let layout = Layout {
        in_words: 3,
        out_words: 3,
        workgroup: 256,
    };
    let pipe = gpu.wgsl(
        &kernel(
            &body(
                &format!("bitcast<vec3<u32>>(trisample_barycentric_to_f32({IN3}))"),
                OUT3,
            ),
            256,
        ),
        "main",
    );
    let got = gpu.run(
        &pipe,
        layout,
        &p.iter().flatten().copied().collect::<Vec<_>>(),
    );
    let (mut worst, mut differ) = (0u32, 0usize);
    for (b, g) in p.iter().zip(got.chunks_exact(3)) {
        for (w, x) in point(*b).to_f32().iter().zip(g) {
            let d = w.to_bits().abs_diff(*x);
            worst = worst.max(d);
            differ += usize::from(d != 0);
        }
    }
    println!(
        "barycentric_to_f32: {} points, max {worst} ulp from the crate's correctly rounded to_f32, {differ} coordinates differ",
        p.len()
    );
    assert!(worst <= 1, "barycentric_to_f32: {worst} ulp");

    // Triangles at several scales and offsets; error in ulps of the largest vertex
    // coordinate of the axis (the scale of the rounding), and in ulps of the result.
    let mut rng = Inputs::new(16);
    let unit = |rng: &mut Inputs| rng.next_u32() as f32 / 4_294_967_296.0 - 0.5;
    let n = 1 << 22;
    let mut input = Vec::with_capacity(n * 12);
    let mut tris = Vec::with_capacity(n);
    for k in 0..n {
        let scale = [1.0f32, 1e-3, 1e3, 1e6][k % 4];
        let offset = [0.0f32, 0.0, 100.0, -5e5][(k / 4) % 4];
        let v: [[f32; 3]; 3] =
            core::array::from_fn(|_| core::array::from_fn(|_| unit(&mut rng) * scale + offset));
        let b = random_point(&mut rng);
        input.extend(b);
        input.extend(v.iter().flatten().map(|x| x.to_bits()));
        tris.push((b, v));
    }
    let layout = Layout {
        in_words: 12,
        out_words: 3,
        workgroup: 256,
    };
    let v3 = |k: u32| {
        format!(
            "bitcast<vec3<f32>>(vec3<u32>(input[12u * i + {k}u], input[12u * i + {}u], input[12u * i + {}u]))",
            k + 1,
            k + 2
        )
    };
    let call = format!(
        "bitcast<vec3<u32>>(trisample_point_f32(vec3<u32>(input[12u * i], input[12u * i + 1u], input[12u * i + 2u]), {}, {}, {}))",
        v3(3),
        v3(6),
        v3(9)
    );
    let pipe = gpu.wgsl(&kernel(&body(&call, OUT3), 256), "main");
    let got = gpu.run(&pipe, layout, &input);
    let ulp = |x: f32| {
        let a = x.abs().max(f32::MIN_POSITIVE);
        f32::from_bits(a.to_bits() + 1) - a
    };
    let (mut worst_scale, mut sum_scale, mut worst_result, mut equal) = (0f64, 0f64, 0u32, 0usize);
    for ((b, v), g) in tris.iter().zip(got.chunks_exact(3)) {
        let want = Triangle::new(*v).unwrap().point(point(*b));
        for axis in 0..3 {
            let gv = f32::from_bits(g[axis]);
            let m = v.iter().map(|p| p[axis].abs()).fold(0f32, f32::max);
            let e = (f64::from(gv) - f64::from(want[axis])).abs() / f64::from(ulp(m));
            worst_scale = worst_scale.max(e);
            sum_scale += e;
            worst_result = worst_result.max(gv.to_bits().abs_diff(want[axis].to_bits()));
            equal += usize::from(gv.to_bits() == want[axis].to_bits());
        }
    }
    let coords = 3 * tris.len();
    println!(
        "point_f32: {} points; error against Triangle::point max {worst_scale:.2}, mean {:.3} ulp of the axis' largest |vertex coordinate|; max {worst_result} ulp of the result (cancellation); {:.1} % of coordinates bit-equal",
        tris.len(),
        sum_scale / coords as f64,
        100.0 * equal as f64 / coords as f64
    );
    assert!(
        worst_scale <= 3.0,
        "point_f32: {worst_scale} ulp of the vertex scale"
    );
}
