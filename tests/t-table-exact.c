/* The generated tables (src/series/tables.c) are proved equal to the per-mode
   solve, exactly, as rational functions: not sampled in floating point.

   For each table F = NUM/DEN and the quantity's F_solve = Ns/Ds from the two
   traction equations (solved here by Cramer's rule over Q, written from
   the two traction equations (docs/self-mobility.md) and independent of src/: the equations unpaired, as
   the MPFR engine takes them), the polynomial
       P(n, alpha, alphaB, C, x) = NUM Ds - DEN Ns
   must vanish identically.  At each point of a grid in (alpha, alphaB, C, x)
   P is formed exactly as a polynomial in n (fmpq_poly) and must be the zero
   polynomial.  The grid has more values of each variable than P's degree in
   it, so P = 0 on the grid implies P = 0 (a polynomial of degree < k in a
   variable that vanishes at k values of it, for each grid value of the other
   variables, is zero: induction on the number of variables).  Degrees
   (docs/soundness.md): every row entry has degree <= 1 in each of alpha,
   alphaB, C and x^2, so Ns, Ds (at most products of two entries, times
   polynomials in n and one more x^2) have degree <= 2 in alpha, alphaB, C and
   <= 4 in x; deg_v P <= max(deg_v NUM, deg_v DEN) + 2 (+ 4 for x).

   The same for the limits alpha = inf and alphaB = inf, where the tail bound
   keeps the monomials of DEN's top degree in that parameter (so NUM's degree
   must not exceed DEN's: checked), against the limit systems the Arb code
   solves; and for the double engine's _u tables (u = 1 - x^2) against the
   x tables. */
#include "testlib.h"
#include "series/series.h"
#include "flint/fmpq_poly.h"

enum { Q_SELF, Q_UR, Q_UTHETA };
enum { LIM_NONE = 0, LIM_ALPHA = 1, LIM_ALPHAB = 2 };

typedef struct
{
    fmpq_poly_struct e[4];      /* coefficients of (u, v, x^n, x^{n+2}) = (A_{n-1}, E_n, ...) */
}
row_t;

static void row_init(row_t *r) { int k; for (k = 0; k < 4; k++) fmpq_poly_init(r->e + k); }
static void row_clear(row_t *r) { int k; for (k = 0; k < 4; k++) fmpq_poly_clear(r->e + k); }

/* the polynomial c0 + c1 n */
static void
_lin(fmpq_poly_t p, slong c0, slong c1)
{
    fmpq_poly_zero(p);
    fmpq_poly_set_coeff_si(p, 0, c0);
    fmpq_poly_set_coeff_si(p, 1, c1);
}

/* r = a X + b Y (a, b polynomials in n) */
static void
_row_lin2(row_t *r, const fmpq_poly_t a, const row_t *X, const fmpq_poly_t b, const row_t *Y)
{
    fmpq_poly_t t;
    int k;
    fmpq_poly_init(t);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_mul(t, b, Y->e + k);
        fmpq_poly_mul(r->e + k, a, X->e + k);
        fmpq_poly_add(r->e + k, r->e + k, t);
    }
    fmpq_poly_clear(t);
}

/* r += c X, c a rational */
static void
_row_addmul(row_t *r, const fmpq_t c, const row_t *X)
{
    fmpq_poly_t t;
    int k;
    fmpq_poly_init(t);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_scalar_mul_fmpq(t, X->e + k, c);
        fmpq_poly_add(r->e + k, r->e + k, t);
    }
    fmpq_poly_clear(t);
}

/* The two rows of mode n (all scaled by d = (2n-1)(2n+3)) at the given
   alpha, alphaB, C, in the limit lim:
     X = v - u/(2n-1) - x^n/(2n-1) + x^{n+2}/(2n+3)
     Y = (n-2)/(2n-1) u - n v - (n+1)/(2n-1) x^n + (n+3)/(2n+3) x^{n+2}
     Z = -n/(2n-1) u + (n+2) v + (n-1)/(2n-1) x^n - (n+1)/(2n+3) x^{n+2}
     Eq1 = (2n+1)((2n+3) v - u) + alpha S1 + alphaB B1,
     Eq2 = (2n+1)(n+3) u - (2n+1)(n+1)(2n+3) v + alpha S2 + alphaB B2,
     S1 = (1+2C) nu X + (1-(1+C) nu) Y, S2 = -(1+2C) nu Z,
     B1 = nu (nu-2) X, B2 = -(n-1)(n+2) nu^2 X.
   alpha = inf: the rows are S1, S2 (their alpha coefficients); alphaB = inf:
   B2 = -nu B1, so the rows are nu Eq1 + Eq2 (free of alphaB) and B1. */
static void
_rows(row_t *r1, row_t *r2, const fmpq_t a, const fmpq_t b, const fmpq_t C, int lim)
{
    row_t X, Y, Z, L1, L2, S1, S2, B1, B2;
    fmpq_poly_t m1, p1, p3, nu, d, t, u, w;
    fmpq_t q;
    int k;

    row_init(&X); row_init(&Y); row_init(&Z); row_init(&L1); row_init(&L2);
    row_init(&S1); row_init(&S2); row_init(&B1); row_init(&B2);
    fmpq_poly_init(m1); fmpq_poly_init(p1); fmpq_poly_init(p3); fmpq_poly_init(nu);
    fmpq_poly_init(d); fmpq_poly_init(t); fmpq_poly_init(u); fmpq_poly_init(w);
    fmpq_init(q);

    _lin(m1, -1, 2); _lin(p1, 1, 2); _lin(p3, 3, 2);
    _lin(t, 0, 1); _lin(u, 1, 1); fmpq_poly_mul(nu, t, u);          /* n(n+1) */
    fmpq_poly_mul(d, m1, p3);

    /* d X, d Y, d Z */
    fmpq_poly_neg(X.e + 0, p3); fmpq_poly_set(X.e + 1, d);
    fmpq_poly_neg(X.e + 2, p3); fmpq_poly_set(X.e + 3, m1);
    _lin(t, -2, 1); fmpq_poly_mul(Y.e + 0, t, p3);
    _lin(t, 0, -1); fmpq_poly_mul(Y.e + 1, t, d);
    _lin(t, -1, -1); fmpq_poly_mul(Y.e + 2, t, p3);
    _lin(t, 3, 1); fmpq_poly_mul(Y.e + 3, t, m1);
    _lin(t, 0, -1); fmpq_poly_mul(Z.e + 0, t, p3);
    _lin(t, 2, 1); fmpq_poly_mul(Z.e + 1, t, d);
    _lin(t, -1, 1); fmpq_poly_mul(Z.e + 2, t, p3);
    _lin(t, -1, -1); fmpq_poly_mul(Z.e + 3, t, m1);

    /* d L1 = d (2n+1) (-1, 2n+3, 0, 0), d L2 = d (2n+1) (n+3, -(n+1)(2n+3), 0, 0) */
    fmpq_poly_mul(w, d, p1);
    fmpq_poly_neg(L1.e + 0, w);
    fmpq_poly_mul(L1.e + 1, w, p3);
    _lin(t, 3, 1); fmpq_poly_mul(L2.e + 0, w, t);
    _lin(t, -1, -1); fmpq_poly_mul(t, t, p3); fmpq_poly_mul(L2.e + 1, w, t);

    /* S1 = (1+2C) nu X + (1-(1+C) nu) Y, S2 = -(1+2C) nu Z */
    fmpq_mul_2exp(q, C, 1); fmpq_add_si(q, q, 1);
    fmpq_poly_scalar_mul_fmpq(t, nu, q);                            /* (1+2C) nu */
    fmpq_add_si(q, C, 1);
    fmpq_poly_scalar_mul_fmpq(u, nu, q);
    fmpq_poly_neg(u, u);
    fmpq_poly_add_si(u, u, 1);                                      /* 1 - (1+C) nu */
    _row_lin2(&S1, t, &X, u, &Y);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_mul(S2.e + k, t, Z.e + k);
        fmpq_poly_neg(S2.e + k, S2.e + k);
    }
    /* B1 = nu (nu - 2) X, B2 = -(n-1)(n+2) nu^2 X */
    fmpq_poly_sub_si(t, nu, 2);
    fmpq_poly_mul(t, t, nu);
    _lin(u, -1, 1); _lin(w, 2, 1); fmpq_poly_mul(u, u, w);
    fmpq_poly_mul(u, u, nu); fmpq_poly_mul(u, u, nu); fmpq_poly_neg(u, u);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_mul(B1.e + k, t, X.e + k);
        fmpq_poly_mul(B2.e + k, u, X.e + k);
    }

    if (lim & LIM_ALPHA)
    {
        for (k = 0; k < 4; k++)
        {
            fmpq_poly_set(r1->e + k, S1.e + k);
            fmpq_poly_set(r2->e + k, S2.e + k);
        }
    }
    else
    {
        for (k = 0; k < 4; k++)
        {
            fmpq_poly_set(r1->e + k, L1.e + k);
            fmpq_poly_set(r2->e + k, L2.e + k);
        }
        _row_addmul(r1, a, &S1);
        _row_addmul(r2, a, &S2);
        if (lim & LIM_ALPHAB)
        {
            /* r1 = nu Eq1 + Eq2 without alphaB, r2 = B1 */
            for (k = 0; k < 4; k++)
            {
                fmpq_poly_mul(t, nu, r1->e + k);
                fmpq_poly_add(r1->e + k, t, r2->e + k);
                fmpq_poly_set(r2->e + k, B1.e + k);
            }
        }
        else
        {
            _row_addmul(r1, b, &B1);
            _row_addmul(r2, b, &B2);
        }
    }

    row_clear(&X); row_clear(&Y); row_clear(&Z); row_clear(&L1); row_clear(&L2);
    row_clear(&S1); row_clear(&S2); row_clear(&B1); row_clear(&B2);
    fmpq_poly_clear(m1); fmpq_poly_clear(p1); fmpq_poly_clear(p3); fmpq_poly_clear(nu);
    fmpq_poly_clear(d); fmpq_poly_clear(t); fmpq_poly_clear(u); fmpq_poly_clear(w);
    fmpq_clear(q);
}

/* Ns, Ds of the quantity's F = term / x^{jn}, with x^n -> 1, x^{n+2} -> y:
   A = An/det, E = En/det by Cramer,
   self:   F = nu (A/(2n-1) - y E)           Ns = nu (An - (2n-1) y En),  Ds = (2n-1) det
   ur:     F = nu/2 a_n + n b_n,  utheta: F = (n+3)/2 a_n + b_n, with
           a_n = A - (2n+1) E + 2y/(2n+3),
           b_n = -(n+1)(2n+1)/(2(2n-1)) A + (n+1)(2n+3)/2 E - (n+1)/(2n-1);
           Ds = 2 (2n-1)(2n+3) det,  a_n Ds = 2 aD, b_n Ds = bD below. */
static void
_solve(fmpq_poly_t Ns, fmpq_poly_t Ds, int quantity, const row_t *r1, const row_t *r2, const fmpq_t y)
{
    fmpq_poly_t c1, c2, det, An, En, t, u, m1, p3, aD, bD;
    fmpq_poly_init(c1); fmpq_poly_init(c2); fmpq_poly_init(det); fmpq_poly_init(An);
    fmpq_poly_init(En); fmpq_poly_init(t); fmpq_poly_init(u); fmpq_poly_init(m1);
    fmpq_poly_init(p3); fmpq_poly_init(aD); fmpq_poly_init(bD);

    /* the x^n, x^{n+2} columns to the right-hand side */
    fmpq_poly_scalar_mul_fmpq(c1, r1->e + 3, y);
    fmpq_poly_add(c1, c1, r1->e + 2);
    fmpq_poly_neg(c1, c1);
    fmpq_poly_scalar_mul_fmpq(c2, r2->e + 3, y);
    fmpq_poly_add(c2, c2, r2->e + 2);
    fmpq_poly_neg(c2, c2);
    fmpq_poly_mul(det, r1->e + 0, r2->e + 1);
    fmpq_poly_mul(t, r1->e + 1, r2->e + 0);
    fmpq_poly_sub(det, det, t);
    fmpq_poly_mul(An, c1, r2->e + 1);
    fmpq_poly_mul(t, r1->e + 1, c2);
    fmpq_poly_sub(An, An, t);
    fmpq_poly_mul(En, r1->e + 0, c2);
    fmpq_poly_mul(t, c1, r2->e + 0);
    fmpq_poly_sub(En, En, t);

    _lin(m1, -1, 2); _lin(p3, 3, 2);
    if (quantity == Q_SELF)
    {
        fmpq_poly_mul(t, m1, En);
        fmpq_poly_scalar_mul_fmpq(t, t, y);
        fmpq_poly_sub(t, An, t);
        _lin(u, 0, 1); fmpq_poly_mul(Ns, t, u);
        _lin(u, 1, 1); fmpq_poly_mul(Ns, Ns, u);
        fmpq_poly_mul(Ds, m1, det);
    }
    else
    {
        /* aD = (2n-1)(2n+3) (An - (2n+1) En) + 2 (2n-1) y det  (= a_n Ds / 2) */
        _lin(u, 1, 2); fmpq_poly_mul(t, u, En); fmpq_poly_sub(t, An, t);
        fmpq_poly_mul(t, t, m1); fmpq_poly_mul(aD, t, p3);
        fmpq_poly_mul(t, m1, det); fmpq_poly_scalar_mul_fmpq(t, t, y);
        fmpq_poly_scalar_mul_si(t, t, 2);
        fmpq_poly_add(aD, aD, t);
        /* bD = -(n+1)(2n+1)(2n+3) An + (n+1)(2n+3)^2 (2n-1) En - 2 (n+1)(2n+3) det */
        _lin(u, 1, 1); fmpq_poly_mul(u, u, p3);                      /* (n+1)(2n+3) */
        _lin(t, 1, 2); fmpq_poly_mul(t, t, An); fmpq_poly_neg(bD, t);
        fmpq_poly_mul(t, p3, m1); fmpq_poly_mul(t, t, En); fmpq_poly_add(bD, bD, t);
        fmpq_poly_scalar_mul_si(t, det, 2); fmpq_poly_sub(bD, bD, t);
        fmpq_poly_mul(bD, bD, u);
        if (quantity == Q_UR)
        {
            /* F Ds = nu aD + n bD */
            _lin(t, 0, 1); _lin(u, 1, 1); fmpq_poly_mul(t, t, u);
            fmpq_poly_mul(Ns, t, aD);
            _lin(t, 0, 1); fmpq_poly_mul(t, t, bD);
            fmpq_poly_add(Ns, Ns, t);
        }
        else
        {
            /* F Ds = (n+3) aD + bD */
            _lin(t, 3, 1);
            fmpq_poly_mul(Ns, t, aD);
            fmpq_poly_add(Ns, Ns, bD);
        }
        fmpq_poly_mul(Ds, m1, p3);
        fmpq_poly_mul(Ds, Ds, det);
        fmpq_poly_scalar_mul_si(Ds, Ds, 2);
    }
    fmpq_poly_clear(c1); fmpq_poly_clear(c2); fmpq_poly_clear(det); fmpq_poly_clear(An);
    fmpq_poly_clear(En); fmpq_poly_clear(t); fmpq_poly_clear(u); fmpq_poly_clear(m1);
    fmpq_poly_clear(p3); fmpq_poly_clear(aD); fmpq_poly_clear(bD);
}

/* a table's NUM or DEN as a polynomial in n at (alpha, alphaB, C, var); in a
   limit, the monomials of the top degree top_a (top_b) in that parameter,
   with the parameter's power set to 1 */
static void
_table_at(fmpq_poly_t P, const capmob_monomial_t *m, slong len, const fmpq_t a, const fmpq_t b,
          const fmpq_t C, const fmpq_t var, int lim, int top_a, int top_b)
{
    fmpq_t c, t;
    slong i;
    fmpq_init(c); fmpq_init(t);
    fmpq_poly_zero(P);
    for (i = 0; i < len; i++)
    {
        if (((lim & LIM_ALPHA) && m[i].alpha != top_a) || ((lim & LIM_ALPHAB) && m[i].alphaB != top_b))
            continue;
        fmpq_set_si(c, m[i].coef, 1);
        if (!(lim & LIM_ALPHA))
        {
            fmpq_pow_si(t, a, m[i].alpha);
            fmpq_mul(c, c, t);
        }
        if (!(lim & LIM_ALPHAB))
        {
            fmpq_pow_si(t, b, m[i].alphaB);
            fmpq_mul(c, c, t);
        }
        fmpq_pow_si(t, C, m[i].C); fmpq_mul(c, c, t);
        fmpq_pow_si(t, var, m[i].x); fmpq_mul(c, c, t);
        fmpq_poly_get_coeff_fmpq(t, P, m[i].n);
        fmpq_add(t, t, c);
        fmpq_poly_set_coeff_fmpq(P, m[i].n, t);
    }
    fmpq_clear(c); fmpq_clear(t);
}

static int
_max_field(const capmob_monomial_t *m, slong len, int field)
{
    slong i;
    int d = 0, v;
    for (i = 0; i < len; i++)
    {
        v = field == 0 ? m[i].alpha : field == 1 ? m[i].alphaB : field == 2 ? m[i].C : m[i].x;
        d = FLINT_MAX(d, v);
    }
    return d;
}

/* a table's largest power of alpha, alphaB, C or x (field 0..3) */
static int
_max_deg(const capmob_series_table_t *tab, int f)
{
    return FLINT_MAX(_max_field(tab->num, tab->num_len, f), _max_field(tab->den, tab->den_len, f));
}

/* grid sizes for (alpha, alphaB, C, x) against the solve: one more than the
   bound on deg_v P, max(deg_v NUM, deg_v DEN) + 2 (+ 4 for x) */
static void
_grid(int g[4], const capmob_series_table_t *tab)
{
    int f;
    for (f = 0; f < 4; f++)
        g[f] = _max_deg(tab, f) + (f == 3 ? 4 : 2) + 1;
}

static const char *qname[] = { "self", "ur", "utheta" };

/* grid point (i0, i1, i2, i3): distinct values of each variable (the lemma
   needs nothing else) */
static void
_grid_point(fmpq_t a, fmpq_t b, fmpq_t C, fmpq_t x, int i0, int i1, int i2, int i3)
{
    fmpq_set_si(a, 2 * i0 + 1, 3);
    fmpq_set_si(b, -(i1 + 1), 7);
    fmpq_set_si(C, i2, 2);
    fmpq_set_si(x, 1, i3 + 2);
}

/* the table of quantity q against the solve, in the limit lim, on the grid */
static void
_check_table(int q, const capmob_series_table_t *tab, int lim)
{
    int g[4], i0, i1, i2, i3, top_a, top_b, nonzero = 0, bad = 0;
    fmpq_t a, b, C, x, y;
    fmpq_poly_t NUM, DEN, Ns, Ds, P, t;
    row_t r1, r2;

    fmpq_init(a); fmpq_init(b); fmpq_init(C); fmpq_init(x); fmpq_init(y);
    fmpq_poly_init(NUM); fmpq_poly_init(DEN); fmpq_poly_init(Ns); fmpq_poly_init(Ds);
    fmpq_poly_init(P); fmpq_poly_init(t);
    row_init(&r1); row_init(&r2);
    top_a = _capmob_table_degree_alpha(tab->den, tab->den_len);
    top_b = _capmob_table_degree_alphaB(tab->den, tab->den_len);
    CHECK(_capmob_table_degree_alpha(tab->num, tab->num_len) <= top_a
          && _capmob_table_degree_alphaB(tab->num, tab->num_len) <= top_b,
          "%s: NUM's degree in alpha, alphaB exceeds DEN's (the limits would lose terms)", qname[q]);
    _grid(g, tab);
    for (i0 = 0; i0 < g[0]; i0++)
    for (i1 = 0; i1 < g[1]; i1++)
    for (i2 = 0; i2 < g[2]; i2++)
    for (i3 = 0; i3 < g[3]; i3++)
    {
        _grid_point(a, b, C, x, i0, i1, i2, i3);
        fmpq_mul(y, x, x);
        _rows(&r1, &r2, a, b, C, lim);
        _solve(Ns, Ds, q, &r1, &r2, y);
        _table_at(NUM, tab->num, tab->num_len, a, b, C, x, lim, top_a, top_b);
        _table_at(DEN, tab->den, tab->den_len, a, b, C, x, lim, top_a, top_b);
        fmpq_poly_mul(P, NUM, Ds);
        fmpq_poly_mul(t, DEN, Ns);
        fmpq_poly_sub(P, P, t);
        if (!fmpq_poly_is_zero(P) && bad++ == 0)
        {
            printf("  %s, limit %d: NUM Ds - DEN Ns = ", qname[q], lim);
            fmpq_poly_print_pretty(P, "n");
            printf("\n  at alpha = "); fmpq_print(a); printf(", alphaB = "); fmpq_print(b);
            printf(", C = "); fmpq_print(C); printf(", x = "); fmpq_print(x); printf("\n");
        }
        nonzero |= !fmpq_poly_is_zero(DEN) && !fmpq_poly_is_zero(Ds);
    }
    CHECK(bad == 0, "%s, limit %d: the table differs from the solve at %d of %d grid points",
          qname[q], lim, bad, g[0] * g[1] * g[2] * g[3]);
    CHECK(nonzero, "%s, limit %d: DEN or Ds vanishes on the whole grid (nothing was proved)", qname[q], lim);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(C); fmpq_clear(x); fmpq_clear(y);
    fmpq_poly_clear(NUM); fmpq_poly_clear(DEN); fmpq_poly_clear(Ns); fmpq_poly_clear(Ds);
    fmpq_poly_clear(P); fmpq_poly_clear(t);
    row_clear(&r1); row_clear(&r2);
}

/* the _u table against the x table: NUM_u(u) DEN(x) = DEN_u(u) NUM(x) with
   u = 1 - x^2 (the u tables are for finite parameters only) */
static void
_check_u_table(int q, const capmob_series_table_t *tab, const capmob_series_table_t *tu)
{
    int g[4], i0, i1, i2, i3, f, bad = 0;
    fmpq_t a, b, C, x, u;
    fmpq_poly_t N, D, Nu, Du, P, t;

    fmpq_init(a); fmpq_init(b); fmpq_init(C); fmpq_init(x); fmpq_init(u);
    fmpq_poly_init(N); fmpq_poly_init(D); fmpq_poly_init(Nu); fmpq_poly_init(Du);
    fmpq_poly_init(P); fmpq_poly_init(t);
    /* deg_v P <= deg_v(x table) + deg_v(u table), a power of u counting twice in x */
    for (f = 0; f < 4; f++)
        g[f] = _max_deg(tab, f) + (f == 3 ? 2 : 1) * _max_deg(tu, f) + 1;
    for (i0 = 0; i0 < g[0]; i0++)
    for (i1 = 0; i1 < g[1]; i1++)
    for (i2 = 0; i2 < g[2]; i2++)
    for (i3 = 0; i3 < g[3]; i3++)
    {
        _grid_point(a, b, C, x, i0, i1, i2, i3);
        fmpq_mul(u, x, x);
        fmpq_sub_si(u, u, 1);
        fmpq_neg(u, u);
        _table_at(N, tab->num, tab->num_len, a, b, C, x, 0, 0, 0);
        _table_at(D, tab->den, tab->den_len, a, b, C, x, 0, 0, 0);
        _table_at(Nu, tu->num, tu->num_len, a, b, C, u, 0, 0, 0);
        _table_at(Du, tu->den, tu->den_len, a, b, C, u, 0, 0, 0);
        fmpq_poly_mul(P, Nu, D);
        fmpq_poly_mul(t, Du, N);
        fmpq_poly_sub(P, P, t);
        bad += !fmpq_poly_is_zero(P);
    }
    CHECK(bad == 0, "%s: the u = 1 - x^2 table differs from the x table at %d grid points", qname[q], bad);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(C); fmpq_clear(x); fmpq_clear(u);
    fmpq_poly_clear(N); fmpq_poly_clear(D); fmpq_poly_clear(Nu); fmpq_poly_clear(Du);
    fmpq_poly_clear(P); fmpq_poly_clear(t);
}

int
main(void)
{
    const capmob_series_table_t *tab[3] = { &capmob_table_self, &capmob_table_ur, &capmob_table_utheta };
    const capmob_series_table_t *tu[3] = { &capmob_table_u_self, &capmob_table_u_ur, &capmob_table_u_utheta };
    int q, lim;
    for (q = 0; q < 3; q++)
    {
        /* both limits at once are refused as ambiguous (capmob_point_check):
           the tables' top form in both is 0/0 there */
        for (lim = 0; lim < 3; lim++)
            _check_table(q, tab[q], lim);
        _check_u_table(q, tab[q], tu[q]);
    }
    return test_finish();
}
