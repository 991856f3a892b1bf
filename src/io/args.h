/* Inputs as text: the key=value pairs of a point (eval, sweep, scenes) and
   the tolerance and engine options, shared by the command line and the
   scene reader.  Every error names the key or option.

   May call the library (include/capmob.h) only. */
#ifndef CAPMOB_IO_ARGS_H
#define CAPMOB_IO_ARGS_H

#include <stddef.h>
#include "capmob.h"

#define IO_MAX_KEYS 16

typedef struct
{
    int n;
    char key[IO_MAX_KEYS][32];
    const char *val[IO_MAX_KEYS];
}
io_kv_t;

typedef struct
{
    capmob_tol_t tol;
    slong digits;               /* significant digits asked for */
    capmob_engine_t engine;     /* arb (certified), mpfr, double (estimates) */
    int tol_given;              /* --digits/--rel-tol/--abs-tol on the command line */
}
io_opts_t;

int io_key_is_known(const char *key);
/* does the quantity use this key (docs/definitions.md: any other key is an error) */
int io_key_used(int quantity, const char *key);
int io_kv_add(io_kv_t *kv, const char *arg, char *msg, size_t len);
const char *io_kv_get(const io_kv_t *kv, const char *key);
/* any physical key (a, eta, kS, kB, omega, f) given */
int io_kv_is_physical(const io_kv_t *kv);
int io_point_from_kv(capmob_point_t p, const io_kv_t *kv, int quantity,
                      char *msg, size_t len);

/* the quantity named q, or -1 with a message */
int io_quantity(const char *q, char *msg, size_t len);

void io_opts_init(io_opts_t *o);
void io_opts_clear(io_opts_t *o);
/* One option by its name ("--digits", "--rel-tol", "--abs-tol", "--engine",
   "--method", "--max-terms") and value: 0, or -1 with a message naming it. */
int io_opts_set(io_opts_t *o, const char *name, const char *value, char *msg, size_t len);
/* 1: argv[*i] is not an option; 0: parsed (and *i advanced past its value); -1: error */
int io_opts_parse_argv(io_opts_t *o, int argc, char **argv, int *i, char *msg, size_t len);

#endif
