/* series: the series capmob sums (self, ur, utheta) -- the generated
   coefficient tables (tables.c, tools/derive_series.py), their evaluation
   (table_poly.c), the terms (term.c, self_term.c), the proved tail bound
   (tail.c), the direct sum to a tolerance at one precision (sum.c) and the
   closed form near the planar limit (fraction.c).

   May call modes and core.  The adaptive precision loop around these passes
   is in eval/. */
#ifndef CAPMOB_SERIES_H
#define CAPMOB_SERIES_H

#include "acb_poly.h"
#include "flint/fmpz_poly.h"
#include "acb_hypgeom.h"
#include "modes/modes.h"

/* One monomial coef * n^i * alpha^j * alphaB^k * C^l * x^m of a generated
   coefficient table (tools/derive_series.py). */
typedef struct
{
    int coef, n, alpha, alphaB, C, x;
}
capmob_monomial_t;

/* F(n) = NUM/DEN with term_n = x^{j n} F(n) (times a Legendre factor), and
   k the growth of F that the tail bound assumes (F/n^k bounded). */
typedef struct
{
    const capmob_monomial_t *num;
    slong num_len;
    const capmob_monomial_t *den;
    slong den_len;
    int j, k;
}
capmob_series_table_t;

extern const capmob_series_table_t capmob_table_self, capmob_table_ur, capmob_table_utheta;

/* What the code needs to know of a series quantity, one descriptor each,
   generated beside the tables: its tables, the Legendre factor of its terms
   (term_n = x^{jn} F(n) times 1, P_n(cos theta) or dP_n/dtheta) and its
   prefactor (pre_num/pre_den) b^pre_b: self 3b/4, ur and utheta -1. */
enum { CAPMOB_WEIGHT_NONE = 0, CAPMOB_WEIGHT_P = 1, CAPMOB_WEIGHT_DP = 2 };
typedef struct
{
    int quantity, index;        /* index: 0, 1, 2 in capmob_quantity_descs */
    const capmob_series_table_t *table, *table_u;
    int weight;
    int pre_num, pre_den, pre_b;
}
capmob_quantity_desc_t;
extern const capmob_quantity_desc_t capmob_quantity_descs[3];
/* the descriptor of CAPMOB_SELF, CAPMOB_UR or CAPMOB_UTHETA; NULL otherwise */
const capmob_quantity_desc_t *capmob_quantity_desc(int quantity);
/* c = the prefactor at the point (exact but for the rounding of b's product) */
void _capmob_quantity_prefactor(arb_t c, const capmob_quantity_desc_t *d, const capmob_params_t par,
                                slong prec);
/* the same in u = 1 - x^2 (the monomials' x field is the power of u): the double engine */
extern const capmob_series_table_t capmob_table_u_self, capmob_table_u_ur, capmob_table_u_utheta;

/* The rational function G(n) = NUM(n)/DEN(n) of a table, as polynomials in n
   with ball coefficients at the given parameters; the limits alpha = inf and
   alphaB = inf keep the monomials of top degree in that parameter. */
void _capmob_table_poly(acb_poly_t P, const capmob_monomial_t *tab, slong len,
                        const capmob_params_t par, int top_alpha, int top_alphaB,
                        slong prec);

/* The same with the table's last variable set to var (u = 1 - x^2 for the
   _u tables). */
void _capmob_table_poly_var(acb_poly_t P, const capmob_monomial_t *tab, slong len,
                            const capmob_params_t par, int top_alpha, int top_alphaB,
                            const arb_t var, slong prec);

/* Largest power of alpha (or alphaB) in a table. */
int _capmob_table_degree_alpha(const capmob_monomial_t *tab, slong len);
int _capmob_table_degree_alphaB(const capmob_monomial_t *tab, slong len);

/* F(n) of a table at an integer n, for tests. */
void _capmob_series_reduced_term_table(acb_t F, const capmob_series_table_t *tab, slong n,
                                       const capmob_params_t par, slong prec);

/* A tail bound's polynomials, computed once per parameter point. */
typedef struct
{
    int kind;                   /* 0: F = 0; 1: bound below; 2: no bound */
    acb_poly_t revN, revD;      /* t^d NUM(1/t), t^d (n^k DEN)(1/t) */
    mag_t c;                    /* upper bound of the series' prefactor */
    arb_t z;                    /* x^j */
    int K;                      /* power of n in the geometric sums */
    int weight_sqrt_nu;         /* terms carry dP_n/dtheta, |.| <= sqrt(n(n+1)) */
    slong prec;
}
capmob_series_tail_struct;
typedef capmob_series_tail_struct capmob_series_tail_t[1];

void _capmob_series_tail_init(capmob_series_tail_t tail, const capmob_series_table_t *tab,
                              int weight_sqrt_nu, const mag_t prefactor,
                              const capmob_params_t par, slong prec);
/* the same from NUM and DEN already built (any common positive scale: the
   bound uses their ratio) */
void _capmob_series_tail_init_polys(capmob_series_tail_t tail, const capmob_series_table_t *tab,
                                    int weight_sqrt_nu, const mag_t prefactor, const capmob_params_t par,
                                    const acb_poly_t num, const acb_poly_t den, slong prec);
void _capmob_series_tail_clear(capmob_series_tail_t tail);
void _capmob_series_tail_eval(mag_t bound, const capmob_series_tail_t tail, slong N);
void _capmob_self_tail_init(capmob_series_tail_t tail, const capmob_params_t par, slong prec);

/* One term g_n of the self series (without the factor 3b/4); xn = x^n.
   _capmob_self_term picks the fast real-coefficient form for finite
   parameters (src/series/self_term.c) and the general solve for the limits. */
int _capmob_self_term(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec);
int _capmob_self_term_solve(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec);
void _capmob_self_term_coeffs(arb_ptr W, arb_ptr d, slong n, const capmob_params_t par, slong prec);
void _capmob_self_term_fast(acb_t g, slong n, const capmob_params_t par, const acb_t a2,
                            const acb_t aab, const arb_t xn, slong prec);

/* A series term from exact integers (exact.c): at a point of exact
   rational inputs, g_n = z^n NUM_S(n)/DEN_S(n) (z = x^j of the table: self's
   term, or U_r's and U_theta's before their Legendre factor) with
   Gaussian-integer polynomials built once; ok = 0 where it does not apply
   (alpha or alphaB infinite, a frequency in Hz, coefficients past
   CAPMOB_EXACT_MAX_BITS). */
#define CAPMOB_EXACT_MAX_BITS 4096
typedef struct
{
    int ok;
    fmpz_poly_t num_re, num_im, den_re, den_im;
    fmpz_t n;
    fmpz v[7];                  /* scratch */
    /* the four polynomials' forward differences Delta^k P(at), k = 0..deg,
       so that the next n costs deg additions (at = 0: none yet) */
    fmpz *fd[4];
    slong deg[4], at;
    /* the same in two's-complement 128-bit integers (two limbs, low first)
       while every Delta^k P(m) provably fits (fast, up to n128): a term's
       differences by limb additions, not fmpz calls */
    ulong *w[4];
    int fast;
    slong n128;
    /* the direct sum in fixed point (_capmob_exact_add): z = x^j =
       znum/zden, X = floor(2^P z^n), the sums of the terms' fixed-point
       parts, err >= sum n B_n (B_n >= |NUM_S conj DEN_S|/|DEN_S|^2 by part)
       and count terms, each off by at most n B_n + 2 units of 2^-P */
    fmpz_t znum, zden, X, sre, sim, q, t;
    mag_t err;
    slong P, want, count;
}
capmob_exact_struct;
typedef capmob_exact_struct capmob_exact_t[1];

/* E->ok, set up for the table T at the point p (p = NULL: not wanted, ok =
   0); clear it either way */
int _capmob_exact_init(capmob_exact_t E, const capmob_series_table_t *T, const capmob_point_struct *p);
void _capmob_exact_clear(capmob_exact_t E);
/* NUM_S and DEN_S as ball polynomials (for the tail bound) */
void _capmob_exact_polys(acb_poly_t num, acb_poly_t den, const capmob_exact_struct *E, slong prec);
/* the term n, from zn = z^n */
int _capmob_exact_term(acb_t g, capmob_exact_t E, slong n, const arb_t zn, slong prec);
/* the direct sum of the terms 1, 2, ... in fixed point, one rounding bound
   for the whole sum (docs/self-mobility.md, "The sum in fixed point"):
   start it for an absolute accuracy of about 2^-prec times the first
   term (guard = the extra bits of 2^-P), add the terms in order, and get
   the sum so far as a ball */
void _capmob_exact_sum_start(capmob_exact_t E, slong prec, slong guard);
int _capmob_exact_add(capmob_exact_t E, slong n);
void _capmob_exact_sum_get(acb_t s, const capmob_exact_struct *E, slong prec);

/* Adds a tail bound to an enclosure (to the real part only for real parameters). */
void _capmob_add_tail(acb_t z, const capmob_params_t par, const mag_t tail);

/* Upper bound of sum_{n >= na} n^K z^n for 0 <= z < 1, K <= 4 (closed form). */
void _capmob_sum_nk_geom_bound(mag_t res, const arb_t z, ulong na, int K, slong prec);
/* The sum itself, as a ball, given 1 - z computed without cancellation. */
void _capmob_sum_nk_geom(arb_t res, const arb_t z, const arb_t one_minus_z, ulong na, int K, slong prec);

/* S = sum_{n >= N} z^n/(n - rho) for 0 < z < 1 and a pole rho far from the
   summation range (at least 256 from every n >= N, and |ln z| <= 1/256), by
   Euler-Maclaurin with a proved remainder (fraction.c, docs/fraction-sum.md,
   "Far poles"); returns 0 where that does not apply or would not reach about
   prec bits.  Exported for tests. */
int _capmob_series_far_pole_sum(acb_t res, const acb_t rho, const arb_t z, const arb_t one_minus_z,
                                slong N, slong prec);
/* E1(w) on a ball w off (-inf, 0]: Arb's E1 at the midpoint plus the mean
   value bound |w - m| sup |e^{-w}/w| (fraction.c).  Exported for tests. */
void _capmob_series_e1(acb_t res, const acb_t w, slong prec);

/* the same with K Euler-Maclaurin terms (0: as many as prec needs) */
int _capmob_series_far_pole_sum_K(acb_t res, const acb_t rho, const arb_t z, const arb_t one_minus_z,
                                  slong N, slong K, slong prec);

/* The Legendre recurrences at cos(theta) = t (sum.c): P_{n-1}, P_n and their
   t-derivatives, from (P_0, P_1) by _capmob_legendre_next(L, n, prec)
   (to (P_n, P_{n+1})), re-anchored with Arb's Legendre functions when the
   radius has used up the guard. */
#define CAPMOB_LEGENDRE_GUARD 128  /* the recurrence's bits above the working precision */
typedef struct
{
    arb_t t;                    /* cos(theta) */
    arb_t Pm, P, dPm, dP;
    slong last;                 /* the n of the last anchor (P_n exact or Arb's) */
    mag_t rP, rdP;              /* the radii of P_n, P'_n there */
}
capmob_legendre_t;

void _capmob_legendre_init(capmob_legendre_t *L, const arb_t t);
void _capmob_legendre_clear(capmob_legendre_t *L);
void _capmob_legendre_next(capmob_legendre_t *L, slong n, slong prec);
/* the same at the point p: cos(theta) from p's exact theta to prec + the
   guard when p gives theta, else t (the caller's cos(theta) ball) */
void _capmob_legendre_init_point(capmob_legendre_t *L, const arb_t t, const capmob_point_struct *p, slong prec);

/* T(rho) = sum_{n >= N0} x^n W_n/(n - rho), W_n = P_n(cos theta) (CAPMOB_UR)
   or dP_n/dtheta (CAPMOB_UTHETA), by its expansion in 1/rho with a proved
   remainder (fraction.c, docs/fraction-sum.md, "Far poles of U_r,
   U_theta"); returns 0 where that does not reach 2^-(prec+20).  J_force > 0
   takes that many terms instead, where it serves (the remainder bound then
   covers the rest).  Exported for tests. */
int _capmob_series_legendre_far_T(acb_t res, int quantity, const capmob_params_t par, slong N0,
                                  const acb_t rho, slong J_force, slong prec);

/* T(rho) as above by the split of the pole sum (an integral over [0, v0]
   and a series in (x e^{-v0})^n; fraction.c, docs/fraction-sum.md, "A split
   of the pole sum"); 0 where it does not apply.  N1_force > |rho| sums that
   many series terms instead (the rest's bound then covers the others).
   Exported for tests. */
int _capmob_series_legendre_split_T(acb_t res, int quantity, const capmob_params_t par, slong N0,
                                    const acb_t rho, slong N1_force, slong prec);

/* S(rho) = sum_{n >= N0} z^n/(n - rho), 0 < |z| < 1, by the same expansion
   of the geometric kernel; 0 where it does not reach 2^-(prec+20); J_force
   as above.  Exported for tests. */
int _capmob_series_geom_far_T(acb_t res, const acb_t rho, const arb_t z, slong N0, slong J_force, slong prec);

/* dmu/mu0 (quantity CAPMOB_SELF), or U_r at theta = 0 or pi (CAPMOB_UR, par
   set at a pole), with no truncation: the first terms summed, the rest in
   closed form by partial fractions of the general term over x^{jn} and Lerch
   transcendents (src/series/fraction.c, docs/fraction-sum.md); *terms gets
   the number of terms summed.  Returns CAPMOB_OK, CAPMOB_ERR_INPUT for other
   quantities, or CAPMOB_ERR_SINGULAR when the poles could not be isolated at
   this precision or lie too close to the summation range. */
int _capmob_series_fraction_sum(acb_t res, slong *terms, int quantity, const capmob_params_t par,
                                slong prec);
/* the same, declining (CAPMOB_ERR_SINGULAR) when the guard for clustered poles
   would exceed guard_max bits; with the point pt (or NULL), the parameters are
   recomputed at the working precision */
int _capmob_series_fraction_sum_capped(acb_t res, slong *terms, int quantity, const capmob_params_t par,
                                       const capmob_point_struct *pt, slong guard_max, slong prec);

/* One pass of each kind at a fixed precision (src/series/sum.c, pair.c, planar.c). */
int _capmob_series_pass(acb_t res, slong *terms, mag_t tail_used, int quantity,
                        const capmob_params_t par, const capmob_point_t p,
                        const capmob_tol_t tol, slong max_terms, slong prec);
/* several series quantities from one sum: (CAPMOB_UR, CAPMOB_UTHETA) share their
   interior coefficients */
int _capmob_series_pass_multi(acb_ptr res, slong *terms, mag_ptr tail_used, const int *quantity, int nq,
                              const capmob_params_t par, const capmob_point_t p,
                              const capmob_tol_t tol, slong max_terms, slong prec);
#endif
