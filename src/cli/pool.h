/* One thread pool for the commands that compute many independent rows (run,
   check): items 0..n-1 handed out one at a time to up to nthreads workers,
   and an optional progress bar on stderr. */
#ifndef CAPMOB_CLI_POOL_H
#define CAPMOB_CLI_POOL_H

#include <stddef.h>

/* What the bar says: "\r<label> [#####.....] d/n <unit>, T s", shown once the
   run is older than a second (t0: its start, cli_now()). */
typedef struct
{
    int on;
    const char *label;
    const char *unit;
    double t0;
}
cli_progress_t;

/* Calls fn(ctx, i) for every i in [0, n), each exactly once, on
   min(nthreads, n) threads (the calling thread waits; with nthreads <= 1 it
   still runs them on one worker, so that FLINT's caches are per thread in
   every case).  fn must synchronise what it shares beyond its own item.
   Each worker frees FLINT's thread-local caches when it ends.  progress may
   be NULL. */
void cli_pool_run(size_t n, int nthreads, void (*fn)(void *ctx, size_t i), void *ctx,
                  const cli_progress_t *progress);

#endif
