/* The double engine near the planar limit, in closed form: the tail

       T = sum_{n>=N0} z^n F(n),   z = e^{-tau} close to 1, F = NUM/DEN,

   at a cost that depends neither on 1/(1 - z) nor on how closely the poles of
   F cluster (docs/double-engine.md, "The closed-form tail").

   Near the plane the poles of F fall into two groups: a few small ones near
   1/2, -1/2, -3/2 (in pairs that nearly coincide, so partial fractions over
   them would cancel), and a few large ones at |rho| ~ 1/h.  With P the
   polynomial part of F,

       F(n) = P(n) + sum_{large rho} c_rho / (n - rho) + S(n),
       S(n) = sum_{m>=0} mu_m n^{-m-1}   (|n| beyond the small poles),

   and every piece sums in closed form:
     - P:      sum_{n>=N0} z^n n^j from Li_{-j}(z), rational in z;
     - rho:    sum_{n>=N0} z^n/(n - rho) from E_1 and an asymptotic series in
               1/(N0 - rho) (|N0 - rho| >= 40);
     - S:      Phi_s(tau) = sum_{n>=N0} e^{-tau n} n^{-s}, a power series in
               tau plus tau^{s-1} ln tau, with constant coefficients (Hurwitz
               zeta, Bernoulli polynomials at -25) computed once in Arb.
   One contour |w| = R between the groups gives both the small poles' power
   sums (hence their polynomial, hence the large poles' polynomial by exact
   division, whose roots are well separated) and the Laurent coefficients
   mu_m of S, as discrete Fourier sums; no small pole is ever located.

   For s = -1 (U_r at theta = pi) the even/odd split of the Euler-Maclaurin
   tail (src/double/em.c) is already constant-time: only s = +1 is here.
   U_r and U_theta away from the poles reuse the split with the moments of
   the Legendre generating function (_capmob_d_planar_legendre, at the end).
   Estimates, not bounds, like the rest of the double engine. */

#include <complex.h>
#include <math.h>
#include <string.h>
#include <pthread.h>
#include "double/double.h"

#define PT_N0 26        /* the first index of the tail (the tables are for it) */
#define PT_M 32         /* contour points */
#define PT_R 20.0       /* contour radius: small poles below 5, large beyond 68 */
#define PT_S 24         /* Laurent terms of S: (5/26)^24 < 1e-17 */
#define PT_K 20         /* powers of tau in Phi_s: (26 tau)^k/(k k!) at tau <= 0.03 */
#define PT_W 12         /* terms of the large-pole asymptotic series: 11!/(2 pi 40)^11 < 1e-18 */
#define PT_H 10         /* powers of tau in h^(k)(tau): (tau/(2 pi))^10 C(21,10) < 1e-17 */
#define PT_PSI 16       /* powers of 1/a in ln(a - 1) - psi(a) */
#define PT_TAU_MAX 0.03
#define PT_RHO_MIN 68.0  /* (R/68)^M < 1e-17 */
#define PT_DEG_SMALL_MAX 8

typedef struct
{
    double phi_a[PT_K + 1][PT_S + 1];   /* Phi_s(t) = sum_k phi_a[k][s] t^k + phi_l[s] t^{s-1} ln t */
    double hbc[PT_W][PT_H];             /* h^(k)(t)/k! = sum_i hbc[k][i] t^i */
    double inv[48];                     /* 1/i */
    double phi_l[PT_S + 1];
    double hb[PT_W + PT_K + 2];         /* h(u) = 1/(e^u - 1) - 1/u = sum_j hb[j] u^j */
    double psi[PT_PSI + 1];             /* ln(1 - w) + w/2 + sum_k B_2k w^2k/(2k) = sum_j psi[j] w^j */
    double fact[PT_W + 1];
    double complex root1[PT_M];         /* e^{2 pi i j/M} */
    double rpow[PT_S + EM_MAXDEG + 6];  /* R^j */
}
pt_tables_t;

static pt_tables_t pt;
static pthread_once_t pt_once = PTHREAD_ONCE_INIT;

/* The constants, once, in Arb at 192 bits and rounded to double.
   Phi_s(t) = sum_{m>=0} e^{-t(m+c)} (m+c)^{-s}, c = N0:
     Phi_1(t) = -gamma - psi(c) - ln t - sum_{k>=1} B_k(1-c) t^k/(k k!),
   from int_t^inf e^{(1-c)u}/(e^u - 1) du and the Bernoulli generating
   function; -gamma - psi(c) = -H_{c-1}.  For s >= 2, Phi_s(t) = zeta(s, c)
   - int_0^t Phi_{s-1}, and int_0^t u^k ln u du = t^{k+1} ln t/(k+1)
   - t^{k+1}/(k+1)^2 (docs/double-engine.md). */
static void
_pt_init(void)
{
    const slong prec = 192;
    arb_t t, u, c, one_minus_c;
    arb_ptr A[PT_S + 1], L;
    int s, k, j;
    arb_init(t); arb_init(u); arb_init(c); arb_init(one_minus_c);
    L = _arb_vec_init(PT_S + 1);
    for (s = 0; s <= PT_S; s++)
        A[s] = _arb_vec_init(PT_K + 1);
    arb_set_ui(c, PT_N0);
    arb_sub_ui(one_minus_c, c, 1, prec);
    arb_neg(one_minus_c, one_minus_c);
    /* s = 1 */
    arb_zero(t);
    for (j = 1; j < PT_N0; j++)
    {
        arb_set_ui(u, j);
        arb_inv(u, u, prec);
        arb_add(t, t, u, prec);
    }
    arb_neg(A[1] + 0, t);
    for (k = 1; k <= PT_K; k++)
    {
        arb_bernoulli_poly_ui(t, k, one_minus_c, prec);
        arb_fac_ui(u, k, prec);
        arb_mul_ui(u, u, k, prec);
        arb_div(t, t, u, prec);
        arb_neg(A[1] + k, t);
    }
    arb_set_si(L + 1, -1);
    for (s = 2; s <= PT_S; s++)
    {
        arb_set_ui(u, s);
        arb_hurwitz_zeta(A[s] + 0, u, c, prec);
        for (k = 1; k <= PT_K; k++)
        {
            arb_div_ui(A[s] + k, A[s - 1] + k - 1, k, prec);
            arb_neg(A[s] + k, A[s] + k);
        }
        /* the logarithmic term of Phi_{s-1}: L t^{s-2} ln t */
        arb_div_ui(L + s, L + s - 1, s - 1, prec);
        arb_neg(L + s, L + s);
        if (s - 1 <= PT_K)
        {
            arb_div_ui(t, L + s - 1, (ulong) (s - 1) * (s - 1), prec);
            arb_add(A[s] + s - 1, A[s] + s - 1, t, prec);
        }
    }
    for (s = 1; s <= PT_S; s++)
    {
        for (k = 0; k <= PT_K; k++)
            pt.phi_a[k][s] = arf_get_d(arb_midref(A[s] + k), ARF_RND_NEAR);
        pt.phi_l[s] = arf_get_d(arb_midref(L + s), ARF_RND_NEAR);
    }
    /* h(u) = sum_{j>=0} B_{j+1} u^j/(j+1)! */
    for (j = 0; j < PT_W + PT_K + 2; j++)
    {
        arb_bernoulli_ui(t, j + 1, prec);
        arb_fac_ui(u, j + 1, prec);
        arb_div(t, t, u, prec);
        pt.hb[j] = arf_get_d(arb_midref(t), ARF_RND_NEAR);
    }
    /* h shifted: h^(k)(t)/k! = sum_{j>=k} hb[j] C(j,k) t^{j-k} */
    for (k = 0; k < PT_W; k++)
    {
        double binom = 1;
        for (j = 0; j < PT_H; j++)
        {
            pt.hbc[k][j] = pt.hb[k + j] * binom;
            binom = binom * (k + j + 1) / (j + 1);
        }
    }
    /* ln(1 - w) + w/2 + sum_k B_2k w^{2k}/(2k): -w^j/j, plus B_j/j for even j */
    pt.psi[0] = 0;
    for (j = 1; j <= PT_PSI; j++)
    {
        arb_set_si(t, -1);
        if (j == 1)
            arb_set_d(t, -0.5);
        else if (j % 2 == 0)
        {
            arb_bernoulli_ui(u, j, prec);
            arb_sub_ui(t, u, 1, prec);
        }
        arb_div_ui(t, t, j, prec);
        pt.psi[j] = arf_get_d(arb_midref(t), ARF_RND_NEAR);
    }
    for (j = 1; j < 48; j++)
        pt.inv[j] = 1.0 / j;
    pt.fact[0] = 1;
    for (j = 1; j <= PT_W; j++)
        pt.fact[j] = pt.fact[j - 1] * j;
    pt.rpow[0] = 1;
    for (j = 1; j < PT_S + EM_MAXDEG + 6; j++)
        pt.rpow[j] = pt.rpow[j - 1] * PT_R;
    for (j = 0; j < PT_M; j++)
    {
        double th = 2 * M_PI * j / PT_M;
        pt.root1[j] = cos(th) + I * sin(th);
    }
    for (s = 0; s <= PT_S; s++)
        _arb_vec_clear(A[s], PT_K + 1);
    _arb_vec_clear(L, PT_S + 1);
    arb_clear(t); arb_clear(u); arb_clear(c); arb_clear(one_minus_c);
}

/* a/b without the library's careful division (no range protection needed
   here), and |re| + |im| for sizes that only feed estimates and tests */
static inline double complex
_cdiv(double complex a, double complex b)
{
    double m = creal(b) * creal(b) + cimag(b) * cimag(b);
    return a * conj(b) * (1 / m);
}

static inline double
_l1(double complex z)
{
    return fabs(creal(z)) + fabs(cimag(z));
}

static inline double
_norm2(double complex z)
{
    return creal(z) * creal(z) + cimag(z) * cimag(z);
}

static double complex
_horner_c(const double complex *c, int d, double complex x)
{
    double complex s = c[d];
    int i;
    for (i = d - 1; i >= 0; i--)
        s = s * x + c[i];
    return s;
}

/* X_k = sum_j x_j e^{2 pi i jk/M}, in place: radix 2, decimation in time */
static void
_fft(double complex *x)
{
    int i, j, len, k;
    for (i = 1, j = 0; i < PT_M; i++)
    {
        int bit = PT_M >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j ^= bit;
        if (i < j)
        {
            double complex t = x[i];
            x[i] = x[j];
            x[j] = t;
        }
    }
    for (len = 2; len <= PT_M; len <<= 1)
    {
        int step = PT_M / len;
        for (i = 0; i < PT_M; i += len)
            for (k = 0; k < len / 2; k++)
            {
                double complex u = x[i + k], v = x[i + k + len / 2] * pt.root1[k * step];
                x[i + k] = u + v;
                x[i + k + len / 2] = u - v;
            }
    }
}

/* the roots of the large-pole polynomial q (degree d, well separated):
   closed forms for d <= 2, Durand-Kerner otherwise; 0 if it does not settle */
static int
_large_roots(double complex *r, const double complex *q, int d)
{
    int i, j, it;
    if (d == 1)
    {
        r[0] = -q[0] / q[1];
        return 1;
    }
    if (d == 2)
    {
        double complex disc = csqrt(q[1] * q[1] - 4 * q[2] * q[0]);
        double complex t = creal(conj(q[1]) * disc) >= 0 ? -(q[1] + disc) / 2 : -(q[1] - disc) / 2;
        if (t == 0)
            return 0;
        r[0] = t / q[2];                      /* no cancellation in either root */
        r[1] = q[0] / t;
        return 1;
    }
    {
        double R = 0, worst = 1;
        for (i = 0; i < d; i++)
        {
            double t = pow(cabs(q[i] / q[d]), 1.0 / (d - i));
            R = t > R ? t : R;
        }
        for (i = 0; i < d; i++)
            r[i] = R * cexp(I * (0.4 + 2 * M_PI * i / d));
        for (it = 0; it < 200 && worst > 1e-15; it++)
        {
            worst = 0;
            for (i = 0; i < d; i++)
            {
                double complex p = _horner_c(q, d, r[i]), den = q[d], dz;
                for (j = 0; j < d; j++)
                    if (j != i)
                        den *= r[i] - r[j];
                dz = _cdiv(p, den);
                r[i] -= dz;
                if (_l1(dz) > worst * _l1(r[i]))
                    worst = _l1(dz) / _l1(r[i]);
            }
        }
        return worst <= 1e-15;
    }
}

/* sum_{n>=N0} e^{-tau n}/(n - rho) for one large pole, a = N0 - rho,
   c = a - 1, z = c tau, from sum_{m>=0} e^{-tau(m+a)}/(m+a)
   = int_tau^inf e^{-cu} (1/u + h(u)) du = E_1(z) + int_tau^inf e^{-cu} h(u) du:
     Re c > 0: Watson's lemma on the last integral, e^{-z} sum_k h^(k)(tau)/c^{k+1}
               (h is analytic for |Im u| < 2 pi, so the terms fall like k!/(2 pi |c|)^k);
     Re c <= 0: int_0^inf e^{-cu} h = ln(a-1) - psi(a) (Binet), minus int_0^tau,
               the latter from the first terms of h (|tau| <= 0.03).
   *last: the size of the last term used. */
static double complex
_large_pole_sum(double *last, double complex rho, double tau, const double *hk)
{
    double complex a = PT_N0 - rho, c = a - 1, z = c * tau;
    double complex e1 = _capmob_d_eexpint(1, z);   /* e^z E_1(z) */
    double scale = exp(-(PT_N0 - 1) * tau);
    if (creal(c) > 0)
    {
        double complex w = 1 / c, s = 0;
        int k;
        for (k = PT_W - 1; k >= 0; k--)
            s = s * w + pt.fact[k] * hk[k];
        s *= w;
        double w2 = creal(w) * creal(w) + cimag(w) * cimag(w), w16 = w2 * w2;
        w16 *= w16;
        w16 *= w16;                            /* |w|^16 */
        *last = fabs(pt.fact[PT_W - 1] * hk[PT_W - 1]) * w16;
        return scale * (e1 + s);
    }
    else
    {
        /* ln(a - 1) - psi(a) = ln(1 - 1/a) + 1/(2a) + sum_k B_2k/(2k a^2k) */
        double complex w = 1 / a, lp = 0, J[8], ez, t, in = 0;
        int j, k;
        for (j = PT_PSI; j >= 1; j--)
            lp = (lp + pt.psi[j]) * w;
        /* J_j = int_0^tau e^{-cu} u^j du for the j that count: h_j tau^j
           above 1e-18 (j <= 7 at tau = 0.03, j <= 3 at tau = 4e-6) */
        int jm = 1;
        double tj = tau;
        for (j = 2; j <= 7; j++)              /* h_j = 0 for even j >= 2 */
        {
            tj *= tau;
            if (fabs(pt.hb[j]) * tj > 1e-18)
                jm = j;
        }
        ez = cexp(-z);
        if (_norm2(z) <= 4)
        {
            for (j = 0; j <= jm; j++)
                J[j] = 0;
            t = 1;
            for (k = 0; k < 40; k++)
            {
                for (j = 0; j <= jm; j++)
                    J[j] += t * pt.inv[j + k + 1];
                t *= -z * pt.inv[k + 1];
                if (_l1(t) < 1e-18)
                    break;
            }
            for (j = 0, t = tau; j <= jm; j++, t *= tau)
                J[j] *= t;
        }
        else
        {
            J[0] = _cdiv(1 - ez, c);
            for (j = 1, t = tau; j <= jm; j++, t *= tau)
                J[j] = _cdiv(j * J[j - 1] - t * ez, c);
        }
        for (j = 0; j <= jm; j++)
            in += pt.hb[j] * J[j];
        double w2 = creal(w) * creal(w) + cimag(w) * cimag(w), w16 = w2 * w2, t3 = tau * tau * tau;
        w16 *= w16;
        w16 *= w16;                            /* |w|^16 */
        *last = fabs(pt.psi[PT_PSI]) * w16 + fabs(pt.hb[8]) * t3 * t3 * t3 * _l1(ez);
        return scale * e1 + cexp(-tau * rho) * (lp - in);
    }
}

/* F = NUM/DEN = P + sum_{large rho} c_rho/(n - rho) + S, S(n) = sum_m mu_m n^{-m-1}:
   the split near the planar limit (see the top of this file) */
typedef struct
{
    double complex num[EM_MAXDEG + 4], den[EM_MAXDEG + 4], P[EM_MAXDEG + 4], rem[EM_MAXDEG + 4];
    double complex rho[EM_MAXDEG], cres[EM_MAXDEG], mu[PT_S];
    int dn, dd, dp, dr, ns, nl;
}
pt_split_t;

/* the transforms on the contour: Sz (rem/DEN, for the Laurent coefficients
   of S) and ps (the small poles' power sums) */
typedef struct
{
    double complex Sz[PT_M], ps[EM_MAXDEG + 4], qs[EM_MAXDEG + 4], ql[EM_MAXDEG + 4];
}
pt_work_t;

/* polynomial part: NUM = P DEN + rem, deg rem < deg DEN */
static int
_pt_polynomial_part(pt_split_t *sp)
{
    int i, j;
    memcpy(sp->rem, sp->num, sizeof(sp->num));
    sp->dp = sp->dn - sp->dd;
    if (sp->dp > 4)
        return CAPMOB_DECLINED;
    for (i = sp->dp; i >= 0; i--)
    {
        sp->P[i] = sp->rem[i + sp->dd] / sp->den[sp->dd];
        for (j = 0; j <= sp->dd; j++)
            sp->rem[i + j] -= sp->P[i] * sp->den[j];
    }
    sp->dr = sp->dd - 1;
    return CAPMOB_OK;
}

/* the contour w_j = R e^{2 pi i j/M}: DEN, DEN' and rem there by three
   transforms of their scaled coefficients; DEN'/DEN gives the small poles'
   power sums p_q = (1/M) sum_j w_j^{q+1} DEN'/DEN(w_j), rem/DEN the Laurent
   coefficients of S (below), each one more transform */
static int
_pt_contour(pt_work_t *W, const pt_split_t *sp)
{
    double complex fd[PT_M], fd1[PT_M], Dz[PT_M];
    int i, j, k, dd = sp->dd;
    memset(fd, 0, sizeof(fd));
    memset(fd1, 0, sizeof(fd1));
    memset(W->Sz, 0, sizeof(W->Sz));
    for (i = 0; i <= dd; i++)
    {
        fd[i] = sp->den[i] * pt.rpow[i];
        if (i > 0)
            fd1[i - 1] = i * sp->den[i] * pt.rpow[i - 1];
        if (i <= sp->dr)
            W->Sz[i] = sp->rem[i] * pt.rpow[i];
    }
    _fft(fd);
    _fft(fd1);
    _fft(W->Sz);
    for (j = 0; j < PT_M; j++)
    {
        if (fd[j] == 0)
            return CAPMOB_DECLINED;
        Dz[j] = _cdiv(fd1[j], fd[j]);
        W->Sz[j] = _cdiv(W->Sz[j], fd[j]);
    }
    _fft(Dz);
    for (k = 0; k <= dd; k++)
        W->ps[k] = Dz[(k + 1) % PT_M] * (pt.rpow[k + 1] / PT_M);
    return CAPMOB_OK;
}

/* the small poles: their count (ps_0), their monic polynomial qs (Newton's
   identities, ascending), and Fujiwara's bound on them about their mean (they
   sit near 1/2, -1/2, -3/2: about -1/2 they are within 1, about 0 the bound
   would be 2 |sum| = 7): below 5, for the contour at 20 */
static int
_pt_small_poles(pt_work_t *W, pt_split_t *sp)
{
    double complex e[EM_MAXDEG + 4];
    int i, j, k, ns;
    if (!(fabs(creal(W->ps[0])) <= PT_DEG_SMALL_MAX + 1))
        return CAPMOB_DECLINED;              /* also NaN: before the cast to int */
    ns = (int) lround(creal(W->ps[0]));
    if (fabs(creal(W->ps[0]) - ns) > 1e-6 || fabs(cimag(W->ps[0])) > 1e-6 || ns < 0 || ns > PT_DEG_SMALL_MAX)
        return CAPMOB_DECLINED;
    sp->ns = ns;
    sp->nl = sp->dd - ns;
    e[0] = 1;
    for (k = 1; k <= ns; k++)
    {
        double complex s = 0;
        for (i = 1; i <= k; i++)
            s += (i % 2 ? 1 : -1) * e[k - i] * W->ps[i];
        e[k] = s / k;
    }
    for (k = 0; k <= ns; k++)
        W->qs[ns - k] = (k % 2 ? -1 : 1) * e[k];
    if (ns > 0)
    {
        double complex sh[PT_DEG_SMALL_MAX + 1], cm = e[1] / ns;
        double g, gk = 1;
        for (k = 0; k <= ns; k++)
            sh[k] = W->qs[k];
        for (i = 0; i < ns; i++)               /* sh(t) = qs(t + cm), by synthetic division */
            for (j = ns - 1; j >= i; j--)
                sh[j] += cm * sh[j + 1];
        /* 2 max_k |sh_{ns-k}|^{1/k} (the last halved) + |cm| <= 5, as powers */
        g = (5 - cabs(cm)) / 2;
        for (k = 1; k <= ns && g > 0; k++)
        {
            gk *= g;
            if (_norm2(sh[ns - k]) > (k == ns ? 4 : 1) * gk * gk)
                g = -1;
        }
        if (g <= 0)
            return CAPMOB_DECLINED;
    }
    return CAPMOB_OK;
}

/* the large poles: DEN / (small poles' polynomial), exactly in theory (the
   remainder must be negligible); its roots, polished on the full DEN (one
   Newton step: the roots of the well-separated large-pole polynomial are
   already good to 1e-15), and the residues of rem/DEN.  Long double here was
   measured to buy nothing: the pieces' errors come from NUM's and DEN's
   coefficients. */
static int
_pt_large_poles(pt_work_t *W, pt_split_t *sp)
{
    double complex r2[EM_MAXDEG + 4];
    double rmax = 0, dmax = 0, rho_min = INFINITY;
    int i, j, k, ns = sp->ns, nl = sp->nl, dd = sp->dd;
    memcpy(r2, sp->den, sizeof(sp->den));
    for (i = nl; i >= 0; i--)
    {
        W->ql[i] = r2[i + ns];
        for (j = 0; j < ns; j++)
            r2[i + j] -= W->ql[i] * W->qs[j];
        r2[i + ns] = 0;
    }
    for (i = 0; i <= dd; i++)
        dmax = _l1(sp->den[i]) > dmax ? _l1(sp->den[i]) : dmax;
    for (i = 0; i < ns; i++)
        rmax = _l1(r2[i]) > rmax ? _l1(r2[i]) : rmax;
    if (!(rmax <= 1e-8 * dmax))
        return CAPMOB_DECLINED;
    if (nl > 0 && !_large_roots(sp->rho, W->ql, nl))
        return CAPMOB_DECLINED;
    for (i = 0; i < nl; i++)
    {
        double complex r = sp->rho[i], d = 0, d1 = 0, v;
        for (k = 0; k < 2; k++)
        {
            d = sp->den[dd]; d1 = 0;
            for (j = dd - 1; j >= 0; j--)
            {
                d1 = d1 * r + d;
                d = d * r + sp->den[j];
            }
            if (k == 0)
                r -= _cdiv(d, d1);
        }
        v = sp->rem[sp->dr];
        for (j = sp->dr - 1; j >= 0; j--)
            v = v * r + sp->rem[j];
        sp->rho[i] = r;
        sp->cres[i] = _cdiv(v, d1);
        rho_min = _norm2(sp->rho[i]) < rho_min ? _norm2(sp->rho[i]) : rho_min;
    }
    /* the contour's aliasing: (5/R)^M = 5e-20 and (R/rho_min)^M below 1e-17 */
    if (nl > 0 && !(rho_min > PT_RHO_MIN * PT_RHO_MIN))          /* rho_min: squared */
        return CAPMOB_DECLINED;
    return CAPMOB_OK;
}

/* S = rem/DEN - sum_rho c/(w - rho): its Laurent coefficients
   mu_m = (1/M) sum_j S(w_j) w_j^{m+1}.  Each large pole adds to the
   transform of rem/DEN exactly (1/M) sum_j w_j^q c/(w_j - rho)
   = -c rho^{q-1} t/(1 - t), t = (R/rho)^M (expand 1/(w - rho) in w/rho;
   only the powers w^{lM - q} survive the sum), so it is taken off in
   closed form rather than at every w_j. */
static void
_pt_laurent(pt_work_t *W, pt_split_t *sp)
{
    int i, k, m;
    _fft(W->Sz);
    for (m = 0; m < PT_S; m++)
        sp->mu[m] = W->Sz[m + 1] * (pt.rpow[m + 1] / PT_M);
    for (i = 0; i < sp->nl; i++)
    {
        double complex t = PT_R / sp->rho[i], f, rp;
        for (k = 0; k < 5; k++)               /* t^32 */
            t *= t;
        f = sp->cres[i] * t / (1 - t);
        for (m = 0, rp = 1; m < PT_S; m++, rp *= sp->rho[i])
            sp->mu[m] += f * rp;
    }
}

/* CAPMOB_DECLINED when the poles do not fall into the two groups */
static int
_pt_split(pt_split_t *sp, const double complex *cn, int dn_in, const double complex *cd, int dd_in,
          int factored)
{
    pt_work_t W;
    if (dn_in > EM_MAXDEG - 2 || dd_in > EM_MAXDEG - 2)
        return CAPMOB_DECLINED;
    pthread_once(&pt_once, _pt_init);
    _capmob_d_full_polys(sp->num, &sp->dn, sp->den, &sp->dd, cn, dn_in, cd, dd_in, factored);
    if (sp->dd < 1)
        return CAPMOB_DECLINED;
    if (_pt_polynomial_part(sp) != CAPMOB_OK || _pt_contour(&W, sp) != CAPMOB_OK
        || _pt_small_poles(&W, sp) != CAPMOB_OK || _pt_large_poles(&W, sp) != CAPMOB_OK)
        return CAPMOB_DECLINED;
    _pt_laurent(&W, sp);
    return CAPMOB_OK;
}

int
_capmob_d_planar_tail(double complex *res, double *err, const double complex *cn, int dn_in,
                      const double complex *cd, int dd_in, int factored, double one_minus_z,
                      int sign, long N0)
{
    pt_split_t sp;
    const double complex *P = sp.P, *rho = sp.rho, *cres = sp.cres, *mu = sp.mu;
    double complex Ppart = 0, Lpart = 0, Spart = 0;
    double tau, x, om, hk[PT_W], mag = 0, trunc = 0, lt;
    int dp, nl, i, j, k, m;
    if (sign != 1 || N0 != PT_N0)
        return CAPMOB_DECLINED;
    tau = -log1p(-one_minus_z);
    if (!(tau > 0 && tau <= PT_TAU_MAX))
        return CAPMOB_DECLINED;
    if (_pt_split(&sp, cn, dn_in, cd, dd_in, factored) != CAPMOB_OK)
        return CAPMOB_DECLINED;
    dp = sp.dp;
    nl = sp.nl;
    for (i = 0; i < nl; i++)
    {
        /* the asymptotic series needs |N0 - rho| >= 40, and E_1 its
           argument off the negative real axis (|arg| < 0.95 pi) */
        double complex a = PT_N0 - rho[i];
        double complex c = a - 1;
        if (!(_norm2(a) >= 40 * 40) || (creal(c) < 0 && fabs(cimag(c)) < 0.16 * -creal(c)))
            return CAPMOB_DECLINED;
    }

    /* S: sum_m mu_m Phi_{m+1}(tau) */
    {
        /* all Phi_s at once, Horner in tau across s (independent chains) */
        double lnt = log(tau), tp = 1, ph[PT_S + 1], q = 1;
        int kmax = 0;
        /* the coefficients of tau^k fall like 26^k/k! of the first: stop
           where (26 tau)^k/k! < 1e-20 */
        while (kmax < PT_K && q > 1e-20)
        {
            kmax++;
            q *= PT_N0 * tau * pt.inv[kmax];
        }
        for (m = 1; m <= PT_S; m++)
            ph[m] = pt.phi_a[kmax][m];
        for (k = kmax - 1; k >= 0; k--)
            for (m = 1; m <= PT_S; m++)
                ph[m] = ph[m] * tau + pt.phi_a[k][m];
        for (m = 0; m < PT_S; m++)
        {
            double f = ph[m + 1] + pt.phi_l[m + 1] * tp * lnt;
            tp *= tau;
            Spart += mu[m] * f;
            mag += _l1(mu[m]) * fabs(f);
            if (m == PT_S - 1)
                trunc += _l1(mu[m]) * fabs(f);
        }
    }
    /* P: sum_{n>=N0} x^n n^j = x^N0 sum_i C(j,i) N0^{j-i} Li_{-i}(x) */
    x = exp(-tau);
    om = -expm1(-tau);
    if (dp >= 0)
    {
        double Li[5], xn = exp(-tau * PT_N0);
        Li[0] = 1 / om;
        Li[1] = x / (om * om);
        Li[2] = x * (1 + x) / (om * om * om);
        Li[3] = x * (1 + x * (4 + x)) / (om * om * om * om);
        Li[4] = x * (1 + x * (11 + x * (11 + x))) / (om * om * om * om * om);
        for (j = 0; j <= dp; j++)
        {
            double s = 0, binom = 1, np = 1;
            /* sum_i C(j,i) N0^{j-i} Li_i, i from j down to 0 */
            for (i = j; i >= 0; i--)
            {
                s += binom * np * Li[i];
                binom = binom * i / (j - i + 1);
                np *= PT_N0;
            }
            Ppart += P[j] * (xn * s);
            mag += _l1(P[j]) * xn * s;
        }
    }
    /* the large poles */
    if (nl > 0)
    {
        /* h^(k)(tau)/k!: the Bernoulli series of h shifted to tau */
        for (k = 0; k < PT_W; k++)
        {
            double v = 0;
            for (j = PT_H - 1; j >= 0; j--)
                v = v * tau + pt.hbc[k][j];
            hk[k] = v;
        }
        for (i = 0; i < nl; i++)
        {
            double complex v = cres[i] * _large_pole_sum(&lt, rho[i], tau, hk);
            Lpart += v;
            mag += _l1(v);
            trunc += _l1(cres[i]) * lt;
        }
    }
    *res = Ppart + Lpart + Spart;
    /* The pieces cancel when a large pole lies far beyond 1/tau (its partial
       fraction and the polynomial part then agree over the whole range
       n < 1/tau that the sum sees): at |rho| tau = 7 to 1/150 of their size,
       and the errors of NUM's and DEN's coefficients (a few ulps each)
       count that many times.  Past a cancellation of 1/8, decline (the
       Euler-Maclaurin tail takes it).  Measured at random membranes
       (tests/t-double-planar.c, 700 points), the actual error stays below
       2^-50 of the pieces' moduli; counted as 2^-48, so that the estimate
       stays below 3e-14 of the tail. */
    if (!(_l1(*res) * 8 >= mag))
        return CAPMOB_DECLINED;
    *err = 0x1p-48 * mag + trunc;
    return isfinite(creal(*res)) && isfinite(cimag(*res)) && isfinite(*err) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

/* U_r and U_theta away from the poles: the whole series

       T = sum_{n>=2} x^n w_n F(n),  w_n = P_n(cos theta) (U_r) or
       -sin theta P_n'(cos theta) (U_theta),  x = 1/(1 + h) close to 1,

   with no head/tail split of F (the terms grow like n^{3/2} up to n ~ 1/h
   and cancel by oscillation: any split at a fixed index leaves two large
   sums).  With the same split F = P + sum_rho c/(n - rho) + S:
     - P and the large poles, F_L = P + sum c/(n - rho), by the moments
       M_k = sum_{n>=0} n^k x^n w_n = k! [s^k] G(x e^s) of the generating
       function G(y) = sum y^n w_n = (1 - 2cy + y^2)^{-1/2} (U_theta:
       -sin theta y (1 - 2cy + y^2)^{-3/2}):
       sum_n x^n w_n F_L(n) ~ sum_k t_k M_k, t_k = P_k - sum c rho^{-k-1},
       an asymptotic series whose terms fall like k!/(|rho| |tau + i theta|)^k
       and whose remainder is like e^{-theta d(rho)}, d the distance from rho
       to [0, inf) (the pole's contribution after the sum is turned into a
       contour integral on the side where e^{+-i n theta} decays);
     - S from n = 2 to 25 term by term, and from 26 on as
       int_0^inf s(u) G_26(x e^{-u}) du, s(u) = sum_m mu_m u^m/m! (S is its
       Laplace transform; exponential type at most 5) and G_26 the generating
       function less its first 26 terms, by Gauss-Legendre on panels that
       double from the scale |tau + i theta| of G's singularity.
   Declines (the caller sums directly) where theta d(rho) or |rho| |tau + i theta|
   is below 45, that is for theta below about 90 h. */

#define PL_K 48         /* moments */
#define PL_HEAD 26      /* S term by term below this index */

/* Gauss-Legendre, 16 points on [-1, 1] (the positive half) */
static const double gl16_x[8] = {
    0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
    0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499 };
static const double gl16_w[8] = {
    0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
    0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541 };

/* G(y) for real y = e^{-t}, 0 < y < 1, with 1 - 2cy + y^2
   = (1 - y)^2 + 2y(1 - c) and 1 - y = -expm1(-t) */
static double
_gen(double t, double omc, double s, int utheta)
{
    double omy = -expm1(-t), y = 1 - omy, q = omy * omy + 2 * y * omc;
    return utheta ? -s * y / (q * sqrt(q)) : 1 / sqrt(q);
}

/* G(y) at y = e^{-(u + tau)} (x = e^{-tau}), complex u with Re u >= 0:
   (1 - y e^{i theta})^{-1/2} (1 - y e^{-i theta})^{-1/2}, each factor with
   positive real part (principal roots); U_theta: -s y G^3.  Near the plane
   each factor is of size theta + |u| + tau, so it is formed as
   (1 - y) + y (1 - c) -+ i y s with 1 - y = -expm1(-(u + tau)): 1 - y c
   computed directly would lose (theta + tau)^-2 ulps (1e-11 at h = 1e-3). */
static double complex
_gen_c(double complex u, double tau, double omc, double s, int utheta)
{
    double a = -(creal(u) + tau), b = -cimag(u), sh = sin(b / 2), ea = exp(a), cb = cos(b), sn = sin(b);
    double complex y = ea * (cb + I * sn);
    /* e^{a + ib} - 1 = expm1(a) cos b - 2 sin^2(b/2) + i e^a sin b */
    double complex em1 = expm1(a) * cb - 2 * sh * sh + I * ea * sn;
    double complex base = -em1 + y * omc, g = 1 / (csqrt(base - I * y * s) * csqrt(base + I * y * s));
    return utheta ? -s * y * g * g * g : g;
}

/* sum_{n>=0} x^n w_n/(n - rho) = e^{i psi} int_0^inf e^{rho u} G(x e^{-u}) dv,
   u = v e^{i psi}: each term's integral is 1/(n - rho) when
   sigma = -Re(rho e^{i psi}) > 0, and along a ray with |psi| < pi/2 the
   argument stays inside |y| < 1, clear of G's singularities at
   u = -tau +- i theta + 2 pi i k (Re u = -tau < 0).  psi makes sigma largest;
   Gauss-Legendre (16 points) on panels no wider than half the distance to
   the nearest singularity and than 6/|rho|, doubling, out to v = 46/sigma
   (e^{-46}).  *mag: the
   sum of the moduli, for the rounding estimate. */
static int
_legendre_pole_integral(double complex *res, double *mag, double complex rho, double tau,
                        double theta, double omc, double s, int utheta)
{
    double complex dir, sum = 0, sing[6];
    double best = -1, psi = 0, V, a = 0, wprev;
    int i, q, panels = 0;
    for (i = -12; i <= 12; i++)
    {
        double ps = 1.45 * i / 12, sg = -creal(rho * cexp(I * ps));
        if (sg > best)
        {
            best = sg;
            psi = ps;
        }
    }
    if (!(best > 0.05 * cabs(rho)))
        return CAPMOB_DECLINED;
    dir = cexp(I * psi);
    V = 46 / best;
    for (i = 0; i < 3; i++)
    {
        sing[2 * i] = -tau + I * (theta + 2 * M_PI * (i - 1));
        sing[2 * i + 1] = -tau + I * (-theta + 2 * M_PI * (i - 1));
    }
    *mag = 0;
    wprev = V;
    while (a < V && panels < 200)
    {
        /* the distance from the ray's point a dir to the singularities */
        double dmin = INFINITY, w, cm, hw;
        for (i = 0; i < 6; i++)
        {
            double t = cabs(a * dir - sing[i]);
            dmin = t < dmin ? t : dmin;
        }
        /* half the distance: every node then lies at least a panel width
           from every singularity (Bernstein ellipse 2 + sqrt 3: 4e-19 at
           16 points) */
        w = dmin / 2 < 2 * wprev ? dmin / 2 : 2 * wprev;
        /* and e^{rho u} must not grow much on the ellipse around the panel
           (its half-height is 0.87 w): |rho| w <= 6 keeps it within e^5 */
        if (w > 6 / cabs(rho))
            w = 6 / cabs(rho);
        if (a + w > V)
            w = V - a;
        cm = a + w / 2;
        hw = w / 2;
        for (q = 0; q < 16; q++)
        {
            double v = cm + hw * (q < 8 ? gl16_x[q] : -gl16_x[q - 8]), wt = hw * gl16_w[q % 8];
            double complex u = v * dir, f = cexp(rho * u) * _gen_c(u, tau, omc, s, utheta);
            sum += wt * f;
            *mag += wt * _l1(f);
        }
        a += w;
        wprev = w;
        panels++;
    }
    if (panels >= 200)
        return CAPMOB_DECLINED;
    *res = dir * sum;
    return isfinite(creal(*res)) && isfinite(cimag(*res)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

/* The state of one U_r or U_theta sum near the plane: the point, the split
   of F, which large poles go by quadrature, the moments, and the pieces of
   the result with the moduli their rounding is measured against. */
typedef struct
{
    pt_split_t sp;
    double x, omx, c, s, tau, omc, theta, dsing;    /* omx = 1 - x, given (not recomputed) */
    int utheta, kmax;
    int quad[EM_MAXDEG];
    double M[PL_K + 1], w[PL_HEAD];
    double complex FL, Shead, Stail;
    double mag, trunc;
}
pl_t;

/* which large poles go by quadrature (theta below about 90 h: the asymptotic
   series would not converge far enough), and how many moments the others
   need (their terms fall like k!/lam^k; three past 2^-62) */
static void
_pl_plan(pl_t *L)
{
    double lam = INFINITY, t = 1;
    int i;
    for (i = 0; i < L->sp.nl; i++)
    {
        double d = creal(L->sp.rho[i]) <= 0 ? cabs(L->sp.rho[i]) : fabs(cimag(L->sp.rho[i]));
        L->quad[i] = !(d * L->theta >= 45 && cabs(L->sp.rho[i]) * L->dsing >= 45);
        if (!L->quad[i])
            lam = cabs(L->sp.rho[i]) * L->dsing < lam ? cabs(L->sp.rho[i]) * L->dsing : lam;
    }
    L->kmax = 0;
    while (L->kmax < PL_K - 3 && (t > 0x1p-62 || L->kmax <= L->sp.dp + 1))
    {
        L->kmax++;
        t *= L->kmax / lam;
    }
    L->kmax += 3;
}

/* the moments M_k = k! [s^k] G(x e^s): G as a power series in s from
   Q = 1 - 2c x e^s + x^2 e^{2s} and Q^alpha (times -s x e^s for U_theta) */
static void
_pl_moments(pl_t *L)
{
    double Q[PL_K + 1], F[PL_K + 1], f = 1, p2, fact = 1, alpha = L->utheta ? -1.5 : -0.5, x = L->x;
    double omx = L->omx;
    int j, k;
    Q[0] = omx * omx + 2 * x * L->omc;
    Q[1] = 2 * x * (L->omc - omx);
    for (k = 2; k <= L->kmax; k++)
    {
        f *= k;
        p2 = 1;
        for (j = 0; j < k; j++)
            p2 *= 2;
        Q[k] = x * (x * p2 - 2 * L->c) / f;
    }
    /* Q^alpha: k Q_0 F_k = sum_{j=1}^k ((alpha + 1) j - k) Q_j F_{k-j} */
    F[0] = pow(Q[0], alpha);
    for (k = 1; k <= L->kmax; k++)
    {
        double t = 0;
        for (j = 1; j <= k; j++)
            t += ((alpha + 1) * j - k) * Q[j] * F[k - j];
        F[k] = t / (k * Q[0]);
    }
    if (L->utheta)
    {
        double G[PL_K + 1];
        for (k = 0; k <= L->kmax; k++)
        {
            double t = 0, ik = 1;
            for (j = 0; j <= k; j++)
            {
                t += F[k - j] * ik;
                ik /= j + 1;
            }
            G[k] = -L->s * x * t;
        }
        memcpy(F, G, sizeof(F));
    }
    for (k = 0; k <= L->kmax; k++)
    {
        L->M[k] = F[k] * fact;
        fact *= k + 1;
    }
}

/* sum_n x^n w_n F_L(n) ~ sum_k t_k M_k over the polynomial part and the
   large poles not taken by quadrature, until the terms fall below 2^-60 of
   the terms' moduli; if the asymptotic series does not settle by kmax, every
   large pole goes by quadrature instead (attempt 1) */
static int
_pl_asymptotic(pl_t *L)
{
    const pt_split_t *sp = &L->sp;
    int attempt, i, K;
    for (attempt = 0; attempt < 2; attempt++)
    {
        double complex rinv[EM_MAXDEG], rp[EM_MAXDEG];
        double fl_mag = 0;
        int small = 0;
        L->FL = 0;
        for (i = 0; i < sp->nl; i++)
        {
            rinv[i] = 1 / sp->rho[i];
            rp[i] = sp->cres[i] * rinv[i];    /* c rho^{-k-1} at k = 0 */
            if (attempt == 1)
                L->quad[i] = 1;
        }
        for (K = 0; K <= L->kmax; K++)
        {
            double complex t = K <= sp->dp ? sp->P[K] : 0, v;
            double tm = K <= sp->dp ? _l1(sp->P[K]) : 0;
            for (i = 0; i < sp->nl; i++)
                if (!L->quad[i])
                {
                    t -= rp[i];
                    tm += _l1(rp[i]);
                    rp[i] *= rinv[i];
                }
            v = t * L->M[K];
            L->FL += v;
            L->trunc = _l1(v);
            fl_mag += tm * fabs(L->M[K]);
            if (K > sp->dp && _l1(v) <= 0x1p-60 * fl_mag)
            {
                if (++small >= 2)
                    break;
            }
            else
                small = 0;
        }
        if (K <= L->kmax)
        {
            L->mag += fl_mag;
            return CAPMOB_OK;
        }
    }
    return CAPMOB_DECLINED;                   /* not even the polynomial part settled */
}

/* the other large poles by quadrature along a rotated ray */
static int
_pl_quadrature(pl_t *L)
{
    int i;
    for (i = 0; i < L->sp.nl; i++)
        if (L->quad[i])
        {
            double qm;
            double complex v;
            if (_legendre_pole_integral(&v, &qm, L->sp.rho[i], L->tau, L->theta, L->omc, L->s, L->utheta)
                != CAPMOB_OK)
                return CAPMOB_DECLINED;
            L->FL += L->sp.cres[i] * v;
            L->mag += _l1(L->sp.cres[i]) * qm;
        }
    return CAPMOB_OK;
}

/* the moments start at n = 0, the series at n = 2: remove n = 0, 1 */
static void
_pl_low_modes(pl_t *L)
{
    double w0 = L->utheta ? 0 : 1, w1 = L->utheta ? -L->s : L->c;
    int i, j;
    for (j = 0; j < 2; j++)
    {
        double complex fl = L->sp.dp >= 0 ? _capmob_d_horner(L->sp.P, L->sp.dp, (double) j) : 0;
        for (i = 0; i < L->sp.nl; i++)
            fl += L->sp.cres[i] / (j - L->sp.rho[i]);
        L->FL -= (j ? L->x * w1 : w0) * fl;
        L->mag += fabs(j ? L->x * w1 : w0) * _l1(fl);
    }
}

/* w_n for n < 26, and the small-pole part S from 2 to 25 term by term */
static void
_pl_head(pl_t *L)
{
    const pt_split_t *sp = &L->sp;
    double pm = 1, pn = L->c, dpm = 0, dpn = 1, xn = L->x, c = L->c;
    int i, j;
    L->w[0] = L->utheta ? 0 : 1;
    L->w[1] = L->utheta ? -L->s : c;
    for (j = 2; j < PL_HEAD; j++)
    {
        double p = ((2 * j - 1) * c * pn - (j - 1) * pm) / j, dp_ = dpm + (2 * j - 1) * pn;
        double complex sv = _capmob_d_horner(sp->rem, sp->dr, (double) j) / _capmob_d_horner(sp->den, sp->dd, (double) j);
        pm = pn; pn = p; dpm = dpn; dpn = dp_;
        L->w[j] = L->utheta ? -L->s * dpn : pn;
        xn *= L->x;
        for (i = 0; i < sp->nl; i++)
            sv -= sp->cres[i] / (j - sp->rho[i]);
        L->Shead += xn * L->w[j] * sv;
        L->mag += xn * fabs(L->w[j]) * _l1(sv);
    }
}

/* S from 26 on: int_0^U s(u) G_26(x e^{-u}) du, the integrand below
   e^{5u} (x e^{-u})^26: U = 2.2 leaves e^{-46} */
static void
_pl_small_tail(pl_t *L)
{
    double a = 0, width = L->dsing < 0.5 ? L->dsing : 0.5, U = 2.2, ifact[PT_S];
    int j, k;
    ifact[0] = 1;
    for (k = 1; k < PT_S; k++)
        ifact[k] = ifact[k - 1] / k;
    while (a < U)
    {
        double b = a + width < U ? a + width : U, cm = (a + b) / 2, hw = (b - a) / 2;
        int q;
        for (q = 0; q < 16; q++)
        {
            double u = cm + hw * (q < 8 ? gl16_x[q] : -gl16_x[q - 8]), wt = hw * gl16_w[q % 8];
            double y = exp(-(u + L->tau)), head = 0, gv;
            double complex su = 0;
            for (j = PL_HEAD - 1; j >= 0; j--)
                head = head * y + L->w[j];
            gv = _gen(u + L->tau, L->omc, L->s, L->utheta) - head;
            for (k = PT_S - 1; k >= 0; k--)
                su = su * u + L->sp.mu[k] * ifact[k];
            L->Stail += wt * gv * su;
            L->mag += wt * fabs(gv) * _l1(su);
        }
        a = b;
        width *= 2;
    }
}

int
_capmob_d_planar_legendre(double complex *res, double *err, const double complex *cn, int dn_in,
                          const double complex *cd, int dd_in, int factored, double omx,
                          double c, double s, int utheta)
{
    pl_t L;
    memset(&L, 0, sizeof(L));
    L.x = 1 - omx;
    L.omx = omx;
    L.c = c;
    L.s = s;
    L.utheta = utheta;
    L.tau = -log1p(-omx);
    L.omc = c > 0 ? s * s / (1 + c) : 1 - c;
    L.theta = atan2(s, c);
    L.dsing = hypot(L.tau, L.theta);
    if (!(omx > 0 && L.tau <= PT_TAU_MAX && s > 0))
        return CAPMOB_DECLINED;
    if (_pt_split(&L.sp, cn, dn_in, cd, dd_in, factored) != CAPMOB_OK)
        return CAPMOB_DECLINED;
    _pl_plan(&L);
    _pl_moments(&L);
    if (_pl_asymptotic(&L) != CAPMOB_OK || _pl_quadrature(&L) != CAPMOB_OK)
        return CAPMOB_DECLINED;
    _pl_low_modes(&L);
    _pl_head(&L);
    _pl_small_tail(&L);
    *res = L.FL + L.Shead + L.Stail;
    L.trunc *= 4;                             /* the last moment terms used */
    *err = 0x1p-48 * L.mag + L.trunc;
    return isfinite(creal(*res)) && isfinite(cimag(*res)) && isfinite(*err) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}
