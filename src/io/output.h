/* Writing tables and manifests: SHA-256 (nettle), atomic files, provenance. */
#ifndef CAPMOB_OUTPUT_H
#define CAPMOB_OUTPUT_H

#include <stddef.h>

/* hex SHA-256 of a buffer (65 bytes with the NUL) */
void out_sha256_hex(char hex[65], const void *data, size_t len);

/* Write a file atomically: a fresh PATH.XXXXXX (mkostemp: O_EXCL, no link
   followed), fsync, rename to PATH.  0, or -1 with a message. */
int out_write_atomic(const char *path, const void *data, size_t len, char *msg, size_t msglen);

/* Read a whole file (NUL-terminated; *len its size); NULL with a message. */
char *out_read_file(const char *path, size_t *len, char *msg, size_t msglen);

/* "YYYY-MM-DDThh:mm:ssZ", from SOURCE_DATE_EPOCH when set (reproducible runs) */
void out_date(char buf[32]);

/* "DIR/NAME", malloc'ed (paths of any length) */
char *out_join(const char *dir, const char *name);

/* mkdir -p; 0 or -1 with a message */
int out_mkdir(const char *dir, char *msg, size_t msglen);

/* An output directory written all at once (run, merge; docs/security.md):
   - out_dir_begin refuses a target that exists and is not empty, unless
     force, and makes a staging directory beside it (mkdtemp, mode 0700);
   - out_dir_write writes a file there (O_EXCL | O_NOFOLLOW, fsync);
   - out_dir_commit makes it the target in one rename (renameat2:
     RENAME_NOREPLACE, or RENAME_EXCHANGE with force, the old run then
     removed), so that no reader and no crash sees a part of a run;
   - out_dir_abort removes the staging directory (on any failure).
   Paths of any length; 0 or -1 with a message. */
#define OUT_DIR_MAX_FILES 16
typedef struct
{
    char *target, *parent, *stage;
    char *files[OUT_DIR_MAX_FILES];
    int nfiles, force, committed;
}
out_dir_t;

int out_dir_begin(out_dir_t *d, const char *target, int force, char *msg, size_t msglen);
int out_dir_write(out_dir_t *d, const char *name, const void *data, size_t len, char *msg, size_t msglen);
int out_dir_commit(out_dir_t *d, char *msg, size_t msglen);
void out_dir_abort(out_dir_t *d);

#include <stdio.h>
/* A temporary file from a mkstemp template (rewritten in place), open for
   writing; NULL after a message on stderr. */
FILE *out_temp_file(char *name_template);
/* gnuplot's terminal for a plot file by its extension (.png: pngcairo,
   .svg: svg, .pdf: pdfcairo), or NULL */
const char *out_plot_terminal(const char *path);
/* can a plot be written to path: a known extension, gnuplot installed, a
   name gnuplot can take, and the file creatable (or there and writable)?
   0, or -1 with the reason.  Run before computing, so a bad path costs nothing. */
int out_plot_check(const char *path, char *msg, size_t msglen);
/* gnuplot writing to path in the format of its extension, at size
   ("1000,650" in pixels; pdf takes it in inches: give "10in,6.5in"), or
   NULL with the reason (out_plot_check's); the figure style
   (tools/figure-style.gp) is set */
FILE *out_plot_open(const char *path, const char *size, char *msg, size_t msglen);
/* closes the plot: 0, or -1 when gnuplot failed or wrote nothing */
int out_plot_close(FILE *g, const char *path, char *msg, size_t msglen);

#endif
