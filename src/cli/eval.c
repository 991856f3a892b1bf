/* capmob eval QUANTITY key=value ... : the point query (docs/definitions.md,
   "A point's row"); the row itself is made by text/row.c. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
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
        "  In time (docs/time-domain.md; tau = t/T, the arb engine):\n"
        "            self-kernel  the memory kernel, inverse Laplace transform of dmu(s)/mu0\n"
        "            self-step    dmu_step(tau): V = mu0 F (1 + dmu_step) for a force switched on at tau = 0\n"
        "            self-msd     MSD/(2 D0 t) of a Brownian particle (1 at tau = 0)\n"
        "            self-msd-exponent  d log MSD / d log tau\n"
        "            self-spectrum  per mode 1..K (--modes K, default 10): relaxation rates and residues\n"
        "            planar-kernel, planar-step, planar-msd, planar-msd-exponent: the planar membrane's\n"
        "                         (shear: closed forms; bending: integrals over its continuum of rates)\n"
        "            keys b, h, C (default 1), EB (shear and bending) or model=bending, tau (>= 0 or inf)\n"
        "  Numbers are exact decimals (0.1 = 1/10) or rationals (2/3).\n"
        "  --method  how self, ur, utheta are summed: direct (the series, proved tail bound), fraction\n"
        "            (a few terms, the rest in closed form; cost independent of 1/(1-xi)),\n"
        "            auto (default: the one predicted cheaper, the closed form unless the direct sum costs\n"
        "            under half; self at 30 digits: fraction past about 950 terms; docs/fraction-sum.md)\n"
        "  Prints one CSV header row and one row; exit 0 only when the tolerance is met.\n");
}

/* ",mid,rad" of a ball to f */
static void
_put_ball(FILE *f, const arb_t x, slong digits)
{
    char *m, *r;
    capmob_format_ball(&m, &r, x, digits);
    fprintf(f, ",%s,%s", m, r);
    flint_free(m);
    flint_free(r);
}

/* the relaxation spectrum: modes 1..K, one row per pole (docs/time-domain.md) */
static int
_spectrum(const capmob_time_point_t p, slong modes, const text_opts_t *o)
{
    acb_struct pole[2], res[2];
    arb_t rate;
    slong n, np, prec = (slong) (o->digits * 3.33) + 64;
    int k, real, st, ret = 0;
    acb_init(pole); acb_init(pole + 1); acb_init(res); acb_init(res + 1); arb_init(rate);
    printf("n,k,rate,rate_rad,rate_im,rate_im_rad,residue,residue_rad,residue_im,residue_im_rad,real\n");
    for (n = 1; n <= modes && ret == 0; n++)
    {
        st = capmob_time_spectrum(pole, res, &np, &real, n, p, prec);
        if (st != CAPMOB_OK)
        {
            fprintf(stderr, "capmob: mode %ld has a pole with a real part >= 0: no decaying response\n", (long) n);
            ret = 1;
        }
        for (k = 0; k < np; k++)
        {
            printf("%ld,%d", (long) n, k + 1);
            arb_neg(rate, acb_realref(pole + k));          /* rate = -pole */
            _put_ball(stdout, rate, o->digits + 3);
            arb_neg(rate, acb_imagref(pole + k));
            _put_ball(stdout, rate, o->digits + 3);
            _put_ball(stdout, acb_realref(res + k), o->digits + 3);
            _put_ball(stdout, acb_imagref(res + k), o->digits + 3);
            printf(",%d\n", real);
        }
    }
    acb_clear(pole); acb_clear(pole + 1); acb_clear(res); acb_clear(res + 1); arb_clear(rate);
    return ret;
}

/* a time-domain quantity: the same options, keys and row (docs/time-domain.md) */
/* the evaluated row on stdout with its header (0), or why the tolerance
   was not met on stderr (1); the row cleared either way */
static int
_print_row(text_row_t *row, int ok, int header, int phys)
{
    if (ok)
    {
        printf("%s\n", text_row_header(header, phys));
        text_row_print(stdout, row);
    }
    else
        fprintf(stderr, "capmob: tolerance not met: %s (best radii: re %s, im %s; %ld terms, %ld bits)\n",
                row->reason, row->re_rad, row->im_rad, (long) row->terms, (long) row->prec);
    text_row_clear(row);
    return ok ? 0 : 1;
}

static int
_eval_time(int what, int argc, char **argv)
{
    text_kv_t kv;
    text_opts_t o;
    capmob_time_point_t p;
    text_row_t row;
    char msg[320];
    int i, ret = 2;
    long modes = 10;
    char tau[] = "tau=1";       /* the spectrum's stand-in tau: kv points into it */
    memset(&kv, 0, sizeof(kv));
    text_opts_init(&o);
    capmob_time_point_init(p);
    for (i = 3; i < argc; i++)
    {
        int r;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            _eval_usage(stdout);
            ret = 0;
            goto done;
        }
        if (what < 0 && !strcmp(argv[i], "--modes") && i + 1 < argc)
        {
            char *end;
            modes = strtol(argv[++i], &end, 10);
            if (*end != '\0' || modes < 1 || modes > 100000)
            {
                snprintf(msg, sizeof(msg), "option '--modes': a whole number from 1 to 100000");
                goto error;
            }
            continue;
        }
        r = text_opts_parse_argv(&o, argc, argv, &i, msg, sizeof(msg));
        if (r < 0 || (r == 1 && text_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0))
            goto error;
    }
    if (what < 0)
    {
        /* the spectrum has no tau: a stand-in value passes the point check */
        if (text_kv_get(&kv, "tau") != NULL)
        {
            snprintf(msg, sizeof(msg), "key 'tau' is not used by self-spectrum (its keys: b, h, C, EB, model)");
            goto error;
        }
        if (text_kv_add(&kv, tau, msg, sizeof(msg)) != 0)
            goto error;
    }
    if (text_time_point_from_kv(p, &kv, argv[2], msg, sizeof(msg)) != 0)
        goto error;
    if (o.engine != CAPMOB_ENGINE_ARB)
    {
        snprintf(msg, sizeof(msg), "option '--engine': the time domain has the arb engine only");
        goto error;
    }
    if (what < 0)
    {
        ret = _spectrum(p, modes, &o);
        goto done;
    }
    ret = _print_row(&row, text_eval_time(&row, what, p, &o) == CAPMOB_OK, TEXT_TIME_BASE + what, 0);
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
done:
    capmob_time_point_clear(p);
    text_opts_clear(&o);
    return ret;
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
    if (!strcmp(argv[2], "self-spectrum"))
        return _eval_time(-1, argc, argv);
    if (!strncmp(argv[2], "planar-", 7) && strcmp(argv[2], "planar-self") != 0)
    {
        /* planar-kernel, planar-step, planar-msd, planar-msd-exponent */
        char name[64];
        snprintf(name, sizeof(name), "self-%s", argv[2] + 7);
        if (capmob_time_quantity_from_name(name) >= 0)
            return _eval_time(TEXT_TIME_PLANAR + capmob_time_quantity_from_name(name), argc, argv);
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
    if (CAPMOB_IS_TIME(quantity) && o.engine != CAPMOB_ENGINE_ARB)
    {
        snprintf(msg, sizeof(msg), "option '--engine': the time domain has the arb engine only");
        goto error;
    }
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

    ret = _print_row(&row, text_eval_point(&row, quantity, p, &o) == CAPMOB_OK, quantity, p->phys);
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
