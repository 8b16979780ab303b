//! The golden vectors and the translations: the self-check kernel run from WGSL, from
//! the shipped GLSL (reassembled around the kernel, through naga's GLSL front end) and
//! from the shipped SPIR-V, each compared with the crate's golden records and with the
//! crate on 2^16 random requests per op; the committed tests/golden/vectors.txt lines
//! through WGSL; naga's validation of the shipped GLSL and SPIR-V; and generated/
//! current.

use std::sync::OnceLock;
use trisample_gpu_check::generate::{self, Generated};
use trisample_gpu_check::{
    Gpu, check_kernel_wgsl, compare_requests, golden_requests, mixed_requests, run_requests,
};

fn gpu() -> &'static Gpu {
    static GPU: OnceLock<Gpu> = OnceLock::new();
    GPU.get_or_init(|| {
        let g = Gpu::new();
        println!("adapter: {}", g.describe());
        g
    })
}

fn generated() -> &'static Generated {
    static G: OnceLock<Generated> = OnceLock::new();
    G.get_or_init(generate::generate)
}

/// The shipped GLSL inside naga's preamble and kernel: a complete compute shader.
fn reassembled_glsl() -> String {
    generated().glsl.reassemble(trisample_gpu::GLSL)
}

fn check_pipeline(which: &str) -> wgpu::ComputePipeline {
    let gpu = gpu();
    match which {
        "wgsl" => gpu.wgsl(&check_kernel_wgsl(), generate::ENTRY),
        // naga's GLSL front end names the entry point `main`.
        "glsl" => gpu.pipeline(
            wgpu::ShaderSource::Glsl {
                shader: reassembled_glsl().into(),
                stage: wgpu::naga::ShaderStage::Compute,
                defines: &[],
            },
            "main",
        ),
        "spirv" => {
            let words: Vec<u32> = trisample_gpu::SPIRV_CHECK_KERNEL
                .chunks_exact(4)
                .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                .collect();
            gpu.pipeline(wgpu::ShaderSource::SpirV(words.into()), generate::ENTRY)
        }
        _ => unreachable!(),
    }
}

fn golden_through(which: &str) {
    let golden = golden_requests();
    assert!(golden.len() >= 200, "only {} golden records", golden.len());
    let requests: Vec<[u32; 16]> = golden.iter().map(|(_, r, _)| *r).collect();
    let got = run_requests(gpu(), &check_pipeline(which), &requests);
    for ((name, r, want), g) in golden.iter().zip(&got) {
        assert_eq!(
            &g[..want.len()],
            &want[..],
            "{which}: {name} {:08x?}",
            &r[1..4]
        );
    }
    println!("{which}: {} golden records equal", golden.len());
}

fn random_through(which: &str) {
    let requests = mixed_requests(1 << 16, 0x7e57);
    let got = run_requests(gpu(), &check_pipeline(which), &requests);
    let n = compare_requests(&requests, &got).unwrap_or_else(|e| panic!("{which}:\n{e}"));
    println!(
        "{which}: {n} requests over {} ops equal to the crate",
        trisample_gpu_check::op::EXACT.len()
    );
}

#[test]
fn golden_vectors_through_wgsl() {
    golden_through("wgsl");
    random_through("wgsl");
}

#[test]
fn golden_vectors_through_the_shipped_glsl() {
    golden_through("glsl");
    random_through("glsl");
}

#[test]
fn golden_vectors_through_the_shipped_spirv() {
    golden_through("spirv");
    random_through("spirv");
}

/// The golden families the GPU translation does not have (skipped by name, so that a
/// new family fails the test until it is run or listed here).
const NOT_ON_THE_GPU: [&str; 20] = [
    "basu_owen::sample_64",
    "basu_owen::invert_64",
    "basu_owen::sample_f32",
    "basu_owen::invert_f32",
    "random::Pcg32::new",
    "random::Pcg32::from_seed",
    "spherical::solid_angle",
    "spherical::sample",
    "spherical::invert",
    "spherical::sample_basu_owen",
    "spherical::fast::solid_angle",
    "spherical::fast::sample",
    "spherical::fast::invert",
    "spherical::fast::sample_basu_owen",
    "mesh::table",
    "mesh::sample",
    "mesh::apportion",
    "mesh::table_i32",
    "mesh::sample_i32",
    "mesh::apportion_i32",
];

/// The committed tests/golden/vectors.txt (the crate's records that every surface
/// compares with), parsed and run through the WGSL self-check kernel: every line of a
/// family the GPU has.
#[test]
fn the_committed_golden_file_through_wgsl() {
    use trisample_gpu_check::{op, request};
    let file = include_str!("../../../../tests/golden/vectors.txt");
    let words = |s: &str| -> Vec<u32> {
        s.trim_matches(|c| c == '[' || c == ']')
            .split(", ")
            .map(|w| u32::from_str_radix(w, 16).unwrap())
            .collect()
    };
    let mut cases = Vec::new();
    for line in file.lines() {
        let Some((name, rest)) = line.split_once(' ') else {
            continue;
        };
        let Some((input, output)) = rest.split_once(" -> ") else {
            continue;
        };
        let mut i = words(input);
        if name == "random::hash32_pair" {
            // The file records hash32_pair(u, !u) under the input u.
            i.push(!i[0]);
        }
        let o = match name {
            "basu_owen::sample" => op::BASU_OWEN_SAMPLE,
            "basu_owen::invert" => op::BASU_OWEN_INVERT,
            "square_root::sample" => op::SQUARE_ROOT_SAMPLE,
            "square_root::invert" => op::SQUARE_ROOT_INVERT,
            "low_distortion::sample" => op::LOW_DISTORTION_SAMPLE,
            "low_distortion::invert" => op::LOW_DISTORTION_INVERT,
            "radical_inverse::van_der_corput_base4" => op::VAN_DER_CORPUT_BASE4,
            "radical_inverse::van_der_corput_base2" => op::VAN_DER_CORPUT_BASE2,
            "sobol::sobol02" => op::SOBOL02,
            "random::hash32" => op::HASH32,
            "random::hash32_pair" => op::HASH32_PAIR,
            other if NOT_ON_THE_GPU.contains(&other) => continue,
            other => {
                panic!("vectors.txt: family {other} is neither run nor listed in NOT_ON_THE_GPU")
            }
        };
        cases.push((line, request(o, &i), words(output)));
    }
    assert!(
        cases.len() >= 200,
        "only {} lines of vectors.txt ran",
        cases.len()
    );
    let requests: Vec<[u32; 16]> = cases.iter().map(|(_, r, _)| *r).collect();
    let got = run_requests(gpu(), &check_pipeline("wgsl"), &requests);
    for ((line, _, want), g) in cases.iter().zip(&got) {
        assert_eq!(&g[..want.len()], &want[..], "vectors.txt: {line}");
    }
    println!("vectors.txt: {} lines equal on the GPU", cases.len());
}

#[test]
fn generated_files_are_current() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../generated");
    for (name, contents) in generate::FILES.iter().zip(generated().files()) {
        let committed = std::fs::read(dir.join(name)).unwrap();
        assert!(
            committed == contents,
            "generated/{name} is stale: bash platforms/gpu/generate.sh"
        );
    }
}

#[test]
fn naga_validates_the_shipped_glsl_and_spirv() {
    // GLSL: naga's front end parses the reassembled shader; the validator accepts it.
    let glsl = reassembled_glsl();
    let mut frontend = naga::front::glsl::Frontend::default();
    let module = frontend
        .parse(
            &naga::front::glsl::Options::from(naga::ShaderStage::Compute),
            &glsl,
        )
        .unwrap_or_else(|e| panic!("glsl: {}", e.emit_to_string(&glsl)));
    generate::validate(&module).expect("glsl: naga validation");
    // SPIR-V: parsed back and validated.
    let module =
        naga::front::spv::parse_u8_slice(trisample_gpu::SPIRV_CHECK_KERNEL, &Default::default())
            .expect("spirv: parse");
    generate::validate(&module).expect("spirv: naga validation");
    // HLSL and MSL: naga has no front end for them; they are written from the module
    // the validator accepted (generate::module). Check that each holds every function
    // once, with its WGSL name.
    for f in trisample_gpu::FUNCTIONS {
        let name = f.signature[3..].split('(').next().unwrap();
        for (lang, src) in [
            ("glsl", trisample_gpu::GLSL),
            ("hlsl", trisample_gpu::HLSL),
            ("msl", trisample_gpu::MSL),
        ] {
            let defs = src
                .lines()
                .filter(|l| !l.starts_with(' ') && l.contains(&format!(" {name}(")))
                .count();
            assert_eq!(defs, 1, "{lang}: {name} defined {defs} times");
        }
    }
}
