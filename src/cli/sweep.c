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
#include <time.h>
#include <unistd.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "cli/pool.h"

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
    if (!text_key_is_known(key))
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
            (*vals)[(*nvals)++] = io_strdup(tok);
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
        (*vals)[k] = io_strdup(v);
    }
    ret = 0;
out:
    fmpq_clear(qa); fmpq_clear(qb);
    return ret;
}

#define SWEEP_MAX_KEYS 8

/* Everything one sweep reads and computes. */
typedef struct
{
    text_kv_t kv;                 /* the fixed keys */
    text_opts_t o;
    int quantity;
    int nkeys;                  /* the swept keys, the last varying fastest */
    char key[SWEEP_MAX_KEYS][32];
    char **keyvals[SWEEP_MAX_KEYS];
    int nkeyvals[SWEEP_MAX_KEYS];
    int nvals;                  /* the points: the product of the nkeyvals */
    text_row_t *rows;
    int nrows;                  /* rows computed (and to be cleared) */
    int timing;                 /* --timing: a seconds column */
    int jobs, keep_going, progress;
}
sweep_t;

static void
_sweep_usage(FILE *f)
{
    fprintf(f,
        "usage: capmob sweep QUANTITY key=value ... (--log KEY=A:B:N | --lin KEY=A:B:N | --list KEY=v1,v2,...)...\n"
        "                    [--digits D] [--rel-tol X] [--abs-tol X] [--max-terms N]\n"
        "                    [--engine arb|mpfr|double] [--method auto|direct|fraction] [--timing]\n"
        "                    [-j|--jobs N] [--keep-going] [-q|--quiet]\n"
        "  Prints a CSV table (docs/table-format.md): the quantity's input columns, the\n"
        "  value, its radii and doubles; --timing adds the seconds of each row.  Several\n"
        "  --log/--lin/--list make a product grid, the last varying fastest (at most %d\n"
        "  points).  Without --keep-going a point that misses its tolerance stops the\n"
        "  sweep with no table; with it every point is a row, two columns status, reason\n"
        "  say which failed, and the exit status is 1 when one did.\n"
        "  Example (the default job): capmob sweep self b=1/10 h=1/5 C=1 --log beta=1e-3:1e3:13\n",
        MAX_POINTS);
}

/* sweep's own options: 1 taken (*i advanced past a value), 0 not one, -1 error */
static int
_sweep_option(sweep_t *S, int argc, char **argv, int *i, char *msg, size_t len)
{
    const char *a = argv[*i];
    if (!strcmp(a, "--log") || !strcmp(a, "--lin") || !strcmp(a, "--list"))
    {
        int k = S->nkeys;
        if (k == SWEEP_MAX_KEYS)
            return snprintf(msg, len, "more than %d swept keys", SWEEP_MAX_KEYS), -1;
        if (*i + 1 >= argc)
            return snprintf(msg, len, "option '%s' needs KEY=...", a), -1;
        if (_grid(&S->keyvals[k], &S->nkeyvals[k], a + 2, argv[*i + 1], S->key[k], sizeof(S->key[k]), msg, len))
            return -1;
        S->nkeys++;
        *i += 1;
        return 1;
    }
    if (!strcmp(a, "--jobs") || !strcmp(a, "-j"))
    {
        char *end;
        long j = *i + 1 < argc ? strtol(argv[*i + 1], &end, 10) : 0;
        if (*i + 1 >= argc || *end != '\0' || j < 1 || j > 256)
            return snprintf(msg, len, "option '--jobs' needs a whole number from 1 to 256"), -1;
        S->jobs = (int) j;
        *i += 1;
        return 1;
    }
    if (!strcmp(a, "--timing") || !strcmp(a, "--keep-going") || !strcmp(a, "--progress")
        || !strcmp(a, "--no-progress") || !strcmp(a, "-q") || !strcmp(a, "--quiet"))
    {
        if (a[2] == 't')
            S->timing = 1;
        else if (a[2] == 'k')
            S->keep_going = 1;
        else
            S->progress = !strcmp(a, "--progress");
        return 1;
    }
    return 0;
}

/* the quantity, the fixed keys, the options and the swept keys; 0, 1 for
   --help, or -1 */
static int
_sweep_args(sweep_t *S, int argc, char **argv, char *msg, size_t len)
{
    int i, k, j;
    S->jobs = 1;
    S->progress = isatty(2);
    if ((S->quantity = text_quantity(argv[2], msg, len)) < 0)
        return -1;
    for (i = 3; i < argc; i++)
    {
        int r;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            return _sweep_usage(stdout), 1;
        if ((r = _sweep_option(S, argc, argv, &i, msg, len)) < 0)
            return -1;
        if (r == 1)
            continue;
        r = text_opts_parse_argv(&S->o, argc, argv, &i, msg, len);
        if (r < 0 || (r == 1 && text_kv_add(&S->kv, argv[i], msg, len) != 0))
            return -1;
    }
    if (S->nkeys == 0)
        return snprintf(msg, len, "missing --log, --lin or --list: nothing to sweep"), -1;
    S->nvals = 1;
    for (k = 0; k < S->nkeys; k++)
    {
        if (text_kv_get(&S->kv, S->key[k]) != NULL)
            return snprintf(msg, len, "key '%s' is both fixed and swept", S->key[k]), -1;
        for (j = 0; j < k; j++)
            if (!strcmp(S->key[j], S->key[k]))
                return snprintf(msg, len, "key '%s' is swept twice", S->key[k]), -1;
        if ((long) S->nvals * S->nkeyvals[k] > MAX_POINTS)
            return snprintf(msg, len, "the sweep has more than %d points: use a scene (capmob run) for larger grids",
                            MAX_POINTS), -1;
        S->nvals *= S->nkeyvals[k];
    }
    return 0;
}

/* the point of sweep row k (the last key fastest); 0 or -1 with a message */
static int
_sweep_point(capmob_point_t p, const sweep_t *S, int k, char *msg, size_t len)
{
    text_kv_t kk = S->kv;
    char arg[SWEEP_MAX_KEYS][160];
    int j, r = k;
    for (j = S->nkeys - 1; j >= 0; j--)
    {
        snprintf(arg[j], sizeof(arg[j]), "%s=%s", S->key[j], S->keyvals[j][r % S->nkeyvals[j]]);
        r /= S->nkeyvals[j];
        if (text_kv_add(&kk, arg[j], msg, len) != 0)
            return -1;
    }
    return text_point_from_kv(p, &kk, S->quantity, msg, len) ? -1 : 0;
}

/* the double engine's tolerance as in eval: 13 digits unless given, and
   more refused with the option that fixes it */
static int
_sweep_default_engine(sweep_t *S, char *msg, size_t len)
{
    if (S->o.engine != CAPMOB_ENGINE_DOUBLE)
        return 0;
    if (!S->o.tol_given)
    {
        capmob_tol_set_digits(S->o.tol, 13);
        S->o.digits = 13;
        return 0;
    }
    if (S->o.digits > 13)
        return snprintf(msg, len, "--engine double reaches about 13 digits, and %ld were asked: use --digits 13 "
                        "or less with --engine double, or --engine arb (certified) or mpfr", (long) S->o.digits), -1;
    return 0;
}

/* every point, checked before any is computed */
static int
_sweep_check(const sweep_t *S, char *msg, size_t len)
{
    int k, bad = 0;
    for (k = 0; k < S->nvals && !bad; k++)
    {
        capmob_point_t p;
        capmob_point_init(p);
        bad = _sweep_point(p, S, k, msg, len) != 0;
        capmob_point_clear(p);
    }
    return bad ? -1 : 0;
}

/* the pool's item k: row k, into its own slot */
static void
_sweep_item(void *ctx, size_t k)
{
    sweep_t *S = ctx;
    capmob_point_t p;
    char msg[256];
    capmob_point_init(p);
    _sweep_point(p, S, (int) k, msg, sizeof(msg));    /* checked before (_sweep_check) */
    text_eval_point(S->rows + k, S->quantity, p, &S->o);
    capmob_point_clear(p);
}

/* a row's inputs as key=value, for the messages */
static void
_sweep_inputs(char *buf, size_t len, const sweep_t *S, int k)
{
    int j, r = k;
    size_t used = 0;
    char part[SWEEP_MAX_KEYS][160];
    for (j = S->nkeys - 1; j >= 0; j--)
    {
        snprintf(part[j], sizeof(part[j]), "%s=%s", S->key[j], S->keyvals[j][r % S->nkeyvals[j]]);
        r /= S->nkeyvals[j];
    }
    buf[0] = '\0';
    for (j = 0; j < S->nkeys && used < len; j++)
        used += snprintf(buf + used, len - used, "%s%s", j ? " " : "", part[j]);
}

/* every row, on --jobs threads (each row its own slot: the bytes do not
   depend on the threads), with a bar on a terminal; 1 when a row missed
   its tolerance (said on stderr; the first one, or each with --keep-going) */
static int
_sweep_compute(sweep_t *S, char *msg, size_t len)
{
    cli_progress_t pr;
    int k, failed = 0;
    (void) msg; (void) len;
    S->rows = io_calloc(S->nvals, sizeof(text_row_t));
    pr.on = S->progress;
    pr.label = "capmob sweep";
    pr.unit = "points";
    pr.t0 = cli_now();
    cli_pool_run((size_t) S->nvals, S->jobs, _sweep_item, S, &pr);
    S->nrows = S->nvals;
    for (k = 0; k < S->nvals && (S->keep_going || !failed); k++)
        if (S->rows[k].status != CAPMOB_OK)
        {
            char in[600];
            _sweep_inputs(in, sizeof(in), S, k);
            fprintf(stderr, "capmob: tolerance not met at %s: %s\n", in, S->rows[k].reason);
            failed++;
        }
    return failed ? 1 : 0;
}

/* the table of docs/table-format.md: the quantity's fixed input columns
   (whatever was fixed or swept), the computed columns, and the exact forms
   of the inputs that are not finite decimals */
static void
_sweep_print(const sweep_t *S)
{
    text_table_inputs_t *in = io_calloc(S->nvals, sizeof(text_table_inputs_t));
    int need[32] = { 0 }, k, c, physical = 0;
    char msg[256], *line;
    for (k = 0; k < S->nvals; k++)
    {
        capmob_point_t p;
        capmob_point_init(p);
        _sweep_point(p, S, k, msg, sizeof(msg));   /* checked before (_sweep_check) */
        text_table_inputs_init(in + k, p, S->quantity);
        physical = p->phys;
        for (c = 0; c < in[k].n; c++)
            need[c] |= !in[k].is_decimal[c];
        capmob_point_clear(p);
    }
    line = text_table_header(S->quantity, physical, S->o.engine == CAPMOB_ENGINE_ARB, S->timing, need);
    printf("%s%s\n", line, S->keep_going ? ",status,reason" : "");
    flint_free(line);
    for (k = 0; k < S->nvals; k++)
    {
        char *cells = text_table_exact_cells(in + k, need), reason[256], *c2;
        line = text_table_row(in + k, S->rows + k, S->timing);
        /* --keep-going: whether the row met its tolerance, and why not (a
           text cell: no commas, no quotes) */
        snprintf(reason, sizeof(reason), "%s", S->rows[k].status == CAPMOB_OK ? "" : S->rows[k].reason);
        for (c2 = reason; *c2; c2++)
            if (*c2 == ',' || *c2 == '"' || *c2 == '\n')
                *c2 = ';';
        if (S->keep_going)
            printf("%s%s,%s,%s\n", line, cells, S->rows[k].status == CAPMOB_OK ? "ok" : "failed", reason);
        else
            printf("%s%s\n", line, cells);
        flint_free(line);
        flint_free(cells);
        text_table_inputs_clear(in + k);
    }
    free(in);
}

int
cmd_sweep(int argc, char **argv)
{
    sweep_t S;
    char msg[400];
    int k, ret = 2;

    if (argc < 3 || !strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"))
    {
        _sweep_usage(argc < 3 ? stderr : stdout);
        return argc < 3 ? 2 : 0;
    }
    memset(&S, 0, sizeof(S));
    text_opts_init(&S.o);
    if ((k = _sweep_args(&S, argc, argv, msg, sizeof(msg))) == 1)
    {
        ret = 0;                              /* --help */
        goto cleanup;
    }
    if (k != 0 || _sweep_default_engine(&S, msg, sizeof(msg)) != 0 || _sweep_check(&S, msg, sizeof(msg)) != 0)
    {
        fprintf(stderr, "capmob: error: %s\n", msg);
        goto cleanup;
    }
    ret = _sweep_compute(&S, msg, sizeof(msg));
    if (ret == 0 || S.keep_going)
        _sweep_print(&S);
cleanup:
    for (k = 0; k < S.nrows; k++)
        text_row_clear(S.rows + k);
    free(S.rows);
    for (k = 0; k < S.nkeys; k++)
    {
        int v;
        for (v = 0; v < S.nkeyvals[k]; v++)
            free(S.keyvals[k][v]);
        free(S.keyvals[k]);
    }
    text_opts_clear(&S.o);
    return ret;
}
