/* Exact decimal and rational inputs.

   "0.1" is 1/10, not the double nearest to it: certification refers to the
   exact value written.  Accepted: [+-]digits[.digits][(e|E)[+-]digits],
   [+-].digits..., and [+-]integer/integer. */

#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include "core/core.h"

#define MAX_EXPONENT 1000000

static int
_fail(char *msg, size_t len, const char *s, const char *why)
{
    snprintf(msg, len, "'%s' %s", s, why);
    return -1;
}

/* parse [+-]?digits into fmpz; returns chars consumed, 0 on failure */
static size_t
_parse_integer(fmpz_t z, const char *s)
{
    size_t i = 0, start;
    char *buf;
    int neg = 0;
    if (s[i] == '+' || s[i] == '-')
        neg = (s[i++] == '-');
    start = i;
    while (isdigit((unsigned char) s[i]))
        i++;
    if (i == start)
        return 0;
    buf = flint_malloc(i - start + 1);
    memcpy(buf, s + start, i - start);
    buf[i - start] = '\0';
    fmpz_set_str(z, buf, 10);
    flint_free(buf);
    if (neg)
        fmpz_neg(z, z);
    return i;
}

int
capmob_parse_rational(fmpq_t res, const char *s, char *msg, size_t msglen)
{
    const char *slash, *p;
    size_t i = 0, nint = 0, nfrac = 0;
    fmpz_t num, den, t;
    long ex = 0;
    int neg = 0, ok = 0;

    if (s == NULL || *s == '\0')
        return _fail(msg, msglen, "", "is empty: a number is needed");
    {
        const char *q = s + (s[0] == '+' || s[0] == '-');
        if (!strcasecmp(q, "nan"))
            return _fail(msg, msglen, s, "is NaN: a number is needed");
        if (!strcasecmp(q, "inf") || !strcasecmp(q, "infinity"))
            return _fail(msg, msglen, s, "is infinite: a finite value is needed here");
    }

    fmpz_init(num); fmpz_init(den); fmpz_init(t);
    slash = strchr(s, '/');
    if (slash != NULL)
    {
        size_t k = _parse_integer(num, s);
        if (k == 0 || s + k != slash)
            goto bad;
        k = _parse_integer(den, slash + 1);
        if (k == 0 || slash[1] == '+' || slash[1] == '-' || slash[1 + k] != '\0')
            goto bad;
        if (fmpz_is_zero(den))
        {
            _fail(msg, msglen, s, "divides by zero");
            goto out;
        }
        fmpq_set_fmpz_frac(res, num, den);
        ok = 1;
        goto out;
    }

    p = s;
    if (p[i] == '+' || p[i] == '-')
        neg = (p[i++] == '-');
    fmpz_zero(num);
    while (isdigit((unsigned char) p[i]))
    {
        fmpz_mul_ui(num, num, 10);
        fmpz_add_ui(num, num, p[i] - '0');
        i++, nint++;
    }
    if (p[i] == '.')
    {
        i++;
        while (isdigit((unsigned char) p[i]))
        {
            fmpz_mul_ui(num, num, 10);
            fmpz_add_ui(num, num, p[i] - '0');
            i++, nfrac++;
        }
    }
    if (nint + nfrac == 0)
        goto bad;
    if (p[i] == 'e' || p[i] == 'E')
    {
        size_t k = _parse_integer(t, p + i + 1);
        if (k == 0)
            goto bad;
        if (!fmpz_fits_si(t) || fmpz_get_si(t) > MAX_EXPONENT || fmpz_get_si(t) < -MAX_EXPONENT)
        {
            _fail(msg, msglen, s, "has an exponent out of range");
            goto out;
        }
        ex = fmpz_get_si(t);
        i += 1 + k;
    }
    if (p[i] != '\0')
        goto bad;
    ex -= (long) nfrac;
    fmpz_one(den);
    if (ex >= 0)
    {
        fmpz_ui_pow_ui(t, 10, ex);
        fmpz_mul(num, num, t);
    }
    else
        fmpz_ui_pow_ui(den, 10, -ex);
    if (neg)
        fmpz_neg(num, num);
    fmpq_set_fmpz_frac(res, num, den);
    ok = 1;
    goto out;

bad:
    _fail(msg, msglen, s, "is not a number (expected a decimal such as 0.25 or 1e-3, or a rational such as 2/3)");
out:
    fmpz_clear(num); fmpz_clear(den); fmpz_clear(t);
    return ok ? 0 : -1;
}
