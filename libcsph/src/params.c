/* params.c - the tables of settings (CSPH_CONFIG_SETTINGS, csph.h) and material parameters (materials.def), and
 * setting, getting, checking and describing their members by name. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"

/* ---------------------------------------------------------------- the tables */
#define CSPH_ALL(v) {v, v, v} /* the defaults of the rows (csph.h, materials.def) */
#define CSPH_BY_DIM(d1, d2, d3) {d1, d2, d3}
#define CSPH_EOS_BIT(e) (1u << (e))
#define CSPH_EOS_ANY (~0u)
#define CSPH_EOS_GASES (CSPH_EOS_BIT(CSPH_EOS_IDEAL) | CSPH_EOS_BIT(CSPH_EOS_STIFFENED))
#define CSPH_EOS_CONDENSED (CSPH_EOS_BIT(CSPH_EOS_MIE_GRUNEISEN) | CSPH_EOS_BIT(CSPH_EOS_LINEAR))

/* first pass: the choice names of each choice member */
#define CSPH_CHOICE(member, ncomp, dflt, eos, doc, ...) \
  static const char *const choices_##member[] = {__VA_ARGS__, NULL};
#define CSPH_REAL(member, ncomp, lo, hi, flags, dflt, eos, doc)
CSPH_CONFIG_SETTINGS(CSPH_CHOICE, CSPH_REAL)
#include "materials.def"
#undef CSPH_CHOICE
#undef CSPH_REAL

/* second pass: the rows, for the struct named CSPH_PARAM_STRUCT */
#define CSPH_CHOICE(member, ncomp, dflt, eos, doc, ...)                                                           \
  {#member, doc, CSPH_PARAM_CHOICE, ncomp, offsetof(CSPH_PARAM_STRUCT, member), choices_##member,              \
   (int)(sizeof(choices_##member) / sizeof(choices_##member[0])) - 1, 0.0, 0.0, 0, dflt, eos},
#define CSPH_REAL(member, ncomp, lo, hi, flags, dflt, eos, doc) \
  {#member, doc, CSPH_PARAM_REAL, ncomp, offsetof(CSPH_PARAM_STRUCT, member), NULL, 0, lo, hi, flags, dflt, eos},
#define CSPH_PARAM_STRUCT csph_config
static const csph_param config_rows[] = {CSPH_CONFIG_SETTINGS(CSPH_CHOICE, CSPH_REAL)};
#undef CSPH_PARAM_STRUCT
#define CSPH_PARAM_STRUCT csph_material
static const csph_param material_rows[] = {
#include "materials.def"
};
#undef CSPH_PARAM_STRUCT
#undef CSPH_CHOICE
#undef CSPH_REAL

const csph_table csph_config_params = {"config", "setting", config_rows,
                                      (int)(sizeof(config_rows) / sizeof(config_rows[0]))};
const csph_table csph_material_params = {"material", "material parameter", material_rows,
                                        (int)(sizeof(material_rows) / sizeof(material_rows[0]))};

/* ---------------------------------------------------------------- members */
static double load(const csph_param *p, const void *obj, int comp) {
  const char *at = (const char *)obj + p->offset;
  return p->kind == CSPH_PARAM_CHOICE ? ((const int *)at)[comp] : ((const double *)at)[comp];
}

static void store(const csph_param *p, void *obj, int comp, double value) {
  char *at = (char *)obj + p->offset;
  if (p->kind == CSPH_PARAM_CHOICE) ((int *)at)[comp] = (int)value;
  else ((double *)at)[comp] = value;
}

void csph_param_defaults(const csph_table *t, void *obj, int dim) {
  const int column = dim >= 1 && dim <= 3 ? dim - 1 : 1; /* the axisymmetric geometry has two coordinates */
  for (int r = 0; r < t->n; ++r)
    for (int k = 0; k < t->rows[r].ncomp; ++k) store(&t->rows[r], obj, k, t->rows[r].dflt[column]);
}

/* "gravity[1]" for a per-axis member, else the name */
static void comp_name(const csph_param *p, int comp, char *buf, size_t size) {
  if (p->ncomp > 1) snprintf(buf, size, "%s[%d]", p->name, comp);
  else snprintf(buf, size, "%s", p->name);
}

static int find(csph_ctx *ctx, const csph_table *t, const char *name, int *row, int *comp) {
  if (!name) return csph_error(ctx, CSPH_ERR_ARG, "NULL %s name", t->what);
  const char *bracket = strchr(name, '[');
  const size_t len = bracket ? (size_t)(bracket - name) : strlen(name);
  int r = 0;
  while (r < t->n && !(strlen(t->rows[r].name) == len && !strncmp(t->rows[r].name, name, len))) ++r;
  if (r == t->n) {
    char known[512] = "";
    for (int k = 0, at = 0; k < t->n && at < (int)sizeof(known); ++k)
      at += snprintf(known + at, sizeof(known) - (size_t)at, "%s%s", k ? ", " : "", t->rows[k].name);
    return csph_error(ctx, CSPH_ERR_NOTFOUND, "unknown %s '%s'; known: %s", t->what, name, known);
  }
  const csph_param *p = &t->rows[r];
  char *end = NULL;
  const long k = bracket ? strtol(bracket + 1, &end, 10) : 0;
  if (bracket && (end == bracket + 1 || strcmp(end, "]") != 0))
    return csph_error(ctx, CSPH_ERR_ARG, "%s '%s': write a component as %s[k]", t->what, name, p->name);
  if (p->ncomp > 1 && !bracket)
    return csph_error(ctx, CSPH_ERR_ARG, "%s '%s' has one value per axis: name one, %s[0] .. %s[%d]", t->what, name,
                      p->name, p->name, p->ncomp - 1);
  if (p->ncomp == 1 && bracket) return csph_error(ctx, CSPH_ERR_ARG, "%s '%s' has no components", t->what, p->name);
  if (k < 0 || k >= p->ncomp)
    return csph_error(ctx, CSPH_ERR_ARG, "%s '%s': the axes are 0 .. %d", t->what, name, p->ncomp - 1);
  *row = r;
  *comp = (int)k;
  return CSPH_OK;
}

static int set(csph_ctx *ctx, const csph_table *t, void *obj, const char *name, double value) {
  int r, k;
  if (!obj) return csph_error(ctx, CSPH_ERR_ARG, "NULL %s", t->type);
  CSPH_CALL(find(ctx, t, name, &r, &k));
  const csph_param *p = &t->rows[r];
  if (p->kind == CSPH_PARAM_CHOICE && !(value == floor(value) && fabs(value) <= 1e9))
    return csph_error(ctx, CSPH_ERR_ARG, "%s = %g: a choice is a whole number (or set it by name)", name, value);
  store(p, obj, k, value);
  return CSPH_OK;
}

static void rule_text(const csph_param *p, char *buf, size_t size) {
  if (p->kind == CSPH_PARAM_CHOICE) {
    int at = snprintf(buf, size, "must be one of");
    for (int c = 0; c < p->nchoices && at < (int)size; ++c)
      at += snprintf(buf + at, size - (size_t)at, "%s '%s'", c ? "," : "", p->choices[c]);
    return;
  }
  const int lo_open = p->flags & CSPH_PARAM_LO_OPEN, hi_open = p->flags & CSPH_PARAM_HI_OPEN;
  if (isinf(p->lo) && isinf(p->hi)) /* (-inf, inf), [-inf, inf) or [-inf, inf]: the rows have no other */
    snprintf(buf, size, "must be %s", lo_open ? "finite" : hi_open ? "a number below +inf" : "a number");
  else if (isinf(p->hi))
    snprintf(buf, size, "must be %s%s %g", hi_open ? "finite and " : "", lo_open ? ">" : ">=", p->lo);
  else
    snprintf(buf, size, "must be in %c%g, %g%c", lo_open ? '(' : '[', p->lo, p->hi, hi_open ? ')' : ']');
}

/* Old names of choices, accepted when set by name: the symmetry plane was called a wall. */
static const char *const choice_aliases[][2] = {{"wall", "symmetry"}};

static int set_choice(csph_ctx *ctx, const csph_table *t, void *obj, const char *name, const char *choice) {
  int r, k;
  const char *given = choice;
  for (size_t a = 0; choice && a < sizeof(choice_aliases) / sizeof(choice_aliases[0]); ++a)
    if (!strcmp(choice, choice_aliases[a][0])) choice = choice_aliases[a][1];
  if (!obj) return csph_error(ctx, CSPH_ERR_ARG, "NULL %s", t->type);
  CSPH_CALL(find(ctx, t, name, &r, &k));
  const csph_param *p = &t->rows[r];
  if (p->kind != CSPH_PARAM_CHOICE)
    return csph_error(ctx, CSPH_ERR_ARG, "%s '%s' is a number, not a choice", t->what, name);
  for (int c = 0; choice && c < p->nchoices; ++c)
    if (!strcmp(p->choices[c], choice)) {
      store(p, obj, k, c);
      return CSPH_OK;
    }
  char rule[128];
  rule_text(p, rule, sizeof(rule));
  return csph_error(ctx, CSPH_ERR_ARG, "%s = '%s' %s", name, given ? given : "(null)", rule);
}

static int get(csph_ctx *ctx, const csph_table *t, const void *obj, const char *name, double *value) {
  int r, k;
  if (!obj) return csph_error(ctx, CSPH_ERR_ARG, "NULL %s", t->type);
  if (!value) return csph_error(ctx, CSPH_ERR_ARG, "NULL value for %s '%s'", t->what, name ? name : "(null)");
  CSPH_CALL(find(ctx, t, name, &r, &k));
  *value = load(&t->rows[r], obj, k);
  return CSPH_OK;
}

/* csph_<type>_set, _set_choice and _get (csph.h) of the struct csph_<type> and its table */
#define CSPH_PARAM_ACCESS(type, table)                                                                  \
  int csph_##type##_set(csph_ctx *ctx, csph_##type *obj, const char *name, double value) {            \
    return set(ctx, &table, obj, name, value);                                                         \
  }                                                                                                    \
  int csph_##type##_set_choice(csph_ctx *ctx, csph_##type *obj, const char *name, const char *choice) { \
    return set_choice(ctx, &table, obj, name, choice);                                                 \
  }                                                                                                    \
  int csph_##type##_get(csph_ctx *ctx, const csph_##type *obj, const char *name, double *value) {     \
    return get(ctx, &table, obj, name, value);                                                         \
  }
CSPH_PARAM_ACCESS(config, csph_config_params)
CSPH_PARAM_ACCESS(material, csph_material_params)
#undef CSPH_PARAM_ACCESS

/* ---------------------------------------------------------------- checks */
static int follows_rule(const csph_param *p, double v) {
  if (p->kind == CSPH_PARAM_CHOICE) return v >= 0 && v < p->nchoices;
  if ((p->flags & CSPH_PARAM_AUTO) && v == 0.0) return 1;
  const int above = p->flags & CSPH_PARAM_LO_OPEN ? v > p->lo : v >= p->lo;
  const int below = p->flags & CSPH_PARAM_HI_OPEN ? v < p->hi : v <= p->hi;
  return above && below; /* NaN is neither */
}

int csph_param_check(csph_ctx *ctx, const csph_table *t, const void *obj, int eos, int *row) {
  for (int r = 0; r < t->n; ++r) {
    const csph_param *p = &t->rows[r];
    if (eos >= 0 && !(p->eos_mask >> eos & 1u)) continue;
    for (int k = 0; k < p->ncomp; ++k) {
      const double v = load(p, obj, k);
      if (follows_rule(p, v)) continue;
      char name[64], rule[128];
      comp_name(p, k, name, sizeof(name));
      rule_text(p, rule, sizeof(rule));
      if (row) *row = r;
      if (p->kind == CSPH_PARAM_CHOICE)
        return csph_error(ctx, CSPH_ERR_ARG, "%s = %d %s (values 0 to %d)", name, (int)v, rule, p->nchoices - 1);
      return csph_error(ctx, CSPH_ERR_ARG, "%s = %g %s", name, v, rule);
    }
  }
  return CSPH_OK;
}

/* ---------------------------------------------------------------- description (public) */
static const csph_table *table_of(int table) {
  return table == CSPH_PARAMS_CONFIG     ? &csph_config_params
         : table == CSPH_PARAMS_MATERIAL ? &csph_material_params
                                         : NULL;
}

int csph_param_count(int table) {
  const csph_table *t = table_of(table);
  return t ? t->n : CSPH_ERR_ARG;
}

int csph_param_describe(int table, int param, csph_param_info *info) {
  const csph_table *t = table_of(table);
  if (!t || !info || param < 0 || param >= t->n) return CSPH_ERR_ARG;
  const csph_param *p = &t->rows[param];
  info->name = p->name;
  info->doc = p->doc;
  info->kind = p->kind;
  info->ncomp = p->ncomp;
  info->nchoices = p->nchoices;
  info->automatic = (p->flags & CSPH_PARAM_AUTO) != 0;
  info->lo = p->lo;
  info->hi = p->hi;
  rule_text(p, info->rule, sizeof(info->rule));
  info->eos_mask = p->eos_mask;
  return CSPH_OK;
}

const char *csph_param_choice(int table, int param, int value) {
  const csph_table *t = table_of(table);
  if (!t || param < 0 || param >= t->n) return NULL;
  const csph_param *p = &t->rows[param];
  return p->kind == CSPH_PARAM_CHOICE && value >= 0 && value < p->nchoices ? p->choices[value] : NULL;
}
