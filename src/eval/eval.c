/* capmob_eval: any quantity to a tolerance.

   Guess and verify, as Arb's own functions do: run a pass at a working
   precision (a series pass chooses its number of terms itself, see
   src/series/sum.c); if rounding, not truncation, leaves the radius too wide,
   double the precision and run again.  Fail, with a reason, at the term or
   precision limit. */

#include <math.h>
#include <stdio.h>
#include "eval/eval.h"

#define DEFAULT_MAX_TERMS 50000000
#define DEFAULT_MAX_PREC 65536

static slong
_start_prec(const capmob_tol_t tol)
{
    double e = fmpq_get_d(tol->rel_tol);
    slong bits = 53;
    if (tol->start_prec > 0)
        return tol->start_prec;
    if (e > 0 && e < 1)
        bits = (slong) ceil(-log2(e));
    return FLINT_MAX(64, bits + 24);
}

/* The direct sum's term count, roughly: terms decay like x^{jn}, j = 2 for
   self, 1 for the deformation. */
static double
_direct_terms_guess(const capmob_point_t p, const capmob_tol_t tol, int j)
{
    double h = fmpq_get_d(p->h), eps = fmpq_get_d(tol->rel_tol);
    if (!(eps > 0) || eps > 1e-2)
        eps = 1e-2;
    return log(1 / eps) / (j * log1p(h));
}

/* max_terms beyond the proved integer range of the terms: refused */
static int
_max_terms_bad(capmob_info_t info, const capmob_tol_t tol)
{
    if (tol->max_terms >= 0 && tol->max_terms <= CAPMOB_MAX_TERMS_LIMIT)
        return 0;
    snprintf(info->reason, sizeof(info->reason), "max_terms must be between 1 and %ld (0: the default)",
             (long) CAPMOB_MAX_TERMS_LIMIT);
    return 1;
}

/* theta = 0 or pi exactly */
static int
_at_pole(const capmob_point_t p)
{
    return p->has_theta && (fmpq_is_zero(p->theta) || (p->theta_pi && fmpq_is_one(p->theta)));
}

/* Past this many terms the direct sum is no fallback for a closed form that
   failed: higher precision is tried instead.  The guess that decides the
   fallback is a double and can be several times short (a real pole of the
   general term near n = 2e5 once made 7.7e5 of a 6e6-term sum), so the
   fallback pass is also run with this as its term limit: what the guess
   decides is the method, never how far a pass may run. */
#define CAPMOB_FRACTION_FALLBACK 1000000
/* Up to this many terms the direct sum is cheap enough to prefer over a
   closed form that needs a large guard for clustered poles. */
#define CAPMOB_FRACTION_CHEAP_DIRECT 100000

/* Whether a self evaluation takes the closed form (docs/fraction-sum.md). */
static int
_use_fraction(const capmob_point_t p, const capmob_tol_t tol, int quantity)
{
    int j = quantity == CAPMOB_SELF ? 2 : 1;
    if (!(quantity == CAPMOB_SELF || quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA))
        return 0;                             /* closed forms anyway */
    if (tol->method == CAPMOB_METHOD_FRACTION)
        return 1;
    if (tol->method == CAPMOB_METHOD_DIRECT)
        return 0;
    /* a U_r term (Lamb coefficients, one precision doubling) costs about five
       self terms: at the poles the closed form pays off five times sooner;
       elsewhere it integrates once per pole (20-300 ms), five times later */
    if (quantity == CAPMOB_SELF)
        return _direct_terms_guess(p, tol, j) > CAPMOB_FRACTION_THRESHOLD;
    return _direct_terms_guess(p, tol, j) > (_at_pole(p) ? CAPMOB_FRACTION_THRESHOLD / 5
                                             : 5 * CAPMOB_FRACTION_THRESHOLD);
}

static int
_no_membrane(const capmob_point_t p)
{
    return !(p->alpha_inf || p->alphaB_inf || !fmpq_is_zero(p->alpha_re) || !fmpq_is_zero(p->alpha_im)
             || !fmpq_is_zero(p->alphaB_re) || !fmpq_is_zero(p->alphaB_im));
}

int
capmob_eval(acb_t res, capmob_info_t info, int quantity, const capmob_point_t p,
            const capmob_tol_t tol)
{
    capmob_params_t par;
    slong prec = _start_prec(tol);
    slong max_terms = tol->max_terms > 0 ? tol->max_terms : DEFAULT_MAX_TERMS;
    slong max_prec = tol->max_prec > 0 ? tol->max_prec : DEFAULT_MAX_PREC;
    int status, series = (quantity == CAPMOB_SELF || quantity == CAPMOB_UR
                          || quantity == CAPMOB_UTHETA);
    int fraction = _use_fraction(p, tol, quantity), fell_back = 0;

    info->terms = 0;
    info->method = CAPMOB_METHOD_DIRECT;
    mag_zero(info->tail);
    info->reason[0] = '\0';
    if (quantity < 0 || quantity >= CAPMOB_NUM_QUANTITIES)
    {
        snprintf(info->reason, sizeof(info->reason), "unknown quantity");
        return CAPMOB_ERR_INPUT;
    }
    if (_max_terms_bad(info, tol))
        return CAPMOB_ERR_INPUT;
    status = capmob_point_check(p, quantity, info->reason, sizeof(info->reason));
    if (status != CAPMOB_OK)
        return status;
    if (quantity == CAPMOB_PLANAR_SELF && !p->phys && !p->has_beta && !p->has_betaB)
    {
        snprintf(info->reason, sizeof(info->reason),
                 "planar-self needs 'beta' and/or 'betaB' (or 'beta' with 'EB'), not alpha/alphaB");
        return CAPMOB_ERR_INPUT;
    }

    capmob_params_init(par);
    for (;;)
    {
        capmob_params_set_point(par, p, prec);
        info->prec = prec;
        if ((quantity == CAPMOB_SELF && _no_membrane(p))
            || (quantity == CAPMOB_UTHETA && par->theta_pole))
        {
            /* exact zeros: no membrane resistance (every A_n, B_n vanishes), or
               U_theta at a pole (every dP_n/dtheta vanishes) */
            acb_zero(res);
            status = CAPMOB_OK;
            break;
        }
        info->method = fraction ? CAPMOB_METHOD_FRACTION : CAPMOB_METHOD_DIRECT;
        if (fraction)
        {
            /* auto, and a direct sum of at most 1e5 terms: not worth a
               cluster guard of more than 4 prec + 128 bits (alphaB -> 0 at
               h = 1/5 once cost 4-6 s at 5824 bits against milliseconds) */
            slong gmax = tol->method == CAPMOB_METHOD_AUTO
                && _direct_terms_guess(p, tol, quantity == CAPMOB_SELF ? 2 : 1) <= CAPMOB_FRACTION_CHEAP_DIRECT
                ? 4 * prec + 128 : WORD_MAX;
            status = _capmob_series_fraction_sum_capped(res, &info->terms, quantity, par, p, gmax, prec);
            mag_zero(info->tail);
            if (status != CAPMOB_OK && tol->method == CAPMOB_METHOD_AUTO
                && _direct_terms_guess(p, tol, quantity == CAPMOB_SELF ? 2 : 1) < CAPMOB_FRACTION_FALLBACK)
            {
                fraction = 0;                 /* fall back to the direct sum */
                fell_back = 1;
                continue;
            }
        }
        else if (series)
            status = _capmob_series_pass(res, &info->terms, info->tail, quantity, par, p, tol,
                                         fell_back ? FLINT_MIN(max_terms, CAPMOB_FRACTION_FALLBACK)
                                         : max_terms, prec);
        else if (quantity == CAPMOB_PAIR)
            status = _capmob_pair_pass(res, par, prec);
        else
            status = _capmob_planar_pass(res, p, prec);

        if (status == CAPMOB_OK && capmob_tol_met(res, tol, prec))
            break;
        if (fraction && tol->method == CAPMOB_METHOD_AUTO && prec >= 4 * _start_prec(tol)
            && _direct_terms_guess(p, tol, quantity == CAPMOB_SELF ? 2 : 1) <= CAPMOB_FRACTION_CHEAP_DIRECT)
        {
            /* the closed form still short of the tolerance after two
               doublings while the direct sum is cheap (alphaB -> 0 at
               h = 1/5 once went on to 5824 bits and 5 s): take the direct sum
               from the starting precision */
            fraction = 0;
            prec = _start_prec(tol);
            continue;
        }
        if (status == CAPMOB_ERR_TOLERANCE && !mag_is_finite(info->tail))
        {
            snprintf(info->reason, sizeof(info->reason),
                     "no tail bound could be proved within %ld terms: the general term's "
                     "denominator is not bounded away from zero (docs/tail-bound.md)", (long) max_terms);
            break;
        }
        if (status == CAPMOB_ERR_TOLERANCE && fell_back && max_terms > CAPMOB_FRACTION_FALLBACK)
        {
            snprintf(info->reason, sizeof(info->reason),
                     "method=auto: the closed form could not be certified (poles of the general "
                     "term too close to the summation range) and the direct sum needs more than "
                     "%ld terms; use --method direct to allow up to --max-terms (%ld)",
                     (long) CAPMOB_FRACTION_FALLBACK, (long) max_terms);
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
        if (2 * prec > max_prec || (fraction && status == CAPMOB_DECLINED && prec >= 8 * _start_prec(tol)))
        {
            /* the closed form failing at 8 times the starting precision will
               not be rescued by more: say so (auto has fallen back already
               where the direct sum is affordable) */
            if (status == CAPMOB_DECLINED)
                snprintf(info->reason, sizeof(info->reason),
                         "method=fraction: the poles of the general term could not be isolated, "
                         "or lie on the summation range, at %ld bits (use the direct method)", (long) prec);
            else if (status == CAPMOB_ERR_SINGULAR)
                snprintf(info->reason, sizeof(info->reason),
                         "a per-mode system is singular or too ill-conditioned at %ld bits "
                         "(alpha, alphaB near a resonance of the membrane)", (long) prec);
            else
            {
                snprintf(info->reason, sizeof(info->reason),
                         "tolerance not met at the precision limit of %ld bits "
                         "(rounding errors dominate, or the value is zero and abs_tol is 0)", (long) prec);
                status = CAPMOB_ERR_TOLERANCE;
            }
            break;
        }
        prec *= 2;
    }
    capmob_params_clear(par);
    return status;
}

int
capmob_self(acb_t res, capmob_info_t info, const capmob_point_t p, const capmob_tol_t tol)
{
    return capmob_eval(res, info, CAPMOB_SELF, p, tol);
}

int
capmob_eval_deformation(acb_t ur, acb_t ut, capmob_info_t info, const capmob_point_t p,
                        const capmob_tol_t tol)
{
    static const int q[2] = { CAPMOB_UR, CAPMOB_UTHETA };
    capmob_params_t par;
    acb_struct res[2];
    mag_struct tails[2];
    slong prec = _start_prec(tol);
    slong max_terms = tol->max_terms > 0 ? tol->max_terms : DEFAULT_MAX_TERMS;
    slong max_prec = tol->max_prec > 0 ? tol->max_prec : DEFAULT_MAX_PREC;
    int status;

    info->terms = 0;
    info->method = CAPMOB_METHOD_DIRECT;
    mag_zero(info->tail);
    info->reason[0] = '\0';
    if (_max_terms_bad(info, tol))
        return CAPMOB_ERR_INPUT;
    status = capmob_point_check(p, CAPMOB_UR, info->reason, sizeof(info->reason));
    if (status != CAPMOB_OK)
        return status;
    if (_use_fraction(p, tol, CAPMOB_UR))
    {
        /* the closed form, one quantity at a time (at a pole U_theta is exactly 0) */
        capmob_info_t it;
        if (_at_pole(p))
        {
            acb_zero(ut);
            return capmob_eval(ur, info, CAPMOB_UR, p, tol);
        }
        status = capmob_eval(ur, info, CAPMOB_UR, p, tol);
        if (status != CAPMOB_OK)
            return status;
        capmob_info_init(it);
        status = capmob_eval(ut, it, CAPMOB_UTHETA, p, tol);
        info->terms = FLINT_MAX(info->terms, it->terms);
        info->prec = FLINT_MAX(info->prec, it->prec);
        if (status != CAPMOB_OK)
            snprintf(info->reason, sizeof(info->reason), "%s", it->reason);
        capmob_info_clear(it);
        return status;
    }
    acb_init(res + 0); acb_init(res + 1); mag_init(tails + 0); mag_init(tails + 1);
    capmob_params_init(par);
    for (;;)
    {
        capmob_params_set_point(par, p, prec);
        info->prec = prec;
        status = _capmob_series_pass_multi(res, &info->terms, tails, q, 2, par, p, tol, max_terms, prec);
        mag_max(info->tail, tails + 0, tails + 1);
        if (status == CAPMOB_OK && capmob_tol_met(res + 0, tol, prec) && capmob_tol_met(res + 1, tol, prec))
            break;
        if (status == CAPMOB_ERR_TOLERANCE || 2 * prec > max_prec)
        {
            snprintf(info->reason, sizeof(info->reason), "%s",
                     status == CAPMOB_ERR_TOLERANCE
                     ? "the deformation series cannot meet the tolerance within the term limit"
                     : status == CAPMOB_ERR_SINGULAR ? "a per-mode system is singular or too ill-conditioned"
                     : "tolerance not met at the precision limit (rounding errors dominate)");
            if (status == CAPMOB_OK)
                status = CAPMOB_ERR_TOLERANCE;
            break;
        }
        prec *= 2;
    }
    acb_swap(ur, res + 0);
    acb_swap(ut, res + 1);
    capmob_params_clear(par);
    acb_clear(res + 0); acb_clear(res + 1); mag_clear(tails + 0); mag_clear(tails + 1);
    return status;
}
