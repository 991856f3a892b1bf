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
    char re_hex[40], im_hex[40];    /* the same doubles as %a, or "nan" */
    int re_ok, im_ok;           /* 1: the ball decides the double (else "nan") */
    int quantity;
    const char *method;         /* "direct", "fraction", "euler-maclaurin" or "closed-form" */
    const char *unit;           /* physical inputs: the value's unit, else NULL */
    int status;
    char reason[256];
    char *extra;                /* the quantity's extra numeric columns, ",..." */
    int certified;              /* 1: the radii are proved (arb); 0: estimates */
}
text_row_t;

int text_eval_point(text_row_t *row, int quantity, const capmob_point_t p,
                   const text_opts_t *o);
/* a time-domain quantity (CAPMOB_TIME_*, docs/time-domain.md); its row's
   quantity is TEXT_TIME_BASE + what, and its im part is 0 */
#define TEXT_TIME_BASE 100
/* what = TEXT_TIME_PLANAR + CAPMOB_TIME_*: the planar membrane's (capmob_time_planar) */
#define TEXT_TIME_PLANAR 10
int text_eval_time(text_row_t *row, int what, const capmob_time_point_t p, const text_opts_t *o);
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

/* ---- inputs.c: a point's inputs as table columns (docs/table-format.md) */
/* the inside of an exact cell "[2/3]" (copied into buf), or the cell itself
   when it is not bracketed (a decimal, inf, nan) or longer than buf */
const char *text_exact_unwrap(char *buf, size_t len, const char *cell);
/* the input columns of a quantity's table (NULL-terminated), reduced or physical */
const char **text_input_columns(int quantity, int physical);
int text_input_count(int quantity, int physical);
/* q as a table writes it (flint_free it): a finite decimal exactly, in
   scientific notation with the shortest mantissa, anything else correctly
   rounded to 17 significant digits; *exact says which */
char *text_format_fmpq(const fmpq_t q, int *exact);
/* the point's input columns: the numbers (val), their exact forms (exact,
   in the key=value grammar) and whether the number is exact (is_decimal);
   the strings are flint_malloc'ed */
void text_input_values(char **val, char **exact, int *is_decimal, const capmob_point_t p, int quantity);
/* "shear", "bending", "both" or "none", from the parameters themselves */
const char *text_point_model(const capmob_point_t p);
/* a scene's or a table's model key: bending drops the shear, shear the bending */
void text_point_apply_model(capmob_point_t p, const char *model);
/* the point of a table row, from the exact forms of its input columns and
   its model: 0, or -1 with a message */
int text_point_from_columns(capmob_point_t p, int quantity, int physical, char **exact, const char *model,
                            char *msg, size_t len);

/* ---- table.c: a quantity's table, format 1 (docs/table-format.md) */
typedef struct
{
    int n;                      /* the input columns of text_input_columns */
    char **val, **exact;        /* numbers and exact forms */
    int *is_decimal;            /* the number is the exact value */
    const char *model;
}
text_table_inputs_t;

void text_table_inputs_init(text_table_inputs_t *in, const capmob_point_t p, int quantity);
void text_table_inputs_clear(text_table_inputs_t *in);
/* the header; need_exact[k] adds the column COL_exact for input k (may be NULL) */
char *text_table_header(int quantity, int physical, int certified, int timing, const int *need_exact);
/* a row without its exact-form cells and without a newline (flint_free it) */
char *text_table_row(const text_table_inputs_t *in, const text_row_t *row, int timing);
/* the row's exact-form cells ",v,..." for the columns need_exact names */
char *text_table_exact_cells(const text_table_inputs_t *in, const int *need_exact);
/* a column's meaning, unit and type ("number", "integer", "text"): 1, or 0 for an unknown name */
int text_column_describe(const char **meaning, const char **unit, const char **type, const char *name);

#endif
