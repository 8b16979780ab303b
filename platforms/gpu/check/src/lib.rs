//! The checks of trisample-gpu: a small wgpu harness that runs WGSL (or GLSL, or SPIR-V)
//! compute kernels on buffers of `u32`, and the generator of `generated/` (naga).
//!
//! Kernels follow one convention: binding 0 is the input `array<u32>`, binding 1 the
//! output `array<u32>`, binding 2 a `vec4<u32>` uniform whose `x` is the number of items
//! in this dispatch; an item reads `in_words` words and writes `out_words` words.

pub mod generate;

use std::time::{Duration, Instant};

/// A wgpu device and queue, with the adapter that gave them.
pub struct Gpu {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The adapter (name, driver, backend).
    pub info: wgpu::AdapterInfo,
    limits: wgpu::Limits,
}

/// How a kernel's items read and write the buffers.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Input words per item.
    pub in_words: usize,
    /// Output words per item.
    pub out_words: usize,
    /// The kernel's workgroup size (items per workgroup, 1-D).
    pub workgroup: u32,
}

impl Gpu {
    /// The first adapter wgpu finds (any backend; `WGPU_BACKEND`, `WGPU_ADAPTER_NAME`
    /// select one). Panics, saying so, when there is none: a check that cannot run must
    /// not pass.
    pub fn new() -> Self {
        // The primary backends (Vulkan, Metal, D3D12) unless WGPU_BACKEND says otherwise:
        // probing GL only adds noise on a headless machine.
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        if std::env::var_os("WGPU_BACKEND").is_none() {
            desc.backends = wgpu::Backends::PRIMARY;
        }
        let instance = wgpu::Instance::new(desc);
        let options = wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::from_env()
                .unwrap_or(wgpu::PowerPreference::HighPerformance),
            ..Default::default()
        };
        let adapter = match pollster::block_on(instance.request_adapter(&options)) {
            Ok(a) => a,
            Err(e) => panic!(
                "NO GPU ADAPTER FOUND ({e}): these checks need a Vulkan, Metal, D3D12 or GL \
                 implementation. On Debian install lavapipe (CPU Vulkan): \
                 apt-get install mesa-vulkan-drivers (.ci/steps/07-setup-gpu.sh)"
            ),
        };
        let info = adapter.get_info();
        let limits = adapter.limits();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("trisample-gpu-check"),
            required_limits: limits.clone(),
            ..Default::default()
        }))
        .expect("request_device");
        Self {
            device,
            queue,
            info,
            limits,
        }
    }

    /// "name (driver driver_info, backend)".
    pub fn describe(&self) -> String {
        format!(
            "{} ({} {}, {:?}, {:?})",
            self.info.name,
            self.info.driver,
            self.info.driver_info,
            self.info.backend,
            self.info.device_type
        )
    }

    /// A compute pipeline from WGSL source; panics with naga's message on an error.
    pub fn wgsl(&self, source: &str, entry: &str) -> wgpu::ComputePipeline {
        self.pipeline(wgpu::ShaderSource::Wgsl(source.into()), entry)
    }

    /// A compute pipeline from any shader source.
    pub fn pipeline(&self, source: wgpu::ShaderSource<'_>, entry: &str) -> wgpu::ComputePipeline {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(entry),
                source,
            });
        let pipeline = self
            .device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: None,
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            });
        if let Some(e) = pollster::block_on(scope.pop()) {
            panic!("shader {entry}: {e}");
        }
        pipeline
    }

    /// Items per dispatch: what the buffer limits and 65,535 workgroups allow, at most
    /// 2^22.
    pub fn batch(&self, layout: Layout) -> usize {
        let words = layout.in_words.max(layout.out_words).max(1) as u64;
        let by_binding = self.limits.max_storage_buffer_binding_size / (4 * words);
        let by_buffer = self.limits.max_buffer_size / (4 * words);
        let by_groups = 65_535 * u64::from(layout.workgroup);
        by_binding.min(by_buffer).min(by_groups).min(1 << 22) as usize
    }

    /// Runs `pipeline` on `input` (`in_words` per item), in batches; returns the output
    /// words (`out_words` per item).
    pub fn run(&self, pipeline: &wgpu::ComputePipeline, layout: Layout, input: &[u32]) -> Vec<u32> {
        self.run_timed(pipeline, layout, input).0
    }

    /// [`Gpu::run`], also returning the time spent in submit-to-completion of the
    /// dispatches alone (uploads and read-backs excluded).
    pub fn run_timed(
        &self,
        pipeline: &wgpu::ComputePipeline,
        layout: Layout,
        input: &[u32],
    ) -> (Vec<u32>, Duration) {
        assert!(layout.in_words > 0 && input.len().is_multiple_of(layout.in_words));
        let n = input.len() / layout.in_words;
        let batch = self.batch(layout);
        let mut out = Vec::with_capacity(n * layout.out_words);
        let mut busy = Duration::ZERO;
        let mut start = 0;
        while start < n {
            let count = batch.min(n - start);
            let chunk = &input[start * layout.in_words..(start + count) * layout.in_words];
            let (words, t) = self.dispatch(pipeline, layout, chunk, count, 1);
            busy += t;
            out.extend_from_slice(&words);
            start += count;
        }
        (out, busy)
    }

    /// One batch, dispatched `repeat` times (a bench's repetitions); returns the output
    /// and the wall time from the first submit to the last completion.
    pub fn dispatch(
        &self,
        pipeline: &wgpu::ComputePipeline,
        layout: Layout,
        input: &[u32],
        count: usize,
        repeat: u32,
    ) -> (Vec<u32>, Duration) {
        use wgpu::util::DeviceExt;
        let d = &self.device;
        let storage = wgpu::BufferUsages::STORAGE;
        let in_buf = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("input"),
            contents: &words_to_bytes(input),
            usage: storage,
        });
        let out_size = (count * layout.out_words * 4).max(4) as u64;
        let out_buf = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("output"),
            size: out_size,
            usage: storage | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let read_buf = d.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: out_size,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let params = d.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("params"),
            contents: &words_to_bytes(&[count as u32, 0, 0, 0]),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let bind = d.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: in_buf.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: out_buf.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: params.as_entire_binding(),
                },
            ],
        });
        let groups = (count as u32).div_ceil(layout.workgroup).max(1);
        // Make sure the uploads are done before the clock starts.
        self.queue.submit([]);
        d.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let t0 = Instant::now();
        for _ in 0..repeat.max(1) {
            let mut enc = d.create_command_encoder(&Default::default());
            {
                let mut pass = enc.begin_compute_pass(&Default::default());
                pass.set_pipeline(pipeline);
                pass.set_bind_group(0, &bind, &[]);
                pass.dispatch_workgroups(groups, 1, 1);
            }
            self.queue.submit([enc.finish()]);
        }
        d.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let elapsed = t0.elapsed();
        let mut enc = d.create_command_encoder(&Default::default());
        enc.copy_buffer_to_buffer(&out_buf, 0, &read_buf, 0, out_size);
        self.queue.submit([enc.finish()]);
        let slice = read_buf.slice(..);
        slice.map_async(wgpu::MapMode::Read, |r| r.expect("map"));
        d.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let bytes = slice.get_mapped_range().expect("mapped range");
        let mut words: Vec<u32> = bytes
            .chunks_exact(4)
            .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect();
        drop(bytes);
        read_buf.unmap();
        words.truncate(count * layout.out_words);
        (words, elapsed)
    }
}

impl Default for Gpu {
    fn default() -> Self {
        Self::new()
    }
}

/// Little-endian bytes of words.
pub fn words_to_bytes(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// The library followed by a 1-D kernel `main` with the harness's bindings: `body` runs
/// with `i` (the item), `input`, `output` in scope.
pub fn kernel(body: &str, workgroup: u32) -> String {
    format!(
        "{lib}
@group(0) @binding(0) var<storage, read> input: array<u32>;
@group(0) @binding(1) var<storage, read_write> output: array<u32>;
@group(0) @binding(2) var<uniform> params: vec4<u32>;

@compute @workgroup_size({workgroup})
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    let i = id.x;
    if i >= params.x {{
        return;
    }}
{body}
}}
",
        lib = trisample_gpu::WGSL
    )
}

/// The library with the self-check kernel (entry point `trisample_check_main`).
pub fn check_kernel_wgsl() -> String {
    format!(
        "{}\n{}",
        trisample_gpu::WGSL,
        trisample_gpu::CHECK_KERNEL_WGSL
    )
}

/// The self-check kernel's layout: 16 words in, 4 out, workgroups of 64.
pub const CHECK_LAYOUT: Layout = Layout {
    in_words: 16,
    out_words: 4,
    workgroup: 64,
};

/// A small deterministic generator for test inputs (SplitMix32-like; the crate's own
/// generators are what is under test, so they are not used to make inputs).
#[derive(Clone, Debug)]
pub struct Inputs(u64);

impl Inputs {
    /// A stream from a seed.
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next word.
    pub fn next_u32(&mut self) -> u32 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as u32
    }
}

/// `n` samples spread over the whole `u32` range: item `k` has the top bits of
/// `k·2^32/n` (every prefix of `log2 n` bits exactly once when `n` is a power of two)
/// and random low bits, then the edges `0, 1, 2, u32::MAX - 1, u32::MAX` and every power
/// of two.
pub fn spread(n: usize, seed: u64) -> Vec<u32> {
    let mut rng = Inputs::new(seed);
    let bits = usize::BITS - n.max(2).leading_zeros() - 1;
    let low_mask = if bits >= 32 { 0 } else { u32::MAX >> bits };
    let mut v: Vec<u32> = (0..n)
        .map(|k| ((k as u64) << (32 - bits.min(32))) as u32 | (rng.next_u32() & low_mask))
        .collect();
    v.extend([0, 1, 2, u32::MAX - 1, u32::MAX]);
    v.extend((0..32).map(|b| 1u32 << b));
    v.extend((0..32).map(|b| (1u32 << b).wrapping_sub(1)));
    v
}

/// The self-check kernel's op codes (`trisample_check.wgsl`).
pub mod op {
    #![allow(missing_docs)]
    pub const BASU_OWEN_SAMPLE: u32 = 0;
    pub const BASU_OWEN_INVERT: u32 = 1;
    pub const IS_POINT: u32 = 2;
    pub const SQUARE_ROOT_SAMPLE: u32 = 3;
    pub const SQUARE_ROOT_INVERT: u32 = 4;
    pub const LOW_DISTORTION_SAMPLE: u32 = 5;
    pub const LOW_DISTORTION_INVERT: u32 = 6;
    pub const VAN_DER_CORPUT_BASE4: u32 = 7;
    pub const VAN_DER_CORPUT_BASE2: u32 = 8;
    pub const OWEN_BASE4: u32 = 9;
    pub const OWEN_BASE2: u32 = 10;
    pub const CRANLEY_PATTERSON: u32 = 11;
    pub const DIGIT_XOR: u32 = 12;
    pub const SOBOL02: u32 = 13;
    pub const HASH32: u32 = 14;
    pub const HASH32_PAIR: u32 = 15;
    pub const BARYCENTRIC_TO_F32: u32 = 16;
    pub const POINT_F32: u32 = 17;
    /// The ops whose results are bit-exact (all but `POINT_F32`).
    pub const EXACT: [u32; 17] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16];
}

/// The crate's answer to a self-check request (`request[0]` the op), computed by the
/// crate itself: what the GPU must give. `None` where the crate has no answer (an
/// inverse of words that are no point, `POINT_F32`, an unknown op).
pub fn reference(request: &[u32; 16]) -> Option<[u32; 4]> {
    use trisample::generators::{radical_inverse, random, scramble, sobol};
    use trisample::{Barycentric, basu_owen, low_distortion, square_root};
    let [o, a, b, c, ..] = *request;
    let point = Barycentric::from_bits(a, b, c);
    let bary = |p: Barycentric| {
        let [x, y, z] = p.to_bits();
        [x, y, z, 0]
    };
    let one = |x: u32| [x, 0, 0, 0];
    let two = |[x, y]: [u32; 2]| [x, y, 0, 0];
    Some(match o {
        op::BASU_OWEN_SAMPLE => bary(basu_owen::sample(a)),
        op::BASU_OWEN_INVERT => one(basu_owen::invert(point?)),
        op::IS_POINT => one(u32::from(point.is_some())),
        op::SQUARE_ROOT_SAMPLE => bary(square_root::sample([a, b])),
        op::SQUARE_ROOT_INVERT => two(square_root::invert(point?)),
        op::LOW_DISTORTION_SAMPLE => bary(low_distortion::sample([a, b])),
        op::LOW_DISTORTION_INVERT => two(low_distortion::invert(point?)),
        op::VAN_DER_CORPUT_BASE4 => one(radical_inverse::van_der_corput_base4(a)),
        op::VAN_DER_CORPUT_BASE2 => one(radical_inverse::van_der_corput_base2(a)),
        op::OWEN_BASE4 => one(scramble::owen_base4(a, b)),
        op::OWEN_BASE2 => one(scramble::owen_base2(a, b)),
        op::CRANLEY_PATTERSON => one(scramble::cranley_patterson(a, b)),
        op::DIGIT_XOR => one(scramble::digit_xor(a, b)),
        op::SOBOL02 => two(sobol::sobol02(a)),
        op::HASH32 => one(random::hash32(a)),
        op::HASH32_PAIR => one(random::hash32_pair(a, b)),
        op::BARYCENTRIC_TO_F32 => {
            let [x, y, z] = point?.to_f32().map(f32::to_bits);
            [x, y, z, 0]
        }
        _ => return None,
    })
}

/// A request of `op` with arguments `args` (the rest zero).
pub fn request(op: u32, args: &[u32]) -> [u32; 16] {
    let mut r = [0; 16];
    r[0] = op;
    r[1..=args.len()].copy_from_slice(args);
    r
}

/// Requests for every exact op: `per_op` random ones each (inverses on points), plus
/// the golden vectors' inputs where the op has them.
pub fn mixed_requests(per_op: usize, seed: u64) -> Vec<[u32; 16]> {
    let mut rng = Inputs::new(seed);
    let mut out = golden_requests()
        .into_iter()
        .map(|(_, r, _)| r)
        .collect::<Vec<_>>();
    for &o in &op::EXACT {
        for _ in 0..per_op {
            let (a, b) = (rng.next_u32(), rng.next_u32());
            let args = match o {
                op::BASU_OWEN_INVERT
                | op::SQUARE_ROOT_INVERT
                | op::LOW_DISTORTION_INVERT
                | op::BARYCENTRIC_TO_F32
                | op::IS_POINT => random_point(&mut rng).to_vec(),
                _ => vec![a, b],
            };
            out.push(request(o, &args));
        }
    }
    out
}

/// A random valid point's words (b0 + b1 + b2 = 2^32), half of them from the forward
/// maps' images, half uniform words.
pub fn random_point(rng: &mut Inputs) -> [u32; 3] {
    loop {
        let (x, y) = (rng.next_u32(), rng.next_u32());
        let b = match x % 4 {
            0 => trisample::basu_owen::sample(y).to_bits(),
            1 => trisample::square_root::sample([y, rng.next_u32()]).to_bits(),
            2 => trisample::low_distortion::sample([y, rng.next_u32()]).to_bits(),
            _ => {
                let (b0, b1) = (y >> (x >> 30), rng.next_u32() >> (x >> 30));
                [b0, b1, b0.wrapping_add(b1).wrapping_neg()]
            }
        };
        if trisample::Barycentric::from_bits(b[0], b[1], b[2]).is_some() {
            return b;
        }
    }
}

/// The golden vectors (platforms/golden, the crate's own records) as self-check
/// requests: (record name, request, the record's output words).
pub fn golden_requests() -> Vec<(&'static str, [u32; 16], Vec<u32>)> {
    let mut out = Vec::new();
    trisample_golden::for_each_record(&mut |r| {
        let i = r.input;
        let req = match r.name {
            "basu_owen::sample" => request(op::BASU_OWEN_SAMPLE, i),
            "basu_owen::invert" => request(op::BASU_OWEN_INVERT, i),
            // The square-root map's records, under its first name and its new one.
            "square_root::sample" => request(op::SQUARE_ROOT_SAMPLE, i),
            "square_root::invert" => request(op::SQUARE_ROOT_INVERT, i),
            "low_distortion::sample" => request(op::LOW_DISTORTION_SAMPLE, i),
            "low_distortion::invert" => request(op::LOW_DISTORTION_INVERT, i),
            "radical_inverse::van_der_corput_base4" => request(op::VAN_DER_CORPUT_BASE4, i),
            "radical_inverse::van_der_corput_base2" => request(op::VAN_DER_CORPUT_BASE2, i),
            "sobol::sobol02" => request(op::SOBOL02, i),
            "random::hash32" => request(op::HASH32, i),
            "random::hash32_pair" => request(op::HASH32_PAIR, &[i[0], !i[0]]),
            _ => return,
        };
        out.push((r.name, req, r.output.to_vec()));
    });
    out
}

/// Runs requests through a self-check pipeline; returns each request's 4 result words.
pub fn run_requests(
    gpu: &Gpu,
    pipeline: &wgpu::ComputePipeline,
    requests: &[[u32; 16]],
) -> Vec<[u32; 4]> {
    let flat: Vec<u32> = requests.iter().flatten().copied().collect();
    gpu.run(pipeline, CHECK_LAYOUT, &flat)
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect()
}

/// Compares a self-check run with [`reference`]; returns the number compared, or the
/// first mismatches.
pub fn compare_requests(requests: &[[u32; 16]], got: &[[u32; 4]]) -> Result<usize, String> {
    let mut bad = Vec::new();
    let mut compared = 0;
    for (r, g) in requests.iter().zip(got) {
        if let Some(want) = reference(r) {
            compared += 1;
            if *g != want && bad.len() < 10 {
                bad.push(format!(
                    "op {} args {:08x?}: gpu {g:08x?}, crate {want:08x?}",
                    r[0],
                    &r[1..4]
                ));
            }
        }
    }
    if bad.is_empty() {
        Ok(compared)
    } else {
        Err(bad.join("\n"))
    }
}
