/* The paper's closed forms (see paper.h), transcribed from the equations
   A_n_Shearing, B_n_Shearing, A_n_Bending, B_n_Bending, A_n_hardSphere,
   B_n_hardSphere, the alphaB -> inf limits and hardSphere. */
#include "paper.h"

/* c0 + c1 n + ... for acb coefficients */
static void
_horner(acb_t r, const acb_struct *c, slong len, slong n, slong prec)
{
    slong i;
    acb_zero(r);
    for (i = len - 1; i >= 0; i--)
    {
        acb_mul_si(r, r, n, prec);
        acb_add(r, r, c + i, prec);
    }
}

/* r = p*alpha^2 + q*alpha + s with p, q, s = (a + b C) */
static void
_coef(acb_t r, const acb_t al, const arb_t C, slong p0, slong p1, slong q0, slong q1,
      slong s0, slong s1, slong prec)
{
    arb_t t;
    acb_t u;
    arb_init(t); acb_init(u);
    acb_zero(r);
    arb_mul_si(t, C, p1, prec); arb_add_si(t, t, p0, prec);
    acb_sqr(u, al, prec); acb_mul_arb(u, u, t, prec); acb_add(r, r, u, prec);
    arb_mul_si(t, C, q1, prec); arb_add_si(t, t, q0, prec);
    acb_mul_arb(u, al, t, prec); acb_add(r, r, u, prec);
    arb_mul_si(t, C, s1, prec); arb_add_si(t, t, s0, prec);
    acb_add_arb(r, r, t, prec);
    arb_clear(t); acb_clear(u);
}

static void
_xpow(arb_t r, const arb_t x, slong k, slong prec)
{
    arb_pow_ui(r, x, k, prec);
}

void
paper_A_shear(acb_t A, slong n, const acb_t al, const arb_t C, const arb_t x, slong prec)
{
    acb_struct K[6], K1[5], K3[5];
    acb_t k, k1, k3;
    arb_t xa, xb;
    slong i;
    for (i = 0; i < 6; i++) acb_init(K + i);
    for (i = 0; i < 5; i++) { acb_init(K1 + i); acb_init(K3 + i); }
    acb_init(k); acb_init(k1); acb_init(k3); arb_init(xa); arb_init(xb);

    /* K: coefficients of n^0..n^5 as (alpha^2, alpha, 1) parts in (a + bC) */
    _coef(K + 5, al, C, 0, 0, 8, 8, 0, 0, prec);
    _coef(K + 4, al, C, 2, 4, 60, 60, 32, 0, prec);
    _coef(K + 3, al, C, 12, 24, 172, 172, 192, 0, prec);
    _coef(K + 2, al, C, 22, 44, 234, 234, 400, 0, prec);
    _coef(K + 1, al, C, 12, 24, 138, 150, 336, 0, prec);
    _coef(K + 0, al, C, 0, 0, 18, 36, 90, 0, prec);
    _coef(K1 + 4, al, C, 0, 0, 0, 0, 4, 4, prec);
    _coef(K1 + 3, al, C, 0, 0, 2, 4, 28, 20, prec);
    _coef(K1 + 2, al, C, 0, 0, 11, 22, 75, 31, prec);
    _coef(K1 + 1, al, C, 0, 0, 18, 36, 93, 15, prec);
    _coef(K1 + 0, al, C, 0, 0, 9, 18, 45, 0, prec);
    _coef(K3 + 4, al, C, 0, 0, 0, 0, 4, 4, prec);
    _coef(K3 + 3, al, C, 0, 0, 2, 4, 28, 20, prec);
    _coef(K3 + 2, al, C, 0, 0, 9, 18, 71, 35, prec);
    _coef(K3 + 1, al, C, 0, 0, 10, 20, 71, 25, prec);
    _coef(K3 + 0, al, C, 0, 0, 3, 6, 21, 6, prec);
    _horner(k, K, 6, n, prec);
    _horner(k1, K1, 5, n, prec);
    _horner(k3, K3, 5, n, prec);
    _xpow(xa, x, n + 3, prec);
    _xpow(xb, x, n + 1, prec);
    acb_mul_arb(k3, k3, xa, prec);
    acb_mul_arb(k1, k1, xb, prec);
    acb_sub(A, k3, k1, prec);
    acb_mul(A, A, al, prec);
    acb_mul_si(A, A, n * (n + 2), prec);
    acb_div(A, A, k, prec);

    for (i = 0; i < 6; i++) acb_clear(K + i);
    for (i = 0; i < 5; i++) { acb_clear(K1 + i); acb_clear(K3 + i); }
    acb_clear(k); acb_clear(k1); acb_clear(k3); arb_clear(xa); arb_clear(xb);
}

void
paper_B_shear(acb_t B, slong n, const acb_t al, const arb_t C, const arb_t x, slong prec)
{
    acb_struct G[4], Gp[4], G1[4], G3[4];
    acb_t g, gp, g1, g3, An, An2, t;
    arb_t xa;
    slong i;
    for (i = 0; i < 4; i++) { acb_init(G + i); acb_init(Gp + i); acb_init(G1 + i); acb_init(G3 + i); }
    acb_init(g); acb_init(gp); acb_init(g1); acb_init(g3); acb_init(An); acb_init(An2);
    acb_init(t); arb_init(xa);

    _coef(G + 3, al, C, 0, 0, 1, 1, 0, 0, prec);
    _coef(G + 2, al, C, 0, 0, 5, 6, 4, 0, prec);
    _coef(G + 1, al, C, 0, 0, 7, 11, 16, 0, prec);
    _coef(G + 0, al, C, 0, 0, 3, 6, 15, 0, prec);
    _coef(Gp + 3, al, C, 0, 0, 1, 1, 0, 0, prec);
    _coef(Gp + 2, al, C, 0, 0, 3, 4, 4, 0, prec);
    _coef(Gp + 1, al, C, 0, 0, 1, 5, 8, 0, prec);
    _coef(Gp + 0, al, C, 0, 0, 1, 2, 3, 0, prec);
    _coef(G1 + 3, al, C, 0, 0, 0, 0, 1, 1, prec);
    _coef(G1 + 2, al, C, 0, 0, 0, 0, 4, 3, prec);
    _coef(G1 + 1, al, C, 0, 0, 0, 0, 4, 2, prec);
    _coef(G1 + 0, al, C, 0, 0, 0, 0, 0, 0, prec);
    _coef(G3 + 3, al, C, 0, 0, 0, 0, 1, 1, prec);
    _coef(G3 + 2, al, C, 0, 0, 0, 0, 6, 5, prec);
    _coef(G3 + 1, al, C, 0, 0, 0, 0, 10, 8, prec);
    _coef(G3 + 0, al, C, 0, 0, 0, 0, 2, 4, prec);
    _horner(g, G, 4, n, prec);
    _horner(gp, Gp, 4, n, prec);
    _horner(g1, G1, 4, n, prec);
    _horner(g3, G3, 4, n, prec);
    paper_A_shear(An, n, al, C, x, prec);
    paper_A_shear(An2, n + 2, al, C, x, prec);

    /* G' A_n/(2n+1) + alpha G3/(2n+5) x^{n+3} - alpha G1/(2n+1) x^{n+1} */
    acb_mul(t, gp, An, prec);
    acb_div_si(t, t, 2 * n + 1, prec);
    _xpow(xa, x, n + 3, prec);
    acb_mul(g3, g3, al, prec);
    acb_mul_arb(g3, g3, xa, prec);
    acb_div_si(g3, g3, 2 * n + 5, prec);
    acb_add(t, t, g3, prec);
    _xpow(xa, x, n + 1, prec);
    acb_mul(g1, g1, al, prec);
    acb_mul_arb(g1, g1, xa, prec);
    acb_div_si(g1, g1, 2 * n + 1, prec);
    acb_sub(t, t, g1, prec);
    acb_mul_2exp_si(g, g, 1);
    acb_div(t, t, g, prec);
    acb_div_si(An2, An2, 4 * n + 10, prec);
    acb_sub(B, t, An2, prec);

    for (i = 0; i < 4; i++) { acb_clear(G + i); acb_clear(Gp + i); acb_clear(G1 + i); acb_clear(G3 + i); }
    acb_clear(g); acb_clear(gp); acb_clear(g1); acb_clear(g3); acb_clear(An); acb_clear(An2);
    acb_clear(t); arb_clear(xa);
}

/* W and S of the bending closed forms */
static void
_bend_W(acb_t W, slong n, const acb_t ab, slong prec)
{
    acb_struct c[7];
    slong i;
    static const slong a[7] = { 0, 12, 94, 168, 118, 36, 4 };
    static const slong z[7] = { 30, 92, 72, 16, 0, 0, 0 };
    for (i = 0; i < 7; i++)
    {
        acb_init(c + i);
        acb_mul_si(c + i, ab, a[i], prec);
        acb_add_si(c + i, c + i, z[i], prec);
    }
    _horner(W, c, 7, n, prec);
    for (i = 0; i < 7; i++) acb_clear(c + i);
}

void
paper_A_bend(acb_t A, slong n, const acb_t ab, const arb_t x, slong prec)
{
    acb_t W;
    arb_t xa, xb;
    acb_init(W); arb_init(xa); arb_init(xb);
    _bend_W(W, n, ab, prec);
    _xpow(xa, x, n + 3, prec);
    _xpow(xb, x, n + 1, prec);
    arb_mul_si(xa, xa, 2 * n + 1, prec);
    arb_submul_si(xa, xb, 2 * n + 5, prec);
    acb_mul_arb(A, ab, xa, prec);
    acb_mul_si(A, A, n, prec);
    acb_mul_si(A, A, n, prec);
    acb_mul_si(A, A, n + 1, prec);
    acb_mul_si(A, A, n + 3, prec);
    acb_mul_si(A, A, n + 2, prec);
    acb_mul_si(A, A, n + 2, prec);
    acb_div(A, A, W, prec);
    acb_clear(W); arb_clear(xa); arb_clear(xb);
}

void
paper_B_bend(acb_t B, slong n, const acb_t ab, const arb_t x, slong prec)
{
    acb_struct c[5];
    acb_t S, Sp, An, An2, t;
    arb_t xa, xb;
    slong i;
    static const slong a[5] = { 0, 6, 11, 6, 1 };
    static const slong z[5] = { 15, 16, 4, 0, 0 };
    for (i = 0; i < 5; i++)
    {
        acb_init(c + i);
        acb_mul_si(c + i, ab, a[i], prec);
        acb_add_si(c + i, c + i, z[i], prec);
    }
    acb_init(S); acb_init(Sp); acb_init(An); acb_init(An2); acb_init(t);
    arb_init(xa); arb_init(xb);
    _horner(Sp, c, 5, n, prec);                 /* S/2 */
    acb_mul_2exp_si(S, Sp, 1);
    acb_sub_si(Sp, Sp, 8 * n + 12, prec);       /* S' = S/2 - 8n - 12 */
    paper_A_bend(An, n, ab, x, prec);
    paper_A_bend(An2, n + 2, ab, x, prec);
    acb_mul(t, Sp, An, prec);
    acb_div_si(t, t, 2 * n + 1, prec);
    _xpow(xa, x, n + 1, prec);
    arb_div_si(xa, xa, 2 * n + 1, prec);
    _xpow(xb, x, n + 3, prec);
    arb_div_si(xb, xb, 2 * n + 5, prec);
    arb_sub(xa, xa, xb, prec);
    arb_mul_si(xa, xa, n, prec);
    arb_mul_si(xa, xa, n + 1, prec);
    arb_mul_si(xa, xa, n + 2, prec);
    arb_mul_si(xa, xa, n + 3, prec);
    acb_addmul_arb(t, ab, xa, prec);
    acb_div(t, t, S, prec);
    acb_div_si(An2, An2, 4 * n + 10, prec);
    acb_sub(B, t, An2, prec);
    for (i = 0; i < 5; i++) acb_clear(c + i);
    acb_clear(S); acb_clear(Sp); acb_clear(An); acb_clear(An2); acb_clear(t);
    arb_clear(xa); arb_clear(xb);
}

void
paper_A_hard(arb_t A, slong n, const arb_t x, slong prec)
{
    arb_t a, b;
    arb_init(a); arb_init(b);
    _xpow(a, x, n + 1, prec);
    _xpow(b, x, n + 3, prec);
    arb_mul_si(a, a, -(2 * n + 3), prec);
    arb_addmul_si(a, b, 2 * n + 1, prec);
    arb_mul_2exp_si(A, a, -1);
    arb_clear(a); arb_clear(b);
}

void
paper_B_hard(arb_t B, slong n, const arb_t x, slong prec)
{
    arb_t t, u;
    arb_init(t); arb_init(u);
    arb_sqr(t, x, prec);
    arb_sub_ui(t, t, 1, prec);
    arb_sqr(t, t, prec);                        /* (x^2 - 1)^2 = (1 - R^2)^2 x^4 */
    _xpow(u, x, n + 1, prec);
    arb_mul(t, t, u, prec);
    arb_mul_2exp_si(B, t, -2);
    arb_neg(B, B);
    arb_clear(t); arb_clear(u);
}

void
paper_A_bendinf(arb_t A, slong n, const arb_t x, slong prec)
{
    arb_t a, b;
    arb_init(a); arb_init(b);
    _xpow(a, x, n + 3, prec);
    _xpow(b, x, n + 1, prec);
    arb_mul_si(a, a, 2 * n + 1, prec);
    arb_submul_si(a, b, 2 * n + 5, prec);
    arb_mul_si(a, a, n * (n + 2), prec);
    arb_div_si(A, a, 2 * (2 * n * n + 6 * n + 1), prec);
    arb_clear(a); arb_clear(b);
}

void
paper_B_bendinf(arb_t B, slong n, const arb_t x, slong prec)
{
    arb_t s, t, y;
    slong d1 = 2 * n * n + 6 * n + 1, d2 = 2 * n * n + 14 * n + 21;
    arb_init(s); arb_init(t); arb_init(y);
    arb_sqr(y, x, prec);
    arb_set_si(s, -(n * n + 2 * n - 2));
    arb_div_si(s, s, d1, prec);
    arb_sqr(t, y, prec);
    arb_mul_si(t, t, (n + 2) * (n + 4), prec);
    arb_div_si(t, t, d2, prec);
    arb_sub(s, s, t, prec);
    {
        arb_t q;                                /* 2n^4 + 18n^3 + 49n^2 + 42n + 3 */
        arb_init(q);
        arb_set_si(q, 2);
        arb_mul_si(q, q, n, prec); arb_add_si(q, q, 18, prec);
        arb_mul_si(q, q, n, prec); arb_add_si(q, q, 49, prec);
        arb_mul_si(q, q, n, prec); arb_add_si(q, q, 42, prec);
        arb_mul_si(q, q, n, prec); arb_add_si(q, q, 3, prec);
        arb_mul_2exp_si(q, q, 1);
        arb_mul(t, y, q, prec);
        arb_clear(q);
    }
    arb_div_si(t, t, d1, prec);
    arb_div_si(t, t, d2, prec);
    arb_add(s, s, t, prec);
    _xpow(t, x, n + 1, prec);
    arb_mul(s, s, t, prec);
    arb_mul_2exp_si(B, s, -2);
    arb_clear(s); arb_clear(t); arb_clear(y);
}

void
paper_hard_sphere(arb_t r, const arb_t b, const arb_t x, slong prec)
{
    arb_t y, t, u;
    arb_init(y); arb_init(t); arb_init(u);
    arb_sqr(y, x, prec);
    arb_sqr(t, y, prec);
    arb_submul_si(t, y, 7, prec);
    arb_add_ui(t, t, 15, prec);                 /* 15 - 7x^2 + x^4 */
    arb_pow_ui(u, x, 3, prec);
    arb_mul(t, t, u, prec);
    arb_sub_ui(u, y, 1, prec);
    arb_mul_2exp_si(u, u, 2);                   /* -4(1 - x^2) */
    arb_div(t, t, u, prec);
    arb_mul(t, t, b, prec);
    arb_mul(r, t, x, prec);                     /* b/R = b x */
    arb_clear(y); arb_clear(t); arb_clear(u);
}
