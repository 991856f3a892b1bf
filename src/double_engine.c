/* The double-precision engine (docs/double-engine.md).

   Stable formulation: the general term of each series is x^{jn} F(n) with
   F = NUM/DEN a rational function of n whose coefficients are polynomials in
   alpha, alphaB, C and u = 1 - x^2 (the _u tables of tools/derive_series.py).
   Written in u, the coefficients that vanish as x -> 1 carry their factors of
   u exactly instead of cancelling 1 - 2x^2 + x^4; per point, NUM and DEN are
   collected into polynomials in n (complex double coefficients) and each term
   costs two Horner evaluations.  This avoids both cancellations of the direct
   per-mode solve in floating point (Cramer's rule at large n, and
   K3 x^{n+3} - K1 x^{n+1} near x -> 1): F(n) comes out to a few ulps at every
   n (measured against the Arb engine).  The limits alpha = inf, alphaB = inf
   keep the monomials of top degree, as in the tail bound.  Sums are
   compensated (Neumaier).  The error estimate is an estimate, not a bound.

   pair is the closed form of the n = 1 system; planar-self uses e^z E_s(z)
   from its power series for small |z| and its continued fraction otherwise. */

#include <complex.h>
#include <math.h>
#include <string.h>
#include <quadmath.h>
#include "capmob_internal.h"

#define MAXDEG 24

typedef struct
{
    double x, y, u, b, h, C, ct, st;
    double complex alpha, alphaB;
    int ainf, binf, shear, bend, pole, real;
}
dpar_t;

/* NUM and DEN of a table as polynomials in n at the point; the powers of the
   parameters are tabulated once (a table has a few hundred monomials) */
#define MAXPOW 16
static void
_coeffs(double complex *cn, int *dn, double complex *cd, int *dd, const capmob_series_table_t *t,
        const dpar_t *P)
{
    int top_a = _capmob_table_degree_alpha(t->den, t->den_len);
    int top_b = _capmob_table_degree_alphaB(t->den, t->den_len);
    double complex ap[MAXPOW], bp[MAXPOW];
    double cp[MAXPOW], up[MAXPOW];
    int pass, i;
    ap[0] = bp[0] = 1;
    cp[0] = up[0] = 1;
    for (i = 1; i < MAXPOW; i++)
    {
        ap[i] = P->ainf ? 1 : ap[i - 1] * P->alpha;
        bp[i] = P->binf ? 1 : bp[i - 1] * P->alphaB;
        cp[i] = cp[i - 1] * P->C;
        up[i] = up[i - 1] * P->u;
    }
    for (pass = 0; pass < 2; pass++)
    {
        const capmob_monomial_t *m = pass ? t->den : t->num;
        slong len = pass ? t->den_len : t->num_len, k;
        double complex *c = pass ? cd : cn;
        int *deg = pass ? dd : dn;
        for (i = 0; i < MAXDEG; i++)
            c[i] = 0;
        for (k = 0; k < len; k++)
        {
            /* the limits keep the monomials of top degree in that parameter */
            if ((P->ainf && m[k].alpha != top_a) || (P->binf && m[k].alphaB != top_b))
                continue;
            c[m[k].n] += (m[k].coef * cp[m[k].C] * up[m[k].x]) * (ap[m[k].alpha] * bp[m[k].alphaB]);
        }
        *deg = MAXDEG - 1;
        while (*deg > 0 && c[*deg] == 0)
            (*deg)--;
    }
}

static double complex
_horner(const double complex *c, int deg, double n)
{
    double complex s = c[deg];
    int i;
    for (i = deg - 1; i >= 0; i--)
        s = s * n + c[i];
    return s;
}

/* Neumaier's compensated sum, per component */
typedef struct
{
    double s[2], c[2];
}
ksum_t;

static void
_kadd(ksum_t *k, double complex v)
{
    double x[2] = { creal(v), cimag(v) };
    int i;
    for (i = 0; i < 2; i++)
    {
        double t = k->s[i] + x[i];
        if (fabs(k->s[i]) >= fabs(x[i]))
            k->c[i] += (k->s[i] - t) + x[i];
        else
            k->c[i] += (x[i] - t) + k->s[i];
        k->s[i] = t;
    }
}

static double complex
_kval(const ksum_t *k)
{
    return (k->s[0] + k->c[0]) + I * (k->s[1] + k->c[1]);
}

static int
_series(double complex *res, double *err, long *terms, int quantity, const dpar_t *P, long max_terms)
{
    const capmob_series_table_t *t = quantity == CAPMOB_SELF ? &capmob_table_u_self
        : quantity == CAPMOB_UR ? &capmob_table_u_ur : &capmob_table_u_utheta;
    double complex cn[MAXDEG], cd[MAXDEG], g, prev = 0;
    int dn, dd, small = 0;
    double z = t->j == 2 ? P->y : P->x, zn = 1, tail = 0;
    double Pm = 1, Pn = P->ct, dPm = 0, dPn = 1;       /* P_0, P_1, P'_0, P'_1 */
    ksum_t k;
    long n;
    memset(&k, 0, sizeof(k));
    _coeffs(cn, &dn, cd, &dd, t, P);
    {
        /* mode 1 in closed form (the tables' limit forms are 0/0 there):
           A_0 = 0, E_1 = 2s x^3/(5(15+3s)), s = (1+2C) alpha (2x^3/15 for alpha = inf);
           a_1 = -3E_1 + 2x^3/5, b_1 = 5E_1 - 2x */
        double x3 = P->x * P->x * P->x;
        double complex s = (1 + 2 * P->C) * P->alpha;
        double complex E1 = P->ainf ? 2 * x3 / 15 : 2 * s * x3 / (5 * (15 + 3 * s));
        double complex a1 = -3 * E1 + 0.4 * x3, b1 = 5 * E1 - 2 * P->x;
        if (quantity == CAPMOB_SELF)
            g = -2 * E1 * x3;                 /* nu [A_0 x - E_1 x^3] */
        else if (quantity == CAPMOB_UR)
            g = (a1 + b1) * Pn;
        else
            g = (2 * a1 + b1) * (-P->st * dPn);
        _kadd(&k, g);
        zn = z;
    }
    if (quantity == CAPMOB_SELF)
    {
        /* two terms an iteration: four independent Horner chains keep the
           pipeline busy (the chains are latency-bound one at a time) */
        for (n = 2; n + 1 <= max_terms; n += 2)
        {
            /* z^n by products, refreshed by pow every 64 terms: the products' rounding
               would grow like n ulps over the 1e4-1e6 terms near the planar limit */
            double n0 = (double) n, n1 = n0 + 1, z0 = (n & 63) == 0 ? pow(z, n0) : zn * z, z1 = z0 * z;
            double complex a0 = cn[dn], b0 = cd[dd], a1 = cn[dn], b1 = cd[dd], g0, g1;
            int i;
            for (i = dn - 1; i >= 0; i--)
            {
                a0 = a0 * n0 + cn[i];
                a1 = a1 * n1 + cn[i];
            }
            for (i = dd - 1; i >= 0; i--)
            {
                b0 = b0 * n0 + cd[i];
                b1 = b1 * n1 + cd[i];
            }
            {
                double r0 = creal(b0), i0 = cimag(b0), f0 = z0 / (r0 * r0 + i0 * i0);
                double r1 = creal(b1), i1 = cimag(b1), f1 = z1 / (r1 * r1 + i1 * i1);
                g0 = ((creal(a0) * r0 + cimag(a0) * i0) + I * (cimag(a0) * r0 - creal(a0) * i0)) * f0;
                g1 = ((creal(a1) * r1 + cimag(a1) * i1) + I * (cimag(a1) * r1 - creal(a1) * i1)) * f1;
            }
            _kadd(&k, g0);
            _kadd(&k, g1);
            zn = z1;
            g = g1;
            if (zn == 0)
                break;
            if (fabs(creal(g0)) + fabs(cimag(g0)) + fabs(creal(g1)) + fabs(cimag(g1))
                <= 0x1p-58 * (fabs(k.s[0]) + fabs(k.s[1])) && n > 4)
            {
                if (++small >= 2)
                    break;
            }
            else
                small = 0;
            prev = g0;
        }
        n++;
        goto finish;
    }
    for (n = 2; n <= max_terms; n++)
    {
        double w = 1;
        zn = (n & 63) == 0 ? pow(z, (double) n) : zn * z;
        if (n >= 2 && quantity != CAPMOB_SELF)
        {
            double pn = ((2 * n - 1) * P->ct * Pn - (n - 1) * Pm) / n;
            double dpn = dPm + (2 * n - 1) * Pn;
            Pm = Pn; Pn = pn; dPm = dPn; dPn = dpn;
        }
        if (quantity == CAPMOB_UR)
            w = Pn;
        else if (quantity == CAPMOB_UTHETA)
            w = -P->st * dPn;
        {
            /* num/den as num conj(den)/|den|^2: no call to the library's careful
               complex division, whose range protection is not needed here */
            double complex nu_ = _horner(cn, dn, (double) n), de = _horner(cd, dd, (double) n);
            double dr = creal(de), di = cimag(de), m2 = dr * dr + di * di, f = zn * w / m2;
            g = ((creal(nu_) * dr + cimag(nu_) * di) + I * (cimag(nu_) * dr - creal(nu_) * di)) * f;
        }
        _kadd(&k, g);
        if (zn == 0)
            break;
        /* three terms running below 2^-58 of the sum (terms decay like z^n n^k);
           |re| + |im| is enough for the comparison */
        if (fabs(creal(g)) + fabs(cimag(g)) <= 0x1p-58 * (fabs(k.s[0]) + fabs(k.s[1])) && n > 4)
        {
            if (++small >= 3)
                break;
        }
        else
            small = 0;
        prev = g;
    }
finish:
    *terms = n;
    {
        /* stopped by max_terms, not by convergence: estimate the rest as a
           geometric series from the last term, with the n^k growth of F,
           sum_{m>N} z^m m^k ~ |g| z/(1-z) (1 + (k+1)/(N(1-z))) */
        double oz = 1 - z;
        if (oz > 0 && small == 0 && n >= max_terms)
            tail = cabs(g) * z / oz * (1 + (t->k + 1) / ((double) n * oz));
    }
    *res = _kval(&k);
    if (quantity == CAPMOB_SELF)
        *res *= 0.75 * P->b;
    else
        *res = -*res;
    /* an estimate, calibrated on the golden tables and the planar limit:
       3.4e-14 relative at h = 0.002, 7.7e-12 at h = 0.0002 (the rounding of
       ~1/h terms that nearly cancel); the model 8e-5 h^-2.4 ulps over-estimates
       both by about 1.5x (docs/double-engine.md) */
    *err = cabs(*res) * 0x1p-52 * (4 + 8e-5 * pow(P->h, -2.4)) + cabs(prev)
        + (quantity == CAPMOB_SELF ? 0.75 * P->b : 1) * tail;
    return isfinite(creal(*res)) && isfinite(cimag(*res)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

/* e^z E_s(z), |arg z| < pi */
static double complex
_eexpint(int s, double complex z)
{
    double complex r;
    int k;
    if (cabs(z) < 2.0)
    {
        /* E_1 = -gamma - log z - sum (-z)^k/(k k!), then E_{k+1} = (e^-z - z E_k)/k */
        double complex sum = 0, term = -z, e1;
        for (k = 1; k < 200; k++)
        {
            sum += term / k;
            term *= -z / (k + 1);
            if (cabs(term) < 1e-18 * cabs(sum))
                break;
        }
        e1 = -0.57721566490153286061 - clog(z) - sum;
        r = e1 * cexp(z);
        for (k = 1; k < s; k++)
            r = (1.0 - z * r) / k;
        return r;
    }
    {
        /* the continued fraction of E_s (modified Lentz) */
        double complex f = z + s, C = f, D = 0, del;
        for (k = 1; k < 100000; k++)
        {
            double ak = -(double) k * (s + k - 1);
            double complex bk = z + s + 2.0 * k;
            D = bk + ak * D;
            D = 1.0 / D;
            C = bk + ak / C;
            del = C * D;
            f *= del;
            if (cabs(del - 1) < 1e-17)
                break;
        }
        return 1.0 / f;
    }
}

/* e^z E_s(z) in quadruple precision (libquadmath), for the planar bending
   formula: its terms cancel like betaB^4 at large betaB, which double cannot
   afford (docs/double-engine.md) */
typedef __complex128 cq;

static cq
_eexpint_q(int s, cq z)
{
    cq r;
    int k;
    if (cabsq(z) < 2.0Q)
    {
        cq sum = 0, term = -z, e1;
        for (k = 1; k < 400; k++)
        {
            sum += term / k;
            term *= -z / (k + 1);
            if (cabsq(term) < 1e-36Q * cabsq(sum))
                break;
        }
        e1 = -0.577215664901532860606512090082402431Q - clogq(z) - sum;
        r = e1 * cexpq(z);
        for (k = 1; k < s; k++)
            r = (1.0Q - z * r) / k;
        return r;
    }
    {
        cq f = z + s, C = f, D = 0, del;
        for (k = 1; k < 1000000; k++)
        {
            __float128 ak = -(__float128) k * (s + k - 1);
            cq bk = z + s + 2.0Q * k;
            D = bk + ak * D;
            D = 1.0Q / D;
            C = bk + ak / C;
            del = C * D;
            f *= del;
            if (cabsq(del - 1) < 1e-34Q)
                break;
        }
        return 1.0Q / f;
    }
}

static double complex
_planar_bending_q(double bh, double bB_d)
{
    __float128 bB = bB_d, s3 = sqrtq(3.0Q);
    cq I_q = __extension__ 1.0iQ;
    cq z = bB * (-0.5Q + I_q * s3 / 2), f1, f2, fm, acc, r;
    f1 = _eexpint_q(1, -I_q * conjq(z));
    f2 = _eexpint_q(1, -I_q * z);
    fm = _eexpint_q(1, -I_q * bB);
    acc = (bB * bB / 12 + I_q * bB / 6 + 1.0Q / 6) * (f1 + f2)
        + s3 / 6 * (bB + I_q) * (f1 - f2) + 5 * I_q / (2 * bB)
        + (bB * bB / 12 - I_q * bB / 3 - 1.0Q / 3) * fm;
    r = 3 * I_q * bB / 8 * bh * acc;
    return (double) crealq(r) + I * (double) cimagq(r);
}

static void
_params(dpar_t *P, const capmob_point_t p)
{
    fmpq_t t;
    double pi = 3.14159265358979323846;
    fmpq_init(t);
    memset(P, 0, sizeof(*P));
    P->b = fmpq_get_d(p->b);
    P->h = fmpq_get_d(p->h);
    P->C = fmpq_get_d(p->C);
    fmpq_add_si(t, p->h, 1);
    fmpq_inv(t, t);
    P->x = fmpq_get_d(t);
    fmpq_mul(t, t, t);
    P->y = fmpq_get_d(t);
    fmpq_sub_si(t, t, 1);
    fmpq_neg(t, t);
    P->u = fmpq_get_d(t);                     /* 1 - x^2 from the exact rational: no cancellation */
    P->ainf = p->alpha_inf;
    P->binf = p->alphaB_inf;
    P->alpha = fmpq_get_d(p->alpha_re) + I * fmpq_get_d(p->alpha_im);
    P->alphaB = fmpq_get_d(p->alphaB_re) + I * fmpq_get_d(p->alphaB_im);
    if (p->over_pi)
    {
        P->alpha /= pi;
        P->alphaB /= pi;
    }
    P->shear = P->ainf || P->alpha != 0;
    P->bend = P->binf || P->alphaB != 0;
    P->real = (P->ainf || cimag(P->alpha) == 0) && (P->binf || cimag(P->alphaB) == 0);
    if (fmpq_is_zero(p->theta))
        P->ct = 1, P->st = 0, P->pole = 1;
    else if (p->theta_pi && fmpq_is_one(p->theta))
        P->ct = -1, P->st = 0, P->pole = 1;
    else
    {
        double th = fmpq_get_d(p->theta) * (p->theta_pi ? pi : 1);
        P->ct = cos(th);
        P->st = sin(th);
    }
    fmpq_clear(t);
}

double complex
capmob_d_eval(int quantity, const capmob_point_t p, double *err, long *terms, int *status)
{
    dpar_t P;
    double complex r = 0;
    double e = 0;
    long nt = 0;
    int st = CAPMOB_OK;
    _params(&P, p);
    if (quantity == CAPMOB_PAIR)
    {
        /* (3/2) x - (x^3/2)(3+s)/(5+s), s = (1+2C) alpha; alpha = inf: 3x/2 - x^3/2 */
        double x3 = P.x * P.x * P.x;
        if (P.ainf)
            r = 1.5 * P.x - 0.5 * x3;
        else
        {
            double complex s = (1 + 2 * P.C) * P.alpha;
            r = 1.5 * P.x - 0.5 * x3 * (3 + s) / (5 + s);
        }
        e = 4 * 0x1p-53 * cabs(r);
    }
    else if (quantity == CAPMOB_PLANAR_SELF)
    {
        double bh = P.b / P.h, beta = 0, bB = 0;
        int sh = p->has_beta, be = p->has_betaB || (p->has_EB && !fmpq_is_zero(p->EB));
        if (p->phys)
        {
            double w = fmpq_get_d(p->freq) * (p->freq_is_f ? 2 * 3.14159265358979323846 : 1);
            double ht = P.h * fmpq_get_d(p->a), eta = fmpq_get_d(p->eta);
            sh = !fmpq_is_zero(p->kS);
            be = !fmpq_is_zero(p->kB);
            if (sh)
                beta = 12 * eta * w * ht / ((1 + P.C) * fmpq_get_d(p->kS));
            if (be)
                bB = 2 * ht * cbrt(4 * eta * w / fmpq_get_d(p->kB));
        }
        else
        {
            if (sh)
                beta = fmpq_get_d(p->beta);
            if (p->has_betaB)
                bB = fmpq_get_d(p->betaB);
            else if (be)
                bB = cbrt(8 * fmpq_get_d(p->beta) * (1 + P.C) / (3 * fmpq_get_d(p->EB)));
        }
        if (sh)
            r += -9.0 / 16 * bh * _eexpint(4, I * beta);
        if (be)
            r += _planar_bending_q(bh, bB);
        e = 64 * 0x1p-53 * cabs(r);
    }
    else if ((quantity == CAPMOB_UTHETA && P.pole) || (quantity == CAPMOB_SELF && !P.shear && !P.bend))
        r = 0;
    else
        st = _series(&r, &e, &nt, quantity, &P, 100000000);
    if (P.real && quantity != CAPMOB_PLANAR_SELF)
        r = creal(r);                         /* a real system gives a real value */
    if (err != NULL)
        *err = e;
    if (terms != NULL)
        *terms = nt;
    if (status != NULL)
        *status = st;
    return r;
}

double complex
capmob_d_self(double b, double h, double C, double complex alpha, double complex alphaB)
{
    dpar_t P;
    double complex r;
    double e;
    long nt;
    memset(&P, 0, sizeof(P));
    P.b = b; P.h = h; P.C = C;
    P.x = 1 / (1 + h);
    P.y = P.x * P.x;
    P.u = h * (2 + h) * P.y;                  /* 1 - x^2 without cancellation */
    P.alpha = alpha;
    P.alphaB = alphaB;
    P.shear = alpha != 0;
    P.bend = alphaB != 0;
    if (!P.shear && !P.bend)
        return 0;
    _series(&r, &e, &nt, CAPMOB_SELF, &P, 100000000);
    return r;
}
