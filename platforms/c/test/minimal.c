/*
 * The smallest use: the three fixed Basu–Owen functions only. test.sh builds it for the
 * Cortex-M4 to measure what they cost in a firmware image, and runs it.
 */
#include <stdint.h>
#include <stdio.h>

#include "trisample.h"

int main(void) {
  const uint32_t u[2] = {0x12345678u, 0x9abcdef0u};
  uint32_t b[6], one[3];
  if (trisample_basu_owen_sample_slice(u, 2, b) != TRISAMPLE_OK) {
    return 1;
  }
  trisample_basu_owen_sample(u[1], one);
  if (trisample_basu_owen_invert(b) != u[0] || trisample_basu_owen_invert(one) != u[1]) {
    return 1;
  }
  puts("minimal: ok");
  return 0;
}
