/* capmob run SCENE -o DIR [--jobs N] [--shard K/N] [--progress|--no-progress]

   One CSV table per quantity of the scene and a JSON manifest
   (docs/scenes.md).  Every point is checked before any is computed; the
   points are computed by --jobs threads (cli/pool.c), each row independently,
   so the bytes do not depend on the number of threads; tables and manifest
   are written atomically (a temporary file, then rename), and only when every
   row met its tolerance.  --shard K/N computes the K-th of N contiguous
   slices of every table (capmob merge, cli/merge.c, joins them).

   The phases: the options (_run_args), the plan (_run_plan: rows, slices,
   the ur/utheta twins), the computation (_run_compute, one table at a time),
   the tables' text (_run_collect: all rows or none) and the files
   (_run_write: the tables, then the manifest). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <json-c/json.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "cli/pool.h"
#include "io/manifest.h"
#include "io/output.h"
#include "io/scene.h"

#ifndef CAPMOB_GIT_REVISION
#define CAPMOB_GIT_REVISION "unknown"
#endif

typedef struct
{
    const char *scene_path, *dir;
    int jobs, shard_k, shard_n, sharded, progress, timing, force;
    size_t max_rows;
    capmob_engine_t engine;
}
run_args_t;

/* One table's computation: its rows [lo, hi) and what each gave. */
typedef struct job_s
{
    const scene_t *s;
    int quantity;
    const scene_row_t *rows;
    size_t nrows, lo, hi;       /* all rows of the table, and the slice computed */
    char cols[SCENE_MAX_COLS][32];
    int ncols, physical;
    char **lines;               /* one formatted row each */
    int need_exact[32];         /* input k gets a column k_exact (any row of the table
                                   not a finite decimal: the same in every shard) */
    int *status;
    char (*reason)[256];
    slong *prec;
    char *filled;               /* rows already computed (by the twin job) */
    /* ur only: the utheta job whose rows share points, and for each ur row
       the utheta row at the same point or -1.  A twin pair is computed by the
       ur job's worker, which writes the utheta job's row too: safe because
       the two jobs run one after the other (ur first, _run_compute) and the
       utheta job then skips the rows marked filled. */
    struct job_s *twin_job;
    long *twin;
    char *table;                /* the table's text, once every row is in */
    size_t tlen;
    slong maxprec;
}
job_t;

/* the outcome of row i of job j at point p: its line (text/table.c) */
static void
_store(job_t *j, size_t i, int status, const capmob_point_t p, const text_row_t *row)
{
    text_table_inputs_t in;
    size_t r = i - j->lo, l;
    char *a, *b;
    j->status[r] = status;
    snprintf(j->reason[r], 256, "%s", row->reason);
    j->prec[r] = row->prec;
    if (status != CAPMOB_OK)
        return;
    text_table_inputs_init(&in, p, j->quantity);
    a = text_table_row(&in, row, 0);
    b = text_table_exact_cells(&in, j->need_exact);
    l = strlen(a) + strlen(b) + 2;
    j->lines[r] = io_malloc(l);               /* sized to the row: no line is cut */
    snprintf(j->lines[r], l, "%s%s\n", a, b);
    flint_free(a); flint_free(b);
    text_table_inputs_clear(&in);
}

/* the pool's item k: row lo + k of the job */
static void
_job_item(void *ctx, size_t k)
{
    job_t *j = ctx;
    size_t i = j->lo + k;
    capmob_point_t p;
    text_row_t row, rt;
    char msg[256];
    int st;

    if (j->filled[k])
        return;
    capmob_point_init(p);
    if (scene_row_point(p, j->rows + i, j->quantity, j->s, msg, sizeof(msg)) != 0)
    {
        j->status[k] = CAPMOB_ERR_INPUT;
        snprintf(j->reason[k], 256, "%s", msg);
    }
    else if (j->twin != NULL && j->twin[k] >= 0)
    {
        /* U_r and U_theta at the same point: one sum for both */
        job_t *u = j->twin_job;
        size_t t = (size_t) j->twin[k];
        st = text_eval_deformation(&row, &rt, p, &j->s->opts);
        _store(j, i, st, p, &row);
        _store(u, t, st, p, &rt);
        u->filled[t - u->lo] = 1;
        text_row_clear(&row);
        text_row_clear(&rt);
    }
    else
    {
        st = text_eval_point(&row, j->quantity, p, &j->s->opts);
        /* the estimating engines are judged by capmob verify, not by the scene's tolerance */
        if (j->s->opts.engine != CAPMOB_ENGINE_ARB && st == CAPMOB_DECLINED)
            st = CAPMOB_OK;
        _store(j, i, st, p, &row);
        text_row_clear(&row);
    }
    capmob_point_clear(p);
}

static int
_shard(int *k, int *n, const char *s, char *msg, size_t len)
{
    char *end;
    long a = strtol(s, &end, 10), b;
    if (*end != '/')
        return snprintf(msg, len, "option '--shard': '%s' is not K/N", s), -1;
    b = strtol(end + 1, &end, 10);
    if (*end != '\0' || b < 1 || a < 1 || a > b || b > 100000)
        return snprintf(msg, len, "option '--shard': '%s' is not K/N with 1 <= K <= N", s), -1;
    *k = (int) a;
    *n = (int) b;
    return 0;
}

static void
_run_usage(void)
{
    printf("usage: capmob run SCENE -o DIR [--jobs N] [--shard K/N] [--progress|--no-progress]\n"
           "                  [--engine arb|mpfr|double] [--timing] [--force] [--max-rows N]\n"
           "  writes DIR/QUANTITY.csv for each quantity of the scene and DIR/manifest.json\n"
           "  (docs/scenes.md, docs/table-format.md); all tables or none.  mpfr and double\n"
           "  write estimates (certified = 0), to be checked with capmob verify.  Two runs\n"
           "  of one scene with SOURCE_DATE_EPOCH set write the same bytes; --timing adds\n"
           "  DIR/timing.json, the one file that differs.  DIR appears whole or not at\n"
           "  all (one rename); an existing DIR that is not empty is refused, unless\n"
           "  --force, which replaces it.\n");
}

/* an option that takes a value: -o, --jobs, --shard */
static int
_run_value_option(run_args_t *a, const char *opt, const char *v, char *msg, size_t len)
{
    if (!strcmp(opt, "-o"))
    {
        if (*v == '\0')
            return snprintf(msg, len, "option '-o': the output directory is empty"), -1;
        a->dir = v;
    }
    else if (!strcmp(opt, "--jobs"))
    {
        char *end;
        a->jobs = (int) strtol(v, &end, 10);
        if (*end != '\0' || a->jobs < 1 || a->jobs > 256)
            return snprintf(msg, len, "option '--jobs': '%s' is not a whole number from 1 to 256", v), -1;
    }
    else
    {
        if (_shard(&a->shard_k, &a->shard_n, v, msg, len))
            return -1;
        a->sharded = 1;
    }
    return 0;
}

/* 0: parsed; 1: --help printed; -1: error in msg */
static int
_run_args(run_args_t *a, int argc, char **argv, char *msg, size_t len)
{
    int i;
    memset(a, 0, sizeof(*a));
    a->jobs = a->shard_k = a->shard_n = 1;
    a->progress = -1;
    a->engine = CAPMOB_ENGINE_ARB;
    for (i = 2; i < argc; i++)
    {
        const char *o = argv[i];
        if (!strcmp(o, "--help") || !strcmp(o, "-h"))
            return _run_usage(), 1;
        if (!strcmp(o, "--progress") || !strcmp(o, "--no-progress"))
            a->progress = o[2] == 'p';
        else if (!strcmp(o, "--timing"))
            a->timing = 1;
        else if (!strcmp(o, "--force"))
            a->force = 1;
        else if (!strcmp(o, "--engine") && i + 1 < argc)
        {
            int e = capmob_engine_from_name(argv[++i]);
            if (e < 0)
                return snprintf(msg, len, "option '--engine': '%s' is not arb, mpfr or double", argv[i]), -1;
            a->engine = e;
        }
        else if (!strcmp(o, "--max-rows") && i + 1 < argc)
        {
            char *end;
            unsigned long long v = strtoull(argv[++i], &end, 10);
            if (*end != '\0' || argv[i][0] == '-' || v < 1 || v > 100000000ULL)
                return snprintf(msg, len, "option '--max-rows': '%s' is not a whole number from 1 to 100000000", argv[i]), -1;
            a->max_rows = (size_t) v;
        }
        else if (!strcmp(o, "-o") || !strcmp(o, "--jobs") || !strcmp(o, "--shard"))
        {
            if (i + 1 >= argc)
                return snprintf(msg, len, "option '%s' needs a value", o), -1;
            if (_run_value_option(a, o, argv[++i], msg, len) != 0)
                return -1;
        }
        else if (o[0] == '-')
            return snprintf(msg, len, "unknown option '%s'", o), -1;
        else if (a->scene_path == NULL)
            a->scene_path = o;
        else
            return snprintf(msg, len, "more than one scene: '%s'", o), -1;
    }
    if (a->scene_path == NULL || a->dir == NULL)
        return snprintf(msg, len, "usage: capmob run SCENE -o DIR (see capmob run --help)"), -1;
    if (a->progress < 0)
        a->progress = isatty(2);
    return 0;
}

/* every point of one table checked, its slice and whether its inputs are physical */
static int
_plan_table(job_t *j, const scene_t *s, int quantity, const run_args_t *a, char *msg, size_t len)
{
    scene_row_t *rows;
    capmob_point_t p;
    size_t r;
    int ret = 0;
    if (scene_rows(&rows, &j->nrows, j->cols, &j->ncols, s, quantity, msg, len) != 0)
        return -1;
    j->s = s;
    j->quantity = quantity;
    j->rows = rows;
    if (j->nrows == 0)
        return snprintf(msg, len, "%s: the grid is empty for '%s'", a->scene_path,
                        capmob_quantity_name(quantity)), -1;
    j->lo = j->nrows * (size_t) (a->shard_k - 1) / a->shard_n;
    j->hi = j->nrows * (size_t) a->shard_k / a->shard_n;
    capmob_point_init(p);
    for (r = 0; r < j->nrows && ret == 0; r++)
    {
        text_table_inputs_t in;
        int k;
        scene_row_point(p, rows + r, quantity, s, msg, len);
        if (r == 0)
            j->physical = p->phys;
        else if (p->phys != j->physical)
        {
            snprintf(msg, len, "%s: a table mixes physical and reduced inputs", a->scene_path);
            ret = -1;
        }
        text_table_inputs_init(&in, p, quantity);
        for (k = 0; k < in.n; k++)
            j->need_exact[k] |= !in.is_decimal[k];
        text_table_inputs_clear(&in);
    }
    capmob_point_clear(p);
    return ret;
}

static void
_job_alloc(job_t *j)
{
    size_t n = j->hi - j->lo;
    j->lines = io_calloc(n + 1, sizeof(char *));
    j->status = io_calloc(n + 1, sizeof(int));
    j->reason = io_calloc(n + 1, 256);
    j->prec = io_calloc(n + 1, sizeof(slong));
    j->filled = io_calloc(n + 1, 1);
}

static void
_job_clear(job_t *j)
{
    size_t r;
    if (j->lines != NULL)
        for (r = 0; r < j->hi - j->lo; r++)
            free(j->lines[r]);
    free(j->lines); free(j->status); free(j->reason); free(j->prec);
    free(j->filled); free(j->twin); free(j->table);
    free((void *) j->rows);
}

/* ur and utheta rows at the same point are computed together: twins only at
   the same index of two tables with the same columns and rows, so that every
   shard pairs the same rows as an unsharded run */
static void
_pair_twins(job_t *a, job_t *b)
{
    char va[SCENE_MAX_COLS][128], vb[SCENE_MAX_COLS][128];
    int same = a->ncols == b->ncols && a->nrows == b->nrows, c;
    size_t i;
    for (c = 0; same && c < a->ncols; c++)
        same = !strcmp(a->cols[c], b->cols[c]);
    a->twin = io_malloc((a->hi - a->lo + 1) * sizeof(long));
    a->twin_job = b;
    for (i = a->lo; i < a->hi; i++)
    {
        int eq = same;
        a->twin[i - a->lo] = -1;
        if (!eq)
            continue;
        scene_row_values(va, a->rows + i, a->cols, a->ncols);
        scene_row_values(vb, b->rows + i, b->cols, b->ncols);
        for (c = 0; eq && c < a->ncols; c++)
            eq = !strcmp(va[c], vb[c]);
        if (eq)
            a->twin[i - a->lo] = (long) i;
    }
}

/* the plan: one job per quantity, in the scene's order */
static int
_run_plan(job_t *J, const scene_t *s, const run_args_t *a, int *qr, int *qt, char *msg, size_t len)
{
    int q;
    *qr = *qt = -1;
    for (q = 0; q < s->nquantities; q++)
    {
        if (_plan_table(J + q, s, s->quantity[q], a, msg, len) != 0)
            return -1;
        _job_alloc(J + q);
        if (s->quantity[q] == CAPMOB_UR)
            *qr = q;
        if (s->quantity[q] == CAPMOB_UTHETA)
            *qt = q;
    }
    if (*qr >= 0 && *qt >= 0 && a->engine == CAPMOB_ENGINE_ARB)
        _pair_twins(J + *qr, J + *qt);
    return 0;
}

/* all rows or none: the table's text, or 1 with the first failed row */
static int
_run_collect(job_t *j, const char *scene_path, char *msg, size_t len)
{
    size_t n = j->hi - j->lo, r, cap, used;
    char *head;
    for (r = 0; r < n; r++)
        if (j->status[r] != CAPMOB_OK)
            return snprintf(msg, len, "%s: %s row %zu: %s", scene_path, capmob_quantity_name(j->quantity),
                            j->lo + r + 1, j->reason[r]), 1;
    head = text_table_header(j->quantity, j->physical, j->s->opts.engine == CAPMOB_ENGINE_ARB, 0, j->need_exact);
    cap = strlen(head) + 2;
    for (r = 0; r < n; r++)
        cap += strlen(j->lines[r]);
    j->table = io_malloc(cap);
    used = snprintf(j->table, cap, "%s\n", head);
    flint_free(head);
    for (r = 0; r < n; r++)
    {
        size_t l = strlen(j->lines[r]);
        memcpy(j->table + used, j->lines[r], l + 1);
        used += l;
        j->maxprec = FLINT_MAX(j->maxprec, j->prec[r]);
    }
    j->tlen = used;
    return 0;
}

/* every table, ur before utheta whatever their order in the scene (the twins) */
static int
_run_compute(job_t *J, int nq, int qr, int qt, const run_args_t *a, double t0, char *msg, size_t len)
{
    int q;
    for (q = 0; q < nq; q++)
    {
        int qq = q;
        job_t *j;
        char label[64];
        cli_progress_t pr;
        if (qr >= 0 && qt >= 0)
            qq = (q == qt && qt < qr) ? qr : (q == qr && qt < qr) ? qt : q;
        j = J + qq;
        snprintf(label, sizeof(label), "capmob run: %-11s", capmob_quantity_name(j->quantity));
        pr.on = a->progress;
        pr.label = label;
        pr.unit = "rows";
        pr.t0 = t0;
        cli_pool_run(j->hi - j->lo, a->jobs, _job_item, j, &pr);
        if (_run_collect(j, a->scene_path, msg, len) != 0)
            return 1;
    }
    return 0;
}

/* the command line as recorded: what decides the bytes of the tables, the
   scene by its file name, the output directory as "DIR" (the directory of
   the manifest) and the engine; --jobs, --shard (the manifest's "shard"),
   --progress and --timing are left out, so that two runs of one scene write
   the same manifest whatever their directory, threads or shards */
static json_object *
_run_command(const run_args_t *a)
{
    json_object *c = json_object_new_array();
    const char *base = strrchr(a->scene_path, '/');
    json_object_array_add(c, json_object_new_string("capmob"));
    json_object_array_add(c, json_object_new_string("run"));
    json_object_array_add(c, json_object_new_string(base ? base + 1 : a->scene_path));
    json_object_array_add(c, json_object_new_string("-o"));
    json_object_array_add(c, json_object_new_string("DIR"));
    if (a->engine != CAPMOB_ENGINE_ARB)
    {
        json_object_array_add(c, json_object_new_string("--engine"));
        json_object_array_add(c, json_object_new_string(capmob_engine_name(a->engine)));
    }
    return c;
}

/* a tolerance as a decimal string, with the exact fraction when it is not one */
static void
_tol_add(json_object *tol, const char *key, const fmpq_t q)
{
    int exact;
    char *d = text_format_fmpq(q, &exact), name[32];
    json_object_object_add(tol, key, json_object_new_string(d));
    if (!exact)
    {
        char *f = fmpq_get_str(NULL, 10, q);
        snprintf(name, sizeof(name), "%s_exact", key);
        json_object_object_add(tol, name, json_object_new_string(f));
        flint_free(f);
    }
    flint_free(d);
}

/* the manifest's description of the run, without its tables (format 1,
   docs/table-format.md) */
static json_object *
_run_manifest(const scene_t *s, const run_args_t *a)
{
    json_object *m = json_object_new_object(), *sc = json_object_new_object(),
                *tol = json_object_new_object();
    const char *base = strrchr(a->scene_path, '/');
    char hex[65], date[32];
    json_object_object_add(m, "format_version", json_object_new_int(1));
    json_object_object_add(m, "capmob_version", json_object_new_string(CAPMOB_VERSION));
    json_object_object_add(m, "git_revision", json_object_new_string(CAPMOB_GIT_REVISION));
    json_object_object_add(m, "libraries", io_manifest_libraries());
    json_object_object_add(m, "engine", json_object_new_string(capmob_engine_name(a->engine)));
    json_object_object_add(m, "certified", json_object_new_boolean(a->engine == CAPMOB_ENGINE_ARB));
    json_object_object_add(m, "command", _run_command(a));
    out_sha256_hex(hex, s->text, strlen(s->text));
    json_object_object_add(sc, "file", json_object_new_string(base ? base + 1 : a->scene_path));
    json_object_object_add(sc, "sha256", json_object_new_string(hex));
    json_object_object_add(sc, "text", json_object_new_string(s->text));
    json_object_object_add(m, "scene", sc);
    json_object_object_add(tol, "as_written", json_object_new_string(s->tol_desc));
    _tol_add(tol, "rel_tol", s->opts.tol->rel_tol);
    _tol_add(tol, "abs_tol", s->opts.tol->abs_tol);
    json_object_object_add(m, "tolerance", tol);
    out_date(date);
    json_object_object_add(m, "date", json_object_new_string(date));
    if (a->sharded)
    {
        json_object *sh = json_object_new_object();
        json_object_object_add(sh, "index", json_object_new_int(a->shard_k));
        json_object_object_add(sh, "count", json_object_new_int(a->shard_n));
        json_object_object_add(m, "shard", sh);
    }
    else
        json_object_object_add(m, "shard", NULL);
    return m;
}

/* the tables, then the manifest, in the staging directory; then all of it
   at once (out_dir_commit) */
static int
_run_write(job_t *J, const scene_t *s, const run_args_t *a, out_dir_t *od, double t0, char *msg, size_t len)
{
    json_object *m = _run_manifest(s, a), *tl = json_object_new_array();
    char hex[65], file[64];
    slong maxp = 0;
    int q, r;
    for (q = 0; q < s->nquantities; q++)
    {
        json_object *t = json_object_new_object();
        const char *qn = capmob_quantity_name(J[q].quantity);
        snprintf(file, sizeof(file), "%s.csv", qn);
        if (out_dir_write(od, file, J[q].table, J[q].tlen, msg, len) != 0)
        {
            json_object_put(t); json_object_put(tl); json_object_put(m);
            return -1;
        }
        out_sha256_hex(hex, J[q].table, J[q].tlen);
        json_object_object_add(t, "quantity", json_object_new_string(qn));
        json_object_object_add(t, "file", json_object_new_string(file));
        json_object_object_add(t, "rows", json_object_new_int64((int64_t) (J[q].hi - J[q].lo)));
        json_object_object_add(t, "rows_in_scene", json_object_new_int64((int64_t) J[q].nrows));
        json_object_object_add(t, "sha256", json_object_new_string(hex));
        json_object_object_add(t, "max_prec_bits", json_object_new_int64(J[q].maxprec));
        json_object_object_add(t, "columns", io_manifest_columns(J[q].table));
        json_object_array_add(tl, t);
        maxp = FLINT_MAX(maxp, J[q].maxprec);
    }
    json_object_object_add(m, "tables", tl);
    json_object_object_add(m, "max_prec_bits", json_object_new_int64(maxp));
    if (a->timing)
    {
        /* the wall time apart: the manifest and tables stay reproducible */
        json_object *tm = json_object_new_object();
        json_object_object_add(tm, "seconds", json_object_new_double(cli_now() - t0));
        json_object_object_add(tm, "jobs", json_object_new_int(a->jobs));
        r = io_json_write_dir(od, "timing.json", tm, msg, len);
        json_object_put(tm);
        if (r != 0)
            return json_object_put(m), r;
    }
    r = io_json_write_dir(od, "manifest.json", m, msg, len);
    json_object_put(m);
    return r != 0 ? r : out_dir_commit(od, msg, len);
}

int
cmd_run(int argc, char **argv)
{
    run_args_t a;
    scene_t s;
    job_t J[CAPMOB_NUM_QUANTITIES];
    out_dir_t od;
    char msg[600];
    int q, qr, qt, r, ret = 2;
    double t0;

    memset(&s, 0, sizeof(s));
    memset(J, 0, sizeof(J));
    memset(&od, 0, sizeof(od));
    if ((r = _run_args(&a, argc, argv, msg, sizeof(msg))) != 0)
    {
        if (r > 0)
            return 0;
        goto error;
    }
    if (scene_read(&s, a.scene_path, msg, sizeof(msg)) != 0)
        goto error;
    s.opts.engine = a.engine;
    s.max_rows = a.max_rows;
    /* the output directory is claimed before computing: a refusal costs nothing */
    if (_run_plan(J, &s, &a, &qr, &qt, msg, sizeof(msg)) != 0 || out_dir_begin(&od, a.dir, a.force, msg, sizeof(msg)) != 0)
        goto error;
    t0 = cli_now();
    if (_run_compute(J, s.nquantities, qr, qt, &a, t0, msg, sizeof(msg)) != 0)
    {
        fprintf(stderr, "capmob: tolerance not met: %s\n", msg);
        ret = 1;
        goto done;
    }
    if (_run_write(J, &s, &a, &od, t0, msg, sizeof(msg)) != 0)
        goto error;
    ret = 0;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    out_dir_abort(&od);                       /* after a commit: only frees */
    for (q = 0; q < CAPMOB_NUM_QUANTITIES; q++)
        _job_clear(J + q);
    if (s.text != NULL)
        scene_clear(&s);
    return ret;
}
