/* The terms are right at every n the driver can reach (issue 12).

   Products of n in a machine word once wrapped past n = 1,321,121 and turned
   each self term into a narrow, wrong ball.  Here the fast self term
   (src/series/self_term.c), the general per-mode solve (src/modes/mode_solve.c) and the
   generated rational form F(n) = NUM(n)/DEN(n) (tools/derive_series.py, an
   independent derivation) must agree, as narrow balls, at the n where words
   used to overflow, at n = 1e6, 1.4e6, 1e7 and CAPMOB_MAX_TERMS_LIMIT, and at
   random n up to that limit; likewise the deformation coefficients against
   the U_r and U_theta tables.  Models: shear, bending, both, and the limits
   alpha = inf, alphaB = inf. */
#include "testlib.h"
#include "series/series.h"
#include "arb_hypgeom.h"

/* a ball is useful when it has at least this many correct bits; the solve
   cancels about n^6 (6 log2 n bits), so the working precision grows with n */
#define MIN_BITS 40

static void
_print_case(slong n, int model, const capmob_point_t p)
{
    printf("n = %ld, model %d, h = ", (long) n, model);
    fmpq_print(p->h);
    printf(", C = ");
    fmpq_print(p->C);
    printf(", alpha = %s", p->alpha_inf ? "inf " : "");
    fmpq_print(p->alpha_re); printf(" + i "); fmpq_print(p->alpha_im);
    printf(", alphaB = %s", p->alphaB_inf ? "inf " : "");
    fmpq_print(p->alphaB_re); printf(" + i "); fmpq_print(p->alphaB_im);
}

/* g_n from the fast form and from the solve, and g_n / x^{2n} against the
   self table */
static void
_check_self(slong n, int model, const capmob_point_t p, slong prec)
{
    capmob_params_t par;
    acb_t g, G, F;
    arb_t xn, t;
    int ok;

    capmob_params_init(par);
    acb_init(g); acb_init(G); acb_init(F); arb_init(xn); arb_init(t);
    capmob_params_set_point(par, p, prec);
    arb_pow_ui(xn, par->x, n, prec);
    _capmob_self_term(g, n, par, xn, prec);
    _capmob_self_term_solve(G, n, par, xn, prec);
    ok = acb_overlaps(g, G) && acb_rel_accuracy_bits(g) > MIN_BITS
         && acb_rel_accuracy_bits(G) > MIN_BITS;
    if (!ok)
    {
        printf("  fast: "); acb_printd(g, 20); printf("\n  solve: "); acb_printd(G, 20); printf("\n  ");
        _print_case(n, model, p); printf("\n");
    }
    CHECK(ok, "self term: fast form and general solve, n = %ld", (long) n);

    /* the exact-integer form (exact.c) where it applies: against the
       solve, and at least as accurate (its only radius is x^{2n}'s and one
       division's rounding) */
    {
        capmob_exact_t E;
        acb_t X;
        acb_init(X);
        if (_capmob_exact_init(E, &capmob_table_self, p))
        {
            arb_t x2n;
            arb_init(x2n);
            arb_sqr(x2n, xn, prec);
            ok = _capmob_exact_term(X, E, n, x2n, prec) == CAPMOB_OK && acb_overlaps(X, G)
                 && acb_rel_accuracy_bits(X) > MIN_BITS
                 && acb_rel_accuracy_bits(X) >= acb_rel_accuracy_bits(G);  /* no cancellation of its own */
            if (!ok)
            {
                printf("  exact: "); acb_printd(X, 20); printf("\n  solve: "); acb_printd(G, 20); printf("\n  ");
                _print_case(n, model, p); printf("\n");
            }
            CHECK(ok, "self term: exact integers and general solve, n = %ld", (long) n);
            arb_clear(x2n);
        }
        else
            CHECK(model >= 3 || p->over_pi, "the exact form declined a finite point, n = %ld", (long) n);
        _capmob_exact_clear(E);
        acb_clear(X);
    }

    arb_sqr(t, xn, prec);
    acb_div_arb(g, g, t, prec);
    _capmob_series_reduced_term_table(F, &capmob_table_self, n, par, prec);
    ok = acb_overlaps(g, F) && acb_rel_accuracy_bits(F) > MIN_BITS;
    if (!ok)
    {
        printf("  g/x^2n: "); acb_printd(g, 20); printf("\n  table: "); acb_printd(F, 20); printf("\n  ");
        _print_case(n, model, p); printf("\n");
    }
    CHECK(ok, "self term against the table F(n), n = %ld", (long) n);

    capmob_params_clear(par);
    acb_clear(g); acb_clear(G); acb_clear(F); arb_clear(xn); arb_clear(t);
}

/* cr / x^n and ct / x^n against the U_r and U_theta tables */
static void
_check_deformation(slong n, int model, const capmob_point_t p, slong prec)
{
    capmob_params_t par;
    acb_t cr, ct, F;
    arb_t xn;
    int ok, r;

    capmob_params_init(par);
    acb_init(cr); acb_init(ct); acb_init(F); arb_init(xn);
    capmob_params_set_point(par, p, prec);
    arb_pow_ui(xn, par->x, n, prec);
    capmob_deformation_coeffs(cr, ct, n, par, xn, prec);
    /* the exact-integer form (exact.c) of x^n F(n), as the direct sum
       takes it: against the solve, and at least as accurate */
    for (r = 0; r < 2; r++)
    {
        capmob_exact_t E;
        acb_srcptr c = r == 0 ? cr : ct;
        if (_capmob_exact_init(E, r == 0 ? &capmob_table_ur : &capmob_table_utheta, p))
        {
            ok = _capmob_exact_term(F, E, n, xn, prec) == CAPMOB_OK && acb_overlaps(F, c)
                 && acb_rel_accuracy_bits(F) > MIN_BITS && acb_rel_accuracy_bits(F) >= acb_rel_accuracy_bits(c);
            if (!ok)
            {
                printf("  exact: "); acb_printd(F, 20); printf("\n  solve: "); acb_printd(c, 20);
                printf("\n  "); _print_case(n, model, p); printf("\n");
            }
            CHECK(ok, "%s term: exact integers and general solve, n = %ld", r == 0 ? "U_r" : "U_theta", (long) n);
        }
        else
            CHECK(model >= 3 || p->over_pi, "the exact form declined a finite point (%s), n = %ld",
                  r == 0 ? "U_r" : "U_theta", (long) n);
        _capmob_exact_clear(E);
    }
    acb_div_arb(cr, cr, xn, prec);
    acb_div_arb(ct, ct, xn, prec);
    for (r = 0; r < 2; r++)
    {
        acb_srcptr c = r == 0 ? cr : ct;
        _capmob_series_reduced_term_table(F, r == 0 ? &capmob_table_ur : &capmob_table_utheta,
                                          n, par, prec);
        /* in the limits alpha = inf and alphaB = inf only mode 1 moves: the
           table is an exact zero, the solve's ball must contain it */
        ok = acb_overlaps(c, F)
             && (acb_is_zero(F) || (acb_rel_accuracy_bits(c) > MIN_BITS
                                    && acb_rel_accuracy_bits(F) > MIN_BITS));
        if (!ok)
        {
            printf("  coeff: "); acb_printd(c, 20); printf("\n  table: "); acb_printd(F, 20); printf("\n  ");
            _print_case(n, model, p); printf("\n");
        }
        CHECK(ok, "%s coefficient against its table, n = %ld", r == 0 ? "U_r" : "U_theta", (long) n);
    }
    capmob_params_clear(par);
    acb_clear(cr); acb_clear(ct); acb_clear(F); arb_clear(xn);
}

/* the membrane of a model: 0 both, 1 shear only, 2 bending only, 3 alpha = inf,
   4 alphaB = inf; alpha = -i, alphaB = -i/2 */
static void
_fixed_membrane(capmob_point_t p, int model)
{
    p->alpha_inf = p->alphaB_inf = 0;
    fmpq_zero(p->alpha_re); fmpq_set_si(p->alpha_im, -1, 1);
    fmpq_zero(p->alphaB_re); fmpq_set_si(p->alphaB_im, -1, 2);
    if (model == 1)
        fmpq_zero(p->alphaB_im);
    else if (model == 2)
        fmpq_zero(p->alpha_im);
    else if (model == 3)
        p->alpha_inf = 1;
    else if (model == 4)
        p->alphaB_inf = 1;
}

/* the exact form along n = 1, 2, ..., 300 (its forward differences, as the
   direct sum calls it) against the fast form */
static void
_check_exact_run(const capmob_point_t p)
{
    capmob_params_t par;
    capmob_exact_t E;
    acb_t g, G;
    arb_t xn, x2n;
    slong n, prec = 128;
    int ok = 1;
    capmob_params_init(par);
    acb_init(g); acb_init(G); arb_init(xn); arb_init(x2n);
    capmob_params_set_point(par, p, prec);
    if (_capmob_exact_init(E, &capmob_table_self, p))
    {
        arb_one(xn);
        arb_one(x2n);
        for (n = 1; n <= 300 && ok; n++)
        {
            arb_mul(xn, xn, par->x, prec);
            arb_mul(x2n, x2n, par->y, prec);         /* as the sum keeps it */
            ok = _capmob_exact_term(g, E, n, x2n, prec) == CAPMOB_OK
                 && _capmob_self_term(G, n, par, xn, prec) == CAPMOB_OK && acb_overlaps(g, G);
        }
        CHECK(ok, "the exact form along n: it parts from the fast form at n = %ld", (long) n - 1);
    }
    _capmob_exact_clear(E);
    /* U_r and U_theta along n, against the Lamb solve */
    {
        acb_t cr, ct;
        int r;
        acb_init(cr); acb_init(ct);
        for (r = 0; r < 2; r++)
        {
            if (_capmob_exact_init(E, r == 0 ? &capmob_table_ur : &capmob_table_utheta, p))
            {
                arb_one(xn);
                for (n = 1, ok = 1; n <= 300 && ok; n++)
                {
                    arb_mul(xn, xn, par->x, prec);
                    ok = _capmob_exact_term(g, E, n, xn, prec) == CAPMOB_OK
                         && capmob_deformation_coeffs(cr, ct, n, par, xn, prec) == CAPMOB_OK
                         && acb_overlaps(g, r == 0 ? cr : ct);
                }
                CHECK(ok, "the exact form of %s along n: it parts from the solve at n = %ld",
                      r == 0 ? "U_r" : "U_theta", (long) n - 1);
            }
            _capmob_exact_clear(E);
        }
        acb_clear(cr); acb_clear(ct);
    }
    capmob_params_clear(par);
    acb_clear(g); acb_clear(G); arb_clear(xn); arb_clear(x2n);
}

/* the fixed-point direct sum (exact.c, _capmob_exact_add) of
   the terms 1..N against the sum of the fast form's balls at 256 bits: it
   must overlap them, with the fraction bits P the first term's scale plus
   prec = 128 (and then lose at most the 16 + 2 bits(N) bits sum.c adds as
   a guard) or prec = 12 (the rounding bound then dominates the radius); N = 1000 passes the 128-bit limbs' limit
   n128 at these points, so the fmpz differences take over mid-run */
static void
_check_fixed_sum(const capmob_point_t p, slong N)
{
    capmob_params_t par;
    capmob_exact_t E;
    acb_t g, S, F;
    arb_t xn;
    slong n, prec, hp = 256;
    int ok;
    capmob_params_init(par);
    acb_init(g); acb_init(S); acb_init(F); arb_init(xn);
    capmob_params_set_point(par, p, hp);
    if (_capmob_exact_init(E, &capmob_table_self, p))
    {
        acb_zero(S);
        arb_one(xn);
        for (n = 1; n <= N; n++)
        {
            arb_mul(xn, xn, par->x, hp);
            _capmob_self_term(g, n, par, xn, hp);
            acb_add(S, S, g, hp);
        }
        for (prec = 12; prec <= 128; prec += 116)
        {
            ok = 1;
            _capmob_exact_sum_start(E, prec, 0);
            for (n = 1; n <= N && ok; n++)
                ok = _capmob_exact_add(E, n) == CAPMOB_OK;
            _capmob_exact_sum_get(F, E, prec);
            ok = ok && acb_overlaps(F, S) && acb_is_finite(F) && (prec < 128 || acb_is_zero(S)
                                                          || acb_rel_accuracy_bits(F) > prec - 16 - 2 * (slong) FLINT_BIT_COUNT(N));
            if (!ok)
            {
                printf("  fixed: "); acb_printd(F, 20); printf("\n  balls: "); acb_printd(S, 20);
                printf("\n  "); _print_case(N, 0, p); printf("\n");
            }
            CHECK(ok, "the fixed-point sum of %ld terms at %ld bits (n128 = %ld) misses the balls' sum",
                  (long) N, (long) prec, (long) E->n128);
        }
    }
    _capmob_exact_clear(E);
    capmob_params_clear(par);
    acb_clear(g); acb_clear(S); acb_clear(F); arb_clear(xn);
}

/* The Legendre recurrence of the deformation sums (sum.c), re-anchored when
   its radius has used up the guard: P_n and P'_n against Arb's
   arb_hypgeom_legendre_p_ui at every 97th n up to N, overlapping, and as
   narrow as the anchoring promises: with t exact to the guard's precision
   (as the direct sum takes it), rad P_n <= 2^-(prec + 16) and
   rad P'_n <= (n + 1)^2 2^-(prec + 16); with t a ball of radius 2^-prec
   (as the closed form's W_n take it), within 2^48 of Arb's own radius (or
   the first bound, where t is exact anyway). */
static void
_check_legendre(const arb_t t, slong N, slong prec, int exact_t)
{
    capmob_legendre_t L;
    arb_t P, dP;
    mag_t m;
    slong n;
    int ok = 1;
    arb_init(P); arb_init(dP); mag_init(m);
    _capmob_legendre_init(&L, t);
    for (n = 2; n <= N && ok; n++)
    {
        _capmob_legendre_next(&L, n - 1, prec);      /* now (P_{n-1}, P_n) */
        if (n % 97 != 0 && n != N)
            continue;
        arb_hypgeom_legendre_p_ui(P, dP, (ulong) n, t, prec + CAPMOB_LEGENDRE_GUARD);
        ok = arb_overlaps(P, L.P) && arb_overlaps(dP, L.dP);
        if (exact_t)
        {
            mag_set_ui_2exp_si(m, 1, -(prec + 16));
            ok = ok && mag_cmp(arb_radref(L.P), m) <= 0;
            mag_set_ui_2exp_si(m, (ulong) (n + 1) * (ulong) (n + 1), -(prec + 16));
            ok = ok && mag_cmp(arb_radref(L.dP), m) <= 0;
        }
        else
        {
            mag_t e;
            mag_init(e);
            mag_mul_2exp_si(m, arb_radref(P), 48);
            mag_set_ui_2exp_si(e, 1, -(prec + 16));
            mag_max(m, m, e);
            ok = ok && mag_cmp(arb_radref(L.P), m) <= 0;
            mag_mul_2exp_si(m, arb_radref(dP), 48);
            mag_set_ui_2exp_si(e, (ulong) (n + 1) * (ulong) (n + 1), -(prec + 16));
            mag_max(m, m, e);
            ok = ok && mag_cmp(arb_radref(L.dP), m) <= 0;
            mag_clear(e);
        }
        if (!ok)
        {
            printf("  n = %ld, t = ", (long) n); arb_printd(t, 20);
            printf("\n  recurrence: "); arb_printd(L.P, 20); printf(", "); arb_printd(L.dP, 20);
            printf("\n  Arb:        "); arb_printd(P, 20); printf(", "); arb_printd(dP, 20); printf("\n");
        }
    }
    CHECK(ok, "the Legendre recurrence at %ld bits (t %s) parts from Arb's at n = %ld", (long) prec,
          exact_t ? "to the guard" : "at prec", (long) n - 1);
    _capmob_legendre_clear(&L);
    arb_clear(P); arb_clear(dP); mag_clear(m);
}

static void
_check_legendre_all(void)
{
    /* cos(theta) at theta = 0.733 pi, 0.026 pi (lambda near 1 + sqrt 2),
       pi/2 (lambda = 1), and exactly 1 and -1 */
    static const slong num[] = { 733, 26, 500, 0, 1000 };
    arb_t t, a;
    fmpq_t q;
    size_t i;
    int j;
    arb_init(t); arb_init(a); fmpq_init(q);
    for (i = 0; i < sizeof(num) / sizeof(num[0]); i++)
        for (j = 0; j < 2; j++)
        {
            slong prec = j == 0 ? 128 : 400;
            fmpq_set_si(q, num[i], 1000);
            arb_cos_pi_fmpq(t, q, prec + CAPMOB_LEGENDRE_GUARD);
            _check_legendre(t, 3000, prec, 1);
            if (num[i] == 0 || num[i] == 1000)
                continue;
            arb_cos_pi_fmpq(t, q, prec);
            _check_legendre(t, 3000, prec, 0);
        }
    arb_clear(t); arb_clear(a); fmpq_clear(q);
}

int
main(void)
{
    static const slong fixed_n[] = { 1000, 1001, 1321121, 1321122, 1000000, 1400000,
                                     10000000, 3037000499, 3037000500, CAPMOB_MAX_TERMS_LIMIT };
    flint_rand_t st;
    capmob_point_t p;
    int iter, model;
    size_t i;

    flint_randinit(st);
    capmob_point_init(p);
    _check_legendre_all();

    /* the counterexample's point: h = 1e-5, beta = 1, C = 1 */
    fmpq_set_si(p->h, 1, 100000);
    fmpq_div_2exp(p->b, p->h, 1);
    fmpq_one(p->C);
    for (model = 0; model < 5; model++)
    {
        _fixed_membrane(p, model);
        _check_exact_run(p);
        {
            fmpq_t h0, b0;
            fmpq_init(h0); fmpq_init(b0);
            fmpq_set(h0, p->h); fmpq_set(b0, p->b);
            for (i = 0; i < 2; i++)
            {
                fmpq_set_si(p->h, 1, i == 0 ? 5 : 1000);  /* y = x^2 near 0.7 and 0.998 */
                fmpq_div_2exp(p->b, p->h, 1);
                _check_fixed_sum(p, 1);             /* the floors' +2 a term alone */
                _check_fixed_sum(p, 2);
                _check_fixed_sum(p, 300);
                _check_fixed_sum(p, 1000);
            }
            fmpq_set(p->h, h0); fmpq_set(p->b, b0);
            fmpq_clear(h0); fmpq_clear(b0);
        }
        for (i = 0; i < sizeof(fixed_n) / sizeof(fixed_n[0]); i++)
        {
            slong prec = 96 + 8 * FLINT_BIT_COUNT(fixed_n[i]);
            _check_self(fixed_n[i], model, p, prec);
            _check_deformation(fixed_n[i], model, p, prec);
        }
    }

    /* random n up to the limit (log-uniform), random points and membranes */
    for (iter = 0; iter < test_iterations(300); iter++)
    {
        slong n = 2 + (slong) n_randint(st, UWORD(1) << (1 + n_randint(st, 40)));
        slong prec;
        if (n > CAPMOB_MAX_TERMS_LIMIT)
            n = CAPMOB_MAX_TERMS_LIMIT;
        prec = 96 + 8 * FLINT_BIT_COUNT(n) + n_randint(st, 100);
        model = n_randint(st, 5);
        test_rand_fmpq(p->h, st, 1e-6, 0.5);
        if (fmpq_is_zero(p->h))
            fmpq_set_si(p->h, 1, 1000);
        fmpq_div_2exp(p->b, p->h, 1);
        test_rand_fmpq(p->C, st, 0.0, 10.0);
        test_rand_membrane(p, st, model, -4, 4, -4, 4);
        _check_self(n, model, p, prec);
        _check_deformation(n, model, p, prec);
    }
    capmob_point_clear(p);
    flint_randclear(st);
    return test_finish();
}
