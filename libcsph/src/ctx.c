/* ctx.c - context: error messages, thread count, build information. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comm.h"
#include "impl.h"

#ifdef CSPH_HAVE_OPENMP
#include <omp.h>
#endif

int csph_ctx_create(csph_ctx **ctx) {
  if (!ctx) return CSPH_ERR_ARG;
  *ctx = calloc(1, sizeof(**ctx));
  if (!*ctx) return CSPH_ERR_NOMEM;
  (*ctx)->isa = -1;
  return CSPH_OK;
}

int csph_ctx_destroy(csph_ctx **ctx) {
  if (!ctx) return CSPH_ERR_ARG;
  if (*ctx) csph_comm_free(*ctx);
  free(*ctx);
  *ctx = NULL;
  return CSPH_OK;
}

const char *csph_ctx_last_error(const csph_ctx *ctx) { return ctx ? ctx->msg : "no context"; }

int csph_error(csph_ctx *ctx, int code, const char *fmt, ...) {
  if (ctx) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(ctx->msg, sizeof(ctx->msg), fmt, ap);
    va_end(ap);
  }
  return code;
}

void csph_clear_error(csph_ctx *ctx) {
  if (ctx) ctx->msg[0] = '\0';
}

int csph_ctx_set_threads(csph_ctx *ctx, int nthreads) {
  CSPH_CHECK_HANDLE(ctx);
  if (nthreads < 0) return csph_error(ctx, CSPH_ERR_ARG, "threads: %d is negative", nthreads);
  ctx->nthreads = nthreads;
  return CSPH_OK;
}

int csph_threads(const csph_ctx *ctx) {
#ifdef CSPH_HAVE_OPENMP
  return (ctx && ctx->nthreads > 0) ? ctx->nthreads : omp_get_max_threads();
#else
  (void)ctx;
  return 1;
#endif
}

int csph_team(const csph_ctx *ctx, int64_t work) {
  /* below a few thousand items a second thread costs more than it gains (and on a loaded
   * machine a spinning team of two can be far slower than one thread) */
  return work < 4096 ? 1 : csph_threads(ctx);
}

int csph_thread_id(void) {
#ifdef CSPH_HAVE_OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

int csph_thread_count(void) {
#ifdef CSPH_HAVE_OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

int csph_ctx_ranks(const csph_ctx *ctx, int *rank, int *size) {
  CSPH_CHECK_HANDLE(ctx);
  if (!rank || !size) return csph_error((csph_ctx *)ctx, CSPH_ERR_ARG, "csph_ctx_ranks: NULL rank or size");
  csph_comm_ranks(ctx, rank, size);
  return CSPH_OK;
}

int csph_ctx_get_threads(const csph_ctx *ctx, int *nthreads) {
  CSPH_CHECK_HANDLE(ctx);
  if (!nthreads) return csph_error((csph_ctx *)ctx, CSPH_ERR_ARG, "csph_ctx_get_threads: NULL nthreads");
  *nthreads = csph_threads(ctx);
  return CSPH_OK;
}

#ifndef CSPH_BUILD_FLAGS
#define CSPH_BUILD_FLAGS ""
#endif
#ifndef CSPH_BUILD_OPT
#define CSPH_BUILD_OPT "optimization=unknown sanitize=unknown"
#endif
#ifdef CSPH_HAVE_OPENMP
#define CSPH_INFO_OMP "1"
#else
#define CSPH_INFO_OMP "0"
#endif
#ifdef CSPH_HAVE_MPI
#define CSPH_INFO_MPI "1"
#else
#define CSPH_INFO_MPI "0"
#endif

#ifdef CSPH_DISPATCH
#define CSPH_INFO_DISPATCH " dispatch=generic,v3,v4"
#else
#define CSPH_INFO_DISPATCH ""
#endif

const char *csph_build_info(void) {
  return "version=" CSPH_VERSION_STRING " openmp=" CSPH_INFO_OMP " mpi=" CSPH_INFO_MPI
         " precision=double " CSPH_BUILD_OPT CSPH_INFO_DISPATCH " flags=" CSPH_BUILD_FLAGS;
}

const char *csph_status_name(int status) {
  switch (status) {
    case CSPH_OK: return "ok";
    case CSPH_ERR_ARG: return "invalid argument";
    case CSPH_ERR_NOMEM: return "out of memory";
    case CSPH_ERR_STATE: return "invalid state";
    case CSPH_ERR_INPUT: return "bad input data";
    case CSPH_ERR_PHYSICS: return "run-time guard";
    case CSPH_ERR_NOTFOUND: return "not found";
    case CSPH_ERR_UNSUPPORTED: return "unsupported";
    default: return "unknown status";
  }
}
