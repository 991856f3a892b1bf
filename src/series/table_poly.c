/* Evaluation of the generated coefficient tables (tools/derive_series.py) as
   polynomials in n with ball coefficients at given parameters, and the
   quantities' descriptors. */

#include "series/series.h"

int
_capmob_table_degree_alpha(const capmob_monomial_t *tab, slong len)
{
    slong i;
    int d = 0;
    for (i = 0; i < len; i++)
        d = FLINT_MAX(d, tab[i].alpha);
    return d;
}

int
_capmob_table_degree_alphaB(const capmob_monomial_t *tab, slong len)
{
    slong i;
    int d = 0;
    for (i = 0; i < len; i++)
        d = FLINT_MAX(d, tab[i].alphaB);
    return d;
}

#define MAXPOW 16

void
_capmob_table_poly(acb_poly_t P, const capmob_monomial_t *tab, slong len,
                   const capmob_params_t par, int top_alpha, int top_alphaB,
                   slong prec)
{
    _capmob_table_poly_var(P, tab, len, par, top_alpha, top_alphaB, par->x, prec);
}

void
_capmob_table_poly_var(acb_poly_t P, const capmob_monomial_t *tab, slong len,
                       const capmob_params_t par, int top_alpha, int top_alphaB,
                       const arb_t var, slong prec)
{
    acb_struct apow[MAXPOW], bpow[MAXPOW];
    arb_struct cpow[MAXPOW], xpow[MAXPOW];
    acb_t term;
    slong i, k;

    for (k = 0; k < MAXPOW; k++)
    {
        acb_init(apow + k); acb_init(bpow + k);
        arb_init(cpow + k); arb_init(xpow + k);
    }
    acb_init(term);
    acb_one(apow); acb_one(bpow); arb_one(cpow); arb_one(xpow);
    for (k = 1; k < MAXPOW; k++)
    {
        acb_mul(apow + k, apow + k - 1, par->alpha, prec);
        acb_mul(bpow + k, bpow + k - 1, par->alphaB, prec);
        arb_mul(cpow + k, cpow + k - 1, par->C, prec);
        arb_mul(xpow + k, xpow + k - 1, var, prec);
    }

    acb_poly_zero(P);
    for (i = 0; i < len; i++)
    {
        const capmob_monomial_t *m = tab + i;
        if (m->alpha >= MAXPOW || m->alphaB >= MAXPOW || m->C >= MAXPOW || m->x >= MAXPOW)
            flint_abort();      /* a table outside what this evaluator was written for */
        /* the limits keep the monomials of top degree, with the power itself set to 1 */
        if (par->alpha_inf && m->alpha != top_alpha)
            continue;
        if (par->alphaB_inf && m->alphaB != top_alphaB)
            continue;
        acb_set_si(term, m->coef);
        if (!par->alpha_inf)
            acb_mul(term, term, apow + m->alpha, prec);
        if (!par->alphaB_inf)
            acb_mul(term, term, bpow + m->alphaB, prec);
        acb_mul_arb(term, term, cpow + m->C, prec);
        acb_mul_arb(term, term, xpow + m->x, prec);
        if (acb_is_zero(term))
            continue;           /* keeps exactly absent terms from setting the degree */
        if (m->n >= acb_poly_length(P))
            acb_poly_fit_length(P, m->n + 1);
        {
            acb_t c;
            acb_init(c);
            acb_poly_get_coeff_acb(c, P, m->n);
            acb_add(c, c, term, prec);
            acb_poly_set_coeff_acb(P, m->n, c);
            acb_clear(c);
        }
    }

    for (k = 0; k < MAXPOW; k++)
    {
        acb_clear(apow + k); acb_clear(bpow + k);
        arb_clear(cpow + k); arb_clear(xpow + k);
    }
    acb_clear(term);
}

const capmob_quantity_desc_t *
capmob_quantity_desc(int quantity)
{
    int i;
    for (i = 0; i < 3; i++)
        if (capmob_quantity_descs[i].quantity == quantity)
            return capmob_quantity_descs + i;
    return NULL;
}

void
_capmob_quantity_prefactor(arb_t c, const capmob_quantity_desc_t *d, const capmob_params_t par, slong prec)
{
    if (d->pre_b)
        arb_mul_si(c, par->b, d->pre_num, prec);
    else
        arb_set_si(c, d->pre_num);
    if ((d->pre_den & (d->pre_den - 1)) == 0)
        arb_mul_2exp_si(c, c, -(slong) (FLINT_BIT_COUNT(d->pre_den) - 1));    /* exact */
    else
        arb_div_ui(c, c, d->pre_den, prec);
}
