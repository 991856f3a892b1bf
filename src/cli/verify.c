/* capmob verify REFERENCE.csv CANDIDATE.csv [--rel-tol X] [--abs-tol X] [--max-ulps U]

   Checks another implementation's output against a certified table.  Rows are
   joined on the reference's input columns (all the columns before `re`), whose
   values are compared as exact numbers (0.1 matches 1/10); the candidate's
   values are taken by column name (`re`, `im`).  For each value the error
   against the exact value is enclosed using the reference ball:
       |c - exact| <= |c - mid| + rad,   |c - exact| >= |c - mid| - rad,
   and a value passes when the upper bound is within
   max(abs_tol, rel_tol |z|) (|z| the modulus of the reference, taken from
   below) and, with --max-ulps, within U ulps of the candidate's double.
   A value that the reference cannot decide (the lower bound within, the upper
   bound beyond) fails with that reason.  Exit status: 0 all pass; 1 any value
   beyond the tolerance, a missing row, or an unmatched row; 2 bad usage or
   unreadable files.  docs/verify.md. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "io/ball.h"
#include "io/csv.h"

#define WORST 5

typedef struct
{
    char *key;
    size_t row;
}
keyrow_t;

static int
_cmp_key(const void *a, const void *b)
{
    return strcmp(((const keyrow_t *) a)->key, ((const keyrow_t *) b)->key);
}

/* canonical form of one input value: exact rationals as p/q, "re,im" pairs
   component-wise, anything else (inf, pi/2) as written */
static void
_canon(char *out, size_t len, const char *v)
{
    fmpq_t q;
    char m[64], *s;
    const char *comma = strchr(v, ',');
    fmpq_init(q);
    if (comma != NULL)
    {
        char a[256], b[256];
        size_t la = FLINT_MIN((size_t) (comma - v), sizeof(a) - 1);
        memcpy(a, v, la);
        a[la] = '\0';
        _canon(b, sizeof(b), a);
        _canon(a, sizeof(a), comma + 1);
        snprintf(out, len, "%s,%s", b, a);
    }
    else if (capmob_parse_rational(q, v, m, sizeof(m)) == 0)
    {
        s = fmpq_get_str(NULL, 10, q);
        snprintf(out, len, "%s", s);
        flint_free(s);
    }
    else
        snprintf(out, len, "%s", v);
    fmpq_clear(q);
}

static char *
_row_key(const csv_table_t *t, size_t row, const long *cols, size_t ncols)
{
    size_t k, used = 0, cap = 256;
    char *key = io_malloc(cap), part[600];
    key[0] = '\0';
    for (k = 0; k < ncols; k++)
    {
        size_t l;
        _canon(part, sizeof(part), t->cell[row][cols[k]]);
        l = strlen(part);
        if (used + l + 2 > cap)
            key = io_realloc(key, cap = 2 * (used + l + 2));
        memcpy(key + used, part, l);
        used += l;
        key[used++] = ';';
        key[used] = '\0';
    }
    return key;
}

static double
_mag_d_lower(const mag_t m)
{
    arf_t t;
    double d;
    arf_init(t);
    arf_set_mag(t, m);
    d = arf_get_d(t, ARF_RND_DOWN);
    arf_clear(t);
    return d;
}

typedef struct
{
    double rel, ulps;
    size_t row;
}
worst_t;

static void
_usage(FILE *f)
{
    fprintf(f,
        "usage: capmob verify REFERENCE.csv CANDIDATE.csv [--rel-tol X] [--abs-tol X] [--max-ulps U]\n"
        "                     [--declined-ok] [--allow-uncertified]\n"
        "  REFERENCE: a certified table (capmob run or sweep): inputs, then re,re_rad,im,im_rad,...\n"
        "  CANDIDATE: any CSV with the same input columns and columns re, im (decimal or %%a)\n"
        "  passes when every value is within max(abs_tol, rel_tol |z|) of the exact value\n"
        "  (default rel_tol 1e-12) and, with --max-ulps, within U ulps; exit 1 otherwise.\n"
        "  --declined-ok: a value whose own estimate (the candidate's re_rad, im_rad) is above\n"
        "  the tolerance is declined, not failed, if that estimate covers its actual error.\n"
        "  --allow-uncertified: accept a reference whose rows are not certified (certified = 0,\n"
        "  written by --engine mpfr or double); refused otherwise.\n"
        "  Exit 2 for a malformed file: an empty table, a column twice, a reference cell that\n"
        "  is not a number, a candidate cell that is not a number (nan and inf are values, and fail).\n");
}

static const char *vname[2] = { "re", "im" }, *rname[2] = { "re_rad", "im_rad" };

/* Everything one verification reads and counts. */
typedef struct
{
    const char *rpath, *cpath;
    fmpq_t rel_tol, abs_tol;
    double max_ulps;            /* < 0: not limited */
    int declined_ok, allow_uncertified;
    csv_table_t ref, cand;
    long icols_r[64], icols_c[64], vr[2], vrad[2], vc[2], vcr[2];
    size_t nin;
    keyrow_t *keys;             /* the reference rows sorted by their inputs */
    int *seen;
    worst_t worst[2], *rows_worst;
    size_t compared, missing, unmatched, dup, bad_values, undecided, declined, dishonest;
    slong prec;
}
verify_t;

static void
_verify_init(verify_t *V)
{
    memset(V, 0, sizeof(*V));
    fmpq_init(V->rel_tol); fmpq_init(V->abs_tol);
    fmpq_set_si(V->rel_tol, 1, 1000000000000);
    V->max_ulps = -1;
    V->vcr[0] = V->vcr[1] = -1;
    V->worst[0].row = V->worst[1].row = (size_t) -1;
    V->prec = 256;
}

static void
_verify_clear(verify_t *V)
{
    size_t i;
    if (V->keys != NULL)
        for (i = 0; i < V->ref.nrows; i++)
            free(V->keys[i].key);
    free(V->keys);
    free(V->seen);
    free(V->rows_worst);
    csv_free(&V->ref);
    csv_free(&V->cand);
    fmpq_clear(V->rel_tol); fmpq_clear(V->abs_tol);
}

/* --rel-tol, --abs-tol or --max-ulps with its value */
static int
_verify_tol_option(verify_t *V, const char *a, const char *v, char *msg, size_t len)
{
    char m[200];
    if (!strcmp(a, "--max-ulps"))
    {
        char *end;
        V->max_ulps = strtod(v, &end);
        if (*end != '\0' || !(V->max_ulps >= 0) || !isfinite(V->max_ulps))
            return snprintf(msg, len, "option '--max-ulps': '%s' is not a number >= 0", v), -1;
    }
    else
    {
        fmpq *q = a[2] == 'r' ? V->rel_tol : V->abs_tol;
        if (capmob_parse_rational(q, v, m, sizeof(m)) != 0 || fmpq_sgn(q) < 0)
            return snprintf(msg, len, "option '%s': '%s' is not a number >= 0", a, v), -1;
    }
    return 0;
}

/* 0: parsed; 1: --help printed; 2: usage printed (exit 2); -1: error */
static int
_verify_args(verify_t *V, int argc, char **argv, char *msg, size_t len)
{
    int i;
    for (i = 2; i < argc; i++)
    {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
            return _usage(stdout), 1;
        if (!strcmp(a, "--rel-tol") || !strcmp(a, "--abs-tol") || !strcmp(a, "--max-ulps"))
        {
            if (i + 1 >= argc)
                return snprintf(msg, len, "option '%s' needs a value", a), -1;
            if (_verify_tol_option(V, a, argv[++i], msg, len) != 0)
                return -1;
        }
        else if (!strcmp(a, "--declined-ok"))
            V->declined_ok = 1;
        else if (!strcmp(a, "--allow-uncertified"))
            V->allow_uncertified = 1;
        else if (a[0] == '-' && a[1] == '-')
            return snprintf(msg, len, "unknown option '%s'", a), -1;
        else if (V->rpath == NULL)
            V->rpath = a;
        else if (V->cpath == NULL)
            V->cpath = a;
        else
            return snprintf(msg, len, "too many files: '%s'", a), -1;
    }
    if (V->cpath == NULL)
        return _usage(stderr), 2;
    return 0;
}

/* the reference's layout: inputs, then re, re_rad, im, im_rad; the
   candidate's columns of the same names */
static int
_verify_layout(verify_t *V, char *msg, size_t len)
{
    size_t j;
    for (j = 0; j < 2; j++)
    {
        V->vr[j] = csv_column(&V->ref, vname[j]);
        V->vrad[j] = csv_column(&V->ref, rname[j]);
        V->vc[j] = csv_column(&V->cand, vname[j]);
        if (V->declined_ok && (V->vcr[j] = csv_column(&V->cand, rname[j])) < 0)
            return snprintf(msg, len, "%s: --declined-ok needs the candidate's column '%s'", V->cpath, rname[j]), -1;
        if (V->vr[j] < 0 || V->vrad[j] < 0)
            return snprintf(msg, len, "%s: not a certified table (no column '%s' or '%s')", V->rpath,
                            vname[j], rname[j]), -1;
        if (V->vc[j] < 0)
            return snprintf(msg, len, "%s: no column '%s'", V->cpath, vname[j]), -1;
    }
    for (j = 0; j < (size_t) V->vr[0] && V->nin < 64; j++)
    {
        V->icols_r[V->nin] = j;
        V->icols_c[V->nin] = csv_column(&V->cand, V->ref.header[j]);
        if (V->icols_c[V->nin] < 0)
            return snprintf(msg, len, "%s: no input column '%s' (the reference's inputs are the columns before 're')",
                            V->cpath, V->ref.header[j]), -1;
        V->nin++;
    }
    return 0;
}

/* A table either file holds: some rows, and no column name twice (a second
   `re` would be ignored). */
static int
_verify_shape(const csv_table_t *t, const char *path, char *msg, size_t len)
{
    size_t a, b;
    if (t->nrows == 0)
        return snprintf(msg, len, "%s: no rows (only a header): nothing to verify", path), -1;
    for (a = 0; a < t->ncols; a++)
        for (b = a + 1; b < t->ncols; b++)
            if (!strcmp(t->header[a], t->header[b]))
                return snprintf(msg, len, "%s: the column '%s' appears twice (columns %zu and %zu)", path,
                                t->header[a], a + 1, b + 1), -1;
    return 0;
}

/* every reference value and radius a number, every row certified (unless
   --allow-uncertified); every candidate value a number or a non-finite
   double (nan, inf: a value, which then fails), not text */
static int
_verify_cells(const verify_t *V, char *msg, size_t len)
{
    long cert = csv_column(&V->ref, "certified");
    arb_t x;
    size_t i;
    int j, bad = 0;
    arb_init(x);
    for (i = 0; i < V->ref.nrows && !bad; i++)
    {
        for (j = 0; j < 4 && !bad; j++)
        {
            long c = j < 2 ? V->vr[j] : V->vrad[j - 2];
            if (!io_parse_number(x, NULL, V->ref.cell[i][c], 1, V->prec))
                bad = snprintf(msg, len, "%s: row %zu, column '%s': '%s' is not a number", V->rpath, i + 2,
                               V->ref.header[c], V->ref.cell[i][c]) > 0;
        }
        if (!bad && cert >= 0 && strcmp(V->ref.cell[i][cert], "1") && !V->allow_uncertified)
            bad = snprintf(msg, len, "%s: row %zu is not certified (certified = %s: an estimating engine's "
                           "table); use --allow-uncertified to compare with it anyway", V->rpath, i + 2,
                           V->ref.cell[i][cert]) > 0;
    }
    for (i = 0; i < V->cand.nrows && !bad; i++)
        for (j = 0; j < 2 && !bad; j++)
        {
            const char *s = V->cand.cell[i][V->vc[j]];
            char *end;
            if (!io_parse_number(x, NULL, s, 1, V->prec) && (strtod(s, &end), *s == '\0' || *end != '\0'))
                bad = snprintf(msg, len, "%s: row %zu, column '%s': '%s' is not a number", V->cpath, i + 2,
                               vname[j], s) > 0;
        }
    arb_clear(x);
    return bad ? -1 : 0;
}

/* the reference rows sorted by their canonical inputs, for the join */
static void
_verify_keys(verify_t *V)
{
    size_t i;
    V->keys = io_malloc((V->ref.nrows + 1) * sizeof(keyrow_t));
    V->seen = io_calloc(V->ref.nrows + 1, sizeof(int));
    V->rows_worst = io_calloc(V->ref.nrows + 1, sizeof(worst_t));
    for (i = 0; i < V->ref.nrows; i++)
    {
        V->keys[i].key = _row_key(&V->ref, i, V->icols_r, V->nin);
        V->keys[i].row = i;
    }
    qsort(V->keys, V->ref.nrows, sizeof(keyrow_t), _cmp_key);
}

/* The tolerance of reference row r, max(abs_tol, rel_tol |z|): thr from
   below (|z| from below: a pass is proved) and thu from above (a value whose
   error is proved above thu fails; between them the reference is too coarse
   to decide).  zl, a lower bound of |z|, for the relative error. */
static void
_verify_threshold(mag_t thr, mag_t thu, mag_t zl, const verify_t *V, size_t r)
{
    arb_t zr[2], rad, z, t;
    mag_t zu, a;
    int j;
    arb_init(zr[0]); arb_init(zr[1]); arb_init(rad); arb_init(z); arb_init(t);
    mag_init(zu); mag_init(a);
    for (j = 0; j < 2; j++)
    {
        io_parse_number(zr[j], NULL, V->ref.cell[r][V->vr[j]], 1, V->prec);
        io_parse_number(rad, NULL, V->ref.cell[r][V->vrad[j]], 1, V->prec);
        arb_add_error(zr[j], rad);
    }
    arb_hypot(z, zr[0], zr[1], V->prec);
    arb_get_mag_lower(zl, z);
    arb_get_mag(zu, z);
    arb_set_fmpq(t, V->abs_tol, V->prec);
    arb_get_mag_lower(thr, t);
    arb_get_mag(thu, t);
    arb_set_fmpq(t, V->rel_tol, V->prec);
    arb_get_mag_lower(a, t);
    mag_mul_lower(a, a, zl);
    mag_max(thr, thr, a);
    arb_get_mag(a, t);
    mag_mul(a, a, zu);
    mag_max(thu, thu, a);
    arb_clear(zr[0]); arb_clear(zr[1]); arb_clear(rad); arb_clear(z); arb_clear(t);
    mag_clear(zu); mag_clear(a);
}

/* --declined-ok: the candidate's own estimate above the tolerance declines
   the value (as eval --engine double refuses); no failure if the estimate
   covers the actual error (lo, its lower bound).  1 when declined. */
static int
_verify_declined(verify_t *V, size_t i, int j, const mag_t thr, const mag_t lo)
{
    arb_t cr;
    mag_t crm;
    int declined = 0;
    arb_init(cr); mag_init(crm);
    if (io_parse_number(cr, NULL, V->cand.cell[i][V->vcr[j]], 1, V->prec))
    {
        arb_get_mag(crm, cr);
        if (mag_cmp(crm, thr) > 0)
        {
            arb_get_mag_lower(crm, cr);
            V->declined++;
            declined = 1;
            if (mag_cmp(lo, crm) > 0 && ++V->dishonest <= WORST)
                fprintf(stdout, "row %zu, %s: declined with estimate %s, but the error is at least %.3g\n",
                        i + 2, vname[j], V->cand.cell[i][V->vcr[j]], mag_get_d(lo));
        }
    }
    arb_clear(cr); mag_clear(crm);
    return declined;
}

/* value j (re or im) of candidate row i against reference row r */
static void
_verify_value(verify_t *V, size_t i, size_t r, int j, const mag_t thr, const mag_t thu, const mag_t zl)
{
    arb_t mid, rad, c, e;
    mag_t up, lo, a;
    double d, ulp, rel, ulps;
    int ex;
    arb_init(mid); arb_init(rad); arb_init(c); arb_init(e);
    mag_init(up); mag_init(lo); mag_init(a);
    if (!io_parse_number(c, &d, V->cand.cell[i][V->vc[j]], 1, V->prec))
    {
        if (++V->bad_values <= WORST)
            fprintf(stdout, "row %zu, %s: '%s' is not a finite number\n", i + 2, vname[j], V->cand.cell[i][V->vc[j]]);
        goto cleanup;
    }
    io_parse_number(mid, NULL, V->ref.cell[r][V->vr[j]], 1, V->prec);
    io_parse_number(rad, NULL, V->ref.cell[r][V->vrad[j]], 1, V->prec);
    arb_sub(e, c, mid, V->prec);
    arb_abs(e, e);
    arb_get_mag(up, e);
    arb_get_mag(a, rad);
    mag_add(up, up, a);                       /* >= |c - exact| */
    arb_get_mag_lower(lo, e);
    mag_sub_lower(lo, lo, a);                 /* <= |c - exact| */
    frexp(d, &ex);
    ulp = d == 0 ? ldexp(1.0, -1074) : ldexp(1.0, ex - 53);
    rel = mag_is_zero(zl) ? (mag_is_zero(up) ? 0 : INFINITY) : mag_get_d(up) / _mag_d_lower(zl);
    ulps = mag_get_d(up) / ulp;
    if (V->declined_ok && _verify_declined(V, i, j, thr, lo))
        goto cleanup;
    if (!(mag_cmp(up, thr) <= 0 && (V->max_ulps < 0 || ulps <= V->max_ulps)))
    {
        /* proved beyond, or undecided because the reference is too coarse */
        if (mag_cmp(lo, thu) <= 0 && (V->max_ulps < 0 || _mag_d_lower(lo) / ulp <= V->max_ulps))
            V->undecided++;
        else
            V->bad_values++;
        if (V->bad_values + V->undecided <= WORST)
            fprintf(stdout, "row %zu, %s: candidate %s, reference %s +/- %s: error <= %.3g relative, %.3g ulps%s\n",
                    i + 2, vname[j], V->cand.cell[i][V->vc[j]], V->ref.cell[r][V->vr[j]], V->ref.cell[r][V->vrad[j]],
                    rel, ulps, mag_cmp(lo, thr) <= 0 ? " (reference too coarse to decide)" : "");
    }
    if (rel > V->worst[j].rel || V->worst[j].row == (size_t) -1)
        V->worst[j].rel = rel, V->worst[j].ulps = ulps, V->worst[j].row = r;
    if (rel > V->rows_worst[r].rel)
        V->rows_worst[r].rel = rel, V->rows_worst[r].ulps = ulps;
cleanup:
    arb_clear(mid); arb_clear(rad); arb_clear(c); arb_clear(e);
    mag_clear(up); mag_clear(lo); mag_clear(a);
}

/* candidate row i: joined to its reference row, both values compared */
static void
_verify_row(verify_t *V, size_t i)
{
    keyrow_t probe, *hit;
    mag_t thr, thu, zl;
    size_t r;
    int j;
    probe.key = _row_key(&V->cand, i, V->icols_c, V->nin);
    hit = bsearch(&probe, V->keys, V->ref.nrows, sizeof(keyrow_t), _cmp_key);
    free(probe.key);
    if (hit == NULL)
    {
        if (V->unmatched++ < WORST)
            fprintf(stdout, "unmatched candidate row %zu: its inputs are not in the reference\n", i + 2);
        return;
    }
    r = hit->row;
    if (V->seen[r]++)
    {
        V->dup++;
        return;
    }
    V->compared++;
    mag_init(thr); mag_init(thu); mag_init(zl);
    _verify_threshold(thr, thu, zl, V, r);
    for (j = 0; j < 2; j++)
        _verify_value(V, i, r, j, thr, thu, zl);
    mag_clear(thr); mag_clear(thu); mag_clear(zl);
}

/* a reference row's inputs as key=value */
static void
_print_inputs(const verify_t *V, size_t row)
{
    size_t k;
    for (k = 0; k < V->nin; k++)
        printf("%s%s=%s", k ? " " : "", V->ref.header[V->icols_r[k]], V->ref.cell[row][V->icols_r[k]]);
}

/* the worst rows, by their worse part */
static void
_verify_worst_rows(verify_t *V)
{
    size_t shown = 0, i;
    printf("worst rows:\n");
    while (shown < WORST && shown < V->compared)
    {
        size_t best = (size_t) -1;
        for (i = 0; i < V->ref.nrows; i++)
            if (V->seen[i] == 1 && (best == (size_t) -1 || V->rows_worst[i].rel > V->rows_worst[best].rel))
                best = i;
        if (best == (size_t) -1)
            break;
        printf("  ");
        _print_inputs(V, best);
        printf(": %.3g relative, %.3g ulps\n", V->rows_worst[best].rel, V->rows_worst[best].ulps);
        V->seen[best] = 2;
        shown++;
    }
}

/* the summary and the closing line; the exit status */
static int
_verify_summary(verify_t *V)
{
    char *rt = fmpq_get_str(NULL, 10, V->rel_tol), *at = fmpq_get_str(NULL, 10, V->abs_tol);
    int j, fail;
    printf("rows: reference %zu, candidate %zu, compared %zu, missing %zu, unmatched %zu, duplicate %zu\n",
           V->ref.nrows, V->cand.nrows, V->compared, V->missing, V->unmatched, V->dup);
    for (j = 0; j < 2; j++)
        if (V->worst[j].row != (size_t) -1)
        {
            printf("column %s: worst error %.3g relative to |z|, %.3g ulps, at ", vname[j], V->worst[j].rel,
                   V->worst[j].ulps);
            _print_inputs(V, V->worst[j].row);
            printf("\n");
        }
    _verify_worst_rows(V);
    fail = V->bad_values || V->undecided || V->missing || V->unmatched || V->dup || V->dishonest;
    if (V->declined_ok)
        printf("declined: %zu values (the candidate's estimate is above the tolerance), %zu of them "
               "with an estimate below the actual error\n", V->declined, V->dishonest);
    printf("tolerance: rel %s, abs %s%s\n", rt, at, V->max_ulps >= 0 ? "" : ", ulps not limited");
    if (V->max_ulps >= 0)
        printf("max ulps: %g\n", V->max_ulps);
    printf("result: %s (%zu values beyond the tolerance, %zu undecided, %zu rows missing, %zu unmatched, %zu duplicate)\n",
           fail ? "FAIL" : "PASS", V->bad_values, V->undecided, V->missing, V->unmatched, V->dup);
    printf("%zu passed, %zu failed\n", V->compared * 2 - V->bad_values - V->undecided - V->declined,
           V->bad_values + V->undecided + V->missing + V->unmatched + V->dup + V->dishonest);
    flint_free(rt); flint_free(at);
    return fail ? 1 : 0;
}

int
cmd_verify(int argc, char **argv)
{
    verify_t V;
    char msg[512];
    size_t i;
    int r, ret = 2;

    _verify_init(&V);
    if ((r = _verify_args(&V, argc, argv, msg, sizeof(msg))) != 0)
    {
        ret = r == 1 ? 0 : 2;
        if (r < 0)
            goto error;
        goto done;
    }
    if (csv_read(&V.ref, V.rpath, msg, sizeof(msg)) || csv_read(&V.cand, V.cpath, msg, sizeof(msg))
        || _verify_shape(&V.ref, V.rpath, msg, sizeof(msg)) != 0 || _verify_shape(&V.cand, V.cpath, msg, sizeof(msg)) != 0
        || _verify_layout(&V, msg, sizeof(msg)) != 0 || _verify_cells(&V, msg, sizeof(msg)) != 0)
        goto error;
    printf("capmob verify: %s against %s\n", V.cpath, V.rpath);
    _verify_keys(&V);
    for (i = 0; i < V.cand.nrows; i++)
        _verify_row(&V, i);
    for (i = 0; i < V.ref.nrows; i++)
        if (!V.seen[i] && V.missing++ < WORST)
            fprintf(stdout, "missing: reference row %zu has no candidate row\n", i + 2);
    ret = _verify_summary(&V);
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    _verify_clear(&V);
    return ret;
}
