/* Adaptive evaluation of the self-mobility correction to a tolerance.

   Guess and verify, as Arb's own functions do: at a working precision, sum
   terms until the proved tail bound is a small part of the allowed radius;
   if rounding (not truncation) then keeps the radius too wide, double the
   precision and start again.  Fail, with a reason, when the term or
   precision limit is reached. */

#include <math.h>
#include <stdio.h>
#include "capmob_internal.h"

#define DEFAULT_MAX_TERMS 50000000
#define DEFAULT_MAX_PREC 65536

void
capmob_tol_init(capmob_tol_t tol)
{
    fmpq_init(tol->rel_tol);
    fmpq_init(tol->abs_tol);
    tol->max_terms = 0;
    tol->max_prec = 0;
    tol->start_prec = 0;
    capmob_tol_set_digits(tol, 30);
}

void
capmob_tol_clear(capmob_tol_t tol)
{
    fmpq_clear(tol->rel_tol);
    fmpq_clear(tol->abs_tol);
}

void
capmob_tol_set_digits(capmob_tol_t tol, slong digits)
{
    fmpz_t t;
    fmpz_init(t);
    fmpz_ui_pow_ui(t, 10, digits);
    fmpq_one(tol->rel_tol);
    fmpq_div_fmpz(tol->rel_tol, tol->rel_tol, t);
    fmpz_clear(t);
}

void
capmob_info_init(capmob_info_t info)
{
    info->terms = 0;
    info->prec = 0;
    mag_init(info->tail);
    info->reason[0] = '\0';
}

void
capmob_info_clear(capmob_info_t info)
{
    mag_clear(info->tail);
}

/* A lower bound of max(abs_tol, rel_tol |z|) for z in res. */
static void
_tol_threshold(mag_t thr, const acb_t res, const capmob_tol_t tol, slong prec)
{
    arb_t t;
    mag_t a, z;
    arb_init(t); mag_init(a); mag_init(z);
    arb_set_fmpq(t, tol->abs_tol, prec);
    arb_get_mag_lower(thr, t);
    arb_set_fmpq(t, tol->rel_tol, prec);
    arb_get_mag_lower(a, t);
    acb_get_mag_lower(z, res);
    mag_mul_lower(a, a, z);
    mag_max(thr, thr, a);
    arb_clear(t); mag_clear(a); mag_clear(z);
}

int
capmob_tol_met(const acb_t res, const capmob_tol_t tol, slong prec)
{
    mag_t thr;
    int ok;
    mag_init(thr);
    _tol_threshold(thr, res, tol, prec);
    ok = acb_is_finite(res)
        && mag_cmp(arb_radref(acb_realref(res)), thr) <= 0
        && mag_cmp(arb_radref(acb_imagref(res)), thr) <= 0;
    mag_clear(thr);
    return ok;
}

/* A first guess of N: the general term behaves like n^2 y^n (docs/tail-bound.md). */
static slong
_initial_terms(const capmob_point_t p, const capmob_tol_t tol)
{
    double h = fmpq_get_d(p->h), eps = fmpq_get_d(tol->rel_tol), ly, n;
    int i;
    if (!(eps > 0) || eps > 1e-2)
        eps = 1e-2;
    ly = 2.0 * log1p(h);                      /* ln(1/y) = 2 ln(1+h) */
    n = log(1 / eps) / ly;
    for (i = 0; i < 4; i++)
        n = (log(1 / eps) + 2 * log(n + 1)) / ly;
    if (!(n < 1e9))
        n = 1e9;
    return FLINT_MAX((slong) n, 4);
}

/* How many more terms to try when the bound is still above the threshold:
   the terms decay like y^n, so about ln(bound/thr)/ln(1/y) more, plus a small margin
   for the polynomial factor; at least 8, at most N (geometric growth). */
static slong
_more_terms(const mag_t bound, const mag_t thr, const capmob_point_t p, slong N)
{
    double lb = mag_get_d_log2_approx(bound), lt = mag_get_d_log2_approx(thr);
    double ly = 2.0 * log1p(fmpq_get_d(p->h)) / log(2.0);    /* log2(1/y) */
    double extra;
    if (!mag_is_finite(bound) || mag_is_zero(thr) || !(ly > 0))
        return FLINT_MAX(16, N / 4);
    extra = (lb - lt) / ly + 4;
    if (!(extra < N))
        extra = N;
    return FLINT_MAX(8, (slong) extra);
}

/* One pass at a fixed precision.  Returns CAPMOB_OK when the tail bound has
   become small against the tolerance, CAPMOB_ERR_TOLERANCE when the term limit
   was hit, CAPMOB_ERR_SINGULAR from the modes. */
static int
_self_pass(acb_t res, slong *terms, mag_t tail_used, const capmob_params_t par,
           const capmob_point_t p, const capmob_tol_t tol, slong max_terms,
           slong prec)
{
    capmob_series_tail_t tail;
    acb_t s, g, z;
    arb_t xn, c;
    mag_t bound, thr;
    slong n = 0, N;
    int status = CAPMOB_OK;

    acb_init(s); acb_init(g); acb_init(z); arb_init(xn); arb_init(c);
    mag_init(bound); mag_init(thr);
    _capmob_self_tail_init(tail, par, prec);
    arb_mul_ui(c, par->b, 3, prec);
    arb_mul_2exp_si(c, c, -2);                /* 3b/4 */
    arb_one(xn);

    N = FLINT_MIN(_initial_terms(p, tol), max_terms);
    for (;;)
    {
        for (; n < N; )
        {
            n++;
            arb_mul(xn, xn, par->x, prec);
            status = _capmob_self_term(g, n, par, xn, prec);
            if (status != CAPMOB_OK)
                goto done;
            acb_add(s, s, g, prec);
        }
        _capmob_series_tail_eval(bound, tail, N);
        acb_mul_arb(z, s, c, prec);
        _capmob_add_tail(z, par, bound);
        _tol_threshold(thr, z, tol, prec);
        mag_mul_2exp_si(thr, thr, -3);
        if (mag_is_zero(bound) || mag_cmp(bound, thr) <= 0)
            break;
        if (N >= max_terms)
        {
            status = CAPMOB_ERR_TOLERANCE;
            break;
        }
        N = FLINT_MIN(max_terms, N + _more_terms(bound, thr, p, N));
    }
done:
    acb_set(res, z);
    mag_set(tail_used, bound);
    *terms = n;
    _capmob_series_tail_clear(tail);
    acb_clear(s); acb_clear(g); acb_clear(z); arb_clear(xn); arb_clear(c);
    mag_clear(bound); mag_clear(thr);
    return status;
}

static slong
_start_prec(const capmob_tol_t tol)
{
    double e = fmpq_get_d(tol->rel_tol);
    slong bits = 53;
    if (e > 0 && e < 1)
        bits = (slong) ceil(-log2(e));
    if (tol->start_prec > 0)
        return tol->start_prec;
    return FLINT_MAX(64, bits + 24);
}

int
capmob_self(acb_t res, capmob_info_t info, const capmob_point_t p, const capmob_tol_t tol)
{
    capmob_params_t par;
    slong prec = _start_prec(tol);
    slong max_terms = tol->max_terms > 0 ? tol->max_terms : DEFAULT_MAX_TERMS;
    slong max_prec = tol->max_prec > 0 ? tol->max_prec : DEFAULT_MAX_PREC;
    int status;

    status = capmob_point_check(p, info->reason, sizeof(info->reason));
    if (status != CAPMOB_OK)
        return status;

    capmob_params_init(par);
    if (!(p->alpha_inf || p->alphaB_inf || !fmpq_is_zero(p->alpha_re) || !fmpq_is_zero(p->alpha_im)
          || !fmpq_is_zero(p->alphaB_re) || !fmpq_is_zero(p->alphaB_im)))
    {
        /* no membrane resistance at all: every A_n, B_n vanishes exactly */
        acb_zero(res);
        info->terms = 0;
        info->prec = prec;
        mag_zero(info->tail);
        capmob_params_clear(par);
        return CAPMOB_OK;
    }
    for (;;)
    {
        capmob_params_set_point(par, p, prec);
        status = _self_pass(res, &info->terms, info->tail, par, p, tol, max_terms, prec);
        info->prec = prec;
        if (status == CAPMOB_OK && capmob_tol_met(res, tol, prec))
            break;
        if (status == CAPMOB_ERR_TOLERANCE && !mag_is_finite(info->tail))
        {
            snprintf(info->reason, sizeof(info->reason),
                     "no tail bound could be proved within %ld terms: the general term's "
                     "denominator is not bounded away from zero (docs/tail-bound.md)", (long) max_terms);
            break;
        }
        if (status == CAPMOB_ERR_TOLERANCE)
        {
            snprintf(info->reason, sizeof(info->reason),
                     "the series needs more than %ld terms (max_terms) for this tolerance: "
                     "xi = 1/(1+h) is too close to 1 (h = %g); loosen the tolerance or raise --max-terms",
                     (long) max_terms, fmpq_get_d(p->h));
            break;
        }
        if (2 * prec > max_prec)
        {
            if (status == CAPMOB_ERR_SINGULAR)
                snprintf(info->reason, sizeof(info->reason),
                         "a per-mode system is singular or too ill-conditioned at %ld bits "
                         "(alpha, alphaB near a resonance of the membrane)", (long) prec);
            else
                snprintf(info->reason, sizeof(info->reason),
                         "tolerance not met at the precision limit of %ld bits "
                         "(rounding errors dominate)", (long) prec);
            if (status != CAPMOB_ERR_SINGULAR)
                status = CAPMOB_ERR_TOLERANCE;
            break;
        }
        prec *= 2;
    }
    capmob_params_clear(par);
    return status;
}
