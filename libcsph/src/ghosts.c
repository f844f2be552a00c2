/* ghosts.c - serial implementation of comm.h: wall mirror ghosts and periodic images
 * (METHOD 9.2-9.4). A ghost is a copy of one real particle transformed per axis; corners get
 * ghosts of ghosts, composed into one transform of the real owner. */
#include <math.h>
#include <string.h>

#include "impl.h"

static double ghost_coord(const csph_config *cfg, int k, int op, double x) {
  switch (op) {
    case CSPH_GOP_SHIFT_UP: return x + (cfg->box_hi[k] - cfg->box_lo[k]);
    case CSPH_GOP_SHIFT_DOWN: return x - (cfg->box_hi[k] - cfg->box_lo[k]);
    case CSPH_GOP_MIRROR_LO: return 2.0 * cfg->box_lo[k] - x;
    case CSPH_GOP_MIRROR_HI: return 2.0 * cfg->box_hi[k] - x;
    default: return x;
  }
}

static int mirrored(int op) { return op == CSPH_GOP_MIRROR_LO || op == CSPH_GOP_MIRROR_HI; }

/* Append a ghost: a copy of parent (or of real particle src) with axis k transformed by op.
 * parent is taken by value: growing the ghost array may move it. */
static int add_ghost(csph_sim *sim, csph_ghost parent, int k, int op) {
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->ghost, &sim->ghost_cap, sim->ng + 1, sizeof(csph_ghost), "ghosts"));
  parent.op[k] = (int8_t)op;
  sim->ghost[sim->ng++] = parent;
  return CSPH_OK;
}

int csph_halo_build(csph_sim *sim) {
  const csph_config *cfg = &sim->cfg;
  const int64_t n = sim->n;
  const double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
  const int64_t st = sim->stride;
  double hmax = 0.0;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(max : hmax)
  for (int64_t i = 0; i < n; ++i) hmax = hr[i] > hmax ? hr[i] : hmax;
  sim->ng = 0;
  for (int k = 0; k < sim->dim; ++k) {
    int lo = cfg->bc_lo[k], hi = cfg->bc_hi[k];
    if (lo == CSPH_BC_FREE && hi == CSPH_BC_FREE) continue;
    /* particles may have left a periodic box since the last wrap: widen the opposite range */
    double out_lo = 0.0, out_hi = 0.0;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(max : out_lo, out_hi)
    for (int64_t i = 0; i < n; ++i) {
      out_lo = fmax(out_lo, cfg->box_lo[k] - xr[k * st + i]);
      out_hi = fmax(out_hi, xr[k * st + i] - cfg->box_hi[k]);
    }
    int64_t count = n + sim->ng;
    for (int64_t i = 0; i < count; ++i) {
      csph_ghost parent = {(int32_t)i, {0, 0, 0}};
      if (i >= n) parent = sim->ghost[i - n];
      const int32_t src = parent.src;
      double xk = ghost_coord(cfg, k, parent.op[k], xr[k * st + src]);
      double range = (CSPH_KAPPA + sim->cfg.skin) * 0.5 * (hr[src] + hmax); /* largest list reach */
      int near_lo = xk - cfg->box_lo[k] < range + out_hi, near_hi = cfg->box_hi[k] - xk < range + out_lo;
      if (lo == CSPH_BC_PERIODIC) {
        if (near_lo) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_SHIFT_UP));
        if (near_hi) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_SHIFT_DOWN));
        continue;
      }
      if (lo == CSPH_BC_WALL && near_lo) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_MIRROR_LO));
      if (hi == CSPH_BC_WALL && near_hi) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_MIRROR_HI));
    }
  }
  if (n + sim->ng > sim->cap) CSPH_CALL(csph_fields_reserve(sim, n + sim->ng + (n + sim->ng) / 8, n));
  /* reference positions of the ghosts, for the neighbour build (storage may have moved) */
  double *xw = CSPH_R(sim, X_REF), *hw = CSPH_R(sim, H_REF);
  const int64_t sw = sim->stride;
  for (int64_t g = 0; g < sim->ng; ++g) {
    const csph_ghost *gh = &sim->ghost[g];
    for (int k = 0; k < sim->dim; ++k)
      xw[k * sw + n + g] = ghost_coord(cfg, k, gh->op[k], xw[k * sw + gh->src]);
    hw[n + g] = hw[gh->src];
  }
  return CSPH_OK;
}

static void copy_scalar(csph_sim *sim, int f, int64_t dst, int64_t src) {
  if (!sim->field[f]) return;
  size_t es = csph_fields_elem_size(f);
  memcpy((char *)sim->field[f] + dst * es, (char *)sim->field[f] + src * es, es);
}

void csph_halo_update(csph_sim *sim, int what) {
  const csph_config *cfg = &sim->cfg;
  const int64_t n = sim->n, ng = sim->ng, st = sim->stride;
  const int dim = sim->dim;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V);
  double *kgc = CSPH_R(sim, KGC), *gv = CSPH_R(sim, GRAD_V), *gp = CSPH_R(sim, GRAD_P), *gS = CSPH_R(sim, GRAD_S);
  double *S = CSPH_R(sim, S);
  static const int scalars[] = {CSPH_F_M, CSPH_F_RHO, CSPH_F_E_INT, CSPH_F_P, CSPH_F_CS, CSPH_F_H,
                                CSPH_F_ID, CSPH_F_MAT, CSPH_F_CL, CSPH_F_CT};
  static const int tensor_axes[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t g = 0; g < ng; ++g) {
    const csph_ghost *gh = &sim->ghost[g];
    const int64_t i = n + g, s = gh->src;
    double sign[3] = {1.0, 1.0, 1.0};
    for (int k = 0; k < dim; ++k) sign[k] = mirrored(gh->op[k]) ? -1.0 : 1.0;
    if (what & CSPH_HALO_STATE) {
      for (int k = 0; k < dim; ++k) {
        x[k * st + i] = ghost_coord(cfg, k, gh->op[k], x[k * st + s]);
        v[k * st + i] = sign[k] * v[k * st + s]; /* free-slip mirror, wall at rest */
      }
      for (size_t f = 0; f < sizeof(scalars) / sizeof(scalars[0]); ++f) copy_scalar(sim, scalars[f], i, s);
      if (S) /* deviatoric stress S_g = R S R */
        for (int c = 0; c < 6; ++c) S[c * st + i] = sign[tensor_axes[c][0]] * sign[tensor_axes[c][1]] * S[c * st + s];
    }
    if (what & CSPH_HALO_GRADIENTS) {
      /* matrices X_g = R X R, vectors R x (METHOD 7.5, 9.2) */
      for (int a = 0; a < dim; ++a)
        for (int b = 0; b < dim; ++b) {
          int64_t c = (int64_t)(a * dim + b) * st;
          if (kgc) kgc[c + i] = sign[a] * sign[b] * kgc[c + s];
          if (gv) gv[c + i] = sign[a] * sign[b] * gv[c + s];
        }
      if (gp)
        for (int k = 0; k < dim; ++k) gp[k * st + i] = sign[k] * gp[k * st + s];
      if (gS) /* (grad S)_ijk = dS_ij/dx_k mirrors with R_ii R_jj R_kk */
        for (int c = 0; c < 6; ++c)
          for (int k = 0; k < dim; ++k) {
            int64_t r = (int64_t)(c * dim + k) * st;
            gS[r + i] = sign[tensor_axes[c][0]] * sign[tensor_axes[c][1]] * sign[k] * gS[r + s];
          }
    }
  }
}

void csph_halo_wrap(csph_sim *sim) {
  const csph_config *cfg = &sim->cfg;
  double *x = CSPH_R(sim, X);
  for (int k = 0; k < sim->dim; ++k) {
    if (cfg->bc_lo[k] != CSPH_BC_PERIODIC) continue;
    double lo = cfg->box_lo[k], hi = cfg->box_hi[k], len = hi - lo;
    double *xk = x + k * sim->stride;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < sim->n; ++i) {
      if (xk[i] < lo) xk[i] += len;
      else if (xk[i] >= hi) xk[i] -= len;
    }
  }
}

void csph_halo_reflect(csph_sim *sim) {
  const csph_config *cfg = &sim->cfg;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT);
  for (int k = 0; k < sim->dim; ++k) {
    double *xk = x + k * sim->stride, *vk = v + k * sim->stride;
    double lo = cfg->box_lo[k], hi = cfg->box_hi[k], g = cfg->gravity[k];
    int wlo = cfg->bc_lo[k] == CSPH_BC_WALL, whi = cfg->bc_hi[k] == CSPH_BC_WALL;
    if (!wlo && !whi) continue;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < sim->n; ++i) {
      double xold = xk[i];
      if (wlo && xk[i] < lo) xk[i] = 2.0 * lo - xk[i];
      else if (whi && xk[i] > hi) xk[i] = 2.0 * hi - xk[i];
      else continue;
      vk[i] = -vk[i];
      E[i] += g * (xk[i] - xold); /* the jump in potential energy -g.x goes to E: E + W is kept */
    }
  }
}
