/* Bad particle data at csph_sim_init, bad materials and bad settings: each is rejected with
 * CSPH_ERR_INPUT or CSPH_ERR_ARG (CSPH_ERR_UNSUPPORTED for the geometry) and a message that
 * names the particle index, the field (with its component) and the value. */
#include <math.h>

#include "errors.h"
#include "scenes.h"

enum { WALLS = 0, PERIODIC = 1, FROM_E = 2, GIVE_H = 4, FREE = 8 };

/* N^dim gas particles on the cell centres of [0, 1]^dim (walls, periodic or free on every axis),
 * rho = 1, p = 1 (or e = 2.5), h = 0 (derived) or 1.5 dx; not initialised. */
static csph_sim *base_sim(csph_ctx *ctx, int dim, int flags, int N) {
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, dim));
  for (int k = 0; k < dim; ++k) {
    cfg.bc_lo[k] = cfg.bc_hi[k] = (flags & PERIODIC) ? CSPH_BC_PERIODIC : (flags & FREE) ? CSPH_BC_FREE : CSPH_BC_WALL;
    cfg.box_hi[k] = 1.0;
  }
  csph_sim *sim = test_sim_of(ctx, &cfg, NULL);
  int64_t total = 1, st;
  for (int k = 0; k < dim; ++k) total *= N;
  OK(ctx, csph_sim_resize(sim, total));
  double *x = test_field(ctx, sim, "x", &st), *m = test_field(ctx, sim, "m", NULL);
  double *rho = test_field(ctx, sim, "rho", NULL), *p = test_field(ctx, sim, "p", NULL);
  double *e = test_field(ctx, sim, "e", NULL), *h = test_field(ctx, sim, "h", NULL);
  for (int64_t i = 0; i < total; ++i) {
    int64_t c = i;
    for (int k = 0; k < dim; ++k, c /= N) x[k * st + i] = ((double)(c % N) + 0.5) / N;
    m[i] = pow(1.0 / N, dim);
    rho[i] = 1.0;
    p[i] = 1.0;
    e[i] = 2.5;
    h[i] = (flags & GIVE_H) ? 1.5 / N : 0.0;
  }
  return sim;
}

static int init_of(csph_sim *sim, int flags) {
  return csph_sim_init(sim, (flags & FROM_E) ? CSPH_INIT_FROM_ENERGY : CSPH_INIT_FROM_PRESSURE);
}

/* ---------------------------------------------------------------- one bad value */
typedef struct {
  int dim, flags;
  const char *field;
  int comp, index;
  double value;
  const char *rule;
} bad_value;

static const bad_value bad_values[] = {
    {1, WALLS, "x", 0, 3, NAN, "is not finite"},
    {1, WALLS, "x", 0, 3, INFINITY, "is not finite"},
    {1, WALLS, "x", 0, 3, -INFINITY, "is not finite"},
    {1, WALLS, "v", 0, 2, NAN, "is not finite"},
    {1, WALLS, "v", 0, 2, -INFINITY, "is not finite"},
    {1, WALLS, "m", -1, 5, 0.0, "must be positive and finite"},
    {1, WALLS, "m", -1, 5, -1.0, "must be positive and finite"},
    {1, WALLS, "m", -1, 5, NAN, "must be positive and finite"},
    {1, WALLS, "m", -1, 5, INFINITY, "must be positive and finite"},
    {1, WALLS, "rho", -1, 1, 0.0, "must be positive and finite"},
    {1, WALLS, "rho", -1, 1, -2.0, "must be positive and finite"},
    {1, WALLS, "rho", -1, 1, NAN, "must be positive and finite"},
    {1, WALLS, "rho", -1, 1, INFINITY, "must be positive and finite"},
    {1, WALLS | GIVE_H, "h", -1, 4, 0.0, "must be positive and finite"},
    {1, WALLS | GIVE_H, "h", -1, 4, -0.1, "must be positive and finite"},
    {1, WALLS | GIVE_H, "h", -1, 4, NAN, "must be positive and finite"},
    {1, WALLS | GIVE_H, "h", -1, 4, INFINITY, "must be positive and finite"},
    {1, WALLS, "p", -1, 6, NAN, "is not finite"},
    {1, WALLS, "p", -1, 6, INFINITY, "is not finite"},
    {1, WALLS, "p", -1, 6, -1.0, "is below the range of its material's EOS"},
    {1, WALLS | FROM_E, "e", -1, 0, NAN, "is not finite"},
    {1, WALLS | FROM_E, "e", -1, 0, -INFINITY, "is not finite"},
    {1, WALLS | FROM_E, "e", -1, 0, -1.0, "gives a pressure below the range"},
    {1, WALLS, "x", 0, 0, 0.0, "is not inside the lower wall"}, /* exactly on the wall */
    {1, WALLS, "x", 0, 7, 1.0, "is not inside the upper wall"}, /* exactly on the wall */
    {1, WALLS, "x", 0, 2, -0.25, "is not inside the lower wall"},
    {1, WALLS, "x", 0, 5, 1.5, "is not inside the upper wall"},
    {1, PERIODIC, "x", 0, 7, 1.0, "lies outside the periodic box"},
    {1, PERIODIC, "x", 0, 0, -1e-12, "lies outside the periodic box"},
    {2, WALLS, "x", 1, 10, NAN, "is not finite"},
    {2, WALLS, "v", 1, 11, INFINITY, "is not finite"},
    {2, WALLS, "x", 1, 12, 0.0, "is not inside the lower wall"},
    {2, PERIODIC, "x", 1, 13, 1.0, "lies outside the periodic box"},
    {3, WALLS, "x", 2, 20, 1.0, "is not inside the upper wall"},
    {3, WALLS, "v", 2, 21, NAN, "is not finite"},
    {3, PERIODIC, "x", 2, 22, -0.5, "lies outside the periodic box"},
    /* tiny and huge values: named at their particle, not at a neighbour whose rates they made NaN */
    {1, WALLS | GIVE_H, "h", -1, 4, 1e-300, "is outside [1.49e-154, 6.7e+153]"},
    {3, WALLS | GIVE_H, "h", -1, 4, 1e-60, "(h^4 = 1e-240) is outside [1.49e-154"},
    {1, WALLS, "m", -1, 5, 1e-320, "is outside [1.49e-154"},
    {1, WALLS, "rho", -1, 1, 1e-320, "is outside [1.49e-154"},
    {1, WALLS, "p", -1, 6, 1e300, "is above 6.7e+153"},
    {1, WALLS | FROM_E, "e", -1, 0, 1e200, "is above 6.7e+153"},
    {2, WALLS, "v", 1, 11, -1e160, "is above 6.7e+153"},
};

static void check_bad_value(csph_ctx *ctx, const bad_value *c) {
  csph_sim *sim = base_sim(ctx, c->dim, c->flags, 8);
  int64_t st;
  double *f = test_field(ctx, sim, c->field, &st);
  f[(c->comp < 0 ? 0 : c->comp) * st + c->index] = c->value;
  char who[32], what[32], value[40];
  snprintf(who, sizeof(who), "particle %d: ", c->index);
  if (c->comp >= 0) snprintf(what, sizeof(what), "field '%s'[%d] = ", c->field, c->comp);
  else snprintf(what, sizeof(what), "field '%s' = ", c->field);
  snprintf(value, sizeof(value), "= %.17g ", c->value);
  printf("%dD %s, %s%s of particle %d set to %.17g:\n", c->dim, (c->flags & PERIODIC) ? "periodic" : "walls",
         c->field, c->comp >= 0 ? (const char *[]){"[0]", "[1]", "[2]"}[c->comp] : "", c->index, c->value);
  EXPECT_ERR(ctx, init_of(sim, c->flags), CSPH_ERR_INPUT, who, what, value, c->rule);
  csph_sim_destroy(&sim);
}

/* ---------------------------------------------------------------- fields written after init */
static void check_written_fields(csph_ctx *ctx) {
  int64_t st;
  /* a bad value written through csph_sim_field is named at the next advance, which takes no step */
  const struct {
    const char *field;
    int comp;
    double value;
    const char *words;
  } cases[] = {{"mat", -1, -1000000, "particle 3: field 'mat' = -1000000 is not a registered material"},
               {"mat", -1, 1, "particle 3: field 'mat' = 1 is not a registered material (1 exist)"},
               {"e", -1, NAN, "particle 3: field 'e' = nan is not finite"},
               {"m", -1, 0.0, "particle 3: field 'm' = 0 must be positive"},
               {"x", 0, 1.5, "particle 3: field 'x'[0] = 1.5 is above the upper wall"},
               {"v", 0, INFINITY, "particle 3: field 'v'[0] = inf is not finite"}};
  for (size_t c = 0; c < sizeof(cases) / sizeof(cases[0]); ++c) {
    csph_sim *sim = base_sim(ctx, 1, WALLS, 8);
    OK(ctx, init_of(sim, WALLS));
    const int64_t *id = test_field(ctx, sim, "id", NULL);
    int64_t i = 0;
    while (id[i] != 3) ++i;
    void *f = test_field(ctx, sim, cases[c].field, &st);
    if (!strcmp(cases[c].field, "mat")) ((int32_t *)f)[i] = (int32_t)cases[c].value;
    else ((double *)f)[(cases[c].comp < 0 ? 0 : cases[c].comp) * st + i] = cases[c].value;
    printf("%s of particle 3 written after init:\n", cases[c].field);
    EXPECT_ERR(ctx, csph_sim_advance(sim, 1.0, 1, 0.0), CSPH_ERR_INPUT, cases[c].words);
    csph_clock clock;
    OK(ctx, csph_sim_get_clock(sim, &clock));
    CHECK(clock.step == 0);
    csph_sim_destroy(&sim);
  }
  /* which fields are writable: the inputs before init; after it not the derived density and
   * pressure, nor the ids; h only with h_mode constant */
  csph_sim *sim = base_sim(ctx, 1, WALLS, 8);
  const char *names[] = {"x", "v", "m", "e", "mat", "rho", "p", "id", "h", "E", "cs"};
  const int before[] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0}, after[] = {1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    if (pass) OK(ctx, init_of(sim, WALLS));
    for (size_t k = 0; k < sizeof(names) / sizeof(names[0]); ++k) {
      int f;
      csph_field_info info;
      OK(ctx, csph_field_lookup(sim, names[k], &f));
      OK(ctx, csph_sim_field_info(sim, f, &info));
      CHECK(info.writable == (pass ? after : before)[k]);
    }
  }
  csph_sim_destroy(&sim);
}

/* ---------------------------------------------------------------- scenes wrong as a whole */
static void check_bad_scenes(csph_ctx *ctx) {
  int64_t st;
  /* a particle so far out that doubles there do not resolve its smoothing length (at 1e18 it was
   * "out of memory for neighbour lists (2.6e15 entries)" for 8 particles) */
  {
    csph_sim *sim = base_sim(ctx, 1, FREE, 8);
    double *x = test_field(ctx, sim, "x", &st);
    x[5] = 1e18;
    EXPECT_ERR(ctx, init_of(sim, FREE), CSPH_ERR_INPUT, "particle 5: field 'x'[0] = 1e+18 is too far out",
               "smoothing length h = 0.18125", "2^32 h");
    csph_sim_destroy(&sim);
  }
  /* unknown material ids */
  const int ids[2] = {1, -1};
  for (int k = 0; k < 2; ++k) {
    csph_sim *sim = base_sim(ctx, 1, WALLS, 8);
    int32_t *mat = test_field(ctx, sim, "mat", NULL);
    mat[4] = ids[k];
    char value[48];
    snprintf(value, sizeof(value), "field 'mat' = %d is not a registered material", ids[k]);
    EXPECT_ERR(ctx, init_of(sim, WALLS), CSPH_ERR_INPUT, "particle 4: ", value, "(1 exist)");
    csph_sim_destroy(&sim);
  }
  /* exactly overlapping particles, 1D and 2D (particles 2 and 3 at the same place) */
  for (int dim = 1; dim <= 2; ++dim) {
    csph_sim *sim = base_sim(ctx, dim, WALLS, 8);
    double *x = test_field(ctx, sim, "x", &st);
    for (int k = 0; k < dim; ++k) x[k * st + 3] = x[k * st + 2];
    char where[48];
    snprintf(where, sizeof(where), "x[0] = %.17g", x[2]);
    EXPECT_ERR(ctx, init_of(sim, WALLS), CSPH_ERR_INPUT, "particles ", "2", "3", "overlap exactly", where);
    csph_sim_destroy(&sim);
  }
  /* a periodic box shorter than twice the reach of the kernel */
  {
    csph_sim *sim = base_sim(ctx, 1, PERIODIC | GIVE_H, 8);
    double *h = test_field(ctx, sim, "h", NULL);
    for (int i = 0; i < 8; ++i) h[i] = 0.25;
    EXPECT_ERR(ctx, init_of(sim, PERIODIC), CSPH_ERR_INPUT, "axis 0", "periodic box length 1",
               "shorter than twice the interaction reach", "h_max = 0.25");
    csph_sim_destroy(&sim);
  }
  /* no sound speed anywhere (p = 0 ideal gas, automatic floor) */
  {
    csph_sim *sim = base_sim(ctx, 1, WALLS, 8);
    double *p = test_field(ctx, sim, "p", NULL);
    for (int i = 0; i < 8; ++i) p[i] = 0.0;
    EXPECT_ERR(ctx, init_of(sim, WALLS), CSPH_ERR_INPUT, "material 0", "sound speed is zero", "cs_floor");
    csph_sim_destroy(&sim);
  }
  /* a valid particle exactly at the lower edge of a periodic box (x = box_lo = 0 is inside
   * [lo, hi)); the overlap check compares it with ghosts whose positions are not yet set */
  for (int dim = 1; dim <= 2; ++dim) {
    csph_sim *sim = base_sim(ctx, dim, PERIODIC, 16);
    double *x = test_field(ctx, sim, "x", &st);
    for (int k = 0; k < dim; ++k) x[k * st] = 0.0;
    int rc = init_of(sim, PERIODIC);
    CHECK(rc == CSPH_OK);
    if (rc != CSPH_OK) printf("%17s -> %s\n", "", csph_ctx_last_error(ctx));
    csph_sim_destroy(&sim);
  }
}

/* ---------------------------------------------------------------- materials */
typedef struct {
  int eos;
  const char *name;
  double value;
} bad_material;

/* The material of one bad parameter: the defaults of its eos (valid), then the bad value. */
static void set_material(csph_ctx *ctx, csph_material *m, const bad_material *c) {
  csph_material_default(m);
  m->eos = c->eos;
  if (c->eos == CSPH_EOS_STIFFENED) m->p_inf = 1e8;
  if (c->eos == CSPH_EOS_MIE_GRUNEISEN || c->eos == CSPH_EOS_LINEAR) {
    m->rho0 = 8930.0;
    m->c0 = 3940.0;
    m->s = 1.49;
    m->gamma0 = 2.0;
  }
  OK(ctx, csph_material_set(ctx, m, c->name, c->value));
}

static void check_bad_materials(csph_ctx *ctx) {
  const bad_material cases[] = {
      {CSPH_EOS_IDEAL, "gamma", 1.0},          {CSPH_EOS_IDEAL, "gamma", 0.5},
      {CSPH_EOS_IDEAL, "gamma", NAN},          {CSPH_EOS_IDEAL, "gamma", INFINITY},
      {CSPH_EOS_STIFFENED, "gamma", 1.0},      {CSPH_EOS_STIFFENED, "p_inf", -1.0},
      {CSPH_EOS_STIFFENED, "p_inf", NAN},      {CSPH_EOS_STIFFENED, "p_inf", INFINITY},
      {CSPH_EOS_IDEAL, "p_inf", 1.0},          {CSPH_EOS_IDEAL, "p_min", NAN},
      {CSPH_EOS_IDEAL, "p_min", INFINITY},     {CSPH_EOS_IDEAL, "cs_floor", -1.0},
      {CSPH_EOS_IDEAL, "cs_floor", NAN},       {CSPH_EOS_IDEAL, "cs_floor", INFINITY},
      {CSPH_EOS_MIE_GRUNEISEN, "rho0", 0.0},   {CSPH_EOS_MIE_GRUNEISEN, "c0", -1.0},
      {CSPH_EOS_MIE_GRUNEISEN, "s", -1.0},     {CSPH_EOS_MIE_GRUNEISEN, "gamma0", 0.0},
      {CSPH_EOS_LINEAR, "rho0", NAN},          {CSPH_EOS_LINEAR, "c0", INFINITY},
      {CSPH_EOS_IDEAL, "shear_modulus", -1.0}, {CSPH_EOS_IDEAL, "shear_modulus", NAN},
      {CSPH_EOS_IDEAL, "yield_stress", -1.0},  {CSPH_EOS_IDEAL, "yield_stress", NAN},
      {CSPH_EOS_IDEAL, "hardening", -1.0},     {CSPH_EOS_IDEAL, "hardening", INFINITY},
  };
  csph_config cfg;
  OK(ctx, csph_config_default(&cfg, 1));
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i) {
    csph_sim *sim;
    OK(ctx, csph_sim_create(ctx, &cfg, &sim));
    csph_material m;
    set_material(ctx, &m, &cases[i]);
    int id = -7;
    char what[64];
    snprintf(what, sizeof(what), "%s = %g", cases[i].name, cases[i].value);
    if (!strcmp(cases[i].name, "p_inf") && cases[i].eos == CSPH_EOS_IDEAL) snprintf(what, sizeof(what), "p_inf = 0");
    EXPECT_ERR(ctx, csph_sim_add_material(sim, &m, &id), CSPH_ERR_ARG, "material 0: ", what);
    CHECK(id == -7);
    csph_sim_destroy(&sim);
  }
  const int eos_ids[2] = {-1, 4};
  for (int k = 0; k < 2; ++k) {
    csph_sim *sim;
    OK(ctx, csph_sim_create(ctx, &cfg, &sim));
    csph_material m;
    csph_material_default(&m);
    m.eos = eos_ids[k];
    int id;
    char what[64];
    snprintf(what, sizeof(what), "eos = %d must be one of 'ideal', 'stiffened'", eos_ids[k]);
    EXPECT_ERR(ctx, csph_sim_add_material(sim, &m, &id), CSPH_ERR_ARG, "material 0: ", what);
    csph_sim_destroy(&sim);
  }
}

/* ---------------------------------------------------------------- settings */
typedef struct {
  const char *name; /* a setting by name (csph_config_set), or "geometry" */
  double value;
  int code;
  const char *words;
  const char *first; /* a valid setting made before (a wall needs its box), or NULL */
  double first_value;
} bad_setting;

static void check_bad_settings(csph_ctx *ctx) {
  const bad_setting cases[] = {
      {"geometry", 0, CSPH_ERR_UNSUPPORTED, "geometry 0: only 1 (1D), 2 (2D plane), 3 (3D) and 4", NULL, 0},
      /* r-z with a config of another geometry: axis 0 does not start at the axis */
      {"geometry", 4, CSPH_ERR_ARG, "axis 0 (r) of the axisymmetric geometry starts at the axis", NULL, 0},
      {"geometry", 5, CSPH_ERR_UNSUPPORTED, "geometry 5", NULL, 0},
      {"kernel", 2, CSPH_ERR_ARG, "kernel = 2 must be one of 'cubic', 'wendland' (values 0 to 1)", NULL, 0},
      {"integrator", -1, CSPH_ERR_ARG, "integrator = -1 must be one of 'euler', 'rk2'", NULL, 0},
      {"reconstruction", 2, CSPH_ERR_ARG, "reconstruction = 2 must be one of 'none', 'muscl'", NULL, 0},
      {"limiter", 3, CSPH_ERR_ARG, "limiter = 3 must be one of 'minmod', 'vanleer', 'vanleer-shock'", NULL, 0},
      {"correction", 2, CSPH_ERR_ARG, "correction = 2 must be one of 'none', 'tkc'", NULL, 0},
      {"h_mode", 2, CSPH_ERR_ARG, "h_mode = 2 must be one of 'evolve', 'constant'", NULL, 0},
      {"interfaces", 2, CSPH_ERR_ARG, "interfaces = 2 must be one of 'bonded', 'open'", NULL, 0},
      {"k_h", 0.5, CSPH_ERR_ARG, "k_h = 0.5 must be in [0.8, 3]", NULL, 0},
      {"k_h", 3.5, CSPH_ERR_ARG, "k_h = 3.5", NULL, 0},
      {"k_h", -1.0, CSPH_ERR_ARG, "k_h = -1", NULL, 0},
      {"k_h", NAN, CSPH_ERR_ARG, "k_h = nan", NULL, 0},
      {"cfl", -0.1, CSPH_ERR_ARG, "cfl = -0.1 must be in (0, 1]", NULL, 0},
      {"cfl", 1.5, CSPH_ERR_ARG, "cfl = 1.5", NULL, 0},
      {"cfl", NAN, CSPH_ERR_ARG, "cfl = nan", NULL, 0},
      {"dt_growth", 0.9, CSPH_ERR_ARG, "dt_growth = 0.9 must be finite and >= 1", NULL, 0},
      {"dt_growth", INFINITY, CSPH_ERR_ARG, "dt_growth = inf", NULL, 0},
      {"dt_growth", NAN, CSPH_ERR_ARG, "dt_growth = nan", NULL, 0},
      {"dt_min", -1.0, CSPH_ERR_ARG, "dt_min = -1 must be finite and >= 0", NULL, 0},
      {"dt_min", NAN, CSPH_ERR_ARG, "dt_min = nan", NULL, 0},
      {"dt_min", INFINITY, CSPH_ERR_ARG, "dt_min = inf", NULL, 0}, /* no step could satisfy it */
      {"conduction", -0.1, CSPH_ERR_ARG, "conduction = -0.1 must be in [0, 2]", NULL, 0},
      {"conduction", 2.5, CSPH_ERR_ARG, "conduction = 2.5", NULL, 0},
      {"conduction", NAN, CSPH_ERR_ARG, "conduction = nan", NULL, 0},
      {"skin", 0.0, CSPH_ERR_ARG, "skin = 0 must be in (0, 2]", NULL, 0},
      {"skin", 2.5, CSPH_ERR_ARG, "skin = 2.5", NULL, 0},
      {"skin", NAN, CSPH_ERR_ARG, "skin = nan", NULL, 0},
      {"artificial_stress", -0.5, CSPH_ERR_ARG, "artificial_stress = -0.5 must be in [0, 5]", NULL, 0},
      {"artificial_stress", 6.0, CSPH_ERR_ARG, "artificial_stress = 6", NULL, 0},
      {"artificial_stress", NAN, CSPH_ERR_ARG, "artificial_stress = nan", NULL, 0},
      {"gravity[0]", NAN, CSPH_ERR_ARG, "gravity[0] = nan must be finite", NULL, 0},
      {"gravity[0]", -INFINITY, CSPH_ERR_ARG, "gravity[0] = -inf", NULL, 0},
      {"bc_lo[0]", 4, CSPH_ERR_ARG, "bc_lo[0] = 4 must be one of 'free', 'symmetry', 'periodic', 'rigid'", NULL, 0},
      {"bc_hi[2]", -1, CSPH_ERR_ARG, "bc_hi[2] = -1 must be one of", NULL, 0},
      {"bc_lo[1]", CSPH_BC_WALL, CSPH_ERR_ARG, "axis 1: boundary set on an axis the 1D geometry does not have", NULL,
       0},
      {"bc_hi[0]", CSPH_BC_PERIODIC, CSPH_ERR_ARG, "axis 0: periodic must be set at both ends", NULL, 0},
      {"box_hi[0]", 0.0, CSPH_ERR_ARG, "axis 0: box [0, 0]", "bc_lo[0]", CSPH_BC_WALL},
      {"box_hi[0]", INFINITY, CSPH_ERR_ARG, "axis 0: box [0, inf]", "bc_lo[0]", CSPH_BC_WALL},
      {"box_lo[0]", NAN, CSPH_ERR_ARG, "box_lo[0] = nan must be a number", NULL, 0},
  };
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); ++i) {
    csph_config cfg;
    OK(ctx, csph_config_default(&cfg, 1));
    if (cases[i].first) OK(ctx, csph_config_set(ctx, &cfg, cases[i].first, cases[i].first_value));
    if (!strcmp(cases[i].name, "geometry")) cfg.geometry = (int)cases[i].value;
    else OK(ctx, csph_config_set(ctx, &cfg, cases[i].name, cases[i].value));
    csph_sim *sim = (csph_sim *)&cfg; /* must be reset to NULL by the failing call */
    EXPECT_ERR(ctx, csph_sim_create(ctx, &cfg, &sim), cases[i].code, cases[i].words);
    CHECK(sim == NULL);
  }
}

int main(void) {
  csph_ctx *ctx;
  OK(ctx, csph_ctx_create(&ctx));
  for (size_t i = 0; i < sizeof(bad_values) / sizeof(bad_values[0]); ++i) check_bad_value(ctx, &bad_values[i]);
  check_bad_scenes(ctx);
  check_written_fields(ctx);
  check_bad_materials(ctx);
  check_bad_settings(ctx);
  csph_ctx_destroy(&ctx);
  CHECK_DONE();
}
