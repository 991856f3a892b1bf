/* Near the plane: the sum over modes n = N0..X by the Euler-Maclaurin
   formula (docs/time-domain.md, "Near the plane").

   The summand F(n) = y^n f_n(tau) is, for fixed tau, an analytic function of
   n wherever the leading coefficient q2(n) of Q is not 0: f_n is the contour
   integral of e^{s tau} P/(s^j Q) around the poles, which stay bounded there.
   It is evaluated at complex n, in ball arithmetic, as a divided difference
   over the poles of entire functions (below), which keeps a ball about n
   narrow.  Then

     sum_{n=a}^{b} F(n) = int_a^b F + (F(a) + F(b))/2
                          + sum_{k=1}^{m} B_{2k}/(2k) [c_{2k-1}(b) - c_{2k-1}(a)] + R,
     |R| <= |B_{2m}| sum_j (x_{j+1} - x_j) M_j / rho_j^{2m},

   c_k(z) the Taylor coefficients of F at z (power series in ball
   arithmetic), M_j a bound of |F| on the rectangle [x_j - rho_j,
   x_{j+1} + rho_j] x [-7 rho_j/4, 7 rho_j/4] about the piece [x_j, x_{j+1}]
   of a doubling partition, rho_j = x_j/2 or thinner (Cauchy's estimate
   |F^{(2m)}| <= (2m)! M_j/rho_j^{2m}, the maximum taken on the rectangle's
   boundary), and the integral by Gauss-Legendre on each piece with the error
   bound that the same M_j gives on the Bernstein ellipses inside it.

   With shear and bending, past the n where the fast pole's e^{x1} is below
   the tolerance, the boxes bound F_slow = F - F_fast instead (F_fast the
   fast pole's exponential term, whose growth off the axis would need
   thousands of boxes), and the sum, the nodes and the ends pay the proved
   bounds of |F_fast| in their radius (docs/time-domain.md, "The fast pole").
   Where both poles are far left of 0 (large tau) the boxes may bound the
   rational F_none instead, F without either pole's exponential, with the
   bounds of |F - F_none| paid alike ("Both poles dead"). */

#include <math.h>
#include "time/time.h"
#include "flint/fmpz_poly.h"
#if CAPMOB_FLINT3
#include "flint/acb_poly.h"
#include "flint/arb_hypgeom.h"
#include "flint/arb_poly.h"
#else
#include "acb_poly.h"
#include "arb_hypgeom.h"
#include "arb_poly.h"
#endif

enum { EM_S = 0, EM_P, EM_A, EM_B, EM_W, EM_C,
       EM_R, EM_V, EM_U, EM_AL, EM_BE,              /* F_slow's, on boxes (_f_slow) */
       EM_N1, EM_N2,                                /* F_none's, on boxes (_f_none) */
       EM_RATIOS };
enum { EM_NZ_NONE = 0, EM_NZ_SLOW };                /* _no_zero's polynomials: q0 (or q1), q1 */

#define EM_BOX_PREC 64                              /* the precision of the bounds M_j */

/* the summand's data: deg 2 (Q = q2 s^2 + q1 s + q0, P = p1 s + p0) or 1
   (Q = q1 s + q0, P = p0: the common factor s of a bending-only membrane
   divided out), as in time_mode_t but polynomials in n */
typedef struct
{
    int deg, what, tau_inf;
    int slow;                   /* boxes bound F (0), F_slow (1: without the fast pole's
                                   e^{x1}) or F_none (2: without either pole's e^x) */
    int split;                  /* the split taken past ks (1 or 2), and the one */
    int fast;                   /* _fast_mag bounds: F - F_slow (1) or F - F_none (2) */
    slong ks2;                  /* a chain: F_slow from ks, F_none from ks2 (> J: none) */
    mag_struct *dsc2;           /* and F_none's disc bounds there (ks2 and J) */
    /* the half-side of the square each disc bound was taken on, by split
       (1: F_slow, 2: F_none) and piece start (_fast_disc) */
    slong dr[3][TIME_EM_MAX_PIECES + 1];
    slong mmax;                 /* the largest m the ends may take (the precision) */
    slong evals;                /* evaluations at a point or ball */
    /* the ratios the formulas use, each reduced exactly by its gcd (fewer
       small roots: a ball about n widens less), numerator and denominator;
       two poles: q1/q2, q0/q2, p1/q2, p0/q2, D/q1^2 (D = q1^2 - 4 q2 q0),
       p0/q0; one pole: q0/q1, p0/q1, -, -, -, p0/q0 */
    acb_poly_struct num[EM_RATIOS], den[EM_RATIOS];
    slong shift[EM_RATIOS];     /* deg num - deg den */
    /* dsame[k]: the first ratio with ratio k's denominator (q2 serves four
       of them, q1 five), whose value an evaluation computes once */
    int dsame[EM_RATIOS];
    /* num and den again as real polynomials: Horner at the real nodes, and
       on a box (_ratio_box) their dominant parts, from real coefficients and
       complex powers (two real dot products, not one complex) */
    arb_poly_struct anum[EM_RATIOS], aden[EM_RATIOS];
    slong maxlen;               /* the longest of them */
    /* the powers z^i and 1/z^i (i < blen) of the last box z: a box evaluation
       takes five ratios at the same z (a cache, written through const) */
    struct em_box_cache *box;
    slong blen;                 /* the longest num or den */
    /* the polynomials whose zeros the checks exclude (_no_zero): q0 (one
       pole: q1), which F_none's denominators divide, and q1 (two poles),
       F_slow's; and the index of each one's dominant term, held fixed
       along one rectangle's boundary (_rect_bound; -1: the ball's own) */
    arb_poly_struct nz_q[2];
    slong nz_a[2];
    arb_ptr zp;                 /* scratch for the maxlen powers of a node (_em_real) */
    arb_struct nden[EM_RATIOS]; /* the denominators at the node of zp, */
    int nhave;                  /* those computed (bits by ratio) */
    arb_t logy, tau;
}
em_struct;

struct em_box_cache
{
    acb_t z;
    acb_ptr w, zp;              /* 1/z^i and z^i, i < blen */
    acb_struct den[EM_RATIOS];  /* the denominators' dominant parts at z (_laurent), */
    int have;                   /* those computed (bits by ratio) */
    double lz;                  /* log2 |mid z| */
    slong prec;
    int valid;
};
typedef em_struct em_t[1];

/* num/den = a/b reduced, as balls */
static void
_ratio_set(acb_poly_t num, acb_poly_t den, const fmpq_poly_t a, const fmpq_poly_t b, slong prec)
{
    fmpq_poly_t g, u, v;
    fmpq_poly_init(g); fmpq_poly_init(u); fmpq_poly_init(v);
    fmpq_poly_gcd(g, a, b);
    fmpq_poly_div(u, a, g);
    fmpq_poly_div(v, b, g);
    acb_poly_set_fmpq_poly(num, u, prec);
    acb_poly_set_fmpq_poly(den, v, prec);
    fmpq_poly_clear(g); fmpq_poly_clear(u); fmpq_poly_clear(v);
}

/* r = the real parts of f's coefficients (f has real coefficients) */
static void
_real_part(arb_poly_t r, const acb_poly_t f)
{
    slong i;
    arb_poly_fit_length(r, f->length);
    for (i = 0; i < f->length; i++)
        arb_set(r->coeffs + i, acb_realref(f->coeffs + i));
    _arb_poly_set_length(r, f->length);
    _arb_poly_normalise(r);
}

/* the box cache, for powers up to e->blen */
static void
_box_init(em_t e)
{
    int k;
    e->box = flint_malloc(sizeof(struct em_box_cache));
    acb_init(e->box->z);
    e->box->w = _acb_vec_init(e->blen);
    e->box->zp = _acb_vec_init(e->blen);
    e->box->valid = 0;
    for (k = 0; k < EM_RATIOS; k++)
        acb_init(e->box->den + k);
}

static void
_box_clear(em_t e)
{
    int k;
    for (k = 0; k < EM_RATIOS; k++)
        acb_clear(e->box->den + k);
    acb_clear(e->box->z);
    _acb_vec_clear(e->box->w, e->blen);
    _acb_vec_clear(e->box->zp, e->blen);
    flint_free(e->box);
}

static void
_em_init(em_t e, const time_modes_t M, int what, const arb_t tau, int tau_inf, slong prec)
{
    int k;
    for (k = 0; k < EM_RATIOS; k++)
        acb_poly_init(e->num + k), acb_poly_init(e->den + k),
        e->shift[k] = 0,
        arb_poly_init(e->anum + k), arb_poly_init(e->aden + k);
    arb_init(e->logy); arb_init(e->tau);
    e->deg = fmpq_poly_is_zero(M->q[0]) && fmpq_poly_is_zero(M->p[0]) ? 1 : 2;
    if (e->deg == 2)
    {
        fmpq_poly_t D, t;
        fmpq_poly_init(D); fmpq_poly_init(t);
        fmpq_poly_mul(D, M->q[1], M->q[1]);
        fmpq_poly_mul(t, M->q[2], M->q[0]);
        fmpq_poly_scalar_mul_si(t, t, 4);
        fmpq_poly_sub(D, D, t);
        fmpq_poly_mul(t, M->q[1], M->q[1]);
        _ratio_set(e->num + EM_S, e->den + EM_S, M->q[1], M->q[2], prec);
        _ratio_set(e->num + EM_P, e->den + EM_P, M->q[0], M->q[2], prec);
        _ratio_set(e->num + EM_A, e->den + EM_A, M->p[1], M->q[2], prec);
        _ratio_set(e->num + EM_B, e->den + EM_B, M->p[0], M->q[2], prec);
        _ratio_set(e->num + EM_W, e->den + EM_W, D, t, prec);
        _ratio_set(e->num + EM_C, e->den + EM_C, M->p[0], M->q[0], prec);
        /* F_slow's: q0/q1, q2/q1, q0 q2/q1^2, p0/q1, p1/q1 */
        _ratio_set(e->num + EM_R, e->den + EM_R, M->q[0], M->q[1], prec);
        _ratio_set(e->num + EM_V, e->den + EM_V, M->q[2], M->q[1], prec);
        fmpq_poly_mul(D, M->q[0], M->q[2]);
        _ratio_set(e->num + EM_U, e->den + EM_U, D, t, prec);
        _ratio_set(e->num + EM_AL, e->den + EM_AL, M->p[0], M->q[1], prec);
        _ratio_set(e->num + EM_BE, e->den + EM_BE, M->p[1], M->q[1], prec);
        /* F_none's: p0 q1/q0^2 and p1/q0 (with p0/q0, EM_C) */
        fmpq_poly_mul(D, M->p[0], M->q[1]);
        fmpq_poly_mul(t, M->q[0], M->q[0]);
        _ratio_set(e->num + EM_N1, e->den + EM_N1, D, t, prec);
        _ratio_set(e->num + EM_N2, e->den + EM_N2, M->p[1], M->q[0], prec);
        fmpq_poly_clear(D); fmpq_poly_clear(t);
    }
    else
    {
        /* Q = q2 s + q1, P = p1 after the factor s: "q0/q1" is q[1]/q[2] */
        _ratio_set(e->num + EM_S, e->den + EM_S, M->q[1], M->q[2], prec);
        _ratio_set(e->num + EM_A, e->den + EM_A, M->p[1], M->q[2], prec);
        _ratio_set(e->num + EM_C, e->den + EM_C, M->p[1], M->q[1], prec);
        {
            fmpq_poly_t D, t;                         /* F_none's p0 q1/q0^2, shifted alike */
            fmpq_poly_init(D); fmpq_poly_init(t);
            fmpq_poly_mul(D, M->p[1], M->q[2]);
            fmpq_poly_mul(t, M->q[1], M->q[1]);
            _ratio_set(e->num + EM_N1, e->den + EM_N1, D, t, prec);
            fmpq_poly_clear(D); fmpq_poly_clear(t);
        }
    }
    for (k = 0; k < EM_RATIOS; k++)
    {
        slong dn = acb_poly_degree(e->num + k), dd = acb_poly_degree(e->den + k);
        if (dn >= 0 && dd >= 0)
        {
            e->shift[k] = dn - dd;
            _real_part(e->anum + k, e->num + k), _real_part(e->aden + k, e->den + k);
        }
    }
    for (k = 0; k < EM_RATIOS; k++)
        for (e->dsame[k] = 0; e->dsame[k] < k && !arb_poly_equal(e->aden + e->dsame[k], e->aden + k); e->dsame[k]++)
            ;
    for (k = 0, e->maxlen = 1, e->blen = 1; k < EM_RATIOS; k++)
    {
        /* the powers at a node serve the ratios _em_real takes: one pole's
           step takes C, not A (_f_linear_real) */
        if (!(e->deg == 1 && what == TIME_STEP && k == EM_A) && k < EM_R)
            e->maxlen = FLINT_MAX(e->maxlen, FLINT_MAX(e->anum[k].length, e->aden[k].length));
        e->blen = FLINT_MAX(e->blen, FLINT_MAX(e->anum[k].length, e->aden[k].length));
    }
    for (k = 0; k < 2; k++)
    {
        arb_poly_init(e->nz_q + k);
        arb_poly_set_fmpq_poly(e->nz_q + k, M->q[k == EM_NZ_NONE && e->deg == 2 ? 0 : 1], prec);
        e->blen = FLINT_MAX(e->blen, e->nz_q[k].length);
        e->nz_a[k] = -1;
    }
    e->zp = _arb_vec_init(e->maxlen);
    _box_init(e);
    for (k = 0; k < EM_RATIOS; k++)
        arb_init(e->nden + k);
    e->nhave = 0;
    arb_set_fmpq(e->logy, M->y, prec);
    arb_log(e->logy, e->logy, prec);
    arb_set(e->tau, tau);
    e->what = what;
    e->tau_inf = tau_inf;
    e->slow = 0;
    e->split = 1;
    e->fast = 1;
    e->ks2 = WORD_MAX;
    e->dsc2 = NULL;
    e->mmax = prec;
    e->evals = 0;
}

static void
_em_clear(em_t e)
{
    int k;
    for (k = 0; k < EM_RATIOS; k++)
        acb_poly_clear(e->num + k), acb_poly_clear(e->den + k),
        arb_poly_clear(e->anum + k), arb_poly_clear(e->aden + k),
        arb_clear(e->nden + k);
    _arb_vec_clear(e->zp, e->maxlen);
    arb_poly_clear(e->nz_q + 0); arb_poly_clear(e->nz_q + 1);
    _box_clear(e);
    arb_clear(e->logy); arb_clear(e->tau);
}

/* r = f t, coefficient by coefficient */
static void
_scal(acb_poly_t r, const acb_poly_t f, const arb_t t, slong prec)
{
    slong k;
    acb_poly_set(r, f);
    for (k = 0; k < r->length; k++)
        acb_mul_arb(r->coeffs + k, r->coeffs + k, t, prec);
}

/* r(u) = f(z + u) to O(u^len) */
static void
_poly_at(acb_poly_t r, const acb_poly_t f, const acb_t z, slong len, slong prec)
{
    acb_t c, d;
    acb_init(c); acb_init(d);
    if (len == 1 && mag_cmp_2exp_si(arb_radref(acb_realref(z)), -prec / 2) < 0
        && mag_cmp_2exp_si(arb_radref(acb_imagref(z)), -prec / 2) < 0)
    {
        acb_poly_evaluate(d, f, z, prec);            /* a point: Horner */
        acb_poly_set_acb(r, d);
    }
    else if (len == 1)
    {
        /* the centred form: the polynomial shifted to the ball's exact
           centre, then evaluated on the radius; Horner on the ball itself
           loses to the cancellation between the coefficients near the plane */
        acb_get_mid(c, z);
        acb_sub(d, z, c, prec);
        acb_poly_taylor_shift(r, f, c, prec);
        acb_poly_evaluate(d, r, d, prec);
        acb_poly_set_acb(r, d);
    }
    else
    {
        acb_poly_taylor_shift(r, f, z, prec);
        acb_poly_truncate(r, len);
    }
    acb_clear(c); acb_clear(d);
}

/* the index of f's dominant term at |z| = 2^lz: the largest
   log2 |f_i| + i lz, by exponents (within a factor 2: only the choice of
   form rests on it, never the enclosure) */
static slong
_dominant(const arb_poly_t f, double lz)
{
    slong i, a = 0;
    double best = -HUGE_VAL, v;
    for (i = 0; i < f->length; i++)
    {
        if (arb_is_zero(f->coeffs + i))
            continue;
        v = (double) arf_abs_bound_lt_2exp_si(arb_midref(f->coeffs + i)) + i * lz;
        if (v > best)
            best = v, a = i;
    }
    return a;
}

/* r = z^-a f(z) = f_a + sum_{i>a} f_i z^{i-a} + sum_{i<a} f_i (1/z)^{a-i},
   from the box's powers zp (of z) and w (of 1/z) */
static void
_laurent(acb_t r, const arb_poly_t f, slong a, const struct em_box_cache *c, slong prec)
{
    arb_t t;
    slong d = f->length - 1;
    acb_zero(r);
    if (d < 0)
        return;
    arb_init(t);
    arb_dot(acb_realref(r), f->coeffs + a, 0, f->coeffs + a + 1, 1, acb_realref(c->zp + 1), 2, d - a, prec);
    arb_dot(acb_imagref(r), NULL, 0, f->coeffs + a + 1, 1, acb_imagref(c->zp + 1), 2, d - a, prec);
    if (a > 0)
    {
        /* f_{a-1}, ..., f_0 against 1/z, ..., 1/z^a: stride -1 */
        arb_dot(t, acb_realref(r), 0, f->coeffs + a - 1, -1, acb_realref(c->w + 1), 2, a, prec);
        arb_swap(t, acb_realref(r));
        arb_dot(t, acb_imagref(r), 0, f->coeffs + a - 1, -1, acb_imagref(c->w + 1), 2, a, prec);
        arb_swap(t, acb_imagref(r));
    }
    arb_clear(t);
}

/* the powers z^i, (1/z)^i (i < blen) and log2 |mid z| of the box z, once a box */
static void
_box_powers(const em_t e, const acb_t z, slong prec)
{
    struct em_box_cache *c = e->box;
    double re, im;
    acb_t w;
    if (c->valid && c->prec == prec && acb_equal(c->z, z))
        return;
    acb_init(w);
    acb_inv(w, z, prec);
    _acb_vec_set_powers(c->w, w, e->blen, prec);
    acb_clear(w);
    _acb_vec_set_powers(c->zp, z, e->blen, prec);
    acb_set(c->z, z);
    re = arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR);
    im = arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR);
    c->lz = 0.5 * log2(re * re + im * im);
    c->prec = prec;
    c->valid = 1;
    c->have = 0;
}

/* ratio k on a wide ball z (excluding 0), as z^{a - b} (z^-a num(z))/(z^-b den(z))
   with a, b the indices of the dominant terms of num and den at |z|: each
   Laurent polynomial is its dominant coefficient up to O(r/|z|) for the
   roots r below |z| and O(|z|/r) for those above, however wide z is.  The
   reversed form (a, b the degrees) alone widened s = -(q1/q2) tau on a box
   of half-width 3e3 about 1.5e4 + 7e3 i to 160 where it varies by 12
   (b = 1e-6: roots near 1 and near 1/b) and bounded e^{x2} by e^{200}; the
   centred form needs z's radius small beside |z| for the denominator to
   exclude 0 */
static void
_ratio_box(acb_t r, const em_t e, int k, const acb_t z, slong prec)
{
    struct em_box_cache *c = e->box;
    slong a, b;
    _box_powers(e, z, prec);
    a = _dominant(e->anum + k, c->lz);
    b = _dominant(e->aden + k, c->lz);
    _laurent(r, e->anum + k, a, c, prec);
    if (!(c->have >> e->dsame[k] & 1))
    {
        _laurent(c->den + e->dsame[k], e->aden + k, b, c, prec);
        c->have |= 1 << e->dsame[k];
    }
    acb_div(r, r, c->den + e->dsame[k], prec);
    if (a > b)
        acb_mul(r, r, c->zp + (a - b), prec);        /* 1/z of a wide box may hold 0 */
    else if (a < b)
        acb_mul(r, r, c->w + (b - a), prec);
}

/* 1 when L = z^-a f(z)/f_a avoids (-inf, 0] on the ball z, f = e->nz_q[k]
   and a the index of its dominant term (e->nz_a[k], or the ball's own).
   On a lone ball this proves f != 0 on it.  Along the boundary of a
   rectangle in Re z > 0, with the same a on every box (_rect_bound), it
   proves f has no zero inside: L winds 0 times about 0 (the lower half of
   the boundary is the conjugate image, f being real), z^-a has neither
   zero nor pole inside, and by the argument principle neither has f. */
static int
_no_zero(const em_t e, int k, const acb_t z, slong prec)
{
    const arb_poly_struct *f = e->nz_q + k;
    acb_t L;
    slong a;
    int ok;
    acb_init(L);
    _box_powers(e, z, prec);
    a = e->nz_a[k] >= 0 ? e->nz_a[k] : _dominant(f, e->box->lz);
    _laurent(L, f, a, e->box, prec);
    if (arf_sgn(arb_midref(f->coeffs + a)) < 0)
        acb_neg(L, L);
    ok = arb_is_positive(acb_realref(L)) || !arb_contains_zero(acb_imagref(L));
    acb_clear(L);
    return ok;
}

/* ratio k at one ball z: by dominant terms on a wide box (_ratio_box), Horner in
   real arithmetic at a real point, in complex arithmetic elsewhere */
static void
_ratio_one(acb_t r, const em_t e, int k, const acb_t z, slong prec)
{
    if (mag_cmp_2exp_si(arb_radref(acb_realref(z)), -prec / 2) >= 0
        || mag_cmp_2exp_si(arb_radref(acb_imagref(z)), -prec / 2) >= 0)
        _ratio_box(r, e, k, z, prec);
    else if (arb_is_zero(acb_imagref(z)))
    {
        arb_t t;
        arb_init(t);
        arb_poly_evaluate(acb_realref(r), e->anum + k, acb_realref(z), prec);
        arb_poly_evaluate(t, e->aden + k, acb_realref(z), prec);
        arb_div(acb_realref(r), acb_realref(r), t, prec);
        arb_zero(acb_imagref(r));
        arb_clear(t);
    }
    else
    {
        acb_t t;
        acb_init(t);
        acb_poly_evaluate(r, e->num + k, z, prec);
        acb_poly_evaluate(t, e->den + k, z, prec);
        acb_div(r, r, t, prec);
        acb_clear(t);
    }
}

/* r(u) = ratio k at z + u to O(u^len), len >= 2 (the ends) */
static void
_ratio_at(acb_poly_t r, const em_t e, int k, const acb_t z, slong len, slong prec)
{
    acb_poly_t d;
    acb_poly_init(d);
    _poly_at(r, e->num + k, z, len, prec);
    _poly_at(d, e->den + k, z, len, prec);
    acb_poly_div_series(r, r, d, len, prec);
    acb_poly_clear(d);
}

/* The functions of the poles.  With x = s tau,
     e_j(x) = sum_{k>=0} x^k/(k+j)!:  e_0 = e^x, e_1 = (e^x - 1)/x, e_2 = (e^x - 1 - x)/x^2,
   entire; E_j(s) = tau^j e_j(s tau) is the inverse transform of 1/(s^j (s - s')) at s' = s,
   up to terms free of s.  On a ball with |x| <= 4 they are summed as series (the
   rest after the term u_K is at most 2 |u_K| once K >= 2|x|), so that a ball
   about a small x stays as narrow as the ball x: the closed forms would lose
   the cancellation in e^x - 1 to the ball's radius. */

#define EM_MAX_EVALS 8000                           /* then the direct sum is cheaper */
#define EM_MAX_DEPTH 6                              /* box subdivisions in _max_on */
#define EM_FIRST_CUTS 2                             /* in the first pass: then a thinner rectangle */

/* the first m >= 1 with m + 1 > c R (at most 16: R <= 4 here): from
   there on the series below shrink at least by half a term.  c R is
   rounded up and m + 1 is exact, so the comparison proves it */
static slong
_series_start(const mag_t R, ulong c)
{
    mag_t t, n;
    slong m;
    mag_init(t); mag_init(n);
    mag_mul_ui(t, R, c);
    for (m = 1; m < 16; m++)
    {
        mag_set_ui(n, (ulong) (m + 1));
        if (mag_cmp(t, n) < 0)
            break;
    }
    mag_clear(t); mag_clear(n);
    return m;
}

/* e_j on one ball (time.h) */
void
time_ej(acb_t r, const acb_t x, int j, slong prec)
{
    mag_t m, t;
    mag_init(m); mag_init(t);
    acb_get_mag(m, x);
    if (mag_cmp_2exp_si(m, 2) <= 0)
    {
        acb_t u;
        slong k, k0 = _series_start(m, 2);          /* |x|/(k+1) <= 1/2 from k0 on */
        acb_init(u);
        acb_one(u);
        for (k = 2; k <= j; k++)
            acb_div_ui(u, u, (ulong) k, prec);         /* 1/j! */
        acb_zero(r);
        for (k = 0; ; k++)
        {
            acb_get_mag(t, u);
            if (k >= k0 && mag_cmp_2exp_si(t, -prec - 4) < 0)
                break;
            acb_add(r, r, u, prec);                  /* x^k/(k+j)! */
            acb_mul(u, u, x, prec);
            acb_div_ui(u, u, (ulong) (k + j + 1), prec);
        }
        mag_mul_2exp_si(t, t, 1);
        acb_add_error_mag(r, t);
        acb_clear(u);
    }
    else if (j == 0)
        acb_exp(r, x, prec);
    else
    {
        acb_expm1(r, x, prec);
        if (j == 2)
            acb_sub(r, r, x, prec);
        acb_div(r, r, x, prec);
        if (j == 2)
            acb_div(r, r, x, prec);
    }
    mag_clear(m); mag_clear(t);
}

/* e_j of a power series x (len >= 2: the ends; one ball takes time_ej) */
static void
_ej(acb_poly_t r, const acb_poly_t x, int j, slong len, slong prec)
{
    acb_poly_exp_series(r, x, len, prec);
    if (j == 0)
        return;
    acb_poly_add_si(r, r, -1, prec);
    if (j == 2)
        acb_poly_sub(r, r, x, prec);
    acb_poly_div_series(r, r, x, len, prec);
    if (j == 2)
        acb_poly_div_series(r, r, x, len, prec);
}

/* The divided differences d_i = [x1, x2] e_i (i >= 0) and
   d_{-1} = [x1, x2] (x e^x), for i = j-1 and j, from the poles:
   d_0 = e^{x2} e_1(x1 - x2), d_i = (d_{i-1} - e_i(x2))/x1, d_{-1} = e^{x2} + x1 d_0,
   x1 the larger pole (x e_i = e_{i-1} - 1/(i-1)!, and Leibniz's rule) */
static void
_d_poles(acb_poly_t dm, acb_poly_t dj, const acb_poly_t x1, const acb_poly_t x2, int j, slong len, slong prec)
{
    acb_poly_t t, E2;
    int i;
    acb_poly_init(t); acb_poly_init(E2);
    acb_poly_sub(t, x1, x2, prec);
    _ej(dj, t, 1, len, prec);
    _ej(E2, x2, 0, len, prec);
    acb_poly_mullow(dj, dj, E2, len, prec);          /* d_0 */
    acb_poly_mullow(dm, x1, dj, len, prec);
    acb_poly_add(dm, dm, E2, prec);                  /* d_{-1} */
    for (i = 1; i <= j; i++)
    {
        acb_poly_swap(dm, dj);                       /* d_{i-1} */
        _ej(t, x2, i, len, prec);
        acb_poly_sub(dj, dm, t, prec);
        acb_poly_div_series(dj, dj, x1, len, prec);
    }
    acb_poly_clear(t); acb_poly_clear(E2);
}

/* The same from the symmetric functions s = x1 + x2, p = x1 x2 on one ball,
   no root taken: d_i = sum_{m>=0} h_m/(m+1+i)!, h_m = sum_{a+b=m} x1^a x2^b,
   h_0 = 1, h_1 = s, h_m = s h_{m-1} - p h_{m-2}; |h_m| <= (m+1) R^m with R a
   bound of |x1|, |x2|, so for R <= 4 and K >= 16 the rest after the term K is
   at most twice the bound (K+1) R^K/(K+1+i)! of that term */
static void
_d_sym(acb_t dm, acb_t dj, const acb_t s, const acb_t p, const mag_t R, int j, slong prec)
{
    acb_t h0, h1, t;
    arb_t f[2];                                      /* 1/(m+1+i)! for i = j-1, j */
    mag_t b, Rm;
    acb_struct *d[2];
    slong m, m0, i, k;
    acb_init(h0); acb_init(h1); acb_init(t); arb_init(f[0]); arb_init(f[1]);
    mag_init(b); mag_init(Rm);
    d[0] = dm; d[1] = dj;
    for (k = 0; k < 2; k++)
    {
        i = j - 1 + k;
        arb_one(f[k]);
        for (m = 2; m <= i + 1; m++)
            arb_div_ui(f[k], f[k], (ulong) m, prec);  /* 1/(1+i)! */
        acb_zero(d[k]);
    }
    acb_zero(h0);
    acb_one(h1);                                     /* h_{-1} = 0, h_0 = 1 */
    mag_one(Rm);
    m0 = _series_start(R, 4);                       /* 2R/(m+1) <= 1/2 from m0 on */
    for (m = 0; ; m++)
    {
        /* the bound (m+1) R^m/(m+1+i)! of term m, for the larger i = j-1 */
        arb_get_mag(b, f[0]);
        mag_mul(b, b, Rm);
        mag_mul_ui(b, b, (ulong) (m + 1));
        if (m >= m0 && mag_cmp_2exp_si(b, -prec - 4) < 0)
            break;
        for (k = 0; k < 2; k++)
            acb_addmul_arb(d[k], h1, f[k], prec);
        arb_swap(f[0], f[1]);                        /* 1/(m+1+j)! is the next f[0] */
        arb_div_ui(f[1], f[0], (ulong) (m + 2 + j), prec);
        acb_mul(t, h1, s, prec);
        acb_submul(t, h0, p, prec);                  /* h_{m+1} */
        acb_swap(h0, h1);
        acb_swap(h1, t);
        mag_mul(Rm, Rm, R);
    }
    mag_mul_2exp_si(b, b, 1);
    acb_add_error_mag(dm, b);
    acb_add_error_mag(dj, b);                        /* d_j's terms are smaller */
    acb_clear(h0); acb_clear(h1); acb_clear(t); arb_clear(f[0]); arb_clear(f[1]);
    mag_clear(b); mag_clear(Rm);
}

/* Two poles s1, s2 of Q = q2 (s - s1)(s - s2): the inverse transform of
   P/(s^j Q) is (1/q2) [s1, s2] of P(s) E_j(s) (the partial fractions; the
   terms free of s drop out), and with x = s tau, P = p1 x/tau + p0 and
   x e_j = e_{j-1} - const,
     f_j = (tau^j/q2) (p0 tau d_j + p1 d_{j-1}),
   j = 0 the kernel, 1 the step, 2 its integral: entire in the poles, so
   right at a double pole too.  On one ball with small poles, d from the
   symmetric functions -q1 tau/q2, q0 tau^2/q2 (no root); else from the poles,
   t = -q1 - sqrt(D) with the root along q1, x1 = t tau/(2 q2) the larger and
   x2 = 2 q0 tau/t, both without cancellation. */
static void
_f_quad(acb_poly_t f, const em_t e, const acb_t z, slong len, slong prec)
{
    acb_poly_t sg, pi, A, B, w, x1, x2, dm, dj;
    acb_t c, d, tj;
    mag_t R, m;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2;
    acb_poly_init(sg); acb_poly_init(pi); acb_poly_init(A); acb_poly_init(B); acb_poly_init(w);
    acb_poly_init(x1); acb_poly_init(x2); acb_poly_init(dm); acb_poly_init(dj);
    acb_init(c); acb_init(d); acb_init(tj); mag_init(R); mag_init(m);
    acb_poly_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_at(f, e, EM_C, z, len, prec);     /* step(inf) = p0/q0 */
        goto cleanup;
    }
    /* s = x1 + x2 = -(q1/q2) tau, p = x1 x2 = (q0/q2) tau^2 */
    _ratio_at(sg, e, EM_S, z, len, prec);
    _scal(sg, sg, e->tau, prec);
    acb_poly_neg(sg, sg);
    _ratio_at(pi, e, EM_P, z, len, prec);
    _scal(pi, pi, e->tau, prec);
    _scal(pi, pi, e->tau, prec);
    {
        /* x1 = s (1 + sqrt(w))/2, w = D/q1^2 = (x1 - x2)^2/s^2, the root of
           real part >= 0 or, for w left of the imaginary axis, i sqrt(-w):
           the principal root's cut stays away from the ball either way
           (near it both roots are equally good); x2 = p/x1 */
        _ratio_at(w, e, EM_W, z, len, prec);
        acb_poly_get_coeff_acb(c, w, 0);
        if (arf_sgn(arb_midref(acb_realref(c))) < 0)
        {
            acb_poly_neg(w, w);
            acb_poly_sqrt_series(w, w, len, prec);
            acb_onei(c);
            acb_poly_scalar_mul(w, w, c, prec);
        }
        else
            acb_poly_sqrt_series(w, w, len, prec);
        acb_poly_add_si(w, w, 1, prec);
        acb_poly_mullow(x1, sg, w, len, prec);
        acb_poly_scalar_mul_2exp_si(x1, x1, -1);
        acb_poly_div_series(x2, pi, x1, len, prec);
        _d_poles(dm, dj, x1, x2, j, len, prec);
    }
    /* tau^j (tau (p0/q2) d_j + (p1/q2) d_{j-1}) */
    _ratio_at(A, e, EM_A, z, len, prec);
    _ratio_at(B, e, EM_B, z, len, prec);
    acb_poly_mullow(dj, dj, B, len, prec);
    _scal(dj, dj, e->tau, prec);
    acb_poly_mullow(dm, dm, A, len, prec);
    acb_poly_add(f, dj, dm, prec);
    acb_set_arb(tj, e->tau);
    acb_pow_ui(tj, tj, (ulong) j, prec);
    acb_poly_scalar_mul(f, f, tj, prec);
cleanup:
    acb_poly_clear(sg); acb_poly_clear(pi); acb_poly_clear(A); acb_poly_clear(B); acb_poly_clear(w);
    acb_poly_clear(x1); acb_poly_clear(x2); acb_poly_clear(dm); acb_poly_clear(dj);
    acb_clear(c); acb_clear(d); acb_clear(tj); mag_clear(R); mag_clear(m);
}

/* one pole s1 = -q0/q1 (a bending-only membrane, Q = q1 s + q0, P = p0):
   f_j = (p0/q1) tau^j e_j(s1 tau) */
static void
_f_linear(acb_poly_t f, const em_t e, const acb_t z, slong len, slong prec)
{
    acb_poly_t x, A;
    acb_t tj;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2;
    acb_poly_init(x); acb_poly_init(A);
    acb_init(tj);
    acb_poly_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_at(f, e, EM_C, z, len, prec);
    }
    else
    {
        _ratio_at(x, e, EM_S, z, len, prec);
        acb_poly_neg(x, x);
        _scal(x, x, e->tau, prec);
        _ej(f, x, j, len, prec);
        _ratio_at(A, e, EM_A, z, len, prec);
        acb_poly_mullow(f, f, A, len, prec);
        acb_set_arb(tj, e->tau);
        acb_pow_ui(tj, tj, (ulong) j, prec);
        acb_poly_scalar_mul(f, f, tj, prec);
    }
    acb_poly_clear(x); acb_poly_clear(A);
    acb_clear(tj);
}

/* f_z(tau) at one ball z (a box, or a point off the real axis), in
   scalars: _f_quad's and _f_linear's formulas at len 1, and for two small
   poles (R = |s| + sqrt|p| <= 4, R bounding |x1|, |x2|) the symmetric
   series _d_sym, which keeps a box about small poles narrow */
/* T_i(x1) + e_i(x2), i >= -1: T_i(x) = sum_{k<i} x^{k-i}/k! from v1 = 1/x1,
   e_{-1}(x) = x e^x */
static void
_slow_term(acb_t d, const acb_t v1, const acb_t x2, int i, slong prec)
{
    acb_t t;
    acb_init(t);
    if (i < 0)
    {
        acb_exp(d, x2, prec);
        acb_mul(d, d, x2, prec);
    }
    else
        time_ej(d, x2, i, prec);
    if (i >= 1)
        acb_add(d, d, v1, prec);
    if (i == 2)
    {
        acb_sqr(t, v1, prec);
        acb_add(d, d, t, prec);
    }
    acb_clear(t);
}

/* Past the modes where the fast pole's e^{x1} has died out, the summand is
   split, F = F_slow + F_fast, F_fast the fast pole's exponential term
   (docs/time-domain.md, "The fast pole"):
     d_i = [x1, x2] e_i = d_i^slow + e^{x1} x1^{-i}/(x1 - x2),
     d_i^slow = -(T_i(x1) + e_i(x2))/(x1 - x2),  T_i(x) = sum_{k<i} x^{k-i}/k!,
   and e_{-1}(x) = x e^x.  On a box the poles come from the ratios
   u = q0 q2/q1^2, V = q2/q1, r = q0/q1 (all moderate where s = x1 + x2
   grows like n^3 and a wide box encloses s badly): with c = sqrt(1 - 4u),
     1/x1 = -2V/(tau (1 + c)),  x2 = -2 r tau/(1 + c),  x1 - x2 = -c tau/V.
   0 unless q1 has no zero (_no_zero) and 1 - 4u avoids (-inf, 0] on the
   box: the conditions under which F_slow is analytic on a rectangle whose
   boundary they hold on */
static int
_slow_poles(acb_t c, acb_t v1, acb_t x2, const em_t e, const acb_t z, slong prec)
{
    acb_t t;
    int ok;
    acb_init(t);
    _ratio_one(t, e, EM_U, z, prec);
    acb_mul_2exp_si(t, t, 2);
    acb_sub_ui(c, t, 1, prec);
    acb_neg(c, c);                                   /* 1 - 4u */
    ok = (arb_is_positive(acb_realref(c)) || !arb_contains_zero(acb_imagref(c)))
         && _no_zero(e, EM_NZ_SLOW, z, prec);
    if (ok)
    {
        _ratio_one(v1, e, EM_V, z, prec);            /* V = q2/q1 */
        acb_sqrt(c, c, prec);                        /* off the cut: the principal root, Re c > 0 */
        acb_add_ui(t, c, 1, prec);
        acb_inv(t, t, prec);
        acb_mul_2exp_si(t, t, 1);                    /* 2/(1 + c) */
        acb_mul(v1, v1, t, prec);
        acb_div_arb(v1, v1, e->tau, prec);
        acb_neg(v1, v1);
        _ratio_one(x2, e, EM_R, z, prec);
        acb_mul(x2, x2, t, prec);
        acb_mul_arb(x2, x2, e->tau, prec);
        acb_neg(x2, x2);
    }
    acb_clear(t);
    return ok;
}

/* f_slow on a box: with d_i^slow = (V/(c tau)) (T_i + e_i(x2)),
     f_slow = (tau^{j-1}/c) [tau (p0/q1) (T_j + e_j) + (p1/q1) (T_{j-1} + e_{j-1})];
   not finite when _slow_poles refuses the box */
static void
_f_slow(acb_t f, const em_t e, const acb_t z, int j, slong prec)
{
    acb_t c, v1, x2, t, a;
    int i;
    acb_init(c); acb_init(v1); acb_init(x2); acb_init(t); acb_init(a);
    if (!_slow_poles(c, v1, x2, e, z, prec))
        acb_indeterminate(f);
    else
    {
        _slow_term(t, v1, x2, j, prec);
        _ratio_one(a, e, EM_AL, z, prec);
        acb_mul(f, t, a, prec);
        acb_mul_arb(f, f, e->tau, prec);
        _slow_term(t, v1, x2, j - 1, prec);
        _ratio_one(a, e, EM_BE, z, prec);
        acb_addmul(f, t, a, prec);
        acb_div(f, f, c, prec);
        for (i = 0; i < j; i++)
            acb_mul_arb(f, f, e->tau, prec);
        acb_div_arb(f, f, e->tau, prec);
    }
    acb_clear(c); acb_clear(v1); acb_clear(x2); acb_clear(t); acb_clear(a);
}

/* F_fast = y^z f_fast on the box z,
     f_fast = tau^j e^{x1} x1^{-j} (tau p0/q2 + (p1/q2) x1)/(x1 - x2)
            = -(tau^{j-1}/c) e^{x1} x1^{-j} (tau p0/q1 + (p1/q1) x1);
   0 when _slow_poles refuses the box or the value is not finite */
static int
_f_fast(acb_t t, const em_t e, const acb_t z, slong prec)
{
    acb_t c, v1, x2, x1, a;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i, ok;
    acb_init(c); acb_init(v1); acb_init(x2); acb_init(x1); acb_init(a);
    ok = _slow_poles(c, v1, x2, e, z, prec);
    if (ok)
    {
        acb_inv(x1, v1, prec);
        _ratio_one(a, e, EM_AL, z, prec);
        acb_mul_arb(t, a, e->tau, prec);
        _ratio_one(a, e, EM_BE, z, prec);
        acb_addmul(t, a, x1, prec);                  /* tau p0/q1 + (p1/q1) x1 */
        for (i = 0; i < j; i++)
            acb_mul(t, t, v1, prec);
        acb_exp(a, x1, prec);
        acb_mul(t, t, a, prec);
        acb_div(t, t, c, prec);
        acb_neg(t, t);
        for (i = 1; i < j; i++)
            acb_mul_arb(t, t, e->tau, prec);
        if (j == 0)
            acb_div_arb(t, t, e->tau, prec);
        acb_mul_arb(a, z, e->logy, prec);            /* y^z */
        acb_exp(a, a, prec);
        acb_mul(t, t, a, prec);
        ok = acb_is_finite(t);
    }
    acb_clear(c); acb_clear(v1); acb_clear(x2); acb_clear(x1); acb_clear(a);
    return ok;
}

/* x1 = s (1 + sqrt w)/2 on a ball, w = D/q1^2 (destroyed), the root of
   real part >= 0 or, for w left of the imaginary axis, i sqrt(-w): the
   principal root's cut stays away from the ball either way (near it both
   roots serve: the pair is the same) */
static void
_larger_pole(acb_t x1, const acb_t s, acb_t w, slong prec)
{
    if (arf_sgn(arb_midref(acb_realref(w))) < 0)
    {
        acb_neg(w, w);
        acb_sqrt(w, w, prec);
        acb_mul_onei(w, w);
    }
    else
        acb_sqrt(w, w, prec);
    acb_add_ui(w, w, 1, prec);
    acb_mul(x1, s, w, prec);
    acb_mul_2exp_si(x1, x1, -1);
}

/* Both poles dead (docs/time-domain.md, "Both poles dead"): with
   e_i(x) = e^x x^{-i} - T_i(x), d_i = D_i + [x1, x2](-T_i), D_i =
   [x1, x2](e^x x^{-i}), and [x1, x2](-T_i) = 0, 0, 1/p, s/p^2 + 1/p for
   i = -1, 0, 1, 2 (s = x1 + x2, p = x1 x2).  So F = F_none + F_exp with
     f_none = 0 (kernel), p0/q0 (step), tau p0/q0 + p1/q0 - p0 q1/q0^2 (integral),
   rational in n (one pole: the same without p1), and F_exp = y^n tau^j
   [tau (p0/q2) D_j + (p1/q2) D_{j-1}] (one pole: y^n (p0/q1) tau^j e^x x^{-j}).
   1 when the box passes the check under which F_none is analytic on a
   rectangle whose boundary boxes pass it: q0 (one pole: q1) has no zero
   inside (_no_zero), and the denominators of p0/q0, p0 q1/q0^2, p1/q0
   divide q0 or q0^2.  (q0/q2 off (-inf, 0], the check before, is
   z^{d0-d2} times a constant above q2's roots and turns with arg z: at
   b = 1e-6, tau = 1e3 its image crossed the negative axis on the margins
   x_j/2, and F_none's pieces took two sub-pieces each.)  t becomes q0/q2
   (one pole: q0/q1, EM_S) on the box */
static int
_none_check(acb_t t, const em_t e, const acb_t z, slong prec)
{
    _ratio_one(t, e, e->deg == 2 ? EM_P : EM_S, z, prec);
    return _no_zero(e, EM_NZ_NONE, z, prec);
}

static void
_f_none(acb_t f, const em_t e, const acb_t z, int j, slong prec)
{
    acb_t t;
    acb_init(t);
    acb_zero(f);
    if (!_none_check(t, e, z, prec))
        acb_indeterminate(f);
    else if (j >= 1)
    {
        _ratio_one(f, e, EM_C, z, prec);             /* p0/q0 */
        if (j == 2)
        {
            acb_mul_arb(f, f, e->tau, prec);
            _ratio_one(t, e, EM_N1, z, prec);
            acb_sub(f, f, t, prec);
            if (e->deg == 2)
            {
                _ratio_one(t, e, EM_N2, z, prec);
                acb_add(f, f, t, prec);
            }
        }
    }
    acb_clear(t);
}

/* r >= |F_exp| on the ball z, by Hermite-Genocchi, D_i = int_0^1
   g_i'(x2 + v (x1 - x2)) dv with g_i(x) = e^x x^{-i}:
   |g_i'(x)| = |e^x x^{-i} (1 - i/x)| <= e^rho L^{-i} (1 + i/L) (i >= 0),
   |g_{-1}'(x)| = |e^x (1 + x)| <= e^rho (1 + U) on the segment, with
   rho >= Re of both poles (< 0), L = -rho <= |x| and U >= |x| there (any
   labelling of the poles: the pair is the same).  0 unless rho < 0 and
   the box passes _none_check (then F_exp = F - F_none is analytic on it). */
static int
_exp_mag(mag_t r, const em_t e, const acb_t z, slong prec)
{
    acb_t s, p, w, x1, x2, a;
    arb_t u;
    arf_t rho;
    mag_t L, U, h0, h1, t, E;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i, ok;
    acb_init(s); acb_init(p); acb_init(w); acb_init(x1); acb_init(x2); acb_init(a);
    arb_init(u); arf_init(rho);
    mag_init(L); mag_init(U); mag_init(h0); mag_init(h1); mag_init(t); mag_init(E);
    /* the check's ratio is q0/q2 (two poles) or q0/q1 (one), taken once */
    ok = !e->tau_inf && _none_check(p, e, z, prec);
    if (!ok)
        goto cleanup;
    if (e->deg == 2)
        _ratio_one(s, e, EM_S, z, prec);
    else
        acb_set(s, p);
    acb_mul_arb(s, s, e->tau, prec);
    acb_neg(s, s);                                   /* one pole: x = -(q0/q1) tau */
    if (e->deg == 2)
    {
        acb_mul_arb(p, p, e->tau, prec);
        acb_mul_arb(p, p, e->tau, prec);
        _ratio_one(w, e, EM_W, z, prec);             /* the poles s (1 +- sqrt w)/2 */
        _larger_pole(x1, s, w, prec);
        if (acb_contains_zero(x1))
            acb_sub(x2, s, x1, prec);
        else
            acb_div(x2, p, x1, prec);                /* without s - x1's cancellation */
    }
    else
        acb_set(x1, s), acb_set(x2, s);
    arb_set(u, acb_realref(x1));
    arb_union(u, u, acb_realref(x2), prec);
    arb_get_ubound_arf(rho, u, prec);
    ok = arf_sgn(rho) < 0 && arf_is_finite(rho);
    if (!ok)
        goto cleanup;
    arf_get_mag_lower(L, rho);                       /* |rho| */
    acb_get_mag(U, x1);
    acb_get_mag(t, x2);
    mag_max(U, U, t);
    arb_set_arf(u, rho);
    arb_exp(u, u, prec);
    arb_get_mag(E, u);                               /* e^rho */
    /* h(i) for i = j and j - 1 */
    for (i = j - 1; i <= j; i++)
    {
        mag_struct *h = i == j ? h1 : h0;
        if (i < 0)
            mag_add_ui(h, U, 1);
        else
        {
            mag_one(h);
            if (i > 0)
            {
                mag_set_ui(t, (ulong) i);
                mag_div(t, t, L);                    /* i/L, rounded up */
                mag_add_ui(h, t, 1);
                mag_one(t);
                mag_div(t, t, L);
                mag_pow_ui(t, t, (ulong) i);         /* L^{-i} */
                mag_mul(h, h, t);
            }
        }
    }
    if (e->deg == 2)
    {
        _ratio_one(a, e, EM_B, z, prec);             /* tau |p0/q2| h(j) + |p1/q2| h(j-1) */
        acb_get_mag(t, a);
        mag_mul(t, t, h1);
        arb_get_mag(L, e->tau);
        mag_mul(r, t, L);
        _ratio_one(a, e, EM_A, z, prec);
        acb_get_mag(t, a);
        mag_mul(t, t, h0);
        mag_add(r, r, t);
    }
    else
    {
        _ratio_one(a, e, EM_A, z, prec);             /* |p0/q1| h(j) */
        acb_get_mag(r, a);
        mag_mul(r, r, h1);
    }
    mag_mul(r, r, E);
    arb_get_mag(t, e->tau);
    for (i = 0; i < j; i++)
        mag_mul(r, r, t);
    acb_mul_arb(a, z, e->logy, prec);                /* |y^z| */
    acb_exp(a, a, prec);
    acb_get_mag(t, a);
    mag_mul(r, r, t);
    ok = mag_is_finite(r);
cleanup:
    acb_clear(s); acb_clear(p); acb_clear(w); acb_clear(x1); acb_clear(x2); acb_clear(a);
    arb_clear(u); arf_clear(rho);
    mag_clear(L); mag_clear(U); mag_clear(h0); mag_clear(h1); mag_clear(t); mag_clear(E);
    return ok;
}

/* r >= |F - F_slow| (e->fast 1) or |F - F_none| (2) on the box z (one
   evaluation); 0 when not finite */
static int
_fast_mag(mag_t r, em_t e, const acb_t z, slong prec)
{
    acb_t t;
    int ok;
    acb_init(t);
    e->evals++;
    if (e->fast == 2)
        ok = _exp_mag(r, e, z, prec);
    else
    {
        ok = _f_fast(t, e, z, prec);
        if (ok)
            acb_get_mag(r, t);
    }
    acb_clear(t);
    return ok;
}

static void
_f_one(acb_t f, const em_t e, const acb_t z, slong prec)
{
    acb_t sg, pi, w, x1, x2, dm, dj, t, E2;
    mag_t R, m;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i;
    acb_init(sg); acb_init(pi); acb_init(w); acb_init(x1); acb_init(x2);
    acb_init(dm); acb_init(dj); acb_init(t); acb_init(E2);
    mag_init(R); mag_init(m);
    acb_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_one(f, e, EM_C, z, prec);         /* step(inf) = p0/q0 */
        goto cleanup;
    }
    if (e->slow == 1 && e->deg == 2)
    {
        _f_slow(f, e, z, j, prec);
        goto cleanup;
    }
    if (e->slow == 2)
    {
        _f_none(f, e, z, j, prec);
        goto cleanup;
    }
    _ratio_one(sg, e, EM_S, z, prec);
    acb_mul_arb(sg, sg, e->tau, prec);
    acb_neg(sg, sg);
    if (e->deg == 1)
    {
        /* one pole s1 = -q0/q1: f_j = (p0/q1) tau^j e_j(s1 tau) */
        time_ej(f, sg, j, prec);
        _ratio_one(t, e, EM_A, z, prec);
        acb_mul(f, f, t, prec);
        goto powers;
    }
    _ratio_one(pi, e, EM_P, z, prec);
    acb_mul_arb(pi, pi, e->tau, prec);
    acb_mul_arb(pi, pi, e->tau, prec);
    acb_get_mag(R, sg);
    acb_get_mag(m, pi);
    mag_sqrt(m, m);
    mag_add(R, R, m);
    /* the series for R <= 1; above, |x1| >= max(|s|/2, sqrt|p|) >= R/3 >
       1/3, and a division by x1 loses at most log2(3 (i+1)) <= 3 bits, where
       the series would take up to 40 complex steps (a third of a box) */
    if (mag_cmp_2exp_si(R, 0) <= 0)
        _d_sym(dm, dj, sg, pi, R, j, prec);
    else
    {
        /* x1 = s (1 + sqrt w)/2 with the root as in _f_quad, x2 = p/x1 */
        _ratio_one(w, e, EM_W, z, prec);
        _larger_pole(x1, sg, w, prec);
        acb_div(x2, pi, x1, prec);
        /* _d_poles: d_0 = e^{x2} e_1(x1 - x2), d_{-1} = e^{x2} + x1 d_0,
           d_i = (d_{i-1} - e_i(x2))/x1 */
        acb_sub(t, x1, x2, prec);
        time_ej(dj, t, 1, prec);
        acb_exp(E2, x2, prec);
        acb_mul(dj, dj, E2, prec);
        acb_mul(dm, x1, dj, prec);
        acb_add(dm, dm, E2, prec);
        for (i = 1; i <= j; i++)
        {
            acb_swap(dm, dj);
            time_ej(t, x2, i, prec);
            acb_sub(dj, dm, t, prec);
            acb_div(dj, dj, x1, prec);
        }
    }
    /* tau (p0/q2) d_j + (p1/q2) d_{j-1} */
    _ratio_one(t, e, EM_B, z, prec);
    acb_mul(dj, dj, t, prec);
    acb_mul_arb(dj, dj, e->tau, prec);
    _ratio_one(t, e, EM_A, z, prec);
    acb_mul(dm, dm, t, prec);
    acb_add(f, dj, dm, prec);
powers:
    for (i = 0; i < j; i++)
        acb_mul_arb(f, f, e->tau, prec);             /* tau^j */
cleanup:
    acb_clear(sg); acb_clear(pi); acb_clear(w); acb_clear(x1); acb_clear(x2);
    acb_clear(dm); acb_clear(dj); acb_clear(t); acb_clear(E2);
    mag_clear(R); mag_clear(m);
}

/* F(z + u) = y^{z+u} f_{z+u}(tau) to O(u^len) in F[0..len-1]; 1 when every
   coefficient is finite */
/* The ends in real arithmetic: at the real integer points N0 and X the
   series of _f_quad and _f_linear have real coefficients when the poles
   are real there (w >= 0), and real power series cost a third of complex
   ones (at b = 1e-6, 9.6 M of 103 M instructions went to the two ends).
   The same formulas, step for step; 0 (take the complex ones) when the
   poles are not proved real. */

/* r(u) = ratio k at the real point z + u to O(u^len) */
static void
_ratio_at_real(arb_poly_t r, const em_t e, int k, const arb_t z, slong len, slong prec)
{
    arb_poly_t d;
    arb_poly_init(d);
    arb_poly_taylor_shift(r, e->anum + k, z, prec);
    arb_poly_truncate(r, len);
    arb_poly_taylor_shift(d, e->aden + k, z, prec);
    arb_poly_truncate(d, len);
    arb_poly_div_series(r, r, d, len, prec);
    arb_poly_clear(d);
}

/* _ej for a real series */
static void
_ej_rser(arb_poly_t r, const arb_poly_t x, int j, slong len, slong prec)
{
    arb_poly_exp_series(r, x, len, prec);
    if (j == 0)
        return;
    arb_poly_add_si(r, r, -1, prec);
    if (j == 2)
        arb_poly_sub(r, r, x, prec);
    arb_poly_div_series(r, r, x, len, prec);
    if (j == 2)
        arb_poly_div_series(r, r, x, len, prec);
}

/* _f_quad (two poles) or _f_linear (one) at a real point, real poles */
static int
_f_series_real(arb_poly_t f, const em_t e, const arb_t z, slong len, slong prec)
{
    arb_poly_t sg, pi, w, x1, x2, dm, dj, t, E2;
    arb_t tj;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i, ok = 1;
    arb_poly_init(sg); arb_poly_init(pi); arb_poly_init(w); arb_poly_init(x1); arb_poly_init(x2);
    arb_poly_init(dm); arb_poly_init(dj); arb_poly_init(t); arb_poly_init(E2);
    arb_init(tj);
    arb_poly_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_at_real(f, e, EM_C, z, len, prec);    /* step(inf) = p0/q0 */
        goto cleanup;
    }
    _ratio_at_real(sg, e, EM_S, z, len, prec);
    arb_poly_scalar_mul(sg, sg, e->tau, prec);
    arb_poly_neg(sg, sg);
    if (e->deg == 1)
    {
        _ej_rser(f, sg, j, len, prec);                   /* (p0/q1) tau^j e_j(s1 tau) */
        _ratio_at_real(t, e, EM_A, z, len, prec);
        arb_poly_mullow(f, f, t, len, prec);
        goto powers;
    }
    _ratio_at_real(pi, e, EM_P, z, len, prec);
    arb_poly_scalar_mul(pi, pi, e->tau, prec);
    arb_poly_scalar_mul(pi, pi, e->tau, prec);
    _ratio_at_real(w, e, EM_W, z, len, prec);
    ok = w->length > 0 && arb_is_positive(w->coeffs);    /* real poles, distinct */
    if (!ok)
        goto cleanup;
    arb_poly_sqrt_series(w, w, len, prec);
    arb_poly_add_si(w, w, 1, prec);
    arb_poly_mullow(x1, sg, w, len, prec);
    arb_poly_scalar_mul_2exp_si(x1, x1, -1);
    arb_poly_div_series(x2, pi, x1, len, prec);
    /* _d_poles */
    arb_poly_sub(t, x1, x2, prec);
    _ej_rser(dj, t, 1, len, prec);
    _ej_rser(E2, x2, 0, len, prec);
    arb_poly_mullow(dj, dj, E2, len, prec);              /* d_0 */
    arb_poly_mullow(dm, x1, dj, len, prec);
    arb_poly_add(dm, dm, E2, prec);                      /* d_{-1} */
    for (i = 1; i <= j; i++)
    {
        arb_poly_swap(dm, dj);
        _ej_rser(t, x2, i, len, prec);
        arb_poly_sub(dj, dm, t, prec);
        arb_poly_div_series(dj, dj, x1, len, prec);
    }
    _ratio_at_real(pi, e, EM_A, z, len, prec);
    _ratio_at_real(w, e, EM_B, z, len, prec);
    arb_poly_mullow(dj, dj, w, len, prec);
    arb_poly_scalar_mul(dj, dj, e->tau, prec);
    arb_poly_mullow(dm, dm, pi, len, prec);
    arb_poly_add(f, dj, dm, prec);
powers:
    arb_pow_ui(tj, e->tau, (ulong) j, prec);
    arb_poly_scalar_mul(f, f, tj, prec);
cleanup:
    arb_poly_clear(sg); arb_poly_clear(pi); arb_poly_clear(w); arb_poly_clear(x1); arb_poly_clear(x2);
    arb_poly_clear(dm); arb_poly_clear(dj); arb_poly_clear(t); arb_poly_clear(E2);
    arb_clear(tj);
    return ok;
}

/* F's Taylor coefficients at a real point in real arithmetic, 0 when the
   poles are not proved real there */
static int
_em_series_real(acb_ptr F, em_t e, const arb_t z, slong len, slong prec)
{
    arb_poly_t f, Y;
    slong k;
    int ok;
    arb_poly_init(f); arb_poly_init(Y);
    ok = _f_series_real(f, e, z, len, prec);
    if (ok)
    {
        arb_poly_set_coeff_arb(Y, 0, z);
        arb_poly_set_coeff_si(Y, 1, 1);
        arb_poly_scalar_mul(Y, Y, e->logy, prec);       /* (z + u) log y */
        arb_poly_exp_series(Y, Y, len, prec);
        arb_poly_mullow(f, f, Y, len, prec);
        for (k = 0; k < len; k++)
        {
            arb_poly_get_coeff_arb(acb_realref(F + k), f, k);
            arb_zero(acb_imagref(F + k));
            ok = ok && arb_is_finite(acb_realref(F + k));
        }
    }
    arb_poly_clear(f); arb_poly_clear(Y);
    return ok;
}

static int
_em_series(acb_ptr F, em_t e, const acb_t z, slong len, slong prec)
{
    acb_poly_t f, Y;
    slong k;
    int ok = 1;
    e->evals++;
    if (len == 1)
    {
        acb_t Z;
        acb_init(Z);
        _f_one(F, e, z, prec);
        acb_mul_arb(Z, z, e->logy, prec);
        acb_exp(Z, Z, prec);
        acb_mul(F, F, Z, prec);
        acb_clear(Z);
        return acb_is_finite(F);
    }
    if (arb_is_zero(acb_imagref(z)) && arb_is_exact(acb_realref(z))
        && _em_series_real(F, e, acb_realref(z), len, prec))
        return 1;
    acb_poly_init(f); acb_poly_init(Y);
    if (e->deg == 2)
        _f_quad(f, e, z, len, prec);
    else
        _f_linear(f, e, z, len, prec);
    acb_poly_set_coeff_acb(Y, 0, z);
    acb_poly_set_coeff_si(Y, 1, 1);
    _scal(Y, Y, e->logy, prec);                      /* (z + u) log y */
    acb_poly_exp_series(Y, Y, len, prec);
    acb_poly_mullow(f, f, Y, len, prec);
    for (k = 0; k < len; k++)
    {
        acb_poly_get_coeff_acb(F + k, f, k);
        ok = ok && acb_is_finite(F + k);
    }
    acb_poly_clear(f); acb_poly_clear(Y);
    return ok;
}

/* At a real point (a Gauss-Legendre node) the same in real arithmetic,
   where it can be: every ratio and, for two real poles, every pole is real,
   and a complex product costs three or four real ones.  0 when the poles
   are not proved real (a complex pair, or a discriminant whose sign the
   ball leaves open): the caller then takes _em_series. */

/* ratio k at the real point z, from its powers zp[0..]: one dot product a
   polynomial (one rounding each, where Horner rounds twice a step) */
static void
_poly_dot(arb_t r, const arb_poly_t f, arb_srcptr zp, slong prec)
{
    if (f->length == 0)
        arb_zero(r);
    else
        arb_dot(r, f->coeffs, 0, f->coeffs + 1, 1, zp + 1, 1, f->length - 1, prec);
}

/* ratio k at the node whose powers are e->zp, a denominator shared by
   several ratios computed once (e->nhave, which _em_real clears) */
static void
_ratio_real(arb_t r, em_t e, int k, slong prec)
{
    int d = e->dsame[k];
    _poly_dot(r, e->anum + k, e->zp, prec);
    if (!(e->nhave >> d & 1))
    {
        _poly_dot(e->nden + d, e->aden + k, e->zp, prec);
        e->nhave |= 1 << d;
    }
    arb_div(r, r, e->nden + d, prec);
}

/* e_j(x) at a real point: e_1 = expm1(x)/x everywhere (arb_expm1 keeps its
   relative accuracy at small x: no cancellation, and a third of the
   series' cost); e_2 is its series below |x| = 1/16, where the closed form
   would lose bits to e^x - 1 - x (the rest after the term u_K is at most
   2 |u_K|: |x| < 1/16), and the closed form above, which loses at most 5
   bits (|x| >= 1/16: e^x - 1 - x >= x^2/2 against |e^x - 1| <= 2|x|) */
static void
_ej_real(arb_t r, const arb_t x, int j, slong prec)
{
    if (j == 0)
        arb_exp(r, x, prec);
    else if (j == 2 && arf_cmpabs_2exp_si(arb_midref(x), -4) < 0 && mag_cmp_2exp_si(arb_radref(x), -4) < 0)
    {
        arb_t u;
        mag_t t;
        slong k;
        arb_init(u); mag_init(t);
        arb_one(u);
        if (j == 2)
            arb_mul_2exp_si(u, u, -1);               /* 1/j! */
        arb_zero(r);
        for (k = 0; ; k++)
        {
            arb_get_mag(t, u);
            if (k >= 2 && mag_cmp_2exp_si(t, -prec - 4) < 0)
                break;
            arb_add(r, r, u, prec);                  /* x^k/(k+j)! */
            arb_mul(u, u, x, prec);
            arb_div_ui(u, u, (ulong) (k + j + 1), prec);
        }
        mag_mul_2exp_si(t, t, 1);
        arb_add_error_mag(r, t);
        arb_clear(u); mag_clear(t);
    }
    else
    {
        arb_t t;
        arb_init(t);
        arb_expm1(t, x, prec);
        if (j == 2)
            arb_sub(t, t, x, prec);
        arb_div(r, t, x, prec);
        if (j == 2)
            arb_div(r, r, x, prec);
        arb_clear(t);
    }
}

/* _ej_real for i = 1, 2 given M = expm1(x): M/x, and (M - x)/x^2 where
   _ej_real takes the closed form (|x| >= 1/16) */
static void
_ej_real_expm1(arb_t r, const arb_t x, const arb_t M, int i, slong prec)
{
    if (i == 2 && arf_cmpabs_2exp_si(arb_midref(x), -4) < 0 && mag_cmp_2exp_si(arb_radref(x), -4) < 0)
        _ej_real(r, x, i, prec);
    else
    {
        if (i == 2)
        {
            arb_sub(r, M, x, prec);
            arb_div(r, r, x, prec);
        }
        arb_div(r, i == 2 ? r : M, x, prec);
    }
}

/* _d_sym for real s, p (the same series, the same bound) */
static void
_d_sym_real(arb_t dm, arb_t dj, const arb_t s, const arb_t p, const mag_t R, int j, slong prec)
{
    arb_t h0, h1, t, f[2];
    mag_t b, Rm;
    arb_struct *d[2];
    slong m, m0, i, k;
    arb_init(h0); arb_init(h1); arb_init(t); arb_init(f[0]); arb_init(f[1]);
    mag_init(b); mag_init(Rm);
    d[0] = dm; d[1] = dj;
    for (k = 0; k < 2; k++)
    {
        i = j - 1 + k;
        arb_one(f[k]);
        for (m = 2; m <= i + 1; m++)
            arb_div_ui(f[k], f[k], (ulong) m, prec);
        arb_zero(d[k]);
    }
    arb_zero(h0);
    arb_one(h1);
    mag_one(Rm);
    m0 = _series_start(R, 4);                       /* 2R/(m+1) <= 1/2 from m0 on */
    for (m = 0; ; m++)
    {
        arb_get_mag(b, f[0]);
        mag_mul(b, b, Rm);
        mag_mul_ui(b, b, (ulong) (m + 1));
        if (m >= m0 && mag_cmp_2exp_si(b, -prec - 4) < 0)
            break;
        for (k = 0; k < 2; k++)
            arb_addmul(d[k], h1, f[k], prec);
        arb_swap(f[0], f[1]);
        arb_div_ui(f[1], f[0], (ulong) (m + 2 + j), prec);
        arb_mul(t, h1, s, prec);
        arb_submul(t, h0, p, prec);
        arb_swap(h0, h1);
        arb_swap(h1, t);
        mag_mul(Rm, Rm, R);
    }
    mag_mul_2exp_si(b, b, 1);
    arb_add_error_mag(dm, b);
    arb_add_error_mag(dj, b);
    arb_clear(h0); arb_clear(h1); arb_clear(t); arb_clear(f[0]); arb_clear(f[1]);
    mag_clear(b); mag_clear(Rm);
}

/* _f_quad at a real point, for real poles (0 otherwise) */
static int
_f_quad_real(arb_t f, em_t e, slong prec)
{
    arb_t sg, pi, w, x1, x2, dm, dj, t, E2, M2;
    mag_t R, m;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i, ok = 1, real;
    arb_init(sg); arb_init(pi); arb_init(w); arb_init(x1); arb_init(x2);
    arb_init(dm); arb_init(dj); arb_init(t); arb_init(E2); arb_init(M2);
    mag_init(R); mag_init(m);
    arb_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_real(f, e, EM_C, prec);
        goto cleanup;
    }
    _ratio_real(sg, e, EM_S, prec);
    arb_mul(sg, sg, e->tau, prec);
    arb_neg(sg, sg);
    _ratio_real(pi, e, EM_P, prec);
    arb_mul(pi, pi, e->tau, prec);
    arb_mul(pi, pi, e->tau, prec);
    /* the poles when real: x1 = s (1 + sqrt w)/2, the larger, x2 = p/x1 */
    _ratio_real(w, e, EM_W, prec);
    real = arb_is_nonnegative(w);
    if (real)
    {
        arb_sqrt(w, w, prec);
        arb_add_ui(w, w, 1, prec);
        arb_mul(x1, sg, w, prec);
        arb_mul_2exp_si(x1, x1, -1);
        arb_div(x2, pi, x1, prec);
    }
    /* the symmetric series for small poles (R = |s| + sqrt|p| <= 4), unless
       they are real and the closed forms lose at most 12 bits: they divide
       j times by x1, each time losing log2((i+1)/|x1|) bits (d_{i-1} -
       e_i(x2) is about x1/(i+1)!), none for the kernel, 12 at most for the
       step from |x1| >= 2^-11, 2 x 6 for the integral from 1/16; 12 of the
       28 guard bits, the goal being 24 below them; and they cost a quarter
       of the series' steps */
    arb_get_mag(R, sg);
    arb_get_mag(m, pi);
    mag_sqrt(m, m);
    mag_add(R, R, m);
    if (mag_cmp_2exp_si(R, 2) <= 0
        && !(real && mag_cmp_2exp_si(arb_radref(x1), -6) < 0
             && (j == 0 || arf_cmpabs_2exp_si(arb_midref(x1), j == 1 ? -11 : -4) >= 0)))
        _d_sym_real(dm, dj, sg, pi, R, j, prec);
    else if (!real)
    {
        ok = 0;                                      /* a complex pair, or not proved real */
        goto cleanup;
    }
    else
    {
        /* d_0 = e^{x2} e_1(x1 - x2), d_{-1} = e^{x2} + x1 d_0,
           d_i = (d_{i-1} - e_i(x2))/x1 (_d_poles) */
        /* where x2 > -1 (most nodes: |x2| < 1 up to n ~ 1/(2b)), e^{x2} =
           1 + expm1(x2), which loses at most 2 bits (e^{x2} > 1/e), and
           e_i(x2) come from the same expm1: one exponential a node fewer */
        int share = j >= 1 && arf_cmp_si(arb_midref(x2), -1) > 0;
        arb_sub(t, x1, x2, prec);
        _ej_real(dj, t, 1, prec);
        if (share)
        {
            arb_expm1(M2, x2, prec);
            arb_add_ui(E2, M2, 1, prec);
        }
        else
            arb_exp(E2, x2, prec);
        arb_mul(dj, dj, E2, prec);
        arb_mul(dm, x1, dj, prec);
        arb_add(dm, dm, E2, prec);
        for (i = 1; i <= j; i++)
        {
            arb_swap(dm, dj);
            if (share)
                _ej_real_expm1(t, x2, M2, i, prec);
            else
                _ej_real(t, x2, i, prec);
            arb_sub(dj, dm, t, prec);
            arb_div(dj, dj, x1, prec);
        }
    }
    /* tau^j (tau (p0/q2) d_j + (p1/q2) d_{j-1}) */
    _ratio_real(t, e, EM_B, prec);
    arb_mul(dj, dj, t, prec);
    arb_mul(dj, dj, e->tau, prec);
    _ratio_real(t, e, EM_A, prec);
    arb_mul(dm, dm, t, prec);
    arb_add(f, dj, dm, prec);
    for (i = 0; i < j; i++)
        arb_mul(f, f, e->tau, prec);
cleanup:
    arb_clear(sg); arb_clear(pi); arb_clear(w); arb_clear(x1); arb_clear(x2);
    arb_clear(dm); arb_clear(dj); arb_clear(t); arb_clear(E2); arb_clear(M2);
    mag_clear(R); mag_clear(m);
    return ok;
}

/* _f_linear at a real point */
static void
_f_linear_real(arb_t f, em_t e, slong prec)
{
    arb_t x, A;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i;
    arb_init(x); arb_init(A);
    arb_zero(f);
    if (e->tau_inf)
    {
        if (e->what == TIME_STEP)
            _ratio_real(f, e, EM_C, prec);
    }
    else
    {
        _ratio_real(x, e, EM_S, prec);
        arb_neg(x, x);
        arb_mul(x, x, e->tau, prec);
        if (j == 1)
        {
            /* the step: (p0/q1) tau e_1(x) = (p0/q0) (1 - e^x), x = s1 tau
               (as q1/q0 = -1/s1): the ratio p0/q0 has the lower degrees
               (6/4 against 10/5 at b = 1e-6) and e_1's division goes; at
               a real node q0 != 0 (the pole is proved, or the ball is not
               finite and _em_series takes over) */
            arb_expm1(f, x, prec);
            arb_neg(f, f);
            _ratio_real(A, e, EM_C, prec);
            arb_mul(f, f, A, prec);
        }
        else
        {
            _ej_real(f, x, j, prec);
            _ratio_real(A, e, EM_A, prec);
            arb_mul(f, f, A, prec);
            for (i = 0; i < j; i++)
                arb_mul(f, f, e->tau, prec);
        }
    }
    arb_clear(x); arb_clear(A);
}

/* F(z) at a real point z: 1 when done and finite, 0 to take _em_series */
static int
_em_real(arb_t F, em_t e, const arb_t z, slong prec)
{
    arb_t Y;
    int ok = 1;
    _arb_vec_set_powers(e->zp, z, e->maxlen, prec);
    e->nhave = 0;
    if (e->deg == 2)
        ok = _f_quad_real(F, e, prec);
    else
        _f_linear_real(F, e, prec);
    if (!ok)
        return 0;
    e->evals++;
    arb_init(Y);
    arb_mul(Y, z, e->logy, prec);
    arb_exp(Y, Y, prec);
    arb_mul(F, F, Y, prec);
    arb_clear(Y);
    return arb_is_finite(F);
}

/* the box of centre (re, im) and radii (rr, ri), all given as halves:
   re/2 + i im/2 +- (rr/2, ri/2); the radii rounded up */
static void
_box(acb_t z, const arb_t re, const arb_t im, const mag_t rr, const mag_t ri)
{
    arb_set(acb_realref(z), re);
    arb_set(acb_imagref(z), im);
    arb_add_error_mag(acb_realref(z), rr);
    arb_add_error_mag(acb_imagref(z), ri);
}

/* r >= |F| on the box z, for two poles (t finite), without the divided
   differences' divisions: by Hermite-Genocchi and e_i(x) =
   int_0^1 (1-v)^{i-1}/(i-1)! e^{vx} dv (i >= 1),
     |d_i| <= E/(i+1)!,  |d_{-1}| <= (1 + X) E,
   E = max(1, e^{max Re x_k}), X = max |x_k|, the poles s/2 +- sqrt(s^2/4 - p)
   (any root: the pair is the same).  A box near a zero of q1 or of x1 - x2,
   where the exact formulas divide, stays finite this way. */
static int
_quad_mag(mag_t r, const em_t e, const acb_t z, slong prec)
{
    acb_t s, p, R, a, b;
    arb_t u;
    arf_t h;
    mag_t E, X, t, m;
    int j = e->what == TIME_KERNEL ? 0 : e->what == TIME_STEP ? 1 : 2, i, ok;
    acb_init(s); acb_init(p); acb_init(R); acb_init(a); acb_init(b);
    arb_init(u); arf_init(h); mag_init(E); mag_init(X); mag_init(t); mag_init(m);
    _ratio_box(s, e, EM_S, z, prec);                 /* s = -(q1/q2) tau */
    acb_mul_arb(s, s, e->tau, prec);
    acb_neg(s, s);
    _ratio_box(p, e, EM_P, z, prec);                 /* p = (q0/q2) tau^2 */
    acb_mul_arb(p, p, e->tau, prec);
    acb_mul_arb(p, p, e->tau, prec);
    acb_mul_2exp_si(s, s, -1);                       /* s/2 */
    acb_sqr(R, s, prec);
    acb_sub(R, R, p, prec);
    acb_sqrt(R, R, prec);
    /* max Re x_k <= sup Re(s/2) + sup |Re R|; E = max(1, e^that) */
    arb_abs(u, acb_realref(R));
    arb_add(u, u, acb_realref(s), prec);
    arb_get_ubound_arf(h, u, prec);
    if (arf_sgn(h) < 0)
        arf_zero(h);
    arb_set_arf(u, h);
    arb_exp(u, u, prec);
    arb_get_mag(E, u);
    acb_get_mag(X, s);
    acb_get_mag(t, R);
    mag_add(X, X, t);
    mag_add_ui(X, X, 1);                             /* 1 + X */
    /* tau^j [tau |p0/q2| E/(j+1)! + |p1/q2| |d_{j-1}|] */
    _ratio_box(b, e, EM_B, z, prec);
    _ratio_box(a, e, EM_A, z, prec);
    acb_get_mag(m, b);
    arb_get_mag(t, e->tau);
    mag_mul(m, m, t);
    mag_mul(m, m, E);
    for (i = 2; i <= j + 1; i++)
        mag_div_ui(m, m, (ulong) i);
    acb_get_mag(t, a);
    mag_mul(t, t, E);
    if (j == 0)
        mag_mul(t, t, X);
    for (i = 2; i <= j; i++)
        mag_div_ui(t, t, (ulong) i);
    mag_add(r, m, t);
    arb_get_mag(t, e->tau);
    for (i = 0; i < j; i++)
        mag_mul(r, r, t);
    /* |y^z| */
    acb_mul_arb(a, z, e->logy, prec);
    acb_exp(a, a, prec);
    acb_get_mag(t, a);
    mag_mul(r, r, t);
    ok = mag_is_finite(r);
    acb_clear(s); acb_clear(p); acb_clear(R); acb_clear(a); acb_clear(b);
    arb_clear(u); arf_clear(h); mag_clear(E); mag_clear(X); mag_clear(t); mag_clear(m);
    return ok;
}

/* M = max(M, an upper bound of |F| on the box z).  A box whose enclosure is
   not finite is cut into four (two for a segment), down to depth
   EM_MAX_DEPTH.  A finite enclosure is kept however wide: M enters the
   remainder through M/rho^{2m}, and a larger m pays for it. */
static int
_max_on(mag_t M, em_t e, const acb_t z, int depth, slong prec)
{
    acb_t v, w;
    mag_t t, rr, ri;
    arb_t d;
    int ok, k, parts;
    if (e->evals >= EM_MAX_EVALS)
        return 0;                                    /* the budget is spent */
    acb_init(v); acb_init(w); mag_init(t); mag_init(rr); mag_init(ri); arb_init(d);
    ok = _em_series(v, e, z, 1, prec);
    acb_get_mag(t, v);
    if (!ok && e->deg == 2 && !e->tau_inf && !e->slow)
        ok = _quad_mag(t, e, z, prec);               /* cruder, but without the divisions */
    if (ok)
        mag_max(M, M, t);
    else if (depth < EM_MAX_DEPTH)
    {
        /* the quarters (halves of a segment): centres at +-r/2, radii r/2 */
        int sr;
        mag_mul_2exp_si(rr, arb_radref(acb_realref(z)), -1);
        mag_mul_2exp_si(ri, arb_radref(acb_imagref(z)), -1);
        sr = !mag_is_zero(rr);                       /* cut along Re */
        parts = (1 + sr) * (1 + !mag_is_zero(ri));
        ok = 1;
        for (k = 0; k < parts && ok; k++)
        {
            acb_get_mid(w, z);
            arb_zero(d);
            arf_set_mag(arb_midref(d), rr);
            if (sr && (k & 1))
                arb_neg(d, d);
            arb_add(acb_realref(w), acb_realref(w), d, prec);
            arf_set_mag(arb_midref(d), ri);
            if ((k >> sr) & 1)
                arb_neg(d, d);
            arb_add(acb_imagref(w), acb_imagref(w), d, prec);
            arb_add_error_mag(acb_realref(w), rr);
            arb_add_error_mag(acb_imagref(w), ri);
            ok = _max_on(M, e, w, depth + 1, prec);
        }
    }
    acb_clear(v); acb_clear(w); mag_clear(t); mag_clear(rr); mag_clear(ri); arb_clear(d);
    return ok;
}

/* The rectangle of piece [a, c] with margin rho: [a - rho, c + rho] x
   [-H, H], H = 7 rho/4.  It holds the discs of radius rho about [a, c]
   (Cauchy's estimates) and the Bernstein ellipses of its Gauss-Legendre
   sub-pieces (_gauss); its left side is at Re z >= x_j/2. */
#define EM_H_NUM 7
#define EM_H_DEN 4

/* A bound M of |F| on that rectangle.  F is real on the real axis, so
   |F(conj z)| = |F(z)| and the upper half will do; F is holomorphic there
   (q2 has no zero, the caller checks), so by the maximum principle its
   boundary will do: the top side and the two vertical sides, K boxes each,
   a box not finite cut up to `cuts` times (_max_on).  cuts < 0 tries one
   box holding the whole rectangle instead (one evaluation; on a wide box
   the ratios by their dominant terms, _ratio_box).  0 when an evaluation is not
   finite. */
static int
_rect_bound(mag_t M, em_t e, slong a, slong c, slong rho, slong K, int cuts, slong prec)
{
    acb_t z;
    arb_t re, im;
    mag_t rr, ri;
    slong k, H = (EM_H_NUM * rho + EM_H_DEN - 1) / EM_H_DEN;   /* H >= 7 rho/4 */
    int ok = 1, side;
    /* an upper bound only: boxes wider than 2^-20 of their centre lose
       nothing to 64-bit rounding, and the evaluations cost a third */
    prec = FLINT_MIN(prec, EM_BOX_PREC);
    acb_init(z); arb_init(re); arb_init(im);
    mag_init(rr); mag_init(ri);
    mag_zero(M);
    if (cuts < 0)
    {
        arb_set_si(re, a + c);
        arb_mul_2exp_si(re, re, -1);
        arb_zero(im);
        mag_set_ui(rr, (ulong) (c - a + 2 * rho));
        mag_mul_2exp_si(rr, rr, -1);
        mag_set_ui(ri, (ulong) H);
        _box(z, re, im, rr, ri);
        ok = _max_on(M, e, z, EM_MAX_DEPTH, prec);   /* one evaluation, not cut */
        goto cleanup;
    }
    /* the checks along this boundary: one dominant index each (_no_zero) */
    for (k = 0; k < 2; k++)
        e->nz_a[k] = _dominant(e->nz_q + k, log2(0.5 * (double) (a + c)));
    /* the top side [a - rho, c + rho] + i H */
    mag_set_ui(rr, (ulong) (c - a + 2 * rho));
    mag_div_ui(rr, rr, (ulong) (2 * K));
    mag_zero(ri);
    for (k = 0; k < K && ok; k++)
    {
        arb_set_si(re, 2 * k + 1);
        arb_mul_si(re, re, c - a + 2 * rho, prec);
        arb_div_si(re, re, 2 * K, prec);
        arb_add_si(re, re, a - rho, prec);
        arb_set_si(im, H);
        _box(z, re, im, rr, ri);
        ok = _max_on(M, e, z, EM_MAX_DEPTH - cuts, prec);
    }
    /* the sides Re z = a - rho and c + rho, Im z in [0, H] */
    mag_zero(rr);
    mag_set_ui(ri, (ulong) H);
    mag_div_ui(ri, ri, (ulong) (2 * K));
    for (side = 0; side < 2 && ok; side++)
        for (k = 0; k < K && ok; k++)
        {
            arb_set_si(re, side == 0 ? a - rho : c + rho);
            arb_set_si(im, 2 * k + 1);
            arb_mul_si(im, im, H, prec);
            arb_div_si(im, im, 2 * K, prec);
            _box(z, re, im, rr, ri);
            ok = _max_on(M, e, z, EM_MAX_DEPTH - cuts, prec);
        }
cleanup:
    e->nz_a[0] = e->nz_a[1] = -1;
    if (!ok)
        mag_inf(M);
    acb_clear(z); arb_clear(re); arb_clear(im);
    mag_clear(rr); mag_clear(ri);
    return ok;
}

/* every zero of q2 has modulus below this (Cauchy: 1 + max |c_i/c_d|) */
static double
_q2_root_bound(const time_modes_t M)
{
    slong d = fmpq_poly_degree(M->q[2]), i;
    fmpq_t c, l;
    double r = 0;
    if (d < 1)
        return d == 0 ? 0 : HUGE_VAL;
    fmpq_init(c); fmpq_init(l);
    fmpq_poly_get_coeff_fmpq(l, M->q[2], d);
    for (i = 0; i < d; i++)
    {
        fmpq_poly_get_coeff_fmpq(c, M->q[2], i);
        fmpq_div(c, c, l);
        fmpq_abs(c, c);
        r = FLINT_MAX(r, fmpq_get_d(c) * (1 + 1e-10));
    }
    fmpq_clear(c); fmpq_clear(l);
    return 1 + r;
}

/* the remainder bound for m: sum_j (x_{j+1} - x_j) M_j |B_{2m}| / rho_j^{2m},
   |B_{2m}| <= 4 (2m)!/(2 pi)^{2m} (zeta(2m) <= zeta(2) < 2) */
static void
_remainder(mag_t R, const mag_struct *Mj, const slong *x, const slong *rho, slong J, slong m)
{
    mag_t t, L, f;
    slong j;
    mag_init(t); mag_init(L); mag_init(f);
    mag_zero(R);
    mag_fac_ui(f, (ulong) (2 * m));
    mag_mul_2exp_si(f, f, 2);
    for (j = 0; j < J; j++)
    {
        mag_set_ui_lower(L, (ulong) rho[j] * 25);
        mag_mul_2exp_si(L, L, -2);                   /* 2 pi rho_j >= (25/4) rho_j */
        mag_pow_ui_lower(L, L, (ulong) (2 * m));
        mag_div(t, f, L);
        mag_mul(t, t, Mj + j);
        mag_mul_ui(t, t, (ulong) (x[j + 1] - x[j]));
        mag_add(R, R, t);
    }
    mag_clear(t); mag_clear(L); mag_clear(f);
}

#define EM_MAX_PIECES TIME_EM_MAX_PIECES            /* time_em_pieces_t holds as many */
#define EM_MIN_RHO 256                              /* rho_j >= x_j/256 */
#define EM_FAST_DEPTH 8                            /* halvings of a segment in _fast_on */
#define EM_FAST_WANT 4                             /* of them, for a tighter bound */
#define EM_MAX_ROUNDS 3                             /* refinements of the M_j */

/* The integral over [a, b] by Gauss-Legendre with the n nodes and weights
   (xk, wk) of [-1, 1]: with l = (b - a)/2 <= rho and t = rho/l >= 1, F is
   analytic with |F| <= Mj on piece j's rectangle, which holds the
   Bernstein ellipse E_r of [a, b] for r = 1 + t + sqrt(t^2 + 2t) (semi-axes
   l (r + 1/r)/2 = l + rho and l (r - 1/r)/2 = sqrt(rho^2 + 2 l rho) <=
   7 rho/4), so the error is at most (64/15) Mj r^{-2n}/(r^2 - 1) l
   (Trefethen, Approximation Theory and Approximation Practice, Thm 19.3).
   t = 1 gives r = 2 + sqrt 3 (r^2 > 13); a sub-piece shorter than 2 rho, or
   a wider margin, gives more (t = 2: r^2 > 33). */
/* L <= r^2 and L1 <= r^2 - 1 for a sub-piece of length len at margin rho */
static void
_gl_rate(mag_t L, mag_t L1, slong rho, slong len)
{
    arb_t t, q;
    arb_init(t); arb_init(q);
    arb_set_si(t, 2 * rho);
    arb_div_si(t, t, len, EM_BOX_PREC);              /* t = rho/l */
    arb_add_ui(q, t, 2, EM_BOX_PREC);
    arb_mul(q, q, t, EM_BOX_PREC);
    arb_sqrt(q, q, EM_BOX_PREC);
    arb_add(q, q, t, EM_BOX_PREC);
    arb_add_ui(q, q, 1, EM_BOX_PREC);                /* r */
    arb_sqr(q, q, EM_BOX_PREC);
    arb_get_mag_lower(L, q);
    arb_sub_ui(q, q, 1, EM_BOX_PREC);
    arb_get_mag_lower(L1, q);
    arb_clear(t); arb_clear(q);
}

/* err >= (64/15) r^{-2n}/(r^2 - 1) (len/2) = (32/15) len/(r^{2n} (r^2 - 1)) */
static void
_gl_err(mag_t err, slong n, const mag_t L, const mag_t L1, slong len)
{
    mag_t u;
    mag_init(u);
    mag_pow_ui_lower(u, L, (ulong) n);
    mag_mul_lower(u, u, L1);
    mag_set_ui(err, (ulong) (32 * len));
    mag_div_ui(err, err, 15);
    mag_div(err, err, u);
    mag_clear(u);
}

static int
_gauss(acb_t Iv, em_t e, slong a, slong b, slong rho, const mag_t Mj, arb_srcptr xk, arb_srcptr wk, slong n, slong prec)
{
    acb_t z, v;
    arb_t c, l;
    mag_t err;
    slong k;
    int ok = 1;
    acb_init(z); acb_init(v); arb_init(c); arb_init(l); mag_init(err);
    arb_set_si(c, a + b);
    arb_mul_2exp_si(c, c, -1);
    arb_set_si(l, b - a);
    arb_mul_2exp_si(l, l, -1);
    acb_zero(Iv);
    for (k = 0; k < n && ok; k++)
    {
        acb_zero(z);
        arb_mul(acb_realref(z), xk + k, l, prec);
        arb_add(acb_realref(z), acb_realref(z), c, prec);
        if (!_em_real(acb_realref(v), e, acb_realref(z), prec))
            ok = _em_series(v, e, z, 1, prec);
        else
            arb_zero(acb_imagref(v));
        acb_addmul_arb(Iv, v, wk + k, prec);
    }
    acb_mul_arb(Iv, Iv, l, prec);
    {
        mag_t L, L1;
        mag_init(L); mag_init(L1);
        _gl_rate(L, L1, rho, b - a);
        _gl_err(err, n, L, L1, b - a);
        mag_mul(err, err, Mj);
        acb_add_error_mag(Iv, err);
        mag_clear(L); mag_clear(L1);
    }
    acb_clear(z); acb_clear(v); arb_clear(c); arb_clear(l); mag_clear(err);
    return ok && acb_is_finite(Iv);
}

/* the number of sub-pieces of piece j, each of length <= 2 rho_j */
static slong _subs(const slong *x, const slong *rho, slong j);

/* the nodes (a multiple of 8, at most prec) that bring the Gauss-Legendre
   error of piece j below pg (_gauss), or 0 when none do */
static slong
_gauss_nodes(const mag_t Mj, const slong *x, const slong *rho, slong j, const mag_t pg, slong prec)
{
    mag_t t, L, L1;
    slong n, ns = _subs(x, rho, j), len = (x[j + 1] - x[j] + ns - 1) / ns;
    mag_init(t); mag_init(L); mag_init(L1);
    _gl_rate(L, L1, rho[j], len);                    /* the longest sub-piece's, */
    for (n = 8; n <= prec; n += 4)
    {
        _gl_err(t, n, L, L1, x[j + 1] - x[j] + ns);  /* over all of them */
        mag_mul(t, t, Mj);
        if (mag_cmp(t, pg) <= 0)
            break;
    }
    mag_clear(t); mag_clear(L); mag_clear(L1);
    return n <= prec ? n : 0;
}

/* the sub-pieces of piece j at margin r: lengths floor or ceil of L/ns <= 2r */
static slong
_subs_at(const slong *x, slong j, slong r)
{
    return (x[j + 1] - x[j] + 2 * r - 1) / (2 * r);
}

static slong
_subs(const slong *x, const slong *rho, slong j)
{
    return _subs_at(x, j, rho[j]);
}

/* An n-point Gauss-Legendre rule on [-1, 1] at prec bits (Arb's nodes and
   weights, balls).  The rules are kept between calls, per thread, like
   Arb's own Gauss-Legendre nodes: their roots cost as much as the whole
   integral (at b = 1e-6, 41 M of 180 M instructions for bending), and a
   table or a sweep asks for the same few again and again.  They are freed
   by flint_cleanup() in each thread (registered on first use). */
typedef struct
{
    slong n, prec;
    arb_ptr x, w;
}
gl_rule_struct;

#define EM_RULES 32                                 /* kept per thread */

static FLINT_TLS_PREFIX gl_rule_struct _em_rules[EM_RULES];
static FLINT_TLS_PREFIX slong _em_nrules = 0, _em_next = 0;
static FLINT_TLS_PREFIX int _em_registered = 0;

static void
_em_rules_clear(void)
{
    slong i;
    for (i = 0; i < _em_nrules; i++)
        _arb_vec_clear(_em_rules[i].x, _em_rules[i].n), _arb_vec_clear(_em_rules[i].w, _em_rules[i].n);
    _em_nrules = _em_next = 0;
    _em_registered = 0;
}

/* the rule of n points at prec, computed if absent (the roots come in
   pairs +-x: half of them are computed); valid until the next call */
static const gl_rule_struct *
_rule(slong n, slong prec)
{
    slong i, k;
    gl_rule_struct *g;
    for (i = 0; i < _em_nrules; i++)
        if (_em_rules[i].n == n && _em_rules[i].prec == prec)
            return _em_rules + i;
    if (!_em_registered)
    {
        flint_register_cleanup_function(_em_rules_clear);
        _em_registered = 1;
    }
    if (_em_nrules < EM_RULES)
        g = _em_rules + _em_nrules++;
    else
    {
        g = _em_rules + _em_next;                     /* the oldest */
        _em_next = (_em_next + 1) % EM_RULES;
        _arb_vec_clear(g->x, g->n);
        _arb_vec_clear(g->w, g->n);
    }
    g->n = n;
    g->prec = prec;
    g->x = _arb_vec_init(n);
    g->w = _arb_vec_init(n);
    for (k = 0; k < (n + 1) / 2; k++)
    {
        arb_hypgeom_legendre_p_ui_root(g->x + k, g->w + k, (ulong) n, (ulong) k, prec);
        arb_neg(g->x + n - 1 - k, g->x + k);
        arb_set(g->w + n - 1 - k, g->w + k);
    }
    return g;
}

/* the first m whose remainder bound meets goal, else the best (up to mmax),
   for the bounds M_j; and that bound */
static slong
_best_m(mag_t Rbest, const mag_struct *Mj, const slong *x, const slong *rho, slong J, const mag_t goal, slong mmax)
{
    mag_t R;
    slong m, mbest = 0;
    mag_init(R);
    mag_inf(Rbest);
    for (m = 1; m <= mmax; m++)
    {
        _remainder(R, Mj, x, rho, J, m);
        if (mag_cmp(R, Rbest) < 0)
            mag_set(Rbest, R), mbest = m;
        else if (m > mbest + 4)
            break;                                   /* past the minimum */
        if (mag_cmp(R, goal) <= 0)
            break;                                   /* enough: the ends cost m^2 */
    }
    mag_clear(R);
    return mbest;
}

/* 1 when piece j alone can meet pg with its M_j: by some m (its share of
   the remainder) and by some node count (its quadrature).  A finite M_j can
   still be useless: off the axis e^{x1} grows like e^{c n^3 tau} for
   bending, and a thinner rectangle is then the cheaper way */
static int
_fits(const mag_t Mj, const slong *x, const slong *rho, slong j, const mag_t pg, slong prec)
{
    mag_t R;
    slong m;
    int ok;
    mag_init(R);
    m = _best_m(R, Mj, x + j, rho + j, 1, pg, prec);
    ok = m > 0 && mag_cmp(R, pg) <= 0 && _gauss_nodes(Mj, x, rho, j, pg, prec) > 0;
    mag_clear(R);
    return ok;
}

/* The bound M_j: its cost is the nodes it asks for (sub-pieces times
   nodes), EM_NONE when it does not fit; the box evaluations a candidate
   takes are spent once it is tried, and the search's order (_choose_bound)
   decides which are tried */
#define EM_ONE_BOX_ENOUGH 40                         /* nodes a sub-piece that need no search */
#define EM_NONE (WORD_MAX / 4)

static slong
_piece_nodes(const mag_t Mj, const slong *x, const slong *rho, slong j, const mag_t pg, slong prec)
{
    slong n = _gauss_nodes(Mj, x, rho, j, pg, prec);
    return n > 0 ? n * _subs(x, rho, j) : EM_NONE;
}

/* the bound of K boxes a side (K = 1: one box) at margin r, and its cost */
static slong
_try_bound(mag_t u, em_t e, const slong *x, slong *rho, slong j, slong r, slong K, const mag_t pg, slong prec)
{
    slong keep = rho[j], c = EM_NONE;
    rho[j] = r;
    if (_rect_bound(u, e, x[j], x[j + 1], r, K, K == 1 ? -1 : EM_FIRST_CUTS, prec) && _fits(u, x, rho, j, pg, prec))
        c = _piece_nodes(u, x, rho, j, pg, prec);
    rho[j] = keep;
    return c;
}


/* the search of one piece: the best candidate so far and those tried */
typedef struct
{
    slong best, rbest, K;
    slong tried[24][2];
    int ntried;
}
em_search_t;

/* the candidate (r, K) into the best so far, by cost (once each) */
static void
_consider(mag_t Mj, em_search_t *S, em_t e, const slong *x, slong *rho, slong j, slong r, slong K,
          const mag_t pg, slong prec)
{
    mag_t u;
    slong c;
    int i;
    if (r <= 0 || r < x[j] / EM_MIN_RHO || (K == 1 && e->slow == 1))
        return;                                      /* F_slow's checks fail on one wide box */
    for (i = 0; i < S->ntried; i++)
        if (S->tried[i][0] == r && S->tried[i][1] == K)
            return;
    if (S->ntried < 24)
        S->tried[S->ntried][0] = r, S->tried[S->ntried][1] = K, S->ntried++;
    mag_init(u);
    c = _try_bound(u, e, x, rho, j, r, K, pg, prec);
    /* the fewer nodes win: a candidate's evaluations are spent once it is
       tried.  (A finer bound had to repay its 6K + 1 evaluations, a rule
       from when the boxes enclosed badly: at b = 1e-6, tau = 1e3 it kept
       one box's 2^241 over four a side's 2^59, 92 nodes where 46 do.) */
    if (c < S->best)
        S->best = c, S->rbest = r, S->K = K, mag_set(Mj, u);
    mag_clear(u);
}

/* a cost low enough to stop searching, for a bound at margin r */
static int
_cheap(slong best, const slong *x, slong j, slong r)
{
    return best != EM_NONE && r > 0 && best <= EM_ONE_BOX_ENOUGH * _subs_at(x, j, r);
}

/* M_j and rho_j for piece j, by cost, and *K the boxes a side it took (1:
   one box over the rectangle; 0 when no rectangle gives a bound that
   _fits).  hr, hK: the margin x_{j-1}/hr and the boxes of the piece before
   (hr 0: none).  The pieces change slowly: where the piece before needed a
   thin margin or finer boxes (the growth off the axis grows with n), so
   will this one, most likely, and the search starts there.  Otherwise: one
   box at x_j/2, x_j/4, x_j/8 while that pays; 4 boxes a side at x_j/2 and
   at the best margin where 13 evaluations may pay (one box can give 1e63
   where |F| is below 1; off the axis bending's e^{c n^3 tau} is real
   growth, which only a thinner rectangle avoids); and, when nothing fits,
   16 a side, thinning down to x_j/EM_MIN_RHO.  Which candidate is taken
   changes the cost, never the proof: M_j is always the bound of the
   rectangle of the rho_j returned with it. */
static int
_choose_bound(mag_t Mj, slong *K, em_t e, const slong *x, slong *rho, slong j, const mag_t pg, slong hr,
              slong hK, slong prec)
{
    em_search_t S;
    slong q;
    S.best = EM_NONE, S.rbest = 0, S.K = 1, S.ntried = 0;
    rho[j] = x[j] / 2;
    _consider(Mj, &S, e, x, rho, j, x[j] / 2, 1, pg, prec);
    if (hr > 2 || hK > 1)
    {
        /* the piece before's margin and boxes, then thinner with its boxes */
        if (!_cheap(S.best, x, j, x[j] / 2) && hK > 1)
            _consider(Mj, &S, e, x, rho, j, x[j] / hr, 1, pg, prec);
        for (q = 0; q < 3 && (S.best == EM_NONE || (!_cheap(S.best, x, j, S.rbest) && hK > S.K && q == 0)); q++)
            _consider(Mj, &S, e, x, rho, j, x[j] / (hr << q), hK, pg, prec);
        if (S.best != EM_NONE && _cheap(S.best, x, j, S.rbest))
            goto done;
    }
    /* one box, thinner while nothing fits or that pays */
    for (q = 1; q < 3 && !_cheap(S.best, x, j, S.rbest > 0 ? S.rbest : x[j] / 2); q++)
    {
        slong b0 = S.best;
        _consider(Mj, &S, e, x, rho, j, x[j] >> (q + 1), 1, pg, prec);
        if (b0 != EM_NONE && S.best == b0)
            break;                                   /* thinner no longer pays */
    }
    /* 4 boxes a side, where 13 evaluations may pay: at x_j/2 and at the
       best margin; when nothing fits, at x_j/2, x_j/4, x_j/8 until one does */
    if (S.best == EM_NONE)
        for (q = 0; q < 3 && S.best == EM_NONE; q++)
            _consider(Mj, &S, e, x, rho, j, x[j] >> (q + 1), 4, pg, prec);
    else if (!_cheap(S.best, x, j, S.rbest))
    {
        slong r0 = S.rbest;
        _consider(Mj, &S, e, x, rho, j, x[j] / 2, 4, pg, prec);
        if (!_cheap(S.best, x, j, S.rbest))
            _consider(Mj, &S, e, x, rho, j, r0, 4, pg, prec);
    }
    /* nothing fits: 16 a side, from the piece before's margin, then
       thinning from x_j/2 */
    if (S.best == EM_NONE && hr > 2)
        _consider(Mj, &S, e, x, rho, j, x[j] / hr, 16, pg, prec);
    for (q = 0; S.best == EM_NONE && (x[j] >> (q + 1)) > 0 && (x[j] >> (q + 1)) >= x[j] / EM_MIN_RHO; q++)
        _consider(Mj, &S, e, x, rho, j, x[j] >> (q + 1), 16, pg, prec);
done:
    *K = S.best != EM_NONE ? S.K : 0;
    if (S.rbest > 0)
        rho[j] = S.rbest;
    return S.best != EM_NONE && S.rbest > 0;
}

/* r = max(r, a bound of |F_fast| on the real segment [A, B]), halved
   while not finite: it holds at every real point of it */
static int
_fast_on(mag_t r, em_t e, slong A, slong B, int depth, const mag_t want)
{
    acb_t z;
    mag_t t, h;
    int ok, split;
    acb_init(z); mag_init(t); mag_init(h);
    arb_set_si(acb_realref(z), A + B);
    arb_mul_2exp_si(acb_realref(z), acb_realref(z), -1);
    mag_set_ui(arb_radref(acb_realref(z)), (ulong) (B - A));
    mag_mul_2exp_si(arb_radref(acb_realref(z)), arb_radref(acb_realref(z)), -1);
    ok = _fast_mag(t, e, z, EM_BOX_PREC);
    /* halved while not finite, or (up to EM_FAST_WANT halvings) above want:
       the halves' bounds hold on the segment too, and the smaller is kept */
    split = B - A >= 2 && (ok ? want != NULL && depth < EM_FAST_WANT && mag_cmp(t, want) > 0
                                : depth < EM_FAST_DEPTH);
    if (split && _fast_on(h, e, A, A + (B - A) / 2, depth + 1, want)
        && _fast_on(h, e, A + (B - A) / 2, B, depth + 1, want))
    {
        if (ok)
            mag_min(t, t, h);
        else
            mag_set(t, h), ok = 1;
    }
    if (ok)
        mag_max(r, r, t);
    acb_clear(z); mag_clear(t); mag_clear(h);
    return ok;
}

/* r >= |F_fast| (F - F_slow or F - F_none, e->fast) on the square of
   half-side R = _fast_r(x_j) about the piece start x_j, or of R/4 (at
   least EM_FAST_R_MIN) when that square's bound is not finite, which holds
   the disc of that radius: Cauchy's estimate bounds the Taylor
   coefficient k of F_fast at x_j by r/R^k; R goes to e->dr.  (Radius 1 gave r
   itself for every k, and the ends' Bernoulli factors |B_2k|/(2k), 1e35 at
   m = 31, then made a result at tau = 1e-3 and 254 bits 1e4 times wider
   than its goal; at radius 64 their sum with 64^{1-2k} is below 1 for
   every m <= 200, and e^{x1} hardly changes over 64 modes out of 1e6.
   R <= n/4 keeps the square at |z| >= 3n/4, away from q2's zeros, which
   lie below N0/2 (time_em_sum).) */
#define EM_FAST_R 64
#define EM_FAST_R_MIN 16    /* sum_{k<=100} |B_2k|/(2k) 16^{1-2k} < 1 */

static slong
_fast_r(slong n)
{
    return FLINT_MAX(1, FLINT_MIN(EM_FAST_R, n / 4));
}

static int
_fast_disc(mag_t r, em_t e, const slong *x, slong j)
{
    acb_t z;
    slong R = _fast_r(x[j]);
    int ok, tries;
    acb_init(z);
    for (tries = 0; tries < 2; tries++)
    {
        acb_set_si(z, x[j]);
        mag_set_ui(arb_radref(acb_realref(z)), (ulong) R);
        mag_set_ui(arb_radref(acb_imagref(z)), (ulong) R);
        ok = _fast_mag(r, e, z, EM_BOX_PREC);
        e->dr[e->fast][j] = R;
        /* where the square is wide beside the poles' variation (at b = 1e-3,
           tau = 1e3 near n = 1e3, where the roots of q1 lie: F_none's split
           could not start before 2,016) */
        if (ok || R <= EM_FAST_R_MIN)
            break;
        R = FLINT_MAX(R / 4, EM_FAST_R_MIN);
    }
    acb_clear(z);
    return ok;
}

static void _bernoulli_factor(mag_t c, slong R, slong m, slong prec);

/* a weight for the disc bound at x_j in the split's criterion: 2^20 on
   the full square (its Bernoulli factor is below 1 for every m <= 200),
   the factor itself at the largest m on a smaller one */
static void
_disc_weight(mag_t w, const em_t e, const slong *x, slong j)
{
    mag_one(w);
    mag_mul_2exp_si(w, w, 20);
    if (e->dr[e->fast][j] < _fast_r(x[j]))
    {
        mag_t c;
        mag_init(c);
        _bernoulli_factor(c, e->dr[e->fast][j], e->mmax, EM_BOX_PREC);
        mag_max(w, w, c);
        mag_clear(c);
    }
}

/* 0 when piece j cannot qualify for F_none: the bound of its segment is
   at least F_exp's at its left end, where the poles are the least
   negative (one evaluation) */
static int
_none_quick(em_t e, const slong *x, slong j, const mag_t lim)
{
    acb_t z;
    mag_t t;
    int q;
    acb_init(z); mag_init(t);
    acb_set_si(z, x[j]);
    q = _fast_mag(t, e, z, EM_BOX_PREC);
    mag_mul_ui(t, t, (ulong) (2 * (x[j + 1] - x[j]) + 1));
    q = q && mag_cmp(t, lim) <= 0;
    acb_clear(z); mag_clear(t);
    return q;
}

/* The first piece ks from which F_slow may be summed: the smallest for
   which the fast pole's parts from x_ks on stay below goal/64, with phi_j
   >= |F_fast| on piece j and dsc_j the disc bound at x_j (j >= ks; dsc_J
   at X); any later piece start qualifies too.
   It counts the sum of F_fast and its share of the nodes, 2 (x_{j+1} -
   x_j) + 1 a piece, and 2^20 dsc for the ends (their Bernoulli factors,
   added exactly by _fast_ends); J when no piece qualifies, the summand has
   one pole, or no pole grows faster than n (s = -(q1/q2) tau of degree
   < 2: shear's, whose growth off the axis F's boxes bear; the split cost
   it up to 25 % more evaluations).  A choice of cost, not of proof: every
   part is added to the radius whatever ks is. */
static slong
_choose_split(mag_struct *phi, mag_struct *dsc, em_t e, const slong *x, slong J, const mag_t goal, int mode,
              slong before, slong top)
{
    mag_t cum, t, lim, want, w, dtop;
    slong j, ks = J;
    if (e->tau_inf || J < 2 || (mode == 1 && (e->deg != 2 || e->shift[EM_S] < 2)))
        return J;                                    /* F_slow: no pole growing faster than n */
    e->fast = mode;
    mag_init(cum); mag_init(t); mag_init(lim); mag_init(want); mag_init(w); mag_init(dtop);
    mag_mul_2exp_si(lim, goal, -6);
    if (mode == 2 && before > 1 && before <= J && !_none_quick(e, x, before - 1, lim))
        before = -1;                                 /* cannot start before piece `before` */
    if (before < 0)
        goto done;
    ks = top;
    if (top >= 2 && _fast_disc(dsc + top, e, x, top))
    {
        _disc_weight(w, e, x, top);
        mag_mul(dtop, dsc + top, w);                 /* the same for every j */
        for (j = top - 1; j >= 1; j--)
        {
            mag_zero(phi + j);
            /* a share of the limit, for the halvings of _fast_on (F_none's
               bound of a wide segment is loose: both poles' enclosures
               widen with it; F_slow's did not gain from them) */
            mag_div_ui(want, lim, (ulong) (2 * (2 * (x[j + 1] - x[j]) + 1)) * J);
            if (mode == 2 && !_none_quick(e, x, j, lim))
                break;
            if (!_fast_on(phi + j, e, x[j], x[j + 1], 0, mode == 2 ? want : NULL))
                break;
            mag_mul_ui(t, phi + j, (ulong) (2 * (x[j + 1] - x[j]) + 1));
            mag_add(cum, cum, t);
            if (!_fast_disc(dsc + j, e, x, j))
                break;
            _disc_weight(w, e, x, j);
            mag_mul(t, dsc + j, w);
            mag_add(t, t, dtop);
            mag_add(t, t, cum);
            if (mag_cmp(t, lim) > 0)
                break;
            ks = j;
        }
    }
done:
    mag_clear(cum); mag_clear(t); mag_clear(lim); mag_clear(want); mag_clear(w); mag_clear(dtop);
    e->fast = 1;
    return ks == top ? J : ks;
}

/* the fast pole x1 at the real point n, upper bound of it (0 when the
   poles are not proved real there) */
static int
_fast_pole_real(arf_t up, em_t e, slong n, slong prec)
{
    arb_t z, sg, w;
    int ok;
    arb_init(z); arb_init(sg); arb_init(w);
    arb_set_si(z, n);
    _arb_vec_set_powers(e->zp, z, e->maxlen, prec);
    e->nhave = 0;
    _ratio_real(sg, e, EM_S, prec);
    arb_mul(sg, sg, e->tau, prec);
    arb_neg(sg, sg);
    _ratio_real(w, e, EM_W, prec);
    ok = arb_is_nonnegative(w);
    if (ok)
    {
        arb_sqrt(w, w, prec);
        arb_add_ui(w, w, 1, prec);
        arb_mul(sg, sg, w, prec);
        arb_mul_2exp_si(sg, sg, -1);                 /* x1 */
        arb_get_ubound_arf(up, sg, prec);
    }
    e->nhave = 0;
    arb_clear(z); arb_clear(sg); arb_clear(w);
    return ok && arf_is_finite(up);
}

/* With a pole growing faster than n (bending's n^3 with shear), one more
   piece start, near where that pole's e^{x1} falls below goal 2^-96 on the
   real axis (by bisection to x_j/64, taking x1 as decreasing there): from
   there on F_slow may be summed (_choose_split, whose bounds leave about
   2^-47 of the goal to |F_fast| along a piece), and the piece whose
   rectangle meets the fast pole's growth off the axis, where the boxes
   bound e^{x1} by e^{hundreds}, is the short one before it: at b = 1e-6,
   [2.06e6, 4.13e6] had taken 232 nodes at M = 2e98; [2.06e6, 2.52e6] and
   [2.52e6, 4.13e6] take 64 and 48.  A choice of cost, not of proof: the
   pieces still tile [N0, X].  J grows by one, or not at all when the point
   is within x_j/8 of a piece end. */
static slong
_insert_fast_break(slong *x, slong J, em_t e, const mag_t goal)
{
    arf_t up, lim;
    arb_t t;
    slong j, lo, hi, mid, k;
    if (e->deg != 2 || e->tau_inf || e->shift[EM_S] < 2 || J + 1 > EM_MAX_PIECES)
        return J;
    arf_init(up); arf_init(lim); arb_init(t);
    arf_set_mag(lim, goal);
    arb_set_arf(t, lim);
    arb_log(t, t, EM_BOX_PREC);
    arb_sub_ui(t, t, 67, EM_BOX_PREC);               /* ln(goal 2^-96) > ln goal - 67 */
    arb_get_lbound_arf(lim, t, EM_BOX_PREC);
    for (j = 0; j < J; j++)
        if (_fast_pole_real(up, e, x[j + 1], EM_BOX_PREC) && arf_cmp(up, lim) < 0)
            break;
    if (j < J && j > 0)
    {
        lo = x[j], hi = x[j + 1];
        while (hi - lo > lo / 64)
        {
            mid = lo + (hi - lo) / 2;
            if (_fast_pole_real(up, e, mid, EM_BOX_PREC) && arf_cmp(up, lim) < 0)
                hi = mid;
            else
                lo = mid;
        }
        if (hi - x[j] > x[j] / 8 && x[j + 1] - hi > x[j] / 8)
        {
            for (k = J; k > j; k--)
                x[k + 1] = x[k];
            x[j + 1] = hi;
            J++;
        }
    }
    arf_clear(up); arf_clear(lim); arb_clear(t);
    return J;
}

/* the summand piece j's boxes bound: F (0), F_slow (1) or F_none (2) */
static int
_piece_mode(const em_t e, slong j, slong ks)
{
    return j < ks ? 0 : j >= e->ks2 ? 2 : e->split;
}

/* F_none from ks2 on, no F_slow stretch: its disc bounds into dsc */
static void
_chain_drop(mag_struct *dsc, em_t e, slong J)
{
    slong k;
    for (k = e->ks2; k <= J; k++)                    /* (phi past ks2 is F_none's already) */
        mag_set(dsc + k, e->dsc2 + k);
    e->split = 2;
    e->ks2 = WORD_MAX;
}

/* F_slow's split or F_none's, whichever may start first, or a chain of
   both (F_slow from its start up to F_none's, F_none on): the piece it
   allows (J: none), e->split and e->ks2, phi (each piece's own), dsc (the
   first split's disc bounds) and e->dsc2 (F_none's, in a chain).  The
   chain serves where the dominant pole dies first and the other later
   (shear with bending at tau = 1e3: the shear pole from n ~ 2e4, the
   bending pole from n ~ 2.6e5), so that neither split alone starts early */
static slong
_split_candidates(mag_struct *phi, mag_struct *dsc, em_t e, const slong *x, slong J, const mag_t goal)
{
    mag_struct phi2[EM_MAX_PIECES], phi1[EM_MAX_PIECES], dsc1[EM_MAX_PIECES + 1];
    slong a1, a2, c1, k;
    for (k = 0; k < J; k++)
        mag_init(phi2 + k), mag_init(phi1 + k), mag_init(dsc1 + k);
    mag_init(dsc1 + J);
    e->ks2 = WORD_MAX;
    a1 = _choose_split(phi, dsc, e, x, J, goal, 1, J, J);
    a2 = _choose_split(phi2, e->dsc2, e, x, J, goal, 2, a1, J);
    e->split = 1;
    if (a2 < a1)
    {
        c1 = _choose_split(phi1, dsc1, e, x, J, goal, 1, J, a2);
        for (k = a2; k < J; k++)
            mag_swap(phi + k, phi2 + k);
        if (c1 < a2)
        {
            e->ks2 = a2;                             /* the chain */
            for (k = c1; k < a2; k++)
                mag_swap(phi + k, phi1 + k);
            for (k = 0; k <= J; k++)
                mag_set(dsc + k, dsc1 + k);
            a1 = c1;
        }
        else
        {
            e->split = 2;
            for (k = 0; k <= J; k++)
                mag_set(dsc + k, e->dsc2 + k);
            a1 = a2;
        }
    }
    for (k = 0; k < J; k++)
        mag_clear(phi2 + k), mag_clear(phi1 + k), mag_clear(dsc1 + k);
    mag_clear(dsc1 + J);
    return a1;
}

/* M_j, rho_j and the levels of every piece by cost (_choose_bound), each
   piece's search from the one before's.  F_slow or F_none (the split that
   _choose_split allows first, e->split) is bounded instead from the first
   piece that it allows whose piece before needed more than one box (where the fast pole's growth off the axis sets in:
   elsewhere F's one box is the cheaper, and F_slow's checks need finer
   boxes), its search afresh; the split is looked for there, once.  *ks
   becomes that piece, or J; nosplit: F throughout */
static int
_bounds(mag_struct *Mj, slong *rho, int *level, slong *ks, mag_struct *phi, mag_struct *dsc, em_t e,
        const slong *x, slong J, int nosplit, const mag_t goal, const mag_t pg, slong prec)
{
    slong j, K = 1, allowed = nosplit ? J : -1;
    int ok = 1;
    *ks = J;
    e->ks2 = WORD_MAX;
    e->split = 1;
    for (j = 0; j < J && ok; j++)
    {
        if (*ks == J && K > 1 && allowed < 0)
            allowed = _split_candidates(phi, dsc, e, x, J, goal);
        if (*ks == J && allowed >= 0 && j >= allowed && allowed < J && (K > 1 || e->ks2 <= J))
        {
            *ks = j, K = 1;
            if (j >= e->ks2)
                _chain_drop(dsc, e, J);         /* F_slow's stretch came too late */
        }
        if (j == e->ks2)
            K = 1;                                   /* F_none's search afresh */
        e->slow = _piece_mode(e, j, *ks);
        ok = _choose_bound(Mj + j, &K, e, x, rho, j, pg,
                           j > 0 && j != *ks && j != e->ks2 ? x[j - 1] / rho[j - 1] : 0, K, prec);
        level[j] = K == 16;
    }
    e->slow = 0;
    return ok;
}

/* The ends with the split at x_ks: the Taylor coefficient k of F_slow at
   X is F's within dsc_J/R_J^k (Cauchy on the disc of radius R_J =
   _fast_r(X)), and the two sums meet at x_ks, where S gains
     (F - F_slow)(x_ks)/2 + sum_k B_2k/(2k) (c_F - c_slow)_{2k-1}(x_ks)
       + sum_{n = x_ks + 1}^{X} F_fast(n),
   at most dsc_ks (1/2 + sum_k |B_2k|/(2k) R_ks^{1-2k})
   + sum_j (x_{j+1} - x_j + 1) phi_j */
static void
_bernoulli_factor(mag_t c, slong R, slong m, slong prec)
{
    arb_t B;
    mag_t t, w;
    slong k;
    arb_init(B); mag_init(t); mag_init(w);
    mag_one(c);
    mag_mul_2exp_si(c, c, -1);
    for (k = 1; k <= m; k++)
    {
        arb_bernoulli_ui(B, (ulong) (2 * k), prec);
        arb_div_ui(B, B, (ulong) (2 * k), prec);
        arb_get_mag(t, B);
        mag_set_ui_lower(w, (ulong) R);
        mag_pow_ui_lower(w, w, (ulong) (2 * k - 1));
        mag_div(t, t, w);                            /* |B_2k|/(2k) R^{1-2k} */
        mag_add(c, c, t);
    }
    arb_clear(B); mag_clear(t); mag_clear(w);
}

static void
_fast_ends(acb_t S, acb_ptr Fb, const mag_struct *dsc, const mag_struct *phi, const em_t e, const slong *x,
           slong J, slong ks, slong m, slong prec)
{
    mag_t t, c, w;
    slong k;
    int chain = e->ks2 > ks && e->ks2 < J;
    int first = chain ? 1 : e->split, last = chain ? 2 : e->split;   /* whose bounds dsc holds */
    mag_init(t); mag_init(c); mag_init(w);
    mag_set(w, chain ? e->dsc2 + J : dsc + J);
    for (k = 0; k < 2 * m; k++)
    {
        acb_add_error_mag(Fb + k, w);
        mag_div_ui(w, w, (ulong) e->dr[last][J]);   /* dsc_J/R_J^k */
    }
    _bernoulli_factor(t, e->dr[first][ks], m, prec);
    mag_mul(c, t, dsc + ks);
    if (chain)
    {
        /* F_slow meets F_none at x_ks2: (F_slow - F_none) = (F - F_none) -
           (F - F_slow), within the sum of both disc bounds, each on a
           square at least the smaller one */
        _bernoulli_factor(t, FLINT_MIN(e->dr[1][e->ks2], e->dr[2][e->ks2]), m, prec);
        mag_add(w, dsc + e->ks2, e->dsc2 + e->ks2);
        mag_addmul(c, t, w);
    }
    for (k = ks; k < J; k++)
    {
        mag_mul_ui(t, phi + k, (ulong) (x[k + 1] - x[k] + 1));
        mag_add(c, c, t);
    }
    acb_add_error_mag(S, c);
    mag_clear(t); mag_clear(c); mag_clear(w);
}

static int _em_sum(arb_t res, slong *evals, time_em_pieces_t *out, const time_modes_t M, int what,
                   const arb_t tau, int tau_inf, slong N0, slong X, const mag_t goal, slong prec);

int
time_em_sum(arb_t res, slong *evals, const time_modes_t M, int what, const arb_t tau, int tau_inf,
            slong N0, slong X, const mag_t goal, slong prec)
{
    return _em_sum(res, evals, NULL, M, what, tau, tau_inf, N0, X, goal, prec);
}

void
time_em_pieces_init(time_em_pieces_t *P)
{
    int j;
    P->J = 0;
    for (j = 0; j < EM_MAX_PIECES; j++)
        mag_init(P->M + j), mag_init(P->phi + j);
}

void
time_em_pieces_clear(time_em_pieces_t *P)
{
    int j;
    for (j = 0; j < EM_MAX_PIECES; j++)
        mag_clear(P->M + j), mag_clear(P->phi + j);
}

int
time_em_sum_pieces(arb_t res, time_em_pieces_t *out, const time_modes_t M, int what, const arb_t tau,
                   slong N0, slong X, const mag_t goal, slong prec)
{
    slong evals;
    return _em_sum(res, &evals, out, M, what, tau, 0, N0, X, goal, prec);
}

/* time_em_sum; out (tests) receives the pieces, their summands and bounds */
static int
_em_sum(arb_t res, slong *evals, time_em_pieces_t *out, const time_modes_t M, int what, const arb_t tau,
        int tau_inf, slong N0, slong X, const mag_t goal, slong prec)
{
    em_t e;
    slong x[EM_MAX_PIECES + 1], J = 0, j, m = 0, k, round;
    mag_struct Mj[EM_MAX_PIECES], phi[EM_MAX_PIECES], dsc[EM_MAX_PIECES + 1], dsc2[EM_MAX_PIECES + 1];
    slong ks;                                        /* F_slow from piece ks on (ks = J: none) */
    int level[EM_MAX_PIECES];                        /* 0: one box or 4 a side; 1: 16 a side;
                                                        refined to 16 << (level + 1) */
    slong rho[EM_MAX_PIECES], rr;
    mag_t u;
    mag_t R, pg, t;
    acb_ptr Fa = NULL, Fb = NULL;
    acb_t a, b, Iv, S;
    arb_t B;
    int ok = 1;
    *evals = 0;
    arb_indeterminate(res);
    if (N0 < 8 || X <= N0 || N0 <= 2 * _q2_root_bound(M) + 2)
        return 0;                                    /* q2 might vanish in a rectangle */
    for (x[0] = N0; x[J] < X; J++)
    {
        if (J == EM_MAX_PIECES)
            return 0;
        x[J + 1] = x[J] > X / 2 ? X : 2 * x[J];
    }
    _em_init(e, M, what, tau, tau_inf, prec);
    J = _insert_fast_break(x, J, e, goal);
    mag_init(R); mag_init(pg); mag_init(t);
    acb_init(a); acb_init(b); acb_init(Iv); acb_init(S); arb_init(B);
    for (j = 0; j < J; j++)
        mag_init(Mj + j), mag_init(phi + j), level[j] = 0;
    for (j = 0; j <= J; j++)
        mag_init(dsc + j), mag_init(dsc2 + j);
    e->dsc2 = dsc2;
    /* M_j and rho_j by cost (_choose_bound), each piece's search from the
       one before's; then, while the remainder is too large, the pieces with
       the larger shares get finer boxes or a thinner rectangle */
    mag_div_ui(pg, goal, (ulong) (8 * J));
    ok = _bounds(Mj, rho, level, &ks, phi, dsc, e, x, J, 0, goal, pg, prec);
    if (!ok && ks < J)                               /* F_slow did not fit: F throughout */
        ok = _bounds(Mj, rho, level, &ks, phi, dsc, e, x, J, 1, goal, pg, prec);
    for (round = 0; ok && round <= EM_MAX_ROUNDS; round++)
    {
        /* m aims at goal/64: the ends are cheap, and the remainder is part
           of the radius (with crude M_j the first m meeting the goal left
           radii wider than the direct sum's) */
        mag_mul_2exp_si(t, goal, -6);
        m = _best_m(R, Mj, x, rho, J, t, prec);
        if (m > 0 && mag_cmp(R, goal) <= 0)
            break;
        for (j = 0; j < J && e->evals < EM_MAX_EVALS; j++)
        {
            e->slow = _piece_mode(e, j, ks);
            _remainder(t, Mj + j, x + j, rho + j, 1, m);
            if (mag_cmp(t, pg) <= 0 && _gauss_nodes(Mj + j, x, rho, j, pg, prec) > 0)
                continue;
            /* finer boxes, or the same at half the radius: the smaller share */
            mag_init(u);
            if (_rect_bound(u, e, x[j], x[j + 1], rho[j], WORD(16) << (level[j] + 1), EM_MAX_DEPTH, prec))
            {
                _remainder(t, u, x + j, rho + j, 1, m);
                rr = rho[j] / 2;
                if (rr > 0 && _rect_bound(Mj + j, e, x[j], x[j + 1], rr, WORD(16) << level[j], EM_MAX_DEPTH, prec))
                {
                    mag_t t2;
                    mag_init(t2);
                    _remainder(t2, Mj + j, x + j, &rr, 1, m);
                    if (mag_cmp(t2, t) < 0)
                        rho[j] = rr;
                    else
                        mag_set(Mj + j, u), level[j]++;
                    mag_clear(t2);
                }
                else
                    mag_set(Mj + j, u), level[j]++;
            }
            mag_clear(u);
        }
    }
    e->slow = 0;
    ok = ok && m > 0 && mag_cmp(R, goal) <= 0 && e->evals < EM_MAX_EVALS;
    for (j = 0; j < J && ok; j++)
        ok = _gauss_nodes(Mj + j, x, rho, j, pg, prec) > 0;
    if (!ok)
        goto cleanup;
    if (out != NULL)
    {
        out->J = J;
        for (j = 0; j < J; j++)
        {
            out->x[j] = x[j];
            out->mode[j] = _piece_mode(e, j, ks);
            mag_set(out->M + j, Mj + j);
            if (j >= ks)
                mag_set(out->phi + j, phi + j);
            else
                mag_zero(out->phi + j);
        }
        out->x[J] = x[J];
    }
    /* the integral: piece j in sub-pieces of length <= 2 rho_j, each with
       piece j's node count (pieces whose M_j is crude need more) */
    acb_zero(S);
    for (j = 0; j < J && ok; j++)
    {
        slong q, ns = _subs(x, rho, j), lo = x[j], hi;
        const gl_rule_struct *g = _rule(_gauss_nodes(Mj + j, x, rho, j, pg, prec), prec);
        for (q = 0; q < ns && ok; q++, lo = hi)
        {
            hi = x[j] + ((q + 1) * (x[j + 1] - x[j])) / ns;
            ok = hi - lo <= 2 * rho[j] && _gauss(Iv, e, lo, hi, rho[j], Mj + j, g->x, g->w, g->n, prec);
            if (j >= ks)
            {
                mag_mul_ui(t, phi + j, (ulong) (hi - lo));   /* the nodes give F = F_slow + F_fast */
                acb_add_error_mag(Iv, t);
            }
            acb_add(S, S, Iv, prec);
        }
    }
    /* the ends: (F(a) + F(b))/2 and the Bernoulli terms */
    Fa = _acb_vec_init(2 * m);
    Fb = _acb_vec_init(2 * m);
    acb_set_si(a, x[0]);
    acb_set_si(b, x[J]);
    ok = ok && _em_series(Fa, e, a, 2 * m, prec) && _em_series(Fb, e, b, 2 * m, prec);
    if (ok && ks < J)
        _fast_ends(S, Fb, dsc, phi, e, x, J, ks, m, prec);
    if (ok)
    {
        acb_add(Iv, Fa, Fb, prec);
        acb_mul_2exp_si(Iv, Iv, -1);
        acb_add(S, S, Iv, prec);
        for (k = 1; k <= m; k++)
        {
            arb_bernoulli_ui(B, (ulong) (2 * k), prec);
            arb_div_ui(B, B, (ulong) (2 * k), prec);
            acb_sub(Iv, Fb + 2 * k - 1, Fa + 2 * k - 1, prec);
            acb_mul_arb(Iv, Iv, B, prec);
            acb_add(S, S, Iv, prec);
        }
        /* F is real on the real axis: the real part, with the remainder */
        arb_set(res, acb_realref(S));
        arb_add_error_mag(res, R);
        /* A result wider than its goal (nodes or ends that lost bits: at
           b = 1e-6, tau = 1e3 the integral's pieces are 3e7 and lost 19
           bits, 17 times the goal) is still proved: it is returned, and
           the caller's next pass takes the bits it missed.  Refusing it
           sent the caller to the direct sum, which at b = 1e-6 needs 4e7
           modes and refused in turn. */
    }
cleanup:
    *evals = e->evals;
    if (Fa != NULL)
        _acb_vec_clear(Fa, 2 * m), _acb_vec_clear(Fb, 2 * m);
    for (j = 0; j < J; j++)
        mag_clear(Mj + j), mag_clear(phi + j);
    for (j = 0; j <= J; j++)
        mag_clear(dsc + j), mag_clear(dsc2 + j);
    _em_clear(e);
    mag_clear(R); mag_clear(pg); mag_clear(t);
    acb_clear(a); acb_clear(b); acb_clear(Iv); acb_clear(S); arb_clear(B);
    return ok && arb_is_finite(res);
}

/* the sign of f on the real interval [A, B] (the centred form), or 0 */
static int
_sign_on(const arb_poly_t f, slong A, slong B, slong prec)
{
    arb_poly_t g;
    arb_t c, d;
    int s;
    arb_poly_init(g); arb_init(c); arb_init(d);
    arb_set_si(c, A + B);
    arb_mul_2exp_si(c, c, -1);
    arb_poly_taylor_shift(g, f, c, prec);
    arb_zero(d);
    mag_set_ui(arb_radref(d), (ulong) (B - A));
    mag_mul_2exp_si(arb_radref(d), arb_radref(d), -1);
    arb_poly_evaluate(d, g, d, prec);
    s = arb_is_positive(d) ? 1 : arb_is_negative(d) ? -1 : 0;
    arb_poly_clear(g); arb_clear(c); arb_clear(d);
    return s;
}

/* f has the sign sg on every integer of [A, B], halving while not proved */
static int
_sign_prove(const arb_poly_t f, int sg, slong A, slong B, int depth, slong prec)
{
    slong m;
    if (_sign_on(f, A, B, prec) == sg)
        return 1;
    if (B == A || depth > 60)
        return 0;
    m = A + (B - A) / 2;
    return _sign_prove(f, sg, A, m, depth + 1, prec) && _sign_prove(f, sg, m + 1, B, depth + 1, prec);
}

/* the sign of f on every real n >= N0 when the exact shift proves it, else
   0: the numerator of f(N0 + t) (f = num/den, den > 0), its nonzero
   coefficients of one sign and its constant term f(N0) den not 0 (Descartes:
   no sign change, no positive root; and sg g(t) >= sg g(0) > 0 for t >= 0) */
static int
_sign_shift(const fmpq_poly_t f, slong N0)
{
    fmpz_poly_t g;
    fmpz_t c;
    slong i;
    int sg;
    fmpz_poly_init(g); fmpz_init(c);
    fmpq_poly_get_numerator(g, f);
    fmpz_set_si(c, N0);
    fmpz_poly_taylor_shift(g, g, c);
    sg = g->length > 0 ? fmpz_sgn(g->coeffs) : 0;
    for (i = 1; i < g->length && sg != 0; i++)
        if (fmpz_sgn(g->coeffs + i) == -sg)
            sg = 0;
    fmpz_poly_clear(g); fmpz_clear(c);
    return sg;
}

int
time_stable_from(const time_modes_t M, slong N0, slong prec)
{
    int k, sg = _sign_shift(M->q[2], N0), ok;
    if (sg == 0)
        sg = time_poly_sign_from(M->q[2], N0 - 1, prec);
    ok = sg != 0;
    for (k = 0; k < 2 && ok; k++)
    {
        arb_poly_t f;
        slong Nd = N0 - 1;
        if (fmpq_poly_is_zero(M->q[k]) || _sign_shift(M->q[k], N0) == sg)
            continue;                                /* the factor s of bending only, or proved */
        /* where the leading term takes over, then the intervals below it */
        while (Nd < CAPMOB_MAX_TERMS_LIMIT && time_poly_sign_from(M->q[k], Nd, prec) != sg)
            Nd = 2 * Nd + 1;
        ok = Nd < CAPMOB_MAX_TERMS_LIMIT;
        if (ok && Nd > N0 - 1)
        {
            arb_poly_init(f);
            arb_poly_set_fmpq_poly(f, M->q[k], prec);
            ok = _sign_prove(f, sg, N0, Nd, 0, prec);
            arb_poly_clear(f);
        }
    }
    return ok;
}

/* for tests (tests/t-time.c): F, F_slow and F_fast at the point or box z,
   and phi >= |F_fast| on the real segment [A, B] as the split bounds it;
   1 when all are finite */
int
time_em_parts(acb_t F, acb_t Fs, acb_t Ff, mag_t phi, const time_modes_t M, int what, const arb_t tau,
              const acb_t z, slong A, slong B, slong prec)
{
    em_t e;
    int ok;
    _em_init(e, M, what, tau, 0, prec);
    ok = e->deg == 2 && _em_series(F, e, z, 1, prec);
    e->slow = 1;
    if (ok)
        ok = _em_series(Fs, e, z, 1, prec) && _f_fast(Ff, e, z, prec);
    e->slow = 0;
    mag_zero(phi);
    ok = ok && _fast_on(phi, e, A, B, 0, NULL);
    _em_clear(e);
    return ok;
}

int
time_em_parts_none(acb_t F, acb_t Fn, mag_t bz, mag_t phi, const time_modes_t M, int what,
                   const arb_t tau, const acb_t z, slong A, slong B, slong prec)
{
    em_t e;
    int ok;
    _em_init(e, M, what, tau, 0, prec);
    ok = _em_series(F, e, z, 1, prec);
    e->slow = 2;
    ok = ok && _em_series(Fn, e, z, 1, prec);
    e->slow = 0;
    e->fast = 2;
    ok = ok && _fast_mag(bz, e, z, EM_BOX_PREC);
    mag_zero(phi);
    ok = ok && _fast_on(phi, e, A, B, 0, NULL);
    _em_clear(e);
    return ok;
}

/* for tests: _no_zero for the polynomial f on the ball z, with the
   dominant index a (-1: the ball's own) */
int
time_em_no_zero(const fmpq_poly_t f, slong a, const acb_t z, slong prec)
{
    em_t e;
    int ok;
    arb_poly_init(e->nz_q + 0);
    arb_poly_set_fmpq_poly(e->nz_q + 0, f, prec);
    e->blen = FLINT_MAX(1, e->nz_q->length);
    e->nz_a[0] = a;
    _box_init(e);
    ok = e->nz_q->length > 0 && a < e->nz_q->length && _no_zero(e, 0, z, prec);
    _box_clear(e);
    arb_poly_clear(e->nz_q + 0);
    return ok;
}
