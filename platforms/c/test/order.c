/*
 * The order of the argument checks, on the host and under QEMU: every function that
 * takes a pointer and returns a status checks its arguments in one order (trisample.h,
 * "Conventions"): NULL, then alignment, then length, then overlap, then values, each
 * kind over all its arguments before the next kind. So each function is called with
 * everything wrong at once and must report the first kind:
 *   - one pointer NULL, the others misaligned (and aliased), the count oversized, bad
 *     values: TRISAMPLE_ERROR_NULL; likewise with the others aligned and bad values;
 *   - one pointer misaligned, the count oversized, the buffers aliased, bad values:
 *     TRISAMPLE_ERROR_ALIGNMENT;
 *   - the count oversized, the buffers aliased, bad values: TRISAMPLE_ERROR_LENGTH;
 *   - the buffers aliased, bad values: TRISAMPLE_ERROR_OVERLAP;
 *   - only the bad values: their code (0 for a function that has no bad values).
 * On every error, nothing may be written. Prints one line per failed check and a
 * summary; exits 1 on any failure.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "trisample.h"

#define SLOTS 3
#define SLOT_BYTES 256

/* Each pointer argument gets a slot of storage, 8-aligned (+1 for a misaligned one). */
static union {
  uint64_t align;
  unsigned char bytes[SLOT_BYTES + 8];
} store[SLOTS], before[SLOTS];

typedef int (*call_fn)(void *const p[SLOTS], size_t n);

struct fcase {
  const char *name;
  call_fn call;
  int pointers;      /* pointer arguments, slots 0..pointers-1, in argument order */
  int counted;       /* takes a count n (SIZE_MAX overflows its byte size) */
  int ov_in, ov_out; /* the slots that must not overlap, or -1 */
  size_t value_n;    /* the count used in the other checks */
  int value_error;   /* what the bad values give once the pointers are fine (0: none) */
  const void *in[SLOTS]; /* each slot's bad contents (NULL: left as filler) */
  size_t in_size[SLOTS];
};

/* Bad values. */
static const uint32_t NOT_POINTS[6] = {1, 2, 3, 4, 5, 6};
static const uint64_t NOT_POINTS_64[6] = {1, 2, 3, 4, 5, 6};
static const float NAN_VERTICES[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, NAN}};
static const trisample_spherical_triangle ZERO_VERTEX = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
static const trisample_spherical_triangle NAN_VERTEX = {{NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}};
static const trisample_randomization UNKNOWN = {99, 0};
static const trisample_randomization PLAIN = {TRISAMPLE_RANDOMIZATION_NONE, 0};

#define P(i) (p[i])
#define U32(i) ((uint32_t *)P(i))
#define U64(i) ((uint64_t *)P(i))
#define F32(i) ((float *)P(i))
#define F64(i) ((double *)P(i))
#define I32(i) ((int32_t *)P(i))
#define M33(i) ((float(*)[3])P(i))
#define CM33(i) ((const float(*)[3])P(i))
#define TRI(i) ((trisample_triangle *)P(i))
#define FIX(i) ((trisample_fixed_triangle *)P(i))
#define SPH(i) ((trisample_spherical_triangle *)P(i))
#define PCG(i) ((trisample_pcg32 *)P(i))
#define RND(i) ((trisample_randomization *)P(i))
#define UNUSED (void)n

/* ----- planar ----- */
static int c_bo_invert_checked(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_basu_owen_invert_checked(U32(0), U32(1));
}
static int c_bo_sample_slice(void *const p[SLOTS], size_t n) {
  return trisample_basu_owen_sample_slice(U32(0), n, U32(1));
}
static int c_bo_invert_slice(void *const p[SLOTS], size_t n) {
  return trisample_basu_owen_invert_slice(U32(0), n, U32(1));
}
static int c_bo_sample_64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_basu_owen_sample_64(5, U64(0));
}
static int c_bo_invert_64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_basu_owen_invert_64(U64(0), U64(1));
}
static int c_bo_sample_64_slice(void *const p[SLOTS], size_t n) {
  return trisample_basu_owen_sample_64_slice(U64(0), n, U64(1));
}
static int c_bo_invert_64_slice(void *const p[SLOTS], size_t n) {
  return trisample_basu_owen_invert_64_slice(U64(0), n, U64(1));
}
static int c_bo_sample_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_basu_owen_sample_f32(NAN, F32(0));
}
static int c_bo_sample_64_f64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_basu_owen_sample_64_f64(NAN, F64(0));
}
static int c_bo_sample_f32_slice(void *const p[SLOTS], size_t n) {
  return trisample_basu_owen_sample_f32_slice(F32(0), n, F32(1));
}
static int c_sr_sample(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_square_root_sample(1, 2, U32(0));
}
static int c_sr_invert(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_square_root_invert(U32(0), U32(1));
}
static int c_sr_sample_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_square_root_sample_f32(F32(0), F32(1));
}
static int c_sr_invert_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_square_root_invert_f32(F32(0), F32(1));
}
static int c_sr_sample_slice(void *const p[SLOTS], size_t n) {
  return trisample_square_root_sample_slice(U32(0), n, U32(1));
}
static int c_sr_invert_slice(void *const p[SLOTS], size_t n) {
  return trisample_square_root_invert_slice(U32(0), n, U32(1));
}
static int c_ld_sample(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_low_distortion_sample(1, 2, U32(0));
}
static int c_ld_invert(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_low_distortion_invert(U32(0), U32(1));
}
static int c_ld_sample_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_low_distortion_sample_f32(F32(0), F32(1));
}
static int c_ld_invert_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_low_distortion_invert_f32(F32(0), F32(1));
}
static int c_ld_sample_slice(void *const p[SLOTS], size_t n) {
  return trisample_low_distortion_sample_slice(U32(0), n, U32(1));
}
static int c_ld_invert_slice(void *const p[SLOTS], size_t n) {
  return trisample_low_distortion_invert_slice(U32(0), n, U32(1));
}
static int c_bary_check(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_barycentric_check(U32(0));
}
static int c_bary_from_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_barycentric_from_f32(NAN, 2, U32(0));
}
static int c_bary_to_f32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_barycentric_to_f32(U32(0), F32(1));
}

/* ----- spherical ----- */
static int c_sph_vertices(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_vertices(SPH(0), M33(1));
}
static int c_sph_solid_angle(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_solid_angle(SPH(0), F32(1));
}
static int c_sph_deficit(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_hemisphere_deficit(SPH(0), F64(1));
}
static int c_sph_degenerate(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_is_degenerate(SPH(0), (int *)P(1));
}
static int c_sph_pdf(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_pdf(SPH(0), F32(1), F32(2));
}
static int c_sph_sample(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_sample(SPH(0), 0.5f, 0.5f, F32(1));
}
static int c_sph_invert(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_invert(SPH(0), F32(1), F32(2));
}
static int c_sph_sample_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_sample_basu_owen(SPH(0), 7, F32(1));
}
static int c_sph_invert_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_invert_basu_owen(SPH(0), F32(1), U32(2));
}
static int c_sph_sample_slice(void *const p[SLOTS], size_t n) {
  return trisample_spherical_sample_slice(SPH(0), F32(1), n, F32(2));
}
static int c_sph_sample_bo_slice(void *const p[SLOTS], size_t n) {
  return trisample_spherical_sample_basu_owen_slice(SPH(0), U32(1), n, F32(2));
}

/* The f64 path (`_precise`) and the fast-path query. */
static int c_sph_vertices_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_vertices_precise(SPH(0), M33(1));
}
static int c_sph_solid_angle_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_solid_angle_precise(SPH(0), F32(1));
}
static int c_sph_deficit_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_hemisphere_deficit_precise(SPH(0), F64(1));
}
static int c_sph_fast(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_uses_f32_fast_path(SPH(0), (int *)P(1));
}
static int c_sph_pdf_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_pdf_precise(SPH(0), F32(1), F32(2));
}
static int c_sph_sample_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_sample_precise(SPH(0), 0.5f, 0.5f, F32(1));
}
static int c_sph_invert_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_invert_precise(SPH(0), F32(1), F32(2));
}
static int c_sph_sample_bo_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_sample_basu_owen_precise(SPH(0), 7, F32(1));
}
static int c_sph_invert_bo_p(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_spherical_invert_basu_owen_precise(SPH(0), F32(1), U32(2));
}
static int c_sph_sample_slice_p(void *const p[SLOTS], size_t n) {
  return trisample_spherical_sample_slice_precise(SPH(0), F32(1), n, F32(2));
}
static int c_sph_sample_bo_slice_p(void *const p[SLOTS], size_t n) {
  return trisample_spherical_sample_basu_owen_slice_precise(SPH(0), U32(1), n, F32(2));
}

/* ----- world-space triangles ----- */
static int c_tri_new(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_new(CM33(0), TRI(1));
}
static int c_tri_vertices(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_vertices(TRI(0), M33(1));
}
static int c_tri_area(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_area(TRI(0), F32(1));
}
static int c_tri_pdf(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_pdf(TRI(0), F32(1));
}
static int c_tri_point(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_point(TRI(0), U32(1), F32(2));
}
static int c_tri_point_64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_point_64(TRI(0), U64(1), F32(2));
}
static int c_tri_barycentric(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_barycentric(TRI(0), F32(1), U32(2));
}
static int c_tri_sample_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_sample_basu_owen(TRI(0), 7, F32(1));
}
static int c_tri_sample_bo_64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_sample_basu_owen_64(TRI(0), 7, F32(1));
}
static int c_tri_sample_sr(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_sample_square_root(TRI(0), 1, 2, F32(1));
}
static int c_tri_sample_ld(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_sample_low_distortion(TRI(0), 1, 2, F32(1));
}
static int c_tri_invert_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_invert_basu_owen(TRI(0), F32(1), U32(2));
}
static int c_tri_invert_bo_64(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_invert_basu_owen_64(TRI(0), F32(1), U64(2));
}
static int c_tri_invert_sr(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_invert_square_root(TRI(0), F32(1), U32(2));
}
static int c_tri_invert_ld(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_triangle_invert_low_distortion(TRI(0), F32(1), U32(2));
}
static int c_tri_sample_bo_slice(void *const p[SLOTS], size_t n) {
  return trisample_triangle_sample_basu_owen_slice(TRI(0), U32(1), n, F32(2));
}
static int c_fix_area(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_area(FIX(0), F64(1));
}
static int c_fix_pdf(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_pdf(FIX(0), F32(1));
}
static int c_fix_point(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_point(FIX(0), U32(1), I32(2));
}
static int c_fix_sample_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_sample_basu_owen(FIX(0), 7, I32(1));
}
static int c_fix_sample_sr(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_sample_square_root(FIX(0), 1, 2, I32(1));
}
static int c_fix_sample_ld(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_sample_low_distortion(FIX(0), 1, 2, I32(1));
}
static int c_fix_invert_bo(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_invert_basu_owen(FIX(0), I32(1), U32(2));
}
static int c_fix_invert_sr(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_invert_square_root(FIX(0), I32(1), U32(2));
}
static int c_fix_invert_ld(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_fixed_triangle_invert_low_distortion(FIX(0), I32(1), U32(2));
}
static int c_fix_sample_bo_slice(void *const p[SLOTS], size_t n) {
  return trisample_fixed_triangle_sample_basu_owen_slice(FIX(0), U32(1), n, I32(2));
}

/* ----- generators ----- */
static int c_vdc2_point(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_radical_inverse_van_der_corput_base2_point(UNKNOWN, 1, U32(0));
}
static int c_vdc4_point(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_radical_inverse_van_der_corput_base4_point(UNKNOWN, 1, U32(0));
}
static int c_vdc2_fill_kind(void *const p[SLOTS], size_t n) {
  return trisample_radical_inverse_van_der_corput_base2_fill(UNKNOWN, UINT32_MAX, U32(0), n);
}
static int c_vdc2_fill_index(void *const p[SLOTS], size_t n) {
  return trisample_radical_inverse_van_der_corput_base2_fill(PLAIN, UINT32_MAX, U32(0), n);
}
static int c_vdc4_fill_kind(void *const p[SLOTS], size_t n) {
  return trisample_radical_inverse_van_der_corput_base4_fill(UNKNOWN, UINT32_MAX, U32(0), n);
}
static int c_vdc4_fill_index(void *const p[SLOTS], size_t n) {
  return trisample_radical_inverse_van_der_corput_base4_fill(PLAIN, UINT32_MAX, U32(0), n);
}
static int c_scramble_apply(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_scramble_apply(UNKNOWN, 1, U32(0));
}
static int c_scramble_for_dimension(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_scramble_for_dimension(UNKNOWN, 1, RND(0));
}
static int c_sobol02(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_sobol_sobol02(3, U32(0));
}
static int c_sobol_point(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_sobol_point(PLAIN, UNKNOWN, 3, U32(0));
}
static int c_sobol_fill_kind(void *const p[SLOTS], size_t n) {
  return trisample_sobol_fill(UNKNOWN, PLAIN, UINT32_MAX, U32(0), n);
}
static int c_sobol_fill_index(void *const p[SLOTS], size_t n) {
  return trisample_sobol_fill(PLAIN, PLAIN, UINT32_MAX, U32(0), n);
}
static int c_pmj_variant(void *const p[SLOTS], size_t n) {
  return trisample_pmj_fill(7, 1, U32(0), n, U32(1), n);
}
static int c_pmj_count(void *const p[SLOTS], size_t n) {
  return trisample_pmj_fill(TRISAMPLE_PMJ02, 1, U32(0), n, U32(1), 1);
}
static int c_pmj_scratch(void *const p[SLOTS], size_t n) {
  /* 16 points need 3 words of scratch; n = 2 is too few. */
  return trisample_pmj_fill(TRISAMPLE_PMJ02, 1, U32(0), 16, U32(1), n);
}
static int c_blue_row(void *const p[SLOTS], size_t n) {
  return trisample_blue_noise_fill_row(1, 2, 3, U32(0), n);
}
static int c_pcg_new(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_random_pcg32_new(1, 2, PCG(0));
}
static int c_pcg_from_seed(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_random_pcg32_from_seed(1, PCG(0));
}
static int c_pcg_next_u32(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_random_pcg32_next_u32(PCG(0), U32(1));
}
static int c_pcg_next_below(void *const p[SLOTS], size_t n) {
  UNUSED;
  return trisample_random_pcg32_next_below(PCG(0), 10, U32(1));
}
static int c_pcg_fill(void *const p[SLOTS], size_t n) {
  return trisample_random_pcg32_fill(PCG(0), U32(1), n);
}

#define IN(x) {&x, NULL, NULL}, {sizeof x, 0, 0}
#define IN2(x) {NULL, &x, NULL}, {0, sizeof x, 0}
#define NONE {NULL, NULL, NULL}, {0, 0, 0}
#define NOT_A_POINT TRISAMPLE_ERROR_NOT_A_POINT

/* name, call, pointers, counted, ov_in, ov_out, value_n, value_error, in */
static const struct fcase CASES[] = {
    {"basu_owen_invert_checked", c_bo_invert_checked, 2, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS)},
    {"basu_owen_sample_slice", c_bo_sample_slice, 2, 1, 0, 1, 2, 0, NONE},
    {"basu_owen_invert_slice", c_bo_invert_slice, 2, 1, 0, 1, 2, NOT_A_POINT, IN(NOT_POINTS)},
    {"basu_owen_sample_64", c_bo_sample_64, 1, 0, -1, -1, 1, 0, NONE},
    {"basu_owen_invert_64", c_bo_invert_64, 2, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS_64)},
    {"basu_owen_sample_64_slice", c_bo_sample_64_slice, 2, 1, 0, 1, 2, 0, NONE},
    {"basu_owen_invert_64_slice", c_bo_invert_64_slice, 2, 1, 0, 1, 2, NOT_A_POINT,
     IN(NOT_POINTS_64)},
    {"basu_owen_sample_f32", c_bo_sample_f32, 1, 0, -1, -1, 1, 0, NONE},
    {"basu_owen_sample_64_f64", c_bo_sample_64_f64, 1, 0, -1, -1, 1, 0, NONE},
    {"basu_owen_sample_f32_slice", c_bo_sample_f32_slice, 2, 1, 0, 1, 2, 0, NONE},
    {"square_root_sample", c_sr_sample, 1, 0, -1, -1, 1, 0, NONE},
    {"square_root_invert", c_sr_invert, 2, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS)},
    {"square_root_sample_f32", c_sr_sample_f32, 2, 0, -1, -1, 1, 0, NONE},
    {"square_root_invert_f32", c_sr_invert_f32, 2, 0, -1, -1, 1, 0, NONE},
    {"square_root_sample_slice", c_sr_sample_slice, 2, 1, 0, 1, 2, 0, NONE},
    {"square_root_invert_slice", c_sr_invert_slice, 2, 1, 0, 1, 2, NOT_A_POINT, IN(NOT_POINTS)},
    {"low_distortion_sample", c_ld_sample, 1, 0, -1, -1, 1, 0, NONE},
    {"low_distortion_invert", c_ld_invert, 2, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS)},
    {"low_distortion_sample_f32", c_ld_sample_f32, 2, 0, -1, -1, 1, 0, NONE},
    {"low_distortion_invert_f32", c_ld_invert_f32, 2, 0, -1, -1, 1, 0, NONE},
    {"low_distortion_sample_slice", c_ld_sample_slice, 2, 1, 0, 1, 2, 0, NONE},
    {"low_distortion_invert_slice", c_ld_invert_slice, 2, 1, 0, 1, 2, NOT_A_POINT,
     IN(NOT_POINTS)},
    {"barycentric_check", c_bary_check, 1, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS)},
    {"barycentric_from_f32", c_bary_from_f32, 1, 0, -1, -1, 1, 0, NONE},
    {"barycentric_to_f32", c_bary_to_f32, 2, 0, -1, -1, 1, NOT_A_POINT, IN(NOT_POINTS)},

    {"spherical_vertices", c_sph_vertices, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_solid_angle", c_sph_solid_angle, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_NON_FINITE,
     IN(NAN_VERTEX)},
    {"spherical_hemisphere_deficit", c_sph_deficit, 2, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_is_degenerate", c_sph_degenerate, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_pdf", c_sph_pdf, 3, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_sample", c_sph_sample, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_invert", c_sph_invert, 3, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_sample_basu_owen", c_sph_sample_bo, 2, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_invert_basu_owen", c_sph_invert_bo, 3, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_sample_slice", c_sph_sample_slice, 3, 1, 1, 2, 2, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_sample_basu_owen_slice", c_sph_sample_bo_slice, 3, 1, 1, 2, 2,
     TRISAMPLE_ERROR_NON_FINITE, IN(NAN_VERTEX)},
    {"spherical_vertices_precise", c_sph_vertices_p, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_solid_angle_precise", c_sph_solid_angle_p, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_NON_FINITE,
     IN(NAN_VERTEX)},
    {"spherical_hemisphere_deficit_precise", c_sph_deficit_p, 2, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_uses_f32_fast_path", c_sph_fast, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_pdf_precise", c_sph_pdf_p, 3, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_sample_precise", c_sph_sample_p, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_invert_precise", c_sph_invert_p, 3, 0, -1, -1, 1, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_sample_basu_owen_precise", c_sph_sample_bo_p, 2, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_invert_basu_owen_precise", c_sph_invert_bo_p, 3, 0, -1, -1, 1,
     TRISAMPLE_ERROR_ZERO_LENGTH, IN(ZERO_VERTEX)},
    {"spherical_sample_slice_precise", c_sph_sample_slice_p, 3, 1, 1, 2, 2, TRISAMPLE_ERROR_ZERO_LENGTH,
     IN(ZERO_VERTEX)},
    {"spherical_sample_basu_owen_slice_precise", c_sph_sample_bo_slice_p, 3, 1, 1, 2, 2,
     TRISAMPLE_ERROR_NON_FINITE, IN(NAN_VERTEX)},

    {"triangle_new", c_tri_new, 2, 0, -1, -1, 1, TRISAMPLE_ERROR_NON_FINITE, IN(NAN_VERTICES)},
    {"triangle_vertices", c_tri_vertices, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_area", c_tri_area, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_pdf", c_tri_pdf, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_point", c_tri_point, 3, 0, -1, -1, 1, NOT_A_POINT, IN2(NOT_POINTS)},
    {"triangle_point_64", c_tri_point_64, 3, 0, -1, -1, 1, NOT_A_POINT, IN2(NOT_POINTS_64)},
    {"triangle_barycentric", c_tri_barycentric, 3, 0, -1, -1, 1, 0, NONE},
    {"triangle_sample_basu_owen", c_tri_sample_bo, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_sample_basu_owen_64", c_tri_sample_bo_64, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_sample_square_root", c_tri_sample_sr, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_sample_low_distortion", c_tri_sample_ld, 2, 0, -1, -1, 1, 0, NONE},
    {"triangle_invert_basu_owen", c_tri_invert_bo, 3, 0, -1, -1, 1, 0, NONE},
    {"triangle_invert_basu_owen_64", c_tri_invert_bo_64, 3, 0, -1, -1, 1, 0, NONE},
    {"triangle_invert_square_root", c_tri_invert_sr, 3, 0, -1, -1, 1, 0, NONE},
    {"triangle_invert_low_distortion", c_tri_invert_ld, 3, 0, -1, -1, 1, 0, NONE},
    {"triangle_sample_basu_owen_slice", c_tri_sample_bo_slice, 3, 1, 1, 2, 2, 0, NONE},
    {"fixed_triangle_area", c_fix_area, 2, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_pdf", c_fix_pdf, 2, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_point", c_fix_point, 3, 0, -1, -1, 1, NOT_A_POINT, IN2(NOT_POINTS)},
    {"fixed_triangle_sample_basu_owen", c_fix_sample_bo, 2, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_sample_square_root", c_fix_sample_sr, 2, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_sample_low_distortion", c_fix_sample_ld, 2, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_invert_basu_owen", c_fix_invert_bo, 3, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_invert_square_root", c_fix_invert_sr, 3, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_invert_low_distortion", c_fix_invert_ld, 3, 0, -1, -1, 1, 0, NONE},
    {"fixed_triangle_sample_basu_owen_slice", c_fix_sample_bo_slice, 3, 1, 1, 2, 2, 0, NONE},

    {"van_der_corput_base2_point", c_vdc2_point, 1, 0, -1, -1, 1,
     TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"van_der_corput_base4_point", c_vdc4_point, 1, 0, -1, -1, 1,
     TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"van_der_corput_base2_fill (kind)", c_vdc2_fill_kind, 1, 1, -1, -1, 2,
     TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"van_der_corput_base2_fill (index)", c_vdc2_fill_index, 1, 1, -1, -1, 2,
     TRISAMPLE_ERROR_INDEX_OVERFLOW, NONE},
    {"van_der_corput_base4_fill (kind)", c_vdc4_fill_kind, 1, 1, -1, -1, 2,
     TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"van_der_corput_base4_fill (index)", c_vdc4_fill_index, 1, 1, -1, -1, 2,
     TRISAMPLE_ERROR_INDEX_OVERFLOW, NONE},
    {"scramble_apply", c_scramble_apply, 1, 0, -1, -1, 1, TRISAMPLE_ERROR_INVALID_ARGUMENT,
     NONE},
    {"scramble_for_dimension", c_scramble_for_dimension, 1, 0, -1, -1, 1,
     TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"sobol_sobol02", c_sobol02, 1, 0, -1, -1, 1, 0, NONE},
    {"sobol_point", c_sobol_point, 1, 0, -1, -1, 1, TRISAMPLE_ERROR_INVALID_ARGUMENT, NONE},
    {"sobol_fill (kind)", c_sobol_fill_kind, 1, 1, -1, -1, 2, TRISAMPLE_ERROR_INVALID_ARGUMENT,
     NONE},
    {"sobol_fill (index)", c_sobol_fill_index, 1, 1, -1, -1, 2, TRISAMPLE_ERROR_INDEX_OVERFLOW,
     NONE},
    {"pmj_fill (variant)", c_pmj_variant, 2, 1, 1, 0, 3, TRISAMPLE_ERROR_INVALID_ARGUMENT,
     NONE},
    {"pmj_fill (count)", c_pmj_count, 2, 1, 1, 0, 3, TRISAMPLE_ERROR_UNSUPPORTED_COUNT, NONE},
    {"pmj_fill (scratch)", c_pmj_scratch, 2, 1, 1, 0, 2, TRISAMPLE_ERROR_SCRATCH_TOO_SMALL,
     NONE},
    {"blue_noise_fill_row", c_blue_row, 1, 1, -1, -1, 2, 0, NONE},
    {"random_pcg32_new", c_pcg_new, 1, 0, -1, -1, 1, 0, NONE},
    {"random_pcg32_from_seed", c_pcg_from_seed, 1, 0, -1, -1, 1, 0, NONE},
    {"random_pcg32_next_u32", c_pcg_next_u32, 2, 0, 0, 1, 1, 0, NONE},
    {"random_pcg32_next_below", c_pcg_next_below, 2, 0, 0, 1, 1, 0, NONE},
    {"random_pcg32_fill", c_pcg_fill, 2, 1, 0, 1, 2, 0, NONE},
};

enum mode { ALIGNED, MISALIGNED, NULLED };

static int checks = 0;
static int failed = 0;

static const char *code_name(int code) {
  switch (code) {
  case TRISAMPLE_OK: return "OK";
  case TRISAMPLE_ERROR_NULL: return "NULL";
  case TRISAMPLE_ERROR_ALIGNMENT: return "ALIGNMENT";
  case TRISAMPLE_ERROR_LENGTH: return "LENGTH";
  case TRISAMPLE_ERROR_OVERLAP: return "OVERLAP";
  case TRISAMPLE_ERROR_NOT_A_POINT: return "NOT_A_POINT";
  case TRISAMPLE_ERROR_NON_FINITE: return "NON_FINITE";
  case TRISAMPLE_ERROR_ZERO_LENGTH: return "ZERO_LENGTH";
  case TRISAMPLE_ERROR_INDEX_OVERFLOW: return "INDEX_OVERFLOW";
  case TRISAMPLE_ERROR_UNSUPPORTED_COUNT: return "UNSUPPORTED_COUNT";
  case TRISAMPLE_ERROR_SCRATCH_TOO_SMALL: return "SCRATCH_TOO_SMALL";
  case TRISAMPLE_ERROR_NO_VALID_STRATUM: return "NO_VALID_STRATUM";
  case TRISAMPLE_ERROR_INVALID_ARGUMENT: return "INVALID_ARGUMENT";
  default: return "?";
  }
}

/*
 * One call: slot i in modes[i]; alias: the overlap pair shares the input's storage
 * (when neither is NULL); n: the count. Expects `want`, and on an error an untouched
 * store.
 */
static void run(const struct fcase *c, const enum mode modes[SLOTS], int alias, size_t n,
                int want, const char *what) {
  void *p[SLOTS] = {NULL, NULL, NULL};
  int i, got;
  for (i = 0; i < SLOTS; i++) {
    memset(store[i].bytes, 0xa5, sizeof store[i].bytes);
    if (i >= c->pointers || modes[i] == NULLED) {
      continue;
    }
    p[i] = store[i].bytes + (modes[i] == MISALIGNED ? 1 : 0);
    if (c->in[i] != NULL) {
      memcpy(p[i], c->in[i], c->in_size[i]);
    }
  }
  if (alias && c->ov_in >= 0 && p[c->ov_in] != NULL && p[c->ov_out] != NULL) {
    /* Into the input's storage, at the output's own (mis)alignment. */
    p[c->ov_out] = store[c->ov_in].bytes + (modes[c->ov_out] == MISALIGNED ? 1 : 0);
  }
  memcpy(before, store, sizeof store);
  got = c->call(p, n);
  checks++;
  if (got != want) {
    failed++;
    printf("FAIL %s, %s: %s (%d), want %s (%d)\n", c->name, what, code_name(got), got,
           code_name(want), want);
  } else if (want != TRISAMPLE_OK && memcmp(before, store, sizeof store) != 0) {
    failed++;
    printf("FAIL %s, %s: wrote to a buffer although it failed\n", c->name, what);
  }
}

static void order(const struct fcase *c) {
  enum mode modes[SLOTS];
  size_t big = c->counted ? SIZE_MAX : c->value_n;
  int i, j, ov = c->ov_in >= 0;
  char what[96];

  for (i = 0; i < c->pointers; i++) {
    /* NULL beats alignment, length, overlap and values. */
    for (j = 0; j < SLOTS; j++) {
      modes[j] = j == i ? NULLED : MISALIGNED;
    }
    sprintf(what, "pointer %d NULL, the others misaligned, oversized, aliased", i);
    run(c, modes, 1, big, TRISAMPLE_ERROR_NULL, what);
    for (j = 0; j < SLOTS; j++) {
      modes[j] = j == i ? NULLED : ALIGNED;
    }
    sprintf(what, "pointer %d NULL, oversized, aliased", i);
    run(c, modes, 1, big, TRISAMPLE_ERROR_NULL, what);
    sprintf(what, "pointer %d NULL with bad values", i);
    run(c, modes, 0, c->value_n, TRISAMPLE_ERROR_NULL, what);
    /* Alignment beats length, overlap and values. */
    for (j = 0; j < SLOTS; j++) {
      modes[j] = j == i ? MISALIGNED : ALIGNED;
    }
    sprintf(what, "pointer %d misaligned, oversized, aliased", i);
    run(c, modes, 1, big, TRISAMPLE_ERROR_ALIGNMENT, what);
    sprintf(what, "pointer %d misaligned with bad values", i);
    run(c, modes, 0, c->value_n, TRISAMPLE_ERROR_ALIGNMENT, what);
  }
  for (j = 0; j < SLOTS; j++) {
    modes[j] = ALIGNED;
  }
  /* Length beats overlap and values. */
  if (c->counted) {
    run(c, modes, 1, SIZE_MAX, TRISAMPLE_ERROR_LENGTH, "oversized, aliased");
    run(c, modes, 0, SIZE_MAX, TRISAMPLE_ERROR_LENGTH, "oversized with bad values");
    run(c, modes, 0, SIZE_MAX / 2, TRISAMPLE_ERROR_LENGTH, "SIZE_MAX / 2 with bad values");
  }
  /* Overlap beats values. */
  if (ov) {
    run(c, modes, 1, c->value_n, TRISAMPLE_ERROR_OVERLAP, "aliased with bad values");
  }
  run(c, modes, 0, c->value_n, c->value_error, "bad values only");
}

int main(void) {
  size_t i, n = sizeof CASES / sizeof CASES[0];
  for (i = 0; i < n; i++) {
    order(&CASES[i]);
  }
  printf("order: %d functions or variants, %d checks, %d failed\n", (int)n, checks, failed);
  return failed ? 1 : 0;
}
