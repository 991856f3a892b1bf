/* RFC 4180 reading (see csv.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/alloc.h"
#include "io/csv.h"

/* the extent of the field at s: the bytes up to its end (a comma, a line
   end or the end of the text) and an upper bound of its unquoted length;
   *err on an unterminated quote */
static const char *
_field_end(const char *s, size_t *size, int *err)
{
    const char *e = s;
    if (*e == '"')
    {
        for (e++; *e != '\0'; e++)
            if (*e == '"' && e[1] == '"')
                e++;
            else if (*e == '"')
                break;
        if (*e == '\0')
            *err = 1;
        else
            e++;
    }
    e += strcspn(e, ",\r\n");
    *size = (size_t) (e - s);
    return e;
}

/* split one record starting at *p; returns the fields (malloc'ed, each its
   own size: linear in the input), sets *n, advances *p past the record end;
   *err on an unterminated quote */
static char **
_record(const char **p, size_t *n, int *err)
{
    size_t cap = 16, k = 0, blen, size;
    char **f = io_malloc(cap * sizeof(char *)), *buf;
    const char *s = *p, *end;
    *err = 0;
    for (;;)
    {
        end = _field_end(s, &size, err);
        buf = io_malloc(size + 1);
        blen = 0;
        if (*s == '"')
        {
            for (s++; s < end && *s != '\0'; s++)
            {
                if (*s == '"' && s[1] == '"')
                    buf[blen++] = '"', s++;
                else if (*s == '"')
                {
                    s++;
                    break;
                }
                else
                    buf[blen++] = *s;
            }
        }
        while (s < end)
            buf[blen++] = *s++;
        buf[blen] = '\0';
        if (k == cap)
            f = io_realloc(f, (cap *= 2) * sizeof(char *));
        f[k++] = buf;
        if (*err || *s != ',')
            break;
        s++;
    }
    if (*s == '\r')
        s++;
    if (*s == '\n')
        s++;
    *p = s;
    *n = k;
    return f;
}

int
csv_read(csv_table_t *t, const char *path, char *msg, size_t len)
{
    FILE *fp = fopen(path, "rb");
    char *data;
    const char *p;
    long size;
    size_t n, cap = 64, line = 1;
    int err;

    memset(t, 0, sizeof(*t));
    if (fp == NULL)
        return snprintf(msg, len, "%s: cannot open", path), -1;
    fseek(fp, 0, SEEK_END);
    size = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    data = io_malloc(size + 1);
    if (fread(data, 1, size, fp) != (size_t) size)
    {
        fclose(fp);
        free(data);
        return snprintf(msg, len, "%s: read error", path), -1;
    }
    fclose(fp);
    data[size] = '\0';
    if ((long) strlen(data) != size)
    {
        free(data);
        return snprintf(msg, len, "%s: not a text file (it has NUL bytes)", path), -1;
    }
    p = data;
    if (!strncmp(p, "\xef\xbb\xbf", 3))
        p += 3;                               /* a UTF-8 byte order mark (spreadsheets write one) */
    if (*p == '\0')
    {
        free(data);
        return snprintf(msg, len, "%s: empty file, no header", path), -1;
    }
    t->header = _record(&p, &t->ncols, &err);
    if (err)
    {
        free(data);
        return snprintf(msg, len, "%s:1: unterminated quote", path), -1;
    }
    t->cell = io_malloc(cap * sizeof(char **));
    while (*p != '\0')
    {
        char **r;
        line++;
        if (*p == '\n' || (*p == '\r' && p[1] == '\n'))
        {
            p += (*p == '\r') + 1;            /* a blank line */
            continue;
        }
        r = _record(&p, &n, &err);
        if (err || n != t->ncols)
        {
            size_t i;
            for (i = 0; i < n; i++)
                free(r[i]);
            free(r);
            free(data);
            snprintf(msg, len, err ? "%s:%zu: unterminated quote" : "%s:%zu: %zu fields, the header has %zu",
                     path, line, n, t->ncols);
            if (err)
                snprintf(msg, len, "%s:%zu: unterminated quote", path, line);
            csv_free(t);
            return -1;
        }
        if (t->nrows == cap)
            t->cell = io_realloc(t->cell, (cap *= 2) * sizeof(char **));
        t->cell[t->nrows++] = r;
    }
    free(data);
    return 0;
}

void
csv_free(csv_table_t *t)
{
    size_t i, j;
    if (t->cell != NULL)
        for (i = 0; i < t->nrows; i++)
        {
            for (j = 0; j < t->ncols; j++)
                free(t->cell[i][j]);
            free(t->cell[i]);
        }
    free(t->cell);
    if (t->header != NULL)
        for (j = 0; j < t->ncols; j++)
            free(t->header[j]);
    free(t->header);
    memset(t, 0, sizeof(*t));
}

long
csv_column(const csv_table_t *t, const char *name)
{
    size_t j;
    for (j = 0; j < t->ncols; j++)
        if (!strcmp(t->header[j], name))
            return (long) j;
    return -1;
}
