/* The work split of the pair loops (csph_pair_split, flux_common.h): contiguous parts that cover
 * the real particles in order, each within one particle's work of an equal share, for 1 to 7
 * parts, on a random-state box whose list lengths vary with the density. */
#include "impl.h"
#include "scenes.h"

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 2));
  csph_sim *sim = test_random_box(ctx, &cfg, 40, 0.2, 11);
  const int64_t n = sim->n, *start = sim->nb_start;
  int64_t shortest = start[1] - start[0], longest = shortest;
  for (int64_t a = 0; a < n; ++a) {
    const int64_t len = start[a + 1] - start[a];
    shortest = len < shortest ? len : shortest;
    longest = len > longest ? len : longest;
  }
  CHECK(longest > shortest); /* the lists differ, so an equal count would not be an equal share */
  const double total = (double)(start[n] + CSPH_PARTICLE_WORK * n);
  const double one = (double)(longest + CSPH_PARTICLE_WORK);
  for (int parts = 1; parts <= 7; ++parts) {
    CHECK(csph_pair_split(sim, 0, parts) == 0);
    CHECK(csph_pair_split(sim, parts, parts) == n);
    for (int t = 0; t < parts; ++t) {
      const int64_t lo = csph_pair_split(sim, t, parts), hi = csph_pair_split(sim, t + 1, parts);
      CHECK(lo <= hi);
      const double work = (double)(start[hi] - start[lo] + CSPH_PARTICLE_WORK * (hi - lo));
      CHECK(fabs(work - total / parts) <= one);
    }
  }
  printf("%lld particles, lists of %lld to %lld entries: split into 1-7 parts within one particle's work\n",
         (long long)n, (long long)shortest, (long long)longest);
  csph_sim_destroy(&sim);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
