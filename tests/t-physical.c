/* Physical units: a round trip against the dimensionless form.
   For random physical inputs (a, b, h in m, eta, kappaS, kappaB, omega), the
   physical evaluation must equal the dimensionless one at b/a, h/a,
   beta = 6B eta omega h/kappaS, EB = kappaB/(kappaS h^2) (reduced inputs of
   docs/definitions.md, an independent route to alpha, alphaB), times the unit factor written
   out here: mu0 = 1/(6 pi eta b) for self and planar-self, 1/(6 pi eta a) for
   pair, 1/(8 pi eta a i omega) for ur, utheta.  For f in Hz the mapping
   alpha = -i kappaS/(3 pi eta f a) is set by hand and summed with
   capmob_series_sum. */
#include "testlib.h"

static void
rand_pos(fmpq_t q, flint_rand_t st, double lo_exp, double hi_exp)
{
    double v = pow(10, lo_exp + (hi_exp - lo_exp) * n_randint(st, 1000) / 1000.0);
    fmpq_set_si(q, (slong) (v * 1e6 + 1), 1000000);
}

int
main(void)
{
    flint_rand_t st;
    capmob_point_t P, D;
    capmob_params_t par;
    fmpq_t a, b, h, eta, kS, kB, w, beta, EB, t, ht;
    acb_t zp, zd, s;
    arb_t pi, u;
    int iter, q;
    slong prec = 256;

    flint_randinit(st);
    capmob_point_init(P); capmob_point_init(D); capmob_params_init(par);
    fmpq_init(a); fmpq_init(b); fmpq_init(h); fmpq_init(eta); fmpq_init(kS); fmpq_init(kB);
    fmpq_init(w); fmpq_init(beta); fmpq_init(EB); fmpq_init(t); fmpq_init(ht);
    acb_init(zp); acb_init(zd); acb_init(s); arb_init(pi); arb_init(u);
    arb_const_pi(pi, prec);

    for (iter = 0; iter < test_iterations(30); iter++)
    {
        /* a ~ 1e-6 m, h ~ 0.1 a, b ~ h/2 (as exact decimals), eta ~ 1e-3 */
        fmpq_set_si(a, 1, 1000000);
        rand_pos(t, st, -1.5, 0);
        fmpq_mul(h, a, t);
        fmpq_div_2exp(b, h, 1);
        rand_pos(eta, st, -3.5, -2.5);
        rand_pos(kS, st, -6, -5);
        rand_pos(kB, st, -19, -18);
        rand_pos(w, st, 0, 4);
        test_rand_fmpq(P->C, st, 0.0, 3.0);
        fmpq_set(D->C, P->C);
        if (iter % 3 == 1)
            fmpq_zero(kB);
        capmob_point_set_physical(P, a, b, h, eta, kS, kB, w, 0);

        /* the reduced form: beta = 6B eta omega h/kS, B = 2/(1+C); EB = kB/(kS h^2) */
        fmpq_div(D->b, b, a);
        fmpq_div(D->h, h, a);
        fmpq_add_si(t, P->C, 1);
        fmpq_inv(t, t);
        fmpq_mul_ui(t, t, 12);
        fmpq_mul(t, t, eta);
        fmpq_mul(t, t, w);
        fmpq_mul(t, t, h);
        fmpq_div(beta, t, kS);
        fmpq_mul(ht, h, h);
        fmpq_mul(ht, ht, kS);
        fmpq_div(EB, kB, ht);
        capmob_point_set_beta(D, beta);
        capmob_point_set_beta_EB(D, beta, EB);

        for (q = 0; q < CAPMOB_NUM_QUANTITIES && !CAPMOB_IS_TIME(q); q++)   /* no physical time inputs yet */
        {
            fmpq_set_si(P->theta, 1, 3); P->theta_pi = 1; P->has_theta = 1;
            fmpq_set(D->theta, P->theta); D->theta_pi = 1; D->has_theta = 1;
            CHECKP(test_eval(zp, q, P, 25) == CAPMOB_OK && test_eval(zd, q, D, 25) == CAPMOB_OK, D,
                   "%s physical and reduced", capmob_quantity_name(q));
            /* the unit factor, written out */
            arb_set_fmpq(u, eta, prec);
            arb_mul(u, u, pi, prec);
            acb_zero(s);
            if (q == CAPMOB_UR || q == CAPMOB_UTHETA)
            {
                arb_mul_ui(u, u, 8, prec);
                {
                    arb_t v;
                    arb_init(v);
                    arb_set_fmpq(v, a, prec);
                    arb_mul(u, u, v, prec);
                    arb_set_fmpq(v, w, prec);
                    arb_mul(u, u, v, prec);
                    arb_clear(v);
                }
                arb_inv(acb_imagref(s), u, prec);
                arb_neg(acb_imagref(s), acb_imagref(s));   /* 1/(i x) = -i/x */
            }
            else
            {
                arb_t v;
                arb_init(v);
                arb_mul_ui(u, u, 6, prec);
                arb_set_fmpq(v, q == CAPMOB_PAIR ? a : b, prec);
                arb_mul(u, u, v, prec);
                arb_inv(acb_realref(s), u, prec);
                arb_clear(v);
            }
            acb_mul(zd, zd, s, prec);
            capmob_physical_scale(s, q, P, prec);
            acb_mul(zp, zp, s, prec);
            CHECKP(acb_overlaps(zp, zd), D, "%s: physical = reduced x unit", capmob_quantity_name(q));
        }

        /* f in Hz: alpha = -i kS/(3 pi eta f a), alphaB = -i kB/(2 pi eta f a^3) */
        capmob_point_set_physical(P, a, b, h, eta, kS, kB, w, 1);
        CHECKP(test_eval(zp, CAPMOB_SELF, P, 25) == CAPMOB_OK, P, "self with f");
        capmob_params_set_point(par, D, prec);
        fmpq_mul(t, eta, w);
        fmpq_mul(t, t, a);
        arb_set_fmpq(u, t, prec);
        arb_mul(u, u, pi, prec);                        /* pi eta f a */
        acb_zero(par->alpha);
        arb_set_fmpq(acb_imagref(par->alpha), kS, prec);
        arb_div(acb_imagref(par->alpha), acb_imagref(par->alpha), u, prec);
        arb_div_ui(acb_imagref(par->alpha), acb_imagref(par->alpha), 3, prec);
        arb_neg(acb_imagref(par->alpha), acb_imagref(par->alpha));
        acb_zero(par->alphaB);
        fmpq_mul(t, a, a);
        arb_set_fmpq(acb_imagref(par->alphaB), kB, prec);
        arb_div(acb_imagref(par->alphaB), acb_imagref(par->alphaB), u, prec);
        arb_set_fmpq(u, t, prec);
        arb_div(acb_imagref(par->alphaB), acb_imagref(par->alphaB), u, prec);
        arb_mul_2exp_si(acb_imagref(par->alphaB), acb_imagref(par->alphaB), -1);
        arb_neg(acb_imagref(par->alphaB), acb_imagref(par->alphaB));
        par->has_bending = !fmpq_is_zero(kB);
        acb_sqr(par->alpha2, par->alpha, prec);
        acb_mul(par->alpha_alphaB, par->alpha, par->alphaB, prec);
        capmob_series_sum(zd, CAPMOB_SELF, par, 400, prec);
        CHECKP(acb_overlaps(zp, zd), D, "self with f = omega/(2 pi)");
    }

    capmob_point_clear(P); capmob_point_clear(D); capmob_params_clear(par);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(h); fmpq_clear(eta); fmpq_clear(kS); fmpq_clear(kB);
    fmpq_clear(w); fmpq_clear(beta); fmpq_clear(EB); fmpq_clear(t); fmpq_clear(ht);
    acb_clear(zp); acb_clear(zd); acb_clear(s); arb_clear(pi); arb_clear(u);
    flint_randclear(st);
    return test_finish();
}
