/* capmob bench: compute time per point of the certified engine, as medians
   over repeated runs in one process (start-up excluded, as in 'seconds'). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"

static int
_cmp(const void *a, const void *b)
{
    double x = *(const double *) a, y = *(const double *) b;
    return (x > y) - (x < y);
}

/* median seconds of `reps` evaluations of self at b, h = 2b, beta, digits */
static int
_bench_point(const char *b, const char *beta, const char *EB, slong digits, int reps,
             double *median, slong *terms, slong *prec)
{
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    fmpq_t q;
    acb_t z;
    double *t = malloc(sizeof(double) * reps);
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

int
cmd_bench(int argc, char **argv)
{
    static const struct { const char *b, *beta, *EB; slong digits; int reps; } cases[] = {
        { "1/10", "1", NULL, 30, 201 },
        { "1/10", "1", "1", 30, 201 },
        { "1/10", "1", NULL, 15, 201 },
        { "1/10", "1", NULL, 100, 51 },
        { "1/100", "1", NULL, 30, 21 },
        { "1/1000", "1", NULL, 30, 5 },
    };
    size_t i, ncases = sizeof(cases) / sizeof(cases[0]);
    int quick = argc > 2 && !strcmp(argv[2], "--quick");

    if (argc > 2 && !quick)
    {
        fprintf(strcmp(argv[2], "--help") ? stderr : stdout,
                "usage: capmob bench [--quick]\n"
                "  median compute time of 'self' at h = 2b over repeated runs, one core\n");
        return strcmp(argv[2], "--help") ? 2 : 0;
    }
    printf("case,b,h,beta,EB,digits,terms,prec,median_seconds,runs\n");
    for (i = 0; i < ncases; i++)
    {
        double med;
        slong terms, prec;
        int reps = quick ? 3 : cases[i].reps;
        if (_bench_point(cases[i].b, cases[i].beta, cases[i].EB, cases[i].digits, reps,
                         &med, &terms, &prec) != CAPMOB_OK)
        {
            fprintf(stderr, "capmob: bench case %zu failed\n", i + 1);
            return 1;
        }
        printf("%zu,%s,2b,%s,%s,%ld,%ld,%ld,%.3e,%d\n", i + 1, cases[i].b, cases[i].beta,
               cases[i].EB ? cases[i].EB : "0", (long) cases[i].digits, (long) terms,
               (long) prec, med, reps);
        fflush(stdout);
    }
    return 0;
}
