/* e^z E_s(z) in double precision, for the double engine's planar
   references (engine.c), its Euler-Maclaurin tail (em.c) and its closed-form
   tail (planar_tail.c): the power series of E_1 (in long double for
   1.2 <= |z| < 4), the continued fraction beyond, and the upward recurrence
   in s (docs/double-engine.md).  The coefficient table is made once, under
   pthread_once, and read-only after that. */

#include <complex.h>
#include <math.h>
#include <pthread.h>
#include "double/double.h"

/* 1/(k k!) in long double, for the power series of E_1 */
static long double _e1_coef[64];
static double _e1_coefd[64];
static pthread_once_t _e1_once = PTHREAD_ONCE_INIT;

static void
_e1_init(void)
{
    long double f = 1;
    int k;
    for (k = 1; k < 64; k++)
    {
        f *= k;
        _e1_coef[k] = 1 / (k * f);
        _e1_coefd[k] = (double) _e1_coef[k];
    }
}

/* e^z E_s(z), |arg z| < pi */
double complex
_capmob_d_eexpint(int s, double complex z)
{
    double complex r;
    int k;
    double m2 = creal(z) * creal(z) + cimag(z) * cimag(z);
    if (s == 1 && m2 >= (creal(z) > 0 ? 1.44 : 9.0) && (m2 < 16.0 || (creal(z) <= 0 && m2 < 144.0)))
    {
        /* The power series in long double for 1.2 <= |z| < 4 (Re z > 0) and
           3 <= |z| < 12 (Re z <= 0); in double below (within 1.2e-15 there,
           the fast path of every physical membrane).  For Re z > 0 it
           cancels (-gamma - log z against the sum) by up to e^{Re z}, for
           Re z < 0 its terms grow like e^{|z|}/|z|
           before they fall, and 11 extra bits cover both there.  The
           continued fraction loses up to 2e-14 at |z| ~ 1.5 and far more
           next to the negative axis; it keeps Re z > 0 beyond |z| = 4, where
           it stays within 3e-15 (measured against mpmath,
           docs/double-engine.md). */
        long double complex zl = z, w = -zl, sum = 0, e1;
        double r = sqrt(m2), t = 1;
        int K = 1;
        pthread_once(&_e1_once, _e1_init);
        /* terms |z|^k/(k k!): stop past 1e-22 (below 1e-17 of the result,
           which is at least e^{-4}/4 here) */
        while (K < 63 && (t > 1e-22 || K < r))
        {
            K++;
            t *= r / K;
        }
        for (k = K; k >= 1; k--)                /* Horner in w = -z */
            sum = (sum + _e1_coef[k]) * w;
        /* log z in long double (it cancels against the sum); e^z in double
           (it multiplies the result) */
        e1 = -0.577215664901532860606512090082402431L
            - (0.5L * logl((long double) creal(z) * creal(z) + (long double) cimag(z) * cimag(z))
               + I * atan2l(cimag(z), creal(z))) - sum;
        return (double complex) e1 * cexp(z);
    }
    if (m2 < (s != 1 ? 4.0 : creal(z) > 0 ? 1.44 : 9.0))
    {
        /* E_1 = -gamma - log z - sum (-z)^k/(k k!) (Horner, in double), then
           E_{k+1} = (e^-z - z E_k)/k */
        double complex w = -z, sum = 0, e1;
        double rr = sqrt(m2), t = 1;
        int K = 1;
        pthread_once(&_e1_once, _e1_init);
        while (K < 63 && (t > 1e-19 || K < rr))
        {
            K++;
            t *= rr / K;
        }
        for (k = K; k >= 1; k--)
            sum = (sum + _e1_coefd[k]) * w;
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
            if (fabs(creal(del) - 1) + fabs(cimag(del)) < 1e-17)
                break;
        }
        return 1.0 / f;
    }
}
