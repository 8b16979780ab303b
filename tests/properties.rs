//! Property tests: every public entry point against its documented contract
//! (`tests/invariants/`), on random inputs biased towards the extremes.
//!
//! The same checks run under the fuzzers (`fuzz/`); here they run on every `cargo test`.
//! Inputs are raw bit patterns, so the `f32` forms see NaN, infinities, subnormals and
//! negative zero, and the point constructors see the edges and corners of the triangle.

mod invariants;

use invariants::{
    area, barycentric, basu_owen, bits, generators, low_distortion, mesh, sample_format, sequences,
    spherical, square_root, vertices,
};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use trisample::generators::scramble::Randomization;

fn config() -> ProptestConfig {
    ProptestConfig {
        // Miri interprets every instruction: a few cases per property still run each path.
        cases: if cfg!(miri) { 2 } else { 2048 },
        // No regression files: Miri's isolation forbids the file system, and the fuzz
        // corpus is where found inputs are kept.
        failure_persistence: None,
        // A fixed seed: CI runs the same cases every time (the fuzzers explore).
        rng_seed: RngSeed::Fixed(0x7215_a3b1),
        ..ProptestConfig::default()
    }
}

/// A `u32` bit pattern that is often an edge case: 0, 1, `2^31`, all ones, near a power
/// of two, an `f32` special value (NaN, ±∞, ±0, 1.0, subnormals), or anything.
fn word() -> impl Strategy<Value = u32> {
    prop_oneof![
        4 => any::<u32>(),
        1 => prop::sample::select(vec![
            0,
            1,
            2,
            u32::MAX,
            u32::MAX - 1,
            1 << 31,
            (1 << 31) - 1,
            (1 << 31) + 1,
            f32::NAN.to_bits(),
            (-f32::NAN).to_bits(),
            f32::INFINITY.to_bits(),
            f32::NEG_INFINITY.to_bits(),
            (-0.0f32).to_bits(),
            1.0f32.to_bits(),
            (1.0f32 - f32::EPSILON / 2.0).to_bits(),
            f32::MIN_POSITIVE.to_bits(),
            f32::MAX.to_bits(),
        ]),
        1 => (0..32u32, any::<bool>()).prop_map(|(k, below)| {
            (1u32 << k).wrapping_sub(u32::from(below))
        }),
    ]
}

fn randomization() -> impl Strategy<Value = Randomization> {
    prop_oneof![
        Just(Randomization::None),
        word().prop_map(Randomization::CranleyPatterson),
        word().prop_map(Randomization::Xor),
        word().prop_map(Randomization::Owen2),
        word().prop_map(Randomization::Owen4),
    ]
}

fn word64() -> impl Strategy<Value = u64> {
    prop_oneof![
        4 => any::<u64>(),
        1 => prop::sample::select(vec![0, 1, u64::MAX, u64::MAX - 1, 1 << 63]),
        1 => (word(), word()).prop_map(|(hi, lo)| u64::from(hi) << 32 | u64::from(lo)),
    ]
}

/// A small mesh: positions from small integers (as f32 bit patterns and as i32), often
/// degenerate, and indices mostly in range.
fn small_mesh() -> impl Strategy<Value = (Vec<[i32; 3]>, Vec<[u32; 3]>)> {
    (1..8usize).prop_flat_map(|p| {
        (
            prop::collection::vec(prop::array::uniform3(-4..5i32), p),
            prop::collection::vec(
                prop::array::uniform3(prop_oneof![20 => 0..p as u32, 1 => any::<u32>()]),
                0..10,
            ),
        )
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn triangle_area_is_within_the_derived_bound_of_the_exact_area(v in proptest::array::uniform3(proptest::array::uniform3(word()))) {
        area::check_f32_any(v.map(|p| p.map(f32::from_bits)));
    }

    #[test]
    fn fixed_triangle_area_is_within_6_ulp_of_the_exact_area(v in proptest::array::uniform3(proptest::array::uniform3(any::<i32>()))) {
        area::check_i32(v);
    }

    #[test]
    fn mesh_f32_small_integers_prepare_sample_and_apportion(
        (pos, idx) in small_mesh(),
        extra in 0..3usize,
        samples in prop::collection::vec(word64(), 0..8),
        n in 0..300u16,
    ) {
        let bits: Vec<[u32; 3]> = pos.iter().map(|p| p.map(|x| (x as f32).to_bits())).collect();
        let table_len = (idx.len() + extra).saturating_sub(1);
        mesh::f32_mesh(&bits, &idx, table_len, &samples, n);
        mesh::f32_mesh(&bits, &idx, idx.len() + extra, &samples, n);
    }

    #[test]
    fn mesh_f32_any_bits_prepare_and_sample(
        pos in prop::collection::vec(prop::array::uniform3(word()), 1..6),
        idx in prop::collection::vec(prop::array::uniform3(0..6u32), 1..6),
        samples in prop::collection::vec(word64(), 0..8),
        n in 0..100u16,
    ) {
        mesh::f32_mesh(&pos, &idx, idx.len(), &samples, n);
    }

    #[test]
    fn mesh_i32_prepare_sample_and_apportion(
        (pos, idx) in small_mesh(),
        big in prop::collection::vec(prop::array::uniform3(word()), 0..4),
        samples in prop::collection::vec(word64(), 0..8),
        n in 0..300u16,
    ) {
        mesh::i32_mesh(&pos, &idx, idx.len(), &samples, n);
        let mut wide = pos.clone();
        wide.extend(big.iter().map(|v| v.map(|x| x as i32)));
        mesh::i32_mesh(&wide, &idx, idx.len(), &samples, n);
        mesh::table_len(idx.len());
    }

    #[test]
    fn barycentric_constructors_enforce_the_exact_sum(a in word(), b in word(), c in word()) {
        barycentric::constructors(a, b, c);
        // Triples that do sum to one, to exercise the accepting path as often.
        barycentric::constructors(a, b, a.wrapping_add(b).wrapping_neg());
    }

    #[test]
    fn barycentric64_constructors_enforce_the_exact_sum(a in word64(), b in word64(), c in word64()) {
        barycentric::constructors_64(a, b, c);
        barycentric::constructors_64(a, b, a.wrapping_add(b).wrapping_neg());
    }

    #[test]
    fn sample_from_f32_is_floor_of_u_times_2_32_clamped(bits in word()) {
        sample_format::from_f32(bits);
    }

    #[test]
    fn sample_from_f32_is_monotone(a in word(), b in word()) {
        sample_format::from_f32_monotone(a, b);
    }

    #[test]
    fn sample_to_f32_stays_below_one_and_round_trips(u in word()) {
        sample_format::to_f32(u);
    }

    #[test]
    fn sample_to_f32_is_monotone(a in word(), b in word()) {
        sample_format::to_f32_monotone(a, b);
    }

    #[test]
    fn basu_owen_sample_is_inside_sums_to_one_and_inverts(u in word()) {
        basu_owen::sample(u);
    }

    #[test]
    fn basu_owen_sample_64_is_inside_sums_to_one_and_inverts(u in word64()) {
        basu_owen::sample_64(u);
    }

    #[test]
    fn basu_owen_invert_finds_the_documented_cell(x in word(), y in word()) {
        basu_owen::invert(x, y);
    }

    #[test]
    fn basu_owen_invert_64_finds_the_documented_cell(x in word64(), y in word64()) {
        basu_owen::invert_64(x, y);
    }

    #[test]
    fn basu_owen_sample_f32_is_finite_inside_and_correctly_rounded(bits in word()) {
        basu_owen::sample_f32(bits);
    }

    #[test]
    fn basu_owen_barycentric_from_f32_follows_its_rules(a in word(), b in word()) {
        basu_owen::barycentric_from_f32(a, b);
    }

    #[test]
    fn basu_owen_invert_f32_is_a_finite_sample_of_the_clamped_point(a in word(), b in word()) {
        basu_owen::invert_f32(a, b);
    }

    #[test]
    fn basu_owen_sample_slice_is_the_scalar_map(
        input in prop::collection::vec(word(), 0..6), extra in 0..3usize, shorter in any::<bool>(),
    ) {
        let len = if shorter { input.len().saturating_sub(extra) } else { input.len() + extra };
        basu_owen::sample_slice(&input, len);
    }

    #[test]
    fn basu_owen_sample_f32_slice_is_the_scalar_map(
        input in prop::collection::vec(word(), 0..6), len in 0..7usize,
    ) {
        basu_owen::sample_f32_slice(&input, len);
        basu_owen::sample_f32_slice(&input, input.len());
    }

    #[test]
    fn basu_owen_invert_slice_is_the_scalar_map(
        input in prop::collection::vec((word(), word()), 0..6), len in 0..7usize,
    ) {
        basu_owen::invert_slice(&input, len);
        basu_owen::invert_slice(&input, input.len());
    }

    #[test]
    fn pcg32_next_below_is_lemires_unbiased_rule(
        seed in word64(), stream in word64(), bounds in prop::collection::vec(word(), 0..8),
    ) {
        generators::pcg32(seed, stream, &bounds);
    }

    #[test]
    fn hash32_is_a_bijection(x in word(), other in word(), b in word()) {
        generators::hash(x, other, b);
        generators::hash(x, x ^ 1, b);
    }

    #[test]
    fn bit_permutations_match_their_plain_definitions(x in word64()) {
        bits::permutations(x);
    }

    #[test]
    fn sample_from_f64_is_floor_of_u_times_2_64_clamped(bits in word64()) {
        sample_format::from_f64(bits);
    }

    #[test]
    fn square_root_sample_rounds_as_documented_and_round_trips(u0 in word(), u1 in word()) {
        square_root::sample(u0, u1);
    }

    #[test]
    fn square_root_invert_is_the_documented_formula(x in word(), y in word()) {
        square_root::invert(x, y);
    }

    #[test]
    fn uniform_f32_forms_are_finite_and_in_range(a in word(), b in word(), c in word()) {
        square_root::sample_f32(a, b);
        square_root::invert_f32([a, b, c]);
    }

    #[test]
    fn uniform_slices_are_the_scalar_maps(
        input in prop::collection::vec((word(), word()), 0..6), len in 0..7usize,
    ) {
        square_root::slices(&input, len);
        square_root::slices(&input, input.len());
    }

    #[test]
    fn low_distortion_round_trips_both_ways(u0 in word(), u1 in word(), x in word(), y in word()) {
        low_distortion::sample(u0, u1);
        low_distortion::invert(x, y);
        // Pairs on the diagonal u0 = u1 and next to it, where the fold changes sides.
        low_distortion::sample(u0, u0);
        low_distortion::sample(u0, u0.wrapping_add(1));
    }

    #[test]
    fn low_distortion_f32_forms_are_finite_and_in_range(a in word(), b in word(), c in word()) {
        low_distortion::sample_f32(a, b);
        low_distortion::invert_f32([a, b, c]);
    }

    #[test]
    fn low_distortion_slices_are_the_scalar_maps(
        input in prop::collection::vec((word(), word()), 0..6), len in 0..7usize,
    ) {
        low_distortion::slices(&input, len);
        low_distortion::slices(&input, input.len());
    }

    #[test]
    fn vertices_point_is_the_exactly_rounded_combination(
        x in word(), y in word(), t2 in prop::array::uniform3(prop::array::uniform2(word())),
        t3 in prop::array::uniform3(prop::array::uniform3(word())),
    ) {
        vertices::point_fixed(x, y, t2.map(|v| v.map(|c| c as i32)));
        vertices::point_fixed(x, y, t3.map(|v| v.map(|c| c as i32)));
        // Degenerate: all three vertices equal, or collinear.
        vertices::point_fixed(x, y, [t2[0].map(|c| c as i32); 3]);
        let [a, b] = t2[0].map(|c| c as i32 / 2);
        vertices::point_fixed(x, y, [[a, b], [0, 0], [a.wrapping_neg(), b.wrapping_neg()]]);
    }

    #[test]
    fn vertices_point_f32_is_none_only_for_non_finite_vertices(
        b in prop::array::uniform3(word()),
        t2 in prop::array::uniform3(prop::array::uniform2(word())),
        t3 in prop::array::uniform3(prop::array::uniform3(word())),
    ) {
        vertices::point_f32(b, t2);
        vertices::point_f32(b, t3);
        vertices::point_f32(b, [t2[0]; 3]);
    }

    #[test]
    fn generators_share_fill_and_collect_heapless(seed: u32, count: u8, out_len: u8) {
        generators::generator_shape(seed, count, out_len);
    }

    #[test]
    fn world_triangles_from_any_vertices(
        t in prop::array::uniform3(prop::array::uniform3(word())),
        nice in prop::array::uniform3(prop::array::uniform3(-100.0f32..100.0)),
        u in word(), pair in prop::array::uniform2(word()), p in prop::array::uniform3(word()),
    ) {
        vertices::world_triangle(t, u, pair, p);
        vertices::world_triangle(nice.map(|v| v.map(f32::to_bits)), u, pair, p);
    }

    #[test]
    fn vertices_slices_are_the_scalar_maps(
        input in prop::collection::vec((word(), word()), 0..6), len in 0..7usize,
        t in prop::array::uniform3(prop::array::uniform2(word())),
    ) {
        let fixed = t.map(|v| v.map(|c| c as i32));
        vertices::slices(&input, len, fixed, t);
        vertices::slices(&input, input.len(), fixed, t);
    }

    #[test]
    fn radical_inverses_match_digit_reversal_and_invert(i in word()) {
        sequences::radical_inverses(i);
    }

    #[test]
    fn scrambles_are_nested_bijections(u in word(), w in word(), shared in 0..33u32, seed in word()) {
        sequences::scrambles(u, w, shared, seed);
    }

    #[test]
    fn sobol_dimension1_is_pascals_matrix(i in word()) {
        sequences::sobol(i);
    }

    #[test]
    fn sobol_blocks_are_nets(block in word(), m in 0..9u32, r in randomization()) {
        sequences::sobol_net(block, m, r);
    }

    #[test]
    fn sequence_adapters_never_wrap_or_overrun(
        r in randomization(), start in word(), len in 0..64usize,
        indices in prop::collection::vec(word(), 0..6), out_len in 0..7usize,
    ) {
        sequences::sequences(r, start, len, &indices, out_len);
        sequences::sequences(r, u32::MAX - (len as u32) / 2, len, &indices, indices.len());
    }

    #[test]
    fn stratified_samples_stay_in_their_strata(
        seed in word(), count in word(), nx in word(), ny in word(), take in any::<u8>(), out_len in any::<u8>(),
    ) {
        generators::stratified_1d(seed, count, take);
        generators::stratified_1d(seed, count % 300, take);
        generators::stratified_2d(seed, nx, ny, take, out_len);
        generators::stratified_2d(seed, nx % 20, ny % 20, take, out_len);
    }

    #[test]
    fn random_streams_are_consecutive_pcg32_words(seed in word(), len in any::<u8>()) {
        generators::random_streams(seed, len);
    }

    #[test]
    fn pmj02_errors_or_nets(bn in any::<bool>(), seed in word(), len in any::<u16>(), scratch in word()) {
        generators::pmj(bn, seed, len % 130, scratch);
    }

    #[test]
    fn toroidal_distance_is_the_shorter_way_round(a in prop::array::uniform2(word()), b in prop::array::uniform2(word())) {
        generators::toroidal(a, b);
    }

    #[test]
    fn collect_heapless_refuses_more_than_its_capacity(items in prop::collection::vec(word(), 0..12)) {
        generators::collect(&items);
    }

    #[test]
    fn spherical_triangles_from_any_directions(
        v in prop::array::uniform3(prop::array::uniform3(word())),
        nice in prop::array::uniform3(prop::array::uniform3(-1.0f32..1.0)),
        u in prop::array::uniform2(word()), s in word(), w in prop::array::uniform3(word()),
    ) {
        spherical::triangle(v, u, s, w);
        // Directions drawn from the cube, so most triangles are proper ones.
        spherical::triangle(nice.map(|p| p.map(f32::to_bits)), u, s, w);
        spherical::triangle(nice.map(|p| p.map(f32::to_bits)), [s, s.rotate_left(9)], s, w);
    }

    #[test]
    fn spherical_slices_are_the_scalar_maps(
        nice in prop::array::uniform3(prop::array::uniform3(-1.0f32..1.0)),
        input in prop::collection::vec(word(), 0..6), len in 0..7usize,
    ) {
        let v = nice.map(|p| p.map(f32::to_bits));
        spherical::slices(v, &input, len);
        spherical::slices(v, &input, input.len());
    }

    #[test]
    fn blue_noise_offsets_tile_and_match_the_table(
        x in word(), y in word(), dim in word(), seed in word(), len in any::<u8>(),
    ) {
        generators::blue_noise(x, y, dim, seed, len);
        generators::blue_noise(x, y, dim % 4, seed, len);
    }

    #[test]
    fn rotated_lattice_has_count_distinct_interior_points(count in word()) {
        generators::lattice(count);
        generators::lattice(count % 300);
    }

    #[test]
    fn basu_owen_sample_64_f64_is_finite_inside_and_rounded(bits in word64()) {
        basu_owen::sample_64_f64(bits);
    }

    #[test]
    fn basu_owen_64_slices_are_the_scalar_maps(
        input in prop::collection::vec(word64(), 0..6), len in 0..7usize,
    ) {
        basu_owen::slices_64(&input, len);
        basu_owen::slices_64(&input, input.len());
    }
}
