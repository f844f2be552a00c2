/* The settings and material parameters by name (csph_param_*, csph_config_set/get/check,
 * csph_material_set/get/check) and the EOS on arrays (csph_material_eval): the tables cover the
 * structs, their choice names are the header's enum values, their defaults are the documented
 * ones, the checks name the member at fault, and the EOS of csph_material_eval is the one
 * csph_sim_init applies. */
#include <math.h>

#include "errors.h"
#include "scenes.h"

/* The row of a table with that name, or -1. */
static int row_of(int table, const char *name) {
  csph_param_info info;
  for (int r = 0; r < csph_param_count(table); ++r)
    if (csph_param_describe(table, r, &info) == CSPH_OK && !strcmp(info.name, name)) return r;
  return -1;
}

/* Every member but the geometry is a row: the rows' bytes fill the struct up to its padding. */
static void tables_cover_the_structs(void) {
  const int tables[2] = {CSPH_PARAMS_CONFIG, CSPH_PARAMS_MATERIAL};
  const size_t sizes[2] = {sizeof(csph_config), sizeof(csph_material)};
  const size_t outside[2] = {sizeof(int), 0}; /* csph_config.geometry */
  for (int t = 0; t < 2; ++t) {
    size_t bytes = outside[t];
    csph_param_info info, other;
    CHECK(csph_param_count(tables[t]) > 0);
    for (int r = 0; r < csph_param_count(tables[t]); ++r) {
      CHECK(csph_param_describe(tables[t], r, &info) == CSPH_OK);
      CHECK(info.doc && info.doc[0] && info.rule[0]);
      CHECK(info.ncomp == 1 || (t == 0 && info.ncomp == 3));
      bytes += (size_t)info.ncomp * (info.kind == CSPH_PARAM_CHOICE ? sizeof(int) : sizeof(double));
      for (int q = 0; q < r; ++q) {
        CHECK(csph_param_describe(tables[t], q, &other) == CSPH_OK);
        CHECK(strcmp(info.name, other.name) != 0);
      }
    }
    CHECK(bytes <= sizes[t] && sizes[t] - bytes < sizeof(double));
  }
  csph_param_info info;
  CHECK(csph_param_count(7) == CSPH_ERR_ARG);
  CHECK(csph_param_describe(CSPH_PARAMS_CONFIG, -1, &info) == CSPH_ERR_ARG);
  CHECK(csph_param_describe(CSPH_PARAMS_CONFIG, csph_param_count(CSPH_PARAMS_CONFIG), &info) == CSPH_ERR_ARG);
  CHECK(csph_param_describe(CSPH_PARAMS_CONFIG, 0, NULL) == CSPH_ERR_ARG);
  CHECK(csph_param_choice(CSPH_PARAMS_CONFIG, row_of(CSPH_PARAMS_CONFIG, "k_h"), 0) == NULL);
  CHECK(csph_param_choice(CSPH_PARAMS_CONFIG, row_of(CSPH_PARAMS_CONFIG, "kernel"), 2) == NULL);
}

/* A choice by name lands on the header's enum value, and get returns that value. */
static void choices_are_the_enum_values(csph_ctx *ctx) {
  const struct {
    const char *name, *choice;
    int value;
  } cases[] = {
      {"kernel", "cubic", CSPH_KERNEL_CUBIC},        {"kernel", "wendland", CSPH_KERNEL_WENDLAND_C2},
      {"integrator", "euler", CSPH_INT_EULER},       {"integrator", "rk2", CSPH_INT_RK2},
      {"reconstruction", "none", CSPH_RECON_NONE},   {"reconstruction", "muscl", CSPH_RECON_MUSCL},
      {"limiter", "minmod", CSPH_LIM_MINMOD},        {"limiter", "vanleer", CSPH_LIM_VANLEER},
      {"limiter", "vanleer-shock", CSPH_LIM_VANLEER_SHOCK},
      {"correction", "none", CSPH_CORR_NONE},        {"correction", "tkc", CSPH_CORR_TKC},
      {"h_mode", "evolve", CSPH_H_EVOLVE},           {"h_mode", "constant", CSPH_H_CONSTANT},
      {"interfaces", "bonded", CSPH_INTERFACE_BONDED}, {"interfaces", "open", CSPH_INTERFACE_OPEN},
      {"bc_lo[0]", "free", CSPH_BC_FREE},            {"bc_lo[1]", "symmetry", CSPH_BC_SYMMETRY},
      {"bc_hi[2]", "periodic", CSPH_BC_PERIODIC},    {"bc_hi[0]", "rigid", CSPH_BC_RIGID},
  };
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i) {
    csph_config cfg;
    double got = -1.0;
    OK(ctx, csph_config_default(&cfg, 3));
    OK(ctx, csph_config_set_choice(ctx, &cfg, cases[i].name, cases[i].choice));
    OK(ctx, csph_config_get(ctx, &cfg, cases[i].name, &got));
    CHECK(got == cases[i].value);
    char base[32];
    snprintf(base, sizeof(base), "%.*s", (int)strcspn(cases[i].name, "["), cases[i].name);
    CHECK(!strcmp(csph_param_choice(CSPH_PARAMS_CONFIG, row_of(CSPH_PARAMS_CONFIG, base), cases[i].value),
                  cases[i].choice));
  }
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 2));
  OK(ctx, csph_config_set_choice(ctx, &cfg, "bc_lo[0]", "wall")); /* the old name of the symmetry plane */
  CHECK(cfg.bc_lo[0] == CSPH_BC_SYMMETRY && CSPH_BC_WALL == CSPH_BC_SYMMETRY);
  OK(ctx, csph_config_set_choice(ctx, &cfg, "bc_hi[1]", "periodic"));
  OK(ctx, csph_config_set(ctx, &cfg, "gravity[1]", -9.81));
  OK(ctx, csph_config_set(ctx, &cfg, "limiter", CSPH_LIM_MINMOD));
  CHECK(cfg.bc_hi[1] == CSPH_BC_PERIODIC && cfg.bc_hi[0] == CSPH_BC_FREE && cfg.gravity[1] == -9.81);
  CHECK(cfg.limiter == CSPH_LIM_MINMOD);
  const char *eos[] = {"ideal", "stiffened", "mie_gruneisen", "linear"};
  const int eos_values[] = {CSPH_EOS_IDEAL, CSPH_EOS_STIFFENED, CSPH_EOS_MIE_GRUNEISEN, CSPH_EOS_LINEAR};
  for (int k = 0; k < 4; ++k) {
    csph_material mat;
    csph_material_default(&mat);
    OK(ctx, csph_material_set_choice(ctx, &mat, "eos", eos[k]));
    CHECK(mat.eos == eos_values[k]);
  }
}

/* csph_config_default and csph_material_default give the values the header documents. */
static void documented_defaults(csph_ctx *ctx) {
  const double skin[3] = {1.0, 0.25, 0.15};
  for (int dim = 1; dim <= 4; ++dim) {
    csph_config cfg;
    double v;
    OK(ctx, csph_config_default(&cfg, dim));
    CHECK(cfg.geometry == dim && cfg.kernel == CSPH_KERNEL_CUBIC && cfg.integrator == CSPH_INT_RK2);
    CHECK(cfg.reconstruction == CSPH_RECON_NONE && cfg.limiter == CSPH_LIM_VANLEER && cfg.correction == CSPH_CORR_NONE);
    CHECK(cfg.h_mode == CSPH_H_EVOLVE && cfg.interfaces == CSPH_INTERFACE_OPEN);
    CHECK(cfg.k_h == 0.0 && cfg.cfl == 0.0 && cfg.dt_growth == 1.1 && cfg.dt_min == 0.0);
    CHECK(cfg.skin == skin[dim == 4 ? 1 : dim - 1]); /* the axisymmetric geometry has the 2D defaults */
    CHECK(cfg.artificial_stress == 0.0 && cfg.conduction == 0.0);
    for (int k = 0; k < 3; ++k) /* r-z: axis 0 starts at the axis, a symmetry boundary */
      CHECK(cfg.bc_lo[k] == (dim == 4 && k == 0 ? CSPH_BC_SYMMETRY : CSPH_BC_FREE) && cfg.bc_hi[k] == CSPH_BC_FREE &&
            cfg.box_lo[k] == 0.0 && cfg.box_hi[k] == 0.0 && cfg.gravity[k] == 0.0);
    OK(ctx, csph_config_get(ctx, &cfg, "dt_growth", &v));
    CHECK(v == 1.1);
    OK(ctx, csph_config_get(ctx, &cfg, "box_hi[2]", &v));
    CHECK(v == 0.0);
  }
  csph_material m;
  OK(ctx, csph_material_default(&m));
  CHECK(m.eos == CSPH_EOS_IDEAL && m.gamma == 1.4 && m.p_inf == 0.0 && m.rho0 == 0.0 && m.c0 == 0.0);
  CHECK(m.s == 0.0 && m.gamma0 == 0.0 && m.p_min == 0.0 && m.cs_floor == 0.0 && m.shear_modulus == 0.0);
  CHECK(m.yield_stress == INFINITY && m.hardening == 0.0);
  OK(ctx, csph_material_check(ctx, &m, NULL));
}

/* Bad names, components and choices are refused with a message, the struct unchanged. */
static void bad_access(csph_ctx *ctx) {
  csph_config cfg, before;
  double v;
  OK(ctx, csph_config_default(&cfg, 1));
  before = cfg;
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "kh", 1.2), CSPH_ERR_NOTFOUND, "unknown setting 'kh'; known: kernel,",
             "k_h", "gravity");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "geometry", 2), CSPH_ERR_NOTFOUND, "unknown setting 'geometry'");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "gravity", 1.0), CSPH_ERR_ARG, "one value per axis", "gravity[2]");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "gravity[3]", 1.0), CSPH_ERR_ARG, "the axes are 0 .. 2");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "gravity[-1]", 1.0), CSPH_ERR_ARG, "the axes are 0 .. 2");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "gravity[x]", 1.0), CSPH_ERR_ARG, "gravity[k]");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "gravity[1]x", 1.0), CSPH_ERR_ARG, "gravity[k]");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "k_h[0]", 1.0), CSPH_ERR_ARG, "'k_h' has no components");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, "kernel", 0.5), CSPH_ERR_ARG, "kernel = 0.5", "whole number");
  EXPECT_ERR(ctx, csph_config_set(ctx, &cfg, NULL, 1.0), CSPH_ERR_ARG, "NULL setting name");
  EXPECT_ERR(ctx, csph_config_set(ctx, NULL, "k_h", 1.0), CSPH_ERR_ARG, "NULL config");
  EXPECT_ERR(ctx, csph_config_set_choice(ctx, &cfg, "kernel", "gauss"), CSPH_ERR_ARG,
             "kernel = 'gauss' must be one of 'cubic', 'wendland'");
  EXPECT_ERR(ctx, csph_config_set_choice(ctx, &cfg, "kernel", NULL), CSPH_ERR_ARG, "kernel = '(null)'");
  EXPECT_ERR(ctx, csph_config_set_choice(ctx, &cfg, "k_h", "cubic"), CSPH_ERR_ARG, "'k_h' is a number, not a choice");
  EXPECT_ERR(ctx, csph_config_get(ctx, &cfg, "k_h", NULL), CSPH_ERR_ARG, "NULL value");
  EXPECT_ERR(ctx, csph_config_get(ctx, &cfg, "dt", &v), CSPH_ERR_NOTFOUND, "unknown setting 'dt'");
  EXPECT_ERR(ctx, csph_config_check(ctx, NULL, NULL), CSPH_ERR_ARG, "NULL config");
  CHECK(!memcmp(&cfg, &before, sizeof(cfg)));
  csph_material m;
  csph_material_default(&m);
  EXPECT_ERR(ctx, csph_material_set(ctx, &m, "gama", 1.3), CSPH_ERR_NOTFOUND,
             "unknown material parameter 'gama'; known: eos, motion, gamma,");
  EXPECT_ERR(ctx, csph_material_set_choice(ctx, &m, "eos", "vdw"), CSPH_ERR_ARG,
             "eos = 'vdw' must be one of 'ideal', 'stiffened', 'mie_gruneisen', 'linear'");
  EXPECT_ERR(ctx, csph_material_get(ctx, NULL, "gamma", &v), CSPH_ERR_ARG, "NULL material");
  EXPECT_ERR(ctx, csph_material_check(ctx, NULL, NULL), CSPH_ERR_ARG, "NULL material");
  CHECK(csph_material_set(NULL, &m, "gama", 1.3) == CSPH_ERR_NOTFOUND); /* no context: no message */
  OK(ctx, csph_material_get(ctx, &m, "yield_stress", &v));
  CHECK(v == INFINITY);
}

/* The checks name the member at fault and return its row; the rules read as documented. */
static void checks_name_the_member(csph_ctx *ctx) {
  const struct {
    const char *name, *rule;
  } rules[] = {{"kernel", "must be one of 'cubic', 'wendland'"}, {"k_h", "must be in [0.8, 3]"},
               {"cfl", "must be in (0, 1]"},                     {"dt_growth", "must be finite and >= 1"},
               {"gravity", "must be finite"},                    {"box_lo", "must be a number"}};
  csph_param_info info;
  for (size_t i = 0; i < sizeof(rules) / sizeof(rules[0]); ++i) {
    OK(ctx, csph_param_describe(CSPH_PARAMS_CONFIG, row_of(CSPH_PARAMS_CONFIG, rules[i].name), &info));
    CHECK(!strcmp(info.rule, rules[i].rule));
  }
  const struct {
    const char *name, *rule;
    int eos;
  } mrules[] = {{"gamma", "must be in (1, 100]", CSPH_EOS_STIFFENED},
                {"p_min", "must be a number below +inf", CSPH_EOS_LINEAR},
                {"yield_stress", "must be >= 0", CSPH_EOS_MIE_GRUNEISEN},
                {"s", "must be in [0, 100]", CSPH_EOS_MIE_GRUNEISEN}};
  for (size_t i = 0; i < sizeof(mrules) / sizeof(mrules[0]); ++i) {
    OK(ctx, csph_param_describe(CSPH_PARAMS_MATERIAL, row_of(CSPH_PARAMS_MATERIAL, mrules[i].name), &info));
    CHECK(!strcmp(info.rule, mrules[i].rule) && (info.eos_mask >> mrules[i].eos & 1u));
  }
  OK(ctx, csph_param_describe(CSPH_PARAMS_MATERIAL, row_of(CSPH_PARAMS_MATERIAL, "s"), &info));
  CHECK(!(info.eos_mask >> CSPH_EOS_LINEAR & 1u));

  csph_config cfg;
  int param = 99;
  OK(ctx, csph_config_default(&cfg, 2));
  OK(ctx, csph_config_check(ctx, &cfg, &param));
  CHECK(param == -1);
  OK(ctx, csph_config_set(ctx, &cfg, "cfl", 0.0)); /* 0: the integrator's default */
  OK(ctx, csph_config_check(ctx, &cfg, NULL));
  OK(ctx, csph_config_set(ctx, &cfg, "gravity[1]", INFINITY));
  EXPECT_ERR(ctx, csph_config_check(ctx, &cfg, &param), CSPH_ERR_ARG, "gravity[1] = inf must be finite");
  CHECK(param == row_of(CSPH_PARAMS_CONFIG, "gravity"));
  OK(ctx, csph_config_default(&cfg, 2));
  cfg.bc_lo[0] = CSPH_BC_PERIODIC;
  EXPECT_ERR(ctx, csph_config_check(ctx, &cfg, &param), CSPH_ERR_ARG, "axis 0: periodic must be set at both ends");
  CHECK(param == -1);
  /* r-z: its defaults pass; the axis is the lower end of r; r is never periodic; strength is
   * accepted (its hoop rate field exists), heat conduction not yet */
  OK(ctx, csph_config_default(&cfg, CSPH_GEOM_RZ));
  OK(ctx, csph_config_check(ctx, &cfg, &param));
  cfg.bc_lo[0] = CSPH_BC_FREE;
  EXPECT_ERR(ctx, csph_config_check(ctx, &cfg, &param), CSPH_ERR_ARG, "axis 0 (r)", "bc_lo[0] must be symmetry");
  CHECK(param == -1);
  OK(ctx, csph_config_default(&cfg, CSPH_GEOM_RZ));
  cfg.bc_hi[0] = CSPH_BC_PERIODIC;
  EXPECT_ERR(ctx, csph_config_check(ctx, &cfg, &param), CSPH_ERR_ARG, "r cannot be periodic");
  cfg.bc_hi[0] = CSPH_BC_SYMMETRY;
  EXPECT_ERR(ctx, csph_config_check(ctx, &cfg, &param), CSPH_ERR_ARG, "box_hi[0] = 0 must be finite and > 0");
  cfg.box_hi[0] = 1.0;
  OK(ctx, csph_config_check(ctx, &cfg, &param));
  csph_sim *sim = NULL;
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  csph_material solid;
  csph_material_default(&solid);
  solid.eos = CSPH_EOS_STIFFENED;
  solid.p_inf = 1.0;
  solid.shear_modulus = 1.0;
  int mid = -1;
  OK(ctx, csph_sim_add_material(sim, &solid, &mid));
  OK(ctx, csph_sim_resize(sim, 4));
  CHECK(test_field(ctx, sim, "hoop_rate", NULL) != NULL && test_field(ctx, sim, "S", NULL) != NULL);
  csph_sim_destroy(&sim);
  cfg.conduction = 0.5; /* heat conduction and viscosity are solved in r-z (the ring weights) */
  OK(ctx, csph_sim_create(ctx, &cfg, &sim));
  csph_material viscous;
  csph_material_default(&viscous);
  viscous.viscosity = 0.01;
  OK(ctx, csph_sim_add_material(sim, &viscous, &mid));
  OK(ctx, csph_sim_resize(sim, 4));
  CHECK(test_field(ctx, sim, "hoop_v", NULL) != NULL); /* the viscous hoop rate, only with viscosity */
  csph_sim_destroy(&sim);

  csph_material m;
  csph_material_default(&m);
  m.gamma = 1.0;
  EXPECT_ERR(ctx, csph_material_check(ctx, &m, &param), CSPH_ERR_ARG, "gamma = 1 must be in (1, 100]");
  CHECK(param == row_of(CSPH_PARAMS_MATERIAL, "gamma"));
  m.gamma = 1e300; /* accepted once; the run then never ended */
  EXPECT_ERR(ctx, csph_material_check(ctx, &m, &param), CSPH_ERR_ARG, "gamma = 1e+300 must be in (1, 100]");
  m.gamma = 1.4;
  m.p_inf = 2.0;
  EXPECT_ERR(ctx, csph_material_check(ctx, &m, &param), CSPH_ERR_ARG, "an ideal gas has p_inf = 0 (got 2)");
  CHECK(param == -1);
  m.eos = 9;
  EXPECT_ERR(ctx, csph_material_check(ctx, &m, &param), CSPH_ERR_ARG, "eos = 9 must be one of");
  CHECK(param == row_of(CSPH_PARAMS_MATERIAL, "eos"));
  /* a parameter the eos does not use is not checked: gamma of a Mie-Grueneisen solid */
  csph_material_default(&m);
  OK(ctx, csph_material_set_choice(ctx, &m, "eos", "mie_gruneisen"));
  EXPECT_ERR(ctx, csph_material_check(ctx, &m, &param), CSPH_ERR_ARG, "rho0 = 0 must be finite and > 0");
  CHECK(param == row_of(CSPH_PARAMS_MATERIAL, "rho0"));
  m.rho0 = 8930.0, m.c0 = 3940.0, m.s = 1.49, m.gamma0 = 2.0, m.gamma = 0.5, m.p_min = -INFINITY;
  OK(ctx, csph_material_check(ctx, &m, &param));
  CHECK(param == -1);
}

/* csph_material_eval: the EOS of init on arrays, its checks, and its index of the bad state. */
static void eval_on_arrays(csph_ctx *ctx) {
  csph_material gas;
  csph_material_default(&gas);
  const double rho[4] = {1.0, 2.0, 0.5, 4.0}, e[4] = {2.5, 1.0, 3.0, 0.25};
  double p[4], e2[4], cs[4], one;
  int64_t bad = 7;
  OK(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, 4, rho, e, p, &bad));
  CHECK(bad == -1);
  OK(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_ENERGY, 4, rho, p, e2, NULL));
  OK(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_SOUND_SPEED, 4, rho, e, cs, NULL));
  for (int i = 0; i < 4; ++i) {
    /* (gamma - 1) rho e and its inverse, rounded once or twice: a few ulp */
    CHECK(fabs(p[i] - 0.4 * rho[i] * e[i]) <= 4e-16 * p[i]);
    CHECK(fabs(e2[i] - e[i]) <= 4e-16 * e[i]);
    CHECK(fabs(cs[i] - sqrt(1.4 * p[i] / rho[i])) <= 4e-16 * cs[i]);
    OK(ctx, csph_material_pressure(&gas, rho[i], e[i], &one)); /* the one-state function is the same */
    CHECK(one == p[i]);
  }
  OK(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, 0, NULL, NULL, NULL, &bad));

  const double rho_bad[3] = {1.0, 1.0, -1.0}, p_bad[3] = {1.0, -0.5, 1.0}, e_nan[2] = {1.0, NAN};
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, 3, rho_bad, e, p, &bad), CSPH_ERR_INPUT,
             "field 'rho' = -1 must be positive and finite");
  CHECK(bad == 2);
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_ENERGY, 3, rho, p_bad, e2, &bad), CSPH_ERR_INPUT,
             "field 'p' = -0.5 is below the range of its material's EOS (p >= max(-p_inf, p_min))");
  CHECK(bad == 1);
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_SOUND_SPEED, 2, rho, e_nan, cs, &bad), CSPH_ERR_INPUT,
             "field 'e' = nan is not finite");
  CHECK(bad == 1);
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, 3, 1, rho, e, p, &bad), CSPH_ERR_ARG, "quantity 3");
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, -1, rho, e, p, &bad), CSPH_ERR_ARG, "n = -1");
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, 1, NULL, e, p, &bad), CSPH_ERR_ARG, "NULL");
  gas.gamma = 0.9;
  EXPECT_ERR(ctx, csph_material_eval(ctx, &gas, CSPH_EVAL_PRESSURE, 1, rho, e, p, &bad), CSPH_ERR_ARG, "gamma = 0.9");
  CHECK(bad == -1);
}

/* csph_material_eval is bit for bit the EOS of csph_sim_init: e from the given p, then p and c_s. */
static void eval_is_the_init_eos(csph_ctx *ctx) {
  enum { N = 64 };
  csph_material mats[2];
  csph_material_default(&mats[0]);
  mats[0].eos = CSPH_EOS_STIFFENED, mats[0].gamma = 4.4, mats[0].p_inf = 0.3, mats[0].p_min = -INFINITY;
  csph_material_default(&mats[1]);
  mats[1].eos = CSPH_EOS_MIE_GRUNEISEN, mats[1].rho0 = 0.9, mats[1].c0 = 1.3, mats[1].s = 1.5;
  mats[1].gamma0 = 2.0, mats[1].p_min = -INFINITY, mats[1].cs_floor = 1e-6;
  uint64_t seed = 5;
  for (int k = 0; k < 2; ++k) {
    csph_config cfg;
    OK(ctx, csph_config_default(&cfg, 1));
    csph_sim *sim = test_sim_of(ctx, &cfg, &mats[k]);
    OK(ctx, csph_sim_resize(sim, N));
    double *x = test_field(ctx, sim, "x", NULL), *m = test_field(ctx, sim, "m", NULL);
    double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
    double rho_in[N], p_in[N], e_want[N], p_want[N], cs_want[N];
    for (int i = 0; i < N; ++i) {
      x[i] = (i + 0.5) / N;
      rho[i] = rho_in[i] = 0.8 + 0.4 * test_rand(&seed);
      p[i] = p_in[i] = 0.5 + test_rand(&seed);
      m[i] = rho[i] / N;
    }
    OK(ctx, csph_sim_init(sim, CSPH_INIT_FROM_PRESSURE));
    OK(ctx, csph_material_eval(ctx, &mats[k], CSPH_EVAL_ENERGY, N, rho_in, p_in, e_want, NULL));
    OK(ctx, csph_material_eval(ctx, &mats[k], CSPH_EVAL_PRESSURE, N, rho_in, e_want, p_want, NULL));
    OK(ctx, csph_material_eval(ctx, &mats[k], CSPH_EVAL_SOUND_SPEED, N, rho_in, e_want, cs_want, NULL));
    const int64_t *id = test_field(ctx, sim, "id", NULL); /* init may reorder the particles */
    const double *e = test_field(ctx, sim, "e", NULL), *cs = test_field(ctx, sim, "cs", NULL);
    p = test_field(ctx, sim, "p", NULL);
    int same = 1;
    for (int i = 0; i < N; ++i) same &= e[i] == e_want[id[i]] && p[i] == p_want[id[i]] && cs[i] == cs_want[id[i]];
    CHECK(same);
    csph_sim_destroy(&sim);
  }
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  tables_cover_the_structs();
  choices_are_the_enum_values(ctx);
  documented_defaults(ctx);
  bad_access(ctx);
  checks_name_the_member(ctx);
  eval_on_arrays(ctx);
  eval_is_the_init_eos(ctx);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
