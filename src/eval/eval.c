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

/* the bits the tolerance asks for, from the fraction itself (a double is 0
   below 1e-308: 1000 digits had started at 77 bits and doubled 6-8 times) */
static slong
_start_prec(const capmob_tol_t tol)
{
    slong bits = 53;
    if (tol->start_prec > 0)
        return tol->start_prec;
    if (fmpq_sgn(tol->rel_tol) > 0 && fmpq_cmp_ui(tol->rel_tol, 1) < 0)
        bits = (slong) ceil(-_capmob_fmpq_log2(tol->rel_tol));
    return FLINT_MAX(64, bits + 24);
}

/* U_r and U_theta lose a few dozen bits more than self (the Lamb
   coefficients, the Legendre sums): their first pass at the tolerance's
   bits + 24 always failed and was redone at twice the precision (issue 17;
   h = 1/5 at 100 digits needs 368 bits where 357 were tried, h = 1/50 384).
   40 bits more make the first pass the last in these cases. */
#define UR_GUARD 40

/* ln(1/rel_tol), at least ln(100) (a loose or absent relative tolerance) */
static double
_log_inv_eps(const capmob_tol_t tol)
{
    double l = fmpq_sgn(tol->rel_tol) > 0 ? -_capmob_fmpq_log2(tol->rel_tol) * 0.69314718055994531 : 0;
    return l > 4.6051701859880914 ? l : 4.6051701859880914;
}

/* The direct sum's term count, roughly: terms decay like x^{jn}, j = 2 for
   self, 1 for the deformation. */
static double
_direct_terms_guess(const capmob_point_t p, const capmob_tol_t tol, int j)
{
    double h = fmpq_get_d(p->h);
    return _log_inv_eps(tol) / (j * log1p(h));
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

/* |alpha| (finite, nonzero) beyond 1e16 or below 1e-16, exactly */
static int
_shear_extreme(const capmob_point_t p)
{
    fmpq_t m, t;
    int r;
    if (p->alpha_inf || (fmpq_is_zero(p->alpha_re) && fmpq_is_zero(p->alpha_im)))
        return 0;
    fmpq_init(m); fmpq_init(t);
    fmpq_mul(m, p->alpha_re, p->alpha_re);
    fmpq_mul(t, p->alpha_im, p->alpha_im);
    fmpq_add(m, m, t);                         /* |alpha|^2 against 1e32 and 1e-32 */
    fmpz_ui_pow_ui(fmpq_numref(t), 10, 32);
    fmpz_one(fmpq_denref(t));
    r = fmpq_cmp(m, t) > 0;
    fmpq_inv(t, t);
    r |= fmpq_cmp(m, t) < 0;
    fmpq_clear(m); fmpq_clear(t);
    return r;
}

/* The direct terms past which auto takes the closed form for ur and
   utheta, at this tolerance: CAPMOB_FRACTION_THRESHOLD up to about 30
   digits, then growing like (bits/100)^0.7, because the closed form's cost
   grows faster with the precision than a term's (their terms are the
   general solve's, not self's exact ones). */
static double
_fraction_threshold(const capmob_tol_t tol)
{
    double bits = (double) _start_prec(tol);
    return CAPMOB_FRACTION_THRESHOLD * (bits > 100 ? pow(bits / 100, 0.7) : 1.0);
}

/* Past 100 digits (357 bits) the closed form of U_r and U_theta off the
   poles grows faster with the precision than (bits/100)^0.7 says, and its
   cost turns irregular, while their exact direct terms grow slowly (about
   1.5, 1.9, 3.7 and 15 us at 164, 397, 1061 and 3386 bits): measured on
   2026-12-24 (docs/report.md, "Choosing the method"), the direct sum was
   the cheaper at every point tried at 300 and 1000 digits, at
   h = 0.05 .. 0.01 (300 digits, h = 0.01, 71,669 terms: 0.20 s against
   0.66 s; 1000 digits, h = 0.02, 117,455 terms: 1.4 s against 6.4 s, and
   more than 100 s with bending, where auto then spent 14 s before falling
   back).  So beyond 357 bits the threshold grows by (bits/357)^0.7 more,
   (bits/357)^1.4 in all: about 74,000 terms at 300 digits and 390,000 at
   1000, where the direct sum costs at most about 0.3 s and 6 s. */
static double
_deformation_high_factor(const capmob_tol_t tol)
{
    double bits = (double) _start_prec(tol);
    return bits > 357 ? pow(bits / 357, 0.7) : 1.0;
}

/* The predicted costs of self at p bits, in microseconds of the
   development machine (only their ratio matters): one exact direct term,
   and the closed form.  Fitted to warm medians (docs/report.md, "Choosing
   the method") at b = 1/30, 1/100, 1/300, h = 2b, beta = 1, 30 to 3000
   digits: a term costs about 1.2 us at 124 bits, 1.5 at 357, 1.7 at 1021,
   4.8 at 3346 and 18 at 9990 (the rounded products of a few p-bit
   numbers), the closed form 2.2-3.4 ms, 4.8-14 ms, 20-27 ms, 0.26-0.32 s and
   3.4-4.2 s (a few Lerch transcendents, whose own sums grow with p). */
static double
_self_direct_term_cost(double p)
{
    return 1.1 + 1.0e-3 * p + 0.7e-7 * p * p;
}

static double
_self_fraction_cost(double p)
{
    return 2000 + 3000 * pow(p / 357, 2.1);
}

/* auto for self: the direct sum when it is predicted at least twice as
   cheap as the closed form.  The factor 2: the closed form's radius sits at
   the working precision, the direct sum's at the tolerance (a switch to the
   direct sum near the break-even had widened golden radii up to 1e5 times
   for a gain below 2), and the prediction is good to about that near the
   break-even.  The switch is then at about 950 terms at 30 digits (the
   former fixed threshold was 1000), 1,700 at 100, 6,700 at 300, 32,000 at
   1000, 91,000 at 3000 and 183,000 at 10,000 digits, where the threshold of
   (bits/100)^0.7 thousand terms had taken the closed form at b = 1/10 (more
   than 24 s, then refused at the precision limit, against 6.5 s). */
static int
_self_fraction_cheaper(const capmob_point_t p, const capmob_tol_t tol)
{
    double bits = (double) _start_prec(tol);
    return 2 * _direct_terms_guess(p, tol, 2) * _self_direct_term_cost(bits) > _self_fraction_cost(bits);
}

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
    /* |alpha| past 1e16 or below 1e-16: the direct sum's tail bound needs n
       past the general term's poles (10 s and more at 1e20), the closed form
       costs the same at every alpha */
    if (_shear_extreme(p))
        return 1;
    /* at theta = 0, pi the closed form is geometric sums and pays off five
       times sooner; elsewhere it integrates once per pole.  A U_r or U_theta
       term from exact integers costs 1.5 us at 30 digits and 1.8 us at 100,
       the closed form 8 and 30 ms at the median and 20 and 110 ms at the
       worst near the plane (docs/report.md, "Choosing the method"): seven times
       the threshold, about 8,100 terms at 30 digits and 17,000 at 100, where
       the direct sum costs at most about the closed form's mean and never its
       tail (five times had taken the closed form at a 16,500-term sum, 108 ms
       against 33) */
    if (quantity == CAPMOB_SELF)
        return _self_fraction_cheaper(p, tol);
    if (_at_pole(p))
        return _direct_terms_guess(p, tol, j) > _fraction_threshold(tol) / 5;
    return _direct_terms_guess(p, tol, j) > 7 * _fraction_threshold(tol) * _deformation_high_factor(tol);
}

static int
_no_membrane(const capmob_point_t p)
{
    return !(p->alpha_inf || p->alphaB_inf || !fmpq_is_zero(p->alpha_re) || !fmpq_is_zero(p->alpha_im)
             || !fmpq_is_zero(p->alphaB_re) || !fmpq_is_zero(p->alphaB_im));
}

/* A direct sum whose term count is predictably past max_terms is refused
   before it starts, with the estimate: twice the guess (the terms' n^k
   growth only adds to it), so that a sum that might fit is still tried.
   b = 1e-8 with --method direct had summed 5e7 terms for minutes, then
   failed. */
static int
_direct_out_of_reach(capmob_info_t info, const capmob_point_t p, const capmob_tol_t tol, int j, slong max_terms)
{
    double guess = _direct_terms_guess(p, tol, j);
    if (!(guess > 2.0 * (double) max_terms))
        return 0;
    snprintf(info->reason, sizeof(info->reason),
             "the direct sum needs about %.2g terms at this tolerance (h = %g), more than max_terms %ld: "
             "use --method fraction (or auto, the closed form), or raise --max-terms", guess,
             fmpq_get_d(p->h), (long) max_terms);
    return 1;
}

/* The state of one adaptive evaluation. */
typedef struct
{
    int quantity, j;            /* j: terms decay like x^{jn} */
    int series, fraction, fell_back;
    slong prec, start_prec, max_terms, max_prec;
    slong loss;                 /* the closed form's last loss, prec - accuracy (-1: none yet) */
}
eval_state_t;

/* a time-domain quantity (docs/time-domain.md): real, its own sum */
static int
_eval_time(acb_t res, capmob_info_t info, int quantity, const capmob_point_t p, const capmob_tol_t tol)
{
    capmob_time_point_t t;
    int status;
    capmob_time_point_init(t);
    capmob_time_point_set_point(t, p);
    acb_zero(res);
    status = capmob_time_eval(acb_realref(res), info, CAPMOB_TIME_OF(quantity), t, tol);
    capmob_time_point_clear(t);
    return status;
}

/* the inputs refused before anything is computed */
static int
_eval_check(capmob_info_t info, int quantity, const capmob_point_t p, const capmob_tol_t tol)
{
    if (quantity < 0 || quantity >= CAPMOB_NUM_QUANTITIES)
        return snprintf(info->reason, sizeof(info->reason), "unknown quantity"), CAPMOB_ERR_INPUT;
    if (_max_terms_bad(info, tol))
        return CAPMOB_ERR_INPUT;
    if (capmob_point_check(p, quantity, info->reason, sizeof(info->reason)) != CAPMOB_OK)
        return CAPMOB_ERR_INPUT;
    if (quantity == CAPMOB_PLANAR_SELF && !p->phys && !p->has_beta && !p->has_betaB)
        return snprintf(info->reason, sizeof(info->reason),
                        "planar-self needs 'beta' and/or 'betaB' (or 'beta' with 'EB'), not alpha/alphaB"),
               CAPMOB_ERR_INPUT;
    return CAPMOB_OK;
}

/* The closed form at E->prec.  In auto, and where a direct sum of at most
   1e5 terms is the alternative, a cluster guard above 4 prec + 128 bits is
   not worth it (alphaB -> 0 at h = 1/5 once cost 4-6 s at 5824 bits against
   milliseconds); a failure falls back to the direct sum where that is
   affordable (*retry: the same precision again, by the direct sum). */
static int
_eval_fraction(acb_t res, capmob_info_t info, eval_state_t *E, const capmob_params_t par,
               const capmob_point_t p, const capmob_tol_t tol, int *retry)
{
    double direct = _direct_terms_guess(p, tol, E->j);
    slong gmax = tol->method == CAPMOB_METHOD_AUTO && direct <= CAPMOB_FRACTION_CHEAP_DIRECT
        ? 4 * E->prec + 128 : WORD_MAX;
    int status = _capmob_series_fraction_sum_capped(res, &info->terms, E->quantity, par, p, gmax, E->prec);
    mag_zero(info->tail);
    if (status != CAPMOB_OK && tol->method == CAPMOB_METHOD_AUTO && direct < CAPMOB_FRACTION_FALLBACK
        && !_shear_extreme(p))
    {
        E->fraction = 0;                      /* fall back to the direct sum */
        E->fell_back = 1;
        *retry = 1;
    }
    return status;
}

/* one pass at E->prec by the method in E; *retry when it handed over to
   another method at the same precision */
static int
_eval_pass(acb_t res, capmob_info_t info, eval_state_t *E, const capmob_params_t par,
           const capmob_point_t p, const capmob_tol_t tol, int *retry)
{
    *retry = 0;
    info->method = E->fraction ? CAPMOB_METHOD_FRACTION : CAPMOB_METHOD_DIRECT;
    if (E->fraction)
        return _eval_fraction(res, info, E, par, p, tol, retry);
    if (E->series)
        return _capmob_series_pass(res, &info->terms, info->tail, E->quantity, par, p, tol,
                                   E->fell_back ? FLINT_MIN(E->max_terms, CAPMOB_FRACTION_FALLBACK)
                                   : E->max_terms, E->prec);
    if (E->quantity == CAPMOB_PAIR)
        return _capmob_pair_pass(res, par, E->prec);
    return _capmob_planar_pass(res, p, E->prec);
}

/* After a pass that did not meet the tolerance: 1 to go on (E->prec and the
   method set for the next pass), 0 to stop with the reason in info and the
   final status in *status. */
/* The next precision after a pass whose radius missed the threshold: the
   bits it missed by, plus 32, when the pass gave a finite value (rounding
   dominates: the radius shrinks like 2^-prec), between 1.25 and 2 times the
   precision; else twice.  A doubling made ur at 100 digits cost 2-3 times
   what 40 bits more did (issue 17). */
static slong
_next_prec(slong prec, const acb_t res, const capmob_tol_t tol, int status)
{
    mag_t thr, r;
    double miss;
    slong next = 2 * prec;
    if (status != CAPMOB_OK || res == NULL || !acb_is_finite(res))
        return next;
    mag_init(thr); mag_init(r);
    _capmob_tol_threshold(thr, res, tol, prec);
    mag_max(r, arb_radref(acb_realref(res)), arb_radref(acb_imagref(res)));
    if (!mag_is_zero(thr) && mag_is_finite(r) && !mag_is_zero(r))
    {
        miss = mag_get_d_log2_approx(r) - mag_get_d_log2_approx(thr);
        if (miss > 0 && miss < prec)
            next = FLINT_MAX(prec + prec / 4, prec + (slong) miss + 32);
    }
    mag_clear(thr); mag_clear(r);
    return FLINT_MIN(next, 2 * prec);
}

/* whether the closed form's passes are predicted to stay short: its loss
   (prec - accuracy) at this pass did not shrink from the last pass's, and a
   doubling with that loss still misses the relative tolerance.  Records the
   loss.  (From one pass alone it cannot be told: alphaB -> 0 lost 331 of
   131 bits and kept 20 digits at 524, the loss shrinking as the poles
   resolved.) */
static int
_fraction_stays_short(eval_state_t *E, const acb_t res, const capmob_tol_t tol)
{
    slong acc = res == NULL ? -WORD_MAX / 4 : FLINT_MAX(acb_rel_accuracy_bits(res), -WORD_MAX / 4);
    slong loss = E->prec - acc, last = E->loss;
    E->loss = loss;
    if (last < 0 || loss < last - 16 || !(fmpq_sgn(tol->rel_tol) > 0))
        return 0;
    return (double) (2 * E->prec - loss) < -_capmob_fmpq_log2(tol->rel_tol);
}

static int
_eval_next(eval_state_t *E, int *status, capmob_info_t info, const capmob_point_t p, const capmob_tol_t tol,
           const acb_t res)
{
    if (E->fraction && tol->method == CAPMOB_METHOD_AUTO
        && (_fraction_stays_short(E, res, tol) || E->prec >= 4 * E->start_prec)
        && _direct_terms_guess(p, tol, E->j) <= CAPMOB_FRACTION_CHEAP_DIRECT && !_shear_extreme(p))
    {
        /* the closed form still short of the tolerance after two doublings,
           or predicted to stay short (its loss not shrinking), while the direct
           sum is cheap (alphaB -> 0 at h = 1/5 once went on to 5824 bits
           and 5 s; bending-only self at b = 3.35e-3, betaB = 932, 100
           digits lost 1,659 bits at 357 and at 714, and its pass at 1428
           took most of 0.2 s against a 7 ms direct sum): take the direct
           sum from the starting precision */
        E->fraction = 0;
        E->prec = E->start_prec;
        return 1;
    }
    if (*status == CAPMOB_ERR_TOLERANCE && !mag_is_finite(info->tail))
        return snprintf(info->reason, sizeof(info->reason),
                        "no tail bound could be proved within %ld terms: the general term's "
                        "denominator is not bounded away from zero (docs/tail-bound.md)", (long) E->max_terms), 0;
    if (*status == CAPMOB_ERR_TOLERANCE && E->fell_back && E->max_terms > CAPMOB_FRACTION_FALLBACK)
        return snprintf(info->reason, sizeof(info->reason),
                        "method=auto: the closed form could not be certified (poles of the general "
                        "term too close to the summation range) and the direct sum needs more than "
                        "%ld terms; use --method direct to allow up to --max-terms (%ld)",
                        (long) CAPMOB_FRACTION_FALLBACK, (long) E->max_terms), 0;
    if (*status == CAPMOB_ERR_TOLERANCE)
        return snprintf(info->reason, sizeof(info->reason),
                        "the series needs more than %ld terms (max_terms) for this tolerance: "
                        "xi = 1/(1+h) is too close to 1 (h = %g); loosen the tolerance or raise --max-terms",
                        (long) E->max_terms, fmpq_get_d(p->h)), 0;
    if (E->prec >= E->max_prec || (E->fraction && *status == CAPMOB_DECLINED && E->prec >= 8 * E->start_prec))
    {
        /* the closed form failing at 8 times the starting precision will not
           be rescued by more: say so (auto has fallen back already where the
           direct sum is affordable) */
        if (*status == CAPMOB_DECLINED)
            snprintf(info->reason, sizeof(info->reason),
                     "method=fraction: the poles of the general term could not be isolated, "
                     "or lie on the summation range, at %ld bits (use the direct method)", (long) E->prec);
        else if (*status == CAPMOB_ERR_SINGULAR)
            snprintf(info->reason, sizeof(info->reason),
                     "a per-mode system is singular or too ill-conditioned at %ld bits "
                     "(alpha, alphaB near a resonance of the membrane)", (long) E->prec);
        else
        {
            snprintf(info->reason, sizeof(info->reason),
                     "tolerance not met at the precision limit of %ld bits "
                     "(rounding errors dominate, or the value is zero and abs_tol is 0)", (long) E->prec);
            *status = CAPMOB_ERR_TOLERANCE;
        }
        return 0;
    }
    /* the last pass at max_prec itself: 10,000 digits start at 33,243
       bits and need a few hundred more, where a doubling is past the limit */
    E->prec = FLINT_MIN(_next_prec(E->prec, res, tol, *status), E->max_prec);
    return 1;
}

int
capmob_eval(acb_t res, capmob_info_t info, int quantity, const capmob_point_t p,
            const capmob_tol_t tol)
{
    capmob_params_t par;
    eval_state_t E;
    int status, retry;

    info->terms = 0;
    info->method = CAPMOB_METHOD_DIRECT;
    mag_zero(info->tail);
    info->reason[0] = '\0';
    if ((status = _eval_check(info, quantity, p, tol)) != CAPMOB_OK)
        return status;
    if (CAPMOB_IS_TIME(quantity))
        return _eval_time(res, info, quantity, p, tol);
    E.quantity = quantity;
    E.j = quantity == CAPMOB_SELF ? 2 : 1;
    E.series = quantity == CAPMOB_SELF || quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA;
    E.fraction = _use_fraction(p, tol, quantity);
    E.fell_back = 0;
    E.loss = -1;
    E.prec = E.start_prec = _start_prec(tol) + (quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA ? UR_GUARD : 0);
    E.max_terms = tol->max_terms > 0 ? tol->max_terms : DEFAULT_MAX_TERMS;
    E.max_prec = capmob_tol_max_prec(tol);
    if (E.series && !E.fraction && _direct_out_of_reach(info, p, tol, E.j, E.max_terms))
        return CAPMOB_ERR_TOLERANCE;

    capmob_params_init(par);
    for (;;)
    {
        capmob_params_set_point(par, p, E.prec);
        info->prec = E.prec;
        if ((quantity == CAPMOB_SELF && _no_membrane(p)) || (quantity == CAPMOB_UTHETA && par->theta_pole))
        {
            /* exact zeros: no membrane resistance (every A_n, B_n vanishes), or
               U_theta at a pole (every dP_n/dtheta vanishes) */
            acb_zero(res);
            status = CAPMOB_OK;
            break;
        }
        status = _eval_pass(res, info, &E, par, p, tol, &retry);
        if (retry)
            continue;
        if ((status == CAPMOB_OK && capmob_tol_met(res, tol, E.prec)) || !_eval_next(&E, &status, info, p, tol, res))
            break;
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
    slong prec = _start_prec(tol) + UR_GUARD;
    slong max_terms = tol->max_terms > 0 ? tol->max_terms : DEFAULT_MAX_TERMS;
    slong max_prec = capmob_tol_max_prec(tol);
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
    if (_direct_out_of_reach(info, p, tol, 1, max_terms))
        return CAPMOB_ERR_TOLERANCE;          /* as in capmob_eval */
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
        if (status == CAPMOB_ERR_TOLERANCE || prec >= max_prec)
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
        prec = FLINT_MAX(_next_prec(prec, res + 0, tol, status), _next_prec(prec, res + 1, tol, status));
        prec = FLINT_MIN(prec, max_prec);
    }
    acb_swap(ur, res + 0);
    acb_swap(ut, res + 1);
    capmob_params_clear(par);
    acb_clear(res + 0); acb_clear(res + 1); mag_clear(tails + 0); mag_clear(tails + 1);
    return status;
}
