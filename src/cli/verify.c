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
        "                     [--declined-ok]\n"
        "  REFERENCE: a certified table (capmob run or sweep): inputs, then re,re_rad,im,im_rad,...\n"
        "  CANDIDATE: any CSV with the same input columns and columns re, im (decimal or %%a)\n"
        "  passes when every value is within max(abs_tol, rel_tol |z|) of the exact value\n"
        "  (default rel_tol 1e-12) and, with --max-ulps, within U ulps; exit 1 otherwise.\n"
        "  --declined-ok: a value whose own estimate (the candidate's re_rad, im_rad) is above\n"
        "  the tolerance is declined, not failed, if that estimate covers its actual error.\n");
}

int
cmd_verify(int argc, char **argv)
{
    csv_table_t ref, cand;
    char msg[512], m[200];
    fmpq_t rel_tol, abs_tol;
    double max_ulps = -1;
    const char *rpath = NULL, *cpath = NULL;
    long icols_r[64], icols_c[64], vr[2], vrad[2], vc[2], vcr[2] = { -1, -1 };
    int declined_ok = 0;
    size_t declined = 0, dishonest = 0;
    size_t nin = 0, i, j;
    keyrow_t *keys = NULL;
    int ret = 2, *seen = NULL;
    size_t compared = 0, missing = 0, unmatched = 0, dup = 0, bad_values = 0, undecided = 0;
    worst_t worst[2] = { { 0, 0, (size_t) -1 }, { 0, 0, (size_t) -1 } };
    worst_t *rows_worst = NULL;
    slong prec = 256;
    static const char *vname[2] = { "re", "im" }, *rname[2] = { "re_rad", "im_rad" };

    fmpq_init(rel_tol); fmpq_init(abs_tol);
    fmpq_set_si(rel_tol, 1, 1000000000000);
    memset(&ref, 0, sizeof(ref));
    memset(&cand, 0, sizeof(cand));
    for (i = 2; i < (size_t) argc; i++)
    {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
        {
            _usage(stdout);
            ret = 0;
            goto done;
        }
        if (!strcmp(a, "--rel-tol") || !strcmp(a, "--abs-tol") || !strcmp(a, "--max-ulps"))
        {
            if (i + 1 >= (size_t) argc)
            {
                snprintf(msg, sizeof(msg), "option '%s' needs a value", a);
                goto error;
            }
            if (!strcmp(a, "--max-ulps"))
            {
                char *end;
                max_ulps = strtod(argv[i + 1], &end);
                if (*end != '\0' || !(max_ulps >= 0) || !isfinite(max_ulps))
                {
                    snprintf(msg, sizeof(msg), "option '--max-ulps': '%s' is not a number >= 0", argv[i + 1]);
                    goto error;
                }
            }
            else
            {
                fmpq *q = a[2] == 'r' ? rel_tol : abs_tol;
                if (capmob_parse_rational(q, argv[i + 1], m, sizeof(m)) != 0 || fmpq_sgn(q) < 0)
                {
                    snprintf(msg, sizeof(msg), "option '%s': '%s' is not a number >= 0", a, argv[i + 1]);
                    goto error;
                }
            }
            i++;
        }
        else if (!strcmp(a, "--declined-ok"))
            declined_ok = 1;
        else if (a[0] == '-' && a[1] == '-')
        {
            snprintf(msg, sizeof(msg), "unknown option '%s'", a);
            goto error;
        }
        else if (rpath == NULL)
            rpath = a;
        else if (cpath == NULL)
            cpath = a;
        else
        {
            snprintf(msg, sizeof(msg), "too many files: '%s'", a);
            goto error;
        }
    }
    if (cpath == NULL)
    {
        _usage(stderr);
        goto done;
    }
    if (csv_read(&ref, rpath, msg, sizeof(msg)) || csv_read(&cand, cpath, msg, sizeof(msg)))
        goto error;

    /* the reference's layout: inputs, then re, re_rad, im, im_rad */
    for (j = 0; j < 2; j++)
    {
        vr[j] = csv_column(&ref, vname[j]);
        vrad[j] = csv_column(&ref, rname[j]);
        vc[j] = csv_column(&cand, vname[j]);
        if (declined_ok && (vcr[j] = csv_column(&cand, rname[j])) < 0)
        {
            snprintf(msg, sizeof(msg), "%s: --declined-ok needs the candidate's column '%s'", cpath, rname[j]);
            goto error;
        }
        if (vr[j] < 0 || vrad[j] < 0)
        {
            snprintf(msg, sizeof(msg), "%s: not a certified table (no column '%s' or '%s')", rpath, vname[j], rname[j]);
            goto error;
        }
        if (vc[j] < 0)
        {
            snprintf(msg, sizeof(msg), "%s: no column '%s'", cpath, vname[j]);
            goto error;
        }
    }
    for (j = 0; j < (size_t) vr[0] && nin < 64; j++)
    {
        icols_r[nin] = j;
        icols_c[nin] = csv_column(&cand, ref.header[j]);
        if (icols_c[nin] < 0)
        {
            snprintf(msg, sizeof(msg), "%s: no input column '%s' (the reference's inputs are the columns before 're')",
                     cpath, ref.header[j]);
            goto error;
        }
        nin++;
    }

    printf("capmob verify: %s against %s\n", cpath, rpath);
    /* join */
    keys = io_malloc((ref.nrows + 1) * sizeof(keyrow_t));
    seen = io_calloc(ref.nrows + 1, sizeof(int));
    rows_worst = io_calloc(ref.nrows + 1, sizeof(worst_t));
    for (i = 0; i < ref.nrows; i++)
    {
        keys[i].key = _row_key(&ref, i, icols_r, nin);
        keys[i].row = i;
    }
    qsort(keys, ref.nrows, sizeof(keyrow_t), _cmp_key);

    {
        arb_t mid, rad, c, e, z, t;
        mag_t up, lo, zl, zu, thr, a;
        arb_init(mid); arb_init(rad); arb_init(c); arb_init(e); arb_init(z); arb_init(t);
        mag_init(up); mag_init(lo); mag_init(zl); mag_init(zu); mag_init(thr); mag_init(a);
        for (i = 0; i < cand.nrows; i++)
        {
            keyrow_t probe, *hit;
            arb_t zr[2];
            size_t r;
            probe.key = _row_key(&cand, i, icols_c, nin);
            hit = bsearch(&probe, keys, ref.nrows, sizeof(keyrow_t), _cmp_key);
            free(probe.key);
            if (hit == NULL)
            {
                if (unmatched++ < WORST)
                    fprintf(stdout, "unmatched candidate row %zu: its inputs are not in the reference\n", i + 2);
                continue;
            }
            r = hit->row;
            if (seen[r]++)
            {
                dup++;
                continue;
            }
            compared++;
            /* |z| of the reference, from below and above */
            arb_init(zr[0]); arb_init(zr[1]);
            for (j = 0; j < 2; j++)
            {
                double dd;
                io_parse_number(zr[j], &dd, ref.cell[r][vr[j]], 1, prec);
                io_parse_number(rad, &dd, ref.cell[r][vrad[j]], 1, prec);
                arb_add_error(zr[j], rad);
            }
            arb_hypot(z, zr[0], zr[1], prec);
            arb_get_mag_lower(zl, z);
            arb_get_mag(zu, z);
            arb_clear(zr[0]); arb_clear(zr[1]);
            arb_set_fmpq(t, abs_tol, prec);
            arb_get_mag_lower(thr, t);
            arb_set_fmpq(t, rel_tol, prec);
            arb_get_mag_lower(a, t);
            mag_mul_lower(a, a, zl);
            mag_max(thr, thr, a);
            for (j = 0; j < 2; j++)
            {
                double d, ulp, rel, ulps;
                int ex, pass_tol, fail_tol;
                if (!io_parse_number(c, &d, cand.cell[i][vc[j]], 1, prec))
                {
                    if (++bad_values <= WORST)
                        fprintf(stdout, "row %zu, %s: '%s' is not a finite number\n", i + 2, vname[j], cand.cell[i][vc[j]]);
                    continue;
                }
                io_parse_number(mid, &ulp, ref.cell[r][vr[j]], 1, prec);
                io_parse_number(rad, &ulp, ref.cell[r][vrad[j]], 1, prec);
                arb_sub(e, c, mid, prec);
                arb_abs(e, e);
                arb_get_mag(up, e);
                arb_get_mag(a, rad);
                mag_add(up, up, a);                   /* >= |c - exact| */
                arb_get_mag_lower(lo, e);
                arb_get_mag(a, rad);
                mag_sub_lower(lo, lo, a);             /* <= |c - exact| */
                frexp(d, &ex);
                ulp = d == 0 ? ldexp(1.0, -1074) : ldexp(1.0, ex - 53);
                rel = mag_is_zero(zl) ? (mag_is_zero(up) ? 0 : INFINITY) : mag_get_d(up) / _mag_d_lower(zl);
                ulps = mag_get_d(up) / ulp;
                pass_tol = mag_cmp(up, thr) <= 0 && (max_ulps < 0 || ulps <= max_ulps);
                fail_tol = !pass_tol;
                if (declined_ok)
                {
                    /* the candidate's own error estimate above the tolerance: it
                       declines the value (as eval --engine double refuses); that
                       is no failure if the estimate covers the actual error */
                    double cd;
                    arb_t cr;
                    mag_t crm;
                    arb_init(cr); mag_init(crm);
                    if (io_parse_number(cr, &cd, cand.cell[i][vcr[j]], 1, prec))
                    {
                        arb_get_mag(crm, cr);
                        if (mag_cmp(crm, thr) > 0)
                        {
                            arb_get_mag_lower(crm, cr);
                            declined++;
                            if (mag_cmp(lo, crm) > 0)
                            {
                                dishonest++;
                                if (dishonest <= WORST)
                                    fprintf(stdout, "row %zu, %s: declined with estimate %s, but the error is at least %.3g\n",
                                            i + 2, vname[j], cand.cell[i][vcr[j]], mag_get_d(lo));
                            }
                            arb_clear(cr); mag_clear(crm);
                            continue;
                        }
                    }
                    arb_clear(cr); mag_clear(crm);
                }
                if (fail_tol)
                {
                    /* proved beyond, or undecided because the reference is too coarse */
                    mag_t thu;
                    mag_init(thu);
                    arb_set_fmpq(t, rel_tol, prec);
                    arb_get_mag(thu, t);
                    mag_mul(thu, thu, zu);
                    arb_set_fmpq(t, abs_tol, prec);
                    arb_get_mag(a, t);
                    mag_max(thu, thu, a);
                    if (mag_cmp(lo, thu) <= 0 && (max_ulps < 0 || _mag_d_lower(lo) / ulp <= max_ulps))
                        undecided++;
                    else
                        bad_values++;
                    mag_clear(thu);
                    if (bad_values + undecided <= WORST)
                        fprintf(stdout, "row %zu, %s: candidate %s, reference %s +/- %s: error <= %.3g relative, %.3g ulps%s\n",
                                i + 2, vname[j], cand.cell[i][vc[j]], ref.cell[r][vr[j]], ref.cell[r][vrad[j]],
                                rel, ulps, mag_cmp(lo, thr) <= 0 ? " (reference too coarse to decide)" : "");
                }
                if (rel > worst[j].rel || worst[j].row == (size_t) -1)
                    worst[j].rel = rel, worst[j].ulps = ulps, worst[j].row = r;
                if (rel > rows_worst[r].rel)
                    rows_worst[r].rel = rel, rows_worst[r].ulps = ulps;
            }
        }
        arb_clear(mid); arb_clear(rad); arb_clear(c); arb_clear(e); arb_clear(z); arb_clear(t);
        mag_clear(up); mag_clear(lo); mag_clear(zl); mag_clear(zu); mag_clear(thr); mag_clear(a);
    }
    for (i = 0; i < ref.nrows; i++)
        if (!seen[i] && missing++ < WORST)
            fprintf(stdout, "missing: reference row %zu has no candidate row\n", i + 2);

    /* summary */
    printf("rows: reference %zu, candidate %zu, compared %zu, missing %zu, unmatched %zu, duplicate %zu\n",
           ref.nrows, cand.nrows, compared, missing, unmatched, dup);
    for (j = 0; j < 2; j++)
        if (worst[j].row != (size_t) -1)
        {
            size_t k;
            printf("column %s: worst error %.3g relative to |z|, %.3g ulps, at ", vname[j], worst[j].rel, worst[j].ulps);
            for (k = 0; k < nin; k++)
                printf("%s%s=%s", k ? " " : "", ref.header[icols_r[k]], ref.cell[worst[j].row][icols_r[k]]);
            printf("\n");
        }
    {
        /* the worst rows, by their worse part */
        size_t shown = 0, k;
        printf("worst rows:\n");
        while (shown < WORST && shown < compared)
        {
            size_t best = (size_t) -1;
            for (i = 0; i < ref.nrows; i++)
                if (seen[i] == 1 && (best == (size_t) -1 || rows_worst[i].rel > rows_worst[best].rel))
                    best = i;
            if (best == (size_t) -1)
                break;
            printf("  ");
            for (k = 0; k < nin; k++)
                printf("%s%s=%s", k ? " " : "", ref.header[icols_r[k]], ref.cell[best][icols_r[k]]);
            printf(": %.3g relative, %.3g ulps\n", rows_worst[best].rel, rows_worst[best].ulps);
            seen[best] = 2;
            shown++;
        }
    }
    {
        char *rt = fmpq_get_str(NULL, 10, rel_tol), *at = fmpq_get_str(NULL, 10, abs_tol);
        int fail = bad_values || undecided || missing || unmatched || dup || dishonest;
        if (declined_ok)
            printf("declined: %zu values (the candidate's estimate is above the tolerance), %zu of them "
                   "with an estimate below the actual error\n", declined, dishonest);
        printf("tolerance: rel %s, abs %s%s\n", rt, at, max_ulps >= 0 ? "" : ", ulps not limited");
        if (max_ulps >= 0)
            printf("max ulps: %g\n", max_ulps);
        printf("result: %s (%zu values beyond the tolerance, %zu undecided, %zu rows missing, %zu unmatched, %zu duplicate)\n",
               fail ? "FAIL" : "PASS", bad_values, undecided, missing, unmatched, dup);
        printf("%zu passed, %zu failed\n", compared * 2 - bad_values - undecided - declined,
               bad_values + undecided + missing + unmatched + dup + dishonest);
        flint_free(rt); flint_free(at);
        ret = fail ? 1 : 0;
    }
    goto done;

error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    if (keys != NULL)
        for (i = 0; i < ref.nrows; i++)
            free(keys[i].key);
    free(keys);
    free(seen);
    free(rows_worst);
    csv_free(&ref);
    csv_free(&cand);
    fmpq_clear(rel_tol); fmpq_clear(abs_tol);
    return ret;
}
