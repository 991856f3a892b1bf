/* Interior (Lamb) coefficients a_n, b_n from the per-mode solve.

   The paper's a_n, b_n involve A_{n-1}, A_{n+1} and B_{n-1}; with
   2B_{n-1} = E_n - A_{n+1}/(2n+3) the A_{n+1} terms cancel in both:
     a_n = A_{n-1} - (2n+1) E_n + 2 x^{n+2}/(2n+3),
     b_n = -(n+1)(2n+1)/(2(2n-1)) A_{n-1} + (n+1)(2n+3)/2 E_n - (n+1)/(2n-1) x^n,
   so mode n alone gives a_n and b_n (docs/deformation.md). */

#include "modes/modes.h"

int
capmob_lamb_coeffs(acb_t a, acb_t b, slong n, const capmob_params_t par,
                   const arb_t xn, slong prec)
{
    acb_t A, E, t;
    arb_t u;
    int status;

    acb_init(A); acb_init(E); acb_init(t); arb_init(u);
    status = capmob_mode_solve(A, E, n, par, xn, prec);

    /* a_n */
    acb_mul_si(t, E, 2 * n + 1, prec);
    acb_sub(a, A, t, prec);
    arb_mul(u, xn, par->y, prec);
    arb_mul_2exp_si(u, u, 1);
    arb_div_si(u, u, 2 * n + 3, prec);
    acb_add_arb(a, a, u, prec);

    /* b_n */
    acb_mul_si(b, A, -(n + 1), prec);
    acb_mul_si(b, b, 2 * n + 1, prec);
    acb_div_si(b, b, 2 * (2 * n - 1), prec);
    acb_mul_si(t, E, n + 1, prec);
    acb_mul_si(t, t, 2 * n + 3, prec);
    acb_mul_2exp_si(t, t, -1);
    acb_add(b, b, t, prec);
    arb_mul_si(u, xn, n + 1, prec);
    arb_div_si(u, u, 2 * n - 1, prec);
    acb_sub_arb(b, b, u, prec);

    acb_clear(A); acb_clear(E); acb_clear(t); arb_clear(u);
    return status;
}

int
capmob_deformation_coeffs(acb_t cr, acb_t ct, slong n, const capmob_params_t par,
                          const arb_t xn, slong prec)
{
    acb_t a, b;
    int status;
    acb_init(a); acb_init(b);
    status = capmob_lamb_coeffs(a, b, n, par, xn, prec);
    acb_mul_si(cr, a, n, prec);                  /* n(n+1)/2 a_n: no word product */
    acb_mul_si(cr, cr, n + 1, prec);
    acb_mul_2exp_si(cr, cr, -1);
    acb_addmul_si(cr, b, n, prec);
    acb_mul_si(ct, a, n + 3, prec);
    acb_mul_2exp_si(ct, ct, -1);
    acb_add(ct, ct, b, prec);
    acb_clear(a); acb_clear(b);
    return status;
}
