/* text: points and rows as text, in the library -- the key=value grammar of a
   point and the tolerance and engine options (args.c, shared by the command
   line, scenes and the text API), a point's CSV row (row.c), and the text
   API for other languages (api.c: capmob_eval_text).

   May call eval, the engines and core (through include/capmob.h). */
#ifndef CAPMOB_TEXT_H
#define CAPMOB_TEXT_H

#include <stdio.h>
#include "text/args.h"

/* One evaluated row: the strings of the CSV columns after the inputs. */
typedef struct
{
    char *re, *re_rad, *im, *im_rad;
    slong terms, prec;
    double seconds;
    char tail[32];
    char re_double[40], im_double[40];
    char re_hex[40], im_hex[40];    /* the same doubles as %a, or "undetermined" */
    int status;
    char reason[256];
    char *extra;                /* the quantity's extra columns, ",..." */
    int certified;              /* 1: the radii are proved (arb); 0: estimates */
}
text_row_t;

int text_eval_point(text_row_t *row, int quantity, const capmob_point_t p,
                   const text_opts_t *o);
/* U_r and U_theta at one point from one sum: two rows */
int text_eval_deformation(text_row_t *row_r, text_row_t *row_t, const capmob_point_t p, const text_opts_t *o);
void text_row_clear(text_row_t *row);
/* the CSV header of a quantity's rows (after the input columns) */
const char *text_row_header(int quantity, int physical);
/* the quantity's extra columns, ",..." */
const char *text_row_extra_header(int quantity, int physical);
void text_row_print(FILE *f, const text_row_t *row);
/* the row as one malloc'ed line without a newline (free it) */
char *text_row_format(const text_row_t *row);

#endif
