/* flux_dispatch.c - picks the compiled pair loop for a dimension and term mask, once per loop. */
#include "flux_common.h"

void csph_flux_view_init(csph_sim *sim, csph_flux_view *fv) {
  fv->st = sim->stride;
  fv->x = CSPH_R(sim, X);
  fv->v = CSPH_R(sim, V);
  fv->m = CSPH_R(sim, M);
  fv->rho = CSPH_R(sim, RHO);
  fv->p = CSPH_R(sim, P);
  fv->e = CSPH_R(sim, E_INT);
  fv->conduction = sim->cfg.conduction;
  fv->cs = CSPH_R(sim, CS);
  fv->cl = CSPH_R(sim, CL);
  fv->ct = CSPH_R(sim, CT);
  fv->h = CSPH_R(sim, H);
  fv->kgc = fv->kgc_out = CSPH_R(sim, KGC);
  fv->gv = fv->gv_out = CSPH_R(sim, GRAD_V);
  fv->gp = fv->gp_out = CSPH_R(sim, GRAD_P);
  fv->gS = fv->gS_out = CSPH_R(sim, GRAD_S);
  fv->S = CSPH_R(sim, S);
  fv->Rart = CSPH_R(sim, R_ART);
  fv->inv_w_dp = 1.0 / csph_kernel_w(sim->cfg.kernel == CSPH_KERNEL_WENDLAND_C2, sim->dim, 1.0 / sim->cfg.k_h);
  fv->id = CSPH_I64(sim, ID);
  fv->mat = CSPH_I32(sim, MAT);
  fv->start = sim->nb_start;
  fv->list = sim->nb_list;
  fv->deps = CSPH_R(sim, DEPS);
  fv->dv = CSPH_R(sim, DV);
  fv->dE = CSPH_R(sim, DE);
  fv->vsig = CSPH_R(sim, VSIG);
  fv->vgrad = CSPH_R(sim, VGRAD);
}

csph_flux_fn csph_flux_select(int dim, int terms) {
  terms &= CSPH_T_ALL;
  switch (dim) {
    case 1: return csph_flux_table_1[terms];
    case 2: return csph_flux_table_2[terms];
    case 3: return csph_flux_table_3[terms];
    default: return NULL;
  }
}

void csph_flux_generic(csph_sim *sim, int terms) {
  switch (sim->dim) {
    case 1: csph_flux_generic_1(sim, terms); break;
    case 2: csph_flux_generic_2(sim, terms); break;
    case 3: csph_flux_generic_3(sim, terms); break;
    default: break;
  }
}

void csph_gradient_pass(csph_sim *sim) {
  switch (sim->dim) {
    case 1: csph_gradient_pass_1(sim, sim->terms); break;
    case 2: csph_gradient_pass_2(sim, sim->terms); break;
    case 3: csph_gradient_pass_3(sim, sim->terms); break;
    default: break;
  }
}
