/* The planar-membrane references (Daddi-Moussa-Ider et al. 2016, as quoted by
   the paper), in closed form with Arb's exponential integrals:

   shear (delta_Mu_Shearing_Planar):  -(9/16) (b/h) e^{i beta} E_4(i beta)
   bending (delta_Mu_Bending_Planar):
     (3 i bB/8)(b/h) [ (bB^2/12 + i bB/6 + 1/6) phi_+ + (sqrt3/6)(bB + i) phi_-
                       + 5i/(2 bB) + (bB^2/12 - i bB/3 - 1/3) e^{-i bB} E_1(-i bB) ],
     phi_pm = e^{-i conj(zB)} E_1(-i conj(zB)) pm e^{-i zB} E_1(-i zB),
     zB = bB e^{2 i pi/3};
   both: their sum (on a plane shear and bending superpose linearly).
   With beta and EB, bB^3 = 16 beta/(3 B EB) = 8 beta (1+C)/(3 EB).
   None of the E_1 arguments lies on the branch cut (docs/pair-and-planar.md). */

#include "planar/planar.h"

/* f(w) = e^w E_s(w) on the ball w directly (Arb's enclosure) */
static void
_eexpint_ball(acb_t r, slong s, const acb_t w, slong prec)
{
    acb_t ss, e;
    acb_init(ss); acb_init(e);
    acb_set_si(ss, s);
    acb_hypgeom_expint(r, ss, w, prec);
    acb_exp(e, w, prec);
    acb_mul(r, r, e, prec);
    acb_clear(ss); acb_clear(e);
}

/* f(w) = e^w E_s(w), s >= 1, for a ball w off the branch cut
   (docs/pair-and-planar.md, "E_s on a ball"): f at the exact midpoint m,
   retried at the precision it was missing until it keeps prec - 8 bits,
   plus the mean-value bound |w - m| sup |f'| over the ball, with
   f' = f - e^w E_{s-1}(w) (E_0(w) = e^{-w}/w) enclosed on the whole ball by
   Arb from 64 bits up.  On the ball itself Arb 2.23 kept 37 to 79 of 91 bits at
   betaB = 17.8 (the series it sums cancels, and w's radius grows with it). */
void
_capmob_planar_eexpint(acb_t r, slong s, const acb_t w, slong prec)
{
    acb_t m, d, t;
    mag_t e, rad;
    slong wp = prec, tries;
    acb_init(m); acb_init(d); acb_init(t);
    mag_init(e); mag_init(rad);
    acb_get_mid(m, w);
    _eexpint_ball(r, s, m, wp);
    for (tries = 0; tries < 3 && acb_rel_accuracy_bits(r) < prec - 8; tries++)
    {
        wp += prec - FLINT_MAX(0, acb_rel_accuracy_bits(r)) + 16;
        _eexpint_ball(r, s, m, wp);
    }
    acb_set_round(r, r, prec);
    mag_hypot(rad, arb_radref(acb_realref(w)), arb_radref(acb_imagref(w)));
    if (!mag_is_zero(rad))
    {
        /* f' on the ball, from 64 bits up until it holds a few bits (at
           betaB = 42 Arb's E_1 on the ball keeps none at 64) */
        slong dp;
        for (dp = 64; ; dp *= 2)
        {
            _eexpint_ball(d, s, w, dp);
            if (s == 1)
                acb_inv(t, w, dp);
            else
                _eexpint_ball(t, s - 1, w, dp);
            acb_sub(d, d, t, dp);
            if (acb_rel_accuracy_bits(d) >= 4 || dp >= 4 * prec)
                break;
        }
        acb_get_mag(e, d);
        mag_mul(e, e, rad);
        acb_add_error_mag(r, e);
    }
    acb_clear(m); acb_clear(d); acb_clear(t);
    mag_clear(e); mag_clear(rad);
}

void
_capmob_planar_shear(acb_t res, const arb_t b_over_h, const arb_t beta, slong prec)
{
    acb_t w;
    acb_init(w);
    arb_set(acb_imagref(w), beta);            /* w = i beta */
    _capmob_planar_eexpint(res, 4, w, prec);
    acb_mul_arb(res, res, b_over_h, prec);
    acb_mul_si(res, res, -9, prec);
    acb_mul_2exp_si(res, res, -4);
    acb_clear(w);
}

void
_capmob_planar_bending(acb_t res, const arb_t b_over_h, const arb_t bB, slong prec)
{
    acb_t z, w, f1, f2, fm, phip, phim, c, t, s;
    arb_t sq3;
    acb_init(z); acb_init(w); acb_init(f1); acb_init(f2); acb_init(fm);
    acb_init(phip); acb_init(phim); acb_init(c); acb_init(t); acb_init(s);
    arb_init(sq3);

    /* zB = bB e^{2 i pi/3} = bB (-1/2 + i sqrt(3)/2) */
    arb_sqrt_ui(sq3, 3, prec);
    arb_mul_2exp_si(acb_realref(z), bB, -1);
    arb_neg(acb_realref(z), acb_realref(z));
    arb_mul(acb_imagref(z), bB, sq3, prec);
    arb_mul_2exp_si(acb_imagref(z), acb_imagref(z), -1);

    acb_conj(w, z);
    acb_mul_onei(w, w);
    acb_neg(w, w);                            /* -i conj(zB) */
    _capmob_planar_eexpint(f1, 1, w, prec);
    acb_mul_onei(w, z);
    acb_neg(w, w);                            /* -i zB */
    _capmob_planar_eexpint(f2, 1, w, prec);
    acb_add(phip, f1, f2, prec);
    acb_sub(phim, f1, f2, prec);
    acb_zero(w);
    arb_neg(acb_imagref(w), bB);              /* -i bB */
    _capmob_planar_eexpint(fm, 1, w, prec);

    /* (bB^2/12 + i bB/6 + 1/6) phi_+ */
    acb_zero(c);
    arb_sqr(acb_realref(c), bB, prec);
    arb_add_ui(acb_realref(c), acb_realref(c), 2, prec);
    arb_div_ui(acb_realref(c), acb_realref(c), 12, prec);
    arb_div_ui(acb_imagref(c), bB, 6, prec);
    acb_mul(s, c, phip, prec);
    /* (sqrt3/6)(bB + i) phi_- */
    acb_zero(c);
    arb_set(acb_realref(c), bB);
    arb_one(acb_imagref(c));
    acb_mul_arb(c, c, sq3, prec);
    acb_div_ui(c, c, 6, prec);
    acb_addmul(s, c, phim, prec);
    /* 5i/(2 bB) */
    acb_zero(c);
    arb_set_ui(acb_imagref(c), 5);
    arb_div(acb_imagref(c), acb_imagref(c), bB, prec);
    arb_mul_2exp_si(acb_imagref(c), acb_imagref(c), -1);
    acb_add(s, s, c, prec);
    /* (bB^2/12 - i bB/3 - 1/3) e^{-i bB} E_1(-i bB) */
    acb_zero(c);
    arb_sqr(acb_realref(c), bB, prec);
    arb_sub_ui(acb_realref(c), acb_realref(c), 4, prec);
    arb_div_ui(acb_realref(c), acb_realref(c), 12, prec);
    arb_div_ui(acb_imagref(c), bB, 3, prec);
    arb_neg(acb_imagref(c), acb_imagref(c));
    acb_addmul(s, c, fm, prec);
    /* times (3 i bB/8)(b/h) */
    acb_mul_onei(s, s);
    acb_mul_arb(s, s, bB, prec);
    acb_mul_ui(s, s, 3, prec);
    acb_mul_2exp_si(s, s, -3);
    acb_mul_arb(res, s, b_over_h, prec);

    acb_clear(z); acb_clear(w); acb_clear(f1); acb_clear(f2); acb_clear(fm);
    acb_clear(phip); acb_clear(phim); acb_clear(c); acb_clear(t); acb_clear(s);
    arb_clear(sq3);
}

/* beta and betaB as balls, from the reduced inputs or from physical ones:
   beta = 6B eta omega h~/kappaS = 12 eta omega h~/((1+C) kappaS),
   betaB = 2 h~ (4 eta omega/kappaB)^{1/3}, h~ = h a. */
static void
_planar_frequencies(int *shear, arb_t beta, int *bend, arb_t bB, const capmob_point_t p, slong prec)
{
    fmpq_t q;
    arb_t t, w;
    fmpq_init(q); arb_init(t); arb_init(w);
    *shear = *bend = 0;
    if (p->phys)
    {
        fmpq_mul(q, p->h, p->a);              /* h~ */
        capmob_physical_omega(w, p, prec);
        if (!fmpq_is_zero(p->kS))
        {
            *shear = 1;
            fmpq_mul(q, q, p->eta);
            fmpq_div(q, q, p->kS);
            {
                fmpq_t c1;
                fmpq_init(c1);
                fmpq_add_si(c1, p->C, 1);
                fmpq_div(q, q, c1);
                fmpq_clear(c1);
            }
            arb_set_fmpq(beta, q, prec);
            arb_mul(beta, beta, w, prec);
            arb_mul_ui(beta, beta, 12, prec);
        }
        if (!fmpq_is_zero(p->kB))
        {
            *bend = 1;
            fmpq_mul_ui(q, p->eta, 4);
            fmpq_div(q, q, p->kB);
            arb_set_fmpq(t, q, prec);
            arb_mul(t, t, w, prec);
            arb_root_ui(t, t, 3, prec);
            fmpq_mul(q, p->h, p->a);
            arb_set_fmpq(bB, q, prec);
            arb_mul(bB, bB, t, prec);
            arb_mul_2exp_si(bB, bB, 1);
        }
    }
    else
    {
        if (p->has_beta)
        {
            *shear = 1;
            arb_set_fmpq(beta, p->beta, prec);
        }
        if (p->has_betaB)
        {
            *bend = 1;
            arb_set_fmpq(bB, p->betaB, prec);
        }
        else if (p->has_EB && !fmpq_is_zero(p->EB))
        {
            /* bB^3 = 8 beta (1+C)/(3 EB), exactly rational; then a cube root */
            *bend = 1;
            fmpq_add_si(q, p->C, 1);
            fmpq_mul(q, q, p->beta);
            fmpq_mul_ui(q, q, 8);
            fmpq_div(q, q, p->EB);
            arb_set_fmpq(t, q, prec);
            arb_div_ui(t, t, 3, prec);
            arb_root_ui(bB, t, 3, prec);
        }
    }
    fmpq_clear(q); arb_clear(t); arb_clear(w);
}

/* the closed form's cancellation (terms of size betaB^2 against a sum of
   1e-4 at betaB = 17.8: some 22 bits) is paid in guard bits: a few E_1 at
   64 more bits cost little (about 1 ms a point) */
#define PLANAR_GUARD 64

int
_capmob_planar_pass(acb_t res, const capmob_point_t p, slong prec)
{
    arb_t bh, beta, bB;
    acb_t part;
    fmpq_t q;
    int shear, bend;

    arb_init(bh); arb_init(beta); arb_init(bB); acb_init(part); fmpq_init(q);
    prec += PLANAR_GUARD;
    fmpq_div(q, p->b, p->h);
    arb_set_fmpq(bh, q, prec);
    _planar_frequencies(&shear, beta, &bend, bB, p, prec);
    acb_zero(res);
    if (shear)
    {
        _capmob_planar_shear(part, bh, beta, prec);
        acb_add(res, res, part, prec);
    }
    if (bend)
    {
        _capmob_planar_bending(part, bh, bB, prec);
        acb_add(res, res, part, prec);
    }
    arb_clear(bh); arb_clear(beta); arb_clear(bB); acb_clear(part); fmpq_clear(q);
    return CAPMOB_OK;
}
