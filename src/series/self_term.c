/* One term g_n of the self-mobility series, fast, for finite alpha, alphaB.

   The rows of the per-mode system (src/modes/mode_solve.c) are real vectors times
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
   reference: tests/t-tail-table.c and tests/t-term-range.c check that both
   agree, the latter up to n = CAPMOB_MAX_TERMS_LIMIT. */

#include "series/series.h"

/* The integer parts of mode n's rows, scaled by d = (2n-1)(2n+3), exactly.

   They are polynomials in n of degree up to 6 (|nu (nu-2) X| ~ 4 n^6), which
   leave a machine word at n ~ 1300 and n ~ 1.3e6 for the cubic ones; so they
   are formed in fmpz from the linear factors, which fit a word for every
   n <= CAPMOB_MAX_TERMS_LIMIT = 2^40 (|2n+3| < 2^42).  With nu = n(n+1):
       X = (-(2n+3), d, -(2n+3), 2n-1)
       Y = ((n-2)(2n+3), -n d, -(n+1)(2n+3), (n+3)(2n-1))
       Z = (-n(2n+3), (n+2) d, (n-1)(2n+3), -(n+1)(2n-1))
   S1 = (1+2C) nu X + (1-(1+C) nu) Y = P + C Q,  P = nu (X - Y) + Y,
   Q = nu (2X - Y);  SI = nu S1 + S2 = nu S1 - NZ - 2C NZ, NZ = nu Z;
   B1 = nu (nu - 2) X;  L1 = (L10, L11) = d (-(2n+1), (2n+1)(2n+3)),
   LI = nu L1 + L2 = (L10 (n^2 - 3), L11 (n^2 - 1)). */
typedef struct
{
    fmpz P[4], Q[4], NZ[4], B[4];
    fmpz L10, L11, LI0, LI1;
}
_term_ints_struct;

static void
_term_ints_init(_term_ints_struct *T)
{
    int k;
    for (k = 0; k < 4; k++)
    {
        fmpz_init(T->P + k); fmpz_init(T->Q + k); fmpz_init(T->NZ + k); fmpz_init(T->B + k);
    }
    fmpz_init(&T->L10); fmpz_init(&T->L11); fmpz_init(&T->LI0); fmpz_init(&T->LI1);
}

static void
_term_ints_clear(_term_ints_struct *T)
{
    int k;
    for (k = 0; k < 4; k++)
    {
        fmpz_clear(T->P + k); fmpz_clear(T->Q + k); fmpz_clear(T->NZ + k); fmpz_clear(T->B + k);
    }
    fmpz_clear(&T->L10); fmpz_clear(&T->L11); fmpz_clear(&T->LI0); fmpz_clear(&T->LI1);
}

/* 1 <= n <= CAPMOB_MAX_TERMS_LIMIT: every slong below is linear in n */
static void
_term_ints(_term_ints_struct *T, slong n, int shear, int bend)
{
    fmpz X[4], Y[4], Z[4];
    fmpz_t nu, dd, t;
    slong k, m1 = 2 * n - 1, p3 = 2 * n + 3, p1 = 2 * n + 1;

    for (k = 0; k < 4; k++)
    {
        fmpz_init(X + k); fmpz_init(Y + k); fmpz_init(Z + k);
    }
    fmpz_init(nu); fmpz_init(dd); fmpz_init(t);
    fmpz_set_si(nu, n);
    fmpz_mul_si(nu, nu, n + 1);
    fmpz_set_si(dd, m1);
    fmpz_mul_si(dd, dd, p3);

    fmpz_set_si(X + 0, -p3); fmpz_set(X + 1, dd); fmpz_set_si(X + 2, -p3); fmpz_set_si(X + 3, m1);
    if (shear)
    {
        fmpz_set_si(Y + 0, n - 2); fmpz_mul_si(Y + 0, Y + 0, p3);
        fmpz_mul_si(Y + 1, dd, -n);
        fmpz_set_si(Y + 2, -(n + 1)); fmpz_mul_si(Y + 2, Y + 2, p3);
        fmpz_set_si(Y + 3, n + 3); fmpz_mul_si(Y + 3, Y + 3, m1);
        fmpz_set_si(Z + 0, -n); fmpz_mul_si(Z + 0, Z + 0, p3);
        fmpz_mul_si(Z + 1, dd, n + 2);
        fmpz_set_si(Z + 2, n - 1); fmpz_mul_si(Z + 2, Z + 2, p3);
        fmpz_set_si(Z + 3, -(n + 1)); fmpz_mul_si(Z + 3, Z + 3, m1);
        for (k = 0; k < 4; k++)
        {
            fmpz_sub(t, X + k, Y + k);
            fmpz_mul(T->P + k, nu, t);
            fmpz_add(T->P + k, T->P + k, Y + k);            /* P = nu (X - Y) + Y */
            fmpz_add(t, t, X + k);
            fmpz_mul(T->Q + k, nu, t);                      /* Q = nu (2X - Y) */
            fmpz_mul(T->NZ + k, nu, Z + k);                 /* NZ = nu Z */
        }
    }
    if (bend)
    {
        fmpz_sub_ui(t, nu, 2);
        fmpz_mul(t, t, nu);
        for (k = 0; k < 4; k++)
            fmpz_mul(T->B + k, t, X + k);                   /* B1 = nu (nu - 2) X */
    }
    fmpz_mul_si(&T->L10, dd, -p1);
    fmpz_mul_si(&T->L11, &T->L10, -p3);
    fmpz_set_si(t, n);
    fmpz_mul_si(t, t, n);                                   /* n^2 */
    fmpz_sub_ui(&T->LI0, t, 3);
    fmpz_mul(&T->LI0, &T->LI0, &T->L10);
    fmpz_sub_ui(&T->LI1, t, 1);
    fmpz_mul(&T->LI1, &T->LI1, &T->L11);

    for (k = 0; k < 4; k++)
    {
        fmpz_clear(X + k); fmpz_clear(Y + k); fmpz_clear(Z + k);
    }
    fmpz_clear(nu); fmpz_clear(dd); fmpz_clear(t);
}

/* The real coefficients of term n: W[0..3] of the numerator monomials
   (alpha, alphaB, alpha^2, alpha alphaB) and d[0..4] of the determinant
   (1, alpha, alphaB, alpha^2, alpha alphaB).  They depend on n, C and x only,
   not on alpha, alphaB; parts the model lacks are exact zeros.
   1 <= n <= CAPMOB_MAX_TERMS_LIMIT. */
void
_capmob_self_term_coeffs(arb_ptr W, arb_ptr d, slong n, const capmob_params_t par, slong prec)
{
    arb_struct S1[4], SI[4], B1[4];
    arb_t LI0, LI1, L10, L11, sI, s1, b1, t, u, V[4];
    arb_struct *U = W;
    _term_ints_struct ints;
    slong k, m1 = 2 * n - 1;
    int shear = par->has_shear, bend = par->has_bending;

    for (k = 0; k < 4; k++)
    {
        arb_init(S1 + k); arb_init(SI + k); arb_init(B1 + k);
        arb_zero(U + k); arb_init(V[k]);
    }
    for (k = 0; k < 5; k++)
        arb_zero(d + k);
    arb_init(LI0); arb_init(LI1); arb_init(L10); arb_init(L11);
    arb_init(sI); arb_init(s1); arb_init(b1); arb_init(t); arb_init(u);
    _term_ints_init(&ints);
    _term_ints(&ints, n, shear, bend);

    if (shear)
    {
        /* S1 = P + C Q,  SI = nu S1 - NZ - 2C NZ */
        for (k = 0; k < 4; k++)
        {
            arb_mul_fmpz(S1 + k, par->C, ints.Q + k, prec);
            arb_add_fmpz(S1 + k, S1 + k, ints.P + k, prec);
            arb_mul_si(SI + k, S1 + k, n, prec);
            arb_mul_si(SI + k, SI + k, n + 1, prec);
            arb_sub_fmpz(SI + k, SI + k, ints.NZ + k, prec);
            arb_mul_fmpz(u, par->C, ints.NZ + k, prec);
            arb_mul_2exp_si(u, u, 1);
            arb_sub(SI + k, SI + k, u, prec);
        }
    }
    if (bend)
        for (k = 0; k < 4; k++)
            arb_set_fmpz(B1 + k, ints.B + k);
    arb_set_fmpz(L10, &ints.L10);
    arb_set_fmpz(L11, &ints.L11);
    arb_set_fmpz(LI0, &ints.LI0);
    arb_set_fmpz(LI1, &ints.LI1);
    _term_ints_clear(&ints);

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

/* precomputed per point: the monomials alpha^2 and alpha alphaB;
   1 <= n <= CAPMOB_MAX_TERMS_LIMIT */
void
_capmob_self_term_fast(acb_t g, slong n, const capmob_params_t par, const acb_t a2,
                       const acb_t aab, const arb_t xn, slong prec)
{
    arb_struct W[4], d[5];
    arb_struct *U = W;
    arb_t t;
    acb_t num, den, w;
    slong k, m1 = 2 * n - 1;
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
    arb_mul_si(t, t, -n, prec);               /* nu = n(n+1): two factors, no word product */
    arb_mul_si(t, t, n + 1, prec);
    arb_div_si(t, t, m1, prec);
    acb_mul_arb(g, g, t, prec);

    for (k = 0; k < 4; k++)
        arb_clear(W + k);
    for (k = 0; k < 5; k++)
        arb_clear(d + k);
    arb_clear(t);
    acb_clear(num); acb_clear(den); acb_clear(w);
}
