/* The per-mode 2x2 linear system of SPEC.md for (A_{n-1}, E_n).

   Every row is a vector of coefficients of (u, v, x^n, x^{n+2}), u = A_{n-1},
   v = E_n, and means  row . (u, v, x^n, x^{n+2}) = 0.  All rows are scaled by
   d = (2n-1)(2n+3) so that the membrane-free parts are integers.

     X, Y, Z      the projected velocity combinations of SPEC.md,
     L1, L2       the fluid (left-hand) sides of the two traction equations,
     S1, S2       their shear parts (times alpha),
     B1, B2       their bending parts (times alphaB): B1 = nu(nu-2) X and
                  B2 = -(nu-2) nu^2 X = -nu B1.

   Because the bending parts of both equations are proportional to X,
     Row I  = nu*Eq1 + Eq2 = (nu L1 + L2) + alpha (nu S1 + S2)
   carries no alphaB at all, and we solve with
     Row II = Eq1 = L1 + alpha S1 + alphaB B1.
   This pairing also makes the limits exact (docs/self-mobility.md):
     alpha  = inf: Row I -> nu S1 + S2 (n >= 2), Row II -> S1;
     alphaB = inf: Row II -> B1 (n >= 2), i.e. X = 0.
   At n = 1, nu S1 + S2 = 0 and B1 = 0 identically, Row I reduces to
   6d A_0 = 0: the force-free A_0 = 0 of appendix forceFree. */

#include "modes/modes.h"

/* v = a*X[.] + c*Y[.] for 4-vectors of arb (a, c real balls). */
static void
_vec_lin2(arb_struct *v, const arb_t a, const arb_struct *X,
          const arb_t c, const arb_struct *Y, slong prec)
{
    slong k;
    arb_t t;
    arb_init(t);
    for (k = 0; k < 4; k++)
    {
        arb_mul(t, c, Y + k, prec);
        arb_addmul(t, a, X + k, prec);
        arb_swap(v + k, t);
    }
    arb_clear(t);
}

/* row = L + alpha*S (S may be NULL) + alphaB*B (B may be NULL). */
static void
_row(acb_struct *row, const arb_struct *L, const arb_struct *S, const acb_t alpha,
     const arb_struct *B, const acb_t alphaB, slong prec)
{
    slong k;
    acb_t t;
    acb_init(t);
    for (k = 0; k < 4; k++)
    {
        if (L != NULL)
            acb_set_arb(row + k, L + k);
        else
            acb_zero(row + k);
        if (S != NULL)
        {
            acb_mul_arb(t, alpha, S + k, prec);
            acb_add(row + k, row + k, t, prec);
        }
        if (B != NULL)
        {
            acb_mul_arb(t, alphaB, B + k, prec);
            acb_add(row + k, row + k, t, prec);
        }
    }
    acb_clear(t);
}

int
capmob_mode_solve(acb_t A, acb_t E, slong n, const capmob_params_t par,
                  const arb_t xn, slong prec)
{
    arb_struct X[4], Y[4], Z[4], S1[4], S2[4], SI[4], B1[4], L1[4], LI[4];
    acb_struct RI[4], RII[4];
    arb_t nu, cs, cy, xn2, t;
    acb_t det, cI, cII, w;
    slong k, m1 = 2 * n - 1, p3 = 2 * n + 3, p1 = 2 * n + 1;
    int status = CAPMOB_OK;
    /* which parts this model needs */
    int shear = par->has_shear, bend = par->has_bending;

    /* every slong below is linear in n: |2n+3| < 2^42 in this range */
    if (n < 1 || n > CAPMOB_MAX_TERMS_LIMIT)
    {
        acb_indeterminate(A);
        acb_indeterminate(E);
        return CAPMOB_ERR_INPUT;
    }

    for (k = 0; k < 4; k++)
    {
        arb_init(X + k); arb_init(Y + k); arb_init(Z + k); arb_init(S1 + k);
        arb_init(S2 + k); arb_init(SI + k); arb_init(B1 + k); arb_init(L1 + k);
        arb_init(LI + k); acb_init(RI + k); acb_init(RII + k);
    }
    arb_init(nu); arb_init(cs); arb_init(cy); arb_init(xn2); arb_init(t);
    acb_init(det); acb_init(cI); acb_init(cII); acb_init(w);

    arb_set_si(nu, n);
    arb_mul_si(nu, nu, n + 1, prec);               /* nu = n(n+1) */

    /* d*X, d*Y, d*Z with d = (2n-1)(2n+3) */
    arb_set_si(X + 0, -p3);
    arb_set_si(X + 1, m1); arb_mul_si(X + 1, X + 1, p3, prec);
    arb_set_si(X + 2, -p3);
    arb_set_si(X + 3, m1);
    if (shear)
    {
        arb_set_si(Y + 0, n - 2); arb_mul_si(Y + 0, Y + 0, p3, prec);
        arb_mul_si(Y + 1, X + 1, -n, prec);
        arb_set_si(Y + 2, -(n + 1)); arb_mul_si(Y + 2, Y + 2, p3, prec);
        arb_set_si(Y + 3, n + 3); arb_mul_si(Y + 3, Y + 3, m1, prec);

        arb_set_si(Z + 0, -n); arb_mul_si(Z + 0, Z + 0, p3, prec);
        arb_mul_si(Z + 1, X + 1, n + 2, prec);
        arb_set_si(Z + 2, n - 1); arb_mul_si(Z + 2, Z + 2, p3, prec);
        arb_set_si(Z + 3, -(n + 1)); arb_mul_si(Z + 3, Z + 3, m1, prec);

        /* S1 = (1+2C) nu X + (1 - (1+C) nu) Y,  S2 = -(1+2C) nu Z */
        arb_mul_2exp_si(cs, par->C, 1);
        arb_add_ui(cs, cs, 1, prec);
        arb_mul(cs, cs, nu, prec);
        arb_add_ui(cy, par->C, 1, prec);
        arb_mul(cy, cy, nu, prec);
        arb_sub_ui(cy, cy, 1, prec);
        arb_neg(cy, cy);
        _vec_lin2(S1, cs, X, cy, Y, prec);
        for (k = 0; k < 4; k++)
        {
            arb_mul(S2 + k, cs, Z + k, prec);
            arb_neg(S2 + k, S2 + k);
            arb_mul(SI + k, nu, S1 + k, prec);      /* SI = nu S1 + S2 */
            arb_add(SI + k, SI + k, S2 + k, prec);
        }
    }
    if (bend)
    {
        /* B1 = nu (nu - 2) X */
        arb_sub_ui(t, nu, 2, prec);
        arb_mul(t, t, nu, prec);
        for (k = 0; k < 4; k++)
            arb_mul(B1 + k, t, X + k, prec);
    }
    /* L1 = d (-(2n+1), (2n+1)(2n+3), 0, 0); nu L1 + L2 = d (2n+1) (3 - n^2, (n^2-1)(2n+3), 0, 0) */
    arb_mul_si(L1 + 0, X + 1, -p1, prec);
    arb_mul_si(L1 + 1, X + 1, p1, prec);
    arb_mul_si(L1 + 1, L1 + 1, p3, prec);
    arb_zero(L1 + 2); arb_zero(L1 + 3);
    arb_mul_si(LI + 0, X + 1, p1, prec);
    arb_mul_si(LI + 1, LI + 0, p3, prec);
    arb_set_si(t, n);
    arb_mul_si(t, t, n, prec);                     /* n^2, exact in a ball (no word product) */
    arb_sub_ui(t, t, 1, prec);
    arb_mul(LI + 1, LI + 1, t, prec);              /* n^2 - 1 */
    arb_sub_ui(t, t, 2, prec);
    arb_neg(t, t);
    arb_mul(LI + 0, LI + 0, t, prec);              /* 3 - n^2 */
    arb_zero(LI + 2); arb_zero(LI + 3);

    /* the two rows, with the limits taken as limits */
    if (par->alpha_inf)
    {
        if (n >= 2)
            _row(RI, SI, NULL, NULL, NULL, NULL, prec);
        else
            _row(RI, LI, NULL, NULL, NULL, NULL, prec);
        _row(RII, S1, NULL, NULL, NULL, NULL, prec);
    }
    else
    {
        _row(RI, LI, shear ? SI : NULL, par->alpha, NULL, NULL, prec);
        if (par->alphaB_inf && n >= 2)
            _row(RII, B1, NULL, NULL, NULL, NULL, prec);
        else
            _row(RII, L1, shear ? S1 : NULL, par->alpha,
                 (bend && !par->alphaB_inf) ? B1 : NULL, par->alphaB, prec);
    }

    /* move the x^n, x^{n+2} columns to the right-hand side */
    arb_mul(xn2, xn, par->y, prec);
    acb_mul_arb(cI, RI + 2, xn, prec);
    acb_mul_arb(w, RI + 3, xn2, prec);
    acb_add(cI, cI, w, prec);
    acb_neg(cI, cI);
    acb_mul_arb(cII, RII + 2, xn, prec);
    acb_mul_arb(w, RII + 3, xn2, prec);
    acb_add(cII, cII, w, prec);
    acb_neg(cII, cII);

    /* Cramer's rule */
    acb_mul(det, RI + 0, RII + 1, prec);
    acb_mul(w, RI + 1, RII + 0, prec);
    acb_sub(det, det, w, prec);
    if (acb_contains_zero(det))
    {
        acb_indeterminate(A);
        acb_indeterminate(E);
        status = CAPMOB_ERR_SINGULAR;
    }
    else
    {
        acb_mul(w, RI + 1, cII, prec);
        acb_mul(A, cI, RII + 1, prec);
        acb_sub(A, A, w, prec);
        acb_mul(w, cI, RII + 0, prec);
        acb_mul(E, RI + 0, cII, prec);
        acb_sub(E, E, w, prec);
        acb_inv(det, det, prec);
        acb_mul(A, A, det, prec);
        acb_mul(E, E, det, prec);
    }

    for (k = 0; k < 4; k++)
    {
        arb_clear(X + k); arb_clear(Y + k); arb_clear(Z + k); arb_clear(S1 + k);
        arb_clear(S2 + k); arb_clear(SI + k); arb_clear(B1 + k); arb_clear(L1 + k);
        arb_clear(LI + k); acb_clear(RI + k); acb_clear(RII + k);
    }
    arb_clear(nu); arb_clear(cs); arb_clear(cy); arb_clear(xn2); arb_clear(t);
    acb_clear(det); acb_clear(cI); acb_clear(cII); acb_clear(w);
    return status;
}
