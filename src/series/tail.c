/* A proved bound on the tail of a series capmob sums.

   For n >= 1 the general term is bounded by |F(n)| x^{jn} w_n, with F = NUM/DEN
   a rational function of n from a generated table (tools/derive_series.py,
   src/series/tables.c), w_n = 1 or |dP_n/dtheta| <= sqrt(n(n+1)) < n + 1/2.
   Write F(n) = n^k G(n), G = NUM/(n^k DEN) bounded; with t = 1/n and
   d = deg(n^k DEN) >= deg NUM,
       G(n) = revN(t) / revD(t),  revP(t) = t^d P(1/t),
   two polynomials in t.  The tail over n >= N+1 is cut into pieces
   [na, nb] (nb may be infinite); on each piece t lies in [1/nb, 1/na], and a
   Taylor form around the midpoint bounds |revN| from above and |revD| from
   below.  With T(na) = sum_{n>=na} n^K z^n (z = x^j, K = k or k+1, summed in
   closed form):
       |sum_{n>N} term_n| <= sum_pieces sup_piece |G| * T(na) (* (1 + 1/(2na))).
   A piece whose denominator cannot be bounded away from zero is split.  The
   derivation and the splitting rules are in docs/tail-bound.md. */

#include "series/series.h"

#define PIECE_BUDGET 4000
/* piece ends stay below 2^50, so 4 na (the next piece) and 2 na (the weight)
   are far inside a ulong: the only products of n in this file */
#define NA_LIMIT (UWORD(1) << 50)

/* sum_{n>=na} n^K z^n = z^na sum_{i<=K} binom(K,i) na^{K-i} S_i(z), exactly, for
   0 <= z < 1 and K <= 4, with S_i(z) = sum_{m>=0} m^i z^m:
   S_0 = 1/(1-z), S_1 = z/(1-z)^2, S_2 = z(1+z)/(1-z)^3, S_3 = z(1+4z+z^2)/(1-z)^4,
   S_4 = z(1+11z+11z^2+z^3)/(1-z)^5 (write n = na + m and expand). */
void
_capmob_sum_nk_geom(arb_t res, const arb_t z, const arb_t one_minus_z, ulong na, int K, slong prec)
{
    static const int eul[5][4] = { {1, 0, 0, 0}, {1, 0, 0, 0}, {1, 1, 0, 0},
                                   {1, 4, 1, 0}, {1, 11, 11, 1} };
    static const int binom[5][5] = { {1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1} };
    arb_t s, t, e, a;
    int i, m;

    if (K < 0 || K > 4)
        flint_abort();
    {
        /* |z| < 1 */
        arb_t w;
        int ok;
        arb_init(w);
        arb_add_ui(w, z, 1, prec);
        ok = arb_is_positive(one_minus_z) && arb_is_positive(w);
        arb_clear(w);
        if (!ok)
        {
            arb_indeterminate(res);
            return;
        }
    }
    arb_init(s); arb_init(t); arb_init(e); arb_init(a);
    arb_set_ui(a, na);
    for (i = 0; i <= K; i++)
    {
        /* S_i = (z^{[i>0]} * eulerian_i(z)) / (1-z)^{i+1} */
        arb_zero(e);
        for (m = 3; m >= 0; m--)
        {
            arb_mul(e, e, z, prec);
            arb_add_si(e, e, eul[i][m], prec);
        }
        if (i > 0)
            arb_mul(e, e, z, prec);
        arb_pow_ui(t, one_minus_z, i + 1, prec);
        arb_div(e, e, t, prec);
        arb_pow_ui(t, a, K - i, prec);
        arb_mul(e, e, t, prec);
        arb_mul_si(e, e, binom[K][i], prec);
        arb_add(s, s, e, prec);
    }
    arb_pow_ui(t, z, na, prec);
    arb_mul(res, s, t, prec);
    arb_clear(s); arb_clear(t); arb_clear(e); arb_clear(a);
}

void
_capmob_sum_nk_geom_bound(mag_t res, const arb_t z, ulong na, int K, slong prec)
{
    arb_t u, s;
    if (!arb_is_nonnegative(z))
    {
        mag_inf(res);                         /* a bound for 0 <= z < 1 only */
        return;
    }
    arb_init(u); arb_init(s);
    arb_sub_ui(u, z, 1, prec);
    arb_neg(u, u);                            /* u = 1 - z */
    _capmob_sum_nk_geom(s, z, u, na, K, prec);
    if (arb_is_finite(s))
        arb_get_mag(res, s);
    else
        mag_inf(res);
    arb_clear(u); arb_clear(s);
}

/* Upper bound of |P(t)| over |t - m| <= r from the Taylor coefficients e of
   P at m:  sum_k |e_k| r^k.  With lower != 0, instead a lower bound of |P|:
   |e_0| - sum_{k>=1} |e_k| r^k (zero when that is not positive). */
static void
_taylor_bound(mag_t res, const acb_poly_t e, const mag_t r, int lower)
{
    slong k, len = acb_poly_length(e);
    mag_t rk, s, a;
    mag_init(rk); mag_init(s); mag_init(a);
    mag_zero(s);
    for (k = lower ? 1 : 0; k < len; k++)
    {
        if (k == 0)
            mag_one(rk);
        else
            mag_pow_ui(rk, r, k);
        acb_get_mag(a, e->coeffs + k);
        mag_addmul(s, a, rk);
    }
    if (lower)
    {
        if (len == 0)
            mag_zero(res);
        else
        {
            acb_get_mag_lower(a, e->coeffs + 0);
            mag_sub_lower(res, a, s);
        }
    }
    else
        mag_set(res, s);
    mag_clear(rk); mag_clear(s); mag_clear(a);
}

/* sup |revN/revD| over t in [1/nb, 1/na] (nb = 0: t in [0, 1/na]); +inf when
   the denominator is not bounded away from zero there. */
static void
_piece_sup(mag_t res, const acb_poly_t revN, const acb_poly_t revD,
           ulong na, ulong nb, slong prec)
{
    arb_t lo, hi;
    acb_t m;
    mag_t r, up, low;
    acb_poly_t e;

    arb_init(lo); arb_init(hi); acb_init(m); mag_init(r); mag_init(up);
    mag_init(low); acb_poly_init(e);

    arb_one(hi);
    arb_div_ui(hi, hi, na, prec);
    if (nb == 0)
        arb_zero(lo);
    else
    {
        arb_one(lo);
        arb_div_ui(lo, lo, nb, prec);
    }
    arb_union(hi, hi, lo, prec);              /* a ball containing [1/nb, 1/na] */
    arf_set(arb_midref(acb_realref(m)), arb_midref(hi));   /* exact centre */
    mag_set(r, arb_radref(hi));

    acb_poly_taylor_shift(e, revD, m, prec);
    _taylor_bound(low, e, r, 1);
    if (mag_is_zero(low))
        mag_inf(res);
    else
    {
        acb_poly_taylor_shift(e, revN, m, prec);
        _taylor_bound(up, e, r, 0);
        mag_div(res, up, low);
    }

    arb_clear(lo); arb_clear(hi); acb_clear(m); mag_clear(r); mag_clear(up);
    mag_clear(low); acb_poly_clear(e);
}

/* t^d P(1/t) for d >= deg P */
static void
_reverse(acb_poly_t res, const acb_poly_t P, slong d)
{
    slong i;
    acb_poly_zero(res);
    for (i = 0; i < acb_poly_length(P); i++)
        acb_poly_set_coeff_acb(res, d - i, P->coeffs + i);
}

void
_capmob_series_tail_init(capmob_series_tail_t tail, const capmob_series_table_t *tab,
                         int weight_sqrt_nu, const mag_t prefactor,
                         const capmob_params_t par, slong prec)
{
    acb_poly_t num, den;
    int top_a, top_b;

    acb_poly_init(num); acb_poly_init(den);
    top_a = _capmob_table_degree_alpha(tab->den, tab->den_len);
    top_b = _capmob_table_degree_alphaB(tab->den, tab->den_len);
    /* the limits need the numerator no higher in alpha (alphaB) than the denominator */
    if (_capmob_table_degree_alpha(tab->num, tab->num_len) > top_a
        || _capmob_table_degree_alphaB(tab->num, tab->num_len) > top_b)
        flint_abort();
    _capmob_table_poly(num, tab->num, tab->num_len, par, top_a, top_b, prec);
    _capmob_table_poly(den, tab->den, tab->den_len, par, top_a, top_b, prec);
    _capmob_series_tail_init_polys(tail, tab, weight_sqrt_nu, prefactor, par, num, den, prec);
    acb_poly_clear(num); acb_poly_clear(den);
}

void
_capmob_series_tail_init_polys(capmob_series_tail_t tail, const capmob_series_table_t *tab,
                               int weight_sqrt_nu, const mag_t prefactor, const capmob_params_t par,
                               const acb_poly_t num, const acb_poly_t den0, slong prec)
{
    acb_poly_t den;
    slong d;

    acb_poly_init(den);
    acb_poly_init(tail->revN); acb_poly_init(tail->revD);
    mag_init(tail->c); arb_init(tail->z);
    arb_pow_ui(tail->z, par->x, tab->j, prec);
    acb_poly_shift_left(den, den0, tab->k);   /* G = NUM / (n^k DEN) */

    d = acb_poly_degree(den);
    if (acb_poly_is_zero(num))
        tail->kind = 0;                       /* F = 0 exactly: no membrane, no tail */
    else if (d < 0 || acb_poly_degree(num) > d)
        tail->kind = 2;                       /* no bound of this form */
    else
    {
        tail->kind = 1;
        _reverse(tail->revN, num, d);
        _reverse(tail->revD, den, d);
    }
    tail->K = tab->k + (weight_sqrt_nu ? 1 : 0);
    tail->weight_sqrt_nu = weight_sqrt_nu;
    mag_set(tail->c, prefactor);
    tail->prec = prec;

    acb_poly_clear(den);
}

void
_capmob_series_tail_clear(capmob_series_tail_t tail)
{
    acb_poly_clear(tail->revN); acb_poly_clear(tail->revD);
    mag_clear(tail->c); arb_clear(tail->z);
}

void
_capmob_series_tail_eval(mag_t bound, const capmob_series_tail_t tail, slong N)
{
    ulong stack_a[64], stack_b[64];
    slong sp = 0, pieces = 0, prec = tail->prec;
    mag_t sup, T;

    mag_zero(bound);
    if (tail->kind == 0)
        return;
    if (tail->kind == 2 || N < 1)
    {
        mag_inf(bound);
        return;
    }
    mag_init(sup); mag_init(T);

    stack_a[sp] = N + 1; stack_b[sp] = 0; sp++;
    while (sp > 0)
    {
        ulong na, nb;
        sp--;
        na = stack_a[sp]; nb = stack_b[sp];
        if (++pieces > PIECE_BUDGET || na > NA_LIMIT)
        {
            mag_inf(bound);
            break;
        }
        _piece_sup(sup, tail->revN, tail->revD, na, nb, prec);
        if (mag_is_finite(sup))
        {
            _capmob_sum_nk_geom_bound(T, tail->z, na, tail->K, prec);
            if (tail->weight_sqrt_nu)
            {
                /* sqrt(n(n+1)) < n + 1/2 <= n (1 + 1/(2 na)) on the piece */
                mag_t w;
                mag_init(w);
                mag_set_ui(w, 1);
                mag_div_ui(w, w, 2 * na);
                mag_add_ui(w, w, 1);
                mag_mul(T, T, w);
                mag_clear(w);
            }
            mag_addmul(bound, sup, T);
            continue;
        }
        if (sp + 2 > 64 || (nb != 0 && na == nb))
        {
            mag_inf(bound);                   /* a mode where DEN may vanish */
            break;
        }
        if (nb == 0)
        {
            /* [na, inf) -> [na, 4na-1] and [4na, inf) */
            stack_a[sp] = 4 * na; stack_b[sp] = 0; sp++;
            stack_a[sp] = na; stack_b[sp] = 4 * na - 1; sp++;
        }
        else
        {
            ulong mid = na + (nb - na) / 2;
            stack_a[sp] = mid + 1; stack_b[sp] = nb; sp++;
            stack_a[sp] = na; stack_b[sp] = mid; sp++;
        }
    }
    mag_mul(bound, bound, tail->c);
    mag_clear(sup); mag_clear(T);
}

void
capmob_self_tail_bound(mag_t bound, const capmob_params_t par, slong N, slong prec)
{
    capmob_series_tail_t tail;
    _capmob_self_tail_init(tail, par, prec);
    _capmob_series_tail_eval(bound, tail, N);
    _capmob_series_tail_clear(tail);
}

void
_capmob_self_tail_init(capmob_series_tail_t tail, const capmob_params_t par, slong prec)
{
    arb_t b34;
    mag_t c;
    arb_init(b34); mag_init(c);
    arb_mul_ui(b34, par->b, 3, prec);
    arb_mul_2exp_si(b34, b34, -2);
    arb_get_mag(c, b34);                      /* the constant 3b/4 */
    _capmob_series_tail_init(tail, &capmob_table_self, 0, c, par, prec);
    arb_clear(b34); mag_clear(c);
}

void
_capmob_series_reduced_term_table(acb_t F, const capmob_series_table_t *tab, slong n,
                                  const capmob_params_t par, slong prec)
{
    acb_poly_t num, den;
    acb_t nn, dd, z;
    int top_a = _capmob_table_degree_alpha(tab->den, tab->den_len);
    int top_b = _capmob_table_degree_alphaB(tab->den, tab->den_len);

    acb_poly_init(num); acb_poly_init(den); acb_init(nn); acb_init(dd); acb_init(z);
    _capmob_table_poly(num, tab->num, tab->num_len, par, top_a, top_b, prec);
    _capmob_table_poly(den, tab->den, tab->den_len, par, top_a, top_b, prec);
    acb_set_si(z, n);
    acb_poly_evaluate(nn, num, z, prec);
    acb_poly_evaluate(dd, den, z, prec);
    acb_div(F, nn, dd, prec);
    acb_poly_clear(num); acb_poly_clear(den); acb_clear(nn); acb_clear(dd); acb_clear(z);
}

/* With real parameters every term is real (the per-mode systems are real),
   so the tail enlarges the real part only and the imaginary part stays an
   exact zero. */
void
_capmob_add_tail(acb_t z, const capmob_params_t par, const mag_t tail)
{
    if (par->is_real)
    {
        arb_add_error_mag(acb_realref(z), tail);
        arb_zero(acb_imagref(z));
    }
    else
        acb_add_error_mag(z, tail);
}
