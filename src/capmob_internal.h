/* Internal declarations shared by capmob's modules (not installed). */
#ifndef CAPMOB_INTERNAL_H
#define CAPMOB_INTERNAL_H

#include "capmob.h"
#include "acb_poly.h"

/* One monomial coef * n^i * alpha^j * alphaB^k * C^l * x^m of a generated
   coefficient table (tools/derive_series.py). */
typedef struct
{
    int coef, n, alpha, alphaB, C, x;
}
capmob_monomial_t;

extern const capmob_monomial_t capmob_self_tail_num[];
extern const slong capmob_self_tail_num_len;
extern const capmob_monomial_t capmob_self_tail_den[];
extern const slong capmob_self_tail_den_len;

/* The rational function G(n) = NUM(n)/DEN(n) of a table, as polynomials in n
   with ball coefficients at the given parameters; the limits alpha = inf and
   alphaB = inf keep the monomials of top degree in that parameter. */
void _capmob_table_poly(acb_poly_t P, const capmob_monomial_t *tab, slong len,
                        const capmob_params_t par, int top_alpha, int top_alphaB,
                        slong prec);

/* Largest power of alpha (or alphaB) in a table. */
int _capmob_table_degree_alpha(const capmob_monomial_t *tab, slong len);
int _capmob_table_degree_alphaB(const capmob_monomial_t *tab, slong len);

/* Reduced term G(n) = g_n / (n^2 x^(2n)) from the tables, for tests. */
void _capmob_self_reduced_term_table(acb_t G, slong n, const capmob_params_t par, slong prec);

/* The tail bound's polynomials, computed once per parameter point. */
typedef struct
{
    int kind;                   /* 0: G = 0; 1: bound below; 2: no bound */
    acb_poly_t revN, revD;      /* t^d NUM(1/t), t^d DEN(1/t) */
    mag_t c;                    /* upper bound of 3b/4 */
    arb_t y;                    /* x^2 */
    slong prec;
}
capmob_self_tail_struct;
typedef capmob_self_tail_struct capmob_self_tail_t[1];

void _capmob_self_tail_init(capmob_self_tail_t tail, const capmob_params_t par, slong prec);
void _capmob_self_tail_clear(capmob_self_tail_t tail);
void _capmob_self_tail_eval(mag_t bound, const capmob_self_tail_t tail, slong N);

/* One term g_n of the self series (without the factor 3b/4); xn = x^n.
   _capmob_self_term picks the fast real-coefficient form for finite
   parameters (src/self_term.c) and the general solve for the limits. */
int _capmob_self_term(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec);
int _capmob_self_term_solve(acb_t g, slong n, const capmob_params_t par, const arb_t xn, slong prec);
void _capmob_self_term_fast(acb_t g, slong n, const capmob_params_t par, const acb_t a2,
                            const acb_t aab, const arb_t xn, slong prec);

/* Adds a tail bound to an enclosure (to the real part only for real parameters). */
void _capmob_add_tail(acb_t z, const capmob_params_t par, const mag_t tail);

/* Upper bound of sum_{n >= na} n^2 y^n for 0 <= y < 1 (closed form). */
void _capmob_sum_n2_geom_bound(mag_t res, const arb_t y, ulong na, slong prec);

#endif
