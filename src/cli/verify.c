/* capmob verify REFERENCE.csv CANDIDATE.csv [options]: checks another
   implementation's output against a certified table (docs/verify.md).

   Rows are joined on the reference's input columns (the columns before `re`,
   and `model`) that the candidate also has; the inputs are compared as exact
   numbers (0.1 matches 1e-1; a reference value that is not a finite decimal
   by its COL_exact form), or with --match-inputs double by the double each
   rounds to.  For each value the error against the exact value is enclosed
   using the reference ball:
       |c - exact| <= |c - mid| + rad,   |c - exact| >= |c - mid| - rad,
   and a value passes when the upper bound is within max(abs_tol, rel_tol |z|)
   (|z| the modulus of the reference, from below) and, with --max-ulps,
   within U ulps of the candidate's double.  A value the reference cannot
   decide fails with that reason.  The report is text, JSON or JUnit XML, on
   stdout or in -o FILE.  Exit status: 0 all pass; 1 a value fails, a row is
   missing, unmatched or repeated; 2 bad usage or a malformed file. */

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <mpfr.h>
#include <json-c/json.h>
#include "io/alloc.h"
#include "io/output.h"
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

/* The join key of one input cell (docs/verify.md): its exact value as
   "p/q" or "p/q*pi" (--match-inputs exact), or the double it rounds to as
   %a (--match-inputs double); inf and nan as themselves; 0 when the cell
   is not a number.  The double of a multiple of pi is pi q rounded from 256
   bits (a double rounding only within 2^-200 of a tie). */
static int
_canon(char *out, size_t len, const char *v, int by_double)
{
    fmpq_t q;
    char m[200], inner[400];
    int is_pi, ok = 1;
    v = text_exact_unwrap(inner, sizeof(inner), v);   /* an exact cell "[2/3]" */
    if (!strcasecmp(v, "inf") || !strcasecmp(v, "+inf") || !strcasecmp(v, "-inf") || !strcasecmp(v, "nan"))
    {
        snprintf(out, len, "%s", v[0] == '-' ? "-inf" : (v[0] == 'n' || v[0] == 'N') ? "nan" : "inf");
        return 1;
    }
    fmpq_init(q);
    if (text_parse_angle(q, &is_pi, v, m, sizeof(m)) != 0)
    {
        char *end;
        double d = strtod(v, &end);      /* a hex double literal (%a): exact */
        ok = *v != '\0' && *end == '\0' && isfinite(d);
        if (ok && by_double)
            snprintf(out, len, "%a", d);
        else if (ok)
        {
            arf_t a;
            char *r;
            arf_init(a);
            arf_set_d(a, d);
            arf_get_fmpq(q, a);
            r = fmpq_get_str(NULL, 10, q);
            snprintf(out, len, "%s", r);
            flint_free(r);
            arf_clear(a);
        }
    }
    else if (by_double)
    {
        mpfr_t x, p;
        mpq_t mq;
        mpfr_init2(x, is_pi ? 256 : 53);
        mpq_init(mq);
        fmpq_get_mpq(mq, q);
        mpfr_set_q(x, mq, MPFR_RNDN);
        if (is_pi)
        {
            mpfr_init2(p, 256);
            mpfr_const_pi(p, MPFR_RNDN);
            mpfr_mul(x, x, p, MPFR_RNDN);
            mpfr_clear(p);
        }
        snprintf(out, len, "%a", mpfr_get_d(x, MPFR_RNDN));
        mpfr_clear(x);
        mpq_clear(mq);
    }
    else
    {
        char *r = fmpq_get_str(NULL, 10, q);
        snprintf(out, len, is_pi ? "%s*pi" : "%s", r);
        flint_free(r);
    }
    fmpq_clear(q);
    return ok;
}

/* the join key of a row: the canonical cells of the given columns */
static char *
_row_key(const csv_table_t *t, size_t row, const long *cols, size_t ncols, const int *text, int by_double)
{
    size_t k, used = 0, cap = 256;
    char *key = io_malloc(cap), part[600];
    key[0] = '\0';
    for (k = 0; k < ncols; k++)
    {
        size_t l;
        if (text[k] || !_canon(part, sizeof(part), t->cell[row][cols[k]], by_double))
            snprintf(part, sizeof(part), "%s", t->cell[row][cols[k]]);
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

enum { FORMAT_TEXT, FORMAT_JSON, FORMAT_JUNIT };

static void
_usage(FILE *f)
{
    fprintf(f,
        "usage: capmob verify REFERENCE.csv CANDIDATE.csv [--rel-tol X] [--abs-tol X] [--max-ulps U]\n"
        "                     [--match-inputs exact|double] [--subset] [--declined-ok [--declined-max X]]\n"
        "                     [--estimates] [--allow-uncertified] [--format text|json|junit] [-o FILE]\n"
        "  REFERENCE: a certified table (capmob run or sweep, docs/table-format.md)\n"
        "  CANDIDATE: any CSV with the reference's varying input columns and columns re, im\n"
        "  (decimal or %%a); rows are joined on the input columns both files have.\n"
        "  A value passes when it is within max(abs_tol, rel_tol |z|) of the exact value\n"
        "  (default rel_tol 1e-12) and, with --max-ulps, within U ulps; exit 1 otherwise.\n"
        "  --match-inputs double: an input matches when it rounds to the same double as the\n"
        "    reference's exact input (for candidates written with %%.17g or built as 10**k).\n"
        "  --subset: check only the reference rows the candidate has.\n"
        "  --declined-ok: a value whose own estimate (the candidate's re_rad/im_rad or\n"
        "    re_err_est/im_err_est) is above the tolerance is declined, not failed, when the\n"
        "    estimate covers its actual error and is at most X |z| (--declined-max, default 1e-6).\n"
        "  --estimates: the candidate's estimates (re_rad/im_rad or re_err_est/im_err_est) must\n"
        "    cover its actual errors, every value's (an honest engine's check).\n"
        "  --allow-uncertified: accept a reference that is not certified (certified = 0).\n"
        "  --format: the report as text (default), JSON or JUnit XML; -o FILE writes it there.\n"
        "  Exit 2 for bad usage or a malformed file (named with its row and column).\n");
}

static const char *vname[2] = { "re", "im" };

/* One failure of the report: a kind, the reference (or candidate) row, the
   column and the text. */
typedef struct
{
    const char *kind;           /* "value", "undecided", "missing", "unmatched", "duplicate", "dishonest" */
    size_t row;                 /* reference row (missing, value...) or candidate row (unmatched) */
    int candidate_row;          /* row indexes the candidate */
    const char *column;
    char *text;
}
event_t;

/* Everything one verification reads and counts. */
typedef struct
{
    const char *rpath, *cpath, *opath;
    fmpq_t rel_tol, abs_tol, declined_max;
    double max_ulps;            /* < 0: not limited */
    int declined_ok, allow_uncertified, by_double, subset, format, estimates;
    csv_table_t ref, cand;
    long icols_r[64], icols_c[64], vr[2], vrad[2], vc[2], vcr[2];
    int itext[64];              /* the join column is text (model) */
    const char *iname[64];
    size_t nin;
    char absent[512];           /* reference inputs the candidate does not have */
    keyrow_t *keys;             /* the reference rows sorted by their inputs */
    int *seen;
    worst_t worst[2], *rows_worst;
    size_t compared, missing, unmatched, dup, bad_values, undecided, declined, dishonest;
    event_t *ev;
    size_t nev, cap_ev;
    slong prec;
}
verify_t;

static void
_verify_init(verify_t *V)
{
    memset(V, 0, sizeof(*V));
    fmpq_init(V->rel_tol); fmpq_init(V->abs_tol); fmpq_init(V->declined_max);
    fmpq_set_si(V->rel_tol, 1, 1000000000000);
    fmpq_set_si(V->declined_max, 1, 1000000);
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
    for (i = 0; i < V->nev; i++)
        free(V->ev[i].text);
    free(V->ev);
    free(V->keys);
    free(V->seen);
    free(V->rows_worst);
    csv_free(&V->ref);
    csv_free(&V->cand);
    fmpq_clear(V->rel_tol); fmpq_clear(V->abs_tol); fmpq_clear(V->declined_max);
}

/* a reference row's inputs as key=value (the numbers as the table writes them) */
static char *
_inputs_str(const verify_t *V, size_t row)
{
    size_t k, used = 0, cap = 256;
    char *s = io_malloc(cap);
    s[0] = '\0';
    for (k = 0; k < V->nin; k++)
    {
        long c = csv_column(&V->ref, V->iname[k]);
        const char *v = V->ref.cell[row][c];
        size_t l = strlen(V->iname[k]) + strlen(v) + 3;
        if (used + l + 1 > cap)
            s = io_realloc(s, cap = 2 * (used + l + 1));
        used += snprintf(s + used, cap - used, "%s%s=%s", k ? " " : "", V->iname[k], v);
    }
    return s;
}

/* records a failure; the text report shows the first WORST of each kind */
static void
_event(verify_t *V, const char *kind, size_t row, int cand_row, const char *column, const char *fmt, ...)
{
    va_list ap;
    char buf[1024];
    event_t *e;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof(buf), fmt, ap);
    va_end(ap);
    if (V->nev == V->cap_ev)
        V->ev = io_realloc(V->ev, (V->cap_ev = 2 * V->cap_ev + 16) * sizeof(event_t));
    e = V->ev + V->nev++;
    e->kind = kind;
    e->row = row;
    e->candidate_row = cand_row;
    e->column = column;
    e->text = io_strdup(buf);
}

/* --rel-tol, --abs-tol, --declined-max or --max-ulps with its value */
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
        fmpq *q = a[2] == 'r' ? V->rel_tol : a[2] == 'a' ? V->abs_tol : V->declined_max;
        if (capmob_parse_rational(q, v, m, sizeof(m)) != 0 || fmpq_sgn(q) < 0)
            return snprintf(msg, len, "option '%s': '%s' is not a number >= 0", a, v), -1;
    }
    return 0;
}

/* an option with a value other than a tolerance */
static int
_verify_value_option(verify_t *V, const char *a, const char *v, char *msg, size_t len)
{
    if (!strcmp(a, "--match-inputs"))
    {
        if (strcmp(v, "exact") && strcmp(v, "double"))
            return snprintf(msg, len, "option '--match-inputs': '%s' is not exact or double", v), -1;
        V->by_double = v[0] == 'd';
    }
    else if (!strcmp(a, "--format"))
    {
        V->format = !strcmp(v, "text") ? FORMAT_TEXT : !strcmp(v, "json") ? FORMAT_JSON
            : !strcmp(v, "junit") ? FORMAT_JUNIT : -1;
        if (V->format < 0)
            return snprintf(msg, len, "option '--format': '%s' is not text, json or junit", v), -1;
    }
    else
    {
        if (*v == '\0')
            return snprintf(msg, len, "option '%s': the file name is empty", a), -1;
        V->opath = v;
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
        int tol = !strcmp(a, "--rel-tol") || !strcmp(a, "--abs-tol") || !strcmp(a, "--max-ulps")
            || !strcmp(a, "--declined-max");
        int val = !strcmp(a, "--match-inputs") || !strcmp(a, "--format") || !strcmp(a, "-o")
            || !strcmp(a, "--output");
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
            return _usage(stdout), 1;
        if (tol || val)
        {
            if (i + 1 >= argc)
                return snprintf(msg, len, "option '%s' needs a value", a), -1;
            if ((tol ? _verify_tol_option : _verify_value_option)(V, a, argv[++i], msg, len) != 0)
                return -1;
        }
        else if (!strcmp(a, "--declined-ok"))
            V->declined_ok = 1;
        else if (!strcmp(a, "--allow-uncertified"))
            V->allow_uncertified = 1;
        else if (!strcmp(a, "--subset"))
            V->subset = 1;
        else if (!strcmp(a, "--estimates"))
            V->estimates = 1;
        else if (a[0] == '-' && a[1] != '\0')
            return snprintf(msg, len, "unknown option '%s' (see capmob verify --help)", a), -1;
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

/* the radius column of value j: re_rad (a certified table) or re_err_est
   (an estimating engine's); -1 when neither */
static long
_rad_column(const csv_table_t *t, int j)
{
    long c = csv_column(t, j ? "im_rad" : "re_rad");
    return c >= 0 ? c : csv_column(t, j ? "im_err_est" : "re_err_est");
}

/* the join: the reference's inputs (the columns before re, then model) the
   candidate has; a value is read from COL_exact when its table has one */
static void
_verify_inputs(verify_t *V)
{
    long j, m = csv_column(&V->ref, "model");
    char name[80];
    for (j = 0; j < V->vr[0] && V->nin < 63; j++)
    {
        long c = csv_column(&V->cand, V->ref.header[j]), e;
        if (c < 0)
        {
            size_t l = strlen(V->absent);
            snprintf(V->absent + l, sizeof(V->absent) - l, "%s%s", l ? ", " : "", V->ref.header[j]);
            continue;
        }
        snprintf(name, sizeof(name), "%s_exact", V->ref.header[j]);
        e = csv_column(&V->ref, name);
        V->iname[V->nin] = V->ref.header[j];
        V->icols_r[V->nin] = e >= 0 ? e : j;
        e = csv_column(&V->cand, name);       /* a capmob table as the candidate */
        V->icols_c[V->nin] = e >= 0 ? e : c;
        V->itext[V->nin] = 0;
        V->nin++;
    }
    if (m >= 0 && csv_column(&V->cand, "model") >= 0)
    {
        V->iname[V->nin] = "model";
        V->icols_r[V->nin] = m;
        V->icols_c[V->nin] = csv_column(&V->cand, "model");
        V->itext[V->nin] = 1;
        V->nin++;
    }
}

/* the reference's layout: inputs, then re, re_rad, im, im_rad; the
   candidate's columns of the same names */
static int
_verify_layout(verify_t *V, char *msg, size_t len)
{
    int j;
    for (j = 0; j < 2; j++)
    {
        V->vr[j] = csv_column(&V->ref, vname[j]);
        V->vrad[j] = V->allow_uncertified ? _rad_column(&V->ref, j) : csv_column(&V->ref, j ? "im_rad" : "re_rad");
        V->vc[j] = csv_column(&V->cand, vname[j]);
        if ((V->declined_ok || V->estimates) && (V->vcr[j] = _rad_column(&V->cand, j)) < 0)
            return snprintf(msg, len, "%s: --declined-ok and --estimates need the candidate's column '%s' (or '%s')", V->cpath,
                            j ? "im_rad" : "re_rad", j ? "im_err_est" : "re_err_est"), -1;
        if (V->vr[j] < 0 || V->vrad[j] < 0)
            return snprintf(msg, len, _rad_column(&V->ref, j) >= 0
                            ? "%s: not a certified table (its radii are estimates, column '%s_err_est'); use "
                              "--allow-uncertified to compare with it anyway"
                            : "%s: not a capmob table (no column '%s' or '%s_rad')", V->rpath, vname[j], vname[j]), -1;
        if (V->vc[j] < 0)
            return snprintf(msg, len, "%s: no column '%s'", V->cpath, vname[j]), -1;
    }
    _verify_inputs(V);
    if (V->nin == 0)
        return snprintf(msg, len, "%s: none of the reference's input columns (%s)", V->cpath, V->absent), -1;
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
            if (j >= 2 && !strcmp(V->ref.cell[i][c], "nan"))
                continue;                     /* no radius: the value is checked below */
            if (!io_parse_number(x, NULL, V->ref.cell[i][c], 1, V->prec))
                bad = snprintf(msg, len, "%s: row %zu, column '%s': '%s' is not a number", V->rpath, i + 2,
                               V->ref.header[c], V->ref.cell[i][c]) > 0;
        }
        if (!bad && cert >= 0 && strcmp(V->ref.cell[i][cert], "1") && !V->allow_uncertified)
            bad = snprintf(msg, len, "%s: row %zu is not certified (certified = %s: an estimating engine's "
                           "table); use --allow-uncertified to compare with it anyway", V->rpath, i + 2,
                           V->ref.cell[i][cert]) > 0;
    }
    for (i = 0; i < V->ref.nrows && !bad; i++)
        for (j = 0; j < (int) V->nin && !bad; j++)
        {
            char part[600];
            const char *v = V->ref.cell[i][V->icols_r[j]];
            if (!V->itext[j] && !_canon(part, sizeof(part), v, 0))
                bad = snprintf(msg, len, "%s: row %zu, column '%s': '%s' is not a number", V->rpath, i + 2,
                               V->ref.header[V->icols_r[j]], v) > 0;
        }
    for (i = 0; i < V->cand.nrows && !bad; i++)
        for (j = 0; j < (int) V->nin && !bad; j++)
        {
            char part[600];
            const char *v = V->cand.cell[i][V->icols_c[j]];
            if (!V->itext[j] && !_canon(part, sizeof(part), v, 0))
                bad = snprintf(msg, len, "%s: row %zu, column '%s': '%s' is not a number", V->cpath, i + 2,
                               V->iname[j], v) > 0;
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

/* the reference rows sorted by their canonical inputs, for the join; two
   reference rows with one key mean the candidate lacks a column that tells
   them apart (exit 2) */
static int
_verify_keys(verify_t *V, char *msg, size_t len)
{
    size_t i;
    V->keys = io_malloc((V->ref.nrows + 1) * sizeof(keyrow_t));
    V->seen = io_calloc(V->ref.nrows + 1, sizeof(int));
    V->rows_worst = io_calloc(V->ref.nrows + 1, sizeof(worst_t));
    for (i = 0; i < V->ref.nrows; i++)
    {
        V->keys[i].key = _row_key(&V->ref, i, V->icols_r, V->nin, V->itext, V->by_double);
        V->keys[i].row = i;
    }
    qsort(V->keys, V->ref.nrows, sizeof(keyrow_t), _cmp_key);
    for (i = 1; i < V->ref.nrows; i++)
        if (!strcmp(V->keys[i - 1].key, V->keys[i].key))
        {
            size_t a = FLINT_MIN(V->keys[i - 1].row, V->keys[i].row), b = FLINT_MAX(V->keys[i - 1].row, V->keys[i].row);
            if (V->absent[0] == '\0')
                return snprintf(msg, len, "%s: rows %zu and %zu have the same inputs%s", V->rpath, a + 2, b + 2,
                                V->by_double ? " as doubles (use --match-inputs exact)" : ""), -1;
            return snprintf(msg, len, "%s: the candidate has no column %s%s, and without %s reference rows %zu "
                            "and %zu cannot be told apart", V->cpath, V->absent, strchr(V->absent, ',') ? "" : "",
                            strchr(V->absent, ',') ? "them" : "it", a + 2, b + 2), -1;
        }
    return 0;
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
   the value (as eval --engine double refuses).  A decline is accepted when
   the estimate is at most declined_max |z| and covers the actual error (lo,
   its lower bound); otherwise it is a failure.  1 when declined. */
static int
_verify_declined(verify_t *V, size_t i, size_t r, int j, const mag_t thr, const mag_t lo, const mag_t zl)
{
    arb_t cr, t;
    mag_t crm, lim;
    int declined = 0;
    arb_init(cr); arb_init(t); mag_init(crm); mag_init(lim);
    if (io_parse_number(cr, NULL, V->cand.cell[i][V->vcr[j]], 1, V->prec))
    {
        arb_get_mag(crm, cr);
        if (mag_cmp(crm, thr) > 0)
        {
            char *in = _inputs_str(V, r);
            arb_set_fmpq(t, V->declined_max, V->prec);
            arb_get_mag_lower(lim, t);
            mag_mul_lower(lim, lim, zl);
            declined = 1;
            if (mag_cmp(crm, lim) > 0)
            {
                V->dishonest++;
                _event(V, "dishonest", r, 0, vname[j], "%s, %s: declined with estimate %s, above the decline limit "
                       "(--declined-max) %.3g |z|", in, vname[j], V->cand.cell[i][V->vcr[j]], fmpq_get_d(V->declined_max));
            }
            else
            {
                arb_get_mag_lower(crm, cr);
                if (mag_cmp(lo, crm) > 0)
                {
                    V->dishonest++;
                    _event(V, "dishonest", r, 0, vname[j], "%s, %s: declined with estimate %s, but the error is at "
                           "least %.3g", in, vname[j], V->cand.cell[i][V->vcr[j]], mag_get_d(lo));
                }
                else
                    V->declined++;
            }
            free(in);
        }
    }
    arb_clear(cr); arb_clear(t); mag_clear(crm); mag_clear(lim);
    return declined;
}

/* --estimates: every value's own estimate covers its error (the lower
   bound lo of |c - exact| is at most the candidate's radius); 1 when it
   does not (a failure, counted with the refused declines) */
static int
_verify_estimate_low(verify_t *V, size_t i, size_t r, int j, const mag_t lo)
{
    arb_t cr;
    mag_t m;
    int low = 0;
    arb_init(cr); mag_init(m);
    if (io_parse_number(cr, NULL, V->cand.cell[i][V->vcr[j]], 1, V->prec))
    {
        arb_get_mag_lower(m, cr);
        if (mag_cmp(lo, m) > 0)
        {
            char *in = _inputs_str(V, r);
            low = 1;
            V->dishonest++;
            _event(V, "dishonest", r, 0, vname[j], "%s, %s: the estimate %s is below the error, at least %.3g",
                   in, vname[j], V->cand.cell[i][V->vcr[j]], mag_get_d(lo));
            free(in);
        }
    }
    arb_clear(cr); mag_clear(m);
    return low;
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
        char *in = _inputs_str(V, r);
        V->bad_values++;
        _event(V, "value", r, 0, vname[j], "%s, %s: candidate '%s' is not a finite number", in, vname[j],
               V->cand.cell[i][V->vc[j]]);
        free(in);
        goto cleanup;
    }
    if (V->max_ulps >= 0)
        arb_set_d(c, d);                      /* --max-ulps: the candidate is a double, its nearest one */
    io_parse_number(mid, NULL, V->ref.cell[r][V->vr[j]], 1, V->prec);
    if (!io_parse_number(rad, NULL, V->ref.cell[r][V->vrad[j]], 1, V->prec))
        arb_pos_inf(rad);                     /* no radius (an estimate's nan): decides nothing */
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
    if (V->estimates && _verify_estimate_low(V, i, r, j, lo))
        goto cleanup;
    if (V->declined_ok && _verify_declined(V, i, r, j, thr, lo, zl))
        goto cleanup;
    if (!(mag_cmp(up, thr) <= 0 && (V->max_ulps < 0 || ulps <= V->max_ulps)))
    {
        /* proved beyond, or undecided because the reference is too coarse:
           its lower bound is within both limits */
        int undecided = mag_cmp(lo, thu) <= 0 && (V->max_ulps < 0 || _mag_d_lower(lo) / ulp <= V->max_ulps);
        char *in = _inputs_str(V, r);
        if (undecided)
            V->undecided++;
        else
            V->bad_values++;
        _event(V, undecided ? "undecided" : "value", r, 0, vname[j],
               "%s, %s: candidate %s, reference %s +/- %s: error <= %.3g relative, %.3g ulps%s", in, vname[j],
               V->cand.cell[i][V->vc[j]], V->ref.cell[r][V->vr[j]], V->ref.cell[r][V->vrad[j]], rel, ulps,
               undecided ? " (reference too coarse to decide)" : "");
        free(in);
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
    probe.key = _row_key(&V->cand, i, V->icols_c, V->nin, V->itext, V->by_double);
    hit = bsearch(&probe, V->keys, V->ref.nrows, sizeof(keyrow_t), _cmp_key);
    free(probe.key);
    if (hit == NULL)
    {
        V->unmatched++;
        _event(V, "unmatched", i, 1, NULL, "candidate row %zu: its inputs are not in the reference%s", i + 2,
               V->by_double ? "" : " (exactly: if the candidate writes doubles such as 0.10000000000000001, "
               "use --match-inputs double)");
        return;
    }
    r = hit->row;
    if (V->seen[r]++)
    {
        char *in = _inputs_str(V, r);
        V->dup++;
        _event(V, "duplicate", r, 0, NULL, "%s: candidate row %zu repeats a row already compared", in, i + 2);
        free(in);
        return;
    }
    V->compared++;
    mag_init(thr); mag_init(thu); mag_init(zl);
    _verify_threshold(thr, thu, zl, V, r);
    for (j = 0; j < 2; j++)
        _verify_value(V, i, r, j, thr, thu, zl);
    mag_clear(thr); mag_clear(thu); mag_clear(zl);
}

/* the worst rows, by their worse part */
static void
_verify_worst_rows(verify_t *V, FILE *f)
{
    size_t shown = 0, i;
    fprintf(f, "worst rows:\n");
    while (shown < WORST && shown < V->compared)
    {
        size_t best = (size_t) -1;
        char *in;
        for (i = 0; i < V->ref.nrows; i++)
            if (V->seen[i] == 1 && (best == (size_t) -1 || V->rows_worst[i].rel > V->rows_worst[best].rel))
                best = i;
        if (best == (size_t) -1)
            break;
        in = _inputs_str(V, best);
        fprintf(f, "  %s: %.3g relative, %.3g ulps\n", in, V->rows_worst[best].rel, V->rows_worst[best].ulps);
        free(in);
        V->seen[best] = 2;
        shown++;
    }
    for (i = 0; i < V->ref.nrows; i++)
        if (V->seen[i] == 2)
            V->seen[i] = 1;
}

static size_t
_values_failed(const verify_t *V)
{
    return V->bad_values + V->undecided + V->dishonest;
}

static size_t
_values_passed(const verify_t *V)
{
    return V->compared * 2 - _values_failed(V) - V->declined;
}

static int
_rows_failed(const verify_t *V)
{
    return V->missing || V->unmatched || V->dup;
}

/* the text report */
static void
_report_text(verify_t *V, FILE *f, const char *rt, const char *at)
{
    static const char *kinds[] = { "value", "undecided", "dishonest", "missing", "unmatched", "duplicate", NULL };
    size_t e, k, shown;
    int j;
    fprintf(f, "capmob verify: %s against %s\n", V->cpath, V->rpath);
    if (V->absent[0] != '\0')
        fprintf(f, "inputs not in the candidate (constant, or implied by the others): %s\n", V->absent);
    for (k = 0; kinds[k] != NULL; k++)
    {
        size_t n = 0;
        for (e = 0, shown = 0; e < V->nev; e++)
            if (!strcmp(V->ev[e].kind, kinds[k]) && n++ < WORST)
                fprintf(f, "%s: %s\n", kinds[k], V->ev[e].text), shown++;
        if (n > shown)
            fprintf(f, "%s: ... and %zu more\n", kinds[k], n - shown);
    }
    fprintf(f, "rows: reference %zu, candidate %zu, compared %zu, missing %zu%s, unmatched %zu, duplicate %zu\n",
            V->ref.nrows, V->cand.nrows, V->compared, V->missing, V->subset ? " (--subset: not counted)" : "",
            V->unmatched, V->dup);
    fprintf(f, "values: compared %zu, passed %zu, beyond the tolerance %zu, undecided %zu, declined %zu%s\n",
            2 * V->compared, _values_passed(V), V->bad_values, V->undecided, V->declined,
            V->declined_ok ? "" : " (no --declined-ok)");
    if (V->declined_ok || V->estimates)
        fprintf(f, "estimates refused: %zu (an estimate below the actual error, or a decline above --declined-max)\n",
                V->dishonest);
    for (j = 0; j < 2; j++)
        if (V->worst[j].row != (size_t) -1)
        {
            char *in = _inputs_str(V, V->worst[j].row);
            fprintf(f, "column %s: worst error %.3g relative to |z|, %.3g ulps, at %s\n", vname[j], V->worst[j].rel,
                    V->worst[j].ulps, in);
            free(in);
        }
    _verify_worst_rows(V, f);
    fprintf(f, "tolerance: rel %s, abs %s", rt, at);
    if (V->max_ulps >= 0)
        fprintf(f, ", max ulps %g", V->max_ulps);
    else
        fprintf(f, ", ulps not limited");
    fprintf(f, "; inputs matched %s\n", V->by_double ? "as doubles" : "exactly");
    fprintf(f, "result: %s\n", _values_failed(V) || _rows_failed(V) ? "FAIL" : "PASS");
    fprintf(f, "%zu passed, %zu failed\n", _values_passed(V),
            _values_failed(V) + V->missing + V->unmatched + V->dup);
}

static json_object *
_report_json_obj(verify_t *V, const char *rt, const char *at)
{
    json_object *o = json_object_new_object(), *rows = json_object_new_object(),
                *vals = json_object_new_object(), *tol = json_object_new_object(), *ev = json_object_new_array();
    size_t e;
    json_object_object_add(o, "reference", json_object_new_string(V->rpath));
    json_object_object_add(o, "candidate", json_object_new_string(V->cpath));
    json_object_object_add(o, "result", json_object_new_string(_values_failed(V) || _rows_failed(V) ? "FAIL" : "PASS"));
    json_object_object_add(rows, "reference", json_object_new_int64((int64_t) V->ref.nrows));
    json_object_object_add(rows, "candidate", json_object_new_int64((int64_t) V->cand.nrows));
    json_object_object_add(rows, "compared", json_object_new_int64((int64_t) V->compared));
    json_object_object_add(rows, "missing", json_object_new_int64((int64_t) V->missing));
    json_object_object_add(rows, "unmatched", json_object_new_int64((int64_t) V->unmatched));
    json_object_object_add(rows, "duplicate", json_object_new_int64((int64_t) V->dup));
    json_object_object_add(o, "rows", rows);
    json_object_object_add(vals, "compared", json_object_new_int64((int64_t) (2 * V->compared)));
    json_object_object_add(vals, "passed", json_object_new_int64((int64_t) _values_passed(V)));
    json_object_object_add(vals, "beyond_tolerance", json_object_new_int64((int64_t) V->bad_values));
    json_object_object_add(vals, "undecided", json_object_new_int64((int64_t) V->undecided));
    json_object_object_add(vals, "declined", json_object_new_int64((int64_t) V->declined));
    json_object_object_add(vals, "declines_refused", json_object_new_int64((int64_t) V->dishonest));
    json_object_object_add(o, "values", vals);
    json_object_object_add(tol, "rel_tol", json_object_new_string(rt));
    json_object_object_add(tol, "abs_tol", json_object_new_string(at));
    json_object_object_add(tol, "max_ulps", V->max_ulps >= 0 ? json_object_new_double(V->max_ulps) : NULL);
    json_object_object_add(tol, "match_inputs", json_object_new_string(V->by_double ? "double" : "exact"));
    json_object_object_add(o, "tolerance", tol);
    for (e = 0; e < V->nev; e++)
    {
        json_object *x = json_object_new_object();
        json_object_object_add(x, "kind", json_object_new_string(V->ev[e].kind));
        json_object_object_add(x, V->ev[e].candidate_row ? "candidate_line" : "reference_line",
                               json_object_new_int64((int64_t) V->ev[e].row + 2));
        if (!V->ev[e].candidate_row)
        {
            char *in = _inputs_str(V, V->ev[e].row);
            json_object_object_add(x, "inputs", json_object_new_string(in));
            free(in);
        }
        json_object_object_add(x, "column", V->ev[e].column ? json_object_new_string(V->ev[e].column) : NULL);
        json_object_object_add(x, "message", json_object_new_string(V->ev[e].text));
        json_object_array_add(ev, x);
    }
    json_object_object_add(o, "failures", ev);
    return o;
}

/* XML text with &, <, >, " escaped */
static void
_xml(FILE *f, const char *s)
{
    for (; *s; s++)
        switch (*s)
        {
            case '&': fputs("&amp;", f); break;
            case '<': fputs("&lt;", f); break;
            case '>': fputs("&gt;", f); break;
            case '"': fputs("&quot;", f); break;
            default:
                if ((unsigned char) *s >= 0x20 || *s == '\t' || *s == '\n')
                    fputc(*s, f);
        }
}

/* JUnit XML: one test case per reference row (its inputs the name), a
   failure for each failed value, row missing or repeated; one per
   unmatched candidate row */
static void
_report_junit(verify_t *V, FILE *f)
{
    size_t r, e, fails = 0, cases = V->ref.nrows + V->unmatched;
    for (e = 0; e < V->nev; e++)
        fails++;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"capmob verify ");
    _xml(f, V->cpath);
    fprintf(f, "\" tests=\"%zu\" failures=\"%zu\" errors=\"0\">\n", cases, fails);
    for (r = 0; r < V->ref.nrows; r++)
    {
        char *in = _inputs_str(V, r);
        int skipped = V->subset && !V->seen[r];
        fprintf(f, "  <testcase classname=\"");
        _xml(f, V->rpath);
        fprintf(f, "\" name=\"");
        _xml(f, in);
        fprintf(f, "\">");
        if (skipped)
            fprintf(f, "<skipped/>");
        for (e = 0; e < V->nev; e++)
            if (!V->ev[e].candidate_row && V->ev[e].row == r)
            {
                fprintf(f, "\n    <failure type=\"%s\" message=\"", V->ev[e].kind);
                _xml(f, V->ev[e].text);
                fprintf(f, "\"/>");
            }
        fprintf(f, "</testcase>\n");
        free(in);
    }
    for (e = 0; e < V->nev; e++)
        if (V->ev[e].candidate_row)
        {
            fprintf(f, "  <testcase classname=\"");
            _xml(f, V->cpath);
            fprintf(f, "\" name=\"candidate line %zu\">\n    <failure type=\"unmatched\" message=\"", V->ev[e].row + 2);
            _xml(f, V->ev[e].text);
            fprintf(f, "\"/></testcase>\n");
        }
    fprintf(f, "</testsuite>\n</testsuites>\n");
}

/* the report in its format, to stdout or -o FILE (atomically); the exit status */
static int
_verify_report(verify_t *V, char *msg, size_t len)
{
    int exact, fail = _values_failed(V) || _rows_failed(V), ret = 0;
    char *rt = text_format_fmpq(V->rel_tol, &exact), *at = text_format_fmpq(V->abs_tol, &exact), *buf = NULL;
    size_t blen = 0;
    FILE *f = open_memstream(&buf, &blen);
    if (f == NULL)
        return snprintf(msg, len, "out of memory"), -1;
    if (V->format == FORMAT_JSON)
    {
        json_object *o = _report_json_obj(V, rt, at);
        fprintf(f, "%s\n", json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_NOSLASHESCAPE));
        json_object_put(o);
    }
    else if (V->format == FORMAT_JUNIT)
        _report_junit(V, f);
    else
        _report_text(V, f, rt, at);
    fclose(f);
    if (V->opath != NULL)
        ret = out_write_atomic(V->opath, buf, blen, msg, len);
    else
        fwrite(buf, 1, blen, stdout);
    free(buf);
    flint_free(rt); flint_free(at);
    return ret != 0 ? -1 : fail;
}

int
cmd_verify(int argc, char **argv)
{
    verify_t V;
    char msg[1024];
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
        || _verify_layout(&V, msg, sizeof(msg)) != 0 || _verify_cells(&V, msg, sizeof(msg)) != 0
        || _verify_keys(&V, msg, sizeof(msg)) != 0)
        goto error;
    for (i = 0; i < V.cand.nrows; i++)
        _verify_row(&V, i);
    for (i = 0; i < V.ref.nrows && !V.subset; i++)
        if (!V.seen[i])
        {
            char *in = _inputs_str(&V, i);
            V.missing++;
            _event(&V, "missing", i, 0, NULL, "%s: no candidate row", in);
            free(in);
        }
    if ((ret = _verify_report(&V, msg, sizeof(msg))) < 0)
        goto error;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    _verify_clear(&V);
    return ret;
}
