/* Term counts: the paper's asymptotic estimate (appendix seriesEstimation)
   beside the number of terms capmob's proved tail bound needs, and the number
   the series really needs, for an absolute truncation error eps.

   The estimate: E(N) = (3b/8) |-N^2 x^4 + (2N^2+2N-1) x^2 - (N+1)^2|/(1-x^2) x^{2N+6}
   and N_est is the least N with E(N) < eps.  E(N) is an approximation of the
   tail, not a bound; N_bound is the least N with T_N <= eps for the proved
   bound T_N of docs/tail-bound.md, N_true the least N with
   |dmu/mu0 - S_N| <= eps, certified with a reference value at a tighter
   tolerance (S_N the partial sums of capmob's regrouped series). */

#include <math.h>
#include "eval/eval.h"

/* E(N) < eps, decided in ball arithmetic; 1, 0, or -1 when undecided */
static int
_estimate_below(slong N, const arb_t b, const arb_t x, const arb_t eps, slong prec)
{
    arb_t y, t, u, E;
    int r;
    arb_init(y); arb_init(t); arb_init(u); arb_init(E);
    arb_sqr(y, x, prec);
    /* -N^2 x^4 + (2N^2 + 2N - 1) x^2 - (N+1)^2, with N^2 in ball arithmetic
       (N reaches 10^9 and more near the planar limit) */
    arb_set_si(E, N);
    arb_sqr(E, E, prec);                                   /* N^2 */
    arb_sqr(t, y, prec);
    arb_mul(t, t, E, prec);
    arb_neg(t, t);                                         /* -N^2 x^4 */
    arb_mul_2exp_si(u, E, 1);
    arb_add_si(u, u, 2 * N - 1, prec);
    arb_mul(u, u, y, prec);
    arb_add(t, t, u, prec);
    arb_set_si(u, N + 1);
    arb_sqr(u, u, prec);
    arb_sub(t, t, u, prec);
    arb_abs(t, t);
    arb_sub_ui(u, y, 1, prec);
    arb_neg(u, u);
    arb_div(t, t, u, prec);
    arb_pow_ui(u, x, 2 * N + 6, prec);
    arb_mul(t, t, u, prec);
    arb_mul(E, t, b, prec);
    arb_mul_ui(E, E, 3, prec);
    arb_mul_2exp_si(E, E, -3);
    r = arb_lt(E, eps) ? 1 : arb_ge(E, eps) ? 0 : -1;
    arb_clear(y); arb_clear(t); arb_clear(u); arb_clear(E);
    return r;
}

slong
capmob_terms_estimate(const capmob_point_t p, const fmpq_t eps)
{
    arb_t b, x, e;
    fmpq_t q;
    slong N, lo, hi, prec = 128;
    arb_init(b); arb_init(x); arb_init(e); fmpq_init(q);
    for (;;)
    {
        int r = 1, undecided = 0;
        arb_set_fmpq(b, p->b, prec);
        fmpq_add_si(q, p->h, 1);
        fmpq_inv(q, q);
        arb_set_fmpq(x, q, prec);
        arb_set_fmpq(e, eps, prec);
        /* E(N) ~ N^2 y^N rises up to N ~ 2/ln(1/y) and falls after: scan small N
           when that peak is early, otherwise start at the peak; then double and
           bisect on the falling side */
        double ly = -2 * log(fmpq_get_d(q));   /* ln(1/y) */
        /* h below ~1e-12 puts the peak past the search range (and 2/ly
           past what a cast to slong may take): start at the range's end */
        slong peak = 2 / ly < (double) (WORD(1) << 39) ? (slong) (2 / ly) + 2 : WORD(1) << 39;
        if (peak <= 32)
        {
            for (N = 1; N <= 64; N++)
                if ((r = _estimate_below(N, b, x, e, prec)) != 0)
                    break;
            if (r == 1)
                break;
            if (r < 0)
                undecided = 1;
        }
        if (!undecided)
        {
            lo = peak <= 32 ? 64 : peak;
            hi = 2 * lo;
            /* hi stays at most 2^41; N^2 is formed in balls (_estimate_below) */
            while (hi < (WORD(1) << 40) && (r = _estimate_below(hi, b, x, e, prec)) == 0)
                lo = hi, hi *= 2;
            if (r < 0)
                undecided = 1;
            while (!undecided && hi - lo > 1)
            {
                slong mid = lo + (hi - lo) / 2;
                r = _estimate_below(mid, b, x, e, prec);
                if (r < 0)
                    undecided = 1;
                else if (r == 1)
                    hi = mid;
                else
                    lo = mid;
            }
            N = hi;
            if (!undecided)
                break;
        }
        prec *= 2;                            /* undecided: a tie at this precision */
    }
    arb_clear(b); arb_clear(x); arb_clear(e); fmpq_clear(q);
    return N;
}

slong
capmob_terms_bound(const capmob_point_t p, const fmpq_t eps, slong prec)
{
    capmob_params_t par;
    capmob_series_tail_t tail;
    mag_t T, e;
    arb_t t;
    slong lo = 0, hi = 1, N = -1;

    capmob_params_init(par); mag_init(T); mag_init(e); arb_init(t);
    capmob_params_set_point(par, p, prec);
    _capmob_self_tail_init(tail, par, prec);
    arb_set_fmpq(t, eps, prec);
    arb_get_mag_lower(e, t);
    /* T_N decreases with N: double, then bisect for the least N with T_N <= eps */
    for (;;)
    {
        _capmob_series_tail_eval(T, tail, hi);
        if (mag_cmp(T, e) <= 0)
            break;
        lo = hi;
        hi *= 2;
        if (hi > (WORD(1) << 40))
            goto done;
    }
    while (hi - lo > 1)
    {
        slong mid = lo + (hi - lo) / 2;
        _capmob_series_tail_eval(T, tail, mid);
        if (mag_cmp(T, e) <= 0)
            hi = mid;
        else
            lo = mid;
    }
    N = hi;
done:
    _capmob_series_tail_clear(tail);
    capmob_params_clear(par); mag_clear(T); mag_clear(e); arb_clear(t);
    return N;
}

slong
capmob_terms_true(const capmob_point_t p, const fmpq_t eps, slong max_terms)
{
    capmob_tol_t tol;
    capmob_info_t info;
    capmob_params_t par;
    acb_t z, s, g, d;
    arb_t xn, c, e;
    mag_t m, elow;
    slong n, N = -1, prec;

    capmob_tol_init(tol); capmob_info_init(info); capmob_params_init(par);
    acb_init(z); acb_init(s); acb_init(g); acb_init(d);
    arb_init(xn); arb_init(c); arb_init(e); mag_init(m); mag_init(elow);
    /* the reference value, to far better than eps */
    fmpq_div_2exp(tol->abs_tol, eps, 20);    /* radius <= eps/2^20 */
    fmpq_set_si(tol->rel_tol, 1, 1);
    fmpq_div_2exp(tol->rel_tol, tol->rel_tol, 200);
    if (capmob_eval(z, info, CAPMOB_SELF, p, tol) != CAPMOB_OK)
        goto done;
    prec = FLINT_MAX(info->prec, 128);
    capmob_params_set_point(par, p, prec);
    arb_mul_ui(c, par->b, 3, prec);
    arb_mul_2exp_si(c, c, -2);
    arb_set_fmpq(e, eps, prec);
    arb_get_mag_lower(elow, e);
    arb_one(xn);
    for (n = 1; n <= max_terms; n++)
    {
        arb_mul(xn, xn, par->x, prec);
        if (_capmob_self_term(g, n, par, xn, prec) != CAPMOB_OK)
            break;
        acb_add(s, s, g, prec);
        acb_mul_arb(d, s, c, prec);
        acb_sub(d, z, d, prec);
        acb_get_mag(m, d);                    /* >= |dmu/mu0 - S_n| */
        if (mag_cmp(m, elow) <= 0)
        {
            N = n;
            break;
        }
    }
done:
    capmob_tol_clear(tol); capmob_info_clear(info); capmob_params_clear(par);
    acb_clear(z); acb_clear(s); acb_clear(g); acb_clear(d);
    arb_clear(xn); arb_clear(c); arb_clear(e); mag_clear(m); mag_clear(elow);
    return N;
}
