/* capmob eval QUANTITY key=value ... : the point query (docs/definitions.md,
   "A point's row"); the row itself is made by text/row.c. */

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "cli/cli.h"

double
cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void
_eval_usage(FILE *f)
{
    fprintf(f,
        "usage: capmob eval QUANTITY key=value ... [--digits D] [--rel-tol X] [--abs-tol X]\n"
        "                   [--engine arb|mpfr|double] [--method auto|direct|fraction] [--max-terms N]\n"
        "  QUANTITY  self         dmu/mu0, the particle self-mobility correction (keys b, h)\n"
        "            pair         6 pi eta a mu12, the capsule-particle pair mobility (h)\n"
        "            ur, utheta   U_r, U_theta: membrane velocity per force at theta (h, theta;\n"
        "                         phase adds the time-domain displacement)\n"
        "            planar-self  the planar-membrane reference (b, h; beta and/or betaB)\n"
        "  keys      b, h (0 < b < h), C (default 1), theta and phase (radians, or pi/2, 3*pi/4 ...),\n"
        "            beta (shear, reduced frequency) or alpha (re,im or inf),\n"
        "            EB (with beta: bending too), betaB or alphaB (re,im or inf)\n"
        "  Numbers are exact decimals (0.1 = 1/10) or rationals (2/3).\n"
        "  --method  how self, ur, utheta are summed: direct (the series, proved tail bound), fraction\n"
        "            (a few terms, the rest in closed form; cost independent of 1/(1-xi)),\n"
        "            auto (default: fraction past %d direct terms for self; ur, utheta: docs/fraction-sum.md)\n"
        "  Prints one CSV header row and one row; exit 0 only when the tolerance is met.\n",
        CAPMOB_FRACTION_THRESHOLD);
}

int
cmd_eval(int argc, char **argv)
{
    text_kv_t kv;
    text_opts_t o;
    capmob_point_t p;
    text_row_t row;
    char msg[320];
    int quantity, i, ret = 2;

    if (argc < 3 || !strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))
    {
        _eval_usage(argc < 3 ? stderr : stdout);
        return argc < 3 ? 2 : 0;
    }
    memset(&kv, 0, sizeof(kv));
    text_opts_init(&o);
    capmob_point_init(p);
    if ((quantity = text_quantity(argv[2], msg, sizeof(msg))) < 0)
        goto error;
    for (i = 3; i < argc; i++)
    {
        int r;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            _eval_usage(stdout);
            ret = 0;
            goto done;
        }
        r = text_opts_parse_argv(&o, argc, argv, &i, msg, sizeof(msg));
        if (r < 0)
            goto error;
        if (r == 1 && text_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0)
            goto error;
    }
    if (text_point_from_kv(p, &kv, quantity, msg, sizeof(msg)) != 0)
        goto error;
    if (o.engine == CAPMOB_ENGINE_DOUBLE && !o.tol_given)
    {
        capmob_tol_set_digits(o.tol, 13);     /* what the double engine aims at */
        o.digits = 13;
    }
    else if (o.engine == CAPMOB_ENGINE_DOUBLE && o.digits > 13)
    {
        snprintf(msg, sizeof(msg), "--engine double reaches about 13 digits, and %ld were asked: use --digits 13 "
                 "or less with --engine double, or --engine arb (certified) or mpfr", (long) o.digits);
        goto error;
    }

    if (text_eval_point(&row, quantity, p, &o) == CAPMOB_OK)
    {
        printf("%s\n", text_row_header(quantity, p->phys));
        text_row_print(stdout, &row);
        ret = 0;
    }
    else
    {
        fprintf(stderr, "capmob: tolerance not met: %s (best radii: re %s, im %s; %ld terms, %ld bits)\n",
                row.reason, row.re_rad, row.im_rad, (long) row.terms, (long) row.prec);
        ret = 1;
    }
    text_row_clear(&row);
    goto done;

error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    capmob_point_clear(p);
    text_opts_clear(&o);
    return ret;
}

double
cli_direct_terms(const capmob_point_t p, int quantity, slong digits)
{
    int j = quantity == CAPMOB_SELF ? 2 : 1;
    if (quantity != CAPMOB_SELF && quantity != CAPMOB_UR && quantity != CAPMOB_UTHETA)
        return 0;
    return (digits * 2.302585092994046 + 5) / (j * log1p(fmpq_get_d(p->h)));
}
