/* Certified peaks of Im dmu/mu0 (Fig. 3), checked by a second route: the
   adaptive point evaluator (capmob_eval, no power series, no Cauchy bound)
   must see Im dmu/mu0 lower at beta (1 -+ 10^-3) than inside the certified
   peak ball, for a shear membrane at b = 1/100, h = 2b (two peaks) and
   b = 1/10 (one); and the low-frequency peak must be within 5% of the paper's
   beta_peak = 2h^2 at h = 1/50, the high-frequency one near beta ~ 1. */
#include "testlib.h"

static void
im_at(arb_t im, const capmob_point_t p0, const arb_t beta, slong sgn)
{
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t z;
    fmpq_t q;
    fmpz_t num, den;
    arf_t m;
    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info); acb_init(z);
    fmpq_init(q); fmpz_init(num); fmpz_init(den); arf_init(m);
    capmob_point_set(p, p0);
    /* beta (1 + sgn 10^-3), rounded to a rational near the ball's midpoint */
    arf_set(m, arb_midref(beta));
    arf_get_fmpz_fixed_si(num, m, -80);
    fmpz_one(den);
    fmpz_mul_2exp(den, den, 80);
    fmpq_set_fmpz_frac(q, num, den);
    {
        fmpq_t f;
        fmpq_init(f);
        fmpq_set_si(f, 1000 + sgn, 1000);
        fmpq_mul(q, q, f);
        fmpq_clear(f);
    }
    capmob_point_set_beta(p, q);
    capmob_tol_set_digits(tol, 20);
    capmob_eval(z, info, CAPMOB_SELF, p, tol);
    arb_set(im, acb_imagref(z));
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info); acb_clear(z);
    fmpq_clear(q); fmpz_clear(num); fmpz_clear(den); arf_clear(m);
}

int
main(void)
{
    static const slong bden[2] = { 100, 10 };
    static const slong expect[2] = { 2, 1 };
    capmob_point_t p;
    capmob_peak_t pk[4];
    fmpq_t bmin, bmax, one;
    arb_t lo, hi, r;
    slong np, k;
    int j;

    capmob_point_init(p); fmpq_init(bmin); fmpq_init(bmax); fmpq_init(one);
    arb_init(lo); arb_init(hi); arb_init(r);
    fmpq_set_si(bmin, 1, 100000);
    fmpq_set_si(bmax, 1000, 1);
    fmpq_one(one);
    for (j = 0; j < 2; j++)
    {
        fmpq_set_si(p->b, 1, bden[j]);
        fmpq_mul_ui(p->h, p->b, 2);
        capmob_point_set_beta(p, one);
        CHECKP(capmob_self_peaks(pk, &np, 4, p, bmin, bmax, 10) == CAPMOB_OK, p, "peaks");
        CHECKP(np == expect[j], p, "%ld peaks, expected %ld", (long) np, (long) expect[j]);
        for (k = 0; k < np; k++)
        {
            im_at(lo, p, pk[k].beta, -1);
            im_at(hi, p, pk[k].beta, +1);
            CHECKP(arb_lt(lo, pk[k].im) && arb_lt(hi, pk[k].im), p,
                   "peak %ld at beta = %g: Im lower on both sides", (long) k, arf_get_d(arb_midref(pk[k].beta), ARF_RND_NEAR));
            CHECKP(arb_rel_accuracy_bits(pk[k].beta) > 30, p, "peak %ld located to 10 digits", (long) k);
        }
        if (j == 0 && np == 2)
        {
            /* the low-frequency peak against beta_peak = 2h^2 (h = 1/50), the other near 1 */
            arb_set_si(r, 2);
            arb_div_ui(r, r, 2500, 128);
            arb_div(r, pk[1].beta, r, 128);
            CHECK(arf_cmp_d(arb_midref(r), 0.95) > 0 && arf_cmp_d(arb_midref(r), 1.0) < 0,
                  "beta_peak/(2h^2) = %g", arf_get_d(arb_midref(r), ARF_RND_NEAR));
            CHECK(arf_cmp_d(arb_midref(pk[0].beta), 0.5) > 0 && arf_cmp_d(arb_midref(pk[0].beta), 10) < 0,
                  "the in-plane peak near beta ~ 1");
        }
        for (k = 0; k < np; k++)
        {
            arb_clear(pk[k].beta);
            arb_clear(pk[k].im);
        }
    }
    capmob_point_clear(p); fmpq_clear(bmin); fmpq_clear(bmax); fmpq_clear(one);
    arb_clear(lo); arb_clear(hi); arb_clear(r);
    return test_finish();
}
