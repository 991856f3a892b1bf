/* Certified peak frequencies of Im dmu/mu0 (the paper's Fig. 3).

   With u = 1/beta, alpha = ca u and alphaB = cb u (ca = -8ih/(1+C),
   cb = -12i EB h^3/(1+C)), and the fast term's real coefficients W, d
   (src/series/self_term.c), every term of the self series is a rational function of
   u of degree two over two:
       g_n(u) = K_n (N1 u + N2 u^2) / (D0 + D1 u + D2 u^2),  K_n = -nu x^{2n}/(2n-1),
   N1 = W1 ca + W2 cb, N2 = W3 ca^2 + W4 ca cb, D0 = d0, D1 = d1 ca + d2 cb,
   D2 = d3 ca^2 + d4 ca cb.  Its Taylor coefficients at a ball u come from a
   power-series division.  The tail is bounded on a complex disk of radius rho
   around the ball (the tail bound holds for complex alpha, alphaB), and
   Cauchy's estimate |tail^(k)/k!| <= T/rho^k bounds its derivatives.

   Maxima of Im f(beta) are maxima of Im f(u) (u = 1/beta is monotone): zeros
   of h(u) = Im f'(u) with Im f''(u) < 0.  A bracket with a certified sign
   change of h on which Im f'' < 0 holds everywhere contains exactly one
   maximum; bisection narrows it (docs/peaks.md). */

#include <math.h>
#include <stdio.h>
#include "acb_poly.h"
#include "eval/eval.h"

typedef struct
{
    capmob_point_t p;
    capmob_params_t par;
    acb_t ca, cb;
    slong N, prec;
}
peak_ctx_t;

/* f[0..len-1]: Taylor coefficients of dmu/mu0 in u at the real ball u */
static void
_series_u(acb_ptr f, slong len, peak_ctx_t *c, const arb_t u)
{
    slong n, k, prec = c->prec;
    arb_struct W[4], d[5];
    acb_ptr num, den, g;
    acb_t t, n1, n2, d1, d2, ca2, cacb;
    arb_t xn, K;
    mag_t T, r, rk;
    capmob_series_tail_t tail;

    for (k = 0; k < 4; k++) arb_init(W + k);
    for (k = 0; k < 5; k++) arb_init(d + k);
    num = _acb_vec_init(3); den = _acb_vec_init(3); g = _acb_vec_init(len);
    acb_init(t); acb_init(n1); acb_init(n2); acb_init(d1); acb_init(d2);
    acb_init(ca2); acb_init(cacb); arb_init(xn); arb_init(K);
    mag_init(T); mag_init(r); mag_init(rk);

    acb_sqr(ca2, c->ca, prec);
    acb_mul(cacb, c->ca, c->cb, prec);
    _acb_vec_zero(f, len);
    arb_one(xn);
    for (n = 1; n <= c->N; n++)
    {
        arb_mul(xn, xn, c->par->x, prec);
        _capmob_self_term_coeffs(W, d, n, c->par, prec);
        acb_mul_arb(n1, c->ca, W + 0, prec);
        acb_mul_arb(t, c->cb, W + 1, prec);
        acb_add(n1, n1, t, prec);
        acb_mul_arb(n2, ca2, W + 2, prec);
        acb_mul_arb(t, cacb, W + 3, prec);
        acb_add(n2, n2, t, prec);
        acb_mul_arb(d1, c->ca, d + 1, prec);
        acb_mul_arb(t, c->cb, d + 2, prec);
        acb_add(d1, d1, t, prec);
        acb_mul_arb(d2, ca2, d + 3, prec);
        acb_mul_arb(t, cacb, d + 4, prec);
        acb_add(d2, d2, t, prec);
        /* N(u + e) = [N1 u + N2 u^2, N1 + 2 N2 u, N2], D likewise */
        acb_mul_arb(num + 0, n2, u, prec);
        acb_add(num + 0, num + 0, n1, prec);
        acb_mul_arb(num + 0, num + 0, u, prec);
        acb_mul_arb(num + 1, n2, u, prec);
        acb_mul_2exp_si(num + 1, num + 1, 1);
        acb_add(num + 1, num + 1, n1, prec);
        acb_set(num + 2, n2);
        acb_mul_arb(den + 0, d2, u, prec);
        acb_add(den + 0, den + 0, d1, prec);
        acb_mul_arb(den + 0, den + 0, u, prec);
        acb_add_arb(den + 0, den + 0, d + 0, prec);
        acb_mul_arb(den + 1, d2, u, prec);
        acb_mul_2exp_si(den + 1, den + 1, 1);
        acb_add(den + 1, den + 1, d1, prec);
        acb_set(den + 2, d2);
        _acb_poly_div_series(g, num, FLINT_MIN(3, len), den, 3, len, prec);
        arb_sqr(K, xn, prec);
        arb_mul_si(K, K, -n, prec);           /* -n(n+1): no word product */
        arb_mul_si(K, K, n + 1, prec);
        arb_div_si(K, K, 2 * n - 1, prec);
        _acb_vec_scalar_mul_arb(g, g, len, K, prec);
        _acb_vec_add(f, f, g, len, prec);
    }
    arb_mul_ui(K, c->par->b, 3, prec);
    arb_mul_2exp_si(K, K, -2);
    _acb_vec_scalar_mul_arb(f, f, len, K, prec);

    /* the tail on the disk of radius rho = mid(u)/8 around the ball */
    arb_get_mag(r, u);
    mag_mul_2exp_si(r, r, -3);
    acb_zero(t);
    arb_set(acb_realref(t), u);
    arb_add_error_mag(acb_realref(t), r);
    arb_add_error_mag(acb_imagref(t), r);      /* contains every disk */
    acb_mul(c->par->alpha, c->ca, t, prec);
    acb_mul(c->par->alphaB, c->cb, t, prec);
    _capmob_self_tail_init(tail, c->par, prec);
    _capmob_series_tail_eval(T, tail, c->N);
    _capmob_series_tail_clear(tail);
    arb_get_mag_lower(r, u);
    mag_mul_2exp_si(r, r, -3);                /* a lower bound of rho */
    mag_one(rk);
    for (k = 0; k < len; k++)
    {
        mag_t e;
        mag_init(e);
        mag_div(e, T, rk);
        acb_add_error_mag(f + k, e);
        mag_mul_lower(rk, rk, r);
        mag_clear(e);
    }

    for (k = 0; k < 4; k++) arb_clear(W + k);
    for (k = 0; k < 5; k++) arb_clear(d + k);
    _acb_vec_clear(num, 3); _acb_vec_clear(den, 3); _acb_vec_clear(g, len);
    acb_clear(t); acb_clear(n1); acb_clear(n2); acb_clear(d1); acb_clear(d2);
    acb_clear(ca2); acb_clear(cacb); arb_clear(xn); arb_clear(K);
    mag_clear(T); mag_clear(r); mag_clear(rk);
}

/* sign of Im f^(k)(u) over the ball u: 1, -1, or 0 when undecided */
static int
_sign(peak_ctx_t *c, const arb_t u, slong k, arb_t val)
{
    acb_ptr f = _acb_vec_init(k + 1);
    int s;
    _series_u(f, k + 1, c, u);
    s = arb_is_positive(acb_imagref(f + k)) ? 1 : arb_is_negative(acb_imagref(f + k)) ? -1 : 0;
    if (val != NULL)
        arb_set(val, acb_imagref(f + 0));
    _acb_vec_clear(f, k + 1);
    return s;
}

int
capmob_self_peaks(capmob_peak_t *peaks, slong *npeaks, slong maxpeaks, const capmob_point_t p,
                  const fmpq_t beta_min, const fmpq_t beta_max, slong digits)
{
    peak_ctx_t c;
    fmpq_t q, eps;
    double lmin = log10(fmpq_get_d(beta_min)), lmax = log10(fmpq_get_d(beta_max));
    slong k, M;
    arb_t ua, ub, um, v;
    int sa = 0, sb, status = CAPMOB_OK;

    *npeaks = 0;
    /* a scan of 12 points per decade over at most 600 decades, and at most
       10^4 digits: checked before anything is cast to an integer */
    if (!(lmin > -300 && lmax < 300 && lmin < lmax) || digits < 1 || digits > 10000)
        return CAPMOB_ERR_INPUT;
    M = (slong) ceil((lmax - lmin) * 12) + 1;
    capmob_point_init(c.p);
    capmob_point_set(c.p, p);
    capmob_params_init(c.par);
    acb_init(c.ca); acb_init(c.cb);
    fmpq_init(q); fmpq_init(eps);
    arb_init(ua); arb_init(ub); arb_init(um); arb_init(v);
    c.prec = (slong) (digits * 3.33) + 64;

    /* alpha = ca u, alphaB = cb u, from beta = 1/u */
    fmpq_one(q);
    capmob_point_set_beta(c.p, q);            /* beta = 1: alpha = ca */
    if (p->has_EB)
        capmob_point_set_beta_EB(c.p, q, p->EB);
    else
        fmpq_zero(c.p->alphaB_re), fmpq_zero(c.p->alphaB_im);
    capmob_params_set_point(c.par, c.p, c.prec);
    acb_set(c.ca, c.par->alpha);
    acb_set(c.cb, c.par->alphaB);
    /* terms: the proved tail at beta = 1 below b 10^-(digits+8) */
    fmpq_set_si(eps, 1, 10);
    {
        fmpz_t t;
        fmpz_init(t);
        fmpz_ui_pow_ui(t, 10, digits + 7);
        fmpq_div_fmpz(eps, eps, t);
        fmpz_clear(t);
    }
    fmpq_mul(eps, eps, p->b);
    c.N = capmob_terms_bound(c.p, eps, c.prec);
    if (c.N < 0)
    {
        status = CAPMOB_ERR_TOLERANCE;
        goto done;
    }
    c.N = c.N + c.N / 5 + 10;

    /* scan beta from beta_max down (u up), looking for sign changes of Im f'(u) */
    for (k = 0; k < M && *npeaks < maxpeaks; k++)
    {
        double lb = lmax - (lmax - lmin) * k / (M - 1);
        arb_set_d(ub, pow(10, -lb));          /* u = 1/beta; any point will do for a scan */
        sb = _sign(&c, ub, 1, NULL);
        if (k > 0 && sa == 1 && sb == -1)
        {
            /* Im f' goes from + to - as u grows: a maximum in u, hence in beta */
            arb_t lo, hi;
            int iter;
            arb_init(lo); arb_init(hi);
            arb_set(lo, ua);
            arb_set(hi, ub);
            for (iter = 0; iter < 400; iter++)
            {
                arb_union(um, lo, hi, c.prec);
                if (_sign(&c, um, 2, NULL) == -1)
                {
                    /* Im f'' < 0 on the whole bracket: unique; narrow it */
                    arb_t w;
                    arb_init(w);
                    arb_sub(w, hi, lo, c.prec);
                    arb_div(w, w, hi, c.prec);
                    if (arf_cmpabs_2exp_si(arb_midref(w), (slong) (-digits * 3.33) - 4) < 0)
                    {
                        arb_clear(w);
                        break;
                    }
                    arb_clear(w);
                }
                arb_add(um, lo, hi, c.prec);
                arb_mul_2exp_si(um, um, -1);
                arf_set(arb_midref(v), arb_midref(um));
                mag_zero(arb_radref(v));      /* an exact midpoint */
                sb = _sign(&c, v, 1, NULL);
                if (sb == 1)
                    arb_set(lo, v);
                else if (sb == -1)
                    arb_set(hi, v);
                else
                    break;                    /* h undecided at the midpoint: as far as it goes */
            }
            arb_union(um, lo, hi, c.prec);
            if (_sign(&c, um, 2, v) == -1)
            {
                capmob_peak_t *pk = peaks + *npeaks;
                arb_init(pk->beta); arb_init(pk->im);
                arb_inv(pk->beta, um, c.prec);
                arb_set(pk->im, v);
                (*npeaks)++;
            }
            arb_clear(lo); arb_clear(hi);
            sb = _sign(&c, ub, 1, NULL);
        }
        arb_set(ua, ub);
        sa = sb;
    }

done:
    capmob_point_clear(c.p);
    capmob_params_clear(c.par);
    acb_clear(c.ca); acb_clear(c.cb);
    fmpq_clear(q); fmpq_clear(eps);
    arb_clear(ua); arb_clear(ub); arb_clear(um); arb_clear(v);
    return status;
}
