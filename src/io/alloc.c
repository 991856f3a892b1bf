/* Checked malloc, calloc and realloc (src/io/alloc.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/alloc.h"

static void
_out_of_memory(size_t n, size_t size)
{
    fprintf(stderr, "capmob: error: out of memory (%zu x %zu bytes)\n", n, size);
    exit(2);
}

void *
io_malloc(size_t size)
{
    void *p = malloc(size ? size : 1);
    if (p == NULL)
        _out_of_memory(1, size);
    return p;
}

void *
io_calloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);   /* calloc checks n * size for overflow */
    if (p == NULL)
        _out_of_memory(n, size);
    return p;
}

void *
io_realloc(void *p, size_t size)
{
    void *q = realloc(p, size ? size : 1);
    if (q == NULL)
        _out_of_memory(1, size);
    return q;
}

char *
io_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(io_malloc(n), s, n);
}
