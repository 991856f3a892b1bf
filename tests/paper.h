/* The paper's closed forms, written out independently of src/ for the tests:
   A_n_Shearing, B_n_Shearing, A_n_Bending, B_n_Bending, the hard-sphere and
   infinite-bending limits of A_n, B_n, and hardSphere.  x = xi = 1/R. */
#ifndef CAPMOB_TEST_PAPER_H
#define CAPMOB_TEST_PAPER_H
#include "acb.h"

/* A_n for a shear-only membrane (A_n_Shearing), n >= 0 */
void paper_A_shear(acb_t A, slong n, const acb_t al, const arb_t C, const arb_t x, slong prec);
/* B_n for a shear-only membrane (B_n_Shearing), n >= 0 */
void paper_B_shear(acb_t B, slong n, const acb_t al, const arb_t C, const arb_t x, slong prec);
/* A_n, B_n for a bending-only membrane (A_n_Bending, B_n_Bending) */
void paper_A_bend(acb_t A, slong n, const acb_t ab, const arb_t x, slong prec);
void paper_B_bend(acb_t B, slong n, const acb_t ab, const arb_t x, slong prec);
/* alpha -> inf (A_n_hardSphere, B_n_hardSphere) and alphaB -> inf limits */
void paper_A_hard(arb_t A, slong n, const arb_t x, slong prec);
void paper_B_hard(arb_t B, slong n, const arb_t x, slong prec);
void paper_A_bendinf(arb_t A, slong n, const arb_t x, slong prec);
void paper_B_bendinf(arb_t B, slong n, const arb_t x, slong prec);
/* hardSphere: -x^3 (15 - 7x^2 + x^4)/(4(1-x^2)) * b x */
void paper_hard_sphere(arb_t r, const arb_t b, const arb_t x, slong prec);

#endif
