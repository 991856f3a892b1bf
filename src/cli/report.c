/* capmob report [--quick] [--plot FILE]: error against run time for self at
   h = 2b, beta = 1 (shear), b = 1e-1, 1e-3, 1e-6, one core, in one run.

   - arb, direct and fraction (docs/fraction-sum.md), at tolerances 1e-10 ..
     1e-100: the achieved error is the certified radius (relative to |z|);
   - mpfr (direct) at working precisions for 10 .. 100 digits, and double:
     the achieved error is |value - reference| / |z|, the reference being the
     arb value at 120 digits.
   Times are medians of repeated evaluations (at least 3, or 0.3 s), compute
   only.  The direct sums are left out where they would need more than
   CAPMOB_REPORT_MAX_TERMS terms (b = 1e-6: 3e7), with the count said.
   CSV on stdout; --plot draws it log-log with gnuplot in the figure style
   (docs/report.md, tools/figure-style.md). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <complex.h>
#include "cli/cli.h"
#include "io/output.h"

#define REPORT_MAX_TERMS 300000

static int
_cmpd(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

/* |a - ref| / |ref| as a double (upper estimate), or the relative radius of a
   certified ball when ref is NULL */
static double
_rel_error(const acb_t a, const acb_t ref)
{
    acb_t d;
    mag_t m, z;
    double r;
    acb_init(d); mag_init(m); mag_init(z);
    if (ref == NULL)
    {
        mag_max(m, arb_radref(acb_realref(a)), arb_radref(acb_imagref(a)));
        acb_get_mag_lower(z, a);
    }
    else
    {
        acb_sub(d, a, ref, 512);
        acb_get_mag(m, d);
        acb_get_mag_lower(z, ref);
    }
    r = mag_get_d(m) / mag_get_d(z);
    acb_clear(d); mag_clear(m); mag_clear(z);
    return r;
}

static void
_point(capmob_point_t p, slong bden)
{
    fmpq_t one;
    fmpq_init(one);
    fmpq_one(one);
    fmpq_set_si(p->b, 1, bden);
    fmpq_set_si(p->h, 2, bden);
    capmob_point_set_beta(p, one);
    fmpq_clear(one);
}

/* median seconds over repeated arb evaluations; the last value in z */
static int
_time_arb(double *sec, acb_t z, capmob_info_t info, const capmob_point_t p, slong digits,
          int method, int quick)
{
    capmob_tol_t tol;
    double t[64], t0, total = 0;
    int r = 0, status = CAPMOB_OK;
    capmob_tol_init(tol);
    capmob_tol_set_digits(tol, digits);
    tol->method = method;
    while (r < 64 && (r < 3 || (!quick && total < 0.3)))
    {
        t0 = cli_now();
        status = capmob_eval(z, info, CAPMOB_SELF, p, tol);
        t[r] = cli_now() - t0;
        total += t[r++];
        if (status != CAPMOB_OK || (quick && t[0] > 0.05))
            break;
    }
    qsort(t, r, sizeof(double), _cmpd);
    *sec = t[r / 2];
    capmob_tol_clear(tol);
    return status;
}

static const slong bden[3] = { 10, 1000, 1000000 };
static const char *bname[3] = { "1e-1", "1e-3", "1e-6" };   /* b as the tables write it */
static const slong digits[6] = { 10, 20, 30, 50, 70, 100 };
static const char *mname[3] = { "auto", "direct", "fraction" };

/* What one row of the report needs: the point b = 1/bden, its reference,
   the plot's data file (or NULL) and the expected direct terms at 30 digits. */
typedef struct
{
    capmob_point_t p;
    capmob_info_t info;
    acb_t ref, z;
    FILE *tab;
    int quick;
    slong b;
    const char *bs;             /* b in decimal */
    int bi;                     /* its index in bden */
    double est;
    int nblocks;                /* the plot's blocks: engine (colour) and b (points) of each */
    int blk_engine[16], blk_b[16];
}
report_t;

/* the plot's colour of each engine and method (tools/figure-style.md) */
enum { PLOT_ARB_DIRECT = 1, PLOT_ARB_FRACTION, PLOT_MPFR, PLOT_DOUBLE };

/* a new block of the plot's data, titled and remembered for its style */
static void
_block(report_t *R, int engine, const char *name)
{
    fprintf(R->tab, "\"%s, b = %s\"\n", name, R->bs);
    if (R->nblocks < 16)
    {
        R->blk_engine[R->nblocks] = engine;
        R->blk_b[R->nblocks++] = R->bi;
    }
}

/* the plot (png, svg or pdf by its extension): colour by engine and method,
   point type by b (tools/figure-style.md); 0, or -1 said on stderr */
static int
_plot(const char *path, const char *data, const report_t *R)
{
    static const int bpt[3] = { 7, 5, 9 };   /* filled circle, square, diamond */
    FILE *g;
    char msg[1200];
    int i;
    const char *t = out_plot_terminal(path);
    if ((g = out_plot_open(path, t != NULL && !strcmp(t, "pdfcairo") ? "10in,6.5in" : "1000,650", msg, sizeof(msg))) == NULL)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    fprintf(g, "set logscale xy; set format x '10^{%%L}'; set format y '10^{%%L}'\n"
               "set key inside bottom left font ',9'; set xrange [1e-110:1e-8]\n"
               "set xlabel 'achieved relative error (arb: certified radius; mpfr, double: against arb)'\n"
               "set ylabel 'seconds per evaluation (median, one core)'\n"
               "set title 'self at h = 2b, {/Symbol b} = 1: error against run time (colour: engine; points: b)'\n"
               "plot ");
    for (i = 0; i < R->nblocks; i++)
        fprintf(g, "%s'%s' index %d using 2:3 with linespoints lt %d pt %d ps 1.2 title columnheader(1)",
                i ? ", " : "", data, i, R->blk_engine[i], bpt[R->blk_b[i]]);
    fprintf(g, "\n");
    if (out_plot_close(g, path, msg, sizeof(msg)) != 0)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    return 0;
}

/* arb with one method at each number of digits */
static void
_report_arb(report_t *R, int m)
{
    int k, rows = 0;
    for (k = 0; k < 6; k++)
    {
        double sec, err;
        if (m == CAPMOB_METHOD_DIRECT && R->est * digits[k] / 30 > REPORT_MAX_TERMS)
        {
            printf("arb,direct,%s,%ld,,,%.0f,,not run: about %.2g terms\n", R->bs,
                   (long) digits[k], R->est * digits[k] / 30, R->est * digits[k] / 30);
            continue;
        }
        if (R->quick && digits[k] > 30)
            continue;
        if (_time_arb(&sec, R->z, R->info, R->p, digits[k], m, R->quick) != CAPMOB_OK)
        {
            printf("arb,%s,%s,%ld,,,,,failed: %s\n", mname[m], R->bs, (long) digits[k], R->info->reason);
            continue;
        }
        err = _rel_error(R->z, NULL);
        printf("arb,%s,%s,%ld,%.3e,%.2e,%ld,%ld,certified\n", mname[m], R->bs,
               (long) digits[k], sec, err, (long) R->info->terms, (long) R->info->prec);
        if (R->tab != NULL && rows++ == 0)    /* gnuplot stops at an empty block */
            _block(R, m == CAPMOB_METHOD_DIRECT ? PLOT_ARB_DIRECT : PLOT_ARB_FRACTION,
                   m == CAPMOB_METHOD_DIRECT ? "arb direct" : "arb fraction");
        if (R->tab != NULL)
            fprintf(R->tab, "%ld %.3e %.3e\n", (long) digits[k], err, sec);
        fflush(stdout);
    }
    if (R->tab != NULL && rows > 0)
        fputs("\n\n", R->tab);
}

/* the MPFR engine (a direct sum) at each number of digits, against the reference */
static void
_report_mpfr(report_t *R)
{
    int k;
    if (R->est > REPORT_MAX_TERMS)
    {
        printf("mpfr,direct,%s,,,,%.0f,,not run: about %.2g terms\n", R->bs, R->est, R->est);
        return;
    }
    if (R->tab != NULL)
        _block(R, PLOT_MPFR, "mpfr direct");
    for (k = 0; k < 6; k++)
    {
        double t[16], rad, err, t0;
        long terms = 0;
        int r, reps = R->quick ? 1 : 3;
        long bits = (long) ceil(digits[k] * 3.3219280948873623) + 32;
        if (R->quick && digits[k] > 30)
            continue;
        for (r = 0; r < reps; r++)
        {
            t0 = cli_now();
            capmob_mpfr_eval(R->z, &rad, &terms, CAPMOB_SELF, R->p, bits);
            t[r] = cli_now() - t0;
        }
        qsort(t, reps, sizeof(double), _cmpd);
        err = _rel_error(R->z, R->ref);
        printf("mpfr,direct,%s,%ld,%.3e,%.2e,%ld,%ld,error against arb\n", R->bs,
               (long) digits[k], t[reps / 2], err, terms, bits);
        if (R->tab != NULL)
            fprintf(R->tab, "%ld %.3e %.3e\n", (long) digits[k], err > 0 ? err : 1e-300, t[reps / 2]);
        fflush(stdout);
    }
    if (R->tab != NULL)
        fputs("\n\n", R->tab);
}

/* the double engine, timed after a first call (its tables are made on first
   use); it runs even where it refuses (b = 1e-6: its error estimate is about
   1e-7), to show how far off it is */
static void
_report_double(report_t *R)
{
    capmob_d_result_t v;
    double t0, sec, err;
    int n = R->quick ? 3 : 1000, r;
    capmob_d_eval(&v, CAPMOB_SELF, R->p);
    t0 = cli_now();
    for (r = 0; r < n; r++)
        capmob_d_eval(&v, CAPMOB_SELF, R->p);
    sec = (cli_now() - t0) / n;
    acb_zero(R->z);
    arf_set_d(arb_midref(acb_realref(R->z)), v.re);
    arf_set_d(arb_midref(acb_imagref(R->z)), v.im);
    err = _rel_error(R->z, R->ref);
    printf("double,auto,%s,16,%.3e,%.2e,%ld,53,error against arb%s\n", R->bs, sec, err, v.terms,
           v.status == CAPMOB_OK && v.err <= 1e-13 * hypot(v.re, v.im) ? ""
           : " (its own estimate is above 1e-13: eval --engine double refuses)");
    if (R->tab != NULL)
    {
        _block(R, PLOT_DOUBLE, "double");
        fprintf(R->tab, "16 %.3e %.3e\n\n\n", err > 0 ? err : 1e-17, sec);
    }
}

/* 0: parsed; 1: --help printed; 2: bad usage printed */
static int
_report_args(int *quick, const char **png, int argc, char **argv)
{
    int i;
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--quick"))
            *quick = 1;
        else if ((!strcmp(argv[i], "--png") || !strcmp(argv[i], "--plot")) && i + 1 < argc)
            *png = argv[++i];
        else
        {
            FILE *f = strcmp(argv[i], "--help") ? stderr : stdout;
            fprintf(f, "usage: capmob report [--quick] [--plot FILE.png|.svg|.pdf]\n"
                       "  error against run time of self at h = 2b, beta = 1, b = 1e-1, 1e-3, 1e-6:\n"
                       "  arb (direct, fraction) at 10..100 digits, mpfr, double; CSV on stdout\n");
            return f == stdout ? 1 : 2;
        }
    }
    return 0;
}

int
cmd_report(int argc, char **argv)
{
    const char *png = NULL;
    char tmpname[] = "/tmp/capmob-report-XXXXXX", msg[1200];
    report_t R;
    int i, r, status = 0;

    R.quick = 0;
    R.tab = NULL;
    R.nblocks = 0;
    if ((r = _report_args(&R.quick, &png, argc, argv)) != 0)
        return r == 1 ? 0 : 2;
    if (png != NULL && out_plot_check(png, msg, sizeof(msg)) != 0)
        return fprintf(stderr, "capmob: error: option '--plot': %s\n", msg), 2;
    if (png != NULL && (R.tab = out_temp_file(tmpname)) == NULL)
        return 1;
    capmob_point_init(R.p); capmob_info_init(R.info);
    acb_init(R.ref); acb_init(R.z);
    printf("engine,method,b,digits_asked,median_seconds,achieved_rel_error,terms,prec,note\n");
    for (i = 0; i < 3; i++)
    {
        capmob_tol_t tol;
        R.b = bden[i];
        R.bs = bname[i];
        R.bi = i;
        R.est = log(10.0) * 30 / (2 * log1p(2.0 / bden[i]));
        _point(R.p, bden[i]);
        capmob_tol_init(tol);
        capmob_tol_set_digits(tol, 120);
        if (capmob_eval(R.ref, R.info, CAPMOB_SELF, R.p, tol) != CAPMOB_OK)
        {
            fprintf(stderr, "capmob: report: no reference at b = %s: %s\n", bname[i], R.info->reason);
            status = 1;
        }
        capmob_tol_clear(tol);
        _report_arb(&R, CAPMOB_METHOD_DIRECT);
        _report_arb(&R, CAPMOB_METHOD_FRACTION);
        _report_mpfr(&R);
        _report_double(&R);
    }
    if (R.tab != NULL)
    {
        fclose(R.tab);
        if (_plot(png, tmpname, &R) != 0)
            status = 1;
        remove(tmpname);
    }
    capmob_point_clear(R.p); capmob_info_clear(R.info);
    acb_clear(R.ref); acb_clear(R.z);
    return status;
}
