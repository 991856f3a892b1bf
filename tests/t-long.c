/* Issue 12's counterexamples in full (label "long", built with
   -DCAPMOB_LONG_TESTS=ON; about two minutes).  Each printed a narrow, wrong
   ball before the term code formed its integers exactly:
   - self b=1e-6 h=1e-5 beta=1 at 10 digits, direct (2.6e6 terms), against the
     closed form;
   - self b=1e-7 h=3e-6 beta=1 at rel-tol 1e-3, direct, against the closed form;
   - self b=1e-7 h=3e-6 alpha=-1/100003 at rel-tol 1e-2: auto refuses (the
     closed form cannot be certified, the fallback's term limit is reached)
     and says to use the direct method, whose ball (6e6 terms) contains the
     issue's reference value -0.01052811218083 (mpmath, per-mode solve);
   - the MPFR engine, bending only at h = 1e-4, where its doubles rounded the
     integer factors past n ~ 1e4 and its imaginary part was 3e-25 off at
     25 digits, against the Arb engine. */
#include <string.h>
#include "testlib.h"

static void
_point(capmob_point_t p, const char *b, const char *h)
{
    fmpq_set_str(p->b, b, 10);
    fmpq_set_str(p->h, h, 10);
}

static int
_eval(acb_t z, capmob_info_t info, const capmob_point_t p, const char *rel, int method)
{
    capmob_tol_t tol;
    int s;
    capmob_tol_init(tol);
    fmpq_set_str(tol->rel_tol, rel, 10);
    tol->method = method;
    s = capmob_eval(z, info, CAPMOB_SELF, p, tol);
    capmob_tol_clear(tol);
    return s;
}

/* direct against the closed form at one point */
static void
_direct_vs_fraction(const char *b, const char *h, const char *rel)
{
    capmob_point_t p;
    capmob_info_t info;
    acb_t d, f;
    fmpq_t beta;
    int sd, sf;
    capmob_point_init(p); capmob_info_init(info); acb_init(d); acb_init(f); fmpq_init(beta);
    _point(p, b, h);
    fmpq_one(beta);
    capmob_point_set_beta(p, beta);
    sd = _eval(d, info, p, rel, CAPMOB_METHOD_DIRECT);
    sf = _eval(f, info, p, rel, CAPMOB_METHOD_FRACTION);
    CHECK(sd == CAPMOB_OK && sf == CAPMOB_OK && acb_overlaps(d, f),
          "self b=%s h=%s beta=1 rel-tol %s: direct %s, fraction %s", b, h, rel,
          arb_get_str(acb_realref(d), 20, 0), arb_get_str(acb_realref(f), 20, 0));
    capmob_point_clear(p); capmob_info_clear(info); acb_clear(d); acb_clear(f); fmpq_clear(beta);
}

static void
_auto_fallback(void)
{
    capmob_point_t p;
    capmob_info_t info;
    acb_t z;
    arb_t truth;
    int s;
    capmob_point_init(p); capmob_info_init(info); acb_init(z); arb_init(truth);
    _point(p, "1/10000000", "3/1000000");
    fmpq_set_si(p->alpha_re, -1, 100003);
    arb_set_str(truth, "-0.01052811218083 +/- 1e-13", 64);
    s = _eval(z, info, p, "1/100", CAPMOB_METHOD_AUTO);
    CHECK((s != CAPMOB_OK && strstr(info->reason, "--method direct") != NULL)
          || (s == CAPMOB_OK && arb_overlaps(acb_realref(z), truth)),
          "auto: status %d, %s, value %s", s, info->reason, arb_get_str(acb_realref(z), 20, 0));
    s = _eval(z, info, p, "1/100", CAPMOB_METHOD_DIRECT);
    CHECK(s == CAPMOB_OK && arb_overlaps(acb_realref(z), truth),
          "direct: status %d, %s, value %s", s, info->reason, arb_get_str(acb_realref(z), 20, 0));
    capmob_point_clear(p); capmob_info_clear(info); acb_clear(z); arb_clear(truth);
}

static void
_mpfr_bending(void)
{
    capmob_point_t p;
    capmob_info_t info;
    acb_t a, m, t;
    fmpq_t betaB;
    mag_t e, lim;
    double rad;
    long terms;
    int s;
    capmob_point_init(p); capmob_info_init(info); acb_init(a); acb_init(m); acb_init(t);
    fmpq_init(betaB); mag_init(e); mag_init(lim);
    _point(p, "1/20000", "1/10000");
    fmpq_one(betaB);
    capmob_point_set_betaB(p, betaB);
    s = _eval(a, info, p, "1/1000000000000000000000000000000", CAPMOB_METHOD_DIRECT);
    CHECK(s == CAPMOB_OK, "arb: %s", info->reason);
    /* 25 digits' worth of bits, and more, as the command line asks for */
    s = capmob_mpfr_eval(m, &rad, &terms, CAPMOB_SELF, p, 2 * 84 + 64);
    acb_sub(t, a, m, 128);
    acb_get_mag(e, t);
    acb_get_mag(lim, a);
    mag_mul_2exp_si(lim, lim, -83);                 /* 1e-25 |z| */
    CHECK(s == CAPMOB_OK && mag_cmp(e, lim) <= 0, "mpfr: |mpfr - arb| = %g (limit %g)",
          mag_get_d(e), mag_get_d(lim));
    capmob_point_clear(p); capmob_info_clear(info); acb_clear(a); acb_clear(m); acb_clear(t);
    fmpq_clear(betaB); mag_clear(e); mag_clear(lim);
}

int
main(void)
{
    _direct_vs_fraction("1/1000000", "1/100000", "1/10000000000");
    _direct_vs_fraction("1/10000000", "3/1000000", "1/1000");
    _auto_fallback();
    _mpfr_bending();
    return test_finish();
}
