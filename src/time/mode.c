/* One mode of the time domain: its exact rational function of s, the kind of
   its poles, and its inverse Laplace transforms (docs/time-domain.md). */

#include "time/time.h"

void
time_mode_init(time_mode_t m)
{
    m->deg = 0;
    fmpq_init(m->q2); fmpq_init(m->q1); fmpq_init(m->q0);
    fmpq_init(m->p1); fmpq_init(m->p0); fmpq_init(m->disc);
}

void
time_mode_clear(time_mode_t m)
{
    fmpq_clear(m->q2); fmpq_clear(m->q1); fmpq_clear(m->q0);
    fmpq_clear(m->p1); fmpq_clear(m->p0); fmpq_clear(m->disc);
}

void
time_mode_set(time_mode_t m, const time_modes_t M, slong n)
{
    fmpz_t z;
    fmpq_t t;
    fmpz_init_set_si(z, n);
    fmpq_init(t);
    fmpq_poly_evaluate_fmpz(m->q2, M->q[2], z);
    fmpq_poly_evaluate_fmpz(m->q1, M->q[1], z);
    fmpq_poly_evaluate_fmpz(m->q0, M->q[0], z);
    fmpq_poly_evaluate_fmpz(m->p1, M->p[1], z);
    fmpq_poly_evaluate_fmpz(m->p0, M->p[0], z);
    m->deg = 2;
    /* a common factor s (row I is s LI: no shear, or n = 1): divide it out */
    while (m->deg > 0 && fmpq_is_zero(m->q0) && fmpq_is_zero(m->p0))
    {
        fmpq_swap(m->q0, m->q1);
        fmpq_swap(m->q1, m->q2);
        fmpq_zero(m->q2);
        fmpq_swap(m->p0, m->p1);
        fmpq_zero(m->p1);
        m->deg--;
    }
    /* q2 != 0 for every n >= 1 (docs/time-domain.md); were it 0, the
       quadratic path would divide by it and give no finite ball */
    if (fmpq_is_zero(m->p0) && fmpq_is_zero(m->p1))
        m->deg = 0;                                 /* g_n = 0 */
    if (m->deg == 2)
    {
        fmpq_mul(m->disc, m->q1, m->q1);
        fmpq_mul(t, m->q2, m->q0);
        fmpq_mul_2exp(t, t, 2);
        fmpq_sub(m->disc, m->disc, t);
    }
    fmpz_clear(z);
    fmpq_clear(t);
}

int
time_mode_kind(const time_mode_t m, int *stable)
{
    *stable = 1;
    if (m->deg == 0)
        return TIME_POLES_NONE;
    if (m->deg == 1)
    {
        /* pole -q0/q1 < 0 */
        *stable = fmpq_sgn(m->q0) != 0 && fmpq_sgn(m->q0) == fmpq_sgn(m->q1);
        return TIME_POLES_ONE;
    }
    /* q2 s^2 + q1 s + q0: the real parts are negative iff q1/q2 > 0 and
       q0/q2 > 0 (Routh-Hurwitz for a quadratic) */
    *stable = fmpq_sgn(m->q2) != 0 && fmpq_sgn(m->q1) == fmpq_sgn(m->q2)
              && fmpq_sgn(m->q0) == fmpq_sgn(m->q2);
    if (fmpq_sgn(m->disc) > 0)
        return TIME_POLES_TWO_REAL;
    return fmpq_is_zero(m->disc) ? TIME_POLES_DOUBLE : TIME_POLES_COMPLEX;
}

/* ch = cosh(d tau) and shc = sinh(d tau)/(d tau) for d^2 = disc/(4 q2^2):
   functions of w = (d tau)^2 only, so real for either sign of disc, and
   exact at tau = 0 */
static void
_ch_shc(arb_t ch, arb_t shc, const time_mode_t m, const arb_t tau, slong prec)
{
    arb_t d, z;
    int sg = fmpq_sgn(m->disc);
    if (sg == 0 || arb_is_zero(tau))
    {
        arb_one(ch);
        arb_one(shc);
        return;
    }
    arb_init(d); arb_init(z);
    arb_set_fmpq(d, m->disc, prec);
    arb_abs(d, d);
    arb_sqrt(d, d, prec);
    arb_set_fmpq(z, m->q2, prec);
    arb_abs(z, z);
    arb_mul_2exp_si(z, z, 1);
    arb_div(d, d, z, prec);                          /* |d| = sqrt|disc| / (2|q2|) */
    arb_mul(z, d, tau, prec);
    if (sg > 0)
    {
        arb_sinh_cosh(shc, ch, z, prec);
        arb_div(shc, shc, z, prec);
    }
    else
    {
        arb_sin_cos(shc, ch, z, prec);
        arb_div(shc, shc, z, prec);
    }
    arb_clear(d); arb_clear(z);
}

/* the inverse Laplace transform of (r1 s + r0)/(q2 s^2 + q1 s + q0) at tau:
   (1/q2) e^{sigma tau} [r1 ch + (r1 sigma + r0) tau shc], sigma = -q1/(2 q2) */
static void
_quad_kernel(arb_t res, const time_mode_t m, const fmpq_t r1, const fmpq_t r0, const arb_t tau, slong prec)
{
    arb_t ch, shc, e, t;
    fmpq_t sig, c;
    arb_init(ch); arb_init(shc); arb_init(e); arb_init(t);
    fmpq_init(sig); fmpq_init(c);
    fmpq_div(sig, m->q1, m->q2);
    fmpq_div_2exp(sig, sig, 1);
    fmpq_neg(sig, sig);
    fmpq_mul(c, r1, sig);
    fmpq_add(c, c, r0);                              /* r1 sigma + r0, exact */
    _ch_shc(ch, shc, m, tau, prec);
    arb_set_fmpq(e, sig, prec);
    arb_mul(e, e, tau, prec);
    arb_exp(e, e, prec);
    time_arb_mul_fmpq(shc, shc, c, prec);
    arb_mul(shc, shc, tau, prec);
    time_arb_mul_fmpq(ch, ch, r1, prec);
    arb_add(t, ch, shc, prec);
    arb_mul(t, t, e, prec);
    time_arb_div_fmpq(res, t, m->q2, prec);
    arb_clear(ch); arb_clear(shc); arb_clear(e); arb_clear(t);
    fmpq_clear(sig); fmpq_clear(c);
}

/* (r1 s + r0)/(s Q) = (r0/q0)/s + (r1' s + r0')/Q: the residue at s = 0 taken
   out, exactly */
static void
_reduce(fmpq_t c, fmpq_t r1n, fmpq_t r0n, const time_mode_t m, const fmpq_t r1, const fmpq_t r0)
{
    fmpq_t t;
    fmpq_init(t);
    fmpq_div(c, r0, m->q0);                          /* r0/q0 */
    fmpq_mul(t, c, m->q1);
    fmpq_sub(t, r1, t);                              /* (r1 q0 - r0 q1)/q0 */
    fmpq_mul(r1n, c, m->q2);
    fmpq_neg(r1n, r1n);                              /* -r0 q2/q0 */
    fmpq_swap(r0n, t);
    fmpq_clear(t);
}

/* one pole: P = p0, Q = q1 s + q0, pole -q0/q1 */
static void
_linear(arb_t res, const time_mode_t m, int what, const arb_t tau, int tau_inf, slong prec)
{
    arb_t pole, e;
    arb_init(pole); arb_init(e);
    arb_set_fmpq(pole, m->q0, prec);
    time_arb_div_fmpq(pole, pole, m->q1, prec);
    arb_neg(pole, pole);
    if (what == TIME_KERNEL)
    {
        /* (p0/q1) e^{pole tau} */
        if (tau_inf)
            arb_zero(res);
        else
        {
            arb_mul(e, pole, tau, prec);
            arb_exp(e, e, prec);
            time_arb_mul_fmpq(e, e, m->p0, prec);
            time_arb_div_fmpq(res, e, m->q1, prec);
        }
    }
    else if (what == TIME_STEP)
    {
        /* (p0/q0)(1 - e^{pole tau}) */
        if (tau_inf)
            arb_one(e);
        else
        {
            arb_mul(e, pole, tau, prec);
            arb_expm1(e, e, prec);
            arb_neg(e, e);
        }
        time_arb_mul_fmpq(e, e, m->p0, prec);
        time_arb_div_fmpq(res, e, m->q0, prec);
    }
    else
    {
        /* (p0/q0)(tau - expm1(pole tau)/pole) */
        arb_mul(e, pole, tau, prec);
        arb_expm1(e, e, prec);
        arb_div(e, e, pole, prec);
        arb_sub(e, tau, e, prec);
        time_arb_mul_fmpq(e, e, m->p0, prec);
        time_arb_div_fmpq(res, e, m->q0, prec);
    }
    arb_clear(pole); arb_clear(e);
}

void
time_mode_response(arb_t res, const time_mode_t m, int what, const arb_t tau, int tau_inf, slong prec)
{
    fmpq_t c0, c1, r1, r0, s1, s0;
    arb_t t;
    if (m->deg == 0)
    {
        arb_zero(res);
        return;
    }
    if (m->deg == 1)
    {
        _linear(res, m, what, tau, tau_inf, prec);
        return;
    }
    fmpq_init(c0); fmpq_init(c1); fmpq_init(r1); fmpq_init(r0); fmpq_init(s1); fmpq_init(s0);
    arb_init(t);
    if (what == TIME_KERNEL)
    {
        if (tau_inf)
            arb_zero(res);
        else
            _quad_kernel(res, m, m->p1, m->p0, tau, prec);
    }
    else
    {
        /* step = c0 + L^{-1}[(r1 s + r0)/Q] with c0 = G(0) = p0/q0 */
        _reduce(c0, r1, r0, m, m->p1, m->p0);
        if (what == TIME_STEP)
        {
            if (tau_inf)
                arb_set_fmpq(res, c0, prec);
            else
            {
                _quad_kernel(t, m, r1, r0, tau, prec);
                arb_set_fmpq(res, c0, prec);
                arb_add(res, res, t, prec);
            }
        }
        else
        {
            /* integral = c0 tau + c1 + L^{-1}[(s1 s + s0)/Q] */
            _reduce(c1, s1, s0, m, r1, r0);
            _quad_kernel(t, m, s1, s0, tau, prec);
            arb_set_fmpq(res, c1, prec);
            arb_add(t, t, res, prec);
            { arb_t u; arb_init(u); time_arb_mul_fmpq(u, tau, c0, prec); arb_add(t, t, u, prec); arb_clear(u); }
            arb_swap(res, t);
        }
    }
    fmpq_clear(c0); fmpq_clear(c1); fmpq_clear(r1); fmpq_clear(r0); fmpq_clear(s1); fmpq_clear(s0);
    arb_clear(t);
}

int
time_mode_poles(acb_struct *pole, acb_struct *residue, const time_mode_t m, slong prec)
{
    acb_t d, t, u;
    arb_t q2;
    int k;
    if (m->deg == 0)
        return 0;
    if (m->deg == 1)
    {
        acb_set_fmpq(pole, m->q0, prec);
        time_acb_div_fmpq(pole, pole, m->q1, prec);
        acb_neg(pole, pole);
        acb_set_fmpq(residue, m->p0, prec);
        time_acb_div_fmpq(residue, residue, m->q1, prec);
        return 1;
    }
    acb_init(d); acb_init(t); acb_init(u); arb_init(q2);
    /* poles (-q1 -+ sqrt(disc)) / (2 q2), residues P(pole)/Q'(pole) */
    acb_set_fmpq(d, m->disc, prec);
    acb_sqrt(d, d, prec);
    arb_set_fmpq(q2, m->q2, prec);
    for (k = 0; k < 2; k++)
    {
        acb_set_fmpq(t, m->q1, prec);
        acb_neg(t, t);
        if (k == 0)
            acb_sub(t, t, d, prec);
        else
            acb_add(t, t, d, prec);
        acb_div_arb(pole + k, t, q2, prec);
        acb_mul_2exp_si(pole + k, pole + k, -1);
        /* Q'(pole) = 2 q2 pole + q1 */
        acb_mul_arb(t, pole + k, q2, prec);
        acb_mul_2exp_si(t, t, 1);
        acb_set_fmpq(u, m->q1, prec);
        acb_add(t, t, u, prec);
        time_acb_mul_fmpq(residue + k, pole + k, m->p1, prec);
        acb_set_fmpq(u, m->p0, prec);
        acb_add(residue + k, residue + k, u, prec);
        acb_div(residue + k, residue + k, t, prec);
    }
    acb_clear(d); acb_clear(t); acb_clear(u); arb_clear(q2);
    return 2;
}
