/* A fixed workload for instruction counting (valgrind callgrind): a periodic random-state box
 * (tests/c/scenes.h) of gas or an elastic solid, plain CSPH, TKC, MUSCL or TKC-MUSCL, RK2, one
 * thread; tkc-muscl-strong (gas only) is pycsph.cases' scheme of that name: TKC-MUSCL with vanleer-shock,
 * conduction 0.5 in pairs that do not separate and the two-shock solver (with its face bound).
 *   bench_scene DIM elastic|gas plain|tkc|muscl|tkc-muscl|tkc-muscl-strong SIDE STEPS */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenes.h"

int main(int argc, char **argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: %s DIM elastic|gas plain|tkc|muscl|tkc-muscl|tkc-muscl-strong SIDE STEPS\n", argv[0]);
    return 2;
  }
  const int dim = atoi(argv[1]), elastic = strcmp(argv[2], "elastic") == 0;
  const char *scheme = argv[3];
  const int strong = strcmp(scheme, "tkc-muscl-strong") == 0;
  const int tkc = strcmp(scheme, "tkc") == 0 || strcmp(scheme, "tkc-muscl") == 0 || strong;
  const int muscl = strcmp(scheme, "muscl") == 0 || strcmp(scheme, "tkc-muscl") == 0 || strong;
  const int side = atoi(argv[4]), steps = atoi(argv[5]);
  if ((!tkc && !muscl && strcmp(scheme, "plain") != 0) || (strong && elastic)) {
    fprintf(stderr, "unknown scheme %s\n", scheme);
    return 2;
  }
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  OK(ctx, csph_ctx_set_threads(ctx, 1));
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, dim));
  if (tkc)
    cfg.correction = CSPH_CORR_TKC;
  if (muscl) {
    cfg.reconstruction = CSPH_RECON_MUSCL;
    cfg.limiter = elastic ? CSPH_LIM_MINMOD : CSPH_LIM_VANLEER;
  }
  if (strong) {
    cfg.limiter = CSPH_LIM_VANLEER_SHOCK;
    cfg.conduction = 0.5;
    cfg.conduction_pairs = CSPH_COND_APPROACHING;
    cfg.solver = CSPH_SOLVER_TWO_SHOCK;
  }
  csph_material solid;
  csph_material_default(&solid);
  solid.eos = CSPH_EOS_STIFFENED;
  solid.gamma = 2.0;
  solid.p_inf = 1.0;
  solid.p_min = -INFINITY;
  solid.shear_modulus = 0.5;
  csph_sim *sim = test_random_box_of(ctx, &cfg, side, 0.2, 7, elastic ? &solid : NULL);
  OK(ctx, csph_sim_advance(sim, 1e30, steps, 0.0));
  csph_stats st;
  OK(ctx, csph_sim_stats(sim, &st));
  printf("steps %lld rebuilds %lld energy %.17g\n", (long long)st.step, (long long)st.rebuilds, st.energy);
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
  return 0;
}
