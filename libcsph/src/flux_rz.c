/* flux_rz.c - the pair loops instantiated for the axisymmetric (r-z) geometry: the 2D body with the
 * harmonic-mean ring weights and the hoop sources (METHOD 7.2, flux_loop.inc); the gradient
 * pre-pass is the 2D one (planar area weights, METHOD 7.4). Compiled for the masks of
 * csph_terms_compiled_rz (terms.h). */
#include "flux_common.h"

#define CSPH_DIM 2
#define CSPH_RZ 1
#include "flux_loop.inc"
