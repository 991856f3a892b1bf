/* A point's inputs as table columns (docs/table-format.md, format 1): a
   fixed list of columns per quantity and kind of input, each a number that
   strtod, Python, numpy, gnuplot and a spreadsheet read, with the exact value
   beside it when the number is not a finite decimal.

   The numbers are written in one notation, scientific with the shortest
   mantissa (1e-1, 2e-7, 1.33352e-7; zero as 0, the limit as inf): a finite
   decimal exactly, anything else (2/3, pi/2, a derived alpha) correctly
   rounded to 17 significant digits. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "core/core.h"
#include "text/text.h"

static const char *cols_self[] = { "b", "h", "C", "beta", "EB", "betaB", "alpha_re", "alpha_im",
                                   "alphaB_re", "alphaB_im", NULL };
static const char *cols_planar[] = { "b", "h", "C", "beta", "EB", "betaB", NULL };
static const char *cols_pair[] = { "h", "C", "beta", "EB", "betaB", "alpha_re", "alpha_im",
                                   "alphaB_re", "alphaB_im", NULL };
static const char *cols_u[] = { "h", "C", "beta", "EB", "betaB", "alpha_re", "alpha_im",
                                "alphaB_re", "alphaB_im", "theta", "phase", NULL };
static const char *cols_time[] = { "b", "h", "C", "EB", "tau", NULL };
static const char *cols_phys_time[] = { "a", "b", "h", "C", "eta", "kS", "kB", "t", NULL };
static const char *cols_phys_msd[] = { "a", "b", "h", "C", "eta", "kS", "kB", "t", "T_K", NULL };
static const char *cols_phys_b[] = { "a", "b", "h", "C", "eta", "kS", "kB", "omega", "f", NULL };
static const char *cols_phys[] = { "a", "h", "C", "eta", "kS", "kB", "omega", "f", NULL };
static const char *cols_phys_u[] = { "a", "h", "C", "eta", "kS", "kB", "omega", "f", "theta", "phase", NULL };

const char **
text_input_columns(int quantity, int physical)
{
    if (CAPMOB_IS_TIME(quantity))           /* the model is the model column */
        return !physical ? cols_time : quantity == CAPMOB_SELF_MSD ? cols_phys_msd : cols_phys_time;
    switch (quantity)
    {
        case CAPMOB_SELF:
            return physical ? cols_phys_b : cols_self;
        case CAPMOB_PLANAR_SELF:
            return physical ? cols_phys_b : cols_planar;
        case CAPMOB_PAIR:
            return physical ? cols_phys : cols_pair;
        default:
            return physical ? cols_phys_u : cols_u;
    }
}

int
text_input_count(int quantity, int physical)
{
    const char **c = text_input_columns(quantity, physical);
    int n = 0;
    while (c[n] != NULL)
        n++;
    return n;
}

/* the exponent k >= 0 with q 10^k an integer, or -1 when q is not a
   finite decimal (its denominator has a prime factor other than 2 and 5) */
static slong
_decimal_places(const fmpq_t q)
{
    fmpz_t d, five;
    slong i, j;
    fmpz_init_set(d, fmpq_denref(q));
    fmpz_init_set_ui(five, 5);
    i = fmpz_val2(d);
    fmpz_tdiv_q_2exp(d, d, i);
    j = fmpz_remove(d, d, five);
    j = fmpz_is_one(d) ? FLINT_MAX(i, j) : -1;
    fmpz_clear(d); fmpz_clear(five);
    return j;
}

/* "D.DDDeE" from the digits of m > 0 (no sign) and the exponent of its last
   digit: value = m 10^e; trailing zeros of m are dropped */
static char *
_sci(const fmpz_t m, slong e, int negative)
{
    char *digits = fmpz_get_str(NULL, 10, m), *out;
    slong n = (slong) strlen(digits);
    while (n > 1 && digits[n - 1] == '0')
        digits[--n] = '\0', e++;
    out = flint_malloc(n + 32);
    if (n == 1)
        snprintf(out, n + 32, "%s%se%ld", negative ? "-" : "", digits, (long) e);
    else
        snprintf(out, n + 32, "%s%c.%se%ld", negative ? "-" : "", digits[0], digits + 1, (long) (e + n - 1));
    flint_free(digits);
    return out;
}

/* floor(|x| 10^-e + 1/2) at prec, 0 when not decided at this precision */
static int
_scaled_round(fmpz_t m, const arb_t x, slong e, slong prec)
{
    arb_t u, p;
    int ok;
    arb_init(u); arb_init(p);
    arb_ui_pow_ui(p, 10, (ulong) FLINT_ABS(e), prec);
    arb_abs(u, x);
    if (e >= 0)
        arb_div(u, u, p, prec);
    else
        arb_mul(u, u, p, prec);
    arb_set_d(p, 0.5);
    arb_add(u, u, p, prec);
    arb_floor(u, u, prec);
    ok = arb_get_unique_fmpz(m, u);
    arb_clear(u); arb_clear(p);
    return ok;
}

/* |x| != 0 correctly rounded to 17 significant digits, as m 10^e with
   10^16 <= m < 10^17; 0 when the ball x does not decide it */
static int
_round17(fmpz_t m, slong *e, const arb_t x, slong prec)
{
    fmpz_t lo, hi;
    int ok = 1, steps;
    fmpz_init(lo); fmpz_init(hi);
    fmpz_ui_pow_ui(lo, 10, 16);
    fmpz_ui_pow_ui(hi, 10, 17);
    /* floor(log10 |x|) from the exponent of the midpoint, off by at most one */
    *e = (slong) floor(0.30102999566398120 * (double) fmpz_get_si(ARF_EXPREF(arb_midref(x)))) - 17;
    for (steps = 0; ok && steps < 4; steps++)
    {
        if (!_scaled_round(m, x, *e, prec))
            ok = 0;
        else if (fmpz_cmp(m, hi) >= 0)
            (*e)++;
        else if (fmpz_cmp(m, lo) < 0)
            (*e)--;
        else
            break;
    }
    fmpz_clear(lo); fmpz_clear(hi);
    return ok && steps < 4;
}

/* the value x(prec) rounded to 17 digits, x recomputed at rising
   precision until decided (it is not a tie, _round17) */
static char *
_format_rounded(const fmpq_t q, int times_pi)
{
    fmpz_t m;
    slong e, prec;
    arb_t x;
    char *s = NULL;
    fmpz_init(m); arb_init(x);
    for (prec = 128; s == NULL; prec *= 2)
    {
        if (times_pi)
        {
            arb_const_pi(x, prec);
            arb_mul_fmpz(x, x, fmpq_numref(q), prec);
            arb_div_fmpz(x, x, fmpq_denref(q), prec);
        }
        else
            arb_set_fmpq(x, q, prec);
        if (_round17(m, &e, x, prec))
            s = _sci(m, e, fmpq_sgn(q) < 0);
    }
    fmpz_clear(m); arb_clear(x);
    return s;
}

char *
text_format_fmpq(const fmpq_t q, int *exact)
{
    slong k = _decimal_places(q);
    char *s;
    *exact = k >= 0;
    if (fmpq_is_zero(q))
    {
        s = flint_malloc(2);
        strcpy(s, "0");
    }
    else if (k >= 0)
    {
        fmpz_t m, p;
        fmpz_init(m); fmpz_init(p);
        fmpz_ui_pow_ui(p, 10, (ulong) k);
        fmpz_mul(m, fmpq_numref(q), p);
        fmpz_divexact(m, m, fmpq_denref(q));
        fmpz_abs(m, m);
        s = _sci(m, -k, fmpq_sgn(q) < 0);
        fmpz_clear(m); fmpz_clear(p);
    }
    else
        s = _format_rounded(q, 0);
    return s;
}

/* q pi, and its exact form "q*pi" */
static char *
_format_pi(const fmpq_t q, char **exact)
{
    char *r = fmpq_get_str(NULL, 10, q), *s;
    size_t l = strlen(r) + 10;
    *exact = flint_malloc(l);
    snprintf(*exact, l, fmpq_is_one(q) ? "[pi]" : "[%s*pi]", r);
    flint_free(r);
    if (fmpq_is_zero(q))
    {
        s = flint_malloc(2);
        strcpy(s, "0");
        return s;
    }
    return _format_rounded(q, 1);
}

/* "[p/q]": an exact form that is not a number is written in brackets, so
   that strtod, gnuplot, numpy and a spreadsheet read it as text, never as
   its leading digits (2 for 2/3) or as a date (docs/table-format.md) */
static char *
_bracketed(const fmpq_t q)
{
    char *r = fmpq_get_str(NULL, 10, q), *s;
    size_t l = strlen(r) + 3;
    s = flint_malloc(l);
    snprintf(s, l, "[%s]", r);
    flint_free(r);
    return s;
}

const char *
text_exact_unwrap(char *buf, size_t len, const char *cell)
{
    size_t l = strlen(cell);
    if (l < 2 || cell[0] != '[' || cell[l - 1] != ']' || l - 1 > len)
        return cell;
    memcpy(buf, cell + 1, l - 2);
    buf[l - 2] = '\0';
    return buf;
}

/* the value of one reduced or physical column of p (exact rational), or
   1 for an angle (q pi when *is_pi), 2 for "inf", 3 for "nan" (not given) */
static int
_column_value(fmpq_t q, int *is_pi, const capmob_point_t p, const char *c)
{
    *is_pi = 0;
    fmpq_zero(q);
    if (!strcmp(c, "b"))
        p->phys ? fmpq_mul(q, p->b, p->a) : fmpq_set(q, p->b);
    else if (!strcmp(c, "h"))
        p->phys ? fmpq_mul(q, p->h, p->a) : fmpq_set(q, p->h);
    else if (!strcmp(c, "C"))
        fmpq_set(q, p->C);
    else if (!strcmp(c, "beta"))
    {
        /* as given; with model = bending the shear is dropped but beta still
           sets alphaB with EB */
        if (p->has_beta || p->has_EB)
            fmpq_set(q, p->beta);
    }
    else if (!strcmp(c, "EB"))
    {
        if (p->has_EB)
            fmpq_set(q, p->EB);
    }
    else if (!strcmp(c, "betaB"))
    {
        if (p->has_betaB)
            fmpq_set(q, p->betaB);
    }
    else if (!strncmp(c, "alpha_", 6))
    {
        if (p->alpha_inf)
            return !strcmp(c, "alpha_re") ? 2 : 0;
        fmpq_set(q, c[6] == 'r' ? p->alpha_re : p->alpha_im);
    }
    else if (!strncmp(c, "alphaB_", 7))
    {
        if (p->alphaB_inf)
            return !strcmp(c, "alphaB_re") ? 2 : 0;
        fmpq_set(q, c[7] == 'r' ? p->alphaB_re : p->alphaB_im);
    }
    else if (!strcmp(c, "theta") || !strcmp(c, "phase"))
    {
        int has = c[0] == 't' ? p->has_theta : p->has_phase;
        if (!has)
            return 3;
        fmpq_set(q, c[0] == 't' ? p->theta : p->phase);
        *is_pi = c[0] == 't' ? p->theta_pi : p->phase_pi;
        return 1;
    }
    else if (!strcmp(c, "t"))
        fmpq_set(q, p->t);
    else if (!strcmp(c, "T_K"))
        fmpq_set(q, p->T_K);
    else if (!strcmp(c, "tau"))
    {
        if (p->tau_inf)
            return 2;
        fmpq_set(q, p->tau);
    }
    else if (!strcmp(c, "a"))
        fmpq_set(q, p->a);
    else if (!strcmp(c, "eta"))
        fmpq_set(q, p->eta);
    else if (!strcmp(c, "kS"))
        fmpq_set(q, p->kS);
    else if (!strcmp(c, "kB"))
        fmpq_set(q, p->kB);
    else if (!strcmp(c, "omega"))
    {
        if (!p->freq_is_f)
            fmpq_set(q, p->freq);
    }
    else if (!strcmp(c, "f"))
    {
        if (p->freq_is_f)
            fmpq_set(q, p->freq);
    }
    return 0;
}


void
text_input_values(char **val, char **exact, int *is_decimal, const capmob_point_t p, int quantity)
{
    const char **cols = text_input_columns(quantity, p->phys);
    fmpq_t q;
    int k;
    fmpq_init(q);
    for (k = 0; cols[k] != NULL; k++)
    {
        int is_pi, kind = _column_value(q, &is_pi, p, cols[k]);
        is_decimal[k] = 1;
        if (kind == 2 || kind == 3)
        {
            val[k] = _capmob_strdup(kind == 2 ? "inf" : "nan");
            exact[k] = _capmob_strdup(kind == 2 ? "inf" : "nan");
        }
        else if (is_pi && !fmpq_is_zero(q))
        {
            val[k] = _format_pi(q, exact + k);
            is_decimal[k] = 0;
        }
        else
        {
            val[k] = text_format_fmpq(q, is_decimal + k);
            if (is_decimal[k])
                exact[k] = _capmob_strdup(val[k]);
            else
                exact[k] = _bracketed(q);
        }
    }
    fmpq_clear(q);
}

const char *
text_point_model(const capmob_point_t p)
{
    static const char *models[3] = { "shear", "bending", "both" };
    int shear = p->alpha_inf || !fmpq_is_zero(p->alpha_re) || !fmpq_is_zero(p->alpha_im);
    int bending = p->alphaB_inf || !fmpq_is_zero(p->alphaB_re) || !fmpq_is_zero(p->alphaB_im);
    if (p->model >= 0)
        return models[p->model];            /* a time-domain point */
    return shear && bending ? "both" : shear ? "shear" : bending ? "bending" : "none";
}

void
text_point_apply_model(capmob_point_t p, const char *model)
{
    if (p->model >= 0)
    {
        /* a time-domain point: shear drops EB; bending keeps it when given
           (the shear time scale) and has its own time scale without it */
        if (!strcmp(model, "bending"))
            p->model = CAPMOB_MODEL_BENDING;          /* with EB: on the shear time scale */
        else if (!strcmp(model, "shear"))
            p->model = CAPMOB_MODEL_SHEAR, p->has_EB = 0, fmpq_zero(p->EB);
        return;
    }
    if (!strcmp(model, "bending"))
    {
        fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
        p->alpha_inf = 0;
        p->has_beta = 0;
    }
    else if (!strcmp(model, "shear"))
    {
        fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
        p->alphaB_inf = 0;
        p->has_EB = p->has_betaB = 0;
    }
}

/* is the exact form v zero (or, for nonzero, not "nan") */
static int
_is_zero(const char *v)
{
    fmpq_t q;
    char m[64];
    int z;
    if (!strcmp(v, "inf") || !strcmp(v, "nan"))
        return 0;
    fmpq_init(q);
    z = capmob_parse_rational(q, v, m, sizeof(m)) == 0 && fmpq_is_zero(q);
    fmpq_clear(q);
    return z;
}

/* adds key=v to kv, the text kept in buf */
static int
_add(text_kv_t *kv, char *buf, size_t size, const char *key, const char *v, const char *v2,
     char *msg, size_t len)
{
    if ((size_t) snprintf(buf, size, v2 ? "%s=%s,%s" : "%s=%s", key, v, v2) >= size)
        return snprintf(msg, len, "column '%s': value too long", key), -1;
    return text_kv_add(kv, buf, msg, len);
}

int
text_point_from_columns(capmob_point_t p, int quantity, int physical, char **exact, const char *model,
                        char *msg, size_t len)
{
    const char **cols = text_input_columns(quantity, physical);
    char buf[TEXT_MAX_KEYS][400], unwrapped[32][400];
    const char *v[32];
    text_kv_t kv;
    int k, n = 0, nk;
    memset(&kv, 0, sizeof(kv));
    for (nk = 0; cols[nk] != NULL; nk++)
        v[nk] = text_exact_unwrap(unwrapped[nk], sizeof(unwrapped[0]), exact[nk]);
    if (CAPMOB_IS_TIME(quantity) && physical)
    {
        /* every column as it stands; a zero kS or kB is no such part */
        for (k = 0; k < nk; k++)
            if (_add(&kv, buf[n++], sizeof(buf[0]), cols[k], v[k], NULL, msg, len) != 0)
                return -1;
        return text_point_from_kv(p, &kv, quantity, msg, len);
    }
    if (CAPMOB_IS_TIME(quantity))
    {
        /* b, h, C, tau as they stand; EB when not 0; bending from the model */
        for (k = 0; k < nk; k++)
            if (strcmp(cols[k], "EB") || !_is_zero(v[k]))
                if (_add(&kv, buf[n++], sizeof(buf[0]), cols[k], v[k], NULL, msg, len) != 0)
                    return -1;
        if (!strcmp(model, "bending") && _add(&kv, buf[n++], sizeof(buf[0]), "model", "bending", NULL, msg, len) != 0)
            return -1;
        return text_point_from_kv(p, &kv, quantity, msg, len);
    }
    for (k = 0; k < nk; k++)
    {
        const char *c = cols[k];
        int skip = !strcmp(v[k], "nan")
            || (_is_zero(v[k]) && (!strcmp(c, "beta") || !strcmp(c, "EB") || !strcmp(c, "betaB")
                                   || !strcmp(c, "omega") || !strcmp(c, "f")));
        if (skip || !strcmp(c, "alpha_im") || !strcmp(c, "alphaB_im"))
            continue;
        if (!strcmp(c, "alpha_re") || !strcmp(c, "alphaB_re"))
        {
            /* the parameter itself only when no reduced key set it */
            int bend = c[5] == 'B', given_reduced = 0, j;
            for (j = 0; j < nk; j++)
                if ((!bend && !strcmp(cols[j], "beta")) || (bend && (!strcmp(cols[j], "EB") || !strcmp(cols[j], "betaB"))))
                    given_reduced |= !_is_zero(v[j]);
            if (given_reduced || (_is_zero(v[k]) && _is_zero(v[k + 1])))
                continue;
            if (_add(&kv, buf[n++], sizeof(buf[0]), bend ? "alphaB" : "alpha", v[k],
                     strcmp(v[k], "inf") ? v[k + 1] : NULL, msg, len) != 0)
                return -1;
            continue;
        }
        if (_add(&kv, buf[n++], sizeof(buf[0]), c, v[k], NULL, msg, len) != 0)
            return -1;
    }
    if (!physical && text_kv_get(&kv, "alpha") == NULL && text_kv_get(&kv, "beta") == NULL
        && text_kv_get(&kv, "alphaB") == NULL && text_kv_get(&kv, "betaB") == NULL
        && _add(&kv, buf[n++], sizeof(buf[0]), "alpha", "0", NULL, msg, len) != 0)
        return -1;                            /* no membrane at all (alpha = 0: the drop limit) */
    if (text_point_from_kv(p, &kv, quantity, msg, len) != 0)
        return -1;
    text_point_apply_model(p, model);
    return 0;
}
