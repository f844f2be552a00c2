/* Adding and removing particles in a running simulation (parts.c), a 2D periodic gas and solid
 * with RK2 and TKC-MUSCL (every field kind, stage copies, the gradient of S): the particles that
 * stay keep every field and their global ids, the sums over them are those of their recorded
 * state, added particles start with zero fields and fresh ids (never one given before), and the
 * run goes on: with the removed particles added back it follows the uninterrupted run. */
#include "impl.h"
#include "scenes.h"

enum { SIDE = 16, BEFORE = 5, AFTER = 10 };

/* Every field but the integrator scratch, of each particle by global id: rec[f][c * count + id]. */
typedef struct record {
  char *rec[CSPH_NFIELDS];
  int64_t count;
} record;

static int recorded(const csph_sim *sim, int f) {
  return sim->field[f] && csph_fields_access(f) != CSPH_FIELD_INTERNAL;
}

static char *slot(const record *r, int f, int c, int64_t id) {
  return r->rec[f] + ((size_t)c * (size_t)r->count + (size_t)id) * csph_fields_elem_size(f);
}

static char *value(const csph_sim *sim, int f, int c, int64_t i) {
  return (char *)sim->field[f] + ((size_t)c * (size_t)sim->stride + (size_t)i) * csph_fields_elem_size(f);
}

static record take(const csph_sim *sim) {
  record r = {{0}, sim->n};
  const int64_t *id = CSPH_I64(sim, ID);
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!recorded(sim, f)) continue;
    const size_t es = csph_fields_elem_size(f);
    r.rec[f] = malloc((size_t)csph_fields_ncomp(sim, f) * (size_t)r.count * es);
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
      for (int64_t i = 0; i < sim->n; ++i) memcpy(slot(&r, f, c, id[i]), value(sim, f, c, i), es);
  }
  return r;
}

/* Whether particle i holds every recorded field of particle `was` (its id excepted) bit for bit. */
static int holds(const csph_sim *sim, const record *r, int64_t i, int64_t was) {
  int same = 1;
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (recorded(sim, f) && f != CSPH_F_ID)
      for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
        same &= memcmp(value(sim, f, c, i), slot(r, f, c, was), csph_fields_elem_size(f)) == 0;
  return same;
}

/* Mass, momentum and energy of the recorded particles with keep[id], the scale of these terms
 * (sum m (1 + |v_x| + |v_y| + |E|), for the round-off of a sum in another order) and the scale
 * of the momentum, sum m (|v_x| + |v_y|). */
enum { SUMS = 6 };
static void recorded_sums(const record *r, const uint8_t *keep, double sums[SUMS]) {
  memset(sums, 0, SUMS * sizeof(double));
  const double *m = (const double *)r->rec[CSPH_F_M], *v = (const double *)r->rec[CSPH_F_V];
  const double *E = (const double *)r->rec[CSPH_F_E_TOT];
  for (int64_t id = 0; id < r->count; ++id) {
    if (!keep[id]) continue;
    sums[0] += m[id];
    sums[1] += m[id] * v[id];
    sums[2] += m[id] * v[r->count + id];
    sums[3] += m[id] * E[id];
    sums[4] += m[id] * (1.0 + fabs(v[id]) + fabs(v[r->count + id]) + fabs(E[id]));
    sums[5] += m[id] * (fabs(v[id]) + fabs(v[r->count + id]));
  }
}

/* The sums of csph_sim_stats equal sums to the round-off of n terms of the scale sums[4]. */
static int stats_match(csph_ctx *ctx, csph_sim *sim, const double sums[SUMS]) {
  csph_stats s;
  OK(ctx, csph_sim_stats(sim, &s));
  const double tol = 1e-14 * sums[4];
  return fabs(s.mass - sums[0]) <= tol && fabs(s.momentum[0] - sums[1]) <= tol &&
         fabs(s.momentum[1] - sums[2]) <= tol && fabs(s.energy - sums[3]) <= tol;
}

/* Ids of [0, n) are distinct and below limit. */
static int ids_unique(const csph_sim *sim, int64_t limit) {
  uint8_t *seen = calloc((size_t)limit, 1);
  const int64_t *id = CSPH_I64(sim, ID);
  int ok = 1;
  for (int64_t i = 0; i < sim->n; ++i) {
    ok &= id[i] >= 0 && id[i] < limit && !seen[id[i]];
    if (id[i] >= 0 && id[i] < limit) seen[id[i]] = 1;
  }
  free(seen);
  return ok;
}

static void scene(csph_ctx *ctx, const csph_material *solid) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 2));
  cfg.reconstruction = CSPH_RECON_MUSCL;
  cfg.correction = CSPH_CORR_TKC;
  csph_sim *sim = test_random_box_of(ctx, &cfg, SIDE, 0.4, 77u, solid);
  csph_sim *ref = test_random_box_of(ctx, &cfg, SIDE, 0.4, 77u, solid);
  OK(ctx, csph_sim_advance(sim, 1e30, BEFORE, 0.0));
  OK(ctx, csph_sim_advance(ref, 1e30, BEFORE + AFTER, 0.0));
  const int64_t n0 = sim->n;
  record r = take(sim);
  uint8_t *keep = calloc((size_t)n0, 1), *all = malloc((size_t)n0), *mask = malloc((size_t)n0);
  memset(all, 1, (size_t)n0);
  int64_t kept = 0;
  for (int64_t id = 0; id < n0; ++id) {
    keep[id] = id % 3 != 0;
    kept += keep[id];
  }
  double sums_all[SUMS], sums_kept[SUMS];
  recorded_sums(&r, all, sums_all);
  recorded_sums(&r, keep, sums_kept);

  /* remove every third particle (by id) */
  uint64_t gen0 = sim->generation;
  const int64_t *id = CSPH_I64(sim, ID);
  for (int64_t i = 0; i < n0; ++i) mask[i] = keep[id[i]];
  OK(ctx, csph_parts_remove(sim, mask));
  CHECK(sim->n == kept && sim->generation != gen0);
  id = CSPH_I64(sim, ID);
  int intact = 1;
  for (int64_t i = 0; i < sim->n; ++i) intact &= keep[id[i]] && holds(sim, &r, i, id[i]);
  CHECK(intact);
  CHECK(ids_unique(sim, n0));
  CHECK(stats_match(ctx, sim, sums_kept));

  /* add them back: zero fields and fresh ids, then the recorded state of the removed ones */
  int64_t first = -1;
  OK(ctx, csph_parts_add(sim, n0 - kept, &first));
  CHECK(first == kept && sim->n == n0);
  int zero = 1;
  for (int f = 0; f < CSPH_NFIELDS; ++f)
    if (sim->field[f] && f != CSPH_F_ID)
      for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
        for (int64_t i = first; i < sim->n; ++i)
          for (size_t b = 0; b < csph_fields_elem_size(f); ++b) zero &= value(sim, f, c, i)[b] == 0;
  CHECK(zero);
  id = CSPH_I64(sim, ID);
  int fresh = 1;
  for (int64_t j = 0; j < n0 - kept; ++j) fresh &= id[first + j] == n0 + j; /* above every id given */
  CHECK(fresh);
  CHECK(ids_unique(sim, 2 * n0));
  int64_t *original = malloc((size_t)(2 * n0) * sizeof(int64_t)); /* by id: the id in ref */
  for (int64_t i = 0; i < first; ++i) original[id[i]] = id[i];
  for (int64_t was = 0, j = 0; was < n0; ++was) {
    if (keep[was]) continue;
    for (int f = 0; f < CSPH_NFIELDS; ++f)
      if (recorded(sim, f) && f != CSPH_F_ID)
        for (int c = 0; c < csph_fields_ncomp(sim, f); ++c)
          memcpy(value(sim, f, c, first + j), slot(&r, f, c, was), csph_fields_elem_size(f));
    original[id[first + j]] = was;
    ++j;
  }
  CHECK(stats_match(ctx, sim, sums_all));

  /* the run goes on from the same particles in another memory order: it follows the
   * uninterrupted one to the round-off of its sums (1e-16, grown over the steps; a field not
   * carried over, or carried to the wrong particle, shows at the size of the motion, 1e-3), and
   * conserves momentum and energy */
  csph_stats a, b, c;
  OK(ctx, csph_sim_stats(sim, &a));
  OK(ctx, csph_sim_advance(sim, 1e30, AFTER, 0.0));
  OK(ctx, csph_sim_stats(sim, &b));
  OK(ctx, csph_sim_stats(ref, &c));
  CHECK(b.rebuilds > a.rebuilds);
  CHECK(fabs(b.momentum[0] - a.momentum[0]) + fabs(b.momentum[1] - a.momentum[1]) < 1e-12 * sums_all[5]);
  CHECK(fabs(b.energy - a.energy) < 1e-12 * a.energy);
  int64_t *row_of = malloc((size_t)n0 * sizeof(int64_t)); /* ref's row of each id */
  const int64_t *rid = CSPH_I64(ref, ID);
  for (int64_t i = 0; i < n0; ++i) row_of[rid[i]] = i;
  id = CSPH_I64(sim, ID);
  double dx = 0.0;
  for (int64_t i = 0; i < sim->n; ++i)
    for (int k = 0; k < 2; ++k) {
      const double d = CSPH_R(sim, X)[k * sim->stride + i] - CSPH_R(ref, X)[k * ref->stride + row_of[original[id[i]]]];
      dx = fmax(dx, fabs(d - round(d))); /* periodic: a wrap in one run and not the other */
    }
  printf("%s: removed %lld of %lld, added them back, %d more steps: largest position difference to the "
         "uninterrupted run %.2e\n", solid ? "solid" : "gas", (long long)(n0 - kept), (long long)n0, AFTER, dx);
  CHECK(dx < 1e-12);

  /* remove the added ones again: the next added particle still gets an id never given before */
  for (int64_t i = 0; i < sim->n; ++i) mask[i] = id[i] < n0;
  OK(ctx, csph_parts_remove(sim, mask));
  OK(ctx, csph_parts_add(sim, 1, &first));
  CHECK(CSPH_I64(sim, ID)[first] == 2 * n0 - kept);
  uint8_t *none = calloc((size_t)sim->n, 1);
  const int64_t n1 = sim->n;
  CHECK(csph_parts_remove(sim, none) == CSPH_ERR_ARG && sim->n == n1);
  free(none);

  for (int f = 0; f < CSPH_NFIELDS; ++f) free(r.rec[f]);
  free(keep), free(all), free(mask), free(original), free(row_of);
  csph_sim_destroy(&sim);
  csph_sim_destroy(&ref);
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  const csph_material solid = test_plastic_solid();
  scene(ctx, NULL);
  scene(ctx, &solid);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
