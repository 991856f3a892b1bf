/* The double engine's closed-form tail near the planar limit
   (src/double/planar_tail.c, docs/double-engine.md) against independent values:
   - synthetic rational F with chosen poles (a near-double small pole, large
     poles on both sides of the summation ray, polynomial parts of degree 0
     to 2): the brute-force sum in long double, term by term;
   - poles it must not claim (between the two groups, or a large one too
     close): it must decline, so the engine falls back;
   - self and U_r at theta = 0 near the plane, at random physical membranes:
     the certified Arb value (closed form of docs/fraction-sum.md), to 1e-13
     relative, the engine's estimate covering its actual error, and the
     closed form actually taken; the Euler-Maclaurin tail must agree too. */

#include <complex.h>
#include <math.h>
#include "testlib.h"
#include "double/double.h"

/* sum_{n>=26} e^{-tau n} NUM(n)/DEN(n), term by term in long double */
static long double complex
brute(const double complex *cn, int dn, const double complex *cd, int dd, double tau)
{
    long double complex s = 0, c = 0;
    long n, nmax = 26 + (long) (60 / tau);
    for (n = 26; n <= nmax; n++)
    {
        long double complex num = 0, den = 0, t, y;
        long double w = expl(-(long double) tau * n);
        int i;
        for (i = dn; i >= 0; i--)
            num = num * n + cn[i];
        for (i = dd; i >= 0; i--)
            den = den * n + cd[i];
        t = w * num / den;
        y = t - c;                            /* Kahan */
        {
            long double complex u = s + y;
            c = (u - s) - y;
            s = u;
        }
    }
    return s;
}

/* coefficients of prod (n - r_i), ascending */
static int
poly_from_roots(double complex *c, const double complex *r, int k)
{
    int i, j;
    c[0] = 1;
    for (i = 1; i <= k; i++)
        c[i] = 0;
    for (i = 0; i < k; i++)
        for (j = i + 1; j >= 0; j--)
            c[j] = (j > 0 ? c[j - 1] : 0) - r[i] * c[j];
    return k;
}

static void
check_synthetic(const char *what, const double complex *rn, int kn, const double complex *rd, int kd,
                double tau, int expect_ok)
{
    double complex cn[EM_MAXDEG + 4], cd[EM_MAXDEG + 4], res;
    double err;
    int dn = poly_from_roots(cn, rn, kn), dd = poly_from_roots(cd, rd, kd), st;
    st = _capmob_d_planar_tail(&res, &err, cn, dn, cd, dd, 0, -expm1(-tau), 1, 26);
    if (!expect_ok)
    {
        CHECK(st == CAPMOB_DECLINED, "%s: closed form claimed a case outside its range (status %d)", what, st);
        return;
    }
    CHECK(st == CAPMOB_OK, "%s: status %d", what, st);
    if (st == CAPMOB_OK)
    {
        long double complex b = brute(cn, dn, cd, dd, tau);
        double diff = cabsl(b - res), rel = diff / cabsl(b);
        CHECK(rel < 1e-13, "%s: relative error %.3g (closed %.17g%+.17gi, brute %.17Lg%+.17Lgi)",
              what, rel, creal(res), cimag(res), creall(b), cimagl(b));
        CHECK(diff <= err, "%s: estimate %.3g below the actual error %.3g", what, err, diff);
    }
}

/* b = 1/den, h = hf b, C, membrane model at beta, EB / betaB */
static void
set_point(capmob_point_t p, slong den, const fmpq_t hf, const fmpq_t C, int model,
          const fmpq_t beta, const fmpq_t EB)
{
    fmpq_set_si(p->b, 1, den);
    fmpq_mul(p->h, p->b, hf);
    fmpq_set(p->C, C);
    p->alpha_inf = p->alphaB_inf = 0;
    fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
    fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
    p->has_beta = p->has_EB = p->has_betaB = 0;
    if (model == 0)
        capmob_point_set_beta(p, beta);
    else if (model == 1)
        capmob_point_set_betaB(p, beta);
    else
    {
        capmob_point_set_beta(p, beta);
        capmob_point_set_beta_EB(p, beta, EB);
    }
}

static double worst_rel = 0, worst_cover = 0;

static long taken_closed = 0, taken_em = 0, declined_direct = 0, refused = 0, offpole = 0;

static int
at_pole(const capmob_point_t p)
{
    return !p->has_theta || p->theta_pi || fmpq_is_zero(p->theta);
}

/* The double engine at p against the certified Arb value.  must_close: the
   closed-form tail must be taken and meet 1e-13 by its own estimate.  Always:
   the estimate covers the actual error.  At the poles (self, ur at theta = 0)
   the estimate is below 1e-13 wherever a tail is taken, and Euler-Maclaurin
   agrees; away from them the closed form may decline (the direct sum then
   refuses by its estimate) or report more than 1e-13 where its pieces cancel:
   counted, and bounded in main. */
static void
check_against_arb(int quantity, const capmob_point_t p, int must_close)
{
    acb_t z;
    capmob_info_t info;
    capmob_tol_t tol;
    double complex d, ref, dem;
    double err, eem, e, e2;
    long terms;
    int st, s2, tail;
    acb_init(z); capmob_info_init(info); capmob_tol_init(tol);
    capmob_tol_set_digits(tol, 25);
    tol->method = CAPMOB_METHOD_FRACTION;
    st = capmob_eval(z, info, quantity, p, tol);
    CHECKP(st == CAPMOB_OK, p, "Arb: %s", info->reason);
    if (st == CAPMOB_OK)
    {
        ref = arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR)
            + I * arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR);
        d = _capmob_d_eval_c(quantity, p, &err, &terms, &s2);
        tail = _capmob_d_last_tail();
        e = cabs(d - ref) / cabs(ref);
        CHECKP(s2 == CAPMOB_OK, p, "double status %d", s2);
        CHECKP(cabs(d - ref) <= err, p, "estimate %.3g below the actual error %.3g (quantity %d, tail %d, relative %.3g)",
               err, cabs(d - ref), quantity, tail, e);
        if (must_close)
        {
            CHECKP(tail == CAPMOB_D_TAIL_CLOSED, p, "the closed-form tail was not taken (%d)", tail);
            CHECKP(err <= 1e-13 * cabs(ref), p, "estimate %.3g above 1e-13 relative", err / cabs(ref));
        }
        else if (at_pole(p))
        {
            CHECKP(tail != CAPMOB_D_TAIL_DIRECT, p, "neither tail was taken");
            CHECKP(err <= 1e-13 * cabs(ref), p, "estimate %.3g above 1e-13 relative", err / cabs(ref));
        }
        if (!at_pole(p))
        {
            offpole++;
            declined_direct += tail == CAPMOB_D_TAIL_DIRECT;
            refused += tail == CAPMOB_D_TAIL_CLOSED && err > 1e-13 * cabs(ref);
        }
        taken_closed += tail == CAPMOB_D_TAIL_CLOSED;
        taken_em += tail == CAPMOB_D_TAIL_EM;
        if (tail != CAPMOB_D_TAIL_DIRECT)
        {
            worst_rel = e > worst_rel ? e : worst_rel;
            if (err > 0 && cabs(d - ref) / err > worst_cover)
            {
                worst_cover = cabs(d - ref) / err;
                if (getenv("TDP_VERBOSE"))
                {
                    printf("new worst error/estimate %.3g (tail %d, quantity %d, rel %.3g) at ", worst_cover, tail,
                           quantity, e);
                    test_print_point(p);
                    printf("\n");
                }
            }
        }
        if (getenv("TDP_VERBOSE"))
            printf("q %d theta %.3g tail %d rel %.3g est %.3g h %.3g\n", quantity,
                   p->has_theta ? fmpq_get_d(p->theta) + 3.14159265358979 * p->theta_pi : -1, tail, e,
                   err / cabs(ref), fmpq_get_d(p->h));
        /* the second method at the poles: Euler-Maclaurin (away from them
           the Arb value is the only reference) */
        if (at_pole(p))
        {
            _capmob_d_set_tail_method(1);
            dem = _capmob_d_eval_c(quantity, p, &eem, &terms, &s2);
            _capmob_d_set_tail_method(0);
            e2 = cabs(dem - ref) / cabs(ref);
            CHECKP(_capmob_d_last_tail() == CAPMOB_D_TAIL_EM, p, "Euler-Maclaurin not taken");
            CHECKP(e2 < 1e-13, p, "Euler-Maclaurin relative error %.3g", e2);
        }
    }
    acb_clear(z); capmob_info_clear(info); capmob_tol_clear(tol);
}

/* self and U_r at theta = 0 at p, then (if theta_off > 0) U_r and U_theta
   at theta_off and U_theta at theta_off2 */
static void
check_point(capmob_point_t p, int must_close, const fmpq_t theta_off, const fmpq_t theta_off2)
{
    p->has_theta = 0;
    check_against_arb(CAPMOB_SELF, p, must_close);
    fmpq_zero(p->theta);
    p->has_theta = 1;
    p->theta_pi = 0;
    check_against_arb(CAPMOB_UR, p, must_close);
    if (fmpq_sgn(theta_off) > 0)
    {
        fmpq_set(p->theta, theta_off);
        check_against_arb(CAPMOB_UR, p, must_close);
        check_against_arb(CAPMOB_UTHETA, p, must_close);
        fmpq_set(p->theta, theta_off2);
        check_against_arb(CAPMOB_UTHETA, p, must_close);
    }
}

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    fmpq_t hf, C, beta, EB, th1, th2;
    int i, n;
    flint_randinit(st);
    capmob_point_init(p);
    fmpq_init(hf); fmpq_init(C); fmpq_init(beta); fmpq_init(EB); fmpq_init(th1); fmpq_init(th2);

    /* synthetic tails */
    {
        const double complex small3[3] = { 0.5, -0.5 + 1e-3 * I, -1.5 };
        const double complex clustered[4] = { 0.5, 0.5 + 1e-13, -0.5, -1.5 };
        const double complex mixed[5] = { 0.5, -0.5, -1.5, 1500 - 800 * I, -400 + 2500 * I };
        const double complex mixed2[5] = { 0.5, -0.5, -1.5, 60 - 40 * I, -50 - 60 * I };
        const double complex far[5] = { 0.5, -0.5, -1.5, 300 - 200 * I, -100 - 3000 * I };
        const double complex nums0[2] = { 3 + I, -2 };
        const double complex nums[7] = { 1, 2 - I, -0.25, 7, 3 + 2 * I, -1, 0.5 };
        const double complex between[4] = { 0.5, -0.5, 10 + 2 * I, 2000 };
        const double complex close_large[4] = { 0.5, -0.5, 45 + 3 * I, 2000 * I };
        check_synthetic("small poles only", nums0, 2, small3, 3, 1e-3, 1);
        check_synthetic("a near-double small pole", nums0, 2, clustered, 4, 1e-3, 1);
        check_synthetic("large poles, deg P = 0", nums, 5, mixed, 5, 1e-3, 1);
        check_synthetic("large poles, deg P = 2", nums, 7, mixed, 5, 1e-3, 1);
        check_synthetic("large poles at tau = 1/50", nums, 6, mixed2, 5, 0.02, 1);
        check_synthetic("proper, large poles", nums, 3, mixed2, 5, 0.005, 1);
        /* |rho| tau = 3: the pieces cancel to 1/20, declined (Euler-Maclaurin) */
        check_synthetic("far large poles", nums, 6, far, 5, 0.001, 0);
        check_synthetic("a pole between the groups", nums0, 2, between, 4, 1e-3, 0);
        check_synthetic("a large pole too close", nums0, 2, close_large, 4, 1e-3, 0);
        check_synthetic("z too far from 1", nums0, 2, mixed, 5, 0.1, 0);
    }

    /* beta (betaB) = 1, EB = 1, h = 2b, C = 1, b = 1e-3 .. 1e-8: the
       closed form must be taken */
    {
        slong dens[4] = { 1000, 100000, 1000000, 100000000 };
        int k, model;
        fmpq_set_si(hf, 2, 1);
        fmpq_one(C); fmpq_one(beta); fmpq_one(EB);
        for (k = 0; k < 4; k++)
            for (model = 0; model < 3; model++)
            {
                set_point(p, dens[k], hf, C, model, beta, EB);
                /* away from the poles for b <= 1e-5 (theta d(rho) >= 45) */
                if (k > 0)
                {
                    fmpq_set_si(th1, 1, 1);
                    fmpq_set_si(th2, 3, 10);
                }
                else
                    fmpq_zero(th1);
                check_point(p, 1, th1, th2);
            }
    }

    /* random physical membranes near the plane (small beta puts the large
       pole far beyond 1/tau: there the closed form declines) */
    n = test_iterations(12);
    for (i = 0; i < n; i++)
    {
        slong den = (slong) pow(10.0, 4 + 4 * (n_randint(st, 1000) / 1000.0));
        int model = (int) n_randint(st, 3);
        test_rand_fmpq(hf, st, 1.2, 5);
        fmpq_set_si(C, 1 + (slong) n_randint(st, 3), 2);
        test_rand_fmpq(beta, st, -1, 1);
        fmpq_set_si(beta, (slong) (1000 * pow(10.0, fmpq_get_d(beta))), 1000);
        test_rand_fmpq(EB, st, -3, 3);
        fmpq_set_si(EB, (slong) (1000 * pow(10.0, fmpq_get_d(EB))) + 1, 1000);
        set_point(p, den, hf, C, model, beta, EB);
        /* away from the poles: theta in [0.05, 3], and theta in [h, 200 h]
           (there the large poles go by quadrature) */
        test_rand_fmpq(th1, st, 0.05, 3);
        test_rand_fmpq(th2, st, 0.05, 3);
        check_point(p, 0, th1, th2);
        test_rand_fmpq(th1, st, 1, 200);
        fmpq_mul(th1, th1, p->h);
        test_rand_fmpq(th2, st, 1, 200);
        fmpq_mul(th2, th2, p->h);
        check_point(p, 0, th1, th2);
    }
    printf("closed form %ld, Euler-Maclaurin %ld; worst relative error %.3g, worst error/estimate %.3g;\n"
           "away from the poles: %ld points, %ld declined to the direct sum, %ld with an estimate above 1e-13\n",
           taken_closed, taken_em, worst_rel, worst_cover, offpole, declined_direct, refused);
    CHECK(4 * (declined_direct + refused) <= offpole, "away from the poles, %ld of %ld points not within 1e-13",
          declined_direct + refused, offpole);

    fmpq_clear(hf); fmpq_clear(C); fmpq_clear(beta); fmpq_clear(EB); fmpq_clear(th1); fmpq_clear(th2);
    capmob_point_clear(p);
    flint_randclear(st);
    return test_finish();
}
