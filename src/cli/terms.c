/* capmob terms key=value ... [--eps X] [--paper]: how many terms the series
   needs, by the paper's estimate, by capmob's proved bound, and in truth. */

#include <stdio.h>
#include <string.h>
#include "cli/cli.h"

static int
_row(const capmob_point_t p, const fmpq_t eps, const char *label)
{
    slong est = capmob_terms_estimate(p, eps);
    slong bnd = capmob_terms_bound(p, eps, 128);
    slong tru = -1;
    /* the partial sums one term at a time: refused at once past
       CLI_DIRECT_TERMS_MAX (b = 1e-12 had summed 1e8 terms for minutes, then
       found nothing) */
    if ((double) FLINT_MAX(est, bnd) <= CLI_DIRECT_TERMS_MAX)
        tru = capmob_terms_true(p, eps, (slong) (4 * CLI_DIRECT_TERMS_MAX));
    else
        fprintf(stderr, "capmob terms: N_true not computed (-1): the partial sums would need about %ld terms, "
                "more than %.0e summed one at a time\n", (long) FLINT_MAX(est, bnd), CLI_DIRECT_TERMS_MAX);
    int exact;
    /* decimals, as the tables write them (docs/table-format.md) */
    char *e = text_format_fmpq(eps, &exact), *b = text_format_fmpq(p->b, &exact), *h = text_format_fmpq(p->h, &exact);
    printf("%s,%s,%s,%s,%ld,%ld,%ld\n", label, b, h, e, (long) est, (long) bnd, (long) tru);
    flint_free(e);
    flint_free(b);
    flint_free(h);
    return bnd >= 0 && (tru >= 0 || (double) FLINT_MAX(est, bnd) > CLI_DIRECT_TERMS_MAX);
}

int
cmd_terms(int argc, char **argv)
{
    static const char *header = "case,b,h,eps,N_estimate,N_bound,N_true";
    text_kv_t kv;
    text_opts_t o;
    capmob_point_t p;
    fmpq_t eps;
    char msg[320], m[200];
    int i, ret = 2, paper = 0;

    memset(&kv, 0, sizeof(kv));
    text_opts_init(&o);
    capmob_point_init(p);
    fmpq_init(eps);
    fmpq_set_si(eps, 1, 10000);
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            printf("usage: capmob terms key=value ... [--abs-tol X]   (--eps X too; keys as for 'eval self')\n"
                   "       capmob terms --paper                  (the four cases of the paper's appendix)\n"
                   "  N_estimate: the paper's asymptotic estimate (appendix seriesEstimation)\n"
                   "  N_bound:    least N whose proved tail bound is <= eps\n"
                   "  N_true:     least N whose partial sum is certified within eps of the value\n");
            ret = 0;
            goto done;
        }
        if (!strcmp(argv[i], "--paper"))
            paper = 1;
        else if (!strcmp(argv[i], "--eps") || !strcmp(argv[i], "--abs-tol"))
        {
            /* the absolute error; --abs-tol, its name in every other command */
            if (i + 1 >= argc || capmob_parse_rational(eps, argv[i + 1], m, sizeof(m)) != 0
                || fmpq_sgn(eps) <= 0)
            {
                snprintf(msg, sizeof(msg), "option '%s': needs a number > 0", argv[i]);
                goto error;
            }
            i++;
        }
        else if (argv[i][0] == '-' && argv[i][1] == '-')
        {
            const char *const opts[] = { "--abs-tol", "--eps", "--paper", "--help", NULL };
            const char *near = text_suggest(argv[i], opts);
            snprintf(msg, sizeof(msg), "unknown option '%s'%s%s%s", argv[i], near ? ": did you mean '" : "",
                     near ? near : "", near ? "'?" : "");
            goto error;
        }
        else if (text_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0)
            goto error;
    }
    if (paper)
    {
        /* b = 1/10 and 1/1000 at h = 2b; the estimate ignores the membrane,
           the bound and the truth use a shear membrane at beta = 1, C = 1 */
        static const slong den[2] = { 10, 1000 };
        static const slong e[2] = { 10000, 1000000 };
        int j, k, ok = 1;
        fmpq_t beta;
        fmpq_init(beta);
        fmpq_one(beta);
        printf("%s\n", header);
        for (k = 0; k < 2; k++)
            for (j = 0; j < 2; j++)
            {
                fmpq_set_si(p->b, 1, den[j]);
                fmpq_mul_ui(p->h, p->b, 2);
                capmob_point_set_beta(p, beta);
                fmpq_set_si(eps, 1, e[k]);
                ok &= _row(p, eps, "paper");
            }
        fmpq_clear(beta);
        ret = ok ? 0 : 1;
        goto done;
    }
    if (text_point_from_kv(p, &kv, CAPMOB_SELF, msg, sizeof(msg)) != 0)
        goto error;
    printf("%s\n", header);
    ret = _row(p, eps, "point") ? 0 : 1;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    fmpq_clear(eps);
    capmob_point_clear(p);
    text_opts_clear(&o);
    return ret;
}
