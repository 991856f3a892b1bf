/* eval: capmob_eval, the adaptive driver (a pass at a working precision,
   doubled until the tolerance is met; the method choice in auto), the
   certified peaks of Im dmu/mu0 over beta (peaks.c) and the term counts
   (term_count.c).

   May call series, modes, planar, time (through capmob.h: the time-domain
   quantities of capmob_eval) and core. */
#ifndef CAPMOB_EVAL_H
#define CAPMOB_EVAL_H

#include "series/series.h"
#include "planar/planar.h"

#endif
