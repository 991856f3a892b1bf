/* The tail bound of the time domain (docs/time-domain.md, "The tail").

   For n > N and every tau >= 0, with y = x^2 and the mode polynomials of
   time.h:
     two poles, real, distinct and negative:
       |step_n(tau)|   <= y^n 2 (|p1| + |p0| |q1|/|q0|) / sqrt(D),
       |kernel_n(tau)| <= y^n 2 (|p1| |q1|/|q2| + |p0|) / sqrt(D),
     one pole (no shear): |step_n| <= y^n |p0/q0|, |kernel_n| <= y^n |p0/q1|,
   each polynomial evaluated at n.  For n >= N+1 a polynomial of degree d with
   coefficients c_i lies between n^d (|c_d| - sum_{i<d} |c_i| (N+1)^{i-d}) and
   n^d sum_i |c_i| (N+1)^{i-d}; so each bound is K n^e y^n, and
     sum_{n>N} K n^e y^n <= K (N+1)^e y^{N+1} / (1 - y (1 + 1/(N+1))^{max(e,0)}). */

#include "time/time.h"
#if CAPMOB_FLINT3
#include "flint/arb_poly.h"
#else
#include "arb_poly.h"
#endif

/* upper and lower bounds of |f(n)| / n^deg for all n >= N+1; lo <= 0 when
   the leading term does not dominate (or f = 0) */
static void
_poly_bounds(arb_t up, arb_t lo, const fmpq_poly_t f, slong N, slong prec)
{
    slong d = fmpq_poly_degree(f), i;
    arb_t c, w, inv;
    fmpq_t q;
    arb_zero(up);
    arb_zero(lo);
    if (d < 0)
        return;
    arb_init(c); arb_init(w); arb_init(inv); fmpq_init(q);
    arb_set_si(inv, N + 1);
    arb_inv(inv, inv, prec);
    arb_one(w);                                      /* (N+1)^{i-d} for i = d, d-1, ... */
    for (i = d; i >= 0; i--)
    {
        fmpq_poly_get_coeff_fmpq(q, f, i);
        arb_set_fmpq(c, q, prec);
        arb_abs(c, c);
        arb_mul(c, c, w, prec);
        arb_add(up, up, c, prec);
        if (i == d)
            arb_add(lo, lo, c, prec);
        else
            arb_sub(lo, lo, c, prec);
        arb_mul(w, w, inv, prec);
    }
    arb_clear(c); arb_clear(w); arb_clear(inv); fmpq_clear(q);
}

/* the sign of f(n) for every n >= N+1 (that of its leading coefficient), or
   0 when not proved */
static int
_poly_sign(const fmpq_poly_t f, slong N, slong prec)
{
    arb_t up, lo;
    int s = 0;
    fmpq_t c;
    arb_init(up); arb_init(lo); fmpq_init(c);
    _poly_bounds(up, lo, f, N, prec);
    if (arb_is_positive(lo))
    {
        fmpq_poly_get_coeff_fmpq(c, f, fmpq_poly_degree(f));
        s = fmpq_sgn(c);
    }
    arb_clear(up); arb_clear(lo); fmpq_clear(c);
    return s;
}

int
time_poly_sign_from(const fmpq_poly_t f, slong N, slong prec)
{
    return _poly_sign(f, N, prec);
}

/* acc += K sum_{n>N} n^e y^n, K >= 0 a ball, e = num/2 */
static void
_add_series(arb_t acc, const arb_t K, slong e2, const fmpq_t y, slong N, slong prec)
{
    arb_t t, r, e;
    arb_init(t); arb_init(r); arb_init(e);
    arb_set_si(e, e2);
    arb_mul_2exp_si(e, e, -1);
    arb_set_si(t, N + 1);
    arb_pow(t, t, e, prec);                          /* (N+1)^e */
    arb_set_fmpq(r, y, prec);
    arb_pow_ui(r, r, N + 1, prec);
    arb_mul(t, t, r, prec);
    arb_mul(t, t, K, prec);
    /* ratio of successive terms: y (1 + 1/(N+1))^{max(e,0)} */
    arb_set_si(r, N + 2);
    arb_div_si(r, r, N + 1, prec);
    if (e2 > 0)
        arb_pow(r, r, e, prec);
    else
        arb_one(r);
    arb_set_fmpq(e, y, prec);
    arb_mul(r, r, e, prec);
    arb_sub_ui(r, r, 1, prec);
    arb_neg(r, r);                                   /* 1 - ratio */
    if (arb_is_positive(r))
    {
        arb_div(t, t, r, prec);
        arb_add(acc, acc, t, prec);
    }
    else
        arb_pos_inf(acc);
    arb_clear(t); arb_clear(r); arb_clear(e);
}

/* the degree of a polynomial (0 for the zero polynomial, whose bound is 0) */
static slong
_deg(const fmpq_poly_t f)
{
    return fmpq_poly_degree(f) < 0 ? 0 : fmpq_poly_degree(f);
}

/* two poles: the bounds of the header, each term K n^e */
static void
_tail_two(arb_t acc, const time_modes_t M, int what, slong N, slong prec)
{
    fmpq_poly_t D, t;
    arb_t uD, lD, u2, l2, u1, l1, u0, l0, up1, lp1, up0, lp0, K;
    slong dD;
    fmpq_poly_init(D); fmpq_poly_init(t);
    arb_init(uD); arb_init(lD); arb_init(u2); arb_init(l2); arb_init(u1); arb_init(l1);
    arb_init(u0); arb_init(l0); arb_init(up1); arb_init(lp1); arb_init(up0); arb_init(lp0); arb_init(K);
    fmpq_poly_mul(D, M->q[1], M->q[1]);
    fmpq_poly_mul(t, M->q[2], M->q[0]);
    fmpq_poly_scalar_mul_si(t, t, 4);
    fmpq_poly_sub(D, D, t);
    /* real, distinct, negative poles for every n > N */
    if (_poly_sign(D, N, prec) <= 0 || _poly_sign(M->q[2], N, prec) == 0
        || _poly_sign(M->q[1], N, prec) != _poly_sign(M->q[2], N, prec)
        || _poly_sign(M->q[0], N, prec) != _poly_sign(M->q[2], N, prec))
    {
        arb_pos_inf(acc);
        goto cleanup;
    }
    _poly_bounds(uD, lD, D, N, prec);
    _poly_bounds(u2, l2, M->q[2], N, prec);
    _poly_bounds(u1, l1, M->q[1], N, prec);
    _poly_bounds(u0, l0, M->q[0], N, prec);
    _poly_bounds(up1, lp1, M->p[1], N, prec);
    _poly_bounds(up0, lp0, M->p[0], N, prec);
    dD = _deg(D);
    arb_sqrt(lD, lD, prec);                          /* sqrt(D) >= n^{dD/2} sqrt(lD) */
    if (what == TIME_STEP)
    {
        /* 2|p1|/sqrt(D) + 2|p0||q1|/(|q0| sqrt(D)) */
        arb_mul_2exp_si(K, up1, 1);
        arb_div(K, K, lD, prec);
        _add_series(acc, K, 2 * _deg(M->p[1]) - dD, M->y, N, prec);
        arb_mul(K, up0, u1, prec);
        arb_mul_2exp_si(K, K, 1);
        arb_div(K, K, l0, prec);
        arb_div(K, K, lD, prec);
        _add_series(acc, K, 2 * (_deg(M->p[0]) + _deg(M->q[1]) - _deg(M->q[0])) - dD, M->y, N, prec);
    }
    else
    {
        /* 2|p1||q1|/(|q2| sqrt(D)) + 2|p0|/sqrt(D) */
        arb_mul(K, up1, u1, prec);
        arb_mul_2exp_si(K, K, 1);
        arb_div(K, K, l2, prec);
        arb_div(K, K, lD, prec);
        _add_series(acc, K, 2 * (_deg(M->p[1]) + _deg(M->q[1]) - _deg(M->q[2])) - dD, M->y, N, prec);
        arb_mul_2exp_si(K, up0, 1);
        arb_div(K, K, lD, prec);
        _add_series(acc, K, 2 * _deg(M->p[0]) - dD, M->y, N, prec);
    }
cleanup:
    fmpq_poly_clear(D); fmpq_poly_clear(t);
    arb_clear(uD); arb_clear(lD); arb_clear(u2); arb_clear(l2); arb_clear(u1); arb_clear(l1);
    arb_clear(u0); arb_clear(l0); arb_clear(up1); arb_clear(lp1); arb_clear(up0); arb_clear(lp0); arb_clear(K);
}

/* one pole (q0 = p0 = 0 identically: no shear): Q = q2 s + q1, P = p1 */
static void
_tail_one(arb_t acc, const time_modes_t M, int what, slong N, slong prec)
{
    arb_t up, lo, uq, lq;
    const fmpq_poly_struct *den = what == TIME_STEP ? M->q[1] : M->q[2];
    arb_init(up); arb_init(lo); arb_init(uq); arb_init(lq);
    if (_poly_sign(M->q[2], N, prec) == 0 || _poly_sign(M->q[1], N, prec) != _poly_sign(M->q[2], N, prec))
        arb_pos_inf(acc);
    else
    {
        _poly_bounds(up, lo, M->p[1], N, prec);
        _poly_bounds(uq, lq, den, N, prec);
        arb_div(up, up, lq, prec);
        _add_series(acc, up, 2 * (_deg(M->p[1]) - _deg(den)), M->y, N, prec);
    }
    arb_clear(up); arb_clear(lo); arb_clear(uq); arb_clear(lq);
}

/* the bound for all n > N from the leading terms (or +inf) */
static void
_tail_lead(arb_t acc, const time_modes_t M, int what, slong N, slong prec)
{
    arb_zero(acc);
    if (fmpq_poly_is_zero(M->q[0]) && fmpq_poly_is_zero(M->p[0]))
        _tail_one(acc, M, what, N, prec);
    else
        _tail_two(acc, M, what, N, prec);
}

/* ---- pieces: modes A..B bounded by enclosing the polynomials over [A, B]
   (docs/time-domain.md, "Pieces"), for the range where the leading terms do
   not dominate yet (a tiny E_B: n below about (a0/c0)^{1/2}) */

typedef struct
{
    arb_poly_t f[6];            /* q0, q1, q2, p0, p1, D */
    int one;                    /* one pole: Q = q2 s + q1, P = p1 */
    slong pieces;               /* pieces used, against PIECES_MAX */
}
pieces_t;

#define PIECES_MAX 4000

/* f over [c - r, c + r]: the mean-value form f(c) + f'([c-r, c+r]) [-r, r],
   intersected with Horner's enclosure (both contain the range) */
static void
_range(arb_t res, const arb_poly_t f, const arb_t c, const arb_t ball, slong prec)
{
    arb_t fc, d, h;
    arb_init(fc); arb_init(d); arb_init(h);
    arb_poly_evaluate(fc, f, c, prec);
    arb_poly_evaluate2(h, d, f, ball, prec);
    arb_zero(res);
    mag_set(arb_radref(res), arb_radref(ball));
    arb_mul(d, d, res, prec);                        /* f'(ball) [-r, r] */
    arb_add(res, fc, d, prec);
    if (!arb_intersection(res, res, h, prec))
        arb_set(res, h);                             /* not met: both contain the range */
    arb_clear(fc); arb_clear(d); arb_clear(h);
}

/* the bound F of the theorem over the integers of [A, B] (or +inf when a
   hypothesis is not proved there) */
static void
_piece_F(arb_t F, pieces_t *P, int what, slong A, slong B, slong prec)
{
    arb_t c, ball, v[6], t;
    int k, s2;
    arb_init(c); arb_init(ball); arb_init(t);
    for (k = 0; k < 6; k++)
        arb_init(v[k]);
    arb_set_si(c, A);
    arb_add_si(c, c, B, prec);
    arb_mul_2exp_si(c, c, -1);                       /* (A+B)/2, exact */
    arb_set(ball, c);
    arb_set_si(t, B - A);
    arb_mul_2exp_si(t, t, -1);
    arb_add_error(ball, t);
    for (k = 0; k < 6; k++)
        _range(v[k], P->f[k], c, ball, prec);
    arb_pos_inf(F);
    s2 = arb_is_positive(v[2]) ? 1 : arb_is_negative(v[2]) ? -1 : 0;
    if (P->one)
    {
        /* one pole -q1/q2 < 0: q1, q2 of one sign; |p1/q1| or |p1/q2| */
        if (s2 != 0 && (s2 > 0 ? arb_is_positive(v[1]) : arb_is_negative(v[1])))
        {
            arb_abs(t, v[4]);
            arb_div(F, t, v[what == TIME_STEP ? 1 : 2], prec);
            arb_abs(F, F);
        }
    }
    else if (s2 != 0 && arb_is_positive(v[5]) && (s2 > 0 ? arb_is_positive(v[1]) && arb_is_positive(v[0])
                                                      : arb_is_negative(v[1]) && arb_is_negative(v[0])))
    {
        for (k = 0; k < 5; k++)
            arb_abs(v[k], v[k]);
        arb_sqrt(v[5], v[5], prec);
        if (what == TIME_STEP)
        {
            arb_mul(t, v[3], v[1], prec);            /* |p0||q1|/|q0| */
            arb_div(t, t, v[0], prec);
        }
        else
        {
            arb_mul(t, v[4], v[1], prec);            /* |p1||q1|/|q2| */
            arb_div(t, t, v[2], prec);
        }
        arb_add(F, t, v[what == TIME_STEP ? 4 : 3], prec);
        arb_mul_2exp_si(F, F, 1);
        arb_div(F, F, v[5], prec);
    }
    /* an upper bound only */
    if (arb_is_finite(F))
    {
        arb_get_abs_ubound_arf(arb_midref(t), F, prec);
        arb_set_arf(F, arb_midref(t));
    }
    arb_clear(c); arb_clear(ball); arb_clear(t);
    for (k = 0; k < 6; k++)
        arb_clear(v[k]);
}

/* acc += sum_{n=A}^{B} F y^n, the interval split while F is not proved */
static void
_pieces(arb_t acc, pieces_t *P, int what, const fmpq_t y, slong A, slong B, slong prec)
{
    arb_t F, g, yy;
    if (!arb_is_finite(acc))
        return;
    if (++P->pieces > PIECES_MAX)
    {
        arb_pos_inf(acc);
        return;
    }
    arb_init(F); arb_init(g); arb_init(yy);
    _piece_F(F, P, what, A, B, prec);
    if (!arb_is_finite(F) && B > A)
    {
        slong m = A + (B - A) / 2;
        _pieces(acc, P, what, y, A, m, prec);
        _pieces(acc, P, what, y, m + 1, B, prec);
    }
    else if (!arb_is_finite(F))
        arb_pos_inf(acc);
    else
    {
        /* sum_{n=A}^{B} y^n <= y^A / (1 - y) */
        arb_set_fmpq(yy, y, prec);
        arb_pow_ui(g, yy, A, prec);
        arb_sub_ui(yy, yy, 1, prec);
        arb_neg(yy, yy);
        arb_div(g, g, yy, prec);
        arb_mul(g, g, F, prec);
        arb_add(acc, acc, g, prec);
    }
    arb_clear(F); arb_clear(g); arb_clear(yy);
}

/* the modes N+1..N2 by pieces and the rest by the leading terms, with N2 the
   first N 2^k + ... at which those dominate */
static void
_tail_pieces(arb_t acc, const time_modes_t M, int what, slong N, slong prec)
{
    pieces_t P;
    fmpq_poly_t D, t;
    slong N2 = N;
    int k;
    arb_t lead;
    arb_init(lead);
    for (k = 0; k < 40; k++)
    {
        N2 = 2 * N2 + 1;
        if (N2 > CAPMOB_MAX_TERMS_LIMIT)
            break;
        _tail_lead(lead, M, what, N2, prec);
        if (arb_is_finite(lead))
            break;
    }
    /* where the leading terms dominate soon, summing on to there is cheaper
       than the pieces: the caller raises N instead */
    if (!arb_is_finite(lead) || N2 <= 8 * N + 64)
    {
        arb_pos_inf(acc);
        arb_clear(lead);
        return;
    }
    fmpq_poly_init(D); fmpq_poly_init(t);
    P.one = fmpq_poly_is_zero(M->q[0]) && fmpq_poly_is_zero(M->p[0]);
    P.pieces = 0;
    fmpq_poly_mul(D, M->q[1], M->q[1]);
    fmpq_poly_mul(t, M->q[2], M->q[0]);
    fmpq_poly_scalar_mul_si(t, t, 4);
    fmpq_poly_sub(D, D, t);
    for (k = 0; k < 6; k++)
        arb_poly_init(P.f[k]);
    arb_poly_set_fmpq_poly(P.f[0], M->q[0], prec);
    arb_poly_set_fmpq_poly(P.f[1], M->q[1], prec);
    arb_poly_set_fmpq_poly(P.f[2], M->q[2], prec);
    arb_poly_set_fmpq_poly(P.f[3], M->p[0], prec);
    arb_poly_set_fmpq_poly(P.f[4], M->p[1], prec);
    arb_poly_set_fmpq_poly(P.f[5], D, prec);
    arb_zero(acc);
    _pieces(acc, &P, what, M->y, N + 1, N2, prec);
    arb_add(acc, acc, lead, prec);
    for (k = 0; k < 6; k++)
        arb_poly_clear(P.f[k]);
    fmpq_poly_clear(D); fmpq_poly_clear(t);
    arb_clear(lead);
}

void
time_tail_bound(mag_t bound, const time_modes_t M, int what, slong N, slong prec)
{
    arb_t acc;
    arb_init(acc);
    if (N < 1)
        arb_pos_inf(acc);
    else
    {
        _tail_lead(acc, M, what, N, prec);
        if (!arb_is_finite(acc))
            _tail_pieces(acc, M, what, N, prec);
    }
    arb_get_mag(bound, acc);
    if (!arb_is_finite(acc))
        mag_inf(bound);
    arb_clear(acc);
}
