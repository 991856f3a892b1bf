/* Stored numbers and balls (src/io/ball.h). */
#include <math.h>
#include <stdlib.h>
#include <mpfr.h>
#include "io/ball.h"

/* the double nearest to q (fmpq_get_d is not correctly rounded) */
static double
_nearest_double(const fmpq_t q)
{
    mpfr_t x;
    mpq_t m;
    double d;
    mpfr_init2(x, 53);
    mpq_init(m);
    fmpq_get_mpq(m, q);
    mpfr_set_q(x, m, MPFR_RNDN);
    d = mpfr_get_d(x, MPFR_RNDN);             /* exact: x has 53 bits */
    mpfr_clear(x);
    mpq_clear(m);
    return d;
}

int
io_parse_number(arb_t x, double *d, const char *s, int allow_double, slong prec)
{
    fmpq_t q;
    char m[64], *end;
    double v;
    int ok = 0;
    fmpq_init(q);
    if (capmob_parse_rational(q, s, m, sizeof(m)) == 0)
    {
        arb_set_fmpq(x, q, prec);
        if (d != NULL)
            *d = _nearest_double(q);
        ok = 1;
    }
    else if (allow_double)
    {
        v = strtod(s, &end);
        ok = *s != '\0' && *end == '\0' && isfinite(v);
        if (ok)
        {
            arb_set_d(x, v);                  /* exact */
            if (d != NULL)
                *d = v;
        }
    }
    fmpq_clear(q);
    return ok;
}

int
io_parse_ball(arb_t x, const char *mid, const char *rad, slong prec)
{
    arb_t r;
    int ok;
    arb_init(r);
    ok = io_parse_number(x, NULL, mid, 0, prec) && io_parse_number(r, NULL, rad, 0, prec)
         && !arb_is_negative(r);
    if (ok)
        arb_add_error(x, r);
    arb_clear(r);
    return ok;
}
