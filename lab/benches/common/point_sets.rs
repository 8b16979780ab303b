//! Quality checks run in the bench setup on the generated 2-D point sets (ours and the
//! peers'), so that the timed generators are known to produce what they claim.

use trisample::generators::pmj::toroidal_d2;

/// Whether `points` (`2^m` of them, 0.32 fixed point) form a `(0, m, 2)`-net in base 2:
/// every elementary interval `2^-a × 2^-b` with `a + b = m` holds exactly one point.
pub fn is_02_net(points: &[[u32; 2]]) -> bool {
    let n = points.len();
    if !n.is_power_of_two() {
        return false;
    }
    let m = n.trailing_zeros();
    (0..=m).all(|a| {
        let b = m - a;
        let mut seen = vec![false; n];
        points.iter().all(|&[x, y]| {
            // Column: the top `a` bits of x; row: the top `b` bits of y.
            let col = if a == 0 { 0 } else { (x >> (32 - a)) as usize };
            let row = if b == 0 { 0 } else { (y >> (32 - b)) as usize };
            !std::mem::replace(&mut seen[(row << a) | col], true)
        })
    })
}

/// Nearest-neighbour distances (toroidal) of a point set with one point in each cell of
/// the `√n × √n` grid (true of every `(0, 2m, 2)`-net), in units of the cell side
/// `1/√n`: `(minimum, mean)`. Exact: a point's nearest neighbour is within `2√2` cells
/// (its neighbour cell holds a point), so searching cells up to 4 away finds it.
pub fn nearest_neighbour_distances(points: &[[u32; 2]]) -> (f64, f64) {
    let n = points.len();
    let side = (n as f64).sqrt() as usize;
    assert_eq!(side * side, n, "an even power of two");
    let shift = 32 - side.trailing_zeros();
    let cell = |p: [u32; 2]| ((p[0] >> shift) as usize, (p[1] >> shift) as usize);
    let mut grid = vec![usize::MAX; n];
    for (i, &p) in points.iter().enumerate() {
        let (cx, cy) = cell(p);
        assert_eq!(grid[cy * side + cx], usize::MAX, "two points in one cell");
        grid[cy * side + cx] = i;
    }
    let unit = 2f64.powi(32) / side as f64;
    let (mut min, mut sum) = (f64::INFINITY, 0.0);
    for (i, &p) in points.iter().enumerate() {
        let (cx, cy) = cell(p);
        let mut best = u64::MAX;
        for dy in -4i64..=4 {
            for dx in -4i64..=4 {
                let x = (cx as i64 + dx).rem_euclid(side as i64) as usize;
                let y = (cy as i64 + dy).rem_euclid(side as i64) as usize;
                let j = grid[y * side + x];
                if j != i && j != usize::MAX {
                    best = best.min(toroidal_d2(p, points[j]));
                }
            }
        }
        let d = (best as f64).sqrt() / unit;
        min = min.min(d);
        sum += d;
    }
    (min, sum / n as f64)
}
