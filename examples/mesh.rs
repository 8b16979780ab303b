//! Points on a mesh by area, with exact counts: a floor, a wall, a thin sliver and a
//! degenerate triangle, sampled with exactly `N` points, each triangle getting its
//! area's share within one, and the points stratified inside each triangle.
//!
//! ```text
//! cargo run --example mesh
//! ```
//!
//! Prints, per triangle, its vertices, area, quota `N·area/total` and count, and the
//! counts over its four level-1 sub-triangles (each `⌊count/4⌋` or `⌈count/4⌉`); then
//! the first points. `tools/check_examples.py` recomputes the areas and quotas from
//! the printed vertices and checks the counts and points against them.

use trisample::{Mesh, MeshSample, Triangle};

/// The number of points.
const N: u64 = 1000;

fn main() -> Result<(), trisample::Error> {
    let positions: [[f32; 3]; 8] = [
        [0.0, 0.0, 0.0],
        [2.0, 0.0, 0.0],
        [2.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
        [0.0, 1.5, 0.0],
        [1.0, 0.0, 0.0],
        [2.0, 0.25, 0.5],
        [2.0, 0.0, 0.5],
    ];
    let indices: [[u32; 3]; 6] = [
        [0, 1, 2], // floor, first half
        [0, 2, 3], // floor, second half
        [0, 1, 4], // wall
        [0, 5, 1], // degenerate: three collinear points, never chosen
        [1, 2, 6], // a sliver leaning off the floor's edge
        [1, 7, 2], // degenerate again: a point on the segment 1-2
    ];

    // The area table lives in the caller's memory; the mesh borrows everything.
    let mut table = [0u64; trisample::mesh::table_len(6)];
    let mesh = Mesh::new(&positions, &indices, &mut table)?;

    // Exactly N points: the counts per triangle, then the points, triangle by triangle.
    let mut counts = [0u64; 6];
    let mut out = vec![MeshSample::default(); N as usize];
    // A Cranley–Patterson shift of the strata (any u64; 0 starts each triangle at its
    // centroid).
    let written = mesh.sample_exact(N, 0x2545_f491_4f6c_dd1d, &mut counts, &mut out)?;
    assert_eq!(written, N as usize);

    println!("points {N} total_area {}", mesh.total_area());
    for (t, &tri) in indices.iter().enumerate() {
        let v = tri.map(|i| positions[i as usize]);
        let area = f64::from(Triangle::new(v)?.area());
        let quota = N as f64 * area / mesh.total_area();
        // The level-1 sub-triangle of each point: the corner whose weight exceeds 1/2,
        // or the middle one.
        let mut cells = [0u64; 4];
        for s in out.iter().filter(|s| s.triangle == t) {
            let b = s.barycentric.to_f64();
            let cell = b.iter().position(|&w| w > 0.5).unwrap_or(3);
            cells[cell] += 1;
        }
        println!(
            "triangle {t} vertices {v:?} area {area} quota {quota:.3} count {} cells {cells:?}",
            counts[t]
        );
    }
    let sum: u64 = counts.iter().sum();
    println!("sum of counts {sum}");

    // The first two points of each triangle that has points.
    for t in 0..indices.len() {
        for s in out.iter().filter(|s| s.triangle == t).take(2) {
            let b = s.barycentric.to_f64();
            println!(
                "point triangle {t} barycentric {b:?} position {:?}",
                s.point
            );
        }
    }
    Ok(())
}
