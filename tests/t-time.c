/* The time domain (docs/time-domain.md) against what does not share its code:
   1. mode by mode, the spectrum (poles, residues of dmu(s)/mu0) summed back
      at s = i beta equals the frequency-domain mode of capmob_mode_solve at
      that beta (its term (3b/4) g_n), for shear, bending and both;
   2. final values: dmu_step(inf) is the zero-frequency limit computed by
      capmob_eval (alpha = inf for shear and both, alphaB = inf for bending);
      initial values: dmu_step(0) = 0, the kernel's integral is the step;
   3. a numerical inverse Laplace transform (fixed Talbot, Abate-Valko, in
      this file, at 200 bits) of capmob_eval's self(s)/s on the contour gives
      dmu_step at a few tau;
   4. MSD/(2 D0 t) -> 1 + kernel(0) tau/2 as tau -> 0 and -> its tau = inf
      value as tau -> inf; the exponent is 1 at both ends and below 1 between;
   5. every certified ball at 30 digits contains the 60-digit one;
   11. near the plane, Euler-Maclaurin against the direct sum, Talbot, and
       itself at twice the digits;
   12. the zero exclusion behind its rectangles against polynomials with a
       root placed inside. */

#include <string.h>
#include "testlib.h"
#include "time/time.h"
#if CAPMOB_FLINT3
#include "flint/acb_hypgeom.h"
#else
#include "acb_hypgeom.h"
#endif

/* "re + im i" of a complex ball, for failure messages */
static char *
_acb_str(const acb_t z)
{
    static char buf[200];
    char *a = arb_get_str(acb_realref(z), 20, 0), *b = arb_get_str(acb_imagref(z), 20, 0);
    snprintf(buf, sizeof(buf), "%s + %s i", a, b);
    flint_free(a); flint_free(b);
    return buf;
}

static void
_tp(capmob_time_point_t p, int model, slong bden, const char *tau)
{
    fmpq_set_si(p->b, 1, bden);
    fmpq_set_si(p->h, 2, bden);
    fmpq_one(p->C);
    if (model == CAPMOB_MODEL_BOTH)
        fmpq_set_si(p->EB, 2, 3);
    else
        fmpq_zero(p->EB);                       /* bending alone on its own time scale */
    p->model = model;
    p->tau_inf = !strcmp(tau, "inf");
    if (!p->tau_inf)
        capmob_parse_rational(p->tau, tau, NULL, 0);
}

/* the frequency-domain point at reduced frequency beta of the same membrane */
static void
_fp(capmob_point_t q, const capmob_time_point_t p, const fmpq_t beta)
{
    fmpq_set(q->b, p->b);
    fmpq_set(q->h, p->h);
    fmpq_set(q->C, p->C);
    if (p->model == CAPMOB_MODEL_SHEAR)
        capmob_point_set_beta(q, beta);
    else if (p->model == CAPMOB_MODEL_BOTH)
    {
        capmob_point_set_beta(q, beta);
        capmob_point_set_beta_EB(q, beta, p->EB);
    }
}

static const char *mname[3] = { "shear", "bending", "both" };

/* 1. the spectrum of each mode against capmob_mode_solve at s = i beta; for
   bending only, betaB^3 = beta: alphaB = -32 i h^3/beta set directly */
static void
check_modes(int model)
{
    capmob_time_point_t p;
    capmob_point_t q;
    capmob_params_t par;
    acb_struct pole[2], res[2];
    acb_t A, E, g, s, t, w;
    arb_t xn;
    fmpq_t beta;
    slong n, np, prec = 192;
    int real, k, j;
    const slong betas[3][2] = { { 1, 10 }, { 1, 1 }, { 7, 1 } };
    capmob_time_point_init(p); capmob_point_init(q); capmob_params_init(par);
    acb_init(pole); acb_init(pole + 1); acb_init(res); acb_init(res + 1);
    acb_init(A); acb_init(E); acb_init(g); acb_init(s); acb_init(t); acb_init(w); arb_init(xn); fmpq_init(beta);
    _tp(p, model, 10, "1");
    for (j = 0; j < 3; j++)
    {
        fmpq_set_si(beta, betas[j][0], betas[j][1]);
        _fp(q, p, beta);
        if (model == CAPMOB_MODEL_BENDING)
        {
            fmpq_set(q->h, p->h);
            fmpq_mul(q->alphaB_im, p->h, p->h);
            fmpq_mul(q->alphaB_im, q->alphaB_im, p->h);
            fmpq_mul_si(q->alphaB_im, q->alphaB_im, -32);
            fmpq_div(q->alphaB_im, q->alphaB_im, beta);
        }
        capmob_params_set_point(par, q, prec);
        acb_zero(s);
        arb_set_fmpq(acb_imagref(s), beta, prec);            /* s = i beta */
        arb_one(xn);
        for (n = 1; n <= 40; n++)
        {
            arb_mul(xn, xn, par->x, prec);
            /* (3b/4) g_n = (3b/4) nu [A x^n/(2n-1) - E x^{n+2}] */
            capmob_mode_solve(A, E, n, par, xn, prec);
            acb_mul_arb(A, A, xn, prec);
            acb_div_si(A, A, 2 * n - 1, prec);
            acb_mul_arb(E, E, xn, prec);
            acb_mul_arb(E, E, par->y, prec);
            acb_sub(g, A, E, prec);
            acb_mul_si(g, g, n * (n + 1), prec);
            acb_mul_arb(g, g, par->b, prec);
            acb_mul_si(g, g, 3, prec);
            acb_mul_2exp_si(g, g, -2);
            /* sum_k residue_k / (s - pole_k) */
            CHECK(capmob_time_spectrum(pole, res, &np, &real, n, p, prec) == CAPMOB_OK && real,
                  "%s n=%ld: poles not proved real and negative", mname[model], (long) n);
            acb_zero(w);
            for (k = 0; k < np; k++)
            {
                acb_sub(t, s, pole + k, prec);
                acb_div(t, res + k, t, prec);
                acb_add(w, w, t, prec);
                CHECK(arb_is_negative(acb_realref(pole + k)), "%s n=%ld: pole %d not negative", mname[model], (long) n, k);
            }
            CHECK(acb_overlaps(w, g) && acb_rel_accuracy_bits(w) > 100,
                  "%s n=%ld beta=%ld/%ld: spectrum %s vs mode %s", mname[model], (long) n,
                  (long) betas[j][0], (long) betas[j][1], _acb_str(w), "(see next)"); if (!acb_overlaps(w, g)) printf("  mode: %s\n", _acb_str(g));
            /* shear-only and both have two poles from n = 2 on, bending one; n = 1 one pole (none for bending) */
            CHECK(np == (n == 1 ? (model == CAPMOB_MODEL_BENDING ? 0 : 1) : (model == CAPMOB_MODEL_BENDING ? 1 : 2)),
                  "%s n=%ld: %ld poles", mname[model], (long) n, (long) np);
        }
    }
    capmob_time_point_clear(p); capmob_point_clear(q); capmob_params_clear(par);
    acb_clear(pole); acb_clear(pole + 1); acb_clear(res); acb_clear(res + 1);
    acb_clear(A); acb_clear(E); acb_clear(g); acb_clear(s); acb_clear(t); acb_clear(w); arb_clear(xn); fmpq_clear(beta);
}

static int
_time_method(arb_t r, int *method, int what, const capmob_time_point_t p, slong digits, int force)
{
    capmob_tol_t tol;
    capmob_info_t info;
    int st;
    capmob_tol_init(tol); capmob_info_init(info);
    capmob_tol_set_digits(tol, digits);
    tol->method = force;
    st = capmob_time_eval(r, info, what, p, tol);
    *method = info->method;
    if (st != CAPMOB_OK)
        printf("  (%s: %s)\n", capmob_time_quantity_name(what), info->reason);
    capmob_tol_clear(tol); capmob_info_clear(info);
    return st;
}

static int
_time(arb_t r, int what, const capmob_time_point_t p, slong digits)
{
    int method;
    return _time_method(r, &method, what, p, digits, CAPMOB_METHOD_AUTO);
}

/* 2. initial and final values */
static void
check_limits(int model)
{
    capmob_time_point_t p;
    capmob_point_t q;
    capmob_tol_t tol;
    capmob_info_t info;
    arb_t r;
    acb_t z;
    capmob_time_point_init(p); capmob_point_init(q); capmob_tol_init(tol); capmob_info_init(info);
    arb_init(r); acb_init(z);
    _tp(p, model, 10, "inf");
    CHECK(_time(r, CAPMOB_TIME_STEP, p, 30) == CAPMOB_OK, "%s step(inf)", mname[model]);
    fmpq_set(q->b, p->b); fmpq_set(q->h, p->h); fmpq_set(q->C, p->C);
    if (model == CAPMOB_MODEL_BENDING)
        q->alphaB_inf = 1;
    else
        q->alpha_inf = 1;
    CHECK(capmob_eval(z, info, CAPMOB_SELF, q, tol) == CAPMOB_OK, "%s zero frequency: %s", mname[model], info->reason);
    CHECK(arb_overlaps(r, acb_realref(z)) && arb_rel_accuracy_bits(r) > 90,
          "%s: step(inf) %s, zero frequency %s", mname[model], arb_get_str(r, 25, 0), _acb_str(z));
    _tp(p, model, 10, "0");
    CHECK(_time(r, CAPMOB_TIME_STEP, p, 30) == CAPMOB_OK && arb_is_zero(r), "%s step(0) = %s", mname[model], arb_get_str(r, 10, 0));
    _tp(p, model, 10, "inf");
    CHECK(_time(r, CAPMOB_TIME_KERNEL, p, 30) == CAPMOB_OK && arb_is_zero(r), "%s kernel(inf) = %s", mname[model], arb_get_str(r, 10, 0));
    capmob_time_point_clear(p); capmob_point_clear(q); capmob_tol_clear(tol); capmob_info_clear(info);
    arb_clear(r); acb_clear(z);
}

/* 3. fixed Talbot: f(t) ~ (r/M)[F(r) e^{rt}/2 + sum_{k=1}^{M-1} Re(e^{t s_k} F(s_k) (1 + i sig_k))],
   r = 2M/(5t), s_k = r th (cot th + i), sig = th + (th cot th - 1) cot th, th = k pi/M.
   F(s) = dmu(s)/s with dmu from capmob_eval at alpha = a0/s~, s~ the node
   rounded to a dyadic rational (exact input). */
/* q *= 2^e for either sign of e */
static void
_scale2(fmpq_t q, slong e)
{
    if (e >= 0)
        fmpq_mul_2exp(q, q, e);
    else
        fmpq_div_2exp(q, q, -e);
}

static void
_self_at(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    capmob_point_t q;
    capmob_tol_t tol;
    capmob_info_t info;
    fmpq_t sr, si, d, a0, c0, B, t;
    fmpz_t m, e;
    capmob_point_init(q); capmob_tol_init(tol); capmob_info_init(info);
    fmpq_init(sr); fmpq_init(si); fmpq_init(d); fmpq_init(a0); fmpq_init(c0); fmpq_init(B); fmpq_init(t);
    fmpz_init(m); fmpz_init(e);
    capmob_tol_set_digits(tol, 40);
    /* s~ = the midpoints of s, exactly */
    arf_get_fmpz_2exp(m, e, arb_midref(acb_realref(s)));
    fmpq_set_fmpz_frac(sr, m, (fmpz[]){ 1 });
    _scale2(sr, fmpz_get_si(e));
    arf_get_fmpz_2exp(m, e, arb_midref(acb_imagref(s)));
    fmpq_set_fmpz_frac(si, m, (fmpz[]){ 1 });
    _scale2(si, fmpz_get_si(e));
    /* 1/s~ = (sr - i si)/(sr^2 + si^2) */
    fmpq_mul(d, sr, sr); fmpq_mul(t, si, si); fmpq_add(d, d, t);
    fmpq_add_si(B, p->C, 1); fmpq_inv(B, B); fmpq_mul_2exp(B, B, 1);
    fmpq_zero(a0); fmpq_zero(c0);
    if (p->model != CAPMOB_MODEL_BENDING)
        fmpq_mul(a0, B, p->h), fmpq_mul_2exp(a0, a0, 2);
    fmpq_mul(t, p->h, p->h); fmpq_mul(t, t, p->h);
    if (p->model == CAPMOB_MODEL_BOTH)
        fmpq_mul(c0, B, p->EB), fmpq_mul(c0, c0, t), fmpq_mul_si(c0, c0, 6);
    if (p->model == CAPMOB_MODEL_BENDING)
        fmpq_mul_si(c0, t, 32);
    fmpq_set(q->b, p->b); fmpq_set(q->h, p->h); fmpq_set(q->C, p->C);
    fmpq_mul(q->alpha_re, a0, sr); fmpq_div(q->alpha_re, q->alpha_re, d);
    fmpq_mul(q->alpha_im, a0, si); fmpq_div(q->alpha_im, q->alpha_im, d); fmpq_neg(q->alpha_im, q->alpha_im);
    fmpq_mul(q->alphaB_re, c0, sr); fmpq_div(q->alphaB_re, q->alphaB_re, d);
    fmpq_mul(q->alphaB_im, c0, si); fmpq_div(q->alphaB_im, q->alphaB_im, d); fmpq_neg(q->alphaB_im, q->alphaB_im);
    if (capmob_eval(F, info, CAPMOB_SELF, q, tol) != CAPMOB_OK)
        printf("  (self at a Talbot node: %s)\n", info->reason);
    acb_div(F, F, s, prec);                     /* F = dmu/s; s~ vs s: 2^-prec, far below the quadrature's error */
    capmob_point_clear(q); capmob_tol_clear(tol); capmob_info_clear(info);
    fmpq_clear(sr); fmpq_clear(si); fmpq_clear(d); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(B); fmpq_clear(t);
    fmpz_clear(m); fmpz_clear(e);
}

/* a Laplace transform F(s) of the point p, to invert */
typedef void (*transform_t)(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec);

static void
_talbot(arb_t f, transform_t Fs, const capmob_time_point_t p, const arb_t tau, slong M, slong prec)
{
    arb_t r, th, ct, sig, pi;
    acb_t s, F, e, w;
    slong k;
    arb_init(r); arb_init(th); arb_init(ct); arb_init(sig); arb_init(pi);
    acb_init(s); acb_init(F); acb_init(e); acb_init(w);
    arb_set_si(r, 2 * M);
    arb_div_si(r, r, 5, prec);
    arb_div(r, r, tau, prec);
    arb_const_pi(pi, prec);
    acb_set_arb(s, r);
    Fs(F, p, s, prec);
    arb_mul(acb_realref(e), r, tau, prec);
    arb_exp(acb_realref(e), acb_realref(e), prec);
    arb_mul(f, acb_realref(F), acb_realref(e), prec);
    arb_mul_2exp_si(f, f, -1);
    for (k = 1; k < M; k++)
    {
        arb_mul_si(th, pi, k, prec);
        arb_div_si(th, th, M, prec);
        arb_cot(ct, th, prec);
        arb_mul(acb_realref(s), th, ct, prec);
        arb_set(acb_imagref(s), th);
        acb_mul_arb(s, s, r, prec);                   /* s = r th (cot th + i) */
        arb_mul(sig, th, ct, prec);
        arb_sub_ui(sig, sig, 1, prec);
        arb_mul(sig, sig, ct, prec);
        arb_add(sig, sig, th, prec);                  /* sigma(th) */
        Fs(F, p, s, prec);
        acb_mul_arb(e, s, tau, prec);
        acb_exp(e, e, prec);
        acb_mul(e, e, F, prec);
        acb_one(w);
        arb_set(acb_imagref(w), sig);
        acb_mul(e, e, w, prec);
        arb_add(f, f, acb_realref(e), prec);
    }
    arb_mul(f, f, r, prec);
    arb_div_si(f, f, M, prec);
    arb_clear(r); arb_clear(th); arb_clear(ct); arb_clear(sig); arb_clear(pi);
    acb_clear(s); acb_clear(F); acb_clear(e); acb_clear(w);
}

static void
check_talbot(int model, slong bden, const char *taus)
{
    capmob_time_point_t p;
    arb_t r, f, tau, d;
    capmob_time_point_init(p);
    arb_init(r); arb_init(f); arb_init(tau); arb_init(d);
    _tp(p, model, bden, taus);
    arb_set_fmpq(tau, p->tau, 200);
    _talbot(f, _self_at, p, tau, 36, 200);
    CHECK(_time(r, CAPMOB_TIME_STEP, p, 30) == CAPMOB_OK, "%s step(%s)", mname[model], taus);
    arb_sub(d, r, f, 200);
    /* Talbot with 36 nodes: about 10^{-0.6*36}, far below 1e-15 */
    CHECK(arf_cmpabs_2exp_si(arb_midref(d), -50) < 0,
          "%s b=1/%ld tau=%s: step %s, Talbot %s", mname[model], (long) bden, taus, arb_get_str(r, 25, 0),
          arb_get_str(f, 25, 0));
    capmob_time_point_clear(p);
    arb_clear(r); arb_clear(f); arb_clear(tau); arb_clear(d);
}

/* 4. the MSD's ends and 5. two tolerances */
static void
check_msd(int model)
{
    capmob_time_point_t p;
    arb_t k0, m, minf, ex, t, r30, r60;
    int what;
    const char *taus[4] = { "1/100", "1", "10", "inf" };
    capmob_time_point_init(p);
    arb_init(k0); arb_init(m); arb_init(minf); arb_init(ex); arb_init(t); arb_init(r30); arb_init(r60);
    _tp(p, model, 10, "0");
    CHECK(_time(k0, CAPMOB_TIME_KERNEL, p, 30) == CAPMOB_OK, "kernel(0)");
    CHECK(_time(m, CAPMOB_TIME_MSD, p, 30) == CAPMOB_OK && arb_is_one(m), "%s msd(0) = 1", mname[model]);
    _tp(p, model, 10, "1/1000000000");
    _time(m, CAPMOB_TIME_MSD, p, 30);
    /* MSD/(2 D0 t) - 1 = kernel(0) tau/2 + O(tau^2) */
    arb_set_fmpq(t, p->tau, 128);
    arb_mul(t, t, k0, 128);
    arb_mul_2exp_si(t, t, -1);
    arb_add_ui(t, t, 1, 128);
    arb_sub(t, t, m, 128);
    CHECK(arf_cmpabs_2exp_si(arb_midref(t), -50) < 0, "%s msd(1e-9) = %s", mname[model], arb_get_str(m, 25, 0));
    _tp(p, model, 10, "inf");
    _time(minf, CAPMOB_TIME_MSD, p, 30);
    _tp(p, model, 10, "10000000000");
    _time(m, CAPMOB_TIME_MSD, p, 30);
    arb_sub(t, m, minf, 128);
    CHECK(arf_cmpabs_2exp_si(arb_midref(t), -20) < 0 && arb_lt(minf, m),
          "%s msd(1e10) = %s, msd(inf) = %s", mname[model], arb_get_str(m, 20, 0), arb_get_str(minf, 20, 0));
    _tp(p, model, 10, "1");
    _time(ex, CAPMOB_TIME_MSD_EXPONENT, p, 30);
    arb_one(t);
    CHECK(arb_lt(ex, t) && arb_is_positive(ex), "%s exponent(1) = %s: subdiffusive", mname[model], arb_get_str(ex, 20, 0));
    for (what = 0; what < CAPMOB_TIME_NUM; what++)
    {
        int j;
        for (j = 0; j < 4; j++)
        {
            _tp(p, model, 10, taus[j]);
            CHECK(_time(r30, what, p, 30) == CAPMOB_OK && _time(r60, what, p, 60) == CAPMOB_OK
                  && arb_contains(r30, r60) && arb_rel_accuracy_bits(r60) >= 190,
                  "%s %s tau=%s: 30 digits %s, 60 digits %s", mname[model], capmob_time_quantity_name(what), taus[j],
                  arb_get_str(r30, 35, 0), arb_get_str(r60, 65, 0));
        }
    }
    capmob_time_point_clear(p);
    arb_clear(k0); arb_clear(m); arb_clear(minf); arb_clear(ex); arb_clear(t); arb_clear(r30); arb_clear(r60);
}

/* the true remainder |full - (3b/4) sum_{n<=N} y^n f_n(tau)| (err) and the
   tail bound (3b/4) time_tail_bound(N) (tb), this file's own partial sum */
static void
_remainder(mag_t err, mag_t tb, const arb_t full, const time_modes_t M, const capmob_time_point_t p,
           int kind, slong N, slong prec)
{
    time_mode_t m;
    arb_t part, t, yn, y, tau, f;
    mag_t fm;
    slong n;
    time_mode_init(m);
    arb_init(part); arb_init(t); arb_init(yn); arb_init(y); arb_init(tau); arb_init(f);
    mag_init(fm);
    arb_set_fmpq(tau, p->tau, prec);
    arb_set_fmpq(y, M->y, prec);
    arb_set_fmpq(f, p->b, prec);
    arb_mul_si(f, f, 3, prec);
    arb_mul_2exp_si(f, f, -2);                    /* 3b/4 */
    arb_one(yn);
    for (n = 1; n <= N; n++)
    {
        arb_mul(yn, yn, y, prec);
        time_mode_set(m, M, n);
        time_mode_response(t, m, kind, tau, 0, prec);
        arb_addmul(part, t, yn, prec);
    }
    arb_mul(part, part, f, prec);
    arb_sub(t, full, part, prec);
    arb_get_mag(err, t);
    time_tail_bound(tb, M, kind, N, prec);
    arb_get_mag(fm, f);
    mag_mul(tb, tb, fm);
    time_mode_clear(m);
    arb_clear(part); arb_clear(t); arb_clear(yn); arb_clear(y); arb_clear(tau); arb_clear(f);
    mag_clear(fm);
}

/* 6. the tail bound of time_tail_bound covers the true remainder: the
   60-digit value minus this file's own partial sum of N modes (computed
   from time_mode_response), for small N where the remainder is large */
static void
check_tail(int model)
{
    capmob_time_point_t p;
    time_modes_t M;
    arb_t full;
    mag_t tb, err;
    fmpq_t a0, c0, h3;
    const char *taus[3] = { "0", "1/2", "5" };
    const slong Ns[4] = { 3, 8, 20, 40 };
    int j, i, w;
    slong prec = 256;
    capmob_time_point_init(p); time_modes_init(M);
    arb_init(full);
    mag_init(tb); mag_init(err);
    fmpq_init(a0); fmpq_init(c0); fmpq_init(h3);
    for (j = 0; j < 3; j++)
        for (w = 0; w < 2; w++)      /* kernel, step */
        {
            int what = w == 0 ? CAPMOB_TIME_KERNEL : CAPMOB_TIME_STEP;
            _tp(p, model, 10, taus[j]);
            if (what == CAPMOB_TIME_STEP && j == 0)
                continue;
            /* the membrane as capmob.h defines it: alpha = a0/s, alphaB = c0/s */
            fmpq_zero(a0); fmpq_zero(c0);
            fmpq_mul(h3, p->h, p->h); fmpq_mul(h3, h3, p->h);
            if (model != CAPMOB_MODEL_BENDING)
                fmpq_mul_2exp(a0, p->h, 2);          /* 4 B h, B = 1 at C = 1 */
            if (model == CAPMOB_MODEL_BOTH)
                fmpq_mul(c0, h3, p->EB), fmpq_mul_si(c0, c0, 6);
            if (model == CAPMOB_MODEL_BENDING)
                fmpq_mul_si(c0, h3, 32);
            time_modes_set(M, p->C, a0, c0, p->h);
            CHECK(_time(full, what, p, 60) == CAPMOB_OK, "full value");
            for (i = 0; i < 4; i++)
            {
                _remainder(err, tb, full, M, p, w == 0 ? TIME_KERNEL : TIME_STEP, Ns[i], prec);
                CHECK(mag_cmp(err, tb) <= 0, "%s %s tau=%s N=%ld: remainder %g above the bound %g", mname[model],
                      w == 0 ? "kernel" : "step", taus[j], (long) Ns[i], mag_get_d(err), mag_get_d(tb));
            }
        }
    capmob_time_point_clear(p); time_modes_clear(M);
    arb_clear(full);
    mag_clear(tb); mag_clear(err);
    fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h3);
}

/* 7. the planar membrane: Talbot on -(9/16)(b/h) e^s E_4(s)/s, the Laplace
   transform of its step by the frequency-domain formula (Arb's E_4 here,
   not the closed forms of capmob_time_planar); and the sphere's step
   approaching it as b -> 0 at h = 2b, the gap shrinking like b (from
   b = 1e-3 on; at b = 1e-2 it has the other sign) */
static void
_planar_F(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    acb_t four, e;
    arb_t bh;
    acb_init(four); acb_init(e); arb_init(bh);
    acb_set_si(four, 4);
    acb_hypgeom_expint(F, four, s, prec);
    acb_exp(e, s, prec);
    acb_mul(F, F, e, prec);
    arb_set_fmpq(bh, p->b, prec);
    time_arb_div_fmpq(bh, bh, p->h, prec);
    acb_mul_arb(F, F, bh, prec);
    acb_mul_si(F, F, -9, prec);
    acb_div_si(F, F, 16, prec);                 /* -(9/16)(b/h) */
    acb_div(F, F, s, prec);
    acb_clear(four); acb_clear(e); arb_clear(bh);
}

/* The paper's bending plane (delta_Mu_Bending_Planar), written out here for
   a complex bB: (3 i bB/8)(b/h) [(bB^2/12 + i bB/6 + 1/6) phi_+
   + (sqrt3/6)(bB + i) phi_- + 5i/(2 bB) + (bB^2/12 - i bB/3 - 1/3) e^{-i bB} E_1(-i bB)],
   phi_pm = e^{-i conj(zB)} E_1(-i conj(zB)) pm e^{-i zB} E_1(-i zB),
   zB = bB e^{2 i pi/3} (conj taken of the real-bB formula: zB' = bB e^{-2 i pi/3}).
   It depends on bB^3 only (the three E_1 are the partial fractions over the
   roots of t^3 + i bB^3) while no argument is on the cut, so any cube root
   serves off the negative real axis of s */
static void
_e1(acb_t r, const acb_t w, slong prec)
{
    acb_t one, e;
    acb_init(one); acb_init(e);
    acb_one(one);
    acb_hypgeom_expint(r, one, w, prec);
    acb_exp(e, w, prec);
    acb_mul(r, r, e, prec);
    acb_clear(one); acb_clear(e);
}

static void
_bending_plane(acb_t F, const arb_t bh, const acb_t bB, slong prec)
{
    acb_t om, z, zc, w, f1, f2, fm, c, S, t;
    arb_t sq3;
    acb_init(om); acb_init(z); acb_init(zc); acb_init(w); acb_init(f1); acb_init(f2); acb_init(fm);
    acb_init(c); acb_init(S); acb_init(t); arb_init(sq3);
    arb_sqrt_ui(sq3, 3, prec);
    arb_set_si(acb_realref(om), -1);
    arb_set(acb_imagref(om), sq3);
    acb_mul_2exp_si(om, om, -1);                /* e^{2 i pi/3} */
    acb_mul(z, bB, om, prec);
    acb_conj(om, om);
    acb_mul(zc, bB, om, prec);                  /* bB e^{-2 i pi/3} */
    acb_mul_onei(w, zc); acb_neg(w, w); _e1(f1, w, prec);
    acb_mul_onei(w, z); acb_neg(w, w); _e1(f2, w, prec);
    acb_mul_onei(w, bB); acb_neg(w, w); _e1(fm, w, prec);
    /* (bB^2/12 + i bB/6 + 1/6)(f1 + f2) */
    acb_sqr(c, bB, prec); acb_add_ui(c, c, 2, prec); acb_div_ui(c, c, 12, prec);
    acb_mul_onei(t, bB); acb_div_ui(t, t, 6, prec); acb_add(c, c, t, prec);
    acb_add(t, f1, f2, prec); acb_mul(S, c, t, prec);
    /* (sqrt3/6)(bB + i)(f1 - f2) */
    acb_onei(c); acb_add(c, c, bB, prec); acb_mul_arb(c, c, sq3, prec); acb_div_ui(c, c, 6, prec);
    acb_sub(t, f1, f2, prec); acb_addmul(S, c, t, prec);
    /* 5i/(2 bB) */
    acb_onei(c); acb_mul_ui(c, c, 5, prec); acb_div(c, c, bB, prec); acb_mul_2exp_si(c, c, -1);
    acb_add(S, S, c, prec);
    /* (bB^2/12 - i bB/3 - 1/3) fm */
    acb_sqr(c, bB, prec); acb_sub_ui(c, c, 4, prec); acb_div_ui(c, c, 12, prec);
    acb_mul_onei(t, bB); acb_div_ui(t, t, 3, prec); acb_sub(c, c, t, prec);
    acb_addmul(S, c, fm, prec);
    /* (3 i bB/8)(b/h) */
    acb_mul_onei(S, S); acb_mul(S, S, bB, prec); acb_mul_ui(S, S, 3, prec); acb_mul_2exp_si(S, S, -3);
    acb_mul_arb(F, S, bh, prec);
    acb_clear(om); acb_clear(z); acb_clear(zc); acb_clear(w); acb_clear(f1); acb_clear(f2); acb_clear(fm);
    acb_clear(c); acb_clear(S); acb_clear(t); arb_clear(sq3);
}

/* the plane's dmu(s) for the point's membrane: shear -(9/16)(b/h) e^s E_4(s),
   bending at bB^3 = -i kappa s (kappa = 1 alone, 8(1+C)/(3 EB) with shear) */
static void
_plane_dmu(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    acb_t four, e, bB;
    arb_t bh, k;
    acb_init(four); acb_init(e); acb_init(bB); arb_init(bh); arb_init(k);
    arb_set_fmpq(bh, p->b, prec);
    time_arb_div_fmpq(bh, bh, p->h, prec);
    acb_zero(F);
    if (p->model != CAPMOB_MODEL_BENDING)
    {
        acb_set_si(four, 4);
        acb_hypgeom_expint(F, four, s, prec);
        acb_exp(e, s, prec);
        acb_mul(F, F, e, prec);
        acb_mul_arb(F, F, bh, prec);
        acb_mul_si(F, F, -9, prec);
        acb_div_si(F, F, 16, prec);             /* -(9/16)(b/h) */
    }
    if (p->model != CAPMOB_MODEL_SHEAR)
    {
        arb_one(k);
        if (p->model == CAPMOB_MODEL_BOTH)
        {
            arb_set_fmpq(k, p->C, prec);
            arb_add_ui(k, k, 1, prec);
            arb_mul_ui(k, k, 8, prec);
            time_arb_div_fmpq(k, k, p->EB, prec);
            arb_div_ui(k, k, 3, prec);
        }
        acb_mul_arb(bB, s, k, prec);
        acb_mul_onei(bB, bB);
        acb_neg(bB, bB);
        acb_root_ui(bB, bB, 3, prec);
        _bending_plane(e, bh, bB, prec);
        acb_add(F, F, e, prec);
    }
    acb_clear(four); acb_clear(e); acb_clear(bB); arb_clear(bh); arb_clear(k);
}

static void
_planar_kernel_F(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    _plane_dmu(F, p, s, prec);
}

static void
_planar_step_F(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    _plane_dmu(F, p, s, prec);
    acb_div(F, F, s, prec);
}

static void
_planar_integral_F(acb_t F, const capmob_time_point_t p, const acb_t s, slong prec)
{
    _plane_dmu(F, p, s, prec);
    acb_div(F, F, s, prec);
    acb_div(F, F, s, prec);
}

/* the bending plane against capmob's frequency domain (planar-self at real
   betaB: the transcription above), then the time response of every
   membrane against Talbot on these transforms: kernel, step and the MSD
   (1 + (1/tau) L^-1[dmu/s^2]) */
static void
check_planar_models(void)
{
    capmob_time_point_t p;
    capmob_point_t q;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t v, w, bB;
    arb_t r, f, tau, d, bh;
    slong prec = 200;
    int model, j, k;
    const char *taus[3] = { "1/2", "3", "40" };
    const int whats[3] = { CAPMOB_TIME_KERNEL, CAPMOB_TIME_STEP, CAPMOB_TIME_MSD };
    const transform_t Fs[3] = { _planar_kernel_F, _planar_step_F, _planar_integral_F };
    capmob_time_point_init(p); capmob_point_init(q); capmob_tol_init(tol); capmob_info_init(info);
    acb_init(v); acb_init(w); acb_init(bB); arb_init(r); arb_init(f); arb_init(tau); arb_init(d); arb_init(bh);
    capmob_tol_set_digits(tol, 30);
    fmpq_set_si(q->b, 1, 10);
    fmpq_set_si(q->h, 1, 5);
    fmpq_one(q->C);
    fmpq_set_si(q->betaB, 7, 5);
    q->has_betaB = 1;
    CHECK(capmob_eval(v, info, CAPMOB_PLANAR_SELF, q, tol) == CAPMOB_OK, "planar-self betaB=7/5: %s", info->reason);
    arb_set_si(bh, 1);
    arb_div_si(bh, bh, 2, prec);
    acb_set_si(bB, 7);
    acb_div_si(bB, bB, 5, prec);
    _bending_plane(w, bh, bB, prec);
    CHECK(acb_overlaps(v, w), "the bending plane at betaB = 7/5: capmob %s + i %s, written out here %s + i %s",
          arb_get_str(acb_realref(v), 20, 0), arb_get_str(acb_imagref(v), 20, 0),
          arb_get_str(acb_realref(w), 20, 0), arb_get_str(acb_imagref(w), 20, 0));
    for (model = 0; model < 3; model++)
        for (k = 0; k < 3; k++)
            for (j = 0; j < 3; j++)
            {
                _tp(p, model, 10, taus[j]);
                arb_set_fmpq(tau, p->tau, prec);
                _talbot(f, Fs[k], p, tau, 36, prec);
                if (whats[k] == CAPMOB_TIME_MSD)
                {
                    arb_div(f, f, tau, prec);
                    arb_add_ui(f, f, 1, prec);
                }
                CHECK(capmob_time_planar(r, info, whats[k], p, tol) == CAPMOB_OK, "planar %s %s: %s",
                      mname[model], capmob_time_quantity_name(whats[k]), info->reason);
                arb_sub(d, r, f, prec);
                CHECK(arf_cmpabs_2exp_si(arb_midref(d), -50) < 0, "%s plane %s at tau=%s: %s, Talbot %s",
                      mname[model], capmob_time_quantity_name(whats[k]), taus[j], arb_get_str(r, 25, 0),
                      arb_get_str(f, 25, 0));
            }
    /* max_prec is honoured: 30 digits cannot be met at 64 bits */
    _tp(p, CAPMOB_MODEL_BENDING, 10, "1");
    tol->max_prec = 64;
    CHECK(capmob_time_planar(r, info, CAPMOB_TIME_STEP, p, tol) == CAPMOB_ERR_TOLERANCE && arb_is_finite(r),
          "the bending plane at max_prec 64 bits: %s", info->reason);
    tol->max_prec = 0;
    /* the sphere's step (by Euler-Maclaurin) approaches the bending and the
       shear-and-bending planes: the gap at tau = 1 falls by about 10 from
       b = 1e-4 to 1e-5 */
    for (model = CAPMOB_MODEL_BENDING; model <= CAPMOB_MODEL_BOTH; model++)
    {
        arb_t g4;
        arb_init(g4);
        for (j = 0; j < 2; j++)
        {
            _tp(p, model, j == 0 ? 10000 : 100000, "1");
            CHECK(_time(r, CAPMOB_TIME_STEP, p, 20) == CAPMOB_OK
                  && capmob_time_planar(f, info, CAPMOB_TIME_STEP, p, tol) == CAPMOB_OK,
                  "%s step at b = 1e-%d", mname[model], 4 + j);
            arb_sub(d, r, f, prec);
            arb_abs(d, d);
            if (j == 0)
                arb_set(g4, d);
        }
        arb_div(d, g4, d, prec);
        CHECK(arf_cmp_si(arb_midref(d), 5) > 0 && arf_cmp_si(arb_midref(d), 20) < 0,
              "%s: the gap to the plane fell by %s from b = 1e-4 to 1e-5, not about 10", mname[model],
              arb_get_str(d, 10, 0));
        arb_clear(g4);
    }
    capmob_time_point_clear(p); capmob_point_clear(q); capmob_tol_clear(tol); capmob_info_clear(info);
    acb_clear(v); acb_clear(w); acb_clear(bB); arb_clear(r); arb_clear(f); arb_clear(tau); arb_clear(d); arb_clear(bh);
}

static void
check_planar(void)
{
    capmob_time_point_t p;
    capmob_tol_t tol;
    capmob_info_t info;
    arb_t r, f, tau, d, prev, gap, lo, hi;
    slong prec = 200, bden;
    int j;
    const char *taus[3] = { "1/2", "3", "40" };
    capmob_time_point_init(p); capmob_tol_init(tol); capmob_info_init(info);
    arb_init(r); arb_init(f); arb_init(tau); arb_init(d); arb_init(prev); arb_init(gap); arb_init(lo); arb_init(hi);
    for (j = 0; j < 3; j++)
    {
        _tp(p, CAPMOB_MODEL_SHEAR, 10, taus[j]);
        arb_set_fmpq(tau, p->tau, prec);
        _talbot(f, _planar_F, p, tau, 36, prec);
        CHECK(capmob_time_planar(r, info, CAPMOB_TIME_STEP, p, tol) == CAPMOB_OK, "planar step: %s", info->reason);
        arb_sub(d, r, f, prec);
        CHECK(arf_cmpabs_2exp_si(arb_midref(d), -50) < 0, "planar step at tau=%s: %s, Talbot %s", taus[j],
              arb_get_str(r, 25, 0), arb_get_str(f, 25, 0));
    }
    /* the sphere's step approaches the plane's: the gap at tau = 1 falls by
       about 10 with each factor 10 in b */
    arb_zero(prev);
    for (bden = 1000; bden <= 10000; bden *= 10)
    {
        _tp(p, CAPMOB_MODEL_SHEAR, bden, "1");
        CHECK(_time(r, CAPMOB_TIME_STEP, p, 20) == CAPMOB_OK, "sphere step at b = 1/%ld", (long) bden);
        capmob_time_planar(f, info, CAPMOB_TIME_STEP, p, tol);
        arb_sub(gap, r, f, prec);
        arb_abs(gap, gap);
        if (bden > 1000)
        {
            arb_div(d, prev, gap, prec);
            arb_set_si(lo, 5);
            arb_set_si(hi, 20);
            CHECK(arb_gt(d, lo) && arb_lt(d, hi), "b = 1/%ld: the gap to the plane fell by %s, not about 10",
                  (long) bden, arb_get_str(d, 10, 0));
        }
        arb_set(prev, gap);
    }
    capmob_time_point_clear(p); capmob_tol_clear(tol); capmob_info_clear(info);
    arb_clear(r); arb_clear(f); arb_clear(tau); arb_clear(d); arb_clear(prev); arb_clear(gap); arb_clear(lo); arb_clear(hi);
}

/* 8. physical inputs (docs/physical-units.md): a point in SI units against
   the reduced point this file computes itself, times mu0 = 1/(6 pi eta b~)
   (and 1/T, 2 kB T_K t), for shear, bending and both */
static void
check_physical(void)
{
    capmob_point_t P;
    capmob_time_point_t R;
    capmob_tol_t tol;
    capmob_info_t info;
    acb_t zp, s;
    arb_t zr, f, w;
    fmpq_t a, b, h, C, eta, kS, kB, t, TK, T, u;
    int m, q;
    slong prec = 192;
    capmob_point_init(P); capmob_time_point_init(R); capmob_tol_init(tol); capmob_info_init(info);
    acb_init(zp); acb_init(s); arb_init(zr); arb_init(f); arb_init(w);
    fmpq_init(a); fmpq_init(b); fmpq_init(h); fmpq_init(C); fmpq_init(eta); fmpq_init(kS); fmpq_init(kB);
    fmpq_init(t); fmpq_init(TK); fmpq_init(T); fmpq_init(u);
    capmob_parse_rational(a, "5e-6", NULL, 0);
    capmob_parse_rational(b, "4e-7", NULL, 0);
    capmob_parse_rational(h, "1.3e-6", NULL, 0);
    capmob_parse_rational(C, "3/2", NULL, 0);
    capmob_parse_rational(eta, "1.2e-3", NULL, 0);
    capmob_parse_rational(t, "7e-4", NULL, 0);
    capmob_parse_rational(TK, "310", NULL, 0);
    capmob_tol_set_digits(tol, 25);
    for (m = 0; m < 3; m++)
    {
        capmob_parse_rational(kS, m == CAPMOB_MODEL_BENDING ? "0" : "4e-6", NULL, 0);
        capmob_parse_rational(kB, m == CAPMOB_MODEL_SHEAR ? "0" : "3e-19", NULL, 0);
        /* the reduced point: b/a, h/a, E_B = kB/(kS h~^2), tau = t/T */
        fmpq_div(R->b, b, a);
        fmpq_div(R->h, h, a);
        fmpq_set(R->C, C);
        R->model = m;
        R->tau_inf = 0;
        fmpq_zero(R->EB);
        if (m == CAPMOB_MODEL_BOTH)
            fmpq_mul(u, h, h), fmpq_mul(u, u, kS), fmpq_div(R->EB, kB, u);
        if (m == CAPMOB_MODEL_BENDING)
            fmpq_mul(T, h, h), fmpq_mul(T, T, h), fmpq_mul(T, T, eta), fmpq_mul_ui(T, T, 32), fmpq_div(T, T, kB);
        else
            fmpq_add_si(u, C, 1), fmpq_mul(T, eta, h), fmpq_mul_ui(T, T, 12), fmpq_div(T, T, u), fmpq_div(T, T, kS);
        fmpq_div(R->tau, t, T);
        for (q = CAPMOB_SELF_KERNEL; q < CAPMOB_NUM_QUANTITIES; q++)
        {
            capmob_point_clear(P);
            capmob_point_init(P);
            capmob_point_set_physical_time(P, a, b, h, C, eta, kS, kB, t, q == CAPMOB_SELF_MSD ? TK : NULL);
            CHECK(capmob_eval(zp, info, q, P, tol) == CAPMOB_OK, "physical %s: %s", capmob_quantity_name(q), info->reason);
            CHECK(capmob_time_eval(zr, info, CAPMOB_TIME_OF(q), R, tol) == CAPMOB_OK, "reduced %s", capmob_quantity_name(q));
            /* the physical factor, from this file's own formulas */
            arb_const_pi(f, prec);
            arb_mul_ui(f, f, 6, prec);
            arb_set_fmpq(w, eta, prec); arb_mul(f, f, w, prec);
            arb_set_fmpq(w, b, prec); arb_mul(f, f, w, prec);
            arb_inv(f, f, prec);                                  /* mu0 */
            if (q == CAPMOB_SELF_KERNEL)
                arb_set_fmpq(w, T, prec), arb_div(f, f, w, prec);
            if (q == CAPMOB_SELF_MSD)
            {
                fmpq_set_si(u, 1380649, 1);
                arb_set_fmpq(w, u, prec);
                arb_mul_2exp_si(w, w, 1);
                arb_mul(f, f, w, prec);
                arb_set_str(w, "1e-29", prec);                    /* kB = 1380649e-29 J/K */
                arb_mul(f, f, w, prec);
                arb_set_fmpq(w, TK, prec); arb_mul(f, f, w, prec);
                arb_set_fmpq(w, t, prec); arb_mul(f, f, w, prec);
            }
            if (q == CAPMOB_SELF_MSD_EXPONENT)
                arb_one(f);
            CHECK(arb_overlaps(zr, acb_realref(zp)) && arb_rel_accuracy_bits(zr) > 70,
                  "%s model %d: from SI %s, reduced here %s", capmob_quantity_name(q), m,
                  arb_get_str(acb_realref(zp), 25, 0), arb_get_str(zr, 25, 0));
            capmob_physical_scale(s, q, P, prec);
            CHECK(arb_overlaps(acb_realref(s), f) && arb_is_zero(acb_imagref(s))
                  && arb_rel_accuracy_bits(acb_realref(s)) > 150 && !strcmp(capmob_physical_unit(q),
                  q == CAPMOB_SELF_KERNEL ? "kg^-1" : q == CAPMOB_SELF_STEP ? "s/kg" : q == CAPMOB_SELF_MSD ? "m^2" : "1"),
                  "%s: physical factor %s against %s", capmob_quantity_name(q), arb_get_str(acb_realref(s), 20, 0),
                  arb_get_str(f, 20, 0));
        }
    }
    capmob_point_clear(P); capmob_time_point_clear(R); capmob_tol_clear(tol); capmob_info_clear(info);
    acb_clear(zp); acb_clear(s); arb_clear(zr); arb_clear(f); arb_clear(w);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(h); fmpq_clear(C); fmpq_clear(eta); fmpq_clear(kS); fmpq_clear(kB);
    fmpq_clear(t); fmpq_clear(TK); fmpq_clear(T); fmpq_clear(u);
}

/* 9. the pieces of the tail bound (docs/time-domain.md, "Pieces"): a tiny
   E_B, where the leading terms dominate only past n ~ 4000, the bound at
   N = 30 and 100 is finite and covers the true remainder */
static void
check_tail_pieces(void)
{
    capmob_time_point_t p;
    time_modes_t M;
    arb_t full;
    mag_t tb, err;
    fmpq_t a0, c0;
    const slong Ns[2] = { 30, 100 };
    int i, w;
    slong prec = 256;
    capmob_time_point_init(p); time_modes_init(M);
    arb_init(full);
    mag_init(tb); mag_init(err); fmpq_init(a0); fmpq_init(c0);
    _tp(p, CAPMOB_MODEL_BOTH, 10, "1");
    fmpq_set_si(p->EB, 1, 1000000);
    fmpq_mul_2exp(a0, p->h, 2);                      /* 4 B h, B = 1 */
    fmpq_mul(c0, p->h, p->h); fmpq_mul(c0, c0, p->h); fmpq_mul(c0, c0, p->EB); fmpq_mul_si(c0, c0, 6);
    time_modes_set(M, p->C, a0, c0, p->h);
    for (w = 0; w < 2; w++)
    {
        CHECK(_time(full, w == 0 ? CAPMOB_TIME_KERNEL : CAPMOB_TIME_STEP, p, 60) == CAPMOB_OK, "full value");
        for (i = 0; i < 2; i++)
        {
            _remainder(err, tb, full, M, p, w == 0 ? TIME_KERNEL : TIME_STEP, Ns[i], prec);
            CHECK(mag_is_finite(tb) && mag_cmp(err, tb) <= 0, "E_B = 1e-6 %s N=%ld: remainder %g, bound %g",
                  w == 0 ? "kernel" : "step", (long) Ns[i], mag_get_d(err), mag_get_d(tb));
        }
    }
    capmob_time_point_clear(p); time_modes_clear(M);
    arb_clear(full);
    mag_clear(tb); mag_clear(err); fmpq_clear(a0); fmpq_clear(c0);
}

/* 10. the leading coefficient q2 = 2 (2n-1)^3 (2n+1)^2 (2n+3)^3, exactly, for
   every membrane (docs/time-domain.md): no mode loses its s^2 term */
static void
check_q2(void)
{
    time_modes_t M;
    fmpq_poly_t e, f;
    fmpq_t C, a0, c0, h;
    int k;
    time_modes_init(M); fmpq_poly_init(e); fmpq_poly_init(f);
    fmpq_init(C); fmpq_init(a0); fmpq_init(c0); fmpq_init(h);
    fmpq_poly_set_si(e, 2);
    for (k = 0; k < 8; k++)
    {
        fmpq_poly_zero(f);
        fmpq_poly_set_coeff_si(f, 1, 2);
        fmpq_poly_set_coeff_si(f, 0, k < 3 ? -1 : k < 5 ? 1 : 3);   /* 2n-1 three times, 2n+1 twice, 2n+3 three times */
        fmpq_poly_mul(e, e, f);
    }
    for (k = 0; k < 3; k++)
    {
        fmpq_set_si(C, k, 1);
        fmpq_set_si(h, 1, 5 + k);
        fmpq_set_si(a0, k == 1 ? 0 : 3, 7);
        fmpq_set_si(c0, k == 0 ? 0 : 1, 1000);
        time_modes_set(M, C, a0, c0, h);
        CHECK(fmpq_poly_equal(M->q[2], e), "q2 of membrane %d is not 2 (2n-1)^3 (2n+1)^2 (2n+3)^3", k);
    }
    time_modes_clear(M); fmpq_poly_clear(e); fmpq_poly_clear(f);
    fmpq_clear(C); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h);
}

/* 11. near the plane (docs/time-domain.md, Euler-Maclaurin): against the
   direct sum at b = 1/500, every quantity and model, the balls overlapping;
   at b = 1/10000 (where the direct sum is dear) against Talbot's inversion
   of the frequency domain, and 20 digits containing 40 */
static void
check_em(void)
{
    const int whats[3] = { CAPMOB_TIME_KERNEL, CAPMOB_TIME_STEP, CAPMOB_TIME_MSD };  /* the exponent's parts */
    const char *taus[4] = { "1/1000", "1", "100", "inf" };
    capmob_time_point_t p;
    arb_t r, d, r40;
    int model, k, t, m1, m2, em = 0;
    capmob_time_point_init(p);
    arb_init(r); arb_init(d); arb_init(r40);
    for (model = 0; model < 3; model++)
        for (k = 0; k < 3; k++)
            for (t = 0; t < 4; t++)
            {
                if (t == 3 && whats[k] != CAPMOB_TIME_STEP && whats[k] != CAPMOB_TIME_MSD)
                    continue;                        /* exact there */
                _tp(p, model, 500, taus[t]);
                CHECK(_time_method(r, &m1, whats[k], p, 30, CAPMOB_METHOD_AUTO) == CAPMOB_OK
                      && _time_method(d, &m2, whats[k], p, 30, CAPMOB_METHOD_DIRECT) == CAPMOB_OK
                      && m2 == CAPMOB_METHOD_DIRECT && arb_overlaps(r, d),
                      "%s %s tau=%s b=1/500: %s, direct %s", mname[model], capmob_time_quantity_name(whats[k]),
                      taus[t], arb_get_str(r, 25, 0), arb_get_str(d, 25, 0));
                em += m1 == CAPMOB_METHOD_EULER_MACLAURIN;
            }
    /* most of them must have been summed by Euler-Maclaurin, or this checks nothing */
    CHECK(em >= 24, "only %d of the b = 1/500 values used Euler-Maclaurin", em);
    /* the direct sum of the exponent, whose radius is several times its
       parts' tails: it once doubled the precision forever with the tail
       below the threshold (max_prec 4000 here makes that a quick failure) */
    {
        capmob_tol_t tol;
        capmob_info_t info;
        capmob_tol_init(tol); capmob_info_init(info);
        capmob_tol_set_digits(tol, 20);
        tol->method = CAPMOB_METHOD_DIRECT;
        tol->max_prec = 4000;
        _tp(p, CAPMOB_MODEL_BENDING, 1000, "1");
        CHECK(capmob_time_eval(r, info, CAPMOB_TIME_MSD_EXPONENT, p, tol) == CAPMOB_OK
              && _time_method(d, &m1, CAPMOB_TIME_MSD_EXPONENT, p, 30, CAPMOB_METHOD_AUTO) == CAPMOB_OK
              && arb_overlaps(r, d), "bending exponent b=1/1000, 20 digits direct: %s (%s)", arb_get_str(r, 25, 0),
              info->reason);
        capmob_tol_clear(tol); capmob_info_clear(info);
    }
    for (model = 0; model < 3; model++)
    {
        check_talbot(model, 10000, "1");
        _tp(p, model, 10000, "3");
        CHECK(_time_method(r, &m1, CAPMOB_TIME_MSD, p, 20, CAPMOB_METHOD_AUTO) == CAPMOB_OK
              && m1 == CAPMOB_METHOD_EULER_MACLAURIN, "%s msd b=1/10000, 20 digits: not by Euler-Maclaurin",
              mname[model]);
        CHECK(_time_method(r40, &m2, CAPMOB_TIME_MSD, p, 40, CAPMOB_METHOD_AUTO) == CAPMOB_OK
              && arb_contains(r, r40), "%s msd b=1/10000: 20 digits %s do not contain 40 digits %s",
              mname[model], arb_get_str(r, 25, 0), arb_get_str(r40, 45, 0));
        /* b = 1e-6 (3.7e7 modes; Talbot there costs seconds): two tolerances,
           which take other rectangles, node counts and m */
        _tp(p, model, 1000000, "1/10");
        CHECK(_time_method(r, &m1, CAPMOB_TIME_STEP, p, 20, CAPMOB_METHOD_AUTO) == CAPMOB_OK
              && m1 == CAPMOB_METHOD_EULER_MACLAURIN
              && _time_method(r40, &m2, CAPMOB_TIME_STEP, p, 40, CAPMOB_METHOD_AUTO) == CAPMOB_OK
              && arb_contains(r, r40), "%s step b=1e-6: 20 digits %s, 40 digits %s", mname[model],
              arb_get_str(r, 25, 0), arb_get_str(r40, 45, 0));
        /* the ends of the tau range at b = 1e-6, 30 digits: the step at
           tau = 1e-3 (shear with bending's second pass once met its fast
           pole's disc bound times the Bernoulli factors, 1e35 at m = 31)
           and the MSD at tau = 1e3 (its integral 17 times its goal was
           refused, and the direct sum refused 4e7 modes), and the step at
           tau = 1e3 (shear with bending's chain: F, F_slow, F_none).
           Overlap, not containment: a second pass can leave the 30 digits
           narrower */
        for (t = 0; t < 3; t++)
        {
            int w = t == 1 ? CAPMOB_TIME_MSD : CAPMOB_TIME_STEP;
            _tp(p, model, 1000000, t == 0 ? "1/1000" : "1000");
            CHECK(_time_method(r, &m1, w, p, 30, CAPMOB_METHOD_AUTO) == CAPMOB_OK
                  && m1 == CAPMOB_METHOD_EULER_MACLAURIN
                  && _time_method(r40, &m2, w, p, 40, CAPMOB_METHOD_AUTO) == CAPMOB_OK
                  && arb_overlaps(r, r40), "%s %s tau=%s b=1e-6: 30 digits %s, 40 digits %s", mname[model],
                  capmob_time_quantity_name(w), t == 0 ? "1/1000" : "1000", arb_get_str(r, 50, ARB_STR_MORE),
                  arb_get_str(r40, 45, 0));
        }
    }
    capmob_time_point_clear(p);
    arb_clear(r); arb_clear(d); arb_clear(r40);
}

/* 12. the fast pole's split (docs/time-domain.md, "The fast pole"): at
   b = 1e-6, h = 2b, shear with bending, F = F_slow + F_fast at real and
   complex n past the split (an identity between two formulas: F's divided
   differences over both poles, F_slow's over the slow one and T_j), and the
   bound phi of |F_fast| on a real segment above |F_fast| at its points */
static void
check_split(void)
{
    const slong pts[4][2] = { { 5000000, 0 }, { 6000000, 1000000 }, { 12000000, 2500000 }, { 30000000, 4000000 } };
    const char *taus[3] = { "1", "1/10", "7" };
    time_modes_t M;
    fmpq_t C, a0, c0, h, tq;
    acb_t z, F, Fs, Ff, Fp, t;
    arb_t tau;
    mag_t phi, m;
    int what, k, i, q;
    time_modes_init(M);
    fmpq_init(C); fmpq_init(a0); fmpq_init(c0); fmpq_init(h); fmpq_init(tq);
    acb_init(z); acb_init(F); acb_init(Fs); acb_init(Ff); acb_init(Fp); acb_init(t);
    arb_init(tau); mag_init(phi); mag_init(m);
    fmpq_one(C);
    fmpq_set_si(h, 2, 1000000);
    fmpq_set_si(a0, 8, 1000000);                     /* 4 B h, B = 2/(1+C) = 1 */
    fmpq_mul(c0, h, h);
    fmpq_mul(c0, c0, h);
    fmpq_mul_2exp(c0, c0, 2);                        /* 6 B E_B h^3 = 4 h^3 at E_B = 2/3 */
    time_modes_set(M, C, a0, c0, h);
    for (what = 0; what < 3; what++)
        for (q = 0; q < 3; q++)
        {
            capmob_parse_rational(tq, taus[q], NULL, 0);
            arb_set_fmpq(tau, tq, 256);
            for (k = 0; k < 4; k++)
            {
                acb_set_si_si(z, pts[k][0], pts[k][1]);
                CHECK(time_em_parts(F, Fs, Ff, phi, M, what, tau, z, pts[k][0], 2 * pts[k][0], 256),
                      "split what=%d tau=%s at %ld + %ld i: not finite", what, taus[q], (long) pts[k][0],
                      (long) pts[k][1]);
                acb_add(t, Fs, Ff, 256);
                CHECK(acb_overlaps(t, F), "split what=%d tau=%s at %ld + %ld i: F_slow + F_fast %s, F %s (real parts)", what,
                      taus[q], (long) pts[k][0], (long) pts[k][1], arb_get_str(acb_realref(t), 20, 0), arb_get_str(acb_realref(F), 20, 0));
                /* phi bounds |F_fast| at real points of [A, 2A] */
                for (i = 0; i <= 4; i++)
                {
                    acb_set_si(z, pts[k][0] + i * pts[k][0] / 4);
                    CHECK(time_em_parts(Fp, Fs, Ff, m, M, what, tau, z, pts[k][0], 2 * pts[k][0], 256),
                          "split what=%d: not finite at a real point", what);
                    acb_get_mag(m, Ff);
                    CHECK(mag_cmp(m, phi) <= 0, "split what=%d tau=%s: |F_fast(%ld)| = %.3e above phi = %.3e",
                          what, taus[q], (long) (pts[k][0] + i * pts[k][0] / 4), mag_get_d(m), mag_get_d(phi));
                }
            }
        }
    time_modes_clear(M);
    fmpq_clear(C); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h); fmpq_clear(tq);
    acb_clear(z); acb_clear(F); acb_clear(Fs); acb_clear(Ff); acb_clear(Fp); acb_clear(t);
    arb_clear(tau); mag_clear(phi); mag_clear(m);
}

/* 12b. both poles dead (docs/time-domain.md, "Both poles dead"): at
   b = 1e-6, h = 2b, tau = 1000, where both poles are far left of 0, F and
   F_none (the rational part, both exponentials dropped) must differ by at
   most the Hermite-Genocchi bound of F_exp at real and complex n, that
   bound must be tiny there (or the check would say nothing), and the
   segment bound phi must hold at five points of its segment; for shear
   with bending (two poles) and bending alone (one) */
static void
check_none(void)
{
    const slong pts[4][2] = { { 2000000, 0 }, { 3000000, 400000 }, { 10000000, 2000000 }, { 30000000, 0 } };
    time_modes_t M;
    fmpq_t C, a0, c0, h;
    acb_t z, F, Fn, Fp, d;
    arb_t tau;
    mag_t phi, bz, m;
    int what, k, i, model;
    time_modes_init(M);
    fmpq_init(C); fmpq_init(a0); fmpq_init(c0); fmpq_init(h);
    acb_init(z); acb_init(F); acb_init(Fn); acb_init(Fp); acb_init(d);
    arb_init(tau); mag_init(phi); mag_init(bz); mag_init(m);
    fmpq_one(C);
    fmpq_set_si(h, 2, 1000000);
    arb_set_si(tau, 1000);
    for (model = 0; model < 2; model++)
    {
        fmpq_mul(c0, h, h);
        fmpq_mul(c0, c0, h);
        if (model == 0)
        {
            fmpq_set_si(a0, 8, 1000000);             /* 4 B h, B = 1 */
            fmpq_mul_2exp(c0, c0, 2);                /* 6 B E_B h^3 at E_B = 2/3 */
        }
        else
        {
            fmpq_zero(a0);                           /* bending alone: 32 h^3 */
            fmpq_mul_2exp(c0, c0, 5);
        }
        time_modes_set(M, C, a0, c0, h);
        for (what = 0; what < 3; what++)
            for (k = 0; k < 4; k++)
            {
                acb_set_si_si(z, pts[k][0], pts[k][1]);
                CHECK(time_em_parts_none(F, Fn, bz, phi, M, what, tau, z, pts[k][0], 2 * pts[k][0], 256),
                      "none model=%d what=%d at %ld + %ld i: not finite", model, what, (long) pts[k][0],
                      (long) pts[k][1]);
                acb_set(d, Fn);
                acb_add_error_mag(d, bz);
                CHECK(acb_overlaps(F, d) && mag_cmp_2exp_si(bz, -100) < 0,
                      "none model=%d what=%d at %ld + %ld i: F = %s, F_none = %s, bound 2^%.1f", model, what,
                      (long) pts[k][0], (long) pts[k][1], arb_get_str(acb_realref(F), 30, 0),
                      arb_get_str(acb_realref(Fn), 30, 0), mag_get_d_log2_approx(bz));
                for (i = 0; i <= 4; i++)
                {
                    acb_set_si(z, pts[k][0] + i * pts[k][0] / 4);
                    CHECK(time_em_parts_none(Fp, Fn, bz, m, M, what, tau, z, pts[k][0], 2 * pts[k][0], 256),
                          "none model=%d what=%d: not finite at a real point", model, what);
                    acb_set(d, Fn);
                    acb_add_error_mag(d, phi);
                    CHECK(acb_overlaps(Fp, d), "none model=%d what=%d: F(%ld) = %s, F_none + phi %s", model, what,
                          (long) (pts[k][0] + i * pts[k][0] / 4), arb_get_str(acb_realref(Fp), 30, 0),
                          arb_get_str(acb_realref(d), 30, 0));
                }
            }
    }
    /* shear with bending at tau = 1, n = 6e6..1.2e7: the bending pole is
       dead (x1 < -1900) but the shear pole is not (x2 ~ -24..-48), so
       F_exp is seen: F and F_none apart, and within the bound */
    {
        const slong q[3][2] = { { 6000000, 0 }, { 6000000, 1000000 }, { 12000000, 0 } };
        fmpq_set_si(a0, 8, 1000000);
        fmpq_mul(c0, h, h);
        fmpq_mul(c0, c0, h);
        fmpq_mul_2exp(c0, c0, 2);
        time_modes_set(M, C, a0, c0, h);
        arb_one(tau);
        for (what = 0; what < 3; what++)
            for (k = 0; k < 3; k++)
            {
                acb_set_si_si(z, q[k][0], q[k][1]);
                CHECK(time_em_parts_none(F, Fn, bz, phi, M, what, tau, z, q[k][0], 2 * q[k][0], 256),
                      "none tau=1 what=%d at %ld + %ld i: not finite", what, (long) q[k][0], (long) q[k][1]);
                acb_set(d, Fn);
                acb_add_error_mag(d, bz);
                CHECK(!acb_overlaps(F, Fn) && acb_overlaps(F, d),
                      "none tau=1 what=%d at %ld + %ld i: F = %s, F_none = %s, bound 2^%.1f", what,
                      (long) q[k][0], (long) q[k][1], arb_get_str(acb_realref(F), 30, 0),
                      arb_get_str(acb_realref(Fn), 30, 0), mag_get_d_log2_approx(bz));
            }
    }
    time_modes_clear(M);
    fmpq_clear(C); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h);
    acb_clear(z); acb_clear(F); acb_clear(Fn); acb_clear(Fp); acb_clear(d);
    arb_clear(tau); mag_clear(phi); mag_clear(bz); mag_clear(m);
}

/* 12c. the pieces of an Euler-Maclaurin sum against their own bounds: at
   b = 1e-6, h = 2b, for shear with bending at tau = 1e3 (the chain F,
   F_slow, F_none) and tau = 1 (F, F_slow), and bending alone at tau = 1e3
   (F, F_none), at five real points of every piece the summand its boxes
   bound must lie within M_j, and F within phi_j of it: a piece given the
   wrong summand fails here, where the sum's value (F at the nodes and the
   ends) would not show it */
/* the boundary of [X0, X1] x [-H, H] (its upper half: f is real), K
   boxes a side as em.c's rectangles, each through time_em_no_zero with the
   index a: 1 when every box passes */
static int
_boundary_passes(const fmpq_poly_t f, slong a, slong X0, slong X1, slong H, slong K)
{
    acb_t z;
    slong k;
    int side, ok = 1;
    acb_init(z);
    for (k = 0; k < K && ok; k++)
    {
        arb_set_si(acb_realref(z), 2 * k + 1);
        arb_mul_si(acb_realref(z), acb_realref(z), X1 - X0, 64);
        arb_div_si(acb_realref(z), acb_realref(z), 2 * K, 64);
        arb_add_si(acb_realref(z), acb_realref(z), X0, 64);
        mag_set_ui(arb_radref(acb_realref(z)), (ulong) ((X1 - X0) / (2 * K) + 1));
        arb_set_si(acb_imagref(z), H);
        ok = time_em_no_zero(f, a, z, 64);
    }
    for (side = 0; side < 2 && ok; side++)
        for (k = 0; k < K && ok; k++)
        {
            arb_set_si(acb_realref(z), side ? X1 : X0);
            arb_set_si(acb_imagref(z), (2 * k + 1) * H);
            arb_div_si(acb_imagref(z), acb_imagref(z), 2 * K, 64);
            mag_set_ui(arb_radref(acb_imagref(z)), (ulong) (H / (2 * K) + 1));
            ok = time_em_no_zero(f, a, z, 64);
        }
    acb_clear(z);
    return ok;
}

/* 12. the zero exclusion of the checks that make F_slow and F_none
   analytic on a rectangle (em.c, _no_zero; docs "On a wide box"): for
   f = ((n - x0)^2 + y0^2) g(n), g's roots near 1 and near 1/b as the
   modes' (-1, -3, 1e6 +- 1e5 i) and a factor -1 (a negative dominant
   coefficient), along the boundary of a rectangle holding x0 + i y0 no
   index a and no number of boxes passes (the argument principle would
   be wrong), a lone ball holding the root fails, and a rectangle away
   from both roots passes with some index (the check is not vacuous) */
static void
check_no_zero(void)
{
    fmpq_poly_t f, g;
    acb_t z;
    slong a, K, Ks[3] = { 4, 16, 64 }, x0 = 30000, y0 = 9000;
    int i, some;
    fmpq_poly_init(f); fmpq_poly_init(g); acb_init(z);
    /* g = -(n + 1)(n + 3)^2 ((n - 1e6)^2 + 1e10) */
    fmpq_poly_set_str(g, "2  1 1");
    fmpq_poly_set_str(f, "3  9 6 1");
    fmpq_poly_mul(g, g, f);
    fmpq_poly_set_str(f, "3  1010000000000 -2000000 1");
    fmpq_poly_mul(g, g, f);
    fmpq_poly_neg(g, g);
    fmpq_poly_set_coeff_si(f, 2, 1);                 /* (n - x0)^2 + y0^2 */
    fmpq_poly_set_coeff_si(f, 1, -2 * x0);
    fmpq_poly_set_coeff_si(f, 0, x0 * x0 + y0 * y0);
    fmpq_poly_mul(f, f, g);
    for (a = 0; a <= fmpq_poly_degree(f); a++)
        for (i = 0; i < 3; i++)
        {
            K = Ks[i];
            CHECK(!_boundary_passes(f, a, 16000, 48000, 14000, K),
                  "no_zero: a root inside [16000, 48000] x [-14000, 14000] passed with a = %ld, K = %ld",
                  (long) a, (long) K);
            CHECK(!_boundary_passes(f, a, 20000, 40000, 10000, K),
                  "no_zero: a root inside [20000, 40000] x [-10000, 10000] passed with a = %ld, K = %ld",
                  (long) a, (long) K);
        }
    for (a = -1; a <= fmpq_poly_degree(f); a++)
    {
        arb_set_si(acb_realref(z), x0 + 10);
        arb_set_si(acb_imagref(z), y0 - 20);
        mag_set_ui(arb_radref(acb_realref(z)), 50);
        mag_set_ui(arb_radref(acb_imagref(z)), 50);
        CHECK(!time_em_no_zero(f, a, z, 64), "no_zero: a ball holding the root passed with a = %ld", (long) a);
    }
    /* away from both roots: [100, 200] (below x0, |z| < 1e6) and
       [60000, 120000] x [-20000, 20000] */
    for (some = 0, a = 0; a <= fmpq_poly_degree(f); a++)
        some |= _boundary_passes(f, a, 100, 200, 50, 16);
    CHECK(some, "no_zero: [100, 200] x [-50, 50] refused with every index");
    for (some = 0, a = 0; a <= fmpq_poly_degree(f); a++)
        some |= _boundary_passes(f, a, 60000, 120000, 20000, 16);
    CHECK(some, "no_zero: [60000, 120000] x [-20000, 20000] refused with every index");
    fmpq_poly_clear(f); fmpq_poly_clear(g); acb_clear(z);
}

static void
check_pieces(void)
{
    const char *taus[3] = { "1000", "1", "1000" };
    time_modes_t M;
    time_em_pieces_t P;
    fmpq_t C, a0, c0, h, tq;
    acb_t z, F, G, Fs, Ff, d;
    arb_t tau, res;
    mag_t goal, phi, bz, m;
    slong j, i, n;
    int c, what, modes[3] = { 0, 0, 0 };
    time_modes_init(M);
    time_em_pieces_init(&P);
    fmpq_init(C); fmpq_init(a0); fmpq_init(c0); fmpq_init(h); fmpq_init(tq);
    acb_init(z); acb_init(F); acb_init(G); acb_init(Fs); acb_init(Ff); acb_init(d);
    arb_init(tau); arb_init(res);
    mag_init(goal); mag_init(phi); mag_init(bz); mag_init(m);
    fmpq_one(C);
    fmpq_set_si(h, 2, 1000000);
    mag_set_ui(goal, 1333334);                       /* 2^-103 4/(3b): 30 digits' goal */
    mag_mul_2exp_si(goal, goal, -103);
    for (c = 0; c < 3; c++)
    {
        fmpq_mul(c0, h, h);
        fmpq_mul(c0, c0, h);
        if (c < 2)
            fmpq_set_si(a0, 8, 1000000), fmpq_mul_2exp(c0, c0, 2);   /* both, E_B = 2/3 */
        else
            fmpq_zero(a0), fmpq_mul_2exp(c0, c0, 5);                 /* bending: 32 h^3 */
        time_modes_set(M, C, a0, c0, h);
        capmob_parse_rational(tq, taus[c], NULL, 0);
        arb_set_fmpq(tau, tq, 256);
        for (what = 1; what <= 2; what++)
        {
            CHECK(time_em_sum_pieces(res, &P, M, what, tau, 63, 37311434, goal, 127),
                  "pieces case %d what=%d: the sum failed", c, what);
            for (j = 0; j < P.J; j++)
            {
                modes[P.mode[j]]++;
                for (i = 0; i <= 4; i++)
                {
                    n = P.x[j] + i * (P.x[j + 1] - P.x[j]) / 4;
                    acb_set_si(z, n);
                    CHECK(time_em_parts_none(F, G, bz, phi, M, what, tau, z, n, n + 1, 256)
                          || P.mode[j] != 2, "pieces case %d: F_none not finite at %ld", c, (long) n);
                    if (P.mode[j] == 0)
                        acb_set(G, F);
                    else if (P.mode[j] == 1)
                    {
                        CHECK(time_em_parts(F, Fs, Ff, phi, M, what, tau, z, n, n + 1, 256),
                              "pieces case %d: F_slow not finite at %ld", c, (long) n);
                        acb_set(G, Fs);
                    }
                    acb_get_mag_lower(m, G);
                    acb_set(d, G);
                    acb_add_error_mag(d, P.phi + j);
                    CHECK(mag_cmp(m, P.M + j) <= 0 && acb_overlaps(F, d),
                          "pieces case %d what=%d piece %ld [%ld, %ld] mode %d at %ld: F = %s, summand %s, M %.3e, phi 2^%.0f",
                          c, what, (long) j, (long) P.x[j], (long) P.x[j + 1], P.mode[j], (long) n,
                          arb_get_str(acb_realref(F), 20, 0), arb_get_str(acb_realref(G), 20, 0),
                          mag_get_d(P.M + j), mag_get_d_log2_approx(P.phi + j));
                }
            }
        }
    }
    /* every summand must have been met, or this checks less than it says */
    CHECK(modes[0] > 0 && modes[1] > 0 && modes[2] > 0, "pieces: modes met %d, %d, %d", modes[0], modes[1],
          modes[2]);
    time_modes_clear(M);
    time_em_pieces_clear(&P);
    fmpq_clear(C); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h); fmpq_clear(tq);
    acb_clear(z); acb_clear(F); acb_clear(G); acb_clear(Fs); acb_clear(Ff); acb_clear(d);
    arb_clear(tau); arb_clear(res);
    mag_clear(goal); mag_clear(phi); mag_clear(bz); mag_clear(m);
}

/* 13. the stability of the modes past N0 (docs/time-domain.md): with q2
   and q0 of the membrane and q1 replaced, q1 = (n + 1)^3 is proved to share
   q2's sign past N0 = 63 (by the exact shift), (n - 500)^2 + 1 too (its
   shift has sign changes: by the intervals), and (n - 1000)(n^2 + 1),
   -(n + 1), (n - 100)(n - 200) (positive at 63) and n - 63 (0 at 63)
   are refused */
static void
check_stable(void)
{
    time_modes_t M;
    fmpq_t C, a0, c0, h;
    fmpq_poly_t q1;
    int k, want[6] = { 1, 1, 0, 0, 0, 0 };
    time_modes_init(M);
    fmpq_init(C); fmpq_init(a0); fmpq_init(c0); fmpq_init(h); fmpq_poly_init(q1);
    fmpq_one(C);
    fmpq_set_si(h, 1, 5);
    fmpq_set_si(a0, 4, 5);                           /* 4 B h, B = 1 */
    fmpq_set_si(c0, 1, 1000);
    time_modes_set(M, C, a0, c0, h);
    CHECK(time_stable_from(M, 63, 128), "the membrane's own modes past 63 are not proved stable");
    for (k = 0; k < 6; k++)
    {
        fmpq_poly_zero(q1);
        if (k == 0)
        {
            fmpq_poly_set_coeff_si(q1, 0, 1);
            fmpq_poly_set_coeff_si(q1, 1, 1);
            fmpq_poly_pow(q1, q1, 3);                /* (n + 1)^3 */
        }
        else if (k == 1)
        {
            fmpq_poly_set_coeff_si(q1, 0, 250001);
            fmpq_poly_set_coeff_si(q1, 1, -1000);
            fmpq_poly_set_coeff_si(q1, 2, 1);        /* (n - 500)^2 + 1 */
        }
        else if (k == 2)
        {
            fmpq_poly_set_coeff_si(q1, 0, -1000);
            fmpq_poly_set_coeff_si(q1, 1, 1);
            fmpq_poly_set_coeff_si(q1, 2, -1000);
            fmpq_poly_set_coeff_si(q1, 3, 1);        /* (n - 1000)(n^2 + 1) */
        }
        else if (k == 3)
        {
            fmpq_poly_set_coeff_si(q1, 0, -1);
            fmpq_poly_set_coeff_si(q1, 1, -1);       /* -(n + 1) */
        }
        else if (k == 5)
        {
            fmpq_poly_set_coeff_si(q1, 0, -63);
            fmpq_poly_set_coeff_si(q1, 1, 1);        /* n - 63: 0 at N0 itself */
        }
        else
        {
            fmpq_poly_set_coeff_si(q1, 0, 20000);
            fmpq_poly_set_coeff_si(q1, 1, -300);
            fmpq_poly_set_coeff_si(q1, 2, 1);        /* (n - 100)(n - 200): positive at 63 */
        }
        fmpq_poly_set(M->q[1], q1);
        CHECK(time_stable_from(M, 63, 128) == want[k], "q1 number %d: stability past 63 %s", k,
              want[k] ? "not proved" : "proved");
    }
    time_modes_clear(M);
    fmpq_clear(C); fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(h); fmpq_poly_clear(q1);
}

int
main(void)
{
    int model;
    for (model = 0; model < 3; model++)
    {
        check_modes(model);
        check_limits(model);
        check_talbot(model, 10, "1/2");
        check_talbot(model, 10, "3");
        check_msd(model);
        check_tail(model);
    }
    check_planar();
    check_planar_models();
    check_physical();
    check_tail_pieces();
    check_q2();
    check_em();
    check_none();
    check_no_zero();
    check_pieces();
    check_split();
    check_stable();
    return test_finish();
}
