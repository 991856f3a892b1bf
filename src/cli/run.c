/* capmob run SCENE -o DIR [--jobs N] [--shard K/N] [--progress|--no-progress]
   capmob merge DIR... -o OUT

   run: one CSV table per quantity of the scene and a JSON manifest
   (docs/scenes.md).  Every point is checked before any is computed; the
   points are computed by --jobs threads, each row independently, so the bytes
   do not depend on the number of threads; tables and manifest are written
   atomically (a temporary file, then rename), and only when every row met its
   tolerance.  --shard K/N computes the K-th of N contiguous slices of every
   table; merge checks that the manifests of the N slices agree and joins them
   into the bytes of one unsharded run. */

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <json-c/json.h>
#include "cli/cli.h"
#include "io/output.h"
#include "io/scene.h"

#ifndef CAPMOB_GIT_REVISION
#define CAPMOB_GIT_REVISION "unknown"
#endif

#define RUN_HEADER "re,re_rad,im,im_rad,terms,prec,tail_bound,re_double,im_double,re_hex,im_hex,certified"

typedef struct job_s
{
    const scene_t *s;
    int quantity;
    const scene_row_t *rows;
    size_t lo, hi;              /* the slice computed */
    char cols[SCENE_MAX_COLS][32];
    int ncols;
    char **lines;               /* one formatted row each */
    int *status;
    char (*reason)[256];
    slong *prec;
    size_t next, done;
    pthread_mutex_t lock;
    char *filled;               /* rows already computed (by the twin job) */
    struct job_s *twin_job;     /* ur: the utheta job whose rows share points */
    long *twin;                 /* ur row -> utheta row at the same point, or -1 */
}
job_t;

static void
_format_row(char **line, const job_t *j, size_t i, const cli_row_t *row)
{
    char vals[SCENE_MAX_COLS][128], *buf;
    size_t len = 4096, used = 0;
    int k;
    buf = malloc(len);
    scene_row_values(vals, j->rows + i, (char (*)[32]) j->cols, j->ncols);
    for (k = 0; k < j->ncols; k++)
        used += snprintf(buf + used, len - used, strchr(vals[k], ',') ? "\"%s\"," : "%s,", vals[k]);
    used += snprintf(buf + used, len - used, "%s,%s,%s,%s,%ld,%ld,%s,%s,%s,%s,%s,%d%s\n",
                     row->re, row->re_rad, row->im, row->im_rad, (long) row->terms, (long) row->prec,
                     row->tail, row->re_double, row->im_double, row->re_hex, row->im_hex,
                     row->certified, row->extra ? row->extra : "");
    *line = buf;
}

static void *
_worker(void *arg)
{
    job_t *j = arg;
    for (;;)
    {
        size_t i;
        capmob_point_t p;
        cli_row_t row;
        char msg[256];
        pthread_mutex_lock(&j->lock);
        i = j->next++;
        pthread_mutex_unlock(&j->lock);
        if (i >= j->hi)
            break;
        if (j->filled[i - j->lo])
        {
            pthread_mutex_lock(&j->lock);
            j->done++;
            pthread_mutex_unlock(&j->lock);
            continue;
        }
        capmob_point_init(p);
        if (scene_row_point(p, j->rows + i, j->quantity, j->s, msg, sizeof(msg)) != 0)
        {
            j->status[i - j->lo] = CAPMOB_ERR_INPUT;
            snprintf(j->reason[i - j->lo], 256, "%s", msg);
        }
        else if (j->twin != NULL && j->twin[i - j->lo] >= 0)
        {
            /* U_r and U_theta at the same point: one sum for both */
            job_t *u = j->twin_job;
            size_t k = (size_t) j->twin[i - j->lo];
            cli_row_t rt;
            j->status[i - j->lo] = cli_eval_deformation(&row, &rt, p, &j->s->opts);
            snprintf(j->reason[i - j->lo], 256, "%s", row.reason);
            j->prec[i - j->lo] = row.prec;
            _format_row(&j->lines[i - j->lo], j, i, &row);
            u->status[k - u->lo] = j->status[i - j->lo];
            snprintf(u->reason[k - u->lo], 256, "%s", rt.reason);
            u->prec[k - u->lo] = rt.prec;
            _format_row(&u->lines[k - u->lo], u, k, &rt);
            u->filled[k - u->lo] = 1;
            cli_row_clear(&row);
            cli_row_clear(&rt);
        }
        else
        {
            j->status[i - j->lo] = cli_eval_point(&row, j->quantity, p, &j->s->opts);
            /* the estimating engines are judged by capmob verify, not by the scene's tolerance */
            if (j->s->opts.engine != CAPMOB_ENGINE_ARB && j->status[i - j->lo] == CAPMOB_DECLINED)
                j->status[i - j->lo] = CAPMOB_OK;
            snprintf(j->reason[i - j->lo], 256, "%s", row.reason);
            j->prec[i - j->lo] = row.prec;
            _format_row(&j->lines[i - j->lo], j, i, &row);
            cli_row_clear(&row);
        }
        capmob_point_clear(p);
        pthread_mutex_lock(&j->lock);
        j->done++;
        pthread_mutex_unlock(&j->lock);
    }
    flint_cleanup();
    return NULL;
}

static double
_wall(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* the library versions as a JSON object */
static json_object *
_libraries(void)
{
    json_object *o = json_object_new_object();
    char buf[256], *line, *save = NULL;
    snprintf(buf, sizeof(buf), "%s", capmob_library_versions());
    for (line = strtok_r(buf, "\n", &save); line != NULL; line = strtok_r(NULL, "\n", &save))
    {
        char *sp = strchr(line, ' ');
        if (sp == NULL)
            continue;
        *sp = '\0';
        json_object_object_add(o, line, json_object_new_string(sp + 1));
    }
    return o;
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

int
cmd_run(int argc, char **argv)
{
    scene_t s;
    const char *scene_path = NULL, *dir = NULL;
    char msg[600];
    int i, q, jobs = 1, shard_k = 1, shard_n = 1, sharded = 0, progress = -1, ret = 2, engine = CAPMOB_ENGINE_ARB;
    scene_row_t *rows[CAPMOB_NUM_QUANTITIES] = { NULL };
    size_t nrows[CAPMOB_NUM_QUANTITIES] = { 0 };
    char cols[CAPMOB_NUM_QUANTITIES][SCENE_MAX_COLS][32];
    int ncols[CAPMOB_NUM_QUANTITIES];
    char *tables[CAPMOB_NUM_QUANTITIES] = { NULL };
    size_t tlen[CAPMOB_NUM_QUANTITIES] = { 0 }, lo[CAPMOB_NUM_QUANTITIES], hi[CAPMOB_NUM_QUANTITIES];
    slong maxprec[CAPMOB_NUM_QUANTITIES] = { 0 };
    double t0;
    int physical[CAPMOB_NUM_QUANTITIES];

    memset(&s, 0, sizeof(s));
    for (i = 2; i < argc; i++)
    {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
        {
            printf("usage: capmob run SCENE -o DIR [--jobs N] [--shard K/N] [--progress|--no-progress]\n"
                   "                  [--engine arb|mpfr|double]\n"
                   "  writes DIR/QUANTITY.csv for each quantity of the scene and DIR/manifest.json\n"
                   "  (docs/scenes.md); all tables or none.  mpfr and double write estimates\n"
                   "  (certified = 0), to be checked with capmob verify.\n");
            return 0;
        }
        if (!strcmp(a, "--progress") || !strcmp(a, "--no-progress"))
            progress = a[2] == 'p';
        else if (!strcmp(a, "--engine") && i + 1 < argc)
        {
            engine = capmob_engine_from_name(argv[i + 1]);
            if (engine < 0)
            {
                snprintf(msg, sizeof(msg), "option '--engine': '%s' is not arb, mpfr or double", argv[i + 1]);
                goto error;
            }
            i++;
        }
        else if (!strcmp(a, "-o") || !strcmp(a, "--jobs") || !strcmp(a, "--shard"))
        {
            if (i + 1 >= argc)
            {
                snprintf(msg, sizeof(msg), "option '%s' needs a value", a);
                goto error;
            }
            if (!strcmp(a, "-o"))
                dir = argv[i + 1];
            else if (!strcmp(a, "--jobs"))
            {
                char *end;
                jobs = (int) strtol(argv[i + 1], &end, 10);
                if (*end != '\0' || jobs < 1 || jobs > 256)
                {
                    snprintf(msg, sizeof(msg), "option '--jobs': '%s' is not a whole number from 1 to 256", argv[i + 1]);
                    goto error;
                }
            }
            else
            {
                if (_shard(&shard_k, &shard_n, argv[i + 1], msg, sizeof(msg)))
                    goto error;
                sharded = 1;
            }
            i++;
        }
        else if (a[0] == '-')
        {
            snprintf(msg, sizeof(msg), "unknown option '%s'", a);
            goto error;
        }
        else if (scene_path == NULL)
            scene_path = a;
        else
        {
            snprintf(msg, sizeof(msg), "more than one scene: '%s'", a);
            goto error;
        }
    }
    if (scene_path == NULL || dir == NULL)
    {
        snprintf(msg, sizeof(msg), "usage: capmob run SCENE -o DIR (see capmob run --help)");
        goto error;
    }
    if (progress < 0)
        progress = isatty(2);
    if (scene_read(&s, scene_path, msg, sizeof(msg)) != 0)
        goto error;
    s.opts.engine = engine;

    /* every point of every table, checked before anything is computed */
    for (q = 0; q < s.nquantities; q++)
    {
        int quantity = s.quantity[q];
        if (scene_rows(&rows[q], &nrows[q], cols[q], &ncols[q], &s, quantity, msg, sizeof(msg)) != 0)
            goto error;
        if (nrows[q] == 0)
        {
            snprintf(msg, sizeof(msg), "%s: the grid is empty for '%s'", scene_path, capmob_quantity_name(quantity));
            goto error;
        }
        lo[q] = nrows[q] * (size_t) (shard_k - 1) / shard_n;
        hi[q] = nrows[q] * (size_t) shard_k / shard_n;
        physical[q] = 0;
        {
            capmob_point_t p;
            size_t r;
            capmob_point_init(p);
            for (r = 0; r < nrows[q]; r++)
            {
                scene_row_point(p, rows[q] + r, quantity, &s, msg, sizeof(msg));
                if (r == 0)
                    physical[q] = p->phys;
                else if (p->phys != physical[q])
                {
                    snprintf(msg, sizeof(msg), "%s: a table mixes physical and reduced inputs", scene_path);
                    capmob_point_clear(p);
                    goto error;
                }
            }
            capmob_point_clear(p);
        }
    }
    if (out_mkdir(dir, msg, sizeof(msg)) != 0)
        goto error;

    t0 = _wall();
    {
        job_t *J = calloc(s.nquantities, sizeof(job_t));
        int qr = -1, qt = -1;
        for (q = 0; q < s.nquantities; q++)
        {
            job_t *j = J + q;
            size_t n = hi[q] - lo[q];
            j->s = &s;
            j->quantity = s.quantity[q];
            j->rows = rows[q];
            j->lo = lo[q];
            j->hi = hi[q];
            j->next = lo[q];
            memcpy(j->cols, cols[q], sizeof(j->cols));
            j->ncols = ncols[q];
            j->lines = calloc(n + 1, sizeof(char *));
            j->status = calloc(n + 1, sizeof(int));
            j->reason = calloc(n + 1, 256);
            j->prec = calloc(n + 1, sizeof(slong));
            j->filled = calloc(n + 1, 1);
            if (j->quantity == CAPMOB_UR)
                qr = q;
            if (j->quantity == CAPMOB_UTHETA)
                qt = q;
        }
        if (qr >= 0 && qt >= 0 && engine == CAPMOB_ENGINE_ARB)
        {
            /* ur and utheta rows at the same point are computed together */
            job_t *a = J + qr, *b = J + qt;
            size_t i, k;
            char va[SCENE_MAX_COLS][128], vb[SCENE_MAX_COLS][128];
            int same_cols = a->ncols == b->ncols;
            for (k = 0; same_cols && k < (size_t) a->ncols; k++)
                same_cols = !strcmp(a->cols[k], b->cols[k]);
            a->twin = malloc((a->hi - a->lo + 1) * sizeof(long));
            a->twin_job = b;
            /* twins only at the same index of two tables with the same rows, so that
               every shard pairs the same rows as an unsharded run */
            same_cols = same_cols && nrows[qr] == nrows[qt];
            for (i = a->lo; i < a->hi; i++)
            {
                int c, eq = same_cols;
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
        for (q = 0; q < s.nquantities; q++)
        {
            /* ur before utheta, whatever their order in the scene */
            int qq = q;
            job_t *j;
            pthread_t th[256];
            size_t n, r, used, cap;
            int t, nthreads;
            if (qr >= 0 && qt >= 0)
                qq = (q == qt && qt < qr) ? qr : (q == qr && qt < qr) ? qt : q;
            j = J + qq;
            n = j->hi - j->lo;
            nthreads = (int) FLINT_MIN((size_t) jobs, FLINT_MAX(n, 1));
            pthread_mutex_init(&j->lock, NULL);
            for (t = 0; t < nthreads; t++)
                pthread_create(th + t, NULL, _worker, j);
            if (progress)
            {
                /* a progress line on stderr once the run is longer than a second */
                for (;;)
                {
                    size_t d;
                    usleep(200000);
                    pthread_mutex_lock(&j->lock);
                    d = j->done;
                    pthread_mutex_unlock(&j->lock);
                    if (_wall() - t0 > 1.0)
                    {
                        /* [#####.....] a bar, the count and the elapsed time */
                        char bar[41];
                        int w = n ? (int) (40 * d / n) : 40, c;
                        for (c = 0; c < 40; c++)
                            bar[c] = c < w ? '#' : '.';
                        bar[40] = '\0';
                        fprintf(stderr, "\rcapmob run: %-11s [%s] %zu/%zu rows, %.0f s",
                                capmob_quantity_name(j->quantity), bar, d, n, _wall() - t0);
                    }
                    if (d >= n)
                        break;
                }
                if (_wall() - t0 > 1.0)
                    fprintf(stderr, "\n");
            }
            for (t = 0; t < nthreads; t++)
                pthread_join(th[t], NULL);
            pthread_mutex_destroy(&j->lock);

            /* all rows or none */
            for (r = 0; r < n && ret != 1; r++)
                if (j->status[r] != CAPMOB_OK)
                {
                    snprintf(msg, sizeof(msg), "%s: %s row %zu: %s", scene_path, capmob_quantity_name(j->quantity),
                             j->lo + r + 1, j->reason[r]);
                    ret = 1;
                }
            if (ret != 1)
            {
                char head[1024];
                int k;
                size_t hl = 0;
                for (k = 0; k < ncols[qq]; k++)
                    hl += snprintf(head + hl, sizeof(head) - hl, "%s,", cols[qq][k]);
                snprintf(head + hl, sizeof(head) - hl, "%s%s\n", RUN_HEADER, cli_row_extra_header(j->quantity, physical[qq]));
                cap = strlen(head) + 1;
                for (r = 0; r < n; r++)
                    cap += strlen(j->lines[r]);
                tables[qq] = malloc(cap);
                used = snprintf(tables[qq], cap, "%s", head);
                for (r = 0; r < n; r++)
                {
                    size_t l = strlen(j->lines[r]);
                    memcpy(tables[qq] + used, j->lines[r], l + 1);
                    used += l;
                    maxprec[qq] = FLINT_MAX(maxprec[qq], j->prec[r]);
                }
                tlen[qq] = used;
            }
            if (ret == 1)
                break;
        }
        for (q = 0; q < s.nquantities; q++)
        {
            size_t r;
            for (r = 0; r < J[q].hi - J[q].lo; r++)
                free(J[q].lines[r]);
            free(J[q].lines); free(J[q].status); free(J[q].reason); free(J[q].prec);
            free(J[q].filled); free(J[q].twin);
        }
        free(J);
        if (ret == 1)
            goto fail;
    }

    /* the tables, then the manifest, each atomically */
    {
        json_object *m = json_object_new_object(), *sc = json_object_new_object(),
                    *tol = json_object_new_object(), *tl = json_object_new_array();
        char hex[65], path[1100], date[32], *rt, *at;
        const char *js;
        slong maxp = 0;
        json_object_object_add(m, "capmob_version", json_object_new_string(CAPMOB_VERSION));
        json_object_object_add(m, "git_revision", json_object_new_string(CAPMOB_GIT_REVISION));
        json_object_object_add(m, "libraries", _libraries());
        out_sha256_hex(hex, s.text, strlen(s.text));
        {
            const char *base = strrchr(scene_path, '/');
            json_object_object_add(sc, "file", json_object_new_string(base ? base + 1 : scene_path));
        }
        json_object_object_add(sc, "sha256", json_object_new_string(hex));
        json_object_object_add(sc, "text", json_object_new_string(s.text));
        json_object_object_add(m, "scene", sc);
        rt = fmpq_get_str(NULL, 10, s.opts.tol->rel_tol);
        at = fmpq_get_str(NULL, 10, s.opts.tol->abs_tol);
        json_object_object_add(tol, "as_written", json_object_new_string(s.tol_desc));
        json_object_object_add(tol, "rel_tol", json_object_new_string(rt));
        json_object_object_add(tol, "abs_tol", json_object_new_string(at));
        flint_free(rt); flint_free(at);
        json_object_object_add(m, "tolerance", tol);
        out_date(date);
        json_object_object_add(m, "date", json_object_new_string(date));
        if (sharded)
        {
            json_object *sh = json_object_new_object();
            json_object_object_add(sh, "index", json_object_new_int(shard_k));
            json_object_object_add(sh, "count", json_object_new_int(shard_n));
            json_object_object_add(m, "shard", sh);
        }
        else
            json_object_object_add(m, "shard", NULL);
        for (q = 0; q < s.nquantities; q++)
        {
            json_object *t = json_object_new_object();
            const char *qn = capmob_quantity_name(s.quantity[q]);
            snprintf(path, sizeof(path), "%s/%s.csv", dir, qn);
            if (out_write_atomic(path, tables[q], tlen[q], msg, sizeof(msg)) != 0)
            {
                json_object_put(m);
                json_object_put(tl);
                goto error;
            }
            out_sha256_hex(hex, tables[q], tlen[q]);
            json_object_object_add(t, "quantity", json_object_new_string(qn));
            json_object_object_add(t, "file", json_object_new_string(strrchr(path, '/') + 1));
            json_object_object_add(t, "rows", json_object_new_int64((int64_t) (hi[q] - lo[q])));
            json_object_object_add(t, "rows_in_scene", json_object_new_int64((int64_t) nrows[q]));
            json_object_object_add(t, "sha256", json_object_new_string(hex));
            json_object_object_add(t, "max_prec_bits", json_object_new_int64(maxprec[q]));
            json_object_array_add(tl, t);
            maxp = FLINT_MAX(maxp, maxprec[q]);
        }
        json_object_object_add(m, "tables", tl);
        json_object_object_add(m, "max_prec_bits", json_object_new_int64(maxp));
        json_object_object_add(m, "seconds", json_object_new_double(_wall() - t0));
        js = json_object_to_json_string_ext(m, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_NOSLASHESCAPE);
        snprintf(path, sizeof(path), "%s/manifest.json", dir);
        {
            size_t l = strlen(js);
            char *withnl = malloc(l + 2);
            memcpy(withnl, js, l);
            withnl[l] = '\n';
            if (out_write_atomic(path, withnl, l + 1, msg, sizeof(msg)) != 0)
            {
                free(withnl);
                json_object_put(m);
                goto error;
            }
            free(withnl);
        }
        json_object_put(m);
    }
    ret = 0;
    goto done;

fail:
    fprintf(stderr, "capmob: tolerance not met: %s\n", msg);
    ret = 1;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    for (q = 0; q < CAPMOB_NUM_QUANTITIES; q++)
    {
        free(rows[q]);
        free(tables[q]);
    }
    if (s.text != NULL)
        scene_clear(&s);
    return ret;
}

/* ---------------------------------------------------------------- merge */

static const char *
_jstr(json_object *o, const char *key)
{
    json_object *v;
    return json_object_object_get_ex(o, key, &v) ? json_object_get_string(v) : "";
}

int
cmd_merge(int argc, char **argv)
{
    const char *out = NULL, *dirs[1024];
    int nd = 0, i, k, ret = 2, n = 0;
    json_object *man[1024] = { NULL };
    int order[1024];
    char msg[1200], path[1100];

    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            printf("usage: capmob merge DIR... -o OUT\n"
                   "  joins the shards of one scene (capmob run --shard K/N) into OUT: the bytes of an unsharded run\n");
            return 0;
        }
        if (!strcmp(argv[i], "-o"))
        {
            if (i + 1 >= argc)
            {
                snprintf(msg, sizeof(msg), "option '-o' needs a directory");
                goto error;
            }
            out = argv[++i];
        }
        else if (nd < 1024)
            dirs[nd++] = argv[i];
    }
    if (out == NULL || nd == 0)
    {
        snprintf(msg, sizeof(msg), "usage: capmob merge DIR... -o OUT");
        goto error;
    }
    for (i = 0; i < nd; i++)
    {
        json_object *sh, *v;
        snprintf(path, sizeof(path), "%s/manifest.json", dirs[i]);
        man[i] = json_object_from_file(path);
        if (man[i] == NULL)
        {
            snprintf(msg, sizeof(msg), "%s: not a capmob manifest (missing or not JSON)", path);
            goto error;
        }
        if (!json_object_object_get_ex(man[i], "shard", &sh) || sh == NULL
            || !json_object_object_get_ex(sh, "index", &v))
        {
            snprintf(msg, sizeof(msg), "%s: not a shard (no shard index)", path);
            goto error;
        }
        k = json_object_get_int(v);
        json_object_object_get_ex(sh, "count", &v);
        if (i == 0)
            n = json_object_get_int(v);
        if (json_object_get_int(v) != n || n != nd)
        {
            snprintf(msg, sizeof(msg), "%s: shard count %d, but %d directories were given%s", path,
                     json_object_get_int(v), nd, json_object_get_int(v) != n ? " (the shards disagree)" : "");
            goto error;
        }
        if (k < 1 || k > n)
        {
            snprintf(msg, sizeof(msg), "%s: shard index %d out of 1..%d", path, k, n);
            goto error;
        }
        order[k - 1] = i + 1;
    }
    for (k = 0; k < n; k++)
        if (order[k] == 0)
        {
            snprintf(msg, sizeof(msg), "shard %d of %d is missing", k + 1, n);
            goto error;
        }
        else
            order[k]--;
    /* the manifests must agree on everything but the slice */
    for (i = 1; i < nd; i++)
    {
        static const char *same[] = { "capmob_version", "git_revision", NULL };
        json_object *a, *b;
        int j;
        for (j = 0; same[j] != NULL; j++)
            if (strcmp(_jstr(man[0], same[j]), _jstr(man[i], same[j])))
            {
                snprintf(msg, sizeof(msg), "%s and %s disagree on %s", dirs[0], dirs[i], same[j]);
                goto error;
            }
        json_object_object_get_ex(man[0], "libraries", &a);
        json_object_object_get_ex(man[i], "libraries", &b);
        if (!json_object_equal(a, b))
        {
            snprintf(msg, sizeof(msg), "%s and %s were made with different libraries", dirs[0], dirs[i]);
            goto error;
        }
        json_object_object_get_ex(man[0], "scene", &a);
        json_object_object_get_ex(man[i], "scene", &b);
        if (strcmp(_jstr(a, "sha256"), _jstr(b, "sha256")))
        {
            snprintf(msg, sizeof(msg), "%s and %s come from different scenes", dirs[0], dirs[i]);
            goto error;
        }
        json_object_object_get_ex(man[0], "tolerance", &a);
        json_object_object_get_ex(man[i], "tolerance", &b);
        if (!json_object_equal(a, b))
        {
            snprintf(msg, sizeof(msg), "%s and %s disagree on the tolerance", dirs[0], dirs[i]);
            goto error;
        }
    }
    if (out_mkdir(out, msg, sizeof(msg)) != 0)
        goto error;
    {
        json_object *tl0, *merged = NULL, *ntl = json_object_new_array();
        size_t t, ntab;
        slong maxp = 0;
        double secs = 0;
        char date[32];
        json_object_object_get_ex(man[order[0]], "tables", &tl0);
        ntab = json_object_array_length(tl0);
        for (t = 0; t < ntab; t++)
        {
            json_object *e0 = json_object_array_get_idx(tl0, t), *ne;
            const char *file = _jstr(e0, "file");
            char *buf = NULL, hex[65];
            size_t used = 0, rows = 0;
            slong mp = 0;
            for (k = 0; k < n; k++)
            {
                json_object *tl, *e, *v;
                size_t len;
                char *data, *body;
                int d = order[k];
                json_object_object_get_ex(man[d], "tables", &tl);
                e = json_object_array_get_idx(tl, t);
                if (e == NULL || strcmp(_jstr(e, "file"), file))
                {
                    snprintf(msg, sizeof(msg), "%s: the tables differ from shard 1's", dirs[d]);
                    free(buf);
                    json_object_put(ntl);
                    goto error;
                }
                snprintf(path, sizeof(path), "%s/%s", dirs[d], file);
                data = out_read_file(path, &len, msg, sizeof(msg));
                if (data == NULL)
                {
                    free(buf);
                    json_object_put(ntl);
                    goto error;
                }
                out_sha256_hex(hex, data, len);
                if (strcmp(hex, _jstr(e, "sha256")))
                {
                    snprintf(msg, sizeof(msg), "%s: its SHA-256 does not match the manifest", path);
                    free(data);
                    free(buf);
                    json_object_put(ntl);
                    goto error;
                }
                body = strchr(data, '\n');
                body = body ? body + 1 : data + len;
                if (k == 0)
                {
                    buf = malloc(len + 1);
                    memcpy(buf, data, len);
                    used = len;
                }
                else
                {
                    size_t bl = len - (body - data);
                    buf = realloc(buf, used + bl + 1);
                    memcpy(buf + used, body, bl);
                    used += bl;
                }
                json_object_object_get_ex(e, "rows", &v);
                rows += json_object_get_int64(v);
                json_object_object_get_ex(e, "max_prec_bits", &v);
                mp = FLINT_MAX(mp, json_object_get_int64(v));
                free(data);
            }
            snprintf(path, sizeof(path), "%s/%s", out, file);
            if (out_write_atomic(path, buf, used, msg, sizeof(msg)) != 0)
            {
                free(buf);
                json_object_put(ntl);
                goto error;
            }
            out_sha256_hex(hex, buf, used);
            free(buf);
            ne = json_object_new_object();
            json_object_object_add(ne, "quantity", json_object_new_string(_jstr(e0, "quantity")));
            json_object_object_add(ne, "file", json_object_new_string(file));
            json_object_object_add(ne, "rows", json_object_new_int64((int64_t) rows));
            {
                json_object *v;
                json_object_object_get_ex(e0, "rows_in_scene", &v);
                json_object_object_add(ne, "rows_in_scene", json_object_new_int64(json_object_get_int64(v)));
                if ((int64_t) rows != json_object_get_int64(v))
                {
                    snprintf(msg, sizeof(msg), "%s: the shards hold %zu rows, the scene %lld", file, rows,
                             (long long) json_object_get_int64(v));
                    json_object_put(ne);
                    json_object_put(ntl);
                    goto error;
                }
            }
            json_object_object_add(ne, "sha256", json_object_new_string(hex));
            json_object_object_add(ne, "max_prec_bits", json_object_new_int64(mp));
            json_object_array_add(ntl, ne);
            maxp = FLINT_MAX(maxp, mp);
        }
        for (k = 0; k < n; k++)
        {
            json_object *v;
            if (json_object_object_get_ex(man[k], "seconds", &v))
                secs += json_object_get_double(v);
        }
        /* the merged manifest: shard 1's, unsharded, with the joined tables */
        merged = json_object_new_object();
        json_object_object_foreach(man[order[0]], key, val)
        {
            if (!strcmp(key, "shard"))
                json_object_object_add(merged, "shard", NULL);
            else if (!strcmp(key, "tables"))
                json_object_object_add(merged, "tables", ntl);
            else if (!strcmp(key, "max_prec_bits"))
                json_object_object_add(merged, key, json_object_new_int64(maxp));
            else if (!strcmp(key, "seconds"))
                json_object_object_add(merged, key, json_object_new_double(secs));
            else if (!strcmp(key, "date"))
            {
                out_date(date);
                json_object_object_add(merged, key, json_object_new_string(date));
            }
            else
                json_object_object_add(merged, key, json_object_get(val));
        }
        {
            const char *js = json_object_to_json_string_ext(merged, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_NOSLASHESCAPE);
            size_t l = strlen(js);
            char *withnl = malloc(l + 2);
            memcpy(withnl, js, l);
            withnl[l] = '\n';
            snprintf(path, sizeof(path), "%s/manifest.json", out);
            i = out_write_atomic(path, withnl, l + 1, msg, sizeof(msg));
            free(withnl);
            json_object_put(merged);
            if (i != 0)
                goto error;
        }
    }
    ret = 0;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    for (i = 0; i < nd; i++)
        if (man[i] != NULL)
            json_object_put(man[i]);
    return ret;
}
