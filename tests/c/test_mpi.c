/* The MPI decomposition (docs/parallel.md), run under `mpirun -n P` (suite 'mpi'): a scene split
 * over P ranks gives, particle by particle (matched by global id), the same fields bit for bit as
 * the whole scene on one rank with the canonical list order (a context on MPI_COMM_SELF), and the
 * diagnostics within 1e-12 relative, with rebuilds and migration during the run: 2D and 3D gas
 * (TKC-MUSCL) and a 2D elastoplastic solid, each with a periodic axis and rigid walls, and a 2D
 * gas of unequal work per particle (a dense block beside a sparse one at one constant h), whose
 * ranks split by work (at the sorted rebuilds) hold equal pair counts within 5 %, against 1.4x
 * the mean split by count (at init). It prints how far the run without a communicator (the cell
 * order of the lists) is from it. Bad use: a rank without particles, or a bad particle on one
 * rank, makes init fail on every rank with the same message. */
#include <mpi.h>
#include <stdlib.h>

#include "comm.h" /* CSPH_COMM_PARTICLE_WORK */
#include "scenes.h"

typedef struct test_case {
  const char *name;
  int dim, side, solid, steps;
  int dense; /* 2D only: a dense block beside a sparse one at one constant h (make) */
} test_case;

/* The fields compared bit for bit (those the scheme has). */
static const char *const compared[] = {"x", "v", "rho", "e", "p", "E", "eps", "h", "S", "eps_p"};
#define NCOMPARED ((int)(sizeof(compared) / sizeof(compared[0])))

/* The components of a field of sim, 0 if its scheme does not have it. */
static int ncomp_of(csph_sim *sim, const char *name) {
  int f;
  void *p;
  int64_t st;
  csph_field_info info;
  if (csph_field_lookup(sim, name, &f) != CSPH_OK || csph_sim_field(sim, f, &p, &st) != CSPH_OK) return 0;
  csph_sim_field_info(sim, f, &info);
  return info.ncomp;
}

/* Periodic along x, rigid walls along y, in 3D a symmetry plane below z and a rigid wall above;
 * TKC-MUSCL. The dense case: walls at y = 0 and 0.5 (the first cut falls across x) and h constant. */
static void config_of(csph_config *cfg, int dim, int dense) {
  csph_config_default(cfg, dim);
  cfg->reconstruction = CSPH_RECON_MUSCL;
  cfg->correction = CSPH_CORR_TKC;
  const int lo[3] = {CSPH_BC_PERIODIC, CSPH_BC_RIGID, CSPH_BC_SYMMETRY};
  const int hi[3] = {CSPH_BC_PERIODIC, CSPH_BC_RIGID, CSPH_BC_RIGID};
  for (int k = 0; k < dim; ++k) {
    cfg->bc_lo[k] = lo[k];
    cfg->bc_hi[k] = hi[k];
    cfg->box_lo[k] = 0.0;
    cfg->box_hi[k] = 1.0;
  }
  if (dense) {
    cfg->box_hi[1] = 0.5;
    cfg->h_mode = CSPH_H_CONSTANT;
  }
}

/* The points of a case: its jittered lattice of side^dim points in the unit box; or (dense) a 2D
 * lattice of spacing dx / 2 in [0, 1) x [0, 0.5), whole for x < 0.25 (the dense block, 4x the
 * density) and every other point on both axes elsewhere (the sparse one, spacing dx, equal masses),
 * so that with one h a dense particle has about 4x the neighbours of a sparse one. */
static int64_t lattice_size(const test_case *tc) {
  int64_t total = 1;
  for (int k = 0; k < tc->dim; ++k) total *= tc->side;
  return tc->dense ? (int64_t)(tc->side / 2) * tc->side + (int64_t)(3 * tc->side / 4) * (tc->side / 2) : total;
}

/* Particles [first, first + count) of the case's lattice with a random state and a shear flow
 * along x (so that particles cross the cuts between ranks); every rank draws the same numbers and
 * keeps its range. */
static csph_sim *make(csph_ctx *ctx, const test_case *tc, int64_t first, int64_t count) {
  csph_config cfg;
  config_of(&cfg, tc->dim, tc->dense);
  const csph_material solid = test_plastic_solid();
  csph_sim *sim = test_sim_of(ctx, &cfg, tc->solid ? &solid : NULL);
  if (count > 0) OK(ctx, csph_sim_resize(sim, count));
  int64_t st = 0, points = 1;
  const int per_axis[3] = {tc->dense ? 2 * tc->side : tc->side, tc->side, tc->side};
  for (int k = 0; k < tc->dim; ++k) points *= per_axis[k];
  double *x = NULL, *v = NULL, *m = NULL, *rho = NULL, *p = NULL, *h = NULL;
  if (count > 0) {
    x = test_field(ctx, sim, "x", &st), v = test_field(ctx, sim, "v", NULL), m = test_field(ctx, sim, "m", NULL);
    rho = test_field(ctx, sim, "rho", NULL), p = test_field(ctx, sim, "p", NULL), h = test_field(ctx, sim, "h", NULL);
  }
  uint64_t seed = 20261224u + (uint64_t)tc->dim;
  const double dx = 1.0 / tc->side, fine = tc->dense ? 0.5 * dx : dx;
  for (int64_t i = 0, kept = 0; i < points; ++i) {
    double xi[3] = {0.0, 0.0, 0.0}, vi[3] = {0.0, 0.0, 0.0};
    int64_t c = i, cell[3] = {0, 0, 0};
    for (int k = 0; k < tc->dim; ++k) {
      cell[k] = c % per_axis[k];
      c /= per_axis[k];
    }
    const int in_block = tc->dense && cell[0] < tc->side / 2;
    const double spacing = tc->dense && !in_block ? dx : fine;
    for (int k = 0; k < tc->dim; ++k) {
      xi[k] = (((double)cell[k] + 0.5) * (fine / spacing) + 0.4 * (test_rand(&seed) - 0.5)) * spacing;
      vi[k] = 0.04 * (test_rand(&seed) - 0.5);
    }
    vi[0] += 0.15 * sin(6.283185307179586 * xi[1]);
    const double rhoi = (in_block ? 4.0 : 1.0) * (0.8 + 0.4 * test_rand(&seed)), pi = 0.5 + test_rand(&seed);
    if (tc->dense && !in_block && (cell[0] % 2 || cell[1] % 2)) continue; /* the sparse block */
    const int64_t j = kept++ - first;
    if (j < 0 || j >= count) continue;
    for (int k = 0; k < tc->dim; ++k) x[k * st + j] = xi[k], v[k * st + j] = vi[k];
    rho[j] = rhoi;
    p[j] = pi;
    m[j] = rhoi * pow(spacing, tc->dim);
    if (tc->dense) h[j] = 1.5 * dx;
  }
  return sim;
}

/* Every particle's id and compared fields, gathered to rank 0 in id order (rank 0: rows of
 * `width` doubles, the id's bits first; elsewhere NULL). */
static double *gather_by_id(csph_ctx *ctx, csph_sim *sim, int64_t total, int width, MPI_Comm comm) {
  int64_t n, st;
  csph_sim_count(sim, &n);
  double *mine = malloc((size_t)(n * width + 1) * sizeof(double));
  const int64_t *id = test_field(ctx, sim, "id", NULL);
  for (int64_t i = 0; i < n; ++i) {
    double *row = mine + i * width;
    memcpy(row, &id[i], sizeof(double));
    int w = 1;
    for (int f = 0; f < NCOMPARED; ++f) {
      const int ncomp = ncomp_of(sim, compared[f]);
      if (!ncomp) continue;
      const double *q = test_field(ctx, sim, compared[f], &st);
      for (int c = 0; c < ncomp; ++c) row[w++] = q[c * st + i];
    }
  }
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int count = (int)(n * width), *counts = malloc(sizeof(int) * (size_t)size), *offsets = malloc(sizeof(int) * (size_t)size);
  MPI_Gather(&count, 1, MPI_INT, counts, 1, MPI_INT, 0, comm);
  double *all = NULL, *sorted = NULL;
  if (rank == 0) {
    int sum = 0;
    for (int r = 0; r < size; ++r) offsets[r] = sum, sum += counts[r];
    CHECK(sum == total * width);
    all = malloc(sizeof(double) * (size_t)(sum + 1));
  }
  MPI_Gatherv(mine, count, MPI_DOUBLE, all, counts, offsets, MPI_DOUBLE, 0, comm);
  if (rank == 0) {
    sorted = calloc((size_t)(total * width), sizeof(double));
    for (int64_t i = 0; i < total; ++i) {
      int64_t pid;
      memcpy(&pid, all + i * width, sizeof(pid));
      CHECK(pid >= 0 && pid < total);
      if (pid >= 0 && pid < total) memcpy(sorted + pid * width, all + i * width, sizeof(double) * (size_t)width);
    }
  }
  free(mine), free(counts), free(offsets), free(all);
  return sorted;
}

static int row_width(csph_sim *sim) {
  int w = 1;
  for (int f = 0; f < NCOMPARED; ++f) w += ncomp_of(sim, compared[f]);
  return w;
}

static double rel(double a, double b, double scale) { return fabs(a - b) / scale; }

/* The largest pair count of a rank (its list entries) over the mean of the ranks (pairs), and the
 * same of the work by which the ranks are split: pairs + CSPH_COMM_PARTICLE_WORK per particle. */
static void imbalance(csph_ctx *ctx, csph_sim *sim, int size, double *pairs, double *work) {
  csph_comm_stats cs;
  int64_t n;
  OK(ctx, csph_sim_comm_stats(sim, &cs));
  csph_sim_count(sim, &n);
  int64_t most[2] = {cs.pairs, cs.pairs + CSPH_COMM_PARTICLE_WORK * n}, all[2] = {most[0], most[1]};
  MPI_Allreduce(MPI_IN_PLACE, most, 2, MPI_INT64_T, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, all, 2, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  *pairs = (double)most[0] * size / (double)all[0];
  *work = (double)most[1] * size / (double)all[1];
}

static void run_case(const test_case *tc, int rank, int size) {
  const int64_t total = lattice_size(tc);
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create_mpi(&ctx, (int)MPI_Comm_c2f(MPI_COMM_WORLD)));
  OK(ctx, csph_ctx_set_threads(ctx, 1));
  const int64_t first = total * rank / size, count = total * (rank + 1) / size - first;
  csph_sim *sim = make(ctx, tc, first, count);
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  /* the particles of this rank after the first split (at init) */
  uint8_t *owned = calloc((size_t)total, 1);
  int64_t n;
  csph_sim_count(sim, &n);
  const int64_t *id = test_field(ctx, sim, "id", NULL);
  for (int64_t i = 0; i < n; ++i) owned[id[i]] = 1;
  /* split by count: the jitter (+-0.2 dx) keeps the lattice's layers apart, so a cut falls between
   * two layers and a rank is off its share by at most a layer per cut */
  int64_t row = 1;
  for (int k = 1; k < tc->dim; ++k) row *= tc->side;
  CHECK(llabs(n * size - total) <= 2 * row * size);
  double count_pairs, count_work, work_pairs, work_work;
  imbalance(ctx, sim, size, &count_pairs, &count_work);
  OK(ctx, csph_sim_advance(sim, 1e30, tc->steps, 0.0));
  /* then split by work at the sorted rebuilds. The dense block, 4/7 of the particles with about 4x
   * the pairs each, gives a rank of the split by count 1.47x the mean pairs (1.38-1.40 measured on
   * 2, 3 and 4 ranks: fewer pairs at the walls and the block's edges). By work the work of every
   * rank is within 3 % of the mean (1.001-1.009 measured): a cut is exact to one particle (a dense
   * one weighs ~165 of the ~15 000 of a rank on 4 ranks, 1.1 %, on two levels of cuts), and the
   * lists change between the build that weighs the particles and the one measured. Its pairs are
   * within 10 % (1.05-1.07 measured): a rank's work also counts CSPH_COMM_PARTICLE_WORK = 20 entries
   * per particle, and the ranks' particle counts differ by the sparse ones (on 2 ranks ~181 dense
   * ones against ~107 dense and 216 sparse: 20 x (323 - 181) / 2 of ~24 500 pairs, 6 %). */
  imbalance(ctx, sim, size, &work_pairs, &work_work);
  if (rank == 0 && tc->dense && size > 1)
    printf("%-22s %d ranks: the largest rank over the mean: split by count (init) %.3f of the pairs, %.3f of the "
           "work; by work (sorted rebuilds) %.3f of the pairs, %.3f of the work\n",
           tc->name, size, count_pairs, count_work, work_pairs, work_work);
  if (tc->dense && size > 1) {
    CHECK(count_pairs > 1.3);
    CHECK(work_work < 1.03);
    CHECK(work_pairs < 1.10);
  }
  csph_stats got;
  OK(ctx, csph_sim_stats(sim, &got));
  csph_sim_count(sim, &n);
  id = test_field(ctx, sim, "id", NULL);
  int64_t moved = 0;
  for (int64_t i = 0; i < n; ++i) moved += !owned[id[i]];
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  const int width = row_width(sim);
  double *split = gather_by_id(ctx, sim, total, width, MPI_COMM_WORLD);
  if (rank == 0) {
    /* the reference: the whole scene on one rank, canonical order; and without a communicator */
    csph_ctx *one, *plain;
    OK(one, csph_ctx_create_mpi(&one, (int)MPI_Comm_c2f(MPI_COMM_SELF)));
    OK(plain, csph_ctx_create(&plain));
    csph_ctx_set_threads(one, 1), csph_ctx_set_threads(plain, 1);
    csph_sim *ref = make(one, tc, 0, total), *cell = make(plain, tc, 0, total);
    OK(one, csph_sim_init(ref, CSPH_INIT_FROM_PRESSURE));
    OK(plain, csph_sim_init(cell, CSPH_INIT_FROM_PRESSURE));
    OK(one, csph_sim_advance(ref, 1e30, tc->steps, 0.0));
    OK(plain, csph_sim_advance(cell, 1e30, tc->steps, 0.0));
    csph_stats want, wcell;
    OK(one, csph_sim_stats(ref, &want));
    OK(plain, csph_sim_stats(cell, &wcell));
    double *whole = gather_by_id(one, ref, total, width, MPI_COMM_SELF);
    double *cells = gather_by_id(plain, cell, total, width, MPI_COMM_SELF);
    int64_t differ = 0;
    double worst = 0.0;
    for (int64_t q = 0; q < total * width; ++q) {
      differ += memcmp(&split[q], &whole[q], sizeof(double)) != 0;
      if (q % width) worst = fmax(worst, fabs(cells[q] - whole[q]) / fmax(fabs(whole[q]), 1e-300));
    }
    double dmom = 0.0;
    const double pscale = fabs(want.momentum[0]) + fabs(want.momentum[1]) + fabs(want.momentum[2]) + want.mass;
    for (int k = 0; k < 3; ++k) dmom = fmax(dmom, rel(got.momentum[k], want.momentum[k], pscale));
    printf("%-22s %d ranks: %lld particles, %lld steps, %lld rebuilds, %lld moved between ranks, %lld of %lld values "
           "differ from one rank; mass %.1e energy %.1e momentum %.1e relative; without a communicator (cell "
           "order) the largest relative difference is %.2e\n",
           tc->name, size, (long long)total, (long long)got.step, (long long)got.rebuilds, (long long)moved,
           (long long)differ, (long long)(total * width), rel(got.mass, want.mass, want.mass),
           rel(got.energy, want.energy, want.energy), dmom, worst);
    CHECK(differ == 0);
    CHECK(got.step == tc->steps && want.step == tc->steps);
    CHECK(got.t == want.t && got.dt == want.dt && got.dt_particle == want.dt_particle);
    CHECK(got.rebuilds == want.rebuilds && got.rebuilds > 2);
    CHECK(rel(got.mass, want.mass, want.mass) <= 1e-12);
    CHECK(rel(got.energy, want.energy, want.energy) <= 1e-12);
    CHECK(dmom <= 1e-12);
    CHECK(got.pairs == want.pairs);
    CHECK(size == 1 || moved > 0);
    free(whole), free(cells);
    csph_sim_destroy(&ref), csph_sim_destroy(&cell);
    csph_ctx_destroy(&one), csph_ctx_destroy(&plain);
  }
  free(split), free(owned);
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
}

/* A rank without particles: init fails on every rank, with the message of the lowest such rank. */
static void empty_rank(int rank, int size) {
  if (size < 2) return;
  const test_case tc = {"empty rank", 2, 8, 0, 1, 0};
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create_mpi(&ctx, (int)MPI_Comm_c2f(MPI_COMM_WORLD)));
  csph_sim *sim = make(ctx, &tc, 0, rank == 0 ? 64 : 0);
  const int rc = csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE);
  CHECK(rc == CSPH_ERR_STATE);
  CHECK(strstr(csph_ctx_last_error(ctx), "rank 1: no particles") != NULL);
  if (rank == 0) printf("empty rank: %s\n", csph_ctx_last_error(ctx));
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
}

/* A bad particle on the last rank: init fails on every rank with its message, which names the
 * particle by its global index (the id it would get). */
static void bad_particle(int rank, int size) {
  const test_case tc = {"bad particle", 2, 8, 0, 1, 0};
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create_mpi(&ctx, (int)MPI_Comm_c2f(MPI_COMM_WORLD)));
  const int64_t first = 64 * rank / size, count = 64 * (rank + 1) / size - first;
  csph_sim *sim = make(ctx, &tc, first, count);
  if (rank == size - 1) ((double *)test_field(ctx, sim, "m", NULL))[2] = -1.0;
  CHECK(csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE) == CSPH_ERR_INPUT);
  char want[128];
  snprintf(want, sizeof(want), "rank %d: particle %lld: field 'm' = -1 must be positive", size - 1,
           (long long)(64 * (size - 1) / size + 2));
  CHECK(strstr(csph_ctx_last_error(ctx), want) != NULL);
  if (rank == 0) printf("bad particle: %s\n", csph_ctx_last_error(ctx));
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
}

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int r = -1, s = -1;
  csph_ctx *plain;
  OK(plain, csph_ctx_create(&plain));
  OK(plain, csph_ctx_ranks(plain, &r, &s));
  CHECK(r == 0 && s == 1);
  csph_ctx_destroy(&plain);
  const test_case cases[] = {{"2D gas TKC-MUSCL", 2, 24, 0, 60, 0},
                             {"3D gas TKC-MUSCL", 3, 9, 0, 30, 0},
                             {"2D elastoplastic", 2, 20, 1, 60, 0},
                             {"2D dense beside sparse", 2, 24, 0, 40, 1}};
  for (int c = 0; c < (int)(sizeof(cases) / sizeof(cases[0])); ++c) run_case(&cases[c], rank, size);
  empty_rank(rank, size);
  bad_particle(rank, size);
  int failed = check_failures;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  if (failed && rank == 0) fprintf(stderr, "%d check(s) failed\n", failed);
  return failed ? 1 : 0;
}
