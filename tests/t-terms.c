/* Term counts: the paper's asymptotic estimate reproduces its appendix
   (29, 2993, 44, 4316, allowing the off-by-one in how terms are counted), and
   the proved bound never asks for fewer terms than the truth needs
   (N_bound >= N_true, since T_N <= eps implies a tail within eps), while
   staying close to it (within 10%). */
#include "testlib.h"

int
main(void)
{
    static const slong den[2] = { 10, 1000 }, e[2] = { 10000, 1000000 };
    static const slong paper[2][2] = { { 29, 2993 }, { 44, 4316 } };
    capmob_point_t p;
    fmpq_t eps, beta;
    int j, k;

    capmob_point_init(p); fmpq_init(eps); fmpq_init(beta);
    fmpq_one(beta);
    for (k = 0; k < 2; k++)
        for (j = 0; j < 2; j++)
        {
            slong est, bnd, tru;
            fmpq_set_si(p->b, 1, den[j]);
            fmpq_mul_ui(p->h, p->b, 2);
            capmob_point_set_beta(p, beta);
            fmpq_set_si(eps, 1, e[k]);
            est = capmob_terms_estimate(p, eps);
            bnd = capmob_terms_bound(p, eps, 128);
            tru = capmob_terms_true(p, eps, 1000000);
            CHECKP(est >= paper[k][j] && est <= paper[k][j] + 1, p,
                   "estimate %ld vs the paper's %ld at eps = 1/%ld", (long) est, (long) paper[k][j], (long) e[k]);
            CHECKP(tru > 0 && bnd >= tru, p, "bound %ld >= true %ld", (long) bnd, (long) tru);
            CHECKP(bnd <= 1.1 * tru + 2, p, "bound %ld close to true %ld", (long) bnd, (long) tru);
        }
    capmob_point_clear(p); fmpq_clear(eps); fmpq_clear(beta);
    return test_finish();
}
