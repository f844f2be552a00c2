/* Every public function rejects NULL handles and pointers, out-of-range sizes and ids, and calls
 * in the wrong state with an error code, and (where it has a context) leaves a message naming
 * the argument. Bad particle data, materials and settings are in test_bad_input.c. */
#include <math.h>

#include "errors.h"
#include "scenes.h"

/* A valid simulation of 8 gas particles in a 1D wall box [0, 1], not initialised. */
static csph_sim *small_sim(csph_ctx *ctx, int with_particles) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 1));
  cfg.bc_lo[0] = cfg.bc_hi[0] = CSPH_BC_WALL;
  cfg.box_hi[0] = 1.0;
  csph_sim *sim;
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  if (!with_particles) return sim;
  csph_material gas;
  csph_material_default(&gas);
  int id;
  OK(ctx, csph_sim_add_material(sim, &gas, &id));
  OK(ctx, csph_sim_resize(sim, 8));
  int64_t st;
  double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
  double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
  for (int i = 0; i < 8; ++i) {
    x[i] = (i + 0.5) / 8.0;
    m[i] = 1.0 / 8.0;
    rho[i] = p[i] = 1.0;
  }
  return sim;
}

static void context_and_static_functions(csph_ctx *ctx) {
  int nt = 0;
  EXPECT_ERR(NULL, csph_ctx_create(NULL), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_ctx_destroy(NULL), CSPH_ERR_ARG, "");
  csph_ctx *none = NULL;
  CHECK(csph_ctx_destroy(&none) == CSPH_OK); /* documented: a NULL handle is accepted */
  CHECK(csph_ctx_last_error(NULL) != NULL);
  EXPECT_ERR(NULL, csph_ctx_set_threads(NULL, 1), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_ctx_set_threads(ctx, -1), CSPH_ERR_ARG, "-1");
  EXPECT_ERR(NULL, csph_ctx_get_threads(NULL, &nt), CSPH_ERR_ARG, "");
  csph_clear_error(ctx);
  CHECK(csph_ctx_get_threads(ctx, NULL) == CSPH_ERR_ARG);
  CHECK(csph_ctx_last_error(ctx)[0] != '\0');
  CHECK(csph_build_info() != NULL && strstr(csph_build_info(), "version=") != NULL);
  const int codes[] = {CSPH_OK, CSPH_ERR_ARG, CSPH_ERR_NOMEM, CSPH_ERR_STATE, CSPH_ERR_INPUT, CSPH_ERR_PHYSICS,
                       CSPH_ERR_NOTFOUND, CSPH_ERR_UNSUPPORTED};
  for (size_t i = 0; i < sizeof(codes) / sizeof(codes[0]); ++i) {
    CHECK(strcmp(csph_status_name(codes[i]), "unknown status") != 0);
    for (size_t j = 0; j < i; ++j) CHECK(strcmp(csph_status_name(codes[i]), csph_status_name(codes[j])) != 0);
  }
  CHECK(strcmp(csph_status_name(42), "unknown status") == 0);

  csph_config cfg;
  EXPECT_ERR(NULL, csph_config_default(NULL, 1), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_config_default(&cfg, 0), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_config_default(&cfg, 5), CSPH_ERR_ARG, "");

  csph_material gas, bad;
  double out;
  EXPECT_ERR(NULL, csph_material_default(NULL), CSPH_ERR_ARG, "");
  csph_material_default(&gas);
  csph_material_default(&bad);
  bad.gamma = 1.0;
  EXPECT_ERR(NULL, csph_material_pressure(NULL, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_pressure(&gas, 1.0, 1.0, NULL), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_pressure(&gas, 0.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_pressure(&gas, NAN, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_pressure(&bad, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_energy(NULL, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_energy(&gas, 1.0, 1.0, NULL), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_energy(&gas, -1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_energy(&bad, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_sound_speed(NULL, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_sound_speed(&gas, 1.0, 1.0, NULL), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_sound_speed(&gas, 0.0, 1.0, &out), CSPH_ERR_ARG, "");
  EXPECT_ERR(NULL, csph_material_sound_speed(&bad, 1.0, 1.0, &out), CSPH_ERR_ARG, "");
  /* a non-finite energy gives no number to return */
  out = 0.0;
  int rc = csph_material_pressure(&gas, 1.0, NAN, &out);
  CHECK(rc != CSPH_OK || isnan(out));
}

static void simulation_handles(csph_ctx *ctx) {
  csph_config cfg;
  csph_sim *sim = NULL, *none = NULL;
  OK(ctx, csph_config_default(&cfg, 1));
  EXPECT_ERR(NULL, csph_sim_create(NULL, &cfg, &sim), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_create(ctx, NULL, &sim), CSPH_ERR_ARG, "csph_sim_create", "NULL");
  EXPECT_ERR(ctx, csph_sim_create(ctx, &cfg, NULL), CSPH_ERR_ARG, "csph_sim_create", "NULL");
  EXPECT_ERR(NULL, csph_sim_destroy(NULL), CSPH_ERR_ARG, "");
  CHECK(csph_sim_destroy(&none) == CSPH_OK);

  sim = small_sim(ctx, 0);
  csph_material gas, mat;
  csph_material_default(&gas);
  int id = -1, count = -1, field = -1;
  int64_t n = -1, st = -1;
  uint64_t gen;
  void *data;
  csph_field_info info;
  csph_stats stats;
  csph_clock clock = {.t = 0.0};
  EXPECT_ERR(NULL, csph_sim_get_config(NULL, &cfg), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_get_config(sim, NULL), CSPH_ERR_ARG, "NULL config");
  EXPECT_ERR(NULL, csph_sim_add_material(NULL, &gas, &id), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_add_material(sim, NULL, &id), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(ctx, csph_sim_add_material(sim, &gas, NULL), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(NULL, csph_sim_material_count(NULL, &count), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_material_count(sim, NULL), CSPH_ERR_ARG, "NULL count");
  EXPECT_ERR(ctx, csph_sim_get_material(sim, 0, &mat), CSPH_ERR_NOTFOUND, "material 0", "0 registered");
  EXPECT_ERR(NULL, csph_sim_get_material(NULL, 0, &mat), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_get_material(sim, 0, NULL), CSPH_ERR_ARG, "NULL material");
  EXPECT_ERR(NULL, csph_sim_resize(NULL, 8), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_resize(sim, 0), CSPH_ERR_ARG, "particle count 0");
  EXPECT_ERR(ctx, csph_sim_resize(sim, -5), CSPH_ERR_ARG, "particle count -5");
  EXPECT_ERR(ctx, csph_sim_resize(sim, INT64_MAX), CSPH_ERR_ARG, "particle count 9223372036854775807");
  int64_t bytes = -1, bytes2 = -1;
  EXPECT_ERR(NULL, csph_sim_memory_estimate(NULL, 8, &bytes), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_memory_estimate(sim, 8, NULL), CSPH_ERR_ARG, "NULL bytes");
  EXPECT_ERR(ctx, csph_sim_memory_estimate(sim, 0, &bytes), CSPH_ERR_ARG, "particle count 0");
  EXPECT_ERR(ctx, csph_sim_memory_estimate(sim, INT64_MAX, &bytes), CSPH_ERR_ARG, "particle count 9223372036854775807");
  OK(ctx, csph_sim_memory_estimate(sim, 1000, &bytes));
  OK(ctx, csph_sim_memory_estimate(sim, 2000, &bytes2));
  CHECK(bytes > 1000 * 100 && bytes2 > bytes); /* ~40 field rows of 8 bytes and the lists per particle */
  EXPECT_ERR(NULL, csph_sim_count(NULL, &n), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_count(sim, NULL), CSPH_ERR_ARG, "NULL count");
  EXPECT_ERR(ctx, csph_sim_field(sim, CSPH_F_X, &data, &st), CSPH_ERR_STATE, "'x'", "resize");
  EXPECT_ERR(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE), CSPH_ERR_STATE, "no particles", "resize");
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 1, 0.0), CSPH_ERR_STATE, "init");
  EXPECT_ERR(ctx, csph_sim_resume(sim, &clock), CSPH_ERR_STATE, "particles and materials");
  OK(ctx, csph_sim_resize(sim, 8));
  EXPECT_ERR(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE), CSPH_ERR_STATE, "no materials");
  csph_sim_destroy(&sim);

  sim = small_sim(ctx, 1);
  CHECK(csph_field_count() == CSPH_NFIELDS);
  EXPECT_ERR(ctx, csph_field_lookup(sim, NULL, &field), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(ctx, csph_field_lookup(sim, "x", NULL), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(ctx, csph_field_lookup(sim, "no_such_field", &field), CSPH_ERR_NOTFOUND, "'no_such_field'");
  EXPECT_ERR(NULL, csph_field_lookup(NULL, "no_such_field", &field), CSPH_ERR_NOTFOUND, "");
  CHECK(csph_field_lookup(NULL, "rho", &field) == CSPH_OK && field == CSPH_F_RHO);
  EXPECT_ERR(NULL, csph_sim_field_info(NULL, 0, &info), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_field_info(sim, -1, &info), CSPH_ERR_ARG, "field id -1");
  EXPECT_ERR(ctx, csph_sim_field_info(sim, CSPH_NFIELDS, &info), CSPH_ERR_ARG, "out of range");
  csph_clear_error(ctx);
  CHECK(csph_sim_field_info(sim, 0, NULL) == CSPH_ERR_ARG);
  CHECK(strstr(csph_ctx_last_error(ctx), "NULL") != NULL);
  EXPECT_ERR(NULL, csph_sim_field(NULL, CSPH_F_X, &data, &st), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_field(sim, CSPH_F_X, NULL, &st), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(ctx, csph_sim_field(sim, CSPH_F_X, &data, NULL), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(ctx, csph_sim_field(sim, -1, &data, &st), CSPH_ERR_ARG, "field id -1");
  EXPECT_ERR(ctx, csph_sim_field(sim, CSPH_NFIELDS, &data, &st), CSPH_ERR_ARG, "out of range");
  EXPECT_ERR(ctx, csph_sim_field(sim, CSPH_F_KGC, &data, &st), CSPH_ERR_STATE, "'kgc'", "not allocated");
  EXPECT_ERR(NULL, csph_sim_generation(NULL, &gen), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_generation(sim, NULL), CSPH_ERR_ARG, "NULL");
  EXPECT_ERR(NULL, csph_sim_stats(NULL, &stats), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_stats(sim, NULL), CSPH_ERR_ARG, "NULL stats");
  EXPECT_ERR(NULL, csph_sim_get_clock(NULL, &clock), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_get_clock(sim, NULL), CSPH_ERR_ARG, "NULL clock");
  EXPECT_ERR(NULL, csph_sim_init(NULL, CSPH_INIT_FROM_PRESSURE), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_init(sim, 7), CSPH_ERR_ARG, "energy_from = 7");
  EXPECT_ERR(NULL, csph_sim_resume(NULL, &clock), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_resume(sim, NULL), CSPH_ERR_ARG, "NULL clock");
  csph_clock bad_clocks[] = {{.t = -1.0},      {.t = NAN},          {.t = INFINITY},   {.step = -1},
                             {.dt_prev = -1.0}, {.dt_prev = NAN},    {.rebuilds = -1},  {.dt_last = -1.0},
                             {.dt_last = INFINITY}, {.dt_limit = -1}, {.dt_limit = CSPH_DT_USER + 1},
                             {.dt_particle = -2}};
  for (size_t i = 0; i < sizeof(bad_clocks) / sizeof(bad_clocks[0]); ++i)
    EXPECT_ERR(ctx, csph_sim_resume(sim, &bad_clocks[i]), CSPH_ERR_INPUT, "invalid clock");

  /* after init: no second init or resume, no new materials or particles; advance arguments */
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  EXPECT_ERR(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE), CSPH_ERR_STATE, "already initialised");
  EXPECT_ERR(ctx, csph_sim_resume(sim, &clock), CSPH_ERR_STATE, "already initialised");
  EXPECT_ERR(ctx, csph_sim_add_material(sim, &gas, &id), CSPH_ERR_STATE, "before init");
  EXPECT_ERR(ctx, csph_sim_resize(sim, 16), CSPH_ERR_STATE, "before init");
  EXPECT_ERR(NULL, csph_sim_advance(NULL, 1.0, 1, 0.0), CSPH_ERR_ARG, "");
  EXPECT_ERR(ctx, csph_sim_advance(sim, NAN, 1, 0.0), CSPH_ERR_ARG, "t_end = nan");
  EXPECT_ERR(ctx, csph_sim_advance(sim, INFINITY, 1, 0.0), CSPH_ERR_ARG, "t_end = inf");
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 1, -1.0), CSPH_ERR_ARG, "dt_max = -1");
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 1, NAN), CSPH_ERR_ARG, "dt_max = nan");
  OK(ctx, csph_sim_stats(sim, &stats));
  CHECK(stats.step == 0 && stats.t == 0.0); /* the rejected calls took no step */
  EXPECT_ERR(ctx, csph_sim_get_material(sim, 1, &mat), CSPH_ERR_NOTFOUND, "material 1", "1 registered");
  EXPECT_ERR(ctx, csph_sim_get_material(sim, -1, &mat), CSPH_ERR_NOTFOUND, "material -1");
  csph_sim_destroy(&sim);
}

/* Run-time guards: a state made non-finite between calls, and the dt floor, stop the run with
 * CSPH_ERR_PHYSICS naming the particle and the quantity; the clock stays at the last good step. */
static void run_time_guards(csph_ctx *ctx) {
  csph_sim *sim = small_sim(ctx, 1);
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  OK(ctx, csph_sim_advance(sim, 1.0, 3, 0.0));
  csph_stats before, after;
  OK(ctx, csph_sim_stats(sim, &before));
  int64_t st;
  double *E = test_field(ctx, sim, "E", &st);
  int64_t *id = test_field(ctx, sim, "id", NULL);
  E[5] = NAN;
  char who[64];
  snprintf(who, sizeof(who), "particle %lld at", (long long)id[5]);
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 3, 0.0), CSPH_ERR_PHYSICS, who, "non-finite", "energy");
  OK(ctx, csph_sim_stats(sim, &after));
  CHECK(after.step == before.step && after.t == before.t);
  csph_sim_destroy(&sim);

  /* a pressure made non-finite between calls reaches the pair loop (the EOS outputs are derived
   * at the end of a step): its rates trip the guard before any state changes */
  sim = small_sim(ctx, 1);
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  OK(ctx, csph_sim_advance(sim, 1.0, 3, 0.0));
  OK(ctx, csph_sim_stats(sim, &before));
  ((double *)test_field(ctx, sim, "p", NULL))[3] = INFINITY;
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 3, 0.0), CSPH_ERR_PHYSICS, "non-finite", "field 'd", "pair loop");
  OK(ctx, csph_sim_stats(sim, &after));
  CHECK(after.step == before.step && after.energy == before.energy);
  csph_sim_destroy(&sim);

  csph_config cfg;
  sim = small_sim(ctx, 1);
  OK(ctx, csph_sim_get_config(sim, &cfg));
  csph_sim_destroy(&sim);
  cfg.dt_min = 1.0; /* far above any CFL step of this scene */
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  csph_material gas;
  csph_material_default(&gas);
  int mid;
  OK(ctx, csph_sim_add_material(sim, &gas, &mid));
  OK(ctx, csph_sim_resize(sim, 8));
  double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
  double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
  for (int i = 0; i < 8; ++i) {
    x[i] = (i + 0.5) / 8.0;
    m[i] = 1.0 / 8.0;
    rho[i] = p[i] = 1.0;
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 1, 0.0), CSPH_ERR_PHYSICS, "below the floor dt_min = 1", "particle");
  OK(ctx, csph_sim_stats(sim, &after));
  CHECK(after.step == 0 && after.t == 0.0);
  csph_sim_destroy(&sim);
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  context_and_static_functions(ctx);
  simulation_handles(ctx);
  run_time_guards(ctx);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
