/* integrate.c - explicit Euler and SSP-RK2 time stepping, time-step choice, run-time guards
 * and diagnostics (METHOD 10). */
#include <math.h>
#include <string.h>

#include "eos.h"
#include "impl.h"

/* The state derived from the evolved one: rho = rho0 exp(-eps) (METHOD 1.1), e = E - v^2/2,
 * h = k_h (m/rho)^(1/d) (METHOD 2.3) and the EOS outputs (METHOD 11), in one pass that also checks
 * them: returns the first particle whose state is not finite (what names the quantity), or -1. */
static int64_t derive_state(csph_sim *sim, const char **what) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim, evolve_h = sim->cfg.h_mode == CSPH_H_EVOLVE;
  const double k_h = sim->cfg.k_h;
  const double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *rho0 = CSPH_R(sim, RHO0);
  const double *eps = CSPH_R(sim, EPS), *E = CSPH_R(sim, E_TOT);
  double *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT), *h = CSPH_R(sim, H);
  double *p = CSPH_R(sim, P), *cs = CSPH_R(sim, CS), *cl = CSPH_R(sim, CL), *ct = CSPH_R(sim, CT);
  const int32_t *mat = CSPH_I32(sim, MAT);
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(min : bad)
  for (int64_t i = 0; i < n; ++i) {
    rho[i] = rho0[i] * exp(-eps[i]);
    double v2 = 0.0, s = E[i];
    for (int k = 0; k < dim; ++k) {
      v2 += v[k * st + i] * v[k * st + i];
      s += x[k * st + i] + v[k * st + i];
    }
    e[i] = E[i] - 0.5 * v2;
    if (evolve_h) h[i] = csph_smoothing_length(k_h, m[i] / rho[i], dim);
    int ok = csph_eos_store(&sim->mats[mat[i]], rho[i], e[i], i, p, cs, cl, ct);
    if (!ok || !isfinite(s) || !(rho[i] > 0.0) || !isfinite(rho[i])) bad = i < bad ? i : bad;
  }
  if (bad == n) return -1;
  int ok_x = 1;
  for (int k = 0; k < dim; ++k) ok_x &= isfinite(x[k * st + bad]) && isfinite(v[k * st + bad]);
  *what = !isfinite(E[bad]) ? "energy E"
          : !(rho[bad] > 0.0) || !isfinite(rho[bad]) ? "density"
          : !ok_x ? "position or velocity"
                  : "pressure or sound speed";
  return bad;
}

/* q <- q + dt * rate for the evolved state (one forward-Euler stage). */
static void euler_stage(csph_sim *sim, double dt, int symplectic) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT), *eps = CSPH_R(sim, EPS);
  const double *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE), *deps = CSPH_R(sim, DEPS);
  const double *g = sim->cfg.gravity;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t i = 0; i < n; ++i) {
    double work = 0.0; /* symplectic: gravity works along the step actually taken, dt v^{n+1} */
    for (int k = 0; k < dim; ++k) {
      double vold = v[k * st + i];
      double vnew = vold + dt * dv[k * st + i];
      v[k * st + i] = vnew;
      x[k * st + i] += dt * (symplectic ? vnew : vold); /* METHOD 10.1 step 3 */
      if (symplectic) work += g[k] * (vnew - vold);
    }
    E[i] += dt * (dE[i] + work); /* dE holds g.v^n (step.c) */
    eps[i] += dt * deps[i];
  }
  if (sim->terms & CSPH_T_STRENGTH) {
    double *S = CSPH_R(sim, S);
    const double *dS = CSPH_R(sim, DS);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < n; ++i)
      for (int c = 0; c < 6; ++c) S[c * st + i] += dt * dS[c * st + i]; /* METHOD 10.1 step 2 */
  }
}

static const int stage_fields[][2] = {{CSPH_F_X, CSPH_F_X0},
                                      {CSPH_F_V, CSPH_F_V0},
                                      {CSPH_F_E_TOT, CSPH_F_E0},
                                      {CSPH_F_EPS, CSPH_F_EPS0},
                                      {CSPH_F_S, CSPH_F_S0}};
#define NSTAGE ((int)(sizeof(stage_fields) / sizeof(stage_fields[0])))

static void copy_state(csph_sim *sim, int to_stage) {
  for (int f = 0; f < NSTAGE; ++f) {
    int src = stage_fields[f][to_stage ? 0 : 1], dst = stage_fields[f][to_stage ? 1 : 0];
    if (!sim->field[src]) continue; /* S exists only with strength */
    const int nc = csph_fields_ncomp(sim, src);
    const int64_t n = sim->n, st = sim->stride;
    const double *from = sim->field[src];
    double *to = sim->field[dst];
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < n; ++i)
      for (int k = 0; k < nc; ++k) to[k * st + i] = from[k * st + i];
  }
}

/* Heun's final average q = (q0 + q1 + dt rate(q1))/2 (METHOD 10.2). */
static void rk2_average(csph_sim *sim, double dt) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT), *eps = CSPH_R(sim, EPS);
  const double *x0 = CSPH_R(sim, X0), *v0 = CSPH_R(sim, V0), *E0 = CSPH_R(sim, E0), *eps0 = CSPH_R(sim, EPS0);
  const double *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE), *deps = CSPH_R(sim, DEPS);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t i = 0; i < n; ++i) {
    for (int k = 0; k < dim; ++k) {
      int64_t c = k * st + i;
      double v1 = v[c];
      x[c] = 0.5 * (x0[c] + x[c] + dt * v1);
      v[c] = 0.5 * (v0[c] + v1 + dt * dv[c]);
    }
    E[i] = 0.5 * (E0[i] + E[i] + dt * dE[i]);
    eps[i] = 0.5 * (eps0[i] + eps[i] + dt * deps[i]);
  }
  if (sim->terms & CSPH_T_STRENGTH) {
    double *S = CSPH_R(sim, S);
    const double *S0 = CSPH_R(sim, S0), *dS = CSPH_R(sim, DS);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
    for (int64_t i = 0; i < n; ++i)
      for (int c = 0; c < 6; ++c) S[c * st + i] = 0.5 * (S0[c * st + i] + S[c * st + i] + dt * dS[c * st + i]);
  }
}

/* dt = min(C_CFL h/v_sig, 0.25 sqrt(h/|a|), growth, user, end) (METHOD 10.3). */
static double choose_dt(csph_sim *sim, double t_end, double dt_max) {
  const int64_t n = sim->n, st = sim->stride;
  const double *h = CSPH_R(sim, H), *vsig = CSPH_R(sim, VSIG), *dv = CSPH_R(sim, DV);
  double cfl_min = INFINITY, acc_min = INFINITY;
  int64_t cfl_i = -1, acc_i = -1;
  /* per-thread minima, merged by (value, then lowest index): the same particle on any thread count */
#pragma omp parallel num_threads(csph_team(sim->ctx, sim->n))
  {
    double cm = INFINITY, am = INFINITY;
    int64_t ci = -1, ai = -1;
#pragma omp for schedule(static) nowait
    for (int64_t i = 0; i < n; ++i) {
      double tc = h[i] / vsig[i];
      if (tc < cm) {
        cm = tc;
        ci = i;
      }
      double a2 = 0.0;
      for (int k = 0; k < sim->dim; ++k) a2 += dv[k * st + i] * dv[k * st + i];
      double ta = a2 > 0.0 ? h[i] / sqrt(a2) : INFINITY; /* squared time scale h/|a| */
      if (ta < am) {
        am = ta;
        ai = i;
      }
    }
#pragma omp critical(csph_choose_dt)
    {
      if (ci >= 0 && (cm < cfl_min || (cm == cfl_min && ci < cfl_i))) {
        cfl_min = cm;
        cfl_i = ci;
      }
      if (ai >= 0 && (am < acc_min || (am == acc_min && ai < acc_i))) {
        acc_min = am;
        acc_i = ai;
      }
    }
  }
  double dt = sim->cfg.cfl * cfl_min;
  sim->dt_limit = CSPH_DT_CFL;
  sim->dt_pid = cfl_i;
  double dta = 0.25 * sqrt(acc_min);
  if (dta < dt) {
    dt = dta;
    sim->dt_limit = CSPH_DT_ACCEL;
    sim->dt_pid = acc_i;
  }
  if (sim->dt_prev > 0.0 && sim->cfg.dt_growth * sim->dt_prev < dt) {
    dt = sim->cfg.dt_growth * sim->dt_prev;
    sim->dt_limit = CSPH_DT_GROWTH;
    sim->dt_pid = -1;
  }
  if (dt_max > 0.0 && dt_max < dt) {
    dt = dt_max;
    sim->dt_limit = CSPH_DT_USER;
    sim->dt_pid = -1;
  }
  sim->dt_prev = dt; /* growth refers to the unshortened step: output times do not slow the run */
  double rem = t_end - sim->t;
  if (rem <= dt) {
    dt = rem;
    sim->dt_limit = CSPH_DT_END;
  } else if (rem < 2.0 * dt) {
    dt = 0.5 * rem; /* two equal steps instead of one full and one sliver */
    sim->dt_limit = CSPH_DT_END;
  }
  if (sim->dt_pid >= 0) sim->dt_pid = CSPH_I64(sim, ID)[sim->dt_pid];
  return dt;
}

static int one_step(csph_sim *sim, double t_end, double dt_max) {
  CSPH_CALL(csph_neighbors_refresh(sim, 1, sim->dt_prev * sim->cfg.dt_growth));
  CSPH_CALL(csph_rhs(sim));
  double saved_dt_prev = sim->dt_prev;
  double dt = choose_dt(sim, t_end, dt_max);
  if (!(dt > 0.0) || dt < sim->cfg.dt_min) {
    sim->dt_prev = saved_dt_prev;
    int64_t i = sim->dt_pid;
    return csph_error(sim->ctx, CSPH_ERR_PHYSICS,
                      "step %lld, t = %.9g: time step %.3g is below the floor dt_min = %.3g (limited by %s, particle %lld)",
                      (long long)sim->step, sim->t, dt, sim->cfg.dt_min,
                      sim->dt_limit == CSPH_DT_CFL ? "the CFL condition" : "the acceleration condition", (long long)i);
  }
  const char *what = "";
  const int strength = (sim->terms & CSPH_T_STRENGTH) != 0;
  if (sim->cfg.integrator == CSPH_INT_RK2) {
    copy_state(sim, 1);
    euler_stage(sim, dt, 0);
    if (strength) csph_strength_return(sim, 0);
    csph_halo_reflect(sim);
    int64_t bad = derive_state(sim, &what);
    int rc = bad >= 0 ? csph_guard_error(sim, bad, what, "RK2 predictor") : CSPH_OK;
    if (rc == CSPH_OK) rc = csph_neighbors_refresh(sim, 0, 0.0);
    if (rc == CSPH_OK) rc = csph_rhs(sim);
    if (rc != CSPH_OK) {
      copy_state(sim, 0); /* back to the last good step */
      derive_state(sim, &what);
      sim->dt_prev = saved_dt_prev;
      return rc;
    }
    rk2_average(sim, dt);
  } else {
    euler_stage(sim, dt, 1);
  }
  if (strength) csph_strength_return(sim, 1);
  csph_halo_reflect(sim);
  int64_t bad = derive_state(sim, &what);
  if (bad >= 0) return csph_guard_error(sim, bad, what, "state update");
  sim->t = sim->dt_limit == CSPH_DT_END && dt == t_end - sim->t ? t_end : sim->t + dt;
  sim->dt_last = dt;
  sim->step++;
  return CSPH_OK;
}

int csph_sim_advance(csph_sim *sim, double t_end, int64_t max_steps, double dt_max) {
  CSPH_CHECK_HANDLE(sim);
  csph_clear_error(sim->ctx);
  if (!sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "call csph_sim_init (or resume) before advancing");
  if (!isfinite(t_end)) return csph_error(sim->ctx, CSPH_ERR_ARG, "t_end = %g is not finite", t_end);
  if (!(dt_max >= 0.0)) return csph_error(sim->ctx, CSPH_ERR_ARG, "dt_max = %g must be >= 0", dt_max);
  for (int64_t taken = 0; sim->t < t_end && (max_steps <= 0 || taken < max_steps); ++taken)
    CSPH_CALL(one_step(sim, t_end, dt_max));
  return CSPH_OK;
}

/* The sums of csph_sim_stats are taken over this many fixed blocks of particles and the block
 * sums added in block order: the same bits on any thread count. */
enum { STATS_BLOCKS = 256, STATS_SUMS = 7 };

int csph_sim_stats(csph_sim *sim, csph_stats *s) {
  CSPH_CHECK_HANDLE(sim);
  if (!s) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_stats: NULL stats");
  memset(s, 0, sizeof(*s));
  s->t = sim->t;
  s->step = sim->step;
  s->dt = sim->dt_last;
  s->dt_limit = sim->dt_limit;
  s->dt_particle = sim->dt_pid;
  s->rebuilds = sim->rebuilds;
  s->pairs = sim->nb_start && sim->initialized ? sim->nb_start[sim->n] : 0;
  s->ghosts = sim->ng;
  if (!sim->initialized) return CSPH_OK;
  const int64_t n = sim->n, st = sim->stride, per_block = (n + STATS_BLOCKS - 1) / STATS_BLOCKS;
  const int dim = sim->dim;
  const double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *E = CSPH_R(sim, E_TOT);
  const double *g = sim->cfg.gravity;
  double part[STATS_BLOCKS][STATS_SUMS]; /* mass, energy, kinetic, potential, momentum */
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n))
  for (int b = 0; b < STATS_BLOCKS; ++b) {
    double sum[STATS_SUMS] = {0, 0, 0, 0, 0, 0, 0};
    const int64_t end = (b + 1) * per_block < n ? (b + 1) * per_block : n;
    for (int64_t i = b * per_block; i < end; ++i) {
      double v2 = 0.0;
      sum[0] += m[i];
      sum[1] += m[i] * E[i];
      for (int k = 0; k < dim; ++k) {
        sum[4 + k] += m[i] * v[k * st + i];
        v2 += v[k * st + i] * v[k * st + i];
        sum[3] -= m[i] * g[k] * x[k * st + i];
      }
      sum[2] += 0.5 * m[i] * v2;
    }
    memcpy(part[b], sum, sizeof(sum));
  }
  for (int b = 0; b < STATS_BLOCKS; ++b) {
    s->mass += part[b][0];
    s->energy += part[b][1];
    s->kinetic += part[b][2];
    s->potential += part[b][3];
    for (int k = 0; k < 3; ++k) s->momentum[k] += part[b][4 + k];
  }
  return CSPH_OK;
}
