/* Inputs as text: the key=value pairs of a point (eval, sweep, scenes) and
   the tolerance and engine options, shared by the command line and the
   scene reader.  Every error names the key or option.

   May call the library (include/capmob.h) only. */
#ifndef CAPMOB_IO_ARGS_H
#define CAPMOB_IO_ARGS_H

#include <stddef.h>
#include "capmob.h"

#define TEXT_MAX_KEYS 16

typedef struct
{
    int n;
    char key[TEXT_MAX_KEYS][32];
    const char *val[TEXT_MAX_KEYS];
}
text_kv_t;

typedef struct
{
    capmob_tol_t tol;
    slong digits;               /* significant digits asked for */
    capmob_engine_t engine;     /* arb (certified), mpfr, double (estimates) */
    int tol_given;              /* --digits/--rel-tol/--abs-tol on the command line */
}
text_opts_t;

int text_key_is_known(const char *key);
/* does the quantity use this key (docs/definitions.md: any other key is an error) */
int text_key_used(int quantity, const char *key);
int text_kv_add(text_kv_t *kv, const char *arg, char *msg, size_t len);
const char *text_kv_get(const text_kv_t *kv, const char *key);
/* any physical key (a, eta, kS, kB, omega, f) given */
int text_kv_is_physical(const text_kv_t *kv);
int text_point_from_kv(capmob_point_t p, const text_kv_t *kv, int quantity,
                      char *msg, size_t len);

/* the candidate within edit distance 2 of word (the nearest), or NULL:
   "did you mean" for keys and options */
const char *text_suggest(const char *word, const char *const *candidates);

/* an angle: a number, or a rational multiple of pi (pi, -pi, pi/2, 3*pi/4,
   2/3*pi): q, and *is_pi when the value is q pi; 0 or -1 with a message */
int text_parse_angle(fmpq_t q, int *is_pi, const char *v, char *msg, size_t len);

/* a time-domain point from keys b, h, C, EB, model, tau (name: the quantity,
   for messages): 0, or -1 with a message naming the key */
int text_time_point_from_kv(capmob_time_point_t p, const text_kv_t *kv, const char *name, char *msg, size_t len);

/* the quantity named q, or -1 with a message */
int text_quantity(const char *q, char *msg, size_t len);

void text_opts_init(text_opts_t *o);
void text_opts_clear(text_opts_t *o);
/* One option by its name ("--digits", "--rel-tol", "--abs-tol", "--engine",
   "--method", "--max-terms") and value: 0, or -1 with a message naming it. */
int text_opts_set(text_opts_t *o, const char *name, const char *value, char *msg, size_t len);
/* 1: argv[*i] is not an option; 0: parsed (and *i advanced past its value); -1: error */
int text_opts_parse_argv(text_opts_t *o, int argc, char **argv, int *i, char *msg, size_t len);

#endif
