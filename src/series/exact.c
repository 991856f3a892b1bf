/* A series term from exact integers (issue 17; docs/self-mobility.md,
   "The exact term"): self's, and the deformation's F(n) x^n before its
   Legendre factor.

   At a point of exact rational inputs (finite alpha, alphaB; not the 1/pi of
   a frequency in Hz) a generated table gives term n of the series as
   g_n = z^n NUM(n)/DEN(n) (z = x^j: x^2 for self, x for U_r and U_theta,
   whose terms carry P_n or dP_n/dtheta besides), NUM and DEN polynomials in n whose
   coefficients are polynomials in alpha, alphaB, C, x with integer
   coefficients.  With alpha = (ar + i ai)/qa, alphaB = (br + i bi)/qb,
   C = c/qc, x = xn/qx (integers; ar, ai over a common qa), multiplying every
   monomial alpha^j alphaB^k C^l x^m by qa^{da} qb^{db} qc^{dc} qx^{dx} (the
   largest powers of the tables) scales NUM and DEN by the same integer S, so

       g_n = z^n NUM_S(n)/DEN_S(n),

   NUM_S and DEN_S polynomials in n with Gaussian-integer coefficients, built
   once per point.  A term is then exact integers (the polynomials' values by
   forward differences, NUM_S conj(DEN_S) and |DEN_S|^2) and a few roundings:
   its only radius is theirs and z^n's.  This replaces the ball Cramer
   coefficients of self_term.c (about 65 ball operations a term) where it
   applies. */

#include "series/series.h"
#include "flint/fmpz_vec.h"

/* (r, i) = (a + i b)(c + i d); r, i may alias a, b */
static void
_gmul(fmpz_t r, fmpz_t i, const fmpz_t a, const fmpz_t b, const fmpz_t c, const fmpz_t d)
{
    fmpz_t t, u;
    fmpz_init(t); fmpz_init(u);
    fmpz_mul(t, a, c);
    fmpz_submul(t, b, d);
    fmpz_mul(u, a, d);
    fmpz_addmul(u, b, c);
    fmpz_swap(r, t);
    fmpz_swap(i, u);
    fmpz_clear(t); fmpz_clear(u);
}

/* num + i num2 over den: a complex rational on the common denominator */
static void
_common(fmpz_t re, fmpz_t im, fmpz_t q, const fmpq_t a, const fmpq_t b)
{
    fmpz_lcm(q, fmpq_denref(a), fmpq_denref(b));
    fmpz_divexact(re, q, fmpq_denref(a));
    fmpz_mul(re, re, fmpq_numref(a));
    fmpz_divexact(im, q, fmpq_denref(b));
    fmpz_mul(im, im, fmpq_numref(b));
}

static int
_max_field(const capmob_series_table_t *t, int f)
{
    slong i;
    int d = 0;
    for (i = 0; i < t->num_len; i++)
        d = FLINT_MAX(d, f == 0 ? t->num[i].alpha : f == 1 ? t->num[i].alphaB : f == 2 ? t->num[i].C : t->num[i].x);
    for (i = 0; i < t->den_len; i++)
        d = FLINT_MAX(d, f == 0 ? t->den[i].alpha : f == 1 ? t->den[i].alphaB : f == 2 ? t->den[i].C : t->den[i].x);
    return d;
}

#define EXACT_MAXPOW 8

/* P_re + i P_im = the table's polynomial scaled by S: the coefficient of
   n^i gathers coef A[alpha][alphaB] X[C][x] of its monomials */
static void
_scaled_poly(fmpz_poly_t re, fmpz_poly_t im, const capmob_monomial_t *tab, slong len,
             fmpz A[EXACT_MAXPOW][EXACT_MAXPOW][2], fmpz X[EXACT_MAXPOW][EXACT_MAXPOW])
{
    fmpz_t t;
    slong i, d = -1;
    fmpz_init(t);
    for (i = 0; i < len; i++)
        d = FLINT_MAX(d, tab[i].n);
    /* the coefficients summed in place (getting and setting each one per
       monomial copied it twice: half of the point's set-up) */
    fmpz_poly_zero(re);
    fmpz_poly_zero(im);
    fmpz_poly_fit_length(re, d + 1);
    fmpz_poly_fit_length(im, d + 1);
    _fmpz_vec_zero(re->coeffs, d + 1);
    _fmpz_vec_zero(im->coeffs, d + 1);
    for (i = 0; i < len; i++)
    {
        const capmob_monomial_t *m = tab + i;
        fmpz_mul_si(t, X[m->C] + m->x, m->coef);
        fmpz_addmul(re->coeffs + m->n, t, A[m->alpha][m->alphaB] + 0);
        fmpz_addmul(im->coeffs + m->n, t, A[m->alpha][m->alphaB] + 1);
    }
    _fmpz_poly_set_length(re, d + 1);
    _fmpz_poly_set_length(im, d + 1);
    _fmpz_poly_normalise(re);
    _fmpz_poly_normalise(im);
    fmpz_clear(t);
}

/* The largest n up to which every Delta^k P(m), m <= n, k <= d = deg P,
   of the four polynomials fits a signed 128-bit integer: |Delta^k P(m)|
   <= 2^k max_{m <= j <= m+k} |P(j)| <= 2^d (d + 1) 2^cb (n + d)^d (cb the
   coefficients' bits), so it suffices that cb + d + bits(d + 1) +
   d bits(n + d) <= 126.  0: never */
static slong
_n128(const capmob_exact_struct *E)
{
    const fmpz_poly_struct *P[4] = { E->num_re, E->num_im, E->den_re, E->den_im };
    slong k, lim = WORD_MAX / 4, d, cb, room, b;
    for (k = 0; k < 4; k++)
    {
        d = E->deg[k];
        if (d < 0)
            continue;
        cb = FLINT_ABS(fmpz_poly_max_bits(P[k]));
        room = 126 - cb - d - (slong) FLINT_BIT_COUNT((ulong) (d + 1));
        if (room < 0)
            return 0;
        if (d == 0)
            continue;
        b = FLINT_MIN(room / d, 40);                 /* n + d < 2^b */
        lim = FLINT_MIN(lim, (WORD(1) << b) - 1 - d);
    }
    return FLINT_MAX(lim, 0);
}

int
_capmob_exact_init(capmob_exact_t E, const capmob_series_table_t *T, const capmob_point_struct *p)
{
    fmpz A[EXACT_MAXPOW][EXACT_MAXPOW][2], X[EXACT_MAXPOW][EXACT_MAXPOW];
    fmpz_t ar, ai, qa, br, bi, qb, pr, pi, xn, qx, t;
    fmpq_t x;
    int da, db, dc, dx, j, k, l;
    slong bits = 0;
    fmpz_poly_init(E->num_re); fmpz_poly_init(E->num_im);
    fmpz_poly_init(E->den_re); fmpz_poly_init(E->den_im);
    fmpz_init(E->n);
    for (j = 0; j < 7; j++)
        fmpz_init(E->v + j);
    fmpz_init(E->znum); fmpz_init(E->zden); fmpz_init(E->X);
    fmpz_init(E->sre); fmpz_init(E->sim); fmpz_init(E->q); fmpz_init(E->t);
    mag_init(E->err);
    E->P = 0, E->want = 0, E->count = 0;
    for (j = 0; j < 4; j++)
        E->fd[j] = NULL, E->w[j] = NULL, E->deg[j] = -1;
    E->fast = 0;
    E->n128 = 0;
    E->at = 0;
    E->ok = 0;
    da = _max_field(T, 0); db = _max_field(T, 1); dc = _max_field(T, 2); dx = _max_field(T, 3);
    if (p == NULL || T == NULL || T->j < 1 || T->j > 2 || p->alpha_inf || p->alphaB_inf || p->over_pi || da >= EXACT_MAXPOW || db >= EXACT_MAXPOW
        || dc >= EXACT_MAXPOW || dx >= EXACT_MAXPOW)
        return 0;
    fmpz_init(ar); fmpz_init(ai); fmpz_init(qa); fmpz_init(br); fmpz_init(bi); fmpz_init(qb);
    fmpz_init(pr); fmpz_init(pi); fmpz_init(xn); fmpz_init(qx); fmpz_init(t);
    fmpq_init(x);
    for (j = 0; j < EXACT_MAXPOW; j++)
        for (k = 0; k < EXACT_MAXPOW; k++)
            fmpz_init(A[j][k] + 0), fmpz_init(A[j][k] + 1), fmpz_init(X[j] + k);
    _common(ar, ai, qa, p->alpha_re, p->alpha_im);
    _common(br, bi, qb, p->alphaB_re, p->alphaB_im);
    fmpq_add_si(x, p->h, 1);
    fmpq_inv(x, x);                                  /* x = 1/(1+h) */
    fmpz_set(xn, fmpq_numref(x));
    fmpz_set(qx, fmpq_denref(x));
    fmpz_pow_ui(E->znum, xn, (ulong) T->j);          /* z = x^j */
    fmpz_pow_ui(E->zden, qx, (ulong) T->j);
    /* A[j][k] = (ar + i ai)^j qa^{da-j} (br + i bi)^k qb^{db-k} */
    for (j = 0; j <= da; j++)
        for (k = 0; k <= db; k++)
        {
            int s;
            fmpz_one(pr);
            fmpz_zero(pi);
            for (s = 0; s < j; s++)
                _gmul(pr, pi, pr, pi, ar, ai);
            for (s = 0; s < k; s++)
                _gmul(pr, pi, pr, pi, br, bi);
            fmpz_pow_ui(t, qa, (ulong) (da - j));
            fmpz_mul(pr, pr, t);
            fmpz_mul(pi, pi, t);
            fmpz_pow_ui(t, qb, (ulong) (db - k));
            fmpz_mul(A[j][k] + 0, pr, t);
            fmpz_mul(A[j][k] + 1, pi, t);
        }
    /* X[l][m] = c^l qc^{dc-l} xn^m qx^{dx-m} */
    for (l = 0; l <= dc; l++)
        for (k = 0; k <= dx; k++)
        {
            fmpz_pow_ui(pr, fmpq_numref(p->C), (ulong) l);
            fmpz_pow_ui(t, fmpq_denref(p->C), (ulong) (dc - l));
            fmpz_mul(pr, pr, t);
            fmpz_pow_ui(t, xn, (ulong) k);
            fmpz_mul(pr, pr, t);
            fmpz_pow_ui(t, qx, (ulong) (dx - k));
            fmpz_mul(X[l] + k, pr, t);
        }
    _scaled_poly(E->num_re, E->num_im, T->num, T->num_len, A, X);
    _scaled_poly(E->den_re, E->den_im, T->den, T->den_len, A, X);
    bits = FLINT_MAX(FLINT_ABS(fmpz_poly_max_bits(E->num_re)), FLINT_ABS(fmpz_poly_max_bits(E->num_im)));
    bits = FLINT_MAX(bits, FLINT_ABS(fmpz_poly_max_bits(E->den_re)));
    bits = FLINT_MAX(bits, FLINT_ABS(fmpz_poly_max_bits(E->den_im)));
    /* past a few thousand bits the integers cost more than the balls */
    E->ok = bits <= CAPMOB_EXACT_MAX_BITS
            && !(fmpz_poly_is_zero(E->den_re) && fmpz_poly_is_zero(E->den_im));
    E->deg[0] = fmpz_poly_degree(E->num_re);
    E->deg[1] = fmpz_poly_degree(E->num_im);
    E->deg[2] = fmpz_poly_degree(E->den_re);
    E->deg[3] = fmpz_poly_degree(E->den_im);
    for (j = 0; j < 4; j++)
    {
        E->fd[j] = _fmpz_vec_init(FLINT_MAX(E->deg[j], 0) + 1);
        E->w[j] = flint_calloc(2 * (FLINT_MAX(E->deg[j], 0) + 1), sizeof(ulong));
    }
    E->n128 = _n128(E);
    for (j = 0; j < EXACT_MAXPOW; j++)
        for (k = 0; k < EXACT_MAXPOW; k++)
            fmpz_clear(A[j][k] + 0), fmpz_clear(A[j][k] + 1), fmpz_clear(X[j] + k);
    fmpz_clear(ar); fmpz_clear(ai); fmpz_clear(qa); fmpz_clear(br); fmpz_clear(bi); fmpz_clear(qb);
    fmpz_clear(pr); fmpz_clear(pi); fmpz_clear(xn); fmpz_clear(qx); fmpz_clear(t);
    fmpq_clear(x);
    return E->ok;
}

void
_capmob_exact_clear(capmob_exact_t E)
{
    int j;
    fmpz_poly_clear(E->num_re); fmpz_poly_clear(E->num_im);
    fmpz_poly_clear(E->den_re); fmpz_poly_clear(E->den_im);
    fmpz_clear(E->n);
    for (j = 0; j < 7; j++)
        fmpz_clear(E->v + j);
    fmpz_clear(E->znum); fmpz_clear(E->zden); fmpz_clear(E->X);
    fmpz_clear(E->sre); fmpz_clear(E->sim); fmpz_clear(E->q); fmpz_clear(E->t);
    mag_clear(E->err);
    for (j = 0; j < 4; j++)
        if (E->fd[j] != NULL)
            _fmpz_vec_clear(E->fd[j], FLINT_MAX(E->deg[j], 0) + 1), flint_free(E->w[j]);
}

static void
_to_acb_poly(acb_poly_t r, const fmpz_poly_t re, const fmpz_poly_t im, slong prec)
{
    slong i, len = FLINT_MAX(re->length, im->length);
    acb_poly_fit_length(r, len);
    for (i = 0; i < len; i++)
    {
        arb_zero(acb_realref(r->coeffs + i));
        arb_zero(acb_imagref(r->coeffs + i));
        if (i < re->length)
            arb_set_round_fmpz(acb_realref(r->coeffs + i), re->coeffs + i, prec);
        if (i < im->length)
            arb_set_round_fmpz(acb_imagref(r->coeffs + i), im->coeffs + i, prec);
    }
    _acb_poly_set_length(r, len);
    _acb_poly_normalise(r);
}

void
_capmob_exact_polys(acb_poly_t num, acb_poly_t den, const capmob_exact_struct *E, slong prec)
{
    _to_acb_poly(num, E->num_re, E->num_im, prec);
    _to_acb_poly(den, E->den_re, E->den_im, prec);
}

/* the fmpz table from the 128-bit one, or back (it fits: n <= n128) */
static void
_table_to_fmpz(capmob_exact_struct *E)
{
    slong k, i;
    for (k = 0; k < 4; k++)
        for (i = 0; i <= E->deg[k]; i++)
            fmpz_set_signed_uiui(E->fd[k] + i, E->w[k][2 * i + 1], E->w[k][2 * i]);
}

static void
_table_to_w(capmob_exact_struct *E)
{
    slong k, i;
    for (k = 0; k < 4; k++)
        for (i = 0; i <= E->deg[k]; i++)
            fmpz_get_signed_uiui(E->w[k] + 2 * i + 1, E->w[k] + 2 * i, E->fd[k] + i);
}

/* v[0..3] = the four polynomials at n: by their forward differences when n
   follows the last n (deg exact additions each, in two limbs while the
   values fit, _n128), else by Horner at n .. n + deg and differencing
   (P(m+1) = P(m) + Delta P(m), and each Delta^k likewise, Delta^deg
   constant: exact integers, so no error) */
static void
_values(fmpz *v, capmob_exact_struct *E, slong n)
{
    const fmpz_poly_struct *P[4] = { E->num_re, E->num_im, E->den_re, E->den_im };
    slong k, i, j;
    if (E->at > 0 && n == E->at + 1 && E->fast && n <= E->n128)
    {
        for (k = 0; k < 4; k++)
        {
            ulong *w = E->w[k];
            for (i = 0; i < E->deg[k]; i++)
            {
                /* two's complement: the true sum fits, so the wrap is exact */
                ulong lo = w[2 * i] + w[2 * i + 2];
                w[2 * i + 1] += w[2 * i + 3] + (lo < w[2 * i]);
                w[2 * i] = lo;
            }
        }
    }
    else if (E->at > 0 && n == E->at + 1)
    {
        if (E->fast)
            _table_to_fmpz(E), E->fast = 0;
        for (k = 0; k < 4; k++)
            for (i = 0; i < E->deg[k]; i++)
                fmpz_add(E->fd[k] + i, E->fd[k] + i, E->fd[k] + i + 1);
    }
    else
    {
        for (k = 0; k < 4; k++)
        {
            for (i = 0; i <= E->deg[k]; i++)
            {
                fmpz_set_si(E->n, n + i);
                fmpz_poly_evaluate_fmpz(E->fd[k] + i, P[k], E->n);
            }
            for (j = 1; j <= E->deg[k]; j++)
                for (i = E->deg[k]; i >= j; i--)
                    fmpz_sub(E->fd[k] + i, E->fd[k] + i, E->fd[k] + i - 1);
        }
        E->fast = n <= E->n128;
        if (E->fast)
            _table_to_w(E);
    }
    E->at = n;
    for (k = 0; k < 4; k++)
        if (E->fast)
            fmpz_set_signed_uiui(v + k, E->w[k][1], E->w[k][0]);
        else
            fmpz_set(v + k, E->fd[k]);               /* a zero polynomial's table is [0] */
}

/* v4 + i v5 = NUM_S(n) conj DEN_S(n), v6 = |DEN_S(n)|^2, exactly */
static void
_products(fmpz *v, capmob_exact_struct *E, slong n)
{
    _values(v, E, n);
    /* v4 + i v5 = (v0 + i v1)(v2 - i v3), v6 = v2^2 + v3^2 */
    fmpz_mul(v + 4, v + 0, v + 2);
    fmpz_addmul(v + 4, v + 1, v + 3);
    fmpz_mul(v + 5, v + 1, v + 2);
    fmpz_submul(v + 5, v + 0, v + 3);
    fmpz_mul(v + 6, v + 2, v + 2);
    fmpz_addmul(v + 6, v + 3, v + 3);
}

/* g_n = z^n N/D = z^n N conj(D)/|D|^2: the product and |D|^2 exactly
   (fmpz), then z^n divided by the integer |D|^2 and multiplied by the
   integers Re, Im N conj(D), one rounding each (arb_div_fmpz, arb_mul_fmpz:
   no integer is rounded to a ball first; a complex ball division costs
   about four times that).  zn is z^n, kept by the caller as a running
   product of x^2 */
int
_capmob_exact_term(acb_t g, capmob_exact_t E, slong n, const arb_t zn, slong prec)
{
    fmpz *v = E->v;
    arb_t s;
    if (n < 1 || n > CAPMOB_MAX_TERMS_LIMIT)
    {
        acb_indeterminate(g);
        return CAPMOB_ERR_INPUT;
    }
    _products(v, E, n);
    if (fmpz_is_zero(v + 6))
    {
        acb_indeterminate(g);
        return CAPMOB_ERR_SINGULAR;                  /* DEN(n) = 0: the mode is singular */
    }
    arb_init(s);
    arb_div_fmpz(s, zn, v + 6, prec);              /* z^n/|D|^2 */
    arb_mul_fmpz(acb_realref(g), s, v + 4, prec);
    arb_mul_fmpz(acb_imagref(g), s, v + 5, prec);
    arb_clear(s);
    return acb_is_finite(g) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

/* The direct sum in fixed point (docs/self-mobility.md, "The sum in fixed
   point").  With t_n = 2^P z^n, X_n = floor(X_{n-1} znum/zden) (X_1 =
   floor(2^P znum/zden)) has 0 <= t_n - X_n <= n.  A term's parts are
   T = floor(Q v/2^k), Q = floor(X_n 2^k/v6), v = v4 or v5 and
   2^k > |v4|, |v5|: with B_n >= |v|/v6,
     |t_n v/v6 - T| <= (t_n - X_n) B_n + |v|/2^k + 1 <= n B_n + 2,
   so sum g_n = 2^-P (sum T) within 2^-P (sum n B_n + 2 count) a part.
   Exact integer work and one division a term, where the balls took a
   division and two products with a radius each, and the sum's additions. */

/* about log2 |g_1| from the values at n = 1 (v, k = their bits), or
   log2 |g_2| where NUM_S(1) = 0 */
static slong
_scale(const capmob_exact_struct *E, const fmpz *v, slong k)
{
    slong ly = (slong) fmpz_bits(E->znum) - (slong) fmpz_bits(E->zden), bn, bd;
    fmpz_t a, m;
    if (k > 0)
        return k - (slong) fmpz_bits(v + 6) + ly;
    fmpz_init(a); fmpz_init(m);
    fmpz_set_ui(m, 2);
    fmpz_poly_evaluate_fmpz(a, E->num_re, m);
    bn = fmpz_bits(a);
    fmpz_poly_evaluate_fmpz(a, E->num_im, m);
    bn = FLINT_MAX(bn, (slong) fmpz_bits(a));
    fmpz_poly_evaluate_fmpz(a, E->den_re, m);
    bd = fmpz_bits(a);
    fmpz_poly_evaluate_fmpz(a, E->den_im, m);
    bd = FLINT_MAX(bd, (slong) fmpz_bits(a));
    fmpz_clear(a); fmpz_clear(m);
    return bn > 0 ? bn - bd + 2 * ly : 0;
}

void
_capmob_exact_sum_start(capmob_exact_t E, slong prec, slong guard)
{
    fmpz_zero(E->sre);
    fmpz_zero(E->sim);
    fmpz_zero(E->X);
    mag_zero(E->err);
    E->count = 0;
    E->want = prec + guard;                          /* P is set at n = 1 */
    E->P = 0;
}

int
_capmob_exact_add(capmob_exact_t E, slong n)
{
    fmpz *v = E->v;
    slong k;
    mag_t b, d;
    if (n != E->count + 1 || n > CAPMOB_MAX_TERMS_LIMIT)
        return CAPMOB_ERR_INPUT;
    _products(v, E, n);
    if (fmpz_is_zero(v + 6))
        return CAPMOB_ERR_SINGULAR;                  /* DEN(n) = 0: the mode is singular */
    k = FLINT_MAX(fmpz_bits(v + 4), fmpz_bits(v + 5));
    if (n == 1)
    {
        /* 2^-P about 2^-want times the first term (|g_n| ~ z^n 2^{k - bits
           v6}; the second where the first is 0, as bending's is), never
           coarser than 2^-want: the scale only sets the cost, not the bound */
        slong lg = _scale(E, v, k);
        E->P = E->want + FLINT_MAX(0, -lg);
        fmpz_one(E->X);
        fmpz_mul_2exp(E->X, E->X, (ulong) E->P);
    }
    if (fmpz_abs_fits_ui(E->znum) && fmpz_abs_fits_ui(E->zden))
    {
        fmpz_mul_ui(E->X, E->X, fmpz_get_ui(E->znum));
        fmpz_fdiv_q_ui(E->X, E->X, fmpz_get_ui(E->zden));   /* X_n (X >= 0) */
    }
    else
    {
        fmpz_mul(E->X, E->X, E->znum);
        fmpz_fdiv_q(E->X, E->X, E->zden);
    }
    fmpz_mul_2exp(E->t, E->X, (ulong) k);
    fmpz_fdiv_q(E->q, E->t, v + 6);                  /* Q */
    fmpz_mul(E->t, E->q, v + 4);
    fmpz_fdiv_q_2exp(E->t, E->t, (ulong) k);
    fmpz_add(E->sre, E->sre, E->t);
    fmpz_mul(E->t, E->q, v + 5);
    fmpz_fdiv_q_2exp(E->t, E->t, (ulong) k);
    fmpz_add(E->sim, E->sim, E->t);
    /* n B_n, B_n = max(|v4|, |v5|)/v6 rounded up */
    mag_init(b); mag_init(d);
    mag_set_fmpz(b, fmpz_cmpabs(v + 4, v + 5) >= 0 ? v + 4 : v + 5);
    mag_set_fmpz_lower(d, v + 6);
    mag_div(b, b, d);
    mag_mul_ui(b, b, (ulong) n);
    mag_add(E->err, E->err, b);
    mag_clear(b); mag_clear(d);
    E->count = n;
    return CAPMOB_OK;
}

void
_capmob_exact_sum_get(acb_t s, const capmob_exact_struct *E, slong prec)
{
    mag_t e;
    mag_init(e);
    mag_set_ui(e, (ulong) (2 * E->count));
    mag_add(e, e, E->err);
    mag_mul_2exp_si(e, e, -E->P);
    arb_set_round_fmpz(acb_realref(s), E->sre, prec + E->P);
    arb_set_round_fmpz(acb_imagref(s), E->sim, prec + E->P);
    acb_mul_2exp_si(s, s, -E->P);
    acb_set_round(s, s, prec);
    arb_add_error_mag(acb_realref(s), e);
    arb_add_error_mag(acb_imagref(s), e);
    mag_clear(e);
}
