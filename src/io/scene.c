/* Scene files (docs/scenes.md), parsed with inih.

   [scene]
   quantities = self, pair          ; what to compute
   digits = 20                      ; or rel_tol = ..., abs_tol = ...
   [grid]                           ; one or more grids: [grid], [grid shear], ...
   b = 1/10, 1/100                  ; a list of exact numbers
   h_over_b = 2                     ; h = 2b
   beta = log 1e-3 1e3 61           ; log START STOP COUNT, or lin START STOP COUNT
   model = bending                  ; with beta + EB: bending only (or shear, both)

   inih reads the file through a line-counting reader, so that every message
   can name the line. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <ini.h>
#include "io/alloc.h"
#include "io/scene.h"
#include "text/text.h"

static const char *grid_keys[] = {
    "b", "h", "h_over_b", "C", "alpha", "beta", "alphaB", "EB", "betaB", "theta", "phase",
    "a", "eta", "kS", "kB", "omega", "f", "model", "quantities", "tau", "t", "T_K", NULL
};

typedef struct
{
    scene_t *s;
    const char *text;
    size_t pos;
    int line;
    int failed;
    char *msg;
    size_t len;
    int grid_index;             /* current [grid] section, -1 in [scene] */
    char scene_keys[16][32];    /* the [scene] keys seen, each allowed once */
    int nscene_keys;
}
parse_ctx_t;

static int _fail(parse_ctx_t *c, const char *fmt, const char *a, const char *b);

/* the line-counting reader: one line per call, as fgets.  inih takes lines
   of at most num - 1 bytes and would parse the rest of a longer line as a
   line of its own (a long comment ending in "C = 1000" would set C): a line
   that does not fit is refused, with its number and length. */
static char *
_reader(char *str, int num, void *stream)
{
    parse_ctx_t *c = stream;
    size_t l = strcspn(c->text + c->pos, "\n");
    int k = 0;
    if (c->text[c->pos] == '\0' || c->failed)
        return NULL;
    if (l + 1 > (size_t) num - 1)
    {
        char a[32], b[32];
        c->line++;
        snprintf(a, sizeof(a), "%zu", l);
        snprintf(b, sizeof(b), "%d", num - 2);
        _fail(c, "the line has %s characters, more than the %s a scene line may have", a, b);
        return NULL;
    }
    while (k < num - 1 && c->text[c->pos] != '\0')
    {
        char ch = c->text[c->pos++];
        str[k++] = ch;
        if (ch == '\n')
            break;
    }
    str[k] = '\0';
    c->line++;
    return str;
}

static int
_fail(parse_ctx_t *c, const char *fmt, const char *a, const char *b)
{
    char m[400];
    snprintf(m, sizeof(m), fmt, a, b);
    snprintf(c->msg, c->len, "%s:%d: %s", c->s->path, c->line, m);
    c->failed = 1;
    return 0;
}

static char *
_trim(char *s)
{
    char *e;
    while (*s == ' ' || *s == '\t')
        s++;
    e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
        *--e = '\0';
    return s;
}

/* exact decimal of the rational q, or p/q when it has none */
static void
_fmpq_str(char *out, size_t len, const fmpq_t q)
{
    char *s = fmpq_get_str(NULL, 10, q);
    snprintf(out, len, "%s", s);
    flint_free(s);
}

/* strips "pi" (and a '*' next to it) from an angle bound in place: "3*pi/4" -> "3/4" */
static void
_strip_pi(char *sa)
{
    char *p = strstr(sa, "pi");
    size_t l;
    memmove(p, p + 2, strlen(p + 2) + 1);
    if (sa[0] == '\0' || !strcmp(sa, "*"))
        strcpy(sa, "1");
    l = strlen(sa);
    if (l && sa[l - 1] == '*')
        sa[l - 1] = '\0';
}

/* START and STOP of a range as exact rationals (an angle range in units of
   pi: both as multiples of pi, or 0); 1, or 0 after a message */
static int
_range_bounds(parse_ctx_t *c, fmpq_t qa, fmpq_t qb, int *pi_range, const char *key, const char *value,
              const char *a, const char *b, int lg)
{
    char m[200], sa[128], sb[128];
    int pi_a = strstr(a, "pi") != NULL, pi_b = strstr(b, "pi") != NULL;
    int is_angle = !strcmp(key, "theta") || !strcmp(key, "phase");
    *pi_range = (pi_a || pi_b) && is_angle;
    if ((pi_a || pi_b) && is_angle && !lg)
    {
        snprintf(sa, sizeof(sa), "%s", a);
        snprintf(sb, sizeof(sb), "%s", b);
        if (pi_a)
            _strip_pi(sa);
        if (pi_b)
            _strip_pi(sb);
        if ((pi_a && capmob_parse_rational(qa, sa, m, sizeof(m))) || (pi_b && capmob_parse_rational(qb, sb, m, sizeof(m)))
            || (!pi_a && (capmob_parse_rational(qa, a, m, sizeof(m)) || !fmpq_is_zero(qa)))
            || (!pi_b && (capmob_parse_rational(qb, b, m, sizeof(m)) || !fmpq_is_zero(qb))))
            return _fail(c, "key '%s': the range '%s' mixes multiples of pi with other numbers", key, value);
    }
    else if (capmob_parse_rational(qa, a, m, sizeof(m)) || capmob_parse_rational(qb, b, m, sizeof(m)))
        return _fail(c, "key '%s': %s", key, m);
    return 1;
}

/* value i of count: log ranges at 6 significant digits with exact end points
   (each value is exactly what is printed); lin ranges exact,
   A + i (B - A)/(N - 1), as multiples of pi for an angle range */
static void
_range_value(char *v, size_t len, int lg, int pi_range, const fmpq_t qa, const fmpq_t qb,
             const char *a, const char *b, long i, long count)
{
    fmpq_t q;
    if (lg)
    {
        if (i == 0 || i == count - 1)
            snprintf(v, len, "%s", i == 0 ? a : b);
        else
        {
            double la = log10(fmpq_get_d(qa)), lb = log10(fmpq_get_d(qb));
            snprintf(v, len, "%.6g", pow(10, la + (lb - la) * i / (count - 1)));
        }
        return;
    }
    fmpq_init(q);
    fmpq_sub(q, qb, qa);
    if (count > 1)
    {
        fmpq_mul_si(q, q, i);
        fmpz_mul_si(fmpq_denref(q), fmpq_denref(q), count - 1);
        fmpq_canonicalise(q);
    }
    else
        fmpq_zero(q);
    fmpq_add(q, q, qa);
    if (pi_range)
    {
        char t[128];
        _fmpq_str(t, sizeof(t), q);
        if (fmpq_is_zero(q))
            snprintf(v, len, "0");
        else
            snprintf(v, len, "%s*pi", t);
    }
    else
        _fmpq_str(v, len, q);
    fmpq_clear(q);
}

/* "lin A B N" or "log A B N" (buf holds it, modified) */
static int
_range_values(parse_ctx_t *c, scene_grid_t *g, int k, const char *key, const char *value, char *buf)
{
    int lg = buf[1] == 'o', pi_range, ok = 1;
    char *save = NULL, *a = strtok_r(buf + 4, " \t", &save), *b = strtok_r(NULL, " \t", &save),
         *n = strtok_r(NULL, " \t", &save), *extra = strtok_r(NULL, " \t", &save), *end;
    fmpq_t qa, qb;
    long count, i;
    if (a == NULL || b == NULL || n == NULL || extra != NULL)
        return _fail(c, "key '%s': '%s' is not 'lin START STOP COUNT' or 'log START STOP COUNT'", key, value);
    count = strtol(n, &end, 10);
    if (*end != '\0' || count < 1 || count > 100000)
        return _fail(c, "key '%s': COUNT '%s' must be a whole number from 1 to 100000", key, n);
    fmpq_init(qa); fmpq_init(qb);
    if (!_range_bounds(c, qa, qb, &pi_range, key, value, a, b, lg))
        ok = 0;
    else if (count > 1 && fmpq_cmp(qa, qb) >= 0)
        ok = _fail(c, "key '%s': the range '%s' has a non-positive step (START must be below STOP)", key, value);
    else if (lg && fmpq_sgn(qa) <= 0)
        ok = _fail(c, "key '%s': a log range needs START > 0, not '%s'", key, a);
    if (ok)
    {
        g->vals[k] = io_malloc(count * sizeof(char *));
        for (i = 0; i < count && ok; i++)
        {
            char v[256];                      /* longer than any value kept: a cut one is seen */
            _range_value(v, sizeof(v), lg, pi_range, qa, qb, a, b, i, count);
            if (strlen(v) > SCENE_MAX_VALUE)
                ok = _fail(c, "key '%s': the range '%s' makes values of more than " SCENE_MAX_VALUE_STR
                           " characters (write its end points with smaller numbers)", key, value);
            else
                g->vals[k][g->nvals[k]++] = io_strdup(v);
        }
    }
    fmpq_clear(qa); fmpq_clear(qb);
    return ok;
}

/* a value list: "v1, v2, ...", "lin A B N", "log A B N" */
static int
_values(parse_ctx_t *c, scene_grid_t *g, int k, const char *key, const char *value)
{
    char buf[1024], *tok;
    snprintf(buf, sizeof(buf), "%s", value);
    g->nvals[k] = 0;
    g->vals[k] = NULL;
    if (!strncmp(buf, "lin ", 4) || !strncmp(buf, "log ", 4))
        return _range_values(c, g, k, key, value, buf);
    /* a list, split on commas; so a complex alpha is written with a space, "1 -2" */
    g->vals[k] = io_malloc((strlen(buf) + 2) * sizeof(char *));
    for (tok = buf; tok != NULL; )
    {
        char *comma = strchr(tok, ','), *t, *sp;
        if (comma != NULL)
            *comma = '\0';
        t = _trim(tok);
        if (*t == '\0')
            return _fail(c, "key '%s': an empty value in the list '%s'", key, value);
        if (strlen(t) > SCENE_MAX_VALUE)
            return _fail(c, "key '%s': a value of more than " SCENE_MAX_VALUE_STR " characters: '%s'", key, t);
        if ((!strcmp(key, "alpha") || !strcmp(key, "alphaB")) && (sp = strchr(t, ' ')) != NULL)
        {
            *sp = ',';                         /* "1 -2" is the complex 1 - 2i */
            memmove(sp + 1, _trim(sp + 1), strlen(_trim(sp + 1)) + 1);
        }
        g->vals[k][g->nvals[k]++] = io_strdup(t);
        tok = comma ? comma + 1 : NULL;
    }
    if (g->nvals[k] == 0)
        return _fail(c, "key '%s': an empty grid", key, "");
    return 1;
}

static int
_handler(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx_t *c = user;
    scene_t *s = c->s;
    char m[200];
    int i;
    if (c->failed)
        return 0;
    if (!strcmp(section, "scene"))
    {
        /* one [scene] section, before the grids, each key once (the last
           had silently won) */
        if (s->ngrids > 0)
            return _fail(c, "[scene] comes again after a [grid] section (key '%s'): give one [scene], first", name, "");
        for (i = 0; i < c->nscene_keys; i++)
            if (!strcmp(c->scene_keys[i], name))
                return _fail(c, "key '%s' is given twice in [scene]", name, "");
        if (c->nscene_keys < 16)
            snprintf(c->scene_keys[c->nscene_keys++], 32, "%s", name);
        if (!strcmp(name, "quantities"))
        {
            char buf[512], *tok, *save = NULL;
            snprintf(buf, sizeof(buf), "%s", value);
            s->nquantities = 0;
            s->quantities_line = c->line;
            for (tok = strtok_r(buf, ", \t", &save); tok != NULL; tok = strtok_r(NULL, ", \t", &save))
            {
                int q = capmob_quantity_from_name(tok);
                if (q < 0)
                    return _fail(c, "key 'quantities': unknown quantity '%s' (self, pair, ur, utheta, planar-self)", tok, "");
                for (i = 0; i < s->nquantities; i++)
                    if (s->quantity[i] == q)
                        return _fail(c, "key 'quantities': '%s' is listed twice", tok, "");
                s->quantity[s->nquantities++] = q;
            }
            if (s->nquantities == 0)
                return _fail(c, "key 'quantities': no quantity", "", "");
            return 1;
        }
        if (!strcmp(name, "digits") || !strcmp(name, "rel_tol") || !strcmp(name, "abs_tol")
            || !strcmp(name, "method"))
        {
            const char *opt = !strcmp(name, "digits") ? "--digits" : !strcmp(name, "rel_tol") ? "--rel-tol"
                : !strcmp(name, "method") ? "--method" : "--abs-tol";
            if (text_opts_set(&s->opts, opt, value, m, sizeof(m)) != 0)
                return _fail(c, "key '%s': %s", name, m);
            snprintf(s->tol_desc + strlen(s->tol_desc), sizeof(s->tol_desc) - strlen(s->tol_desc),
                     "%s%s = %s", s->tol_desc[0] ? ", " : "", name, value);
            return 1;
        }
        if (!strcmp(name, "name") || !strcmp(name, "description") || !strcmp(name, "figure"))
            return 1;
        return _fail(c, "unknown key '%s' in [scene] (quantities, digits, rel_tol, abs_tol, method, name, description, figure)", name, "");
    }
    if (!strncmp(section, "grid", 4) && (section[4] == '\0' || section[4] == ' '))
    {
        scene_grid_t *g;
        int k;
        if (s->ngrids == 0 || strcmp(s->grid[s->ngrids - 1].name, section))
        {
            for (i = 0; i < s->ngrids; i++)
                if (!strcmp(s->grid[i].name, section))
                    return _fail(c, "section [%s] appears twice", section, "");
            if (s->ngrids >= SCENE_MAX_GRIDS)
                return _fail(c, "too many grid sections (at most 16)", "", "");
            snprintf(s->grid[s->ngrids].name, sizeof(s->grid[0].name), "%s", section);
            s->ngrids++;
        }
        g = s->grid + s->ngrids - 1;
        for (i = 0; grid_keys[i] != NULL && strcmp(grid_keys[i], name); i++)
            ;
        if (grid_keys[i] == NULL)
            return _fail(c, "unknown key '%s' (b, h, h_over_b, C, alpha, beta, alphaB, EB, betaB, theta, phase, "
                         "a, eta, kS, kB, omega, f, model, quantities; in time tau, and physical t, T_K)", name, "");
        for (k = 0; k < g->nkeys; k++)
            if (!strcmp(g->key[k], name))
                return _fail(c, "key '%s' is given twice in [%s]", name, section);
        if (g->nkeys >= SCENE_MAX_KEYS)
            return _fail(c, "too many keys in [%s]", section, "");
        k = g->nkeys++;
        snprintf(g->key[k], sizeof(g->key[k]), "%s", name);
        g->line[k] = c->line;
        if (!strcmp(name, "model") || !strcmp(name, "quantities"))
        {
            int v;
            if (!_values(c, g, k, name, value))
                return 0;
            for (v = 0; v < g->nvals[k]; v++)
                if (name[0] == 'm' ? (strcmp(g->vals[k][v], "shear") && strcmp(g->vals[k][v], "bending")
                                      && strcmp(g->vals[k][v], "both"))
                                   : capmob_quantity_from_name(g->vals[k][v]) < 0)
                    return _fail(c, name[0] == 'm' ? "key 'model': '%s' is not shear, bending or both"
                                 : "key 'quantities': unknown quantity '%s'", g->vals[k][v], "");
            if (name[0] == 'q' && g->only != NULL)
                return _fail(c, "key 'quantities' is given twice in [%s]", section, "");
            if (name[0] == 'q')
            {
                /* a grid for some quantities only: not a grid key, kept apart */
                g->nkeys--;
                g->only = g->vals[k];
                g->nonly = g->nvals[k];
                g->vals[k] = NULL;
                g->nvals[k] = 0;
            }
            return 1;
        }
        return _values(c, g, k, name, value);
    }
    return _fail(c, "unknown section [%s] (scene, grid, grid NAME)", section, "");
}

/* the offset of the first byte that is not well-formed UTF-8 (RFC 3629:
   no overlong forms, no surrogates, nothing past U+10FFFF), or size */
static size_t
_utf8_bad(const char *t, size_t size)
{
    const unsigned char *u = (const unsigned char *) t;
    size_t i = 0;
    while (i < size)
    {
        unsigned c = u[i];
        size_t n = c < 0x80 ? 0 : (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : 9;
        unsigned long cp;
        size_t k;
        if (n == 9 || i + n >= size)
            return i;
        cp = n == 0 ? c : c & (0x3f >> n);
        for (k = 1; k <= n; k++)
        {
            if ((u[i + k] & 0xc0) != 0x80)
                return i;
            cp = (cp << 6) | (u[i + k] & 0x3f);
        }
        if ((n == 1 && cp < 0x80) || (n == 2 && cp < 0x800) || (n == 3 && cp < 0x10000)
            || (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff)
            return i;
        i += n + 1;
    }
    return size;
}

static int
_line_of(const char *t, size_t off)
{
    int line = 1;
    size_t i;
    for (i = 0; i < off; i++)
        line += t[i] == '\n';
    return line;
}

/* the first line that opens a section header and never closes it, or 0:
   inih would skip it silently and blame the next key on an empty section */
static int
_unclosed_section(const char *t)
{
    int line = 1;
    while (*t != '\0')
    {
        const char *p = t;
        while (*p == ' ' || *p == '\t')
            p++;
        if (*p == '[')
        {
            while (*p != '\0' && *p != '\n' && *p != ']')
                p++;
            if (*p != ']')
                return line;
        }
        while (*t != '\0' && *t != '\n')
            t++;
        if (*t == '\n')
            t++, line++;
    }
    return 0;
}

static int _uses(int quantity, const char *key);
static int _grid_for(const scene_grid_t *g, int quantity);

/* every grid key is used by some quantity of its grid: a value no quantity
   reads (theta = 5 for self, b = 5 for pair) is never checked, so it is
   refused rather than ignored */
static int
_unused_keys(const scene_t *s, char *msg, size_t len)
{
    int g, k, q;
    for (g = 0; g < s->ngrids; g++)
        for (k = 0; k < s->grid[g].nkeys; k++)
        {
            int used = 0;
            char names[160] = "";
            for (q = 0; q < s->nquantities; q++)
                if (_grid_for(s->grid + g, s->quantity[q]))
                {
                    size_t l = strlen(names);
                    used |= _uses(s->quantity[q], s->grid[g].key[k]);
                    snprintf(names + l, sizeof(names) - l, "%s%s", l ? ", " : "", capmob_quantity_name(s->quantity[q]));
                }
            if (!used)
                return snprintf(msg, len, "%s:%d: key '%s' is not used by the quantities of [%s] (%s): "
                                "remove it, or give it a grid of its own with 'quantities'", s->path,
                                s->grid[g].line[k], s->grid[g].key[k], s->grid[g].name, names), -1;
        }
    return 0;
}

int
scene_read(scene_t *s, const char *path, char *msg, size_t len)
{
    FILE *fp;
    struct stat st;
    long size;
    char *text;
    int r;

    memset(s, 0, sizeof(*s));
    if (stat(path, &st) != 0)
        return snprintf(msg, len, "%s: cannot open the scene file", path), -1;
    if (!S_ISREG(st.st_mode))
        return snprintf(msg, len, "%s: not a scene file (%s)", path,
                        S_ISDIR(st.st_mode) ? "a directory" : "not a regular file"), -1;
    fp = fopen(path, "rb");
    if (fp == NULL)
        return snprintf(msg, len, "%s: cannot open the scene file", path), -1;
    fseek(fp, 0, SEEK_END);
    size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    if (size < 0 || size > (1 << 20))
    {
        fclose(fp);
        return snprintf(msg, len, "%s: not a scene file (over 1 MiB)", path), -1;
    }
    text = io_malloc(size + 1);
    if ((long) fread(text, 1, size, fp) != size)
    {
        fclose(fp);
        free(text);
        return snprintf(msg, len, "%s: read error", path), -1;
    }
    fclose(fp);
    text[size] = '\0';
    r = scene_read_text(s, path, text, size, msg, len);
    free(text);
    return r;
}

int
scene_read_text(scene_t *s, const char *label, const char *text, size_t size, char *msg, size_t len)
{
    parse_ctx_t c;
    size_t i;
    int r;
    const char *path = label;

    memset(s, 0, sizeof(*s));
    text_opts_init(&s->opts);
    snprintf(s->path, sizeof(s->path), "%s", label);
    s->text = io_malloc(size + 1);
    memcpy(s->text, text, size);
    s->text[size] = '\0';
    for (i = 0; i < size; i++)
    {
        unsigned char ch = s->text[i];
        if (ch == 0 || (ch < 32 && ch != '\n' && ch != '\r' && ch != '\t') || ch == 127)
            return snprintf(msg, len, "%s: not a text file (byte %zu is 0x%02x)", path, i, ch), -1;
    }
    if ((i = _utf8_bad(s->text, size)) < size)
        return snprintf(msg, len, "%s:%d: not UTF-8 (byte %zu, 0x%02x): a scene is UTF-8 text, which the "
                        "manifest keeps as JSON", path, _line_of(s->text, i), i, (unsigned char) s->text[i]), -1;
    if ((r = _unclosed_section(s->text)) > 0)
        return snprintf(msg, len, "%s:%d: section header without its closing ']'", path, r), -1;
    memset(&c, 0, sizeof(c));
    c.s = s;
    c.text = s->text;
    c.msg = msg;
    c.len = len;
    r = ini_parse_stream(_reader, &c, _handler, &c);
    if (c.failed)
        return -1;
    if (r > 0)
        return snprintf(msg, len, "%s:%d: not of the form key = value or [section]", path, r), -1;
    if (r < 0)
        return snprintf(msg, len, "%s: cannot be parsed", path), -1;
    if (s->nquantities == 0)
        return snprintf(msg, len, "%s: missing key 'quantities' in [scene]", path), -1;
    if (s->ngrids == 0)
        return snprintf(msg, len, "%s: no [grid] section: nothing to compute", path), -1;
    if (s->tol_desc[0] == '\0')
        snprintf(s->tol_desc, sizeof(s->tol_desc), "digits = 30 (default)");
    return _unused_keys(s, msg, len);
}

void
scene_clear(scene_t *s)
{
    int g, k, i;
    for (g = 0; g < s->ngrids; g++)
        for (k = 0; k < s->grid[g].nkeys; k++)
        {
            for (i = 0; i < s->grid[g].nvals[k]; i++)
                free(s->grid[g].vals[k][i]);
            free(s->grid[g].vals[k]);
        }
    for (g = 0; g < s->ngrids; g++)
    {
        for (i = 0; i < s->grid[g].nonly; i++)
            free(s->grid[g].only[i]);
        free(s->grid[g].only);
    }
    free(s->text);
    text_opts_clear(&s->opts);
    memset(s, 0, sizeof(*s));
}

/* does the quantity use this grid key? (h_over_b sets h, which every
   quantity uses; model shapes the membrane) */
static int
_uses(int quantity, const char *key)
{
    return !strcmp(key, "model") || !strcmp(key, "h_over_b") || text_key_used(quantity, key);
}

/* is this grid for the quantity? (a grid's own 'quantities' key restricts it) */
static int
_grid_for(const scene_grid_t *g, int quantity)
{
    int i;
    if (g->nonly == 0)
        return 1;
    for (i = 0; i < g->nonly; i++)
        if (capmob_quantity_from_name(g->only[i]) == quantity)
            return 1;
    return 0;
}

/* the value of a table column for a grid row: h resolved from h_over_b */
static int
_resolved(char *out, size_t len, const scene_row_t *r, const char *col)
{
    int i, hob = -1;
    const char *b = NULL;
    out[0] = '\0';
    for (i = 0; i < r->n; i++)
    {
        if (!strcmp(r->key[i], col))
        {
            snprintf(out, len, "%s", r->val[i]);
            return 1;
        }
        if (!strcmp(r->key[i], "h_over_b"))
            hob = i;
        if (!strcmp(r->key[i], "b"))
            b = r->val[i];
    }
    if (!strcmp(col, "h") && hob >= 0 && b != NULL)
    {
        fmpq_t q, bq;
        char m[200];
        int ok;
        fmpq_init(q); fmpq_init(bq);
        ok = capmob_parse_rational(q, r->val[hob], m, sizeof(m)) == 0
            && capmob_parse_rational(bq, b, m, sizeof(m)) == 0;
        if (ok)
        {
            fmpq_mul(q, q, bq);
            _fmpq_str(out, len, q);
        }
        fmpq_clear(q); fmpq_clear(bq);
        return ok;
    }
    return 0;
}

int
scene_row_point(capmob_point_t p, const scene_row_t *r, int quantity, const scene_t *s,
                char *msg, size_t len)
{
    text_kv_t kv;
    char m[400], args[SCENE_MAX_KEYS + 1][200], hval[128] = "", bval[128] = "";
    const char *model = "";
    int i, hob = -1, line = 0;

    memset(&kv, 0, sizeof(kv));
    for (i = 0; i < r->n; i++)
    {
        if (!strcmp(r->key[i], "model"))
            model = r->val[i];
        else if (!strcmp(r->key[i], "h_over_b"))
            hob = i;
        else if (!strcmp(r->key[i], "b"))
            snprintf(bval, sizeof(bval), "%s", r->val[i]);
    }
    if (hob >= 0)
    {
        /* h = h_over_b * b, exactly */
        fmpq_t q, bq;
        fmpq_init(q); fmpq_init(bq);
        if (capmob_parse_rational(q, r->val[hob], m, sizeof(m)) != 0 || bval[0] == '\0'
            || capmob_parse_rational(bq, bval, m, sizeof(m)) != 0 || fmpq_sgn(q) <= 0)
        {
            fmpq_clear(q); fmpq_clear(bq);
            snprintf(msg, len, "%s:%d: key 'h_over_b': needs b and a number > 0", s->path, r->line[hob]);
            return -1;
        }
        fmpq_mul(q, q, bq);
        _fmpq_str(hval, sizeof(hval), q);
        fmpq_clear(q); fmpq_clear(bq);
    }
    for (i = 0; i < r->n; i++)
    {
        if (!strcmp(r->key[i], "model") || !strcmp(r->key[i], "h_over_b"))
            continue;
        if (!text_key_used(quantity, r->key[i]))
            continue;                         /* another quantity's key (b may only set h here) */
        snprintf(args[i], sizeof(args[i]), "%s=%s", r->key[i], r->val[i]);
        if (text_kv_add(&kv, args[i], m, sizeof(m)) != 0)
            goto bad;
    }
    if (hob >= 0)
    {
        snprintf(args[r->n], sizeof(args[r->n]), "h=%s", hval);
        if (text_kv_add(&kv, args[r->n], m, sizeof(m)) != 0)
            goto bad;
    }
    if (text_point_from_kv(p, &kv, quantity, m, sizeof(m)) != 0)
        goto bad;
    /* the model: with beta + EB, keep one membrane part only */
    text_point_apply_model(p, model);
    if (p->model >= 0 && model[0] != '\0' && strcmp(text_point_model(p), model) != 0)
    {
        for (i = 0; i < r->n && strcmp(r->key[i], "model"); i++)
            ;
        snprintf(msg, len, "%s:%d: key 'model': '%s' needs EB in the grid (the bending modulus)",
                 s->path, i < r->n ? r->line[i] : s->quantities_line, model);
        return -1;
    }
    if (model[0] != '\0' && !strcmp(text_point_model(p), "none"))
    {
        /* model = bending with only beta: a table of exact zeros, not a membrane */
        for (i = 0; i < r->n && strcmp(r->key[i], "model"); i++)
            ;
        snprintf(msg, len, "%s:%d: key 'model': '%s' leaves no membrane here (the grid gives no %s)",
                 s->path, i < r->n ? r->line[i] : s->quantities_line, model,
                 !strcmp(model, "bending") ? "bending part: EB, betaB or alphaB" : "shear part: beta or alpha");
        return -1;
    }
    return 0;
bad:
    /* name the line of the key the message is about */
    for (i = 0; i < r->n; i++)
    {
        char needle[40];
        snprintf(needle, sizeof(needle), "'%s'", r->key[i]);
        if (strstr(m, needle) != NULL || (!strcmp(r->key[i], "h_over_b") && strstr(m, "'h'") != NULL))
        {
            line = r->line[i];
            break;
        }
    }
    if (line == 0)
        line = s->quantities_line;
    snprintf(msg, len, "%s:%d: %s", s->path, line, m);
    return -1;
}

void
scene_row_values(char vals[][128], const scene_row_t *r, char cols[][32], int ncols)
{
    int j;
    for (j = 0; j < ncols; j++)
        _resolved(vals[j], 128, r, cols[j]);
}

/* A set of the rows' exact inputs, to drop repeated points in linear time
   (open addressing, FNV-1a; the load stays below one half). */
typedef struct
{
    char **slot;
    size_t cap, n;
}
row_set_t;

static size_t
_fnv(const char *s)
{
    size_t h = (size_t) 1469598103934665603ULL;
    for (; *s; s++)
        h = (h ^ (unsigned char) *s) * (size_t) 1099511628211ULL;
    return h;
}

/* 1 when key was new (the set keeps it), 0 when already there (key freed) */
static int
_set_add(row_set_t *S, char *key)
{
    size_t i;
    if (2 * (S->n + 1) > S->cap)
    {
        row_set_t T;
        T.cap = S->cap ? 2 * S->cap : 1024;
        T.n = 0;
        T.slot = io_calloc(T.cap, sizeof(char *));
        for (i = 0; i < S->cap; i++)
            if (S->slot[i] != NULL)
                _set_add(&T, S->slot[i]);
        free(S->slot);
        *S = T;
    }
    for (i = _fnv(key) & (S->cap - 1); S->slot[i] != NULL; i = (i + 1) & (S->cap - 1))
        if (!strcmp(S->slot[i], key))
        {
            free(key);
            return 0;
        }
    S->slot[i] = key;
    S->n++;
    return 1;
}

static void
_set_clear(row_set_t *S)
{
    size_t i;
    for (i = 0; i < S->cap; i++)
        free(S->slot[i]);
    free(S->slot);
}

/* the point's identity: the exact forms of its table columns and its model */
char *
scene_point_key(const capmob_point_t p, int quantity)
{
    text_table_inputs_t in;
    size_t len = 16;
    char *key;
    int k;
    text_table_inputs_init(&in, p, quantity);
    for (k = 0; k < in.n; k++)
        len += strlen(in.exact[k]) + 1;
    key = io_malloc(len);
    key[0] = '\0';
    for (k = 0; k < in.n; k++)
        strcat(strcat(key, in.exact[k]), ",");
    strcat(key, in.model);
    text_table_inputs_clear(&in);
    return key;
}

/* the table columns: the resolved keys the quantity uses, in order of appearance */
static void
_scene_cols(char cols[][32], int *ncols, const scene_t *s, int quantity)
{
    int g, k, j;
    *ncols = 0;
    for (g = 0; g < s->ngrids; g++)
        for (k = 0; k < s->grid[g].nkeys && _grid_for(s->grid + g, quantity); k++)
        {
            const char *key = s->grid[g].key[k];
            int have = 0;
            if (!_uses(quantity, key))
                continue;
            if (!strcmp(key, "h_over_b"))
                key = "h";
            for (j = 0; j < *ncols; j++)
                have |= !strcmp(cols[j], key);
            if (!have && *ncols < SCENE_MAX_COLS)
                snprintf(cols[(*ncols)++], 32, "%s", key);
        }
}

/* the grid points of a quantity's table at most max_rows, counted before
   any is made (a grid of 1e9 points had planned until memory ran out) */
static int
_rows_bounded(const scene_t *s, int quantity, char *msg, size_t len)
{
    size_t limit = s->max_rows ? s->max_rows : SCENE_DEFAULT_MAX_ROWS, total = 0;
    int g, k;
    for (g = 0; g < s->ngrids; g++)
    {
        const scene_grid_t *G = s->grid + g;
        size_t n = 1;
        int over = 0;
        if (G->nkeys == 0 || !_grid_for(G, quantity))
            continue;
        for (k = 0; k < G->nkeys; k++)
            over |= __builtin_mul_overflow(n, (size_t) G->nvals[k], &n);
        over |= __builtin_add_overflow(total, n, &total);
        if (over || total > limit)
            return snprintf(msg, len, "%s: [%s] makes the '%s' table %s%zu rows, more than the limit %zu "
                            "(about 3 KB of planning each): raise it with --max-rows, or split the scene",
                            s->path, G->name, capmob_quantity_name(quantity), over ? "more than " : "",
                            over ? (size_t) -1 : total, limit), -1;
    }
    return 0;
}

int
scene_rows(scene_row_t **rows, size_t *nrows, char cols[][32], int *ncols,
           const scene_t *s, int quantity, char *msg, size_t len)
{
    size_t cap = 64, n = 0;
    int g, k;
    scene_row_t *out = io_malloc(cap * sizeof(scene_row_t));
    row_set_t seen = { NULL, 0, 0 };

    _scene_cols(cols, ncols, s, quantity);
    if (_rows_bounded(s, quantity, msg, len) != 0)
        return free(out), -1;
    for (g = 0; g < s->ngrids; g++)
    {
        const scene_grid_t *G = s->grid + g;
        int idx[SCENE_MAX_KEYS] = { 0 };
        if (G->nkeys == 0 || !_grid_for(G, quantity))
            continue;
        for (;;)
        {
            scene_row_t r;
            capmob_point_t p;
            int bad, fresh = 0;
            memset(&r, 0, sizeof(r));
            for (k = 0; k < G->nkeys; k++)
            {
                snprintf(r.key[r.n], 32, "%s", G->key[k]);
                snprintf(r.val[r.n], 128, "%s", G->vals[k][idx[k]]);
                r.line[r.n] = G->line[k];
                r.n++;
            }
            capmob_point_init(p);
            bad = scene_row_point(p, &r, quantity, s, msg, len);
            /* rows at the same point (keys the quantity does not use, a key
               the model drops, 0.1 and 1/10) are one row */
            if (!bad)
                fresh = _set_add(&seen, scene_point_key(p, quantity));
            capmob_point_clear(p);
            if (bad)
            {
                free(out);
                _set_clear(&seen);
                return -1;
            }
            if (fresh)
            {
                if (n == cap)
                {
                    cap *= 2;
                    out = io_realloc(out, cap * sizeof(scene_row_t));
                }
                out[n++] = r;
            }
            /* next index, last key fastest */
            for (k = G->nkeys - 1; k >= 0; k--)
            {
                if (++idx[k] < G->nvals[k])
                    break;
                idx[k] = 0;
            }
            if (k < 0)
                break;
        }
    }
    _set_clear(&seen);
    *rows = out;
    *nrows = n;
    return 0;
}
