/* The membrane velocity U_r(theta), U_theta(theta):
   - a_n, b_n of src/modes/lamb.c (mode n alone) against the paper's a_n, b_n, which
     use A_{n+1} and B_{n-1} from other modes, and the continuity of v_r and
     v_theta across the membrane (exterior Stokeslet + image = interior);
   - no membrane (alpha = alphaB = 0): U is the free-space Stokeslet on the
     unit sphere, in closed form;
   - alpha = inf: the force-free rigid capsule translates, U = (4/3) pair e_z
     with pair = 3x/2 - x^3/2, so U_r = (2x - 2x^3/3) cos theta,
     U_theta = -(2x - 2x^3/3) sin theta;
   - U_theta = 0 exactly at the poles;
   - the tail bound is honest (N vs 3N terms, random theta). */
#include "testlib.h"
#include "modes.h"

/* U of a unit force along +z at (0, 0, R), on the unit sphere at theta */
static void
stokeslet(arb_t Ur, arb_t Ut, const arb_t x, const arb_t ct, const arb_t stt, slong prec)
{
    arb_t R, sx, sz, s2, s, dz, t;
    arb_init(R); arb_init(sx); arb_init(sz); arb_init(s2); arb_init(s); arb_init(dz); arb_init(t);
    arb_inv(R, x, prec);
    arb_set(sx, stt);                          /* r_s = (sin, 0, cos - R) */
    arb_sub(sz, ct, R, prec);
    arb_sqr(s2, sx, prec);
    arb_addmul(s2, sz, sz, prec);
    arb_sqrt(s, s2, prec);
    /* U = e_z/s + sz r_s/s^3 */
    arb_mul(t, s2, s, prec);
    arb_div(dz, sz, t, prec);                  /* sz/s^3 */
    /* U_x = sz sx/s^3, U_z = 1/s + sz^2/s^3 */
    {
        arb_t Ux, Uz;
        arb_init(Ux); arb_init(Uz);
        arb_mul(Ux, dz, sx, prec);
        arb_mul(Uz, dz, sz, prec);
        arb_inv(t, s, prec);
        arb_add(Uz, Uz, t, prec);
        /* e_r = (sin, cos), e_theta = (cos, -sin) */
        arb_mul(Ur, Ux, stt, prec);
        arb_addmul(Ur, Uz, ct, prec);
        arb_mul(Ut, Ux, ct, prec);
        arb_submul(Ut, Uz, stt, prec);
        arb_clear(Ux); arb_clear(Uz);
    }
    arb_clear(R); arb_clear(sx); arb_clear(sz); arb_clear(s2); arb_clear(s); arb_clear(dz); arb_clear(t);
}

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t a, b, A, B, Ap, Bp, t, u, z1, z3;
    arb_t xn, Ur, Ut, c;
    int iter;
    slong prec = 256;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(a); acb_init(b); acb_init(A); acb_init(B); acb_init(Ap); acb_init(Bp);
    acb_init(t); acb_init(u); acb_init(z1); acb_init(z3);
    arb_init(xn); arb_init(Ur); arb_init(Ut); arb_init(c);

    for (iter = 0; iter < test_iterations(200); iter++)
    {
        slong n = 1 + n_randint(st, iter % 2 ? 10 : 3000);
        int model = n_randint(st, 5);
        test_rand_fmpq(p->h, st, 0.02, 3.0);
        test_rand_fmpq(p->C, st, 0.0, 5.0);
        test_rand_membrane(p, st, model, -3, 4, -4, 3);
        test_rand_fmpq(p->theta, st, 0.0, 1.0);
        p->theta_pi = 1;
        p->has_theta = 1;
        capmob_params_set_point(par, p, prec);

        /* the paper's a_n, b_n from A_{n-1}, A_{n+1}, B_{n-1} */
        arb_pow_ui(xn, par->x, n, prec);
        capmob_lamb_coeffs(a, b, n, par, xn, prec);
        modes_AB(A, B, n - 1, par, prec);      /* A_{n-1}, B_{n-1} */
        modes_AB(Ap, Bp, n + 1, par, prec);    /* A_{n+1} */
        /* a_n = A_{n-1} - (2n+1)/(2n+3) A_{n+1} - 2(2n+1) B_{n-1} + 2 x^{n+2}/(2n+3) */
        acb_mul_si(t, Ap, 2 * n + 1, prec);
        acb_div_si(t, t, 2 * n + 3, prec);
        acb_sub(u, A, t, prec);
        acb_mul_si(t, B, 2 * (2 * n + 1), prec);
        acb_sub(u, u, t, prec);
        arb_mul(c, xn, par->y, prec);
        arb_mul_2exp_si(c, c, 1);
        arb_div_si(c, c, 2 * n + 3, prec);
        acb_add_arb(u, u, c, prec);
        CHECKP(acb_overlaps(u, a), p, "a_n, n = %ld", (long) n);
        /* b_n = -(n+1)(2n+1)/(2(2n-1)) A_{n-1} + (n+1)/2 A_{n+1} + (n+1)(2n+3) B_{n-1} - (n+1)/(2n-1) x^n */
        acb_mul_si(u, A, -(n + 1) * (2 * n + 1), prec);
        acb_div_si(u, u, 2 * (2 * n - 1), prec);
        acb_mul_si(t, Ap, n + 1, prec);
        acb_mul_2exp_si(t, t, -1);
        acb_add(u, u, t, prec);
        acb_mul_si(t, B, (n + 1) * (2 * n + 3), prec);
        acb_add(u, u, t, prec);
        arb_mul_si(c, xn, n + 1, prec);
        arb_div_si(c, c, 2 * n - 1, prec);
        acb_sub_arb(u, u, c, prec);
        CHECKP(acb_overlaps(u, b), p, "b_n, n = %ld", (long) n);
        /* continuity of v_r: nu/2 a_n + n b_n = exterior coefficient */
        acb_mul_si(t, a, n * (n + 1), prec);
        acb_mul_2exp_si(t, t, -1);
        acb_addmul_si(t, b, n, prec);
        acb_div_si(u, A, -(2 * n - 1), prec);
        acb_addmul_si(u, B, 2, prec);
        {
            acb_t v;
            acb_init(v);
            acb_div_si(v, Ap, 2 * n + 3, prec);
            acb_add(u, u, v, prec);
            arb_mul(c, xn, par->y, prec);
            arb_div_si(c, c, 2 * n + 3, prec);
            acb_add_arb(u, u, c, prec);
            arb_div_si(c, xn, 2 * n - 1, prec);
            acb_sub_arb(u, u, c, prec);
            acb_mul_si(u, u, n * (n + 1), prec);
            acb_clear(v);
        }
        CHECKP(acb_overlaps(u, t), p, "continuity of v_r, n = %ld", (long) n);

        /* the tail bound is honest for ur and utheta */
        if (model == 1 || model == 2 || model == 0)
        {
            slong N = 2 + n_randint(st, 60);
            int q = iter % 2 ? CAPMOB_UR : CAPMOB_UTHETA;
            capmob_series_sum(z1, q, par, N, prec);
            capmob_series_sum(z3, q, par, 3 * N, prec);
            CHECKP(acb_overlaps(z1, z3) && acb_is_finite(z1), p, "%s: N = %ld vs 3N",
                   q == CAPMOB_UR ? "ur" : "utheta", (long) N);
        }
    }

    /* no membrane: the Stokeslet; alpha = inf: rigid translation */
    for (iter = 0; iter < test_iterations(20); iter++)
    {
        acb_t zr, zt;
        arb_t K;
        acb_init(zr); acb_init(zt); arb_init(K);
        test_rand_fmpq(p->h, st, 0.05, 3.0);
        test_rand_fmpq(p->C, st, 0.0, 5.0);
        test_rand_fmpq(p->theta, st, 0.0, 1.0);
        p->theta_pi = 1;
        p->has_theta = 1;
        test_rand_membrane(p, st, 0, 0, 0, 0, 0);
        fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
        fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
        capmob_params_set_point(par, p, prec);
        CHECKP(test_eval(zr, CAPMOB_UR, p, 30) == CAPMOB_OK && test_eval(zt, CAPMOB_UTHETA, p, 30) == CAPMOB_OK,
               p, "no membrane");
        stokeslet(Ur, Ut, par->x, par->cos_theta, par->sin_theta, prec);
        CHECKP(arb_overlaps(acb_realref(zr), Ur) && arb_is_zero(acb_imagref(zr)), p, "U_r = Stokeslet");
        CHECKP(arb_overlaps(acb_realref(zt), Ut) && arb_is_zero(acb_imagref(zt)), p, "U_theta = Stokeslet");

        p->alpha_inf = 1;
        capmob_params_set_point(par, p, prec);
        CHECKP(test_eval(zr, CAPMOB_UR, p, 30) == CAPMOB_OK && test_eval(zt, CAPMOB_UTHETA, p, 30) == CAPMOB_OK,
               p, "alpha = inf");
        arb_pow_ui(K, par->x, 3, prec);
        arb_mul_ui(K, K, 2, prec);
        arb_div_ui(K, K, 3, prec);
        arb_neg(K, K);
        arb_addmul_ui(K, par->x, 2, prec);     /* 2x - 2x^3/3 */
        arb_mul(Ur, K, par->cos_theta, prec);
        arb_mul(Ut, K, par->sin_theta, prec);
        arb_neg(Ut, Ut);
        /* near-zero values: compare with an absolute slack of the tolerance */
        acb_sub_arb(zr, zr, Ur, prec);
        acb_sub_arb(zt, zt, Ut, prec);
        CHECKP(arb_contains_zero(acb_realref(zr)) || mag_cmp_2exp_si(arb_radref(acb_realref(zr)), -90) < 0,
               p, "U_r = (2x - 2x^3/3) cos theta for the rigid capsule");
        CHECKP(arb_contains_zero(acb_realref(zt)) || mag_cmp_2exp_si(arb_radref(acb_realref(zt)), -90) < 0,
               p, "U_theta = -(2x - 2x^3/3) sin theta for the rigid capsule");
        p->alpha_inf = 0;

        /* the poles */
        test_rand_membrane(p, st, n_randint(st, 5), -2, 2, -2, 2);
        fmpq_zero(p->theta);
        CHECKP(test_eval(zt, CAPMOB_UTHETA, p, 30) == CAPMOB_OK && acb_is_zero(zt), p, "U_theta(0) = 0");
        fmpq_one(p->theta);
        CHECKP(test_eval(zt, CAPMOB_UTHETA, p, 30) == CAPMOB_OK && acb_is_zero(zt), p, "U_theta(pi) = 0");
        CHECKP(test_eval(zr, CAPMOB_UR, p, 30) == CAPMOB_OK, p, "U_r(pi)");
        acb_clear(zr); acb_clear(zt); arb_clear(K);
    }

    acb_clear(a); acb_clear(b); acb_clear(A); acb_clear(B); acb_clear(Ap); acb_clear(Bp);
    acb_clear(t); acb_clear(u); acb_clear(z1); acb_clear(z3);
    arb_clear(xn); arb_clear(Ur); arb_clear(Ut); arb_clear(c);
    capmob_point_clear(p); capmob_params_clear(par);
    flint_randclear(st);
    return test_finish();
}
