/* A point's CSV row (docs/definitions.md, "A point's row"): the value
   computed by the engine the options name, formatted as decimal midpoints
   and radii that cover them, the correctly rounded doubles, the method and
   the quantity's extra columns, and whether the printed radii meet the
   tolerance.  Shared by capmob eval, sweep, run and check, and by the text
   API (text/api.c). */

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "core/core.h"
#include "text/text.h"

/* the length of a row's reason (text_row_t.reason) */
#define ROW_REASON_LEN 256
#define BASE_HEADER "re,re_rad,im,im_rad,terms,seconds,prec,tail_bound,re_double,im_double,certified"

const char *
text_row_extra_header(int quantity, int physical)
{
    switch (quantity)
    {
        case CAPMOB_PAIR:
            return physical ? ",debye_tau,unit" : ",debye_tau";
        case CAPMOB_SELF:
            return physical ? ",method,unit" : ",method";
        case CAPMOB_UR: case CAPMOB_UTHETA:
            return physical ? ",u_re,u_re_rad,u_im,u_im_rad,u_t,u_t_rad,method,unit"
                            : ",u_re,u_re_rad,u_im,u_im_rad,u_t,u_t_rad,method";
        default:
            if (CAPMOB_IS_TIME(quantity))
                return physical ? ",method,unit" : ",method";
            if (quantity >= TEXT_TIME_BASE + TEXT_TIME_PLANAR)
                return "";                           /* closed forms */
            if (quantity >= TEXT_TIME_BASE)
                return ",method";
            return physical ? ",unit" : "";
    }
}

const char *
text_row_header(int quantity, int physical)
{
    static __thread char buf[256];
    snprintf(buf, sizeof(buf), "%s%s", BASE_HEADER, text_row_extra_header(quantity, physical));
    return buf;
}

static double
_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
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

/* the correctly rounded double of the ball, when the ball decides it
   (returns 1); else "nan" and 0 (docs/table-format.md: nan plus a flag) */
static int
_double_str(char *buf, char *hex, size_t len, const arb_t x)
{
    double d;
    if (capmob_ball_get_double(&d, x))
    {
        snprintf(buf, len, "%.17g", d);
        snprintf(hex, len, "%a", d);
        return 1;
    }
    snprintf(buf, len, "nan");
    snprintf(hex, len, "nan");
    return 0;
}

/* ",mid,rad" of a ball, appended to *buf */
static void
_append_ball(char **buf, const arb_t x, slong digits)
{
    char *m, *r, *nb;
    size_t len;
    capmob_format_ball(&m, &r, x, digits);
    len = strlen(*buf) + strlen(m) + strlen(r) + 3;
    nb = flint_malloc(len);
    snprintf(nb, len, "%s,%s,%s", *buf, m, r);
    flint_free(*buf); flint_free(m); flint_free(r);
    *buf = nb;
}


/* the extra columns of a quantity */
static void
_extra_columns(text_row_t *row, int quantity, const acb_t z, const capmob_point_t p,
               const text_opts_t *o, slong prec)
{
    row->extra = _capmob_strdup("");
    if (quantity == CAPMOB_PAIR)
    {
        /* the Debye time tau = 15 eta a/(2(1+2C) kappaS), in units of eta a/kappaS
           (in seconds for physical inputs): exact, as a fraction */
        fmpq_t t;
        char *str, *nb;
        fmpq_init(t);
        fmpq_mul_2exp(t, p->C, 1);
        fmpq_add_si(t, t, 1);
        fmpq_mul_2exp(t, t, 1);
        fmpq_inv(t, t);
        fmpq_mul_ui(t, t, 15);
        if (p->phys)
        {
            /* physical inputs: tau in seconds, 15 eta a/(2(1+2C) kappaS), exact */
            if (fmpq_is_zero(p->kS))
                fmpq_zero(t);                 /* no shear: no relaxation */
            else
            {
                fmpq_mul(t, t, p->eta);
                fmpq_mul(t, t, p->a);
                fmpq_div(t, t, p->kS);
            }
        }
        {
            int exact;
            str = text_format_fmpq(t, &exact);   /* exact, or 17 digits */
        }
        nb = flint_malloc(strlen(str) + 2);
        snprintf(nb, strlen(str) + 2, ",%s", str);
        flint_free(row->extra);
        row->extra = nb;
        flint_free(str);
        fmpq_clear(t);
    }
    else if (quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA)
    {
        capmob_params_t par;
        acb_t u;
        arb_t r;
        slong wp = FLINT_MAX(prec, 64) + 32;
        capmob_params_init(par); acb_init(u); arb_init(r);
        capmob_params_set_point(par, p, wp);
        if (capmob_displacement_scaled(u, z, par, wp))
        {
            _append_ball(&row->extra, acb_realref(u), o->digits + 3);
            _append_ball(&row->extra, acb_imagref(u), o->digits + 3);
            if (p->has_phase)
            {
                capmob_displacement_at_phase(r, u, p->phase, p->phase_pi, wp);
                _append_ball(&row->extra, r, o->digits + 3);
            }
            else
            {
                char *nb = flint_malloc(strlen(row->extra) + 9);
                snprintf(nb, strlen(row->extra) + 9, "%s,nan,nan", row->extra);
                flint_free(row->extra);
                row->extra = nb;
            }
        }
        else
        {
            flint_free(row->extra);
            row->extra = _capmob_strdup(",nan,nan,nan,nan,nan,nan");
        }
        capmob_params_clear(par); acb_clear(u); arb_clear(r);
    }
}

/* does the ball decide its correctly rounded double */
static int
_decided(const arb_t x)
{
    double d;
    return capmob_ball_get_double(&d, x);
}

/* Settling the doubles (docs/table-format.md): when the tolerance asks for
   16 digits or more, a part whose ball straddles a rounding boundary of the
   doubles is recomputed with the tolerance 2^-32 finer, up to three times
   (about 29 more digits); a part still undecided is written nan with its
   flag 0.  The tolerance of the contract is relative to |z|: a part much
   smaller than |z| (Im at low frequency) needs the finer passes. */
#define SETTLE_ROUNDS 3
#define SETTLE_BITS 32

static int
_settle_wanted(const text_opts_t *o, const acb_t z, int status)
{
    return status == CAPMOB_OK && o->engine == CAPMOB_ENGINE_ARB && o->digits >= 16
        && (!_decided(acb_realref(z)) || !_decided(acb_imagref(z)));
}

static void
_tol_finer(capmob_tol_t t, const capmob_tol_t tol, int round)
{
    fmpq_set(t->rel_tol, tol->rel_tol);
    fmpq_set(t->abs_tol, tol->abs_tol);
    fmpq_div_2exp(t->rel_tol, t->rel_tol, SETTLE_BITS * round);
    fmpq_div_2exp(t->abs_tol, t->abs_tol, SETTLE_BITS * round);
    t->max_terms = tol->max_terms;
    t->max_prec = tol->max_prec;
    t->start_prec = tol->start_prec;
    t->method = tol->method;
}

/* one evaluation: of the quantity into z, or (zt not NULL) of U_r and
   U_theta from one sum into z and zt */
static int
_eval_once(acb_t z, acb_t zt, capmob_info_t info, int quantity, const capmob_point_t p, const capmob_tol_t tol)
{
    return zt != NULL ? capmob_eval_deformation(z, zt, info, p, tol) : capmob_eval(z, info, quantity, p, tol);
}

/* the evaluation, then the finer passes while a double is undecided; a
   finer pass that fails leaves the first value (its doubles stay undecided) */
static int
_eval_settled(acb_t z, acb_t zt, capmob_info_t info, int quantity, const capmob_point_t p, const text_opts_t *o)
{
    int status = _eval_once(z, zt, info, quantity, p, o->tol), round;
    for (round = 1; round <= SETTLE_ROUNDS
         && (_settle_wanted(o, z, status) || (zt != NULL && _settle_wanted(o, zt, status))); round++)
    {
        capmob_tol_t t;
        capmob_info_t i2;
        acb_t z2, t2;
        capmob_tol_init(t); capmob_info_init(i2); acb_init(z2); acb_init(t2);
        _tol_finer(t, o->tol, round);
        if (_eval_once(z2, zt != NULL ? t2 : NULL, i2, quantity, p, t) == CAPMOB_OK)
        {
            acb_swap(z, z2);
            if (zt != NULL)
                acb_swap(zt, t2);
            info->terms = i2->terms;
            info->prec = i2->prec;
            info->method = i2->method;
            mag_set(info->tail, i2->tail);
        }
        else
            round = SETTLE_ROUNDS;
        capmob_tol_clear(t); capmob_info_clear(i2); acb_clear(z2); acb_clear(t2);
    }
    return status;
}

static int _row_from_value(text_row_t *row, int quantity, const capmob_point_t p, const text_opts_t *o,
                           acb_t z, capmob_info_t info, int status, double seconds);
static int _row_fill(text_row_t *row, const acb_t z, const capmob_info_t info, int status, const text_opts_t *o,
                     char *reason);

int
text_eval_point(text_row_t *row, int quantity, const capmob_point_t p, const text_opts_t *o)
{
    acb_t z;
    capmob_info_t info;
    double t0;
    int status;

    acb_init(z);
    acb_indeterminate(z);                     /* a point refused before any pass: nan +- inf, not 0 +- 0 */
    capmob_info_init(info);
    t0 = _now();
    if (CAPMOB_IS_TIME(quantity) && o->engine != CAPMOB_ENGINE_ARB)
    {
        snprintf(info->reason, sizeof(info->reason), "the time domain has the arb engine only (leave out --engine)");
        status = CAPMOB_ERR_INPUT;
    }
    else if (o->engine == CAPMOB_ENGINE_MPFR)
    {
        /* MPFR: an estimate, not an enclosure (certified = 0) */
        double rad;
        long terms;
        /* twice the bits asked for: the plain floating-point sums have no radius
           to warn of their cancellation (Cramer's rule at large n, docs/stability.md) */
        slong prec = 2 * (slong) (o->digits * 3.33) + 64;
        status = capmob_point_check(p, quantity, info->reason, sizeof(info->reason));
        if (status == CAPMOB_OK)
        {
            status = capmob_mpfr_eval(z, &rad, &terms, quantity, p, prec);
            {
                mag_t m;
                mag_init(m);
                mag_set_d(m, rad);
                acb_add_error_mag(z, m);
                mag_clear(m);
            }
            info->terms = terms;
            info->prec = prec;
            if (status != CAPMOB_OK)
                snprintf(info->reason, sizeof(info->reason), "the MPFR engine did not converge within its term limit");
        }
    }
    else if (o->engine == CAPMOB_ENGINE_DOUBLE)
    {
        /* double: a value and an estimate (certified = 0) */
        double err;
        long terms;
        status = capmob_point_check(p, quantity, info->reason, sizeof(info->reason));
        if (status == CAPMOB_OK)
        {
            capmob_d_result_t v;
            mag_t m;
            status = capmob_d_eval(&v, quantity, p);
            err = v.err;
            terms = v.terms;
            acb_zero(z);
            arf_set_d(arb_midref(acb_realref(z)), v.re);
            arf_set_d(arb_midref(acb_imagref(z)), v.im);
            mag_init(m);
            mag_set_d(m, err);
            acb_add_error_mag(z, m);
            mag_clear(m);
            info->terms = terms;
            info->prec = 53;
            if (status != CAPMOB_OK)
                snprintf(info->reason, sizeof(info->reason), "the double engine did not converge");
        }
    }
    else
        status = _eval_settled(z, NULL, info, quantity, p, o);
    status = _row_from_value(row, quantity, p, o, z, info, status, _now() - t0);
    capmob_info_clear(info);
    acb_clear(z);
    return status;
}

int
text_eval_deformation(text_row_t *row_r, text_row_t *row_t, const capmob_point_t p, const text_opts_t *o)
{
    acb_t zr, zt;
    capmob_info_t info;
    double t0, dt;
    int status, sr, st;

    acb_init(zr); acb_init(zt);
    acb_indeterminate(zr);                    /* as in text_eval_point */
    acb_indeterminate(zt);
    capmob_info_init(info);
    t0 = _now();
    status = _eval_settled(zr, zt, info, CAPMOB_UR, p, o);
    dt = _now() - t0;
    sr = _row_from_value(row_r, CAPMOB_UR, p, o, zr, info, status, dt);
    st = _row_from_value(row_t, CAPMOB_UTHETA, p, o, zt, info, status, dt);
    capmob_info_clear(info);
    acb_clear(zr); acb_clear(zt);
    return sr != CAPMOB_OK ? sr : st;
}

/* a row's strings from an evaluated value (z is modified) */
static int
_row_from_value(text_row_t *row, int quantity, const capmob_point_t p, const text_opts_t *o,
                acb_t z, capmob_info_t info, int status, double seconds)
{
    char reason[256];
    memset(row, 0, sizeof(*row));
    row->seconds = seconds;
    row->quantity = quantity;
    row->certified = o->engine == CAPMOB_ENGINE_ARB;
    snprintf(reason, sizeof(reason), "%s", info->reason);
    /* the extra columns come from the scaled value; the main one may be physical */
    _extra_columns(row, quantity, z, p, o, info->prec);
    /* how the value was summed (docs/fraction-sum.md); the other engines sum
       directly; the planar reference is a closed form */
    row->method = quantity == CAPMOB_PLANAR_SELF ? "closed-form"
        : (o->engine == CAPMOB_ENGINE_ARB && info->method == CAPMOB_METHOD_FRACTION) ? "fraction"
        : (o->engine == CAPMOB_ENGINE_ARB && info->method == CAPMOB_METHOD_EULER_MACLAURIN) ? "euler-maclaurin"
        : "direct";
    if (p->phys)
    {
        acb_t s;
        acb_init(s);
        capmob_physical_scale(s, quantity, p, info->prec + 64);
        acb_mul(z, z, s, info->prec + 64);
        acb_clear(s);
    }
    row->unit = p->phys ? capmob_physical_unit(quantity) : NULL;
    return _row_fill(row, z, info, status, o, reason);
}

/* the generic part of a row: the tail, the balls, the doubles, and the
   contract on the printed radii (reason: the failure's, updated) */
static int
_row_fill(text_row_t *row, const acb_t z, const capmob_info_t info, int status, const text_opts_t *o,
          char *reason)
{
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
    {
        /* the double engine's value is a double: all of its 17 digits */
        slong d = o->engine == CAPMOB_ENGINE_DOUBLE ? FLINT_MAX(o->digits + 3, 17) : o->digits + 3;
        capmob_format_ball(&row->re, &row->re_rad, acb_realref(z), d);
        capmob_format_ball(&row->im, &row->im_rad, acb_imagref(z), d);
    }
    row->re_ok = _double_str(row->re_double, row->re_hex, sizeof(row->re_double), acb_realref(z));
    row->im_ok = _double_str(row->im_double, row->im_hex, sizeof(row->im_double), acb_imagref(z));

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
            /* an estimating engine declines; Arb's radii are proved, only too wide */
            status = o->engine == CAPMOB_ENGINE_ARB ? CAPMOB_ERR_TOLERANCE : CAPMOB_DECLINED;
            snprintf(reason, ROW_REASON_LEN, "%s", o->engine == CAPMOB_ENGINE_DOUBLE
                     ? "the double engine's error estimate exceeds the tolerance (it reaches 1e-13 for self and "
                       "ur at the poles at any h, for ur and utheta elsewhere too, except with almost no "
                       "bending (EB ~ 1e-6) near the plane; docs/double-engine.md): use --engine arb"
                     : o->engine == CAPMOB_ENGINE_MPFR ? "the MPFR engine's error estimate exceeds the tolerance"
                     : "the printed radii exceed the tolerance after rounding the midpoint");
        }
        mag_clear(thr); mag_clear(a); arb_clear(t);
    }
    row->status = status;
    snprintf(row->reason, sizeof(row->reason), "%s", reason);
    return status;
}

/* one time-domain evaluation, settled as _eval_settled settles the doubles */
static int
_time_once(arb_t r, capmob_info_t info, int what, const capmob_time_point_t p, const capmob_tol_t tol)
{
    return what >= TEXT_TIME_PLANAR ? capmob_time_planar(r, info, what - TEXT_TIME_PLANAR, p, tol)
                                    : capmob_time_eval(r, info, what, p, tol);
}

static int
_time_settled(arb_t r, capmob_info_t info, int what, const capmob_time_point_t p, const text_opts_t *o)
{
    int status = _time_once(r, info, what, p, o->tol), round;
    for (round = 1; round <= SETTLE_ROUNDS && status == CAPMOB_OK && o->digits >= 16 && !_decided(r); round++)
    {
        capmob_tol_t t;
        capmob_info_t i2;
        arb_t r2;
        capmob_tol_init(t); capmob_info_init(i2); arb_init(r2);
        _tol_finer(t, o->tol, round);
        if (_time_once(r2, i2, what, p, t) == CAPMOB_OK)
        {
            arb_swap(r, r2);
            info->terms = i2->terms;
            info->prec = i2->prec;
            mag_set(info->tail, i2->tail);
        }
        else
            round = SETTLE_ROUNDS;
        capmob_tol_clear(t); capmob_info_clear(i2); arb_clear(r2);
    }
    return status;
}

int
text_eval_time(text_row_t *row, int what, const capmob_time_point_t p, const text_opts_t *o)
{
    acb_t z;
    capmob_info_t info;
    char reason[256];
    double t0 = _now();
    int status;
    acb_init(z);
    capmob_info_init(info);
    memset(row, 0, sizeof(*row));
    if (o->engine != CAPMOB_ENGINE_ARB)
    {
        snprintf(info->reason, sizeof(info->reason), "the time domain has the arb engine only: "
                 "leave out --engine");
        acb_indeterminate(z);
        status = CAPMOB_ERR_INPUT;
    }
    else
        status = _time_settled(acb_realref(z), info, what, p, o);
    row->seconds = _now() - t0;
    row->quantity = TEXT_TIME_BASE + what;
    row->certified = 1;
    row->method = what >= TEXT_TIME_PLANAR ? "closed-form"
        : info->method == CAPMOB_METHOD_EULER_MACLAURIN ? "euler-maclaurin" : "direct";
    row->extra = _capmob_strdup("");
    snprintf(reason, sizeof(reason), "%s", info->reason);
    status = _row_fill(row, z, info, status, o, reason);
    capmob_info_clear(info);
    acb_clear(z);
    return status;
}

void
text_row_clear(text_row_t *row)
{
    flint_free(row->re); flint_free(row->re_rad);
    flint_free(row->im); flint_free(row->im_rad);
    flint_free(row->extra);
}

/* eval's row (docs/definitions.md, "A point's row"), without a newline */
#define ROW_FMT "%s,%s,%s,%s,%ld,%.6e,%ld,%s,%s,%s,%d%s%s%s%s%s"
#define ROW_ARGS(row) (row)->re, (row)->re_rad, (row)->im, (row)->im_rad, (long) (row)->terms, \
    (row)->seconds, (long) (row)->prec, (row)->tail, (row)->re_double, (row)->im_double, \
    (row)->certified, (row)->extra ? (row)->extra : "", \
    strcmp((row)->method, "closed-form") && (row)->quantity != CAPMOB_PAIR ? "," : "", \
    strcmp((row)->method, "closed-form") && (row)->quantity != CAPMOB_PAIR ? (row)->method : "", \
    (row)->unit ? "," : "", (row)->unit ? (row)->unit : ""

char *
text_row_format(const text_row_t *row)
{
    int n = snprintf(NULL, 0, ROW_FMT, ROW_ARGS(row));
    char *s = malloc(n + 1);
    if (s != NULL)
        snprintf(s, n + 1, ROW_FMT, ROW_ARGS(row));
    return s;
}

void
text_row_print(FILE *f, const text_row_t *row)
{
    fprintf(f, ROW_FMT "\n", ROW_ARGS(row));
}
