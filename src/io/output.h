/* Writing tables and manifests: SHA-256 (nettle), atomic files, provenance. */
#ifndef CAPMOB_OUTPUT_H
#define CAPMOB_OUTPUT_H

#include <stddef.h>

/* hex SHA-256 of a buffer (65 bytes with the NUL) */
void out_sha256_hex(char hex[65], const void *data, size_t len);

/* Write a file atomically: PATH.tmp, fsync, rename to PATH.  0, or -1 with a
   message. */
int out_write_atomic(const char *path, const void *data, size_t len, char *msg, size_t msglen);

/* Read a whole file (NUL-terminated; *len its size); NULL with a message. */
char *out_read_file(const char *path, size_t *len, char *msg, size_t msglen);

/* "YYYY-MM-DDThh:mm:ssZ", from SOURCE_DATE_EPOCH when set (reproducible runs) */
void out_date(char buf[32]);

/* mkdir -p; 0 or -1 with a message */
int out_mkdir(const char *dir, char *msg, size_t msglen);

/* A pipe to gnuplot (an optional dependency), or NULL after saying on stderr
   that no PNG is written; close it with out_gnuplot_close, which reports a
   failed plot of png. */
#include <stdio.h>
FILE *out_gnuplot_open(void);
/* A temporary file from a mkstemp template (rewritten in place), open for
   writing; NULL after a message on stderr. */
FILE *out_temp_file(char *name_template);
void out_gnuplot_close(FILE *g, const char *png);

#endif
