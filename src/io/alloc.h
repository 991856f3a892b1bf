/* Checked allocation for the tool (io and cli): on failure a message on
   stderr and exit status 2, rather than a NULL that a later line would
   dereference.  The library itself allocates through FLINT (flint_malloc,
   which aborts on failure). */
#ifndef CAPMOB_IO_ALLOC_H
#define CAPMOB_IO_ALLOC_H

#include <stddef.h>

void *io_malloc(size_t size);
void *io_calloc(size_t n, size_t size);
void *io_realloc(void *p, size_t size);
char *io_strdup(const char *s);

#endif
