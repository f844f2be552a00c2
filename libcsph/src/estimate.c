/* estimate.c - the memory a number of particles will need, estimated before anything is allocated
 * (csph_sim_memory_estimate), so that a scene too large for the machine fails with a message
 * instead of being killed by the OS half-way through its allocations. */
#include <math.h>

#include "impl.h"

/* Neighbour-list entries per particle of a uniform lattice: the lattice points within the list
 * reach (2 + skin) h, h = k_h dx (METHOD 2.3, 13), i.e. the volume of that ball in units of dx^d. */
static double list_entries(const csph_config *cfg, int dim) {
  const double r = (CSPH_KAPPA + cfg->skin) * cfg->k_h;
  const double pi = 3.14159265358979323846;
  return dim == 1 ? 2.0 * r : dim == 2 ? pi * r * r : 4.0 / 3.0 * pi * r * r * r;
}

int csph_sim_memory_estimate(const csph_sim *sim, int64_t n, int64_t *bytes) {
  CSPH_CHECK_HANDLE(sim);
  if (!bytes) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_memory_estimate: NULL bytes");
  if (n < 1 || n > INT32_MAX / 2)
    return csph_error(sim->ctx, CSPH_ERR_ARG, "particle count %lld outside [1, %d]", (long long)n, INT32_MAX / 2);
  csph_sim probe = *sim; /* the fields that csph_sim_resize would allocate with these materials */
  CSPH_CALL(csph_terms_of(sim->ctx, &sim->cfg, sim->mats, sim->nmat, &probe.terms));
  probe.need = csph_fields_need(&probe);
  const double count = (double)n;
  double total = (double)csph_fields_bytes(&probe, n + n / 4 + 16); /* the headroom of csph_parts_add */
  /* lists: int32 entries, grown by 1.5x (csph_grow: 1.25x on average), and their int64 starts */
  total += count * list_entries(&sim->cfg, sim->dim) * 1.25 * sizeof(int32_t) + (count + 1.0) * sizeof(int64_t);
  /* cells (at most 2 n + 8, csph_grid_make): their starts and largest h; per particle its cell, the
   * binned order, the reordering scratch and the search's copies of x_ref and h_ref (neighbor_lists.c) */
  total += (2.0 * count + 9.0) * (sizeof(int64_t) + sizeof(double)) +
           count * (sizeof(int64_t) + sizeof(int32_t) + sizeof(double) + 4.0 * sizeof(double));
  *bytes = (int64_t)ceil(total);
  return CSPH_OK;
}
