/* The series quantities summed to a tolerance at one working precision:
   self (dmu/mu0), ur (U_r(theta)) and utheta (U_theta(theta)).

   A pass sums terms until the proved tail bound (src/series/tail.c) is at
   most 1/8 of the allowed radius, and reports whether the term limit stopped
   it.  The precision loop around it is in src/eval/eval.c. */

#include <math.h>
#include "arb_hypgeom.h"
#include "series/series.h"

/* The state of the Legendre recurrences at cos(theta) = t: P_{n-1}, P_n and
   P'_{n-1}, P'_n (derivatives in t).

   In ball arithmetic the three-term recurrence suffers the wrapping effect:
   the radius grows by up to lambda = |t| + sqrt(1 + t^2) <= 1 + sqrt 2 per
   step although P_n stays bounded by 1.  So the recurrence runs
   CAPMOB_LEGENDRE_GUARD bits above the working precision and is re-anchored with
   Arb's arb_hypgeom_legendre_p_ui, which computes P_n and P'_n with rigorous
   error bounds directly, once P's radius passes 2^-(prec + 24) or P''s
   passes (n + 1) 2^-(prec + 22), and has grown 2^40 times since the last
   anchor (docs/deformation.md): so the guard is used up, or a radius that
   came with t (a cos(theta) at the working precision) has grown as much as
   the former fixed 32 steps let it.  An anchor costs some 200 steps at
   n ~ 5000 (45 us at 461 bits against 0.22 us a step): with t to the guard's
   precision there are about 80 steps between anchors at lambda = 1 +
   sqrt 2, more elsewhere (the former 64 bits and 32 steps spent three
   quarters of a 100-digit U_theta sum on the anchors; a guard of 192 or
   256 bits was 10 % faster there but made self's later evaluations in the
   same process 10-15 % slower, docs/deformation.md).  The radius never
   affects soundness, only how much of the guard is left. */
#define LEGENDRE_MIN_RUN 8       /* an anchor wider than the threshold: not every step */

void
_capmob_legendre_init(capmob_legendre_t *L, const arb_t t)
{
    arb_init(L->t);
    arb_set(L->t, t);
    arb_init(L->Pm); arb_init(L->P); arb_init(L->dPm); arb_init(L->dP);
    arb_one(L->Pm);                           /* P_0 = 1, P_1 = t */
    arb_set(L->P, t);
    arb_zero(L->dPm);                         /* P'_0 = 0, P'_1 = 1 */
    arb_one(L->dP);
    L->last = 1;
    mag_init(L->rP); mag_init(L->rdP);
    mag_set(L->rP, arb_radref(t));
    mag_zero(L->rdP);
}

void
_capmob_legendre_clear(capmob_legendre_t *L)
{
    arb_clear(L->t);
    arb_clear(L->Pm); arb_clear(L->P); arb_clear(L->dPm); arb_clear(L->dP);
    mag_clear(L->rP); mag_clear(L->rdP);
}

/* whether the radius r has used up the guard (r > 2^e) and grown 2^40
   times since the anchor's r0 */
static int
_legendre_wide_one(const mag_t r, const mag_t r0, ulong c, slong e)
{
    mag_t m;
    int wide;
    mag_init(m);
    mag_set_ui_2exp_si(m, c, e);
    wide = mag_cmp(r, m) > 0;
    mag_mul_2exp_si(m, r0, 40);
    wide = wide && mag_cmp(r, m) > 0;
    mag_clear(m);
    return wide;
}

/* whether P_n or P'_n (in L->P, L->dP) is due for an anchor, at prec */
static int
_legendre_wide(const capmob_legendre_t *L, slong n, slong prec)
{
    return _legendre_wide_one(arb_radref(L->P), L->rP, 1, -(prec + 24))
           || _legendre_wide_one(arb_radref(L->dP), L->rdP, (ulong) n + 1, -(prec + 22));
}

/* (P_n, P'_n) from Arb, then (P_{n-1}, P'_{n-1}) by
   P_{n-1} = t P_n + (1 - t^2) P'_n/n and P'_{n-1} = t P'_n - n P_n (from
   (1 - t^2) P'_n = n (P_{n-1} - t P_n) and t P'_n - P'_{n-1} = n P_n): one
   call to Arb where two had been made */
static void
_legendre_anchor(capmob_legendre_t *L, slong n, const arb_t t, slong prec)
{
    arb_t u;
    arb_init(u);
    arb_hypgeom_legendre_p_ui(L->P, L->dP, (ulong) n, t, prec);
    arb_mul(u, t, t, prec);
    arb_sub_ui(u, u, 1, prec);
    arb_neg(u, u);
    arb_mul(u, u, L->dP, prec);
    arb_div_ui(u, u, (ulong) n, prec);
    arb_addmul(u, t, L->P, prec);
    arb_swap(L->Pm, u);
    arb_mul(u, t, L->dP, prec);
    arb_submul_ui(u, L->P, (ulong) n, prec);
    arb_swap(L->dPm, u);
    arb_clear(u);
    L->last = n;
    mag_set(L->rP, arb_radref(L->P));
    mag_set(L->rdP, arb_radref(L->dP));
}

/* from (P_{n-1}, P_n) to (P_n, P_{n+1}) (n <= CAPMOB_MAX_TERMS_LIMIT: the
   slongs 2n+1, n, n+1 below are linear in n, |.| < 2^42):
   (n+1) P_{n+1} = (2n+1) t P_n - n P_{n-1},  P'_{n+1} = P'_{n-1} + (2n+1) P_n */
void
_capmob_legendre_next(capmob_legendre_t *L, slong n, slong prec)
{
    const arb_struct *t = L->t;
    arb_t u;
    if (n - L->last >= LEGENDRE_MIN_RUN && _legendre_wide(L, n, prec))
    {
        _legendre_anchor(L, n + 1, t, prec + CAPMOB_LEGENDRE_GUARD);
        return;
    }
    prec += CAPMOB_LEGENDRE_GUARD;
    arb_init(u);
    arb_mul(u, t, L->P, prec);
    arb_mul_si(u, u, 2 * n + 1, prec);
    arb_submul_si(u, L->Pm, n, prec);
    arb_div_si(u, u, n + 1, prec);
    arb_addmul_si(L->dPm, L->P, 2 * n + 1, prec);
    arb_swap(L->dPm, L->dP);
    arb_swap(L->Pm, L->P);
    arb_swap(L->P, u);
    arb_clear(u);
}

/* g times the Legendre factor of quantity's term n: P_n, or dP_n/dtheta =
   -sin(theta) P'_n(cos theta) */
static void
_legendre_factor(acb_t g, int quantity, const capmob_params_t par, const capmob_legendre_t *L, slong prec)
{
    arb_t w;
    if (quantity == CAPMOB_UR)
    {
        acb_mul_arb(g, g, L->P, prec);
        return;
    }
    arb_init(w);
    arb_mul(w, par->sin_theta, L->dP, prec);
    arb_neg(w, w);
    acb_mul_arb(g, g, w, prec);
    arb_clear(w);
}

/* term n of the deformation series, without the overall sign:
   ur: (nu/2 a_n + n b_n) P_n,  utheta: ((n+3)/2 a_n + b_n) dP_n/dtheta */
static int
_deformation_term(acb_t g, int quantity, slong n, const capmob_params_t par,
                  const arb_t xn, const capmob_legendre_t *L, slong prec)
{
    acb_t cr, ct;
    int status;
    acb_init(cr); acb_init(ct);
    status = capmob_deformation_coeffs(cr, ct, n, par, xn, prec);
    acb_set(g, quantity == CAPMOB_UR ? cr : ct);
    _legendre_factor(g, quantity, par, L, prec);
    acb_clear(cr); acb_clear(ct);
    return status;
}

/* A first guess of N: terms behave like n^k z^n, z = x^j (docs/tail-bound.md). */
static slong
_initial_terms(const capmob_point_t p, const capmob_tol_t tol, int j)
{
    double h = fmpq_get_d(p->h), le, lz, n;
    int i;
    /* ln(1/eps), at least ln(100), from the fraction (no underflow past 1e-308) */
    le = fmpq_sgn(tol->rel_tol) > 0 ? -_capmob_fmpq_log2(tol->rel_tol) * 0.69314718055994531 : 0;
    if (!(le > 4.6051701859880914))
        le = 4.6051701859880914;
    lz = j * log1p(h);                        /* ln(1/z) = j ln(1+h) */
    n = le / lz;
    for (i = 0; i < 4; i++)
        n = (le + 2 * log(n + 1)) / lz;
    if (!(n < 1e9))
        n = 1e9;
    return FLINT_MAX((slong) n, 4);
}

/* How many more terms when the bound is still above the threshold: the terms
   decay like z^n, so about log(bound/thr)/log(1/z) more, and a small margin;
   at least 8, at most N (geometric growth). */
static slong
_more_terms(const mag_t bound, const mag_t thr, const capmob_point_t p, int j, slong N)
{
    double lb = mag_get_d_log2_approx(bound), lt = mag_get_d_log2_approx(thr);
    double lz = j * log1p(fmpq_get_d(p->h)) / log(2.0);     /* log2(1/z) */
    double extra;
    if (!mag_is_finite(bound) || mag_is_zero(thr) || !(lz > 0))
        return FLINT_MAX(16, N / 4);
    extra = (lb - lt) / lz + 4;
    if (!(extra < N))
        extra = N;
    return FLINT_MAX(8, (slong) extra);
}

/* the tail and the prefactor c of a series quantity (dmu/mu0 = (3b/4) sum g_n,
   U = -sum ...); the tail's bound on |c| is exact for a rational constant */
static void
_tail_init(capmob_series_tail_t tail, arb_t c, const capmob_quantity_desc_t *d, const capmob_params_t par,
           const capmob_exact_struct *E, slong prec)
{
    mag_t m;
    mag_init(m);
    _capmob_quantity_prefactor(c, d, par, prec);
    if (d->pre_b)
        arb_get_mag(m, c);
    else
    {
        mag_set_ui(m, FLINT_ABS(d->pre_num));
        mag_div_ui(m, m, d->pre_den);
    }
    if (E != NULL)
    {
        /* the exact polynomials (their common scale cancels in the bound) */
        acb_poly_t num, den;
        acb_poly_init(num); acb_poly_init(den);
        _capmob_exact_polys(num, den, E, prec);
        _capmob_series_tail_init_polys(tail, d->table, d->weight == CAPMOB_WEIGHT_DP, m, par, num, den, prec);
        acb_poly_clear(num); acb_poly_clear(den);
    }
    else
        _capmob_series_tail_init(tail, d->table, d->weight == CAPMOB_WEIGHT_DP, m, par, prec);
    mag_clear(m);
}

/* term n (without the prefactor), advancing the Legendre state */
static int
_term(acb_t g, int quantity, slong n, const capmob_params_t par, const arb_t xn,
      capmob_legendre_t *L, slong prec)
{
    if (quantity == CAPMOB_SELF)
        return _capmob_self_term(g, n, par, xn, prec);
    if (n >= 2)
        _capmob_legendre_next(L, n - 1, prec);
    return _deformation_term(g, quantity, n, par, xn, L, prec);
}

int
capmob_series_sum(acb_t res, int quantity, const capmob_params_t par, slong N, slong prec)
{
    capmob_series_tail_t tail;
    capmob_legendre_t L;
    acb_t s, g;
    arb_t xn, c;
    mag_t bound;
    slong n;
    int status = CAPMOB_OK;
    const capmob_quantity_desc_t *d = capmob_quantity_desc(quantity);

    if (d == NULL)
        return CAPMOB_ERR_INPUT;
    acb_init(s); acb_init(g); arb_init(xn); arb_init(c); mag_init(bound);
    _capmob_legendre_init(&L, par->cos_theta);
    _tail_init(tail, c, d, par, NULL, prec);
    arb_one(xn);
    for (n = 1; n <= N && status == CAPMOB_OK; n++)
    {
        arb_mul(xn, xn, par->x, prec);
        status = _term(g, quantity, n, par, xn, &L, prec);
        acb_add(s, s, g, prec);
    }
    acb_mul_arb(res, s, c, prec);
    _capmob_series_tail_eval(bound, tail, N);
    _capmob_add_tail(res, par, bound);
    if (status != CAPMOB_OK)
        acb_indeterminate(res);
    _capmob_legendre_clear(&L);
    _capmob_series_tail_clear(tail);
    acb_clear(s); acb_clear(g); arb_clear(xn); arb_clear(c); mag_clear(bound);
    return status;
}

int
capmob_self_sum(acb_t res, const capmob_params_t par, slong N, slong prec)
{
    return capmob_series_sum(res, CAPMOB_SELF, par, N, prec);
}

/* the deformation term n from the exact integers of E (x^n F(n), one
   rounding a part) and the Legendre factor; the general solve where
   DEN_S(n) = 0 (a zero the Lamb solve may not share) */
static int
_deformation_term_exact(acb_t g, capmob_exact_t E, int quantity, slong n, const capmob_params_t par,
                        const arb_t xn, const capmob_legendre_t *L, slong prec)
{
    if (_capmob_exact_term(g, E, n, xn, prec) != CAPMOB_OK)
        return _deformation_term(g, quantity, n, par, xn, L, prec);
    _legendre_factor(g, quantity, par, L, prec);
    return CAPMOB_OK;
}

/* the deformation terms of mode n for both U_r and U_theta from one solve
   (the interior coefficients are shared) */
static int
_deformation_terms(acb_t gr, acb_t gt, slong n, const capmob_params_t par, const arb_t xn,
                   capmob_legendre_t *L, slong prec)
{
    int status;
    if (n >= 2)
        _capmob_legendre_next(L, n - 1, prec);
    status = capmob_deformation_coeffs(gr, gt, n, par, xn, prec);
    _legendre_factor(gr, CAPMOB_UR, par, L, prec);         /* U_r: cr P_n */
    _legendre_factor(gt, CAPMOB_UTHETA, par, L, prec);     /* U_theta: ct dP_n/dtheta */
    return status;
}

/* L for the terms at p: cos(theta) to the recurrence's precision where the
   point gives theta (the anchors' radii then leave the guard to the
   recurrence), else t */
void
_capmob_legendre_init_point(capmob_legendre_t *L, const arb_t t, const capmob_point_struct *p, slong prec)
{
    arb_t s, c;
    int pole;
    if (p == NULL || !p->has_theta)
    {
        _capmob_legendre_init(L, t);
        return;
    }
    arb_init(s); arb_init(c);
    _capmob_point_sin_cos_theta(s, c, &pole, p, prec + CAPMOB_LEGENDRE_GUARD);
    _capmob_legendre_init(L, c);
    arb_clear(s); arb_clear(c);
}

int
_capmob_series_pass_multi(acb_ptr res, slong *terms, mag_ptr tail_used, const int *quantity, int nq,
                          const capmob_params_t par, const capmob_point_t p,
                          const capmob_tol_t tol, slong max_terms, slong prec)
{
    capmob_series_tail_t tail[2];
    capmob_legendre_t L;
    acb_struct s[2], g[2];
    arb_struct c[2];
    acb_t z;
    arb_t xn;
    mag_t bound, thr;
    slong n = 0, N, more;
    int status = CAPMOB_OK, k, done_all, both = (nq == 2), j;
    int exact_zero[2], exact_def;
    capmob_exact_t E;                       /* self: the terms from exact integers */
    capmob_exact_t D[2];                    /* U_r, U_theta: x^n F(n) from exact integers */

    if (nq < 1 || nq > 2 || capmob_quantity_desc(quantity[0]) == NULL
        || (both && !(quantity[0] == CAPMOB_UR && quantity[1] == CAPMOB_UTHETA)))
        return CAPMOB_ERR_INPUT;
    j = capmob_quantity_desc(quantity[0])->table->j;
    acb_init(z); arb_init(xn); mag_init(bound); mag_init(thr);
    _capmob_legendre_init_point(&L, par->cos_theta, p, prec);
    _capmob_exact_init(E, &capmob_table_self, nq == 1 && quantity[0] == CAPMOB_SELF ? p : NULL);
    for (k = 0; k < nq; k++)
    {
        _capmob_exact_init(D[k], capmob_quantity_desc(quantity[k])->table, quantity[k] != CAPMOB_SELF ? p : NULL);
        acb_init(s + k); acb_init(g + k); arb_init(c + k);
        _tail_init(tail[k], c + k, capmob_quantity_desc(quantity[k]), par, E->ok ? E : NULL, prec);
        /* U_theta at a pole: every dP_n/dtheta is an exact 0 */
        exact_zero[k] = quantity[k] == CAPMOB_UTHETA && par->theta_pole;
    }
    exact_def = quantity[0] != CAPMOB_SELF && D[0]->ok && (!both || D[1]->ok);
    arb_one(xn);
    /* self's exact terms are summed in fixed point: 2^-P below 2^-prec of
       the first term by 16 bits and twice the bits of the most terms (the
       rounding bound grows like sum n B_n) */
    if (E->ok)
        _capmob_exact_sum_start(E, prec, 16 + 2 * FLINT_BIT_COUNT((ulong) FLINT_MAX(max_terms, 1)));

    N = FLINT_MIN(_initial_terms(p, tol, j), max_terms);
    for (;;)
    {
        for (; n < N; )
        {
            n++;
            if (E->ok)
            {
                status = _capmob_exact_add(E, n);
                if (status != CAPMOB_OK)
                    goto done;
                continue;
            }
            arb_mul(xn, xn, par->x, prec);           /* x^n */
            if (exact_def)
            {
                if (n >= 2)
                    _capmob_legendre_next(&L, n - 1, prec);
                for (k = 0; k < nq && status == CAPMOB_OK; k++)
                    status = _deformation_term_exact(g + k, D[k], quantity[k], n, par, xn, &L, prec);
            }
            else if (both)
                status = _deformation_terms(g + 0, g + 1, n, par, xn, &L, prec);
            else
                status = _term(g + 0, quantity[0], n, par, xn, &L, prec);
            if (status != CAPMOB_OK)
                goto done;
            for (k = 0; k < nq; k++)
                acb_add(s + k, s + k, g + k, prec);
        }
        if (E->ok)
            _capmob_exact_sum_get(s + 0, E, prec);
        done_all = 1;
        more = 0;
        for (k = 0; k < nq; k++)
        {
            if (exact_zero[k])
            {
                acb_zero(res + k);
                mag_zero(tail_used + k);
                continue;
            }
            _capmob_series_tail_eval(bound, tail[k], N);
            acb_mul_arb(z, s + k, c + k, prec);
            _capmob_add_tail(z, par, bound);
            acb_set(res + k, z);
            mag_set(tail_used + k, bound);
            _capmob_tol_threshold(thr, z, tol, prec);
            mag_mul_2exp_si(thr, thr, -3);
            if (!(mag_is_zero(bound) || mag_cmp(bound, thr) <= 0))
            {
                done_all = 0;
                if (tail[k]->kind == 2)
                    status = CAPMOB_ERR_TOLERANCE;
                more = FLINT_MAX(more, _more_terms(bound, thr, p, j, N));
            }
        }
        if (done_all || status != CAPMOB_OK)
            break;
        if (N >= max_terms)
        {
            status = CAPMOB_ERR_TOLERANCE;
            break;
        }
        N = FLINT_MIN(max_terms, N + more);
    }
done:
    *terms = n;
    _capmob_exact_clear(E);
    _capmob_legendre_clear(&L);
    for (k = 0; k < nq; k++)
    {
        if (status == CAPMOB_ERR_SINGULAR)
            acb_indeterminate(res + k);
        _capmob_series_tail_clear(tail[k]);
        _capmob_exact_clear(D[k]);
        acb_clear(s + k); acb_clear(g + k); arb_clear(c + k);
    }
    acb_clear(z); arb_clear(xn); mag_clear(bound); mag_clear(thr);
    return status;
}

int
_capmob_series_pass(acb_t res, slong *terms, mag_t tail_used, int quantity,
                    const capmob_params_t par, const capmob_point_t p,
                    const capmob_tol_t tol, slong max_terms, slong prec)
{
    return _capmob_series_pass_multi(res, terms, tail_used, &quantity, 1, par, p, tol, max_terms, prec);
}
