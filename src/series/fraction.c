/* The self-mobility series (and U_r at the poles theta = 0, pi) in closed
   form, at a cost that does not grow as xi -> 1.

   For n >= 2 the general term is g_n = y^n F(n), y = x^2, with F = NUM/DEN
   rational in n (tools/derive_series.py; the _u table, whose coefficients are
   polynomials in u = 1 - y, so that the (1 - y) factors of the planar limit
   carry no cancellation).  Divide, F = Q + R/DEN with deg R < deg DEN = d;
   when the d roots rho_k of DEN are simple,

       R/DEN = sum_k r_k / (n - rho_k),   r_k = R(rho_k) / DEN'(rho_k),

   and for N0 >= 2

       sum_{n>=N0} g_n = sum_j Q_j sum_{n>=N0} n^j y^n
                         + sum_k r_k y^N0 Phi(y, 1, N0 - rho_k),

   with Phi the Lerch transcendent sum_{m>=0} y^m/(m + a) (Arb's
   acb_dirichlet_lerch_phi) and the power sums in closed form
   (_capmob_sum_nk_geom).  Every root is enclosed with a proved isolation
   (below), so each term is a ball function of an exact root evaluated on a
   ball that contains it: the result encloses the exact tail with no
   truncation.  Proofs in docs/fraction-sum.md. */

#include <math.h>
#include <stdlib.h>
#include "acb_dirichlet.h"
#include "acb_calc.h"
#include "arb_calc.h"         /* ARB_CALC_SUCCESS: acb_calc.h does not include it with FLINT 3 */
#include "arb_hypgeom.h"
#include "arb_poly.h"           /* the geometric kernel's series; not in acb_poly.h with FLINT 3 */
#include "series/series.h"

/* Encloses the roots of P, a polynomial of degree d >= 1 with ball
   coefficients whose leading one excludes 0: each roots[k] contains exactly
   one root of every polynomial in the family, and distinct k give disjoint
   balls, so all roots are simple.  Returns 0 when that is not proved.

   Inclusion: for a polynomial of degree d and any m with P'(m) != 0, the disk
   |z - m| <= d |P(m)/P'(m)| holds a root (P'/P = sum_i 1/(m - z_i)).  The d
   disks around the approximations, if pairwise disjoint, each hold at least
   one root, hence exactly one. */
static int
_isolate_roots(acb_ptr roots, const acb_poly_t P, int have_initial, slong prec)
{
    slong d = acb_poly_degree(P), k, i;
    acb_poly_t dP;
    acb_t m, v, w;
    mag_t num, den, r;
    int ok = 1;

    if (d < 1 || acb_contains_zero(P->coeffs + d))
        return 0;
    /* approximations (the Arb iteration reports its own isolation count;
       capmob redoes the inclusion itself, below, so that the proof rests on
       the theorem above only) */
    if (have_initial)
    {
        acb_ptr init = _acb_vec_init(d);
        for (k = 0; k < d; k++)
            acb_get_mid(init + k, roots + k);
        acb_poly_find_roots(roots, P, init, 20 * prec, prec);
        _acb_vec_clear(init, d);
    }
    else
        acb_poly_find_roots(roots, P, NULL, 20 * prec, prec);

    acb_poly_init(dP); acb_init(m); acb_init(v); acb_init(w);
    mag_init(num); mag_init(den); mag_init(r);
    acb_poly_derivative(dP, P, prec);
    for (k = 0; k < d && ok; k++)
    {
        /* a few Newton steps on the midpoint: the iteration above can stall
           short of full accuracy (roots at 0, roots of very different size);
           only the approximation changes, the proof below is unaffected */
        acb_get_mid(m, roots + k);
        for (i = 0; i < 3; i++)
        {
            acb_poly_evaluate(v, P, m, prec);
            acb_poly_evaluate(w, dP, m, prec);
            if (acb_contains_zero(w))
                break;
            acb_div(v, v, w, prec);
            acb_sub(m, m, v, prec);
            acb_get_mid(m, m);
        }
        acb_poly_evaluate(v, P, m, prec);
        acb_poly_evaluate(w, dP, m, prec);
        acb_get_mag(num, v);
        acb_get_mag_lower(den, w);
        if (mag_is_zero(den))
        {
            ok = 0;
            break;
        }
        mag_div(r, num, den);
        mag_mul_ui(r, r, d);
        acb_set(roots + k, m);
        acb_add_error_mag(roots + k, r);
    }
    for (k = 0; k < d && ok; k++)
        for (i = k + 1; i < d && ok; i++)
            if (acb_overlaps(roots + k, roots + i))
                ok = 0;
    acb_poly_clear(dP); acb_clear(m); acb_clear(v); acb_clear(w);
    mag_clear(num); mag_clear(den); mag_clear(r);
    return ok;
}

/* Phi(z, 1, a) = sum_{m>=0} z^m/(m + a) for 0 < z < 1 and a ball a that
   contains no pole of Phi.  Arb's acb_dirichlet_lerch_phi gives no finite
   enclosure for an inexact a in parts of the range, so it is called at the
   midpoint a_m and the mean value theorem covers the rest:
   |Phi(a) - Phi(a_m)| <= |a - a_m| sup |dPhi/da|, dPhi/da = -sum z^m/(m+a)^2,
   and over the ball, with sigma <= Re a and s <= |Im a|,
       sum_m 1/|m + a|^2 <= 1/sigma^2 + 1/sigma              (sigma > 0),
       sum_m 1/|m + a|^2 <= (pi/s) coth(pi s) <= pi/s + 1/s^2  (s > 0)
   (docs/fraction-sum.md).  Returns 0 when neither holds. */
static int
_lerch_phi_1(acb_t res, const acb_t z, const acb_t a, slong prec)
{
    acb_t one, am;
    arb_t t;
    mag_t r, M, s;
    int ok = 1;
    acb_init(one); acb_init(am); arb_init(t); mag_init(r); mag_init(M); mag_init(s);
    if (arb_is_positive(acb_realref(a)))
    {
        /* 1/sigma^2 + 1/sigma, upwards */
        mag_t u;
        mag_init(u);
        arb_get_mag_lower(s, acb_realref(a));
        mag_one(u);
        mag_div(u, u, s);
        mag_mul(M, u, u);
        mag_add(M, M, u);
        mag_clear(u);
    }
    else
    {
        arb_get_mag_lower(s, acb_imagref(a));
        if (mag_is_zero(s))
            ok = 0;
        else
        {
            mag_t u;
            mag_init(u);
            mag_one(u);
            mag_div(u, u, s);                 /* 1/s, upwards */
            mag_mul(M, u, u);
            mag_set_ui_2exp_si(r, 13, -2);    /* 13/4 > pi, exactly */
            mag_mul(u, u, r);
            mag_add(M, M, u);
            mag_clear(u);
        }
    }
    if (ok)
    {
        acb_one(one);
        acb_get_mid(am, a);
        if (arb_is_negative(acb_realref(z)))
        {
            /* z = -w, w > 0: Arb's Lerch gives no enclosure there for some
               a (large negative Re a); split the series into even and odd m:
               Phi(-w, 1, a) = Phi(w^2, 1, a/2)/2 - (w/2) Phi(w^2, 1, (a+1)/2) */
            acb_t w2, a2, t;
            acb_init(w2); acb_init(a2); acb_init(t);
            acb_sqr(w2, z, prec);
            acb_mul_2exp_si(a2, am, -1);
            acb_dirichlet_lerch_phi(res, w2, one, a2, prec);
            acb_add_ui(a2, am, 1, ARF_PREC_EXACT);    /* exact, as am: see above */
            acb_mul_2exp_si(a2, a2, -1);
            acb_dirichlet_lerch_phi(t, w2, one, a2, prec);
            acb_mul(t, t, z, prec);           /* z = -w */
            acb_add(res, res, t, prec);
            acb_mul_2exp_si(res, res, -1);
            acb_clear(w2); acb_clear(a2); acb_clear(t);
        }
        else
            acb_dirichlet_lerch_phi(res, z, one, am, prec);
        mag_hypot(r, arb_radref(acb_realref(a)), arb_radref(acb_imagref(a)));
        mag_mul(r, r, M);
        acb_add_error_mag(res, r);
        ok = acb_is_finite(res);
    }
    acb_clear(one); acb_clear(am); arb_clear(t); mag_clear(r); mag_clear(M); mag_clear(s);
    return ok;
}

/* The first index of the closed-form tail: 2, or further, so that every
   pole near the real axis (|Im rho| < 1/4) has Re(N0 - rho) >= 5/4 and no
   Lerch argument N0 - rho is close to a pole of Phi; at most max_N0. */
static slong
_choose_N0(acb_srcptr roots, slong d, slong max_N0)
{
    slong k, N0 = 2;
    for (k = 0; k < d; k++)
    {
        double re = arf_get_d(arb_midref(acb_realref(roots + k)), ARF_RND_NEAR);
        double im = arf_get_d(arb_midref(acb_imagref(roots + k)), ARF_RND_NEAR);
        if (fabs(im) < 0.25 && re > N0 - 1.25)
        {
            if (!(re < max_N0))
                return -1;
            N0 = FLINT_MAX(N0, (slong) ceil(re + 1.25));
        }
    }
    return N0;
}

#define MAX_N0 100000

/* Bits lost to clusters of poles: a pair of poles at distance delta has
   residues of size about 1/delta that cancel, and its roots, residues and
   their products with the Lerch values each lose about log2(1/delta) bits;
   measured losses at b = 1e-3 .. 1e-8 stay below 4 log2(1/delta) (from the
   closest pair of approximate roots).  A guess only: the result's radius is
   what is checked. */
/* |mid a - mid b| in doubles: a distance that chooses work, never a bound */
static double
_mid_dist(const acb_t a, const acb_t b)
{
    double dr = arf_get_d(arb_midref(acb_realref(a)), ARF_RND_NEAR)
        - arf_get_d(arb_midref(acb_realref(b)), ARF_RND_NEAR);
    double di = arf_get_d(arb_midref(acb_imagref(a)), ARF_RND_NEAR)
        - arf_get_d(arb_midref(acb_imagref(b)), ARF_RND_NEAR);
    return sqrt(dr * dr + di * di);
}

static slong
_cluster_guard(acb_srcptr roots, slong d)
{
    slong k, i;
    double dmin = 1.0;
    for (k = 0; k < d; k++)
        for (i = k + 1; i < d; i++)
        {
            double dd = _mid_dist(roots + k, roots + i);
            if (dd < dmin)
                dmin = dd;
        }
    if (!(dmin > 1e-300))
        return 2000;
    return (slong) ceil(-4 * log2(dmin));
}

/* The bits partial fractions lose where a pole's share far exceeds the
   term: F = Q + sum_k r_k/(n - rho_k) with |r_k/(n - rho_k)| >> |F(n)| makes
   Q and the poles cancel (self at b = 1/100, beta = 1.3e-7: r = 4e12 at
   rho = -1/2 + 2.2e5 i, 24 bits, and the result came out 150 times wider
   than the direct sum's).  log2 of max_k |r_k/(2 - rho_k)| over |F(2)|, in
   doubles from 64-bit balls, 0 below RESIDUE_GUARD_MIN (the 16 guard bits
   the isolation adds cover that): a choice of precision only. */
#define RESIDUE_GUARD_MIN 8

static slong
_residue_guard(const acb_poly_t num, const acb_poly_t den, acb_srcptr roots, slong d)
{
    const slong lp = 64;
    acb_poly_t Q, R, dd;
    acb_t r, t, two;
    mag_t m, big, f;
    slong k, g = 0;
    acb_poly_init(Q); acb_poly_init(R); acb_poly_init(dd);
    acb_init(r); acb_init(t); acb_init(two);
    mag_init(m); mag_init(big); mag_init(f);
    acb_poly_divrem(Q, R, num, den, lp);
    acb_poly_derivative(dd, den, lp);
    acb_set_ui(two, 2);
    for (k = 0; k < d; k++)
    {
        acb_get_mid(t, roots + k);
        acb_poly_evaluate(r, R, t, lp);
        acb_poly_evaluate(t, dd, t, lp);
        acb_div(r, r, t, lp);                 /* r_k */
        acb_get_mid(t, roots + k);
        acb_sub(t, two, t, lp);
        acb_div(r, r, t, lp);                 /* r_k/(2 - rho_k) */
        acb_get_mag(m, r);
        mag_max(big, big, m);
    }
    acb_poly_evaluate(r, num, two, lp);
    acb_poly_evaluate(t, den, two, lp);
    acb_div(r, r, t, lp);
    acb_get_mag_lower(f, r);
    if (mag_is_finite(big) && !mag_is_zero(f))
    {
        double l = mag_get_d_log2_approx(big) - mag_get_d_log2_approx(f);
        g = l > RESIDUE_GUARD_MIN && l < 1e4 ? (slong) ceil(l) : 0;
    }
    acb_poly_clear(Q); acb_poly_clear(R); acb_poly_clear(dd);
    acb_clear(r); acb_clear(t); acb_clear(two);
    mag_clear(m); mag_clear(big); mag_clear(f);
    return g;
}

/* NUM and DEN of a _u table at working precision wp */
static void
_fraction_polys(acb_poly_t num, acb_poly_t den, arb_t u, const capmob_series_table_t *tab,
                const capmob_params_t par, slong wp)
{
    int top_a = _capmob_table_degree_alpha(tab->den, tab->den_len);
    int top_b = _capmob_table_degree_alphaB(tab->den, tab->den_len);
    /* u = 1 - y = h (2 + h) y, without cancellation */
    arb_add_ui(u, par->h, 2, wp);
    arb_mul(u, u, par->h, wp);
    arb_mul(u, u, par->y, wp);
    _capmob_table_poly_var(num, tab->num, tab->num_len, par, top_a, top_b, u, wp);
    _capmob_table_poly_var(den, tab->den, tab->den_len, par, top_a, top_b, u, wp);
}

/* W_n of the deformation series at cos(theta) = c: P_n(c) for U_r,
   dP_n/dtheta = -sin(theta) P_n'(c) for U_theta */
static void
_legendre_w(arb_t w, int quantity, slong n, const capmob_params_t par, slong prec)
{
    arb_t P, dP;
    arb_init(P); arb_init(dP);
    arb_hypgeom_legendre_p_ui(P, dP, n, par->cos_theta, prec);
    if (quantity == CAPMOB_UR)
        arb_swap(w, P);
    else
    {
        arb_mul(w, dP, par->sin_theta, prec);
        arb_neg(w, w);
    }
    arb_clear(P); arb_clear(dP);
}

/* term n < N0 of a series, without its prefactor: self, U_r
   ((nu/2) a_n + n b_n) P_n, or U_theta ((n+3)/2 a_n + b_n) dP_n/dtheta */
static int
_head_term(acb_t g, int quantity, slong n, const capmob_params_t par, const arb_t xn, slong prec)
{
    acb_t cr, ct;
    arb_t w;
    int status;
    if (quantity == CAPMOB_SELF)
        return _capmob_self_term(g, n, par, xn, prec);
    acb_init(cr); acb_init(ct); arb_init(w);
    status = capmob_deformation_coeffs(cr, ct, n, par, xn, prec);
    _legendre_w(w, quantity, n, par, prec);
    acb_mul_arb(g, quantity == CAPMOB_UR ? cr : ct, w, prec);
    acb_clear(cr); acb_clear(ct); arb_clear(w);
    return status;
}

#define PSI_MAX 1.45             /* the steepest ray: 83 degrees off the real axis */
#define RAY_LOSS 16              /* growth g at most sigma/16: see _best_ray */

/* The ray for the pole rho = re + i im: among psi = PSI_MAX i/12, |i| <= 12,
   the one (*index = i) with the largest decay sigma = N0 cos psi -
   Re(rho e^{i psi}) whose growth g = max(0, Re(rho e^{i psi})) is at most
   sigma/RAY_LOSS (or, with none such, the largest sigma, *g_ok = 0);
   returns sigma.

   Why the growth: K(w) = G(w) - head is formed by subtraction, with an
   absolute error of about 2^-prec |G| wherever |w| is small, and the factor
   e^{rho u} multiplies it by e^{g v} out to V ~ prec ln 2/sigma, where the
   integrand itself has decayed: about prec g/sigma bits are lost.  A pole
   at 0.5008 - 0.036i with N0 = 2 lost 150 of 410 bits, and U_r at 100
   digits was redone at 497 and 621 bits (0.95 s, one pass 0.2 s). */
static double
_best_ray_any(int *index, int *g_ok, double *sigma_any, double re, double im, slong N0)
{
    double best = -1, any = -1;
    int i, bi = 0, ai = 0;
    for (i = -12; i <= 12; i++)
    {
        double ps = PSI_MAX * i / 12, gr = re * cos(ps) - im * sin(ps);
        double sg = N0 * cos(ps) - gr;
        if (sg > any)
            any = sg, ai = i;
        if (sg > best && RAY_LOSS * FLINT_MAX(gr, 0.0) <= sg)
            best = sg, bi = i;
    }
    *g_ok = best > 0;
    *index = *g_ok ? bi : ai;
    *sigma_any = any;
    return *g_ok ? best : any;
}

static double
_best_ray(int *index, int *g_ok, double re, double im, slong N0)
{
    double any;
    return _best_ray_any(index, g_ok, &any, re, im, N0);
}

/* ---- the deformation away from the poles (docs/fraction-sum.md, "U_r and
   U_theta at any theta") ----

   K(w) = sum_{n>=N0} w^n W_n from the generating function
   G(w) = sum_n w^n P_n(c) = 1/(sqrt(1 - w e^{i theta}) sqrt(1 - w e^{-i theta}))
   (each factor has positive real part for |w| < 1: no branch to follow), with
   sum_n w^n dP_n/dtheta = -sin(theta) w G^3, minus the head n < N0. */
typedef struct
{
    int quantity;
    slong N0;
    const capmob_params_t *par;
    acb_t eth, dir;             /* e^{i theta}, e^{i psi} */
    acb_srcptr rho, wt;         /* the m poles sharing the ray, and their
                                   weights (NULL: one pole, weight 1) */
    slong m;
    acb_srcptr mu;              /* with clusters (else NULL): pole j is the
                                   centre of mu + j Jmax, its J[j] moments,
                                   radius eps[j], weight wt[j] = sum |r| */
    const slong *J;
    mag_srcptr eps;
    slong Jmax;
    acb_ptr headw;              /* W_n, n < N0 */
    const capmob_point_struct *pt;  /* the point, for cos(theta) to any precision (or NULL) */
}
kint_t;

/* K(w) (order 0) */
static int
_kernel(acb_t res, const acb_t w, const kint_t *k, int analytic, slong prec)
{
    acb_t a, b, G, t;
    slong n;
    acb_init(a); acb_init(b); acb_init(G); acb_init(t);
    acb_mul(a, w, k->eth, prec);
    acb_sub_ui(a, a, 1, prec);
    acb_neg(a, a);
    acb_conj(t, k->eth);
    acb_mul(b, w, t, prec);
    acb_sub_ui(b, b, 1, prec);
    acb_neg(b, b);
    acb_rsqrt_analytic(a, a, analytic, prec);
    acb_rsqrt_analytic(b, b, analytic, prec);
    acb_mul(G, a, b, prec);
    if (k->quantity == CAPMOB_UR)
        acb_set(res, G);
    else
    {
        acb_pow_ui(t, G, 3, prec);
        acb_mul(t, t, w, prec);
        acb_mul_arb(res, t, (*k->par)->sin_theta, prec);
        acb_neg(res, res);
    }
    /* minus the head */
    acb_one(t);
    for (n = 0; n < k->N0; n++)
    {
        acb_submul(res, t, k->headw + n, prec);
        acb_mul(t, t, w, prec);
    }
    acb_clear(a); acb_clear(b); acb_clear(G); acb_clear(t);
    return 0;
}

/* sum_{i<J} mu_i u^i/i! for the cluster j of k, with the rest of
   sum_k r_k e^{tau_k u} = sum_i mu_i u^i/i! (tau_k = rho_k - centre,
   |tau_k| <= eps) bounded by M (eps |u|)^J/J! e^{eps |u|}, M = sum |r_k| */
static void
_cluster_factor(acb_t q, const kint_t *k, slong j, const acb_t u, slong prec)
{
    acb_t p;
    mag_t a, b, f;
    slong i, J = k->J[j];
    acb_init(p); mag_init(a); mag_init(b); mag_init(f);
    acb_zero(q);
    acb_one(p);
    for (i = 0; i < J; i++)
    {
        acb_addmul(q, p, k->mu + j * k->Jmax + i, prec);
        acb_mul(p, p, u, prec);
        acb_div_ui(p, p, i + 1, prec);
    }
    if (!mag_is_zero(k->eps + j))
    {
        acb_get_mag(a, u);
        mag_mul(a, a, k->eps + j);                /* eps |u| */
        mag_exp(b, a);
        mag_pow_ui(a, a, J);
        mag_mul(a, a, b);
        mag_rfac_ui(f, J);
        mag_mul(a, a, f);
        acb_get_mag(b, k->wt + j);
        mag_mul(a, a, b);
        acb_add_error_mag(q, a);
    }
    acb_clear(p); mag_clear(a); mag_clear(b); mag_clear(f);
}

/* K(w) at w = x e^{-v}, v real (psi = 0, where the poles near the real
   axis take most of the integrand evaluations), in real arithmetic, at
   about a third of the cost: G = (1 - 2cw + w^2)^{-1/2}, the product of the
   two conjugate principal roots of _kernel (each factor has positive real
   part, so the product is the positive root of |1 - w e^{i theta}|^2).  The
   radicand is formed as (1 - w)^2 + 2w (1 - c), with 1 - w = x (h - expm1(-v))
   and 1 - c = sin^2/(1 + c) for c >= 0: as 1 - 2cw + w^2 it cancels (at
   h = 7e-7, theta = 1.4e-4 it is 1e-12 and lost 40 bits, and the pass
   climbed to 1184 bits in vain) */
static void
_kernel_real(arb_t res, arb_t w, const arb_t v, const kint_t *k, slong prec)
{
    const capmob_params_struct *par = *k->par;
    arb_t t, a;
    slong n;
    arb_init(t); arb_init(a);
    arb_neg(t, v);
    arb_expm1(t, t, prec);
    arb_sub(t, par->h, t, prec);
    arb_mul(t, t, par->x, prec);              /* 1 - w */
    arb_sub_ui(w, t, 1, prec);
    arb_neg(w, w);                            /* w */
    arb_sqr(t, t, prec);
    if (arb_is_nonnegative(par->cos_theta))
    {
        arb_add_ui(a, par->cos_theta, 1, prec);
        arb_div(a, par->sin_theta, a, prec);
        arb_mul(a, a, par->sin_theta, prec);
    }
    else
    {
        arb_sub_ui(a, par->cos_theta, 1, prec);
        arb_neg(a, a);
    }
    arb_mul(a, a, w, prec);
    arb_mul_2exp_si(a, a, 1);
    arb_add(t, t, a, prec);                   /* (1 - w)^2 + 2w (1 - c) */
    arb_rsqrt(res, t, prec);
    if (k->quantity != CAPMOB_UR)
    {
        arb_pow_ui(t, res, 3, prec);
        arb_mul(t, t, w, prec);
        arb_mul(res, t, par->sin_theta, prec);
        arb_neg(res, res);
    }
    /* minus the head, by Horner */
    arb_zero(t);
    for (n = k->N0 - 1; n >= 0; n--)
    {
        arb_mul(t, t, w, prec);
        arb_add(t, t, acb_realref(k->headw + n), prec);
    }
    arb_sub(res, res, t, prec);
    arb_clear(t); arb_clear(a);
}

/* the integrand e^{i psi} (sum_k c_k e^{rho_k u}) K(x e^{-u}), u = v e^{i psi}
   (one K for every pole on the ray) */
static int
_pole_integrand(acb_ptr out, const acb_t v, void *param, slong order, slong prec)
{
    const kint_t *k = param;
    acb_t u, w, e, t;
    slong j;
    if (order > 1)
        flint_abort();
    acb_init(u); acb_init(w); acb_init(e); acb_init(t);
    acb_mul(u, v, k->dir, prec);
    if (order == 0 && acb_is_real(u))
    {
        /* a node on the real ray: w = x e^{-v} real */
        _kernel_real(acb_realref(out), acb_realref(w), acb_realref(u), k, prec);
        arb_zero(acb_imagref(out));
    }
    else
    {
        acb_neg(w, u);
        acb_exp(w, w, prec);
        acb_mul_arb(w, w, (*k->par)->x, prec);
        _kernel(out, w, k, order != 0, prec);
    }
    for (j = 0; j < k->m; j++)
    {
        acb_mul(t, k->rho + j, u, prec);
        acb_exp(t, t, prec);
        if (k->wt == NULL)
            acb_add(e, e, t, prec);
        else if (k->mu == NULL)
            acb_addmul(e, t, k->wt + j, prec);
        else
        {
            acb_t q;
            acb_init(q);
            _cluster_factor(q, k, j, u, prec);
            acb_addmul(e, t, q, prec);
            acb_clear(q);
        }
    }
    acb_mul(out, out, e, prec);
    acb_mul(out, out, k->dir, prec);
    acb_clear(u); acb_clear(w); acb_clear(e); acb_clear(t);
    return 0;
}

/* ln |z| of a ball's midpoint, in doubles, within [-1e4, 1e4] (-1e4 for 0):
   a weight's scale */
static double
_log_abs(const acb_t z)
{
    mag_t m;
    double l;
    mag_init(m);
    arf_get_mag(m, arb_midref(acb_realref(z)));
    {
        mag_t q;
        mag_init(q);
        arf_get_mag(q, arb_midref(acb_imagref(z)));
        mag_max(m, m, q);
        mag_clear(q);
    }
    l = mag_is_zero(m) ? -1e4 : mag_get_d_log2_approx(m) * 0.6931471805599453;
    l = FLINT_MAX(-1e4, FLINT_MIN(1e4, l));   /* a scale; and the caller casts it */
    mag_clear(m);
    return l;
}

/* The integral's part beyond V, sum_k |c_k| C_W x^N0 e^{-sigma_k V} /
   (sigma_k (1 - x)^2), 1 - x = h x, from lower bounds sg of the sigma_k (see
   _pole_sum) */
static void
_pole_tail(mag_t tail, const kint_t *k, arb_srcptr sg, double V, slong prec)
{
    arb_t e, xN, hx2;
    mag_t m, q;
    slong j;
    arb_init(e); arb_init(xN); arb_init(hx2); mag_init(m); mag_init(q);
    arb_pow_ui(xN, (*k->par)->x, k->N0, prec);
    arb_mul(hx2, (*k->par)->h, (*k->par)->x, prec);
    arb_sqr(hx2, hx2, prec);
    mag_zero(tail);
    for (j = 0; j < k->m; j++)
    {
        arb_set_d(e, V);
        arb_mul(e, e, sg + j, prec);
        arb_neg(e, e);
        arb_exp(e, e, prec);
        arb_mul(e, e, xN, prec);
        arb_div(e, e, hx2, prec);
        arb_div(e, e, sg + j, prec);
        if (k->quantity != CAPMOB_UR)
            arb_mul_si(e, e, k->N0 + 1, prec);
        arb_get_mag(m, e);
        if (k->wt != NULL)
        {
            acb_get_mag(q, k->wt + j);
            mag_mul(m, m, q);
        }
        mag_add(tail, tail, m);
    }
    arb_clear(e); arb_clear(xN); arb_clear(hx2); mag_clear(m); mag_clear(q);
}

/* T(rho) = sum_{n>=N0} x^n W_n/(n - rho)
          = e^{i psi} int_0^inf e^{rho u} K(x e^{-u}) dv,  u = v e^{i psi},
   valid when cos psi > 0 and sigma = N0 cos psi - Re(rho e^{i psi}) > 0 (each
   term's integral converges to 1/(n - rho), and the sum converges absolutely);
   psi = PSI_MAX index/12 from _best_ray.  |K(w)| <= C_W |w|^N0/(1-|w|)^2 with
   C_W = 1 (U_r, |P_n| <= 1) or N0 + 1 (U_theta, |dP_n/dtheta| <= n + 1/2 <= ...),
   so the part beyond V is at most C_W x^N0 e^{-sigma V}/(sigma (1-x)^2).
   For the m poles of k sharing the ray, with weights c_k, res =
   sum_k c_k T(rho_k) from one integral, its tail the sum of the poles'
   tails times |c_k|, V long enough for each, and the tolerance scaled by
   the smallest |c_k| (each pole's share is then held as a lone pole's was). */
static int
_pole_sum(acb_t res, kint_t *k, int index, slong prec)
{
    double V = 0, wmin = 1, *sig = flint_malloc(sizeof(double) * k->m), *lw = flint_malloc(sizeof(double) * k->m);
    double omx = arf_get_d(arb_midref((*k->par)->h), ARF_RND_NEAR);  /* 1 - x ~ h */
    arb_t psi, c, sn;
    arb_ptr sg = _arb_vec_init(k->m);
    acb_t a, b;
    mag_t tol, tail;
    slong j;
    int ok = 1;
    arb_init(psi); arb_init(c); arb_init(sn);
    acb_init(a); acb_init(b);
    mag_init(tol); mag_init(tail);
    arb_set_d(psi, PSI_MAX * index / 12);     /* an exact dyadic angle */
    arb_sin_cos(sn, c, psi, prec);
    acb_set_arb_arb(k->dir, c, sn);
    /* each sigma_k, rigorously, from below; V from the slowest */
    for (j = 0; j < k->m && ok; j++)
    {
        acb_mul(a, k->rho + j, k->dir, prec);
        arb_mul_si(sg + j, c, k->N0, prec);
        arb_sub(sg + j, sg + j, acb_realref(a), prec);
        if (k->mu != NULL)
        {
            /* every pole of the cluster: |Re(tau e^{i psi})| <= eps */
            arb_t em;
            arb_init(em);
            arf_set_mag(arb_midref(em), k->eps + j);
            arb_sub(sg + j, sg + j, em, prec);
            arb_clear(em);
        }
        if (!arb_is_positive(sg + j))
            ok = 0;
        sig[j] = arf_get_d(arb_midref(sg + j), ARF_RND_NEAR);
        lw[j] = k->wt == NULL ? 0 : _log_abs(k->wt + j);
    }
    if (!ok)
        goto done;
    for (j = 0; j < k->m; j++)
        wmin = j == 0 || lw[j] < wmin ? lw[j] : wmin;     /* log of the smallest weight */
    for (j = 0; j < k->m; j++)
    {
        /* V: this pole's part of the bound beyond it below 2^-(prec+20) c_min */
        double Vj = ((prec + 20) * 0.6931471805599453 + (lw[j] - wmin) + log((double) k->N0 + 1)
                     - 2 * log(omx / (1 + omx)) - log(sig[j])) / sig[j];
        V = FLINT_MAX(V, Vj > 0 ? Vj : 1 / sig[j]);
    }
    _pole_tail(tail, k, sg, V, prec);
    /* the integral over [0, V] */
    acb_zero(a);
    acb_set_d(b, V);
    mag_set_ui_2exp_si(tol, 1, (slong) floor(wmin / 0.6931471805599453) - (prec + 20));
    {
        /* a budget: an integrand that is hard here (a pole the ray passes
           close by, many turns of e^{rho u}) makes the pass fail and the
           caller fall back to the direct sum, rather than crawl */
        acb_calc_integrate_opt_t opt;
        acb_calc_integrate_opt_init(opt);
        opt->eval_limit = 20000;
        if (acb_calc_integrate(res, _pole_integrand, k, a, b, prec, tol, opt, prec) != ARB_CALC_SUCCESS
            || !acb_is_finite(res))
            ok = 0;
    }
    acb_add_error_mag(res, tail);
done:
    flint_free(sig); flint_free(lw);
    _arb_vec_clear(sg, k->m);
    arb_clear(psi); arb_clear(c); arb_clear(sn);
    acb_clear(a); acb_clear(b);
    mag_clear(tol); mag_clear(tail);
    return ok;
}

/* ---- far poles of U_r, U_theta by the expansion in 1/rho (docs/fraction-sum.md,
   "Far poles of U_r, U_theta") ----

   f(u) = K(x e^{-u}) = sum_j f_j u^j is analytic on the disc |u| <= r when r
   is below the distance to the nearest singularity, u = ln x +- i theta;
   with M >= |f| there and s = -Re(rho e^{i psi}) > 0 on a ray with cos psi > 0,

       T(rho) = int_ray e^{rho u} f(u) du = sum_{j<J} f_j j!/(-rho)^{j+1} + R,
       |R| <= 2 M J!/(s^{J+1} r^J) + e^{-s r/2} (C_W/(h x)^2 + 4 M)/s

   whenever s r >= 4J.  A pole with |rho| r in the thousands (near the plane,
   |rho| ~ 1/h) takes a few dozen f_j, formed once for all such poles by
   power series, where its integral took 1,000 to 4,000 integrand
   evaluations. */

#define FAR_SERIES_JMAX 160      /* a longer expansion: the integral is cheaper */
#define FAR_SERIES_N0_MAX 64     /* the head costs N0 J in the series */

typedef struct
{
    double r;                    /* the disc |u| <= r (a dyadic of 8 bits) */
    mag_t M;                     /* >= |f| on it; 0: no expansion here */
    mag_t B;                     /* >= |K(w)| for |w| <= x: C_W/(h x)^2 */
    acb_ptr f;                   /* f_j, j < len (NULL: not yet formed) */
    slong len;
}
far_series_t;

/* >= |f(u)| on the ball u: |G| = |a|^{-1/2} |b|^{-1/2} with a, b = 1 - e^{+-i theta} w
   (on either branch), times |sin(theta) w| |G|^2 for U_theta, plus |head|;
   0 when a or b may vanish on the ball */
static void
_far_series_bound(mag_t M, const acb_t u, const void *ctx, slong prec)
{
    const kint_t *k = ctx;
    const capmob_params_struct *par = *k->par;
    acb_t w, a, t;
    mag_t ma, mb, g;
    slong n;
    acb_init(w); acb_init(a); acb_init(t);
    mag_init(ma); mag_init(mb); mag_init(g);
    acb_neg(w, u);
    acb_exp(w, w, prec);
    acb_mul_arb(w, w, par->x, prec);
    acb_mul(a, w, k->eth, prec);
    acb_sub_ui(a, a, 1, prec);
    acb_get_mag_lower(ma, a);
    acb_conj(t, k->eth);
    acb_mul(a, w, t, prec);
    acb_sub_ui(a, a, 1, prec);
    acb_get_mag_lower(mb, a);
    mag_mul_lower(ma, ma, mb);
    mag_zero(M);
    if (!mag_is_zero(ma))
    {
        mag_rsqrt(g, ma);
        if (k->quantity != CAPMOB_UR)
        {
            mag_pow_ui(M, g, 3);
            acb_get_mag(ma, w);
            mag_mul(M, M, ma);
            arb_get_mag(ma, par->sin_theta);
            mag_mul(g, M, ma);
        }
        /* the head, by Horner on the ball */
        acb_zero(a);
        for (n = k->N0 - 1; n >= 0; n--)
        {
            acb_mul(a, a, w, prec);
            acb_add(a, a, k->headw + n, prec);
        }
        acb_get_mag(ma, a);
        mag_add(M, g, ma);
    }
    acb_clear(w); acb_clear(a); acb_clear(t);
    mag_clear(ma); mag_clear(mb); mag_clear(g);
}

#define FAR_SERIES_ARCS 16

/* r = d0/2 from below, rounded down to 8 bits (d0 a lower bound of the
   distance from 0 to the nearest singularity of f), and M the largest of
   bound() over FAR_SERIES_ARCS balls of radius 1.01 r pi/ARCS about
   r e^{2 pi i (k + 1/2)/ARCS}, which cover the circle |u| = r: by the
   maximum modulus principle M >= |f| on the disc.  Returns 0 (M = 0) when
   r or a bound is not proved. */
static int
_far_series_disc(far_series_t *F, const arb_t d0, void (*bound)(mag_t, const acb_t, const void *, slong),
                 const void *ctx)
{
    const slong lp = 64;         /* bounds: low precision serves */
    arf_t lo;
    acb_t u;
    mag_t m;
    slong i;
    int ex, ok = 1;
    double e;
    arf_init(lo); acb_init(u); mag_init(m);
    mag_zero(F->M);
    arb_get_lbound_arf(lo, d0, lp);
    e = 0.5 * arf_get_d(lo, ARF_RND_DOWN);
    if (!(e > 1e-300) || !(e < 1e300))
        ok = 0;
    else
    {
        double mm = frexp(e, &ex);
        F->r = ldexp(floor(ldexp(mm, 8)), ex - 8);   /* 8 bits, down: r <= d0/2 */
    }
    for (i = 0; i < FAR_SERIES_ARCS && ok; i++)
    {
        double ph = 2 * 3.141592653589793 * (i + 0.5) / FAR_SERIES_ARCS;
        acb_set_d_d(u, F->r * cos(ph), F->r * sin(ph));
        mag_set_d(arb_radref(acb_realref(u)), 1.01 * F->r * 3.141592653589793 / FAR_SERIES_ARCS);
        mag_set(arb_radref(acb_imagref(u)), arb_radref(acb_realref(u)));
        bound(m, u, ctx, lp);
        if (mag_is_zero(m) || !mag_is_finite(m))
            ok = 0;
        mag_max(F->M, F->M, m);
    }
    if (!ok)
        mag_zero(F->M);
    arf_clear(lo); acb_clear(u); mag_clear(m);
    return ok;
}

static void
_far_series_init_empty(far_series_t *F)
{
    mag_init(F->M); mag_init(F->B);
    F->f = NULL;
    F->len = 0;
    F->r = 0;
}

/* r, M and B for the kernel of k (M = 0 when they are not proved).  a and
   b vanish only at u = ln x +- i theta + 2 pi i m, at least
   d0 = sqrt(ln(1 + h)^2 + theta'^2) from 0, theta' = acos(cos theta) in
   [0, pi]: f is analytic on |u| < d0 */
static void
_far_series_init(far_series_t *F, const kint_t *k)
{
    const capmob_params_struct *par = *k->par;
    const slong lp = 64;
    arb_t t, d0;
    _far_series_init_empty(F);
    if (k->N0 > FAR_SERIES_N0_MAX)
        return;
    arb_init(t); arb_init(d0);
    arb_log1p(d0, par->h, lp);
    arb_sqr(d0, d0, lp);
    arb_acos(t, par->cos_theta, lp);
    arb_sqr(t, t, lp);
    arb_add(d0, d0, t, lp);
    arb_sqrt(d0, d0, lp);
    if (_far_series_disc(F, d0, _far_series_bound, k))
    {
        /* B = C_W/(h x)^2 */
        arb_mul(t, par->h, par->x, lp);
        arb_sqr(t, t, lp);
        arb_inv(t, t, lp);
        if (k->quantity != CAPMOB_UR)
            arb_mul_si(t, t, k->N0 + 1, lp);
        arb_get_mag(F->B, t);
        if (!mag_is_finite(F->B))
            mag_zero(F->M);
    }
    arb_clear(t); arb_clear(d0);
}

/* The same for the geometric kernel of the self series and of U_r at the
   poles: f(u) = sum_{n>=N0} (z e^{-u})^n = (z e^{-u})^N0/(1 - z e^{-u}),
   0 < |z| < 1 real, singular only where z e^{-u} = 1, at
   u = ln|z| + i arg z + 2 pi i m: d0 = |ln z| (z > 0) or pi (z < 0); and
   B = |z|^N0/(1 - |z|) >= |f| where |z e^{-u}| <= |z| */
typedef struct
{
    const arb_struct *z;
    slong N0;
}
geom_kernel_t;

/* >= |z e^{-u}|^N0/|1 - z e^{-u}| on the ball u; 0 when 1 - z e^{-u} may vanish */
static void
_geom_series_bound(mag_t M, const acb_t u, const void *ctx, slong prec)
{
    const geom_kernel_t *g = ctx;
    acb_t q;
    mag_t a, b;
    acb_init(q); mag_init(a); mag_init(b);
    acb_neg(q, u);
    acb_exp(q, q, prec);
    acb_mul_arb(q, q, g->z, prec);
    acb_get_mag(a, q);
    mag_pow_ui(a, a, g->N0);
    acb_sub_ui(q, q, 1, prec);
    acb_get_mag_lower(b, q);
    mag_zero(M);
    if (!mag_is_zero(b))
        mag_div(M, a, b);
    acb_clear(q); mag_clear(a); mag_clear(b);
}

static void
_geom_series_init(far_series_t *F, const geom_kernel_t *g)
{
    const slong lp = 64;
    arb_t t, d0;
    _far_series_init_empty(F);
    arb_init(t); arb_init(d0);
    if (arb_is_positive(g->z))
    {
        arb_log(d0, g->z, lp);
        arb_neg(d0, d0);
    }
    else if (arb_is_negative(g->z))
        arb_const_pi(d0, lp);
    else
        arb_zero(d0);                         /* a ball about 0: no expansion */
    arb_abs(t, g->z);
    if (arb_is_positive(d0) && _far_series_disc(F, d0, _geom_series_bound, g))
    {
        /* B = |z|^N0/(1 - |z|) */
        arb_sub_ui(d0, t, 1, lp);
        arb_neg(d0, d0);
        arb_pow_ui(t, t, g->N0, lp);
        arb_div(t, t, d0, lp);
        arb_get_mag(F->B, t);
        if (!arb_is_positive(d0) || !mag_is_finite(F->B))
            mag_zero(F->M);
    }
    arb_clear(t); arb_clear(d0);
}

static void
_far_series_clear(far_series_t *F)
{
    if (F->f != NULL)
        _acb_vec_clear(F->f, F->len);
    mag_clear(F->M); mag_clear(F->B);
}

/* The J the pole re + i im needs, with the ray (*index) that makes s
   largest; 0 when the expansion does not reach 2^-(prec+20) within
   FAR_SERIES_JMAX terms (a choice in doubles: _far_series_T proves) */
static slong
_far_series_J(int *index, const far_series_t *F, double re, double im, slong prec)
{
    double s = -1, sr, lM, goal = -(double) (prec + 20);
    slong i, J;
    if (mag_is_zero(F->M))
        return 0;
    for (i = -12; i <= 12; i++)
    {
        double ps = PSI_MAX * i / 12, si = -(re * cos(ps) - im * sin(ps));
        if (si > s)
            s = si, *index = (int) i;
    }
    sr = s * F->r;
    if (!(sr >= 8))
        return 0;
    lM = mag_get_d_log2_approx(F->M);
    {
        /* the part beyond r/2: e^{-s r/2} (B + 4M)/s */
        mag_t b;
        double lb;
        mag_init(b);
        mag_mul_2exp_si(b, F->M, 2);
        mag_add(b, b, F->B);
        lb = mag_get_d_log2_approx(b);
        mag_clear(b);
        if (-0.5 * sr / 0.6931471805599453 + lb - log2(s) > goal)
            return 0;
    }
    for (J = 1; J <= FAR_SERIES_JMAX && 4 * J <= sr; J++)
        if (1 + lM + lgamma((double) J + 1) / 0.6931471805599453 - (J + 1) * log2(s) - J * log2(F->r) <= goal)
            return J;
    return 0;
}

/* the same for the pole rho, from its midpoint */
static slong
_far_series_J_at(int *index, const far_series_t *F, const acb_t rho, slong prec)
{
    return _far_series_J(index, F, arf_get_d(arb_midref(acb_realref(rho)), ARF_RND_NEAR),
                         arf_get_d(arb_midref(acb_imagref(rho)), ARF_RND_NEAR), prec);
}

/* e = c e^{a u} mod u^len: the coefficients c a^j/j! */
static void
_exp_lin_series(arb_poly_t e, const arb_t c, slong a, slong len, slong prec)
{
    arb_t t;
    slong j;
    arb_init(t);
    arb_poly_fit_length(e, len);
    arb_set(t, c);
    for (j = 0; j < len; j++)
    {
        arb_set(e->coeffs + j, t);
        arb_mul_si(t, t, a, prec);
        arb_div_ui(t, t, j + 1, prec);
    }
    _arb_poly_set_length(e, len);
    _arb_poly_normalise(e);
    arb_clear(t);
}

/* f_j, j < len: the Taylor coefficients of f(u) = K(x e^{-u}) at u = 0, from
   w = x e^{-u}, G = (1 - e^{i theta} w)^{-1/2} (1 - e^{-i theta} w)^{-1/2}
   (principal branches: both constant terms have positive real part), U_theta
   -sin(theta) w G^3, minus the head sum_{n<N0} W_n x^n e^{-n u} */
static void
_far_series_coeffs(far_series_t *F, const void *ctx, slong len, slong prec)
{
    const kint_t *k = ctx;
    const capmob_params_struct *par = *k->par;
    acb_poly_t w, a, b, g;
    arb_poly_t ew;
    acb_t c, e;
    arb_t t;
    slong j, n;
    acb_poly_init(w); acb_poly_init(a); acb_poly_init(b); acb_poly_init(g);
    arb_poly_init(ew);
    acb_init(c); acb_init(e); arb_init(t);
    _exp_lin_series(ew, par->x, -1, len, prec);    /* x e^{-u}: x (-1)^j/j! */
    acb_poly_set_arb_poly(w, ew);
    acb_poly_scalar_mul(a, w, k->eth, prec);
    acb_poly_neg(a, a);
    acb_poly_add_si(a, a, 1, prec);
    acb_conj(e, k->eth);
    acb_poly_scalar_mul(b, w, e, prec);
    acb_poly_neg(b, b);
    acb_poly_add_si(b, b, 1, prec);
    acb_poly_rsqrt_series(a, a, len, prec);
    acb_poly_rsqrt_series(b, b, len, prec);
    acb_poly_mullow(g, a, b, len, prec);
    if (k->quantity != CAPMOB_UR)
    {
        acb_poly_pow_ui_trunc_binexp(a, g, 3, len, prec);
        acb_poly_mullow(g, a, w, len, prec);
        acb_set_arb(e, par->sin_theta);
        acb_neg(e, e);
        acb_poly_scalar_mul(g, g, e, prec);
    }
    F->f = _acb_vec_init(len);
    F->len = len;
    for (j = 0; j < len; j++)
        acb_poly_get_coeff_acb(F->f + j, g, j);
    arb_one(t);
    for (n = 0; n < k->N0; n++)
    {
        acb_mul_arb(c, k->headw + n, t, prec);    /* W_n x^n (-n)^j/j! */
        for (j = 0; j < len; j++)
        {
            acb_sub(F->f + j, F->f + j, c, prec);
            acb_mul_si(c, c, -n, prec);
            acb_div_ui(c, c, j + 1, prec);
        }
        arb_mul(t, t, par->x, prec);
    }
    acb_poly_clear(w); acb_poly_clear(a); acb_poly_clear(b); acb_poly_clear(g);
    arb_poly_clear(ew);
    acb_clear(c); acb_clear(e); arb_clear(t);
}

/* f_j, j < len, of the geometric kernel: z^N0 e^{-N0 u} times the
   reciprocal series of 1 - z e^{-u} (real coefficients) */
static void
_geom_series_coeffs(far_series_t *F, const void *ctx, slong len, slong prec)
{
    const geom_kernel_t *g = ctx;
    arb_poly_t e, d;
    arb_t t;
    slong j;
    arb_poly_init(e); arb_poly_init(d); arb_init(t);
    _exp_lin_series(d, g->z, -1, len, prec);       /* z e^{-u} */
    arb_poly_neg(d, d);
    arb_poly_add_si(d, d, 1, prec);
    arb_poly_inv_series(d, d, len, prec);
    arb_one(t);
    _exp_lin_series(e, t, -g->N0, len, prec);      /* e^{-N0 u} */
    arb_poly_mullow(d, d, e, len, prec);
    arb_pow_ui(t, g->z, g->N0, prec);
    arb_poly_scalar_mul(d, d, t, prec);
    F->f = _acb_vec_init(len);
    F->len = len;
    for (j = 0; j < len; j++)
    {
        arb_poly_get_coeff_arb(t, d, j);
        acb_set_arb(F->f + j, t);
    }
    arb_poly_clear(e); arb_poly_clear(d); arb_clear(t);
}

/* T(rho) from its first J f_j (F->len >= J) on the ray index, with the
   remainder above; returns 0 when s r >= 4J is not proved */
static int
_far_series_T(acb_t res, const far_series_t *F, slong J, int index, const acb_t rho, slong prec)
{
    arb_t psi, c, sn, s;
    acb_t q, p;
    mag_t sl, rl, a, b;
    slong j;
    int ok = 0;
    arb_init(psi); arb_init(c); arb_init(sn); arb_init(s);
    acb_init(q); acb_init(p);
    mag_init(sl); mag_init(rl); mag_init(a); mag_init(b);
    arb_set_d(psi, PSI_MAX * index / 12);
    arb_sin_cos(sn, c, psi, prec);
    acb_set_arb_arb(p, c, sn);
    acb_mul(p, p, rho, prec);
    arb_neg(s, acb_realref(p));               /* s = -Re(rho e^{i psi}) */
    if (!arb_is_positive(s))
        goto done;
    arb_get_mag_lower(sl, s);
    mag_set_d(rl, F->r);                      /* exact: 8 bits */
    mag_mul_lower(a, sl, rl);
    mag_set_ui(b, 4 * J);
    if (mag_cmp(a, b) < 0)
        goto done;
    /* sum_{j<J} f_j j!/(-rho)^{j+1} */
    acb_inv(q, rho, prec);
    acb_neg(q, q);
    acb_set(p, q);
    acb_zero(res);
    for (j = 0; j < J; j++)
    {
        acb_addmul(res, F->f + j, p, prec);
        acb_mul(p, p, q, prec);
        acb_mul_ui(p, p, j + 1, prec);
    }
    /* 2 M J!/(s^{J+1} r^J) */
    mag_fac_ui(a, J);
    mag_mul(a, a, F->M);
    mag_mul_2exp_si(a, a, 1);
    mag_pow_ui_lower(b, sl, J + 1);
    mag_div(a, a, b);
    mag_pow_ui_lower(b, rl, J);
    mag_div(a, a, b);
    acb_add_error_mag(res, a);
    /* e^{-s r/2} (B + 4M)/s */
    mag_mul_lower(b, sl, rl);
    mag_mul_2exp_si(b, b, -1);
    mag_expinv(b, b);
    mag_mul_2exp_si(a, F->M, 2);
    mag_add(a, a, F->B);
    mag_mul(a, a, b);
    mag_div(a, a, sl);
    acb_add_error_mag(res, a);
    ok = acb_is_finite(res);
done:
    arb_clear(psi); arb_clear(c); arb_clear(sn); arb_clear(s);
    acb_clear(q); acb_clear(p);
    mag_clear(sl); mag_clear(rl); mag_clear(a); mag_clear(b);
    return ok;
}

/* T(rho) by the expansion, the kernel's coefficients from coeffs(F, ctx,
   len, prec), formed (again) only when F holds fewer than the J asked;
   J_force > 0 takes that many where the expansion serves at all.  0 when it
   does not serve. */
static int
_far_series_at(acb_t res, far_series_t *F, void (*coeffs)(far_series_t *, const void *, slong, slong),
               const void *ctx, const acb_t rho, slong J_force, slong prec)
{
    int index;
    slong J = _far_series_J_at(&index, F, rho, prec);
    if (J == 0)
        return 0;
    if (J_force > 0)
        J = J_force;
    if (F->len < J)
    {
        if (F->f != NULL)
            _acb_vec_clear(F->f, F->len);
        coeffs(F, ctx, J, prec);
    }
    return _far_series_T(res, F, J, index, rho, prec);
}

/* sum_{n>=N0} n^j x^n W_n, j = 0, 1, from G and its derivative at w = x:
   U_r: G, x G' = x (c - x) G^3;  U_theta: -s x G^3, -s x (G^3 + 3x (c - x) G^5) */
static void
_legendre_moment(acb_t res, int j, const kint_t *k, slong prec)
{
    const capmob_params_t *par = k->par;
    acb_t G, w, t, G3;
    arb_t cm;
    slong n;
    acb_init(G); acb_init(w); acb_init(t); acb_init(G3); arb_init(cm);
    acb_set_arb(w, (*par)->x);
    {
        kint_t k0 = *k;
        k0.N0 = 0;
        k0.quantity = CAPMOB_UR;
        _kernel(G, w, &k0, 0, prec);          /* G(x) */
    }
    arb_sub(cm, (*par)->cos_theta, (*par)->x, prec);   /* c - x */
    acb_pow_ui(G3, G, 3, prec);
    if (k->quantity == CAPMOB_UR)
    {
        if (j == 0)
            acb_set(res, G);
        else
        {
            acb_mul_arb(res, G3, cm, prec);
            acb_mul_arb(res, res, (*par)->x, prec);
        }
    }
    else
    {
        if (j == 0)
            acb_mul_arb(res, G3, (*par)->x, prec);
        else
        {
            acb_pow_ui(t, G, 5, prec);
            acb_mul_arb(t, t, cm, prec);
            acb_mul_arb(t, t, (*par)->x, prec);
            acb_mul_ui(t, t, 3, prec);
            acb_add(t, t, G3, prec);
            acb_mul_arb(res, t, (*par)->x, prec);
        }
        acb_mul_arb(res, res, (*par)->sin_theta, prec);
        acb_neg(res, res);
    }
    /* minus the head: n^j x^n W_n, n < N0 */
    acb_one(t);
    for (n = 0; n < k->N0; n++)
    {
        acb_t q;
        acb_init(q);
        acb_mul(q, t, k->headw + n, prec);
        if (j == 1)
            acb_mul_si(q, q, n, prec);
        acb_sub(res, res, q, prec);
        acb_mul_arb(t, t, (*par)->x, prec);
        acb_clear(q);
    }
    acb_clear(G); acb_clear(w); acb_clear(t); acb_clear(G3); arb_clear(cm);
}

/* The pole integrals need, for every pole, an angle psi (|psi| <= PSI_MAX)
   with sigma = N0 cos psi - Re(rho e^{i psi}) > 0 (see _pole_sum), a sigma
   that is not small against |rho - N0|, and a growth at most sigma/RAY_LOSS
   (_best_ray): a pole near the positive real axis has none until N0 is
   raised past it (to about 17 Re rho: N0 = 9 for rho near 1/2); at most
   max_N0, else -1 (the caller falls back). */
#define MAX_N0_LEGENDRE 20000

/* whether N0 serves the pole re + i im */
static int
_legendre_N0_serves(double re, double im, slong N0)
{
    int index, g_ok;
    double any, best = _best_ray_any(&index, &g_ok, &any, re, im, N0);
    /* the decay sigma must be a fair part of |rho - N0|, the rate at which
       e^{rho u} turns along the ray: else the integrand oscillates many
       times over its decay length and the quadrature crawls; and the growth
       limit must not cost more than half the decay the best ray has (a pole
       at 0.5008 - 0.036i with N0 = 7 took a ray at -69 degrees with sigma
       2.3, 1,864 integrand evaluations, where N0 = 9 gives psi = 0 and 8.5) */
    return g_ok && best >= 1 && best >= 0.2 * hypot(re - N0, im) && best >= 0.5 * any;
}

static slong
_legendre_N0(acb_srcptr roots, slong d, slong N0, slong max_N0)
{
    slong k;
    int changed = 1;
    /* raising N0 for one pole only lengthens the others' decay, but can
       shorten it against |rho - N0|: until no pole asks for more */
    while (changed)
    {
        changed = 0;
        for (k = 0; k < d; k++)
        {
            double re = arf_get_d(arb_midref(acb_realref(roots + k)), ARF_RND_NEAR);
            double im = arf_get_d(arb_midref(acb_imagref(roots + k)), ARF_RND_NEAR);
            if (_legendre_N0_serves(re, im, N0))
                continue;
            if (!(re + 2 < max_N0))
                return -1;                    /* also a NaN: checked before the cast */
            if (re + 2 > N0)
                N0 = (slong) ceil(re) + 2;
            while (N0 < max_N0 && !_legendre_N0_serves(re, im, N0))
                N0 += 1 + N0 / 64;
            if (N0 >= max_N0)
                return -1;
            changed = 1;
        }
    }
    return N0;
}

#define CLUSTER_LOG2 24          /* poles closer than 2^-24 form a cluster */

/* cl[j] = the first pole of j's cluster (single linkage at 2^-CLUSTER_LOG2,
   from the midpoints); returns whether any pole has company */
static int
_clusters(slong *cl, acb_srcptr roots, slong d)
{
    slong j, i, q;
    int any = 0;
    for (j = 0; j < d; j++)
        cl[j] = j;
    for (j = 0; j < d; j++)
        for (i = j + 1; i < d; i++)
            if (_mid_dist(roots + j, roots + i) < ldexp(1.0, -CLUSTER_LOG2))
            {
                slong a = cl[j], b = cl[i];
                for (q = 0; q < d; q++)
                    if (cl[q] == FLINT_MAX(a, b))
                        cl[q] = FLINT_MIN(a, b);
                any = 1;
            }
    return any;
}

/* The cluster with first pole j0 as one item (docs/fraction-sum.md,
   "Clusters by their moments"): centre c (the exact midpoint of j0's ball),
   mu_i = sum_k r_k tau_k^i for i < J (tau_k = rho_k - c, at prec_hi),
   eps >= every |tau_k|, M >= sum |r_k|.  J: the first with
   M (eps V)^J/J! below 2^-(prec + 20), V = 2^10 (the rays are shorter). */
static void
_cluster_item(acb_t c, acb_ptr mu, slong *J, mag_t eps, mag_t M, const slong *cl, slong j0, acb_srcptr roots,
              acb_srcptr r, slong d, slong Jmax, slong prec, slong prec_hi)
{
    acb_t tau, p;
    mag_t a;
    slong q, i;
    double l;
    acb_init(tau); acb_init(p); mag_init(a);
    acb_get_mid(c, roots + j0);
    _acb_vec_zero(mu, Jmax);
    mag_zero(eps);
    mag_zero(M);
    for (q = 0; q < d; q++)
        if (cl[q] == j0)
        {
            acb_sub(tau, roots + q, c, prec_hi);
            acb_get_mag(a, tau);
            mag_max(eps, eps, a);
            acb_get_mag(a, r + q);
            mag_add(M, M, a);
            acb_set(p, r + q);
            for (i = 0; i < Jmax; i++)
            {
                acb_add(mu + i, mu + i, p, prec_hi);
                acb_mul(p, p, tau, prec_hi);
            }
        }
    l = mag_get_d_log2_approx(M);
    for (*J = 1; *J < Jmax; (*J)++)
    {
        /* log2 of M (eps 2^10)^J / J! */
        double e = l + *J * (mag_get_d_log2_approx(eps) + 10) - lgamma((double) *J + 1) / 0.6931471805599453;
        if (mag_is_zero(eps) || e < -(prec + 20))
            break;
    }
    for (i = 0; i < *J; i++)
        acb_set_round(mu + i, mu + i, prec);
    acb_clear(tau); acb_clear(p); mag_clear(a);
}

/* ---- a pole by a split of its sum (docs/fraction-sum.md, "A split of the
   pole sum") ----

   For any v0 > 0 and rho off {N0, N0 + 1, ...}, termwise
   1/(n - rho) = int_0^{v0} e^{-(n - rho) v} dv + e^{-(n - rho) v0}/(n - rho), so

       T(rho) = int_0^{v0} e^{rho v} K(x e^{-v}) dv + e^{rho v0} sum_{n>=N0} q^n W_n/(n - rho),

   q = x e^{-v0} (the segment is finite and sum x^n |W_n| converges, so sum
   and integral commute).  No ray and no condition on rho: the integral is
   short, the series converges like q^n, summed to N1 with the rest at most
   e^{Re(rho) v0} (N1 + 1) q^N1/((1 - q)^2 (N1 - |rho|)) (|W_n| <= n + 1/2,
   N1 > |rho|).  For the moderate poles near the plane (|rho| ~ 10 to 1000,
   h ~ 1e-3 .. 3e-2), whose rays turn tens of times over their decay (U_r at
   h = 1.18e-3, rho = 27.4 - 16.1i: 5,311 integrand evaluations), v0 is
   chosen so that e^{rho v} turns about once over the segment and grows by
   at most e^8. */

#define SPLIT_N1_MAX 6000

/* v0 (a power of 2) for the pole re + i im: min(1, 4/sqrt|rho|, 8/Re rho) */
static double
_split_v0(double re, double im)
{
    double a = hypot(re, im), v = FLINT_MIN(1.0, 4 / sqrt(a));
    int ex;
    if (re > 0)
        v = FLINT_MIN(v, 8 / re);
    frexp(v, &ex);
    return ldexp(1.0, ex - 1);                /* the power of 2 at or below v */
}

/* N1 for the tail bound to fall below 2^-(prec+20) (doubles: a choice; the
   bound is proved where it is added), or 0 past SPLIT_N1_MAX */
static slong
_split_N1(double v0, double re, double im, double h, slong N0, slong prec)
{
    double lq = -v0 - log1p(h), a = hypot(re, im), g = FLINT_MAX(re, 0.0) * v0;
    double l1q = -log(-expm1(lq)), goal = (prec + 20) * 0.6931471805599453;
    slong N = FLINT_MAX(N0, (slong) (2 * a) + 2);
    while (N <= SPLIT_N1_MAX && g + log(N + 1.0) + N * lq + 2 * l1q - log(N - a) > -goal)
        N += 1 + N / 8;
    return N <= SPLIT_N1_MAX ? N : 0;
}

/* s += sum_k r_k T(rho_k) for the m poles of one v0 (weights r), their
   integral shared; 0 when the integral fails */
static int
_split_group(acb_t s, kint_t *k, acb_srcptr rho, acb_srcptr r, slong m, double v0, slong N1, arb_srcptr W,
             slong prec)
{
    acb_t a, b, t, e, S;
    arb_t q, qn, v;
    mag_t tol, tail, u;
    double remax = 0, wmin = 0;
    slong j, n, wp;
    int ok = 1;
    acb_init(a); acb_init(b); acb_init(t); acb_init(e); acb_init(S);
    arb_init(q); arb_init(qn); arb_init(v);
    mag_init(tol); mag_init(tail); mag_init(u);
    for (j = 0; j < m; j++)
    {
        double l = _log_abs(r + j);
        remax = FLINT_MAX(remax, arf_get_d(arb_midref(acb_realref(rho + j)), ARF_RND_NEAR));
        wmin = j == 0 || l < wmin ? l : wmin;
    }
    /* the integral and the series each up to e^{Re(rho) v0}: so many bits more */
    wp = prec + 8 + (slong) ceil(remax * v0 * 1.4426950408889634);
    /* the integral over [0, v0], on the real ray */
    acb_one(k->dir);
    k->rho = rho;
    k->m = m;
    k->wt = r;
    k->mu = NULL;
    arb_set_d(v, v0);                         /* exact: a power of 2 */
    acb_zero(a);
    acb_set_arb(b, v);
    mag_set_ui_2exp_si(tol, 1, (slong) floor(wmin / 0.6931471805599453) - (prec + 20));
    {
        acb_calc_integrate_opt_t opt;
        acb_calc_integrate_opt_init(opt);
        opt->eval_limit = 20000;
        if (acb_calc_integrate(t, _pole_integrand, k, a, b, wp, tol, opt, wp) != ARB_CALC_SUCCESS
            || !acb_is_finite(t))
            ok = 0;
    }
    acb_add(s, s, t, wp);
    /* the series: e^{rho v0} sum_{N0<=n<N1} q^n W_n/(n - rho), and the rest */
    arb_neg(q, v);
    arb_exp(q, q, wp);
    arb_mul(q, q, (*k->par)->x, wp);          /* q = x e^{-v0} */
    for (j = 0; j < m && ok; j++)
    {
        acb_zero(S);
        arb_pow_ui(qn, q, k->N0, wp);
        for (n = k->N0; n < N1; n++)
        {
            acb_sub_si(t, rho + j, n, wp);
            acb_neg(t, t);
            acb_inv(t, t, wp);
            arb_mul(v, qn, W + n, wp);
            acb_addmul_arb(S, t, v, wp);
            arb_mul(qn, qn, q, wp);
        }
        /* the rest: (N1 + 1) q^N1/((1 - q)^2 (N1 - |rho|)), times e^{Re rho v0} below */
        arb_get_mag(tail, qn);
        mag_mul_ui(tail, tail, N1 + 1);
        arb_sub_ui(v, q, 1, wp);
        arb_neg(v, v);
        arb_get_mag_lower(u, v);
        mag_mul_lower(u, u, u);
        mag_div(tail, tail, u);
        acb_get_mag(u, rho + j);
        {
            mag_t nm;
            mag_init(nm);
            mag_set_ui_lower(nm, N1);
            mag_sub_lower(u, nm, u);          /* N1 - |rho|, from below */
            mag_clear(nm);
        }
        mag_div(tail, tail, u);
        acb_add_error_mag(S, tail);
        arb_set_d(v, v0);
        acb_mul_arb(e, rho + j, v, wp);
        acb_exp(e, e, wp);                    /* e^{rho v0} */
        acb_mul(S, S, e, wp);
        acb_addmul(s, S, r + j, wp);
    }
    acb_clear(a); acb_clear(b); acb_clear(t); acb_clear(e); acb_clear(S);
    arb_clear(q); arb_clear(qn); arb_clear(v);
    mag_clear(tol); mag_clear(tail); mag_clear(u);
    return ok;
}

/* s += r_j T(rho_j) for the lone poles not yet done (every one, the poles
   near the real axis too: at psi = 0 their rays took 1,000 evaluations), by
   the split, one integral for each v0; each marked done.  0 when an
   integral failed (the pass then fails, as with the rays). */
static int
_split_poles(acb_t s, int *done, kint_t *k, acb_srcptr r, acb_srcptr roots, const slong *cl, slong d, slong prec)
{
    double *v0 = flint_malloc(sizeof(double) * d);
    slong *N1 = flint_calloc(d, sizeof(slong)), Nmax = 0, j, i, q, m;
    acb_ptr grho = _acb_vec_init(d), gr = _acb_vec_init(d);
    arb_ptr W = NULL;
    double h = arf_get_d(arb_midref((*k->par)->h), ARF_RND_NEAR);
    int ok = 1;
    for (j = 0; j < d; j++)
    {
        double re = arf_get_d(arb_midref(acb_realref(roots + j)), ARF_RND_NEAR);
        double im = arf_get_d(arb_midref(acb_imagref(roots + j)), ARF_RND_NEAR);
        int lone = !done[j] && fabs(re) < 1e12 && fabs(im) < 1e12;
        for (q = 0; q < d && lone; q++)
            lone = q == j || cl[q] != j;
        if (!lone)
            continue;
        v0[j] = _split_v0(re, im);
        N1[j] = _split_N1(v0[j], re, im, h, k->N0, prec);
        Nmax = FLINT_MAX(Nmax, N1[j]);
    }
    if (Nmax > 0)
    {
        /* W_n, n < Nmax, once (the recurrences above the working precision) */
        capmob_legendre_t L;
        const capmob_params_struct *par = *k->par;
        slong wp = prec + 8 + 64;
        W = _arb_vec_init(Nmax);
        /* cos(theta) from the point to the recurrence's precision: its
           anchors then come every ~80 steps or more, not every ~32 (a
           U_theta at h = 1e-5, 30 digits: the W_n to 3251 took 7.6 ms of
           its 24) */
        _capmob_legendre_init_point(&L, par->cos_theta, k->pt, wp);
        for (i = 0; i < Nmax; i++)
        {
            if (i > 1)
                _capmob_legendre_next(&L, i - 1, wp);
            if (k->quantity == CAPMOB_UR)
                arb_set(W + i, i == 0 ? L.Pm : L.P);
            else if (i == 0)
                arb_zero(W + i);
            else
            {
                arb_mul(W + i, L.dP, par->sin_theta, wp);
                arb_neg(W + i, W + i);
            }
        }
        _capmob_legendre_clear(&L);
    }
    for (j = 0; j < d && ok; j++)
    {
        if (N1[j] == 0 || done[j])
            continue;
        for (i = j, m = 0; i < d; i++)
            if (N1[i] > 0 && !done[i] && v0[i] == v0[j])
            {
                acb_set(grho + m, roots + i);
                acb_set(gr + m, r + i);
                N1[j] = FLINT_MAX(N1[j], N1[i]);
                done[i] = 1;
                m++;
            }
        ok = _split_group(s, k, grho, gr, m, v0[j], N1[j], W, prec);
    }
    if (W != NULL)
        _arb_vec_clear(W, Nmax);
    flint_free(v0); flint_free(N1);
    _acb_vec_clear(grho, d); _acb_vec_clear(gr, d);
    return ok;
}

/* s += r_j T(rho_j) for the lone poles (cl[j] == j, no other pole in j's
   cluster) that the expansion in 1/rho serves, each marked done */
static void
_far_poles(acb_t s, int *done, const kint_t *k, acb_srcptr r, acb_srcptr roots, const slong *cl, slong d,
           slong prec)
{
    far_series_t F;
    slong *J = flint_calloc(d, sizeof(slong)), Jneed = 0, j, q;
    int *index = flint_calloc(d, sizeof(int));
    acb_t t;
    acb_init(t);
    _far_series_init(&F, k);
    for (j = 0; j < d; j++)
    {
        int lone = !done[j];
        for (q = 0; q < d && lone; q++)
            lone = q == j || cl[q] != j;
        if (lone)
            J[j] = _far_series_J_at(index + j, &F, roots + j, prec);
        Jneed = FLINT_MAX(Jneed, J[j]);
    }
    if (Jneed > 0)
    {
        _far_series_coeffs(&F, k, Jneed, prec);
        for (j = 0; j < d; j++)
            if (J[j] > 0 && _far_series_T(t, &F, J[j], index[j], roots + j, prec))
            {
                acb_addmul(s, t, r + j, prec);
                done[j] = 1;
            }
    }
    _far_series_clear(&F);
    flint_free(J); flint_free(index);
    acb_clear(t);
}

/* s += sum_k r_k T(rho_k), r_k = R(rho_k)/DEN'(rho_k): one integral for
   the poles that share a ray (the poles near the real axis, at 1/2, -1/2,
   -3/2 and their near-twins, all take psi = 0), the residues inside the
   integrand; a lone pole as before, its residue outside.  With clusters,
   the residues (at prec_hi) enter by their moments only, and everything
   else runs at prec. */
static void
_deformation_poles(acb_t s, kint_t *k, const acb_poly_t R, const acb_poly_t dden, acb_srcptr roots, slong d,
                   int *status, slong prec, slong prec_hi)
{
    const slong Jmax = 16;
    acb_ptr r = _acb_vec_init(d), grho = _acb_vec_init(d), gwt = _acb_vec_init(d);
    acb_ptr cen = _acb_vec_init(d), mu = _acb_vec_init(d * Jmax), gmu = _acb_vec_init(d * Jmax);
    mag_ptr eps = _mag_vec_init(d), geps = _mag_vec_init(d), M = _mag_vec_init(d);
    slong *cl = flint_malloc(sizeof(slong) * d), *J = flint_malloc(sizeof(slong) * d), *gJ = flint_malloc(sizeof(slong) * d);
    int *ray = flint_malloc(sizeof(int) * d), *done = flint_calloc(d, sizeof(int)), g_ok, clustered;
    acb_t t;
    slong j, i, m;
    acb_init(t);
    for (j = 0; j < d; j++)
    {
        acb_poly_evaluate(r + j, R, roots + j, prec_hi);
        acb_poly_evaluate(t, dden, roots + j, prec_hi);
        acb_div(r + j, r + j, t, prec_hi);
    }
    clustered = _clusters(cl, roots, d);
    for (j = 0; j < d; j++)
    {
        if (cl[j] != j)
        {
            done[j] = 1;                      /* in its cluster's item */
            continue;
        }
        if (clustered)
            _cluster_item(cen + j, mu + j * Jmax, J + j, eps + j, M + j, cl, j, roots, r, d, Jmax, prec, prec_hi);
        else
            acb_set(cen + j, roots + j);
        _best_ray(ray + j, &g_ok, arf_get_d(arb_midref(acb_realref(cen + j)), ARF_RND_NEAR),
                  arf_get_d(arb_midref(acb_imagref(cen + j)), ARF_RND_NEAR), k->N0);
    }
    _far_poles(s, done, k, r, roots, cl, d, prec);
    if (!_split_poles(s, done, k, r, roots, cl, d, prec))
        *status = CAPMOB_DECLINED;
    for (j = 0; j < d && *status == CAPMOB_OK; j++)
    {
        if (done[j])
            continue;
        for (i = j, m = 0; i < d; i++)
            if (!done[i] && ray[i] == ray[j])
            {
                acb_set(grho + m, cen + i);
                if (clustered)
                {
                    _acb_vec_set(gmu + m * Jmax, mu + i * Jmax, Jmax);
                    gJ[m] = J[i];
                    mag_set(geps + m, eps + i);
                    acb_zero(gwt + m);
                    arf_set_mag(arb_midref(acb_realref(gwt + m)), M + i);
                }
                else
                    acb_set(gwt + m, r + i);
                done[i] = 1;
                m++;
            }
        k->rho = grho;
        k->m = m;
        k->wt = m > 1 || clustered ? gwt : NULL;
        k->mu = clustered ? gmu : NULL;
        k->J = gJ;
        k->eps = geps;
        k->Jmax = Jmax;
        if (!_pole_sum(t, k, ray[j], prec))
            *status = CAPMOB_DECLINED;
        else if (m > 1 || clustered)
            acb_add(s, s, t, prec);
        else
            acb_addmul(s, t, r + j, prec);
    }
    _acb_vec_clear(r, d); _acb_vec_clear(grho, d); _acb_vec_clear(gwt, d);
    _acb_vec_clear(cen, d); _acb_vec_clear(mu, d * Jmax); _acb_vec_clear(gmu, d * Jmax);
    _mag_vec_clear(eps, d); _mag_vec_clear(geps, d); _mag_vec_clear(M, d);
    flint_free(cl); flint_free(J); flint_free(gJ);
    flint_free(ray); flint_free(done);
    acb_clear(t);
}

/* the kernel's constants for quantity at par: e^{i theta}, and W_n for n < N0 */
static void
_kint_init(kint_t *k, int quantity, const capmob_params_t par, slong N0, slong prec)
{
    arb_t w;
    slong n;
    arb_init(w);
    k->quantity = quantity;
    k->N0 = N0;
    k->par = (const capmob_params_t *) par;
    k->pt = NULL;
    acb_init(k->eth); acb_init(k->dir);
    k->headw = _acb_vec_init(N0);
    acb_set_arb_arb(k->eth, par->cos_theta, par->sin_theta);
    for (n = 0; n < N0; n++)
    {
        _legendre_w(w, quantity, n, par, prec);
        acb_set_arb(k->headw + n, w);
    }
    arb_clear(w);
}

static void
_kint_clear(kint_t *k)
{
    acb_clear(k->eth); acb_clear(k->dir);
    _acb_vec_clear(k->headw, k->N0);
}

/* adds to s the tail sum_{n>=N0} x^n F(n) W_n of U_r or U_theta at any theta:
   F = Q + R/DEN, R/DEN = sum_k r_k/(n - rho_k) */
static int
_deformation_tail(acb_t s, const acb_poly_t Q, const acb_poly_t R, const acb_poly_t den,
                  acb_srcptr roots, slong d, int quantity, const capmob_params_t par,
                  const capmob_point_struct *pt, slong N0, slong prec, slong prec_hi)
{
    kint_t k;
    acb_poly_t dden;
    acb_t t;
    slong j;
    int status = CAPMOB_OK;
    if (acb_poly_length(Q) > 2)
        return CAPMOB_DECLINED;           /* moments of order 2 and more: not written */
    _kint_init(&k, quantity, par, N0, prec);
    k.pt = pt;
    acb_poly_init(dden); acb_init(t);
    for (j = 0; j < acb_poly_length(Q); j++)
    {
        _legendre_moment(t, (int) j, &k, prec);
        acb_addmul(s, t, Q->coeffs + j, prec);
    }
    acb_poly_derivative(dden, den, prec_hi);
    _deformation_poles(s, &k, R, dden, roots, d, &status, prec, prec_hi);
    _kint_clear(&k);
    acb_poly_clear(dden); acb_clear(t);
    return status;
}

int
_capmob_series_legendre_far_T(acb_t res, int quantity, const capmob_params_t par, slong N0, const acb_t rho,
                              slong J_force, slong prec)
{
    kint_t k;
    far_series_t F;
    int ok;
    _kint_init(&k, quantity, par, N0, prec);
    _far_series_init(&F, &k);
    ok = _far_series_at(res, &F, _far_series_coeffs, &k, rho, J_force, prec);
    _far_series_clear(&F);
    _kint_clear(&k);
    return ok;
}

int
_capmob_series_legendre_split_T(acb_t res, int quantity, const capmob_params_t par, slong N0, const acb_t rho,
                                slong N1_force, slong prec)
{
    kint_t k;
    acb_t one;
    double re = arf_get_d(arb_midref(acb_realref(rho)), ARF_RND_NEAR);
    double im = arf_get_d(arb_midref(acb_imagref(rho)), ARF_RND_NEAR);
    double v0 = _split_v0(re, im);
    slong N1 = _split_N1(v0, re, im, arf_get_d(arb_midref(par->h), ARF_RND_NEAR), N0, prec), i;
    arb_ptr W;
    int ok = 0;
    if (N1 == 0)
        return 0;
    if (N1_force > 0)
        N1 = N1_force;
    _kint_init(&k, quantity, par, N0, prec);
    acb_init(one);
    acb_one(one);
    W = _arb_vec_init(N1);
    for (i = 0; i < N1; i++)
        _legendre_w(W + i, quantity, i, par, prec + 72);
    acb_zero(res);
    ok = _split_group(res, &k, rho, one, 1, v0, N1, W, prec);
    _arb_vec_clear(W, N1);
    acb_clear(one);
    _kint_clear(&k);
    return ok;
}

int
_capmob_series_fraction_sum(acb_t res, slong *terms, int quantity, const capmob_params_t par,
                            slong prec)
{
    return _capmob_series_fraction_sum_capped(res, terms, quantity, par, NULL, WORD_MAX, prec);
}

/* the _u table of the quantity's general term; NULL where the closed form
   does not apply (U_theta at a pole is exactly 0, other quantities) */
static const capmob_series_table_t *
_fraction_table(int quantity, const capmob_params_t par)
{
    const capmob_quantity_desc_t *d = capmob_quantity_desc(quantity);
    if (d == NULL || (d->weight == CAPMOB_WEIGHT_DP && par->theta_pole))
        return NULL;
    return d->table_u;
}

/* NUM, DEN and DEN's d roots, isolated (docs/fraction-sum.md, the root
   inclusion lemma).  Approximate roots at prec give the cluster guard; then
   the polynomials and the isolation at prec + guard, doubled (at most 3
   times) until the roots are isolated.  Everything after runs at that
   precision (*wp): it is a closed form, and its rounding is what the guard
   pays for.  With the point pt, the parameters are recomputed at *wp into
   parw and *parp points there.  CAPMOB_OK with *roots (d of them), or
   *zero_tail when NUM is exactly 0, or CAPMOB_DECLINED. */
static int
_fraction_isolate(acb_ptr *roots, slong *d, int *zero_tail, acb_poly_t num, acb_poly_t den, arb_t u,
                  const capmob_series_table_t *tab, const capmob_params_struct **parp,
                  capmob_params_t parw, const capmob_point_struct *pt, slong guard_max, slong *wp)
{
    slong prec = *wp, guard, tries;
    _fraction_polys(num, den, u, tab, *parp, prec);
    *d = acb_poly_degree(den);
    if (acb_poly_is_zero(num))
    {
        /* every term from n = 2 on is exactly 0 (no membrane; or U_r at
           alpha = inf, where only mode 1 moves: the rigid capsule); the head
           n = 1 still counts */
        *zero_tail = 1;
        return CAPMOB_OK;
    }
    if (*d < 1 || acb_contains_zero(den->coeffs + *d) || acb_poly_degree(num) - *d > 4)
        return CAPMOB_DECLINED;
    *roots = _acb_vec_init(*d);
    acb_poly_find_roots(*roots, den, NULL, 4 * prec, prec);
    guard = FLINT_MAX(_cluster_guard(*roots, *d), _residue_guard(num, den, *roots, *d));
    if (guard > guard_max)
        return CAPMOB_DECLINED;   /* nearly coincident poles (alphaB -> 0) and a cheap direct sum */
    *wp = prec + guard + 16;
    for (tries = 0; ; tries++)
    {
        if (pt != NULL)
        {
            /* the point's parameters as balls at the working precision: at
               the caller's, their radii (2^-prec) would bound the roots of a
               near-double pole pair to about 2^-prec/delta, whatever the
               guard, and the residues to 2^-prec/delta^2 (measured: utheta
               at theta = 0.1, h = 2e-6 needed a second pass for that) */
            capmob_params_set_point(parw, pt, *wp);
            *parp = parw;
        }
        _fraction_polys(num, den, u, tab, *parp, *wp);
        if (acb_poly_degree(den) == *d && _isolate_roots(*roots, den, 1, *wp))
        {
            /* the guard again, from the isolated roots: the approximations
               at prec may not resolve a cluster at all (bending at
               h = 3.7e-12: 248 bits guessed, 507 needed, and every pole
               integral was run at 661 bits in vain) */
            slong need = FLINT_MAX(_cluster_guard(*roots, *d), _residue_guard(num, den, *roots, *d));
            if (need > guard_max)
                return CAPMOB_DECLINED;
            if (prec + need + 16 <= *wp || tries == 3)
            {
                /* isolated at a doubled precision beyond the need: the
                   rest runs at what the guard asks (the roots and
                   polynomials stay valid balls; bending-only self at
                   b = 2.7e-10 isolated at 1068 bits where 604 suffice, and
                   its poles took 19 ms there) */
                if (tries > 0 && prec + need + 16 < *wp)
                    *wp = prec + need + 16;
                return CAPMOB_OK;
            }
            *wp = prec + need + 16;
            continue;
        }
        if (tries == 3)
            return CAPMOB_DECLINED;
        *wp *= 2;
    }
}

/* The working precision after the isolation, for U_r and U_theta off the
   poles: with clusters, whose residues enter by their moments only
   (_cluster_item), the guard is what the distances between the clusters
   ask, plus a quarter of the guard the closest pair asked (the accuracy the
   cluster guard had left past the tolerance, so that no result comes out
   wider for it) and 32 bits; else prec_hi itself. */
static slong
_cluster_prec(acb_srcptr roots, slong d, slong prec, slong prec_hi)
{
    slong *cl = flint_malloc(sizeof(slong) * d), j, n = 0, wp = prec_hi;
    acb_ptr rep = _acb_vec_init(d);
    if (_clusters(cl, roots, d))
    {
        for (j = 0; j < d; j++)
            if (cl[j] == j)
                acb_set(rep + n++, roots + j);
        wp = prec + _cluster_guard(rep, n) + _cluster_guard(roots, d) / 4 + 32;
        wp = FLINT_MIN(wp, prec_hi);
    }
    flint_free(cl);
    _acb_vec_clear(rep, d);
    return wp;
}

/* z and 1 - z of the geometric factor: self z = y (1 - z = u); U_r at the
   poles z = x cos(theta) = +-x (1 - x = h x, without cancellation) */
static void
_fraction_z(arb_t zr, arb_t one_minus_z, int quantity, const capmob_params_t par, const arb_t u, slong prec)
{
    if (quantity == CAPMOB_SELF)
    {
        arb_set(zr, par->y);
        arb_set(one_minus_z, u);
        return;
    }
    arb_set(zr, par->x);
    if (arb_is_negative(par->cos_theta))
        arb_neg(zr, zr);
    arb_sub_ui(one_minus_z, zr, 1, prec);
    arb_neg(one_minus_z, one_minus_z);
    if (arb_is_positive(zr))
        arb_mul(one_minus_z, par->h, par->x, prec);
}

/* s += the head, n < N0, term by term */
static int
_fraction_head(acb_t s, int quantity, slong N0, const capmob_params_t par, slong prec)
{
    acb_t t;
    arb_t xn;
    slong n;
    int status = CAPMOB_OK;
    acb_init(t); arb_init(xn);
    arb_one(xn);
    for (n = 1; n < N0 && status == CAPMOB_OK; n++)
    {
        arb_mul(xn, xn, par->x, prec);
        status = _head_term(t, quantity, n, par, xn, prec);
        acb_add(s, s, t, prec);
    }
    acb_clear(t); arb_clear(xn);
    return status;
}

/* ---- a pole far from the summation range (docs/fraction-sum.md, "Far
   poles") ----

   S(rho) = sum_{n>=N} z^n/(n - rho), 0 < z < 1, by Euler-Maclaurin on
   g(t) = e^{tL}/(t - rho), L = ln z < 0:

       S = e^{rho L} E1(-(N - rho) L) + g(N)/2 - sum_{k=1}^{K} (B_2k/2k) c_{2k-1} + R,

   c_m = g^{(m)}(N)/m! the Taylor coefficients of g at N, and
   |R| <= 8e (2K)!/(2 pi r)^{2K} z^N/(D |L|) for any r <= min(D/2, 1/|L|),
   D <= |t - rho| on t >= N (Cauchy's estimate of g^{(2K)} on the circle of
   radius r).  Arb's Lerch transcendent loses thousands of bits when
   |N - rho| |L| is large (z = 1 - 8e-8, Im a = 5e10: 7,000 bits, 5 s); here
   the terms shrink like (2K)!/(2 pi r)^{2K}, a few dozen bits each.  (With
   N = N0 here; the caller's head covers n < N0.) */

#define FAR_POLE_K_MAX 200

/* the r = min(D/2, 1/|L|) a pole near the range is moved to (by
   _far_pole_shifted): the remainder shrinks like (2K)!/(2 pi r)^{2K}, at
   best about e^{-2 pi r}, so r must be above prec ln 2/(2 pi) = 0.11 prec
   for any K to serve; prec/8 + 8 leaves K well inside FAR_POLE_K_MAX */
static double
_far_pole_r_want(slong prec)
{
    return (double) (prec / 8 + 8);
}

/* D: |t - rho| >= |Im rho|, and >= t - Re rho >= N - Re rho */
static void
_far_pole_dist(mag_t D, const acb_t rho, slong N, slong prec)
{
    arb_t a;
    mag_t m;
    arb_init(a); mag_init(m);
    arb_get_mag_lower(D, acb_imagref(rho));
    arb_sub_si(a, acb_realref(rho), N, prec);
    arb_neg(a, a);
    if (arb_is_positive(a))
    {
        arb_get_mag_lower(m, a);
        mag_max(D, D, m);
    }
    arb_clear(a); mag_clear(m);
}

/* The K for which 8e (2K)!/((2 pi r)^{2K} |L|) < 2^-(prec + 8) (the error
   against g(N)'s size z^N/D, in doubles: the bound itself is proved in
   _capmob_series_far_pole_sum); 0 when none up to FAR_POLE_K_MAX. */
static slong
_far_pole_K(double r, double absL, slong prec)
{
    double l = log(8 * 2.718281828459045 / absL), target = -(prec + 8) * 0.6931471805599453;
    slong K;
    for (K = 1; K <= FAR_POLE_K_MAX; K++)
    {
        l += log((2.0 * K - 1) * (2.0 * K)) - 2 * log(2 * 3.141592653589793 * r);
        if (l < target)
            return K;
    }
    return 0;
}

/* the Taylor coefficients c_0..c_{len-1} of g(N + t) = z^N e^{tL}/(a + t),
   a = N - rho: (a + t) g = z^N e^{tL} gives a c_m + c_{m-1} = z^N L^m/m! */
static void
_far_pole_taylor(acb_ptr c, slong len, const arb_t L, const arb_t zN, const acb_t a, slong prec)
{
    acb_t q;
    arb_t e;
    slong m;
    acb_init(q); arb_init(e);
    acb_inv(q, a, prec);
    arb_set(e, zN);                           /* z^N L^m/m! */
    acb_mul_arb(c + 0, q, e, prec);
    for (m = 1; m < len; m++)
    {
        arb_mul(e, e, L, prec);
        arb_div_ui(e, e, m, prec);
        acb_neg(c + m, c + m - 1);
        acb_add_arb(c + m, c + m, e, prec);
        acb_mul(c + m, c + m, q, prec);
    }
    acb_clear(q); arb_clear(e);
}

/* E1(w) for w off (-inf, 0].  Arb's E1 cancels at moderate |w| (|w| = 30:
   46 bits lost) and widens an inexact w by far more than E1 varies over it
   (5e-18 became 2e-7), so it is evaluated at the exact midpoint m, once
   more with what was lost, and the rest covered by the mean value
   inequality: |E1(w) - E1(m)| <= |w - m| sup |E1'|, E1' = -e^{-w}/w, over
   the ball (convex, and off the cut). */
void
_capmob_series_e1(acb_t res, const acb_t w, slong prec)
{
    acb_t one, m, t;
    mag_t r, a, b;
    acb_init(one); acb_init(m); acb_init(t);
    mag_init(r); mag_init(a); mag_init(b);
    acb_one(one);
    acb_get_mid(m, w);
    acb_hypgeom_expint(res, one, m, prec);
    {
        /* Arb 2.23 past what the asymptotic series reaches (about
           |w| log2 e bits) sums a convergent series that cancels: at
           w = 151 + 87i it keeps 244 bits at 250 and none from 260 to 500,
           so each retry adds what was still missing */
        slong wp = prec, tries;
        for (tries = 0; tries < 4 && acb_rel_accuracy_bits(res) < prec - 4; tries++)
        {
            wp += prec - FLINT_MAX(0, acb_rel_accuracy_bits(res)) + 16;
            acb_hypgeom_expint(res, one, m, wp);
        }
    }
    acb_neg(t, w);
    acb_exp(t, t, prec);
    acb_get_mag(a, t);
    acb_get_mag_lower(b, w);
    mag_div(a, a, b);
    mag_hypot(r, arb_radref(acb_realref(w)), arb_radref(acb_imagref(w)));
    mag_mul(r, r, a);
    acb_add_error_mag(res, r);
    acb_clear(one); acb_clear(m); acb_clear(t);
    mag_clear(r); mag_clear(a); mag_clear(b);
}

/* S(rho) as above; 0 (nothing done) when it does not apply: z
   outside (0, 1), r = min(D/2, 1/|L|) below 4, -(N - rho) L on or near
   the cut of E1, or no K reaches the precision. */
int
_capmob_series_far_pole_sum(acb_t res, const acb_t rho, const arb_t z, const arb_t one_minus_z, slong N,
                            slong prec)
{
    return _capmob_series_far_pole_sum_K(res, rho, z, one_minus_z, N, 0, prec);
}

/* the same with K_fixed Euler-Maclaurin terms (0: chosen for prec) */
int
_capmob_series_far_pole_sum_K(acb_t res, const acb_t rho, const arb_t z, const arb_t one_minus_z, slong N,
                              slong K_fixed, slong prec)
{
    arb_t L, zN, bk;
    acb_t a, w, t;
    acb_ptr c;
    mag_t D, absL, r, e, u;
    slong K, k, wp;
    int ok = 0;
    if (!arb_is_positive(z) || !arb_is_positive(one_minus_z))
        return 0;
    arb_init(L); arb_init(zN); arb_init(bk);
    acb_init(a); acb_init(w); acb_init(t);
    mag_init(D); mag_init(absL); mag_init(r); mag_init(e); mag_init(u);
    /* L, N - rho and the exponents rho L, -(N - rho) L to wp = prec plus the
       bits of |rho L|: e^{rho L} and E1 are each of size e^{+-|rho L|} and
       their product is not, so an exponent good to 2^-prec absolutely would
       cost log2 |rho L| bits (13 at rho = 2e6, 1 - z = 1/300) */
    {
        double re = arf_get_d(arb_midref(acb_realref(rho)), ARF_RND_NEAR);
        double im = arf_get_d(arb_midref(acb_imagref(rho)), ARF_RND_NEAR);
        double e = hypot(re, im) * 2 * arf_get_d(arb_midref(one_minus_z), ARF_RND_NEAR);  /* >= |rho L| */
        wp = prec + 8 + (e < 1e300 ? (slong) ceil(log2(1 + e)) : 1000);
    }
    arb_neg(L, one_minus_z);
    arb_log1p(L, L, wp);                      /* L = log(1 - (1 - z)), no cancellation */
    arb_get_mag(absL, L);                     /* |L| from above, for r */
    _far_pole_dist(D, rho, N, prec);
    /* r = min(D/2, 1/|L|), from below */
    mag_mul_2exp_si(r, D, -1);
    mag_one(u);
    mag_div_lower(u, u, absL);
    mag_min(r, r, u);
    acb_sub_si(a, rho, N, wp);
    acb_neg(a, a);                            /* a = N - rho */
    acb_mul_arb(w, a, L, wp);
    acb_neg(w, w);                            /* -(N - rho) L */
    if (mag_cmp_2exp_si(r, 2) >= 0
        && (arb_is_positive(acb_realref(w)) || !arb_contains_zero(acb_imagref(w)))
        && (K = K_fixed > 0 ? K_fixed : _far_pole_K(mag_get_d(r) * 0.999, mag_get_d(absL), prec)) > 0)
    {
        c = _acb_vec_init(2 * K);
        arb_pow_ui(zN, z, N, prec);
        _far_pole_taylor(c, 2 * K, L, zN, a, prec);
        /* the integral: e^{rho L} E1(w) */
        _capmob_series_e1(res, w, prec);
        acb_mul_arb(t, rho, L, wp);
        acb_exp(t, t, prec);
        acb_mul(res, res, t, prec);
        /* g(N)/2 = c_0/2 */
        acb_mul_2exp_si(t, c + 0, -1);
        acb_add(res, res, t, prec);
        for (k = 1; k <= K; k++)
        {
            arb_bernoulli_ui(bk, 2 * k, prec);
            arb_div_ui(bk, bk, 2 * k, prec);
            acb_submul_arb(res, c + 2 * k - 1, bk, prec);
        }
        /* |R| <= 8e (2K)!/(2 pi r)^{2K} z^N/(D |L|); 8e < 22, 2 pi > 6 */
        mag_mul_ui_lower(u, r, 6);
        mag_pow_ui_lower(u, u, 2 * K);
        mag_fac_ui(e, 2 * K);
        mag_div(e, e, u);
        mag_mul_ui(e, e, 22);
        arb_get_mag(u, zN);
        mag_mul(e, e, u);
        arb_get_mag_lower(u, L);
        mag_mul_lower(u, u, D);
        mag_div(e, e, u);
        acb_add_error_mag(res, e);
        ok = acb_is_finite(res);
        _acb_vec_clear(c, 2 * K);
    }
    arb_clear(L); arb_clear(zN); arb_clear(bk);
    acb_clear(a); acb_clear(w); acb_clear(t);
    mag_clear(D); mag_clear(absL); mag_clear(r); mag_clear(e); mag_clear(u);
    return ok;
}

#define FAR_POLE_SHIFT_MAX 4096

/* S(rho) from N0 for a pole too near the range for Euler-Maclaurin there:
   sum_{N0<=n<N} z^n/(n - rho) term by term, and S from N = N0 + shift, the
   shift the least that puts rho 2r + 1 from [N, inf), r the smaller of
   _far_pole_r_want and 1/|L| (the shift at most FAR_POLE_SHIFT_MAX); 0 when
   it does not apply.  Near the plane this is cheaper than Lerch, whose
   transformation near z = 1 is dear (fig2 spent half its time there). */
static int
_far_pole_shifted(acb_t res, const acb_t rho, const arb_t z, const arb_t one_minus_z, slong N0, slong prec)
{
    double re = arf_get_d(arb_midref(acb_realref(rho)), ARF_RND_NEAR);
    double im = arf_get_d(arb_midref(acb_imagref(rho)), ARF_RND_NEAR);
    double omz = arf_get_d(arb_midref(one_minus_z), ARF_RND_NEAR), need;
    acb_t t;
    arb_t zn;
    slong N, n;
    int ok;
    if (!(omz > 0 && omz < 0.5))
        return 0;
    need = 2 * FLINT_MIN(_far_pole_r_want(prec), -1 / log1p(-omz)) + 1;
    if (!(need > 8) || !(fabs(re) < 1e15) || fabs(im) >= need)
        return 0;                             /* 1/|L| too small, or no shift needed (or none helps) */
    N = FLINT_MAX(N0, (slong) ceil(re + need));
    if (N == N0 || N - N0 > FAR_POLE_SHIFT_MAX)
        return 0;
    acb_init(t); arb_init(zn);
    ok = _capmob_series_far_pole_sum(res, rho, z, one_minus_z, N, prec);
    if (ok)
    {
        arb_pow_ui(zn, z, N0, prec);
        for (n = N0; n < N; n++)
        {
            acb_sub_si(t, rho, n, prec);
            acb_neg(t, t);
            acb_inv(t, t, prec);
            acb_addmul_arb(res, t, zn, prec);
            arb_mul(zn, zn, z, prec);
        }
    }
    acb_clear(t); arb_clear(zn);
    return ok;
}

/* S(rho) = sum_{n>=N0} z^n/(n - rho) by the expansion in 1/rho of the
   geometric kernel (docs/fraction-sum.md, "Far poles of U_r, U_theta"),
   for a pole far from the range when z is not close to 1 (where
   Euler-Maclaurin does not serve and Lerch is dear: at z = 5/6,
   rho = 1.6e4 i and 836 bits, 28 ms).  F is set up at the first call
   (F->len < 0: not yet), its series formed at the first J asked and
   re-formed when a later pole asks more; 0 when it does not apply. */
static int
_geom_far_pole(acb_t res, far_series_t *F, const geom_kernel_t *g, const acb_t rho, slong prec)
{
    if (F->len < 0)
        _geom_series_init(F, g);
    return _far_series_at(res, F, _geom_series_coeffs, g, rho, 0, prec);
}

int
_capmob_series_geom_far_T(acb_t res, const acb_t rho, const arb_t z, slong N0, slong J_force, slong prec)
{
    far_series_t F;
    geom_kernel_t g;
    int ok;
    g.z = z;
    g.N0 = N0;
    _geom_series_init(&F, &g);
    ok = _far_series_at(res, &F, _geom_series_coeffs, &g, rho, J_force, prec);
    _far_series_clear(&F);
    return ok;
}

/* s += the tail sum_{n>=N0} z^n F(n), F = Q + R/DEN: the polynomial part
   sum_j Q_j sum_{n>=N0} n^j z^n, and the poles z^N0 sum_k r_k Phi(z, 1, N0 - rho_k) */
static int
_fraction_geometric_tail(acb_t s, const acb_poly_t Q, const acb_poly_t R, const acb_poly_t den,
                         acb_srcptr roots, slong d, const arb_t zr, const arb_t one_minus_z,
                         slong N0, slong prec)
{
    acb_poly_t dden;
    acb_t p, t, r, a, z;
    arb_t mom, yN;
    far_series_t F;
    geom_kernel_t g;
    slong j, k;
    int status = CAPMOB_OK;
    acb_poly_init(dden);
    acb_init(p); acb_init(t); acb_init(r); acb_init(a); acb_init(z);
    arb_init(mom); arb_init(yN);
    for (j = 0; j < acb_poly_length(Q); j++)
    {
        _capmob_sum_nk_geom(mom, zr, one_minus_z, N0, j, prec);
        acb_mul_arb(t, Q->coeffs + j, mom, prec);
        acb_add(s, s, t, prec);
    }
    acb_poly_derivative(dden, den, prec);
    acb_set_arb(z, zr);
    g.z = zr;
    g.N0 = N0;
    F.len = -1;                               /* not yet set up */
    for (k = 0; k < d && status == CAPMOB_OK; k++)
    {
        acb_poly_evaluate(r, R, roots + k, prec);
        acb_poly_evaluate(t, dden, roots + k, prec);
        acb_div(r, r, t, prec);
        if (_capmob_series_far_pole_sum(t, roots + k, zr, one_minus_z, N0, prec)
            || _far_pole_shifted(t, roots + k, zr, one_minus_z, N0, prec)
            || _geom_far_pole(t, &F, &g, roots + k, prec))
        {
            acb_addmul(s, t, r, prec);        /* S includes z^N0 */
            continue;
        }
        acb_sub_si(a, roots + k, N0, prec);
        acb_neg(a, a);
        if (!_lerch_phi_1(t, z, a, prec))
            status = CAPMOB_DECLINED;
        else
            acb_addmul(p, t, r, prec);
    }
    arb_pow_ui(yN, zr, N0, prec);
    acb_addmul_arb(s, p, yN, prec);
    if (F.len >= 0)
        _far_series_clear(&F);
    acb_poly_clear(dden);
    acb_clear(p); acb_clear(t); acb_clear(r); acb_clear(a); acb_clear(z);
    arb_clear(mom); arb_clear(yN);
    return status;
}

/* the series' prefactor: dmu/mu0 = (3b/4) sum g_n, U = -sum ... (negation
   is exact, where a product by the ball -1 would widen the radius by an ulp) */
static int
_fraction_prefactor(acb_t res, const acb_t s, int quantity, const capmob_params_t par, slong prec)
{
    const capmob_quantity_desc_t *d = capmob_quantity_desc(quantity);
    if (d->pre_b == 0 && d->pre_num == -1 && d->pre_den == 1)
        acb_neg(res, s);
    else
    {
        arb_t c;
        arb_init(c);
        _capmob_quantity_prefactor(c, d, par, prec);
        acb_mul_arb(res, s, c, prec);
        arb_clear(c);
    }
    if (par->is_real)
        arb_zero(acb_imagref(res));           /* every term is real */
    return acb_is_finite(res) ? CAPMOB_OK : CAPMOB_DECLINED;
}

int
_capmob_series_fraction_sum_capped(acb_t res, slong *terms, int quantity, const capmob_params_t par_in,
                                   const capmob_point_struct *pt, slong guard_max, slong prec)
{
    const capmob_params_struct *par = par_in;
    capmob_params_t parw;
    const capmob_series_table_t *tab = _fraction_table(quantity, par_in);
    arb_t zr, one_minus_z, u;
    acb_poly_t num, den, Q, R;
    acb_ptr roots = NULL;
    acb_t s;
    slong d = 0, N0 = 0, prec_caller = prec, prec_hi;
    /* self: sum_n y^n F(n) times 3b/4; U_r at theta = 0 or pi: -sum_n (+-x)^n F(n);
       U_r, U_theta elsewhere: -sum_n x^n F(n) W_n (the pole integrals) */
    int status, zero_tail = 0, legendre = quantity != CAPMOB_SELF && !par_in->theta_pole;

    if (tab == NULL)
        return acb_indeterminate(res), *terms = 0, CAPMOB_ERR_INPUT;
    acb_poly_init(num); acb_poly_init(den); acb_poly_init(Q); acb_poly_init(R);
    acb_init(s); arb_init(zr); arb_init(one_minus_z); arb_init(u);
    capmob_params_init(parw);

    status = _fraction_isolate(&roots, &d, &zero_tail, num, den, u, tab, &par, parw, pt, guard_max, &prec);
    prec_hi = prec;
    if (legendre && status == CAPMOB_OK && !zero_tail)
        prec = _cluster_prec(roots, d, prec_caller, prec_hi);
    if (zero_tail)
        N0 = 2;
    else if (status == CAPMOB_OK)
    {
        _fraction_z(zr, one_minus_z, quantity, par, u, prec);
        if ((N0 = _choose_N0(roots, d, MAX_N0)) < 2)
            status = CAPMOB_DECLINED;
        else if (legendre && (N0 = _legendre_N0(roots, d, N0, MAX_N0_LEGENDRE)) < 2)
            status = CAPMOB_DECLINED;         /* a pole far out near the real axis: direct sum */
    }
    if (status == CAPMOB_OK)
        status = _fraction_head(s, quantity, N0, par, prec);
    if (status == CAPMOB_OK && !zero_tail)
    {
        acb_poly_divrem(Q, R, num, den, prec_hi);
        if (legendre)
            status = _deformation_tail(s, Q, R, den, roots, d, quantity, par, pt, N0, prec, prec_hi) == CAPMOB_OK
                ? CAPMOB_OK : CAPMOB_DECLINED;
        else
            status = _fraction_geometric_tail(s, Q, R, den, roots, d, zr, one_minus_z, N0, prec);
    }
    if (status == CAPMOB_OK)
        status = _fraction_prefactor(res, s, quantity, par, prec);
    if (status != CAPMOB_OK)
        acb_indeterminate(res);
    *terms = N0 > 0 ? N0 - 1 : 0;
    if (roots != NULL)
        _acb_vec_clear(roots, d);
    acb_poly_clear(num); acb_poly_clear(den); acb_poly_clear(Q); acb_poly_clear(R);
    acb_clear(s); arb_clear(zr); arb_clear(one_minus_z); arb_clear(u);
    capmob_params_clear(parw);
    return status;
}
