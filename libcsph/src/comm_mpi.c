/* comm_mpi.c - comm.h on an MPI communicator (docs/parallel.md): global reductions, the halo of
 * other ranks' particles and the migration of particles between ranks at sorted rebuilds.
 *
 * Every rank owns the real particles of one region, cut by recursive coordinate bisection of the
 * particles weighted by their work (their list lengths) at each sorted rebuild. A rank's ghosts
 * are first the imports, copies of the other ranks' particles within reach of its own (src =
 * their own index, no transform, filled by the exchange), then the boundary images (boundaries.c)
 * of its real particles and of the imports. Each global particle is on a rank once, as a real
 * particle or an import, so each of its images is made once, from the same values as on one rank.
 * A context without a communicator runs the one-rank path of every function, as comm_serial.c
 * does. */
#include <limits.h>
#include <math.h>
#include <mpi.h>
#include <stdlib.h>
#include <string.h>

#include "boundaries.h"
#include "comm.h"
#include "impl.h"

struct csph_comm {
  MPI_Comm comm;
  int rank, size;
  double seconds;     /* wall time in the exchanges and reductions (csph_sim_comm_stats) */
  int64_t bytes_sent; /* bytes this rank sent to the others in halo and migration messages */
};

/* The particles a simulation sends to each rank at a halo update (indices of its own, grouped by
 * rank) and the counts it receives there, from the last halo build; the buffers of the messages. */
struct csph_exchange {
  int *count; /* 4 x size: send count, send offset, receive count, receive offset (particles) */
  int *bytes; /* the same in bytes */
  int32_t *send;
  int64_t send_cap;
  int32_t *dest; /* the rank of each real particle at a migration */
  int64_t dest_cap;
  int64_t *work; /* the work of each real particle at a migration (particle_work) */
  int64_t work_cap;
  char *sbuf, *rbuf;
  int64_t sbuf_cap, rbuf_cap;
};

#define MOVE_ALL (-1) /* what a migration moves: every field that a reordering moves (not stage copies) */

static struct csph_comm *comm_of(const csph_sim *sim) { return sim->ctx->comm; }
static int several(const csph_sim *sim) { return sim->ctx->comm && sim->ctx->comm->size > 1; }
/* The communication time of a context: every exchange and reduction is timed whole (its packing
 * and waiting for the slowest rank included), from its start t0. */
static void spent(const csph_sim *sim, double t0) { comm_of(sim)->seconds += MPI_Wtime() - t0; }

/* ---- the communicator */
int csph_ctx_create_mpi(csph_ctx **ctx, int comm) {
  if (!ctx) return CSPH_ERR_ARG;
  *ctx = NULL;
  int ready = 0, done = 0;
  MPI_Initialized(&ready);
  MPI_Finalized(&done);
  if (!ready || done) return CSPH_ERR_STATE;
  MPI_Comm given = MPI_Comm_f2c((MPI_Fint)comm);
  if (given == MPI_COMM_NULL) return CSPH_ERR_ARG;
  CSPH_CALL(csph_ctx_create(ctx));
  struct csph_comm *cm = calloc(1, sizeof(*cm));
  if (!cm) {
    csph_ctx_destroy(ctx);
    return CSPH_ERR_NOMEM;
  }
  MPI_Comm_dup(given, &cm->comm);
  MPI_Comm_rank(cm->comm, &cm->rank);
  MPI_Comm_size(cm->comm, &cm->size);
  (*ctx)->comm = cm;
  return CSPH_OK;
}

void csph_comm_ranks(const csph_ctx *ctx, int *rank, int *size) {
  *rank = ctx->comm ? ctx->comm->rank : 0;
  *size = ctx->comm ? ctx->comm->size : 1;
}

void csph_comm_free(csph_ctx *ctx) {
  if (!ctx->comm) return;
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Comm_free(&ctx->comm->comm);
  free(ctx->comm);
  ctx->comm = NULL;
}

void csph_comm_release(csph_sim *sim) {
  struct csph_exchange *ex = sim->exchange;
  if (!ex) return;
  free(ex->count);
  free(ex->bytes);
  free(ex->send);
  free(ex->dest);
  free(ex->work);
  free(ex->sbuf);
  free(ex->rbuf);
  free(ex);
  sim->exchange = NULL;
}

int64_t csph_comm_first_index(const csph_sim *sim) {
  if (!several(sim)) return 0;
  int64_t n = sim->n, first = 0;
  MPI_Exscan(&n, &first, 1, MPI_INT64_T, MPI_SUM, comm_of(sim)->comm);
  return comm_of(sim)->rank == 0 ? 0 : first;
}

int csph_comm_canonical(const csph_sim *sim) { return sim->ctx->comm != NULL; }

int csph_comm_agree(csph_sim *sim, int status) {
  if (!several(sim)) return status;
  const struct csph_comm *cm = comm_of(sim);
  const double t0 = MPI_Wtime();
  int mine = status != CSPH_OK ? cm->rank : cm->size, first = cm->size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, cm->comm);
  spent(sim, t0);
  if (first == cm->size) return CSPH_OK;
  int code = status;
  char msg[sizeof(sim->ctx->msg)];
  memcpy(msg, sim->ctx->msg, sizeof(msg));
  MPI_Bcast(&code, 1, MPI_INT, first, cm->comm);
  MPI_Bcast(msg, (int)sizeof(msg), MPI_CHAR, first, cm->comm);
  msg[sizeof(msg) - 1] = '\0';
  return csph_error(sim->ctx, code, "rank %d: %s", first, msg);
}

/* ---- reductions */
static void reduce(const csph_sim *sim, double *values, int count, int op) {
  const struct csph_comm *cm = comm_of(sim);
  if (op != CSPH_COMM_SUM) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, op == CSPH_COMM_MIN ? MPI_MIN : MPI_MAX, cm->comm);
    return;
  }
  /* sums in rank order: every rank adds the same numbers in the same order */
  double *all = malloc((size_t)cm->size * (size_t)count * sizeof(double));
  if (!all) { /* then in MPI's order: the same on every rank of one run, not across rank counts */
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, cm->comm);
    return;
  }
  MPI_Allgather(values, count, MPI_DOUBLE, all, count, MPI_DOUBLE, cm->comm);
  for (int c = 0; c < count; ++c) {
    double s = 0.0;
    for (int r = 0; r < cm->size; ++r) s += all[(size_t)r * (size_t)count + (size_t)c];
    values[c] = s;
  }
  free(all);
}

void csph_comm_reduce(const csph_sim *sim, double *values, int count, int op) {
  if (!several(sim) || count < 1) return;
  const double t0 = MPI_Wtime();
  reduce(sim, values, count, op);
  spent(sim, t0);
}

void csph_comm_reduce_i64(const csph_sim *sim, int64_t *values, int count, int op) {
  if (!several(sim) || count < 1) return;
  const double t0 = MPI_Wtime();
  const MPI_Op mop = op == CSPH_COMM_MIN ? MPI_MIN : (op == CSPH_COMM_MAX ? MPI_MAX : MPI_SUM);
  MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_INT64_T, mop, comm_of(sim)->comm);
  spent(sim, t0);
}

static void min_loc(const csph_sim *sim, csph_minloc *m, int count) {
  const struct csph_comm *cm = comm_of(sim);
  csph_minloc *all = malloc((size_t)cm->size * (size_t)count * sizeof(csph_minloc));
  if (!all) { /* the value alone, nowhere (dt is still global) */
    for (int c = 0; c < count; ++c) {
      MPI_Allreduce(MPI_IN_PLACE, &m[c].value, 1, MPI_DOUBLE, MPI_MIN, cm->comm);
      m[c].where = -1;
    }
    return;
  }
  MPI_Allgather(m, count * (int)sizeof(csph_minloc), MPI_BYTE, all, count * (int)sizeof(csph_minloc), MPI_BYTE,
                cm->comm);
  for (int c = 0; c < count; ++c) {
    csph_minloc best = all[c];
    for (int r = 1; r < cm->size; ++r) best = csph_minloc_pick(best, all[(size_t)r * (size_t)count + (size_t)c]);
    m[c] = best;
  }
  free(all);
}

void csph_comm_min_loc(const csph_sim *sim, csph_minloc *m, int count) {
  if (!several(sim) || count < 1) return;
  const double t0 = MPI_Wtime();
  min_loc(sim, m, count);
  spent(sim, t0);
}

/* ---- messages of particle fields */
static int moves(const csph_sim *sim, int f, int what) {
  if (!sim->field[f]) return 0;
  return what == MOVE_ALL ? csph_fields_access(f) != CSPH_FIELD_INTERNAL : (csph_fields_halo(f) & what) != 0;
}

/* Bytes of one particle in a message of `what`. */
static int64_t particle_bytes(const csph_sim *sim, int what) {
  int64_t b = 0;
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (moves(sim, f, what)) b += (int64_t)csph_fields_ncomp(sim, f) * (int64_t)csph_fields_elem_size(f);
  return b;
}

/* Particles idx[0 .. count) into out, field by field, component by component. */
static char *pack(const csph_sim *sim, int what, const int32_t *idx, int64_t count, char *out) {
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!moves(sim, f, what)) continue;
    const size_t es = csph_fields_elem_size(f);
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
      const char *row = (const char *)sim->field[f] + (size_t)c * (size_t)sim->stride * es;
      for (int64_t j = 0; j < count; ++j, out += es) memcpy(out, row + (size_t)idx[j] * es, es);
    }
  }
  return out;
}

/* count particles from in into indices first .. first + count - 1. */
static const char *unpack(csph_sim *sim, int what, int64_t first, int64_t count, const char *in) {
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!moves(sim, f, what)) continue;
    const size_t es = csph_fields_elem_size(f), bytes = (size_t)count * es;
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c, in += bytes)
      memcpy((char *)sim->field[f] + ((size_t)c * (size_t)sim->stride + (size_t)first) * es, in, bytes);
  }
  return in;
}

static int make_exchange(csph_sim *sim) {
  if (sim->exchange) return CSPH_OK;
  const int P = comm_of(sim)->size;
  struct csph_exchange *ex = calloc(1, sizeof(*ex));
  if (ex) {
    ex->count = calloc((size_t)4 * (size_t)P, sizeof(int));
    ex->bytes = calloc((size_t)4 * (size_t)P, sizeof(int));
  }
  if (!ex || !ex->count || !ex->bytes) {
    if (ex) free(ex->count), free(ex->bytes);
    free(ex);
    return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the exchange plan of %d ranks", P);
  }
  sim->exchange = ex;
  return CSPH_OK;
}

/* From the send counts of ex->count: the receive counts (from every rank) and all offsets. */
static void plan_counts(const csph_sim *sim, int64_t *nsend, int64_t *nrecv) {
  const struct csph_comm *cm = comm_of(sim);
  int *sc = sim->exchange->count, *so = sc + cm->size, *rc = sc + 2 * cm->size, *ro = sc + 3 * cm->size;
  MPI_Alltoall(sc, 1, MPI_INT, rc, 1, MPI_INT, cm->comm);
  *nsend = *nrecv = 0;
  for (int r = 0; r < cm->size; ++r) {
    so[r] = (int)*nsend;
    ro[r] = (int)*nrecv;
    *nsend += sc[r];
    *nrecv += rc[r];
  }
}

/* Buffers for messages of nsend and nrecv particles of up to `bytes` each; the byte counts fit an int. */
static int size_buffers(csph_sim *sim, int64_t nsend, int64_t nrecv, int64_t bytes) {
  struct csph_exchange *ex = sim->exchange;
  if ((nsend > nrecv ? nsend : nrecv) * bytes > INT_MAX)
    return csph_error(sim->ctx, CSPH_ERR_UNSUPPORTED,
                      "a halo or migration message of %lld particles (%lld bytes each) exceeds 2 GiB: use more ranks",
                      (long long)(nsend > nrecv ? nsend : nrecv), (long long)bytes);
  CSPH_CALL(csph_grow(sim->ctx, (void **)&ex->sbuf, &ex->sbuf_cap, nsend * bytes + 1, 1, "halo send buffer"));
  return csph_grow(sim->ctx, (void **)&ex->rbuf, &ex->rbuf_cap, nrecv * bytes + 1, 1, "halo receive buffer");
}

/* Send the fields `what` of the planned particles (ex->send, ex->count) and receive the other
 * ranks' into ex->rbuf; the buffers are sized. */
static void send_receive(csph_sim *sim, int what) {
  const struct csph_comm *cm = comm_of(sim);
  struct csph_exchange *ex = sim->exchange;
  const int P = cm->size;
  const int64_t pb = particle_bytes(sim, what);
  for (int q = 0; q < 4 * P; ++q) ex->bytes[q] = (int)(ex->count[q] * pb);
  for (int r = 0; r < P; ++r) {
    pack(sim, what, ex->send + ex->count[P + r], ex->count[r], ex->sbuf + ex->bytes[P + r]);
    comm_of(sim)->bytes_sent += ex->bytes[r];
  }
  MPI_Alltoallv(ex->sbuf, ex->bytes, ex->bytes + P, MPI_BYTE, ex->rbuf, ex->bytes + 2 * P, ex->bytes + 3 * P, MPI_BYTE,
                cm->comm);
}

/* The received particles into indices first, first + 1, ... in rank order. */
static void receive_into(csph_sim *sim, int what, int64_t first) {
  const int P = comm_of(sim)->size;
  const struct csph_exchange *ex = sim->exchange;
  for (int r = 0; r < P; ++r)
    unpack(sim, what, first + ex->count[3 * P + r], ex->count[2 * P + r], ex->rbuf + ex->bytes[3 * P + r]);
}

/* ---- the halo */
/* The bounding box of this rank's reference positions and its largest reference h: lo[3], hi[3], h. */
static void reference_box(const csph_sim *sim, double box[7]) {
  const double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
  for (int k = 0; k < 3; ++k) box[k] = INFINITY, box[3 + k] = -INFINITY;
  box[6] = 0.0;
  for (int64_t i = 0; i < sim->n; ++i) {
    for (int k = 0; k < sim->dim; ++k) {
      const double x = xr[k * sim->stride + i];
      box[k] = x < box[k] ? x : box[k];
      box[3 + k] = x > box[3 + k] ? x : box[3 + k];
    }
    box[6] = hr[i] > box[6] ? hr[i] : box[6];
  }
}

static double gap(double x, double lo, double hi) { return x < lo ? lo - x : (x > hi ? x - hi : 0.0); }

/* Whether real particle i may reach a particle in box (or, across a periodic axis, one of its
 * images): its distance to the box, the nearest image on periodic axes, below its largest list
 * reach there. A wall's mirror image is never nearer than the particle itself (both are inside),
 * so a particle whose mirror reaches the box is sent too and the image is made there. */
static int reaches_box(const csph_sim *sim, int64_t i, const double box[7]) {
  const csph_config *cfg = &sim->cfg;
  const double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
  /* the list test is r < (kappa + skin) (h_a + h_b) / 2; a margin against rounding */
  const double reach = 0.5 * (CSPH_KAPPA + cfg->skin) * (hr[i] + box[6]) * (1.0 + 1e-9);
  double d2 = 0.0;
  for (int k = 0; k < sim->dim; ++k) {
    const double x = xr[k * sim->stride + i];
    double d = gap(x, box[k], box[3 + k]);
    if (cfg->bc_lo[k] == CSPH_BC_PERIODIC) {
      const double len = cfg->box_hi[k] - cfg->box_lo[k];
      d = fmin(d, fmin(gap(x + len, box[k], box[3 + k]), gap(x - len, box[k], box[3 + k])));
    }
    d2 += d * d;
  }
  return d2 < reach * reach;
}

/* Whether any particle inside box a may reach one inside box b (reaches_box for the nearest
 * points of the two boxes, with a's largest h): ranks whose boxes are far apart skip the test of
 * every particle, so that the imports cost the particles near a rank's box, not all ranks times
 * all particles. */
static int boxes_meet(const csph_sim *sim, const double a[7], const double b[7]) {
  const csph_config *cfg = &sim->cfg;
  const double reach = 0.5 * (CSPH_KAPPA + cfg->skin) * (a[6] + b[6]) * (1.0 + 1e-9);
  double d2 = 0.0;
  for (int k = 0; k < sim->dim; ++k) {
    double d = fmax(0.0, fmax(b[k] - a[3 + k], a[k] - b[3 + k]));
    if (cfg->bc_lo[k] == CSPH_BC_PERIODIC) {
      const double len = cfg->box_hi[k] - cfg->box_lo[k];
      d = fmin(d, fmax(0.0, fmax(b[k] - (a[3 + k] + len), (a[k] + len) - b[3 + k])));
      d = fmin(d, fmax(0.0, fmax(b[k] - (a[3 + k] - len), (a[k] - len) - b[3 + k])));
    }
    d2 += d * d;
  }
  return d2 < reach * reach;
}

/* The imports: every other rank's particles that may reach this rank's, their reference and
 * state fields received into the first ghosts; sets sim->nimport, sim->ng and the send plan. */
static int import_build(csph_sim *sim) {
  const struct csph_comm *cm = comm_of(sim);
  const int P = cm->size;
  const int64_t n = sim->n;
  CSPH_CALL(make_exchange(sim));
  struct csph_exchange *ex = sim->exchange;
  double mine[7];
  reference_box(sim, mine);
  double *boxes = malloc((size_t)P * 7 * sizeof(double));
  if (!boxes) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the boxes of %d ranks", P);
  MPI_Allgather(mine, 7, MPI_DOUBLE, boxes, 7, MPI_DOUBLE, cm->comm);
  int64_t total = 0;
  for (int pass = 0; pass < 2; ++pass) { /* count, then list */
    total = 0;
    for (int r = 0; r < P; ++r) {
      int64_t c = 0;
      if (r != cm->rank && boxes_meet(sim, mine, boxes + 7 * r))
        for (int64_t i = 0; i < n; ++i)
          if (reaches_box(sim, i, boxes + 7 * r)) {
            if (pass) ex->send[total + c] = (int32_t)i;
            ++c;
          }
      ex->count[r] = (int)c;
      total += c;
    }
    if (!pass) {
      const int rc = csph_grow(sim->ctx, (void **)&ex->send, &ex->send_cap, total + 1, sizeof(int32_t), "halo send list");
      if (rc != CSPH_OK) {
        free(boxes);
        return rc;
      }
    }
  }
  free(boxes);
  int64_t nsend, nrecv;
  plan_counts(sim, &nsend, &nrecv);
  CSPH_CALL(size_buffers(sim, nsend, nrecv, particle_bytes(sim, CSPH_HALO_STATE | CSPH_HALO_GRADIENTS | CSPH_HALO_REFERENCE)));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->ghost, &sim->ghost_cap, nrecv + 1, sizeof(csph_ghost), "ghosts"));
  if (n + nrecv > sim->cap) CSPH_CALL(csph_fields_reserve(sim, (n + nrecv) + (n + nrecv) / 8, n));
  for (int64_t g = 0; g < nrecv; ++g) sim->ghost[g] = (csph_ghost){(int32_t)(n + g), {0, 0, 0}, 0, 0};
  sim->nimport = sim->ng = nrecv;
  send_receive(sim, CSPH_HALO_REFERENCE | CSPH_HALO_STATE); /* the state for the ids of the list order */
  receive_into(sim, CSPH_HALO_REFERENCE | CSPH_HALO_STATE, n);
  return CSPH_OK;
}

int csph_halo_build(csph_sim *sim) {
  sim->nimport = sim->ng = 0;
  if (several(sim)) {
    const double t0 = MPI_Wtime();
    const int rc = import_build(sim);
    spent(sim, t0);
    CSPH_CALL(rc);
  }
  CSPH_CALL(csph_boundary_ghosts(sim));
  const int64_t all = sim->n + sim->ng;
  if (all > sim->cap) CSPH_CALL(csph_fields_reserve(sim, all + all / 8, sim->n + sim->nimport));
  csph_boundary_fill(sim, CSPH_HALO_REFERENCE);
  return CSPH_OK;
}

void csph_halo_update(csph_sim *sim, int what) {
  if (several(sim)) { /* the buffers were sized for every group at the build */
    const double t0 = MPI_Wtime();
    send_receive(sim, what);
    receive_into(sim, what, sim->n);
    spent(sim, t0);
  }
  csph_boundary_fill(sim, what);
}

/* ---- migration */
/* The work of every real particle (w), in neighbour-list entries: its list length at the last
 * build, the pairs that the gradient pre-pass and the pair loops walk, plus CSPH_COMM_PARTICLE_WORK
 * for the rest of its step. Integers, so that the sums of the bisection are exact. Every particle
 * weighs 1 (the split by count) until every rank has lists (at init, after particles were added
 * or removed), or when the environment variable CSPH_SPLIT is "count" on any rank (for
 * comparisons, docs/parallel.md). */
static int particle_work(csph_sim *sim, int64_t *w) {
  const char *env = getenv("CSPH_SPLIT");
  const int count = env && strcmp(env, "count") == 0;
  int agreed[2] = {!env || !env[0] || count || strcmp(env, "work") == 0, csph_lists_current(sim) && !count};
  MPI_Allreduce(MPI_IN_PLACE, agreed, 2, MPI_INT, MPI_MIN, comm_of(sim)->comm); /* valid, by work */
  if (!agreed[0])
    return csph_error(sim->ctx, CSPH_ERR_ARG, "CSPH_SPLIT must be 'work' (the default) or 'count' on every rank "
                      "(here: '%s')", env ? env : "");
  const int64_t *start = sim->nb_start;
  for (int64_t i = 0; i < sim->n; ++i) w[i] = agreed[1] ? start[i + 1] - start[i] + CSPH_COMM_PARTICLE_WORK : 1;
  return CSPH_OK;
}

/* The rank of every real particle (dest): recursive coordinate bisection of the current
 * positions, weighted by work (particle_work). A group of ranks [g, end[g]) with more than one
 * rank cuts its particles across the longest side of their bounding box so that the lower
 * floor(size/2) ranks get their share of the group's work; the cut is found by a search on the
 * coordinate with global sums of the work, CUTS - 1 trial cuts per round (a round is one
 * reduction, so about 53 / log2(CUTS) rounds to the double's precision). Every rank computes the
 * same cuts (integer sums, exact minima and maxima). */
#define CUTS 16
static int bisect(csph_sim *sim, int32_t *dest, const int64_t *w) {
  const struct csph_comm *cm = comm_of(sim);
  const int P = cm->size, dim = sim->dim;
  const int64_t n = sim->n, st = sim->stride;
  const double *x = CSPH_R(sim, X);
  double *lo = malloc((size_t)P * 8 * sizeof(double));
  int64_t *cnt = malloc((size_t)P * CUTS * sizeof(int64_t)); /* cnt[g]: the work of group g; below */
  int *end = malloc((size_t)P * 2 * sizeof(int));
  if (!lo || !cnt || !end) {
    free(lo), free(cnt), free(end);
    return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the bisection of %d ranks", P);
  }
  double *hi = lo + 3 * P, *a = lo + 6 * P, *b = lo + 7 * P;
  int64_t *below = cnt + P;
  int *axis = end + P;
  for (int64_t i = 0; i < n; ++i) dest[i] = 0;
  end[0] = P;
  for (int g = 1; g < P; ++g) end[g] = -1; /* not a group start */
  for (;;) {
    int split = 0;
    for (int g = 0; g < P; ++g) split |= end[g] > g + 1;
    if (!split) break;
    for (int q = 0; q < 3 * P; ++q) lo[q] = INFINITY, hi[q] = -INFINITY;
    for (int g = 0; g < P; ++g) cnt[g] = 0;
    for (int64_t i = 0; i < n; ++i) {
      const int g = dest[i];
      cnt[g] += w[i];
      for (int k = 0; k < dim; ++k) {
        lo[3 * g + k] = fmin(lo[3 * g + k], x[k * st + i]);
        hi[3 * g + k] = fmax(hi[3 * g + k], x[k * st + i]);
      }
    }
    MPI_Allreduce(MPI_IN_PLACE, lo, 3 * P, MPI_DOUBLE, MPI_MIN, cm->comm);
    MPI_Allreduce(MPI_IN_PLACE, hi, 3 * P, MPI_DOUBLE, MPI_MAX, cm->comm);
    MPI_Allreduce(MPI_IN_PLACE, cnt, P, MPI_INT64_T, MPI_SUM, cm->comm);
    for (int g = 0; g < P; ++g) {
      axis[g] = 0;
      if (end[g] <= g + 1 || cnt[g] == 0) continue;
      for (int k = 1; k < dim; ++k)
        if (hi[3 * g + k] - lo[3 * g + k] > hi[3 * g + axis[g]] - lo[3 * g + axis[g]]) axis[g] = k;
      a[g] = lo[3 * g + axis[g]];                  /* below a: fewer than the share */
      b[g] = nextafter(hi[3 * g + axis[g]], INFINITY); /* below b: all, at least the share */
    }
    for (;;) { /* every group at once, until no trial cut lies strictly between a and b */
      int open = 0;
      for (int g = 0; g < P; ++g) {
        for (int j = 0; j < CUTS - 1; ++j) below[g * (CUTS - 1) + j] = 0;
        open |= end[g] > g + 1 && cnt[g] > 0 && 0.5 * (a[g] + b[g]) > a[g] && 0.5 * (a[g] + b[g]) < b[g];
      }
      if (!open) break;
      for (int64_t i = 0; i < n; ++i) {
        const int g = dest[i];
        if (end[g] <= g + 1) continue;
        const double xi = x[axis[g] * st + i], dw = (b[g] - a[g]) / CUTS;
        for (int j = 0; j < CUTS - 1; ++j) below[g * (CUTS - 1) + j] += xi < fmin(a[g] + (j + 1) * dw, b[g]) ? w[i] : 0;
      }
      MPI_Allreduce(MPI_IN_PLACE, below, P * (CUTS - 1), MPI_INT64_T, MPI_SUM, cm->comm);
      for (int g = 0; g < P; ++g) {
        if (end[g] <= g + 1 || cnt[g] == 0) continue;
        const int size = end[g] - g, low = size / 2;
        const int64_t share = (cnt[g] * low + size / 2) / size;
        const double dw = (b[g] - a[g]) / CUTS, a0 = a[g];
        /* below a: less than the share, below b: at least; the first trial cut with at least */
        int j = 0;
        while (j < CUTS - 1 && below[g * (CUTS - 1) + j] < share) ++j;
        if (j > 0) a[g] = fmax(a[g], fmin(a0 + j * dw, b[g]));
        if (j < CUTS - 1) b[g] = fmin(a0 + (j + 1) * dw, b[g]);
      }
    }
    for (int64_t i = 0; i < n; ++i) {
      const int g = dest[i];
      if (end[g] > g + 1 && !(x[axis[g] * st + i] < b[g])) dest[i] = g + (end[g] - g) / 2;
    }
    for (int g = P - 1; g >= 0; --g) /* downwards: a new group start above g is not split again */
      if (end[g] > g + 1) {
        const int mid = g + (end[g] - g) / 2;
        end[mid] = end[g];
        end[g] = mid;
      }
  }
  free(lo), free(cnt), free(end);
  return CSPH_OK;
}

/* Move every real particle to the rank of its region (bisect); the kept ones keep their order,
 * the received ones follow in rank order. */
static int migrate(csph_sim *sim) {
  const struct csph_comm *cm = comm_of(sim);
  const int P = cm->size, me = cm->rank;
  const int64_t n = sim->n;
  CSPH_CALL(make_exchange(sim));
  struct csph_exchange *ex = sim->exchange;
  CSPH_CALL(csph_grow(sim->ctx, (void **)&ex->send, &ex->send_cap, n + 1, sizeof(int32_t), "migration list"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->cell_of, &sim->cell_of_cap, n + 1, sizeof(int64_t), "particle map"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&ex->dest, &ex->dest_cap, n + 1, sizeof(int32_t), "particle ranks"));
  CSPH_CALL(csph_grow(sim->ctx, (void **)&ex->work, &ex->work_cap, n + 1, sizeof(int64_t), "particle work"));
  int32_t *dest = ex->dest;
  CSPH_CALL(particle_work(sim, ex->work));
  CSPH_CALL(bisect(sim, dest, ex->work));
  /* the particle counts of every rank after the move: no rank may be left without one */
  int64_t *owned = calloc((size_t)P, sizeof(int64_t));
  if (!owned) return csph_error(sim->ctx, CSPH_ERR_NOMEM, "out of memory for the particle counts of %d ranks", P);
  for (int64_t i = 0; i < n; ++i) owned[dest[i]]++;
  MPI_Allreduce(MPI_IN_PLACE, owned, P, MPI_INT64_T, MPI_SUM, cm->comm);
  int empty = -1;
  for (int r = P - 1; r >= 0; --r) empty = owned[r] == 0 ? r : empty;
  int64_t total = 0;
  for (int r = 0; r < P; ++r) total += owned[r];
  free(owned);
  if (empty >= 0)
    return csph_error(sim->ctx, CSPH_ERR_INPUT,
                      "%lld particles cannot be split over %d ranks by coordinate bisection: rank %d would own none "
                      "(use fewer ranks)",
                      (long long)total, P, empty);
  int64_t nsend = 0;
  for (int r = 0; r < P; ++r) {
    int c = 0;
    if (r != me)
      for (int64_t i = 0; i < n; ++i)
        if (dest[i] == r) ex->send[nsend + c++] = (int32_t)i;
    ex->count[r] = c;
    nsend += c;
  }
  int64_t nrecv;
  plan_counts(sim, &nsend, &nrecv);
  CSPH_CALL(size_buffers(sim, nsend, nrecv, particle_bytes(sim, MOVE_ALL)));
  send_receive(sim, MOVE_ALL);
  int64_t kept = 0, *perm = sim->cell_of; /* perm[k]: old index of the k-th kept particle */
  for (int64_t i = 0; i < n; ++i)
    if (dest[i] == me) perm[kept++] = i;
  sim->n = kept;
  sim->nimport = sim->ng = 0;
  CSPH_CALL(csph_fields_permute(sim, perm));
  if (kept + nrecv > sim->cap) CSPH_CALL(csph_fields_reserve(sim, (kept + nrecv) + (kept + nrecv) / 4 + 16, kept));
  receive_into(sim, MOVE_ALL, kept);
  sim->n = kept + nrecv;
  sim->generation++;
  return CSPH_OK;
}

int csph_halo_wrap(csph_sim *sim) {
  csph_boundary_wrap(sim);
  if (!several(sim)) return CSPH_OK;
  const double t0 = MPI_Wtime();
  const int rc = migrate(sim);
  spent(sim, t0);
  return rc;
}

int csph_sim_comm_stats(const csph_sim *sim, csph_comm_stats *out) {
  CSPH_CHECK_HANDLE(sim);
  if (!out) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_comm_stats: NULL stats");
  const struct csph_comm *cm = comm_of(sim);
  *out = (csph_comm_stats){cm ? cm->seconds : 0.0, cm ? cm->bytes_sent : 0, sim->nimport,
                           csph_lists_current(sim) ? sim->nb_start[sim->n] : 0};
  return CSPH_OK;
}
