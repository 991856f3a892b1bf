/* double: the double-precision engine (engine.c: capmob_d_eval,
   capmob_d_self), its near-planar tails by Euler-Maclaurin (em.c) and in
   closed form (planar_tail.c), and e^z E_s(z) (expint.c).

   Estimates, not enclosures (certified = 0).  May call series (the
   generated _u tables only, through table_poly) and core. */
#ifndef CAPMOB_DOUBLE_H
#define CAPMOB_DOUBLE_H

#include "series/series.h"

/* The engine with a C99 complex value (the public capmob_d_eval and
   capmob_d_self wrap these): value, error estimate, terms, status. */
double complex _capmob_d_eval_c(int quantity, const capmob_point_t p, double *err, long *terms, int *status);
double complex _capmob_d_self_c(double b, double h, double C, double complex alpha, double complex alphaB);

/* e^z E_s(z), |arg z| < pi (expint.c) */
double complex _capmob_d_eexpint(int s, double complex z);

/* sum_i c_i x^i, complex coefficients, real x (Horner) */
static inline double complex
_capmob_d_horner(const double complex *c, int deg, double x)
{
    double complex s = c[deg];
    int i;
    for (i = deg - 1; i >= 0; i--)
        s = s * x + c[i];
    return s;
}
/* the degree limit of the double engine's near-planar tails: NUM and DEN
   arrays of EM_MAXDEG + 4 coefficients */
#define EM_MAXDEG 24
void _capmob_d_full_polys(double complex *num, int *dn, double complex *den, int *dd,
                          const double complex *cn, int dn_in, const double complex *cd, int dd_in,
                          int factored);
/* sum_{n>=2} x^n w_n F(n) for U_r (w_n = P_n(c)) and U_theta (w_n = -s P_n'(c))
   away from the poles, near the plane (planar_tail.c); omx = 1 - x */
int _capmob_d_planar_legendre(double complex *res, double *err, const double complex *cn, int dn,
                              const double complex *cd, int dd, int factored, double omx,
                              double c, double s, int utheta);
/* The tail sum_{n>=N0} s^n z^n F(n) near z -> 1 in closed form (planar_tail.c):
   CAPMOB_DECLINED when its conditions (poles in two well-separated groups,
   z close to 1) fail.  F = NUM/DEN from complex coefficients (factored: the
   self table's n(n+1)/((2n-1)(2n+3)) divided out); an estimate in *err. */
int _capmob_d_planar_tail(double complex *res, double *err, const double complex *cn, int dn,
                          const double complex *cd, int dd, int factored, double one_minus_z,
                          int sign, long N0);
/* tests and benchmark, per thread: 0 closed form (default), 1 Euler-Maclaurin, 2 direct */
void _capmob_d_set_tail_method(int method);
/* which tail the last near-planar evaluation in this thread took */
enum { CAPMOB_D_TAIL_DIRECT = 0, CAPMOB_D_TAIL_EM = 1, CAPMOB_D_TAIL_CLOSED = 2 };
int _capmob_d_last_tail(void);
/* the same tail by Euler-Maclaurin (em.c) */
int _capmob_d_em_tail(double complex *res, double *err, const double complex *cn, int dn,
                      const double complex *cd, int dd, int factored, double one_minus_z,
                      int sign, long N0);

#endif
