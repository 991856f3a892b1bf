/* capmob eval QUANTITY key=value ... : the point query of SPEC.md. */

#include <stdio.h>
#include <string.h>
#include <time.h>
#include "cli.h"

const char *cli_row_header =
    "re,re_rad,im,im_rad,terms,seconds,prec,tail_bound,re_double,im_double,certified";

double
cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int
cli_is_quantity(const char *q, char *msg, size_t len)
{
    if (!strcmp(q, "self"))
        return 1;
    if (!strcmp(q, "pair") || !strcmp(q, "ur") || !strcmp(q, "utheta") || !strcmp(q, "planar-self"))
        snprintf(msg, len, "quantity '%s' is not available in this version (only 'self')", q);
    else
        snprintf(msg, len, "unknown quantity '%s' (self, pair, ur, utheta, planar-self)", q);
    return 0;
}

/* Is the printed radius (an exact decimal) within the tolerance? */
static int
_printed_rad_ok(const char *rad, const mag_t thr, slong prec)
{
    fmpq_t q;
    arb_t r;
    mag_t m;
    char msg[64];
    int ok;
    if (!strcmp(rad, "0"))
        return 1;
    fmpq_init(q); arb_init(r); mag_init(m);
    ok = capmob_parse_rational(q, rad, msg, sizeof(msg)) == 0;
    if (ok)
    {
        arb_set_fmpq(r, q, prec);
        arb_get_mag(m, r);
        ok = mag_cmp(m, thr) <= 0;
    }
    fmpq_clear(q); arb_clear(r); mag_clear(m);
    return ok;
}

static void
_double_str(char *buf, size_t len, const arb_t x)
{
    double d;
    if (capmob_ball_get_double(&d, x))
        snprintf(buf, len, "%.17g", d);
    else
        snprintf(buf, len, "undetermined");
}

int
cli_eval_point(cli_row_t *row, const char *quantity, const capmob_point_t p,
               const cli_opts_t *o)
{
    acb_t z;
    capmob_info_t info;
    double t0;
    int status;
    (void) quantity;                          /* only 'self' so far */

    memset(row, 0, sizeof(*row));
    acb_init(z);
    capmob_info_init(info);
    t0 = cli_now();
    status = capmob_self(z, info, p, o->tol);
    row->seconds = cli_now() - t0;
    row->terms = info->terms;
    row->prec = info->prec;
    {
        arf_t t;
        arf_init(t);
        arf_set_mag(t, info->tail);
        if (arf_is_zero(t))
            snprintf(row->tail, sizeof(row->tail), "0");
        else if (!arf_is_finite(t))
            snprintf(row->tail, sizeof(row->tail), "inf");
        else
            snprintf(row->tail, sizeof(row->tail), "%.3e", arf_get_d(t, ARF_RND_UP));
        arf_clear(t);
    }
    capmob_format_ball(&row->re, &row->re_rad, acb_realref(z), o->digits + 3);
    capmob_format_ball(&row->im, &row->im_rad, acb_imagref(z), o->digits + 3);
    _double_str(row->re_double, sizeof(row->re_double), acb_realref(z));
    _double_str(row->im_double, sizeof(row->im_double), acb_imagref(z));

    if (status == CAPMOB_OK)
    {
        /* the contract is on the printed radii, after the midpoint's rounding */
        mag_t thr, a;
        arb_t t;
        mag_init(thr); mag_init(a); arb_init(t);
        arb_set_fmpq(t, o->tol->abs_tol, 64);
        arb_get_mag_lower(thr, t);
        arb_set_fmpq(t, o->tol->rel_tol, 64);
        arb_get_mag_lower(a, t);
        {
            mag_t zm;
            mag_init(zm);
            acb_get_mag_lower(zm, z);
            mag_mul_lower(a, a, zm);
            mag_clear(zm);
        }
        mag_max(thr, thr, a);
        if (!_printed_rad_ok(row->re_rad, thr, 64) || !_printed_rad_ok(row->im_rad, thr, 64))
        {
            status = CAPMOB_ERR_TOLERANCE;
            snprintf(info->reason, sizeof(info->reason),
                     "the printed radii exceed the tolerance after rounding the midpoint");
        }
        mag_clear(thr); mag_clear(a); arb_clear(t);
    }
    row->status = status;
    snprintf(row->reason, sizeof(row->reason), "%s", info->reason);
    capmob_info_clear(info);
    acb_clear(z);
    return status;
}

void
cli_row_clear(cli_row_t *row)
{
    flint_free(row->re); flint_free(row->re_rad);
    flint_free(row->im); flint_free(row->im_rad);
}

void
cli_row_print(FILE *f, const cli_row_t *row)
{
    fprintf(f, "%s,%s,%s,%s,%ld,%.6e,%ld,%s,%s,%s,1\n", row->re, row->re_rad, row->im,
            row->im_rad, (long) row->terms, row->seconds, (long) row->prec, row->tail,
            row->re_double, row->im_double);
}

static void
_eval_usage(FILE *f)
{
    fprintf(f,
        "usage: capmob eval QUANTITY key=value ... [--digits D] [--rel-tol X] [--abs-tol X]\n"
        "                   [--engine arb] [--max-terms N]\n"
        "  QUANTITY  self (the particle self-mobility correction dmu/mu0)\n"
        "  keys      b, h (required; 0 < b < h), C (default 1),\n"
        "            beta (shear, reduced frequency) or alpha (re,im or inf),\n"
        "            EB (with beta: bending too), betaB or alphaB (re,im or inf)\n"
        "  Numbers are exact decimals (0.1 = 1/10) or rationals (2/3).\n"
        "  Prints one CSV header row and one row; exit 0 only when the tolerance is met.\n");
}

int
cmd_eval(int argc, char **argv)
{
    cli_kv_t kv;
    cli_opts_t o;
    capmob_point_t p;
    cli_row_t row;
    char msg[320];
    const char *quantity;
    int i, ret = 2;

    if (argc < 3 || !strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))
    {
        _eval_usage(argc < 3 ? stderr : stdout);
        return argc < 3 ? 2 : 0;
    }
    quantity = argv[2];
    memset(&kv, 0, sizeof(kv));
    cli_opts_init(&o);
    capmob_point_init(p);
    if (!cli_is_quantity(quantity, msg, sizeof(msg)))
        goto error;
    for (i = 3; i < argc; i++)
    {
        int r = cli_parse_options(&o, argc, argv, &i, msg, sizeof(msg));
        if (r < 0)
            goto error;
        if (r == 1 && cli_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0)
            goto error;
    }
    if (cli_point_from_kv(p, &kv, quantity, msg, sizeof(msg)) != 0)
        goto error;

    if (cli_eval_point(&row, quantity, p, &o) == CAPMOB_OK)
    {
        printf("%s\n", cli_row_header);
        cli_row_print(stdout, &row);
        ret = 0;
    }
    else
    {
        fprintf(stderr, "capmob: tolerance not met: %s (best radii: re %s, im %s; %ld terms, %ld bits)\n",
                row.reason, row.re_rad, row.im_rad, (long) row.terms, (long) row.prec);
        ret = 1;
    }
    cli_row_clear(&row);
    goto done;

error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    capmob_point_clear(p);
    cli_opts_clear(&o);
    return ret;
}
