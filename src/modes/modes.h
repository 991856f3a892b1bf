/* modes: the per-mode 2x2 system for (A_{n-1}, E_n) (mode_solve.c), the
   interior (Lamb) coefficients and the deformation coefficients (lamb.c),
   the pair mobility (pair.c) and the displacement scaling (displacement.c).

   One mode at a time, in ball arithmetic, 1 <= n <= CAPMOB_MAX_TERMS_LIMIT.
   May call core only. */
#ifndef CAPMOB_MODES_H
#define CAPMOB_MODES_H

#include "core/core.h"

/* The pair mobility at one working precision (src/modes/pair.c). */
int _capmob_pair_pass(acb_t res, const capmob_params_t par, slong prec);

#endif
