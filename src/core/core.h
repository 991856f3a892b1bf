/* core: the parameter point and its ball form, tolerances, physical units,
   exact decimal parsing, ball formatting, versions.

   What it computes: nothing of the physics; it turns inputs (exact
   rationals) into the balls every other module works with, and results
   into text.  It may call FLINT/Arb, MPFR and GMP only.  Its public API is
   in include/capmob.h; this header adds what the library's other modules
   share with it. */
#ifndef CAPMOB_CORE_H
#define CAPMOB_CORE_H

#include <complex.h>
#include "capmob.h"

/* A lower bound of max(abs_tol, rel_tol |z|) for z in res. */
void _capmob_tol_threshold(mag_t thr, const acb_t res, const capmob_tol_t tol, slong prec);

/* a copy of s in flint_malloc'ed memory (flint_free it) */
char *_capmob_strdup(const char *s);

/* log2 |q| for q != 0, as a double that neither underflows nor overflows
   (fmpq_get_d is 0 below 1e-308: a tolerance of 1e-1000 then read as none) */
double _capmob_fmpq_log2(const fmpq_t q);

/* s = sin(theta), c = cos(theta) of the point at prec; exact at 0, pi/2 and
   pi, and *pole = 1 at 0 and pi */
void _capmob_point_sin_cos_theta(arb_t s, arb_t c, int *pole, const capmob_point_struct *p, slong prec);

#endif
