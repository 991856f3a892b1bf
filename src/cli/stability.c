/* capmob stability SCENE: the stability study of docs/stability.md.  For every
   row of every table of the scene (the stiff and extreme cases): the certified
   value, the working precision of the final pass, the accuracy of the result
   and the bits lost between them, the terms, and the compute time, as a
   Markdown table, with the errors of the double and MPFR engines against the
   certified value (relative to |z|; absolute where the value is 0). */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <complex.h>
#include "cli/cli.h"
#include "io/scene.h"

/* -log2(rad/|mid|) of a printed part, or a large number for an exact one */
static double
_acc_bits(const char *mid, const char *rad)
{
    double m = fabs(strtod(mid, NULL)), r = strtod(rad, NULL);
    if (r == 0)
        return INFINITY;
    if (m == 0)
        return -INFINITY;
    return log2(m / r);
}

int
cmd_stability(int argc, char **argv)
{
    scene_t s;
    char msg[600];
    int q, ret = 2;

    memset(&s, 0, sizeof(s));
    if (argc < 3 || !strcmp(argv[2], "--help"))
    {
        printf("usage: capmob stability SCENE   (a Markdown report on stdout; docs/stability.md)\n");
        return argc < 3 ? 2 : 0;
    }
    if (scene_read(&s, argv[2], msg, sizeof(msg)) != 0)
        goto error;
    printf("| quantity | inputs | value (re, im) | terms | bits | accuracy | lost | seconds | double | mpfr |\n");
    printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (q = 0; q < s.nquantities; q++)
    {
        scene_row_t *rows;
        size_t n, i;
        char cols[SCENE_MAX_COLS][32], vals[SCENE_MAX_COLS][128];
        int nc, k;
        if (scene_rows(&rows, &n, cols, &nc, &s, s.quantity[q], msg, sizeof(msg)) != 0)
            goto error;
        for (i = 0; i < n; i++)
        {
            capmob_point_t p;
            text_row_t row;
            char in[512] = "";
            size_t used = 0;
            double acc, dbl_err = 0, mp_err = 0;
            int out_of_reach;
            char engines[96], terms[48];
            scene_row_values(vals, rows + i, cols, nc);
            for (k = 0; k < nc; k++)
                if (vals[k][0])
                    used += snprintf(in + used, sizeof(in) - used, "%s%s=%s", used ? " " : "", cols[k], vals[k]);
            capmob_point_init(p);
            scene_row_point(p, rows + i, s.quantity[q], &s, msg, sizeof(msg));
            text_eval_point(&row, s.quantity[q], p, &s.opts);
            /* the MPFR engine sums directly; the double engine has closed
               forms near the planar limit for self, ur and utheta */
            out_of_reach = cli_direct_terms(p, s.quantity[q], s.opts.digits) > CLI_DIRECT_TERMS_MAX;
            if (CAPMOB_IS_TIME(s.quantity[q]))
                snprintf(engines, sizeof(engines), "no time domain | no time domain |");
            else
            {
                /* the other engines' errors against the certified value, relative to |z| */
                capmob_d_result_t dv;
                double rad, zr = strtod(row.re, NULL), zi = strtod(row.im, NULL), za;
                long tt;
                acb_t mv, ref;
                fmpq_t fq;
                char m2[64];
                acb_init(mv); acb_init(ref); fmpq_init(fq);
                za = hypot(zr, zi);
                capmob_d_eval(&dv, s.quantity[q], p);
                dbl_err = za > 0 ? hypot(dv.re - zr, dv.im - zi) / za : hypot(dv.re, dv.im);
                if (!out_of_reach)
                    capmob_mpfr_eval(mv, &rad, &tt, s.quantity[q], p, 2 * (slong) (s.opts.digits * 3.33) + 64);
                else
                    acb_indeterminate(mv);
                capmob_parse_rational(fq, row.re, m2, sizeof(m2));
                arb_set_fmpq(acb_realref(ref), fq, 256);
                capmob_parse_rational(fq, row.im, m2, sizeof(m2));
                arb_set_fmpq(acb_imagref(ref), fq, 256);
                acb_sub(mv, mv, ref, 256);
                {
                    mag_t mm;
                    mag_init(mm);
                    acb_get_mag(mm, mv);
                    mp_err = za > 0 ? mag_get_d(mm) / za : mag_get_d(mm);
                    mag_clear(mm);
                }
                acb_clear(mv); acb_clear(ref); fmpq_clear(fq);
            }
            if (CAPMOB_IS_TIME(s.quantity[q]))
                ;                                    /* the arb engine only (docs/time-domain.md) */
            else if (out_of_reach)
                snprintf(engines, sizeof(engines), "%.1e | not run: %.1e terms |", dbl_err,
                         cli_direct_terms(p, s.quantity[q], s.opts.digits));
            else
                snprintf(engines, sizeof(engines), "%.1e | %.1e |", dbl_err, mp_err);
            /* the closed form (docs/fraction-sum.md) says so beside its term count */
            snprintf(terms, sizeof(terms), "%ld%s", (long) row.terms,
                     row.extra != NULL && strstr(row.extra, ",fraction") ? " (closed form)" : "");
            acc = fmin(_acc_bits(row.re, row.re_rad), _acc_bits(row.im, row.im_rad));
            if (!isfinite(acc) && acc > 0)
                printf("| %s | %s | %.6e, %.6e | %s | %ld | exact | 0 | %.2e | %s\n", capmob_quantity_name(s.quantity[q]),
                       in, strtod(row.re, NULL), strtod(row.im, NULL), terms, (long) row.prec, row.seconds,
                       engines);
            else
            {
                /* accuracy of the worse part relative to |z|, as the tolerance sees it */
                double re = fabs(strtod(row.re, NULL)), im = fabs(strtod(row.im, NULL));
                double z = hypot(re, im), r = fmax(strtod(row.re_rad, NULL), strtod(row.im_rad, NULL));
                acc = (r > 0 && z > 0) ? log2(z / r) : 0;
                printf("| %s | %s | %.6e, %.6e | %s | %ld | %.0f | %.0f | %.2e | %s%s\n", capmob_quantity_name(s.quantity[q]),
                       in, strtod(row.re, NULL), strtod(row.im, NULL), terms, (long) row.prec, acc,
                       row.prec - acc, row.seconds, engines, row.status == CAPMOB_OK ? "" : " FAILED |");
            }
            text_row_clear(&row);
            capmob_point_clear(p);
        }
        free(rows);
    }
    ret = 0;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    if (s.text != NULL)
        scene_clear(&s);
    return ret;
}
