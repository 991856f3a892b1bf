/* The planar references and the planar limit:
   - beta -> 0: shear -> -(3/16) b/h (E_4(0) = 1/3), bending -> -15/16 b/h
     (bendingLimit), both -> -9/8 b/h (the hard wall, hardWall_series);
   - the spherical self-mobility tends to the planar one as b -> 0 at h = 2b
     (shear at beta = 1, bending at betaB = 1, both at EB = 1): the scaled
     difference |self - planar| h/b decreases with b. */
#include "testlib.h"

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
