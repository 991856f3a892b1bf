#include <math.h>
/* capmob_point_t: the exact inputs, and their conversion to balls. */
#include <stdio.h>
#include <string.h>
#include "core/core.h"

void
capmob_point_init(capmob_point_t p)
{
    fmpq_init(p->b); fmpq_init(p->h); fmpq_init(p->C);
    fmpq_init(p->alpha_re); fmpq_init(p->alpha_im);
    fmpq_init(p->alphaB_re); fmpq_init(p->alphaB_im);
    fmpq_init(p->beta); fmpq_init(p->EB); fmpq_init(p->betaB);
    fmpq_init(p->theta); fmpq_init(p->phase);
    fmpq_init(p->a); fmpq_init(p->eta); fmpq_init(p->kS); fmpq_init(p->kB); fmpq_init(p->freq);
    p->phys = p->freq_is_f = p->over_pi = 0;
    fmpq_one(p->C);                         /* the default C = 1 (docs/definitions.md) */
    p->alpha_inf = p->alphaB_inf = 0;
    p->has_beta = p->has_EB = p->has_betaB = 0;
    p->has_theta = p->theta_pi = p->has_phase = p->phase_pi = 0;
    fmpq_init(p->tau);
    p->has_tau = p->tau_inf = 0;
    p->model = -1;
    fmpq_init(p->t); fmpq_init(p->T_K);
    p->has_T_K = 0;
}

void
capmob_point_clear(capmob_point_t p)
{
    fmpq_clear(p->b); fmpq_clear(p->h); fmpq_clear(p->C);
    fmpq_clear(p->alpha_re); fmpq_clear(p->alpha_im);
    fmpq_clear(p->alphaB_re); fmpq_clear(p->alphaB_im);
    fmpq_clear(p->beta); fmpq_clear(p->EB); fmpq_clear(p->betaB);
    fmpq_clear(p->theta); fmpq_clear(p->phase);
    fmpq_clear(p->a); fmpq_clear(p->eta); fmpq_clear(p->kS); fmpq_clear(p->kB); fmpq_clear(p->freq);
    fmpq_clear(p->tau);
    fmpq_clear(p->t); fmpq_clear(p->T_K);
}

void
capmob_point_set(capmob_point_t res, const capmob_point_t p)
{
    fmpq_set(res->b, p->b); fmpq_set(res->h, p->h); fmpq_set(res->C, p->C);
    fmpq_set(res->alpha_re, p->alpha_re); fmpq_set(res->alpha_im, p->alpha_im);
    fmpq_set(res->alphaB_re, p->alphaB_re); fmpq_set(res->alphaB_im, p->alphaB_im);
    res->alpha_inf = p->alpha_inf;
    res->alphaB_inf = p->alphaB_inf;
    fmpq_set(res->beta, p->beta); fmpq_set(res->EB, p->EB); fmpq_set(res->betaB, p->betaB);
    res->has_beta = p->has_beta; res->has_EB = p->has_EB; res->has_betaB = p->has_betaB;
    fmpq_set(res->theta, p->theta); fmpq_set(res->phase, p->phase);
    res->has_theta = p->has_theta; res->theta_pi = p->theta_pi;
    res->has_phase = p->has_phase; res->phase_pi = p->phase_pi;
    res->phys = p->phys; res->freq_is_f = p->freq_is_f; res->over_pi = p->over_pi;
    fmpq_set(res->a, p->a); fmpq_set(res->eta, p->eta); fmpq_set(res->kS, p->kS);
    fmpq_set(res->kB, p->kB); fmpq_set(res->freq, p->freq);
    fmpq_set(res->tau, p->tau);
    res->has_tau = p->has_tau; res->tau_inf = p->tau_inf; res->model = p->model;
    fmpq_set(res->t, p->t); fmpq_set(res->T_K, p->T_K);
    res->has_T_K = p->has_T_K;
}

/* B = 2/(1+C), so alpha = -4iBh/beta = -8ih/((1+C) beta): purely imaginary. */
void
capmob_point_set_beta(capmob_point_t p, const fmpq_t beta)
{
    fmpq_t t;
    fmpq_init(t);
    fmpq_add_si(t, p->C, 1);
    fmpq_mul(t, t, beta);
    fmpq_div(t, p->h, t);
    fmpq_mul_si(p->alpha_im, t, -8);
    fmpq_zero(p->alpha_re);
    p->alpha_inf = 0;
    fmpq_set(p->beta, beta);
    p->has_beta = 1;
    fmpq_clear(t);
}

/* alphaB = -6iB EB h^3/beta = -12i EB h^3/((1+C) beta). */
void
capmob_point_set_beta_EB(capmob_point_t p, const fmpq_t beta, const fmpq_t EB)
{
    fmpq_t t, h3;
    fmpq_init(t); fmpq_init(h3);
    fmpq_pow_si(h3, p->h, 3);
    fmpq_add_si(t, p->C, 1);
    fmpq_mul(t, t, beta);
    fmpq_div(t, h3, t);
    fmpq_mul(t, t, EB);
    fmpq_mul_si(p->alphaB_im, t, -12);
    fmpq_zero(p->alphaB_re);
    p->alphaB_inf = 0;
    fmpq_set(p->beta, beta);
    fmpq_set(p->EB, EB);
    p->has_beta = p->has_EB = 1;
    fmpq_clear(t); fmpq_clear(h3);
}

/* alphaB = -32i h^3/betaB^3. */
void
capmob_point_set_betaB(capmob_point_t p, const fmpq_t betaB)
{
    fmpq_t t, h3;
    fmpq_init(t); fmpq_init(h3);
    fmpq_pow_si(h3, p->h, 3);
    fmpq_pow_si(t, betaB, 3);
    fmpq_div(t, h3, t);
    fmpq_mul_si(p->alphaB_im, t, -32);
    fmpq_zero(p->alphaB_re);
    p->alphaB_inf = 0;
    fmpq_set(p->betaB, betaB);
    p->has_betaB = 1;
    fmpq_clear(t); fmpq_clear(h3);
}

static const char *quantity_names[CAPMOB_NUM_QUANTITIES] = {
    "self", "pair", "ur", "utheta", "planar-self",
    "self-kernel", "self-step", "self-msd", "self-msd-exponent"
};

int
capmob_quantity_from_name(const char *name)
{
    int q;
    for (q = 0; q < CAPMOB_NUM_QUANTITIES; q++)
        if (!strcmp(name, quantity_names[q]))
            return q;
    return -1;
}

const char *
capmob_quantity_name(int quantity)
{
    return (quantity >= 0 && quantity < CAPMOB_NUM_QUANTITIES) ? quantity_names[quantity] : "?";
}

static const char *engine_names[3] = { "arb", "mpfr", "double" };

int
capmob_engine_from_name(const char *name)
{
    int e;
    for (e = 0; e < 3; e++)
        if (!strcmp(name, engine_names[e]))
            return e;
    return -1;
}

const char *
capmob_engine_name(int engine)
{
    return (engine >= 0 && engine < 3) ? engine_names[engine] : "?";
}

/* theta (times pi when flagged) compared with pi: -1, 0, 1 */
static int
_cmp_pi(const fmpq_t v, int is_pi_multiple)
{
    arb_t t, pi;
    int c;
    if (is_pi_multiple)
        return fmpq_cmp_ui(v, 1);
    arb_init(t); arb_init(pi);
    arb_set_fmpq(t, v, 128);
    arb_const_pi(pi, 128);
    c = arb_lt(t, pi) ? -1 : 1;             /* a rational is never pi */
    arb_clear(t); arb_clear(pi);
    return c;
}

/* is |re + i im| beyond 10^e (side > 0) or below 10^-e (side < 0), for a
   nonzero value: |z|^2 against 10^(2e), exactly */
static int
_beyond(const fmpq_t re, const fmpq_t im, int e, int side)
{
    fmpq_t m, t;
    fmpz_t p;
    int r;
    fmpq_init(m); fmpq_init(t); fmpz_init(p);
    fmpq_mul(m, re, re);
    fmpq_mul(t, im, im);
    fmpq_add(m, m, t);
    fmpz_ui_pow_ui(p, 10, 2 * e);
    fmpq_one(t);
    fmpq_mul_fmpz(t, t, p);
    if (side < 0)
        fmpq_inv(t, t);
    r = fmpq_is_zero(m) ? 0 : side > 0 ? fmpq_cmp(m, t) > 0 : fmpq_cmp(m, t) < 0;
    fmpq_clear(m); fmpq_clear(t); fmpz_clear(p);
    return r;
}

/* The supported range (docs/definitions.md, "Range"): outside it the
   methods' costs are not bounded (a direct sum whose tail bound needs n past
   poles near |alpha|^(1/2), precisions that keep doubling), so the point is
   refused at once, with the exact limit that is within reach */
static int
_point_range(const capmob_point_t p, char *msg, size_t msglen)
{
    fmpq_t lim;
    int bad = 0;
    fmpq_init(lim);
    fmpq_set_si(lim, 1000000000000, 1);     /* h <= 1e12 */
    if (fmpq_cmp(p->h, lim) > 0)
        bad = snprintf(msg, msglen, "key 'h': h is beyond the supported range h <= 1e12 (docs/definitions.md, "
                       "\"Range\")") > 0;
    fmpq_set_si(lim, 1, 1);
    fmpq_div_2exp(lim, lim, 332);             /* h >= 2^-332 ~ 1e-100 */
    if (!bad && fmpq_cmp(p->h, lim) < 0)
        bad = snprintf(msg, msglen, "key 'h': h is below the supported range h >= 1e-100 (docs/definitions.md, "
                       "\"Range\"; planar-self is the planar limit)") > 0;
    if (!bad && !p->alpha_inf && (_beyond(p->alpha_re, p->alpha_im, 30, 1) || _beyond(p->alpha_re, p->alpha_im, 30, -1)))
        bad = snprintf(msg, msglen, "the shear parameter: |alpha| is outside the supported range [1e-30, 1e30] "
                       "(key 'alpha', or 'beta' and 'C'; the limit %s differs from it by O(%s), below 1e-30)",
                       _beyond(p->alpha_re, p->alpha_im, 30, 1) ? "alpha=inf (the hard sphere)" : "alpha=0 (no shear)",
                       _beyond(p->alpha_re, p->alpha_im, 30, 1) ? "1/|alpha|" : "|alpha|") > 0;
    if (!bad && !p->alphaB_inf && (_beyond(p->alphaB_re, p->alphaB_im, 300, 1) || _beyond(p->alphaB_re, p->alphaB_im, 45, -1)))
        bad = snprintf(msg, msglen, "the bending parameter: |alphaB| is outside the supported range [1e-45, 1e300] "
                       "(key 'alphaB', or 'EB' or 'betaB'; the limit %s differs from it by O(%s))",
                       _beyond(p->alphaB_re, p->alphaB_im, 30, 1) ? "alphaB=inf" : "alphaB=0 (no bending)",
                       _beyond(p->alphaB_re, p->alphaB_im, 30, 1) ? "1/|alphaB|" : "|alphaB|") > 0;
    fmpq_clear(lim);
    return bad ? CAPMOB_ERR_INPUT : CAPMOB_OK;
}

void
capmob_time_point_init(capmob_time_point_t p)
{
    fmpq_init(p->b); fmpq_init(p->h); fmpq_init(p->C); fmpq_init(p->EB); fmpq_init(p->tau);
    fmpq_set_si(p->b, 1, 10);
    fmpq_set_si(p->h, 1, 5);
    fmpq_one(p->C);
    fmpq_one(p->tau);
    p->model = CAPMOB_MODEL_SHEAR;
    p->tau_inf = 0;
}

void
capmob_time_point_clear(capmob_time_point_t p)
{
    fmpq_clear(p->b); fmpq_clear(p->h); fmpq_clear(p->C); fmpq_clear(p->EB); fmpq_clear(p->tau);
}

/* the checks of a time-domain point (docs/time-domain.md); msg may be NULL
   when msglen is 0 */
int
capmob_time_point_check(const capmob_time_point_t p, char *msg, size_t msglen)
{
    int bad = 0;
    if (fmpq_sgn(p->h) <= 0 || fmpq_get_d(p->h) > 1e12 || fmpq_get_d(p->h) < 1e-100)
        bad = snprintf(msg, msglen, "key 'h': the distance must lie in [1e-100, 1e12]");
    else if (fmpq_sgn(p->b) <= 0 || fmpq_cmp(p->b, p->h) >= 0)
        bad = snprintf(msg, msglen, "key 'b': the particle radius must satisfy 0 < b < h");
    else if (fmpq_sgn(p->C) < 0)
        bad = snprintf(msg, msglen, "key 'C': the Skalak ratio must be >= 0");
    else if (p->model == CAPMOB_MODEL_BOTH && fmpq_sgn(p->EB) <= 0)
        bad = snprintf(msg, msglen, "key 'EB': must be > 0 (EB = 0 is the shear-only membrane)");
    else if (fmpq_sgn(p->EB) < 0 || (p->model == CAPMOB_MODEL_SHEAR && !fmpq_is_zero(p->EB)))
        bad = snprintf(msg, msglen, "key 'EB': >= 0, and 0 for the shear-only membrane");
    else if (p->model < CAPMOB_MODEL_SHEAR || p->model > CAPMOB_MODEL_BOTH)
        bad = snprintf(msg, msglen, "key 'model': shear, bending or both");
    else if (!p->tau_inf && fmpq_sgn(p->tau) < 0)
        bad = snprintf(msg, msglen, "key 'tau': the time must be >= 0 (or inf)");
    else if (!p->tau_inf && fmpq_sgn(p->tau) > 0 && fabs(_capmob_fmpq_log2(p->tau)) > 1000)
        bad = snprintf(msg, msglen, "key 'tau': must be 0, inf, or between 2^-1000 and 2^1000");
    return bad ? CAPMOB_ERR_INPUT : CAPMOB_OK;
}

void
capmob_time_point_set_point(capmob_time_point_t res, const capmob_point_t p)
{
    fmpq_set(res->b, p->b);
    fmpq_set(res->h, p->h);
    fmpq_set(res->C, p->C);
    fmpq_set(res->EB, p->EB);
    fmpq_set(res->tau, p->tau);
    res->tau_inf = p->tau_inf;
    res->model = p->model;
}

/* a time-domain quantity's point: its own keys and checks */
static int
_time_check(const capmob_point_t p, char *msg, size_t msglen)
{
    capmob_time_point_t t;
    int r;
    if (!p->has_tau)
        return snprintf(msg, msglen, "missing key 'tau' (the reduced time, >= 0 or inf)"), CAPMOB_ERR_INPUT;
    capmob_time_point_init(t);
    capmob_time_point_set_point(t, p);
    r = capmob_time_point_check(t, msg, msglen);
    capmob_time_point_clear(t);
    return r;
}

int
capmob_point_check(const capmob_point_t p, int quantity, char *msg, size_t msglen)
{
    int uses_b = (quantity == CAPMOB_SELF || quantity == CAPMOB_PLANAR_SELF);
    int uses_theta = (quantity == CAPMOB_UR || quantity == CAPMOB_UTHETA);
    if (CAPMOB_IS_TIME(quantity))
        return _time_check(p, msg, msglen);
    if (uses_b && fmpq_sgn(p->b) <= 0)
        return snprintf(msg, msglen, "key 'b': the particle radius must be > 0"), CAPMOB_ERR_INPUT;
    if (fmpq_sgn(p->h) <= 0)
        return snprintf(msg, msglen, "key 'h': the distance to the membrane must be > 0"), CAPMOB_ERR_INPUT;
    if (uses_b && fmpq_cmp(p->b, p->h) >= 0)
        return snprintf(msg, msglen, "key 'b': the particle radius must be smaller than h (b < h)"), CAPMOB_ERR_INPUT;
    if (fmpq_sgn(p->C) < 0)
        return snprintf(msg, msglen, "key 'C': the Skalak ratio must be >= 0"), CAPMOB_ERR_INPUT;
    if (p->alpha_inf && p->alphaB_inf)
        return snprintf(msg, msglen, "keys 'alpha' and 'alphaB': both infinite is an ambiguous limit; give one finite"), CAPMOB_ERR_INPUT;
    if (uses_theta && !p->has_theta)
        return snprintf(msg, msglen, "missing key 'theta' (the polar angle, 0 <= theta <= pi)"), CAPMOB_ERR_INPUT;
    if (uses_theta && (fmpq_sgn(p->theta) < 0 || _cmp_pi(p->theta, p->theta_pi) > 0))
        return snprintf(msg, msglen, "key 'theta': the polar angle must lie in [0, pi]"), CAPMOB_ERR_INPUT;
    return _point_range(p, msg, msglen);
}

/* theta: exact cos and sin at 0, pi/2 and pi, so that the poles are exact */
void
_capmob_point_sin_cos_theta(arb_t s, arb_t c, int *pole, const capmob_point_struct *p, slong prec)
{
    *pole = 0;
    if (fmpq_is_zero(p->theta))
    {
        arb_one(c);
        arb_zero(s);
        *pole = 1;
    }
    else if (p->theta_pi)
    {
        arb_sin_cos_pi_fmpq(s, c, p->theta, prec);
        if (fmpq_is_one(p->theta))
        {
            arb_set_si(c, -1);
            arb_zero(s);
            *pole = 1;
        }
    }
    else
    {
        arb_t t;
        arb_init(t);
        arb_set_fmpq(t, p->theta, prec);
        arb_sin_cos(s, c, t, prec);
        arb_clear(t);
    }
}

void
capmob_params_init(capmob_params_t par)
{
    arb_init(par->b); arb_init(par->h); arb_init(par->C);
    arb_init(par->x); arb_init(par->y);
    acb_init(par->alpha); acb_init(par->alphaB);
    acb_init(par->alpha2); acb_init(par->alpha_alphaB);
    arb_init(par->cos_theta); arb_init(par->sin_theta);
    par->theta_pole = 0;
    par->alpha_inf = par->alphaB_inf = 0;
    par->has_shear = par->has_bending = par->is_real = 0;
}

void
capmob_params_clear(capmob_params_t par)
{
    arb_clear(par->b); arb_clear(par->h); arb_clear(par->C);
    arb_clear(par->x); arb_clear(par->y);
    acb_clear(par->alpha); acb_clear(par->alphaB);
    acb_clear(par->alpha2); acb_clear(par->alpha_alphaB);
    arb_clear(par->cos_theta); arb_clear(par->sin_theta);
}

void
capmob_params_set_point(capmob_params_t par, const capmob_point_t p, slong prec)
{
    fmpq_t x;
    fmpq_init(x);
    arb_set_fmpq(par->b, p->b, prec);
    arb_set_fmpq(par->h, p->h, prec);
    arb_set_fmpq(par->C, p->C, prec);
    fmpq_add_si(x, p->h, 1);
    fmpq_inv(x, x);                           /* x = 1/(1+h), exact */
    arb_set_fmpq(par->x, x, prec);
    fmpq_mul(x, x, x);
    arb_set_fmpq(par->y, x, prec);
    par->alpha_inf = p->alpha_inf;
    par->alphaB_inf = p->alphaB_inf;
    if (p->alpha_inf)
        acb_zero(par->alpha);                 /* unused: the limit is taken exactly */
    else
    {
        arb_set_fmpq(acb_realref(par->alpha), p->alpha_re, prec);
        arb_set_fmpq(acb_imagref(par->alpha), p->alpha_im, prec);
    }
    if (p->alphaB_inf)
        acb_zero(par->alphaB);
    else
    {
        arb_set_fmpq(acb_realref(par->alphaB), p->alphaB_re, prec);
        arb_set_fmpq(acb_imagref(par->alphaB), p->alphaB_im, prec);
    }
    if (p->over_pi)
    {
        /* the frequency was given in Hz: alpha and alphaB carry 1/pi */
        arb_t pi;
        arb_init(pi);
        arb_const_pi(pi, prec);
        acb_div_arb(par->alpha, par->alpha, pi, prec);
        acb_div_arb(par->alphaB, par->alphaB, pi, prec);
        arb_clear(pi);
    }
    acb_sqr(par->alpha2, par->alpha, prec);
    acb_mul(par->alpha_alphaB, par->alpha, par->alphaB, prec);
    par->has_shear = p->alpha_inf || !(fmpq_is_zero(p->alpha_re) && fmpq_is_zero(p->alpha_im));
    par->has_bending = p->alphaB_inf || !(fmpq_is_zero(p->alphaB_re) && fmpq_is_zero(p->alphaB_im));
    _capmob_point_sin_cos_theta(par->sin_theta, par->cos_theta, &par->theta_pole, p, prec);
    par->is_real = (p->alpha_inf || fmpq_is_zero(p->alpha_im))
        && (p->alphaB_inf || fmpq_is_zero(p->alphaB_im));
    fmpq_clear(x);
}

double
_capmob_fmpq_log2(const fmpq_t q)
{
    slong en, ed;
    double mn = fmpz_get_d_2exp(&en, fmpq_numref(q)), md = fmpz_get_d_2exp(&ed, fmpq_denref(q));
    return log2(fabs(mn)) - log2(md) + (double) (en - ed);
}
