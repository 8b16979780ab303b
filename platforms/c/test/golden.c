/*
 * The golden vectors through the C API: prints, line for line, what
 * tests/golden/generator.rs prints (tests/golden/vectors.txt), with the same inputs
 * computed the same way. test.sh compares the output byte for byte, on the host and
 * on a Cortex-M4 under QEMU (newlib, semihosting). Exits 1 if any call fails.
 */
#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "trisample.h"

static int failures = 0;

static void check(int status) {
  if (status != TRISAMPLE_OK) {
    failures++;
  }
}

static void words(const uint32_t *w, size_t n) {
  size_t i;
  putchar('[');
  for (i = 0; i < n; i++) {
    printf(i ? ", %08" PRIx32 : "%08" PRIx32, w[i]);
  }
  putchar(']');
}

static void record(const char *name, const uint32_t *in, size_t n_in, const uint32_t *out,
                   size_t n_out) {
  printf("%s ", name);
  words(in, n_in);
  printf(" -> ");
  words(out, n_out);
  putchar('\n');
}

static const uint32_t SAMPLES[16] = {
    0x00000000u, 0xffffffffu, 0x80000000u, 0x00000001u, 0x55555555u, 0xaaaaaaaau,
    0x1b1b1b1bu, 0xe4e4e4e4u, 0x01234567u, 0x89abcdefu, 0xa15c02b7u, 0x7b47f409u,
    0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu,
};
#define N_SAMPLES 16

/* 0.0, 0.5, 0.25, 0.1, 0.99999994, 0.33333334, NaN, -1.0, 1.0, +inf as bit patterns. */
static const uint32_t SAMPLES_F32[10] = {
    0x00000000u, 0x3f000000u, 0x3e800000u, 0x3dcccccdu, 0x3f7fffffu,
    0x3eaaaaabu, 0x7fc00000u, 0xbf800000u, 0x3f800000u, 0x7f800000u,
};

static float from_bits(uint32_t w) {
  float f;
  memcpy(&f, &w, sizeof f);
  return f;
}

static uint32_t to_bits(float f) {
  uint32_t w;
  memcpy(&w, &f, sizeof w);
  return w;
}

static void split(uint64_t x, uint32_t out[2]) {
  out[0] = (uint32_t)(x >> 32);
  out[1] = (uint32_t)x;
}

static void split3(const uint64_t b[3], uint32_t out[6]) {
  split(b[0], out);
  split(b[1], out + 2);
  split(b[2], out + 4);
}

static uint64_t sample_64(size_t i) {
  return ((uint64_t)SAMPLES[i] << 32) | trisample_random_hash32(SAMPLES[i]);
}

static void sample_2d(size_t i, uint32_t u[2]) {
  u[0] = SAMPLES[i];
  u[1] = SAMPLES[(7 * i + 3) % N_SAMPLES];
}

static void basu_owen(void) {
  uint32_t b[3], u, all[3 * N_SAMPLES];
  size_t i;
  trisample_pcg32 rng;

  /* The batch form, checked against the scalar one below. */
  check(trisample_basu_owen_sample_slice(SAMPLES, N_SAMPLES, all));
  for (i = 0; i < N_SAMPLES; i++) {
    trisample_basu_owen_sample(SAMPLES[i], b);
    if (memcmp(b, all + 3 * i, sizeof b) != 0) {
      failures++;
    }
    record("basu_owen::sample", &SAMPLES[i], 1, b, 3);
  }
  for (i = 0; i < N_SAMPLES; i++) {
    trisample_basu_owen_sample(SAMPLES[i], b);
    u = trisample_basu_owen_invert(b);
    record("basu_owen::invert", b, 3, &u, 1);
  }
  check(trisample_random_pcg32_new(1, 1, &rng));
  for (i = 0; i < N_SAMPLES; i++) {
    uint32_t r0, r1;
    check(trisample_random_pcg32_next_u32(&rng, &r0));
    check(trisample_random_pcg32_next_u32(&rng, &r1));
    b[0] = r0 >> 1;
    b[1] = r1 >> 1;
    b[2] = 0u - (b[0] + b[1]);
    if (trisample_barycentric_check(b) == TRISAMPLE_OK) {
      check(trisample_basu_owen_invert_checked(b, &u));
      record("basu_owen::invert", b, 3, &u, 1);
    }
  }
}

static void basu_owen_64(void) {
  uint64_t b[3], u, back;
  uint32_t in[6], out[6];
  size_t i;
  for (i = 0; i < N_SAMPLES; i++) {
    u = sample_64(i);
    check(trisample_basu_owen_sample_64(u, b));
    split(u, in);
    split3(b, out);
    record("basu_owen::sample_64", in, 2, out, 6);
  }
  for (i = 0; i < N_SAMPLES; i++) {
    check(trisample_basu_owen_sample_64(sample_64(i), b));
    check(trisample_basu_owen_invert_64(b, &back));
    split3(b, in);
    split(back, out);
    record("basu_owen::invert_64", in, 6, out, 2);
  }
}

static void basu_owen_f32(void) {
  float b[3];
  uint32_t out[3], in[2];
  size_t i, k;
  for (i = 0; i < 10; i++) {
    check(trisample_basu_owen_sample_f32(from_bits(SAMPLES_F32[i]), b));
    for (k = 0; k < 3; k++) {
      out[k] = to_bits(b[k]);
    }
    record("basu_owen::sample_f32", &SAMPLES_F32[i], 1, out, 3);
  }
  for (i = 0; i < 10; i++) {
    check(trisample_basu_owen_sample_f32(from_bits(SAMPLES_F32[i]), b));
    in[0] = to_bits(b[0]);
    in[1] = to_bits(b[1]);
    out[0] = to_bits(trisample_basu_owen_invert_f32(b[0], b[1]));
    record("basu_owen::invert_f32", in, 2, out, 1);
  }
}

typedef int (*sample_2d_fn)(uint32_t, uint32_t, uint32_t[3]);
typedef int (*invert_2d_fn)(const uint32_t[3], uint32_t[2]);

static void two_d(const char *sample_name, const char *invert_name, sample_2d_fn sample,
                  invert_2d_fn invert) {
  uint32_t u[2], b[3], back[2];
  size_t i;
  for (i = 0; i < N_SAMPLES; i++) {
    sample_2d(i, u);
    check(sample(u[0], u[1], b));
    record(sample_name, u, 2, b, 3);
  }
  for (i = 0; i < N_SAMPLES; i++) {
    sample_2d(i, u);
    check(sample(u[0], u[1], b));
    check(invert(b, back));
    record(invert_name, b, 3, back, 2);
  }
}

/* Indices 0..8, then the samples as indices. */
static uint32_t index_at(size_t k) { return k < 8 ? (uint32_t)k : SAMPLES[k - 8]; }

static void generators(void) {
  const trisample_randomization none = {TRISAMPLE_RANDOMIZATION_NONE, 0};
  uint32_t i, v, p[2], seq[8], seed[4];
  size_t k;
  trisample_pcg32 rng;

  for (k = 0; k < 8 + N_SAMPLES; k++) {
    i = index_at(k);
    v = trisample_radical_inverse_van_der_corput_base2(i);
    record("radical_inverse::van_der_corput_base2", &i, 1, &v, 1);
  }
  for (k = 0; k < 8 + N_SAMPLES; k++) {
    i = index_at(k);
    /* Through the randomized form with no randomization: the same points. */
    check(trisample_radical_inverse_van_der_corput_base4_point(none, i, &v));
    record("radical_inverse::van_der_corput_base4", &i, 1, &v, 1);
  }
  for (k = 0; k < 8 + N_SAMPLES; k++) {
    i = index_at(k);
    check(trisample_sobol_sobol02(i, p));
    record("sobol::sobol02", &i, 1, p, 2);
  }
  check(trisample_random_pcg32_new(42, 54, &rng));
  check(trisample_random_pcg32_fill(&rng, seq, 8));
  seed[0] = 42;
  seed[1] = 0;
  seed[2] = 54;
  seed[3] = 0;
  record("random::Pcg32::new", seed, 4, seq, 8);
  check(trisample_random_pcg32_from_seed(7, &rng));
  check(trisample_random_pcg32_fill(&rng, seq, 8));
  seed[0] = 7;
  record("random::Pcg32::from_seed", seed, 2, seq, 8);
  for (k = 0; k < N_SAMPLES; k++) {
    v = trisample_random_hash32(SAMPLES[k]);
    record("random::hash32", &SAMPLES[k], 1, &v, 1);
  }
  for (k = 0; k < N_SAMPLES; k++) {
    v = trisample_random_hash32_pair(SAMPLES[k], ~SAMPLES[k]);
    record("random::hash32_pair", &SAMPLES[k], 1, &v, 1);
  }
}

/* tests/golden/generator.rs's SPHERICAL_TRIANGLES and SPHERICAL_SAMPLES, as bits. */
static const uint32_t SPHERICAL_TRIANGLES[5][9] = {
    {0x3f800000u, 0, 0, 0, 0x3f800000u, 0, 0, 0, 0x3f800000u},
    {0x3e4ccccdu, 0x3e99999au, 0x3f666666u, 0x3f4ccccdu, 0xbdcccccdu, 0x3ecccccdu,
     0xbe99999au, 0x3f333333u, 0x3f000000u},
    {0x3f800000u, 0, 0, 0x3f800000u, 0x38d1b717u, 0, 0x3f800000u, 0, 0x38d1b717u},
    {0x42040000u, 0x42e00000u, 0xc0800000u, 0xc29c0000u, 0x42400000u, 0x42900000u,
     0x42920000u, 0xc2920000u, 0xc2920000u},
    {0x3f800000u, 0, 0x3089705fu, 0xbf000000u, 0x3f5db3d7u, 0x3089705fu, 0xbf000000u,
     0xbf5db3d7u, 0x3089705fu},
};
static const uint32_t SPHERICAL_SAMPLES[4][2] = {
    {0, 0}, {0x3f000000u, 0x3f000000u}, {0x3e800000u, 0x3f400000u}, {0x3f7ffffeu, 0x3dcccccdu}};

/* One triangle's records: the f64 path's (`_precise`, the `spherical::` names) or
   the fast path's (the `spherical::fast::` names). */
typedef int (*solid_angle_fn)(const trisample_spherical_triangle *, float *);
typedef int (*sample_fn)(const trisample_spherical_triangle *, float, float, float[3]);
typedef int (*invert_fn)(const trisample_spherical_triangle *, const float[3], float[2]);
typedef int (*basu_owen_fn)(const trisample_spherical_triangle *, uint32_t, float[3]);
struct spherical_path {
  const char *names[4]; /* solid_angle, sample, invert, sample_basu_owen */
  solid_angle_fn solid_angle;
  sample_fn sample;
  invert_fn invert;
  basu_owen_fn sample_basu_owen;
};
static const struct spherical_path PRECISE = {
    {"spherical::solid_angle", "spherical::sample", "spherical::invert",
     "spherical::sample_basu_owen"},
    trisample_spherical_solid_angle_precise, trisample_spherical_sample_precise,
    trisample_spherical_invert_precise, trisample_spherical_sample_basu_owen_precise};
static const struct spherical_path FAST = {
    {"spherical::fast::solid_angle", "spherical::fast::sample", "spherical::fast::invert",
     "spherical::fast::sample_basu_owen"},
    trisample_spherical_solid_angle, trisample_spherical_sample, trisample_spherical_invert,
    trisample_spherical_sample_basu_owen};

static void spherical_records(const trisample_spherical_triangle *t, const uint32_t *vertices,
                              const struct spherical_path *p) {
  static const uint32_t BASU_OWEN[4] = {0, 0x80000000u, 0x12345678u, 0xffffffffu};
  size_t j, i;
  uint32_t in[12], out[3];
  float w[3], u[2], omega;
  for (i = 0; i < 9; i++) in[i] = vertices[i];
  check(p->solid_angle(t, &omega));
  out[0] = to_bits(omega);
  record(p->names[0], in, 9, out, 1);
  for (j = 0; j < 4; j++) {
    in[9] = SPHERICAL_SAMPLES[j][0];
    in[10] = SPHERICAL_SAMPLES[j][1];
    check(p->sample(t, from_bits(in[9]), from_bits(in[10]), w));
    for (i = 0; i < 3; i++) out[i] = to_bits(w[i]);
    record(p->names[1], in, 11, out, 3);
    for (i = 0; i < 3; i++) in[9 + i] = out[i];
    check(p->invert(t, w, u));
    out[0] = to_bits(u[0]);
    out[1] = to_bits(u[1]);
    record(p->names[2], in, 12, out, 2);
  }
  for (j = 0; j < 4; j++) {
    in[9] = BASU_OWEN[j];
    check(p->sample_basu_owen(t, BASU_OWEN[j], w));
    for (i = 0; i < 3; i++) out[i] = to_bits(w[i]);
    record(p->names[3], in, 10, out, 3);
  }
}

/* Each triangle on the f64 path, then on the fast path when it takes it (the order of
   tests/golden/generator.rs). */
static void spherical(void) {
  size_t k, i;
  for (k = 0; k < 5; k++) {
    trisample_spherical_triangle t;
    int fast = 0;
    for (i = 0; i < 3; i++) {
      t.a[i] = from_bits(SPHERICAL_TRIANGLES[k][i]);
      t.b[i] = from_bits(SPHERICAL_TRIANGLES[k][3 + i]);
      t.c[i] = from_bits(SPHERICAL_TRIANGLES[k][6 + i]);
    }
    spherical_records(&t, SPHERICAL_TRIANGLES[k], &PRECISE);
    check(trisample_spherical_uses_f32_fast_path(&t, &fast));
    if (fast) spherical_records(&t, SPHERICAL_TRIANGLES[k], &FAST);
  }
}

int main(void) {
  basu_owen();
  basu_owen_64();
  basu_owen_f32();
  two_d("square_root::sample", "square_root::invert", trisample_square_root_sample,
        trisample_square_root_invert);
  two_d("low_distortion::sample", "low_distortion::invert", trisample_low_distortion_sample,
        trisample_low_distortion_invert);
  generators();
  spherical();
  if (failures) {
    fprintf(stderr, "golden: %d C API calls failed\n", failures);
    return 1;
  }
  return 0;
}
