/* time: the time-domain response of the self-mobility (docs/time-domain.md).

   With s the Laplace variable dual to the reduced time tau, alpha = a0/s and
   alphaB = c0/s, so mode n of the self-mobility series is a rational function
   of s with exact rational coefficients:

       g_n(s) = x^{2n} P(n, s) / Q(n, s),   P = p1 s + p0,   Q = q2 s^2 + q1 s + q0,

   polynomials in n whose coefficients are rationals in C, a0, c0 and y = x^2
   (time_modes_t, built over Q[n] from the rows of docs/definitions.md).  The
   poles of a mode are then exact algebraic numbers, their kind (real or
   complex, negative or not) is decided by the signs of exact rationals, and the
   inverse transforms need no root isolation.

   May call core only. */
#ifndef CAPMOB_TIME_H
#define CAPMOB_TIME_H

#include "flint/fmpq_poly.h"
#include "core/core.h"

/* ball times, over and plus an exact rational (Arb 2.23 has the fmpz forms) */
static inline void
time_arb_mul_fmpq(arb_t z, const arb_t x, const fmpq_t q, slong prec)
{
    arb_mul_fmpz(z, x, fmpq_numref(q), prec);
    arb_div_fmpz(z, z, fmpq_denref(q), prec);
}

static inline void
time_arb_div_fmpq(arb_t z, const arb_t x, const fmpq_t q, slong prec)
{
    arb_mul_fmpz(z, x, fmpq_denref(q), prec);
    arb_div_fmpz(z, z, fmpq_numref(q), prec);
}

static inline void
time_acb_mul_fmpq(acb_t z, const acb_t x, const fmpq_t q, slong prec)
{
    acb_mul_fmpz(z, x, fmpq_numref(q), prec);
    acb_div_fmpz(z, z, fmpq_denref(q), prec);
}

static inline void
time_acb_div_fmpq(acb_t z, const acb_t x, const fmpq_t q, slong prec)
{
    acb_mul_fmpz(z, x, fmpq_denref(q), prec);
    acb_div_fmpz(z, z, fmpq_numref(q), prec);
}

/* The mode polynomials of one membrane: q[j] is the coefficient of s^j of
   Q(n, s), p[j] that of P(n, s), each a polynomial in n. */
typedef struct
{
    fmpq_poly_t q[3], p[2];
    fmpq_t y;                   /* x^2, x = 1/(1+h) */
}
time_modes_struct;
typedef time_modes_struct time_modes_t[1];

void time_modes_init(time_modes_t M);
void time_modes_clear(time_modes_t M);
/* the polynomials for Skalak ratio C, alpha = a0/s, alphaB = c0/s, x = 1/(1+h) */
void time_modes_set(time_modes_t M, const fmpq_t C, const fmpq_t a0, const fmpq_t c0, const fmpq_t h);

/* One mode's rational function with exact coefficients, reduced by a common
   factor s when there is one (a bending-only membrane, and n = 1):
   deg = 2: Q = q2 s^2 + q1 s + q0, P = p1 s + p0;  deg = 1: Q = q1 s + q0, P = p0;
   deg = 0: g_n = 0.  x^{2n} is not included. */
typedef struct
{
    int deg;
    fmpq_t q2, q1, q0, p1, p0;
    fmpq_t disc;                /* q1^2 - 4 q2 q0 (deg 2) */
}
time_mode_struct;
typedef time_mode_struct time_mode_t[1];

void time_mode_init(time_mode_t m);
void time_mode_clear(time_mode_t m);
void time_mode_set(time_mode_t m, const time_modes_t M, slong n);

/* the kinds of a mode's poles, decided exactly */
enum { TIME_POLES_NONE = 0, TIME_POLES_ONE, TIME_POLES_TWO_REAL, TIME_POLES_DOUBLE, TIME_POLES_COMPLEX };
/* its kind, and whether every pole has a negative real part (1) or not (0) */
int time_mode_kind(const time_mode_t m, int *stable);

/* What is computed at tau (docs/time-domain.md): the memory kernel, the step
   response, and the integral of the step response from 0 to tau. */
enum { TIME_KERNEL = 0, TIME_STEP, TIME_INTEGRAL };
/* one mode's function at tau >= 0 (without x^{2n}); tau_inf for the limit */
void time_mode_response(arb_t res, const time_mode_t m, int what, const arb_t tau, int tau_inf, slong prec);

/* poles and residues of one mode: rate[k] = -pole, residue[k] (of P/Q at the
   pole, without x^{2n}); npoles 0, 1 or 2; complex poles give complex balls */
int time_mode_poles(acb_struct *pole, acb_struct *residue, const time_mode_t m, slong prec);

/* A bound, for all n > N and all tau >= 0, of |mode function| summed over
   n > N with the x^{2n} factor: kernel (what = TIME_KERNEL) or step (what =
   TIME_STEP; the integral's is tau times it).  +inf when no bound is proved
   at this N (the polynomials' leading terms do not dominate yet). */
void time_tail_bound(mag_t bound, const time_modes_t M, int what, slong N, slong prec);

/* the sign of f(n) for every n >= N+1 when its leading term dominates
   there (tail.c), else 0 */
int time_poly_sign_from(const fmpq_poly_t f, slong N, slong prec);

/* every mode n >= N0 has its poles in the left half-plane: q2, q1, q0 (the
   nonzero ones) of one sign for every real n >= N0, proved by centred-form
   enclosures on intervals, halved as needed, up to where the leading terms
   dominate (em.c) */
int time_stable_from(const time_modes_t M, slong N0, slong prec);

/* sum_{n=N0}^{X} y^n f_n(tau) by the Euler-Maclaurin formula with a proved
   remainder (em.c, docs/time-domain.md "Near the plane"), f_n the kernel, the
   step or its integral (what); the remainder and the integral aimed at goal.
   0 when nothing is proved (q2 might vanish near [N0, X], or some bound is
   not finite); *evals counts the evaluations of the summand. */
int time_em_sum(arb_t res, slong *evals, const time_modes_t M, int what, const arb_t tau, int tau_inf,
                slong N0, slong X, const mag_t goal, slong prec);

/* e_j(x) = sum_{k>=0} x^k/(k+j)! (e_0 = e^x, e_1 = (e^x - 1)/x, e_2 =
   (e^x - 1 - x)/x^2), entire, on a ball: its series for |x| <= 4 (no
   cancellation), else the closed forms (em.c); r and x distinct */
/* for tests: the summand F at z and its parts F_slow, F_fast past the
   fast pole (docs/time-domain.md, "The fast pole"), and phi >= |F_fast| on
   the real segment [A, B]; 1 when all are finite */
int time_em_parts(acb_t F, acb_t Fs, acb_t Ff, mag_t phi, const time_modes_t M, int what, const arb_t tau,
                  const acb_t z, slong A, slong B, slong prec);
/* for tests: time_em_sum's pieces [x_j, x_{j+1}], the summand each one's
   boxes bound (mode 0: F, 1: F_slow, 2: F_none), that bound M_j and phi_j
   >= |F - summand| on the piece (64 pieces at most; init/clear the mags) */
#define TIME_EM_MAX_PIECES 64    /* the pieces of one sum at most (em.c) */
typedef struct
{
    slong J, x[TIME_EM_MAX_PIECES + 1];
    int mode[TIME_EM_MAX_PIECES];
    mag_struct M[TIME_EM_MAX_PIECES], phi[TIME_EM_MAX_PIECES];
}
time_em_pieces_t;
void time_em_pieces_init(time_em_pieces_t *P);
void time_em_pieces_clear(time_em_pieces_t *P);
int time_em_sum_pieces(arb_t res, time_em_pieces_t *out, const time_modes_t M, int what, const arb_t tau,
                       slong N0, slong X, const mag_t goal, slong prec);
/* for tests: F and F_none at z (both poles' exponentials dropped,
   docs/time-domain.md, "Both poles dead"), bz >= |F - F_none| on the ball
   z and phi >= |F - F_none| on the real segment [A, B]; 1 when all are
   finite */
int time_em_parts_none(acb_t F, acb_t Fn, mag_t bz, mag_t phi, const time_modes_t M, int what,
                       const arb_t tau, const acb_t z, slong A, slong B, slong prec);
/* for tests: 1 when z^-a f(z)/f_a avoids (-inf, 0] on the ball z (a the
   index of f's dominant term there when a = -1), in Re z > 0: on a lone
   ball it proves f != 0 there, along a rectangle's boundary with one a
   that f has no zero inside (docs/time-domain.md, "On a wide box") */
int time_em_no_zero(const fmpq_poly_t f, slong a, const acb_t z, slong prec);
void time_ej(acb_t r, const acb_t x, int j, slong prec);

/* the planar membrane's kernel, step, MSD or exponent (CAPMOB_TIME_*) at the
   point's tau, for shear (closed forms), bending (integrals over the
   continuum of rates, Arb's rigorous integration) or both (planar.c) */
void time_planar_value(arb_t res, int what, const capmob_time_point_t p, slong prec);

#endif
