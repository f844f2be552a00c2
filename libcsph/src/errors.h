/* errors.h - the error state of a context (ctx.c) and the checked-call macros: what a part of
 * the library that reports errors needs, without the simulation. */
#ifndef CSPH_ERRORS_H
#define CSPH_ERRORS_H

#include "csph.h"

/* Record the message of a failure in ctx (NULL: none) and return code. */
int csph_error(csph_ctx *ctx, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void csph_clear_error(csph_ctx *ctx);

#define CSPH_CHECK_HANDLE(h)                                                   \
  do {                                                                         \
    if (!(h)) return CSPH_ERR_ARG;                                             \
  } while (0)
#define CSPH_CALL(expr)                                                        \
  do {                                                                         \
    int csph_rc_ = (expr);                                                     \
    if (csph_rc_ != CSPH_OK) return csph_rc_;                                  \
  } while (0)

#endif /* CSPH_ERRORS_H */
