/* capmob peaks key=value ... | capmob peaks --table: certified maxima of
   Im dmu/mu0 over beta (the paper's Fig. 3), and the comparison with the
   paper's relation beta_peak = 2h^2. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"

#define MAXPEAKS 8

static void
_print_ball(const arb_t x, slong digits)
{
    char *m, *r;
    capmob_format_ball(&m, &r, x, digits);
    printf("%s,%s", m, r);
    flint_free(m); flint_free(r);
}

/* beta/(2h^2) as a ball */
static void
_ratio(arb_t r, const arb_t beta, const fmpq_t h, slong prec)
{
    fmpq_t t;
    fmpq_init(t);
    fmpq_mul(t, h, h);
    fmpq_mul_2exp(t, t, 1);
    arb_set_fmpq(r, t, prec);
    arb_div(r, beta, r, prec);
    fmpq_clear(t);
}

static int
_peaks(const capmob_point_t p, const fmpq_t bmin, const fmpq_t bmax, slong digits, const char *prefix,
       int lowest_only)
{
    capmob_peak_t pk[MAXPEAKS];
    slong np, k;
    arb_t r;
    if (capmob_self_peaks(pk, &np, MAXPEAKS, p, bmin, bmax, digits) != CAPMOB_OK)
        return -1;
    arb_init(r);
    for (k = lowest_only ? np - 1 : 0; k < np && k >= 0; k++)
    {
        printf("%s%ld,", prefix, (long) (np - k));
        _print_ball(pk[k].beta, digits);
        printf(",");
        _print_ball(pk[k].im, digits);
        printf(",");
        _ratio(r, pk[k].beta, p->h, 128);
        _print_ball(r, digits);
        printf("\n");
    }
    for (k = 0; k < np; k++)
    {
        arb_clear(pk[k].beta);
        arb_clear(pk[k].im);
    }
    arb_clear(r);
    return (int) np;
}

int
cmd_peaks(int argc, char **argv)
{
    text_kv_t kv;
    capmob_point_t p;
    fmpq_t bmin, bmax, one;
    char msg[320], m[200];
    slong digits = 10;
    int i, ret = 2, table = 0;

    memset(&kv, 0, sizeof(kv));
    capmob_point_init(p);
    fmpq_init(bmin); fmpq_init(bmax); fmpq_init(one);
    fmpq_set_si(bmin, 1, 1000000);
    fmpq_set_si(bmax, 10000, 1);
    fmpq_one(one);
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            printf("usage: capmob peaks b=B h=H [C=C] [EB=E] [--beta-min X] [--beta-max X] [--digits D]\n"
                   "       capmob peaks --table [--digits D]\n"
                   "  certified maxima of Im dmu/mu0 over beta (shear membrane, or shear + bending\n"
                   "  with EB), lowest frequency last; beta_over_2h2 compares with beta_peak = 2h^2.\n"
                   "  --table: the low-frequency peak for h/b = 2, 4, 8 and b = 1e-3 ... 1e-1.\n");
            ret = 0;
            goto done;
        }
        if (!strcmp(argv[i], "--table"))
            table = 1;
        else if (!strcmp(argv[i], "--beta-min") || !strcmp(argv[i], "--beta-max") || !strcmp(argv[i], "--digits"))
        {
            fmpq *q = !strcmp(argv[i], "--beta-min") ? bmin : bmax;
            if (i + 1 >= argc)
            {
                snprintf(msg, sizeof(msg), "option '%s' needs a value", argv[i]);
                goto error;
            }
            if (!strcmp(argv[i], "--digits"))
            {
                char *end;
                digits = strtol(argv[i + 1], &end, 10);
                if (*end != '\0' || digits < 2 || digits > 100)
                {
                    snprintf(msg, sizeof(msg), "option '--digits': '%s' is not a whole number from 2 to 100", argv[i + 1]);
                    goto error;
                }
            }
            else if (capmob_parse_rational(q, argv[i + 1], m, sizeof(m)) != 0 || fmpq_sgn(q) <= 0)
            {
                snprintf(msg, sizeof(msg), "option '%s': '%s' must be a number > 0", argv[i], argv[i + 1]);
                goto error;
            }
            i++;
        }
        else if (text_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0)
            goto error;
    }
    if (fmpq_cmp(bmin, bmax) >= 0)
    {
        snprintf(msg, sizeof(msg), "option '--beta-min' must be below '--beta-max'");
        goto error;
    }
    if (table)
    {
        static const slong ratio[3] = { 2, 4, 8 };
        static const char *bs[7] = { "1/1000", "1/500", "1/200", "1/100", "1/50", "1/20", "1/10" };
        int j, k;
        printf("h_over_b,b,h,peak,beta,beta_rad,im,im_rad,beta_over_2h2,beta_over_2h2_rad\n");
        for (j = 0; j < 3; j++)
            for (k = 0; k < 7; k++)
            {
                char prefix[96];
                capmob_parse_rational(p->b, bs[k], m, sizeof(m));
                fmpq_mul_ui(p->h, p->b, ratio[j]);
                if (fmpq_cmp_ui(p->h, 1) > 0)
                    continue;
                capmob_point_set_beta(p, one);
                {
                    /* b and h in the tables' one notation (1e-3, 2e-3; docs/table-format.md) */
                    int exact;
                    char *b = text_format_fmpq(p->b, &exact), *h = text_format_fmpq(p->h, &exact);
                    snprintf(prefix, sizeof(prefix), "%ld,%s,%s,", (long) ratio[j], b, h);
                    flint_free(b);
                    flint_free(h);
                }
                if (_peaks(p, bmin, bmax, digits, prefix, 1) < 0)
                    goto fail;
                fflush(stdout);
            }
        ret = 0;
        goto done;
    }
    /* a beta is needed by the key rules; it is ignored for the scan */
    {
        text_kv_t kk = kv;
        if (text_kv_get(&kv, "beta") != NULL)
        {
            snprintf(msg, sizeof(msg), "key 'beta' is what 'peaks' scans: give --beta-min/--beta-max instead");
            goto error;
        }
        if (text_kv_add(&kk, "beta=1", msg, sizeof(msg)) != 0
            || text_point_from_kv(p, &kk, CAPMOB_SELF, msg, sizeof(msg)) != 0)
            goto error;
        if (!p->has_beta)
        {
            snprintf(msg, sizeof(msg), "'peaks' scans beta: give the membrane as C and EB, not alpha/alphaB");
            goto error;
        }
    }
    printf("peak,beta,beta_rad,im,im_rad,beta_over_2h2,beta_over_2h2_rad\n");
    if (_peaks(p, bmin, bmax, digits, "", 0) < 0)
        goto fail;
    ret = 0;
    goto done;
fail:
    fprintf(stderr, "capmob: peaks: no tail bound could be proved for the scan\n");
    ret = 1;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    capmob_point_clear(p);
    fmpq_clear(bmin); fmpq_clear(bmax); fmpq_clear(one);
    return ret;
}
