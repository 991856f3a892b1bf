/* The planar references and the planar limit:
   - beta -> 0: shear -> -(3/16) b/h (E_4(0) = 1/3), bending -> -15/16 b/h
     (bendingLimit), both -> -9/8 b/h (the hard wall, hardWall_series);
   - the spherical self-mobility tends to the planar one as b -> 0 at h = 2b
     (shear at beta = 1, bending at betaB = 1, both at EB = 1): the scaled
     difference |self - planar| h/b decreases with b. */
#include "testlib.h"
#include "planar/planar.h"

/* e^w E_s(w) on a ball (_capmob_planar_eexpint, a midpoint value and a
   mean-value bound) at the planar arguments -i betaB and betaB e^{i pi/6},
   e^{5 i pi/6} (betaB = 17.8, 42.2, 316) and i beta for E_4: the ball w of
   radius 2^-40 must contain f at its centre and at four points of its rim
   (each at 300 bits), and keep prec - 16 bits at 200 bits for w exact */
static void
_check_eexpint(void)
{
    static const double bb[] = { 17.7828, 42.1697, 316.228 };
    size_t i;
    int a, k, s;
    acb_t w, c, f, g, u;
    arb_t t;
    acb_init(w); acb_init(c); acb_init(f); acb_init(g); acb_init(u); arb_init(t);
    for (i = 0; i < sizeof(bb) / sizeof(bb[0]); i++)
        for (a = 0; a < 4; a++)
        {
            /* a = 0: -i bB, 1: bB e^{i pi/6}, 2: bB e^{5 i pi/6}, 3: i bB (E_4) */
            s = a == 3 ? 4 : 1;
            arb_set_d(t, bb[i]);
            acb_zero(c);
            if (a == 0)
                arb_neg(acb_imagref(c), t);
            else if (a == 3)
                arb_set(acb_imagref(c), t);
            else
            {
                arb_t ang;
                arb_init(ang);
                arb_const_pi(ang, 128);
                arb_mul_ui(ang, ang, a == 1 ? 1 : 5, 128);
                arb_div_ui(ang, ang, 6, 128);
                acb_set_arb(u, ang);
                acb_mul_onei(u, u);
                acb_exp(u, u, 128);
                acb_mul_arb(c, u, t, 128);
                acb_get_mid(c, c);
                arb_clear(ang);
            }
            acb_set(w, c);
            _capmob_planar_eexpint(f, s, w, 200);
            CHECK(acb_rel_accuracy_bits(f) >= 184, "e^w E_%d(w) at an exact w keeps %ld of 200 bits", s,
                  (long) acb_rel_accuracy_bits(f));
            mag_set_ui_2exp_si(arb_radref(acb_realref(w)), 1, -40);
            mag_set_ui_2exp_si(arb_radref(acb_imagref(w)), 1, -40);
            _capmob_planar_eexpint(f, s, w, 128);
            for (k = 0; k < 5; k++)
            {
                acb_set(u, c);
                if (k > 0)
                {
                    arb_t e;
                    arb_init(e);
                    arb_set_ui(e, 1);
                    arb_mul_2exp_si(e, e, -40);
                    if (k % 2)
                        arb_neg(e, e);
                    arb_add(k <= 2 ? acb_realref(u) : acb_imagref(u), k <= 2 ? acb_realref(u) : acb_imagref(u), e,
                            300);
                    arb_clear(e);
                }
                _capmob_planar_eexpint(g, s, u, 300);
                CHECK(acb_contains(f, g), "e^w E_%d(w) on a ball misses its point %d (betaB %g, argument %d)", s, k,
                      bb[i], a);
            }
        }
    acb_clear(w); acb_clear(c); acb_clear(f); acb_clear(g); acb_clear(u); arb_clear(t);
}

static double
dist(const acb_t z, double re, double im)
{
    return hypot(arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR) - re,
                 arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR) - im);
}

int
main(void)
{
    capmob_point_t p;
    acb_t z, w;
    fmpq_t beta, q;
    int k, model;

    capmob_point_init(p); acb_init(z); acb_init(w); fmpq_init(beta); fmpq_init(q);
    _check_eexpint();
    fmpq_set_si(p->b, 1, 10);
    fmpq_set_si(p->h, 1, 5);

    /* beta -> 0 limits, h/b = 2 */
    for (model = 0; model < 3; model++)
    {
        double lim = model == 0 ? -3.0 / 16 : model == 1 ? -15.0 / 16 : -9.0 / 8, prev = 1e300;
        for (k = 2; k <= 8; k += 3)
        {
            double d;
            capmob_point_clear(p);
            capmob_point_init(p);
            fmpq_set_si(p->b, 1, 10);
            fmpq_set_si(p->h, 1, 5);
            fmpq_set_si(beta, 1, 1);
            fmpq_set_si(q, 1, 1);
            {
                fmpz_t t;
                fmpz_init(t);
                fmpz_ui_pow_ui(t, 10, k);
                fmpq_div_fmpz(beta, beta, t);
                fmpz_clear(t);
            }
            if (model == 0)
                capmob_point_set_beta(p, beta);
            else if (model == 1)
                capmob_point_set_betaB(p, beta);
            else
            {
                capmob_point_set_beta(p, beta);
                capmob_point_set_beta_EB(p, beta, q);
            }
            CHECKP(test_eval(z, CAPMOB_PLANAR_SELF, p, 20) == CAPMOB_OK, p, "planar, beta = 1e-%d", k);
            d = dist(z, lim / 2, 0);
            CHECKP(d < prev && d < 50 * pow(10, -k / 3.0), p, "model %d: |planar - (%g) b/h| = %g at 1e-%d",
                   model, lim, d, k);
            prev = d;
        }
    }

    /* the sphere tends to the plane as b -> 0, h = 2b */
    for (model = 0; model < 3; model++)
    {
        double prev = 1e300;
        for (k = 1; k <= 3; k++)
        {
            double d;
            capmob_point_clear(p);
            capmob_point_init(p);
            fmpq_set_si(p->b, 1, (slong) pow(10, k));
            fmpq_mul_ui(p->h, p->b, 2);
            fmpq_one(beta);
            fmpq_one(q);
            if (model == 0)
                capmob_point_set_beta(p, beta);
            else if (model == 1)
                capmob_point_set_betaB(p, beta);
            else
            {
                capmob_point_set_beta(p, beta);
                capmob_point_set_beta_EB(p, beta, q);
            }
            CHECKP(test_eval(z, CAPMOB_SELF, p, 8) == CAPMOB_OK, p, "self at b = 1e-%d", k);
            CHECKP(test_eval(w, CAPMOB_PLANAR_SELF, p, 8) == CAPMOB_OK, p, "planar at b = 1e-%d", k);
            acb_sub(z, z, w, 64);
            d = 2 * dist(z, 0, 0);            /* times h/b */
            CHECKP(d < prev && d < 2 * pow(10, -k) * 10, p, "model %d: |self - planar| h/b = %g at b = 1e-%d",
                   model, d, k);
            prev = d;
        }
    }

    capmob_point_clear(p); acb_clear(z); acb_clear(w); fmpq_clear(beta); fmpq_clear(q);
    return test_finish();
}
