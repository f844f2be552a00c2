/* integrate.c - explicit Euler and SSP-RK2 time stepping, time-step choice, run-time guards
 * and diagnostics (METHOD 10). */
#include <math.h>
#include <string.h>

#include "eos.h"
#include "comm.h"
#include "impl.h"

/* Where the outputs of a state go (csph_state_outputs, derive_state): the EOS outputs (the shear
 * wave speed and impedance only with strength), the volume and the impedances; in the
 * axisymmetric geometry the radii and smoothing lengths its areas need (r and h_ref, else NULL):
 * the floor of r is 0.25 h_ref, fixed between neighbour builds, so that the area does not depend on
 * whether it is computed before or after h is updated from it (a restart computes it after). */
typedef struct {
  double *p, *cs, *cl, *ct, *vol, *z, *zt;
  const double *r, *h;
} state_outputs;

static state_outputs outputs_of(csph_sim *sim) {
  const int rz = sim->cfg.geometry == CSPH_GEOM_RZ;
  state_outputs o = {CSPH_R(sim, P),   CSPH_R(sim, CS), CSPH_R(sim, CL),          CSPH_R(sim, CT),
                     CSPH_R(sim, VOL), CSPH_R(sim, Z),  CSPH_R(sim, ZT),          rz ? CSPH_R(sim, X) : NULL,
                     rz ? CSPH_R(sim, H_REF) : NULL};
  return o;
}

/* Particle i's outputs from its mass, density and internal energy: p, c_s, C^l and C^t (METHOD
 * 1.6, csph_eos_store), the volume m/rho that weights its pairs (METHOD 3.5; in r-z the area
 * m/(2 pi r rho), METHOD 7.1, csph_rz_area) and the impedances
 * rho C of the contact solver (METHOD 3.3): per particle, so that no pair computes them. Returns
 * 0 where the EOS outputs are not finite. */
static inline int store_outputs(const csph_material *mt, const state_outputs *o, int64_t i, double m, double rho,
                                double e) {
  const int ok = csph_eos_store(mt, rho, e, i, o->p, o->cs, o->cl, o->ct);
  o->vol[i] = o->r ? csph_rz_area(m, rho, o->r[i], o->h[i]) : m / rho;
  o->z[i] = rho * (o->cl ? o->cl[i] : o->cs[i]);
  if (o->zt) o->zt[i] = rho * o->ct[i];
  return ok;
}

int64_t csph_state_outputs(csph_sim *sim) {
  const int64_t n = sim->n;
  const double *m = CSPH_R(sim, M), *rho = CSPH_R(sim, RHO), *e = CSPH_R(sim, E_INT);
  const int32_t *mat = CSPH_I32(sim, MAT);
  const state_outputs o = outputs_of(sim);
  int64_t bad = n;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(min : bad)
  for (int64_t i = 0; i < n; ++i)
    if (!store_outputs(&sim->mats[mat[i]], &o, i, m[i], rho[i], e[i])) bad = i < bad ? i : bad;
  return bad < n ? bad : -1;
}

/* What derive_particle reads and writes: the evolved fields, the derived ones and the outputs. */
typedef struct {
  int64_t st;
  int dim, evolve_h;
  double k_h;
  const double *v, *m, *rho0, *eps, *E;
  double *rho, *e, *h;
  const int32_t *mat;
  const csph_material *mats;
  state_outputs o;
} derive_args;

static derive_args derive_args_of(csph_sim *sim) {
  derive_args a = {sim->stride,       sim->dim,           sim->cfg.h_mode == CSPH_H_EVOLVE,
                   sim->cfg.k_h,      CSPH_R(sim, V),     CSPH_R(sim, M),
                   CSPH_R(sim, RHO0), CSPH_R(sim, EPS),   CSPH_R(sim, E_TOT),
                   CSPH_R(sim, RHO),  CSPH_R(sim, E_INT), CSPH_R(sim, H),
                   CSPH_I32(sim, MAT), sim->mats,         outputs_of(sim)};
  return a;
}

/* Particle i's state derived from the evolved one: rho = rho0 exp(-eps) (METHOD 1.1), e = E - v^2/2,
 * h = k_h (m/rho)^(1/d) (METHOD 2.3) and the outputs of the state (store_outputs); 0 if its density
 * is not positive and finite or its EOS outputs are not finite. */
static inline int derive_particle(const derive_args *a, int64_t i) {
  a->rho[i] = a->rho0[i] * exp(-a->eps[i]);
  double v2 = 0.0;
  for (int k = 0; k < a->dim; ++k) v2 += a->v[k * a->st + i] * a->v[k * a->st + i];
  a->e[i] = a->E[i] - 0.5 * v2;
  const int ok = store_outputs(&a->mats[a->mat[i]], &a->o, i, a->m[i], a->rho[i], a->e[i]);
  if (a->evolve_h) a->h[i] = csph_smoothing_length(a->k_h, a->o.vol[i], a->dim);
  return ok && a->rho[i] > 0.0 && isfinite(a->rho[i]);
}

/* The derived state of every particle (derive_particle) in one pass that also checks it: returns the
 * first particle whose state is bad, or n, and puts the first particle whose e is below the lowest its
 * EOS admits in *low (else n): a gas's (eos.h, csph_gas_e_lowest) or, in a scene with strength (where
 * e_floor exists, in a loop of its own), a solid's (csph_solid_e_lowest). */
static int64_t derive_state(csph_sim *sim, int64_t *low) {
  const int64_t n = sim->n;
  derive_args a = derive_args_of(sim); /* firstprivate: each thread's copy is known not to alias the fields */
  int64_t bad = n, below = n;
  if (!sim->field[CSPH_F_E_FLOOR]) {
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) firstprivate(a) reduction(min : bad, below)
    for (int64_t i = 0; i < n; ++i) {
      if (!derive_particle(&a, i)) bad = i < bad ? i : bad;
      if (!(a.e[i] >= csph_gas_e_lowest(&a.mats[a.mat[i]], a.rho[i]))) below = i < below ? i : below;
    }
  } else {
    const double *S = CSPH_R(sim, S), *e_floor = CSPH_R(sim, E_FLOOR);
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) firstprivate(a) reduction(min : bad, below)
    for (int64_t i = 0; i < n; ++i) {
      if (!derive_particle(&a, i)) bad = i < bad ? i : bad;
      const csph_material *mt = &a.mats[a.mat[i]];
      const double rho = a.rho[i];
      if (!(a.e[i] >= csph_solid_e_lowest(mt, rho, csph_elastic_energy(mt, rho, S, a.st, i), e_floor[i])))
        below = i < below ? i : below;
    }
  }
  *low = below;
  return bad;
}

/* The state after an update, derived (derive_state) and checked: CSPH_ERR_PHYSICS naming the
 * first particle with a non-finite field that fields.def checks at a state update, or with a bad
 * derived state; at one particle the field, the cause, is named (E, not the pressure from it);
 * then the first particle below its admissible energy. */
static int update_state(csph_sim *sim, const char *where) {
  int64_t low;
  const int64_t derived = derive_state(sim, &low);
  int field = 0, comp = 0;
  const int64_t bad = csph_fields_first_bad(sim, CSPH_CHECK_STATE, &field, &comp);
  if (bad >= 0 && bad <= derived) return csph_guard_field(sim, bad, field, comp, where);
  if (derived < sim->n) {
    const double rho = CSPH_R(sim, RHO)[derived];
    return csph_guard_error(sim, derived, !(rho > 0.0) || !isfinite(rho) ? "density" : "pressure or sound speed", where);
  }
  return low < sim->n ? csph_energy_error(sim, low, CSPH_ERR_PHYSICS, where) : CSPH_OK;
}

/* x and v and E advance together (METHOD 10.1 step 3): symplectic, the position takes the new
 * velocity and E the work of gravity along it; otherwise the old velocity. */
static void kinematic_stage(csph_sim *sim, double dt, int symplectic) {
  const int64_t n = sim->n, st = sim->stride;
  const int dim = sim->dim;
  double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *E = CSPH_R(sim, E_TOT);
  const double *dv = CSPH_R(sim, DV), *dE = CSPH_R(sim, DE);
  const double *g = sim->cfg.gravity;
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n))
  for (int64_t i = 0; i < n; ++i) {
    double work = 0.0; /* symplectic: gravity works along the step actually taken, dt v^{n+1} */
    for (int k = 0; k < dim; ++k) {
      double vold = v[k * st + i];
      double vnew = vold + dt * dv[k * st + i];
      v[k * st + i] = vnew;
      x[k * st + i] += dt * (symplectic ? vnew : vold);
      if (symplectic) work += g[k] * (vnew - vold);
    }
    E[i] += dt * (dE[i] + work); /* dE holds g.v^n (step.c) */
  }
}

static int kinematic(int field) { return field == CSPH_F_X || field == CSPH_F_V || field == CSPH_F_E_TOT; }

/* One forward-Euler stage q <- q + dt dq/dt of every evolved field of the registry (METHOD 10.1
 * step 2 for S): x, v and E by kinematic_stage, the others row by row. */
static void euler_stage(csph_sim *sim, double dt, int symplectic) {
  kinematic_stage(sim, dt, symplectic);
  const int64_t n = sim->n, st = sim->stride;
#pragma omp parallel num_threads(csph_team(sim->ctx, sim->n))
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (csph_fields_rate(f) < 0 || kinematic(f) || !sim->field[f]) continue;
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
      double *q = (double *)sim->field[f] + c * st;
      const double *r = (const double *)sim->field[csph_fields_rate(f)] + c * st;
#pragma omp for schedule(static) nowait
      for (int64_t i = 0; i < n; ++i) q[i] += dt * r[i];
    }
  }
}

/* Copy every evolved or averaged field into its RK2 stage copy (to_stage) or back. */
static void copy_state(csph_sim *sim, int to_stage) {
  const int64_t n = sim->n, st = sim->stride;
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    if (csph_fields_rate(f) == CSPH_RATE_OF_NONE || !sim->field[f]) continue;
    const int stage = csph_fields_stage(f);
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
      double *field = (double *)sim->field[f] + c * st, *copy = (double *)sim->field[stage] + c * st;
      csph_copy_parallel(sim->ctx, to_stage ? copy : field, to_stage ? field : copy, (size_t)n * sizeof(double));
    }
  }
}

/* Heun's final average q = (q0 + q1 + dt rate(q1))/2 of every evolved field (METHOD 10.2), in
 * registry order: x before v, so that x takes the rate v1; q = (q0 + q1)/2 of an averaged one. */
static void rk2_average(csph_sim *sim, double dt) {
  const int64_t n = sim->n, st = sim->stride;
#pragma omp parallel num_threads(csph_team(sim->ctx, sim->n))
  for (int f = 0; f < CSPH_NFIELDS; ++f) {
    const int rate = csph_fields_rate(f);
    if (rate == CSPH_RATE_OF_NONE || !sim->field[f]) continue;
    for (int c = 0; c < csph_fields_ncomp(sim, f); ++c) {
      double *q = (double *)sim->field[f] + c * st;
      const double *q0 = (const double *)sim->field[csph_fields_stage(f)] + c * st;
      if (rate == CSPH_RATE_OF_AVERAGED) {
#pragma omp for schedule(static) nowait
        for (int64_t i = 0; i < n; ++i) q[i] = 0.5 * (q0[i] + q[i]);
        continue;
      }
      const double *r = (const double *)sim->field[rate] + c * st;
#pragma omp for schedule(static) nowait
      for (int64_t i = 0; i < n; ++i) q[i] = 0.5 * (q0[i] + q[i] + dt * r[i]);
    }
  }
}

#pragma omp declare reduction(minloc : csph_minloc : omp_out = csph_minloc_pick(omp_out, omp_in)) \
    initializer(omp_priv = omp_orig)

/* The coefficient of the viscous time-step limit dt <= C rho h^2 / eta (METHOD 10.3; Morris, Fox &
 * Zhu 1997 use 0.125 with h/dx = 1.2-1.5; docs/theory/viscosity.md). */
#define CSPH_DT_VISC_C 0.125

/* min rho h^2 / eta over the particles of viscous materials, and its particle's global id. */
static csph_minloc viscous_time(csph_sim *sim) {
  const int64_t n = sim->n;
  const double *h = CSPH_R(sim, H), *rho = CSPH_R(sim, RHO);
  const int32_t *mat = CSPH_I32(sim, MAT);
  csph_minloc vis = {INFINITY, -1};
  for (int64_t i = 0; i < n; ++i) {
    const double eta = sim->viscosity[mat[i]], tv = eta > 0.0 ? rho[i] * h[i] * h[i] / eta : INFINITY;
    if (tv < vis.value) {
      vis.value = tv;
      vis.where = i;
    }
  }
  vis.where = vis.where >= 0 ? CSPH_I64(sim, ID)[vis.where] : -1;
  csph_comm_min_loc(sim, &vis, 1);
  return vis;
}

/* dt = min(C_CFL h/v_sig, 0.25 sqrt(h/|a|), C rho h^2/eta, growth, user, end) (METHOD 10.3). */
static double choose_dt(csph_sim *sim, double t_end, double dt_max) {
  const int64_t n = sim->n, st = sim->stride;
  const double *h = CSPH_R(sim, H), *vsig = CSPH_R(sim, VSIG), *dv = CSPH_R(sim, DV);
  const int64_t *id = CSPH_I64(sim, ID);
  /* the smallest time scales and their particles, by index within the rank (threads merge by
   * value, then index: the same particle on any thread count), then by global id over ranks */
  csph_minloc cfl = {INFINITY, -1}, acc = {INFINITY, -1};
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, sim->n)) reduction(minloc : cfl, acc)
  for (int64_t i = 0; i < n; ++i) {
    double tc = h[i] / vsig[i];
    if (tc < cfl.value) {
      cfl.value = tc;
      cfl.where = i;
    }
    double a2 = 0.0;
    for (int k = 0; k < sim->dim; ++k) a2 += dv[k * st + i] * dv[k * st + i];
    double ta = a2 > 0.0 ? h[i] / sqrt(a2) : INFINITY; /* squared time scale h/|a| */
    if (ta < acc.value) {
      acc.value = ta;
      acc.where = i;
    }
  }
  csph_minloc lim[2] = {cfl, acc};
  for (int k = 0; k < 2; ++k) lim[k].where = lim[k].where >= 0 ? id[lim[k].where] : -1;
  csph_comm_min_loc(sim, lim, 2);
  const double cfl_min = lim[0].value, acc_min = lim[1].value;
  const int64_t cfl_i = lim[0].where, acc_i = lim[1].where;
  double dt = sim->cfg.cfl * cfl_min;
  sim->clock.dt_limit = CSPH_DT_CFL;
  sim->clock.dt_particle = cfl_i;
  double dta = 0.25 * sqrt(acc_min);
  if (dta < dt) {
    dt = dta;
    sim->clock.dt_limit = CSPH_DT_ACCEL;
    sim->clock.dt_particle = acc_i;
  }
  if (sim->terms & CSPH_T_VISC) {
    const csph_minloc vis = viscous_time(sim);
    if (CSPH_DT_VISC_C * vis.value < dt) {
      dt = CSPH_DT_VISC_C * vis.value;
      sim->clock.dt_limit = CSPH_DT_VISC;
      sim->clock.dt_particle = vis.where;
    }
  }
  if (sim->clock.dt_prev > 0.0 && sim->cfg.dt_growth * sim->clock.dt_prev < dt) {
    dt = sim->cfg.dt_growth * sim->clock.dt_prev;
    sim->clock.dt_limit = CSPH_DT_GROWTH;
    sim->clock.dt_particle = -1;
  }
  if (dt_max > 0.0 && dt_max < dt) {
    dt = dt_max;
    sim->clock.dt_limit = CSPH_DT_USER;
    sim->clock.dt_particle = -1;
  }
  sim->clock.dt_prev = dt; /* growth refers to the unshortened step: output times do not slow the run */
  double rem = t_end - sim->clock.t;
  if (rem <= dt) {
    dt = rem;
    sim->clock.dt_limit = CSPH_DT_END;
  } else if (rem < 2.0 * dt) {
    dt = 0.5 * rem; /* two equal steps instead of one full and one sliver */
    sim->clock.dt_limit = CSPH_DT_END;
  }
  return dt;
}

/* One step. The guards look at a rank's own particles; their status is agreed over the ranks
 * (csph_comm_agree) before the next exchange, so that a guard tripped on one rank stops every rank
 * at the same point with its message, and the state left is the same as on one rank. */
static int one_step(csph_sim *sim, double t_end, double dt_max) {
  CSPH_CALL(csph_neighbors_refresh(sim, 1, sim->clock.dt_prev * sim->cfg.dt_growth));
  CSPH_CALL(csph_comm_agree(sim, csph_rhs(sim)));
  /* prescribed particles: their rates discarded, the power of their pairs kept (prescribed.c) */
  const int prescribed = csph_prescribed_any(sim);
  const double power0 = prescribed ? csph_prescribed_rates(sim) : 0.0;
  double work = 0.0;
  double saved_dt_prev = sim->clock.dt_prev;
  double dt = choose_dt(sim, t_end, dt_max);
  if (!(dt > 0.0) || dt < sim->cfg.dt_min) {
    sim->clock.dt_prev = saved_dt_prev;
    int64_t i = sim->clock.dt_particle;
    return csph_error(sim->ctx, CSPH_ERR_PHYSICS,
                      "step %lld, t = %.9g: time step %.3g is below the floor dt_min = %.3g (limited by %s, particle %lld)",
                      (long long)sim->clock.step, sim->clock.t, dt, sim->cfg.dt_min,
                      sim->clock.dt_limit == CSPH_DT_CFL     ? "the CFL condition"
                      : sim->clock.dt_limit == CSPH_DT_VISC ? "the viscous condition"
                                                            : "the acceleration condition",
                      (long long)i);
  }
  const int strength = (sim->terms & CSPH_T_STRENGTH) != 0;
  if (sim->cfg.integrator == CSPH_INT_RK2) {
    copy_state(sim, 1);
    euler_stage(sim, dt, 0);
    if (strength) csph_strength_return(sim);
    csph_boundary_reflect(sim);
    int rc = csph_comm_agree(sim, update_state(sim, "RK2 predictor"));
    if (rc == CSPH_OK) rc = csph_neighbors_refresh(sim, 0, 0.0);
    if (rc == CSPH_OK) rc = csph_comm_agree(sim, csph_rhs(sim));
    if (rc == CSPH_OK && prescribed) work = 0.5 * dt * (power0 + csph_prescribed_rates(sim)); /* as rk2_average */
    if (rc != CSPH_OK) {
      copy_state(sim, 0); /* back to the last good step */
      int64_t low;
      derive_state(sim, &low);
      sim->clock.dt_prev = saved_dt_prev;
      return rc;
    }
    rk2_average(sim, dt);
  } else {
    euler_stage(sim, dt, 1);
    work = dt * power0;
  }
  if (strength) csph_strength_return(sim);
  csph_boundary_reflect(sim);
  CSPH_CALL(csph_comm_agree(sim, update_state(sim, "state update")));
  sim->clock.t = sim->clock.dt_limit == CSPH_DT_END && dt == t_end - sim->clock.t ? t_end : sim->clock.t + dt;
  sim->clock.dt_last = dt;
  sim->clock.work += work;
  sim->clock.step++;
  return CSPH_OK;
}

int csph_sim_advance(csph_sim *sim, double t_end, int64_t max_steps, double dt_max) {
  CSPH_CHECK_HANDLE(sim);
  csph_clear_error(sim->ctx);
  if (!sim->initialized) return csph_error(sim->ctx, CSPH_ERR_STATE, "call csph_sim_init (or resume) before advancing");
  if (!isfinite(t_end)) return csph_error(sim->ctx, CSPH_ERR_ARG, "t_end = %g is not finite", t_end);
  if (!(dt_max >= 0.0)) return csph_error(sim->ctx, CSPH_ERR_ARG, "dt_max = %g must be >= 0", dt_max);
  int64_t written = sim->written && sim->clock.t < t_end; /* fields were handed out for writing: check them first */
  csph_comm_reduce_i64(sim, &written, 1, CSPH_COMM_MAX);   /* on any rank: every rank checks its own */
  if (written) {
    CSPH_CALL(csph_comm_agree(sim, sim->written ? csph_apply_writes(sim) : CSPH_OK));
    /* a written h (h_mode constant) must still fit the periodic box: over all ranks */
    if (sim->cfg.h_mode == CSPH_H_CONSTANT) CSPH_CALL(csph_check_periodic_extent(sim));
    sim->written = 0;
  }
  for (int64_t taken = 0; sim->clock.t < t_end && (max_steps <= 0 || taken < max_steps); ++taken)
    CSPH_CALL(one_step(sim, t_end, dt_max));
  return CSPH_OK;
}

/* The sums of csph_sim_stats are taken over this many fixed blocks of particles and the block
 * sums added in block order: the same bits on any thread count; then over ranks (comm.h). */
enum { STATS_BLOCKS = 256, STATS_SUMS = 7 };

int csph_sim_stats(csph_sim *sim, csph_stats *s) {
  CSPH_CHECK_HANDLE(sim);
  if (!s) return csph_error(sim->ctx, CSPH_ERR_ARG, "csph_sim_stats: NULL stats");
  memset(s, 0, sizeof(*s));
  s->t = sim->clock.t;
  s->step = sim->clock.step;
  s->dt = sim->clock.dt_last;
  s->dt_limit = sim->clock.dt_limit;
  s->dt_particle = sim->clock.dt_particle;
  s->rebuilds = sim->clock.rebuilds;
  s->ghosts = sim->ng;
  s->work = sim->clock.work;
  if (!sim->initialized) return CSPH_OK;
  int64_t counts[2] = {sim->lists_stale ? 0 : sim->nb_start[sim->n], sim->ng}; /* no lists since an add or remove */
  csph_comm_reduce_i64(sim, counts, 2, CSPH_COMM_SUM);
  s->pairs = counts[0];
  s->ghosts = counts[1];
  const int64_t n = sim->n, st = sim->stride, per_block = (n + STATS_BLOCKS - 1) / STATS_BLOCKS;
  const int dim = sim->dim;
  const double *x = CSPH_R(sim, X), *v = CSPH_R(sim, V), *m = CSPH_R(sim, M), *E = CSPH_R(sim, E_TOT);
  const double *g = sim->cfg.gravity;
  const int prescribed = csph_prescribed_any(sim); /* they are boundaries, not the body */
  double part[STATS_BLOCKS][STATS_SUMS]; /* mass, energy, kinetic, potential, momentum */
#pragma omp parallel for schedule(static) num_threads(csph_team(sim->ctx, n))
  for (int b = 0; b < STATS_BLOCKS; ++b) {
    double sum[STATS_SUMS] = {0, 0, 0, 0, 0, 0, 0};
    const int64_t end = (b + 1) * per_block < n ? (b + 1) * per_block : n;
    for (int64_t i = b * per_block; i < end; ++i) {
      if (prescribed && csph_prescribed(sim, i)) continue;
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
  double total[STATS_SUMS] = {0, 0, 0, 0, 0, 0, 0};
  for (int b = 0; b < STATS_BLOCKS; ++b)
    for (int k = 0; k < STATS_SUMS; ++k) total[k] += part[b][k];
  csph_comm_reduce(sim, total, STATS_SUMS, CSPH_COMM_SUM);
  s->mass = total[0];
  s->energy = total[1];
  s->kinetic = total[2];
  s->potential = total[3];
  for (int k = 0; k < 3; ++k) s->momentum[k] = total[4 + k];
  return CSPH_OK;
}
