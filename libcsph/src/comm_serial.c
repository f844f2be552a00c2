/* comm_serial.c - comm.h for one rank: a rank's values are the global ones, and the halo holds
 * only the ghosts of the domain boundaries (boundaries.c). */
#include "boundaries.h"
#include "comm.h"
#include "impl.h"

int csph_ctx_create_mpi(csph_ctx **ctx, int comm) {
  (void)comm;
  if (ctx) *ctx = NULL;
  return CSPH_ERR_UNSUPPORTED;
}

void csph_comm_ranks(const csph_ctx *ctx, int *rank, int *size) {
  (void)ctx;
  *rank = 0;
  *size = 1;
}

void csph_comm_free(csph_ctx *ctx) { (void)ctx; }
void csph_comm_release(csph_sim *sim) { (void)sim; }
int64_t csph_comm_first_index(const csph_sim *sim) { (void)sim; return 0; }
int csph_comm_canonical(const csph_sim *sim) { (void)sim; return 0; }
int csph_comm_agree(csph_sim *sim, int status) { (void)sim; return status; }

void csph_comm_reduce(const csph_sim *sim, double *values, int count, int op) {
  (void)sim, (void)values, (void)count, (void)op;
}

void csph_comm_reduce_i64(const csph_sim *sim, int64_t *values, int count, int op) {
  (void)sim, (void)values, (void)count, (void)op;
}

void csph_comm_min_loc(const csph_sim *sim, csph_minloc *m, int count) { (void)sim, (void)m, (void)count; }

int csph_halo_build(csph_sim *sim) {
  CSPH_CALL(csph_boundary_ghosts(sim));
  const int64_t all = sim->n + sim->ng;
  if (all > sim->cap) CSPH_CALL(csph_fields_reserve(sim, all + all / 8, sim->n));
  csph_boundary_fill(sim, CSPH_HALO_REFERENCE);
  return CSPH_OK;
}

void csph_halo_update(csph_sim *sim, int what) { csph_boundary_fill(sim, what); }

int csph_halo_wrap(csph_sim *sim) {
  csph_boundary_wrap(sim);
  return CSPH_OK;
}

int csph_sim_comm_stats(const csph_sim *sim, csph_comm_stats *out) {
  CSPH_CHECK_HANDLE(sim);
  if (!out) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_comm_stats: NULL stats");
  *out = (csph_comm_stats){0.0, 0, 0, csph_lists_current(sim) ? sim->nb_start[sim->n] : 0};
  return CSPH_OK;
}
