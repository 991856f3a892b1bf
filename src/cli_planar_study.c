/* capmob planar-study [--b-min B] [--digits D]: convergence towards the planar
   membrane at h = 2b.  For b = 1e-1, 1e-2, ..., 1e-8: the terms the direct sum
   needs for an absolute error b 10^-D (the proved bound) beside the paper's
   estimate (appendix seriesEstimation); and, down to b-min, certified, the
   scaled difference |dmu_sphere - dmu_planar| h/b for shear (beta), bending
   (betaB) and both (beta with EB = 1), at beta (or betaB) = 1/10, 1, 10.
   CSV on stdout (docs/planar-limit.md). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"

static void
_point(capmob_point_t p, const fmpq_t b, int model, const fmpq_t beta)
{
    fmpq_t one;
    fmpq_init(one);
    fmpq_one(one);
    capmob_point_clear(p);
    capmob_point_init(p);
    fmpq_set(p->b, b);
    fmpq_mul_ui(p->h, b, 2);
    if (model == 0)
        capmob_point_set_beta(p, beta);
    else if (model == 1)
        capmob_point_set_betaB(p, beta);
    else
    {
        capmob_point_set_beta(p, beta);
        capmob_point_set_beta_EB(p, beta, one);
    }
    fmpq_clear(one);
}

int
cmd_planar_study(int argc, char **argv)
{
    static const char *betas[3] = { "1/10", "1", "10" };
    static const char *models[3] = { "shear", "bending", "both" };
    fmpq_t bmin, eps, bq, beta;
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t zs, zp;
    char msg[200];
    slong digits = 10, k;
    int i, j, m;

    fmpq_init(bmin); fmpq_init(eps); fmpq_init(bq); fmpq_init(beta);
    fmpq_set_si(bmin, 1, 10000);
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help"))
        {
            printf("usage: capmob planar-study [--b-min B] [--digits D]   (defaults 1e-4, 10)\n");
            return 0;
        }
        if (!strcmp(argv[i], "--b-min") && i + 1 < argc)
        {
            if (capmob_parse_rational(bmin, argv[++i], msg, sizeof(msg)) || fmpq_sgn(bmin) <= 0)
            {
                fprintf(stderr, "capmob: error: option '--b-min': needs a number > 0\n");
                return 2;
            }
        }
        else if (!strcmp(argv[i], "--digits") && i + 1 < argc)
        {
            digits = atol(argv[++i]);
            if (digits < 2 || digits > 60)
            {
                fprintf(stderr, "capmob: error: option '--digits': a whole number from 2 to 60\n");
                return 2;
            }
        }
        else
        {
            fprintf(stderr, "capmob: error: unknown argument '%s' (--b-min B, --digits D)\n", argv[i]);
            return 2;
        }
    }
    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    acb_init(zs); acb_init(zp);
    capmob_tol_set_digits(tol, digits);
    printf("b,h,terms_bound,terms_estimate,model,beta,diff_scaled,diff_scaled_rad\n");
    for (k = 1; k <= 8; k++)
    {
        fmpz_t d;
        slong nb, ne;
        fmpz_init(d);
        fmpz_ui_pow_ui(d, 10, k);
        fmpq_one(bq);
        fmpq_div_fmpz(bq, bq, d);
        fmpz_clear(d);
        /* the term counts (shear at beta = 1), absolute error b 10^-digits */
        fmpq_one(beta);
        _point(p, bq, 0, beta);
        fmpq_one(eps);
        capmob_tol_set_digits(tol, digits);
        fmpq_mul(eps, tol->rel_tol, bq);
        nb = capmob_terms_bound(p, eps, 128);
        ne = capmob_terms_estimate(p, eps);
        for (m = 0; m < 3; m++)
            for (j = 0; j < 3; j++)
            {
                char *bs = fmpq_get_str(NULL, 10, bq);
                printf("%s,%g,%ld,%ld,%s,%s,", bs, 2 * fmpq_get_d(bq), (long) nb, (long) ne, models[m], betas[j]);
                flint_free(bs);
                if (fmpq_cmp(bq, bmin) < 0)
                {
                    printf("not computed (b below --b-min),\n");
                    continue;
                }
                capmob_parse_rational(beta, betas[j], msg, sizeof(msg));
                _point(p, bq, m, beta);
                if (capmob_eval(zs, info, CAPMOB_SELF, p, tol) != CAPMOB_OK
                    || capmob_eval(zp, info, CAPMOB_PLANAR_SELF, p, tol) != CAPMOB_OK)
                {
                    printf("failed: %s,\n", info->reason);
                    continue;
                }
                {
                    /* |self - planar| h/b = 2 |difference|, as a real ball */
                    arb_t a;
                    char *mid, *rad;
                    arb_init(a);
                    acb_sub(zs, zs, zp, 256);
                    acb_abs(a, zs, 256);
                    arb_mul_2exp_si(a, a, 1);
                    capmob_format_ball(&mid, &rad, a, 6);
                    printf("%s,%s\n", mid, rad);
                    flint_free(mid); flint_free(rad);
                    arb_clear(a);
                }
                fflush(stdout);
            }
    }
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    acb_clear(zs); acb_clear(zp);
    fmpq_clear(bmin); fmpq_clear(eps); fmpq_clear(bq); fmpq_clear(beta);
    return 0;
}
