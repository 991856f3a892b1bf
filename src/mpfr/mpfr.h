/* mpfr: the MPFR/MPC engine (engine.c, capmob_mpfr_eval): the same physics
   in plain multiprecision floating point, written from the two traction
   equations as they stand (docs/self-mobility.md), independently of the Arb
   code (the second opinion; estimates, certified = 0).

   Kept independent on purpose: it may call core (the point and its
   parsing) and MPFR, MPC and GMP, and nothing of modes, series or eval. */
#ifndef CAPMOB_MPFR_H
#define CAPMOB_MPFR_H

#include "core/core.h"

#endif
