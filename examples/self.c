/* capmob from C: the certified self-mobility correction dmu/mu0 at Fig. 2's
   setting (b = 1/10, h = 2b, C = 1, beta = 1) to 20 digits, and the double
   engine's value beside it, which must lie within 1e-12 |z| of the ball.
   Build: cc self.c $(pkg-config --cflags --libs capmob)
   or with CMake: find_package(capmob) and target_link_libraries(... capmob::capmob). */
#include <stdio.h>
#include "capmob.h"

int
main(void)
{
    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    capmob_d_result_t d;
    acb_t z, w;
    fmpq_t beta;
    arb_t lim, err;
    int ok;

    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    acb_init(z); acb_init(w); fmpq_init(beta); arb_init(lim); arb_init(err);
    fmpq_set_si(p->b, 1, 10);
    fmpq_set_si(p->h, 1, 5);
    fmpq_one(p->C);
    fmpq_one(beta);
    capmob_point_set_beta(p, beta);               /* alpha = -4iBh/beta */
    capmob_tol_set_digits(tol, 20);
    if (capmob_eval(z, info, CAPMOB_SELF, p, tol) != CAPMOB_OK)
    {
        fprintf(stderr, "capmob_eval: %s\n", info->reason);
        return 1;
    }
    printf("capmob %s: dmu/mu0 = ", CAPMOB_VERSION);
    acb_printn(z, 20, 0);
    printf("\n");

    capmob_d_eval(&d, CAPMOB_SELF, p);
    printf("double engine: %.17g %+.17g i (estimated error %.2g)\n", d.re, d.im, d.err);
    acb_set_d_d(w, d.re, d.im);
    acb_sub(w, w, z, 64);
    acb_abs(err, w, 64);                          /* |double - exact| lies in this ball */
    acb_abs(lim, z, 64);
    arb_mul_2exp_si(lim, lim, -39);               /* 2^-39 |z|, about 1.8e-12 |z| */
    ok = d.status == CAPMOB_OK && arb_lt(err, lim);
    printf("%s\n", ok ? "ok: the double value agrees with the certified one" : "MISMATCH");

    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    acb_clear(z); acb_clear(w); fmpq_clear(beta); arb_clear(lim); arb_clear(err);
    flint_cleanup();
    return ok ? 0 : 1;
}
