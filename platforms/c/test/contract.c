/*
 * The contract suite (tests/contract/README.md) through the C API, on the host and
 * under QEMU: test.sh embeds tests/contract/cases.txt as string literals in the
 * generated contract_cases.h (firmware has no file system), and this program parses
 * every line at run time. Each case of an op C has calls the C function with the
 * case's tokens converted to the C argument types; a token that the type cannot hold
 * (a uint32_t cannot hold -1, 1.9, 4294967296 or abc; an int32_t no 1.5; a size_t no
 * -1), or a wrong number of tokens for a fixed signature, is "not applicable: type",
 * as the C compiler would refuse such a call. Expected errors must be their
 * TRISAMPLE_ERROR_<KIND> code with nothing written; words must be exact; `value V rel
 * R` within R·|V| (exactly V when V is not finite). A C status is a code, no fields:
 * `error length needed N given M` checks the code and counts "fields not exposed".
 *
 * Prints one line per failed case (with its id and line), then
 *   contract: N applied, M not applicable (...), F failed
 * and exits 1 on any failure, on a malformed line or unknown op, or if an op C has ran
 * no case (so an empty or mis-embedded table cannot pass).
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "contract_cases.h"
#include "trisample.h"

#define MAX_TOKENS 24
#define MAX_LINE 1024
#define MAX_IDS 2048
#define MAX_ID 64

/*
 * The buffer every op writes into: the generators' points (pmj02's 131072-point case
 * is the largest, 1 MiB) and scratch; the other ops' outputs at its start. A count
 * whose points do not fit is "not applicable: memory" (none in the table today).
 */
#define BUF_WORDS ((1u << 18) + (1u << 16))
/* Aligned for a double too (fixed_triangle_area's area): a bare uint32_t array is
 * 8-byte aligned on Arm only by luck of the layout. */
static union {
  uint32_t words[BUF_WORDS];
  double d;
  uint64_t u;
} buf_storage;
#define buf (buf_storage.words)
/* Bytes at the start of buf that must still be the filler after an error. */
#define WATCHED 256

enum outcome { APPLIED, NA_TYPE, NA_MEMORY };
enum want_kind { W_ERROR, W_WORDS, W_VALUE, W_COUNT, W_CHOICE };

struct got {
  int status;           /* TRISAMPLE_OK or the error code */
  enum want_kind kind;  /* what the op yields on success: W_WORDS, W_VALUE or W_COUNT */
  uint32_t words[4];
  int nwords;
  double value;
  uint64_t count;
};

struct want {
  enum want_kind kind;
  int code;
  const char *error;
  uint32_t words[8];
  int nwords;
  double value, rel;
  uint64_t count;
  int fields; /* `error KIND needed N given M`: fields C cannot report */
};

/* ---- token conversions: the whole token, in range, or "does not fit the type" ---- */

static int is_digits(const char *s) {
  if (*s == '\0') {
    return 0;
  }
  for (; *s; s++) {
    if (*s < '0' || *s > '9') {
      return 0;
    }
  }
  return 1;
}

/* An unsigned decimal integer up to max (a sign, fraction or word does not fit). */
static int to_unsigned(const char *t, unsigned long long max, unsigned long long *out) {
  char *end;
  unsigned long long v;
  if (!is_digits(t)) {
    return 0;
  }
  errno = 0;
  v = strtoull(t, &end, 10);
  if (errno == ERANGE || *end != '\0' || v > max) {
    return 0;
  }
  *out = v;
  return 1;
}

static int to_u32(const char *t, uint32_t *out) {
  unsigned long long v;
  if (!to_unsigned(t, UINT32_MAX, &v)) {
    return 0;
  }
  *out = (uint32_t)v;
  return 1;
}

static int to_size(const char *t, size_t *out) {
  unsigned long long v;
  if (!to_unsigned(t, SIZE_MAX, &v)) {
    return 0;
  }
  *out = (size_t)v;
  return 1;
}

static int to_i32(const char *t, int32_t *out) {
  char *end;
  long long v;
  if (!is_digits(t + (*t == '-'))) {
    return 0;
  }
  errno = 0;
  v = strtoll(t, &end, 10);
  if (errno == ERANGE || *end != '\0' || v < INT32_MIN || v > INT32_MAX) {
    return 0;
  }
  *out = (int32_t)v;
  return 1;
}

/* A decimal float (digits, optional point and exponent), or nan, inf, -inf. */
static int is_decimal(const char *s) {
  int digits = 0;
  if (*s == '-' || *s == '+') {
    s++;
  }
  for (; *s >= '0' && *s <= '9'; s++) {
    digits++;
  }
  if (*s == '.') {
    for (s++; *s >= '0' && *s <= '9'; s++) {
      digits++;
    }
  }
  if (!digits) {
    return 0;
  }
  if (*s == 'e' || *s == 'E') {
    s++;
    if (*s == '-' || *s == '+') {
      s++;
    }
    if (!(*s >= '0' && *s <= '9')) {
      return 0;
    }
    while (*s >= '0' && *s <= '9') {
      s++;
    }
  }
  return *s == '\0';
}

static int to_double(const char *t, double *out) {
  char *end;
  if (strcmp(t, "nan") == 0) {
    *out = NAN;
    return 1;
  }
  if (strcmp(t, "inf") == 0 || strcmp(t, "+inf") == 0) {
    *out = INFINITY;
    return 1;
  }
  if (strcmp(t, "-inf") == 0) {
    *out = -INFINITY;
    return 1;
  }
  if (!is_decimal(t)) {
    return 0;
  }
  *out = strtod(t, &end); /* overflow gives inf, underflow 0: the nearest double */
  return *end == '\0';
}

/* A float: strtof rounds the decimal once (1e39 is inf and 1e-50 is 0, as in Rust). */
static int to_f32(const char *t, float *out) {
  char *end;
  double d;
  if (!to_double(t, &d)) {
    return 0;
  }
  if (isnan(d) || isinf(d)) {
    *out = (float)d;
    return 1;
  }
  *out = strtof(t, &end);
  return *end == '\0';
}

static int f32s(char **tok, int n, float *out) {
  int i;
  for (i = 0; i < n; i++) {
    if (!to_f32(tok[i], &out[i])) {
      return 0;
    }
  }
  return 1;
}

/* ---- the ops ---- */

typedef enum outcome (*op_fn)(char **tok, int ntok, struct got *g);

static enum outcome op_basu_owen_sample(char **tok, int ntok, struct got *g) {
  uint32_t u, *out = buf;
  if (ntok != 1 || !to_u32(tok[0], &u)) {
    return NA_TYPE;
  }
  trisample_basu_owen_sample(u, out); /* the fixed signature: no status */
  g->status = TRISAMPLE_OK;
  g->kind = W_WORDS;
  memcpy(g->words, out, 3 * sizeof *out);
  g->nwords = 3;
  return APPLIED;
}

static enum outcome op_basu_owen_invert(char **tok, int ntok, struct got *g) {
  uint32_t b[3], *out = buf;
  int i;
  if (ntok != 3) {
    return NA_TYPE; /* const uint32_t b[3]: always three words */
  }
  for (i = 0; i < 3; i++) {
    if (!to_u32(tok[i], &b[i])) {
      return NA_TYPE;
    }
  }
  /* The checked form: the fixed trisample_basu_owen_invert maps a non-point to the
     nearest point instead of refusing it. */
  g->status = trisample_basu_owen_invert_checked(b, out);
  g->kind = W_WORDS;
  g->words[0] = *out;
  g->nwords = 1;
  return APPLIED;
}

static enum outcome op_triangle_area(char **tok, int ntok, struct got *g) {
  float v[3][3];
  trisample_triangle *t = (trisample_triangle *)(void *)buf;
  float *area = (float *)(void *)(buf + 16);
  if (ntok != 9 || !f32s(tok, 9, &v[0][0])) {
    return NA_TYPE;
  }
  g->kind = W_VALUE;
  g->status = trisample_triangle_new((const float(*)[3])v, t);
  if (g->status == TRISAMPLE_OK) {
    g->status = trisample_triangle_area(t, area);
    g->value = *area;
  }
  return APPLIED;
}

static enum outcome op_triangle_roundtrip(char **tok, int ntok, struct got *g) {
  float v[3][3];
  uint32_t u;
  trisample_triangle *t = (trisample_triangle *)(void *)buf;
  float *p = (float *)(void *)(buf + 16);
  uint32_t *back = buf + 20;
  if (ntok != 10 || !f32s(tok, 9, &v[0][0]) || !to_u32(tok[9], &u)) {
    return NA_TYPE;
  }
  g->kind = W_WORDS;
  g->nwords = 1;
  g->status = trisample_triangle_new((const float(*)[3])v, t);
  if (g->status == TRISAMPLE_OK) {
    g->status = trisample_triangle_sample_basu_owen(t, u, p);
  }
  if (g->status == TRISAMPLE_OK) {
    g->status = trisample_triangle_invert_basu_owen(t, p, back);
    g->words[0] = *back;
  }
  return APPLIED;
}

static enum outcome op_fixed_triangle_area(char **tok, int ntok, struct got *g) {
  trisample_fixed_triangle t;
  double *area = (double *)(void *)buf;
  int i;
  if (ntok != 9) {
    return NA_TYPE;
  }
  for (i = 0; i < 9; i++) {
    if (!to_i32(tok[i], &t.vertices[i / 3][i % 3])) {
      return NA_TYPE;
    }
  }
  g->kind = W_VALUE;
  g->status = trisample_fixed_triangle_area(&t, area);
  g->value = *area;
  return APPLIED;
}

static enum outcome op_spherical_solid_angle(char **tok, int ntok, struct got *g) {
  float v[9];
  trisample_spherical_triangle t;
  float *omega = (float *)(void *)buf;
  if (ntok != 9 || !f32s(tok, 9, v)) {
    return NA_TYPE;
  }
  memcpy(t.a, v, sizeof t.a);
  memcpy(t.b, v + 3, sizeof t.b);
  memcpy(t.c, v + 6, sizeof t.c);
  g->kind = W_VALUE;
  g->status = trisample_spherical_solid_angle(&t, omega);
  g->value = *omega;
  return APPLIED;
}

/* The generators: count points from index 0 into buf (count words per point). */
static const trisample_randomization NONE = {TRISAMPLE_RANDOMIZATION_NONE, 0};

static enum outcome count_arg(char **tok, int ntok, size_t words_per_point, size_t *n) {
  if (ntok != 1 || !to_size(tok[0], n)) {
    return NA_TYPE;
  }
  return *n > BUF_WORDS / words_per_point ? NA_MEMORY : APPLIED;
}

static enum outcome op_van_der_corput4(char **tok, int ntok, struct got *g) {
  size_t n;
  enum outcome o = count_arg(tok, ntok, 1, &n);
  if (o != APPLIED) {
    return o;
  }
  g->kind = W_COUNT;
  g->status = trisample_radical_inverse_van_der_corput_base4_fill(NONE, 0, buf, n);
  g->count = n;
  return APPLIED;
}

static enum outcome op_sobol02(char **tok, int ntok, struct got *g) {
  size_t n;
  enum outcome o = count_arg(tok, ntok, 2, &n);
  if (o != APPLIED) {
    return o;
  }
  g->kind = W_COUNT;
  g->status = trisample_sobol_fill(NONE, NONE, 0, buf, n);
  g->count = n;
  return APPLIED;
}

static enum outcome op_pmj02(char **tok, int ntok, struct got *g) {
  size_t n, scratch;
  enum outcome o = count_arg(tok, ntok, 2, &n);
  if (o != APPLIED) {
    return o;
  }
  /* The scratch a caller sizes with trisample_pmj_scratch_words (0 when unsupported),
     after the points. */
  scratch = trisample_pmj_scratch_words(n, TRISAMPLE_PMJ02);
  if (scratch > BUF_WORDS - 2 * n) {
    return NA_MEMORY;
  }
  g->kind = W_COUNT;
  g->status = trisample_pmj_fill(TRISAMPLE_PMJ02, 0, buf, n, buf + 2 * n, scratch);
  g->count = n;
  return APPLIED;
}

static const struct {
  const char *name;
  op_fn fn;
} OPS[] = {
    {"basu_owen_sample", op_basu_owen_sample},
    {"basu_owen_invert", op_basu_owen_invert},
    {"triangle_area", op_triangle_area},
    {"triangle_roundtrip", op_triangle_roundtrip},
    {"fixed_triangle_area", op_fixed_triangle_area},
    {"spherical_solid_angle", op_spherical_solid_angle},
    {"van_der_corput4", op_van_der_corput4},
    {"sobol02", op_sobol02},
    {"pmj02", op_pmj02},
};
#define NOPS ((int)(sizeof OPS / sizeof OPS[0]))
static int applied_by_op[NOPS];

/* The ops of the table that the C API does not have: skipped and counted, with why. */
static const struct {
  const char *name, *why;
} ABSENT[] = {
    {"light_choice", "C has no light_choice"},
    {"bilinear_pdf", "C has no light sampling"},
    {"light_strategy", "C has no light sampling"},
    {"light_pdf", "C has no light sampling"},
    {"basu_owen_sample_slice", "C's slice forms take one count n for input and output"},
    {"basu_owen_invert_slice", "C's slice forms take one count n for input and output"},
    {"pmj02bn_tables", "C has no Pmj02BnSampler"},
};

static const struct {
  const char *name;
  int code;
} KINDS[] = {
    {"null", TRISAMPLE_ERROR_NULL},
    {"alignment", TRISAMPLE_ERROR_ALIGNMENT},
    {"length", TRISAMPLE_ERROR_LENGTH},
    {"overlap", TRISAMPLE_ERROR_OVERLAP},
    {"not_a_point", TRISAMPLE_ERROR_NOT_A_POINT},
    {"non_finite", TRISAMPLE_ERROR_NON_FINITE},
    {"zero_length", TRISAMPLE_ERROR_ZERO_LENGTH},
    {"index_overflow", TRISAMPLE_ERROR_INDEX_OVERFLOW},
    {"unsupported_count", TRISAMPLE_ERROR_UNSUPPORTED_COUNT},
    {"scratch_too_small", TRISAMPLE_ERROR_SCRATCH_TOO_SMALL},
    {"no_valid_stratum", TRISAMPLE_ERROR_NO_VALID_STRATUM},
    {"invalid_argument", TRISAMPLE_ERROR_INVALID_ARGUMENT},
};

static const char *kind_of(int code) {
  size_t i;
  for (i = 0; i < sizeof KINDS / sizeof KINDS[0]; i++) {
    if (KINDS[i].code == code) {
      return KINDS[i].name;
    }
  }
  return "?";
}

/* ---- parsing ---- */

static char *trim(char *s) {
  char *e;
  while (*s == ' ' || *s == '\t' || *s == '\r') {
    s++;
  }
  e = s + strlen(s);
  while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) {
    *--e = '\0';
  }
  return s;
}

static int split_ws(char *s, char **tok, int max) {
  int n = 0;
  char *t = strtok(s, " \t");
  while (t != NULL) {
    if (n == max) {
      return -1;
    }
    tok[n++] = t;
    t = strtok(NULL, " \t");
  }
  return n;
}

static int parse_want(char *s, struct want *w) {
  char *tok[12];
  int n = split_ws(s, tok, 12), i;
  unsigned long long c;
  size_t k;
  if (n < 1) {
    return 0;
  }
  if (strcmp(tok[0], "error") == 0 && n == 6) {
    /* The fields must be numbers; C then checks the kind alone. */
    if (strcmp(tok[2], "needed") != 0 || strcmp(tok[4], "given") != 0 ||
        !to_unsigned(tok[3], UINT64_MAX, &c) || !to_unsigned(tok[5], UINT64_MAX, &c)) {
      return 0;
    }
    w->fields = 1;
    n = 2;
  }
  if (strcmp(tok[0], "error") == 0 && n == 2) {
    for (k = 0; k < sizeof KINDS / sizeof KINDS[0]; k++) {
      if (strcmp(tok[1], KINDS[k].name) == 0) {
        w->kind = W_ERROR;
        w->code = KINDS[k].code;
        w->error = KINDS[k].name;
        return 1;
      }
    }
    return 0;
  }
  if (strcmp(tok[0], "words") == 0 && n >= 2 && n <= 9) {
    w->kind = W_WORDS;
    w->nwords = n - 1;
    for (i = 1; i < n; i++) {
      if (!to_u32(tok[i], &w->words[i - 1])) {
        return 0;
      }
    }
    return 1;
  }
  if (strcmp(tok[0], "value") == 0 && n == 4 && strcmp(tok[2], "rel") == 0) {
    w->kind = W_VALUE;
    return to_double(tok[1], &w->value) && to_double(tok[3], &w->rel);
  }
  if (strcmp(tok[0], "count") == 0 && n == 2) {
    w->kind = W_COUNT;
    if (!to_unsigned(tok[1], UINT64_MAX, &c)) {
      return 0;
    }
    w->count = c;
    return 1;
  }
  if (strcmp(tok[0], "choice") == 0 && n == 2) {
    w->kind = W_CHOICE;
    return 1;
  }
  return 0;
}

static int valid_id(const char *s) {
  if (*s == '\0' || strlen(s) >= MAX_ID) {
    return 0;
  }
  for (; *s; s++) {
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '-')) {
      return 0;
    }
  }
  return 1;
}

static char ids[MAX_IDS][MAX_ID];
static int nids = 0;
static int failed = 0, applied = 0, na_type = 0, na_memory = 0, na_op = 0, malformed = 0;
static int fields_not_exposed = 0;

/* Compares what the op gave with the expectation; prints and counts a failure. */
static void judge(const char *id, int line, const char *op, const struct want *w,
                  const struct got *g, int untouched) {
  char why[256];
  int ok = 1, i;
  why[0] = '\0';
  if (w->kind == W_ERROR) {
    if (g->status != w->code) {
      ok = 0;
      if (g->status == TRISAMPLE_OK) {
        sprintf(why, "succeeded, want error %s (%d)", w->error, w->code);
      } else {
        sprintf(why, "error %s (%d), want %s (%d)", kind_of(g->status), g->status, w->error,
                w->code);
      }
    } else if (!untouched) {
      ok = 0;
      sprintf(why, "error %s, but something was written", w->error);
    }
  } else if (g->status != TRISAMPLE_OK) {
    ok = 0;
    sprintf(why, "error %s (%d), want success", kind_of(g->status), g->status);
  } else if (w->kind != g->kind) {
    ok = 0;
    sprintf(why, "C's %s cannot give this kind of outcome", op);
  } else if (w->kind == W_WORDS) {
    ok = w->nwords == g->nwords;
    for (i = 0; ok && i < g->nwords; i++) {
      ok = w->words[i] == g->words[i];
    }
    if (!ok) {
      int len = sprintf(why, "words");
      for (i = 0; i < g->nwords; i++) {
        len += sprintf(why + len, " %lu", (unsigned long)g->words[i]);
      }
      len += sprintf(why + len, ", want");
      for (i = 0; i < w->nwords; i++) {
        len += sprintf(why + len, " %lu", (unsigned long)w->words[i]);
      }
    }
  } else if (w->kind == W_VALUE) {
    if (isnan(w->value)) {
      ok = isnan(g->value);
    } else if (isinf(w->value)) {
      ok = g->value == w->value;
    } else {
      ok = fabs(g->value - w->value) <= w->rel * fabs(w->value);
    }
    if (!ok) {
      sprintf(why, "value %.17g, want %.17g within %g relative", g->value, w->value, w->rel);
    }
  } else if (w->kind == W_COUNT) {
    ok = g->count == w->count;
    if (!ok) {
      sprintf(why, "count %llu, want %llu", (unsigned long long)g->count,
              (unsigned long long)w->count);
    }
  }
  if (!ok) {
    failed++;
    printf("FAIL %s (line %d, %s): %s\n", id, line, op, why);
  }
}

static void run_line(const char *raw, int line) {
  static char s[MAX_LINE], raw_args[MAX_LINE];
  char *field[4], *p, *hash, *tok[MAX_TOKENS];
  struct want w;
  struct got g;
  int nf, i, k, ntok, untouched;
  size_t j;
  enum outcome o;

  if (strlen(raw) >= MAX_LINE) {
    malformed++;
    printf("FAIL line %d: longer than %d characters\n", line, MAX_LINE - 1);
    return;
  }
  strcpy(s, raw);
  hash = strchr(s, '#');
  if (hash != NULL) {
    *hash = '\0';
  }
  p = trim(s);
  if (*p == '\0') {
    return;
  }
  /* Four fields separated by " | ". */
  for (nf = 0; nf < 4; nf++) {
    char *bar = strstr(p, " | ");
    field[nf] = p;
    if (bar == NULL) {
      nf++;
      break;
    }
    *bar = '\0';
    p = bar + 3;
  }
  if (nf != 4 || strstr(field[3], " | ") != NULL) {
    malformed++;
    printf("FAIL line %d: not four fields separated by \" | \": %s\n", line, raw);
    return;
  }
  for (i = 0; i < 4; i++) {
    field[i] = trim(field[i]);
  }
  if (!valid_id(field[0])) {
    malformed++;
    printf("FAIL line %d: bad id \"%s\"\n", line, field[0]);
    return;
  }
  for (i = 0; i < nids; i++) {
    if (strcmp(ids[i], field[0]) == 0) {
      malformed++;
      printf("FAIL line %d: duplicate id %s\n", line, field[0]);
      return;
    }
  }
  if (nids < MAX_IDS) {
    strcpy(ids[nids++], field[0]);
  }
  memset(&w, 0, sizeof w);
  if (!parse_want(field[3], &w)) {
    malformed++;
    printf("FAIL %s (line %d): bad expectation\n", field[0], line);
    return;
  }
  for (k = 0; k < NOPS && strcmp(OPS[k].name, field[1]) != 0; k++) {
  }
  if (k == NOPS) {
    for (j = 0; j < sizeof ABSENT / sizeof ABSENT[0]; j++) {
      if (strcmp(ABSENT[j].name, field[1]) == 0) {
        na_op++;
        printf("n/a  %s (line %d, %s): not applicable: %s\n", field[0], line, field[1],
               ABSENT[j].why);
        return;
      }
    }
    malformed++;
    printf("FAIL %s (line %d): op %s is unknown to this runner (add it to OPS or ABSENT)\n",
           field[0], line, field[1]);
    return;
  }
  strcpy(raw_args, field[2]);
  ntok = split_ws(field[2], tok, MAX_TOKENS);
  if (ntok < 0) {
    malformed++;
    printf("FAIL %s (line %d): more than %d arguments\n", field[0], line, MAX_TOKENS);
    return;
  }
  memset(&g, 0, sizeof g);
  memset(buf, 0xa5, WATCHED);
  o = OPS[k].fn(tok, ntok, &g);
  if (o == NA_TYPE) {
    na_type++;
    printf("n/a  %s (line %d, %s): not applicable: type (C's arguments cannot hold "
           "\"%s\")\n",
           field[0], line, field[1], raw_args);
    return;
  }
  if (o == NA_MEMORY) {
    na_memory++;
    printf("n/a  %s (line %d, %s): not applicable: memory (its points need more than the "
           "runner's %u words)\n",
           field[0], line, field[1], BUF_WORDS);
    return;
  }
  applied++;
  applied_by_op[k]++;
  fields_not_exposed += w.fields;
  untouched = 1;
  for (j = 0; j < WATCHED; j++) {
    if (((const unsigned char *)buf)[j] != 0xa5) {
      untouched = 0;
      break;
    }
  }
  judge(field[0], line, field[1], &w, &g, untouched);
}

int main(void) {
  int i, n = (int)(sizeof CONTRACT_LINES / sizeof CONTRACT_LINES[0]), missing = 0;
  for (i = 0; i < n; i++) {
    run_line(CONTRACT_LINES[i], i + 1);
  }
  for (i = 0; i < NOPS; i++) {
    if (applied_by_op[i] == 0) {
      missing++;
      printf("FAIL %s: no case of this op ran (the table or its embedding is incomplete)\n",
             OPS[i].name);
    }
  }
  printf("contract: %s, %d lines; applied by op:", CONTRACT_FILE, n);
  for (i = 0; i < NOPS; i++) {
    printf(" %s %d", OPS[i].name, applied_by_op[i]);
  }
  printf("\n");
  printf("contract: %d applied, %d not applicable (type %d, op not in C %d, memory %d), "
         "%d failed; error fields not exposed (the code checked) %d\n",
         applied, na_type + na_op + na_memory, na_type, na_op, na_memory,
         failed + malformed + missing, fields_not_exposed);
  return failed || malformed || missing ? 1 : 0;
}
