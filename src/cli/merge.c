/* capmob merge DIR... -o OUT: joins the shards of one scene (capmob run
   --shard K/N) into the bytes of one unsharded run.  The manifests must agree
   on everything but the slice (versions, libraries, scene, tolerance), every
   shard index 1..N must appear exactly once, every table's SHA-256 must match
   its manifest, and the joined row counts must be the scene's.

   The phases: the options (_merge_args), the manifests and the shard order
   (_merge_read), their agreement (_merge_agree), each joined table
   (_merge_table) and the merged manifest (_merge_manifest). */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <json-c/json.h>
#include "io/alloc.h"
#include "cli/cli.h"
#include "io/manifest.h"
#include "io/output.h"

#define MERGE_MAX 1024

typedef struct
{
    const char *out, *dir[MERGE_MAX];
    out_dir_t od;               /* the merged run, staged until complete */
    int force;
    int nd, n;                  /* directories given, shard count */
    json_object *man[MERGE_MAX];
    int order[MERGE_MAX];       /* order[k]: the directory of shard k + 1 */
}
merge_t;

/* 0: parsed; 1: --help printed; -1: error */
static int
_merge_args(merge_t *M, int argc, char **argv, char *msg, size_t len)
{
    int i;
    for (i = 2; i < argc; i++)
    {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
        {
            printf("usage: capmob merge DIR... -o OUT [--force]\n"
                   "  joins the shards of one scene (capmob run --shard K/N) into OUT: the bytes of an unsharded run;\n"
                   "  OUT appears whole or not at all, and an OUT that is not empty is refused unless --force\n");
            return 1;
        }
        if (!strcmp(argv[i], "-o"))
        {
            if (i + 1 >= argc || argv[i + 1][0] == '\0')
                return snprintf(msg, len, "option '-o' needs a directory"), -1;
            M->out = argv[++i];
        }
        else if (!strcmp(argv[i], "--force"))
            M->force = 1;
        else if (argv[i][0] == '-')
            return snprintf(msg, len, "unknown option '%s'", argv[i]), -1;
        else if (M->nd >= MERGE_MAX)
            return snprintf(msg, len, "more than %d shard directories", MERGE_MAX), -1;
        else
            M->dir[M->nd++] = argv[i];
    }
    if (M->out == NULL || M->nd == 0)
        return snprintf(msg, len, "usage: capmob merge DIR... -o OUT"), -1;
    return 0;
}

/* every manifest, and which directory holds which shard (each exactly once) */
static int
_merge_read(merge_t *M, char *msg, size_t len)
{
    int i, k;
    for (k = 0; k < MERGE_MAX; k++)
        M->order[k] = -1;
    for (i = 0; i < M->nd; i++)
    {
        json_object *sh, *v;
        char *mpath = out_join(M->dir[i], "manifest.json");
        const char *path = M->dir[i];         /* in the messages below */
        M->man[i] = json_object_from_file(mpath);
        if (M->man[i] == NULL)
            return snprintf(msg, len, "%s: not a capmob manifest (missing or not JSON)", mpath), free(mpath), -1;
        free(mpath);
        if (!json_object_object_get_ex(M->man[i], "shard", &sh) || sh == NULL
            || !json_object_object_get_ex(sh, "index", &v))
            return snprintf(msg, len, "%s: not a shard (no shard index)", path), -1;
        k = json_object_get_int(v);
        if (!json_object_object_get_ex(sh, "count", &v))
            return snprintf(msg, len, "%s: not a shard (no shard count)", path), -1;
        if (i == 0)
            M->n = json_object_get_int(v);
        if (json_object_get_int(v) != M->n || M->n != M->nd)
            return snprintf(msg, len, "%s: shard count %d, but %d directories were given%s", path,
                            json_object_get_int(v), M->nd,
                            json_object_get_int(v) != M->n ? " (the shards disagree)" : ""), -1;
        if (k < 1 || k > M->n)
            return snprintf(msg, len, "%s: shard index %d out of 1..%d", path, k, M->n), -1;
        if (M->order[k - 1] >= 0)
            return snprintf(msg, len, "%s and %s are both shard %d", M->dir[M->order[k - 1]], M->dir[i], k), -1;
        M->order[k - 1] = i;
    }
    return 0;   /* n = nd indices in 1..n, none twice: each appears once */
}

/* the manifests agree on everything but the slice */
static int
_merge_agree(const merge_t *M, char *msg, size_t len)
{
    static const char *same[] = { "capmob_version", "git_revision", NULL };
    static const char *objs[] = { "libraries", "tolerance", NULL };
    static const char *what[] = { "were made with different libraries", "disagree on the tolerance" };
    int i, j;
    for (i = 1; i < M->nd; i++)
    {
        json_object *a, *b;
        for (j = 0; same[j] != NULL; j++)
            if (strcmp(io_json_str(M->man[0], same[j]), io_json_str(M->man[i], same[j])))
                return snprintf(msg, len, "%s and %s disagree on %s", M->dir[0], M->dir[i], same[j]), -1;
        for (j = 0; objs[j] != NULL; j++)
        {
            json_object_object_get_ex(M->man[0], objs[j], &a);
            json_object_object_get_ex(M->man[i], objs[j], &b);
            if (!json_object_equal(a, b))
                return snprintf(msg, len, "%s and %s %s", M->dir[0], M->dir[i], what[j]), -1;
        }
        json_object_object_get_ex(M->man[0], "scene", &a);
        json_object_object_get_ex(M->man[i], "scene", &b);
        if (strcmp(io_json_str(a, "sha256"), io_json_str(b, "sha256")))
            return snprintf(msg, len, "%s and %s come from different scenes", M->dir[0], M->dir[i]), -1;
    }
    return 0;
}

/* shard d's copy of table t, checked against its manifest entry e */
static char *
_merge_read_shard(size_t *len, const merge_t *M, int d, json_object *e, char *msg, size_t mlen)
{
    char *path = out_join(M->dir[d], io_json_str(e, "file")), hex[65], *data;
    if ((data = out_read_file(path, len, msg, mlen)) == NULL)
        return free(path), NULL;
    out_sha256_hex(hex, data, *len);
    if (strcmp(hex, io_json_str(e, "sha256")))
    {
        snprintf(msg, mlen, "%s: its SHA-256 does not match the manifest", path);
        free(data);
        data = NULL;
    }
    free(path);
    return data;
}

/* table t joined over the shards (shard 1's header, every shard's rows),
   written to OUT; its manifest entry in *entry */
static int
_merge_table(json_object **entry, merge_t *M, size_t t, char *msg, size_t len)
{
    json_object *tl0, *e0, *v;
    const char *file;
    char *buf = NULL, hex[65];
    size_t used = 0, rows = 0;
    slong mp = 0;
    int k;
    json_object_object_get_ex(M->man[M->order[0]], "tables", &tl0);
    e0 = json_object_array_get_idx(tl0, t);
    file = io_json_str(e0, "file");
    if (!io_manifest_table_name_ok(file, io_json_str(e0, "quantity")))
        return snprintf(msg, len, "%s/manifest.json: table %zu names the file '%s', not QUANTITY.csv "
                        "for its quantity (a manifest may not point outside its directory)",
                        M->dir[M->order[0]], t + 1, file), -1;
    for (k = 0; k < M->n; k++)
    {
        json_object *tl, *e;
        size_t dl;
        char *data, *body;
        int d = M->order[k];
        json_object_object_get_ex(M->man[d], "tables", &tl);
        e = json_object_array_get_idx(tl, t);
        if (e == NULL || strcmp(io_json_str(e, "file"), file))
            return free(buf), snprintf(msg, len, "%s: the tables differ from shard 1's", M->dir[d]), -1;
        if ((data = _merge_read_shard(&dl, M, d, e, msg, len)) == NULL)
            return free(buf), -1;
        body = strchr(data, '\n');
        if (k > 0 && (body == NULL || buf == NULL || strncmp(buf, data, body - data + 1) != 0))
            return free(buf), free(data), snprintf(msg, len, "%s/%s: its header differs from shard 1's (another "
                                                   "capmob version or scene)", M->dir[d], file), -1;
        body = (k == 0 || body == NULL) ? (k == 0 ? data : data + dl) : body + 1;
        buf = io_realloc(buf, used + (dl - (body - data)) + 1);
        memcpy(buf + used, body, dl - (body - data));
        used += dl - (body - data);
        json_object_object_get_ex(e, "rows", &v);
        rows += json_object_get_int64(v);
        json_object_object_get_ex(e, "max_prec_bits", &v);
        mp = FLINT_MAX(mp, json_object_get_int64(v));
        free(data);
    }
    json_object_object_get_ex(e0, "rows_in_scene", &v);
    if ((int64_t) rows != json_object_get_int64(v))
        return free(buf), snprintf(msg, len, "%s: the shards hold %zu rows, the scene %lld", file, rows,
                                   (long long) json_object_get_int64(v)), -1;
    if (out_dir_write(&M->od, file, buf, used, msg, len) != 0)
        return free(buf), -1;
    out_sha256_hex(hex, buf, used);
    *entry = json_object_new_object();
    json_object_object_add(*entry, "quantity", json_object_new_string(io_json_str(e0, "quantity")));
    json_object_object_add(*entry, "file", json_object_new_string(file));
    json_object_object_add(*entry, "rows", json_object_new_int64((int64_t) rows));
    json_object_object_add(*entry, "rows_in_scene", json_object_new_int64(json_object_get_int64(v)));
    json_object_object_add(*entry, "sha256", json_object_new_string(hex));
    json_object_object_add(*entry, "max_prec_bits", json_object_new_int64(mp));
    json_object_object_add(*entry, "columns", io_manifest_columns(buf));
    free(buf);
    return 0;
}

/* the merged manifest: shard 1's, unsharded, with the joined tables */
static int
_merge_manifest(merge_t *M, json_object *ntl, slong maxp, char *msg, size_t len)
{
    json_object *merged = json_object_new_object(), *v;
    char date[32];
    double secs = 0;
    int k, r;
    for (k = 0; k < M->n; k++)
        if (json_object_object_get_ex(M->man[k], "seconds", &v))
            secs += json_object_get_double(v);
    json_object_object_foreach(M->man[M->order[0]], key, val)
    {
        if (!strcmp(key, "shard"))
            json_object_object_add(merged, "shard", NULL);
        else if (!strcmp(key, "tables"))
            json_object_object_add(merged, "tables", json_object_get(ntl));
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
    r = io_json_write_dir(&M->od, "manifest.json", merged, msg, len);
    json_object_put(merged);
    return r != 0 ? r : out_dir_commit(&M->od, msg, len);
}

int
cmd_merge(int argc, char **argv)
{
    merge_t M;
    json_object *tl0, *ntl = NULL;
    char msg[1200];
    size_t t, ntab;
    slong maxp = 0;
    int i, r, ret = 2;

    memset(&M, 0, sizeof(M));
    if ((r = _merge_args(&M, argc, argv, msg, sizeof(msg))) != 0)
    {
        if (r > 0)
            return 0;
        goto error;
    }
    if (_merge_read(&M, msg, sizeof(msg)) != 0 || _merge_agree(&M, msg, sizeof(msg)) != 0
        || out_dir_begin(&M.od, M.out, M.force, msg, sizeof(msg)) != 0)
        goto error;
    ntl = json_object_new_array();
    json_object_object_get_ex(M.man[M.order[0]], "tables", &tl0);
    ntab = json_object_array_length(tl0);
    for (t = 0; t < ntab; t++)
    {
        json_object *e, *v;
        if (_merge_table(&e, &M, t, msg, sizeof(msg)) != 0)
            goto error;
        json_object_object_get_ex(e, "max_prec_bits", &v);
        maxp = FLINT_MAX(maxp, json_object_get_int64(v));
        json_object_array_add(ntl, e);
    }
    if (_merge_manifest(&M, ntl, maxp, msg, sizeof(msg)) != 0)
        goto error;
    ret = 0;
    goto done;
error:
    fprintf(stderr, "capmob: error: %s\n", msg);
    ret = 2;
done:
    out_dir_abort(&M.od);                     /* all or nothing: a failed merge leaves no directory */
    if (ntl != NULL)
        json_object_put(ntl);
    for (i = 0; i < M.nd; i++)
        if (M.man[i] != NULL)
            json_object_put(M.man[i]);
    return ret;
}
