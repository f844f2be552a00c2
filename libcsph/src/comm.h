/*
 * comm.h - the parallel boundary of libcsph (DESIGN section 6): the reductions over all ranks
 * and the halo, the particles a rank does not own that enter its neighbour loops (mirror ghosts
 * of rigid walls, periodic images, METHOD 9.2-9.3, and with several ranks the copies of other
 * ranks' particles). Physics code reads ghosts as ordinary particles at indices n .. n+ng-1 and
 * never asks where they came from. comm_serial.c implements it for one rank.
 *
 * Which reductions are global: what every rank must agree on - the time step and its particle,
 * whether the lists are rebuilt, the reach of the ghosts, the diagnostics and the next global
 * id. Loops that size or bin a rank's own particles (cell grids, candidate buffers, the sort)
 * stay local, and so do the guards (a non-finite value, overlapping particles): they look at the
 * rank's own particles, and a tripped one is a failed call of that rank. Inside a rank, threads
 * reduce first (OpenMP, in an order that does not depend on the thread count); the rank-level
 * combine goes through these functions.
 *
 * comm_mpi.c implements it on an MPI communicator (docs/parallel.md); a context without one
 * behaves there exactly as comm_serial.c. Every function here is collective when the context has
 * a communicator: all its ranks call it, in the same order.
 */
#ifndef CSPH_COMM_H
#define CSPH_COMM_H

#include <stdint.h>

struct csph_sim;
struct csph_ctx;

/* ---- the communicator */
/* This rank and the number of ranks of a context (0 and 1 without a communicator). */
void csph_comm_ranks(const struct csph_ctx *ctx, int *rank, int *size);
/* Release a context's communicator and a simulation's exchange plan (NULL-safe, not collective). */
void csph_comm_free(struct csph_ctx *ctx);
void csph_comm_release(struct csph_sim *sim);
/* The global index of this rank's first particle: the particle counts of the lower ranks summed
 * (init numbers the particles from it, so ids are the input order over the ranks). */
int64_t csph_comm_first_index(const struct csph_sim *sim);
/* Whether the neighbour lists are ordered canonically (by csph_boundary_key): with a communicator
 * of any size, so that every sum over neighbours is the same whatever the split; never without. */
int csph_comm_canonical(const struct csph_sim *sim);
/* The status of the lowest rank whose status is not CSPH_OK (with its message on every rank), or
 * CSPH_OK: for the checks a rank makes alone before the ranks meet again. */
int csph_comm_agree(struct csph_sim *sim, int status);

/* ---- reductions over all ranks: each rank passes its own values and gets the global ones */
enum { CSPH_COMM_MIN, CSPH_COMM_MAX, CSPH_COMM_SUM };
/* values[0 .. count) combined element by element with op; sums in rank order. */
void csph_comm_reduce(const struct csph_sim *sim, double *values, int count, int op);
void csph_comm_reduce_i64(const struct csph_sim *sim, int64_t *values, int count, int op);

/* A value and where it was found (a particle's global id, or -1 for nowhere). */
typedef struct csph_minloc {
  double value;
  int64_t where;
} csph_minloc;
/* The smaller of a and b, on equal values the one with the lower where (nowhere last): the
 * choice does not depend on the order in which threads or ranks are combined. */
static inline csph_minloc csph_minloc_pick(csph_minloc a, csph_minloc b) {
  if (b.where < 0) return a;
  if (a.where < 0 || b.value < a.value || (b.value == a.value && b.where < a.where)) return b;
  return a;
}
/* The global minima of count value-location pairs (csph_minloc_pick). */
void csph_comm_min_loc(const struct csph_sim *sim, csph_minloc *m, int count);

/* ---- the halo */
/* Which fields a halo refresh copies: the halo column of fields.def. */
enum {
  CSPH_HALO_NONE = 0,
  CSPH_HALO_STATE = 1,     /* what the pair loops read */
  CSPH_HALO_GRADIENTS = 2, /* pre-pass results */
  CSPH_HALO_REFERENCE = 4  /* the reference positions of the neighbour build (csph_halo_build) */
};

/* Create the ghost set from the reference positions x_ref/h_ref (at a neighbour build);
 * sets sim->ng and fills the ghosts' CSPH_HALO_REFERENCE fields. */
int csph_halo_build(struct csph_sim *sim);
/* Copy the fields of the halo groups `what` from the owners into the ghosts, transformed. */
void csph_halo_update(struct csph_sim *sim, int what);
/* The work of a step for one particle outside its pairs (its EOS, update and guards, its share of
 * the rebuilds and of the list overheads), in neighbour-list entries: the split of the particles
 * over the ranks weighs a particle by its list length plus this (docs/parallel.md). Measured on
 * one core, 2D TKC-MUSCL gas at constant h, two runs: 3.5 / 3.9, 9.5 / 8.2, 14.0 / 14.8 and
 * 18.8 / 19.3 us per particle and step at 21, 50, 91 and 141 entries per list. The cost of an
 * entry falls as the lists grow (the lanes fill up), so no one constant fits every range; the
 * ratio of the costs at 36 and 141 entries (about the sparse and the dense block of
 * benchmarks/mpi/balance.py) gives 21 and 13 (docs/performance.md, "Balance by work"). */
#define CSPH_COMM_PARTICLE_WORK 20
/* At a sorted rebuild: bring real particles that left a periodic box back into it and, with several
 * ranks, move every real particle to the rank that owns its region (recursive coordinate
 * bisection of the particles weighted by their work: their list lengths at the last build plus
 * CSPH_COMM_PARTICLE_WORK, by count until there are lists). */
int csph_halo_wrap(struct csph_sim *sim);

#endif /* CSPH_COMM_H */
