/* A proved bound on the tail of the self-mobility series.

   For n >= 1 the general term is g_n = n^2 x^{2n} G(n) with G = NUM/DEN a
   rational function of n (tools/derive_series.py, src/self_tail_table.c).
   With t = 1/n and d = deg DEN >= deg NUM,
       G(n) = revN(t) / revD(t),  revP(t) = t^d P(1/t),
   two polynomials in t.  The tail over n >= N+1 is cut into pieces
   [na, nb] (nb may be infinite); on each piece t lies in [1/nb, 1/na], and a
   Taylor form around the midpoint bounds |revN| from above and |revD| from
   below.  With T(na) >= sum_{n>=na} n^2 y^n (y = x^2):
       |sum_{n>N} g_n| <= sum_pieces sup_piece |G| * T(na).
   A piece whose denominator cannot be bounded away from zero is split.  The
   derivation and the splitting rules are in docs/tail-bound.md. */

#include "capmob_internal.h"

#define PIECE_BUDGET 4000
#define NA_LIMIT (UWORD(1) << 50)

/* sum_{n>=na} n^2 y^n = y^na [na^2/(1-y) + 2 na y/(1-y)^2 + y(1+y)/(1-y)^3],
   exactly, for 0 <= y < 1 (expand (na+k)^2 and sum the three series in k). */
void
_capmob_sum_n2_geom_bound(mag_t res, const arb_t y, ulong na, slong prec)
{
    arb_t u, s, t, a;
    arb_init(u); arb_init(s); arb_init(t); arb_init(a);

    arb_sub_ui(u, y, 1, prec);
    arb_neg(u, u);                            /* u = 1 - y */
    if (!arb_is_positive(u) || arb_is_negative(y))
        mag_inf(res);
    else
    {
        arb_set_ui(a, na);
        arb_sqr(s, a, prec);
        arb_div(s, s, u, prec);               /* na^2/(1-y) */
        arb_mul(t, a, y, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_div(t, t, u, prec);
        arb_div(t, t, u, prec);
        arb_add(s, s, t, prec);               /* + 2 na y/(1-y)^2 */
        arb_add_ui(t, y, 1, prec);
        arb_mul(t, t, y, prec);
        arb_div(t, t, u, prec);
        arb_div(t, t, u, prec);
        arb_div(t, t, u, prec);
        arb_add(s, s, t, prec);               /* + y(1+y)/(1-y)^3 */
        arb_pow_ui(t, y, na, prec);
        arb_mul(s, s, t, prec);
        arb_get_mag(res, s);
    }
    arb_clear(u); arb_clear(s); arb_clear(t); arb_clear(a);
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
_capmob_self_tail_init(capmob_self_tail_t tail, const capmob_params_t par, slong prec)
{
    acb_poly_t num, den;
    int top_a, top_b;
    slong d;
    arb_t b34;

    acb_poly_init(num); acb_poly_init(den); arb_init(b34);
    acb_poly_init(tail->revN); acb_poly_init(tail->revD);
    mag_init(tail->c); arb_init(tail->y);
    arb_set(tail->y, par->y);

    top_a = _capmob_table_degree_alpha(capmob_self_tail_den, capmob_self_tail_den_len);
    top_b = _capmob_table_degree_alphaB(capmob_self_tail_den, capmob_self_tail_den_len);
    /* the limits need the numerator no higher in alpha (alphaB) than the denominator */
    if (_capmob_table_degree_alpha(capmob_self_tail_num, capmob_self_tail_num_len) > top_a
        || _capmob_table_degree_alphaB(capmob_self_tail_num, capmob_self_tail_num_len) > top_b)
        flint_abort();
    _capmob_table_poly(num, capmob_self_tail_num, capmob_self_tail_num_len, par, top_a, top_b, prec);
    _capmob_table_poly(den, capmob_self_tail_den, capmob_self_tail_den_len, par, top_a, top_b, prec);

    d = acb_poly_degree(den);
    if (acb_poly_is_zero(num))
        tail->kind = 0;                       /* G = 0 exactly: no membrane, no tail */
    else if (d < 0 || acb_poly_degree(num) > d)
        tail->kind = 2;                       /* no bound of this form */
    else
    {
        tail->kind = 1;
        _reverse(tail->revN, num, d);
        _reverse(tail->revD, den, d);
    }
    /* the constant 3b/4 */
    arb_mul_ui(b34, par->b, 3, prec);
    arb_mul_2exp_si(b34, b34, -2);
    arb_get_mag(tail->c, b34);
    tail->prec = prec;

    acb_poly_clear(num); acb_poly_clear(den); arb_clear(b34);
}

void
_capmob_self_tail_clear(capmob_self_tail_t tail)
{
    acb_poly_clear(tail->revN); acb_poly_clear(tail->revD);
    mag_clear(tail->c); arb_clear(tail->y);
}

void
_capmob_self_tail_eval(mag_t bound, const capmob_self_tail_t tail, slong N)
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
            _capmob_sum_n2_geom_bound(T, tail->y, na, prec);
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
    capmob_self_tail_t tail;
    _capmob_self_tail_init(tail, par, prec);
    _capmob_self_tail_eval(bound, tail, N);
    _capmob_self_tail_clear(tail);
}

void
_capmob_self_reduced_term_table(acb_t G, slong n, const capmob_params_t par, slong prec)
{
    acb_poly_t num, den;
    acb_t nn, dd, z;
    int top_a = _capmob_table_degree_alpha(capmob_self_tail_den, capmob_self_tail_den_len);
    int top_b = _capmob_table_degree_alphaB(capmob_self_tail_den, capmob_self_tail_den_len);

    acb_poly_init(num); acb_poly_init(den); acb_init(nn); acb_init(dd); acb_init(z);
    _capmob_table_poly(num, capmob_self_tail_num, capmob_self_tail_num_len, par, top_a, top_b, prec);
    _capmob_table_poly(den, capmob_self_tail_den, capmob_self_tail_den_len, par, top_a, top_b, prec);
    acb_set_si(z, n);
    acb_poly_evaluate(nn, num, z, prec);
    acb_poly_evaluate(dd, den, z, prec);
    acb_div(G, nn, dd, prec);
    acb_poly_clear(num); acb_poly_clear(den); acb_clear(nn); acb_clear(dd); acb_clear(z);
}
