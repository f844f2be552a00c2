/* flux_dispatch.c - picks the pair loop and the gradient pre-pass of a geometry and term mask: the
 * compiled variant, or the generic loop for a mask without one (terms.h, csph_terms_compiled). */
#include <ctype.h>
#include <string.h>

#include "boundaries.h"
#include "flux_common.h"

void csph_flux_view_init(csph_sim *sim, csph_flux_view *fv) {
  fv->st = sim->stride;
#define CSPH_VIEW_FIELD(member, id) fv->member = CSPH_R(sim, id);
  CSPH_FLUX_INPUTS(CSPH_VIEW_FIELD)
  CSPH_FLUX_OUTPUTS(CSPH_VIEW_FIELD)
#undef CSPH_VIEW_FIELD
  fv->cfg = &sim->cfg;
  fv->shock_slopes = sim->shock_slopes;
  fv->viscosity = sim->viscosity;
  fv->p_lowest = sim->p_lowest;
  fv->prescribed = sim->prescribed;
  fv->walls = csph_prescribed_any(sim);
  /* CSPH_PLIM_MINMOD.. in the order of the CSPH_LIMIT kinds (pair/reconstruct.h); "same" is the
   * limiter's (the loops have the term PLASTIC only with a limiter of its own, terms.def) */
  const int same = sim->cfg.limiter == CSPH_LIM_MINMOD ? CSPH_LIMIT_MINMOD : CSPH_LIMIT_VANLEER;
  fv->plastic = csph_limiter_family_of(sim->cfg.plastic_limiter == CSPH_PLIM_SAME
                                           ? same
                                           : (int)sim->cfg.plastic_limiter - CSPH_PLIM_MINMOD);
  fv->plastic_normal = sim->cfg.plastic_limiter_parts == CSPH_PPARTS_ALL;
  fv->ctl_kappa = sim->cfg.viscosity_control_kappa;
  fv->q_core = sim->cfg.kernel_core == CSPH_CORE_PEAK
                   ? csph_kernel_peak_q(sim->cfg.kernel == CSPH_KERNEL_WENDLAND_C2, sim->dim)
                   : 0.0;
  fv->inv_w_dp = 1.0 / csph_kernel_w(sim->cfg.kernel == CSPH_KERNEL_WENDLAND_C2, sim->dim, 1.0 / sim->cfg.k_h);
  fv->id = CSPH_I64(sim, ID);
  fv->mat = CSPH_I32(sim, MAT);
  /* between bodies (materials) when interfaces are open, else only at images in rigid walls */
  fv->open_bits = sim->cfg.interfaces == CSPH_INTERFACE_OPEN ? ~(int32_t)0 : CSPH_MAT_RIGID_IMAGE;
  fv->body_bits = ~CSPH_MAT_RIGID_IMAGE;
  fv->start = sim->nb_start;
  fv->list = sim->nb_list;
}

/* The loops of each geometry, by its csph_geometry value; the axisymmetric one (slot 4) has its
 * own pair loops and the 2D gradient pre-pass. One row per instruction-set clone (isa.c). */
typedef struct {
  const csph_loop_entry *flux, *gradient;
  csph_pair_loop flux_generic, gradient_generic;
} geometry_loops;

#define CSPH_LOOPS(g, isa) \
  {csph_flux_table_##g##_##isa, csph_gradient_table_##g##_##isa, csph_flux_generic_##g##_##isa, csph_gradient_generic_##g##_##isa}
#define CSPH_CLONE_ROW_(isa)                                                      \
  {{0}, CSPH_LOOPS(1, isa), CSPH_LOOPS(2, isa), CSPH_LOOPS(3, isa),                \
   {csph_flux_table_rz_##isa, csph_gradient_table_2_##isa, csph_flux_generic_rz_##isa, csph_gradient_generic_2_##isa}},
#define CSPH_CLONE_ROW(isa) CSPH_CLONE_ROW_(isa)
static const geometry_loops loops[][5] = {CSPH_ISA_CLONES(CSPH_CLONE_ROW)};
#undef CSPH_CLONE_ROW
#undef CSPH_CLONE_ROW_
#undef CSPH_LOOPS

static const geometry_loops *loops_of(int isa, int geometry) {
  if (isa < 0 || isa >= (int)(sizeof(loops) / sizeof(loops[0]))) return NULL;
  return geometry >= 0 && geometry < 5 && loops[isa][geometry].flux ? &loops[isa][geometry] : NULL;
}

static csph_pair_loop pick(const csph_loop_entry *list, csph_pair_loop generic, int terms, int *compiled) {
  csph_pair_loop fn = NULL;
  for (const csph_loop_entry *e = list; e->terms >= 0 && !fn; ++e)
    if (e->terms == terms) fn = e->fn;
  if (compiled) *compiled = fn != NULL;
  return fn ? fn : generic;
}

csph_pair_loop csph_flux_loop(int isa, int geometry, int terms, int *compiled) {
  const geometry_loops *g = loops_of(isa, geometry);
  return g ? pick(g->flux, g->flux_generic, terms, compiled) : NULL;
}

csph_pair_loop csph_gradient_loop(int isa, int geometry, int terms, int *compiled) {
  const geometry_loops *g = loops_of(isa, geometry);
  return g ? pick(g->gradient, g->gradient_generic, csph_terms_gradient(terms), compiled) : NULL;
}

void csph_flux_generic(int isa, csph_sim *sim, int terms) {
  const geometry_loops *g = loops_of(isa, sim->cfg.geometry);
  if (g) g->flux_generic(sim, terms);
}

int csph_pair_variants(int geometry, int *count) {
  if (!count) return CSPH_ERR_ARG;
  const geometry_loops *g = loops_of(0, geometry); /* every clone has the same variants */
  *count = 0;
  for (const csph_loop_entry *e = g ? g->flux : NULL; e && e->terms >= 0; ++e) ++*count;
  return CSPH_OK;
}

int csph_sim_pair_loop(const csph_sim *sim, int *terms, int *compiled) {
  CSPH_CHECK_HANDLE(sim);
  if (!terms || !compiled) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_pair_loop: NULL argument");
  *terms = sim->terms;
  if (!csph_flux_loop(0, sim->cfg.geometry, sim->terms, compiled)) *compiled = 0;
  return CSPH_OK;
}

int csph_terms_name(int terms, char *buf, size_t len) {
  if (!buf || len == 0 || terms < 0 || terms > CSPH_T_ALL) return CSPH_ERR_ARG;
  buf[0] = '\0';
  size_t used = 0;
#define CSPH_TERM(name, bit, requires, excludes, on, label)                               \
  if (terms & CSPH_T_##name) {                                                       \
    const char *word = #name;                                                        \
    const size_t need = strlen(word) + (used ? 1 : 0);                               \
    if (used + need >= len) return CSPH_ERR_ARG;                                     \
    if (used) buf[used++] = ' ';                                                     \
    for (const char *c = word; *c; ++c) buf[used++] = (char)tolower((unsigned char)*c);        \
    buf[used] = '\0';                                                                \
  }
#include "terms.def"
#undef CSPH_TERM
  return CSPH_OK;
}
