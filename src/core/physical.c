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
capmob_physical_time_scale(fmpq_t T, const capmob_point_t p)
{
    fmpq_t u;
    fmpq_init(u);
    fmpq_mul(T, p->eta, p->h);
    fmpq_mul(T, T, p->a);                            /* eta h~ */
    if (fmpq_sgn(p->kS) > 0)
    {
        fmpq_add_si(u, p->C, 1);
        fmpq_div(T, T, u);
        fmpq_mul_ui(T, T, 12);                       /* 6 B eta h~, B = 2/(1+C) */
        fmpq_div(T, T, p->kS);
    }
    else
    {
        fmpq_mul(u, p->h, p->a);
        fmpq_mul(u, u, u);
        fmpq_mul(T, T, u);
        fmpq_mul_ui(T, T, 32);                       /* 32 eta h~^3 */
        fmpq_div(T, T, p->kB);
    }
    fmpq_clear(u);
}

void
capmob_point_set_physical_time(capmob_point_t p, const fmpq_t a, const fmpq_t b, const fmpq_t h,
                               const fmpq_t C, const fmpq_t eta, const fmpq_t kS, const fmpq_t kB,
                               const fmpq_t t, const fmpq_t T_K)
{
    fmpq_t T, u;
    fmpq_init(T); fmpq_init(u);
    p->phys = 1;
    fmpq_set(p->a, a); fmpq_set(p->eta, eta); fmpq_set(p->kS, kS); fmpq_set(p->kB, kB);
    fmpq_set(p->C, C);
    fmpq_div(p->b, b, a);
    fmpq_div(p->h, h, a);
    fmpq_set(p->t, t);
    p->has_T_K = T_K != NULL;
    if (T_K != NULL)
        fmpq_set(p->T_K, T_K);
    fmpq_zero(p->EB);
    p->has_EB = 0;
    if (fmpq_sgn(kS) > 0 && fmpq_sgn(kB) > 0)
    {
        /* E_B = kappaB/(kappaS h~^2) */
        fmpq_mul(u, h, h);
        fmpq_mul(u, u, kS);
        fmpq_div(p->EB, kB, u);
        p->has_EB = 1;
        p->model = CAPMOB_MODEL_BOTH;
    }
    else
        p->model = fmpq_sgn(kS) > 0 ? CAPMOB_MODEL_SHEAR : CAPMOB_MODEL_BENDING;
    p->has_tau = 1;
    p->tau_inf = 0;
    if (fmpq_sgn(kS) > 0 || fmpq_sgn(kB) > 0)
    {
        capmob_physical_time_scale(T, p);
        fmpq_div(p->tau, t, T);
    }
    fmpq_clear(T); fmpq_clear(u);
}

/* the physical factor of a time-domain quantity */
static void
_time_scale(acb_t s, int quantity, const capmob_point_t p, slong prec)
{
    arb_t m, w;
    fmpq_t T;
    arb_init(m); arb_init(w); fmpq_init(T);
    acb_zero(s);
    arb_const_pi(m, prec);
    arb_mul_ui(m, m, 6, prec);
    arb_set_fmpq(w, p->eta, prec);
    arb_mul(m, m, w, prec);
    arb_set_fmpq(w, p->b, prec);
    arb_mul(m, m, w, prec);
    arb_set_fmpq(w, p->a, prec);
    arb_mul(m, m, w, prec);
    arb_inv(m, m, prec);                             /* mu0 = 1/(6 pi eta b~) */
    if (quantity == CAPMOB_SELF_KERNEL)
    {
        capmob_physical_time_scale(T, p);
        arb_set_fmpq(w, T, prec);
        arb_div(m, m, w, prec);                      /* per second */
    }
    else if (quantity == CAPMOB_SELF_MSD)
    {
        /* 2 kB T_K mu0 t, kB = 1.380649e-23 J/K exactly (SI 2019) */
        fmpq_set_si(T, 1380649, 1000000);
        arb_set_fmpq(w, T, prec);
        arb_mul_2exp_si(w, w, 1);
        arb_mul(m, m, w, prec);
        arb_set_ui(w, 10);
        arb_pow_ui(w, w, 23, prec);
        arb_div(m, m, w, prec);
        arb_set_fmpq(w, p->T_K, prec);
        arb_mul(m, m, w, prec);
        arb_set_fmpq(w, p->t, prec);
        arb_mul(m, m, w, prec);
    }
    else if (quantity == CAPMOB_SELF_MSD_EXPONENT)
        arb_one(m);
    arb_swap(acb_realref(s), m);
    arb_clear(m); arb_clear(w); fmpq_clear(T);
}

void
capmob_physical_scale(acb_t s, int quantity, const capmob_point_t p, slong prec)
{
    arb_t pi, t, w;
    if (CAPMOB_IS_TIME(quantity))
    {
        _time_scale(s, quantity, p, prec);
        return;
    }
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
    switch (quantity)
    {
        case CAPMOB_UR: case CAPMOB_UTHETA: return "m/N";
        case CAPMOB_SELF_KERNEL: return "kg^-1";      /* not 1/kg: strtod reads that as 1 */
        case CAPMOB_SELF_MSD: return "m^2";
        case CAPMOB_SELF_MSD_EXPONENT: return "1";
        default: return "s/kg";
    }
}
