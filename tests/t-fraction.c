/* The closed-form (partial-fraction) sum of the self series (and of U_r at
   the poles) against independent values (docs/fraction-sum.md):
   - U_r at theta = 0 and pi: the direct sum overlaps it at h = 1e-2, 1e-3;
   - the direct sum with its proved tail bound must overlap it at
     b = 1e-2, 1e-3, 1e-4 (h = 2b) for shear, bending and both, and at random
     membranes, C and h;
   - at alpha = inf it must contain the paper's hardSphere closed form, down
     to b = 1e-7, where the direct sum would need millions of terms;
   - two working precisions must overlap, and the higher one must be narrower;
   - as b -> 0 at h = 2b it must approach planar-self (within 1e-4 relative at
     b = 1e-8: the sphere-plane difference is O(b), see docs/planar-limit.md). */

#include <math.h>
#include "testlib.h"
#include "arb_hypgeom.h"
#include "paper.h"
#include "series/series.h"

static int
eval_method_q(acb_t z, capmob_info_t info, int quantity, const capmob_point_t p, int method,
              slong digits)
{
    capmob_tol_t tol;
    int s;
    capmob_tol_init(tol);
    capmob_tol_set_digits(tol, digits);
    tol->method = method;
    s = capmob_eval(z, info, quantity, p, tol);
    if (s != CAPMOB_OK)
        printf("  capmob_eval (method %d): %s\n", method, info->reason);
    capmob_tol_clear(tol);
    return s;
}

static int
eval_method(acb_t z, capmob_info_t info, const capmob_point_t p, int method, slong digits)
{
    return eval_method_q(z, info, CAPMOB_SELF, p, method, digits);
}

static void
set_bh(capmob_point_t p, slong den)
{
    fmpq_set_si(p->b, 1, den);
    fmpq_set_si(p->h, 2, den);
}

/* b = 1/den, h = 2b, C = 1 and the membrane of a model at beta (betaB) = 1:
   0 shear, 1 bending, 2 both (EB = 1) */
static void
set_model(capmob_point_t p, slong den, int model)
{
    fmpq_t one;
    fmpq_init(one);
    fmpq_one(one);
    set_bh(p, den);
    fmpq_one(p->C);
    p->alpha_inf = p->alphaB_inf = 0;
    fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im);
    fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
    p->has_beta = p->has_EB = p->has_betaB = 0;
    if (model == 0)
        capmob_point_set_beta(p, one);
    else if (model == 1)
        capmob_point_set_betaB(p, one);
    else
    {
        capmob_point_set_beta(p, one);
        capmob_point_set_beta_EB(p, one, one);
    }
    fmpq_clear(one);
}

/* direct and fraction overlap, both certified to `digits` */
static void
check_overlap_q(int quantity, const capmob_point_t p, slong digits)
{
    acb_t d, f;
    capmob_info_t id, ifr;
    int sd, sf;
    acb_init(d); acb_init(f); capmob_info_init(id); capmob_info_init(ifr);
    sd = eval_method_q(d, id, quantity, p, CAPMOB_METHOD_DIRECT, digits);
    sf = eval_method_q(f, ifr, quantity, p, CAPMOB_METHOD_FRACTION, digits);
    CHECKP(sd == CAPMOB_OK && sf == CAPMOB_OK, p, "status direct %d, fraction %d", sd, sf);
    CHECKP(acb_overlaps(d, f), p, "direct and fraction disagree");
    CHECKP(ifr->terms < 100 && id->terms > 10 * ifr->terms, p,
           "terms: direct %ld, fraction %ld", (long) id->terms, (long) ifr->terms);
    acb_clear(d); acb_clear(f); capmob_info_clear(id); capmob_info_clear(ifr);
}

static void
check_overlap(const capmob_point_t p, slong digits)
{
    check_overlap_q(CAPMOB_SELF, p, digits);
}

/* S = sum_{n>=N} z^n/(n - rho) term by term, with the tail past M bounded
   by z^M/((1 - z) D), D = min |n - rho| (a lower bound): the reference for
   the far-pole sum */
static void
far_pole_direct(acb_t s, const acb_t rho, const arb_t z, const arb_t one_minus_z, slong N, slong prec)
{
    acb_t t;
    arb_t zn, d;
    mag_t tail, D, m;
    slong n, M = N + (slong) ((prec + 20) * 0.7 / arf_get_d(arb_midref(one_minus_z), ARF_RND_UP));
    acb_init(t); arb_init(zn); arb_init(d); mag_init(tail); mag_init(D); mag_init(m);
    acb_zero(s);
    arb_pow_ui(zn, z, N, prec);
    for (n = N; n < M; n++)
    {
        acb_sub_si(t, rho, n, prec);
        acb_neg(t, t);
        acb_inv(t, t, prec);
        acb_addmul_arb(s, t, zn, prec);
        arb_mul(zn, zn, z, prec);
    }
    /* D = min over n >= M of |n - rho| >= |Im rho| */
    arb_get_mag_lower(D, acb_imagref(rho));
    arb_get_mag(tail, zn);
    arb_get_mag_lower(m, one_minus_z);
    mag_mul_lower(m, m, D);
    mag_div(tail, tail, m);
    acb_add_error_mag(s, tail);
    acb_clear(t); arb_clear(zn); arb_clear(d); mag_clear(tail); mag_clear(D); mag_clear(m);
}

/* The far-pole sum (Euler-Maclaurin with E1, docs/fraction-sum.md) against
   the direct sum, at poles around the summation range and three
   precisions; and it must decline where it does not apply */
static void
check_far_pole(void)
{
    /* rho = re + i im, with 1 - z = 1/300 (the method asks |ln z| <= 1/256;
       the direct sums then take 40-120 thousand terms) */
    static const double poles[][2] = { { -0.5, 1e4 }, { -0.5, -3e4 }, { 3000, 400 }, { -5000, 300 },
                                       { -900, -700 }, { 2e6, -1e5 }, { -0.5, 300 }, { 1000, -260 } };
    acb_t rho, f, d;
    arb_t z, u;
    slong i, j, N, prec;
    acb_init(rho); acb_init(f); acb_init(d); arb_init(z); arb_init(u);
    for (i = 0; i < (slong) (sizeof(poles) / sizeof(poles[0])); i++)
        for (j = 0; j < 3; j++)
        {
            prec = j == 0 ? 64 : j == 1 ? 128 : 256;
            N = 2 + j;
            arb_set_ui(u, 1);
            arb_div_ui(u, u, 300, prec + 64);
            arb_sub_ui(z, u, 1, prec + 64);
            arb_neg(z, z);
            acb_set_d_d(rho, poles[i][0], poles[i][1]);
            CHECK(_capmob_series_far_pole_sum(f, rho, z, u, N, prec), "far pole %g%+gi declined at %ld bits",
                  poles[i][0], poles[i][1], (long) prec);
            far_pole_direct(d, rho, z, u, N, prec + 32);
            CHECK(acb_overlaps(f, d), "far pole %g%+gi, %ld bits: Euler-Maclaurin and the direct sum disagree",
                  poles[i][0], poles[i][1], (long) prec);
            CHECK(acb_rel_accuracy_bits(f) > prec - 12, "far pole %g%+gi: %ld of %ld bits",
                  poles[i][0], poles[i][1], (long) acb_rel_accuracy_bits(f), (long) prec);
        }
    /* few terms (K = 1, 2): the remainder bound, not the rounding, sets the
       radius, and must still cover the truth */
    for (i = 0; i < (slong) (sizeof(poles) / sizeof(poles[0])); i++)
        for (j = 1; j <= 2; j++)
        {
            acb_set_d_d(rho, poles[i][0], poles[i][1]);
            CHECK(_capmob_series_far_pole_sum_K(f, rho, z, u, 2, j, 128), "far pole, K = %ld: declined", (long) j);
            far_pole_direct(d, rho, z, u, 2, 160);
            CHECK(acb_overlaps(f, d), "far pole %g%+gi, K = %ld: the remainder bound does not cover",
                  poles[i][0], poles[i][1], (long) j);
        }
    /* an inexact pole (a ball of radius 1e-9, as the isolated roots are):
       the result must contain the sums at points of the ball */
    for (i = 0; i < (slong) (sizeof(poles) / sizeof(poles[0])); i++)
        for (j = 0; j < 2; j++)
        {
            acb_set_d_d(rho, poles[i][0], poles[i][1]);
            acb_set_d_d(d, j == 0 ? 7e-10 : 0, j == 0 ? 0 : -7e-10);
            acb_add(d, d, rho, 256);
            mag_set_d(arb_radref(acb_realref(rho)), 1e-9);
            mag_set_d(arb_radref(acb_imagref(rho)), 1e-9);
            CHECK(_capmob_series_far_pole_sum(f, rho, z, u, 2, 128), "far pole ball: declined");
            acb_set(rho, d);
            far_pole_direct(d, rho, z, u, 2, 160);
            CHECK(acb_overlaps(f, d), "far pole %g%+gi, a ball: a point of it not covered",
                  poles[i][0], poles[i][1]);
        }
    /* ... and an inexact z (radius 1e-12, as z = x^2 from a ball x): the
       sums at its ends must be covered */
    for (i = 0; i < (slong) (sizeof(poles) / sizeof(poles[0])); i++)
        for (j = 0; j < 2; j++)
        {
            arb_t zb, ub;
            arb_init(zb); arb_init(ub);
            acb_set_d_d(rho, poles[i][0], poles[i][1]);
            arb_set(zb, z);
            arb_set(ub, u);
            mag_set_d(arb_radref(zb), 1e-12);
            mag_set_d(arb_radref(ub), 1e-12);
            CHECK(_capmob_series_far_pole_sum(f, rho, zb, ub, 2, 128), "far pole, z a ball: declined");
            arb_set_d(ub, j == 0 ? 0.99e-12 : -0.99e-12);
            arb_sub(ub, u, ub, 256);              /* 1 - z' */
            arb_sub_ui(zb, ub, 1, 256);
            arb_neg(zb, zb);
            far_pole_direct(d, rho, zb, ub, 2, 160);
            CHECK(acb_overlaps(f, d), "far pole %g%+gi, z a ball: an end of it not covered",
                  poles[i][0], poles[i][1]);
            arb_clear(zb); arb_clear(ub);
        }
    /* E1 on a ball (radius 1e-6): it must contain E1 at points of the ball */
    {
        static const double ws[][2] = { { 1, 30 }, { 0.0025, 30 }, { 20, 11 }, { -5, 0.5 }, { 3, -300 } };
        acb_t w, e, p;
        acb_init(w); acb_init(e); acb_init(p);
        for (i = 0; i < 5; i++)
            for (j = 0; j < 4; j++)
            {
                acb_set_d_d(w, ws[i][0], ws[i][1]);
                mag_set_d(arb_radref(acb_realref(w)), 1e-6);
                mag_set_d(arb_radref(acb_imagref(w)), 1e-6);
                _capmob_series_e1(e, w, 128);
                acb_set_d_d(p, ws[i][0] + (j < 2 ? (j ? -9.9e-7 : 9.9e-7) : 0),
                            ws[i][1] + (j < 2 ? 0 : (j == 2 ? -9.9e-7 : 9.9e-7)));
                acb_one(d);
                acb_hypgeom_expint(p, d, p, 256);
                CHECK(acb_contains(e, p), "E1 on a ball at %g%+gi misses a point of it", ws[i][0], ws[i][1]);
                CHECK(acb_rel_accuracy_bits(e) > 10, "E1 on a ball at %g%+gi: %ld bits", ws[i][0], ws[i][1],
                      (long) acb_rel_accuracy_bits(e));
            }
        /* at an exact point past the reach of Arb's asymptotic series
           (|w| = 175: Arb 2.23 keeps no bit from 260 to 500 bits), the
           precision asked for, against Arb at 1000 bits */
        for (j = 200; j <= 400; j += 20)
        {
            acb_set_d_d(w, 151.3, 87.4);
            _capmob_series_e1(e, w, j);
            acb_one(d);
            acb_hypgeom_expint(p, d, w, 1000);
            CHECK(acb_overlaps(e, p) && acb_rel_accuracy_bits(e) > j - 8, "E1 at 151.3+87.4i, %ld bits: %ld kept",
                  (long) j, (long) acb_rel_accuracy_bits(e));
        }
        acb_clear(w); acb_clear(e); acb_clear(p);
    }
    /* declined: a pole too near the range for the precision (r = 10 <
       prec/8 + 8 = 24); z not close to 1 */
    acb_set_d_d(rho, -0.5, 20);
    CHECK(!_capmob_series_far_pole_sum(f, rho, z, u, 2, 128), "a near pole was taken");
    arb_set_d(u, 0.5);
    arb_set_d(z, 0.5);
    acb_set_d_d(rho, -0.5, 1e4);
    CHECK(!_capmob_series_far_pole_sum(f, rho, z, u, 2, 128), "z = 1/2 was taken");
    acb_clear(rho); acb_clear(f); acb_clear(d); arb_clear(z); arb_clear(u);
}

/* The expansion in 1/rho of the geometric kernel (self and U_r at the
   poles, z not close to 1) against the direct sum: z = 5/6 and -5/6, two
   far poles of the stiff scene at h = 1/5 and more, two precisions, two N0;
   with J = 2, 4, 8 forced the bound must cover the rest; and a pole at
   0.5 - 3i is declined */
static void
check_geom_far(void)
{
    /* the last two only at z = -5/6, where the disc is wider (r = pi/2
       against |ln(5/6)|/2 = 0.09) */
    static const double poles[][2] = { { -2.5, -15874 }, { -13747.8, -7937 }, { -0.5, 3e4 }, { 1e5, -6e4 },
                                       { -0.5, 900 }, { 500, -700 } };
    acb_t rho, f, d;
    arb_t z, u;
    slong i, j, q, prec;
    acb_init(rho); acb_init(f); acb_init(d); arb_init(z); arb_init(u);
    for (q = 0; q < 2; q++)
        for (j = 0; j < 2; j++)
        {
            prec = j == 0 ? 128 : 400;
            arb_set_ui(u, 1);
            arb_div_ui(u, u, 6, prec + 64);           /* 1 - |z| */
            arb_sub_ui(z, u, 1, prec + 64);
            if (q == 0)
                arb_neg(z, z);                        /* 5/6, else -5/6 */
            for (i = 0; i < (q == 0 ? 4 : 6); i++)
            {
                slong N0 = 2 + 5 * j;
                acb_set_d_d(rho, poles[i][0], poles[i][1]);
                CHECK(_capmob_series_geom_far_T(f, rho, z, N0, 0, prec), "geometric far pole %g%+gi, z %s5/6: declined",
                      poles[i][0], poles[i][1], q == 0 ? "" : "-");
                far_pole_direct(d, rho, z, u, N0, prec + 32);
                CHECK(acb_overlaps(f, d) && acb_rel_accuracy_bits(f) > prec - 16,
                      "geometric far pole %g%+gi, z %s5/6, %ld bits: off the direct sum, or %ld bits", poles[i][0],
                      poles[i][1], q == 0 ? "" : "-", (long) prec, (long) acb_rel_accuracy_bits(f));
            }
            for (i = 2; i <= 8 && j == 0; i *= 2)
            {
                acb_set_d_d(rho, poles[0][0], poles[0][1]);
                CHECK(_capmob_series_geom_far_T(f, rho, z, 2, i, prec), "J = %ld declined", (long) i);
                far_pole_direct(d, rho, z, u, 2, prec + 32);
                CHECK(acb_overlaps(f, d), "geometric far pole, J = %ld: the remainder bound misses", (long) i);
            }
        }
    acb_set_d_d(rho, 0.5, -3);
    CHECK(!_capmob_series_geom_far_T(f, rho, z, 2, 0, 128), "a near pole was taken");
    acb_clear(rho); acb_clear(f); acb_clear(d); arb_clear(z); arb_clear(u);
}

/* T(rho) = sum_{n>=N0} x^n W_n/(n - rho) term by term, W_n = P_n(c) or
   dP_n/dtheta = -sin(theta) P_n'(c) by the three-term recurrence (restarted
   from Arb's Legendre functions every 16 steps), the tail past M bounded by (M + 1) x^M/((1 - x)^2 |Im rho|)
   (|W_n| <= n + 1/2): the reference for the expansion in 1/rho */
static void
legendre_pole_direct(acb_t s, int quantity, const capmob_params_t par, slong N0, const acb_t rho, slong prec)
{
    arb_t P, Pm, dP, dPm, t, xn, w;
    acb_t q;
    mag_t tail, m;
    slong n, M = N0 + (slong) ((prec + 20) * 0.7 / arf_get_d(arb_midref(par->h), ARF_RND_DOWN));
    arb_init(P); arb_init(Pm); arb_init(dP); arb_init(dPm); arb_init(t); arb_init(xn); arb_init(w);
    acb_init(q); mag_init(tail); mag_init(m);
    arb_one(Pm);                              /* P_0, P_1 and their derivatives */
    arb_set(P, par->cos_theta);
    arb_zero(dPm);
    arb_one(dP);
    arb_one(xn);
    acb_zero(s);
    for (n = 0; n < M; n++)
    {
        /* W_n from (P_{n-1}, P_n) = (Pm, P) for n >= 1; n = 0 apart */
        if (quantity == CAPMOB_UR)
            arb_set(w, n == 0 ? Pm : P);
        else
        {
            arb_mul(w, n == 0 ? dPm : dP, par->sin_theta, prec);
            arb_neg(w, w);
        }
        if (n >= N0)
        {
            acb_sub_si(q, rho, n, prec);
            acb_neg(q, q);
            acb_inv(q, q, prec);
            arb_mul(w, w, xn, prec);
            acb_addmul_arb(s, q, w, prec);
        }
        arb_mul(xn, xn, par->x, prec);
        if (n >= 1 && (n + 1) % 16 == 0)
        {
            /* the recurrence widens the balls by up to 1 + sqrt 2 a step:
               P_n, P_{n+1} afresh from Arb every 16 steps */
            arb_hypgeom_legendre_p_ui(Pm, dPm, n, par->cos_theta, prec + 64);
            arb_hypgeom_legendre_p_ui(P, dP, n + 1, par->cos_theta, prec + 64);
        }
        else if (n >= 1)
        {
            /* (n+1) P_{n+1} = (2n+1) c P_n - n P_{n-1}, P'_{n+1} = P'_{n-1} + (2n+1) P_n */
            arb_mul(t, par->cos_theta, P, prec + 64);
            arb_mul_si(t, t, 2 * n + 1, prec + 64);
            arb_submul_si(t, Pm, n, prec + 64);
            arb_div_si(t, t, n + 1, prec + 64);
            arb_addmul_si(dPm, P, 2 * n + 1, prec + 64);
            arb_swap(dPm, dP);
            arb_swap(Pm, P);
            arb_swap(P, t);
        }
    }
    arb_get_mag(tail, xn);                    /* x^M */
    mag_mul_ui(tail, tail, M + 1);
    {
        /* 1 - x = h x */
        arb_t hx;
        arb_init(hx);
        arb_mul(hx, par->h, par->x, prec);
        arb_get_mag_lower(m, hx);
        arb_clear(hx);
    }
    mag_mul_lower(m, m, m);
    mag_div(tail, tail, m);
    arb_get_mag_lower(m, acb_imagref(rho));
    mag_div(tail, tail, m);
    acb_add_error_mag(s, tail);
    arb_clear(P); arb_clear(Pm); arb_clear(dP); arb_clear(dPm); arb_clear(t); arb_clear(xn); arb_clear(w);
    acb_clear(q); mag_clear(tail); mag_clear(m);
}

/* The expansion in 1/rho of the pole sums of U_r, U_theta (docs/fraction-sum.md,
   "Far poles of U_r, U_theta") against the direct sum at h = 1e-2, for poles
   near the imaginary axis (shear) and below the positive real axis (bending),
   two N0 and two theta; and it must decline a pole too close */
static void
check_legendre_far(capmob_point_t p, capmob_params_t par)
{
    static const double rho[4][2] = { { -0.5, -3000 }, { -0.5, 2500 }, { 1800, -1100 }, { -1700, -1000 } };
    acb_t a, b, r;
    slong prec = 200, i, q, N0;
    acb_init(a); acb_init(b); acb_init(r);
    set_model(p, 200, 0);
    p->has_theta = 1;
    p->theta_pi = 0;
    for (i = 0; i < 2; i++)
    {
        fmpq_set_si(p->theta, i == 0 ? 1 : 29, i == 0 ? 1 : 10);     /* theta = 1, 2.9 */
        capmob_params_set_point(par, p, prec);
        for (q = 0; q < 2; q++)
            for (N0 = 3; N0 <= 9; N0 += 6)
            {
                int quantity = q == 0 ? CAPMOB_UR : CAPMOB_UTHETA;
                slong j;
                for (j = 0; j < 4; j++)
                {
                    acb_set_d_d(r, rho[j][0], rho[j][1]);
                    CHECKP(_capmob_series_legendre_far_T(a, quantity, par, N0, r, 0, prec), p,
                           "the expansion in 1/rho declined rho = %g%+gi", rho[j][0], rho[j][1]);
                    legendre_pole_direct(b, quantity, par, N0, r, prec);
                    CHECKP(acb_overlaps(a, b) && acb_rel_accuracy_bits(a) > prec - 40
                           && acb_rel_accuracy_bits(b) > prec - 40, p,
                           "1/rho expansion, rho = %g%+gi, N0 = %ld, quantity %d: off the direct sum, or %ld / %ld bits",
                           rho[j][0], rho[j][1], (long) N0, quantity, (long) acb_rel_accuracy_bits(a),
                           (long) acb_rel_accuracy_bits(b));
                }
            }
    }
    /* with few terms the remainder bound must cover the rest, and not by
       much: J = 2, 4, 8 at the first pole, theta = 2.9 */
    for (i = 1; i <= 8; i *= 2)
    {
        double lr, le;
        acb_set_d_d(r, rho[0][0], rho[0][1]);
        CHECKP(_capmob_series_legendre_far_T(a, CAPMOB_UR, par, 3, r, 2 * i, prec), p, "J = %ld refused", 2 * i);
        legendre_pole_direct(b, CAPMOB_UR, par, 3, r, prec);
        acb_sub(b, b, a, prec);
        lr = mag_get_d_log2_approx(arb_radref(acb_realref(a)));
        le = arf_is_zero(arb_midref(acb_realref(b))) ? -1e9
             : arf_get_d(arb_midref(acb_realref(b)), ARF_RND_NEAR);
        le = le == -1e9 ? le : log2(fabs(le) + 1e-300);
        CHECKP(acb_contains_zero(b) && lr - le < 64, p,
               "J = %ld: the remainder bound 2^%.1f misses, or is 2^%.1f times the error", 2 * i, lr, lr - le);
    }
    /* the split of the pole sum (docs/fraction-sum.md, "A split of the pole
       sum") at moderate poles, one past N0 near the positive real axis, and
       two near the real axis, against the direct sum: theta = 2.9, both
       quantities, N0 = 3 and 8 */
    {
        static const double mp[6][2] = { { 27.4, -16.1 }, { -0.5, -155 }, { 60, 5 }, { -28.4, -16.1 },
                                         { 0.5008, -0.036 }, { -1.5, 0.01 } };
        slong qq;
        for (qq = 0; qq < 2; qq++)
            for (N0 = 3; N0 <= 8; N0 += 5)
                for (i = 0; i < 6; i++)
                {
                    int quantity = qq == 0 ? CAPMOB_UR : CAPMOB_UTHETA;
                    acb_set_d_d(r, mp[i][0], mp[i][1]);
                    CHECKP(_capmob_series_legendre_split_T(a, quantity, par, N0, r, 0, prec), p,
                           "the split declined rho = %g%+gi", mp[i][0], mp[i][1]);
                    legendre_pole_direct(b, quantity, par, N0, r, prec);
                    CHECKP(acb_overlaps(a, b) && acb_rel_accuracy_bits(a) > prec - 40, p,
                           "split, rho = %g%+gi, N0 = %ld, quantity %d: off the direct sum, or %ld bits",
                           mp[i][0], mp[i][1], (long) N0, quantity, (long) acb_rel_accuracy_bits(a));
                }
    }
    /* ... and with N1 forced short, the rest's bound must cover what is
       left out, and not by much (U_r, rho = -0.5 - 155i, N1 = 400, 600,
       800: the rest about 2^-20 .. 2^-80 of the value) */
    for (i = 400; i <= 800; i += 200)
    {
        double lr, le;
        acb_set_d_d(r, -0.5, -155);
        CHECKP(_capmob_series_legendre_split_T(a, CAPMOB_UR, par, 3, r, i, prec), p, "N1 = %ld refused", (long) i);
        legendre_pole_direct(b, CAPMOB_UR, par, 3, r, prec);
        acb_sub(b, b, a, prec);
        lr = mag_get_d_log2_approx(arb_radref(acb_realref(a)));
        le = log2(fabs(arf_get_d(arb_midref(acb_realref(b)), ARF_RND_NEAR)) + 1e-300);
        CHECKP(acb_contains_zero(b) && lr - le < 64, p,
               "N1 = %ld: the rest's bound 2^%.1f misses, or is 2^%.1f times the error", (long) i, lr, lr - le);
    }
    acb_set_d_d(r, -0.5, -30);                /* |rho| r ~ 15: not served */
    CHECKP(!_capmob_series_legendre_far_T(a, CAPMOB_UR, par, 3, r, 0, prec), p, "the expansion took rho = -0.5 - 30i");
    p->has_theta = 0;
    fmpq_zero(p->theta);
    acb_clear(a); acb_clear(b); acb_clear(r);
}

int
main(void)
{
    flint_rand_t st;
    capmob_point_t p;
    capmob_params_t par;
    acb_t z, w;
    arb_t r;
    capmob_info_t info;
    fmpq_t one;
    slong den, i, terms;
    int model;

    flint_randinit(st);
    capmob_point_init(p); capmob_params_init(par);
    acb_init(z); acb_init(w); arb_init(r); capmob_info_init(info);
    fmpq_init(one);
    fmpq_one(one);

    check_far_pole();
    check_geom_far();
    check_legendre_far(p, par);

    /* the overlap points, the three membrane models */
    for (den = 100; den <= 10000; den *= 10)
        for (model = 0; model < 3; model++)
        {
            set_model(p, den, model);
            /* 30 digits at 1e-2, 1e-3; 15 at 1e-4 (the direct sum's cost) */
            check_overlap(p, den < 10000 ? 30 : 15);
        }

    /* random membranes of the finite models, random C and h near the plane */
    for (i = 0; i < test_iterations(12); i++)
    {
        model = (int) n_randint(st, 3);
        test_rand_membrane(p, st, model, -3, 1, -6, 0);
        test_rand_fmpq(p->C, st, 0, 3);
        test_rand_fmpq(p->h, st, 0.002, 0.01);
        fmpq_div_2exp(p->b, p->h, 1 + n_randint(st, 3));
        check_overlap(p, 20);
    }

    /* alphaB = inf (self), and random membranes for U_r at the poles */
    set_model(p, 1000, 0);
    p->alphaB_inf = 1;
    check_overlap(p, 30);
    for (i = 0; i < test_iterations(8); i++)
    {
        model = (int) n_randint(st, 5);
        test_rand_membrane(p, st, model, -3, 1, -6, 0);
        test_rand_fmpq(p->C, st, 0, 3);
        test_rand_fmpq(p->h, st, 0.002, 0.02);
        p->has_theta = 1;
        p->theta_pi = (int) n_randint(st, 2);
        fmpq_set_si(p->theta, p->theta_pi, 1);
        check_overlap_q(CAPMOB_UR, p, 20);
    }
    p->has_theta = 0;
    p->theta_pi = 0;
    fmpq_zero(p->theta);

    /* U_r at the poles theta = 0 and pi, h = 1e-2 and 1e-3 */
    for (den = 100; den <= 1000; den *= 10)
        for (model = 0; model < 3; model++)
            for (i = 0; i < 2; i++)
            {
                set_model(p, 2 * den, model);
                p->has_theta = 1;
                fmpq_set_si(p->theta, i, 1);    /* 0, or 1 times pi */
                p->theta_pi = i;
                check_overlap_q(CAPMOB_UR, p, 20);
            }
    /* ... and at the limits, where every mode n >= 2 of U_r vanishes at
       alpha = inf (the rigid capsule) and the closed form is the head alone */
    for (model = 0; model < 2; model++)
        for (i = 0; i < 2; i++)
        {
            set_model(p, 10, 0);
            if (model == 0)
                p->alpha_inf = 1;
            else
                p->alphaB_inf = 1;
            p->has_theta = 1;
            fmpq_set_si(p->theta, i, 1);
            p->theta_pi = i;
            check_overlap_q(CAPMOB_UR, p, 30);
        }

    /* ... and near the plane (h = 2e-6), where the poles of bending lie at
       Re rho ~ +1e5 (Lerch arguments with large negative real part at z = -x):
       two precisions must overlap */
    for (model = 0; model < 3; model++)
        for (i = 0; i < 2; i++)
        {
            acb_t lo, hi;
            acb_init(lo); acb_init(hi);
            set_model(p, 1000000, model);
            p->has_theta = 1;
            fmpq_set_si(p->theta, i, 1);
            p->theta_pi = i;
            capmob_params_set_point(par, p, 128);
            CHECKP(_capmob_series_fraction_sum(lo, &terms, CAPMOB_UR, par, 128) == CAPMOB_OK, p, "ur, 128 bits");
            capmob_params_set_point(par, p, 400);
            CHECKP(_capmob_series_fraction_sum(hi, &terms, CAPMOB_UR, par, 400) == CAPMOB_OK, p, "ur, 400 bits");
            CHECKP(acb_overlaps(lo, hi) && acb_rel_accuracy_bits(lo) > 40, p,
                   "ur at a pole, h = 2e-6: two precisions disagree or lose too much");
            acb_clear(lo); acb_clear(hi);
        }
    p->has_theta = 0;
    p->theta_pi = 0;
    fmpq_zero(p->theta);

    /* U_r and U_theta at any theta (the pole integrals), h = 1e-2 */
    for (model = 0; model < 3; model++)
        for (i = 0; i < 2; i++)
        {
            set_model(p, 200, model);
            p->has_theta = 1;
            p->theta_pi = 0;
            fmpq_set_si(p->theta, 1, i == 0 ? 1 : 100);     /* theta = 1 and 1/100 */
            check_overlap_q(CAPMOB_UR, p, 20);
            check_overlap_q(CAPMOB_UTHETA, p, 20);
        }
    /* ... without losing bits to the ray's growth (docs/fraction-sum.md,
       "U_r and U_theta at any theta"): at h = 1.176e-3, theta = 0.712 pi,
       beta = 0.0187, EB = 231 a pole at 0.5008 - 0.036i made the pass at
       400 bits lose 150 (the first pass at 100 digits always failed) */
    {
        fmpq_t beta, EB;
        fmpq_init(beta); fmpq_init(EB);
        set_model(p, 10, 0);
        fmpq_set_str(p->h, "117608/100000000", 10);
        fmpq_set_str(beta, "187/10000", 10);
        fmpq_set_si(EB, 231, 1);
        p->has_beta = p->has_EB = p->has_betaB = 0;
        capmob_point_set_beta(p, beta);
        capmob_point_set_beta_EB(p, beta, EB);
        p->has_theta = 1;
        p->theta_pi = 1;
        fmpq_set_si(p->theta, 712, 1000);
        capmob_params_set_point(par, p, 400);
        CHECKP(_capmob_series_fraction_sum(z, &terms, CAPMOB_UR, par, 400) == CAPMOB_OK, p, "ur, 400 bits");
        CHECKP(acb_rel_accuracy_bits(z) > 340, p, "ur at 400 bits keeps %ld bits", (long) acb_rel_accuracy_bits(z));
        capmob_params_set_point(par, p, 800);
        CHECKP(_capmob_series_fraction_sum(w, &terms, CAPMOB_UR, par, 800) == CAPMOB_OK, p, "ur, 800 bits");
        CHECKP(acb_overlaps(z, w), p, "ur at 400 and 800 bits disagree");
        p->theta_pi = 0;
        fmpq_zero(p->theta);
        fmpq_clear(beta); fmpq_clear(EB);
    }
    /* ... and with the cluster guard from the isolated roots: bending at
       h = 3.6729e-12, theta = 0.283 pi, betaB = 37.8 has a pole pair near
       -1/2 at distance 7e-39 that the approximations at 400 bits do not
       resolve (a guard of 248 bits was guessed, 507 are needed, and the pass
       kept 24 bits) */
    {
        fmpq_t betaB;
        fmpq_init(betaB);
        set_model(p, 10, 1);
        fmpq_set_str(p->h, "36729/10000000000000000", 10);
        fmpq_set_str(betaB, "378/10", 10);
        p->has_beta = p->has_EB = p->has_betaB = 0;
        capmob_point_set_betaB(p, betaB);
        p->has_theta = 1;
        p->theta_pi = 1;
        fmpq_set_si(p->theta, 283, 1000);
        capmob_params_set_point(par, p, 400);
        CHECKP(_capmob_series_fraction_sum_capped(z, &terms, CAPMOB_UR, par, p, WORD_MAX, 400) == CAPMOB_OK, p,
               "ur, bending, 400 bits");
        CHECKP(acb_rel_accuracy_bits(z) > 340, p, "ur, bending, at 400 bits keeps %ld bits",
               (long) acb_rel_accuracy_bits(z));
        p->theta_pi = 0;
        fmpq_zero(p->theta);
        fmpq_clear(betaB);
    }
    /* ... and a cluster (docs/fraction-sum.md, "Clusters by their moments"):
       bending with alphaB = -1e-9 i at h = 1e-2 puts pole pairs within
       2^-24 of each other; the moments' closed form must overlap the
       direct sum */
    for (i = 0; i < 2; i++)
    {
        set_model(p, 200, 1);
        p->has_beta = p->has_EB = p->has_betaB = 0;
        fmpq_zero(p->alphaB_re);
        fmpq_set_si(p->alphaB_im, -1, 1000000000);
        p->has_theta = 1;
        p->theta_pi = 0;
        fmpq_set_si(p->theta, 1, 1);
        check_overlap_q(i == 0 ? CAPMOB_UR : CAPMOB_UTHETA, p, 20);
    }
    /* ... and at random physical membranes (alpha, alphaB on the negative
       imaginary axis, as from beta and EB; limits included), C, h and theta.
       (Away from that axis poles can sit near the positive real axis, where
       the rotated integrals do not apply: the pass then fails and auto falls
       back to the direct sum; docs/fraction-sum.md.) */
    for (i = 0; i < test_iterations(8); i++)
    {
        model = (int) n_randint(st, 5);
        test_rand_membrane(p, st, model, -3, 1, -6, 0);
        fmpq_zero(p->alpha_re);
        fmpq_zero(p->alphaB_re);
        if (fmpq_sgn(p->alpha_im) > 0)
            fmpq_neg(p->alpha_im, p->alpha_im);
        if (fmpq_sgn(p->alphaB_im) > 0)
            fmpq_neg(p->alphaB_im, p->alphaB_im);
        if (model != 2 && fmpq_is_zero(p->alpha_im))
            fmpq_set_si(p->alpha_im, -1, 10);
        if (model != 1 && fmpq_is_zero(p->alphaB_im))
            fmpq_set_si(p->alphaB_im, -1, 1000);
        test_rand_fmpq(p->C, st, 0, 3);
        test_rand_fmpq(p->h, st, 0.005, 0.02);
        fmpq_div_2exp(p->b, p->h, 1);
        p->has_theta = 1;
        p->theta_pi = 0;
        test_rand_fmpq(p->theta, st, 0.05, 3.1);
        check_overlap_q(n_randint(st, 2) ? CAPMOB_UR : CAPMOB_UTHETA, p, 15);
    }
    p->has_theta = 0;
    fmpq_zero(p->theta);

    /* a pole's share far above the term (docs/fraction-sum.md, "A pole's
       share far above the term"): at b = 1/100, beta = 1.3352e-7 a residue
       of 4e12 at -1/2 + 2.2e5 i cancels 24 bits against the polynomial
       part; with the residue guard the closed form keeps what the direct
       sum keeps at the same precision, and overlaps it */
    {
        fmpq_t beta;
        fmpq_init(beta);
        set_model(p, 100, 0);
        fmpq_set_str(beta, "133352/1000000000000", 10);
        p->has_beta = p->has_EB = p->has_betaB = 0;
        capmob_point_set_beta(p, beta);
        capmob_params_set_point(par, p, 128);
        CHECKP(_capmob_series_fraction_sum_capped(z, &terms, CAPMOB_SELF, par, p, WORD_MAX, 128) == CAPMOB_OK, p,
               "self, 128 bits");
        CHECKP(acb_rel_accuracy_bits(z) > 118, p, "self at 128 bits keeps %ld bits", (long) acb_rel_accuracy_bits(z));
        CHECKP(capmob_self_sum(w, par, 4000, 128) == CAPMOB_OK, p, "the direct sum, 4000 terms");
        CHECKP(acb_overlaps(z, w) && acb_rel_accuracy_bits(w) > 90, p,
               "the closed form and the direct sum disagree (or the direct sum keeps %ld bits)",
               (long) acb_rel_accuracy_bits(w));
        fmpq_clear(beta);
    }

    /* pole pairs at 1/2, -1/2, -3/2 within 1e-35 (bending only, betaB = 651,
       b = 2.66e-10): isolated only at a doubled 1068 bits where the guard
       asks 604, the rest at 604; the closed form at 124 bits must keep 110
       of them, and overlap itself at 400 (the rest at 140 bits, the guard
       dropped, keeps 18; at 256, a quarter of the guard, it still keeps
       more than 110: the cluster guard is generous here) */
    {
        fmpq_t betaB;
        acb_t hi;
        fmpq_init(betaB); acb_init(hi);
        set_model(p, 10, 1);
        fmpq_set_str(p->b, "266/1000000000000", 10);
        fmpq_set_str(p->h, "106134/100000000000000", 10);
        fmpq_set_str(betaB, "651", 10);
        p->has_beta = p->has_EB = p->has_betaB = 0;
        capmob_point_set_betaB(p, betaB);
        capmob_params_set_point(par, p, 124);
        CHECKP(_capmob_series_fraction_sum_capped(z, &terms, CAPMOB_SELF, par, p, WORD_MAX, 124) == CAPMOB_OK, p,
               "self, bending, pole pairs, 124 bits");
        CHECKP(acb_rel_accuracy_bits(z) > 110, p, "self with pole pairs at 124 bits keeps %ld bits",
               (long) acb_rel_accuracy_bits(z));
        capmob_params_set_point(par, p, 400);
        CHECKP(_capmob_series_fraction_sum_capped(hi, &terms, CAPMOB_SELF, par, p, WORD_MAX, 400) == CAPMOB_OK, p,
               "self, bending, pole pairs, 400 bits");
        CHECKP(acb_overlaps(z, hi) && acb_rel_accuracy_bits(hi) > 380, p,
               "self with pole pairs: 124 and 400 bits disagree (or 400 keeps %ld bits)",
               (long) acb_rel_accuracy_bits(hi));
        fmpq_clear(betaB); acb_clear(hi);
    }

    /* alpha = inf: the paper's hardSphere, far past the direct sum's reach */
    for (den = 10; den <= 10000000; den *= 10)
    {
        set_bh(p, den);
        fmpq_one(p->C);
        p->alpha_inf = 1;
        p->alphaB_inf = 0;
        fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
        CHECKP(eval_method(z, info, p, CAPMOB_METHOD_FRACTION, 30) == CAPMOB_OK, p, "hard sphere");
        capmob_params_set_point(par, p, 256);
        paper_hard_sphere(r, par->b, par->x, 256);
        CHECKP(arb_contains(acb_realref(z), r) && arb_is_zero(acb_imagref(z)), p,
               "alpha = inf does not contain hardSphere");
        CHECKP(info->terms < 10, p, "hard sphere summed %ld terms", (long) info->terms);
    }

    /* a second precision: overlapping, and narrower */
    {
        acb_t lo, hi;
        acb_init(lo); acb_init(hi);
        set_bh(p, 1000000);
        fmpq_one(p->C);
        p->alpha_inf = p->alphaB_inf = 0;
        fmpq_zero(p->alphaB_re); fmpq_zero(p->alphaB_im);
        capmob_point_set_beta(p, one);
        capmob_params_set_point(par, p, 128);
        CHECK(_capmob_series_fraction_sum(lo, &terms, CAPMOB_SELF, par, 128) == CAPMOB_OK, "128 bits");
        capmob_params_set_point(par, p, 512);
        CHECK(_capmob_series_fraction_sum(hi, &terms, CAPMOB_SELF, par, 512) == CAPMOB_OK, "512 bits");
        CHECK(acb_overlaps(lo, hi), "two precisions disagree at b = 1e-6");
        CHECK(mag_cmp(arb_radref(acb_realref(hi)), arb_radref(acb_realref(lo))) < 0,
              "the higher precision is not narrower");
        acb_clear(lo); acb_clear(hi);
    }

    /* towards the planar membrane: b = 1e-8, shear, bending and both */
    for (model = 0; model < 3; model++)
    {
        capmob_point_t q;
        arb_t d;
        capmob_point_init(q); arb_init(d);
        set_model(p, 100000000, model);
        CHECKP(eval_method(z, info, p, CAPMOB_METHOD_AUTO, 20) == CAPMOB_OK, p, "b = 1e-8");
        CHECKP(info->method == CAPMOB_METHOD_FRACTION, p, "auto did not take the closed form");
        CHECKP(test_eval(w, CAPMOB_PLANAR_SELF, p, 20) == CAPMOB_OK, p, "planar-self");
        acb_sub(z, z, w, 128);
        acb_abs(d, z, 128);
        acb_abs(r, w, 128);
        arb_mul_2exp_si(r, r, -13);           /* 1.2e-4 relative */
        CHECKP(arb_lt(d, r), p, "self at b = 1e-8 is not within 1e-4 of planar-self");
        capmob_point_clear(q); arb_clear(d);
    }

    /* no dear closed form for a cheap direct sum: U_r at theta = 0,
       h = 1/5, alphaB = -1e-12 i (bending only) has 441 direct terms at 20
       digits, past the 200 at which auto tries the closed form, whose pole
       pairs nearly coincide and whose far poles sit at z = 5/6 (it once went
       on to 5824 bits and 5.7 s; auto then left it for the direct sum, at
       0.74 s in all).  With the far poles by their expansion in 1/rho it
       takes one pass at the caller's precision, and overlaps the direct sum */
    set_bh(p, 10);
    p->alpha_inf = p->alphaB_inf = 0;
    p->has_beta = p->has_EB = p->has_betaB = 0;
    fmpq_zero(p->alpha_re); fmpq_zero(p->alpha_im); fmpq_zero(p->alphaB_re);
    fmpq_set_str(p->alphaB_im, "-1/1000000000000", 10);
    p->has_theta = 1;
    p->theta_pi = 0;
    fmpq_zero(p->theta);
    CHECKP(eval_method_q(z, info, CAPMOB_UR, p, CAPMOB_METHOD_AUTO, 20) == CAPMOB_OK, p, "ur, alphaB = -1e-12 i");
    CHECKP(eval_method_q(w, info, CAPMOB_UR, p, CAPMOB_METHOD_FRACTION, 20) == CAPMOB_OK && info->prec < 200, p,
           "the closed form climbed to %ld bits", (long) info->prec);
    CHECKP(acb_overlaps(z, w), p, "auto and the closed form disagree");
    CHECKP(eval_method_q(w, info, CAPMOB_UR, p, CAPMOB_METHOD_DIRECT, 20) == CAPMOB_OK && acb_overlaps(z, w), p,
           "auto and the direct sum disagree");
    p->has_theta = 0;

    /* U_r past 100 digits (docs/report.md, "Choosing the method"): at 300
       digits, h = 1/100, theta = 1, beta = EB = 1 (71,669 direct terms,
       0.2 s against the closed form's 0.66 s) auto takes the direct sum,
       which the threshold of (bits/100)^0.7 alone (35,600 terms) had not;
       it overlaps the closed form at 100 digits */
    set_model(p, 200, 2);
    fmpq_set_si(p->h, 1, 100);
    p->has_theta = 1;
    p->theta_pi = 0;
    fmpq_one(p->theta);
    CHECKP(eval_method_q(z, info, CAPMOB_UR, p, CAPMOB_METHOD_AUTO, 300) == CAPMOB_OK, p, "ur, 300 digits");
    CHECKP(info->method == CAPMOB_METHOD_DIRECT, p, "auto took the dearer closed form for ur at 300 digits");
    CHECKP(eval_method_q(w, info, CAPMOB_UR, p, CAPMOB_METHOD_FRACTION, 100) == CAPMOB_OK && acb_overlaps(z, w), p,
           "ur at 300 digits (auto) and the closed form at 100 disagree");
    p->has_theta = 0;
    fmpq_zero(p->theta);

    /* auto by predicted cost (docs/fraction-sum.md, "Where the method
       applies"): at 1000 digits, b = 1/30 (17,990 direct terms, 80 ms
       against the closed form's 0.3 s) takes the direct sum, which the fixed
       threshold of (bits/100)^0.7 thousand terms had not; b = 1/300 (175,000
       terms) the closed form; the two methods overlap at b = 1/30 */
    set_model(p, 30, 0);
    CHECKP(eval_method(z, info, p, CAPMOB_METHOD_AUTO, 1000) == CAPMOB_OK, p, "b = 1/30, 1000 digits");
    CHECKP(info->method == CAPMOB_METHOD_DIRECT, p, "auto took the dearer closed form at b = 1/30, 1000 digits");
    CHECKP(eval_method(w, info, p, CAPMOB_METHOD_FRACTION, 1000) == CAPMOB_OK, p, "the closed form, 1000 digits");
    CHECKP(acb_overlaps(z, w), p, "direct and closed form at 1000 digits");
    set_model(p, 300, 0);
    CHECKP(eval_method(z, info, p, CAPMOB_METHOD_AUTO, 1000) == CAPMOB_OK, p, "b = 1/300, 1000 digits");
    CHECKP(info->method == CAPMOB_METHOD_FRACTION, p, "auto took the dearer direct sum at b = 1/300, 1000 digits");

    capmob_point_clear(p); capmob_params_clear(par);
    acb_clear(z); acb_clear(w); arb_clear(r); capmob_info_clear(info);
    fmpq_clear(one);
    flint_randclear(st);
    return test_finish();
}
