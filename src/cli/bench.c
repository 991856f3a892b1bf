/* capmob bench: compute time per point of the certified engine, as medians
   over repeated runs in one process (start-up excluded, as in 'seconds'). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>
#include <complex.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "double/double.h"

static int
_cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

/* The time domain near the plane (issue 19): the step response at tau =
   1e-3, 1 and 1e3, 30 digits, for each membrane at b = 1/10 (the direct
   sum) down to 1e-6 (Euler-Maclaurin past 4096 modes), median over runs in
   one process, and the ratio to b = 1/10 of the same membrane and tau in
   the same run. */
static void
_bench_time(int quick)
{
    static const char *bs[] = { "1/10", "1/1000", "1/10000", "1/1000000" };
    static const char *mname[] = { "shear", "bending", "both" };
    static const char *meth[] = { "auto", "direct", "fraction", "euler-maclaurin" };
    static const char *taus[] = { "1/1000", "1", "1000" };
    int model, i, r, k, reps = quick ? 3 : 15;
    double base = 0;
    printf("\ntime domain, self-step, 30 digits: model,tau,b,h,method,terms,prec,median_seconds,"
           "ratio_to_b_1/10,runs\n");
    for (model = 0; model < 3; model++)
        for (k = 0; k < 3; k++)
        for (i = 0; i < 4; i++)
        {
            capmob_time_point_t p;
            capmob_tol_t tol;
            capmob_info_t info;
            arb_t v;
            double *t = io_malloc(sizeof(double) * reps), med;
            int status = CAPMOB_OK;
            capmob_time_point_init(p); capmob_tol_init(tol); capmob_info_init(info); arb_init(v);
            fmpq_set_str(p->b, bs[i], 10);
            fmpq_mul_ui(p->h, p->b, 2);
            fmpq_set_str(p->tau, taus[k], 10);
            p->model = model == 0 ? CAPMOB_MODEL_SHEAR : model == 1 ? CAPMOB_MODEL_BENDING : CAPMOB_MODEL_BOTH;
            if (model == 2)
                fmpq_set_si(p->EB, 2, 3);
            capmob_tol_set_digits(tol, 30);
            for (r = 0; r < reps && status == CAPMOB_OK; r++)
            {
                double t0 = cli_now();
                status = capmob_time_eval(v, info, CAPMOB_TIME_STEP, p, tol);
                t[r] = cli_now() - t0;
            }
            if (status != CAPMOB_OK)
                printf("%s,%s,%s,2b,failed: %s\n", mname[model], taus[k], bs[i], info->reason);
            else
            {
                qsort(t, reps, sizeof(double), _cmp);
                med = t[reps / 2];
                if (i == 0)
                    base = med;
                printf("%s,%s,%s,2b,%s,%ld,%ld,%.3e,%.1f,%d\n", mname[model], taus[k], bs[i],
                       info->method >= 0 && info->method < 4 ? meth[info->method] : "?", (long) info->terms,
                       (long) info->prec, med, med / base, reps);
            }
            fflush(stdout);
            free(t);
            capmob_time_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info); arb_clear(v);
        }
}

/* median seconds of `reps` evaluations of self at b, h = 2b, beta, digits */
static int
_bench_point(const char *b, const char *beta, const char *EB, slong digits, int method, int reps,
             double *median, slong *terms, slong *prec)
{
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    fmpq_t q;
    acb_t z;
    double *t = io_malloc(sizeof(double) * reps);
    char msg[200];
    int r, status = CAPMOB_OK;

    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    fmpq_init(q); acb_init(z);
    capmob_parse_rational(p->b, b, msg, sizeof(msg));
    fmpq_mul_ui(p->h, p->b, 2);
    capmob_parse_rational(q, beta, msg, sizeof(msg));
    capmob_point_set_beta(p, q);
    if (EB != NULL)
    {
        fmpq_t e;
        fmpq_init(e);
        capmob_parse_rational(e, EB, msg, sizeof(msg));
        capmob_point_set_beta_EB(p, q, e);
        fmpq_clear(e);
    }
    capmob_tol_set_digits(tol, digits);
    tol->method = method;
    for (r = 0; r < reps && status == CAPMOB_OK; r++)
    {
        double t0 = cli_now();
        status = capmob_self(z, info, p, tol);
        t[r] = cli_now() - t0;
    }
    qsort(t, reps, sizeof(double), _cmp);
    *median = t[reps / 2];
    *terms = info->terms;
    *prec = info->prec;
    free(t);
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    fmpq_clear(q); acb_clear(z);
    return status;
}

/* median seconds of ur or utheta at h, theta, beta = 1 (shear), 30 digits */
static int
_bench_deformation(int quantity, const char *h, const char *theta, int method, int reps,
                   double *median, slong *terms)
{
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    fmpq_t q;
    acb_t z;
    double t[64];
    char msg[200];
    int r, status = CAPMOB_OK;
    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    fmpq_init(q); acb_init(z);
    capmob_parse_rational(p->h, h, msg, sizeof(msg));
    fmpq_div_2exp(p->b, p->h, 1);
    fmpq_one(q);
    capmob_point_set_beta(p, q);
    p->has_theta = 1;
    capmob_parse_rational(p->theta, theta, msg, sizeof(msg));
    tol->method = method;
    reps = FLINT_MIN(reps, 64);
    for (r = 0; r < reps && status == CAPMOB_OK; r++)
    {
        double t0 = cli_now();
        status = capmob_eval(z, info, quantity, p, tol);
        t[r] = cli_now() - t0;
    }
    qsort(t, r, sizeof(double), _cmp);
    *median = t[r / 2];
    *terms = info->terms;
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    fmpq_clear(q); acb_clear(z);
    return status;
}

/* |v - ref| / |ref| of a double complex against a certified value */
static double
_rel_err(double complex v, const acb_t ref)
{
    mag_t zm;
    double e = hypot(creal(v) - arf_get_d(arb_midref(acb_realref(ref)), ARF_RND_NEAR),
                     cimag(v) - arf_get_d(arb_midref(acb_imagref(ref)), ARF_RND_NEAR));
    mag_init(zm);
    acb_get_mag_lower(zm, ref);
    e /= mag_get_d(zm);
    mag_clear(zm);
    return e;
}

/* the engines side by side: time per evaluation and error against the
   certified value, at b, h = 2b, beta = 1, C = 1 */
static void
_bench_engines(int quick)
{
    static const char *bs[4] = { "1/10", "1/100", "1/1000", "1/1000000" };
    int i;
    printf("\nengine,b,h,beta,digits,median_seconds,evals_per_second,rel_error_vs_certified,terms\n");
    for (i = 0; i < 4; i++)
    {
        capmob_point_t p;
        capmob_tol_t tol;
        capmob_info_t info;
        acb_t ref, v;
        fmpq_t q;
        char msg[64];
        int r, reps;
        double t[401], med, err;
        long terms;
        capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
        acb_init(ref); acb_init(v); fmpq_init(q);
        capmob_parse_rational(p->b, bs[i], msg, sizeof(msg));
        fmpq_mul_ui(p->h, p->b, 2);
        fmpq_one(q);
        capmob_point_set_beta(p, q);
        capmob_tol_set_digits(tol, 30);
        capmob_eval(ref, info, CAPMOB_SELF, p, tol);
        /* arb at 30 digits */
        reps = quick ? 3 : (i == 2 ? 21 : 51);
        for (r = 0; r < reps; r++)
        {
            double t0 = cli_now();
            capmob_eval(v, info, CAPMOB_SELF, p, tol);
            t[r] = cli_now() - t0;
        }
        qsort(t, reps, sizeof(double), _cmp);
        med = t[reps / 2];
        printf("arb,%s,2b,1,30,%.3e,%.3g,certified (radius %.1e),%ld\n", bs[i], med, 1 / med,
               mag_get_d(arb_radref(acb_realref(ref))) / fabs(arf_get_d(arb_midref(acb_realref(ref)), ARF_RND_NEAR)),
               (long) info->terms);
        /* mpfr at 30 digits (2 x 100 + 64 bits, as --engine mpfr); it sums
           directly, 3e7 terms at b = 1e-6: not run there */
        reps = quick ? 1 : (i == 2 ? 3 : 11);
        if (i == 3)
            reps = 0;
        for (r = 0; r < reps; r++)
        {
            double rad, t0 = cli_now();
            capmob_mpfr_eval(v, &rad, &terms, CAPMOB_SELF, p, 2 * 100 + 64);
            t[r] = cli_now() - t0;
        }
        if (i == 3)
            printf("mpfr,%s,2b,1,30,,,not run (direct sum: 3e7 terms),\n", bs[i]);
        else
        {
        qsort(t, reps, sizeof(double), _cmp);
        med = t[reps / 2];
        acb_sub(v, v, ref, 256);
        err = (mag_get_d(arb_radref(acb_realref(v))) + fabs(arf_get_d(arb_midref(acb_realref(v)), ARF_RND_NEAR))
               + mag_get_d(arb_radref(acb_imagref(v))) + fabs(arf_get_d(arb_midref(acb_imagref(v)), ARF_RND_NEAR)));
        {
            mag_t zm;
            mag_init(zm);
            acb_get_mag_lower(zm, ref);
            err /= mag_get_d(zm);
            mag_clear(zm);
        }
        printf("mpfr,%s,2b,1,30,%.3e,%.3g,%.2e,%ld\n", bs[i], med, 1 / med, err, terms);
        }
        /* double */
        {
            int n = quick ? 100 : (i == 0 ? 200000 : i == 1 ? 20000 : 2000), k;
            double complex dv = 0, acc = 0;
            double t0, e;
            int st;
            reps = quick ? 3 : 7;
            for (r = 0; r < reps; r++)
            {
                t0 = cli_now();
                for (k = 0; k < n; k++)
                {
                    dv = _capmob_d_eval_c(CAPMOB_SELF, p, NULL, &terms, &st);
                    acc += dv;
                }
                t[r] = (cli_now() - t0) / n;
            }
            qsort(t, reps, sizeof(double), _cmp);
            med = t[reps / 2];
            e = _rel_err(dv, ref);
            printf("double,%s,2b,1,16,%.3e,%.3g,%.2e,%ld%s\n", bs[i], med, 1 / med, e, terms, creal(acc) == 0.12345 ? " " : "");
            /* the C API for simulations, from doubles: capmob_d_self (timed through its
               complex core _capmob_d_self_c, which the public call wraps) */
            {
                double bd = fmpq_get_d(p->b), hd = 2 * bd;
                double complex al = -4 * I * hd;  /* -4iBh/beta, B = 1 (C = 1), beta = 1 */
                for (r = 0; r < reps; r++)
                {
                    t0 = cli_now();
                    for (k = 0; k < n; k++)
                        acc += _capmob_d_self_c(bd, hd, 1.0, al * (1 + 1e-12 * k), 0);
                    t[r] = (cli_now() - t0) / n;
                }
                qsort(t, reps, sizeof(double), _cmp);
                med = t[reps / 2];
                dv = _capmob_d_self_c(bd, hd, 1.0, al, 0);
                e = _rel_err(dv, ref);
                printf("double capmob_d_self,%s,2b,1,16,%.3e,%.3g,%.2e,%ld%s\n", bs[i], med, 1 / med, e, terms,
                       creal(acc) == 0.12345 ? " " : "");
            }
        }
        fflush(stdout);
        capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
        acb_clear(ref); acb_clear(v); fmpq_clear(q);
    }
}

/* The double engine near the planar limit, side by side in one run: the
   closed-form tail (src/double/planar_tail.c, the default) and the Euler-Maclaurin
   tail (src/double/em.c) through capmob_d_self, for shear (beta = 1),
   bending (betaB = 1) and both (beta = 1, EB = 1) at h = 2b, C = 1; b = 1/10
   sums directly.  Median microseconds per call, the ratio to b = 1/10 of the
   same model, and the error against the certified value. */
static void
_bench_double_planar(int quick)
{
    static const char *bs[] = { "1/10", "1/1000", "1/1000000", "1/100000000" };
    static const char *mname[] = { "shear", "bending", "both" };
    double t[7], base[3] = { 0, 0, 0 };
    int model, i, tail, r, k, reps = quick ? 3 : 7;
    printf("\ndouble near the planar limit: model,b,tail,median_seconds,ratio_to_b_1/10,rel_error\n");
    for (model = 0; model < 3; model++)
        for (i = 0; i < 4; i++)
            for (tail = 0; tail < (i == 0 ? 1 : 2); tail++)
            {
                capmob_point_t p;
                capmob_tol_t tol;
                capmob_info_t info;
                acb_t ref;
                fmpq_t one;
                double bd, hd, med, e;
                double complex al = 0, ab = 0, v = 0, acc = 0;
                int n = quick ? 200 : 20000;
                capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
                acb_init(ref); fmpq_init(one);
                fmpq_one(one);
                fmpq_set_str(p->b, bs[i], 10);
                fmpq_mul_ui(p->h, p->b, 2);
                fmpq_one(p->C);
                if (model != 1)
                    capmob_point_set_beta(p, one);
                if (model == 1)
                    capmob_point_set_betaB(p, one);
                if (model == 2)
                    capmob_point_set_beta_EB(p, one, one);
                capmob_tol_set_digits(tol, 20);
                if (capmob_eval(ref, info, CAPMOB_SELF, p, tol) != CAPMOB_OK)
                {
                    printf("%s,%s,,failed: %s\n", mname[model], bs[i], info->reason);
                    continue;
                }
                bd = fmpq_get_d(p->b);
                hd = 2 * bd;
                if (model != 1)
                    al = -4 * I * hd;                   /* -4iBh/beta */
                if (model == 1)
                    ab = -32 * I * hd * hd * hd;        /* -32i h^3/betaB^3 */
                if (model == 2)
                    ab = -6 * I * hd * hd * hd;         /* -6iB EB h^3/beta */
                _capmob_d_set_tail_method(tail);
                for (r = 0; r < reps; r++)
                {
                    double t0 = cli_now();
                    for (k = 0; k < n; k++)
                        acc += _capmob_d_self_c(bd, hd, 1.0, al * (1 + 1e-12 * k), ab * (1 + 1e-12 * k));
                    t[r] = (cli_now() - t0) / n;
                }
                v = _capmob_d_self_c(bd, hd, 1.0, al, ab);
                _capmob_d_set_tail_method(0);
                qsort(t, reps, sizeof(double), _cmp);
                med = t[reps / 2];
                if (i == 0)
                    base[model] = med;
                e = _rel_err(v, ref);
                printf("%s,%s,%s,%.3e,%.2f,%.2e%s\n", mname[model], bs[i],
                       i == 0 ? "direct" : tail == 0 ? "closed form" : "Euler-Maclaurin", med, med / base[model], e,
                       creal(acc) == 0.12345 ? " " : "");
                fflush(stdout);
                capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
                acb_clear(ref); fmpq_clear(one);
            }
}

/* The double engine's U_r and U_theta near the plane (capmob_d_eval, exact
   point in): h = 1/5 sums directly, h = 2e-6 takes the closed forms (at the
   poles the tail, elsewhere the whole series); beta = 1, C = 1. */
static void
_bench_double_deformation(int quick)
{
    static const char *hs[] = { "1/5", "2/1000000" };
    static const struct { int q; const char *theta; int pi; } qs[] = {
        { CAPMOB_UR, "1", 0 }, { CAPMOB_UTHETA, "1", 0 }, { CAPMOB_UR, "0", 0 }, { CAPMOB_UR, "1", 1 },
    };
    double t[7], base = 0;
    int iq, i, r, k, reps = quick ? 3 : 7, n = quick ? 100 : 5000;
    printf("\ndouble deformation: quantity,theta,h,median_seconds,ratio_to_h_1/5,rel_error\n");
    for (iq = 0; iq < 4; iq++)
        for (i = 0; i < 2; i++)
        {
            capmob_point_t p;
            capmob_tol_t tol;
            capmob_info_t info;
            acb_t ref;
            fmpq_t one;
            double complex v = 0, acc = 0;
            double med, err;
            long terms;
            int st;
            capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
            acb_init(ref); fmpq_init(one);
            fmpq_one(one);
            fmpq_set_str(p->h, hs[i], 10);
            fmpq_one(p->C);
            capmob_point_set_beta(p, one);
            p->has_theta = 1;
            fmpq_set_str(p->theta, qs[iq].theta, 10);
            p->theta_pi = qs[iq].pi;
            capmob_tol_set_digits(tol, 20);
            if (capmob_eval(ref, info, qs[iq].q, p, tol) != CAPMOB_OK)
                printf("%s,%s,%s,failed: %s\n", capmob_quantity_name(qs[iq].q), qs[iq].pi ? "pi" : qs[iq].theta,
                       hs[i], info->reason);
            else
            {
                v = _capmob_d_eval_c(qs[iq].q, p, &err, &terms, &st);   /* tables made on first use */
                for (r = 0; r < reps; r++)
                {
                    double t0 = cli_now();
                    for (k = 0; k < n; k++)
                        acc += _capmob_d_eval_c(qs[iq].q, p, &err, &terms, &st);
                    t[r] = (cli_now() - t0) / n;
                }
                qsort(t, reps, sizeof(double), _cmp);
                med = t[reps / 2];
                if (i == 0)
                    base = med;
                printf("%s,%s,%s,%.3e,%.2f,%.2e%s\n", capmob_quantity_name(qs[iq].q),
                       qs[iq].pi ? "pi" : qs[iq].theta, hs[i], med, med / base, _rel_err(v, ref),
                       creal(acc) == 0.12345 ? " " : "");
            }
            fflush(stdout);
            capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
            acb_clear(ref); fmpq_clear(one);
        }
}

int
cmd_bench(int argc, char **argv)
{
    /* side by side in one run: the direct sum and the closed form
       (docs/fraction-sum.md) at the same points, and the closed form where the
       direct sum is out of reach (b = 1e-6: 3e7 terms) */
    enum { A = CAPMOB_METHOD_AUTO, D = CAPMOB_METHOD_DIRECT, F = CAPMOB_METHOD_FRACTION };
    static const char *mname[3] = { "auto", "direct", "fraction" };
    static const struct { const char *b, *beta, *EB; slong digits; int method, reps; } cases[] = {
        { "1/10", "1", NULL, 30, A, 201 },
        { "1/10", "1", "1", 30, A, 201 },
        { "1/10", "1", NULL, 15, A, 201 },
        { "1/10", "1", NULL, 100, A, 51 },
        { "1/10", "1", NULL, 1000, A, 7 },           /* high precision (issue 17, target 2) */
        { "1/10", "1", NULL, 3000, A, 3 },
        { "1/10", "1", NULL, 10000, A, 1 },
        { "1/10", "1", NULL, 30, F, 51 },
        { "1/100", "1", NULL, 30, D, 21 },
        { "1/100", "1", NULL, 30, F, 51 },
        { "1/1000", "1", NULL, 30, D, 5 },
        { "1/1000", "1", NULL, 30, F, 51 },
        { "1/1000000", "1", NULL, 30, F, 51 },
        { "1/1000000", "1", "1", 30, F, 21 },
        { "1/100000000", "1", NULL, 30, F, 21 },
    };
    size_t i, ncases = sizeof(cases) / sizeof(cases[0]);
    int quick = 0, near = 0, points = 0, worst = 10, worst_set = 0, a, bad = 0;
    unsigned long long seed = 1;

    for (a = 2; a < argc && !bad; a++)
    {
        char *end;
        if (!strcmp(argv[a], "--quick"))
            quick = 1;
        else if (!strcmp(argv[a], "--near-plane"))
            near = 1;
        else if (!strcmp(argv[a], "--points") || !strcmp(argv[a], "--seed") || !strcmp(argv[a], "--worst"))
        {
            int count = strcmp(argv[a], "--seed") != 0;
            unsigned long long v = a + 1 < argc ? strtoull(argv[a + 1], &end, 10) : 0;
            if (a + 1 == argc || *end != '\0' || argv[a + 1][0] == '-' || end == argv[a + 1]
                || (count && (v < 1 || v > 100000)))
            {
                fprintf(stderr, "capmob bench: %s takes %s, not '%s'\n", argv[a],
                        count ? "a count from 1 to 100000" : "a non-negative integer",
                        a + 1 < argc ? argv[a + 1] : "nothing");
                return 2;
            }
            if (!strcmp(argv[a], "--points"))
                points = (int) v;
            else if (!strcmp(argv[a], "--worst"))
                worst = (int) v, worst_set = 1;
            else
                seed = v;
            a++;
        }
        else
            bad = 1;
    }
    if (bad)
    {
        int help = !strcmp(argv[a - 1], "--help");
        fprintf(help ? stdout : stderr,
                "usage: capmob bench [--quick]\n"
                "       capmob bench --near-plane [--points N] [--seed S] [--worst K] [--quick]\n"
                "  median compute time of 'self' at h = 2b over repeated runs, one core;\n"
                "  --near-plane: one evaluation each of a fixed-seed random sample of N points\n"
                "  (default 200, seed 1; --quick: 12) near the planar membrane, self, ur and utheta,\n"
                "  every membrane, 30 and 100 digits: p50, p90, p99, max, and the K slowest\n"
                "  evaluations (default 10) as the capmob eval commands that reproduce them\n"
                "  (docs/report.md)\n");
        if (!help)
            fprintf(stderr, "capmob bench: unknown option '%s'\n", argv[a - 1]);
        return help ? 0 : 2;
    }
    if (!near && (points > 0 || seed != 1 || worst_set))
    {
        fprintf(stderr, "capmob bench: --points, --seed and --worst go with --near-plane\n");
        return 2;
    }
    if (near)
    {
        int refused = cli_bench_near_plane(points > 0 ? points : quick ? 12 : 200, (uint64_t) seed, worst);
        if (refused > 0)
            fprintf(stderr, "capmob bench --near-plane: %d evaluations refused (listed)\n", refused);
        return 0;
    }
    printf("case,b,h,beta,EB,digits,method,terms,prec,median_seconds,runs\n");
    for (i = 0; i < ncases; i++)
    {
        double med;
        slong terms, prec;
        int reps = quick ? 3 : cases[i].reps;
        if (quick && cases[i].digits > 1000)
            continue;                                /* seconds each */
        if (_bench_point(cases[i].b, cases[i].beta, cases[i].EB, cases[i].digits, cases[i].method,
                         reps, &med, &terms, &prec) != CAPMOB_OK)
        {
            fprintf(stderr, "capmob: bench case %zu failed\n", i + 1);
            return 1;
        }
        printf("%zu,%s,2b,%s,%s,%ld,%s,%ld,%ld,%.3e,%d\n", i + 1, cases[i].b, cases[i].beta,
               cases[i].EB ? cases[i].EB : "0", (long) cases[i].digits, mname[cases[i].method], (long) terms,
               (long) prec, med, reps);
        fflush(stdout);
    }
    {
        /* the deformation near the plane: the direct sum at h = 1/5 (auto), the
           closed form at h = 2e-6, where the direct sum would need 3e7 terms */
        static const struct { int q; const char *h, *theta; int method, reps; } dc[] = {
            { CAPMOB_UR, "1/5", "1", CAPMOB_METHOD_AUTO, 21 },
            { CAPMOB_UR, "2/1000000", "1", CAPMOB_METHOD_AUTO, 11 },
            { CAPMOB_UR, "2/1000000", "0", CAPMOB_METHOD_AUTO, 11 },
            { CAPMOB_UTHETA, "1/5", "1", CAPMOB_METHOD_AUTO, 21 },
            { CAPMOB_UTHETA, "2/1000000", "1", CAPMOB_METHOD_AUTO, 11 },
        };
        printf("\nquantity,h,theta,beta,digits,method,terms,median_seconds,runs\n");
        for (i = 0; i < sizeof(dc) / sizeof(dc[0]); i++)
        {
            double med;
            slong terms;
            int reps = quick ? 1 : dc[i].reps;
            if (_bench_deformation(dc[i].q, dc[i].h, dc[i].theta, dc[i].method, reps, &med, &terms) != CAPMOB_OK)
            {
                fprintf(stderr, "capmob: bench deformation case %zu failed\n", i + 1);
                return 1;
            }
            printf("%s,%s,%s,1,30,%s,%ld,%.3e,%d\n", capmob_quantity_name(dc[i].q), dc[i].h, dc[i].theta,
                   terms > 1 ? "direct" : "fraction", (long) terms, med, reps);
            fflush(stdout);
        }
    }
    _bench_engines(quick);
    _bench_double_planar(quick);
    _bench_double_deformation(quick);
    _bench_time(quick);
    return 0;
}
