/* The pair mobility 6 pi eta a mu12 = -(3/4)(a_1 + b_1).

   With a_1, b_1 from mode 1 (src/modes/lamb.c),
     a_1 + b_1 = -2 A_0 + 2 E_1 - 2x + (2/5) x^3,
   so 6 pi eta a mu12 = (3/2)(x + A_0 - E_1) - (3/10) x^3: a closed form in
   the solution of the n = 1 system, which involves alpha only (the bending
   terms of mode 1 vanish identically), for every membrane model.  For a shear
   membrane it is the paper's pair-mobi; docs/pair-and-planar.md. */

#include "modes/modes.h"

int
_capmob_pair_pass(acb_t res, const capmob_params_t par, slong prec)
{
    acb_t A0, E1;
    arb_t t;
    int status;

    acb_init(A0); acb_init(E1); arb_init(t);
    status = capmob_mode_solve(A0, E1, 1, par, par->x, prec);
    acb_sub(res, A0, E1, prec);
    acb_add_arb(res, res, par->x, prec);
    acb_mul_ui(res, res, 3, prec);
    acb_mul_2exp_si(res, res, -1);
    arb_pow_ui(t, par->x, 3, prec);
    arb_mul_ui(t, t, 3, prec);
    arb_div_ui(t, t, 10, prec);
    acb_sub_arb(res, res, t, prec);
    if (par->is_real)
        arb_zero(acb_imagref(res));           /* a real system: the value is real */
    acb_clear(A0); acb_clear(E1); arb_clear(t);
    return status;
}
