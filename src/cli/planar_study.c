/* capmob planar-study [--b-min B] [--digits D] [--plot FILE]: convergence
   towards the planar membrane at h = 2b.  For b = 1e-1, 1e-2, ..., 1e-8: the
   terms the direct sum needs for an absolute error b 10^-D (the proved bound)
   beside the paper's estimate (appendix seriesEstimation); and, down to b-min,
   certified, the scaled difference |dmu_sphere - dmu_planar| h/b for shear
   (beta), bending (betaB) and both (beta with EB = 1), at beta (or betaB) =
   1/10, 1, 10 or the lists of --beta and --betaB (the closed form of
   docs/fraction-sum.md makes every b cost the same).  CSV on stdout; with
   --plot, also a log-log plot drawn by gnuplot in tools/figure-style.gp's
   style (docs/planar-limit.md). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "io/output.h"

/* the study's geometry and models (--h-over-b, --model): h = hob b, and
   which of shear, bending, both are drawn */
static fmpq_t hob;
static int model_on[3] = { 1, 1, 1 };
static char *time_list = NULL;          /* --time: the time domain's study instead */
static int bmin_given = 0;

static void
_point(capmob_point_t p, const fmpq_t b, int model, const fmpq_t beta)
{
    fmpq_t one;
    fmpq_init(one);
    fmpq_one(one);
    capmob_point_clear(p);
    capmob_point_init(p);
    fmpq_set(p->b, b);
    fmpq_mul(p->h, b, hob);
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

/* The study as a PNG: term counts and the scaled sphere-plane differences
   against b, log-log.  gnuplot is optional: without it, say so and go on. */
#define STUDY_MAX_BETAS 6
/* the frequencies of each model (--beta for shear and both, --betaB for
   bending): decimals as typed, at most STUDY_MAX_BETAS */
static const char *beta_list[2][STUDY_MAX_BETAS] = { { "0.1", "1", "10" }, { "0.1", "1", "10" } };
static int nbetas[2] = { 3, 3 };
#define BETAS(m) beta_list[(m) == 1]
#define NBETAS(m) nbetas[(m) == 1]
static const char *models[3] = { "shear", "bending", "both" };
/* the frequency each model's beta is: bending only takes betaB */
static const char *bnames[3] = { "{/Symbol b}", "{/Symbol b}_B", "{/Symbol b}" };

static int
_plot(const char *png, const char *data)
{
    FILE *g;
    int m, j, first = 1, m0 = STUDY_MAX_BETAS * (model_on[0] ? 0 : model_on[1] ? 1 : 2);   /* the term counts: any drawn block */
    char msg[600];
    const char *t = out_plot_terminal(png);
    if ((g = out_plot_open(png, t != NULL && !strcmp(t, "pdfcairo") ? "12in,5in" : "1200,500", msg, sizeof(msg))) == NULL)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    fprintf(g, "set multiplot layout 1,2\n"
               "set logscale xy; set format x '10^{%%L}'; set format y '10^{%%L}'\n"
               "set xrange [5e-9:0.2] reverse; set key top right\n"
               "set xlabel 'b (h = %gb)'; set ylabel 'terms'\n"
               "set y2label 'proved bound / paper estimate'; set y2tics; set y2range [0.5:2]; unset logscale y2\n"
               "set title 'Terms the direct sum needs (absolute error b 10^{-D}); the closed form needs 1-2'\n"
               "plot '%s' index %d using 1:2 with linespoints lt 1 title 'proved tail bound', "
               "'' index %d using 1:3 with lines lt 1 dt 2 title 'paper estimate', "
               "'' index %d using 1:($2/$3) axes x1y2 with linespoints lt 2 title 'their ratio (right axis)', "
               "8 / x axes x1y1 with lines dt 3 lc rgb 'black' lw 1 title 'slope -1: terms ∝ 1/b'\n",
            fmpq_get_d(hob), data, m0, m0, m0);
    fprintf(g, "unset y2label; unset y2tics\n");
    fprintf(g, "set ylabel '|{/Symbol D}{/Symbol m}_{sphere} - {/Symbol D}{/Symbol m}_{planar}| h/b'; set key inside bottom right maxrows 9 font ',9'\n"
               "set title 'Sphere against plane, certified (closed form)'\n plot ");
    for (m = 0; m < 3; m++)
        for (j = 0; j < NBETAS(m) && model_on[m]; j++)   /* colour: the model; dash and points: beta */
            fprintf(g, "%s'%s' index %d using 1:4 with linespoints "
                       "lt %d dt %d pt %d title '%s, %s = %s'", first ? "" : ", ", data, STUDY_MAX_BETAS * m + j,
                    m + 1, j + 1, 4 + 2 * j, models[m], bnames[m], BETAS(m)[j]), first = 0;
    fprintf(g, "\nunset multiplot\n");
    if (out_plot_close(g, png, msg, sizeof(msg)) != 0)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    return 0;
}

/* the plot's data, one block per series (model, beta) and a line per b */
typedef char study_rows_t[3 * STUDY_MAX_BETAS][8][96];

/* --beta or --betaB: a comma-separated list of positive decimals, kept as
   typed (they are the study's labels); 0, or -1 said */
static int
_beta_list(const char *name, int bending, char *list)
{
    char msg[200], *tok, *save = NULL;
    int n = 0;
    fmpq_t q;
    fmpq_init(q);
    for (tok = strtok_r(list, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save))
    {
        if (n == STUDY_MAX_BETAS)
            return fmpq_clear(q), fprintf(stderr, "capmob: error: option '--%s': at most %d values\n", name,
                                          STUDY_MAX_BETAS), -1;
        if (capmob_parse_rational(q, tok, msg, sizeof(msg)) != 0 || fmpq_sgn(q) <= 0)
            return fmpq_clear(q), fprintf(stderr, "capmob: error: option '--%s': '%s' is not a number > 0 "
                                          "(give a list: 0.1,1,10)\n", name, tok), -1;
        beta_list[bending][n++] = tok;
    }
    fmpq_clear(q);
    if (n == 0)
        return fprintf(stderr, "capmob: error: option '--%s': an empty list\n", name), -1;
    nbetas[bending] = n;
    return 0;
}

/* 0: parsed; 1: --help printed; 2: error said */
static int
_study_args(fmpq_t bmin, slong *digits, const char **png, int argc, char **argv)
{
    char msg[1200];
    int i;
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help"))
        {
            printf("usage: capmob planar-study [--b-min B] [--digits D] [--h-over-b R] [--model shear|bending|both|all]\n"
                   "                           [--beta LIST] [--betaB LIST] [--plot FILE.png|.svg|.pdf]\n"
                   "  defaults: --b-min 1e-8 --digits 20 --h-over-b 2 --model all --beta 0.1,1,10 --betaB 0.1,1,10\n"
                   "  (--beta: shear and both, E_B = 1; --betaB: bending only; at most 6 values each)\n"
                   "  --time LIST: in time instead: each membrane's step response at each tau of LIST\n"
                   "  (0.1,1,10) against the plane's, b down to --b-min (default 1e-6; docs/planar-limit.md)\n"
                   "  CSV on stdout; --plot also draws the study with gnuplot (exit 1 when it cannot)\n");
            return 1;
        }
        if ((!strcmp(argv[i], "--png") || !strcmp(argv[i], "--plot")) && i + 1 < argc)
        {
            *png = argv[++i];
            if (out_plot_check(*png, msg, sizeof(msg)) != 0)
                return fprintf(stderr, "capmob: error: option '--plot': %s\n", msg), 2;
        }
        else if (!strcmp(argv[i], "--time") && i + 1 < argc)
            time_list = argv[++i];
        else if ((!strcmp(argv[i], "--beta") || !strcmp(argv[i], "--betaB")) && i + 1 < argc)
        {
            if (_beta_list(argv[i] + 2, argv[i][6] == 'B', argv[i + 1]) != 0)
                return 2;
            i++;
        }
        else if (!strcmp(argv[i], "--b-min") && i + 1 < argc)
        {
            if (capmob_parse_rational(bmin, argv[++i], msg, sizeof(msg)) || fmpq_sgn(bmin) <= 0)
                return fprintf(stderr, "capmob: error: option '--b-min': needs a number > 0\n"), 2;
            bmin_given = 1;
        }
        else if (!strcmp(argv[i], "--h-over-b") && i + 1 < argc)
        {
            if (capmob_parse_rational(hob, argv[++i], msg, sizeof(msg)) || fmpq_cmp_ui(hob, 1) <= 0)
                return fprintf(stderr, "capmob: error: option '--h-over-b': needs a number > 1 (h > b)\n"), 2;
        }
        else if (!strcmp(argv[i], "--model") && i + 1 < argc)
        {
            const char *v = argv[++i];
            int k;
            for (k = 0; k < 3; k++)
                model_on[k] = !strcmp(v, models[k]) || !strcmp(v, "all");
            if (!model_on[0] && !model_on[1] && !model_on[2])
                return fprintf(stderr, "capmob: error: option '--model': '%s' is not shear, bending, both or all\n", v), 2;
        }
        else if (!strcmp(argv[i], "--digits") && i + 1 < argc)
        {
            *digits = atol(argv[++i]);
            if (*digits < 2 || *digits > 60)
                return fprintf(stderr, "capmob: error: option '--digits': a whole number from 2 to 60\n"), 2;
        }
        else
            return fprintf(stderr, "capmob: error: unknown argument '%s' (--b-min B, --digits D, --h-over-b R, --model M, --beta LIST, "
                           "--betaB LIST, --time LIST, --plot FILE)\n",
                           argv[i]), 2;
    }
    return 0;
}

/* one row: |self - planar| h/b at b for model m and BETAS(m)[j] (a certified
   ball), after the term counts nb, ne of that b */
static void
_study_row(study_rows_t rows, const fmpq_t bq, slong k, int m, int j, slong nb, slong ne,
           const capmob_tol_t tol, int plot)
{
    capmob_point_t p;
    capmob_info_t info;
    acb_t zs, zp;
    arb_t a;
    fmpq_t beta;
    char msg[200], *mid, *rad;
    capmob_point_init(p); capmob_info_init(info);
    acb_init(zs); acb_init(zp); arb_init(a); fmpq_init(beta);
    capmob_parse_rational(beta, BETAS(m)[j], msg, sizeof(msg));
    _point(p, bq, m, beta);
    if (capmob_eval(zs, info, CAPMOB_SELF, p, tol) != CAPMOB_OK
        || capmob_eval(zp, info, CAPMOB_PLANAR_SELF, p, tol) != CAPMOB_OK)
        printf("failed: %s,\n", info->reason);
    else
    {
        /* |self - planar| h/b = 2 |difference|, as a real ball */
        acb_sub(zs, zs, zp, 256);
        acb_abs(a, zs, 256);
        arb_mul_2exp_si(a, a, 1);
        capmob_format_ball(&mid, &rad, a, 6);
        printf("%s,%s\n", mid, rad);
        if (plot)
            snprintf(rows[STUDY_MAX_BETAS * m + j][k - 1], sizeof(rows[0][0]), "%g %ld %ld %s\n",
                     fmpq_get_d(bq), (long) nb, (long) ne, mid);
        flint_free(mid); flint_free(rad);
    }
    fflush(stdout);
    capmob_point_clear(p); capmob_info_clear(info);
    acb_clear(zs); acb_clear(zp); arb_clear(a); fmpq_clear(beta);
}

/* b = 10^-k: the term counts (shear at beta = 1, absolute error b 10^-digits)
   and the nine rows of models and betas */
static void
_study_b(study_rows_t rows, slong k, const fmpq_t bmin, slong digits, int plot)
{
    capmob_point_t p;
    capmob_tol_t tol;
    fmpq_t bq, eps, beta;
    fmpz_t d;
    slong nb, ne;
    int m, j;
    capmob_point_init(p); capmob_tol_init(tol);
    fmpq_init(bq); fmpq_init(eps); fmpq_init(beta); fmpz_init(d);
    fmpz_ui_pow_ui(d, 10, k);
    fmpq_one(bq);
    fmpq_div_fmpz(bq, bq, d);
    fmpq_one(beta);
    _point(p, bq, 0, beta);
    capmob_tol_set_digits(tol, digits);
    fmpq_mul(eps, tol->rel_tol, bq);
    nb = capmob_terms_bound(p, eps, 128);
    ne = capmob_terms_estimate(p, eps);
    for (m = 0; m < 3; m++)
        for (j = 0; j < NBETAS(m) && model_on[m]; j++)
        {
            int exact;
            char *bs = text_format_fmpq(bq, &exact), *hs = text_format_fmpq(p->h, &exact);
            printf("%s,%s,%ld,%ld,%s,%s,", bs, hs, (long) nb, (long) ne, models[m], BETAS(m)[j]);
            flint_free(hs);
            flint_free(bs);
            if (fmpq_cmp(bq, bmin) < 0)
                printf("not computed (b below --b-min),\n");
            else
                _study_row(rows, bq, k, m, j, nb, ne, tol, plot);
        }
    capmob_point_clear(p); capmob_tol_clear(tol);
    fmpq_clear(bq); fmpq_clear(eps); fmpq_clear(beta); fmpz_clear(d);
}

int
cmd_planar_study(int argc, char **argv)
{
    static study_rows_t rows;                 /* the plot's data */
    fmpq_t bmin;
    slong digits = 20, k;
    const char *png = NULL;
    char tmpname[] = "/tmp/capmob-planar-XXXXXX";
    FILE *tab = NULL;
    int m, r;

    fmpq_init(bmin);
    fmpq_init(hob);
    fmpq_set_si(hob, 2, 1);
    fmpq_set_si(bmin, 1, 100000000);
    if ((r = _study_args(bmin, &digits, &png, argc, argv)) != 0)
        return fmpq_clear(bmin), fmpq_clear(hob), r == 1 ? 0 : 2;
    if (time_list != NULL)
    {
        /* the time domain: Euler-Maclaurin near the plane; 1e-6 by default */
        if (!bmin_given)
            fmpq_set_si(bmin, 1, 1000000);
        r = cli_planar_time(time_list, bmin, hob, digits, model_on, png);
        fmpq_clear(bmin);
        fmpq_clear(hob);
        return r;
    }
    if (png != NULL && (tab = out_temp_file(tmpname)) == NULL)
        return fmpq_clear(bmin), fmpq_clear(hob), 1;
    printf("b,h,terms_bound,terms_estimate,model,beta,diff_scaled,diff_scaled_rad\n");
    for (k = 1; k <= 8; k++)
        _study_b(rows, k, bmin, digits, tab != NULL);
    fmpq_clear(bmin);
    fmpq_clear(hob);
    if (tab != NULL)
    {
        for (m = 0; m < 3 * STUDY_MAX_BETAS; m++)
        {
            for (k = 0; k < 8; k++)
                fputs(rows[m][k], tab);   /* a block per (model, beta), STUDY_MAX_BETAS a model */
            fputs(rows[m][0][0] == '\0' ? "nan nan nan nan\n\n\n" : "\n\n", tab);   /* a model left out: a block all the same */
        }
        fclose(tab);
        r = _plot(png, tmpname);
        remove(tmpname);
        if (r != 0)
            return 1;
    }
    return 0;
}
