/* Numbers and balls as stored in tables: one parser for the tool (check,
   verify, eval).  Exact decimals and rationals are exact; a C double literal
   (decimal or %a hex) is the double it denotes, also exact. */
#ifndef CAPMOB_IO_BALL_H
#define CAPMOB_IO_BALL_H

#include "capmob.h"

/* x = the value of s (rounded outward to prec bits when it is not a double),
   *d its nearest double (d may be NULL).  A double literal is accepted only
   with allow_double.  1, or 0 when s is not a number of that kind. */
int io_parse_number(arb_t x, double *d, const char *s, int allow_double, slong prec);

/* x = mid +- rad, both exact decimals (a stored ball); 1, or 0 when either
   cell is not a number or rad is negative. */
int io_parse_ball(arb_t x, const char *mid, const char *rad, slong prec);

#endif
