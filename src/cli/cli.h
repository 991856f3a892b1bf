/* cli: the command-line tool, one file per command (src/cli/), and the
   pieces they share: a point's row of CSV columns (eval.c), the clock.

   May call io and the library. */
#ifndef CAPMOB_CLI_H
#define CAPMOB_CLI_H

#include "capmob.h"
#include "io/args.h"

/* The terms a direct sum of a series quantity needs for `digits` digits,
   roughly (terms decay like x^{jn}); 0 for the closed forms.  The MPFR and
   double engines, which sum directly, are not run past CLI_DIRECT_TERMS_MAX. */
double cli_direct_terms(const capmob_point_t p, int quantity, slong digits);
#define CLI_DIRECT_TERMS_MAX 2e6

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
cli_row_t;

int cli_eval_point(cli_row_t *row, int quantity, const capmob_point_t p,
                   const io_opts_t *o);
/* U_r and U_theta at one point from one sum: two rows */
int cli_eval_deformation(cli_row_t *row_r, cli_row_t *row_t, const capmob_point_t p, const io_opts_t *o);
void cli_row_clear(cli_row_t *row);
/* the CSV header of a quantity's rows (after the input columns) */
const char *cli_row_header(int quantity, int physical);
/* the quantity's extra columns, ",..." */
const char *cli_row_extra_header(int quantity, int physical);
int cmd_run(int argc, char **argv);
int cmd_merge(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_stability(int argc, char **argv);
int cmd_planar_study(int argc, char **argv);
void cli_row_print(FILE *f, const cli_row_t *row);

/* monotonic wall time in seconds */
double cli_now(void);


int cmd_eval(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_terms(int argc, char **argv);
int cmd_peaks(int argc, char **argv);
int cmd_verify(int argc, char **argv);

#endif
