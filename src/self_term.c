/* One term g_n of the self-mobility series, fast, for finite alpha, alphaB.

   The rows of the per-mode system (src/mode_solve.c) are real vectors times
   the monomials 1, alpha, alphaB:
       Row I  = LI + alpha SI,       Row II = L1 + alpha S1 + alphaB B1,
   and LI, L1 vanish in the x^n, x^{n+2} columns.  Cramer's rule then gives
   the determinant and both numerators as polynomials in (alpha, alphaB) of
   the monomials {1, alpha, alphaB, alpha^2, alpha alphaB} with REAL
   coefficients, so nearly all the work is real ball arithmetic and the
   complex parameters enter in five products at the end:

       det   = d0 + d1 alpha + d2 alphaB + d3 alpha^2 + d4 alpha alphaB
       A_{n-1} = -x^n  (U1 alpha + U2 alphaB + U3 alpha^2 + U4 alpha alphaB) / det
       E_n     = -x^n  (V1 alpha + V2 alphaB + V3 alpha^2 + V4 alpha alphaB) / det
       g_n = nu [A_{n-1} x^n/(2n-1) - E_n x^{n+2}]
           = -nu x^{2n} (sum_m W_m mono_m) / ((2n-1) det),  W_m = U_m - (2n-1) y V_m.

   with sigma_I = SI_2 + y SI_3, sigma_1 = S1_2 + y S1_3, beta_1 = B1_2 + y B1_3:
       d0 = LI0 L1_1 - LI1 L1_0            U1 = sI L1_1 - LI1 s1    V1 = LI0 s1 - sI L1_0
       d1 = LI0 S1_1 + SI0 L1_1            U2 = -LI1 b1             V2 = LI0 b1
            - LI1 S1_0 - SI1 L1_0          U3 = sI S1_1 - SI1 s1    V3 = SI0 s1 - sI S1_0
       d2 = LI0 B1_1 - LI1 B1_0            U4 = sI B1_1 - SI1 b1    V4 = SI0 b1 - sI B1_0
       d3 = SI0 S1_1 - SI1 S1_0
       d4 = SI0 B1_1 - SI1 B1_0
   (docs/self-mobility.md).  The general solver capmob_mode_solve stays the
   reference: tests/t-term.c checks that both agree. */

#include "capmob_internal.h"

/* below this n the integer parts of the rows fit a word: |nu Q| <= 8 n^5 and
   |nu (nu-2) X| <= 4 n^6 are below 2^62 for n <= 1000 */
#define SMALL_N 1000

/* The real coefficients of term n: W[0..3] of the numerator monomials
   (alpha, alphaB, alpha^2, alpha alphaB) and d[0..4] of the determinant
   (1, alpha, alphaB, alpha^2, alpha alphaB).  They depend on n, C and x only,
   not on alpha, alphaB; parts the model lacks are exact zeros. */
void
_capmob_self_term_coeffs(arb_ptr W, arb_ptr d, slong n, const capmob_params_t par, slong prec)
{
    arb_struct S1[4], SI[4], B1[4];
    arb_t LI0, LI1, L10, L11, sI, s1, b1, t, u, V[4];
    arb_struct *U = W;
    slong k, m1 = 2 * n - 1, p3 = 2 * n + 3, p1 = 2 * n + 1, nu = n * (n + 1);
    slong dd = m1 * p3;
    int shear = par->has_shear, bend = par->has_bending;
    /* d*X, d*Y, d*Z (integers; |.| <= (n+2) d < 2^62 for n < 10^6) */
    slong X[4], Y[4], Z[4];

    X[0] = -p3; X[1] = dd; X[2] = -p3; X[3] = m1;
    Y[0] = (n - 2) * p3; Y[1] = -n * dd; Y[2] = -(n + 1) * p3; Y[3] = (n + 3) * m1;
    Z[0] = -n * p3; Z[1] = (n + 2) * dd; Z[2] = (n - 1) * p3; Z[3] = -(n + 1) * m1;

    for (k = 0; k < 4; k++)
    {
        arb_init(S1 + k); arb_init(SI + k); arb_init(B1 + k);
        arb_zero(U + k); arb_init(V[k]);
    }
    for (k = 0; k < 5; k++)
        arb_zero(d + k);
    arb_init(LI0); arb_init(LI1); arb_init(L10); arb_init(L11);
    arb_init(sI); arb_init(s1); arb_init(b1); arb_init(t); arb_init(u);

    if (shear)
    {
        /* S1 = (1+2C) nu X + (1-(1+C) nu) Y = P + C Q with the integers
           P = nu (X - Y) + Y, Q = nu (2X - Y);  S2 = -(1+2C) nu Z and
           SI = nu S1 + S2 = nu S1 - nu Z - 2C nu Z.  For n <= SMALL_N the
           integers fit a word (|P|, |Q|, |nu Z| < 2^61), which saves most of
           the ball operations of a term. */
        for (k = 0; k < 4; k++)
        {
            if (n <= SMALL_N)
            {
                slong P = nu * (X[k] - Y[k]) + Y[k], Q = nu * (2 * X[k] - Y[k]), NZ = nu * Z[k];
                arb_mul_si(S1 + k, par->C, Q, prec);
                arb_add_si(S1 + k, S1 + k, P, prec);
                arb_mul_si(SI + k, S1 + k, nu, prec);
                arb_sub_si(SI + k, SI + k, NZ, prec);
                arb_submul_si(SI + k, par->C, 2 * NZ, prec);
            }
            else
            {
                arb_set_si(t, nu);
                arb_mul_si(t, t, 2 * X[k] - Y[k], prec);
                arb_mul(S1 + k, par->C, t, prec);
                arb_set_si(t, nu);
                arb_mul_si(t, t, X[k] - Y[k], prec);
                arb_add_si(t, t, Y[k], prec);
                arb_add(S1 + k, S1 + k, t, prec);
                arb_set_si(u, nu);
                arb_mul_si(u, u, Z[k], prec);     /* nu Z */
                arb_mul_si(SI + k, S1 + k, nu, prec);
                arb_sub(SI + k, SI + k, u, prec);
                arb_mul(u, u, par->C, prec);
                arb_mul_2exp_si(u, u, 1);
                arb_sub(SI + k, SI + k, u, prec);
            }
        }
    }
    if (bend)
    {
        /* B1 = nu (nu - 2) X */
        for (k = 0; k < 4; k++)
        {
            if (n <= SMALL_N)
                arb_set_si(B1 + k, nu * (nu - 2) * X[k]);
            else
            {
                arb_set_si(B1 + k, nu);
                arb_mul_si(B1 + k, B1 + k, nu - 2, prec);
                arb_mul_si(B1 + k, B1 + k, X[k], prec);
            }
        }
    }
    /* L1 = d (-(2n+1), (2n+1)(2n+3)),  LI = nu L1 + L2 = d (2n+1) (3 - n^2, (n^2-1)(2n+3)) */
    arb_set_si(L10, dd);
    arb_mul_si(L10, L10, -p1, prec);
    arb_mul_si(L11, L10, -p3, prec);
    arb_mul_si(LI0, L10, n * n - 3, prec);
    arb_mul_si(LI1, L11, n * n - 1, prec);

    if (shear)
    {
        arb_mul(sI, SI + 3, par->y, prec);
        arb_add(sI, sI, SI + 2, prec);
        arb_mul(s1, S1 + 3, par->y, prec);
        arb_add(s1, s1, S1 + 2, prec);
    }
    if (bend)
    {
        arb_mul(b1, B1 + 3, par->y, prec);
        arb_add(b1, b1, B1 + 2, prec);
    }

    /* determinant coefficients */
    arb_mul((d + 0), LI0, L11, prec);
    arb_submul((d + 0), LI1, L10, prec);
    if (shear)
    {
        arb_mul((d + 1), LI0, S1 + 1, prec);
        arb_addmul((d + 1), SI + 0, L11, prec);
        arb_submul((d + 1), LI1, S1 + 0, prec);
        arb_submul((d + 1), SI + 1, L10, prec);
        arb_mul((d + 3), SI + 0, S1 + 1, prec);
        arb_submul((d + 3), SI + 1, S1 + 0, prec);
        arb_mul((U + 0), sI, L11, prec);
        arb_submul((U + 0), LI1, s1, prec);
        arb_mul((U + 2), sI, S1 + 1, prec);
        arb_submul((U + 2), SI + 1, s1, prec);
        arb_mul(V[0], LI0, s1, prec);
        arb_submul(V[0], sI, L10, prec);
        arb_mul(V[2], SI + 0, s1, prec);
        arb_submul(V[2], sI, S1 + 0, prec);
    }
    if (bend)
    {
        arb_mul((d + 2), LI0, B1 + 1, prec);
        arb_submul((d + 2), LI1, B1 + 0, prec);
        arb_mul((U + 1), LI1, b1, prec);
        arb_neg((U + 1), (U + 1));
        arb_mul(V[1], LI0, b1, prec);
        if (shear)
        {
            arb_mul((d + 4), SI + 0, B1 + 1, prec);
            arb_submul((d + 4), SI + 1, B1 + 0, prec);
            arb_mul((U + 3), sI, B1 + 1, prec);
            arb_submul((U + 3), SI + 1, b1, prec);
            arb_mul(V[3], SI + 0, b1, prec);
            arb_submul(V[3], sI, B1 + 0, prec);
        }
    }

    /* W_m = U_m - (2n-1) y V_m, assembled with the monomials */
    arb_mul_si(t, par->y, m1, prec);
    for (k = 0; k < 4; k++)
        arb_submul(U + k, t, V[k], prec);
    for (k = 0; k < 4; k++)
    {
        arb_clear(S1 + k); arb_clear(SI + k); arb_clear(B1 + k);
        arb_clear(V[k]);
    }
    arb_clear(LI0); arb_clear(LI1); arb_clear(L10); arb_clear(L11);
    arb_clear(sI); arb_clear(s1); arb_clear(b1); arb_clear(t); arb_clear(u);
}

/* precomputed per point: the monomials alpha^2 and alpha alphaB */
void
_capmob_self_term_fast(acb_t g, slong n, const capmob_params_t par, const acb_t a2,
                       const acb_t aab, const arb_t xn, slong prec)
{
    arb_struct W[4], d[5];
    arb_struct *U = W;
    arb_t t;
    acb_t num, den, w;
    slong k, m1 = 2 * n - 1, nu = n * (n + 1);
    int shear = par->has_shear, bend = par->has_bending;

    for (k = 0; k < 4; k++)
        arb_init(W + k);
    for (k = 0; k < 5; k++)
        arb_init(d + k);
    arb_init(t);
    acb_init(num); acb_init(den); acb_init(w);
    _capmob_self_term_coeffs(W, d, n, par, prec);
    acb_set_arb(den, (d + 0));
    acb_zero(num);
    if (shear)
    {
        acb_mul_arb(w, par->alpha, (d + 1), prec); acb_add(den, den, w, prec);
        acb_mul_arb(w, a2, (d + 3), prec);         acb_add(den, den, w, prec);
        acb_mul_arb(w, par->alpha, (U + 0), prec); acb_add(num, num, w, prec);
        acb_mul_arb(w, a2, (U + 2), prec);         acb_add(num, num, w, prec);
    }
    if (bend)
    {
        acb_mul_arb(w, par->alphaB, (d + 2), prec); acb_add(den, den, w, prec);
        acb_mul_arb(w, par->alphaB, (U + 1), prec); acb_add(num, num, w, prec);
        if (shear)
        {
            acb_mul_arb(w, aab, (d + 4), prec);     acb_add(den, den, w, prec);
            acb_mul_arb(w, aab, (U + 3), prec);     acb_add(num, num, w, prec);
        }
    }
    /* g = -nu x^{2n} num / ((2n-1) den) */
    acb_div(g, num, den, prec);
    arb_sqr(t, xn, prec);
    arb_mul_si(t, t, -nu, prec);
    arb_div_si(t, t, m1, prec);
    acb_mul_arb(g, g, t, prec);

    for (k = 0; k < 4; k++)
        arb_clear(W + k);
    for (k = 0; k < 5; k++)
        arb_clear(d + k);
    arb_clear(t);
    acb_clear(num); acb_clear(den); acb_clear(w);
}
