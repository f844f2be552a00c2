/* params.h - named members of a settings struct (csph_config, csph_material): the rows of a table
 * give each member's name, kind, rule and default, and drive the defaults, the checks, and the
 * public functions that set, get and describe members by name (params.c). */
#ifndef CSPH_PARAMS_H
#define CSPH_PARAMS_H

#include <stddef.h>

#include "errors.h"

/* flags of a real member's rule (the flags column of CSPH_CONFIG_SETTINGS and materials.def) */
enum {
  CSPH_PARAM_LO_OPEN = 1, /* lo itself is outside the range */
  CSPH_PARAM_HI_OPEN = 2, /* hi itself is outside the range */
  CSPH_PARAM_AUTO = 4     /* 0 is accepted too: the library derives the value (the doc says how) */
};

typedef struct csph_param {
  const char *name;
  const char *doc;
  int kind;                   /* csph_param_kind: a choice is an int member, a real a double member */
  int ncomp;                  /* 1, or 3 for a member that is an array over the axes */
  size_t offset;              /* of the member in its struct */
  const char *const *choices; /* choice: the names of the values 0, 1, ..., NULL-terminated */
  int nchoices;
  double lo, hi;              /* real: the range */
  int flags;                  /* real: CSPH_PARAM_* */
  double dflt[3];             /* the default in geometry 1, 2, 3 (the axisymmetric one takes that of 2) */
  unsigned eos_mask;          /* material parameters: bit e set when eos e uses the parameter */
} csph_param;

typedef struct csph_table {
  const char *type; /* the struct, csph_<type>: "config", "material" */
  const char *what; /* "setting", "material parameter": the word the messages use */
  const csph_param *rows;
  int n;
} csph_table;

extern const csph_table csph_config_params;   /* from CSPH_CONFIG_SETTINGS (csph.h) */
extern const csph_table csph_material_params; /* from materials.def */

/* Every member of obj at its default for geometry dim. */
void csph_param_defaults(const csph_table *t, void *obj, int dim);
/* Check the members of obj whose eos_mask has bit eos (eos < 0: every member) against their rules;
 * CSPH_ERR_ARG naming the first that breaks its rule, its row to *row (if row is not NULL). */
int csph_param_check(csph_ctx *ctx, const csph_table *t, const void *obj, int eos, int *row);

#endif /* CSPH_PARAMS_H */
