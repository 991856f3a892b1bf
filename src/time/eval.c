/* The time domain, adaptive and certified (capmob.h, docs/time-domain.md):
   the sum over modes of the exact inverse transforms of mode.c, truncated at
   N with the proved tail of tail.c, the precision and N raised until the
   tolerance is met. */

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "time/time.h"

/* a direct sum of more modes than this is refused unless max_terms says
   otherwise (about 30 us a mode: a minute) */
#define TIME_DEFAULT_MAX_TERMS 2000000
/* past this many modes the sum is taken by Euler-Maclaurin (em.c) */
#define TIME_EM_MIN_TERMS 4096

static const char *names[CAPMOB_TIME_NUM] = { "self-kernel", "self-step", "self-msd", "self-msd-exponent" };

int
capmob_time_quantity_from_name(const char *name)
{
    int k;
    for (k = 0; k < CAPMOB_TIME_NUM; k++)
        if (!strcmp(name, names[k]))
            return k;
    return -1;
}

const char *
capmob_time_quantity_name(int what)
{
    return what >= 0 && what < CAPMOB_TIME_NUM ? names[what] : "unknown";
}

/* alpha = a0/s, alphaB = c0/s for the point's model (capmob.h) */
static void
_modes_from_point(time_modes_t M, const capmob_time_point_t p)
{
    fmpq_t a0, c0, B, h3;
    fmpq_init(a0); fmpq_init(c0); fmpq_init(B); fmpq_init(h3);
    fmpq_add_si(B, p->C, 1);
    fmpq_inv(B, B);
    fmpq_mul_2exp(B, B, 1);                          /* B = 2/(1+C) */
    fmpq_mul(h3, p->h, p->h);
    fmpq_mul(h3, h3, p->h);
    if (p->model != CAPMOB_MODEL_BENDING)
    {
        fmpq_mul(a0, B, p->h);
        fmpq_mul_2exp(a0, a0, 2);                    /* 4 B h */
    }
    if (p->model == CAPMOB_MODEL_BOTH)
    {
        fmpq_mul(c0, B, p->EB);
        fmpq_mul(c0, c0, h3);
        fmpq_mul_si(c0, c0, 6);                      /* 6 B E_B h^3 */
    }
    else if (p->model == CAPMOB_MODEL_BENDING && fmpq_sgn(p->EB) > 0)
    {
        fmpq_mul(c0, B, p->EB);                      /* the bending of EB alone, on */
        fmpq_mul(c0, c0, h3);                        /* the shear time scale */
        fmpq_mul_si(c0, c0, 6);
    }
    else if (p->model == CAPMOB_MODEL_BENDING)
        fmpq_mul_si(c0, h3, 32);                     /* 32 h^3, bending's own time scale */
    time_modes_set(M, p->C, a0, c0, p->h);
    fmpq_clear(a0); fmpq_clear(c0); fmpq_clear(B); fmpq_clear(h3);
}

/* 3b/4, the factor of every mode of the self-mobility series */
static void
_prefactor(arb_t f, const capmob_time_point_t p, slong prec)
{
    arb_set_fmpq(f, p->b, prec);
    arb_mul_si(f, f, 3, prec);
    arb_mul_2exp_si(f, f, -2);
}

/* the parts _value combines: the kernel; the step (for the step, the
   exponent, and the MSD at tau = inf); the step's integral (for the MSD and
   the exponent at finite tau) */
static int
_needs(int part, int what, int tau_inf)
{
    if (part == TIME_KERNEL)
        return what == CAPMOB_TIME_KERNEL;
    if (part == TIME_STEP)
        return what == CAPMOB_TIME_STEP || what == CAPMOB_TIME_MSD_EXPONENT || (what == CAPMOB_TIME_MSD && tau_inf);
    return (what == CAPMOB_TIME_MSD || what == CAPMOB_TIME_MSD_EXPONENT) && !tau_inf;
}

/* every mode n <= N has its poles in the left half-plane (decided exactly;
   the tail bound proves it for n > N); 0, or the first mode that does not */
static slong
_unstable_mode(const time_modes_t M, slong N)
{
    time_mode_t m;
    slong n, bad = 0;
    int stable;
    time_mode_init(m);
    for (n = 1; n <= N && bad == 0; n++)
    {
        time_mode_set(m, M, n);
        time_mode_kind(m, &stable);
        if (!stable)
            bad = n;
    }
    time_mode_clear(m);
    return bad;
}

/* the partial sums (3b/4) sum_{n<=N} y^n f_n(tau) of the step response and
   of its integral, or of the kernel; *unstable: the first mode whose poles
   are not all in the left half-plane, or 0 (decided on the way) */
static void
_sums(arb_t step, arb_t integral, arb_t kernel, slong *unstable, const time_modes_t M,
      const capmob_time_point_t p, int what, slong N, slong prec)
{
    time_mode_t m;
    arb_t tau, yn, y, t;
    slong n;
    int stable;
    time_mode_init(m);
    arb_init(tau); arb_init(yn); arb_init(y); arb_init(t);
    arb_set_fmpq(tau, p->tau, prec);
    arb_set_fmpq(y, M->y, prec);
    arb_one(yn);
    arb_zero(step); arb_zero(integral); arb_zero(kernel);
    *unstable = 0;
    for (n = 1; n <= N; n++)
    {
        arb_mul(yn, yn, y, prec);
        time_mode_set(m, M, n);
        time_mode_kind(m, &stable);
        if (!stable && *unstable == 0)
            *unstable = n;
        if (what == CAPMOB_TIME_KERNEL)
        {
            time_mode_response(t, m, TIME_KERNEL, tau, p->tau_inf, prec);
            arb_addmul(kernel, t, yn, prec);
            continue;
        }
        time_mode_response(t, m, TIME_STEP, tau, p->tau_inf, prec);
        arb_addmul(step, t, yn, prec);
        if (what != CAPMOB_TIME_STEP && !p->tau_inf)
        {
            time_mode_response(t, m, TIME_INTEGRAL, tau, 0, prec);
            arb_addmul(integral, t, yn, prec);
        }
    }
    _prefactor(t, p, prec);
    arb_mul(step, step, t, prec);
    arb_mul(integral, integral, t, prec);
    arb_mul(kernel, kernel, t, prec);
    time_mode_clear(m);
    arb_clear(tau); arb_clear(yn); arb_clear(y); arb_clear(t);
}

/* Near the plane (em.c): to the partial sums of modes n < N0 add those of
   n = N0..X by Euler-Maclaurin, each aimed at goal (before the factor 3b/4);
   1 when every part was proved */
static int
_sums_em(arb_t step, arb_t integral, arb_t kernel, slong *evals, const time_modes_t M,
         const capmob_time_point_t p, int what, slong N0, slong X, const mag_t goal, slong prec)
{
    arb_t tau, t, f;
    slong ev;
    int ok = 1, k;
    arb_ptr out[3];
    arb_init(tau); arb_init(t); arb_init(f);
    arb_set_fmpq(tau, p->tau, prec);
    out[TIME_KERNEL] = kernel; out[TIME_STEP] = step; out[TIME_INTEGRAL] = integral;
    _prefactor(f, p, prec);
    *evals = 0;
    for (k = 0; k < 3 && ok; k++)
    {
        if (!_needs(k, what, p->tau_inf))
            continue;
        ok = time_em_sum(t, &ev, M, k, tau, p->tau_inf, N0, X, goal, prec);
        *evals += ev;
        arb_mul(t, t, f, prec);
        arb_add(out[k], out[k], t, prec);
    }
    arb_clear(tau); arb_clear(t); arb_clear(f);
    return ok;
}

/* the value at N terms and precision prec, the tail included; *tail its
   part; *unstable as in _sums (0 where the value does not rest on the
   poles' stability) */
static int
_value(arb_t res, mag_t tail, slong *unstable, slong *evals, const time_modes_t M, const capmob_time_point_t p,
       int what, slong N, slong X, const mag_t goal, slong prec)
{
    arb_t step, integral, kernel, t;
    mag_t tb;
    int ok = 1;
    arb_init(step); arb_init(integral); arb_init(kernel); arb_init(t);
    mag_init(tb);
    *evals = 0;
    time_tail_bound(tb, M, what == CAPMOB_TIME_KERNEL ? TIME_KERNEL : TIME_STEP, FLINT_MAX(N, X), prec);
    _prefactor(t, p, prec);
    arb_get_mag(tail, t);
    mag_mul(tail, tail, tb);                         /* (3b/4) sum_{n>N} ... */
    *unstable = 0;
    if ((what == CAPMOB_TIME_MSD || what == CAPMOB_TIME_MSD_EXPONENT)
        && !p->tau_inf && fmpq_is_zero(p->tau))
    {
        arb_one(res);                                /* MSD = 2 D0 t at t = 0; exponent 1 */
        mag_zero(tail);
        goto cleanup;
    }
    if ((what == CAPMOB_TIME_STEP && !p->tau_inf && fmpq_is_zero(p->tau))
        || (what == CAPMOB_TIME_KERNEL && p->tau_inf))
    {
        /* every mode is 0 there; at tau = inf because the poles are stable,
           which the tail bound proves for n > N and _unstable_mode for n <= N */
        if (mag_is_inf(tail))
            arb_indeterminate(res);
        else
            arb_zero(res), mag_zero(tail);
        if (p->tau_inf)
            *unstable = _unstable_mode(M, N);
        goto cleanup;
    }
    if (what == CAPMOB_TIME_MSD_EXPONENT && p->tau_inf)
    {
        /* MSD ~ (1 + dmu(0)) 2 D0 t, the poles being stable (as above) */
        if (mag_is_inf(tail))
            arb_indeterminate(res);
        else
            arb_one(res), mag_zero(tail);
        *unstable = _unstable_mode(M, N);
        goto cleanup;
    }
    _sums(step, integral, kernel, unstable, M, p, what, N, prec);
    if (X > N)
        ok = _sums_em(step, integral, kernel, evals, M, p, what, N + 1, X, goal, prec);
    if (what == CAPMOB_TIME_KERNEL)
        arb_swap(res, kernel);
    else
    {
        /* every part of step and of integral/tau has the tail of the step */
        arb_add_error_mag(step, tail);
        if (what == CAPMOB_TIME_STEP)
            arb_swap(res, step);
        else
        {
            if (p->tau_inf)
                arb_set(integral, step);             /* (1/tau) int_0^tau step -> step(inf) */
            else
            {
                arb_set_fmpq(t, p->tau, prec);
                arb_div(integral, integral, t, prec);
                arb_add_error_mag(integral, tail);
            }
            arb_add_ui(integral, integral, 1, prec);
            if (what == CAPMOB_TIME_MSD)
                arb_swap(res, integral);
            else
            {
                arb_add_ui(step, step, 1, prec);
                arb_div(res, step, integral, prec);
            }
        }
    }
    if (what == CAPMOB_TIME_KERNEL)
        arb_add_error_mag(res, tail);
cleanup:
    arb_clear(step); arb_clear(integral); arb_clear(kernel); arb_clear(t);
    mag_clear(tb);
    return ok;
}

/* the first N: where y^N reaches the tolerance, plus room for the
   polynomial factors */
static slong
_first_N(const time_modes_t M, const capmob_tol_t tol)
{
    double bits = fmpq_sgn(tol->rel_tol) > 0 ? -_capmob_fmpq_log2(tol->rel_tol) : 0;
    double ly = -_capmob_fmpq_log2(M->y), n;
    if (fmpq_sgn(tol->abs_tol) > 0)
        bits = FLINT_MAX(bits, -_capmob_fmpq_log2(tol->abs_tol));
    n = (FLINT_MAX(bits, 10) + 8) / ly + 16;
    return n > 4e18 ? WORD_MAX / 2 : (slong) n;
}

int
capmob_time_eval(arb_t res, capmob_info_t info, int what, const capmob_time_point_t p, const capmob_tol_t tol)
{
    time_modes_t M;
    mag_t tail, thr;
    acb_t z;
    mag_t goal;
    slong N, prec, max_terms, max_prec, bad, N_first, prec_first, N_prev = -1, tol_bits;
    mag_t rad_prev;                                  /* half the radius before a precision doubling */
    int status = CAPMOB_ERR_TOLERANCE, use_em;
    arb_indeterminate(res);
    info->terms = 0;
    info->prec = 0;
    info->method = CAPMOB_METHOD_DIRECT;
    if (what < 0 || what >= CAPMOB_TIME_NUM)
        return snprintf(info->reason, sizeof(info->reason), "unknown time-domain quantity"), CAPMOB_ERR_INPUT;
    if (capmob_time_point_check(p, info->reason, sizeof(info->reason)) != CAPMOB_OK)
        return CAPMOB_ERR_INPUT;
    max_terms = tol->max_terms > 0 ? tol->max_terms : TIME_DEFAULT_MAX_TERMS;
    max_prec = capmob_tol_max_prec(tol);
    time_modes_init(M);
    mag_init(tail); mag_init(thr); acb_init(z); mag_init(goal); mag_init(rad_prev);
    _modes_from_point(M, p);
    N = _first_N(M, tol);
    /* the tolerance's bits, plus the guard of the method: the direct sum
       32 + log2 N (its rounding grows with the N terms); Euler-Maclaurin
       rounds over a few thousand evaluations, not N terms, and takes 28,
       which keep 30 digits within 128 bits (two limbs, where 151 were
       three: a third less a multiplication), its radius 100-250 times
       inside the tolerance at b = 1e-6 */
    tol_bits = fmpq_sgn(tol->rel_tol) > 0 ? (slong) -_capmob_fmpq_log2(tol->rel_tol) : 64;
    prec = FLINT_MAX(64, tol_bits + 32 + (slong) log2((double) FLINT_MIN(N, max_terms) + 1));
    N_first = N;
    prec_first = prec;
    use_em = N > TIME_EM_MIN_TERMS && tol->method != CAPMOB_METHOD_DIRECT;
    if (use_em)
        prec = FLINT_MAX(64, tol_bits + 28);
    for (;;)
    {
        slong N0 = 0, X = 0, evals = 0;
        if (use_em)
        {
            /* the direct sum to N0 - 1, Euler-Maclaurin from N0 to N, the
               remainder aimed at 2^{24-prec} of the sum's scale 4/(3b) */
            N0 = prec / 4 + 32;
            X = 2 * N;                               /* X costs log X: no rerun for the tail */
            _prefactor(acb_realref(z), p, 64);       /* z is scratch until the pass */
            arb_get_mag_lower(goal, acb_realref(z));
            mag_inv(goal, goal);
            mag_mul_2exp_si(goal, goal, 24 - prec);
            if (!_value(res, tail, &bad, &evals, M, p, what, N0 - 1, X, goal, prec))
            {
                use_em = 0;                          /* not proved: the direct sum, */
                N = N_first;                         /* from the start */
                prec = prec_first;
                continue;
            }
            if (bad == 0 && !time_stable_from(M, N0, prec))
                bad = -1;
        }
        else if (N > max_terms)
        {
            snprintf(info->reason, sizeof(info->reason),
                     "the time-domain sum needs more than %ld modes (max_terms) at this tolerance (h = %g): "
                     "raise --max-terms, or ask for fewer digits", (long) max_terms, fmpq_get_d(p->h));
            break;
        }
        else
            _value(res, tail, &bad, &evals, M, p, what, N, 0, goal, prec);
        info->terms = use_em ? N0 - 1 + evals : N;
        info->method = use_em ? CAPMOB_METHOD_EULER_MACLAURIN : CAPMOB_METHOD_DIRECT;
        info->prec = prec;
        mag_set(info->tail, tail);
        acb_set_arb(z, res);
        if (capmob_tol_met(z, tol, prec))
        {
            if (bad == 0)
                status = CAPMOB_OK;
            else if (bad < 0)
                snprintf(info->reason, sizeof(info->reason), "the poles of the modes past %ld are not proved "
                         "to lie in the left half-plane (docs/time-domain.md)", (long) (N0 - 1)),
                status = CAPMOB_ERR_SINGULAR;
            else
                snprintf(info->reason, sizeof(info->reason), "mode %ld has a pole with a real part >= 0: "
                         "no decaying response (docs/time-domain.md)", (long) bad), status = CAPMOB_ERR_SINGULAR;
            break;
        }
        /* the tail is what is too wide when it is more than a quarter of
           the threshold (the exponent's radius is several times its parts'
           tails), or when doubling the precision did not halve the radius */
        _capmob_tol_threshold(thr, z, tol, prec);
        mag_mul_2exp_si(thr, thr, -2);
        if (mag_is_inf(tail) || mag_cmp(tail, thr) > 0
            || (N == N_prev && mag_cmp(arb_radref(res), rad_prev) > 0))
        {
            N_prev = -1;
            N = N + N / 2 + 16;
        }
        else if (prec < max_prec)
        {
            /* Euler-Maclaurin aims at 2^{24-prec} of the sum's scale: a
               value far below the scale (a kernel decayed at tau = 10)
               misses by the bits between them, and the bits missed plus 16
               (at most a doubling) are what the next pass needs; the
               direct sum doubles */
            slong next = 2 * prec;
            if (use_em && arb_is_finite(res) && !mag_is_zero(thr))
            {
                /* a miss at or below 0 is a radius just above the
                   threshold (the log2 are approximate): 16 bits, not a
                   doubling (shear with bending at b = 1e-6, tau = 1e-3
                   missed by 1.3 times and took 254 bits where 143 do) */
                double miss = mag_get_d_log2_approx(arb_radref(res)) - mag_get_d_log2_approx(thr) - 2;
                if (miss < prec)
                    next = prec + (slong) FLINT_MAX(miss, 0) + 16;
            }
            next = FLINT_MIN(FLINT_MIN(next, 2 * prec), max_prec);   /* the last pass at max_prec itself */
            N_prev = N;
            mag_mul_2exp_si(rad_prev, arb_radref(res), -(next - prec) / 2);
            prec = next;
        }
        else
        {
            snprintf(info->reason, sizeof(info->reason),
                     "the tolerance is not met at %ld bits (max_prec) with %ld modes", (long) prec, (long) N);
            break;
        }
    }
    time_modes_clear(M);
    mag_clear(tail); mag_clear(thr); acb_clear(z); mag_clear(goal); mag_clear(rad_prev);
    return status;
}

int
capmob_time_planar(arb_t res, capmob_info_t info, int what, const capmob_time_point_t p, const capmob_tol_t tol)
{
    acb_t z;
    slong prec, max_prec;
    int status = CAPMOB_ERR_TOLERANCE;
    arb_indeterminate(res);
    info->terms = 0;
    info->method = CAPMOB_METHOD_FRACTION;
    if (what < 0 || what >= CAPMOB_TIME_NUM)
        return snprintf(info->reason, sizeof(info->reason), "unknown time-domain quantity"), CAPMOB_ERR_INPUT;
    if (capmob_time_point_check(p, info->reason, sizeof(info->reason)) != CAPMOB_OK)
        return CAPMOB_ERR_INPUT;
    acb_init(z);
    /* from the tolerance's bits (the bending integrals cost with prec), up
       to max_prec */
    max_prec = capmob_tol_max_prec(tol);
    prec = (slong) (fmpq_sgn(tol->rel_tol) > 0 ? -_capmob_fmpq_log2(tol->rel_tol) : 64) + 16;
    for (prec = FLINT_MIN(FLINT_MAX(prec, 64), max_prec); prec <= max_prec; prec *= 2)
    {
        time_planar_value(res, what, p, prec + 32);
        info->prec = prec + 32;
        acb_set_arb(z, res);
        if (capmob_tol_met(z, tol, prec))
        {
            status = CAPMOB_OK;
            break;
        }
    }
    if (status != CAPMOB_OK)
        snprintf(info->reason, sizeof(info->reason), "the tolerance is not met at %ld bits (max_prec)",
                 (long) max_prec);
    mag_zero(info->tail);
    acb_clear(z);
    return status;
}

int
capmob_time_spectrum(acb_ptr poles, acb_ptr residues, slong *npoles, int *real, slong n,
                     const capmob_time_point_t p, slong prec)
{
    time_modes_t M;
    time_mode_t m;
    arb_t f, y;
    int kind, stable, k;
    *npoles = 0;
    *real = 0;
    if (n < 1 || n > CAPMOB_MAX_TERMS_LIMIT)
        return CAPMOB_ERR_INPUT;
    if (capmob_time_point_check(p, NULL, 0) != CAPMOB_OK)
        return CAPMOB_ERR_INPUT;
    time_modes_init(M); time_mode_init(m); arb_init(f); arb_init(y);
    _modes_from_point(M, p);
    time_mode_set(m, M, n);
    kind = time_mode_kind(m, &stable);
    *npoles = time_mode_poles(poles, residues, m, prec);
    *real = kind != TIME_POLES_COMPLEX;
    /* the residues of dmu(s)/mu0: times (3b/4) x^{2n} */
    arb_set_fmpq(y, M->y, prec);
    arb_pow_ui(y, y, n, prec);
    _prefactor(f, p, prec);
    arb_mul(f, f, y, prec);
    for (k = 0; k < *npoles; k++)
        acb_mul_arb(residues + k, residues + k, f, prec);
    time_modes_clear(M); time_mode_clear(m); arb_clear(f); arb_clear(y);
    return stable ? CAPMOB_OK : CAPMOB_ERR_SINGULAR;
}
