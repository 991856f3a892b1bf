/* capmob check DIR [--every K] [--jobs N]: checks a directory written by
   capmob run (a golden dataset) on its own terms: every table's SHA-256
   matches the manifest, and every K-th row, recomputed from the scene kept in
   the manifest at the scene's tolerance, gives a ball that overlaps the stored
   one.  Exit 0 when all holds, 1 otherwise, 2 for unreadable input. */

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <json-c/json.h>
#include "cli/cli.h"
#include "io/alloc.h"
#include "cli/pool.h"
#include "io/ball.h"
#include "io/csv.h"
#include "io/manifest.h"
#include "io/output.h"
#include "io/scene.h"

typedef struct
{
    const char *dir;
    size_t every;
    int jobs, method;
    capmob_engine_t engine;
}
check_args_t;

typedef struct
{
    const scene_t *s;
    const csv_table_t *t;
    int quantity, physical;
    long col_re, col_rr, col_im, col_ir;
    size_t every;
    size_t checked, bad, skipped;
    pthread_mutex_t lock;
    char first_bad[512];
}
check_job_t;

/* the point of stored row i, from the exact forms of its input columns
   (a column COL_exact when the table has one, else COL itself) and its
   model (text/inputs.c) */
static int
_stored_point(capmob_point_t p, const check_job_t *j, size_t i, char *msg, size_t len)
{
    const char **cols = text_input_columns(j->quantity, j->physical);
    char *exact[32], name[64];
    long c, m = csv_column(j->t, "model");
    int k;
    for (k = 0; cols[k] != NULL; k++)
    {
        snprintf(name, sizeof(name), "%s_exact", cols[k]);
        if ((c = csv_column(j->t, name)) < 0)
            c = csv_column(j->t, cols[k]);
        if (c < 0)
            return snprintf(msg, len, "no column '%s'", cols[k]), -1;
        exact[k] = j->t->cell[i][c];
    }
    if (m < 0)
        return snprintf(msg, len, "no column 'model'"), -1;
    return text_point_from_columns(p, j->quantity, j->physical, exact, j->t->cell[i][m], msg, len);
}

/* the recomputed row overlaps the stored balls */
static int
_row_agrees(const check_job_t *j, size_t i, const text_row_t *row, char *msg, size_t len)
{
    arb_t a, b;
    int good;
    arb_init(a); arb_init(b);
    good = io_parse_ball(a, j->t->cell[i][j->col_re], j->t->cell[i][j->col_rr], 256)
        && io_parse_ball(b, row->re, row->re_rad, 256) && arb_overlaps(a, b)
        && io_parse_ball(a, j->t->cell[i][j->col_im], j->t->cell[i][j->col_ir], 256)
        && io_parse_ball(b, row->im, row->im_rad, 256) && arb_overlaps(a, b);
    if (!good)
        snprintf(msg, len, "stored %s +/- %s, %s +/- %s; recomputed %s +/- %s, %s +/- %s",
                 j->t->cell[i][j->col_re], j->t->cell[i][j->col_rr], j->t->cell[i][j->col_im],
                 j->t->cell[i][j->col_ir], row->re, row->re_rad, row->im, row->im_rad);
    arb_clear(a); arb_clear(b);
    return good;
}

/* the pool's item k: row k * every */
static void
_check_item(void *ctx, size_t k)
{
    check_job_t *j = ctx;
    size_t i = k * j->every;
    capmob_point_t p;
    text_row_t row;
    char msg[256];
    int good = 0, parsed;

    capmob_point_init(p);
    parsed = _stored_point(p, j, i, msg, sizeof(msg)) == 0;
    if (parsed && (j->s->opts.engine != CAPMOB_ENGINE_ARB || j->s->opts.tol->method == CAPMOB_METHOD_DIRECT)
        && cli_direct_terms(p, j->quantity, j->s->opts.digits) > CLI_DIRECT_TERMS_MAX)
    {
        /* the MPFR engine and the direct method sum directly: out of reach (b -> 0) */
        capmob_point_clear(p);
        pthread_mutex_lock(&j->lock);
        j->skipped++;
        pthread_mutex_unlock(&j->lock);
        return;
    }
    if (parsed && text_eval_point(&row, j->quantity, p, &j->s->opts) == CAPMOB_OK)
    {
        good = _row_agrees(j, i, &row, msg, sizeof(msg));
        text_row_clear(&row);
    }
    capmob_point_clear(p);
    pthread_mutex_lock(&j->lock);
    j->checked++;
    if (!good && j->bad++ == 0)
        snprintf(j->first_bad, sizeof(j->first_bad), "row %zu: %s", i + 2, msg);
    pthread_mutex_unlock(&j->lock);
}

static void
_check_usage(void)
{
    printf("usage: capmob check DIR [--every K] [--jobs N] [--engine arb|mpfr] [--method direct|fraction]\n"
           "  checks the tables of a capmob run against their manifest (SHA-256) and\n"
           "  recomputes every K-th row (default every row): the balls must overlap;\n"
           "  with --engine mpfr the rows are recomputed by the MPFR engine (a value\n"
           "  and an estimated radius) and must lie within the stored balls; with\n"
           "  --method the Arb rows use that method (direct: rows past 2e6 terms skipped)\n");
}

/* an option with a value; 0 or -1 with a message */
static int
_check_option(check_args_t *a, const char *o, const char *v, char *msg, size_t len)
{
    if (!strcmp(o, "--engine"))
    {
        a->engine = capmob_engine_from_name(v);
        if (a->engine != CAPMOB_ENGINE_ARB && a->engine != CAPMOB_ENGINE_MPFR)
            return snprintf(msg, len, "option '--engine': '%s' is not arb or mpfr", v), -1;
    }
    else if (!strcmp(o, "--method"))
    {
        a->method = !strcmp(v, "direct") ? CAPMOB_METHOD_DIRECT : !strcmp(v, "fraction") ? CAPMOB_METHOD_FRACTION
            : !strcmp(v, "auto") ? CAPMOB_METHOD_AUTO : -1;
        if (a->method < 0)
            return snprintf(msg, len, "option '--method': '%s' is not auto, direct or fraction", v), -1;
    }
    else
    {
        char *end;
        long n = strtol(v, &end, 10);
        if (*end != '\0' || n < 1 || n > 1000000)
            return snprintf(msg, len, "option '%s': '%s' is not a whole number >= 1", o, v), -1;
        if (o[2] == 'e')
            a->every = n;
        else
            a->jobs = (int) FLINT_MIN(n, 256);
    }
    return 0;
}

/* 0: parsed; 1: --help printed; -1: error */
static int
_check_args(check_args_t *a, int argc, char **argv, char *msg, size_t len)
{
    int i;
    a->dir = NULL;
    a->every = 1;
    a->jobs = 1;
    a->method = -1;
    a->engine = CAPMOB_ENGINE_ARB;
    for (i = 2; i < argc; i++)
    {
        const char *o = argv[i];
        if (!strcmp(o, "--help") || !strcmp(o, "-h"))
            return _check_usage(), 1;
        if ((!strcmp(o, "--engine") || !strcmp(o, "--method") || !strcmp(o, "--every")
             || !strcmp(o, "--jobs")) && i + 1 < argc)
        {
            if (_check_option(a, o, argv[++i], msg, len) != 0)
                return -1;
        }
        else if (o[0] == '-')
            return snprintf(msg, len, "unknown option '%s'", o), -1;
        else
            a->dir = o;
    }
    if (a->dir == NULL)
        return snprintf(msg, len, "usage: capmob check DIR [--every K] [--jobs N]"), -1;
    return 0;
}

/* the manifest's scene is the text it keeps (SHA-256), and its tables are
   the scene's quantities, each once, in the scene's order */
static int
_check_lists(json_object *man, json_object *sc, json_object *tl, const scene_t *s, const char *path,
             char *msg, size_t len)
{
    json_object *fv;
    char hex[65];
    size_t t, n = json_object_array_length(tl);
    out_sha256_hex(hex, s->text, strlen(s->text));
    if (strcmp(hex, io_json_str(sc, "sha256")))
        return snprintf(msg, len, "%s: the scene's SHA-256 is %s, the manifest says %s (the scene text was edited)",
                        path, hex, io_json_str(sc, "sha256")), -1;
    {
        /* the manifest's tolerance is the scene's (an edited rel_tol would loosen the radii check) */
        json_object *tol;
        int exact;
        char *rt = text_format_fmpq(s->opts.tol->rel_tol, &exact), *at = text_format_fmpq(s->opts.tol->abs_tol, &exact);
        int same = json_object_object_get_ex(man, "tolerance", &tol) && !strcmp(rt, io_json_str(tol, "rel_tol"))
            && !strcmp(at, io_json_str(tol, "abs_tol"));
        flint_free(rt); flint_free(at);
        if (!same)
            return snprintf(msg, len, "%s: the tolerance is not the scene's (rel_tol %s, abs_tol %s)", path,
                            io_json_str(tol, "rel_tol"), io_json_str(tol, "abs_tol")), -1;
    }
    if (!json_object_object_get_ex(man, "format_version", &fv) || json_object_get_int(fv) != 1)
        return snprintf(msg, len, "%s: not a format-1 manifest (docs/table-format.md): regenerate it with "
                        "this capmob", path), -1;
    if (n != (size_t) s->nquantities)
        return snprintf(msg, len, "%s: %zu tables, the scene has %d quantities", path, n, s->nquantities), -1;
    for (t = 0; t < n; t++)
        if (strcmp(io_json_str(json_object_array_get_idx(tl, t), "quantity"), capmob_quantity_name(s->quantity[t])))
            return snprintf(msg, len, "%s: table %zu is '%s', the scene's quantity %zu is '%s'", path, t + 1,
                            io_json_str(json_object_array_get_idx(tl, t), "quantity"), t + 1,
                            capmob_quantity_name(s->quantity[t])), -1;
    return 0;
}

/* the manifest, and the scene it keeps (to recompute rows with) */
static int
_check_manifest(json_object **man, json_object **tl, scene_t *s, const check_args_t *a, char *msg, size_t len)
{
    json_object *sc, *v;
    char *path = out_join(a->dir, "manifest.json"), *label;
    const char *text;
    int r;
    *man = json_object_from_file(path);
    if (*man == NULL || !json_object_object_get_ex(*man, "scene", &sc)
        || !json_object_object_get_ex(sc, "text", &v) || !json_object_object_get_ex(*man, "tables", tl))
        return snprintf(msg, len, "%s: not a capmob manifest", path), free(path), -1;
    text = json_object_get_string(v);
    label = io_malloc(strlen(path) + 16);
    sprintf(label, "%s (scene)", path);
    r = scene_read_text(s, label, text, strlen(text), msg, len);
    free(label);
    if (r != 0)
        return free(path), -1;
    r = _check_lists(*man, sc, *tl, s, path, msg, len);
    free(path);
    if (r != 0)
        return -1;
    s->opts.engine = a->engine;               /* mpfr: the second opinion, recomputed without Arb */
    s->max_rows = 100000000;                  /* the run planned these rows already */
    if (a->method >= 0)
        s->opts.tol->method = a->method;      /* the other Arb method, as a second route */
    return 0;
}

/* the double a stored ball decides, with its flag and the two columns
   that write it (docs/table-format.md): a ball that decides a double must
   say so and write that double (decimal and hex); a flag 1 the printed ball
   does not decide (the printed radius covers the midpoint's rounding too)
   needs a double whose rounding interval meets the ball; flag 0 is nan */
static int
_double_ok(const char *mid, const char *rad, const char *dbl, const char *flag, const char *hexs, char *why,
           size_t len)
{
    arb_t x, lo;
    double d, v = strtod(dbl, NULL), hv = strtod(hexs, NULL);
    int ok = 1;
    arb_init(x); arb_init(lo);
    if (!io_parse_ball(x, mid, rad, 256))
        ok = 0, snprintf(why, len, "the ball %s +/- %s is not a number", mid, rad);
    else if (capmob_ball_get_double(&d, x))
    {
        if (strcmp(flag, "1") || v != d || hv != d)
            ok = 0, snprintf(why, len, "the ball decides the double %.17g, the row says %s (flag %s, hex %s)", d,
                             dbl, flag, hexs);
    }
    else if (!strcmp(flag, "1"))
    {
        /* the double's rounding interval [v - u/2, v + u/2] must meet the ball */
        int e;
        frexp(v, &e);
        arb_set_d(lo, v);
        mag_set_d(arb_radref(lo), ldexp(1.0, e - 54));
        if (!isfinite(v) || hv != v || !arb_overlaps(lo, x))
            ok = 0, snprintf(why, len, "the double %s (hex %s) is not a rounding of %s +/- %s", dbl, hexs, mid, rad);
    }
    else if (strcmp(flag, "0") || strcmp(dbl, "nan") || strcmp(hexs, "nan"))
        ok = 0, snprintf(why, len, "an undecided double is nan with flag 0 (the row: %s, %s, %s)", dbl, flag, hexs);
    arb_clear(x); arb_clear(lo);
    return ok;
}

/* the printed radii within the manifest's tolerance, max(abs, rel |z|) */
static int
_radii_ok(const csv_table_t *t, size_t i, const check_job_t *j, const fmpq_t rel, const fmpq_t abs_, char *why,
          size_t len)
{
    arb_t zr, zi, z, thr, a;
    int ok;
    arb_init(zr); arb_init(zi); arb_init(z); arb_init(thr); arb_init(a);
    ok = io_parse_ball(zr, t->cell[i][j->col_re], t->cell[i][j->col_rr], 256)
        && io_parse_ball(zi, t->cell[i][j->col_im], t->cell[i][j->col_ir], 256);
    if (ok)
    {
        mag_t zl, r, tm;
        mag_init(zl); mag_init(r); mag_init(tm);
        arb_hypot(z, zr, zi, 256);
        arb_get_mag_lower(zl, z);
        arb_set_fmpq(thr, rel, 256);
        arb_get_mag_lower(tm, thr);
        mag_mul_lower(tm, tm, zl);
        arb_set_fmpq(a, abs_, 256);
        arb_get_mag_lower(zl, a);
        mag_max(tm, tm, zl);
        mag_max(r, arb_radref(zr), arb_radref(zi));
        ok = mag_cmp(r, tm) <= 0;
        if (!ok)
            snprintf(why, len, "radii %s, %s exceed the tolerance", t->cell[i][j->col_rr], t->cell[i][j->col_ir]);
        mag_clear(zl); mag_clear(r); mag_clear(tm);
    }
    else
        snprintf(why, len, "a value or radius is not a number");
    arb_clear(zr); arb_clear(zi); arb_clear(z); arb_clear(thr); arb_clear(a);
    return ok;
}

/* The table as a whole (not only the sampled rows): its row count, its rows
   the scene's rows in the scene's order (the shard's slice), every double
   and flag consistent with its ball, every radius within the tolerance.
   0 holds, 1 with the first reason said on stdout. */
static int
_check_structure(const check_job_t *j, json_object *man, json_object *e, const char *path)
{
    scene_row_t *rows;
    size_t nrows, lo = 0, hi, i;
    char cols[SCENE_MAX_COLS][32], msg[512], why[512];
    int ncols, k, bad = 0, certified = csv_column(j->t, "re_rad") >= 0;
    long dc[2][3];
    json_object *v, *sh, *tol;
    fmpq_t rel, abs_;
    if (scene_rows(&rows, &nrows, cols, &ncols, j->s, j->quantity, msg, sizeof(msg)) != 0)
        return printf("%s: the manifest's scene does not plan: %s\n", path, msg), 1;
    hi = nrows;
    if (json_object_object_get_ex(man, "shard", &sh) && sh != NULL)
    {
        json_object *ki, *ni;
        json_object_object_get_ex(sh, "index", &ki);
        json_object_object_get_ex(sh, "count", &ni);
        lo = nrows * (size_t) (json_object_get_int(ki) - 1) / (size_t) json_object_get_int(ni);
        hi = nrows * (size_t) json_object_get_int(ki) / (size_t) json_object_get_int(ni);
    }
    json_object_object_get_ex(e, "rows", &v);
    if (j->t->nrows != (size_t) json_object_get_int64(v) || j->t->nrows != hi - lo)
        bad = printf("%s: %zu rows; the manifest says %lld, the scene plans %zu\n", path, j->t->nrows,
                     (long long) json_object_get_int64(v), hi - lo) > 0;
    for (k = 0; k < 2; k++)
    {
        dc[k][0] = csv_column(j->t, k ? "im_double" : "re_double");
        dc[k][1] = csv_column(j->t, k ? "im_double_ok" : "re_double_ok");
        dc[k][2] = csv_column(j->t, k ? "im_hex" : "re_hex");
        if (dc[k][0] < 0 || dc[k][1] < 0 || dc[k][2] < 0)
            bad = printf("%s: no column %s (format 1, docs/table-format.md)\n", path,
                         dc[k][0] < 0 ? "re_double" : dc[k][1] < 0 ? "re_double_ok" : "re_hex") > 0;
    }
    fmpq_init(rel); fmpq_init(abs_);
    json_object_object_get_ex(man, "tolerance", &tol);
    if (capmob_parse_rational(rel, io_json_str(tol, "rel_tol"), msg, sizeof(msg)) != 0
        || capmob_parse_rational(abs_, io_json_str(tol, "abs_tol"), msg, sizeof(msg)) != 0)
        bad = printf("%s: the manifest's tolerance is not a pair of decimals\n", path) > 0;
    for (i = 0; i < j->t->nrows && !bad; i++)
    {
        capmob_point_t p, q;
        char *ks = NULL, *kt = NULL;
        capmob_point_init(p); capmob_point_init(q);
        if (lo + i < hi && scene_row_point(p, rows + lo + i, j->quantity, j->s, msg, sizeof(msg)) == 0
            && _stored_point(q, j, i, msg, sizeof(msg)) == 0)
        {
            ks = scene_point_key(p, j->quantity);
            kt = scene_point_key(q, j->quantity);
        }
        if (ks == NULL || strcmp(ks, kt))
            bad = printf("%s: row %zu is not the scene's row %zu (%s)\n", path, i + 2, lo + i + 1,
                         kt ? kt : msg) > 0;
        for (k = 0; k < 2 && !bad && certified && dc[k][0] >= 0; k++)
            if (!_double_ok(j->t->cell[i][k ? j->col_im : j->col_re], j->t->cell[i][k ? j->col_ir : j->col_rr],
                            j->t->cell[i][dc[k][0]], j->t->cell[i][dc[k][1]], j->t->cell[i][dc[k][2]], why, sizeof(why)))
                bad = printf("%s: row %zu, %s: %s\n", path, i + 2, k ? "im" : "re", why) > 0;
        if (!bad && certified && !_radii_ok(j->t, i, j, rel, abs_, why, sizeof(why)))
            bad = printf("%s: row %zu: %s\n", path, i + 2, why) > 0;
        free(ks); free(kt);
        capmob_point_clear(p); capmob_point_clear(q);
    }
    fmpq_clear(rel); fmpq_clear(abs_);
    free(rows);
    return bad;
}

static int _check_table_file(json_object *man, json_object *e, const scene_t *s, const check_args_t *a,
                             const char *path, char *msg, size_t len);

/* one table: its checksum, then every K-th row recomputed; 0 agrees, 1
   disagrees (said on stdout), -1 unreadable (msg) */
static int
_check_table(json_object *man, json_object *e, const scene_t *s, const check_args_t *a, char *msg, size_t len)
{
    json_object *f, *h, *qn;
    char *path = NULL;
    int r;
    if (!json_object_object_get_ex(e, "file", &f) || !json_object_object_get_ex(e, "sha256", &h)
        || !json_object_object_get_ex(e, "quantity", &qn))
        return snprintf(msg, len, "%s/manifest.json: a table entry lacks file, sha256 or quantity", a->dir), -1;
    if (!io_manifest_table_name_ok(json_object_get_string(f), json_object_get_string(qn)))
        return snprintf(msg, len, "%s/manifest.json: a table names the file '%s', not QUANTITY.csv for its "
                        "quantity (a manifest may not point outside its directory)", a->dir,
                        json_object_get_string(f)), -1;
    path = out_join(a->dir, json_object_get_string(f));
    r = _check_table_file(man, e, s, a, path, msg, len);
    free(path);
    return r;
}

/* the same, the table at path */
static int
_check_table_file(json_object *man, json_object *e, const scene_t *s, const check_args_t *a, const char *path,
                  char *msg, size_t len)
{
    json_object *h, *qn;
    csv_table_t tab;
    check_job_t j;
    char *data, hex[65];
    size_t dl;
    json_object_object_get_ex(e, "sha256", &h);
    json_object_object_get_ex(e, "quantity", &qn);
    if ((data = out_read_file(path, &dl, msg, len)) == NULL)
        return -1;
    out_sha256_hex(hex, data, dl);
    free(data);
    if (strcmp(hex, json_object_get_string(h)))
        return printf("%s: SHA-256 %s, the manifest says %s\n", path, hex, json_object_get_string(h)), 1;
    if (csv_read(&tab, path, msg, len) != 0)
        return -1;
    memset(&j, 0, sizeof(j));
    j.s = s;
    j.t = &tab;
    j.quantity = capmob_quantity_from_name(json_object_get_string(qn));
    j.col_re = csv_column(&tab, "re");
    j.col_rr = csv_column(&tab, "re_rad");
    j.col_im = csv_column(&tab, "im");
    j.col_ir = csv_column(&tab, "im_rad");
    if (j.col_rr < 0)
    {
        /* a table of an estimating engine (docs/table-format.md) */
        j.col_rr = csv_column(&tab, "re_err_est");
        j.col_ir = csv_column(&tab, "im_err_est");
    }
    j.physical = csv_column(&tab, "unit") >= 0;
    if (j.quantity < 0 || j.col_re < 0 || j.col_rr < 0 || j.col_im < 0 || j.col_ir < 0)
        return csv_free(&tab), snprintf(msg, len, "%s: not a capmob table", path), -1;
    if (_check_structure(&j, man, e, path) != 0)
        return csv_free(&tab), 1;
    j.every = a->every;
    pthread_mutex_init(&j.lock, NULL);
    cli_pool_run((tab.nrows + a->every - 1) / a->every, a->jobs, _check_item, &j, NULL);
    pthread_mutex_destroy(&j.lock);
    printf("%s: SHA-256 ok, rows, doubles and radii ok, %zu of %zu rows recomputed, %zu disagree%s%s", path, j.checked, tab.nrows,
           j.bad, j.bad ? ": first " : "", j.bad ? j.first_bad : "");
    if (j.skipped)
        printf(" (%zu rows skipped: the direct sum would need more than %.0e terms)",
               j.skipped, CLI_DIRECT_TERMS_MAX);
    printf("\n");
    csv_free(&tab);
    return j.bad != 0;
}

int
cmd_check(int argc, char **argv)
{
    check_args_t a;
    json_object *man = NULL, *tl;
    scene_t s;
    char msg[1400];
    size_t t, ntab;
    int r, ret = 2, failures = 0;

    memset(&s, 0, sizeof(s));
    if ((r = _check_args(&a, argc, argv, msg, sizeof(msg))) != 0)
    {
        if (r > 0)
            return 0;
        goto error;
    }
    if (_check_manifest(&man, &tl, &s, &a, msg, sizeof(msg)) != 0)
        goto error;
    ntab = json_object_array_length(tl);
    for (t = 0; t < ntab; t++)
    {
        if ((r = _check_table(man, json_object_array_get_idx(tl, t), &s, &a, msg, sizeof(msg))) < 0)
            goto error;
        failures += r;
    }
    printf("%zu passed, %d failed\n", ntab - (size_t) failures, failures);
    ret = failures ? 1 : 0;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    if (man != NULL)
        json_object_put(man);
    if (s.text != NULL)
        scene_clear(&s);
    return ret;
}
