/* capmob: certified frequency-dependent mobility of a small particle moving
   perpendicular to a spherical elastic capsule (Daddi-Moussa-Ider & Gekle).

   Conventions are those of docs/definitions.md: lengths in units of the capsule radius,
   x = xi = 1/(1+h), alpha and alphaB the shear and bending parameters.

   Everything is computed in Arb ball arithmetic.  A function that returns a
   ball returns an enclosure of the exact value for the exact inputs.  */

#ifndef CAPMOB_H
#define CAPMOB_H

#include <stddef.h>
#include "capmob_config.h"          /* CAPMOB_VERSION_MAJOR/MINOR/PATCH, the FLINT shape */
#include "flint/fmpq.h"
#if CAPMOB_FLINT3
#include "flint/arb.h"
#include "flint/acb.h"
#else
#include "arb.h"
#include "acb.h"
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes (distinct, never a global abort). */
enum {
    CAPMOB_OK = 0,
    CAPMOB_ERR_TOLERANCE = 1,   /* tolerance not met within the limits */
    CAPMOB_ERR_INPUT = 2,       /* invalid parameters */
    CAPMOB_ERR_SINGULAR = 3,    /* a per-mode system is singular */
    CAPMOB_DECLINED = 4         /* a method or engine declined the point: its conditions
                                   fail (the closed form's poles could not be isolated)
                                   or, for the estimating engines, its own error estimate
                                   exceeds the tolerance; the reason says which */
};

/* ----------------------------------------------------------- quantities --
   What capmob computes (docs/definitions.md, "The quantities"). */
enum {
    CAPMOB_SELF = 0,            /* dmu/mu0, the particle self-mobility correction */
    CAPMOB_PAIR,                /* 6 pi eta a mu12, the pair mobility */
    CAPMOB_UR,                  /* U_r(theta), membrane radial velocity per force */
    CAPMOB_UTHETA,              /* U_theta(theta), meridional */
    CAPMOB_PLANAR_SELF,         /* dmu/mu0 near a planar membrane (reference) */
    /* in time (docs/time-domain.md; keys b, h, C, EB or model, tau; real) */
    CAPMOB_SELF_KERNEL,         /* the memory kernel */
    CAPMOB_SELF_STEP,           /* the step response dmu_step(tau) */
    CAPMOB_SELF_MSD,            /* MSD/(2 D0 t) */
    CAPMOB_SELF_MSD_EXPONENT,   /* d log MSD / d log tau */
    CAPMOB_NUM_QUANTITIES
};
/* is the quantity one of the time domain's; its CAPMOB_TIME_* index */
#define CAPMOB_IS_TIME(q) ((q) >= CAPMOB_SELF_KERNEL && (q) < CAPMOB_NUM_QUANTITIES)
#define CAPMOB_TIME_OF(q) ((q) - CAPMOB_SELF_KERNEL)

/* "self", "pair", ... -> CAPMOB_SELF, ...; -1 when unknown */
int capmob_quantity_from_name(const char *name);
const char *capmob_quantity_name(int quantity);

/* The engines: arb gives certified balls; mpfr (plain multiprecision, the
   second opinion) and double (fast) give estimates (docs/mpfr-engine.md,
   docs/double-engine.md). */
typedef enum
{
    CAPMOB_ENGINE_ARB = 0,
    CAPMOB_ENGINE_MPFR = 1,
    CAPMOB_ENGINE_DOUBLE = 2
}
capmob_engine_t;
/* "arb", "mpfr", "double" -> CAPMOB_ENGINE_...; -1 when unknown */
int capmob_engine_from_name(const char *name);
const char *capmob_engine_name(int engine);

/* the membrane of a time-domain point */
enum { CAPMOB_MODEL_SHEAR = 0, CAPMOB_MODEL_BENDING, CAPMOB_MODEL_BOTH };

/* ---------------------------------------------------------------- point --
   The exact inputs of one evaluation: rationals, and complex rationals for
   alpha and alphaB, each of which may instead be the limit "infinity".  */
typedef struct
{
    fmpq_t b, h, C;
    fmpq_t alpha_re, alpha_im;
    fmpq_t alphaB_re, alphaB_im;
    int alpha_inf, alphaB_inf;
    /* the reduced inputs as given (the planar references need them) */
    fmpq_t beta, EB, betaB;
    int has_beta, has_EB, has_betaB;
    /* physical inputs (appendix transformationEquations): a in m, eta in Pa s,
       kappaS in N/m, kappaB in J, and omega in rad/s (or f in Hz, omega = 2 pi f,
       when freq_is_f); then alpha, alphaB above are to be divided by pi
       when over_pi is set */
    int phys, freq_is_f, over_pi;
    fmpq_t a, eta, kS, kB, freq;
    /* polar angle and phase: the value, times pi when *_pi is set */
    fmpq_t theta, phase;
    int has_theta, theta_pi, has_phase, phase_pi;
    /* the time domain: the reduced time (or its limit) and the membrane, one
       of CAPMOB_MODEL_* (-1 for the frequency quantities, whose membrane is
       alpha and alphaB) */
    fmpq_t tau;
    int has_tau, tau_inf, model;
    /* physical time inputs: t in s, and the temperature T_K in K (self-msd) */
    fmpq_t t, T_K;
    int has_T_K;
}
capmob_point_struct;
typedef capmob_point_struct capmob_point_t[1];

void capmob_point_init(capmob_point_t p);
void capmob_point_clear(capmob_point_t p);
void capmob_point_set(capmob_point_t res, const capmob_point_t p);

/* alpha = -4iBh/beta with B = 2/(1+C)  (shear, from the reduced frequency) */
void capmob_point_set_beta(capmob_point_t p, const fmpq_t beta);
/* alphaB = -6iB EB h^3/beta  (bending, from EB and beta) */
void capmob_point_set_beta_EB(capmob_point_t p, const fmpq_t beta, const fmpq_t EB);
/* alphaB = -32i h^3/betaB^3  (bending, from the reduced bending frequency) */
void capmob_point_set_betaB(capmob_point_t p, const fmpq_t betaB);

/* Physical inputs: a, b, h in metres (b is ignored by the quantities that do
   not use it), eta in Pa s, kappaS in N/m, kappaB in J, C, and the frequency
   freq in rad/s, or in Hz when freq_is_f.  Sets the scaled b = b/a, h = h/a,
   alpha = -2i kappaS/(3 eta omega a), alphaB = -i kappaB/(eta omega a^3). */
void capmob_point_set_physical(capmob_point_t p, const fmpq_t a, const fmpq_t b, const fmpq_t h,
                               const fmpq_t eta, const fmpq_t kS, const fmpq_t kB,
                               const fmpq_t freq, int freq_is_f);

/* Physical inputs of a time-domain quantity: a, b, h in m, eta in Pa s,
   kappaS in N/m and kappaB in J (either may be 0, not both), t in s, and T_K
   in K (self-msd; NULL otherwise).  Sets b = b/a, h = h/a, C, the model
   (shear, bending or both with E_B = kappaB/(kappaS h~^2)) and tau = t/T with
   T = 6 B eta h~/kappaS, or 32 eta h~^3/kappaB without shear
   (docs/physical-units.md). */
void capmob_point_set_physical_time(capmob_point_t p, const fmpq_t a, const fmpq_t b, const fmpq_t h,
                                    const fmpq_t C, const fmpq_t eta, const fmpq_t kS, const fmpq_t kB,
                                    const fmpq_t t, const fmpq_t T_K);
/* the time scale T of such a point, in s (exact) */
void capmob_physical_time_scale(fmpq_t T, const capmob_point_t p);

/* The factor from the scaled value of a quantity to physical units, and the
   unit: self, planar-self: mu0 = 1/(6 pi eta b) (s/kg); pair: 1/(6 pi eta a)
   (s/kg); ur, utheta: psi = U/(8 pi eta a i omega) (m/N); in time
   (docs/physical-units.md): self-step mu0 (s/kg), self-kernel mu0/T (kg^-1),
   self-msd 2 kB T_K mu0 t (m^2, kB the Boltzmann constant, exact in SI),
   self-msd-exponent 1. */
void capmob_physical_scale(acb_t s, int quantity, const capmob_point_t p, slong prec);
const char *capmob_physical_unit(int quantity);
/* omega in rad/s as a ball (2 pi f when given in Hz) */
void capmob_physical_omega(arb_t w, const capmob_point_t p, slong prec);

/* Physical validity for a quantity (0 < b < h where b is used, h > 0, C >= 0,
   not both limits, 0 <= theta <= pi where theta is used).  Returns CAPMOB_OK
   or CAPMOB_ERR_INPUT with a message naming the parameter. */
int capmob_point_check(const capmob_point_t p, int quantity, char *msg, size_t msglen);

/* ---------------------------------------------------------------- params --
   The point as balls at a working precision. */
typedef struct
{
    arb_t b, h, C, x, y;        /* y = x^2 */
    acb_t alpha, alphaB;
    acb_t alpha2, alpha_alphaB; /* alpha^2, alpha alphaB (finite parameters) */
    int alpha_inf, alphaB_inf;
    int has_shear, has_bending; /* alpha != 0, alphaB != 0 (exactly) */
    int is_real;                /* alpha, alphaB real or infinite: a real result */
    arb_t cos_theta, sin_theta; /* exact at 0, pi/2, pi */
    int theta_pole;             /* 1 at theta = 0 or pi exactly (U_theta = 0) */
}
capmob_params_struct;
typedef capmob_params_struct capmob_params_t[1];

void capmob_params_init(capmob_params_t par);
void capmob_params_clear(capmob_params_t par);
void capmob_params_set_point(capmob_params_t par, const capmob_point_t p, slong prec);

/* ----------------------------------------------------------------- modes --
   Solves the per-mode 2x2 system of docs/definitions.md for mode n >= 1:
   A = A_{n-1}, E = E_n = 2B_{n-1} + A_{n+1}/(2n+3), given xn = x^n.
   Returns CAPMOB_OK, or CAPMOB_ERR_SINGULAR when the determinant ball
   contains zero. */
int capmob_mode_solve(acb_t A, acb_t E, slong n, const capmob_params_t par,
                      const arb_t xn, slong prec);

/* Interior (Lamb) coefficients a_n, b_n (equations a_n, b_n of the paper),
   from mode n alone: with 2B_{n-1} = E_n - A_{n+1}/(2n+3),
     a_n = A_{n-1} - (2n+1) E_n + 2 x^{n+2}/(2n+3),
     b_n = -(n+1)(2n+1)/(2(2n-1)) A_{n-1} + (n+1)(2n+3)/2 E_n - (n+1)/(2n-1) x^n. */
int capmob_lamb_coeffs(acb_t a, acb_t b, slong n, const capmob_params_t par,
                       const arb_t xn, slong prec);

/* The mode-n coefficients of the membrane velocity before the Legendre
   factor: cr = n(n+1)/2 a_n + n b_n (U_r, times P_n) and
   ct = (n+3)/2 a_n + b_n (U_theta, times dP_n/dtheta).  Status as
   capmob_lamb_coeffs. */
int capmob_deformation_coeffs(acb_t cr, acb_t ct, slong n, const capmob_params_t par,
                              const arb_t xn, slong prec);

/* The displacement in the paper's natural scale, u kappaS/K = U 3 alpha/(16 pi),
   from the membrane velocity U (ur or utheta).  Returns 0 (u untouched) when
   it is not defined: alpha = inf or alpha = 0. */
int capmob_displacement_scaled(acb_t u, const acb_t U, const capmob_params_t par, slong prec);
/* Re(u e^{i phase}), phase in radians (times pi when phase_pi): the
   time-domain displacement under a force K e^{i omega0 t} at omega0 t = phase. */
void capmob_displacement_at_phase(arb_t r, const acb_t u, const fmpq_t phase, int phase_pi, slong prec);

/* ------------------------------------------------------------------ self --
   The self-mobility correction dmu/mu0 = (3b/4) sum_{n>=1} g_n with
   g_n = nu [A_{n-1} x^n/(2n-1) - E_n x^{n+2}], nu = n(n+1)
   (a regrouping of the paper's mobilityCorrection; docs/self-mobility.md). */

/* Upper bound on |(3b/4) sum_{n>N} g_n| (docs/tail-bound.md); +inf when no
   bound could be proved at this N. */
void capmob_self_tail_bound(mag_t bound, const capmob_params_t par, slong N, slong prec);

/* The N-term partial sum with the tail bound added to its radius: an
   enclosure of dmu/mu0.  Returns a status as capmob_mode_solve. */
int capmob_self_sum(acb_t res, const capmob_params_t par, slong N, slong prec);

/* The same for any series quantity (CAPMOB_SELF, CAPMOB_UR, CAPMOB_UTHETA):
   N terms, prefactor included, the proved tail bound added to the radius.
   The deformation needs par set from a point with theta. */
int capmob_series_sum(acb_t res, int quantity, const capmob_params_t par, slong N, slong prec);

/* Term counts for an absolute truncation error eps (docs/term-counts.md):
   the paper's asymptotic estimate (appendix seriesEstimation; depends on b, h
   only), the least N whose proved tail bound is <= eps, and the least N whose
   partial sum is certified within eps of the value.  -1 when not found. */
slong capmob_terms_estimate(const capmob_point_t p, const fmpq_t eps);
slong capmob_terms_bound(const capmob_point_t p, const fmpq_t eps, slong prec);
slong capmob_terms_true(const capmob_point_t p, const fmpq_t eps, slong max_terms);

/* A certified local maximum of Im dmu/mu0 over beta: beta is an enclosure of
   the peak frequency (unique in that ball), im an enclosure of the peak value. */
typedef struct
{
    arb_t beta, im;
}
capmob_peak_t;

/* The maxima of Im dmu/mu0 for beta in [beta_min, beta_max], for the membrane
   of p given through beta (shear) or beta + EB (the beta of p is ignored),
   each beta to about `digits` digits, highest frequency first.  Peaks whose
   bracket cannot be certified are left out.  The caller clears each found
   peak's arb_t fields. (docs/peaks.md) */
int capmob_self_peaks(capmob_peak_t *peaks, slong *npeaks, slong maxpeaks, const capmob_point_t p,
                      const fmpq_t beta_min, const fmpq_t beta_max, slong digits);

/* The MPFR/MPC engine (src/mpfr/engine.c): the same quantities in plain
   multiprecision floating point at prec_bits, independent of Arb.  res gets
   the value as a ball of radius zero (not an enclosure!); *rad an estimate
   of its error; *terms the terms summed. */
int capmob_mpfr_eval(acb_t res, double *rad, long *terms, int quantity, const capmob_point_t p, long prec_bits);

/* The double-precision engine (src/double/engine.c, docs/double-engine.md),
   GSL-style: a result struct and a status.  The value is re + i im; err is
   an estimate of its error (not a bound); terms the series terms summed;
   status CAPMOB_OK or why there is no trustworthy value (also returned).
   capmob_d_eval takes any quantity at a point; capmob_d_self the
   self-mobility for finite alpha, alphaB directly from doubles (the call for
   simulations).  The parts are separate doubles, not a C99 complex, so that
   the header compiles as C++ and the functions can be called through ctypes
   or a Fortran interface. */
typedef struct
{
    double re, im;              /* the value */
    double err;                 /* an estimate of its error, not a bound */
    long terms;                 /* series terms summed */
    int status;                 /* CAPMOB_OK, or a CAPMOB_ERR_ / CAPMOB_DECLINED status */
}
capmob_d_result_t;
int capmob_d_eval(capmob_d_result_t *res, int quantity, const capmob_point_t p);
int capmob_d_self(capmob_d_result_t *res, double b, double h, double C, double alpha_re, double alpha_im,
                  double alphaB_re, double alphaB_im);

/* The point query as text, for other languages (Python's ctypes, Fortran's
   iso_c_binding): quantity is a name ("self", "pair", "ur", "utheta",
   "planar-self"); keys the point as capmob eval takes it, blank-separated
   key=value words ("b=1/10 h=1/5 beta=1"); options, which may be NULL, its
   options ("--digits 30 --engine arb").  On success *header and *row are the
   CSV header and the row of capmob eval, without newlines, and CAPMOB_OK is
   returned.  Otherwise *error says why and the status is returned:
   CAPMOB_ERR_INPUT for bad input (the message names the key or option), the
   evaluation's status when the tolerance is not met.  Free each non-NULL
   string with capmob_free. */
int capmob_eval_text(char **header, char **row, char **error, const char *quantity, const char *keys,
                     const char *options);
void capmob_free(void *ptr);

/* How self, ur and utheta are summed: the direct series with a
   proved tail bound (docs/tail-bound.md), or the first terms and the rest in
   closed form by partial fractions and Lerch transcendents
   (docs/fraction-sum.md), whose cost does not grow as xi -> 1.  AUTO takes,
   for self, the direct sum when it is predicted to cost less than half the
   closed form at the working precision (about 950 terms at 30 digits, 32,000
   at 1000); for ur and utheta when it needs fewer than
   CAPMOB_FRACTION_THRESHOLD terms at 30 digits (a fifth of that at
   theta = 0, pi, seven times that elsewhere, where the closed form integrates
   once per pole; growing like (bits/100)^0.7, and off the poles past 100
   digits by (bits/357)^0.7 more); else the closed form, and
   falls back to the direct sum if the closed form cannot be certified.
   Other quantities have closed forms anyway. */
enum { CAPMOB_METHOD_AUTO = 0, CAPMOB_METHOD_DIRECT = 1, CAPMOB_METHOD_FRACTION = 2,
       CAPMOB_METHOD_EULER_MACLAURIN = 3 };  /* the last: time domain near the plane */
#define CAPMOB_FRACTION_THRESHOLD 1000

/* The largest number of series terms (and so the largest mode index n) any
   evaluation may reach: max_terms above it is refused.  Every integer
   expression in n of the certified path is either linear in n (|.| < 2^42)
   or formed in fmpz or ball arithmetic, so no machine word overflows up to
   this n (docs/soundness.md). */
#define CAPMOB_MAX_TERMS_LIMIT (WORD(1) << 40)

/* Tolerances and limits of an adaptive evaluation. */
typedef struct
{
    fmpq_t rel_tol, abs_tol;    /* radius <= max(abs_tol, rel_tol |z|) */
    slong max_terms;            /* 0: default; at most CAPMOB_MAX_TERMS_LIMIT */
    slong max_prec;             /* 0: default (capmob_tol_max_prec) */
    slong start_prec;           /* 0: chosen from the tolerance */
    int method;                 /* self: CAPMOB_METHOD_AUTO, _DIRECT or _FRACTION */
}
capmob_tol_struct;
typedef capmob_tol_struct capmob_tol_t[1];

void capmob_tol_init(capmob_tol_t tol);   /* 30 digits */
void capmob_tol_clear(capmob_tol_t tol);
void capmob_tol_set_digits(capmob_tol_t tol, slong digits);
/* The working precision an adaptive evaluation may go up to: max_prec when
   set, else 65536 bits or four times the relative tolerance's bits,
   whichever is more (10,000 digits need 33,220 bits before any guard). */
slong capmob_tol_max_prec(const capmob_tol_t tol);

/* What an evaluation did. */
typedef struct
{
    slong terms;                /* series terms summed explicitly */
    slong prec;                 /* working precision of the final pass */
    int method;                 /* self: the method that gave the value */
    mag_t tail;                 /* the truncation bound that was used */
    char reason[256];           /* why it failed, when it did */
}
capmob_info_struct;
typedef capmob_info_struct capmob_info_t[1];

void capmob_info_init(capmob_info_t info);
void capmob_info_clear(capmob_info_t info);

/* Adaptive: chooses N and the precision so that the radii of the real and
   imaginary parts are at most max(abs_tol, rel_tol |z|).  Returns CAPMOB_OK,
   or an error status with info->reason filled in (res then still holds a
   valid enclosure, possibly wider than asked). */
int capmob_eval(acb_t res, capmob_info_t info, int quantity, const capmob_point_t p,
                const capmob_tol_t tol);
int capmob_self(acb_t res, capmob_info_t info, const capmob_point_t p,
                const capmob_tol_t tol);
/* U_r and U_theta at one point from one sum (they share the interior
   coefficients); both meet the tolerance, or an error status. */
int capmob_eval_deformation(acb_t ur, acb_t ut, capmob_info_t info, const capmob_point_t p,
                            const capmob_tol_t tol);

/* True when the radii of res meet the tolerance (as in capmob eval). */
int capmob_tol_met(const acb_t res, const capmob_tol_t tol, slong prec);

/* ---------------------------------------------------------- time domain --
   The response in time (docs/time-domain.md).  Time is reduced, tau = t/T,
   T = 6 B eta h~/kappaS for a membrane with shear (beta = omega T) and
   T = 32 eta h~^3/kappaB for bending only (betaB^3 = omega T); s is the
   Laplace variable dual to tau, alpha = 4Bh/s and alphaB = 6 B E_B h^3/s
   (shear and bending) or 32 h^3/s (bending only). */
enum {
    CAPMOB_TIME_KERNEL = 0,     /* the memory kernel: the inverse Laplace transform of dmu(s)/mu0 */
    CAPMOB_TIME_STEP,           /* dmu_step(tau): V = mu0 F (1 + dmu_step) for a force switched on at 0 */
    CAPMOB_TIME_MSD,            /* MSD/(2 D0 t) = 1 + (1/tau) int_0^tau dmu_step */
    CAPMOB_TIME_MSD_EXPONENT,   /* d log MSD / d log tau */
    CAPMOB_TIME_NUM
};
/* "self-kernel", "self-step", "self-msd", "self-msd-exponent"; -1 when unknown
   (capmob_eval takes them too, as CAPMOB_SELF_KERNEL, ...) */
int capmob_time_quantity_from_name(const char *name);
const char *capmob_time_quantity_name(int what);

typedef struct
{
    fmpq_t b, h, C, EB, tau;    /* EB: for CAPMOB_MODEL_BOTH */
    int model, tau_inf;         /* tau_inf: the limit tau -> infinity */
}
capmob_time_point_struct;
typedef capmob_time_point_struct capmob_time_point_t[1];

void capmob_time_point_init(capmob_time_point_t p);   /* b = 1/10, h = 1/5, C = 1, shear, tau = 1 */
void capmob_time_point_clear(capmob_time_point_t p);
/* CAPMOB_OK, or CAPMOB_ERR_INPUT with the key at fault in msg */
int capmob_time_point_check(const capmob_time_point_t p, char *msg, size_t msglen);
/* the time point of a point of a time-domain quantity (b, h, C, EB, tau, model) */
void capmob_time_point_set_point(capmob_time_point_t res, const capmob_point_t p);

/* Adaptive, certified: res meets max(abs_tol, rel_tol |res|), or an error
   status with info->reason (res then a valid, wider enclosure). */
int capmob_time_eval(arb_t res, capmob_info_t info, int what, const capmob_time_point_t p,
                     const capmob_tol_t tol);

/* The same quantities for the planar membrane at the same distance (the limit
   b -> 0 at fixed h/b), in closed form; shear only (CAPMOB_ERR_INPUT for a
   membrane that bends). */
int capmob_time_planar(arb_t res, capmob_info_t info, int what, const capmob_time_point_t p,
                       const capmob_tol_t tol);

/* The spectrum of mode n >= 1 of dmu(s)/mu0: its poles s_k (the relaxation
   rates are -s_k) and the residues of dmu(s)/mu0 there, so that the kernel is
   sum over n and k of residue e^{s_k tau}.  *npoles is 0, 1 or 2.  Returns
   CAPMOB_OK when every pole is proved to have a negative real part, and
   *real = 1 when they are proved real. */
int capmob_time_spectrum(acb_ptr poles, acb_ptr residues, slong *npoles, int *real, slong n,
                         const capmob_time_point_t p, slong prec);

/* ----------------------------------------------------------------- input --
   Exact decimal ("0.1", "-1.5e-3") or rational ("2/3") to fmpq.  Returns 0 on
   success, or -1 with a message.  NaN and infinities are refused here. */
int capmob_parse_rational(fmpq_t res, const char *s, char *msg, size_t msglen);

/* -------------------------------------------------------------- output --
   Decimal midpoint with `digits` significant digits, and a decimal radius
   (rounded up) that covers the exact value after the midpoint's rounding.
   Strings are malloc'ed; free them with flint_free. */
void capmob_format_ball(char **mid, char **rad, const arb_t x, slong digits);

/* The correctly rounded double of every point of x, when all points round to
   the same double: returns 1 and sets *d; otherwise returns 0. */
int capmob_ball_get_double(double *d, const arb_t x);

/* "flint X\narb Y\nmpfr Z\n..." for provenance. */
const char *capmob_library_versions(void);

#ifdef __cplusplus
}
#endif

#endif
