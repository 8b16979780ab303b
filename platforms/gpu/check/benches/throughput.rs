//! Samples per second on the GPU: the WGSL Basu–Owen map against WGSL square-root maps
//! (the crate's exact integer one, and pbrt's f32 formula that renderers use), in the
//! same run, with the adapter named. Each invocation maps K samples generated from its
//! index (one multiply) and writes the XOR of the results, so the figure is the map's
//! arithmetic rather than memory traffic; an "overhead" kernel (the same loop, no map)
//! is measured too, as the floor.
//!
//! `cargo bench -p trisample-gpu-check --bench throughput` (env `TRISAMPLE_BENCH_INVOCATIONS`,
//! default 2^20, and `TRISAMPLE_BENCH_K`, default 64). Runs unchanged on any adapter
//! wgpu finds (`WGPU_ADAPTER_NAME`, `WGPU_BACKEND` pick one).

use std::time::Duration;
use trisample_gpu_check::{Gpu, Layout, kernel};

fn env(name: &str, default: u32) -> u32 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn body(map: &str, k: u32) -> String {
    format!(
        "    var acc = 0u;
    let seed = input[i];
    for (var k = 0u; k < {k}u; k = k + 1u) {{
        let u = (i * {k}u + k) * 0x9E3779B9u + seed;
        let v = u * 0x85EBCA6Bu;
{map}
    }}
    output[i] = acc;"
    )
}

fn main() {
    let invocations = env("TRISAMPLE_BENCH_INVOCATIONS", 1 << 20);
    let k = env("TRISAMPLE_BENCH_K", 64);
    let gpu = Gpu::new();
    println!("adapter: {}", gpu.describe());
    let maps = [
        (
            "overhead (loop, inputs, XOR; no map)",
            "        acc = acc ^ u ^ v;",
        ),
        (
            "basu_owen_sample (exact)",
            "        let b = trisample_basu_owen_sample(u);\n        acc = acc ^ b.x ^ b.y;",
        ),
        (
            "square_root_sample (exact integer)",
            "        let b = trisample_square_root_sample(vec2<u32>(u, v));\n        acc = acc ^ b.x ^ b.y;",
        ),
        (
            "square root, pbrt's f32 formula",
            "        let u0 = f32(u) * (1.0 / 4294967296.0);
        let u1 = f32(v) * (1.0 / 4294967296.0);
        let su = sqrt(u0);
        let b = vec3<f32>(1.0 - su, u1 * su, su - u1 * su);
        acc = acc ^ bitcast<u32>(b.x) ^ bitcast<u32>(b.y);",
        ),
        (
            "low_distortion_sample (exact)",
            "        let b = trisample_low_distortion_sample(vec2<u32>(u, v));\n        acc = acc ^ b.x ^ b.y;",
        ),
    ];
    let layout = Layout {
        in_words: 1,
        out_words: 1,
        workgroup: 256,
    };
    let input = vec![0u32; invocations as usize];
    let samples = f64::from(invocations) * f64::from(k);
    println!(
        "{invocations} invocations x {k} samples = {samples:.0} samples per dispatch; best of 5 rounds"
    );
    let mut overhead = Duration::ZERO;
    for (i, (name, map)) in maps.iter().enumerate() {
        let pipeline = gpu.wgsl(&kernel(&body(map, k), 256), "main");
        // Warm up, then pick repetitions that take about half a second.
        let (_, once) = gpu.dispatch(&pipeline, layout, &input, input.len(), 1);
        let reps = (0.5 / once.as_secs_f64().max(1e-4)).clamp(1.0, 200.0) as u32;
        let best = (0..5)
            .map(|_| gpu.dispatch(&pipeline, layout, &input, input.len(), reps).1 / reps)
            .min()
            .unwrap();
        if i == 0 {
            overhead = best;
            println!("{name:40} {:8.2} ms per dispatch", best.as_secs_f64() * 1e3);
            continue;
        }
        println!(
            "{name:40} {:8.2} ms per dispatch  {:9.1} M samples/s  ({:.1}x the overhead kernel's time)",
            best.as_secs_f64() * 1e3,
            samples / best.as_secs_f64() / 1e6,
            best.as_secs_f64() / overhead.as_secs_f64()
        );
    }
}
