/* Three independent routes to the general term g_n must agree: the general
   per-mode solve (capmob_mode_solve), the fast real-coefficient form
   (src/series/self_term.c), and the generated table G = NUM/DEN
   (tools/derive_series.py): g_n / x^{2n} from the 2x2 system must overlap the
   table's F(n) at random n and parameters, in every model and both limits.
   The tail bound is only as good as this identity.  n >= 2: the tail starts
   there, and at n = 1 the limit forms of the table are 0/0. */
#include "testlib.h"
#include "series/series.h"

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t g, G;
    arb_t xn, t;
    int iter;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(g); acb_init(G); arb_init(xn); arb_init(t);

    for (iter = 0; iter < test_iterations(3000); iter++)
    {
        slong n = 2 + n_randint(st, iter % 2 ? 20 : 20000), prec = 128 + n_randint(st, 200);
        int model = n_randint(st, 5);
        test_rand_fmpq(p->h, st, 0.01, 3.0);
        fmpq_div_2exp(p->b, p->h, 1);
        test_rand_fmpq(p->C, st, 0.0, 10.0);
        test_rand_membrane(p, st, model, -4, 4, -4, 4);
        capmob_params_set_point(par, p, prec);
        arb_pow_ui(xn, par->x, n, prec);
        _capmob_self_term(g, n, par, xn, prec);
        _capmob_self_term_solve(G, n, par, xn, prec);
        CHECKP(acb_overlaps(g, G), p, "fast term vs general solve, n = %ld, model %d", (long) n, model);
        arb_sqr(t, xn, prec);
        acb_div_arb(g, g, t, prec);
        _capmob_series_reduced_term_table(G, &capmob_table_self, n, par, prec);
        CHECKP(acb_overlaps(g, G), p, "n = %ld, model %d", (long) n, model);
        CHECKP(acb_rel_accuracy_bits(G) > 10 || acb_contains_zero(g), p, "table accuracy at n = %ld", (long) n);
    }
    acb_clear(g); acb_clear(G); arb_clear(xn); arb_clear(t);
    capmob_point_clear(p); capmob_params_clear(par);
    flint_randclear(st);
    return test_finish();
}
