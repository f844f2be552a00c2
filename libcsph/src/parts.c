/* parts.c - the one path that adds and removes particles (for splitting, merging and the
 * migration between ranks): every allocated field follows, global ids stay with their particles
 * and new particles get fresh ones, the generation counter changes and the neighbour lists (and
 * ghosts) are rebuilt at the next step. */
#include <string.h>

#include "comm.h"
#include "impl.h"

int csph_parts_reset(csph_sim *sim, int64_t n) {
  csph_fields_free(sim);
  sim->cap = 0;
  sim->n = 0;
  sim->ng = 0;
  sim->nimport = 0;
  int64_t first;
  return csph_parts_add(sim, n, &first);
}

/* The id of the next new particle: after init or resume, one past the largest id of any rank. */
static int64_t next_id(csph_sim *sim) {
  if (sim->next_id > 0) return sim->next_id;
  const int64_t *id = CSPH_I64(sim, ID);
  int64_t top = -1;
  for (int64_t i = 0; i < sim->n; ++i) top = id[i] > top ? id[i] : top;
  csph_comm_reduce_i64(sim, &top, 1, CSPH_COMM_MAX);
  return top + 1;
}

int csph_parts_add(csph_sim *sim, int64_t count, int64_t *first) {
  const int64_t n = sim->n, total = n + count;
  if (count < 0 || total > INT32_MAX / 2)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "adding %lld particles to %lld: the count must be in [0, %d]",
                      (long long)count, (long long)n, INT32_MAX / 2);
  const int64_t id0 = sim->initialized ? next_id(sim) : 0; /* before init, init numbers them */
  if (total > sim->cap || !sim->field[CSPH_F_X]) CSPH_CALL(csph_fields_reserve(sim, total + total / 4 + 16, n));
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!sim->field[f]) continue;
    const size_t es = csph_fields_elem_size(f);
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
      memset((char *)sim->field[f] + ((size_t)c * (size_t)sim->stride + (size_t)n) * es, 0, (size_t)count * es);
  }
  if (sim->initialized) {
    int64_t *id = CSPH_I64(sim, ID);
    for (int64_t j = 0; j < count; ++j) id[n + j] = id0 + j;
    sim->next_id = id0 + count;
  }
  sim->n = total;
  sim->ng = 0;
  sim->nimport = 0;
  sim->lists_stale = 1;
  sim->generation++;
  *first = n;
  return CSPH_OK;
}

int csph_parts_remove(csph_sim *sim, const uint8_t *keep) {
  const int64_t n = sim->n;
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_of, &sim->cell_of_cap, n, sizeof(int64_t), "particle map"));
  int64_t *perm = sim->cell_of, kept = 0; /* perm[j]: old index of the j-th kept particle */
  for (int64_t i = 0; i < n; ++i)
    if (keep[i]) perm[kept++] = i;
  if (kept == 0) return csph_error(sim->ctx, CSPH_ERR_ARG, "removing particles: none of the %lld would remain", (long long)n);
  if (sim->initialized) sim->next_id = next_id(sim); /* the largest id may be among the removed */
  sim->n = kept;
  sim->ng = 0;
  sim->nimport = 0;
  sim->lists_stale = 1;
  return csph_fields_permute(sim, perm);
}
