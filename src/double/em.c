/* The double engine near the planar limit: the tail of a series
   sum_{n>=N0} s^n z^n F(n) (s = +-1, F = NUM/DEN rational, 0 < z < 1 close to
   1) by the Euler-Maclaurin formula, at a cost that does not depend on
   1/(1 - z) (docs/double-engine.md, "Near the planar limit").

   With g(x) = z^x F(x) = e^{-tau x} F(x), tau = -ln z, and q = 1 (s = 1):

       sum_{m>=0} g(a + q m) = (1/q) int_a^inf g + g(a)/2
                               - sum_{k=1}^{K} B_2k/(2k) q^{2k-1} c_{2k-1}(a) + R,

   c_j(a) the Taylor coefficients of g at a.  For s = -1 the even and the odd
   terms are two such sums with q = 2, and their integrals cancel down to
   (1/2) int_a^{a+1} g.  F has its small poles near 1/2, -1/2, -3/2 and the
   others at |rho| ~ 1/h (docs/fraction-sum.md), so from a = N0 >= 24 the
   Taylor coefficients fall like 1/(a - 1/2)^j and K = 9 leaves a remainder
   below 1e-20 of g(a).  The integral over [a, inf) by composite
   Gauss-Legendre on panels that double in width but keep clear of the poles
   of F (found approximately by Durand-Kerner; bending has poles at angle ~30
   degrees from the real axis at |rho| ~ 0.2/h, which defeat a plain exp-sinh
   rule, and splitting them off in closed form cancels badly when |rho| >> 1/tau).
   Poles within 12 of the ray: no claim, the caller sums directly.  An
   estimate, not a bound: the engine's error estimate adds the last
   corrections used and the panels' rounding. */

#include <complex.h>
#include <math.h>
#include <string.h>
#include "double/double.h"

#define EM_K 9                  /* Bernoulli corrections */
#define EM_ORDER (2 * EM_K)     /* Taylor coefficients c_0 .. c_{2K-1} */

/* B_2k / (2k), k = 1..9 */
static const double em_b2k[EM_K] = {
    1.0 / 12, -1.0 / 120, 1.0 / 252, -1.0 / 240, 1.0 / 132,
    -691.0 / 32760, 1.0 / 12, -3617.0 / 8160, 43867.0 / 14364
};

typedef struct
{
    const double complex *cn, *cd;
    int dn, dd, factored;
    double tau;
    double complex roots[EM_MAXDEG];   /* the roots of the (reduced) DEN, approximate */
    int nroots;
}
em_t;

/* g(x) = e^{-tau x} F(x) */
static double complex
_g(const em_t *e, double x)
{
    double complex num = _capmob_d_horner(e->cn, e->dn, x), den = _capmob_d_horner(e->cd, e->dd, x);
    double w = exp(-e->tau * x), m = creal(den) * creal(den) + cimag(den) * cimag(den);
    if (e->factored)
        w *= x * (x + 1) / ((2 * x - 1) * (2 * x + 3));
    return num * conj(den) * (w / m);         /* num/den without the careful library division */
}

/* Taylor coefficients at a of a polynomial (coefficients c, degree d): the
   shifted polynomial P(a + t), by repeated synthetic division */
static void
_taylor_shift(double complex *out, const double complex *c, int d, double a)
{
    int i, j;
    for (i = 0; i <= d; i++)
        out[i] = c[i];
    for (i = 0; i < d; i++)
        for (j = d - 1; j >= i; j--)
            out[j] += a * out[j + 1];
}

/* NUM and DEN with the factors multiplied back (degrees in *dn, *dd); the
   arrays hold EM_MAXDEG + 4 coefficients (also used by src/double/planar_tail.c) */
void
_capmob_d_full_polys(double complex *num, int *dn, double complex *den, int *dd,
                     const double complex *cn, int dn_in, const double complex *cd, int dd_in,
                     int factored)
{
    int i;
    memset(num, 0, sizeof(double complex) * (EM_MAXDEG + 4));
    memset(den, 0, sizeof(double complex) * (EM_MAXDEG + 4));
    *dn = dn_in;
    *dd = dd_in;
    if (!factored)
    {
        for (i = 0; i <= dn_in; i++)
            num[i] = cn[i];
        for (i = 0; i <= dd_in; i++)
            den[i] = cd[i];
        return;
    }
    for (i = 0; i <= dn_in; i++)
    {
        num[i + 1] += cn[i];                  /* n(n+1) */
        num[i + 2] += cn[i];
    }
    for (i = 0; i <= dd_in; i++)
    {
        den[i] += -3 * cd[i];                 /* (2n-1)(2n+3) = 4n^2 + 4n - 3 */
        den[i + 1] += 4 * cd[i];
        den[i + 2] += 4 * cd[i];
    }
    *dn += 2;
    *dd += 2;
}

/* c_0 .. c_{order-1} of g at a: NUM(a + t)/DEN(a + t) as a power series,
   times e^{-tau a} e^{-tau t} */
static void
_g_taylor(double complex *cg, const em_t *e, double a, int order)
{
    double complex num[EM_MAXDEG + 4], den[EM_MAXDEG + 4], N[EM_MAXDEG + 4], D[EM_MAXDEG + 4];
    double complex q[EM_ORDER], ex[EM_ORDER];
    int dn, dd, i, j;
    _capmob_d_full_polys(num, &dn, den, &dd, e->cn, e->dn, e->cd, e->dd, e->factored);
    _taylor_shift(N, num, dn, a);
    _taylor_shift(D, den, dd, a);
    for (i = 0; i < order; i++)
    {
        double complex s = i <= dn ? N[i] : 0;
        for (j = 1; j <= i && j <= dd; j++)
            s -= D[j] * q[i - j];
        q[i] = s / D[0];
    }
    ex[0] = exp(-e->tau * a);
    for (i = 1; i < order; i++)
        ex[i] = ex[i - 1] * (-e->tau) / i;
    for (i = 0; i < order; i++)
    {
        double complex s = 0;
        for (j = 0; j <= i; j++)
            s += q[j] * ex[i - j];
        cg[i] = s;
    }
}

/* The poles of F: the roots of the reduced DEN (the factored-out (2n-1)(2n+3)
   gives 1/2 and -3/2, far from the summation range), approximately, by
   Durand-Kerner from a circle outside Fujiwara's bound.  They only steer the
   quadrature's panels and the safety check.  Returns 0 if the iteration does
   not settle. */
static int
_poles(em_t *e)
{
    const double complex *c = e->cd;
    int d = e->dd, i, j, it;
    double R = 0, worst = 1;
    e->nroots = 0;
    if (d < 1 || d >= EM_MAXDEG)
        return d == 0;
    for (i = 0; i < d; i++)
    {
        double t = pow(cabs(c[i] / c[d]), 1.0 / (d - i));
        R = t > R ? t : R;
    }
    R *= 2;                                   /* every root below 2 max |c_i/c_d|^(1/(d-i)) */
    for (i = 0; i < d; i++)
        e->roots[i] = R * cexp(I * (0.4 + 6.283185307179586 * i / d));
    /* the roots only steer panel widths and the safety margin: 1e-6
       relative is plenty, and the clustered small roots converge slowly */
    for (it = 0; it < 2000 && worst > 1e-6; it++)
    {
        worst = 0;
        for (i = 0; i < d; i++)
        {
            double complex p = c[d], q = c[d], dz;
            double m, a, r;
            for (j = d - 1; j >= 0; j--)
                p = p * e->roots[i] + c[j];
            for (j = 0; j < d; j++)
                if (j != i)
                    q *= e->roots[i] - e->roots[j];
            m = creal(q) * creal(q) + cimag(q) * cimag(q);
            dz = p * conj(q) / m;             /* p/q without the careful library division */
            e->roots[i] -= dz;
            a = fabs(creal(dz)) + fabs(cimag(dz));
            r = fabs(creal(e->roots[i])) + fabs(cimag(e->roots[i])) + 1e-300;
            worst = a > worst * r ? a / r : worst;
        }
    }
    e->nroots = d;
    for (i = 0; i < d; i++)
        if (!isfinite(creal(e->roots[i])) || !isfinite(cimag(e->roots[i])))
            return 0;
    return 1;
}

/* Gauss-Legendre nodes and weights, 24 points on [-1, 1] (the positive half) */
static const double gl24_x[12] = {
    0.0640568928626056, 0.1911188674736163, 0.3150426796961634, 0.4337935076260451,
    0.5454214713888395, 0.6480936519369755, 0.7401241915785544, 0.8200019859739029,
    0.8864155270044010, 0.9382745520027328, 0.9747285559713095, 0.9951872199970214 };
static const double gl24_w[12] = {
    0.1279381953467522, 0.1258374563468283, 0.1216704729278034, 0.1155056680537256,
    0.1074442701159656, 0.0976186521041139, 0.0861901615319533, 0.0733464814110803,
    0.0592985849154368, 0.0442774388174198, 0.0285313886289337, 0.0123412297999872 };

/* the distance from x to the nearest root of DEN */
static double
_pole_dist(const em_t *e, double x)
{
    double d = INFINITY;
    int i;
    for (i = 0; i < e->nroots; i++)
    {
        double t = cabs(x - e->roots[i]);
        d = t < d ? t : d;
    }
    return d;
}

/* int_a^inf g by composite Gauss-Legendre: panels that double in width but
   stay within half the distance to the nearest pole of F (then the centre is
   at least 1.5 half-widths from every singularity and 24 points give about
   2.6^-48 of the panel's integrand scale), out to a + 50/tau, where e^{-tau x}
   has fallen below e^-50 */
static double complex
_int_tail(double *err, const em_t *e, double a)
{
    double complex sum = 0;
    double x0 = a, w = a / 2, end = a + 50 / e->tau, mag = 0;
    int panels = 0;
    while (x0 < end && panels < 10000)
    {
        double complex ps = 0;
        double d = _pole_dist(e, x0), c, hw;
        int i;
        if (w > d / 2)
            w = d / 2;
        if (x0 + w > end)
            w = end - x0;
        c = x0 + w / 2;
        hw = w / 2;
        for (i = 0; i < 12; i++)
            ps += gl24_w[i] * (_g(e, c + hw * gl24_x[i]) + _g(e, c - hw * gl24_x[i]));
        ps *= hw;
        sum += ps;
        mag += cabs(ps);
        x0 += w;
        w *= 2;
        panels++;
    }
    /* rounding of the panel sums, and what lies beyond a + 50/tau */
    *err = 0x1p-50 * mag + cabs(_g(e, end)) / e->tau * 4;
    return panels < 10000 ? sum : NAN;
}

/* Gauss-Legendre, 10 points, on [a, a + 1] */
static double complex
_int_unit(const em_t *e, double a)
{
    static const double xg[5] = { 0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                                  0.8650633666889845, 0.9739065285171717 };
    static const double wg[5] = { 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                                  0.1494513491505806, 0.0666713443086881 };
    double complex s = 0;
    int i;
    for (i = 0; i < 5; i++)
        s += wg[i] * (_g(e, a + 0.5 + 0.5 * xg[i]) + _g(e, a + 0.5 - 0.5 * xg[i]));
    return 0.5 * s;
}

/* the Bernoulli part for the sum sum_{m>=0} g(a + q m): g(a)/2 - sum_k ... */
static double complex
_em_corrections(double *last, const double complex *cg, int q)
{
    double complex s = cg[0] / 2;
    double qq = q;
    int k;
    for (k = 1; k <= EM_K; k++)
    {
        double complex t = em_b2k[k - 1] * qq * cg[2 * k - 1];
        s -= t;
        qq *= q * q;
        *last = cabs(t);
    }
    return s;
}

int
_capmob_d_em_tail(double complex *res, double *err, const double complex *cn, int dn,
                  const double complex *cd, int dd, int factored, double one_minus_z,
                  int sign, long N0)
{
    em_t e;
    double complex cg[EM_ORDER], r;
    double ie = 0, last = 0, last2 = 0;
    if (dn > EM_MAXDEG - 2 || dd > EM_MAXDEG - 2 || N0 < 24)
        return CAPMOB_DECLINED;
    e.cn = cn; e.cd = cd; e.dn = dn; e.dd = dd; e.factored = factored;
    e.tau = -log1p(-one_minus_z);             /* -ln z, accurate for z near 1 */
    /* Euler-Maclaurin needs F analytic well around [N0, inf): its remainder
       grows like e^{-2 pi d} for a pole at distance d from that ray (and a
       pole near it would make the Taylor data at N0 poor).  A pole within
       12 of the ray: no claim, the caller sums directly. */
    {
        int ok = _poles(&e), i;
        if (!ok)
            return CAPMOB_DECLINED;
        for (i = 0; i < e.nroots; i++)
        {
            double re = creal(e.roots[i]), im = cimag(e.roots[i]);
            double dist = re >= N0 ? fabs(im) : hypot(re - N0, im);
            if (!(dist > 12))
                return CAPMOB_DECLINED;
        }
    }
    if (sign > 0)
    {
        _g_taylor(cg, &e, (double) N0, EM_ORDER);
        r = _int_tail(&ie, &e, (double) N0) + _em_corrections(&last, cg, 1);
    }
    else
    {
        /* sum (-1)^n g(n) = (-1)^N0 [sum_m g(N0 + 2m) - sum_m g(N0 + 1 + 2m)] */
        double complex c1[EM_ORDER];
        _g_taylor(cg, &e, (double) N0, EM_ORDER);
        _g_taylor(c1, &e, (double) N0 + 1, EM_ORDER);
        r = 0.5 * _int_unit(&e, (double) N0) + _em_corrections(&last, cg, 2)
            - _em_corrections(&last2, c1, 2);
        if (N0 % 2)
            r = -r;
        last += last2;
    }
    *res = r;
    *err = ie + 10 * last + 0x1p-50 * cabs(r);
    return isfinite(creal(r)) && isfinite(cimag(r)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}
