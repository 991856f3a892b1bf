/* capmob check DIR [--every K] [--jobs N]: checks a directory written by
   capmob run (a golden dataset) on its own terms: every table's SHA-256
   matches the manifest, and every K-th row, recomputed from the scene kept in
   the manifest at the scene's tolerance, gives a ball that overlaps the stored
   one.  Exit 0 when all holds, 1 otherwise, 2 for unreadable input. */

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <json-c/json.h>
#include "cli/cli.h"
#include "io/ball.h"
#include "io/csv.h"
#include "io/output.h"
#include "io/scene.h"

typedef struct
{
    const scene_t *s;
    const csv_table_t *t;
    int quantity;
    long col_re, col_rr, col_im, col_ir;
    size_t every, next;
    size_t checked, bad, skipped;
    pthread_mutex_t lock;
    char first_bad[512];
}
check_job_t;

static void *
_check_worker(void *arg)
{
    check_job_t *j = arg;
    for (;;)
    {
        size_t i;
        scene_row_t r;
        capmob_point_t p;
        cli_row_t row;
        char msg[256];
        long c;
        int good = 0;
        pthread_mutex_lock(&j->lock);
        i = j->next;
        j->next += j->every;
        pthread_mutex_unlock(&j->lock);
        if (i >= j->t->nrows)
            break;
        memset(&r, 0, sizeof(r));
        for (c = 0; c < j->col_re && r.n < SCENE_MAX_KEYS; c++)
            if (j->t->cell[i][c][0] != '\0')
            {
                snprintf(r.key[r.n], 32, "%s", j->t->header[c]);
                snprintf(r.val[r.n], 128, "%s", j->t->cell[i][c]);
                r.n++;
            }
        capmob_point_init(p);
        if ((j->s->opts.engine != CAPMOB_ENGINE_ARB || j->s->opts.tol->method == CAPMOB_METHOD_DIRECT)
            && scene_row_point(p, &r, j->quantity, j->s, msg, sizeof(msg)) == 0
            && cli_direct_terms(p, j->quantity, j->s->opts.digits) > CLI_DIRECT_TERMS_MAX)
        {
            /* the MPFR engine sums directly: out of its reach (b -> 0) */
            capmob_point_clear(p);
            pthread_mutex_lock(&j->lock);
            j->skipped++;
            pthread_mutex_unlock(&j->lock);
            continue;
        }
        if (scene_row_point(p, &r, j->quantity, j->s, msg, sizeof(msg)) == 0
            && cli_eval_point(&row, j->quantity, p, &j->s->opts) == CAPMOB_OK)
        {
            arb_t a, b;
            arb_init(a); arb_init(b);
            good = io_parse_ball(a, j->t->cell[i][j->col_re], j->t->cell[i][j->col_rr], 256)
                && io_parse_ball(b, row.re, row.re_rad, 256) && arb_overlaps(a, b)
                && io_parse_ball(a, j->t->cell[i][j->col_im], j->t->cell[i][j->col_ir], 256)
                && io_parse_ball(b, row.im, row.im_rad, 256) && arb_overlaps(a, b);
            if (!good)
                snprintf(msg, sizeof(msg), "stored %s +/- %s, %s +/- %s; recomputed %s +/- %s, %s +/- %s",
                         j->t->cell[i][j->col_re], j->t->cell[i][j->col_rr], j->t->cell[i][j->col_im],
                         j->t->cell[i][j->col_ir], row.re, row.re_rad, row.im, row.im_rad);
            arb_clear(a); arb_clear(b);
            cli_row_clear(&row);
        }
        capmob_point_clear(p);
        pthread_mutex_lock(&j->lock);
        j->checked++;
        if (!good && j->bad++ == 0)
            snprintf(j->first_bad, sizeof(j->first_bad), "row %zu: %s", i + 2, msg);
        pthread_mutex_unlock(&j->lock);
    }
    flint_cleanup();
    return NULL;
}

int
cmd_check(int argc, char **argv)
{
    const char *dir = NULL;
    size_t every = 1, t, ntab;
    int i, jobs = 1, ret = 2, failures = 0, engine = CAPMOB_ENGINE_ARB, method = -1;
    char path[1100], msg[1400];
    json_object *man = NULL, *sc, *tl, *v;
    scene_t s;

    memset(&s, 0, sizeof(s));
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            printf("usage: capmob check DIR [--every K] [--jobs N] [--engine arb|mpfr] [--method direct|fraction]\n"
                   "  checks the tables of a capmob run against their manifest (SHA-256) and\n"
                   "  recomputes every K-th row (default every row): the balls must overlap;\n"
                   "  with --engine mpfr the rows are recomputed by the MPFR engine (a value\n"
                   "  and an estimated radius) and must lie within the stored balls; with\n"
                   "  --method the Arb rows use that method (direct: rows past 2e6 terms skipped)\n");
            return 0;
        }
        if (!strcmp(argv[i], "--engine") && i + 1 < argc)
        {
            engine = capmob_engine_from_name(argv[i + 1]);
            if (engine != CAPMOB_ENGINE_ARB && engine != CAPMOB_ENGINE_MPFR)
            {
                snprintf(msg, sizeof(msg), "option '--engine': '%s' is not arb or mpfr", argv[i + 1]);
                goto error;
            }
            i++;
            continue;
        }
        if (!strcmp(argv[i], "--method") && i + 1 < argc)
        {
            if (!strcmp(argv[i + 1], "direct"))
                method = CAPMOB_METHOD_DIRECT;
            else if (!strcmp(argv[i + 1], "fraction"))
                method = CAPMOB_METHOD_FRACTION;
            else if (!strcmp(argv[i + 1], "auto"))
                method = CAPMOB_METHOD_AUTO;
            else
            {
                snprintf(msg, sizeof(msg), "option '--method': '%s' is not auto, direct or fraction", argv[i + 1]);
                goto error;
            }
            i++;
            continue;
        }
        if ((!strcmp(argv[i], "--every") || !strcmp(argv[i], "--jobs")) && i + 1 < argc)
        {
            char *end;
            long n = strtol(argv[i + 1], &end, 10);
            if (*end != '\0' || n < 1 || n > 1000000)
            {
                snprintf(msg, sizeof(msg), "option '%s': '%s' is not a whole number >= 1", argv[i], argv[i + 1]);
                goto error;
            }
            if (argv[i][2] == 'e')
                every = n;
            else
                jobs = (int) FLINT_MIN(n, 256);
            i++;
        }
        else if (argv[i][0] == '-')
        {
            snprintf(msg, sizeof(msg), "unknown option '%s'", argv[i]);
            goto error;
        }
        else
            dir = argv[i];
    }
    if (dir == NULL)
    {
        snprintf(msg, sizeof(msg), "usage: capmob check DIR [--every K] [--jobs N]");
        goto error;
    }
    snprintf(path, sizeof(path), "%s/manifest.json", dir);
    man = json_object_from_file(path);
    if (man == NULL || !json_object_object_get_ex(man, "scene", &sc)
        || !json_object_object_get_ex(sc, "text", &v) || !json_object_object_get_ex(man, "tables", &tl))
    {
        snprintf(msg, sizeof(msg), "%s: not a capmob manifest", path);
        goto error;
    }
    {
        const char *text = json_object_get_string(v);
        char label[1200];
        snprintf(label, sizeof(label), "%s (scene)", path);
        if (scene_read_text(&s, label, text, strlen(text), msg, sizeof(msg)) != 0)
            goto error;
        s.opts.engine = engine;               /* mpfr: the second opinion, recomputed without Arb */
        if (method >= 0)
            s.opts.tol->method = method;      /* the other Arb method, as a second route */
    }
    ntab = json_object_array_length(tl);
    for (t = 0; t < ntab; t++)
    {
        json_object *e = json_object_array_get_idx(tl, t), *f, *h, *qn;
        csv_table_t tab;
        check_job_t j;
        pthread_t th[256];
        char *data, hex[65];
        size_t len;
        int k, nthreads;
        if (!json_object_object_get_ex(e, "file", &f) || !json_object_object_get_ex(e, "sha256", &h)
            || !json_object_object_get_ex(e, "quantity", &qn))
        {
            snprintf(msg, sizeof(msg), "%s: a table entry lacks file, sha256 or quantity", path);
            goto error;
        }
        snprintf(path, sizeof(path), "%s/%s", dir, json_object_get_string(f));
        data = out_read_file(path, &len, msg, sizeof(msg));
        if (data == NULL)
            goto error;
        out_sha256_hex(hex, data, len);
        free(data);
        if (strcmp(hex, json_object_get_string(h)))
        {
            printf("%s: SHA-256 %s, the manifest says %s\n", path, hex, json_object_get_string(h));
            failures++;
            continue;
        }
        if (csv_read(&tab, path, msg, sizeof(msg)) != 0)
            goto error;
        memset(&j, 0, sizeof(j));
        j.s = &s;
        j.t = &tab;
        j.quantity = capmob_quantity_from_name(json_object_get_string(qn));
        j.col_re = csv_column(&tab, "re");
        j.col_rr = csv_column(&tab, "re_rad");
        j.col_im = csv_column(&tab, "im");
        j.col_ir = csv_column(&tab, "im_rad");
        if (j.quantity < 0 || j.col_re < 0 || j.col_rr < 0 || j.col_im < 0 || j.col_ir < 0)
        {
            csv_free(&tab);
            snprintf(msg, sizeof(msg), "%s: not a capmob table", path);
            goto error;
        }
        j.every = every;
        pthread_mutex_init(&j.lock, NULL);
        nthreads = (int) FLINT_MIN((size_t) jobs, FLINT_MAX(tab.nrows / every, 1));
        for (k = 0; k < nthreads; k++)
            pthread_create(th + k, NULL, _check_worker, &j);
        for (k = 0; k < nthreads; k++)
            pthread_join(th[k], NULL);
        pthread_mutex_destroy(&j.lock);
        printf("%s: SHA-256 ok, %zu of %zu rows recomputed, %zu disagree%s%s", path, j.checked, tab.nrows,
               j.bad, j.bad ? ": first " : "", j.bad ? j.first_bad : "");
        if (j.skipped)
            printf(" (%zu rows skipped: the direct sum would need more than %.0e terms)",
                   j.skipped, CLI_DIRECT_TERMS_MAX);
        printf("\n");
        failures += j.bad != 0;
        csv_free(&tab);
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
