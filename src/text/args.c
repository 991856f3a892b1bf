/* key=value arguments of the command line, turned into an exact point.

   The rules of docs/definitions.md: beta alone -> shear only; beta + EB -> both;
   betaB alone -> bending only; alpha / alphaB as given.  A quantity given
   twice (alpha with beta, alphaB with EB or betaB, ...) is an error, and so
   is a key the quantity does not use. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "text/args.h"

static const char *known_keys[] = {
    "b", "h", "C", "alpha", "beta", "alphaB", "EB", "betaB", "theta", "phase",
    "a", "eta", "kS", "kB", "omega", "f", "tau", "model", "t", "T_K", NULL
};

static const char *physical_keys[] = { "a", "eta", "kS", "kB", "omega", "f", "t", "T_K", NULL };

int
text_kv_is_physical(const text_kv_t *kv)
{
    int i;
    for (i = 0; physical_keys[i] != NULL; i++)
        if (text_kv_get(kv, physical_keys[i]) != NULL)
            return 1;
    return 0;
}

/* the keys each quantity uses (docs/definitions.md: any other key is an error) */
int
text_key_used(int quantity, const char *key)
{
    int membrane = !strcmp(key, "alpha") || !strcmp(key, "beta") || !strcmp(key, "alphaB")
        || !strcmp(key, "EB") || !strcmp(key, "betaB");
    int i;
    if (CAPMOB_IS_TIME(quantity))
        return !strcmp(key, "b") || !strcmp(key, "h") || !strcmp(key, "C") || !strcmp(key, "EB")
            || !strcmp(key, "model") || !strcmp(key, "tau")
            || !strcmp(key, "a") || !strcmp(key, "eta") || !strcmp(key, "kS") || !strcmp(key, "kB")
            || !strcmp(key, "t") || (!strcmp(key, "T_K") && quantity == CAPMOB_SELF_MSD);
    for (i = 0; physical_keys[i] != NULL; i++)
        if (!strcmp(key, physical_keys[i]))
            return 1;                         /* the physical membrane and scales */
    if (!strcmp(key, "h") || !strcmp(key, "C"))
        return 1;
    switch (quantity)
    {
        case CAPMOB_SELF:
            return membrane || !strcmp(key, "b");
        case CAPMOB_PAIR:
            return membrane;
        case CAPMOB_UR: case CAPMOB_UTHETA:
            return membrane || !strcmp(key, "theta") || !strcmp(key, "phase");
        case CAPMOB_PLANAR_SELF:
            return !strcmp(key, "b") || !strcmp(key, "beta") || !strcmp(key, "EB")
                || !strcmp(key, "betaB");
    }
    return 0;
}

/* the edit distance of a and b (insertions, deletions, substitutions and
   swaps of neighbours), capped at 3: enough to suggest a near miss */
static int
_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b), i, j;
    int d[34][34];
    if (la > 32 || lb > 32)
        return 3;
    for (i = 0; i <= la; i++)
        d[i][0] = (int) i;
    for (j = 0; j <= lb; j++)
        d[0][j] = (int) j;
    for (i = 1; i <= la; i++)
        for (j = 1; j <= lb; j++)
        {
            int c = a[i - 1] != b[j - 1], v = d[i - 1][j - 1] + c;
            v = FLINT_MIN(v, d[i - 1][j] + 1);
            v = FLINT_MIN(v, d[i][j - 1] + 1);
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                v = FLINT_MIN(v, d[i - 2][j - 2] + 1);
            d[i][j] = v;
        }
    return FLINT_MIN(d[la][lb], 3);
}

const char *
text_suggest(const char *word, const char *const *candidates)
{
    const char *best = NULL;
    int k, bd = 3;
    for (k = 0; candidates[k] != NULL; k++)
    {
        int dk = _distance(word, candidates[k]);
        if (dk < bd || (dk == bd && best == NULL && dk < 3))
            bd = dk, best = candidates[k];
    }
    return bd <= 2 ? best : NULL;
}

int
text_key_is_known(const char *key)
{
    int i;
    for (i = 0; known_keys[i] != NULL; i++)
        if (!strcmp(key, known_keys[i]))
            return 1;
    return 0;
}

int
text_kv_add(text_kv_t *kv, const char *arg, char *msg, size_t len)
{
    const char *eq = strchr(arg, '=');
    size_t klen;
    int i;
    if (eq == NULL || eq == arg)
    {
        snprintf(msg, len, "argument '%s' is not of the form key=value", arg);
        return -1;
    }
    klen = eq - arg;
    if (klen >= sizeof(kv->key[0]))
    {
        snprintf(msg, len, "argument '%s': key too long", arg);
        return -1;
    }
    if (kv->n >= TEXT_MAX_KEYS)
    {
        snprintf(msg, len, "too many key=value arguments");
        return -1;
    }
    memcpy(kv->key[kv->n], arg, klen);
    kv->key[kv->n][klen] = '\0';
    if (!text_key_is_known(kv->key[kv->n]))
    {
        const char *near = text_suggest(kv->key[kv->n], known_keys);
        char hint[64] = "";
        if (near != NULL)
            snprintf(hint, sizeof(hint), "did you mean '%s'? ", near);
        snprintf(msg, len, "unknown key '%s' (%sknown: b, h, C, alpha, beta, alphaB, EB, betaB, theta, phase; "
                 "physical: a, eta, kS, kB, omega, f; time domain: tau, model; physical t, T_K)",
                 kv->key[kv->n], hint);
        return -1;
    }
    for (i = 0; i < kv->n; i++)
        if (!strcmp(kv->key[i], kv->key[kv->n]))
        {
            snprintf(msg, len, "key '%s' is given twice", kv->key[i]);
            return -1;
        }
    kv->val[kv->n] = eq + 1;
    kv->n++;
    return 0;
}

const char *
text_kv_get(const text_kv_t *kv, const char *key)
{
    int i;
    for (i = 0; i < kv->n; i++)
        if (!strcmp(kv->key[i], key))
            return kv->val[i];
    return NULL;
}

static int
_rational(fmpq_t q, const text_kv_t *kv, const char *key, char *msg, size_t len)
{
    char m[200];
    if (capmob_parse_rational(q, text_kv_get(kv, key), m, sizeof(m)) != 0)
    {
        snprintf(msg, len, "key '%s': %s", key, m);
        return -1;
    }
    return 0;
}

/* complex: "re", "re,im", or "inf" */
static int
_complex(fmpq_t re, fmpq_t im, int *inf, const char *key, const char *val, char *msg, size_t len)
{
    char m[200], buf[256];
    const char *comma;
    *inf = 0;
    if (!strcasecmp(val, "inf") || !strcasecmp(val, "infinity") || !strcasecmp(val, "+inf"))
    {
        *inf = 1;
        fmpq_zero(re); fmpq_zero(im);
        return 0;
    }
    comma = strchr(val, ',');
    if (comma == NULL)
    {
        fmpq_zero(im);
        if (capmob_parse_rational(re, val, m, sizeof(m)) != 0)
            goto bad;
        return 0;
    }
    if ((size_t) (comma - val) >= sizeof(buf))
    {
        snprintf(msg, len, "key '%s': value too long", key);
        return -1;
    }
    memcpy(buf, val, comma - val);
    buf[comma - val] = '\0';
    if (capmob_parse_rational(re, buf, m, sizeof(m)) != 0
        || capmob_parse_rational(im, comma + 1, m, sizeof(m)) != 0)
        goto bad;
    return 0;
bad:
    snprintf(msg, len, "key '%s': %s (a complex value is written re,im; the limit is inf)", key, m);
    return -1;
}

/* an angle: a rational or decimal, or a multiple of pi written
   pi, -pi, pi/2, 3pi/4, 3*pi/4, 0.5pi, 2/3*pi */
int
text_parse_angle(fmpq_t q, int *is_pi, const char *v, char *msg, size_t len)
{
    const char *pi = strstr(v, "pi");
    char pre[128], m[200];
    fmpq_t d;
    int ret = 0;
    *is_pi = 0;
    if (pi == NULL)
        return capmob_parse_rational(q, v, msg, len) == 0 ? 0 : -1;
    if ((size_t) (pi - v) >= sizeof(pre))
        return snprintf(msg, len, "value too long"), -1;
    memcpy(pre, v, pi - v);
    pre[pi - v] = '\0';
    if (pi > v && pre[pi - v - 1] == '*')
        pre[pi - v - 1] = '\0';
    fmpq_init(d);
    if (pre[0] == '\0' || !strcmp(pre, "+"))
        fmpq_one(q);
    else if (!strcmp(pre, "-"))
        fmpq_set_si(q, -1, 1);
    else if (capmob_parse_rational(q, pre, m, sizeof(m)) != 0)
        ret = -1;
    if (ret == 0 && pi[2] != '\0')
    {
        if (pi[2] != '/' || capmob_parse_rational(d, pi + 3, m, sizeof(m)) != 0 || fmpq_is_zero(d))
            ret = -1;
        else
            fmpq_div(q, q, d);
    }
    if (ret != 0)
        snprintf(msg, len, "'%s' is not an angle (a number, or a multiple of pi such as pi/2 or 3*pi/4)", v);
    *is_pi = 1;
    fmpq_clear(d);
    return ret;
}

static int
_angle(fmpq_t q, int *is_pi, const text_kv_t *kv, const char *key, char *msg, size_t len)
{
    char m[300];
    if (text_parse_angle(q, is_pi, text_kv_get(kv, key), m, sizeof(m)) != 0)
        return snprintf(msg, len, "key '%s': %s", key, m), -1;
    return 0;
}

/* theta and phase, when given */
static int
_angles(capmob_point_t p, const text_kv_t *kv, char *msg, size_t len)
{
    if (text_kv_get(kv, "theta") != NULL)
    {
        if (_angle(p->theta, &p->theta_pi, kv, "theta", msg, len))
            return -1;
        p->has_theta = 1;
    }
    if (text_kv_get(kv, "phase") != NULL)
    {
        if (_angle(p->phase, &p->phase_pi, kv, "phase", msg, len))
            return -1;
        p->has_phase = 1;
    }
    return 0;
}

/* a value that must be > 0 (strict) or >= 0 */
static int
_positive(fmpq_t q, const text_kv_t *kv, const char *key, int strict, const char *what,
          char *msg, size_t len)
{
    if (_rational(q, kv, key, msg, len))
        return -1;
    if (fmpq_sgn(q) < 0 || (strict && fmpq_is_zero(q)))
    {
        snprintf(msg, len, "key '%s': %s must be %s", key, what, strict ? "> 0" : ">= 0");
        return -1;
    }
    return 0;
}

/* physical inputs: a, b, h in m, eta in Pa s, kS in N/m, kB in J, omega in
   rad/s or f in Hz (docs/physical-units.md) */
static int
_physical(capmob_point_t p, const text_kv_t *kv, int quantity, int uses_b, char *msg, size_t len)
{
    static const char *reduced[] = { "alpha", "beta", "alphaB", "EB", "betaB", NULL };
    fmpq_t a, b, h, eta, kS, kB, w;
    int i, ret = -1, is_f = text_kv_get(kv, "f") != NULL;
    fmpq_init(a); fmpq_init(b); fmpq_init(h); fmpq_init(eta); fmpq_init(kS); fmpq_init(kB); fmpq_init(w);
    for (i = 0; reduced[i] != NULL; i++)
        if (text_kv_get(kv, reduced[i]) != NULL)
        {
            snprintf(msg, len, "key '%s' is a reduced input; with physical keys (a, eta, kS, kB, omega/f) "
                     "give the membrane as kS and kB", reduced[i]);
            goto out;
        }
    if (text_kv_get(kv, "a") == NULL || text_kv_get(kv, "eta") == NULL)
    {
        snprintf(msg, len, "missing key '%s': physical inputs need a (m), eta (Pa s), omega (rad/s) or f (Hz), "
                 "kS (N/m) and/or kB (J)", text_kv_get(kv, "a") == NULL ? "a" : "eta");
        goto out;
    }
    if (is_f && text_kv_get(kv, "omega") != NULL)
    {
        snprintf(msg, len, "keys 'omega' and 'f' both give the frequency: give one");
        goto out;
    }
    if (!is_f && text_kv_get(kv, "omega") == NULL)
    {
        snprintf(msg, len, "missing key 'omega' (rad/s) or 'f' (Hz)");
        goto out;
    }
    if (text_kv_get(kv, "kS") == NULL && text_kv_get(kv, "kB") == NULL)
    {
        snprintf(msg, len, "missing key: the membrane needs 'kS' (N/m) and/or 'kB' (J)");
        goto out;
    }
    if (_positive(a, kv, "a", 1, "the capsule radius", msg, len)
        || _positive(h, kv, "h", 1, "the distance to the membrane", msg, len)
        || _positive(eta, kv, "eta", 1, "the viscosity", msg, len)
        || _positive(w, kv, is_f ? "f" : "omega", 1, "the frequency", msg, len)
        || (text_kv_get(kv, "kS") && _positive(kS, kv, "kS", 0, "the shear modulus", msg, len))
        || (text_kv_get(kv, "kB") && _positive(kB, kv, "kB", 0, "the bending modulus", msg, len)))
        goto out;
    if (uses_b && _positive(b, kv, "b", 1, "the particle radius", msg, len))
        goto out;
    if (!uses_b)
        fmpq_zero(b);
    if (text_kv_get(kv, "C") != NULL && _rational(p->C, kv, "C", msg, len))
        goto out;
    capmob_point_set_physical(p, a, b, h, eta, kS, kB, w, is_f);
    if (_angles(p, kv, msg, len))
        goto out;
    if (capmob_point_check(p, quantity, msg, len) != CAPMOB_OK)
        goto out;
    ret = 0;
out:
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(h); fmpq_clear(eta); fmpq_clear(kS); fmpq_clear(kB); fmpq_clear(w);
    return ret;
}

/* physical inputs of a time-domain quantity: a, b, h in m, eta in Pa s, kS
   in N/m and/or kB in J, t in s, T_K in K for self-msd (docs/physical-units.md) */
static int
_time_physical(capmob_point_t p, const text_kv_t *kv, int quantity, char *msg, size_t len)
{
    static const char *need[] = { "a", "b", "h", "eta", "t", NULL };
    fmpq_t a, b, h, C, eta, kS, kB, t, T;
    int i, ret = -1;
    fmpq_init(a); fmpq_init(b); fmpq_init(h); fmpq_init(C); fmpq_init(eta);
    fmpq_init(kS); fmpq_init(kB); fmpq_init(t); fmpq_init(T);
    fmpq_one(C);
    for (i = 0; i < kv->n; i++)
        if (!strcmp(kv->key[i], "tau") || !strcmp(kv->key[i], "EB") || !strcmp(kv->key[i], "model"))
        {
            snprintf(msg, len, "key '%s' is a reduced input; with physical keys (a, eta, kS, kB, t) the "
                     "membrane is kS and kB, and the time t", kv->key[i]);
            goto out;
        }
    for (i = 0; need[i] != NULL; i++)
        if (text_kv_get(kv, need[i]) == NULL)
        {
            snprintf(msg, len, "missing key '%s': physical inputs in time need a, b, h (m), eta (Pa s), t (s), "
                     "kS (N/m) and/or kB (J)%s", need[i], quantity == CAPMOB_SELF_MSD ? ", T_K (K)" : "");
            goto out;
        }
    if (quantity == CAPMOB_SELF_MSD && text_kv_get(kv, "T_K") == NULL)
    {
        snprintf(msg, len, "missing key 'T_K': the MSD in m^2 needs the temperature in K");
        goto out;
    }
    if (_positive(a, kv, "a", 1, "the capsule radius", msg, len)
        || _positive(b, kv, "b", 1, "the particle radius", msg, len)
        || _positive(h, kv, "h", 1, "the distance to the membrane", msg, len)
        || _positive(eta, kv, "eta", 1, "the viscosity", msg, len)
        || _positive(t, kv, "t", 0, "the time", msg, len)
        || (text_kv_get(kv, "kS") && _positive(kS, kv, "kS", 0, "the shear modulus", msg, len))
        || (text_kv_get(kv, "kB") && _positive(kB, kv, "kB", 0, "the bending modulus", msg, len))
        || (text_kv_get(kv, "C") && _positive(C, kv, "C", 0, "the Skalak ratio", msg, len))
        || (text_kv_get(kv, "T_K") && _positive(T, kv, "T_K", 1, "the temperature", msg, len)))
        goto out;
    if (fmpq_is_zero(kS) && fmpq_is_zero(kB))
    {
        snprintf(msg, len, "missing key: the membrane needs 'kS' (N/m) and/or 'kB' (J) > 0");
        goto out;
    }
    capmob_point_set_physical_time(p, a, b, h, C, eta, kS, kB, t, text_kv_get(kv, "T_K") ? T : NULL);
    ret = capmob_point_check(p, quantity, msg, len) == CAPMOB_OK ? 0 : -1;
out:
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(h); fmpq_clear(C); fmpq_clear(eta);
    fmpq_clear(kS); fmpq_clear(kB); fmpq_clear(t); fmpq_clear(T);
    return ret;
}

/* a time-domain quantity's point (text_time_point_from_kv) into p */
static int
_time_point_from_kv(capmob_point_t p, const text_kv_t *kv, int quantity, const char *name, char *msg, size_t len)
{
    capmob_time_point_t t;
    int r, i;
    for (i = 0; i < kv->n; i++)
        if (!text_key_used(quantity, kv->key[i]))
            return snprintf(msg, len, "key '%s' is not used by %s (its keys: b, h, C, EB, model, tau; physical: "
                            "a, b, h, C, eta, kS, kB, t%s; docs/time-domain.md)", kv->key[i], name,
                            quantity == CAPMOB_SELF_MSD ? ", T_K" : ""), -1;
    if (text_kv_is_physical(kv))
        return _time_physical(p, kv, quantity, msg, len);
    capmob_time_point_init(t);
    r = text_time_point_from_kv(t, kv, name, msg, len);
    if (r == 0)
    {
        fmpq_set(p->b, t->b);
        fmpq_set(p->h, t->h);
        fmpq_set(p->C, t->C);
        fmpq_set(p->EB, t->EB);
        fmpq_set(p->tau, t->tau);
        p->has_EB = !fmpq_is_zero(t->EB);
        p->has_tau = 1;
        p->tau_inf = t->tau_inf;
        p->model = t->model;
    }
    capmob_time_point_clear(t);
    return r;
}

int
text_point_from_kv(capmob_point_t p, const text_kv_t *kv, int quantity, char *msg, size_t len)
{
    fmpq_t beta, EB, betaB;
    int ret = -1, i, uses_b = (quantity == CAPMOB_SELF || quantity == CAPMOB_PLANAR_SELF);
    const char *qname = capmob_quantity_name(quantity);
    int has_alpha = text_kv_get(kv, "alpha") != NULL, has_beta = text_kv_get(kv, "beta") != NULL;
    int has_alphaB = text_kv_get(kv, "alphaB") != NULL, has_EB = text_kv_get(kv, "EB") != NULL;
    int has_betaB = text_kv_get(kv, "betaB") != NULL;

    if (CAPMOB_IS_TIME(quantity))
        return _time_point_from_kv(p, kv, quantity, qname, msg, len);
    fmpq_init(beta); fmpq_init(EB); fmpq_init(betaB);

    for (i = 0; i < kv->n; i++)
        if (!text_key_used(quantity, kv->key[i]))
        {
            snprintf(msg, len, "key '%s' is not used by quantity '%s'", kv->key[i], qname);
            goto out;
        }
    if (uses_b && text_kv_get(kv, "b") == NULL)
    {
        snprintf(msg, len, "missing key 'b'");
        goto out;
    }
    if (text_kv_get(kv, "h") == NULL)
    {
        snprintf(msg, len, "missing key 'h'");
        goto out;
    }
    if ((quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA) && text_kv_get(kv, "theta") == NULL)
    {
        snprintf(msg, len, "missing key 'theta' (the polar angle, 0 <= theta <= pi)");
        goto out;
    }
    if (text_kv_is_physical(kv))
    {
        ret = _physical(p, kv, quantity, uses_b, msg, len);
        goto out;
    }
    if (has_alpha && has_beta)
    {
        snprintf(msg, len, "keys 'alpha' and 'beta' both give the shear parameter: give one");
        goto out;
    }
    if (has_alphaB + has_EB + has_betaB > 1)
    {
        snprintf(msg, len, "keys '%s' and '%s' both give the bending parameter: give one",
                 has_alphaB ? "alphaB" : "EB", has_betaB ? "betaB" : "EB");
        goto out;
    }
    if (has_EB && !has_beta)
    {
        snprintf(msg, len, "key 'EB' needs 'beta' (EB = kappaB/(kappaS h^2) sets alphaB through beta)");
        goto out;
    }
    if (!has_alpha && !has_beta && !has_alphaB && !has_betaB)
    {
        snprintf(msg, len, quantity == CAPMOB_PLANAR_SELF
                 ? "missing key: the membrane needs 'beta' and/or 'betaB'"
                 : "missing key: the membrane needs one of 'beta', 'alpha', 'betaB', 'alphaB'");
        goto out;
    }

    if (uses_b && _rational(p->b, kv, "b", msg, len))
        goto out;
    if (_rational(p->h, kv, "h", msg, len))
        goto out;
    if (text_kv_get(kv, "C") != NULL && _rational(p->C, kv, "C", msg, len))
        goto out;
    if (_angles(p, kv, msg, len))
        goto out;
    if (capmob_point_check(p, quantity, msg, len) != CAPMOB_OK)
        goto out;

    if (has_beta)
    {
        if (_rational(beta, kv, "beta", msg, len))
            goto out;
        if (fmpq_sgn(beta) <= 0)
        {
            snprintf(msg, len, "key 'beta': the reduced frequency must be > 0");
            goto out;
        }
        capmob_point_set_beta(p, beta);
    }
    if (has_alpha && _complex(p->alpha_re, p->alpha_im, &p->alpha_inf, "alpha",
                              text_kv_get(kv, "alpha"), msg, len))
        goto out;
    if (has_EB)
    {
        if (_rational(EB, kv, "EB", msg, len))
            goto out;
        if (fmpq_sgn(EB) < 0)
        {
            snprintf(msg, len, "key 'EB': the reduced bending modulus must be >= 0");
            goto out;
        }
        capmob_point_set_beta_EB(p, beta, EB);
    }
    if (has_betaB)
    {
        if (_rational(betaB, kv, "betaB", msg, len))
            goto out;
        if (fmpq_sgn(betaB) <= 0)
        {
            snprintf(msg, len, "key 'betaB': the reduced bending frequency must be > 0");
            goto out;
        }
        capmob_point_set_betaB(p, betaB);
    }
    if (has_alphaB && _complex(p->alphaB_re, p->alphaB_im, &p->alphaB_inf, "alphaB",
                               text_kv_get(kv, "alphaB"), msg, len))
        goto out;
    if (capmob_point_check(p, quantity, msg, len) != CAPMOB_OK)
        goto out;
    ret = 0;
out:
    fmpq_clear(beta); fmpq_clear(EB); fmpq_clear(betaB);
    return ret;
}

/* digits to print for a relative tolerance q in (0, 1): ceil(-log10 q), from
   a ball (a double underflows below 1e-308 and its -log10 then overflows the
   cast); at most 10^6, the digits limit's order */
static slong
_digits_for(const fmpq_t q)
{
    arb_t t;
    slong d;
    arb_init(t);
    arb_set_fmpq(t, q, 64);
    arb_log_base_ui(t, t, 10, 64);
    arb_neg(t, t);
    d = arf_cmpabs_2exp_si(arb_midref(t), 20) < 0
        ? (slong) ceil(arf_get_d(arb_midref(t), ARF_RND_NEAR) - 1e-9) : 1000000;
    arb_clear(t);
    return FLINT_MAX(1, d);
}

int
text_opts_set(text_opts_t *o, const char *a, const char *v, char *msg, size_t len)
{
    char m[200];
    fmpq_t q;
    int ret = 0;

    fmpq_init(q);
    if (!strcmp(a, "--digits"))
    {
        char *end;
        long d = strtol(v, &end, 10);
        if (*v == '\0' || *end != '\0' || d < 1 || d > 10000)
        {
            snprintf(msg, len, "option '--digits': '%s' is not a whole number of digits from 1 to 10000", v);
            ret = -1;
        }
        else
            capmob_tol_set_digits(o->tol, d), o->digits = d;
    }
    else if (!strcmp(a, "--rel-tol") || !strcmp(a, "--abs-tol"))
    {
        if (capmob_parse_rational(q, v, m, sizeof(m)) != 0)
        {
            snprintf(msg, len, "option '%s': %s", a, m);
            ret = -1;
        }
        else if (fmpq_sgn(q) < 0 || (a[2] == 'r' && (fmpq_sgn(q) <= 0 || fmpq_cmp_ui(q, 1) >= 0)))
        {
            snprintf(msg, len, "option '%s': '%s' must be %s", a, v,
                     a[2] == 'r' ? "> 0 and < 1" : ">= 0");
            ret = -1;
        }
        else if (a[2] == 'r')
        {
            fmpq_set(o->tol->rel_tol, q);
            /* digits to print: enough for the tolerance */
            o->digits = _digits_for(q);
        }
        else
            fmpq_set(o->tol->abs_tol, q);
    }
    else if (!strcmp(a, "--engine"))
    {
        int e = capmob_engine_from_name(v);
        if (e >= 0)
            o->engine = e;
        else
        {
            snprintf(msg, len, "option '--engine': unknown engine '%s' (arb, mpfr, double)", v);
            ret = -1;
        }
    }
    else if (!strcmp(a, "--method"))
    {
        if (!strcmp(v, "auto"))
            o->tol->method = CAPMOB_METHOD_AUTO;
        else if (!strcmp(v, "direct"))
            o->tol->method = CAPMOB_METHOD_DIRECT;
        else if (!strcmp(v, "fraction"))
            o->tol->method = CAPMOB_METHOD_FRACTION;
        else
        {
            snprintf(msg, len, "option '--method': unknown method '%s' (auto, direct, fraction)", v);
            ret = -1;
        }
    }
    else if (!strcmp(a, "--max-terms"))
    {
        char *end;
        long long t = strtoll(v, &end, 10);
        if (*v == '\0' || *end != '\0' || t < 1 || t > CAPMOB_MAX_TERMS_LIMIT)
        {
            snprintf(msg, len, "option '--max-terms': '%s' is not a whole number from 1 to %ld "
                     "(the largest n whose terms are proved, docs/soundness.md)", v,
                     (long) CAPMOB_MAX_TERMS_LIMIT);
            ret = -1;
        }
        else
            o->tol->max_terms = t;
    }
    else
    {
        snprintf(msg, len, "unknown option '%s'", a);
        ret = -1;
    }
    fmpq_clear(q);
    if (ret == 0 && strcmp(a, "--engine") && strcmp(a, "--max-terms") && strcmp(a, "--method"))
        o->tol_given = 1;
    return ret;
}

static const char *const value_options[] = {
    "--digits", "--rel-tol", "--abs-tol", "--engine", "--method", "--max-terms", NULL
};

int
text_opts_parse_argv(text_opts_t *o, int argc, char **argv, int *i, char *msg, size_t len)
{
    const char *a = argv[*i], *eq, *v;
    char name[64];
    int k, known = 0;
    if (strncmp(a, "--", 2) != 0)
        return 1;                             /* not an option */
    /* --opt value and --opt=value (GNU) */
    eq = strchr(a, '=');
    snprintf(name, sizeof(name), "%.*s", (int) (eq ? (size_t) (eq - a) : strlen(a)), a);
    for (k = 0; value_options[k] != NULL; k++)
        known |= !strcmp(name, value_options[k]);
    if (!known)
    {
        const char *near = text_suggest(name, value_options);
        if (near != NULL)
            snprintf(msg, len, "unknown option '%s': did you mean '%s'?", name, near);
        else
            snprintf(msg, len, "unknown option '%s'", name);
        return -1;
    }
    if (eq == NULL && *i + 1 >= argc)
    {
        snprintf(msg, len, "option '%s' needs a value", name);
        return -1;
    }
    v = eq ? eq + 1 : argv[*i + 1];
    if (text_opts_set(o, name, v, msg, len) != 0)
        return -1;
    if (eq == NULL)
        *i += 1;
    return 0;
}

void
text_opts_init(text_opts_t *o)
{
    capmob_tol_init(o->tol);
    o->digits = 30;
    o->engine = CAPMOB_ENGINE_ARB;
    o->tol_given = 0;
}

void
text_opts_clear(text_opts_t *o)
{
    capmob_tol_clear(o->tol);
}

/* the time domain's keys (docs/time-domain.md) */
static const char *time_keys[] = { "b", "h", "C", "EB", "model", "tau", NULL };

int
text_time_point_from_kv(capmob_time_point_t p, const text_kv_t *kv, const char *name, char *msg, size_t len)
{
    const char *model = text_kv_get(kv, "model"), *tau = text_kv_get(kv, "tau");
    int i, k;
    for (i = 0; i < kv->n; i++)
    {
        for (k = 0; time_keys[k] != NULL && strcmp(time_keys[k], kv->key[i]); k++)
            ;
        if (time_keys[k] == NULL)
            return snprintf(msg, len, "key '%s' is not used by %s (its keys: b, h, C, EB, model, tau; "
                            "docs/time-domain.md)", kv->key[i], name), -1;
    }
    if (text_kv_get(kv, "b") == NULL || text_kv_get(kv, "h") == NULL || tau == NULL)
        return snprintf(msg, len, "%s needs keys b, h and tau (and C, EB or model=bending for the membrane)",
                        name), -1;
    if (_positive(p->b, kv, "b", 1, "the particle radius", msg, len)
        || _positive(p->h, kv, "h", 1, "the distance", msg, len))
        return -1;
    if (text_kv_get(kv, "C") != NULL && _positive(p->C, kv, "C", 0, "the Skalak ratio", msg, len))
        return -1;
    p->model = text_kv_get(kv, "EB") != NULL ? CAPMOB_MODEL_BOTH : CAPMOB_MODEL_SHEAR;
    if (model != NULL)
    {
        if (!strcmp(model, "shear"))
            k = CAPMOB_MODEL_SHEAR;
        else if (!strcmp(model, "bending"))
            k = CAPMOB_MODEL_BENDING;
        else if (!strcmp(model, "both"))
            k = CAPMOB_MODEL_BOTH;
        else
            return snprintf(msg, len, "key 'model': '%s' is not shear, bending or both", model), -1;
        if (k == CAPMOB_MODEL_BOTH && text_kv_get(kv, "EB") == NULL)
            return snprintf(msg, len, "key 'EB': model=both needs EB"), -1;
        if (k == CAPMOB_MODEL_SHEAR && text_kv_get(kv, "EB") != NULL)
            return snprintf(msg, len, "key 'EB': model=shear has no bending (leave out EB, or model)"), -1;
        p->model = k;
    }
    /* EB with model=bending: that bending alone, on the shear time scale */
    if (text_kv_get(kv, "EB") != NULL && _positive(p->EB, kv, "EB", 1, "the reduced bending modulus", msg, len))
        return -1;
    if (!strcasecmp(tau, "inf") || !strcasecmp(tau, "infinity"))
        p->tau_inf = 1;
    else if (_positive(p->tau, kv, "tau", 0, "the time", msg, len))
        return -1;
    return capmob_time_point_check(p, msg, len) == CAPMOB_OK ? 0 : -1;
}

int
text_quantity(const char *q, char *msg, size_t len)
{
    int quantity = capmob_quantity_from_name(q);
    if (quantity < 0)
        snprintf(msg, len, "unknown quantity '%s' (self, pair, ur, utheta, planar-self; in time: "
                 "self-kernel, self-step, self-msd, self-msd-exponent, self-spectrum, planar-step, ...)", q);
    return quantity;
}
