/* Prescribed particles (prescribed.c, docs/boundaries.md): a 1D piston of prescribed particles
 * pushed into gas at rest with both integrators. The piston keeps its velocity, energy and
 * density bit for bit and moves by v t, the stats leave it out, and the gas's energy changes by
 * exactly the work the library reports; csph_sim_set_velocity and its errors. */
#include "errors.h"
#include "scenes.h"

enum { GAS = 100, PISTON = 4, STEPS = 150 };
static const double SPEED = 0.5, DENSE = 1.0e6;

/* GAS gas particles in (0, 1) at rest, PISTON dense prescribed ones in (-PISTON/GAS, 0) at SPEED. */
static csph_sim *piston_sim(csph_ctx *ctx, int integrator) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 1));
  cfg.integrator = integrator;
  cfg.cfl = 0.3;
  csph_sim *sim;
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  csph_material gas, piston;
  csph_material_default(&gas);
  csph_material_default(&piston);
  piston.motion = CSPH_MOTION_PRESCRIBED;
  int id;
  OK(ctx, csph_sim_add_material(sim, &gas, &id));
  OK(ctx, csph_sim_add_material(sim, &piston, &id));
  OK(ctx, csph_sim_resize(sim, GAS + PISTON));
  double *x = test_field(ctx, sim, "x", NULL), *v = test_field(ctx, sim, "v", NULL);
  double *m = test_field(ctx, sim, "m", NULL), *rho = test_field(ctx, sim, "rho", NULL);
  double *p = test_field(ctx, sim, "p", NULL);
  int32_t *mat = test_field(ctx, sim, "mat", NULL);
  const double dx = 1.0 / GAS;
  for (int i = 0; i < GAS + PISTON; ++i) {
    const int is_piston = i >= GAS;
    x[i] = is_piston ? -(i - GAS + 0.5) * dx : (i + 0.5) * dx;
    rho[i] = is_piston ? DENSE : 1.0;
    m[i] = rho[i] * dx;
    p[i] = 1.0;
    v[i] = is_piston ? SPEED : 0.0;
    mat[i] = is_piston;
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  return sim;
}

static void piston_moves_as_given_and_its_work_closes_the_balance(csph_ctx *ctx, int integrator) {
  csph_sim *sim = piston_sim(ctx, integrator);
  csph_stats s0, s;
  OK(ctx, csph_sim_stats(sim, &s0));
  CHECK(fabs(s0.mass - 1.0) < 1e-14 && s0.work == 0.0); /* the gas only */
  OK(ctx, csph_sim_advance(sim, 1.0, STEPS, 0.0));
  OK(ctx, csph_sim_stats(sim, &s));
  int64_t n;
  OK(ctx, csph_sim_count(sim, &n));
  const double *x = test_field(ctx, sim, "x", NULL), *v = test_field(ctx, sim, "v", NULL);
  const double *rho = test_field(ctx, sim, "rho", NULL), *E = test_field(ctx, sim, "E", NULL);
  const int32_t *mat = test_field(ctx, sim, "mat", NULL);
  const int64_t *gid = test_field(ctx, sim, "id", NULL);
  const double dx = 1.0 / GAS, E0 = 0.5 * SPEED * SPEED + 1.0 / (0.4 * DENSE); /* e = p / ((gamma - 1) rho) */
  for (int64_t i = 0; i < n; ++i) {
    if (mat[i] != 1) continue;
    CHECK(v[i] == SPEED && rho[i] == DENSE && fabs(E[i] - E0) <= 1e-15 * E0);
    CHECK(fabs(x[i] - (-(gid[i] - GAS + 0.5) * dx + SPEED * s.t)) < 1e-14);
  }
  CHECK(s.work > 0.05 * s0.energy); /* the piston did work worth counting */
  CHECK(fabs(s.energy - s0.energy - s.work) < 1e-13 * s0.energy);
  CHECK(fabs(s.mass - s0.mass) < 1e-15);
  csph_sim_destroy(&sim);
}

static void velocity_set_between_advances(csph_ctx *ctx) {
  csph_sim *sim = piston_sim(ctx, CSPH_INT_RK2);
  const double stop[1] = {0.0}, bad[1] = {NAN};
  EXPECT_ERR(ctx, csph_sim_set_velocity(sim, 0, stop), CSPH_ERR_ARG, "material 0 is not prescribed");
  EXPECT_ERR(ctx, csph_sim_set_velocity(sim, 2, stop), CSPH_ERR_ARG, "no material 2");
  EXPECT_ERR(ctx, csph_sim_set_velocity(sim, 1, bad), CSPH_ERR_ARG, "v[0] = nan");
  EXPECT_ERR(ctx, csph_sim_set_velocity(sim, 1, NULL), CSPH_ERR_ARG, "NULL velocity");
  EXPECT_ERR(NULL, csph_sim_set_velocity(NULL, 1, stop), CSPH_ERR_ARG, "");
  OK(ctx, csph_sim_advance(sim, 1.0, 20, 0.0));
  OK(ctx, csph_sim_set_velocity(sim, 1, stop));
  csph_stats s0, s;
  OK(ctx, csph_sim_stats(sim, &s0));
  OK(ctx, csph_sim_advance(sim, 1.0, 20, 0.0));
  OK(ctx, csph_sim_stats(sim, &s));
  int64_t n;
  OK(ctx, csph_sim_count(sim, &n));
  const double *v = test_field(ctx, sim, "v", NULL);
  const int32_t *mat = test_field(ctx, sim, "mat", NULL);
  for (int64_t i = 0; i < n; ++i) CHECK(mat[i] != 1 || v[i] == 0.0);
  CHECK(fabs(s.energy - s0.energy - (s.work - s0.work)) < 1e-13 * s0.energy);
  csph_sim_destroy(&sim);

  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 1));
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  EXPECT_ERR(ctx, csph_sim_set_velocity(sim, 0, stop), CSPH_ERR_STATE, "csph_sim_init first");
  csph_sim_destroy(&sim);
}

int main(void) {
  csph_ctx *ctx;
  OK(NULL, csph_ctx_create(&ctx));
  piston_moves_as_given_and_its_work_closes_the_balance(ctx, CSPH_INT_EULER);
  piston_moves_as_given_and_its_work_closes_the_balance(ctx, CSPH_INT_RK2);
  velocity_set_between_advances(ctx);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
