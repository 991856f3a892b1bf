/* Physical units (appendix transformationEquations).

   With the capsule radius a, lengths scale as b = b~/a, h = h~/a, and
       i alpha  = 2 kappaS/(3 eta omega a),   i alphaB = kappaB/(eta omega a^3),
   so alpha = -2i kappaS/(3 eta omega a), alphaB = -i kappaB/(eta omega a^3):
   exact rationals for omega in rad/s, rationals over pi for f in Hz
   (omega = 2 pi f).  Back to physical units:
       dmu   = (dmu/mu0) mu0,        mu0 = 1/(6 pi eta b~)       [s/kg]
       mu12  = (6 pi eta a mu12)/(6 pi eta a)                     [s/kg]
       psi   = U/(8 pi eta a i omega)                             [m/N]
   (docs/physical-units.md). */

#include "core/core.h"

void
capmob_point_set_physical(capmob_point_t p, const fmpq_t a, const fmpq_t b, const fmpq_t h,
                          const fmpq_t eta, const fmpq_t kS, const fmpq_t kB,
                          const fmpq_t freq, int freq_is_f)
{
    fmpq_t t, u;
    fmpq_init(t); fmpq_init(u);
    p->phys = 1;
    fmpq_set(p->a, a); fmpq_set(p->eta, eta); fmpq_set(p->kS, kS); fmpq_set(p->kB, kB);
    fmpq_set(p->freq, freq);
    p->freq_is_f = freq_is_f;
    p->over_pi = freq_is_f;
    fmpq_div(p->b, b, a);
    fmpq_div(p->h, h, a);
    p->alpha_inf = p->alphaB_inf = 0;
    p->has_beta = p->has_EB = p->has_betaB = 0;
    fmpq_zero(p->alpha_re);
    fmpq_zero(p->alphaB_re);
    /* t = eta omega a, with omega = 2 pi f carried as over_pi: eta 2f a */
    fmpq_mul(t, eta, freq);
    fmpq_mul(t, t, a);
    if (freq_is_f)
        fmpq_mul_2exp(t, t, 1);
    /* alpha = -2i kappaS/(3 eta omega a) */
    fmpq_mul_ui(u, t, 3);
    fmpq_div(p->alpha_im, kS, u);
    fmpq_mul_si(p->alpha_im, p->alpha_im, -2);
    /* alphaB = -i kappaB/(eta omega a^3) */
    fmpq_mul(u, t, a);
    fmpq_mul(u, u, a);
    fmpq_div(p->alphaB_im, kB, u);
    fmpq_neg(p->alphaB_im, p->alphaB_im);
    fmpq_clear(t); fmpq_clear(u);
}

void
capmob_physical_omega(arb_t w, const capmob_point_t p, slong prec)
{
    arb_set_fmpq(w, p->freq, prec);
    if (p->freq_is_f)
    {
        arb_t pi;
        arb_init(pi);
        arb_const_pi(pi, prec);
        arb_mul(w, w, pi, prec);
        arb_mul_2exp_si(w, w, 1);
        arb_clear(pi);
    }
}

void
capmob_physical_scale(acb_t s, int quantity, const capmob_point_t p, slong prec)
{
    arb_t pi, t, w;
    arb_init(pi); arb_init(t); arb_init(w);
    arb_const_pi(pi, prec);
    arb_set_fmpq(t, p->eta, prec);
    arb_mul(t, t, pi, prec);                  /* pi eta */
    arb_set_fmpq(w, p->a, prec);
    arb_mul(t, t, w, prec);                   /* pi eta a */
    acb_zero(s);
    if (quantity == CAPMOB_SELF || quantity == CAPMOB_PLANAR_SELF || quantity == CAPMOB_PAIR)
    {
        arb_mul_ui(t, t, 6, prec);            /* 6 pi eta a */
        if (quantity != CAPMOB_PAIR)
        {
            arb_set_fmpq(w, p->b, prec);      /* b~ = b a */
            arb_mul(t, t, w, prec);
        }
        arb_inv(acb_realref(s), t, prec);
    }
    else
    {
        /* 1/(8 pi eta a i omega) = -i/(8 pi eta a omega) */
        arb_mul_ui(t, t, 8, prec);
        capmob_physical_omega(w, p, prec);
        arb_mul(t, t, w, prec);
        arb_inv(acb_imagref(s), t, prec);
        arb_neg(acb_imagref(s), acb_imagref(s));
    }
    arb_clear(pi); arb_clear(t); arb_clear(w);
}

const char *
capmob_physical_unit(int quantity)
{
    return (quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA) ? "m/N" : "s/kg";
}
