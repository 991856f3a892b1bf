/* capmob sweep QUANTITY key=value ... --log KEY=A:B:N | --lin KEY=A:B:N | --list KEY=v1,v2,...

   The main job of the README: a certified table over one swept parameter.
   Grid values are exact decimals (log grids are rounded to 6 significant
   digits first, so that each printed input is exactly the value computed).
   All rows are computed before anything is printed: a failing point leaves
   no partial table. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "io/alloc.h"
#include "cli/cli.h"

#define MAX_POINTS 100000

static int
_grid(char ***vals, int *nvals, const char *kind, const char *spec, char *key,
      size_t keylen, char *msg, size_t len)
{
    const char *eq = strchr(spec, '=');
    char buf[512], *a, *b, *c, m[200];
    fmpq_t qa, qb;
    long n, k;
    int ret = -1;

    if (eq == NULL || (size_t) (eq - spec) >= keylen)
    {
        snprintf(msg, len, "option '--%s': '%s' is not KEY=...", kind, spec);
        return -1;
    }
    memcpy(key, spec, eq - spec);
    key[eq - spec] = '\0';
    if (!io_key_is_known(key))
    {
        snprintf(msg, len, "option '--%s': unknown key '%s'", kind, key);
        return -1;
    }
    snprintf(buf, sizeof(buf), "%s", eq + 1);
    fmpq_init(qa); fmpq_init(qb);
    if (!strcmp(kind, "list"))
    {
        char *save = NULL, *tok;
        *nvals = 0;
        *vals = io_malloc(sizeof(char *) * MAX_POINTS);
        for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save))
        {
            if (*nvals >= MAX_POINTS)
                break;
            (*vals)[(*nvals)++] = strdup(tok);
        }
        if (*nvals == 0)
            snprintf(msg, len, "option '--list': no values for key '%s'", key);
        else
            ret = 0;
        goto out;
    }
    a = buf;
    b = strchr(a, ':');
    c = b ? strchr(b + 1, ':') : NULL;
    if (b == NULL || c == NULL)
    {
        snprintf(msg, len, "option '--%s': '%s' is not KEY=START:STOP:COUNT", kind, spec);
        goto out;
    }
    *b++ = '\0';
    *c++ = '\0';
    n = strtol(c, NULL, 10);
    if (n < 2 || n > MAX_POINTS)
    {
        snprintf(msg, len, "option '--%s': COUNT '%s' must be a whole number from 2 to %d", kind, c, MAX_POINTS);
        goto out;
    }
    if (capmob_parse_rational(qa, a, m, sizeof(m)) || capmob_parse_rational(qb, b, m, sizeof(m)))
    {
        snprintf(msg, len, "option '--%s': %s", kind, m);
        goto out;
    }
    if (!strcmp(kind, "log") && (fmpq_sgn(qa) <= 0 || fmpq_sgn(qb) <= 0))
    {
        snprintf(msg, len, "option '--log': START and STOP must be > 0");
        goto out;
    }
    *vals = io_malloc(sizeof(char *) * n);
    *nvals = n;
    for (k = 0; k < n; k++)
    {
        char v[600];
        if (k == 0)
            snprintf(v, sizeof(v), "%s", a);
        else if (k == n - 1)
            snprintf(v, sizeof(v), "%s", b);
        else if (!strcmp(kind, "log"))
        {
            double la = log10(fmpq_get_d(qa)), lb = log10(fmpq_get_d(qb));
            snprintf(v, sizeof(v), "%.6g", pow(10, la + (lb - la) * k / (n - 1)));
        }
        else
        {
            double da = fmpq_get_d(qa), db = fmpq_get_d(qb);
            snprintf(v, sizeof(v), "%.6g", da + (db - da) * k / (n - 1));
        }
        (*vals)[k] = strdup(v);
    }
    ret = 0;
out:
    fmpq_clear(qa); fmpq_clear(qb);
    return ret;
}

int
cmd_sweep(int argc, char **argv)
{
    io_kv_t kv;
    io_opts_t o;
    char msg[400], key[32] = "", **vals = NULL, arg[128];
    int quantity;
    cli_row_t *rows = NULL;
    int nvals = 0, nrows = 0, i, k, ret = 2, progress;
    double started;

    if (argc < 3 || !strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))
    {
        fprintf(argc < 3 ? stderr : stdout,
            "usage: capmob sweep QUANTITY key=value ... (--log KEY=A:B:N | --lin KEY=A:B:N | --list KEY=v1,v2,...)\n"
            "                    [--digits D] [--rel-tol X] [--abs-tol X] [--max-terms N]\n"
            "                    [--engine arb|mpfr|double] [--method auto|direct|fraction]\n"
            "  Prints a CSV table: the swept key, then the columns of 'capmob eval'.\n"
            "  Example (the default job): capmob sweep self b=1/10 h=1/5 C=1 --log beta=1e-3:1e3:13\n");
        return argc < 3 ? 2 : 0;
    }
    memset(&kv, 0, sizeof(kv));
    io_opts_init(&o);
    if ((quantity = io_quantity(argv[2], msg, sizeof(msg))) < 0)
        goto error;
    for (i = 3; i < argc; i++)
    {
        if (!strcmp(argv[i], "--log") || !strcmp(argv[i], "--lin") || !strcmp(argv[i], "--list"))
        {
            if (vals != NULL)
            {
                snprintf(msg, sizeof(msg), "only one swept key is supported (scenes will do grids)");
                goto error;
            }
            if (i + 1 >= argc)
            {
                snprintf(msg, sizeof(msg), "option '%s' needs KEY=...", argv[i]);
                goto error;
            }
            if (_grid(&vals, &nvals, argv[i] + 2, argv[i + 1], key, sizeof(key), msg, sizeof(msg)))
                goto error;
            i++;
            continue;
        }
        {
            int r = io_opts_parse_argv(&o, argc, argv, &i, msg, sizeof(msg));
            if (r < 0)
                goto error;
            if (r == 1 && io_kv_add(&kv, argv[i], msg, sizeof(msg)) != 0)
                goto error;
        }
    }
    if (vals == NULL)
    {
        snprintf(msg, sizeof(msg), "missing --log, --lin or --list: nothing to sweep");
        goto error;
    }
    if (io_kv_get(&kv, key) != NULL)
    {
        snprintf(msg, sizeof(msg), "key '%s' is both fixed and swept", key);
        goto error;
    }

    /* check every point before computing any */
    for (k = 0; k < nvals; k++)
    {
        io_kv_t kk = kv;
        capmob_point_t p;
        int bad;
        snprintf(arg, sizeof(arg), "%s=%s", key, vals[k]);
        capmob_point_init(p);
        bad = io_kv_add(&kk, arg, msg, sizeof(msg)) || io_point_from_kv(p, &kk, quantity, msg, sizeof(msg));
        capmob_point_clear(p);
        if (bad)
            goto error;
    }

    rows = io_calloc(nvals, sizeof(cli_row_t));
    progress = isatty(2);
    started = (double) clock() / CLOCKS_PER_SEC;
    for (k = 0; k < nvals; k++)
    {
        io_kv_t kk = kv;
        capmob_point_t p;
        snprintf(arg, sizeof(arg), "%s=%s", key, vals[k]);
        capmob_point_init(p);
        io_kv_add(&kk, arg, msg, sizeof(msg));
        io_point_from_kv(p, &kk, quantity, msg, sizeof(msg));
        cli_eval_point(rows + k, quantity, p, &o);
        nrows = k + 1;
        capmob_point_clear(p);
        if (progress && (double) clock() / CLOCKS_PER_SEC - started > 1.0)
        {
            char bar[41];
            int w = 40 * (k + 1) / nvals, c;
            for (c = 0; c < 40; c++)
                bar[c] = c < w ? '#' : '.';
            bar[40] = '\0';
            fprintf(stderr, "\rcapmob sweep: [%s] %d/%d points", bar, k + 1, nvals);
        }
        if (rows[k].status != CAPMOB_OK)
        {
            if (progress)
                fprintf(stderr, "\n");
            fprintf(stderr, "capmob: tolerance not met at %s=%s: %s\n", key, vals[k], rows[k].reason);
            ret = 1;
            goto cleanup;
        }
    }
    if (progress && (double) clock() / CLOCKS_PER_SEC - started > 1.0)
        fprintf(stderr, "\n");

    /* header: fixed keys, swept key, then the eval columns */
    for (i = 0; i < kv.n; i++)
        printf("%s,", kv.key[i]);
    {
        io_kv_t kk = kv;
        snprintf(arg, sizeof(arg), "%s=%s", key, vals[0]);
        io_kv_add(&kk, arg, msg, sizeof(msg));
        printf("%s,%s\n", key, cli_row_header(quantity, io_kv_is_physical(&kk)));
    }
    for (k = 0; k < nvals; k++)
    {
        for (i = 0; i < kv.n; i++)
            printf(strchr(kv.val[i], ',') ? "\"%s\"," : "%s,", kv.val[i]);
        printf("%s,", vals[k]);
        cli_row_print(stdout, rows + k);
    }
    ret = 0;
    goto cleanup;

error:
    fprintf(stderr, "capmob: error: %s\n", msg);
cleanup:
    if (rows != NULL)
    {
        for (k = 0; k < nrows; k++)
            cli_row_clear(rows + k);
        free(rows);
    }
    if (vals != NULL)
    {
        for (k = 0; k < nvals; k++)
            free(vals[k]);
        free(vals);
    }
    io_opts_clear(&o);
    return ret;
}
