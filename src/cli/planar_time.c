/* capmob planar-study --time TAU[,TAU...]: the time domain's approach to the
   planar membrane (docs/planar-limit.md, "In time").  For each membrane of
   --model (shear, bending alone on its own time scale, both with E_B = 1;
   C = 1) at h = (h/b) b, b = 1e-1, 1e-2, ... down to --b-min (default 1e-6
   here): the sphere's certified step response at each tau (Euler-Maclaurin
   past 4096 modes, docs/time-domain.md), the plane's, and their scaled
   difference |step_sphere - step_plane| h/b, as CSV; --plot draws the
   difference against b with a slope-1 line. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/cli.h"
#include "io/output.h"

#define TIME_MAX_TAUS 6

static const char *time_models[3] = { "shear", "bending", "both" };

/* one row: membrane m, b = 10^-k, tau; its plot line "b diff" into line (or "") */
static void
_time_row(char *line, size_t len, int m, slong k, const fmpq_t hob, const char *tau, slong digits)
{
    capmob_time_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    arb_t s, q, d;
    fmpz_t ten;
    char *bs, *hs, *ts, *m1, *r1, *m2, *r2, *m3, *r3;
    int exact;
    slong modes = 0;
    capmob_time_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    arb_init(s); arb_init(q); arb_init(d); fmpz_init(ten);
    fmpz_ui_pow_ui(ten, 10, k);
    fmpq_set_fmpz_frac(p->b, (fmpz[]) { 1 }, ten);
    fmpq_mul(p->h, p->b, hob);
    p->model = m == 0 ? CAPMOB_MODEL_SHEAR : m == 1 ? CAPMOB_MODEL_BENDING : CAPMOB_MODEL_BOTH;
    if (m == 2)
        fmpq_one(p->EB);
    capmob_parse_rational(p->tau, tau, NULL, 0);
    capmob_tol_set_digits(tol, digits);
    bs = text_format_fmpq(p->b, &exact);
    hs = text_format_fmpq(p->h, &exact);
    ts = text_format_fmpq(p->tau, &exact);          /* the tables' notation: 1e-1 */
    line[0] = '\0';
    if (capmob_time_eval(s, info, CAPMOB_TIME_STEP, p, tol) != CAPMOB_OK
        || (modes = info->terms, capmob_time_planar(q, info, CAPMOB_TIME_STEP, p, tol)) != CAPMOB_OK)
        printf("%s,%s,%s,%s,,,,,,,failed: %s\n", time_models[m], bs, hs, ts, info->reason);
    else
    {
        /* |sphere - plane| h/b, a certified ball */
        arb_sub(d, s, q, 256);
        arb_abs(d, d);
        arb_mul_fmpz(d, d, fmpq_numref(hob), 256);
        arb_div_fmpz(d, d, fmpq_denref(hob), 256);
        capmob_format_ball(&m1, &r1, s, digits);
        capmob_format_ball(&m2, &r2, q, digits);
        capmob_format_ball(&m3, &r3, d, 6);
        printf("%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%ld\n", time_models[m], bs, hs, ts, m1, r1, m2, r2, m3, r3,
               (long) modes);
        snprintf(line, len, "%s %s\n", bs, m3);
        flint_free(m1); flint_free(r1); flint_free(m2); flint_free(r2); flint_free(m3); flint_free(r3);
    }
    fflush(stdout);
    flint_free(bs); flint_free(hs); flint_free(ts);
    capmob_time_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    arb_clear(s); arb_clear(q); arb_clear(d); fmpz_clear(ten);
}

/* the plot: one colour per tau, one dash per membrane */
static int
_time_plot(const char *path, const char *data, char taus[][32], int ntau, const int *model_on)
{
    FILE *g;
    char msg[1200];
    int j, m, idx = 0;
    const char *t = out_plot_terminal(path);
    if ((g = out_plot_open(path, t != NULL && !strcmp(t, "pdfcairo") ? "8in,5.5in" : "800,550", msg, sizeof(msg))) == NULL)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    fprintf(g, "set logscale xy; set format x '10^{%%L}'; set format y '10^{%%L}'; set xrange [*:*] reverse\n"
               "set autoscale xfix; set xlabel 'b'; set ylabel '|step_{sphere} - step_{plane}| h/b'; set key outside right\n"
               "set title 'In time: the sphere approaches the plane (C = 1; both: E_B = 1)'\nplot ");
    for (m = 0; m < 3; m++)
        for (j = 0; j < ntau && model_on[m]; j++)
            fprintf(g, "'%s' index %d using 1:2 with linespoints lt %d dt %d title '%s, {/Symbol t} = %s', ", data, idx++,
                    j + 1, m + 1, time_models[m], taus[j]);
    fprintf(g, "x w l dt 3 lc rgb 'black' lw 1 title 'slope 1: difference ∝ b'\n");
    if (out_plot_close(g, path, msg, sizeof(msg)) != 0)
        return fprintf(stderr, "capmob: error: %s\n", msg), -1;
    return 0;
}

int
cli_planar_time(char *list, const fmpq_t bmin, const fmpq_t hob, slong digits, const int *model_on, const char *png)
{
    char taus[TIME_MAX_TAUS][32], line[3][TIME_MAX_TAUS][8][96], tmpname[] = "/tmp/capmob-ptime-XXXXXX";
    char *tok, *save = NULL, msg[120];
    fmpq_t q, b;
    FILE *tab = NULL;
    int ntau = 0, j, m, r = 0;
    slong k;
    fmpq_init(q); fmpq_init(b);
    for (tok = strtok_r(list, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save))
    {
        if (ntau == TIME_MAX_TAUS || strlen(tok) >= sizeof(taus[0]) || capmob_parse_rational(q, tok, msg, sizeof(msg)) != 0
            || fmpq_sgn(q) <= 0)
            return fmpq_clear(q), fmpq_clear(b),
                   fprintf(stderr, "capmob: error: option '--time': at most %d times > 0, as 0.1,1,10\n", TIME_MAX_TAUS), 2;
        snprintf(taus[ntau++], sizeof(taus[0]), "%s", tok);
    }
    if (ntau == 0)
        return fmpq_clear(q), fmpq_clear(b), fprintf(stderr, "capmob: error: option '--time': an empty list\n"), 2;
    if (png != NULL && (tab = out_temp_file(tmpname)) == NULL)
        return fmpq_clear(q), fmpq_clear(b), 1;
    memset(line, 0, sizeof(line));
    printf("model,b,h,tau,step,step_rad,planar_step,planar_step_rad,diff_scaled,diff_scaled_rad,modes\n");
    for (k = 1; k <= 8; k++)
    {
        fmpq_set_si(b, 1, 1);
        for (j = 0; j < k; j++)
            fmpq_div_fmpz(b, b, (fmpz[]) { 10 });
        if (fmpq_cmp(b, bmin) < 0)
            break;
        for (m = 0; m < 3; m++)
            for (j = 0; j < ntau && model_on[m]; j++)
                _time_row(line[m][j][k - 1], sizeof(line[0][0][0]), m, k, hob, taus[j], digits);
    }
    if (tab != NULL)
    {
        for (m = 0; m < 3; m++)
            for (j = 0; j < ntau && model_on[m]; j++)
            {
                for (k = 0; k < 8; k++)
                    fputs(line[m][j][k], tab);
                fputs("\n\n", tab);
            }
        fclose(tab);
        r = _time_plot(png, tmpname, taus, ntau, model_on) != 0;
        remove(tmpname);
    }
    fmpq_clear(q); fmpq_clear(b);
    return r;
}
