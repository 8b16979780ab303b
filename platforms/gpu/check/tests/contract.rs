//! The GPU's runner of the contract suite (tests/contract/README.md): the cases of
//! tests/contract/cases.txt whose ops the WGSL library has, run through wgpu in one
//! dispatch of the self-check kernel.
//!
//! - `basu_owen_sample`: `trisample_basu_owen_sample(u)`; a token a `u32` cannot hold
//!   (`-1`, `1.9`, `abc`, `4294967296`) is not applicable (the type system rejects it).
//! - `basu_owen_invert`: the checked form a shader writes, `trisample_is_point(b)` then
//!   `trisample_basu_owen_invert(b)`: `error not_a_point` when the words are no point.
//!   Fewer or more than three words, or a token no `u32` holds: not applicable.
//! - every other op of [`NO_GPU_FUNCTION`] (areas, spherical triangles, counts of
//!   generated points, light_choice, light sampling, the slice and table ops of the error
//!   fields): not applicable, the library has no such function. An op in neither list
//!   fails the test: this runner must learn every op of the table.

use trisample_gpu_check::{Gpu, check_kernel_wgsl, generate, op, request, run_requests};

/// The table's ops the WGSL library has no function for.
const NO_GPU_FUNCTION: &[&str] = &[
    "triangle_area",
    "triangle_roundtrip",
    "fixed_triangle_area",
    "spherical_solid_angle",
    "van_der_corput4",
    "sobol02",
    "pmj02",
    "light_choice",
    "bilinear_pdf",
    "light_strategy",
    "light_pdf",
    // A shader maps one sample per invocation: no slice, so no length to mismatch.
    "basu_owen_sample_slice",
    "basu_owen_invert_slice",
    "pmj02bn_tables",
];

#[derive(Debug)]
enum Case {
    Sample(u32),
    Invert([u32; 3]),
}

#[test]
fn every_case_the_gpu_can_express_gives_the_tabled_outcome() {
    let table = include_str!("../../../../tests/contract/cases.txt");
    let mut cases = Vec::new();
    let (mut type_na, mut op_na) = (0, 0);
    for line in table.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split('|').map(str::trim).collect();
        let [id, op_name, args, expect] = f[..] else {
            panic!("cases.txt: not four fields: {line}");
        };
        let words: Option<Vec<u32>> = args.split_whitespace().map(|t| t.parse().ok()).collect();
        let case = match (op_name, words.as_deref()) {
            ("basu_owen_sample", Some(&[u])) => Case::Sample(u),
            ("basu_owen_invert", Some(&[a, b, c])) => Case::Invert([a, b, c]),
            ("basu_owen_sample" | "basu_owen_invert", _) => {
                type_na += 1;
                continue;
            }
            (other, _) if NO_GPU_FUNCTION.contains(&other) => {
                op_na += 1;
                continue;
            }
            (other, _) => panic!("{id}: cases.txt has op {other}, which this runner does not know"),
        };
        cases.push((id, case, expect));
    }
    let mut requests = Vec::new();
    for (_, case, _) in &cases {
        match case {
            Case::Sample(u) => requests.push(request(op::BASU_OWEN_SAMPLE, &[*u])),
            Case::Invert(b) => {
                requests.push(request(op::IS_POINT, b));
                requests.push(request(op::BASU_OWEN_INVERT, b));
            }
        }
    }
    let gpu = Gpu::new();
    let pipeline = gpu.wgsl(&check_kernel_wgsl(), generate::ENTRY);
    let got = run_requests(&gpu, &pipeline, &requests);
    let mut results = got.iter();
    let mut failures = Vec::new();
    for (id, case, expect) in &cases {
        let outcome = match case {
            Case::Sample(_) => {
                let r = results.next().unwrap();
                format!("words {} {} {}", r[0], r[1], r[2])
            }
            Case::Invert(_) => {
                let is_point = results.next().unwrap()[0];
                let u = results.next().unwrap()[0];
                if is_point == 1 {
                    format!("words {u}")
                } else {
                    "error not_a_point".into()
                }
            }
        };
        if outcome != expect.split_whitespace().collect::<Vec<_>>().join(" ") {
            failures.push(format!("{id}: expected {expect}, got {outcome} ({case:?})"));
        }
    }
    assert!(
        failures.is_empty(),
        "contract failures on the GPU:\n{}",
        failures.join("\n")
    );
    // Both ops ran, valid and invalid sums included: the suite cannot pass by skipping.
    let samples = cases
        .iter()
        .filter(|(_, c, _)| matches!(c, Case::Sample(_)))
        .count();
    let inverts = cases.len() - samples;
    assert!(
        samples >= 4 && inverts >= 3,
        "{samples} samples, {inverts} inverts applied"
    );
    println!(
        "contract (gpu, {}): {} applied ({samples} basu_owen_sample, {inverts} basu_owen_invert), \
         {type_na} not applicable (types), {op_na} not applicable (no GPU function)",
        gpu.info.name,
        cases.len()
    );
}
