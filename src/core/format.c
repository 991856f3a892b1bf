/* Decimal output of balls, with radii that cover the printed midpoint's
   rounding, and correctly rounded doubles (CORE-MATH / MPFR can_round rule:
   a double is given only when every point of the ball rounds to it). */

#include <stdio.h>
#include <string.h>
#include <mpfr.h>
#include "core/core.h"

/* "d.ddd...e[+-]X" with `digits` significant digits, rounded in direction rnd */
static char *
_arf_get_decimal(const arf_t a, slong digits, mpfr_rnd_t rnd)
{
    mpfr_t m;
    mpfr_exp_t e;
    char *d, *out;
    slong bits = FLINT_MAX(arf_bits(a), 2), len;
    int neg;

    digits = FLINT_MAX(digits, 2);            /* mpfr_get_str needs n >= 2 */
    mpfr_init2(m, bits);
    arf_get_mpfr(m, a, MPFR_RNDN);            /* exact: m has enough bits */
    d = mpfr_get_str(NULL, &e, 10, digits, m, rnd);
    neg = (d[0] == '-');
    len = strlen(d) + 32;
    out = flint_malloc(len);
    snprintf(out, len, "%s%c.%se%+ld", neg ? "-" : "", d[neg], d + neg + 1, (long) (e - 1));
    mpfr_free_str(d);
    mpfr_clear(m);
    return out;
}

char *
_capmob_strdup(const char *s)
{
    char *r = flint_malloc(strlen(s) + 1);
    strcpy(r, s);
    return r;
}

void
capmob_format_ball(char **mid, char **rad, const arb_t x, slong digits)
{
    fmpq_t q;
    arb_t p, err;
    arf_t u;
    char msg[128];
    slong prec;

    if (!arb_is_finite(x))
    {
        *mid = _capmob_strdup("nan");
        *rad = _capmob_strdup("inf");
        return;
    }
    if (arb_is_zero(x))
    {
        *mid = _capmob_strdup("0");
        *rad = _capmob_strdup("0");
        return;
    }
    if (arf_is_zero(arb_midref(x)))
        *mid = _capmob_strdup("0");
    else
        *mid = _arf_get_decimal(arb_midref(x), digits, MPFR_RNDN);

    fmpq_init(q); arb_init(p); arb_init(err); arf_init(u);
    prec = FLINT_MAX(arf_bits(arb_midref(x)), 4 * digits) + 64;
    if (capmob_parse_rational(q, *mid, msg, sizeof(msg)) != 0)
    {
        /* a midpoint whose decimal exponent is beyond the parser (a kernel
           at tau = 1e9 is 1e-10^9): printed as 0, its radius |x| bounded */
        flint_free(*mid);
        *mid = _capmob_strdup("0");
        arb_get_abs_ubound_arf(u, x, prec);
    }
    else
    {
        arb_set_fmpq(p, q, prec);
        arb_sub(err, x, p, prec);
        arb_get_abs_ubound_arf(u, err, prec); /* >= |x_true - printed| */
    }
    if (!arf_is_finite(u))
        *rad = _capmob_strdup("inf");
    else if (arf_is_zero(u))
        *rad = _capmob_strdup("0");
    else
        *rad = _arf_get_decimal(u, 3, MPFR_RNDU);
    fmpq_clear(q); arb_clear(p); arb_clear(err); arf_clear(u);
}

int
capmob_ball_get_double(double *d, const arb_t x)
{
    arf_t lo, hi;
    double a, b;
    if (!arb_is_finite(x))
        return 0;
    arf_init(lo); arf_init(hi);
    /* the ends rounded outwards to 256 bits: wider, so still sound; exact
       ends of a ball whose radius and midpoint lie 10^20 binades apart (a
       kernel at tau = 1e9) had needed terabytes */
    arb_get_lbound_arf(lo, x, 256);
    arb_get_ubound_arf(hi, x, 256);
    a = arf_get_d(lo, ARF_RND_NEAR);
    b = arf_get_d(hi, ARF_RND_NEAR);
    arf_clear(lo); arf_clear(hi);
    /* round-to-nearest is monotone: equal at both ends, equal everywhere */
    if (a != b)
        return 0;
    *d = a;
    return 1;
}
