/* Versions of the libraries capmob runs on, for provenance. */
#include <stdio.h>
#include <pthread.h>
#include <gmp.h>
#include <mpfr.h>
#include <mpc.h>
#include "core/core.h"

/* made once (pthread_once), read-only after: safe from any thread */
static char buf[256];
static pthread_once_t once = PTHREAD_ONCE_INIT;

static void
_versions_init(void)
{
#if __FLINT_RELEASE >= 30000
    snprintf(buf, sizeof(buf), "flint %s (with arb)\nmpfr %s\nmpc %s\ngmp %s\n",
             flint_version, mpfr_get_version(), mpc_get_version(), gmp_version);
#else
    snprintf(buf, sizeof(buf), "flint %s\narb %s\nmpfr %s\nmpc %s\ngmp %s\n",
             flint_version, arb_version, mpfr_get_version(), mpc_get_version(), gmp_version);
#endif
}

const char *
capmob_library_versions(void)
{
    pthread_once(&once, _versions_init);
    return buf;
}
