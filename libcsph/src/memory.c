/* memory.c - growth of internal arrays (amortised: never inside the step loop once sized). */
#include <stdlib.h>
#include <string.h>

#include "impl.h"

int csph_grow(csph_ctx *ctx, void **p, int64_t *cap, int64_t need, size_t elem, const char *what) {
  if (need <= *cap && *p) return CSPH_OK;
  int64_t ncap = *cap > 0 ? *cap : 16;
  while (ncap < need) ncap += ncap / 2 + 16;
  void *q = realloc(*p, (size_t)ncap * elem);
  if (!q) return csph_error(ctx, CSPH_ERR_NOMEM, "out of memory for %s (%lld entries)", what, (long long)ncap);
  *p = q;
  *cap = ncap;
  return CSPH_OK;
}

/* memcpy split into equal chunks over the team (a rebuild copies every field). */
void csph_copy_parallel(const csph_ctx *ctx, void *dst, const void *src, size_t bytes) {
  const int64_t chunk = 1 << 16, nchunk = (int64_t)((bytes + chunk - 1) / chunk);
#pragma omp parallel for schedule(static) num_threads(csph_team(ctx, (int64_t)(bytes / sizeof(double))))
  for (int64_t c = 0; c < nchunk; ++c) {
    size_t off = (size_t)c * chunk, len = bytes - off < (size_t)chunk ? bytes - off : (size_t)chunk;
    memcpy((char *)dst + off, (const char *)src + off, len);
  }
}
