/* planar: the planar-membrane references (planar-self) in closed form,
   from the exponential integrals E_s (docs/pair-and-planar.md).

   May call core only. */
#ifndef CAPMOB_PLANAR_H
#define CAPMOB_PLANAR_H

#include "acb_hypgeom.h"
#include "core/core.h"

int _capmob_planar_pass(acb_t res, const capmob_point_t p, slong prec);
void _capmob_planar_shear(acb_t res, const arb_t b_over_h, const arb_t beta, slong prec);
void _capmob_planar_bending(acb_t res, const arb_t b_over_h, const arb_t betaB, slong prec);
/* e^w E_s(w), s >= 1, w a ball off the branch cut: at the midpoint to prec
   bits, plus a mean-value bound for the ball (planar.c) */
void _capmob_planar_eexpint(acb_t r, slong s, const acb_t w, slong prec);


#endif
