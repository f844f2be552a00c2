/* comm_serial.c - comm.h for one rank: a rank's values are the global ones, and the halo holds
 * only the ghosts of the domain boundaries (boundaries.c). */
#include "boundaries.h"
#include "comm.h"
#include "impl.h"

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

void csph_halo_wrap(csph_sim *sim) { csph_boundary_wrap(sim); }
