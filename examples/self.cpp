// capmob from C++17: the same point as self.c through the double engine
// (the simulation call, capmob_d_self) and the certified value.
// Build: g++ -std=c++17 self.cpp $(pkg-config --cflags --libs capmob)
#include <cmath>
#include <cstdio>
#include "capmob.h"

int main()
{
    const double b = 0.1, h = 2 * b, beta = 1, B = 1;   // B = 2/(1+C), C = 1
    capmob_d_result_t d;
    // alpha = -4iBh/beta, no bending
    capmob_d_self(&d, b, h, 1.0, 0.0, -4 * B * h / beta, 0.0, 0.0);
    std::printf("capmob %d.%d.%d (C++): dmu/mu0 = %.17g %+.17g i, error estimate %.2g, %ld terms\n",
                CAPMOB_VERSION_MAJOR, CAPMOB_VERSION_MINOR, CAPMOB_VERSION_PATCH, d.re, d.im, d.err, d.terms);

    capmob_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t z;
    fmpq_t q;
    capmob_point_init(p); capmob_tol_init(tol); capmob_info_init(info); acb_init(z); fmpq_init(q);
    fmpq_set_si(p->b, 1, 10);
    fmpq_set_si(p->h, 1, 5);
    fmpq_one(p->C);
    fmpq_one(q);
    capmob_point_set_beta(p, q);
    int status = capmob_eval(z, info, CAPMOB_SELF, p, tol);
    double re = arf_get_d(arb_midref(acb_realref(z)), ARF_RND_NEAR);
    double im = arf_get_d(arb_midref(acb_imagref(z)), ARF_RND_NEAR);
    bool ok = status == CAPMOB_OK && d.status == CAPMOB_OK
              && std::hypot(d.re - re, d.im - im) <= 1e-12 * std::hypot(re, im);
    std::printf("%s\n", ok ? "ok: capmob_d_self agrees with the certified value" : "MISMATCH");
    capmob_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info); acb_clear(z); fmpq_clear(q);
    flint_cleanup();
    return ok ? 0 : 1;
}
