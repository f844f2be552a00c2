/* neighbors.c - cell lists, spatial reordering and Verlet lists with a skin (METHOD 13). */
#include <math.h>
#include <stdio.h>

#include "grid.h"
#include "comm.h"
#include "impl.h"

/* Reorder the real particles along the cells (PERFORMANCE.md: unsorted particles are ~10x slower). */
static int sort_particles(csph_sim *sim, double cell) {
  csph_grid g;
  csph_grid_make(sim->ctx, &g, CSPH_R(sim, X), sim->stride, sim->dim, sim->n, cell);
  CSPH_CALL(csph_grid_bin(sim, &g, CSPH_R(sim, X), sim->n));
  int64_t *perm = sim->cell_of; /* reuse: perm[i] = old index of new particle i */
  for (int64_t i = 0; i < sim->n; ++i) perm[i] = sim->cell_item[i];
  return csph_fields_permute(sim, perm);
}

int csph_neighbors_build(csph_sim *sim, int sort) {
  if (sort) CSPH_CALL(csph_halo_wrap(sim)); /* with several ranks particles move: n and the storage change */
  const int64_t n = sim->n, st = sim->stride;
  double hmax = 0.0; /* local: the cells of the sort order this rank's particles */
  const double *h = CSPH_R(sim, H);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(max : hmax)
  for (int64_t i = 0; i < n; ++i) hmax = h[i] > hmax ? h[i] : hmax;
  const double cell = (CSPH_KAPPA + sim->cfg.skin) * hmax;
  if (sort) CSPH_CALL(sort_particles(sim, cell));
  {
    const double *x = CSPH_R(sim, X);
    double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
    for (int k = 0; k < sim->dim; ++k) csph_copy_parallel(sim->ctx, xr + k * st, x + k * st, (size_t)n * sizeof(double));
    csph_copy_parallel(sim->ctx, hr, CSPH_R(sim, H), (size_t)n * sizeof(double));
  }
  return csph_neighbors_rebuild_lists(sim);
}

int csph_neighbors_check_resolution(csph_sim *sim, int status) {
  const int64_t n = sim->n, st = sim->stride;
  const double *x = CSPH_R(sim, X), *h = CSPH_R(sim, H);
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(min : bad)
  for (int64_t i = 0; i < n; ++i)
    for (int k = 0; k < sim->dim; ++k)
      if (!(fabs(x[k * st + i]) < CSPH_POSITION_RANGE * h[i])) bad = i < bad ? i : bad;
  if (bad == n) return CSPH_OK;
  int k = 0;
  while (k + 1 < sim->dim && fabs(x[k * st + bad]) < CSPH_POSITION_RANGE * h[bad]) ++k;
  const double xk = x[k * st + bad];
  char when[64] = "";
  if (status == CSPH_ERR_PHYSICS)
    snprintf(when, sizeof(when), "step %lld, t = %.9g: ", (long long)sim->clock.step, sim->clock.t);
  return csph_error(sim->ctx, status,
                    "%sparticle %lld: field 'x'[%d] = %.17g is too far out for its smoothing length h = %g "
                    "(|x| must stay below 2^32 h = %g, beyond which doubles are more than 2^-20 h apart)",
                    when, (long long)CSPH_I64(sim, ID)[bad], k, xk, h[bad], CSPH_POSITION_RANGE * h[bad]);
}

int csph_neighbors_refresh(csph_sim *sim, int allow_sort, double lookahead) {
  if (sim->lists_stale) {
    CSPH_CALL(csph_comm_agree(sim, csph_neighbors_check_resolution(sim, CSPH_ERR_PHYSICS)));
    return csph_neighbors_build(sim, allow_sort);
  }
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  const double *x = CSPH_R(sim, X), *xr = CSPH_R(sim, X_REF), *h = CSPH_R(sim, H), *hr = CSPH_R(sim, H_REF);
  const double *v = CSPH_R(sim, V);
  /* The lists hold the pairs with r < (kappa + skin) h_ab at the reference state. A pair can
   * enter the interaction range r < kappa h_ab only after d_a + d_b + kappa (dh_a + dh_b)/2
   * exceeded skin h_ab, which needs one particle with d_i + kappa dh_i / 2 >= skin h_i / 2
   * (METHOD 13, per particle so that strongly varying h costs no extra pairs). At a step start
   * the displacement of the coming stage is added, so that the lists are rebuilt (and the
   * particles re-sorted) there rather than in the middle of a step. */
  double worst = 0.0;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(max : worst)
  for (int64_t i = 0; i < n; ++i) {
    double d2 = 0.0, v2 = 0.0;
    for (int k = 0; k < dim; ++k) {
      double d = x[k * st + i] - xr[k * st + i];
      d2 += d * d;
      v2 += v[k * st + i] * v[k * st + i];
    }
    double dh = h[i] - hr[i];
    double used = (sqrt(d2) + lookahead * sqrt(v2) + 0.5 * CSPH_KAPPA * (dh > 0.0 ? dh : 0.0)) / hr[i];
    worst = used > worst ? used : worst;
  }
  csph_comm_reduce(sim, &worst, 1, CSPH_COMM_MAX); /* every rank rebuilds, the halo with the lists */
  if (worst < 0.5 * sim->cfg.skin) return CSPH_OK;
  CSPH_CALL(csph_comm_agree(sim, csph_neighbors_check_resolution(sim, CSPH_ERR_PHYSICS)));
  return csph_neighbors_build(sim, allow_sort);
}

int csph_neighbors_check_overlap(csph_sim *sim) {
  csph_halo_update(sim, CSPH_HALO_STATE); /* the ghosts' positions of the new lists */
  const int64_t n = sim->n, st = sim->stride;
  const double *x = CSPH_R(sim, X);
  const int64_t *id = CSPH_I64(sim, ID);
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(min : bad)
  for (int64_t a = 0; a < n; ++a)
    for (int64_t j = sim->nb_start[a]; j < sim->nb_start[a + 1]; ++j) {
      int32_t b = sim->nb_list[j];
      int same = 1;
      for (int k = 0; k < sim->dim; ++k) same &= x[k * st + b] == x[k * st + a];
      if (same) bad = a < bad ? a : bad;
    }
  if (bad == n) return CSPH_OK;
  for (int64_t j = sim->nb_start[bad]; j < sim->nb_start[bad + 1]; ++j) {
    int32_t b = sim->nb_list[j];
    int same = 1;
    for (int k = 0; k < sim->dim; ++k) same &= x[k * st + b] == x[k * st + bad];
    if (!same) continue;
    if (id[b] != id[bad]) /* b is a real particle or the ghost of another one */
      return csph_error(sim->ctx, CSPH_ERR_INPUT, "particles %lld and %lld overlap exactly at x[0] = %.17g",
                        (long long)id[bad], (long long)id[b], x[bad]);
    return csph_error(sim->ctx, CSPH_ERR_INPUT,
                      "particle %lld lies exactly on a wall (x[0] = %.17g): it coincides with its own mirror ghost",
                      (long long)id[bad], x[bad]);
  }
  return CSPH_OK;
}
