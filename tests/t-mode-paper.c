/* The per-mode system of docs/definitions.md against the paper's closed forms:
   A_n_Shearing, B_n_Shearing (alphaB = 0), A_n_Bending, B_n_Bending
   (alpha = 0), the hard-sphere limit A_n_hardSphere, B_n_hardSphere
   (alpha = inf) and the alphaB -> inf limits, at random complex alpha,
   alphaB, random C and x, and n from 0 to 10^5.  Also A_0 = 0 for a membrane
   with both (appendix forceFree).  Balls must overlap. */
#include "testlib.h"
#include "paper.h"
#include "modes.h"

static const slong ns[] = { 0, 1, 2, 3, 7, 30, 200, 5000, 100000 };

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t A, B, Ap, Bp;
    arb_t a, b;
    int iter, i;
    slong prec;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(A); acb_init(B); acb_init(Ap); acb_init(Bp); arb_init(a); arb_init(b);

    for (iter = 0; iter < test_iterations(100); iter++)
    {
        prec = 64 + n_randint(st, 400);
        test_rand_fmpq(p->h, st, 0.05, 3.0);
        fmpq_div_2exp(p->b, p->h, 1);
        test_rand_fmpq(p->C, st, 0.0, 5.0);
        for (i = 0; i < (int) (sizeof(ns) / sizeof(ns[0])); i++)
        {
            slong n = ns[i];
            /* shear only */
            p->alpha_inf = p->alphaB_inf = 0;
            test_rand_complex(p->alpha_re, p->alpha_im, st, -3, 4);
            fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
            capmob_params_set_point(par, p, prec);
            modes_AB(A, B, n, par, prec);
            paper_A_shear(Ap, n, par->alpha, par->C, par->x, prec);
            paper_B_shear(Bp, n, par->alpha, par->C, par->x, prec);
            CHECKP(acb_overlaps(A, Ap), p, "A_n_Shearing n = %ld, prec %ld: ", (long) n, (long) prec);
            CHECKP(acb_overlaps(B, Bp), p, "B_n_Shearing n = %ld, prec %ld: ", (long) n, (long) prec);
            /* Cramer's rule cancels ~ n^3.5 at large n: a known, bounded loss (docs/self-mobility.md) */
            CHECKP(acb_rel_accuracy_bits(A) >= prec - 4 * (slong) FLINT_BIT_COUNT(n + 1) - 24
                   || acb_contains_zero(A), p, "A_n accuracy n = %ld, %ld bits at prec %ld", (long) n, (long) acb_rel_accuracy_bits(A), (long) prec);

            /* bending only */
            fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
            test_rand_complex(p->alphaB_re, p->alphaB_im, st, -4, 3);
            capmob_params_set_point(par, p, prec);
            modes_AB(A, B, n, par, prec);
            paper_A_bend(Ap, n, par->alphaB, par->x, prec);
            paper_B_bend(Bp, n, par->alphaB, par->x, prec);
            CHECKP(acb_overlaps(A, Ap), p, "A_n_Bending n = %ld: ", (long) n);
            CHECKP(acb_overlaps(B, Bp), p, "B_n_Bending n = %ld: ", (long) n);

            /* alpha = inf: the hard sphere, for n >= 1 (A_0 = 0 is kept, see docs) */
            p->alpha_inf = 1;
            capmob_params_set_point(par, p, prec);
            modes_AB(A, B, n, par, prec);
            if (n >= 1)
            {
                paper_A_hard(a, n, par->x, prec);
                paper_B_hard(b, n, par->x, prec);
                CHECKP(arb_overlaps(acb_realref(A), a) && arb_contains_zero(acb_imagref(A)),
                      p, "A_n_hardSphere n = %ld", (long) n);
                CHECKP(arb_overlaps(acb_realref(B), b) && arb_contains_zero(acb_imagref(B)),
                      p, "B_n_hardSphere n = %ld", (long) n);
            }
            else
                CHECKP(acb_is_zero(A), p, "alpha = inf keeps A_0 = 0");

            /* alphaB = inf, alpha = 0: the paper's limits */
            p->alpha_inf = 0;
            fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
            p->alphaB_inf = 1;
            capmob_params_set_point(par, p, prec);
            modes_AB(A, B, n, par, prec);
            paper_A_bendinf(a, n, par->x, prec);
            paper_B_bendinf(b, n, par->x, prec);
            CHECKP(arb_overlaps(acb_realref(A), a), p, "lim alphaB->inf A_n, n = %ld", (long) n);
            /* the paper's limit of B_n holds for n >= 1: at n = 0 its alphaB terms
               vanish identically and B_0 = -A_2/10 for every alphaB (docs/self-mobility.md) */
            if (n >= 1)
                CHECKP(arb_overlaps(acb_realref(B), b), p, "lim alphaB->inf B_n, n = %ld", (long) n);
            else
            {
                paper_A_bendinf(a, 2, par->x, prec);
                arb_div_si(a, a, -10, prec);
                CHECKP(arb_overlaps(acb_realref(B), a), p, "lim alphaB->inf B_0 = -A_2/10");
            }
            p->alphaB_inf = 0;

            /* both: A_0 = 0 (force-free capsule) */
            test_rand_complex(p->alpha_re, p->alpha_im, st, -3, 4);
            test_rand_complex(p->alphaB_re, p->alphaB_im, st, -4, 3);
            capmob_params_set_point(par, p, prec);
            modes_AB(A, B, 0, par, prec);
            CHECKP(acb_contains_zero(A), p, "A_0 = 0 with shear and bending");
        }
    }

    acb_clear(A); acb_clear(B); acb_clear(Ap); acb_clear(Bp); arb_clear(a); arb_clear(b);
    capmob_point_clear(p); capmob_params_clear(par);
    flint_randclear(st);
    return test_finish();
}
