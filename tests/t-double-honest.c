/* The estimating engines are honest (issue 14, docs/double-engine.md): at a
   fixed-seed random sample of points, the regions of the known failures
   included (U_r near theta = pi/2, U_theta near the poles, alpha = inf or
   alphaB = inf, h from 2e-3 to 10), every value the double engine returns
   lies within its error estimate of the certified value (the lower bound of
   |v - exact|, from the Arb ball, is at most the estimate), and so does the
   MPFR engine's at 30 digits.  An estimate above 1e-13 |z| is a refusal
   (capmob eval declines it), which is allowed; an estimate that does not
   cover the error is not.  CAPMOB_TEST_MULTIPLIER scales the 10^4 points. */

#include <complex.h>
#include <time.h>
#include "testlib.h"
#include "double/double.h"

static double
unif(flint_rand_t st)
{
    return n_randint(st, 1 << 30) / 1073741824.0;
}

/* a decimal with 6 significant digits, about 10^[e0, e1) */
static void
rand_dec(fmpq_t q, flint_rand_t st, double e0, double e1)
{
    double v = pow(10.0, e0 + (e1 - e0) * unif(st));
    char buf[64], msg[64];
    snprintf(buf, sizeof(buf), "%.6g", v);
    capmob_parse_rational(q, buf, msg, sizeof(msg));
}

/* a random point of the sample; the quantity in *q */
static void
rand_point(capmob_point_t p, int *q, flint_rand_t st)
{
    fmpq_t beta, EB, t;
    int kind = (int) n_randint(st, 10), membrane = (int) n_randint(st, 6);
    fmpq_init(beta); fmpq_init(EB); fmpq_init(t);
    *q = kind < 3 ? CAPMOB_SELF : kind < 7 ? CAPMOB_UR : CAPMOB_UTHETA;
    rand_dec(p->h, st, -2.7, 1);               /* h from 2e-3 to 10 (t-double-planar: below) */
    if (*q == CAPMOB_SELF)
    {
        fmpq_set(p->b, p->h);
        fmpq_mul_2exp(t, p->h, 0);
        rand_dec(t, st, -0.9, -0.05);          /* b/h in (0.13, 0.9) */
        fmpq_mul(p->b, p->h, t);
    }
    rand_dec(p->C, st, -1, 2);
    if (n_randint(st, 8) == 0)
        fmpq_zero(p->C);
    rand_dec(beta, st, -3, 3);
    rand_dec(EB, st, -3, 3);
    switch (membrane)
    {
        case 0: capmob_point_set_beta(p, beta); break;
        case 1: capmob_point_set_beta_EB(p, beta, EB); break;
        case 2: capmob_point_set_betaB(p, beta); break;
        case 3: capmob_point_set_beta(p, beta); p->alphaB_inf = 1; break;
        case 4: p->alpha_inf = 1; capmob_point_set_betaB(p, beta); break;
        default: capmob_point_set_beta(p, beta); break;
    }
    if (*q != CAPMOB_SELF)
    {
        /* theta: near pi/2 for U_r, near the poles for U_theta, or anywhere */
        double th, r = unif(st);
        char buf[64], msg[64];
        if (r < 0.6)
            th = (*q == CAPMOB_UR ? 1.5707963267948966 : (n_randint(st, 2) ? 0 : 3.141592653589793))
                + (n_randint(st, 2) ? 1 : -1) * pow(10.0, -8 + 7 * unif(st));
        else
            th = 3.141592653589793 * unif(st);
        th = th < 0 ? -th : th > 3.141592653589793 ? 2 * 3.141592653589793 - th : th;
        snprintf(buf, sizeof(buf), "%.10g", th);
        capmob_parse_rational(p->theta, buf, msg, sizeof(msg));
        p->has_theta = 1;
    }
    fmpq_clear(beta); fmpq_clear(EB); fmpq_clear(t);
}

static double
mag_lower_d(const mag_t m)
{
    arf_t t;
    double d;
    arf_init(t);
    arf_set_mag(t, m);
    d = arf_get_d(t, ARF_RND_DOWN);
    arf_clear(t);
    return d;
}

/* the lower bound of |v - exact| from the certified ball z, and |z| from below */
static void
err_lower(double *lo, double *zl, double complex v, const acb_t z)
{
    acb_t d;
    mag_t m;
    acb_init(d); mag_init(m);
    acb_set_d_d(d, creal(v), cimag(v));
    acb_sub(d, d, z, 128);
    acb_get_mag_lower(m, d);
    *lo = mag_lower_d(m);
    acb_get_mag_lower(m, z);
    *zl = mag_lower_d(m);
    acb_clear(d); mag_clear(m);
}

int
main(void)
{
    flint_rand_t st;
    int i, n = test_iterations(10000), q;
    long refused = 0, accepted = 0, mp = 0;
    double worst = 0, slowest = 0;
    clock_t t0;
    capmob_tol_t tol;
    flint_randinit(st);
    capmob_tol_init(tol);
    capmob_tol_set_digits(tol, 17);            /* far below the estimates (>= 4 ulps) */
    for (i = 0; i < n; i++)
    {
        capmob_point_t p;
        capmob_info_t info;
        acb_t z;
        double err, lo, zl;
        long terms;
        int status;
        double complex v;
        capmob_point_init(p); capmob_info_init(info); acb_init(z);
        rand_point(p, &q, st);
        t0 = clock();
        if (capmob_point_check(p, q, info->reason, sizeof(info->reason)) != CAPMOB_OK
            || capmob_eval(z, info, q, p, tol) != CAPMOB_OK)
            goto next;
        v = _capmob_d_eval_c(q, p, &err, &terms, &status);
        if (status == CAPMOB_OK)
        {
            err_lower(&lo, &zl, v, z);
            if (err > 1e-13 * zl)
                refused++;
            else
                accepted++;
            if (zl > 0 && lo / zl > worst && err <= 1e-13 * zl)
                worst = lo / zl;
            CHECKP(lo <= err, p, "%s: double %.17g%+.17gi, estimate %.3g, error >= %.3g (|z| >= %.3g)",
                   capmob_quantity_name(q), creal(v), cimag(v), err, lo, zl);
        }
        if (i % 10 == 0)
        {
            /* the MPFR engine at 30 digits on every 10th point */
            acb_t w;
            double rad;
            long t2;
            acb_init(w);
            if (capmob_mpfr_eval(w, &rad, &t2, q, p, 2 * (slong) (30 * 3.33) + 64) == CAPMOB_OK)
            {
                mag_t m;
                mag_init(m);
                acb_sub(w, w, z, 256);
                acb_get_mag_lower(m, w);
                CHECKP(mag_lower_d(m) <= rad, p, "%s: mpfr estimate %.3g, error >= %.3g",
                       capmob_quantity_name(q), rad, mag_lower_d(m));
                mag_clear(m);
                mp++;
            }
            acb_clear(w);
        }
    next:
        if ((double) (clock() - t0) / CLOCKS_PER_SEC > slowest)
        {
            slowest = (double) (clock() - t0) / CLOCKS_PER_SEC;
            printf("slowest so far (%.2f s): %s at ", slowest, capmob_quantity_name(q));
            test_print_point(p);
            printf("\n");
        }
        capmob_point_clear(p); capmob_info_clear(info); acb_clear(z);
    }
    printf("double engine: %ld accepted (worst error %.3g relative to |z|), %ld refused; mpfr: %ld points\n",
           accepted, worst, refused, mp);
    capmob_tol_clear(tol);
    flint_randclear(st);
    return test_finish();
}
