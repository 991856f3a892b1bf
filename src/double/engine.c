/* The double-precision engine (docs/double-engine.md).

   Stable formulation: the general term of each series is x^{jn} F(n) with
   F = NUM/DEN a rational function of n whose coefficients are polynomials in
   alpha, alphaB, C and u = 1 - x^2 (the _u tables of tools/derive_series.py).
   Written in u, the coefficients that vanish as x -> 1 carry their factors of
   u exactly instead of cancelling 1 - 2x^2 + x^4; per point, NUM and DEN are
   collected into polynomials in n (complex double coefficients) and each term
   costs two Horner evaluations.  This avoids both cancellations of the direct
   per-mode solve in floating point (Cramer's rule at large n, and
   K3 x^{n+3} - K1 x^{n+1} near x -> 1): F(n) comes out to a few ulps at every
   n (measured against the Arb engine).  The limits alpha = inf, alphaB = inf
   keep the monomials of top degree, as in the tail bound.  Sums are
   compensated (Neumaier).  The error estimate is an estimate, not a bound.

   pair is the closed form of the n = 1 system; planar-self uses e^z E_s(z)
   from its power series for small |z| and its continued fraction otherwise. */

#include <complex.h>
#include <fenv.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include <pthread.h>
#include <quadmath.h>
#include "double/double.h"
#include "flint/fmpz_poly.h"

#define MAXDEG 24
/* past this many direct terms (for 2^-55), the Euler-Maclaurin tail from n = EM_N0 */
#define EM_THRESHOLD 1500
#define EM_N0 26

/* which tail near the planar limit: 0 the closed form (falling back to
   Euler-Maclaurin), 1 Euler-Maclaurin only, 2 the direct sum; a switch for
   the benchmark and the tests, per thread (a thread that never sets it gets
   the default, whatever another thread chose) */
static __thread int _tail_method = 0;

void
_capmob_d_set_tail_method(int method)
{
    _tail_method = method;
}

/* the tail the last near-planar evaluation of this thread used (tests) */
static __thread int _last_tail = 0;

int
_capmob_d_last_tail(void)
{
    return _last_tail;
}

typedef struct
{
    double x, y, u, b, h, C, ct, st;
    double complex alpha, alphaB;
    int ainf, binf, shear, bend, pole, real;
    int em_off;                 /* 1: the direct sum even near the planar limit */
}
dpar_t;

/* The tables compiled once for this engine: each (n, alpha^j, alphaB^k)
   triple with its coefficients as a polynomial in C and u (the generated
   tables have C^l, u^m with l <= 1, m <= 2; checked here), so that a point
   costs a few real multiply-adds per triple and one complex product. */
#define DT_C 2
#define DT_U 3
typedef struct
{
    int n, j, k;
    double c[DT_C][DT_U];
}
dtriple_t;

typedef struct
{
    dtriple_t *t[2];            /* num, den */
    int len[2];
    int top_a, top_b;
    int factored;               /* NUM / (n(n+1)), DEN / ((2n-1)(2n+3)) (self) */
}
dtable_t;

static dtable_t _dtab[3];
static pthread_once_t _dtab_once = PTHREAD_ONCE_INIT;

/* With factor != NULL, every n-polynomial of the table (one per monomial in
   alpha, alphaB, C, u) is divided exactly by factor[pass] (integer
   arithmetic); the division must be exact, else the table is used as it is
   and *factored stays 0. */
static void
_compile_one(dtable_t *d, const capmob_series_table_t *t, const fmpz_poly_struct *factor)
{
    int pass;
    d->top_a = _capmob_table_degree_alpha(t->den, t->den_len);
    d->top_b = _capmob_table_degree_alphaB(t->den, t->den_len);
    d->factored = 0;
    if (factor != NULL)
    {
        /* try the exact division first, group by group */
        int ok = 1;
        for (pass = 0; pass < 2 && ok; pass++)
        {
            const capmob_monomial_t *m = pass ? t->den : t->num;
            slong len = pass ? t->den_len : t->num_len, k, i;
            for (k = 0; k < len && ok; k++)
            {
                fmpz_poly_t P, Q;
                fmpz_poly_init(P); fmpz_poly_init(Q);
                for (i = 0; i < len; i++)
                    if (m[i].alpha == m[k].alpha && m[i].alphaB == m[k].alphaB && m[i].C == m[k].C
                        && m[i].x == m[k].x)
                    {
                        fmpz_t c;
                        fmpz_init(c);
                        fmpz_poly_get_coeff_fmpz(c, P, m[i].n);
                        fmpz_add_si(c, c, m[i].coef);
                        fmpz_poly_set_coeff_fmpz(P, m[i].n, c);
                        fmpz_clear(c);
                    }
                ok = fmpz_poly_divides(Q, P, factor + pass);
                fmpz_poly_clear(P); fmpz_poly_clear(Q);
            }
        }
        d->factored = ok;
    }
    for (pass = 0; pass < 2; pass++)
    {
        const capmob_monomial_t *m = pass ? t->den : t->num;
        slong len = pass ? t->den_len : t->num_len, k;
        int i, nt = 0;
        dtriple_t *v = flint_calloc(len * MAXDEG, sizeof(dtriple_t));
        for (k = 0; k < len; k++)
        {
            if (m[k].C >= DT_C || m[k].x >= DT_U || m[k].n >= MAXDEG || m[k].alpha > 3 || m[k].alphaB > 3)
                flint_abort();                /* a table outside what this was written for */
            for (i = 0; i < nt; i++)
                if (v[i].n == m[k].n && v[i].j == m[k].alpha && v[i].k == m[k].alphaB)
                    break;
            if (i == nt)
            {
                v[nt].n = m[k].n; v[nt].j = m[k].alpha; v[nt].k = m[k].alphaB;
                nt++;
            }
            v[i].c[m[k].C][m[k].x] += m[k].coef;
        }
        if (d->factored)
        {
            /* the same triples' n-polynomials divided by the factor: for each
               (j, k, l, m) the coefficients over n, divided exactly */
            dtriple_t *w = flint_calloc(len * MAXDEG, sizeof(dtriple_t));
            int nw = 0, jj, kk, l, mm, e;
            for (jj = 0; jj <= 3; jj++)
                for (kk = 0; kk <= 3; kk++)
                    for (l = 0; l < DT_C; l++)
                        for (mm = 0; mm < DT_U; mm++)
                        {
                            fmpz_poly_t P, Q;
                            fmpz_poly_init(P); fmpz_poly_init(Q);
                            for (i = 0; i < nt; i++)
                                if (v[i].j == jj && v[i].k == kk && v[i].c[l][mm] != 0)
                                    fmpz_poly_set_coeff_si(P, v[i].n, (slong) v[i].c[l][mm]);
                            if (!fmpz_poly_is_zero(P))
                            {
                                if (!fmpz_poly_divides(Q, P, factor + pass))
                                    flint_abort();    /* checked above */
                                for (e = 0; e < fmpz_poly_length(Q); e++)
                                {
                                    slong c = fmpz_get_si(Q->coeffs + e);
                                    if (c == 0)
                                        continue;
                                    for (i = 0; i < nw; i++)
                                        if (w[i].n == e && w[i].j == jj && w[i].k == kk)
                                            break;
                                    if (i == nw)
                                    {
                                        w[nw].n = e; w[nw].j = jj; w[nw].k = kk;
                                        nw++;
                                    }
                                    w[i].c[l][mm] += c;
                                }
                            }
                            fmpz_poly_clear(P); fmpz_poly_clear(Q);
                        }
            flint_free(v);
            v = w;
            nt = nw;
        }
        d->t[pass] = v;
        d->len[pass] = nt;
    }
}

static void
_compile_tables(void)
{
    /* self: NUM = n(n+1) NUM', DEN = (2n-1)(2n+3) DEN' (tools/derive_series.py
       shows the factors); dividing them out saves four Horner steps a term,
       the factor n(n+1)/((2n-1)(2n+3)) is applied in the block loop */
    fmpz_poly_struct f[2];
    int i;
    fmpz_poly_init(f + 0); fmpz_poly_init(f + 1);
    fmpz_poly_set_coeff_si(f + 0, 2, 1);
    fmpz_poly_set_coeff_si(f + 0, 1, 1);      /* n^2 + n */
    fmpz_poly_set_coeff_si(f + 1, 2, 4);
    fmpz_poly_set_coeff_si(f + 1, 1, 4);
    fmpz_poly_set_coeff_si(f + 1, 0, -3);     /* 4n^2 + 4n - 3 */
    for (i = 0; i < 3; i++)
        _compile_one(&_dtab[i], capmob_quantity_descs[i].table_u,
                     capmob_quantity_descs[i].quantity == CAPMOB_SELF ? f : NULL);
    fmpz_poly_clear(f + 0); fmpz_poly_clear(f + 1);
}

/* NUM and DEN of a table as polynomials in n at the point; returns 1 when
   they are the self table's reduced NUM/(n(n+1)) and DEN/((2n-1)(2n+3)) */
static int
_coeffs(double complex *cn, int *dn, double complex *cd, int *dd, const capmob_series_table_t *t,
        const dpar_t *P)
{
    const dtable_t *d;
    double complex ap[4], bp[4];
    double cu[DT_C][DT_U];
    int pass, i, l, m;
    pthread_once(&_dtab_once, _compile_tables);
    for (i = 0; i < 3 && capmob_quantity_descs[i].table_u != t; i++)
        ;
    d = &_dtab[i < 3 ? i : 2];
    ap[0] = bp[0] = 1;
    for (i = 1; i < 4; i++)
    {
        ap[i] = P->ainf ? 1 : ap[i - 1] * P->alpha;
        bp[i] = P->binf ? 1 : bp[i - 1] * P->alphaB;
    }
    for (l = 0; l < DT_C; l++)
        for (m = 0; m < DT_U; m++)
            cu[l][m] = (l ? P->C : 1) * (m == 0 ? 1 : m == 1 ? P->u : P->u * P->u);
    for (pass = 0; pass < 2; pass++)
    {
        double complex *c = pass ? cd : cn;
        int *deg = pass ? dd : dn;
        for (i = 0; i < MAXDEG; i++)
            c[i] = 0;
        for (i = 0; i < d->len[pass]; i++)
        {
            const dtriple_t *e = d->t[pass] + i;
            double r = 0;
            /* the limits keep the monomials of top degree in that parameter;
               a model without shear (bending) has no alpha (alphaB) terms */
            if ((P->ainf && e->j != d->top_a) || (P->binf && e->k != d->top_b))
                continue;
            if ((e->j > 0 && !P->ainf && !P->shear) || (e->k > 0 && !P->binf && !P->bend))
                continue;
            for (l = 0; l < DT_C; l++)
                for (m = 0; m < DT_U; m++)
                    r += e->c[l][m] * cu[l][m];
            c[e->n] += r * (ap[e->j] * bp[e->k]);
        }
        *deg = MAXDEG - 1;
        while (*deg > 0 && c[*deg] == 0)
            (*deg)--;
    }
    return d->factored;
}

/* Neumaier's compensated sum, per component */
typedef struct
{
    double s[2], c[2];
}
ksum_t;

static void
_kadd(ksum_t *k, double complex v)
{
    double x[2] = { creal(v), cimag(v) };
    int i;
    for (i = 0; i < 2; i++)
    {
        double t = k->s[i] + x[i];
        if (fabs(k->s[i]) >= fabs(x[i]))
            k->c[i] += (k->s[i] - t) + x[i];
        else
            k->c[i] += (x[i] - t) + k->s[i];
        k->s[i] = t;
    }
}

static double complex
_kval(const ksum_t *k)
{
    return (k->s[0] + k->c[0]) + I * (k->s[1] + k->c[1]);
}

/* The self series from n = 2 on, eight terms at a time (GCC vector
   extensions, two groups of four lanes; target_clones builds an AVX2+FMA version
   beside the baseline and picks one at load time).  Each lane runs its own
   Horner chains for NUM and DEN (eight independent chains keep the FMA units
   busy: one chain is latency-bound), z^n advances by z^8 per block and is
   recomputed by pow every 64 terms (the products' rounding would grow like n
   ulps over the 1e4-1e6 terms near the planar limit), and each lane sums
   with Knuth's branch-free TwoSum.  Stops after a block below 2^-58 of the
   sum, or at max_terms; returns the index past the last term summed,
   and the last block's largest term. */
typedef double v4d __attribute__((vector_size(32)));
typedef long long v4di __attribute__((vector_size(32)));

__attribute__((target_clones("arch=x86-64-v3", "default")))
static long
_self_blocks(double complex *sum, double *last, const double complex *cn, int dn,
             const double complex *cd, int dd, int factored, double z, long max_terms)
{
    double nr[MAXDEG], ni[MAXDEG], dr[MAXDEG], di[MAXDEG];
    v4d sr[2] = { { 0 }, { 0 } }, si[2] = { { 0 }, { 0 } }, er[2] = { { 0 }, { 0 } },
        ei[2] = { { 0 }, { 0 } }, nv[2], zv[2], z8v;
    double z4 = z * z * z * z, z8 = z4 * z4, tot, big = 0;
    long n;
    int i, k, g;
    for (i = 0; i <= dn; i++)
        nr[i] = creal(cn[i]), ni[i] = cimag(cn[i]);
    for (i = 0; i <= dd; i++)
        dr[i] = creal(cd[i]), di[i] = cimag(cd[i]);
    z8v = (v4d) { z8, z8, z8, z8 };
    zv[0] = (v4d) { z * z, z * z * z, z4, z4 * z };
    zv[1] = zv[0] * z4;
    nv[0] = (v4d) { 2, 3, 4, 5 };
    nv[1] = (v4d) { 6, 7, 8, 9 };
    for (n = 2; n + 7 <= max_terms; n += 8)
    {
        v4d ar[2], ai[2], br[2], bi[2], gr[2], gi[2];
        if ((n & 63) == 2 && n > 2)
        {
            double p0 = pow(z, (double) n);
            zv[0] = (v4d) { p0, p0 * z, p0 * z * z, p0 * z * z * z };
            zv[1] = zv[0] * z4;
        }
        for (g = 0; g < 2; g++)
        {
            ar[g] = nr[dn] + (v4d) { 0 };
            ai[g] = ni[dn] + (v4d) { 0 };
            br[g] = dr[dd] + (v4d) { 0 };
            bi[g] = di[dd] + (v4d) { 0 };
        }
        for (i = dn - 1; i >= 0; i--)
            for (g = 0; g < 2; g++)
            {
                ar[g] = ar[g] * nv[g] + nr[i];
                ai[g] = ai[g] * nv[g] + ni[i];
            }
        for (i = dd - 1; i >= 0; i--)
            for (g = 0; g < 2; g++)
            {
                br[g] = br[g] * nv[g] + dr[i];
                bi[g] = bi[g] * nv[g] + di[i];
            }
        for (g = 0; g < 2; g++)
        {
            /* num/den = num conj(den)/|den|^2, times z^n; then TwoSum per lane */
            v4d f, t, bb, m2 = br[g] * br[g] + bi[g] * bi[g];
            if (factored)             /* the factor n(n+1)/((2n-1)(2n+3)) divided out of the table */
                f = (zv[g] * (nv[g] * (nv[g] + 1))) / (m2 * ((2 * nv[g] - 1) * (2 * nv[g] + 3)));
            else
                f = zv[g] / m2;
            gr[g] = (ar[g] * br[g] + ai[g] * bi[g]) * f;
            gi[g] = (ai[g] * br[g] - ar[g] * bi[g]) * f;
            t = sr[g] + gr[g]; bb = t - sr[g]; er[g] += (sr[g] - (t - bb)) + (gr[g] - bb); sr[g] = t;
            t = si[g] + gi[g]; bb = t - si[g]; ei[g] += (si[g] - (t - bb)) + (gi[g] - bb); si[g] = t;
            zv[g] *= z8v;
            nv[g] += 8;
        }
        {
            /* the block's largest |re| + |im| against the sum's, in vector
               operations (abs by the sign mask, max by a compare mask) */
            const v4di absm = { INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX };
            v4d a0 = (v4d) ((v4di) gr[0] & absm) + (v4d) ((v4di) gi[0] & absm);
            v4d a1 = (v4d) ((v4di) gr[1] & absm) + (v4d) ((v4di) gi[1] & absm);
            v4d sa = (v4d) ((v4di) sr[0] & absm) + (v4d) ((v4di) si[0] & absm)
                   + (v4d) ((v4di) sr[1] & absm) + (v4d) ((v4di) si[1] & absm);
            v4di m = a0 > a1;
            v4d am = (v4d) ((m & (v4di) a0) | (~m & (v4di) a1));
            big = am[0] > am[1] ? am[0] : am[1];
            big = am[2] > big ? am[2] : big;
            big = am[3] > big ? am[3] : big;
            tot = (sa[0] + sa[1]) + (sa[2] + sa[3]);
        }
        if (zv[0][0] == 0)
            break;
        /* eight consecutive terms below 2^-58 of the sum: the terms decay
           geometrically from here, so the rest is below 2^-55 of it */
        if (big <= 0x1p-58 * tot && n > 4)
        {
            n += 8;
            break;
        }
    }
    {
        /* the lanes, then their compensations */
        double re = 0, im = 0, ce = 0, ci = 0;
        for (g = 0; g < 2; g++)
            for (k = 0; k < 4; k++)
            {
                re += sr[g][k]; im += si[g][k];
                ce += er[g][k]; ci += ei[g][k];
            }
        *sum = (re + ce) + I * (im + ci);
    }
    *last = big;
    return n;
}

/* The running state of a direct sum: the compensated sum, the last term
   and the one before, the sum of the terms' moduli, and how many terms in a
   row fell below 2^-58 of the sum. */
typedef struct
{
    ksum_t k;
    double complex g, prev;
    double absum;
    int small;
    long n;
}
dsum_t;

/* mode 1 in closed form (the tables' limit forms are 0/0 there):
   A_0 = 0, E_1 = 2s x^3/(5(15+3s)), s = (1+2C) alpha (2x^3/15 for alpha = inf);
   a_1 = -3E_1 + 2x^3/5, b_1 = 5E_1 - 2x */
static double complex
_mode1(int quantity, const dpar_t *P)
{
    double x3 = P->x * P->x * P->x;
    double complex s = (1 + 2 * P->C) * P->alpha;
    double complex E1 = P->ainf ? 2 * x3 / 15 : 2 * s * x3 / (5 * (15 + 3 * s));
    double complex a1 = -3 * E1 + 0.4 * x3, b1 = 5 * E1 - 2 * P->x;
    if (quantity == CAPMOB_SELF)
        return -2 * E1 * x3;                  /* nu [A_0 x - E_1 x^3] */
    if (quantity == CAPMOB_UR)
        return (a1 + b1) * P->ct;             /* P_1 = cos theta */
    return (2 * a1 + b1) * (-P->st);          /* dP_1/dtheta = -sin theta */
}

/* U_r, U_theta term by term from n = 2, with the Legendre recurrences:
   (n P_n = (2n-1) t P_{n-1} - (n-1) P_{n-2}), P'_n = P'_{n-2} + (2n-1) P_{n-1};
   until three terms running are below 2^-58 of the sum, or max_terms (at
   most 1e8: the longs 2n-1, n-1 are exact, and every product is a double) */
static void
_legendre_terms(dsum_t *S, int quantity, const dpar_t *P, const double complex *cn, int dn,
                const double complex *cd, int dd, double z, long max_terms)
{
    double Pm = 1, Pn = P->ct, dPm = 0, dPn = 1;    /* P_0, P_1, P'_0, P'_1 */
    double zn = z;
    long n;
    for (n = 2; n <= max_terms; n++)
    {
        double w, pn = ((2 * n - 1) * P->ct * Pn - (n - 1) * Pm) / n, dpn = dPm + (2 * n - 1) * Pn;
        double complex nu_, de;
        double dr, di, m2, f;
        zn = (n & 63) == 0 ? pow(z, (double) n) : zn * z;
        Pm = Pn; Pn = pn; dPm = dPn; dPn = dpn;
        w = quantity == CAPMOB_UR ? Pn : -P->st * dPn;
        /* num/den as num conj(den)/|den|^2: no call to the library's careful
           complex division, whose range protection is not needed here */
        nu_ = _capmob_d_horner(cn, dn, (double) n);
        de = _capmob_d_horner(cd, dd, (double) n);
        dr = creal(de), di = cimag(de), m2 = dr * dr + di * di, f = zn * w / m2;
        S->g = ((creal(nu_) * dr + cimag(nu_) * di) + I * (cimag(nu_) * dr - creal(nu_) * di)) * f;
        _kadd(&S->k, S->g);
        S->absum += fabs(creal(S->g)) + fabs(cimag(S->g));
        if (zn == 0)
            break;
        /* terms decay like z^n n^k; |re| + |im| is enough for the comparison */
        if (fabs(creal(S->g)) + fabs(cimag(S->g)) <= 0x1p-58 * (fabs(S->k.s[0]) + fabs(S->k.s[1])) && n > 4)
        {
            if (++S->small >= 3)
                break;
        }
        else
            S->small = 0;
        S->prev = S->g;
    }
    S->n = n;
}

/* The head S (n < EM_N0) and the tail from EM_N0 near the planar limit: the
   closed form first (planar_tail.c), Euler-Maclaurin where its conditions
   fail (em.c); CAPMOB_DECLINED when neither applies (a pole of F near the
   summation range), for the caller to sum directly */
static int
_planar_tail_sum(double complex *res, double *err, dsum_t *S, int quantity, const dpar_t *P,
                 const capmob_series_table_t *t, const double complex *cn, int dn,
                 const double complex *cd, int dd, int factored)
{
    double complex rest;
    double eem;
    double omz = t->j == 2 ? P->u : P->h * P->x;
    int sign = quantity == CAPMOB_SELF ? 1 : (P->ct > 0 ? 1 : -1);
    int st = _tail_method == 1 ? CAPMOB_DECLINED
        : _capmob_d_planar_tail(&rest, &eem, cn, dn, cd, dd, factored, omz, sign, EM_N0);
    _last_tail = CAPMOB_D_TAIL_CLOSED;
    if (st == CAPMOB_DECLINED)
    {
        st = _capmob_d_em_tail(&rest, &eem, cn, dn, cd, dd, factored, omz, sign, EM_N0);
        _last_tail = CAPMOB_D_TAIL_EM;
    }
    if (st == CAPMOB_DECLINED)
        return CAPMOB_DECLINED;
    _kadd(&S->k, rest);
    *res = _kval(&S->k);
    if (quantity == CAPMOB_SELF)
    {
        *res *= 0.75 * P->b;
        eem *= 0.75 * P->b;
    }
    else
        *res = -*res;
    /* the head's rounding (a few ulps of each of its 25 terms, which cancel
       at theta = pi: their sum of moduli counts) and the tail's estimate */
    *err = 0x1p-52 * (16 * cabs(*res) + 8 * S->absum) + eem;
    return st == CAPMOB_OK && isfinite(creal(*res)) && isfinite(cimag(*res)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

/* the value and error estimate of a direct sum that ran to convergence or to max_terms */
static int
_direct_result(double complex *res, double *err, const dsum_t *S, int quantity, const dpar_t *P,
               const capmob_series_table_t *t, double z, long max_terms)
{
    double oz = 1 - z, tail = 0;
    /* stopped by max_terms, not by convergence: estimate the rest as a
       geometric series from the last term, with the n^k growth of F,
       sum_{m>N} z^m m^k ~ |g| z/(1-z) (1 + (k+1)/(N(1-z))) */
    if (oz > 0 && S->small == 0 && S->n >= max_terms)
        tail = cabs(S->g) * z / oz * (1 + (t->k + 1) / ((double) S->n * oz));
    *res = _kval(&S->k);
    if (quantity == CAPMOB_SELF)
        *res *= 0.75 * P->b;
    else
        *res = -*res;
    /* an estimate, calibrated on the golden tables and the planar limit:
       3.4e-14 relative at h = 0.002, 7.7e-12 at h = 0.0002 (the rounding of
       ~1/h terms that nearly cancel); the model 8e-5 h^-2.4 ulps over-estimates
       both by about 1.5x (docs/double-engine.md) */
    /* (8 ulps, not 4: self with alpha or alphaB infinite at h ~ 0.2 reaches
       4.7 ulps of |z|, tests/t-double-honest.c) */
    /* ... and at least the rounding of the terms' moduli, where they cancel
       more than that model knows (U_theta at theta ~ 15 h, h = 1.7e-4: 4e-11
       against the model's 2e-11; found by tests/t-double-planar.c) */
    *err = cabs(*res) * 0x1p-52 * (8 + 8e-5 * pow(P->h, -2.4)) + cabs(S->prev)
        + (quantity == CAPMOB_SELF ? 0.75 * P->b : 1) * tail;
    if (quantity != CAPMOB_SELF && *err < 0x1p-52 * S->absum)
        *err = 0x1p-52 * S->absum;
    return isfinite(creal(*res)) && isfinite(cimag(*res)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}

static int
_series(double complex *res, double *err, long *terms, int quantity, const dpar_t *P, long max_terms_in)
{
    long max_terms = max_terms_in;
    const capmob_series_table_t *t = capmob_quantity_desc(quantity)->table_u;
    double complex cn[MAXDEG], cd[MAXDEG];
    int dn, dd, factored, em, st;
    double z = t->j == 2 ? P->y : P->x;
    dsum_t S;
    memset(&S, 0, sizeof(S));
    factored = _coeffs(cn, &dn, cd, &dd, t, P);
    _kadd(&S.k, _mode1(quantity, P));
    /* near the planar limit: the first terms, then the tail in closed form or
       by Euler-Maclaurin, for self and for U_r at the poles */
    em = !P->em_off && _tail_method != 2 && (quantity == CAPMOB_SELF || (quantity == CAPMOB_UR && P->pole))
        && 38 / (-log1p(-(t->j == 2 ? P->u : P->h * P->x))) > EM_THRESHOLD;
    if (em)
        max_terms = EM_N0 - 1;
    else
        _last_tail = CAPMOB_D_TAIL_DIRECT;
    if (!P->em_off && _tail_method == 0 && quantity != CAPMOB_SELF && !P->pole
        && 38 / (-log1p(-P->h * P->x)) > EM_THRESHOLD)
    {
        /* U_r, U_theta away from the poles near the plane: the whole series
           n >= 2 in closed form (planar_tail.c), or directly if it declines */
        double complex rest;
        double e2;
        if (_capmob_d_planar_legendre(&rest, &e2, cn, dn, cd, dd, factored, P->h * P->x, P->ct, P->st,
                                      quantity == CAPMOB_UTHETA) == CAPMOB_OK)
        {
            _kadd(&S.k, rest);
            *res = -_kval(&S.k);
            *err = e2 + 0x1p-52 * 4 * cabs(*res);
            *terms = 26;
            _last_tail = CAPMOB_D_TAIL_CLOSED;
            return isfinite(creal(*res)) && isfinite(cimag(*res)) ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
        }
    }
    if (quantity == CAPMOB_SELF)
    {
        double complex rest;
        double big;
        S.n = _self_blocks(&rest, &big, cn, dn, cd, dd, factored, z, max_terms);
        _kadd(&S.k, rest);
        S.g = S.prev = big;
        S.small = S.n < max_terms;
    }
    else
        _legendre_terms(&S, quantity, P, cn, dn, cd, dd, z, max_terms);
    *terms = S.n;
    if (!em)
        return _direct_result(res, err, &S, quantity, P, t, z, max_terms);
    st = _planar_tail_sum(res, err, &S, quantity, P, t, cn, dn, cd, dd, factored);
    if (st == CAPMOB_DECLINED)
    {
        /* a pole of F near the summation range: Euler-Maclaurin is not safe
           there; sum directly (as far from the planar limit) */
        dpar_t Q = *P;
        Q.em_off = 1;
        _last_tail = CAPMOB_D_TAIL_DIRECT;
        return _series(res, err, terms, quantity, &Q, max_terms_in);
    }
    return st;
}

/* e^z E_s(z) in quadruple precision (libquadmath), for the planar bending
   formula: its terms cancel like betaB^4 at large betaB, which double cannot
   afford (docs/double-engine.md) */
typedef __complex128 cq;

static cq
_eexpint_q(int s, cq z)
{
    cq r;
    int k;
    if (cabsq(z) < 2.0Q)
    {
        cq sum = 0, term = -z, e1;
        for (k = 1; k < 400; k++)
        {
            sum += term / k;
            term *= -z / (k + 1);
            if (cabsq(term) < 1e-36Q * cabsq(sum))
                break;
        }
        e1 = -0.577215664901532860606512090082402431Q - clogq(z) - sum;
        r = e1 * cexpq(z);
        for (k = 1; k < s; k++)
            r = (1.0Q - z * r) / k;
        return r;
    }
    {
        cq f = z + s, C = f, D = 0, del;
        for (k = 1; k < 1000000; k++)
        {
            __float128 ak = -(__float128) k * (s + k - 1);
            cq bk = z + s + 2.0Q * k;
            D = bk + ak * D;
            D = 1.0Q / D;
            C = bk + ak / C;
            del = C * D;
            f *= del;
            if (cabsq(del - 1) < 1e-34Q)
                break;
        }
        return 1.0Q / f;
    }
}

static double complex
_planar_bending_q(double bh, double bB_d)
{
    __float128 bB = bB_d, s3 = sqrtq(3.0Q);
    cq I_q = __extension__ 1.0iQ;
    cq z = bB * (-0.5Q + I_q * s3 / 2), f1, f2, fm, acc, r;
    f1 = _eexpint_q(1, -I_q * conjq(z));
    f2 = _eexpint_q(1, -I_q * z);
    fm = _eexpint_q(1, -I_q * bB);
    acc = (bB * bB / 12 + I_q * bB / 6 + 1.0Q / 6) * (f1 + f2)
        + s3 / 6 * (bB + I_q) * (f1 - f2) + 5 * I_q / (2 * bB)
        + (bB * bB / 12 - I_q * bB / 3 - 1.0Q / 3) * fm;
    r = 3 * I_q * bB / 8 * bh * acc;
    return (double) crealq(r) + I * (double) cimagq(r);
}

/* An input as a double: the nearest, or one ulp up or down when the
   evaluation runs rounded up or down (_d_honest): the spread of the three
   values then covers the inputs' own rounding as well, which the value
   inherits through its condition number (self near h ~ 0.03 with alpha or
   alphaB infinite: 2e-15 relative, beyond the rounding of the sum) */
static double
_nudge(double x)
{
    int m = fegetround();
    return m == FE_UPWARD ? nextafter(x, INFINITY) : m == FE_DOWNWARD ? nextafter(x, -INFINITY) : x;
}

static double
_q2d(const fmpq_t q)
{
    return fmpq_is_zero(q) ? 0 : _nudge(fmpq_get_d(q));
}

/* cos theta and sin theta correctly rounded from the exact theta (a ball
   at 128 bits, then the nearest doubles): cos(double(theta)) near pi/2 and
   sin near pi are off by the rounding of theta itself, 1e-17 absolute, which
   is 3e6 times the value's ulp at theta = pi/2 - 4e-7 (issue 14) */
static void
_cos_sin(double *ct, double *st, const capmob_point_t p)
{
    arb_t th, c, s;
    arb_init(th); arb_init(c); arb_init(s);
    arb_set_fmpq(th, p->theta, 128);
    if (p->theta_pi)
    {
        arb_const_pi(c, 128);
        arb_mul(th, th, c, 128);
    }
    arb_sin_cos(s, c, th, 128);
    *ct = _nudge(arf_get_d(arb_midref(c), ARF_RND_NEAR));
    *st = _nudge(arf_get_d(arb_midref(s), ARF_RND_NEAR));
    arb_clear(th); arb_clear(c); arb_clear(s);
}

static void
_params(dpar_t *P, const capmob_point_t p)
{
    fmpq_t t;
    double pi = 3.14159265358979323846;
    fmpq_init(t);
    memset(P, 0, sizeof(*P));
    P->b = _q2d(p->b);
    P->h = _q2d(p->h);
    P->C = _q2d(p->C);
    fmpq_add_si(t, p->h, 1);
    fmpq_inv(t, t);
    P->x = _q2d(t);
    fmpq_mul(t, t, t);
    P->y = _q2d(t);
    fmpq_sub_si(t, t, 1);
    fmpq_neg(t, t);
    P->u = _q2d(t);                     /* 1 - x^2 from the exact rational: no cancellation */
    P->ainf = p->alpha_inf;
    P->binf = p->alphaB_inf;
    P->alpha = _q2d(p->alpha_re) + I * _q2d(p->alpha_im);
    P->alphaB = _q2d(p->alphaB_re) + I * _q2d(p->alphaB_im);
    if (p->over_pi)
    {
        P->alpha /= pi;
        P->alphaB /= pi;
    }
    P->shear = P->ainf || P->alpha != 0;
    P->bend = P->binf || P->alphaB != 0;
    P->real = (P->ainf || cimag(P->alpha) == 0) && (P->binf || cimag(P->alphaB) == 0);
    if (fmpq_is_zero(p->theta))
        P->ct = 1, P->st = 0, P->pole = 1;
    else if (p->theta_pi && fmpq_is_one(p->theta))
        P->ct = -1, P->st = 0, P->pole = 1;
    else
        _cos_sin(&P->ct, &P->st, p);
    fmpq_clear(t);
}

static double complex
_d_eval_once(int quantity, const capmob_point_t p, double *err, long *terms, int *status)
{
    dpar_t P;
    double complex r = 0;
    double e = 0;
    long nt = 0;
    int st = CAPMOB_OK;
    _params(&P, p);
    if (quantity == CAPMOB_PAIR)
    {
        /* (3/2) x - (x^3/2)(3+s)/(5+s), s = (1+2C) alpha; alpha = inf: 3x/2 - x^3/2 */
        double x3 = P.x * P.x * P.x;
        if (P.ainf)
            r = 1.5 * P.x - 0.5 * x3;
        else
        {
            double complex s = (1 + 2 * P.C) * P.alpha;
            r = 1.5 * P.x - 0.5 * x3 * (3 + s) / (5 + s);
        }
        e = 4 * 0x1p-53 * cabs(r);
    }
    else if (quantity == CAPMOB_PLANAR_SELF)
    {
        double bh = P.b / P.h, beta = 0, bB = 0;
        int sh = p->has_beta, be = p->has_betaB || (p->has_EB && !fmpq_is_zero(p->EB));
        if (p->phys)
        {
            double w = _q2d(p->freq) * (p->freq_is_f ? 2 * 3.14159265358979323846 : 1);
            double ht = P.h * _q2d(p->a), eta = _q2d(p->eta);
            sh = !fmpq_is_zero(p->kS);
            be = !fmpq_is_zero(p->kB);
            if (sh)
                beta = 12 * eta * w * ht / ((1 + P.C) * _q2d(p->kS));
            if (be)
                bB = 2 * ht * cbrt(4 * eta * w / _q2d(p->kB));
        }
        else
        {
            if (sh)
                beta = _q2d(p->beta);
            if (p->has_betaB)
                bB = _q2d(p->betaB);
            else if (be)
                bB = cbrt(8 * _q2d(p->beta) * (1 + P.C) / (3 * _q2d(p->EB)));
        }
        if (sh)
            r += -9.0 / 16 * bh * _capmob_d_eexpint(4, I * beta);
        if (be)
            r += _planar_bending_q(bh, bB);
        e = 64 * 0x1p-53 * cabs(r);
    }
    else if ((quantity == CAPMOB_UTHETA && P.pole) || (quantity == CAPMOB_SELF && !P.shear && !P.bend))
        r = 0;
    else
        st = _series(&r, &e, &nt, quantity, &P, 100000000);
    if (P.real && quantity != CAPMOB_PLANAR_SELF)
        r = creal(r);                         /* a real system gives a real value */
    if (err != NULL)
        *err = e;
    if (terms != NULL)
        *terms = nt;
    if (status != NULL)
        *status = st;
    return r;
}

/* The estimate made honest (docs/double-engine.md, "The estimate"): the
   evaluation again with every operation rounded up, then down.  Their
   spread from the value measures what the rounding of this computation can
   do here, cancellations in the coefficients, the Legendre sums and the
   closed forms included, which the a priori model of each path misses
   (U_r at theta ~ pi/2, alphaB = inf: 8e5 times).  The estimate is the
   larger of the model and SPREAD_SAFETY times the spread, a factor measured
   on the random sample of tests/t-double-honest.c.  Not a proof: the
   certified engine is arb. */
#define SPREAD_SAFETY 2.0

typedef struct
{
    int quantity;
    const capmob_point_struct *p;   /* a point, or NULL for the doubles below (capmob_d_self) */
    double b, h, C;
    double complex alpha, alphaB;
}
d_job_t;

static int _d_self(double complex *r, double *e, long *nt, double b, double h, double C, double complex alpha,
                   double complex alphaB);

static double complex
_d_job(const d_job_t *J, double *err, long *terms, int *status)
{
    double complex v;
    if (J->p != NULL)
        return _d_eval_once(J->quantity, J->p, err, terms, status);
    *status = _d_self(&v, err, terms, J->b, J->h, J->C, J->alpha, J->alphaB);
    return v;
}

static double complex
_d_honest(const d_job_t *J, double *err, long *terms, int *status)
{
    double e0, e1;
    long t1;
    int s1, mode = fegetround();
    double complex v = _d_job(J, &e0, terms, status), w;
    double spread = 0;
    /* the series only: pair and planar-self are closed forms whose models
       hold (tests/double.sh), and E_4's directed-rounding spread is wide */
    if (*status == CAPMOB_OK && J->quantity != CAPMOB_PAIR && J->quantity != CAPMOB_PLANAR_SELF)
    {
        int dir;
        for (dir = 0; dir < 2; dir++)
        {
            fesetround(dir ? FE_DOWNWARD : FE_UPWARD);
            w = _d_job(J, &e1, &t1, &s1);
            fesetround(mode);
            if (s1 != CAPMOB_OK || !isfinite(creal(w)) || !isfinite(cimag(w)))
                spread = INFINITY;
            else
                spread = fmax(spread, cabs(w - v));
        }
        e0 = fmax(e0, SPREAD_SAFETY * spread);
    }
    if (err != NULL)
        *err = e0;
    return v;
}

double complex
_capmob_d_eval_c(int quantity, const capmob_point_t p, double *err, long *terms, int *status)
{
    d_job_t J;
    long t;
    int st;
    double complex v;
    memset(&J, 0, sizeof(J));
    J.quantity = quantity;
    J.p = p;
    v = _d_honest(&J, err, &t, &st);
    if (terms != NULL)
        *terms = t;
    if (status != NULL)
        *status = st;
    return v;
}

/* the self series from doubles; its status */
static int
_d_self(double complex *r, double *e, long *nt, double b, double h, double C, double complex alpha,
        double complex alphaB)
{
    dpar_t P;
    memset(&P, 0, sizeof(P));
    P.b = b; P.h = h; P.C = C;
    P.x = 1 / (1 + h);
    P.y = P.x * P.x;
    P.u = h * (2 + h) * P.y;                  /* 1 - x^2 without cancellation */
    P.alpha = alpha;
    P.alphaB = alphaB;
    P.shear = alpha != 0;
    P.bend = alphaB != 0;
    *r = 0;
    *e = 0;
    *nt = 0;
    if (!P.shear && !P.bend)
        return CAPMOB_OK;
    return _series(r, e, nt, CAPMOB_SELF, &P, 100000000);
}

double complex
_capmob_d_self_c(double b, double h, double C, double complex alpha, double complex alphaB)
{
    double complex r;
    double e;
    long nt;
    _d_self(&r, &e, &nt, b, h, C, alpha, alphaB);
    return r;
}

int
capmob_d_eval(capmob_d_result_t *res, int quantity, const capmob_point_t p)
{
    double complex v = _capmob_d_eval_c(quantity, p, &res->err, &res->terms, &res->status);
    res->re = creal(v);
    res->im = cimag(v);
    return res->status;
}

int
capmob_d_self(capmob_d_result_t *res, double b, double h, double C, double alpha_re, double alpha_im,
              double alphaB_re, double alphaB_im)
{
    double complex v;
    d_job_t J;
    memset(&J, 0, sizeof(J));
    J.quantity = CAPMOB_SELF;
    J.b = b; J.h = h; J.C = C;
    J.alpha = alpha_re + I * alpha_im;
    J.alphaB = alphaB_re + I * alphaB_im;
    v = _d_honest(&J, &res->err, &res->terms, &res->status);
    res->re = creal(v);
    res->im = cimag(v);
    return res->status;
}
