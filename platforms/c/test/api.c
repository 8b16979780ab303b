/*
 * The C API's contracts, on the host and on the Cortex-M4: NULL, misaligned, oversized
 * and overlapping arguments give their documented codes; every family (world-space and
 * spherical triangles, generators) gives results consistent with its definition.
 * Prints one line per failed check and a summary; exits 1 on any failure.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "trisample.h"

static int checks = 0;
static int failed = 0;

#define CHECK(cond)                                                   \
  do {                                                                \
    checks++;                                                         \
    if (!(cond)) {                                                    \
      failed++;                                                       \
      printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);          \
    }                                                                 \
  } while (0)

#define EQ(expr, want) CHECK((expr) == (want))

static const uint32_t SAMPLES[8] = {0x00000000u, 0xffffffffu, 0x80000000u, 0x00000001u,
                                    0x1b1b1b1bu, 0x01234567u, 0xa15c02b7u, 0xcbed606eu};

static void planar(void) {
  uint32_t b[3], bad[3] = {1, 2, 3}, u, out[8 * 3], words[4 * 3 + 1];
  uint32_t *misaligned = (uint32_t *)(void *)((char *)words + 1);
  uint64_t b64[3], u64;
  float f[3], g[2];
  const float uv[2] = {0.25f, 0.5f};
  size_t i;

  /* The fixed signatures: NULL does not crash. */
  trisample_basu_owen_sample(1, NULL);
  EQ(trisample_basu_owen_invert(NULL), 0u);
  /* A triple that is no point: the nearest point to (b0, b1). */
  trisample_basu_owen_sample(0x12345678u, b);
  EQ(trisample_basu_owen_invert(b), 0x12345678u);
  bad[0] = b[0];
  bad[1] = b[1];
  bad[2] = b[2] + 7;
  EQ(trisample_basu_owen_invert(bad), 0x12345678u);
  EQ(trisample_basu_owen_invert_checked(bad, &u), TRISAMPLE_ERROR_NOT_A_POINT);
  EQ(trisample_barycentric_check(bad), TRISAMPLE_ERROR_NOT_A_POINT);
  EQ(trisample_basu_owen_invert_checked(b, &u), TRISAMPLE_OK);
  EQ(u, 0x12345678u);
  EQ(trisample_basu_owen_invert_checked(NULL, &u), TRISAMPLE_ERROR_NULL);
  EQ(trisample_basu_owen_invert_checked(b, NULL), TRISAMPLE_ERROR_NULL);

  /* Slices: results, NULL (also for n = 0), alignment, size overflow, overlap. */
  EQ(trisample_basu_owen_sample_slice(SAMPLES, 8, out), TRISAMPLE_OK);
  for (i = 0; i < 8; i++) {
    trisample_basu_owen_sample(SAMPLES[i], b);
    CHECK(memcmp(b, out + 3 * i, sizeof b) == 0);
  }
  EQ(trisample_basu_owen_sample_slice(NULL, 0, out), TRISAMPLE_ERROR_NULL);
  EQ(trisample_basu_owen_sample_slice(SAMPLES, 0, NULL), TRISAMPLE_ERROR_NULL);
  EQ(trisample_basu_owen_sample_slice(SAMPLES, 0, out), TRISAMPLE_OK);
  EQ(trisample_basu_owen_sample_slice(misaligned, 1, out), TRISAMPLE_ERROR_ALIGNMENT);
  EQ(trisample_basu_owen_sample_slice(SAMPLES, SIZE_MAX / 4, out), TRISAMPLE_ERROR_LENGTH);
  EQ(trisample_basu_owen_sample_slice(out + 2, 2, out), TRISAMPLE_ERROR_OVERLAP);
  EQ(trisample_basu_owen_sample_slice(out + 6, 2, out), TRISAMPLE_OK); /* adjacent */
  {
    uint32_t back[8];
    EQ(trisample_basu_owen_sample_slice(SAMPLES, 8, out), TRISAMPLE_OK);
    EQ(trisample_basu_owen_invert_slice(out, 8, back), TRISAMPLE_OK);
    CHECK(memcmp(back, SAMPLES, sizeof back) == 0);
    out[5] += 1; /* the second triple is no point any more: nothing is written */
    back[0] = 0xdeadbeefu;
    EQ(trisample_basu_owen_invert_slice(out, 8, back), TRISAMPLE_ERROR_NOT_A_POINT);
    EQ(back[0], 0xdeadbeefu);
  }

  /* 64-bit and float forms. */
  EQ(trisample_basu_owen_sample_64(0x0123456789abcdefull, b64), TRISAMPLE_OK);
  EQ(trisample_basu_owen_invert_64(b64, &u64), TRISAMPLE_OK);
  EQ(u64, 0x0123456789abcdefull);
  b64[2] ^= 1;
  EQ(trisample_basu_owen_invert_64(b64, &u64), TRISAMPLE_ERROR_NOT_A_POINT);
  EQ(trisample_basu_owen_sample_64(1, NULL), TRISAMPLE_ERROR_NULL);
  EQ(trisample_basu_owen_sample_f32(0.5f, f), TRISAMPLE_OK);
  EQ(trisample_basu_owen_invert_f32(f[0], f[1]), 0.5f);
  EQ(trisample_sample_from_f32(0.5f), 0x80000000u);
  EQ(trisample_sample_to_f32(0x80000000u), 0.5f);

  /* The 2-D maps. */
  EQ(trisample_square_root_sample(1u << 31, 1u << 30, b), TRISAMPLE_OK);
  {
    uint32_t s[2];
    EQ(trisample_square_root_invert(b, s), TRISAMPLE_OK);
    EQ(s[0], 1u << 31);
    EQ(s[1], 1u << 30);
    EQ(trisample_low_distortion_sample(7u << 20, 9u << 20, b), TRISAMPLE_OK);
    EQ(trisample_low_distortion_invert(b, s), TRISAMPLE_OK);
    EQ(s[0], 7u << 20);
    EQ(s[1], 9u << 20);
    EQ(trisample_low_distortion_invert(bad, s), TRISAMPLE_ERROR_NOT_A_POINT);
  }
  EQ(trisample_square_root_sample_f32(uv, f), TRISAMPLE_OK);
  EQ(trisample_square_root_invert_f32(f, g), TRISAMPLE_OK);
  CHECK(fabsf(g[0] - 0.25f) < 1e-6f && fabsf(g[1] - 0.5f) < 1e-6f);
  EQ(trisample_low_distortion_sample_f32(NULL, f), TRISAMPLE_ERROR_NULL);
  EQ(trisample_barycentric_from_f32(0.25f, 0.5f, b), TRISAMPLE_OK);
  EQ(b[0], 1u << 30);
  EQ(b[1], 1u << 31);
  EQ(b[2], 1u << 30);
  EQ(trisample_barycentric_to_f32(b, f), TRISAMPLE_OK);
  EQ(f[2], 0.25f);
}

static void world(void) {
  const float light[3][3] = {{0, 2, 0}, {1, 2, 0}, {0, 2, 1}};
  const float bad[3][3] = {{0, 2, 0}, {1, 2, 0}, {0, 2, NAN}};
  trisample_triangle t;
  trisample_fixed_triangle ft;
  float area, pdf, p[3], pts[3 * 8];
  uint32_t u, s[2], b[3];
  int32_t q[3];
  double farea;
  size_t i;

  EQ(trisample_triangle_new(light, &t), TRISAMPLE_OK);
  EQ(trisample_triangle_new(bad, &t), TRISAMPLE_ERROR_NON_FINITE);
  EQ(trisample_triangle_new(light, NULL), TRISAMPLE_ERROR_NULL);
  EQ(trisample_triangle_new(light, &t), TRISAMPLE_OK);
  EQ(trisample_triangle_area(&t, &area), TRISAMPLE_OK);
  EQ(area, 0.5f);
  EQ(trisample_triangle_pdf(&t, &pdf), TRISAMPLE_OK);
  EQ(pdf, 2.0f);
  EQ(trisample_triangle_sample_basu_owen(&t, 0x80000000u, p), TRISAMPLE_OK);
  CHECK(p[0] > 0.5f && p[1] == 2.0f);
  EQ(trisample_triangle_invert_basu_owen(&t, p, &u), TRISAMPLE_OK);
  EQ(u, 0x80000000u);
  EQ(trisample_triangle_sample_square_root(&t, 1u << 31, 1u << 30, p), TRISAMPLE_OK);
  EQ(trisample_triangle_invert_square_root(&t, p, s), TRISAMPLE_OK);
  CHECK(s[0] - (1u << 31) + (1u << 10) < (1u << 11));
  CHECK(s[1] - (1u << 30) + (1u << 10) < (1u << 11));
  EQ(trisample_triangle_sample_basu_owen_slice(&t, SAMPLES, 8, pts), TRISAMPLE_OK);
  for (i = 0; i < 8; i++) {
    EQ(trisample_triangle_sample_basu_owen(&t, SAMPLES[i], p), TRISAMPLE_OK);
    CHECK(memcmp(p, pts + 3 * i, sizeof p) == 0);
    trisample_basu_owen_sample(SAMPLES[i], b);
    EQ(trisample_triangle_point(&t, b, p), TRISAMPLE_OK);
    CHECK(memcmp(p, pts + 3 * i, sizeof p) == 0);
  }
  EQ(trisample_triangle_area(NULL, &area), TRISAMPLE_ERROR_NULL);

  /* Fixed point: a triangle of side 2^30 resolves every level-16 cell. */
  memset(&ft, 0, sizeof ft);
  ft.vertices[0][0] = 1 << 30;
  ft.vertices[1][1] = 1 << 30;
  EQ(trisample_fixed_triangle_area(&ft, &farea), TRISAMPLE_OK);
  CHECK(farea == 0.5 * 1073741824.0 * 1073741824.0);
  for (i = 0; i < 8; i++) {
    EQ(trisample_fixed_triangle_sample_basu_owen(&ft, SAMPLES[i] & 0xffff0000u, q),
       TRISAMPLE_OK);
    EQ(trisample_fixed_triangle_invert_basu_owen(&ft, q, &u), TRISAMPLE_OK);
    EQ(u >> 16, SAMPLES[i] >> 16);
  }
  EQ(trisample_fixed_triangle_point(&ft, NULL, q), TRISAMPLE_ERROR_NULL);
}

static void spherical(void) {
  trisample_spherical_triangle octant = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  trisample_spherical_triangle zero = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  trisample_spherical_triangle nan = {{NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  float omega, pdf, w[3], uv[2], ws[3 * 8];
  int degenerate;
  size_t i;

  EQ(trisample_spherical_solid_angle(&octant, &omega), TRISAMPLE_OK);
  CHECK(fabsf(omega - 1.5707964f) < 1e-6f);
  EQ(trisample_spherical_solid_angle(&zero, &omega), TRISAMPLE_ERROR_ZERO_LENGTH);
  EQ(trisample_spherical_solid_angle(&nan, &omega), TRISAMPLE_ERROR_NON_FINITE);
  EQ(trisample_spherical_solid_angle(NULL, &omega), TRISAMPLE_ERROR_NULL);
  EQ(trisample_spherical_is_degenerate(&octant, &degenerate), TRISAMPLE_OK);
  EQ(degenerate, 0);
  EQ(trisample_spherical_sample(&octant, 0.25f, 0.75f, w), TRISAMPLE_OK);
  CHECK(w[0] >= 0 && w[1] >= 0 && w[2] >= 0);
  CHECK(fabsf(w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - 1) < 1e-6f);
  EQ(trisample_spherical_pdf(&octant, w, &pdf), TRISAMPLE_OK);
  CHECK(fabsf(pdf * omega - 1) < 1e-6f);
  EQ(trisample_spherical_invert(&octant, w, uv), TRISAMPLE_OK);
  CHECK(fabsf(uv[0] - 0.25f) < 1e-5f && fabsf(uv[1] - 0.75f) < 1e-5f);
  EQ(trisample_spherical_sample_basu_owen_slice(&octant, SAMPLES, 8, ws), TRISAMPLE_OK);
  for (i = 0; i < 8; i++) {
    uint32_t u;
    EQ(trisample_spherical_sample_basu_owen(&octant, SAMPLES[i], w), TRISAMPLE_OK);
    CHECK(memcmp(w, ws + 3 * i, sizeof w) == 0);
    CHECK(w[0] >= 0 && w[1] >= 0 && w[2] >= 0);
    /* The f32 direction resolves the sample's cell to well below 2^-16. */
    EQ(trisample_spherical_invert_basu_owen(&octant, w, &u), TRISAMPLE_OK);
    EQ(u >> 16, SAMPLES[i] >> 16);
  }
}

static void generators(void) {
  const trisample_randomization owen = {TRISAMPLE_RANDOMIZATION_OWEN2, 0x2545f491u};
  const trisample_randomization owen4 = {TRISAMPLE_RANDOMIZATION_OWEN4, 7};
  const trisample_randomization cp = {TRISAMPLE_RANDOMIZATION_CRANLEY_PATTERSON, 12345};
  const trisample_randomization xor = {TRISAMPLE_RANDOMIZATION_XOR, 0xf0f0f0f0u};
  const trisample_randomization unknown = {99, 0};
  trisample_randomization d0, d1;
  uint32_t v, seq[16], pts[2 * 16], p[2], scratch[64], row[8];
  uint32_t x_cells = 0, y_cells = 0;
  trisample_pcg32 rng;
  size_t i;

  EQ(trisample_radical_inverse_van_der_corput_base2_fill(owen, 100, seq, 16), TRISAMPLE_OK);
  for (i = 0; i < 16; i++) {
    EQ(trisample_radical_inverse_van_der_corput_base2_point(owen, 100 + (uint32_t)i, &v),
       TRISAMPLE_OK);
    EQ(v, seq[i]);
    EQ(v, trisample_scramble_owen_base2(
              trisample_radical_inverse_van_der_corput_base2(100 + (uint32_t)i), owen.parameter));
  }
  EQ(trisample_radical_inverse_van_der_corput_base4_point(owen4, 5, &v), TRISAMPLE_OK);
  EQ(v, trisample_scramble_owen_base4(trisample_radical_inverse_van_der_corput_base4(5), 7));
  EQ(trisample_radical_inverse_invert_van_der_corput_base4(
         trisample_radical_inverse_van_der_corput_base4(12345)),
     12345u);
  EQ(trisample_scramble_apply(cp, 1, &v), TRISAMPLE_OK);
  EQ(v, 12346u);
  EQ(trisample_scramble_apply(xor, 0xffffffffu, &v), TRISAMPLE_OK);
  EQ(v, 0x0f0f0f0fu);
  EQ(trisample_scramble_apply(unknown, 1, &v), TRISAMPLE_ERROR_INVALID_ARGUMENT);
  EQ(trisample_radical_inverse_van_der_corput_base4_fill(owen, 0xfffffff8u, seq, 8),
     TRISAMPLE_OK);
  EQ(trisample_radical_inverse_van_der_corput_base4_fill(owen, 0xfffffff8u, seq, 9),
     TRISAMPLE_ERROR_INDEX_OVERFLOW);

  /* Sobol': the per-dimension randomization of the library's Sobol02::randomized. */
  EQ(trisample_scramble_for_dimension(owen, 0, &d0), TRISAMPLE_OK);
  EQ(trisample_scramble_for_dimension(owen, 1, &d1), TRISAMPLE_OK);
  EQ(d0.kind, (uint32_t)TRISAMPLE_RANDOMIZATION_OWEN2);
  EQ(d0.parameter, trisample_random_hash32_pair(owen.parameter, 0));
  EQ(trisample_sobol_fill(d0, d1, 3, pts, 16), TRISAMPLE_OK);
  for (i = 0; i < 16; i++) {
    uint32_t plain[2];
    EQ(trisample_sobol_point(d0, d1, 3 + (uint32_t)i, p), TRISAMPLE_OK);
    CHECK(p[0] == pts[2 * i] && p[1] == pts[2 * i + 1]);
    EQ(trisample_sobol_sobol02(3 + (uint32_t)i, plain), TRISAMPLE_OK);
    EQ(plain[0], trisample_radical_inverse_van_der_corput_base2(3 + (uint32_t)i));
    EQ(plain[1], trisample_sobol_dimension1(3 + (uint32_t)i));
    EQ(p[0], trisample_scramble_owen_base2(plain[0], d0.parameter));
    EQ(p[1], trisample_scramble_owen_base2(plain[1], d1.parameter));
  }

  /* pmj02 and pmj02bn: 16 points, one in each of 16 columns and 16 rows. */
  EQ(trisample_pmj_scratch_words(16, TRISAMPLE_PMJ02), 3u);
  EQ(trisample_pmj_scratch_words(3, TRISAMPLE_PMJ02), 0u);
  EQ(trisample_pmj_scratch_words(16, 7), 0u);
  for (v = 0; v < 2; v++) {
    x_cells = y_cells = 0;
    CHECK(trisample_pmj_scratch_words(16, v) <= 64);
    EQ(trisample_pmj_fill(v, 42, pts, 16, scratch, 64), TRISAMPLE_OK);
    for (i = 0; i < 16; i++) {
      x_cells |= 1u << (pts[2 * i] >> 28);
      y_cells |= 1u << (pts[2 * i + 1] >> 28);
    }
    EQ(x_cells, 0xffffu);
    EQ(y_cells, 0xffffu);
  }
  EQ(trisample_pmj_fill(TRISAMPLE_PMJ02, 42, pts, 12, scratch, 64),
     TRISAMPLE_ERROR_UNSUPPORTED_COUNT);
  EQ(trisample_pmj_fill(TRISAMPLE_PMJ02BN, 42, pts, 16, scratch, 2),
     TRISAMPLE_ERROR_SCRATCH_TOO_SMALL);
  EQ(trisample_pmj_fill(2, 42, pts, 16, scratch, 64), TRISAMPLE_ERROR_INVALID_ARGUMENT);
  EQ(trisample_pmj_fill(TRISAMPLE_PMJ02, 42, pts, 16, pts + 8, 16), TRISAMPLE_ERROR_OVERLAP);
  EQ(trisample_pmj_fill(TRISAMPLE_PMJ02, 42, pts, 16, NULL, 64), TRISAMPLE_ERROR_NULL);

  /* Blue noise and white noise. */
  EQ(trisample_blue_noise_offset(3, 5, 0),
     ((uint32_t)trisample_blue_noise_rank(3, 5, 0) << 20) | (1u << 19));
  EQ(trisample_blue_noise_fill_row(60, 5, 1, row, 8), TRISAMPLE_OK);
  for (i = 0; i < 8; i++) {
    EQ(row[i], trisample_blue_noise_offset(60 + (uint32_t)i, 5, 1));
  }
  EQ(trisample_blue_noise_fill_row(0, 0, 0, NULL, 8), TRISAMPLE_ERROR_NULL);
  CHECK(trisample_blue_noise_white_noise_offset(1, 2, 3, 4) !=
        trisample_blue_noise_white_noise_offset(1, 2, 3, 5));

  /* PCG32. */
  EQ(trisample_random_pcg32_from_seed(7, &rng), TRISAMPLE_OK);
  for (i = 0; i < 100; i++) {
    EQ(trisample_random_pcg32_next_below(&rng, 10, &v), TRISAMPLE_OK);
    CHECK(v < 10);
  }
  EQ(trisample_random_pcg32_next_u32(NULL, &v), TRISAMPLE_ERROR_NULL);
  EQ(trisample_random_pcg32_next_u32(&rng, NULL), TRISAMPLE_ERROR_NULL);
  EQ(trisample_random_pcg32_fill(&rng, (uint32_t *)(void *)&rng, 1), TRISAMPLE_ERROR_OVERLAP);
}

int main(void) {
  planar();
  world();
  spherical();
  generators();
  printf("api: %d checks, %d failed\n", checks, failed);
  return failed ? 1 : 0;
}
