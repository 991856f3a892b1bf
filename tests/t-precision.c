/* Tolerance and precision: a tighter tolerance gives a smaller radius, every
   answer meets its tolerance, and results at different tolerances and
   working precisions overlap (a second precision as the independent check). */
#include "testlib.h"

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t z[4], lo, hi;
    static const slong digits[4] = { 8, 16, 32, 64 };
    int iter, k, j;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par); capmob_tol_init(tol); capmob_info_init(info);
    for (k = 0; k < 4; k++)
        acb_init(z[k]);
    acb_init(lo); acb_init(hi);

    for (iter = 0; iter < test_iterations(40); iter++)
    {
        test_rand_fmpq(p->h, st, 0.1, 2.0);
        fmpq_div_2exp(p->b, p->h, 1);
        test_rand_fmpq(p->C, st, 0.0, 3.0);
        p->alpha_inf = p->alphaB_inf = 0;
        test_rand_complex(p->alpha_re, p->alpha_im, st, -2, 2);
        test_rand_complex(p->alphaB_re, p->alphaB_im, st, -3, 1);
        if (iter % 3 == 1)
            fmpq_zero(p->alphaB_re), fmpq_zero(p->alphaB_im);
        for (k = 0; k < 4; k++)
        {
            capmob_tol_set_digits(tol, digits[k]);
            CHECKP(capmob_self(z[k], info, p, tol) == CAPMOB_OK, p, "%ld digits: %s",
                   (long) digits[k], info->reason);
            CHECKP(capmob_tol_met(z[k], tol, 64), p, "tolerance met at %ld digits", (long) digits[k]);
            for (j = 0; j < k; j++)
            {
                CHECKP(acb_overlaps(z[j], z[k]), p, "%ld vs %ld digits overlap",
                       (long) digits[j], (long) digits[k]);
                CHECKP(mag_cmp(arb_radref(acb_realref(z[k])), arb_radref(acb_realref(z[j]))) < 0,
                       p, "radius shrinks from %ld to %ld digits", (long) digits[j], (long) digits[k]);
            }
        }
        /* the same truncation at two working precisions */
        capmob_params_set_point(par, p, 80);
        capmob_self_sum(lo, par, 60, 80);
        capmob_params_set_point(par, p, 400);
        capmob_self_sum(hi, par, 60, 400);
        CHECKP(acb_overlaps(lo, hi), p, "N = 60 at 80 and 400 bits");
        CHECKP(acb_contains(lo, z[3]) || !acb_is_finite(lo), p, "the 64-digit value lies in the N = 60 ball");
    }

    /* the precision limit: 65536 bits, or four times the tolerance's bits
       (10,000 digits need 33,220 before any guard, and a doubling of the
       first pass had been past the old fixed limit) */
    capmob_tol_set_digits(tol, 30);
    CHECK(capmob_tol_max_prec(tol) == 65536, "default max_prec at 30 digits: %ld", (long) capmob_tol_max_prec(tol));
    capmob_tol_set_digits(tol, 20000);
    CHECK(capmob_tol_max_prec(tol) >= 4 * 66438 && capmob_tol_max_prec(tol) <= 4 * 66440,
          "default max_prec at 20,000 digits: %ld", (long) capmob_tol_max_prec(tol));
    tol->max_prec = 300;
    CHECK(capmob_tol_max_prec(tol) == 300, "max_prec set: %ld", (long) capmob_tol_max_prec(tol));
    /* and the last pass runs at the limit itself: 30 digits from 64 bits
       with the limit at 100 (a doubling would be past it) end at 100 bits,
       refused; the old rule had stopped at 64 */
    capmob_tol_set_digits(tol, 30);
    tol->start_prec = 64;
    tol->max_prec = 100;
    fmpq_set_si(p->b, 1, 10);
    fmpq_set_si(p->h, 1, 5);
    fmpq_one(p->C);
    p->alpha_inf = p->alphaB_inf = 0;
    fmpq_zero(p->alpha_re);
    fmpq_set_si(p->alpha_im, -1, 1);
    fmpq_zero(p->alphaB_re);
    fmpq_zero(p->alphaB_im);
    tol->method = CAPMOB_METHOD_DIRECT;
    CHECK(capmob_eval(z[0], info, CAPMOB_SELF, p, tol) == CAPMOB_ERR_TOLERANCE, "30 digits within 100 bits");
    CHECK(info->prec == 100, "the last pass ran at %ld bits, not at the limit 100", (long) info->prec);
    tol->max_prec = 0;
    tol->start_prec = 0;
    tol->method = CAPMOB_METHOD_AUTO;

    for (k = 0; k < 4; k++)
        acb_clear(z[k]);
    acb_clear(lo); acb_clear(hi);
    capmob_point_clear(p); capmob_params_clear(par); capmob_tol_clear(tol); capmob_info_clear(info);
    flint_randclear(st);
    return test_finish();
}
