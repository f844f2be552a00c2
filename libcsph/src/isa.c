/* isa.c - the instruction-set clones of the pair loops (libcsph/meson.build, flux_common.h): which
 * this build has, which this CPU runs, and the one a context uses: the widest the CPU runs, unless
 * csph_ctx_set_isa or the CSPH_ISA environment variable names one (docs/architecture.md,
 * "Instruction-set clones"). */
#include <stdlib.h>
#include <string.h>

#include "flux_common.h"

#define CSPH_ISA_NAME_(isa) #isa,
#define CSPH_ISA_NAME(isa) CSPH_ISA_NAME_(isa)
static const char *const names[] = {CSPH_ISA_CLONES(CSPH_ISA_NAME)};
#undef CSPH_ISA_NAME
#undef CSPH_ISA_NAME_

int csph_isa_count(void) { return (int)(sizeof(names) / sizeof(names[0])); }

const char *csph_isa_name(int isa) { return isa >= 0 && isa < csph_isa_count() ? names[isa] : "unknown"; }

int csph_isa_runs(int isa) {
  if (isa < 0 || isa >= csph_isa_count()) return 0;
#ifdef CSPH_DISPATCH
  __builtin_cpu_init();
  if (strcmp(names[isa], "v3") == 0) return __builtin_cpu_supports("x86-64-v3") != 0;
  if (strcmp(names[isa], "v4") == 0) return __builtin_cpu_supports("x86-64-v4") != 0;
#endif
  return 1; /* the baseline, or the only clone of a build without dispatch */
}

static const char *what_lacks(const char *name) {
  if (strcmp(name, "v3") == 0) return "AVX2 and FMA (x86-64-v3)";
  if (strcmp(name, "v4") == 0) return "AVX-512 (x86-64-v4)";
  return name;
}

static int widest(void) {
  int isa = csph_isa_count() - 1;
  while (isa > 0 && !csph_isa_runs(isa)) --isa;
  return isa;
}

/* Set ctx's clone by name; source names where the name came from, for the message. */
static int set_isa(csph_ctx *ctx, const char *name, const char *source) {
  if (strcmp(name, "auto") == 0) {
    ctx->isa = widest();
    return CSPH_OK;
  }
  char have[64] = "";
  for (int isa = 0; isa < csph_isa_count(); ++isa) {
    if (strcmp(name, names[isa]) == 0) {
      if (!csph_isa_runs(isa))
        return csph_error(ctx, CSPH_ERR_UNSUPPORTED, "%s = '%s': this CPU lacks %s; its widest clone is '%s'", source,
                          name, what_lacks(name), names[widest()]);
      ctx->isa = isa;
      return CSPH_OK;
    }
    if (isa) strcat(have, " ");
    strcat(have, names[isa]);
  }
  return csph_error(ctx, CSPH_ERR_UNSUPPORTED, "%s = '%s': not a clone of this build (auto, or one of: %s)", source, name, have);
}

int csph_isa_resolve(csph_ctx *ctx) {
  if (ctx->isa >= 0) return CSPH_OK;
  const char *env = getenv("CSPH_ISA");
  return set_isa(ctx, env && env[0] ? env : "auto", "CSPH_ISA");
}

int csph_ctx_set_isa(csph_ctx *ctx, const char *name) {
  CSPH_CHECK_HANDLE(ctx);
  if (!name) return csph_error(ctx, CSPH_ERR_ARG, "csph_ctx_set_isa: NULL name");
  return set_isa(ctx, name, "isa");
}

int csph_ctx_get_isa(csph_ctx *ctx, const char **name) {
  CSPH_CHECK_HANDLE(ctx);
  if (!name) return csph_error(ctx, CSPH_ERR_ARG, "csph_ctx_get_isa: NULL name");
  CSPH_CALL(csph_isa_resolve(ctx));
  *name = names[ctx->isa];
  return CSPH_OK;
}

int csph_isa_clones(char *buf, size_t len) {
  if (!buf || len == 0) return CSPH_ERR_ARG;
  size_t used = 0;
  buf[0] = '\0';
  for (int isa = 0; isa < csph_isa_count(); ++isa) {
    if (!csph_isa_runs(isa)) continue;
    const size_t need = strlen(names[isa]) + (used ? 1 : 0);
    if (used + need >= len) return CSPH_ERR_ARG;
    if (used) buf[used++] = ' ';
    strcpy(buf + used, names[isa]);
    used += strlen(names[isa]);
  }
  return CSPH_OK;
}
