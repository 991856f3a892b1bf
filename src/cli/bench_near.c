/* capmob bench --near-plane: the cost of a fixed-seed random sample of
   points near the planar membrane (issue 17, target 4), one evaluation
   each, as a user evaluating scattered points would pay it: p50, p90, p99
   and max per quantity and digits, and the worst points as the `capmob
   eval` commands that reproduce them.

   The sample: self, ur, utheta; shear (beta), bending (betaB) and shear
   with bending (beta, EB); b in [1e-12, 1e-2] and beta in [1e-3, 1e5]
   log-uniform, h/b in [1.2, 5], EB in [1e-3, 1e3], betaB in [1e-2, 1e3],
   theta = k pi/1000 with k in 0..1000; every number an exact decimal of
   three significant digits, from splitmix64 (the same sample on every
   machine). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <stdint.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "text/args.h"

#define NP_ARGS 6

typedef struct
{
    int quantity, digits, status;
    char arg[NP_ARGS][48];
    int nargs;
    double seconds;
    char reason[256];
}
np_eval_t;

static uint64_t
_splitmix(uint64_t *s)
{
    uint64_t z = (*s += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* uniform in [0, 1) */
static double
_unif(uint64_t *s)
{
    return (double) (_splitmix(s) >> 11) * 0x1.0p-53;
}

/* a decimal m e x of three significant digits (m in 100..999), log-uniform
   in [lo, hi]; *m and *x returned for products */
static void
_decimal(char *buf, size_t len, long *m, long *x, double lo, double hi, uint64_t *s)
{
    double l = log10(lo) + _unif(s) * (log10(hi) - log10(lo)), e = floor(l);
    *m = (long) floor(pow(10, l - e + 2));
    *m = FLINT_MAX(100, FLINT_MIN(999, *m));
    *x = (long) e - 2;
    snprintf(buf, len, "%lde%ld", *m, *x);
}

/* one point of the sample into two evaluations (30 and 100 digits) */
static void
_draw(np_eval_t *ev, uint64_t *s)
{
    static const int qs[3] = { CAPMOB_SELF, CAPMOB_UR, CAPMOB_UTHETA };
    char v[24];
    long bm, bx, rm, m, x;
    int q = qs[_splitmix(s) % 3], model = (int) (_splitmix(s) % 3), n = 0, d;
    _decimal(v, sizeof(v), &bm, &bx, 1e-12, 1e-2, s);
    if (q == CAPMOB_SELF)
        snprintf(ev[0].arg[n++], 48, "b=%s", v);
    rm = 120 + (long) (_splitmix(s) % 381);          /* h/b = 1.20 .. 5.00 */
    snprintf(ev[0].arg[n++], 48, "h=%lde%ld", bm * rm, bx - 2);
    if (q != CAPMOB_SELF)
        snprintf(ev[0].arg[n++], 48, "theta=%ld/1000*pi", (long) (_splitmix(s) % 1001));
    if (model != 1)
    {
        _decimal(v, sizeof(v), &m, &x, 1e-3, 1e5, s);
        snprintf(ev[0].arg[n++], 48, "beta=%s", v);
    }
    if (model == 2)
    {
        _decimal(v, sizeof(v), &m, &x, 1e-3, 1e3, s);
        snprintf(ev[0].arg[n++], 48, "EB=%s", v);
    }
    if (model == 1)
    {
        _decimal(v, sizeof(v), &m, &x, 1e-2, 1e3, s);
        snprintf(ev[0].arg[n++], 48, "betaB=%s", v);
    }
    ev[0].nargs = n;
    ev[0].quantity = q;
    ev[1] = ev[0];
    for (d = 0; d < 2; d++)
        ev[d].digits = d == 0 ? 30 : 100;
}

static void
_run(np_eval_t *ev)
{
    text_kv_t kv;
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t z;
    char msg[200];
    int i;
    double t0;
    memset(&kv, 0, sizeof(kv));
    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info); acb_init(z);
    ev->reason[0] = '\0';
    ev->status = CAPMOB_ERR_INPUT;
    for (i = 0; i < ev->nargs; i++)
        if (text_kv_add(&kv, ev->arg[i], msg, sizeof(msg)) != 0)
            goto bad;
    if (text_point_from_kv(p, &kv, ev->quantity, msg, sizeof(msg)) != 0)
        goto bad;
    capmob_tol_set_digits(tol, ev->digits);
    t0 = cli_now();
    ev->status = capmob_eval(z, info, ev->quantity, p, tol);
    ev->seconds = cli_now() - t0;
    if (ev->status != CAPMOB_OK)
        snprintf(ev->reason, sizeof(ev->reason), "%s", info->reason);
    goto done;
bad:
    snprintf(ev->reason, sizeof(ev->reason), "%s", msg);
    ev->seconds = 0;
done:
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info); acb_clear(z);
}

static int
_cmp_d(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

static int
_cmp_slow(const void *a, const void *b)
{
    double x = ((const np_eval_t *) a)->seconds, y = ((const np_eval_t *) b)->seconds;
    return (x < y) - (x > y);
}

/* the nearest-rank percentile of n sorted values */
static double
_pct(const double *t, int n, double p)
{
    int k = (int) ceil(p * n) - 1;
    return t[FLINT_MAX(0, FLINT_MIN(n - 1, k))];
}

static void
_print_command(FILE *f, const np_eval_t *ev)
{
    int i;
    fprintf(f, "capmob eval %s", capmob_quantity_name(ev->quantity));
    for (i = 0; i < ev->nargs; i++)
        fprintf(f, " %s", ev->arg[i]);
    fprintf(f, " --digits %d", ev->digits);
}

/* the sample of `points` points from `seed`, each at 30 and 100 digits;
   prints the table and the `worst` slowest; returns the refused count */
int
cli_bench_near_plane(int points, uint64_t seed, int worst)
{
    static const int qs[3] = { CAPMOB_SELF, CAPMOB_UR, CAPMOB_UTHETA };
    np_eval_t *ev = io_malloc(sizeof(np_eval_t) * 2 * (size_t) points);
    double *t = io_malloc(sizeof(double) * 2 * (size_t) points), total = 0;
    uint64_t s = seed;
    int i, k, d, n, refused = 0;
    for (i = 0; i < points; i++)
        _draw(ev + 2 * i, &s);
    for (i = 0; i < 2 * points; i++)
    {
        _run(ev + i);
        total += ev[i].seconds;
        refused += ev[i].status != CAPMOB_OK;
        if ((i + 1) % 20 == 0 || i + 1 == 2 * points)
            fprintf(stderr, "capmob bench --near-plane: %d of %d evaluations, %.1f s\n", i + 1, 2 * points, total);
    }
    printf("\nnear the plane, seed %llu, %d points (one evaluation each, seconds): "
           "quantity,digits,evaluations,refused,p50,p90,p99,max,max_over_p99\n",
           (unsigned long long) seed, points);
    for (k = 0; k < 4; k++)
        for (d = 0; d < 2; d++)
        {
            double p99;
            int ref = 0;
            for (i = 0, n = 0; i < 2 * points; i++)
                if (ev[i].digits == (d == 0 ? 30 : 100) && (k == 3 || ev[i].quantity == qs[k]))
                    t[n++] = ev[i].seconds, ref += ev[i].status != CAPMOB_OK;
            if (n == 0)
                continue;
            qsort(t, n, sizeof(double), _cmp_d);
            p99 = _pct(t, n, 0.99);
            printf("%s,%d,%d,%d,%.3e,%.3e,%.3e,%.3e,%.2f\n", k == 3 ? "all" : capmob_quantity_name(qs[k]),
                   d == 0 ? 30 : 100, n, ref, _pct(t, n, 0.5), _pct(t, n, 0.9), p99, t[n - 1],
                   p99 > 0 ? t[n - 1] / p99 : 0.0);
        }
    qsort(ev, 2 * (size_t) points, sizeof(np_eval_t), _cmp_slow);
    printf("\nthe slowest %d evaluations (and every refused one): seconds,status,command,reason\n", worst);
    for (i = 0; i < 2 * points; i++)
        if (i < worst || ev[i].status != CAPMOB_OK)
        {
            const char *c;
            printf("%.3e,%s,", ev[i].seconds, ev[i].status == CAPMOB_OK ? "ok" : "refused");
            _print_command(stdout, ev + i);
            printf(",\"");
            for (c = ev[i].reason; *c; c++)
                printf(*c == '"' ? "\"\"" : "%c", *c);   /* CSV: a quote doubled */
            printf("\"\n");
        }
    fflush(stdout);
    free(ev);
    free(t);
    return refused;
}
