//! Runs `light_samples.wgsl` (the renderer-author example of docs/gpu.md) through wgpu:
//! N pixels × S Basu–Owen light samples on a triangle light, then checks them against
//! the crate on the CPU (the same sample words; the points within 3 ulp of the light's
//! scale of `Triangle::point`; one sample per level-2 sub-triangle in every 16).
//!
//! `cargo run --release -p trisample-gpu-check --example light_samples -- [PIXELS [SPP]]`

use std::time::Instant;
use trisample::generators::radical_inverse::van_der_corput_base4;
use trisample::generators::random::hash32_pair;
use trisample::generators::scramble::owen_base4;
use trisample::{Triangle, basu_owen};
use wgpu::util::DeviceExt;

fn main() {
    let mut args = std::env::args()
        .skip(1)
        .map(|a| a.parse::<u32>().expect("a number"));
    let pixels = args.next().unwrap_or(1 << 16);
    let spp = args.next().unwrap_or(16);
    let (seed, first_sample) = (0x2545_f491u32, 0u32);
    let light = [[1.0f32, 2.0, 0.0], [-0.5, 2.0, 0.9], [-0.5, 2.0, -0.9]];

    let gpu = trisample_gpu_check::Gpu::new();
    println!("adapter: {}", gpu.describe());
    let source = format!(
        "{}\n{}",
        trisample_gpu::WGSL,
        include_str!("light_samples.wgsl")
    );
    let pipeline = gpu.wgsl(&source, "light_samples");

    let d = &gpu.device;
    let floats: Vec<u8> = light
        .iter()
        .flat_map(|v| [v[0], v[1], v[2], 0.0])
        .flat_map(f32::to_le_bytes)
        .collect();
    let light_buf = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("light"),
        contents: &floats,
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let params = [pixels, spp, first_sample, seed];
    let params_buf = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("params"),
        contents: &trisample_gpu_check::words_to_bytes(&params),
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let size = u64::from(pixels) * u64::from(spp) * 16;
    let points = d.create_buffer(&wgpu::BufferDescriptor {
        label: Some("points"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = d.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let bind = d.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: light_buf.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: params_buf.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: points.as_entire_binding(),
            },
        ],
    });
    let t = Instant::now();
    let mut enc = d.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(pixels.div_ceil(64), 1, 1);
    }
    enc.copy_buffer_to_buffer(&points, 0, &readback, 0, size);
    gpu.queue.submit([enc.finish()]);
    readback
        .slice(..)
        .map_async(wgpu::MapMode::Read, |r| r.expect("map"));
    d.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
    let elapsed = t.elapsed();
    let bytes = readback.slice(..).get_mapped_range().expect("mapped");
    let got: Vec<[f32; 4]> = bytes
        .chunks_exact(16)
        .map(|c| {
            core::array::from_fn(|k| f32::from_le_bytes(c[4 * k..4 * k + 4].try_into().unwrap()))
        })
        .collect();

    // The same samples by the crate.
    let tri = Triangle::new(light).expect("finite");
    let scale = light.iter().flatten().fold(0f32, |m, x| m.max(x.abs()));
    let tolerance = 3.0 * (f32::from_bits(scale.to_bits() + 1) - scale);
    let mut worst = 0f32;
    for pixel in 0..pixels {
        let pixel_seed = hash32_pair(pixel, seed);
        let mut cells = [false; 16];
        for s in 0..spp {
            let u = owen_base4(van_der_corput_base4(first_sample + s), pixel_seed);
            let g = got[(pixel * spp + s) as usize];
            assert_eq!(
                g[3].to_bits(),
                u,
                "pixel {pixel} sample {s}: the sample word"
            );
            let b = basu_owen::sample(u);
            let want = tri.point(b);
            for k in 0..3 {
                worst = worst.max((g[k] - want[k]).abs());
            }
            if spp >= 16 && s < 16 {
                // Basu–Owen's level-2 sub-triangle is named by the sample's first two
                // base-4 digits: 16 samples, 16 distinct digit pairs.
                let key = (u >> 28) as usize;
                assert!(
                    !cells[key],
                    "pixel {pixel}: two samples in one level-2 cell"
                );
                cells[key] = true;
            }
        }
    }
    assert!(
        worst <= tolerance,
        "a point {worst} from the crate's (tolerance {tolerance})"
    );
    println!(
        "{pixels} pixels x {spp} samples = {} light samples in {:.1} ms (dispatch and read-back); \
         every sample word equal to the crate's, points within {worst:e} of Triangle::point \
         (tolerance {tolerance:e}), one sample per level-2 sub-triangle in each pixel's first 16",
        u64::from(pixels) * u64::from(spp),
        elapsed.as_secs_f64() * 1e3
    );
    for (k, p) in got.iter().take(4).enumerate() {
        println!(
            "pixel 0 sample {k}: ({:.6}, {:.6}, {:.6})",
            p[0], p[1], p[2]
        );
    }
}
