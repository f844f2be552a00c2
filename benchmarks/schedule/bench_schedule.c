/* Wall time of the full step on 1 or 2 threads, for the work split the library was built
 * with (benchmarks/schedule/run.sh builds it with each schedule). Two 3D gas scenes, plain CSPH,
 * explicit Euler:
 *   uniform    the random-state periodic box of the C tests (side^3 particles);
 *   clustered  a lattice of SIDE^3 points with h = 1.3 / SIDE, whose lowest quarter of layers
 *              (z < 1/4) has twice the points along x and y: density 4 against 1 at the same
 *              pressure, constant h, four times the neighbours there. Those particles come first
 *              in the cell order, so a static split of the particle range gives the first thread
 *              more work.
 * Usage: bench_schedule uniform|clustered SIDE THREADS STEPS ROUNDS; prints the best wall time
 * of ROUNDS runs of STEPS steps (seconds) after one warm-up run. */
#define _POSIX_C_SOURCE 199309L
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scenes.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static csph_sim *clustered_box(csph_ctx *ctx, int side) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 3));
  cfg.integrator = CSPH_INT_EULER;
  cfg.h_mode = CSPH_H_CONSTANT;
  for (int k = 0; k < 3; ++k) {
    cfg.bc_lo[k] = cfg.bc_hi[k] = CSPH_BC_PERIODIC;
    cfg.box_lo[k] = 0.0;
    cfg.box_hi[k] = 1.0;
  }
  csph_sim *sim = test_sim_of(ctx, &cfg, NULL);
  const int dense_layers = side / 4;
  const int64_t n = (int64_t)dense_layers * 4 * side * side + (int64_t)(side - dense_layers) * side * side;
  OK(ctx, csph_sim_resize(sim, n));
  int64_t st;
  double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
  double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
  double *h = test_field(ctx, sim, "h", NULL);
  uint64_t seed = 12345;
  const double dx = 1.0 / side;
  int64_t i = 0;
  for (int kz = 0; kz < side; ++kz) {
    const int per_axis = kz < dense_layers ? 2 * side : side; /* the dense layers: 4 times the points */
    const double d = 1.0 / per_axis;
    for (int ky = 0; ky < per_axis; ++ky)
      for (int kx = 0; kx < per_axis; ++kx, ++i) {
        x[i] = (kx + 0.5 + 0.1 * (test_rand(&seed) - 0.5)) * d;
        x[st + i] = (ky + 0.5 + 0.1 * (test_rand(&seed) - 0.5)) * d;
        x[2 * st + i] = (kz + 0.5 + 0.1 * (test_rand(&seed) - 0.5)) * dx;
        m[i] = dx * dx * dx;
        rho[i] = kz < dense_layers ? 4.0 : 1.0; /* a contact in pressure equilibrium */
        p[i] = 1.0;
        h[i] = 1.3 * dx;
      }
  }
  OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
  return sim;
}

int main(int argc, char **argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s uniform|clustered SIDE THREADS STEPS ROUNDS\n", argv[0]);
    return 2;
  }
  const int side = atoi(argv[2]), threads = atoi(argv[3]), steps = atoi(argv[4]), rounds = atoi(argv[5]);
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  OK(ctx, csph_ctx_set_threads(ctx, threads));
  csph_sim *sim;
  if (strcmp(argv[1], "clustered") == 0) {
    sim = clustered_box(ctx, side);
  } else {
    csph_config cfg;
    OK(ctx, csph_config_default(&cfg, 3));
    cfg.integrator = CSPH_INT_EULER;
    sim = test_random_box(ctx, &cfg, side, 0.2, 7);
  }
  OK(ctx, csph_sim_advance(sim, 1e30, steps, 0.0));
  double best = 1e300;
  for (int r = 0; r < rounds; ++r) {
    double t0 = now();
    OK(ctx, csph_sim_advance(sim, 1e30, steps, 0.0));
    double t = now() - t0;
    best = t < best ? t : best;
  }
  printf("%.6f\n", best);
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
  return 0;
}
