/* cli: the command-line tool, one file per command (src/cli/), and the
   pieces they share: a point's row of CSV columns (eval.c), the clock.

   May call io and the library. */
#ifndef CAPMOB_CLI_H
#define CAPMOB_CLI_H

#include <stdint.h>
#include "capmob.h"
#include "text/text.h"

/* The terms a direct sum of a series quantity needs for `digits` digits,
   roughly (terms decay like x^{jn}); 0 for the closed forms.  The MPFR and
   double engines, which sum directly, are not run past CLI_DIRECT_TERMS_MAX. */
double cli_direct_terms(const capmob_point_t p, int quantity, slong digits);
#define CLI_DIRECT_TERMS_MAX 2e6

int cmd_run(int argc, char **argv);
int cmd_merge(int argc, char **argv);
int cmd_check(int argc, char **argv);
int cmd_stability(int argc, char **argv);
int cmd_planar_study(int argc, char **argv);
/* planar-study --time LIST (cli/planar_time.c): 0, 1 (a plot failed), 2 (bad list) */
int cli_planar_time(char *list, const fmpq_t bmin, const fmpq_t hob, slong digits, const int *model_on, const char *png);

/* argv with --opt=value split in two and the short forms (-j, -q,
   --quiet, --output, -V) rewritten to the long ones, for run, merge,
   check and verify (eval and sweep take --opt=value themselves); free it
   with cli_free_args */
char **cli_normalize_args(int *argc, char **argv);
void cli_free_args(int argc, char **argv);

/* monotonic wall time in seconds */
double cli_now(void);
/* capmob bench --near-plane (bench_near.c): the refused count */
int cli_bench_near_plane(int points, uint64_t seed, int worst);


int cmd_eval(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_bench(int argc, char **argv);
int cmd_report(int argc, char **argv);
int cmd_terms(int argc, char **argv);
int cmd_peaks(int argc, char **argv);
int cmd_verify(int argc, char **argv);

#endif
