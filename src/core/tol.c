/* Tolerances, and what an evaluation reports about itself. */

#include <math.h>
#include "core/core.h"

void
capmob_tol_init(capmob_tol_t tol)
{
    fmpq_init(tol->rel_tol);
    fmpq_init(tol->abs_tol);
    tol->max_terms = 0;
    tol->max_prec = 0;
    tol->start_prec = 0;
    tol->method = CAPMOB_METHOD_AUTO;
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

#define TOL_DEFAULT_MAX_PREC 65536

slong
capmob_tol_max_prec(const capmob_tol_t tol)
{
    double bits = 0;
    if (tol->max_prec > 0)
        return tol->max_prec;
    if (fmpq_sgn(tol->rel_tol) > 0 && fmpq_cmp_ui(tol->rel_tol, 1) < 0)
        bits = -_capmob_fmpq_log2(tol->rel_tol);
    /* a tolerance past 2^-2^60 is not representable as a precision anyway */
    if (!(bits < 1e15))
        bits = 1e15;
    return FLINT_MAX(TOL_DEFAULT_MAX_PREC, 4 * (slong) ceil(bits));
}

void
capmob_info_init(capmob_info_t info)
{
    info->terms = 0;
    info->method = CAPMOB_METHOD_DIRECT;
    info->prec = 0;
    mag_init(info->tail);
    info->reason[0] = '\0';
}

void
capmob_info_clear(capmob_info_t info)
{
    mag_clear(info->tail);
}

void
_capmob_tol_threshold(mag_t thr, const acb_t res, const capmob_tol_t tol, slong prec)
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
    _capmob_tol_threshold(thr, res, tol, prec);
    ok = acb_is_finite(res)
        && mag_cmp(arb_radref(acb_realref(res)), thr) <= 0
        && mag_cmp(arb_radref(acb_imagref(res)), thr) <= 0;
    mag_clear(thr);
    return ok;
}
