/* A small RFC 4180 reader for capmob's tables and the candidates checked
   against them: fields separated by commas, optionally in double quotes
   ("" inside quotes is a quote), rows ended by LF or CRLF.  Hand-written
   rather than a dependency (libcsv): the files are plain numeric tables and
   this is all of the format they use (docs/verify.md). */
#ifndef CAPMOB_CSV_H
#define CAPMOB_CSV_H

#include <stddef.h>

typedef struct
{
    size_t nrows, ncols;        /* rows after the header */
    char **header;              /* ncols names */
    char ***cell;               /* nrows x ncols */
}
csv_table_t;

/* 0 on success; -1 with a message (file, line) otherwise.  Every row must
   have as many fields as the header. */
int csv_read(csv_table_t *t, const char *path, char *msg, size_t len);
void csv_free(csv_table_t *t);
/* the index of a column, or -1 */
long csv_column(const csv_table_t *t, const char *name);

#endif
