/* capmob_point_t: the exact inputs, and their conversion to balls. */
#include <stdio.h>
#include "capmob.h"

void
capmob_point_init(capmob_point_t p)
{
    fmpq_init(p->b); fmpq_init(p->h); fmpq_init(p->C);
    fmpq_init(p->alpha_re); fmpq_init(p->alpha_im);
    fmpq_init(p->alphaB_re); fmpq_init(p->alphaB_im);
    fmpq_one(p->C);                         /* SPEC default C = 1 */
    p->alpha_inf = p->alphaB_inf = 0;
}

void
capmob_point_clear(capmob_point_t p)
{
    fmpq_clear(p->b); fmpq_clear(p->h); fmpq_clear(p->C);
    fmpq_clear(p->alpha_re); fmpq_clear(p->alpha_im);
    fmpq_clear(p->alphaB_re); fmpq_clear(p->alphaB_im);
}

void
capmob_point_set(capmob_point_t res, const capmob_point_t p)
{
    fmpq_set(res->b, p->b); fmpq_set(res->h, p->h); fmpq_set(res->C, p->C);
    fmpq_set(res->alpha_re, p->alpha_re); fmpq_set(res->alpha_im, p->alpha_im);
    fmpq_set(res->alphaB_re, p->alphaB_re); fmpq_set(res->alphaB_im, p->alphaB_im);
    res->alpha_inf = p->alpha_inf;
    res->alphaB_inf = p->alphaB_inf;
}

/* B = 2/(1+C), so alpha = -4iBh/beta = -8ih/((1+C) beta): purely imaginary. */
void
capmob_point_set_beta(capmob_point_t p, const fmpq_t beta)
{
    fmpq_t t;
    fmpq_init(t);
    fmpq_add_si(t, p->C, 1);
    fmpq_mul(t, t, beta);
    fmpq_div(t, p->h, t);
    fmpq_mul_si(p->alpha_im, t, -8);
    fmpq_zero(p->alpha_re);
    p->alpha_inf = 0;
    fmpq_clear(t);
}

/* alphaB = -6iB EB h^3/beta = -12i EB h^3/((1+C) beta). */
void
capmob_point_set_beta_EB(capmob_point_t p, const fmpq_t beta, const fmpq_t EB)
{
    fmpq_t t, h3;
    fmpq_init(t); fmpq_init(h3);
    fmpq_pow_si(h3, p->h, 3);
    fmpq_add_si(t, p->C, 1);
    fmpq_mul(t, t, beta);
    fmpq_div(t, h3, t);
    fmpq_mul(t, t, EB);
    fmpq_mul_si(p->alphaB_im, t, -12);
    fmpq_zero(p->alphaB_re);
    p->alphaB_inf = 0;
    fmpq_clear(t); fmpq_clear(h3);
}

/* alphaB = -32i h^3/betaB^3. */
void
capmob_point_set_betaB(capmob_point_t p, const fmpq_t betaB)
{
    fmpq_t t, h3;
    fmpq_init(t); fmpq_init(h3);
    fmpq_pow_si(h3, p->h, 3);
    fmpq_pow_si(t, betaB, 3);
    fmpq_div(t, h3, t);
    fmpq_mul_si(p->alphaB_im, t, -32);
    fmpq_zero(p->alphaB_re);
    p->alphaB_inf = 0;
    fmpq_clear(t); fmpq_clear(h3);
}

int
capmob_point_check(const capmob_point_t p, char *msg, size_t msglen)
{
    if (fmpq_sgn(p->b) <= 0)
        return snprintf(msg, msglen, "key 'b': the particle radius must be > 0"), CAPMOB_ERR_INPUT;
    if (fmpq_sgn(p->h) <= 0)
        return snprintf(msg, msglen, "key 'h': the distance to the membrane must be > 0"), CAPMOB_ERR_INPUT;
    if (fmpq_cmp(p->b, p->h) >= 0)
        return snprintf(msg, msglen, "key 'b': the particle radius must be smaller than h (b < h)"), CAPMOB_ERR_INPUT;
    if (fmpq_sgn(p->C) < 0)
        return snprintf(msg, msglen, "key 'C': the Skalak ratio must be >= 0"), CAPMOB_ERR_INPUT;
    if (p->alpha_inf && p->alphaB_inf)
        return snprintf(msg, msglen, "keys 'alpha' and 'alphaB': both infinite is an ambiguous limit; give one finite"), CAPMOB_ERR_INPUT;
    return CAPMOB_OK;
}

void
capmob_params_init(capmob_params_t par)
{
    arb_init(par->b); arb_init(par->h); arb_init(par->C);
    arb_init(par->x); arb_init(par->y);
    acb_init(par->alpha); acb_init(par->alphaB);
    acb_init(par->alpha2); acb_init(par->alpha_alphaB);
    par->alpha_inf = par->alphaB_inf = 0;
    par->has_shear = par->has_bending = par->is_real = 0;
}

void
capmob_params_clear(capmob_params_t par)
{
    arb_clear(par->b); arb_clear(par->h); arb_clear(par->C);
    arb_clear(par->x); arb_clear(par->y);
    acb_clear(par->alpha); acb_clear(par->alphaB);
    acb_clear(par->alpha2); acb_clear(par->alpha_alphaB);
}

void
capmob_params_set_point(capmob_params_t par, const capmob_point_t p, slong prec)
{
    fmpq_t x;
    fmpq_init(x);
    arb_set_fmpq(par->b, p->b, prec);
    arb_set_fmpq(par->h, p->h, prec);
    arb_set_fmpq(par->C, p->C, prec);
    fmpq_add_si(x, p->h, 1);
    fmpq_inv(x, x);                           /* x = 1/(1+h), exact */
    arb_set_fmpq(par->x, x, prec);
    fmpq_mul(x, x, x);
    arb_set_fmpq(par->y, x, prec);
    par->alpha_inf = p->alpha_inf;
    par->alphaB_inf = p->alphaB_inf;
    if (p->alpha_inf)
        acb_zero(par->alpha);                 /* unused: the limit is taken exactly */
    else
    {
        arb_set_fmpq(acb_realref(par->alpha), p->alpha_re, prec);
        arb_set_fmpq(acb_imagref(par->alpha), p->alpha_im, prec);
    }
    if (p->alphaB_inf)
        acb_zero(par->alphaB);
    else
    {
        arb_set_fmpq(acb_realref(par->alphaB), p->alphaB_re, prec);
        arb_set_fmpq(acb_imagref(par->alphaB), p->alphaB_im, prec);
    }
    acb_sqr(par->alpha2, par->alpha, prec);
    acb_mul(par->alpha_alphaB, par->alpha, par->alphaB, prec);
    par->has_shear = p->alpha_inf || !(fmpq_is_zero(p->alpha_re) && fmpq_is_zero(p->alpha_im));
    par->has_bending = p->alphaB_inf || !(fmpq_is_zero(p->alphaB_re) && fmpq_is_zero(p->alphaB_im));
    par->is_real = (p->alpha_inf || fmpq_is_zero(p->alpha_im))
        && (p->alphaB_inf || fmpq_is_zero(p->alphaB_im));
    fmpq_clear(x);
}
