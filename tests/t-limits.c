/* Limits of the self-mobility that the paper gives in closed form:
   - alpha = inf contains hardSphere, at several h (an exact identity);
   - large finite alpha approaches alpha = inf (error ~ 1/|alpha|);
   - as the capsule grows at fixed b/h (h -> 0 in units of a), the hard-sphere
     value tends to -9/8 b/h (hardWall_series) and the infinite-bending value
     to -15/16 b/h (bendingLimit), with an error O(h). */
#include "testlib.h"
#include "paper.h"

int
main(void)
{
    static const char *hs[] = { "3", "1", "1/5", "1/20", "1/7" };
    capmob_point_t p;
    acb_t z, zinf;
    arb_t hs_val, bb, xx, t;
    char msg[100];
    int i, k;
    double prev;

    capmob_point_init(p);
    acb_init(z); acb_init(zinf); arb_init(hs_val); arb_init(bb); arb_init(xx); arb_init(t);

    /* alpha = inf reproduces hardSphere */
    for (i = 0; i < 5; i++)
    {
        fmpq_t x;
        fmpq_init(x);
        capmob_parse_rational(p->h, hs[i], msg, sizeof(msg));
        fmpq_div_2exp(p->b, p->h, 1);
        p->alpha_inf = 1;
        fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
        CHECKP(test_eval(z, CAPMOB_SELF, p, 40) == CAPMOB_OK, p, "self at 40 digits");
        fmpq_add_si(x, p->h, 1);
        fmpq_inv(x, x);
        arb_set_fmpq(xx, x, 256);
        arb_set_fmpq(bb, p->b, 256);
        paper_hard_sphere(hs_val, bb, xx, 256);
        CHECKP(arb_overlaps(acb_realref(z), hs_val) && arb_is_zero(acb_imagref(z)), p,
               "alpha = inf vs hardSphere");
        /* and with bending too: alpha = inf overrides any finite alphaB */
        fmpq_set_si(p->alphaB_re, 3, 2); fmpq_set_si(p->alphaB_im, -7, 1);
        CHECKP(test_eval(zinf, CAPMOB_SELF, p, 40) == CAPMOB_OK && acb_overlaps(zinf, z), p,
               "alpha = inf with finite alphaB is the hard sphere too");
        fmpq_clear(x);
    }

    /* large finite alpha -> alpha = inf, at h = 1/5 */
    capmob_parse_rational(p->h, "1/5", msg, sizeof(msg));
    fmpq_div_2exp(p->b, p->h, 1);
    fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
    p->alpha_inf = 1;
    test_eval(zinf, CAPMOB_SELF, p, 30);
    p->alpha_inf = 0;
    prev = 1e300;
    for (k = 2; k <= 12; k += 2)
    {
        double d;
        fmpq_set_si(p->alpha_re, 1, 1);
        fmpq_set_si(p->alpha_im, -1, 1);
        {
            fmpz_t s;
            fmpz_init(s);
            fmpz_ui_pow_ui(s, 10, k);
            fmpq_mul_fmpz(p->alpha_re, p->alpha_re, s);
            fmpq_mul_fmpz(p->alpha_im, p->alpha_im, s);
            fmpz_clear(s);
        }
        CHECKP(test_eval(z, CAPMOB_SELF, p, 30) == CAPMOB_OK, p, "self at alpha = 10^%d (1 - i)", k);
        acb_sub(z, z, zinf, 128);
        d = mag_get_d(arb_radref(acb_realref(z))) + fabs(arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR))
            + mag_get_d(arb_radref(acb_imagref(z))) + fabs(arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR));
        CHECKP(d < prev && d < 10 * pow(10, -k), p, "|self(alpha) - self(inf)| = %g at |alpha| ~ 10^%d", d, k);
        prev = d;
    }

    /* the planar wall limits, h -> 0 at b = h/2: hard sphere -9/8, bending -15/16 */
    for (i = 0; i < 2; i++)
    {
        double lim = i == 0 ? -9.0 / 8 : -15.0 / 16, prev_err = 1e300;
        for (k = 1; k <= 3; k++)
        {
            double err, h = pow(10, -k);
            fmpq_set_si(p->h, 1, (slong) (1 / h + 0.5));
            fmpq_div_2exp(p->b, p->h, 1);
            fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
            fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
            p->alpha_inf = (i == 0);
            p->alphaB_inf = (i == 1);
            CHECKP(test_eval(z, CAPMOB_SELF, p, 12) == CAPMOB_OK, p, "wall limit at h = %g", h);
            err = fabs(arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR) * 2 - lim);
            CHECKP(err < 3 * h && err < prev_err, p, "|self h/b - (%g)| = %g at h = %g", lim, err, h);
            prev_err = err;
        }
    }
    p->alpha_inf = p->alphaB_inf = 0;

    acb_clear(z); acb_clear(zinf); arb_clear(hs_val); arb_clear(bb); arb_clear(xx); arb_clear(t);
    capmob_point_clear(p);
    return test_finish();
}
