/* The membrane displacement in the paper's natural scale, from the velocity.

   psi = U/(8 pi eta a i omega) is the displacement per unit force; with
   i alpha = 2 kappaS/(3 eta omega a) (a = 1),
       u kappaS/K = psi kappaS = U 3 alpha/(16 pi),
   defined for finite non-zero alpha (for alpha = inf the membrane does not
   move; for alpha = 0 the scale K/kappaS does not exist).  The time-domain
   displacement under a force K e^{i omega0 t} is the real part of
   u e^{i omega0 t} (the paper's Fig. 8: omega0 t = pi/2). */

#include "modes/modes.h"

int
capmob_displacement_scaled(acb_t u, const acb_t U, const capmob_params_t par, slong prec)
{
    arb_t pi;
    if (par->alpha_inf || acb_is_zero(par->alpha))
        return 0;
    arb_init(pi);
    acb_mul(u, U, par->alpha, prec);
    acb_mul_ui(u, u, 3, prec);
    arb_const_pi(pi, prec);
    arb_mul_2exp_si(pi, pi, 4);
    acb_div_arb(u, u, pi, prec);
    arb_clear(pi);
    return 1;
}

void
capmob_displacement_at_phase(arb_t r, const acb_t u, const fmpq_t phase, int phase_pi, slong prec)
{
    arb_t s, c, t;
    arb_init(s); arb_init(c); arb_init(t);
    if (phase_pi)
        arb_sin_cos_pi_fmpq(s, c, phase, prec);
    else
    {
        arb_set_fmpq(t, phase, prec);
        arb_sin_cos(s, c, t, prec);
    }
    /* Re(u (c + i s)) = Re(u) c - Im(u) s */
    arb_mul(r, acb_realref(u), c, prec);
    arb_submul(r, acb_imagref(u), s, prec);
    arb_clear(s); arb_clear(c); arb_clear(t);
}
