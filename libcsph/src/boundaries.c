/* boundaries.c - the ghosts of the domain boundaries (METHOD 9.2-9.4): mirror images at symmetry
 * planes and rigid walls, and periodic images (docs/boundaries.md). A ghost is a copy of one real
 * particle transformed per axis; corners get ghosts of ghosts, composed into one transform of the
 * real owner. Which fields a ghost carries, and how a mirror transforms each, comes from the
 * registry (fields.def). */
#include <math.h>
#include <string.h>

#include "boundaries.h"
#include "comm.h"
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

/* Append a ghost: a copy of parent (or of real particle src) with axis k transformed by op.
 * parent is taken by value: growing the ghost array may move it. */
static int add_ghost(csph_sim *sim, csph_ghost parent, int k, int op, int rigid) {
  CSPH_CALL(csph_grow(sim->ctx, (void **)&sim->ghost, &sim->ghost_cap, sim->ng + 1, sizeof(csph_ghost), "ghosts"));
  parent.op[k] = (int8_t)op;
  if (op == CSPH_GOP_MIRROR_LO || op == CSPH_GOP_MIRROR_HI) parent.flip |= (uint8_t)(1u << k);
  parent.rigid |= (uint8_t)rigid;
  sim->ghost[sim->ng++] = parent;
  return CSPH_OK;
}

int csph_boundary_ghosts(csph_sim *sim) {
  const csph_config *cfg = &sim->cfg;
  const int64_t n = sim->n;
  const double *xr = CSPH_R(sim, X_REF), *hr = CSPH_R(sim, H_REF);
  const int64_t st = sim->stride;
  double hmax = 0.0; /* global: a particle of any rank may reach the image of one of this rank */
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(max : hmax)
  for (int64_t i = 0; i < n; ++i) hmax = hr[i] > hmax ? hr[i] : hmax;
  csph_comm_reduce(sim, &hmax, 1, CSPH_COMM_MAX);
  sim->ng = sim->nimport; /* the copies of other ranks' particles come first and get images too */
  for (int k = 0; k < sim->dim; ++k) {
    int lo = cfg->bc_lo[k], hi = cfg->bc_hi[k];
    if (lo == CSPH_BC_FREE && hi == CSPH_BC_FREE) continue;
    /* particles (of any rank) may have left a periodic box since the last wrap: widen the
     * opposite range */
    double out_lo = 0.0, out_hi = 0.0;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n)) reduction(max : out_lo, out_hi)
    for (int64_t i = 0; i < n; ++i) {
      out_lo = fmax(out_lo, cfg->box_lo[k] - xr[k * st + i]);
      out_hi = fmax(out_hi, xr[k * st + i] - cfg->box_hi[k]);
    }
    double out[2] = {out_lo, out_hi};
    csph_comm_reduce(sim, out, 2, CSPH_COMM_MAX);
    int64_t count = n + sim->ng;
    for (int64_t i = 0; i < count; ++i) {
      csph_ghost parent = {(int32_t)i, {0, 0, 0}, 0, 0};
      if (i >= n) parent = sim->ghost[i - n];
      const int32_t src = parent.src;
      double xk = ghost_coord(cfg, k, parent.op[k], xr[k * st + src]);
      double range = (CSPH_KAPPA + sim->cfg.skin) * 0.5 * (hr[src] + hmax); /* largest list reach */
      int near_lo = xk - cfg->box_lo[k] < range + out[1], near_hi = cfg->box_hi[k] - xk < range + out[0];
      if (lo == CSPH_BC_PERIODIC) {
        if (near_lo) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_SHIFT_UP, 0));
        if (near_hi) CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_SHIFT_DOWN, 0));
        continue;
      }
      if (csph_boundary_mirrors(lo) && near_lo)
        CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_MIRROR_LO, lo == CSPH_BC_RIGID));
      if (csph_boundary_mirrors(hi) && near_hi)
        CSPH_CALL(add_ghost(sim, parent, k, CSPH_GOP_MIRROR_HI, hi == CSPH_BC_RIGID));
    }
  }
  return CSPH_OK;
}

/* (-1)^(set bits) of an axis mask: the sign a mirror gives a component (csph_fields_mirror). */
static const double parity_sign[8] = {1.0, -1.0, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0};

void csph_boundary_fill(csph_sim *sim, int what) {
  const csph_config *cfg = &sim->cfg;
  const int64_t n = sim->n, ng = sim->ng, st = sim->stride, g0 = sim->nimport; /* the imports are filled */
  const csph_ghost *gh = sim->ghost;
  /* one row at a time: rows are independent (owners are real particles or imports, filled before), so no
   * barrier between */
#pragma omp parallel num_threads(csph_team(sim->ctx, sim->n))
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (!(csph_fields_halo(f) & what) || !sim->field[f]) continue;
    const size_t es = csph_fields_elem_size(f);
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
      char *row = (char *)sim->field[f] + (size_t)c * (size_t)st * es;
      const unsigned mirror = csph_fields_mirror(sim, f, c);
      if (mirror == CSPH_MIRROR_POINT) { /* a position: reflected about the wall, shifted by the period */
        double *q = (double *)row;
#pragma omp for schedule(static) nowait
        for (int64_t g = g0; g < ng; ++g) q[n + g] = ghost_coord(cfg, c, gh[g].op[c], q[gh[g].src]);
      } else if (mirror) {
        double *q = (double *)row;
#pragma omp for schedule(static) nowait
        for (int64_t g = g0; g < ng; ++g) q[n + g] = parity_sign[gh[g].flip & mirror] * q[gh[g].src];
      } else if (es == sizeof(int32_t)) {
        int32_t *q = (int32_t *)row;
        /* an image in a rigid wall is another body to the open-interface rule (flux_loop.inc) */
        const int32_t mark = f == CSPH_F_MAT && (sim->terms & CSPH_T_CONTACT) ? CSPH_MAT_RIGID_IMAGE : 0;
#pragma omp for schedule(static) nowait
        for (int64_t g = g0; g < ng; ++g) q[n + g] = q[gh[g].src] | (gh[g].rigid ? mark : 0);
      } else {
        uint64_t *q = (uint64_t *)row;
#pragma omp for schedule(static) nowait
        for (int64_t g = g0; g < ng; ++g) q[n + g] = q[gh[g].src];
      }
    }
  }
}

int64_t csph_boundary_key(const csph_sim *sim, int64_t b) {
  const int64_t *id = CSPH_I64(sim, ID);
  if (b < sim->n) return id[b] * 128;
  const csph_ghost *g = &sim->ghost[b - sim->n];
  return id[g->src] * 128 + g->op[0] + 5 * g->op[1] + 25 * g->op[2]; /* ops < 5: the code < 125 */
}

void csph_boundary_wrap(csph_sim *sim) {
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

void csph_boundary_reflect(csph_sim *sim) {
  const csph_config *cfg = &sim->cfg;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT);
  for (int k = 0; k < sim->dim; ++k) {
    double *xk = x + k * sim->stride, *vk = v + k * sim->stride;
    double lo = cfg->box_lo[k], hi = cfg->box_hi[k], g = cfg->gravity[k];
    int wlo = csph_boundary_mirrors(cfg->bc_lo[k]), whi = csph_boundary_mirrors(cfg->bc_hi[k]);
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
