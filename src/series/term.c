/* The general term of the self-mobility series.

   dmu/mu0 = (3b/4) sum_{n>=1} g_n,  g_n = nu [A_{n-1} x^n/(2n-1) - E_n x^{n+2}].

   This is the paper's mobilityCorrection, sum_{m>=0} 2(A_m - (m+1)(m+2)x^2 B_m)
   x^{m+1}, with 2B_m = E_{m+1} - A_{m+2}/(2m+5) substituted and the A terms
   collected by index (docs/self-mobility.md): each g_n needs mode n only. */

#include "series/series.h"

int
_capmob_self_term(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec)
{
    if (n < 1 || n > CAPMOB_MAX_TERMS_LIMIT)
    {
        acb_indeterminate(g);                 /* outside the proved integer range */
        return CAPMOB_ERR_INPUT;
    }
    if (!par->alpha_inf && !par->alphaB_inf)
    {
        _capmob_self_term_fast(g, n, par, par->alpha2, par->alpha_alphaB, xn, prec);
        return acb_is_finite(g) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
    }
    return _capmob_self_term_solve(g, n, par, xn, prec);
}

/* The same term from the general per-mode solve (the reference). */
int
_capmob_self_term_solve(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec)
{
    acb_t A, E;
    arb_t t;
    int status;

    acb_init(A); acb_init(E); arb_init(t);
    status = capmob_mode_solve(A, E, n, par, xn, prec);
    if (status == CAPMOB_OK)
    {
        acb_mul_arb(A, A, xn, prec);
        acb_div_si(A, A, 2 * n - 1, prec);
        arb_mul(t, xn, par->y, prec);               /* x^{n+2} */
        acb_mul_arb(E, E, t, prec);
        acb_sub(g, A, E, prec);
        acb_mul_si(g, g, n, prec);
        acb_mul_si(g, g, n + 1, prec);
    }
    else
        acb_indeterminate(g);
    acb_clear(A); acb_clear(E); arb_clear(t);
    return status;
}
