/* The mode polynomials of the time domain (time.h, docs/time-domain.md).

   The rows of docs/definitions.md (src/modes/mode_solve.c builds them as
   numbers) are built here as polynomials in n with exact rational
   coefficients.  A quantity linear in s is a pair (c0, c1) meaning c0 + c1 s.
   With alpha = a0/s and alphaB = c0/s, both rows multiplied by s:

     Row I'  = s LI + a0 SI                 (no bending: see mode_solve.c)
     Row II' = s L1 + a0 S1 + c0 B1

   columns (A_{n-1}, E_n | x^n, x^{n+2}).  With the sources' common x^n taken
   out, Cramer's rule gives A_{n-1} = x^n Anum/det, E_n = x^n Enum/det, and

     g_n = nu [A_{n-1} x^n/(2n-1) - E_n x^{n+2}]
         = x^{2n} nu [Anum - (2n-1) y Enum] / ((2n-1) det),   y = x^2,

   so P = nu [Anum - (2n-1) y Enum] (linear in s) and Q = (2n-1) det
   (quadratic in s). */

#include <string.h>
#include "time/time.h"

typedef fmpq_poly_struct poly_t[1];

/* a polynomial in n: c n + d with small integers */
static void
_lin(fmpq_poly_t r, slong c, slong d)
{
    fmpq_poly_zero(r);
    fmpq_poly_set_coeff_si(r, 1, c);
    fmpq_poly_set_coeff_si(r, 0, d);
}

/* r = a*u + b*v for 4-vectors of polynomials, a, b polynomials */
static void
_vec_lin2(fmpq_poly_struct *r, const fmpq_poly_t a, const fmpq_poly_struct *u,
          const fmpq_poly_t b, const fmpq_poly_struct *v)
{
    fmpq_poly_t t;
    int k;
    fmpq_poly_init(t);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_mul(t, b, v + k);
        fmpq_poly_mul(r + k, a, u + k);
        fmpq_poly_add(r + k, r + k, t);
    }
    fmpq_poly_clear(t);
}

/* The rows of mode n as polynomials (the numbers of mode_solve.c, all
   scaled by d = (2n-1)(2n+3)). */
typedef struct
{
    fmpq_poly_struct X[4], Y[4], Z[4], S1[4], SI[4], B1[4], L1[4], LI[4];
    fmpq_poly_t nu, m1;
}
rows_t;

#define ROWS_EACH(R, op) do { int k_; for (k_ = 0; k_ < 4; k_++) { \
    op((R)->X + k_); op((R)->Y + k_); op((R)->Z + k_); op((R)->S1 + k_); \
    op((R)->SI + k_); op((R)->B1 + k_); op((R)->L1 + k_); op((R)->LI + k_); } } while (0)

static void
_rows_build(rows_t *R, const fmpq_t C)
{
    fmpq_poly_t m1, p3, p1, t, u, cs, cy;
    fmpq_t q;
    int k;
    fmpq_poly_init(m1); fmpq_poly_init(p3); fmpq_poly_init(p1); fmpq_poly_init(t); fmpq_poly_init(u);
    fmpq_poly_init(cs); fmpq_poly_init(cy); fmpq_init(q);
    _lin(m1, 2, -1); _lin(p3, 2, 3); _lin(p1, 2, 1);
    fmpq_poly_set(R->m1, m1);
    _lin(t, 1, 0); _lin(u, 1, 1);
    fmpq_poly_mul(R->nu, t, u);                                /* nu = n(n+1) */
    /* X = (-(2n+3), (2n-1)(2n+3), -(2n+3), 2n-1) */
    fmpq_poly_neg(R->X + 0, p3);
    fmpq_poly_mul(R->X + 1, m1, p3);
    fmpq_poly_neg(R->X + 2, p3);
    fmpq_poly_set(R->X + 3, m1);
    /* Y = ((n-2)(2n+3), -n (2n-1)(2n+3), -(n+1)(2n+3), (n+3)(2n-1)) */
    _lin(t, 1, -2); fmpq_poly_mul(R->Y + 0, t, p3);
    _lin(t, -1, 0); fmpq_poly_mul(R->Y + 1, t, R->X + 1);
    _lin(t, -1, -1); fmpq_poly_mul(R->Y + 2, t, p3);
    _lin(t, 1, 3); fmpq_poly_mul(R->Y + 3, t, m1);
    /* Z = (-n(2n+3), (n+2)(2n-1)(2n+3), (n-1)(2n+3), -(n+1)(2n-1)) */
    _lin(t, -1, 0); fmpq_poly_mul(R->Z + 0, t, p3);
    _lin(t, 1, 2); fmpq_poly_mul(R->Z + 1, t, R->X + 1);
    _lin(t, 1, -1); fmpq_poly_mul(R->Z + 2, t, p3);
    _lin(t, -1, -1); fmpq_poly_mul(R->Z + 3, t, m1);
    /* cs = (1+2C) nu, cy = 1 - (1+C) nu; S1 = cs X + cy Y, SI = nu S1 - cs Z */
    fmpq_mul_2exp(q, C, 1);
    fmpq_add_si(q, q, 1);
    fmpq_poly_scalar_mul_fmpq(cs, R->nu, q);
    fmpq_add_si(q, C, 1);
    fmpq_poly_scalar_mul_fmpq(cy, R->nu, q);
    fmpq_poly_neg(cy, cy);
    fmpq_poly_add_si(cy, cy, 1);
    _vec_lin2(R->S1, cs, R->X, cy, R->Y);
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_mul(t, cs, R->Z + k);
        fmpq_poly_mul(R->SI + k, R->nu, R->S1 + k);
        fmpq_poly_sub(R->SI + k, R->SI + k, t);
    }
    /* B1 = nu (nu - 2) X */
    fmpq_poly_sub_si(t, R->nu, 2);
    fmpq_poly_mul(t, t, R->nu);
    for (k = 0; k < 4; k++)
        fmpq_poly_mul(R->B1 + k, t, R->X + k);
    /* L1 = (-(2n+1) X1, (2n+1)(2n+3) X1, 0, 0),
       LI = ((2n+1)(3 - n^2) X1, (2n+1)(2n+3)(n^2 - 1) X1, 0, 0) */
    fmpq_poly_mul(u, p1, R->X + 1);
    fmpq_poly_neg(R->L1 + 0, u);
    fmpq_poly_mul(R->L1 + 1, u, p3);
    fmpq_poly_zero(t);
    fmpq_poly_set_coeff_si(t, 2, -1);
    fmpq_poly_set_coeff_si(t, 0, 3);                           /* 3 - n^2 */
    fmpq_poly_mul(R->LI + 0, u, t);
    fmpq_poly_neg(t, t);
    fmpq_poly_add_si(t, t, 2);                                 /* n^2 - 1 */
    fmpq_poly_mul(R->LI + 1, R->L1 + 1, t);
    fmpq_poly_clear(m1); fmpq_poly_clear(p3); fmpq_poly_clear(p1); fmpq_poly_clear(t); fmpq_poly_clear(u);
    fmpq_poly_clear(cs); fmpq_poly_clear(cy); fmpq_clear(q);
}

/* a polynomial in s of degree <= 2 with coefficients in Q[n] */
typedef struct { fmpq_poly_t c[3]; } spoly_t;

static void
_sp_init(spoly_t *a)
{
    fmpq_poly_init(a->c[0]); fmpq_poly_init(a->c[1]); fmpq_poly_init(a->c[2]);
}

static void
_sp_clear(spoly_t *a)
{
    fmpq_poly_clear(a->c[0]); fmpq_poly_clear(a->c[1]); fmpq_poly_clear(a->c[2]);
}

/* r = a*b for a, b linear in s (r may not alias) */
static void
_sp_mul(spoly_t *r, const spoly_t *a, const spoly_t *b)
{
    fmpq_poly_t t;
    fmpq_poly_init(t);
    fmpq_poly_mul(r->c[0], a->c[0], b->c[0]);
    fmpq_poly_mul(r->c[1], a->c[0], b->c[1]);
    fmpq_poly_mul(t, a->c[1], b->c[0]);
    fmpq_poly_add(r->c[1], r->c[1], t);
    fmpq_poly_mul(r->c[2], a->c[1], b->c[1]);
    fmpq_poly_clear(t);
}

static void
_sp_sub(spoly_t *r, const spoly_t *a, const spoly_t *b)
{
    int j;
    for (j = 0; j < 3; j++)
        fmpq_poly_sub(r->c[j], a->c[j], b->c[j]);
}

/* r = s*L + a0*S + c0*B (S, B may be NULL): the entry of a row, linear in s */
static void
_entry(spoly_t *r, const fmpq_poly_t L, const fmpq_poly_t S, const fmpq_t a0,
       const fmpq_poly_t B, const fmpq_t c0)
{
    fmpq_poly_t t;
    fmpq_poly_init(t);
    fmpq_poly_set(r->c[1], L);
    fmpq_poly_zero(r->c[0]);
    fmpq_poly_zero(r->c[2]);
    if (S != NULL)
        fmpq_poly_scalar_mul_fmpq(r->c[0], S, a0);
    if (B != NULL)
    {
        fmpq_poly_scalar_mul_fmpq(t, B, c0);
        fmpq_poly_add(r->c[0], r->c[0], t);
    }
    fmpq_poly_clear(t);
}

/* the source of a row with x^n taken out: -(col2 + y col3), constant in s */
static void
_source(spoly_t *r, const fmpq_poly_struct *S, const fmpq_t a0, const fmpq_poly_struct *B,
        const fmpq_t c0, const fmpq_t y)
{
    spoly_t e2, e3;
    fmpq_poly_t zero;
    int j;
    _sp_init(&e2); _sp_init(&e3); fmpq_poly_init(zero);
    _entry(&e2, zero, S + 2, a0, B == NULL ? NULL : B + 2, c0);
    _entry(&e3, zero, S + 3, a0, B == NULL ? NULL : B + 3, c0);
    for (j = 0; j < 3; j++)
    {
        fmpq_poly_scalar_mul_fmpq(e3.c[j], e3.c[j], y);
        fmpq_poly_add(r->c[j], e2.c[j], e3.c[j]);
        fmpq_poly_neg(r->c[j], r->c[j]);
    }
    _sp_clear(&e2); _sp_clear(&e3); fmpq_poly_clear(zero);
}

void
time_modes_init(time_modes_t M)
{
    int j;
    for (j = 0; j < 3; j++)
        fmpq_poly_init(M->q[j]);
    fmpq_poly_init(M->p[0]);
    fmpq_poly_init(M->p[1]);
    fmpq_init(M->y);
}

void
time_modes_clear(time_modes_t M)
{
    int j;
    for (j = 0; j < 3; j++)
        fmpq_poly_clear(M->q[j]);
    fmpq_poly_clear(M->p[0]);
    fmpq_poly_clear(M->p[1]);
    fmpq_clear(M->y);
}

void
time_modes_set(time_modes_t M, const fmpq_t C, const fmpq_t a0, const fmpq_t c0, const fmpq_t h)
{
    rows_t R;
    spoly_t I0, I1, II0, II1, cI, cII, det, t, An, En;
    int j;
    memset(&R, 0, sizeof(R));
    ROWS_EACH(&R, fmpq_poly_init);
    fmpq_poly_init(R.nu); fmpq_poly_init(R.m1);
    _sp_init(&I0); _sp_init(&I1); _sp_init(&II0); _sp_init(&II1); _sp_init(&cI); _sp_init(&cII);
    _sp_init(&det); _sp_init(&t); _sp_init(&An); _sp_init(&En);
    /* y = x^2 = 1/(1+h)^2 */
    fmpq_add_si(M->y, h, 1);
    fmpq_mul(M->y, M->y, M->y);
    fmpq_inv(M->y, M->y);
    _rows_build(&R, C);
    _entry(&I0, R.LI + 0, R.SI + 0, a0, NULL, c0);
    _entry(&I1, R.LI + 1, R.SI + 1, a0, NULL, c0);
    _entry(&II0, R.L1 + 0, R.S1 + 0, a0, R.B1 + 0, c0);
    _entry(&II1, R.L1 + 1, R.S1 + 1, a0, R.B1 + 1, c0);
    _source(&cI, R.SI, a0, NULL, c0, M->y);
    _source(&cII, R.S1, a0, R.B1, c0, M->y);
    /* det = I0 II1 - I1 II0 */
    _sp_mul(&det, &I0, &II1);
    _sp_mul(&t, &I1, &II0);
    _sp_sub(&det, &det, &t);
    /* Anum = cI II1 - I1 cII, Enum = I0 cII - cI II0 */
    _sp_mul(&An, &cI, &II1);
    _sp_mul(&t, &I1, &cII);
    _sp_sub(&An, &An, &t);
    _sp_mul(&En, &I0, &cII);
    _sp_mul(&t, &cI, &II0);
    _sp_sub(&En, &En, &t);
    /* Q = (2n-1) det; P = nu [Anum - (2n-1) y Enum] */
    for (j = 0; j < 3; j++)
        fmpq_poly_mul(M->q[j], det.c[j], R.m1);
    for (j = 0; j < 2; j++)
    {
        fmpq_poly_mul(M->p[j], En.c[j], R.m1);
        fmpq_poly_scalar_mul_fmpq(M->p[j], M->p[j], M->y);
        fmpq_poly_sub(M->p[j], An.c[j], M->p[j]);
        fmpq_poly_mul(M->p[j], M->p[j], R.nu);
    }
    ROWS_EACH(&R, fmpq_poly_clear);
    fmpq_poly_clear(R.nu); fmpq_poly_clear(R.m1);
    _sp_clear(&I0); _sp_clear(&I1); _sp_clear(&II0); _sp_clear(&II1); _sp_clear(&cI); _sp_clear(&cII);
    _sp_clear(&det); _sp_clear(&t); _sp_clear(&An); _sp_clear(&En);
}
