/* The MPFR/MPC engine: the same physics in plain multiprecision floating
   point (mpfr_t, mpc_t), without balls and independent of Arb and of the Arb
   code's formulation.  It is the second opinion: tests/reference.sh runs it at
   high precision against the certified tables, so that an error in how the
   Arb code is written and an error in the formulas can be told apart.

   Written from docs/definitions.md directly: for each mode, the two traction equations
   Eq1, Eq2 in (A_{n-1}, E_n) are solved as they stand (Cramer's rule on the
   2x2 system of Eq1 and Eq2; the Arb code pairs nu Eq1 + Eq2 instead), except
   for the limits, where the equation that carries the infinite parameter is
   replaced by its coefficient of that parameter (and at n = 1, where the
   alpha parts of Eq1 and Eq2 are proportional, Eq2 + 2 Eq1 = 6 A_0 is used).
   The series are summed until a term is below 2^-prec of the partial sum for
   three terms running; the radius reported is an estimate (certified = 0):
   the last term times the observed ratio over one minus it.  The planar
   references use E_n(z) from its power series (|z| < 40 bits' worth) or its
   continued fraction (Lentz) otherwise. */

#include <math.h>
#include <string.h>
#include <mpfr.h>
#include <mpc.h>
#include <gmp.h>
#include "mpfr/mpfr.h"

#define RND MPC_RNDNN
#define RNDR MPFR_RNDN

typedef struct
{
    mpfr_t b, h, C, x, y;
    mpc_t alpha, alphaB;
    int ainf, binf, shear, bend;
    mpfr_t ct, st;
    int pole;
    mpfr_prec_t prec;
}
mp_par_t;

static void
_q(mpfr_t r, const fmpq_t q)
{
    mpq_t m;
    mpq_init(m);
    fmpq_get_mpq(m, q);
    mpfr_set_q(r, m, RNDR);
    mpq_clear(m);
}

static void
_par_init(mp_par_t *P, const capmob_point_t p, mpfr_prec_t prec)
{
    fmpq_t t;
    mpfr_t pi;
    fmpq_init(t);
    P->prec = prec;
    mpfr_inits2(prec, P->b, P->h, P->C, P->x, P->y, P->ct, P->st, pi, (mpfr_ptr) 0);
    mpc_init2(P->alpha, prec);
    mpc_init2(P->alphaB, prec);
    _q(P->b, p->b);
    _q(P->h, p->h);
    _q(P->C, p->C);
    fmpq_add_si(t, p->h, 1);
    fmpq_inv(t, t);
    _q(P->x, t);
    mpfr_sqr(P->y, P->x, RNDR);
    P->ainf = p->alpha_inf;
    P->binf = p->alphaB_inf;
    _q(mpc_realref(P->alpha), p->alpha_re);
    _q(mpc_imagref(P->alpha), p->alpha_im);
    _q(mpc_realref(P->alphaB), p->alphaB_re);
    _q(mpc_imagref(P->alphaB), p->alphaB_im);
    mpfr_const_pi(pi, RNDR);
    if (p->over_pi)
    {
        mpc_div_fr(P->alpha, P->alpha, pi, RND);
        mpc_div_fr(P->alphaB, P->alphaB, pi, RND);
    }
    P->shear = P->ainf || !(mpfr_zero_p(mpc_realref(P->alpha)) && mpfr_zero_p(mpc_imagref(P->alpha)));
    P->bend = P->binf || !(mpfr_zero_p(mpc_realref(P->alphaB)) && mpfr_zero_p(mpc_imagref(P->alphaB)));
    /* theta, with the poles exact */
    P->pole = 0;
    if (fmpq_is_zero(p->theta))
    {
        mpfr_set_ui(P->ct, 1, RNDR);
        mpfr_set_ui(P->st, 0, RNDR);
        P->pole = 1;
    }
    else if (p->theta_pi && fmpq_is_one(p->theta))
    {
        mpfr_set_si(P->ct, -1, RNDR);
        mpfr_set_ui(P->st, 0, RNDR);
        P->pole = 1;
    }
    else
    {
        mpfr_t th;
        mpfr_init2(th, prec);
        _q(th, p->theta);
        if (p->theta_pi)
            mpfr_mul(th, th, pi, RNDR);
        mpfr_sin_cos(P->st, P->ct, th, RNDR);
        mpfr_clear(th);
    }
    mpfr_clear(pi);
    fmpq_clear(t);
}

static void
_par_clear(mp_par_t *P)
{
    mpfr_clears(P->b, P->h, P->C, P->x, P->y, P->ct, P->st, (mpfr_ptr) 0);
    mpc_clear(P->alpha);
    mpc_clear(P->alphaB);
}

/* The traction equations of mode n as coefficient vectors over
   (u, v, x^n, x^{n+2}), u = A_{n-1}, v = E_n, written as they stand:
   Eq1 = L1 + alpha S1 + alphaB B1, Eq2 = L2 + alpha S2 + alphaB B2, all "= 0". */
typedef struct
{
    mpfr_t L1[4], L2[4], S1[4], S2[4], B1[4], B2[4];
    mpz_t nu;
}
mp_eqs_t;

static void
_eqs_init(mp_eqs_t *Q, mpfr_prec_t pr)
{
    int k;
    for (k = 0; k < 4; k++)
        mpfr_inits2(pr, Q->L1[k], Q->L2[k], Q->S1[k], Q->S2[k], Q->B1[k], Q->B2[k], (mpfr_ptr) 0);
    mpz_init(Q->nu);
}

static void
_eqs_clear(mp_eqs_t *Q)
{
    int k;
    for (k = 0; k < 4; k++)
        mpfr_clears(Q->L1[k], Q->L2[k], Q->S1[k], Q->S2[k], Q->B1[k], Q->B2[k], (mpfr_ptr) 0);
    mpz_clear(Q->nu);
}

/* X, Y, Z, the projected velocity combinations */
static void
_xyz(mpfr_t *X, mpfr_t *Y, mpfr_t *Z, long n)
{
    /* X = v - u/(2n-1) - x^n/(2n-1) + x^{n+2}/(2n+3) */
    mpfr_set_si(X[0], -1, RNDR); mpfr_div_si(X[0], X[0], 2 * n - 1, RNDR);
    mpfr_set_ui(X[1], 1, RNDR);
    mpfr_set(X[2], X[0], RNDR);
    mpfr_set_ui(X[3], 1, RNDR); mpfr_div_si(X[3], X[3], 2 * n + 3, RNDR);
    /* Y = (n-2)/(2n-1) u - n v - (n+1)/(2n-1) x^n + (n+3)/(2n+3) x^{n+2} */
    mpfr_set_si(Y[0], n - 2, RNDR); mpfr_div_si(Y[0], Y[0], 2 * n - 1, RNDR);
    mpfr_set_si(Y[1], -n, RNDR);
    mpfr_set_si(Y[2], -(n + 1), RNDR); mpfr_div_si(Y[2], Y[2], 2 * n - 1, RNDR);
    mpfr_set_si(Y[3], n + 3, RNDR); mpfr_div_si(Y[3], Y[3], 2 * n + 3, RNDR);
    /* Z = -n/(2n-1) u + (n+2) v + (n-1)/(2n-1) x^n - (n+1)/(2n+3) x^{n+2} */
    mpfr_set_si(Z[0], -n, RNDR); mpfr_div_si(Z[0], Z[0], 2 * n - 1, RNDR);
    mpfr_set_si(Z[1], n + 2, RNDR);
    mpfr_set_si(Z[2], n - 1, RNDR); mpfr_div_si(Z[2], Z[2], 2 * n - 1, RNDR);
    mpfr_set_si(Z[3], -(n + 1), RNDR); mpfr_div_si(Z[3], Z[3], 2 * n + 3, RNDR);
}

/* L1 = (2n+1)((2n+3) v - u),  S1 = (1+2C) nu X + (1-(1+C) nu) Y,  B1 = -nu(2-nu) X
   L2 = (2n+1)(n+3) u - (2n+1)(n+1)(2n+3) v,  S2 = -(1+2C) nu Z,  B2 = -(n-1)(n+2) nu^2 X;
   the integer factors exact in mpz: products of n leave a word (and a
   double's 53 bits) long before the largest n a sum reaches */
static void
_eqs(mp_eqs_t *Q, long n, const mp_par_t *P)
{
    mpfr_t X[4], Y[4], Z[4], t, cs, cy;
    mpz_t b1, b2, z;
    int k;
    for (k = 0; k < 4; k++)
        mpfr_inits2(P->prec, X[k], Y[k], Z[k], (mpfr_ptr) 0);
    mpfr_inits2(P->prec, t, cs, cy, (mpfr_ptr) 0);
    mpz_inits(b1, b2, z, (mpz_ptr) 0);
    mpz_set_si(Q->nu, n);
    mpz_mul_si(Q->nu, Q->nu, n + 1);                    /* nu = n(n+1) */
    mpz_sub_ui(b1, Q->nu, 2);
    mpz_mul(b1, b1, Q->nu);                             /* -nu(2-nu) */
    mpz_set_si(b2, -(n - 1));
    mpz_mul_si(b2, b2, n + 2);
    mpz_mul(b2, b2, Q->nu);
    mpz_mul(b2, b2, Q->nu);                             /* -(n-1)(n+2) nu^2 */
    _xyz(X, Y, Z, n);
    mpfr_mul_ui(cs, P->C, 2, RNDR); mpfr_add_ui(cs, cs, 1, RNDR); mpfr_mul_z(cs, cs, Q->nu, RNDR);
    mpfr_add_ui(cy, P->C, 1, RNDR); mpfr_mul_z(cy, cy, Q->nu, RNDR); mpfr_ui_sub(cy, 1, cy, RNDR);
    for (k = 0; k < 4; k++)
    {
        mpfr_set_ui(Q->L1[k], 0, RNDR);
        mpfr_set_ui(Q->L2[k], 0, RNDR);
        mpfr_mul(Q->S1[k], cs, X[k], RNDR);
        mpfr_mul(t, cy, Y[k], RNDR);
        mpfr_add(Q->S1[k], Q->S1[k], t, RNDR);
        mpfr_mul(Q->S2[k], cs, Z[k], RNDR);
        mpfr_neg(Q->S2[k], Q->S2[k], RNDR);
        mpfr_mul_z(Q->B1[k], X[k], b1, RNDR);
        mpfr_mul_z(Q->B2[k], X[k], b2, RNDR);
    }
    mpfr_set_si(Q->L1[0], -(2 * n + 1), RNDR);
    mpz_set_si(z, 2 * n + 1);
    mpz_mul_si(z, z, 2 * n + 3);
    mpfr_set_z(Q->L1[1], z, RNDR);                      /* (2n+1)(2n+3) */
    mpz_set_si(z, 2 * n + 1);
    mpz_mul_si(z, z, n + 3);
    mpfr_set_z(Q->L2[0], z, RNDR);                      /* (2n+1)(n+3) */
    mpz_set_si(z, -(2 * n + 1));
    mpz_mul_si(z, z, n + 1);
    mpz_mul_si(z, z, 2 * n + 3);
    mpfr_set_z(Q->L2[1], z, RNDR);                      /* -(2n+1)(n+1)(2n+3) */
    for (k = 0; k < 4; k++)
        mpfr_clears(X[k], Y[k], Z[k], (mpfr_ptr) 0);
    mpfr_clears(t, cs, cy, (mpfr_ptr) 0);
    mpz_clears(b1, b2, z, (mpz_ptr) 0);
}

/* the rows to solve, with the limits: alpha -> inf, each equation by its
   alpha coefficient (at n = 1 those are proportional, S2 = -2 S1, and
   Eq2 + 2 Eq1 = 6 A_0 replaces Eq2); alphaB -> inf, Eq1 by its alphaB
   coefficient (X = 0) and for Eq2 the combination free of alphaB, nu Eq1 + Eq2 */
static void
_rows(mpc_t *r1, mpc_t *r2, const mp_eqs_t *Q, long n, const mp_par_t *P)
{
    mpfr_t t;
    mpc_t w;
    int k;
    mpfr_init2(t, P->prec);
    mpc_init2(w, P->prec);
    for (k = 0; k < 4; k++)
    {
        if (P->ainf)
        {
            mpc_set_fr(r1[k], Q->S1[k], RND);
            if (n == 1)
            {
                mpfr_mul_ui(t, Q->L1[k], 2, RNDR);
                mpfr_add(t, t, Q->L2[k], RNDR);
                mpc_set_fr(r2[k], t, RND);
            }
            else
                mpc_set_fr(r2[k], Q->S2[k], RND);
            continue;
        }
        mpc_set_fr(r1[k], Q->L1[k], RND);
        mpc_set_fr(r2[k], Q->L2[k], RND);
        if (P->shear)
        {
            mpc_mul_fr(w, P->alpha, Q->S1[k], RND); mpc_add(r1[k], r1[k], w, RND);
            mpc_mul_fr(w, P->alpha, Q->S2[k], RND); mpc_add(r2[k], r2[k], w, RND);
        }
        if (P->bend && !P->binf)
        {
            mpc_mul_fr(w, P->alphaB, Q->B1[k], RND); mpc_add(r1[k], r1[k], w, RND);
            mpc_mul_fr(w, P->alphaB, Q->B2[k], RND); mpc_add(r2[k], r2[k], w, RND);
        }
    }
    if (P->binf && n >= 2)
        for (k = 0; k < 4; k++)
        {
            mpfr_set_z(t, Q->nu, RNDR);
            mpc_mul_fr(w, r1[k], t, RND);
            mpc_add(r2[k], r2[k], w, RND);
            mpc_set_fr(r1[k], Q->B1[k], RND);
        }
    mpfr_clear(t);
    mpc_clear(w);
}

/* Cramer's rule, the x^n, x^{n+2} columns on the right-hand side */
static void
_cramer(mpc_t A, mpc_t E, mpc_t *r1, mpc_t *r2, const mp_par_t *P, const mpfr_t xn)
{
    mpfr_t t;
    mpc_t w, det, c1, c2;
    mpfr_init2(t, P->prec);
    mpc_init2(w, P->prec); mpc_init2(det, P->prec); mpc_init2(c1, P->prec); mpc_init2(c2, P->prec);
    mpfr_mul(t, xn, P->y, RNDR);
    mpc_mul_fr(c1, r1[2], xn, RND); mpc_mul_fr(w, r1[3], t, RND); mpc_add(c1, c1, w, RND); mpc_neg(c1, c1, RND);
    mpc_mul_fr(c2, r2[2], xn, RND); mpc_mul_fr(w, r2[3], t, RND); mpc_add(c2, c2, w, RND); mpc_neg(c2, c2, RND);
    mpc_mul(det, r1[0], r2[1], RND);
    mpc_mul(w, r1[1], r2[0], RND);
    mpc_sub(det, det, w, RND);
    mpc_mul(A, c1, r2[1], RND);
    mpc_mul(w, r1[1], c2, RND);
    mpc_sub(A, A, w, RND);
    mpc_div(A, A, det, RND);
    mpc_mul(E, r1[0], c2, RND);
    mpc_mul(w, c1, r2[0], RND);
    mpc_sub(E, E, w, RND);
    mpc_div(E, E, det, RND);
    mpfr_clear(t);
    mpc_clear(w); mpc_clear(det); mpc_clear(c1); mpc_clear(c2);
}

/* Solve mode n: A = A_{n-1}, E = E_n, given xn = x^n. */
static void
_mode(mpc_t A, mpc_t E, long n, const mp_par_t *P, const mpfr_t xn)
{
    mp_eqs_t Q;
    mpc_t r1[4], r2[4];
    int k;
    _eqs_init(&Q, P->prec);
    for (k = 0; k < 4; k++)
    {
        mpc_init2(r1[k], P->prec);
        mpc_init2(r2[k], P->prec);
    }
    _eqs(&Q, n, P);
    _rows(r1, r2, &Q, n, P);
    _cramer(A, E, r1, r2, P, xn);
    for (k = 0; k < 4; k++)
    {
        mpc_clear(r1[k]);
        mpc_clear(r2[k]);
    }
    _eqs_clear(&Q);
}

/* |z| as a double */
static double
_abs_d(const mpc_t z)
{
    return hypot(mpfr_get_d(mpc_realref(z), RNDR), mpfr_get_d(mpc_imagref(z), RNDR));
}

static int
_series(mpc_t res, double *rad, long *terms, int quantity, const mp_par_t *P, long max_terms)
{
    mpfr_prec_t pr = P->prec;
    mpc_t A, E, g, s, a, b, t;
    mpfr_t xn, Pm, Pn, dPm, dPn, u;
    long n, small = 0;
    double last = 0, prev = 0, eps = ldexp(1.0, -(int) pr), absum = 0;
    mpc_init2(A, pr); mpc_init2(E, pr); mpc_init2(g, pr); mpc_init2(s, pr);
    mpc_init2(a, pr); mpc_init2(b, pr); mpc_init2(t, pr);
    mpfr_inits2(pr, xn, Pm, Pn, dPm, dPn, u, (mpfr_ptr) 0);
    mpc_set_ui(s, 0, RND);
    mpfr_set_ui(xn, 1, RNDR);
    mpfr_set_ui(Pm, 1, RNDR); mpfr_set(Pn, P->ct, RNDR);       /* P_0, P_1 */
    mpfr_set_ui(dPm, 0, RNDR); mpfr_set_ui(dPn, 1, RNDR);      /* P'_0, P'_1 */
    for (n = 1; n <= max_terms; n++)
    {
        double ga;
        mpfr_mul(xn, xn, P->x, RNDR);
        if (n >= 2)
        {
            /* (n P_n = (2n-1) t P_{n-1} - (n-1) P_{n-2}), P'_n = P'_{n-2} + (2n-1) P_{n-1} */
            mpfr_mul(u, P->ct, Pn, RNDR);
            mpfr_mul_si(u, u, 2 * n - 1, RNDR);
            mpfr_mul_si(Pm, Pm, n - 1, RNDR);
            mpfr_sub(u, u, Pm, RNDR);
            mpfr_div_si(u, u, n, RNDR);
            mpfr_mul_si(Pm, Pn, 2 * n - 1, RNDR);
            mpfr_add(dPm, dPm, Pm, RNDR);                       /* P'_n */
            mpfr_swap(dPm, dPn);
            mpfr_set(Pm, Pn, RNDR);
            mpfr_set(Pn, u, RNDR);
        }
        _mode(A, E, n, P, xn);
        if (quantity == CAPMOB_SELF)
        {
            /* g_n = nu [A_{n-1} x^n/(2n-1) - E_n x^{n+2}] */
            mpc_mul_fr(g, A, xn, RND);
            mpc_div_ui(g, g, 2 * n - 1, RND);
            mpfr_mul(u, xn, P->y, RNDR);
            mpc_mul_fr(t, E, u, RND);
            mpc_sub(g, g, t, RND);
            mpc_mul_ui(g, g, n, RND);
            mpc_mul_ui(g, g, n + 1, RND);
        }
        else
        {
            /* a_n = A - (2n+1) E + 2 x^{n+2}/(2n+3);
               b_n = -(n+1)(2n+1)/(2(2n-1)) A + (n+1)(2n+3)/2 E - (n+1)/(2n-1) x^n */
            mpc_mul_ui(t, E, 2 * n + 1, RND);
            mpc_sub(a, A, t, RND);
            mpfr_mul(u, xn, P->y, RNDR);
            mpfr_mul_ui(u, u, 2, RNDR);
            mpfr_div_ui(u, u, 2 * n + 3, RNDR);
            mpc_add_fr(a, a, u, RND);
            mpc_mul_si(b, A, -(n + 1), RND);            /* one linear factor at a time */
            mpc_mul_si(b, b, 2 * n + 1, RND);
            mpc_div_ui(b, b, 2 * (2 * n - 1), RND);
            mpc_mul_ui(t, E, n + 1, RND);
            mpc_mul_ui(t, t, 2 * n + 3, RND);
            mpc_div_ui(t, t, 2, RND);
            mpc_add(b, b, t, RND);
            mpfr_mul_ui(u, xn, n + 1, RNDR);
            mpfr_div_ui(u, u, 2 * n - 1, RNDR);
            mpc_sub_fr(b, b, u, RND);
            if (quantity == CAPMOB_UR)
            {
                mpc_mul_ui(g, a, n, RND);
                mpc_mul_ui(g, g, n + 1, RND);
                mpc_div_ui(g, g, 2, RND);
                mpc_mul_ui(t, b, n, RND);
                mpc_add(g, g, t, RND);
                mpc_mul_fr(g, g, Pn, RND);
            }
            else
            {
                mpc_mul_ui(g, a, n + 3, RND);
                mpc_div_ui(g, g, 2, RND);
                mpc_add(g, g, b, RND);
                mpfr_mul(u, P->st, dPn, RNDR);
                mpfr_neg(u, u, RNDR);
                mpc_mul_fr(g, g, u, RND);
            }
        }
        mpc_add(s, s, g, RND);
        ga = _abs_d(g);
        absum += ga;
        prev = last;
        last = ga;
        /* stop when three terms running are below eps |s| (terms decay geometrically) */
        if (ga <= eps * _abs_d(s) && n > 4)
        {
            if (++small >= 3)
                break;
        }
        else
            small = 0;
    }
    if (quantity == CAPMOB_SELF)
    {
        mpfr_mul_ui(u, P->b, 3, RNDR);
        mpfr_div_ui(u, u, 4, RNDR);
        mpc_mul_fr(res, s, u, RND);
        last *= mpfr_get_d(u, RNDR);
        absum *= mpfr_get_d(u, RNDR);
    }
    else
        mpc_neg(res, s, RND);
    {
        double r = prev > 0 ? last / prev : 0.5;
        if (!(r < 1))
            r = 0.99;
        /* an estimate: the geometric tail from the last terms, a few ulps of
           the value, and the rounding of n terms whose moduli sum to absum
           (the Legendre recurrences lose about n ulps by term n; U_theta
           near a pole at h = 2e-3 was 270 times past the first two alone,
           tests/t-double-honest.c) */
        *rad = last * r / (1 - r) + _abs_d(res) * ldexp(1.0, 10 - (int) pr)
            + absum * (double) n * ldexp(1.0, 4 - (int) pr);
    }
    *terms = n;
    mpc_clear(A); mpc_clear(E); mpc_clear(g); mpc_clear(s); mpc_clear(a); mpc_clear(b); mpc_clear(t);
    mpfr_clears(xn, Pm, Pn, dPm, dPn, u, (mpfr_ptr) 0);
    return n <= max_terms ? CAPMOB_OK : CAPMOB_ERR_TOLERANCE;
}

/* E_s(z) e^z for |arg z| < pi, integer s >= 1: for small |z|, E_1 from its
   series and E_{k+1} = (e^{-z} - z E_k)/k upward; for large |z|, the
   continued fraction of E_s directly. */
static void
_eexpint(mpc_t r, long s, const mpc_t z, mpfr_prec_t pr)
{
    mpc_t e1, t, ez, del;
    mpfr_t ab;
    long k;
    mpc_init2(e1, pr); mpc_init2(t, pr); mpc_init2(ez, pr); mpc_init2(del, pr);
    mpfr_init2(ab, pr);
    mpc_abs(ab, z, RNDR);
    if (mpfr_cmp_d(ab, 2.0 + pr / 16.0) < 0)
    {
        /* E_1(z) = -gamma - log z - sum_{k>=1} (-z)^k/(k k!) ; run at twice the precision
           against the cancellation for |z| up to ~pr/16 */
        mpfr_prec_t wp = 2 * pr + 20;
        mpc_t s1, term, lz;
        mpfr_t g2;
        mpc_init2(s1, wp); mpc_init2(term, wp); mpc_init2(lz, wp);
        mpfr_init2(g2, wp);
        mpc_set_ui(s1, 0, RND);
        mpc_set(term, z, RND);
        mpc_neg(term, term, RND);                 /* (-z)^1/1! */
        for (k = 1; k < 100000; k++)
        {
            mpc_div_ui(t, term, k, RND);
            mpc_add(s1, s1, t, RND);
            mpc_mul(term, term, z, RND);
            mpc_neg(term, term, RND);
            mpc_div_ui(term, term, k + 1, RND);
            mpc_abs(ab, term, RNDR);
            if (mpfr_zero_p(ab) || mpfr_get_exp(ab) < -(long) wp - 10)
                break;
        }
        mpfr_const_euler(g2, RNDR);
        mpc_log(lz, z, RND);
        mpc_add(s1, s1, lz, RND);
        mpc_add_fr(s1, s1, g2, RND);
        mpc_neg(e1, s1, RND);
        mpc_exp(ez, z, RND);
        mpc_mul(e1, e1, ez, RND);                  /* e^z E_1(z) */
        mpc_clear(s1); mpc_clear(term); mpc_clear(lz);
        mpfr_clear(g2);
    }
    else
    {
        /* e^z E_s(z) = 1/(b0 + K(a_k/b_k)), b0 = z + s, a_k = -k(s+k-1), b_k = z + s + 2k
           (the continued fraction of E_s, used for E_s itself: the upward
           recurrence from E_1 cancels badly for large |z|), modified Lentz */
        mpc_t fl, cl, dl, bk;
        mpc_init2(fl, pr); mpc_init2(cl, pr); mpc_init2(dl, pr); mpc_init2(bk, pr);
        mpc_add_ui(fl, z, s, RND);
        mpc_set(cl, fl, RND);
        mpc_set_ui(dl, 0, RND);
        for (k = 1; k < 10000000; k++)
        {
            long ak = -k * (s + k - 1);
            mpc_add_ui(bk, z, s + 2 * k, RND);
            mpc_mul_si(t, dl, ak, RND);
            mpc_add(t, t, bk, RND);
            mpc_ui_div(dl, 1, t, RND);
            mpc_set_si(t, ak, RND);
            mpc_div(t, t, cl, RND);
            mpc_add(cl, bk, t, RND);
            mpc_mul(del, cl, dl, RND);
            mpc_mul(fl, fl, del, RND);
            mpc_sub_ui(del, del, 1, RND);
            mpc_abs(ab, del, RNDR);
            if (mpfr_zero_p(ab) || mpfr_get_exp(ab) < -(long) pr - 4)
                break;
        }
        mpc_ui_div(r, 1, fl, RND);
        mpc_clear(fl); mpc_clear(cl); mpc_clear(dl); mpc_clear(bk);
        goto done;
    }
    /* e^z E_{k+1} = (1 - z e^z E_k)/k */
    mpc_set(r, e1, RND);
    for (k = 1; k < s; k++)
    {
        mpc_mul(t, z, r, RND);
        mpc_ui_sub(t, 1, t, RND);
        mpc_div_ui(r, t, k, RND);
    }
done:
    mpc_clear(e1); mpc_clear(t); mpc_clear(ez); mpc_clear(del);
    mpfr_clear(ab);
}

/* the reduced shear frequency beta (from the physical inputs: 12 eta omega h~/((1+C) kS)) */
static void
_planar_beta(mpfr_t beta, const capmob_point_t p, const mpfr_t pi)
{
    fmpq_t r, q;
    if (!p->phys)
    {
        _q(beta, p->beta);
        return;
    }
    fmpq_init(r); fmpq_init(q);
    fmpq_mul(r, p->h, p->a);
    fmpq_mul(r, r, p->eta);
    fmpq_mul(r, r, p->freq);
    fmpq_div(r, r, p->kS);
    fmpq_add_si(q, p->C, 1);
    fmpq_div(r, r, q);
    _q(beta, r);
    mpfr_mul_ui(beta, beta, 12, RNDR);
    if (p->freq_is_f)
    {
        mpfr_mul(beta, beta, pi, RNDR);
        mpfr_mul_ui(beta, beta, 2, RNDR);
    }
    fmpq_clear(r); fmpq_clear(q);
}

/* the reduced bending frequency betaB: given, from the physical inputs
   (2 h~ (4 eta omega/kB)^{1/3}), or from beta and EB ((8 (1+C) beta/(3 EB))^{1/3}) */
static void
_planar_betaB(mpfr_t bB, const capmob_point_t p, const mpfr_t pi, mpfr_prec_t pr)
{
    fmpq_t r;
    mpfr_t t;
    if (p->has_betaB)
    {
        _q(bB, p->betaB);
        return;
    }
    fmpq_init(r);
    mpfr_init2(t, pr);
    if (p->phys)
    {
        fmpq_mul_ui(r, p->eta, 4);
        fmpq_mul(r, r, p->freq);
        fmpq_div(r, r, p->kB);
        _q(t, r);
        if (p->freq_is_f)
        {
            mpfr_mul(t, t, pi, RNDR);
            mpfr_mul_ui(t, t, 2, RNDR);
        }
        mpfr_cbrt(t, t, RNDR);
        fmpq_mul(r, p->h, p->a);
        _q(bB, r);
        mpfr_mul(bB, bB, t, RNDR);
        mpfr_mul_ui(bB, bB, 2, RNDR);
    }
    else
    {
        fmpq_add_si(r, p->C, 1);
        fmpq_mul(r, r, p->beta);
        fmpq_mul_ui(r, r, 8);
        fmpq_div(r, r, p->EB);
        _q(t, r);
        mpfr_div_ui(t, t, 3, RNDR);
        mpfr_cbrt(bB, t, RNDR);
    }
    fmpq_clear(r);
    mpfr_clear(t);
}

/* res += the bending part, (3 i bB/8)(b/h) [(bB^2/12 + i bB/6 + 1/6)(f1 + f2)
   + (sqrt3/6)(bB + i)(f1 - f2) + 5i/(2 bB) + (bB^2/12 - i bB/3 - 1/3) fm],
   f1, f2, fm the e^z E_1(z) at -i conj(zB), -i zB, -i bB, zB = bB e^{2 i pi/3} */
static void
_planar_bending(mpc_t res, const mpfr_t bB, const mpfr_t bh, mpfr_prec_t pr)
{
    mpfr_t t, s3;
    mpc_t w, z, f1, f2, fm, c, acc;
    mpfr_inits2(pr, t, s3, (mpfr_ptr) 0);
    mpc_init2(w, pr); mpc_init2(z, pr); mpc_init2(f1, pr); mpc_init2(f2, pr);
    mpc_init2(fm, pr); mpc_init2(c, pr); mpc_init2(acc, pr);
    mpfr_sqrt_ui(s3, 3, RNDR);
    mpfr_div_si(mpc_realref(z), bB, -2, RNDR);
    mpfr_mul(mpc_imagref(z), bB, s3, RNDR);
    mpfr_div_ui(mpc_imagref(z), mpc_imagref(z), 2, RNDR);
    mpc_conj(w, z, RND); mpc_mul_i(w, w, -1, RND);         /* -i conj(zB) */
    _eexpint(f1, 1, w, pr);
    mpc_mul_i(w, z, -1, RND);                               /* -i zB */
    _eexpint(f2, 1, w, pr);
    mpc_set_ui(w, 0, RND);
    mpfr_neg(mpc_imagref(w), bB, RNDR);                     /* -i bB */
    _eexpint(fm, 1, w, pr);
    mpfr_sqr(t, bB, RNDR); mpfr_add_ui(t, t, 2, RNDR); mpfr_div_ui(mpc_realref(c), t, 12, RNDR);
    mpfr_div_ui(mpc_imagref(c), bB, 6, RNDR);
    mpc_add(w, f1, f2, RND);
    mpc_mul(acc, c, w, RND);
    mpfr_set(mpc_realref(c), bB, RNDR); mpfr_set_ui(mpc_imagref(c), 1, RNDR);
    mpc_mul_fr(c, c, s3, RND); mpc_div_ui(c, c, 6, RND);
    mpc_sub(w, f1, f2, RND);
    mpc_mul(w, c, w, RND);
    mpc_add(acc, acc, w, RND);
    mpc_set_ui(c, 0, RND);
    mpfr_ui_div(mpc_imagref(c), 5, bB, RNDR);
    mpfr_div_ui(mpc_imagref(c), mpc_imagref(c), 2, RNDR);
    mpc_add(acc, acc, c, RND);
    mpfr_sqr(t, bB, RNDR); mpfr_sub_ui(t, t, 4, RNDR); mpfr_div_ui(mpc_realref(c), t, 12, RNDR);
    mpfr_div_si(mpc_imagref(c), bB, -3, RNDR);
    mpc_mul(w, c, fm, RND);
    mpc_add(acc, acc, w, RND);
    mpc_mul_i(acc, acc, 1, RND);
    mpc_mul_fr(acc, acc, bB, RND);
    mpc_mul_ui(acc, acc, 3, RND);
    mpc_div_ui(acc, acc, 8, RND);
    mpc_mul_fr(acc, acc, bh, RND);
    mpc_add(res, res, acc, RND);
    mpfr_clears(t, s3, (mpfr_ptr) 0);
    mpc_clear(w); mpc_clear(z); mpc_clear(f1); mpc_clear(f2);
    mpc_clear(fm); mpc_clear(c); mpc_clear(acc);
}

static void
_planar(mpc_t res, const capmob_point_t p, mpfr_prec_t pr)
{
    mpfr_t bh, beta, bB, pi;
    mpc_t w, f1;
    fmpq_t q;
    fmpq_init(q);
    mpfr_inits2(pr, bh, beta, bB, pi, (mpfr_ptr) 0);
    mpc_init2(w, pr); mpc_init2(f1, pr);
    fmpq_div(q, p->b, p->h);
    _q(bh, q);
    mpc_set_ui(res, 0, RND);
    mpfr_const_pi(pi, RNDR);
    if (p->has_beta || (p->phys && !fmpq_is_zero(p->kS)))
    {
        /* the shear part: -(9/16)(b/h) e^{i beta} E_4(i beta) */
        _planar_beta(beta, p, pi);
        mpc_set_ui(w, 0, RND);
        mpfr_set(mpc_imagref(w), beta, RNDR);
        _eexpint(f1, 4, w, pr);
        mpc_mul_fr(f1, f1, bh, RND);
        mpc_mul_si(f1, f1, -9, RND);
        mpc_div_ui(f1, f1, 16, RND);
        mpc_add(res, res, f1, RND);
    }
    if (p->has_betaB || (p->has_EB && !fmpq_is_zero(p->EB)) || (p->phys && !fmpq_is_zero(p->kB)))
    {
        _planar_betaB(bB, p, pi, pr);
        _planar_bending(res, bB, bh, pr);
    }
    mpfr_clears(bh, beta, bB, pi, (mpfr_ptr) 0);
    mpc_clear(w); mpc_clear(f1);
    fmpq_clear(q);
}

int
capmob_mpfr_eval(acb_t res, double *rad, long *terms, int quantity, const capmob_point_t p, long prec_bits)
{
    mp_par_t P;
    mpc_t z;
    int status = CAPMOB_OK;
    _par_init(&P, p, prec_bits);
    mpc_init2(z, prec_bits);
    *terms = 0;
    *rad = 0;
    if (quantity == CAPMOB_PAIR)
    {
        mpc_t A, E;
        mpfr_t t;
        mpc_init2(A, prec_bits); mpc_init2(E, prec_bits); mpfr_init2(t, prec_bits);
        _mode(A, E, 1, &P, P.x);
        /* (3/2)(x + A_0 - E_1) - (3/10) x^3 */
        mpc_sub(z, A, E, RND);
        mpc_add_fr(z, z, P.x, RND);
        mpc_mul_ui(z, z, 3, RND);
        mpc_div_ui(z, z, 2, RND);
        mpfr_pow_ui(t, P.x, 3, RNDR);
        mpfr_mul_ui(t, t, 3, RNDR);
        mpfr_div_ui(t, t, 10, RNDR);
        mpc_sub_fr(z, z, t, RND);
        *rad = _abs_d(z) * ldexp(1.0, 8 - (int) prec_bits);
        mpc_clear(A); mpc_clear(E); mpfr_clear(t);
    }
    else if (quantity == CAPMOB_PLANAR_SELF)
    {
        _planar(z, p, prec_bits);
        *rad = _abs_d(z) * ldexp(1.0, 16 - (int) prec_bits);
    }
    else if (quantity == CAPMOB_UTHETA && P.pole)
        mpc_set_ui(z, 0, RND);
    else if (quantity == CAPMOB_SELF && !P.shear && !P.bend)
        mpc_set_ui(z, 0, RND);
    else
        status = _series(z, rad, terms, quantity, &P, 50000000);
    /* the result as an (uncertified) exact-midpoint ball */
    {
        mpfr_t re, im;
        mpfr_inits2(prec_bits, re, im, (mpfr_ptr) 0);
        mpc_real(re, z, RNDR);
        mpc_imag(im, z, RNDR);
        arf_set_mpfr(arb_midref(acb_realref(res)), re);
        arf_set_mpfr(arb_midref(acb_imagref(res)), im);
        mag_zero(arb_radref(acb_realref(res)));
        mag_zero(arb_radref(acb_imagref(res)));
        mpfr_clears(re, im, (mpfr_ptr) 0);
    }
    mpc_clear(z);
    _par_clear(&P);
    return status;
}
