/* A minimal harness in the style of FLINT's test programs: random inputs,
   iteration counts scaled by CAPMOB_TEST_MULTIPLIER, the failing inputs
   printed, and one closing line "N passed, N failed". */
#ifndef CAPMOB_TESTLIB_H
#define CAPMOB_TESTLIB_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "capmob.h"
#include "flint/fmpq.h"

static long test_passed = 0, test_failed = 0;

#define CHECK(cond, ...)                                                    \
    do {                                                                    \
        if (cond)                                                           \
            test_passed++;                                                  \
        else                                                                \
        {                                                                   \
            test_failed++;                                                  \
            printf("FAIL %s:%d: %s\n  ", __FILE__, __LINE__, #cond);        \
            printf(__VA_ARGS__);                                            \
            printf("\n");                                                   \
        }                                                                   \
    } while (0)

/* CHECK, and on failure also the parameter point */
#define CHECKP(cond, point, ...)                                            \
    do {                                                                    \
        if (cond)                                                           \
            test_passed++;                                                  \
        else                                                                \
        {                                                                   \
            test_failed++;                                                  \
            printf("FAIL %s:%d: %s\n  ", __FILE__, __LINE__, #cond);        \
            printf(__VA_ARGS__);                                            \
            printf("\n  at ");                                              \
            test_print_point(point);                                        \
            printf("\n");                                                   \
        }                                                                   \
    } while (0)

static inline void test_print_point(const capmob_point_t p);

static inline int
test_iterations(int base)
{
    const char *m = getenv("CAPMOB_TEST_MULTIPLIER");
    double f = m ? atof(m) : 1.0;
    int n = (int) (base * f);
    return n < 1 ? 1 : n;
}

static inline int
test_finish(void)
{
    printf("%ld passed, %ld failed\n", test_passed, test_failed);
    flint_cleanup();
    return test_failed ? 1 : 0;
}

/* random rational in [lo, hi) with denominator 2^bits */
static inline void
test_rand_fmpq(fmpq_t q, flint_rand_t st, double lo, double hi)
{
    fmpz_t num, den;
    fmpz_init(num); fmpz_init(den);
    fmpz_one(den);
    fmpz_mul_2exp(den, den, 20);
    fmpz_set_si(num, (slong) ((lo + (hi - lo) * (n_randint(st, 1 << 20) / 1048576.0)) * 1048576.0));
    fmpq_set_fmpz_frac(q, num, den);
    fmpz_clear(num); fmpz_clear(den);
}

/* random complex of modulus about 10^[e0, e1), random argument */
static inline void
test_rand_complex(fmpq_t re, fmpq_t im, flint_rand_t st, double e0, double e1)
{
    double m = pow(10.0, e0 + (e1 - e0) * (n_randint(st, 1000) / 1000.0));
    double a = 6.283185307179586 * (n_randint(st, 1000) / 1000.0);
    fmpq_set_si(re, (slong) (m * cos(a) * 1e6), 1000000);
    fmpq_set_si(im, (slong) (m * sin(a) * 1e6), 1000000);
    if (fmpq_is_zero(re) && fmpq_is_zero(im))
        fmpq_set_si(im, -1, 1000);
}

/* random membrane of a model: 0 both, 1 shear only, 2 bending only,
   3 alpha = inf, 4 alphaB = inf; |alpha| ~ 10^[a0,a1), |alphaB| ~ 10^[b0,b1) */
static inline void
test_rand_membrane(capmob_point_t p, flint_rand_t st, int model,
                   double a0, double a1, double b0, double b1)
{
    p->alpha_inf = p->alphaB_inf = 0;
    test_rand_complex(p->alpha_re, p->alpha_im, st, a0, a1);
    test_rand_complex(p->alphaB_re, p->alphaB_im, st, b0, b1);
    if (model == 1)
        fmpq_zero(p->alphaB_re), fmpq_zero(p->alphaB_im);
    else if (model == 2)
        fmpq_zero(p->alpha_re), fmpq_zero(p->alpha_im);
    else if (model == 3)
        p->alpha_inf = 1;
    else if (model == 4)
        p->alphaB_inf = 1;
}

/* capmob_eval at `digits` digits; prints the reason on failure */
static inline int
test_eval(acb_t z, int quantity, const capmob_point_t p, slong digits)
{
    capmob_tol_t tol;
    capmob_info_t info;
    int s;
    capmob_tol_init(tol); capmob_info_init(info);
    capmob_tol_set_digits(tol, digits);
    s = capmob_eval(z, info, quantity, p, tol);
    if (s != CAPMOB_OK)
        printf("  capmob_eval: %s\n", info->reason);
    capmob_tol_clear(tol); capmob_info_clear(info);
    return s;
}

/* the point's exact inputs, as eval keys (b=... h=... alpha=re,im), so that a
   failing random case can be rerun: capmob eval self <this line> */
static inline void
test_print_point(const capmob_point_t p)
{
    printf("b="); fmpq_print(p->b);
    printf(" h="); fmpq_print(p->h);
    printf(" C="); fmpq_print(p->C);
    if (p->alpha_inf)
        printf(" alpha=inf");
    else
    {
        printf(" alpha="); fmpq_print(p->alpha_re); printf(","); fmpq_print(p->alpha_im);
    }
    if (p->alphaB_inf)
        printf(" alphaB=inf");
    else
    {
        printf(" alphaB="); fmpq_print(p->alphaB_re); printf(","); fmpq_print(p->alphaB_im);
    }
    if (p->has_theta)
    {
        printf(" theta="); fmpq_print(p->theta);
        if (p->theta_pi)
            printf("*pi");
    }
}

#endif
