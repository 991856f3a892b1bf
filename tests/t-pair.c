/* The pair mobility against the paper: pair-mobi for a shear membrane at
   random complex alpha and C; independence of alphaB (overlap at 400 bits,
   several alphaB including the limit); alpha = inf is pair-mobi-hard-sphere
   and alpha = 0 pair-mobi-drop. */
#include "testlib.h"

static void
pair_mobi(acb_t r, const acb_t al, const arb_t C, const arb_t x, slong prec)
{
    acb_t s, t;
    arb_t x3;
    acb_init(s); acb_init(t); arb_init(x3);
    arb_mul_2exp_si(x3, C, 1);
    arb_add_ui(x3, x3, 1, prec);
    acb_mul_arb(s, al, x3, prec);             /* (1+2C) alpha */
    acb_add_ui(t, s, 3, prec);
    acb_add_ui(s, s, 5, prec);
    acb_div(t, t, s, prec);
    arb_pow_ui(x3, x, 3, prec);
    acb_mul_arb(t, t, x3, prec);
    acb_mul_2exp_si(t, t, -1);
    acb_set_arb(r, x);
    acb_mul_ui(r, r, 3, prec);
    acb_mul_2exp_si(r, r, -1);
    acb_sub(r, r, t, prec);
    acb_clear(s); acb_clear(t); arb_clear(x3);
}

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t z, w, ref;
    arb_t t;
    int iter, k;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(z); acb_init(w); acb_init(ref); arb_init(t);

    for (iter = 0; iter < test_iterations(200); iter++)
    {
        test_rand_fmpq(p->h, st, 0.01, 5.0);
        test_rand_fmpq(p->C, st, 0.0, 20.0);
        test_rand_membrane(p, st, 1, -4, 6, 0, 0);
        capmob_params_set_point(par, p, 200);
        CHECKP(test_eval(z, CAPMOB_PAIR, p, 40) == CAPMOB_OK, p, "pair at 40 digits");
        pair_mobi(ref, par->alpha, par->C, par->x, 200);
        CHECKP(acb_overlaps(z, ref), p, "pair vs pair-mobi");

        /* alphaB does not matter: at 100 digits, for random alphaB and alphaB = inf */
        CHECKP(test_eval(z, CAPMOB_PAIR, p, 100) == CAPMOB_OK, p, "pair at 100 digits");
        for (k = 0; k < 3; k++)
        {
            test_rand_complex(p->alphaB_re, p->alphaB_im, st, -6, 6);
            p->alphaB_inf = (k == 2);
            CHECKP(test_eval(w, CAPMOB_PAIR, p, 100) == CAPMOB_OK && acb_overlaps(z, w), p, "pair independent of alphaB");
        }
        p->alphaB_inf = 0;

        /* the limits */
        p->alpha_inf = 1;
        capmob_params_set_point(par, p, 200);
        arb_pow_ui(t, par->x, 3, 200);
        arb_mul_2exp_si(t, t, -1);
        acb_set_arb(ref, par->x);
        acb_mul_ui(ref, ref, 3, 200);
        acb_mul_2exp_si(ref, ref, -1);
        acb_sub_arb(ref, ref, t, 200);        /* 3x/2 - x^3/2 */
        CHECKP(test_eval(z, CAPMOB_PAIR, p, 40) == CAPMOB_OK && acb_overlaps(z, ref) && arb_is_zero(acb_imagref(z)),
               p, "pair-mobi-hard-sphere");
        p->alpha_inf = 0;
        fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
        test_rand_complex(p->alphaB_re, p->alphaB_im, st, -3, 3);
        arb_mul_ui(t, t, 6, 200);
        arb_div_ui(t, t, 10, 200);            /* 3x^3/10 */
        acb_set_arb(ref, par->x);
        acb_mul_ui(ref, ref, 3, 200);
        acb_mul_2exp_si(ref, ref, -1);
        acb_sub_arb(ref, ref, t, 200);        /* 3x/2 - 3x^3/10 */
        CHECKP(test_eval(z, CAPMOB_PAIR, p, 40) == CAPMOB_OK && acb_overlaps(z, ref), p, "pair-mobi-drop (bending only)");
    }

    acb_clear(z); acb_clear(w); acb_clear(ref); arb_clear(t);
    capmob_point_clear(p); capmob_params_clear(par);
    flint_randclear(st);
    return test_finish();
}
