/* The planar membrane's time response (docs/time-domain.md, "The planar
   limit"): the reference the sphere approaches as b -> 0 at fixed b/h.

   Shear: e^{s} E_4(s) is the Laplace transform of (1+u)^{-4}, so with
   c = -(9/16)(b/h) the kernel is c (1+tau)^{-4}, the step
   (c/3)(1 - (1+tau)^{-3}), and (1/tau) int_0^tau step =
   (c/3)(1 - (2+tau)/(2 (1+tau)^2)).

   Bending: the closed form of src/planar, with i bB^3 = kappa s, is (by its
   partial fractions over the three E_1, docs/time-domain.md)

       dmu_B(s) = -(3/32)(b/h) int_0^inf e^{-t} t^3 (t+2)^2/(t^3 + kappa s) dt,

   a continuum of rates t^3/kappa (kappa = 1 on bending's own time scale,
   8(1+C)/(3 EB) on shear's).  With u = t^3 tau/kappa and e_j as in em.c:

       kernel = -(3/(32 kappa))(b/h) int e^{-t} t^3 (t+2)^2 e^{-u} dt,
       step   = -(3/32)(b/h) int e^{-t} (t+2)^2 u e_1(-u) dt,
       (1/tau) int_0^tau step = -(3/32)(b/h) int e^{-t} (t+2)^2 u e_2(-u) dt,

   (u e_1(-u) = 1 - e^{-u}, u e_2(-u) = 1 - e_1(-u), without cancellation at
   small u), each by Arb's rigorous integration on [0, L] and the rest
   bounded with |bracket| <= 1 on the real axis.  Both: the sum. */

#include "time/time.h"
#if CAPMOB_FLINT3
#include "flint/acb_calc.h"
#include "flint/arb_poly.h"
#else
#include "acb_calc.h"
#include "arb_poly.h"
#endif

typedef struct
{
    int what;                   /* TIME_KERNEL, TIME_STEP or TIME_INTEGRAL (as the mean) */
    arb_struct a;               /* tau/kappa */
}
planar_param_struct;

/* e^{-t} (t+2)^2 times t^3 e^{-u}, u e_1(-u) or u e_2(-u), u = a t^3: entire,
   so `order` needs no check */
static int
_integrand(acb_ptr out, const acb_t t, void *param, slong order, slong prec)
{
    const planar_param_struct *q = param;
    acb_t u, g, p;
    (void) order;
    acb_init(u); acb_init(g); acb_init(p);
    acb_pow_ui(p, t, 3, prec);
    acb_mul_arb(u, p, &q->a, prec);
    if (q->what == TIME_KERNEL)
    {
        acb_neg(g, u);
        acb_exp(g, g, prec);
        acb_mul(g, g, p, prec);
    }
    else
    {
        acb_neg(p, u);
        time_ej(g, p, q->what == TIME_STEP ? 1 : 2, prec);
        acb_mul(g, g, u, prec);
    }
    acb_add_ui(p, t, 2, prec);
    acb_sqr(p, p, prec);
    acb_mul(g, g, p, prec);
    acb_neg(p, t);
    acb_exp(p, p, prec);
    acb_mul(out, g, p, prec);
    acb_clear(u); acb_clear(g); acb_clear(p);
    return 0;
}

/* int_L^inf e^{-t} P(t) dt = e^{-L} sum_k P^{(k)}(L), P = (t+2)^2 or t^3 (t+2)^2 */
static void
_tail(mag_t r, int kernel, slong L, slong prec)
{
    arb_poly_t P;
    arb_t v, s;
    arb_poly_init(P); arb_init(v); arb_init(s);
    arb_poly_set_coeff_si(P, 0, 4);
    arb_poly_set_coeff_si(P, 1, 4);
    arb_poly_set_coeff_si(P, 2, 1);
    if (kernel)
        arb_poly_shift_left(P, P, 3);
    arb_zero(s);
    while (arb_poly_length(P) > 0)
    {
        arb_set_si(v, L);
        arb_poly_evaluate(v, P, v, prec);
        arb_add(s, s, v, prec);
        arb_poly_derivative(P, P, prec);
    }
    arb_set_si(v, -L);
    arb_exp(v, v, prec);
    arb_mul(s, s, v, prec);
    arb_get_mag(r, s);
    arb_poly_clear(P); arb_clear(v); arb_clear(s);
}

/* the bending part: what of TIME_KERNEL, TIME_STEP, TIME_INTEGRAL (the mean
   (1/tau) int_0^tau step), at tau/kappa = a (a = 0: the exact values 0, or
   the kernel's 240/kappa; tau_inf: the step's and the mean's -(15/16)(b/h)) */
static void
_bending(arb_t res, int what, const arb_t a, int tau_inf, const arb_t kappa, const arb_t bh, slong prec)
{
    if (tau_inf)
        what == TIME_KERNEL ? arb_zero(res) : arb_set_ui(res, 10);
    else if (arb_is_zero(a))
    {
        arb_zero(res);
        if (what == TIME_KERNEL)
            arb_set_ui(res, 240), arb_div(res, res, kappa, prec);
    }
    else
    {
        planar_param_struct q;
        acb_calc_integrate_opt_t opt;
        acb_t lo, hi, v;
        mag_t tol, t;
        slong L = prec + 32;
        acb_init(lo); acb_init(hi); acb_init(v); mag_init(tol); mag_init(t);
        q.what = what;
        arb_init(&q.a);
        arb_set(&q.a, a);
        acb_calc_integrate_opt_init(opt);
        acb_set_si(hi, L);
        mag_set_ui_2exp_si(tol, 1, -prec);
        acb_calc_integrate(v, _integrand, &q, lo, hi, prec, tol, opt, prec);
        _tail(t, what == TIME_KERNEL, L, prec);
        arb_set(res, acb_realref(v));                /* real on the real axis */
        arb_add_error_mag(res, t);
        if (what == TIME_KERNEL)
            arb_div(res, res, kappa, prec);
        arb_clear(&q.a);
        acb_clear(lo); acb_clear(hi); acb_clear(v); mag_clear(tol); mag_clear(t);
    }
    arb_mul(res, res, bh, prec);
    arb_mul_si(res, res, -3, prec);
    arb_mul_2exp_si(res, res, -5);
}

/* the shear part, as above: what of TIME_KERNEL, TIME_STEP, TIME_INTEGRAL */
static void
_shear(arb_t res, int what, const capmob_time_point_t p, const arb_t bh, slong prec)
{
    arb_t c, u, t;
    arb_init(c); arb_init(u); arb_init(t);
    arb_mul_si(c, bh, -9, prec);
    arb_mul_2exp_si(c, c, -4);
    if (p->tau_inf)
        arb_zero(u);                                 /* 1/(1+tau) */
    else
    {
        arb_set_fmpq(u, p->tau, prec);
        arb_add_ui(u, u, 1, prec);
        arb_inv(u, u, prec);
    }
    if (what == TIME_KERNEL)
        arb_pow_ui(t, u, 4, prec);
    else if (what == TIME_STEP)
    {
        arb_pow_ui(t, u, 3, prec);
        arb_sub_ui(t, t, 1, prec);
        arb_div_si(t, t, -3, prec);
    }
    else if (!p->tau_inf && fmpq_is_zero(p->tau))
        arb_zero(t);
    else
    {
        /* (1/3)(1 - (2 + tau)/(2 (1+tau)^2)) */
        if (p->tau_inf)
            arb_zero(t);
        else
        {
            arb_set_fmpq(t, p->tau, prec);
            arb_add_ui(t, t, 2, prec);
            arb_mul(t, t, u, prec);
            arb_mul(t, t, u, prec);
            arb_mul_2exp_si(t, t, -1);
        }
        arb_sub_ui(t, t, 1, prec);
        arb_div_si(t, t, -3, prec);
    }
    arb_mul(res, t, c, prec);
    arb_clear(c); arb_clear(u); arb_clear(t);
}

/* what of TIME_KERNEL, TIME_STEP, TIME_INTEGRAL for the point's membrane */
static void
_part(arb_t res, int what, const capmob_time_point_t p, slong prec)
{
    arb_t bh, a, kappa, t;
    arb_init(bh); arb_init(a); arb_init(kappa); arb_init(t);
    arb_set_fmpq(bh, p->b, prec);
    arb_set_fmpq(t, p->h, prec);
    arb_div(bh, bh, t, prec);
    arb_zero(res);
    if (p->model != CAPMOB_MODEL_BENDING)
        _shear(res, what, p, bh, prec);
    if (p->model != CAPMOB_MODEL_SHEAR)
    {
        /* kappa = 1 alone, 8 (1+C)/(3 EB) on shear's time scale */
        arb_one(kappa);
        if (p->model == CAPMOB_MODEL_BOTH)
        {
            arb_set_fmpq(kappa, p->C, prec);
            arb_add_ui(kappa, kappa, 1, prec);
            arb_mul_ui(kappa, kappa, 8, prec);
            time_arb_div_fmpq(kappa, kappa, p->EB, prec);
            arb_div_ui(kappa, kappa, 3, prec);
        }
        if (!p->tau_inf)
        {
            arb_set_fmpq(a, p->tau, prec);
            arb_div(a, a, kappa, prec);
        }
        _bending(t, what, a, p->tau_inf, kappa, bh, prec);
        arb_add(res, res, t, prec);
    }
    arb_clear(bh); arb_clear(a); arb_clear(kappa); arb_clear(t);
}

void
time_planar_value(arb_t res, int what, const capmob_time_point_t p, slong prec)
{
    arb_t step, avg;
    if (what == CAPMOB_TIME_KERNEL || what == CAPMOB_TIME_STEP)
    {
        _part(res, what == CAPMOB_TIME_KERNEL ? TIME_KERNEL : TIME_STEP, p, prec);
        return;
    }
    arb_init(step); arb_init(avg);
    _part(avg, TIME_INTEGRAL, p, prec);
    arb_add_ui(avg, avg, 1, prec);                   /* MSD/(2 D0 t) */
    if (what == CAPMOB_TIME_MSD)
        arb_set(res, avg);
    else if (p->tau_inf || fmpq_is_zero(p->tau))
        arb_one(res);
    else
    {
        /* d log MSD/d log tau = (1 + step)/(MSD/(2 D0 t)) */
        _part(step, TIME_STEP, p, prec);
        arb_add_ui(step, step, 1, prec);
        arb_div(res, step, avg, prec);
    }
    arb_clear(step); arb_clear(avg);
}
