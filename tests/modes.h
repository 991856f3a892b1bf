/* A_m and B_m from the per-mode solve of src/ (test helper). */
#ifndef CAPMOB_TEST_MODES_H
#define CAPMOB_TEST_MODES_H
#include "capmob.h"

/* A_m from mode m+1; B_m = (E_{m+1} - A_{m+2}/(2m+5))/2 with A_{m+2} from mode m+3 */
static inline int
modes_AB(acb_t A, acb_t B, slong m, const capmob_params_t par, slong prec)
{
    arb_t xn;
    acb_t E, A2, dummy;
    int s;
    arb_init(xn); acb_init(E); acb_init(A2); acb_init(dummy);
    arb_pow_ui(xn, par->x, m + 1, prec);
    s = capmob_mode_solve(A, E, m + 1, par, xn, prec);
    arb_pow_ui(xn, par->x, m + 3, prec);
    s |= capmob_mode_solve(A2, dummy, m + 3, par, xn, prec);
    acb_div_si(A2, A2, 2 * m + 5, prec);
    acb_sub(B, E, A2, prec);
    acb_mul_2exp_si(B, B, -1);
    arb_clear(xn); acb_clear(E); acb_clear(A2); acb_clear(dummy);
    return s;
}
#endif
