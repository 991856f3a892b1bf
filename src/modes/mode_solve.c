/* The per-mode 2x2 linear system of docs/definitions.md for (A_{n-1}, E_n).

   Every row is a vector of coefficients of (u, v, x^n, x^{n+2}), u = A_{n-1},
   v = E_n, and means  row . (u, v, x^n, x^{n+2}) = 0.  All rows are scaled by
   d = (2n-1)(2n+3) so that the membrane-free parts are integers.

     X, Y, Z      the projected velocity combinations of docs/definitions.md,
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

/* The real row vectors of mode n, all scaled by d = (2n-1)(2n+3); parts the
   model lacks are left untouched (zero). */
typedef struct
{
    arb_struct X[4], Y[4], Z[4], S1[4], SI[4], B1[4], L1[4], LI[4];
}
mode_rows_t;

static void
_rows_init(mode_rows_t *R)
{
    int k;
    for (k = 0; k < 4; k++)
    {
        arb_init(R->X + k); arb_init(R->Y + k); arb_init(R->Z + k); arb_init(R->S1 + k);
        arb_init(R->SI + k); arb_init(R->B1 + k); arb_init(R->L1 + k); arb_init(R->LI + k);
    }
}

static void
_rows_clear(mode_rows_t *R)
{
    int k;
    for (k = 0; k < 4; k++)
    {
        arb_clear(R->X + k); arb_clear(R->Y + k); arb_clear(R->Z + k); arb_clear(R->S1 + k);
        arb_clear(R->SI + k); arb_clear(R->B1 + k); arb_clear(R->L1 + k); arb_clear(R->LI + k);
    }
}

/* d X always, d Y and d Z for a shear membrane; every slong here is linear
   in n (|2n+3| < 2^42 for n <= CAPMOB_MAX_TERMS_LIMIT) */
static void
_rows_xyz(mode_rows_t *R, slong n, int shear, slong prec)
{
    slong m1 = 2 * n - 1, p3 = 2 * n + 3;
    arb_set_si(R->X + 0, -p3);
    arb_set_si(R->X + 1, m1); arb_mul_si(R->X + 1, R->X + 1, p3, prec);
    arb_set_si(R->X + 2, -p3);
    arb_set_si(R->X + 3, m1);
    if (!shear)
        return;
    arb_set_si(R->Y + 0, n - 2); arb_mul_si(R->Y + 0, R->Y + 0, p3, prec);
    arb_mul_si(R->Y + 1, R->X + 1, -n, prec);
    arb_set_si(R->Y + 2, -(n + 1)); arb_mul_si(R->Y + 2, R->Y + 2, p3, prec);
    arb_set_si(R->Y + 3, n + 3); arb_mul_si(R->Y + 3, R->Y + 3, m1, prec);
    arb_set_si(R->Z + 0, -n); arb_mul_si(R->Z + 0, R->Z + 0, p3, prec);
    arb_mul_si(R->Z + 1, R->X + 1, n + 2, prec);
    arb_set_si(R->Z + 2, n - 1); arb_mul_si(R->Z + 2, R->Z + 2, p3, prec);
    arb_set_si(R->Z + 3, -(n + 1)); arb_mul_si(R->Z + 3, R->Z + 3, m1, prec);
}

/* S1 = (1+2C) nu X + (1 - (1+C) nu) Y,  S2 = -(1+2C) nu Z,  SI = nu S1 + S2 */
static void
_rows_shear(mode_rows_t *R, const arb_t nu, const capmob_params_t par, slong prec)
{
    arb_t cs, cy, t;
    int k;
    arb_init(cs); arb_init(cy); arb_init(t);
    arb_mul_2exp_si(cs, par->C, 1);
    arb_add_ui(cs, cs, 1, prec);
    arb_mul(cs, cs, nu, prec);
    arb_add_ui(cy, par->C, 1, prec);
    arb_mul(cy, cy, nu, prec);
    arb_sub_ui(cy, cy, 1, prec);
    arb_neg(cy, cy);
    _vec_lin2(R->S1, cs, R->X, cy, R->Y, prec);
    for (k = 0; k < 4; k++)
    {
        arb_mul(t, cs, R->Z + k, prec);                 /* -S2 */
        arb_mul(R->SI + k, nu, R->S1 + k, prec);
        arb_sub(R->SI + k, R->SI + k, t, prec);
    }
    arb_clear(cs); arb_clear(cy); arb_clear(t);
}

/* B1 = nu (nu - 2) X */
static void
_rows_bend(mode_rows_t *R, const arb_t nu, slong prec)
{
    arb_t t;
    int k;
    arb_init(t);
    arb_sub_ui(t, nu, 2, prec);
    arb_mul(t, t, nu, prec);
    for (k = 0; k < 4; k++)
        arb_mul(R->B1 + k, t, R->X + k, prec);
    arb_clear(t);
}

/* L1 = d (-(2n+1), (2n+1)(2n+3), 0, 0);
   nu L1 + L2 = d (2n+1) (3 - n^2, (n^2-1)(2n+3), 0, 0) */
static void
_rows_fluid(mode_rows_t *R, slong n, slong prec)
{
    slong p1 = 2 * n + 1, p3 = 2 * n + 3;
    arb_t t;
    arb_init(t);
    arb_mul_si(R->L1 + 0, R->X + 1, -p1, prec);
    arb_mul_si(R->L1 + 1, R->X + 1, p1, prec);
    arb_mul_si(R->L1 + 1, R->L1 + 1, p3, prec);
    arb_zero(R->L1 + 2); arb_zero(R->L1 + 3);
    arb_mul_si(R->LI + 0, R->X + 1, p1, prec);
    arb_mul_si(R->LI + 1, R->LI + 0, p3, prec);
    arb_set_si(t, n);
    arb_mul_si(t, t, n, prec);                     /* n^2, exact in a ball (no word product) */
    arb_sub_ui(t, t, 1, prec);
    arb_mul(R->LI + 1, R->LI + 1, t, prec);        /* n^2 - 1 */
    arb_sub_ui(t, t, 2, prec);
    arb_neg(t, t);
    arb_mul(R->LI + 0, R->LI + 0, t, prec);        /* 3 - n^2 */
    arb_zero(R->LI + 2); arb_zero(R->LI + 3);
    arb_clear(t);
}

/* the two rows to solve, with the limits taken as limits */
static void
_rows_pick(acb_struct *RI, acb_struct *RII, const mode_rows_t *R, slong n, const capmob_params_t par, slong prec)
{
    int shear = par->has_shear, bend = par->has_bending;
    if (par->alpha_inf)
    {
        _row(RI, n >= 2 ? R->SI : R->LI, NULL, NULL, NULL, NULL, prec);
        _row(RII, R->S1, NULL, NULL, NULL, NULL, prec);
        return;
    }
    _row(RI, R->LI, shear ? R->SI : NULL, par->alpha, NULL, NULL, prec);
    if (par->alphaB_inf && n >= 2)
        _row(RII, R->B1, NULL, NULL, NULL, NULL, prec);
    else
        _row(RII, R->L1, shear ? R->S1 : NULL, par->alpha,
             (bend && !par->alphaB_inf) ? R->B1 : NULL, par->alphaB, prec);
}

/* Cramer's rule for (A, E), the x^n and x^{n+2} columns moved to the right */
static int
_cramer(acb_t A, acb_t E, const acb_struct *RI, const acb_struct *RII, const capmob_params_t par,
        const arb_t xn, slong prec)
{
    acb_t det, cI, cII, w;
    arb_t xn2;
    int status = CAPMOB_OK;
    acb_init(det); acb_init(cI); acb_init(cII); acb_init(w); arb_init(xn2);
    arb_mul(xn2, xn, par->y, prec);
    acb_mul_arb(cI, RI + 2, xn, prec);
    acb_mul_arb(w, RI + 3, xn2, prec);
    acb_add(cI, cI, w, prec);
    acb_neg(cI, cI);
    acb_mul_arb(cII, RII + 2, xn, prec);
    acb_mul_arb(w, RII + 3, xn2, prec);
    acb_add(cII, cII, w, prec);
    acb_neg(cII, cII);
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
    acb_clear(det); acb_clear(cI); acb_clear(cII); acb_clear(w); arb_clear(xn2);
    return status;
}

int
capmob_mode_solve(acb_t A, acb_t E, slong n, const capmob_params_t par,
                  const arb_t xn, slong prec)
{
    mode_rows_t R;
    acb_struct RI[4], RII[4];
    arb_t nu;
    int k, status;

    if (n < 1 || n > CAPMOB_MAX_TERMS_LIMIT)
    {
        acb_indeterminate(A);
        acb_indeterminate(E);
        return CAPMOB_ERR_INPUT;
    }
    _rows_init(&R);
    for (k = 0; k < 4; k++)
    {
        acb_init(RI + k); acb_init(RII + k);
    }
    arb_init(nu);
    arb_set_si(nu, n);
    arb_mul_si(nu, nu, n + 1, prec);               /* nu = n(n+1) */
    _rows_xyz(&R, n, par->has_shear, prec);
    if (par->has_shear)
        _rows_shear(&R, nu, par, prec);
    if (par->has_bending)
        _rows_bend(&R, nu, prec);
    _rows_fluid(&R, n, prec);
    _rows_pick(RI, RII, &R, n, par, prec);
    status = _cramer(A, E, RI, RII, par, xn, prec);
    _rows_clear(&R);
    for (k = 0; k < 4; k++)
    {
        acb_clear(RI + k); acb_clear(RII + k);
    }
    arb_clear(nu);
    return status;
}
