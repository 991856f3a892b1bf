/* The tail bound is honest: for random parameters and every membrane model,
   the N-term sum plus or minus its bound overlaps the 3N-term sum plus or
   minus its own.  A bound that undercounts the tail fails this as soon as
   the terms between N and 3N exceed it. */
#include "testlib.h"

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t s1, s3;
    int iter, finite = 0, total = 0;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(s1); acb_init(s3);

    for (iter = 0; iter < test_iterations(2000); iter++)
    {
        slong N = 2 + n_randint(st, 80), prec = 64 + n_randint(st, 200);
        int model = n_randint(st, 5);
        test_rand_fmpq(p->h, st, 0.05, 2.0);
        test_rand_fmpq(p->b, st, 0.01, 0.99);
        fmpq_mul(p->b, p->b, p->h);
        test_rand_fmpq(p->C, st, 0.0, 4.0);
        test_rand_membrane(p, st, model, -3, 3, -4, 2);
        capmob_params_set_point(par, p, prec);
        capmob_self_sum(s1, par, N, prec);
        capmob_self_sum(s3, par, 3 * N, prec);
        total++;
        if (acb_is_finite(s1))
            finite++;
        CHECKP(acb_overlaps(s1, s3), p, "N = %ld vs 3N, prec %ld, model %d", (long) N, (long) prec, model);
    }
    /* the bound must also be useful: finite in nearly every case */
    CHECK(finite >= 0.9 * total, "finite tail bounds in %d of %d cases", finite, total);

    acb_clear(s1); acb_clear(s3);
    capmob_point_clear(p); capmob_params_clear(par);
    flint_randclear(st);
    return test_finish();
}
